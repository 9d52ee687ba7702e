//! `engage evaluate <stage> --corpus DIR`: scores a stage of engage against the ground truth
//! of a simulated corpus (`DIR/truth/`). `evaluate laser` runs the pedestrian tracker on every
//! recording and prints CLEAR-MOT accuracy, position and speed errors, overall and per scenario.

use std::path::PathBuf;

use clap::{Args, Subcommand};
use engage::evaluate::laser::{evaluate_laser, Counted, LaserScores};
use engage::evaluate::laser_real::{evaluate_recording, TruthFrame};
use engage::recording::Topics;
use engage::sensors::laser::LaserParams;

use super::{params_from_toml, Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct EvaluateArgs {
    #[command(subcommand)]
    pub stage: EvaluateStage,
}

/// Which stage to evaluate.
#[derive(Debug, Subcommand, PartialEq)]
pub enum EvaluateStage {
    /// Laser pedestrian tracking: MOTA, identity switches, position and speed RMSE.
    Laser(LaserEvalArgs),
    /// Corpus labels: frame agreement, Cohen's kappa and per-class agreement with the truth.
    Labels(LabelsEvalArgs),
    /// Face detection: recall of frontal faces and false positives per 100 frames.
    Faces(FacesEvalArgs),
    /// Body pose: segment rotation and position errors against the simulated skeletons.
    Body(CorpusEvalArgs),
    /// Sound: speech-activity frame accuracy and sound-source localization error.
    Audio(CorpusEvalArgs),
}

#[derive(Debug, Args, PartialEq)]
pub struct CorpusEvalArgs {
    /// A simulated corpus (DIR/recordings/*.mcap and DIR/truth/).
    #[arg(long)]
    pub corpus: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args, PartialEq)]
pub struct FacesEvalArgs {
    /// A simulated corpus with RGB (DIR/recordings/*.mcap and DIR/truth/*_faces.parquet).
    #[arg(long)]
    pub corpus: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Face parameters (TOML, the fields of the face parameters); defaults otherwise.
    #[arg(long)]
    pub params: Option<PathBuf>,
}

#[derive(Debug, Args, PartialEq)]
pub struct LabelsEvalArgs {
    /// A simulated corpus labeled by `engage label` (DIR/corpus.parquet and DIR/truth/).
    #[arg(long)]
    pub corpus: PathBuf,
    /// The labeled corpus file (default DIR/corpus.parquet).
    #[arg(long)]
    pub labels: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args, PartialEq)]
#[command(group(clap::ArgGroup::new("input").required(true).args(["corpus", "recording"])))]
pub struct LaserEvalArgs {
    /// A simulated corpus (DIR/recordings/*.mcap and DIR/truth/).
    #[arg(long)]
    pub corpus: Option<PathBuf>,
    /// A real recording (MCAP or ROS 1 bag) with hand-annotated people in --truth.
    #[arg(long, requires = "truth")]
    pub recording: Option<PathBuf>,
    /// Truth CSV of --recording: columns scan_stamp_s (the scan's header stamp, s),
    /// person_id, x, y (metres, laser frame unless --truth-frame robot or odom); others ignored.
    #[arg(long, requires = "recording")]
    pub truth: Option<PathBuf>,
    /// Frame of the truth positions: laser (the scans' frame), robot (base_link) or odom (the
    /// odometry frame, for annotations made in the world; needs the recording's odometry).
    #[arg(long, value_enum, default_value = "laser")]
    pub truth_frame: TruthFrameArg,
    /// Laser topic of --recording.
    #[arg(long, default_value = "/scan")]
    pub topic: String,
    /// Odometry topic of --recording (absent: the odom → base_link transforms of /tf, whatever the base is called, when there are any, else the motion matched from the scans themselves; `scan_odometry = false` in --params: a robot standing still).
    #[arg(long, default_value = "/odom")]
    pub odom_topic: String,
    /// Distance within which a truth position counts as found, for the recall (metres).
    #[arg(long, default_value_t = 0.5)]
    pub recall_within: f64,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Tracker parameters (TOML, the fields of the laser parameters); defaults otherwise.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Only true people this close to the robot count (metres; --corpus only).
    #[arg(long, default_value_t = 4.0)]
    pub radius: f64,
    /// Only true people with at least this many returns of the scan on them count
    /// (--corpus only; the truth's laser_returns): people behind the robot, outside the field
    /// of view or hidden are left out, as annotators leave them out. 0 counts everyone.
    #[arg(long, default_value_t = 2)]
    pub min_returns: u32,
    /// Largest distance between a track and a true person that corresponds (metres; default
    /// 0.5 with --corpus, the benchmark's 0.75 with --recording).
    #[arg(long)]
    pub gate: Option<f64>,
    /// Also write each session's native-rate tracks to DIR/<session>_laser.parquet.
    #[arg(long)]
    pub tracks_out: Option<PathBuf>,
}

/// `--truth-frame` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TruthFrameArg {
    Laser,
    Robot,
    Odom,
}

pub fn run(ctx: &Context, args: EvaluateArgs) -> anyhow::Result<Outcome> {
    match args.stage {
        EvaluateStage::Laser(a) => run_laser(ctx, a),
        EvaluateStage::Labels(a) => run_labels(a),
        EvaluateStage::Faces(a) => run_faces(a),
        EvaluateStage::Body(a) => run_body(a),
        EvaluateStage::Audio(a) => run_audio(a),
    }
}

/// The whole evaluation as JSON on stdout.
fn print_json(ev: &impl serde::Serialize) -> anyhow::Result<Outcome> {
    println!("{}", serde_json::to_string_pretty(ev)?);
    Ok(Outcome::Ok)
}

fn run_body(args: CorpusEvalArgs) -> anyhow::Result<Outcome> {
    let ev = engage::evaluate::body::evaluate_body(&args.corpus, &Default::default())?;
    if args.json {
        return print_json(&ev);
    }
    println!(
        "body pose on {} ({} sessions): {} skeletons matched, {} truth rows unmatched, {} skipped",
        ev.dir.display(),
        ev.sessions.len(),
        ev.matched,
        ev.unmatched_truth,
        ev.skipped
    );
    println!(
        "\n{:<10} {:>8} {:>13} {:>10} {:>15} {:>11}",
        "segment", "n", "rot med deg", "rot p90", "pos med cm", "pos p90 cm"
    );
    for s in &ev.segments {
        println!(
            "{:<10} {:>8} {:>13.2} {:>10.2} {:>15.2} {:>11.2}",
            s.segment,
            s.rot_deg.n,
            s.rot_deg.median,
            s.rot_deg.p90,
            100.0 * s.position_m.median,
            100.0 * s.position_m.p90
        );
    }
    Ok(Outcome::Ok)
}

fn run_audio(args: CorpusEvalArgs) -> anyhow::Result<Outcome> {
    let ev = engage::evaluate::audio::evaluate_audio(&args.corpus, &Default::default())?;
    if args.json {
        return print_json(&ev);
    }
    println!(
        "sound on {} ({} sessions)",
        ev.dir.display(),
        ev.sessions.len()
    );
    println!(
        "speech activity: {} frames of 10 ms, accuracy {:.3}, precision {:.3}, recall {:.3}",
        ev.sad.frames, ev.sad.accuracy, ev.sad.precision, ev.sad.recall
    );
    let line = |name: &str, s: &engage::evaluate::audio::SslEval| {
        println!(
            "{name}: median error {:.2} deg (p90 {:.2}, n {}), bias {:+.2} deg, within 5 deg {:.3}",
            s.error_deg.median, s.error_deg.p90, s.error_deg.n, s.bias_deg, s.within_5deg
        )
    };
    line("localization (SRP-PHAT)", &ev.ssl);
    if let Some(r) = &ev.sdk_report {
        line("recorded SDK report", r);
    }
    Ok(Outcome::Ok)
}

fn run_faces(args: FacesEvalArgs) -> anyhow::Result<Outcome> {
    let params: engage::sensors::face::FaceParams =
        params_from_toml(args.params.as_deref(), "face parameters")?;
    let ev = engage::evaluate::faces::evaluate_faces(&args.corpus, &params)?;
    if args.json {
        return print_json(&ev);
    }
    println!(
        "faces on {} ({} sessions), min size {} px, range check {}",
        ev.dir.display(),
        ev.sessions.len(),
        params.min_size_px,
        if params.range_check { "on" } else { "off" }
    );
    println!(
        "\n{:<16} {:>7} {:>9} {:>6} {:>7} {:>6} {:>9} {:>9} {:>8} {:>8}",
        "",
        "frames",
        "eligible",
        "found",
        "recall",
        "fp",
        "fp/100fr",
        "centre px",
        "size err",
        "dropped"
    );
    let row = |name: &str, s: &engage::evaluate::faces::FaceScores| {
        println!(
            "{:<16} {:>7} {:>9} {:>6} {:>7.3} {:>6} {:>9.2} {:>9.1} {:>8.3} {:>8}",
            name,
            s.frames,
            s.eligible_faces,
            s.found,
            s.recall,
            s.false_positives,
            s.false_positives_per_100_frames,
            s.median_centre_error_px,
            s.median_size_error,
            s.range_dropped
        )
    };
    for (id, s) in &ev.sessions {
        row(id, s);
    }
    row("all", &ev.overall);
    if let Some(a) = &ev.against_full {
        println!(
            "\nguided against full-frame search on the same {} images ({} scanned whole): \
             {}/{} full-frame boxes found identically ({:.2}%), {} other; true faces found \
             by the full-frame search also found by the guided one: {}/{} ({:.2}%)",
            a.frames,
            a.full_scans,
            a.same_boxes,
            a.full_boxes,
            100.0 * a.box_share,
            a.other_boxes,
            a.faces_found_by_both,
            a.full_faces,
            100.0 * a.face_share
        );
    }
    if ev.overall.skipped_frames > 0 {
        println!(
            "\n{} frame(s) skipped (undecodable or unsupported encoding)",
            ev.overall.skipped_frames
        );
        return Ok(Outcome::Warnings(ev.overall.skipped_frames as usize));
    }
    Ok(Outcome::Ok)
}

fn run_labels(args: LabelsEvalArgs) -> anyhow::Result<Outcome> {
    let path = args
        .labels
        .unwrap_or_else(|| args.corpus.join("corpus.parquet"));
    let ev = engage::evaluate::labels::label_agreement(&path, &args.corpus.join("truth"))?;
    if args.json {
        return print_json(&ev);
    }
    let o = &ev.overall;
    println!(
        "labels {} against {}: {} frames",
        path.display(),
        args.corpus.join("truth").display(),
        o.frames
    );
    println!("agreement {:.4}, Cohen's kappa {:.4}", o.agreement, o.kappa);
    println!(
        "\n{:<16} {:>8} {:>8} {:>8} {:>8} {:>9}",
        "class", "truth", "labeled", "agreed", "recall", "precision"
    );
    for c in o
        .classes
        .iter()
        .filter(|c| c.truth_frames + c.labeled_frames > 0)
    {
        println!(
            "{:<16} {:>8} {:>8} {:>8} {:>8.3} {:>9.3}",
            c.label, c.truth_frames, c.labeled_frames, c.agreed, c.recall, c.precision
        );
    }
    println!();
    for (s, a) in &ev.sessions {
        println!(
            "{s:<16} {:>8} frames  agreement {:.4}  kappa {:.4}",
            a.frames, a.agreement, a.kappa
        );
    }
    if ev.unmatched_frames > 0 {
        println!(
            "\n{} corpus frame(s) had no truth frame within 40 ms",
            ev.unmatched_frames
        );
    }
    Ok(Outcome::Ok)
}

fn run_laser(_ctx: &Context, args: LaserEvalArgs) -> anyhow::Result<Outcome> {
    let params: LaserParams = params_from_toml(args.params.as_deref(), "laser parameters")?;
    let gate = args
        .gate
        .unwrap_or(if args.recording.is_some() { 0.75 } else { 0.5 });
    if !(args.radius > 0.0 && gate > 0.0 && args.recall_within > 0.0) {
        anyhow::bail!(
            "--radius {}, --gate {gate} and --recall-within {} must be positive",
            args.radius,
            args.recall_within
        );
    }
    let Some(corpus) = args.corpus.as_deref() else {
        return run_laser_recording(&args, &params, gate);
    };
    let counted = Counted {
        radius_m: args.radius,
        min_returns: args.min_returns,
    };
    let ev = evaluate_laser(corpus, &params, counted, gate, args.tracks_out.as_deref())?;
    if args.json {
        return print_json(&ev);
    }
    println!(
        "laser tracking on {} ({} sessions), within {} m and reached by at least {} returns, gate {} m",
        ev.dir.display(),
        ev.sessions.len(),
        ev.radius_m,
        ev.min_returns,
        ev.gate_m
    );
    println!(
        "\n{:<16} {:>8} {:>8} {:>7} {:>7} {:>7} {:>6} {:>7} {:>9} {:>6} {:>8} {:>9} {:>9}",
        "",
        "scans",
        "objects",
        "unseen",
        "misses",
        "fp",
        "idsw",
        "tracks",
        "idsw/trk",
        "re-id",
        "MOTA",
        "pos RMSE",
        "spd RMSE"
    );
    let row = |name: &str, s: &LaserScores| {
        println!(
            "{:<16} {:>8} {:>8} {:>7} {:>7} {:>7} {:>6} {:>7} {:>9.3} {:>6} {:>8.3} {:>8.3}m {:>6.3}m/s",
            name,
            s.scans,
            s.objects,
            s.unseen,
            s.misses,
            s.false_positives,
            s.id_switches,
            s.true_tracks,
            s.id_switches_per_true_track,
            s.reentry_new_ids,
            s.mota,
            s.position_rmse_m,
            s.speed_rmse_mps
        )
    };
    for s in &ev.sessions {
        row(&s.session, &s.scores);
    }
    println!();
    for (k, s) in &ev.by_scenario {
        row(&format!("scenario {k}"), s);
    }
    row("all", &ev.overall);
    let skipped: u64 = ev.sessions.iter().map(|s| s.scores.skipped_scans).sum();
    if skipped > 0 {
        println!("\n{skipped} scan(s) skipped (see the laser stream's skip reasons)");
        return Ok(Outcome::Warnings(skipped as usize));
    }
    Ok(Outcome::Ok)
}

fn run_laser_recording(
    args: &LaserEvalArgs,
    params: &LaserParams,
    gate: f64,
) -> anyhow::Result<Outcome> {
    let (rec, truth) = (
        args.recording.as_deref().expect("clap: input group"),
        args.truth.as_deref().expect("clap: requires"),
    );
    let topics = Topics {
        laser: args.topic.clone(),
        odom: args.odom_topic.clone(),
        ..Topics::default()
    };
    let frame = match args.truth_frame {
        TruthFrameArg::Laser => TruthFrame::Laser,
        TruthFrameArg::Robot => TruthFrame::Robot,
        TruthFrameArg::Odom => TruthFrame::Odom,
    };
    let ev = evaluate_recording(rec, &topics, truth, frame, params, gate, args.recall_within)?;
    if args.json {
        return print_json(&ev);
    }
    let s = &ev.scores;
    println!(
        "laser tracking on {} against {} ({:?} frame)",
        rec.display(),
        truth.display(),
        frame
    );
    println!(
        "scans {}, truth positions {}, tracks per scan {:.3}",
        s.scans, s.objects, s.tracks_per_scan
    );
    println!(
        "CLEAR-MOT at {gate} m: MOTA {:.3}, MOTP {:.3} m, matched {}, misses {}, false positives {}, id switches {}",
        s.mota, s.motp_m, s.matched, s.misses, s.false_positives, s.id_switches
    );
    println!(
        "recall within {} m: {:.3}, median error {:.3} m",
        ev.recall_m, s.recall, s.median_error_m
    );
    let bands: Vec<String> = s
        .recall_by_range
        .iter()
        .filter(|b| b.objects > 0)
        .map(|b| {
            let to = if b.to_m.is_finite() {
                format!("{}", b.to_m)
            } else {
                String::new()
            };
            format!("{}–{to} m {:.3} ({})", b.from_m, b.recall, b.objects)
        })
        .collect();
    if !bands.is_empty() {
        println!("recall by distance (truth rows): {}", bands.join(", "));
    }
    let (st, wa) = (&s.recall_standing, &s.recall_walking);
    if st.objects + wa.objects > 0 {
        println!(
            "recall of people standing {:.3} ({}), walking {:.3} ({}){}",
            st.recall,
            st.objects,
            wa.recall,
            wa.objects,
            if ev.has_odometry {
                ""
            } else {
                " (speeds relative to the robot: the recording has no odometry)"
            }
        );
    }
    if s.unannotated_scans > 0 {
        println!(
            "scans with nobody annotated {}: {} of the false positives; MOTA with those left out {:.3} (not the benchmark's figure)",
            s.unannotated_scans, s.unannotated_false_positives, s.mota_annotated_scans
        );
    }
    if s.truth_without_scan > 0 {
        println!(
            "{} truth position(s) had no reported scan (counted as misses)",
            s.truth_without_scan
        );
    }
    if s.skipped_scans > 0 {
        println!(
            "{} scan(s) skipped (see the laser stream's skip reasons)",
            s.skipped_scans
        );
        return Ok(Outcome::Warnings(s.skipped_scans as usize));
    }
    Ok(Outcome::Ok)
}

#[cfg(test)]
mod tests {
    use super::super::{Cli, Command, GlobalArgs};
    use super::*;
    use clap::Parser;

    #[test]
    fn parses_evaluate_laser() {
        let cli = Cli::try_parse_from([
            "engage", "evaluate", "laser", "--corpus", "/tmp/c", "--json", "--radius", "3",
        ])
        .unwrap();
        assert_eq!(
            cli,
            Cli {
                global: GlobalArgs {
                    verbose: 0,
                    quiet: false,
                    skip_crc: false,
                    leg_model: None,
                },
                command: Command::Evaluate(EvaluateArgs {
                    stage: EvaluateStage::Laser(LaserEvalArgs {
                        corpus: Some("/tmp/c".into()),
                        recording: None,
                        truth: None,
                        truth_frame: TruthFrameArg::Laser,
                        topic: "/scan".into(),
                        odom_topic: "/odom".into(),
                        recall_within: 0.5,
                        json: true,
                        params: None,
                        radius: 3.0,
                        min_returns: 2,
                        gate: None,
                        tracks_out: None,
                    })
                }),
            }
        );
        assert!(Cli::try_parse_from(["engage", "evaluate", "laser"]).is_err());
        // a recording needs its truth, and not a corpus as well
        for bad in [
            &["--recording", "a.bag"][..],
            &["--recording", "a.bag", "--truth", "t.csv", "--corpus", "c"][..],
        ] {
            let mut a = vec!["engage", "evaluate", "laser"];
            a.extend(bad);
            assert!(Cli::try_parse_from(a).is_err(), "{bad:?}");
        }
        let ok = Cli::try_parse_from([
            "engage",
            "evaluate",
            "laser",
            "--recording",
            "a.bag",
            "--truth",
            "t.csv",
        ]);
        assert!(ok.is_ok());
    }
}

//! `engage laser FILE...`: the pedestrians the laser extractor tracks, per scan and person,
//! as CSV or JSON, for checking the tracker on one's own scans: a recording's laser topic
//! (MCAP or ROS 1 bag, with its mount from `/tf_static` or `/tf` and its odometry from `/odom`
//! or `/tf`) or a CARMEN log
//! (`ROBOTLASER`, `RAWLASER`, `FLASER`/`RLASER` and `ODOM` lines).

use std::collections::BTreeSet;
use std::io::Read as _;
use std::path::{Path, PathBuf};

use anyhow::Context as _;
use clap::Args;
use engage::frames::SensorStream;
use engage::recording::carmen::{looks_like_carmen, read_carmen};
use engage::recording::msgs::RosMessage;
use engage::recording::{Recording, Topics};
use engage::sensors::laser::{track_scans, LaserExtractor, LaserParams, PERSON_COLUMNS};
use engage::sensors::Extractor as _;

use super::{finish_files, params_from_toml, warn_skipped, Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct LaserArgs {
    /// Recordings (.mcap, ROS 1 .bag) or CARMEN logs, told apart by their content. Output: one
    /// row per scan and pedestrian with the catalogue's laser features (robot frame, metres,
    /// m/s, m/s²) and the bearing in degrees (counter-clockwise from ahead).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Print JSON instead of CSV.
    #[arg(long)]
    pub json: bool,
    /// Laser topic of recordings.
    #[arg(long, default_value = "/scan")]
    pub topic: String,
    /// Odometry topic of recordings (absent: the odom → base_link transforms of /tf, whatever the base is called, when there are any, else the motion matched from the scans themselves; `scan_odometry = false` in --params: a robot standing still).
    #[arg(long, default_value = "/odom")]
    pub odom_topic: String,
    /// Static transforms of recordings (the laser's mount on the robot).
    #[arg(long, default_value = "/tf_static")]
    pub tf_topic: String,
    /// The laser message of CARMEN logs (default: the first laser message of the file).
    #[arg(long)]
    pub carmen_laser: Option<String>,
    /// Laser tracking parameters (TOML, the fields of `[laser]`; corpus-schema/laser.md).
    #[arg(long)]
    pub params: Option<PathBuf>,
}

/// The first bytes of `path`, to tell its format.
fn head(path: &Path) -> anyhow::Result<Vec<u8>> {
    let mut head = vec![0u8; 4096];
    let mut f = std::fs::File::open(path).with_context(|| format!("reading {}", path.display()))?;
    let n = f
        .read(&mut head)
        .with_context(|| format!("reading {}", path.display()))?;
    head.truncate(n);
    Ok(head)
}

/// Tracks the pedestrians of one file; also names its format.
fn track(
    path: &Path,
    args: &LaserArgs,
    params: &LaserParams,
) -> anyhow::Result<(SensorStream, String)> {
    let head = head(path)?;
    if head.starts_with(b"\x89MCAP") || head.starts_with(b"#ROSBAG V2.0") {
        let topics = Topics {
            laser: args.topic.clone(),
            odom: args.odom_topic.clone(),
            tf_static: args.tf_topic.clone(),
            ..Topics::default()
        };
        let rec = Recording::open(path, &topics)?;
        // an absent default topic may have been found by its message type
        let topics = rec.topics().clone();
        if !rec.has_topic(&topics.laser) {
            return Err(rec
                .missing(
                    &topics.laser,
                    <engage::recording::msgs::LaserScan as RosMessage>::SCHEMA_NAME,
                )
                .into());
        }
        let extractor = LaserExtractor {
            params: params.clone(),
        };
        let mut streams = extractor
            .extract(&rec)
            .with_context(|| format!("tracking {}", path.display()))?;
        let format = if head.starts_with(b"\x89MCAP") {
            "mcap"
        } else {
            "bag"
        };
        Ok((streams.remove(0), format.into()))
    } else if looks_like_carmen(&head) {
        let log = read_carmen(path, args.carmen_laser.as_deref())?;
        let stream = track_scans(&log.scans, log.mount.as_ref(), &log.odom, params)
            .with_context(|| format!("tracking {}", path.display()))?;
        Ok((stream, format!("carmen {}", log.laser)))
    } else {
        anyhow::bail!(
            "{}: neither a recording (MCAP, ROS 1 bag) nor a CARMEN log",
            path.display()
        )
    }
}

fn seconds(t: i64) -> f64 {
    t as f64 / 1e9
}

fn header() -> String {
    let mut h = vec!["file", "time_s", "nb_pedestrians"];
    h.extend(PERSON_COLUMNS);
    h.push("bearing_deg");
    h.join(",")
}

/// Rows of one stream: (time, nb_pedestrians, values..., bearing in degrees).
fn rows(stream: &SensorStream) -> Vec<(i64, usize, Vec<f64>, f64)> {
    stream
        .samples
        .iter()
        .flat_map(|s| {
            s.people.iter().map(move |p| {
                (
                    s.time_nanos,
                    s.people.len(),
                    p.values.clone(),
                    p.bearing_rad.map_or(f64::NAN, f64::to_degrees),
                )
            })
        })
        .collect()
}

fn distinct_ids(stream: &SensorStream) -> usize {
    let ids: BTreeSet<i64> = stream
        .samples
        .iter()
        .flat_map(|s| s.people.iter().map(|p| p.id))
        .collect();
    ids.len()
}

fn json_file(path: &Path, format: &str, stream: &SensorStream) -> serde_json::Value {
    let rows: Vec<serde_json::Value> = rows(stream)
        .into_iter()
        .map(|(t, n, values, bearing)| {
            let mut m = serde_json::Map::new();
            m.insert("time_s".into(), seconds(t).into());
            m.insert("nb_pedestrians".into(), n.into());
            for (name, v) in PERSON_COLUMNS.iter().zip(values) {
                m.insert(name.to_string(), v.into());
            }
            m.insert("bearing_deg".into(), bearing.into());
            m.into()
        })
        .collect();
    serde_json::json!({
        "file": path,
        "format": format,
        "scans": stream.samples.len() + stream.skipped.len(),
        "pedestrians": distinct_ids(stream),
        "skipped": stream.skipped.iter().map(|s| serde_json::json!({
            "time_s": seconds(s.time_nanos), "reason": s.reason,
        })).collect::<Vec<_>>(),
        "rows": rows,
    })
}

pub fn run(ctx: &Context, args: LaserArgs) -> anyhow::Result<Outcome> {
    let params: LaserParams = params_from_toml(args.params.as_deref(), "laser parameters")?;
    let pb = ctx.progress(args.files.len() as u64, "laser");
    let (mut failed, mut scans, mut people, mut skipped) = (0, 0, 0, 0);
    let mut json = Vec::new();
    if !args.json {
        println!("{}", header());
    }
    for path in &args.files {
        pb.inc(1);
        let (stream, format) = match track(path, &args, &params) {
            Ok(s) => s,
            Err(e) => {
                pb.suspend(|| eprintln!("error: {}", super::one_line(&e)));
                failed += 1;
                continue;
            }
        };
        let lines: Vec<String> = stream
            .skipped
            .iter()
            .map(|s| {
                format!(
                    "time_s {:.6}: scan skipped: {}",
                    seconds(s.time_nanos),
                    s.reason
                )
            })
            .collect();
        warn_skipped(&pb, path, &lines, "scans");
        scans += stream.samples.len() + stream.skipped.len();
        people += distinct_ids(&stream);
        skipped += stream.skipped.len();
        if args.json {
            json.push(json_file(path, &format, &stream));
        } else {
            let name = path.display().to_string().replace(',', "_");
            let mut text = String::new();
            for (t, n, values, bearing) in rows(&stream) {
                text.push_str(&format!("{name},{:.6},{n}", seconds(t)));
                for v in values {
                    text.push_str(&format!(",{v}"));
                }
                text.push_str(&format!(",{bearing}\n"));
            }
            pb.suspend(|| print!("{text}"));
        }
    }
    pb.finish_and_clear();
    finish_files(
        ctx,
        args.json.then_some(&json[..]),
        args.files.len(),
        failed,
        &format!(
            "laser: {} file(s), {scans} scans, {people} pedestrian ids, {skipped} scans skipped",
            args.files.len() - failed
        ),
    )?;
    Ok(Outcome::from_warnings(failed + skipped))
}

#[derive(Debug, Args, PartialEq)]
pub struct TrainLegsArgs {
    /// Directory of labelled bags: positive_*_extracted.bag (/training_scan and
    /// /leg_cluster_positions) and negative_*.bag (every cluster a non-leg). The last positive
    /// bag by name and the last 30 % of each negative topic's scans are held out.
    #[arg(long)]
    pub data: PathBuf,
    /// Where to write the model (JSON; engage ships src/sensors/laser/leg_forest.json).
    #[arg(long)]
    pub out: PathBuf,
    /// Number of trees.
    #[arg(long, default_value_t = 30)]
    pub trees: usize,
    /// Deepest tree level.
    #[arg(long, default_value_t = 10)]
    pub depth: usize,
    /// Negatives per positive in each tree's bootstrap (0: all of them, the classes' natural
    /// proportion of about 25 non-legs per leg, which gives a detector that finds few legs).
    #[arg(long, default_value_t = 1)]
    pub neg_per_pos: usize,
    /// Smallest leaf.
    #[arg(long, default_value_t = 3)]
    pub min_leaf: usize,
    /// Random seed (bootstrap samples and features tried per split).
    #[arg(long, default_value_t = 7)]
    pub seed: u64,
    /// Copies of every cluster seen farther away, up to 8 m: those of the held-out clusters
    /// beyond 5 m are scored apart (0: none).
    #[arg(long, default_value_t = engage::sensors::laser::train::FARTHER_COPIES)]
    pub farther_copies: usize,
    /// Train on the copies too (a detector for legs beyond 5 m, with more false alarms there).
    #[arg(long)]
    pub train_on_copies: bool,
    /// Also read what stands around each cluster (depth steps beside it, the nearest other
    /// cluster, clusters within 1 m): more precise on the labelled bags, but it misses people
    /// who walk in groups (corpus-schema/laser.md, "Context features"). Run the model with
    /// `engage --leg-model FILE`.
    #[arg(long)]
    pub context: bool,
    /// Train on every n-th beam of the labelled scans: a detector for a scanner n times
    /// coarser than their 0.35° (2: 0.70°, 3: 1.05°), run with `engage --leg-model FILE`. The
    /// shipped detector, trained at 0.35°, finds fewer people on coarser scans
    /// (corpus-schema/laser.md, "Coarser scanners").
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=8))]
    pub every_nth_beam: u32,
    /// Also write every labelled cluster (its label, hold-out flag, features and the new
    /// model's score) to this CSV, to score other classifiers on the same split
    /// (`benches/legs_sklearn.py`).
    #[arg(long)]
    pub features_out: Option<PathBuf>,
}

/// `engage train-legs`: trains the leg detector, prints the held-out precision and recall,
/// writes the model.
pub fn run_train_legs(ctx: &Context, args: TrainLegsArgs) -> anyhow::Result<Outcome> {
    use engage::sensors::laser::forest::ForestParams;
    use engage::sensors::laser::train::{read_samples_counted, train};
    let pb = ctx.progress(2, "train-legs");
    let (samples, ref_inc, held, labelled) = read_samples_counted(
        &args.data,
        args.farther_copies,
        args.every_nth_beam as usize,
    )
    .with_context(|| format!("reading {}", args.data.display()))?;
    pb.inc(1);
    pb.suspend(|| {
        eprintln!(
            "{} of {} labelled leg positions matched a cluster",
            labelled.0, labelled.1
        )
    });
    let fp = ForestParams {
        trees: args.trees,
        max_depth: args.depth,
        min_leaf: args.min_leaf,
        neg_per_pos: args.neg_per_pos,
        seed: args.seed,
        ..ForestParams::default()
    };
    let (forest, report) = train(
        &samples,
        ref_inc,
        &held,
        &fp,
        (args.train_on_copies, args.context),
    );
    pb.finish_and_clear();
    engage::fsio::write_bytes_atomic(&args.out, serde_json::to_string(&forest)?.as_bytes())
        .with_context(|| format!("writing {}", args.out.display()))?;
    if let Some(path) = &args.features_out {
        let csv = engage::sensors::laser::train::features_csv(&samples, &forest);
        engage::fsio::write_bytes_atomic(path, csv.as_bytes())
            .with_context(|| format!("writing {}", path.display()))?;
    }
    println!(
        "leg detector: trained on {} legs, {} non-legs; held out {} ({} legs) and {} non-legs: precision {:.4}, recall {:.4}; held-out clusters and their copies beyond 5 m: precision {:.4}, recall {:.4}; held-out non-legs called legs {:.4} (with as many held-out legs as non-legs the precision would be {:.4})",
        report.train_positives,
        report.train_negatives,
        report.heldout_bag,
        report.heldout_positives,
        report.heldout_negatives,
        report.precision,
        report.recall,
        report.far_precision,
        report.far_recall,
        report.false_positive_rate,
        report.precision_at_equal_prevalence
    );
    Ok(Outcome::Ok)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::{Cli, Command};
    use clap::Parser;

    #[test]
    fn parses_files_and_options() {
        let cli = Cli::try_parse_from([
            "engage",
            "laser",
            "a.bag",
            "b.log",
            "--json",
            "--topic",
            "/base_scan",
            "--carmen-laser",
            "FLASER",
        ])
        .unwrap();
        assert_eq!(
            cli.command,
            Command::Laser(LaserArgs {
                files: vec!["a.bag".into(), "b.log".into()],
                json: true,
                topic: "/base_scan".into(),
                odom_topic: "/odom".into(),
                tf_topic: "/tf_static".into(),
                carmen_laser: Some("FLASER".into()),
                params: None,
            })
        );
        assert!(Cli::try_parse_from(["engage", "laser"]).is_err());
    }

    #[test]
    fn csv_header_names_the_catalogue_columns() {
        assert_eq!(
            header(),
            "file,time_s,nb_pedestrians,cible_id,cible_x,cible_y,cible_dx,cible_dy,cible_ddx,cible_ddy,cible_dist,feet_seen,bearing_deg"
        );
    }
}

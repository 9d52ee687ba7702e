//! `engage detect`: replays recordings frame by frame through the extractors, the
//! synchroniser and a trained model, as a robot would online; prints the `will_interact`
//! onsets, each interaction's lead before its first touch, false alarms, and the per-frame
//! latency; optionally writes an annotated MCAP and the per-frame predictions.

use std::path::PathBuf;

use clap::Args;
use engage::detect::smooth::Smoothing;
use engage::detect::{detect, DetectOptions, DetectReport};
use engage::learn::model::TrainedModel;

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct DetectArgs {
    /// Model file written by `engage train` (it must know will_interact).
    #[arg(long)]
    pub model: PathBuf,
    /// Recording(s) (.mcap or ROS 1 .bag), each replayed on its own.
    #[arg(long, required = true, num_args = 1.., value_delimiter = ',')]
    pub recording: Vec<PathBuf>,
    /// Annotated MCAP to write: the input's channels plus /engage/pedestrians,
    /// /engage/features, /engage/scores and /engage/prediction (one recording only).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Per-frame predictions (.parquet or .csv; one recording only).
    #[arg(long)]
    pub predictions: Option<PathBuf>,
    /// Smoothing of the per-frame decisions: consecutive:K, k-of-n:K:N or hysteresis:ON:OFF.
    #[arg(long, default_value = "consecutive:5")]
    pub smoothing: Smoothing,
    /// Consecutive frames of the anticipation rule of `engage reproduce` (leads, false alarms).
    #[arg(long, default_value_t = 5)]
    pub k: usize,
    /// An onset announces a touch when at most this many seconds before it.
    #[arg(long, default_value_t = 30.0)]
    pub max_lead_s: f64,
    /// Experimenter notes (CSV); default notes/<session>.csv beside the recordings
    /// directory, else the notes the recording carries.
    #[arg(long)]
    pub notes: Option<PathBuf>,
    /// Extraction settings (TOML), as for `engage extract`.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Replay at this many times the recording's speed (1: as the robot received it), each
    /// camera image searched as soon as it can be, and report how far the decisions trail
    /// the frames' times; default: as fast as the machine allows.
    #[arg(long, value_parser = positive_pace)]
    pub pace: Option<f64>,
    /// Print the reports as JSON.
    #[arg(long)]
    pub json: bool,
}

fn positive_pace(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(format!("expected a positive speed factor, got {s:?}")),
    }
}

pub fn run(ctx: &Context, args: DetectArgs) -> anyhow::Result<Outcome> {
    if args.recording.len() > 1 && (args.out.is_some() || args.predictions.is_some()) {
        anyhow::bail!("--out and --predictions take one --recording");
    }
    let model = TrainedModel::read(&args.model)?;
    let opts = DetectOptions {
        extract: super::extract::load_config(args.config.as_ref())?,
        smoothing: args.smoothing,
        k: args.k,
        labels: Default::default(),
        notes: args.notes.clone(),
        out: args.out.clone(),
        predictions: args.predictions.clone(),
        max_lead_s: args.max_lead_s,
        pace: args.pace,
    };
    let pb = ctx.progress(args.recording.len() as u64, "detect");
    let mut reports = Vec::new();
    for r in &args.recording {
        pb.set_message(r.display().to_string());
        reports.push(detect(r, &model, &opts)?);
        pb.inc(1);
    }
    pb.finish_and_clear();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&reports)?);
    } else {
        reports.iter().for_each(print_report);
        if reports.len() > 1 {
            print_pooled(&reports);
        }
    }
    Ok(Outcome::Ok)
}

fn secs(t: i64, r: &DetectReport) -> f64 {
    (t - r.first_frame_nanos) as f64 / 1e9
}

fn print_report(r: &DetectReport) {
    println!(
        "{}: {} frames ({:.0} s) in {:.2} s ({:.0}x real time; decisions {:.2} s), latency from a frame's being final to its decision median {:.3} ms, p99 {:.3} ms (the decision alone median {:.3} ms)",
        r.session, r.frames, r.duration_s, r.wall_seconds, r.realtime_factor, r.decide_seconds,
        r.latency.median_ms, r.latency.p99_ms, r.compute.median_ms
    );
    if let Some(b) = &r.behind {
        println!(
            "  paced: decisions trail the frame's time by median {:.1} ms, p99 {:.1} ms",
            b.median_ms, b.p99_ms
        );
    }
    let onsets: Vec<String> = r
        .onsets_nanos
        .iter()
        .map(|&t| format!("{:.2}", secs(t, r)))
        .collect();
    println!(
        "  will_interact onsets (s): {}",
        if onsets.is_empty() {
            "none".into()
        } else {
            onsets.join(" ")
        }
    );
    for l in &r.touch_leads {
        match l.lead_s {
            Some(s) => println!(
                "  first touch at {:.2} s: announced {s:.2} s before",
                secs(l.first_touch_nanos, r)
            ),
            None => println!(
                "  first touch at {:.2} s: not announced",
                secs(l.first_touch_nanos, r)
            ),
        }
    }
    if let Some(e) = &r.evaluation {
        let a = &e.anticipation;
        let opt = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{x:.2}"));
        println!(
            "  labelled (notes: {}): {} interactions, {} detected ({} consecutive frames in the approach), median lead {} s; {} false alarms in {:.3} h of someone_around ({} / h)",
            e.notes, a.interactions.len(), a.detected, a.k, opt(a.median_lead_s), a.false_alarms,
            a.someone_around_hours, opt(a.false_alarms_per_hour)
        );
    }
    if let Some(p) = &r.annotated {
        println!("  annotated recording: {}", p.display());
    }
}

fn print_pooled(rs: &[DetectReport]) {
    let ev: Vec<_> = rs.iter().filter_map(|r| r.evaluation.as_ref()).collect();
    let interactions: usize = ev.iter().map(|e| e.anticipation.interactions.len()).sum();
    let detected: usize = ev.iter().map(|e| e.anticipation.detected).sum();
    let alarms: usize = ev.iter().map(|e| e.anticipation.false_alarms).sum();
    let hours: f64 = ev.iter().map(|e| e.anticipation.someone_around_hours).sum();
    let mut leads: Vec<f64> = ev
        .iter()
        .flat_map(|e| e.anticipation.interactions.iter().filter_map(|i| i.lead_s))
        .collect();
    leads.sort_by(f64::total_cmp);
    let frames: usize = rs.iter().map(|r| r.frames).sum();
    let dur: f64 = rs.iter().map(|r| r.duration_s).sum();
    let wall: f64 = rs.iter().map(|r| r.wall_seconds).sum();
    println!(
        "all {} recordings: {frames} frames ({:.0} s) in {wall:.1} s ({:.0}x real time)",
        rs.len(),
        dur,
        dur / wall.max(1e-9)
    );
    if !ev.is_empty() {
        let n = leads.len();
        let median = match n {
            0 => "-".to_string(),
            _ if n % 2 == 1 => format!("{:.2}", leads[n / 2]),
            _ => format!("{:.2}", (leads[n / 2 - 1] + leads[n / 2]) / 2.0),
        };
        println!(
            "  {detected} of {interactions} interactions detected before the first touch (median lead {median} s); {alarms} false alarms in {hours:.3} h of someone_around ({:.1} / h)",
            if hours > 0.0 { alarms as f64 / hours } else { 0.0 }
        );
    }
}

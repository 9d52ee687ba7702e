//! `engage body FILE...`: the body-pose features (segment centres and rotations, torques,
//! skeleton distance) of Kinect v1 skeletons, per frame and body, as CSV or JSON, for
//! checking the body extractor on one's own skeletons: a skeleton CSV file
//! (`corpus-schema/body.md`) or a recording's skeleton topic (MCAP or ROS 1 bag).

use std::io::Read as _;
use std::path::{Path, PathBuf};

use anyhow::Context as _;
use clap::Args;
use engage::recording::msgs::Skeletons;
use engage::recording::{Recording, Stamped, Topics};
use engage::sensors::body::{
    read_skeleton_csv, BodyExtractor, BodyFeatures, BodyParams, Segment, POSE_COLUMNS,
};

use super::{finish_files, warn_skipped, Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct BodyArgs {
    /// Skeleton CSV files (one row per body per frame: time_s, body, <Joint>_x/_y/_z, optional
    /// <Joint>_state; corpus-schema/body.md) or recordings (.mcap, ROS 1 .bag), told apart by
    /// their content. Output: per frame and body, the catalogue's features in its units
    /// (metres; rot and torques in radians, wrapped to (-π, π]), segments_inferred as a bit
    /// mask (stance 1, hip 2, torso 4, shoulder 8) and by name.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Print JSON instead of CSV.
    #[arg(long)]
    pub json: bool,
    /// Skeleton topic of recordings.
    #[arg(long, default_value = "/kinect/skeletons")]
    pub topic: String,
    /// Pool a combined stance over this many milliseconds either side (0: each frame alone).
    #[arg(long)]
    pub smoothing_ms: Option<f64>,
    /// The stance from the ankles as reported (else the feet), without combining estimates
    /// when the ankles are not tracked.
    #[arg(long)]
    pub raw_stance: bool,
}

/// Whether `path` starts like an MCAP file or a ROS 1 bag.
fn is_recording(path: &Path) -> anyhow::Result<bool> {
    let mut head = [0u8; 13];
    let mut f = std::fs::File::open(path).with_context(|| format!("reading {}", path.display()))?;
    let n = f
        .read(&mut head)
        .with_context(|| format!("reading {}", path.display()))?;
    let head = &head[..n];
    Ok(head.starts_with(b"\x89MCAP") || head.starts_with(b"#ROSBAG V2.0"))
}

/// The skeleton frames of a CSV file or a recording, on one clock, in time order.
fn read_frames(path: &Path, topic: &str) -> anyhow::Result<Vec<Stamped<Skeletons>>> {
    if !is_recording(path)? {
        return Ok(read_skeleton_csv(path)?);
    }
    let topics = Topics {
        skeletons: topic.to_string(),
        ..Topics::default()
    };
    let rec = Recording::open(path, &topics)?;
    rec.read::<Skeletons>(topic, |m| m.header.stamp_nanos)?
        .with_context(|| format!("{}: no channel {topic}", path.display()))
}

/// Names of the segments in a `segments_inferred` mask.
fn inferred_names(mask: u32) -> Vec<&'static str> {
    Segment::ALL
        .iter()
        .enumerate()
        .filter(|(i, _)| mask & (1 << i) != 0)
        .map(|(_, s)| s.prefix().trim_end_matches("Pose"))
        .collect()
}

/// One output row.
struct Row {
    time_nanos: i64,
    body: u32,
    nb_skeletons: usize,
    features: BodyFeatures,
}

/// A skipped body.
struct Skipped {
    time_nanos: i64,
    body: u32,
    reason: String,
}

/// The features of every reported body of `frames`, and the skipped ones.
fn features(extractor: &BodyExtractor, frames: &[Stamped<Skeletons>]) -> (Vec<Row>, Vec<Skipped>) {
    let mut rows = Vec::new();
    let mut skipped = Vec::new();
    for (f, feats) in frames.iter().zip(extractor.frame_features(frames)) {
        let nb = feats.iter().filter(|x| matches!(x, Some(Ok(_)))).count();
        for (b, x) in f.msg.bodies.iter().zip(feats) {
            match x {
                None => {}
                Some(Ok(features)) => rows.push(Row {
                    time_nanos: f.time_nanos,
                    body: b.tracking_id,
                    nb_skeletons: nb,
                    features,
                }),
                Some(Err(e)) => skipped.push(Skipped {
                    time_nanos: f.time_nanos,
                    body: b.tracking_id,
                    reason: e.to_string(),
                }),
            }
        }
    }
    (rows, skipped)
}

fn seconds(t: i64) -> f64 {
    t as f64 / 1e9
}

fn csv_header() -> String {
    let mut h = vec!["file", "time_s", "body", "nb_skeletons"];
    h.extend(POSE_COLUMNS);
    h.extend(["joints_inferred", "segments_inferred", "inferred_segments"]);
    h.join(",")
}

fn csv_rows(name: &str, rows: &[Row]) -> String {
    let mut text = String::new();
    for r in rows {
        let mask = r.features.segments_inferred();
        text.push_str(&format!(
            "{name},{:.6},{},{}",
            seconds(r.time_nanos),
            r.body,
            r.nb_skeletons
        ));
        for v in r.features.pose_values() {
            text.push_str(&format!(",{v:.6}"));
        }
        text.push_str(&format!(
            ",{},{mask},{}\n",
            r.features.joints_inferred,
            inferred_names(mask).join("+")
        ));
    }
    text
}

fn json_file(path: &Path, frames: usize, rows: &[Row], skipped: &[Skipped]) -> serde_json::Value {
    let rows: Vec<serde_json::Value> = rows
        .iter()
        .map(|r| {
            let mut m = serde_json::Map::new();
            m.insert("time_s".into(), seconds(r.time_nanos).into());
            m.insert("body".into(), r.body.into());
            m.insert("nb_skeletons".into(), r.nb_skeletons.into());
            for (name, v) in POSE_COLUMNS.iter().zip(r.features.pose_values()) {
                m.insert(name.to_string(), v.into());
            }
            let mask = r.features.segments_inferred();
            m.insert("joints_inferred".into(), r.features.joints_inferred.into());
            m.insert("segments_inferred".into(), mask.into());
            m.insert("inferred_segments".into(), inferred_names(mask).into());
            m.into()
        })
        .collect();
    serde_json::json!({
        "file": path,
        "frames": frames,
        "bodies": rows.len(),
        "skipped": skipped.iter().map(|s| serde_json::json!({
            "time_s": seconds(s.time_nanos), "body": s.body, "reason": s.reason,
        })).collect::<Vec<_>>(),
        "rows": rows,
    })
}

pub fn run(ctx: &Context, args: BodyArgs) -> anyhow::Result<Outcome> {
    let mut params = BodyParams::default();
    if let Some(ms) = args.smoothing_ms {
        params.stance.smoothing_ms = ms;
    }
    params.stance.combine = !args.raw_stance;
    let extractor = BodyExtractor::new(params)?;
    let pb = ctx.progress(args.files.len() as u64, "body");
    let (mut failed, mut total_frames, mut total_bodies, mut total_skipped) = (0, 0, 0, 0);
    let mut json = Vec::new();
    if !args.json {
        println!("{}", csv_header());
    }
    for path in &args.files {
        pb.inc(1);
        let frames = match read_frames(path, &args.topic) {
            Ok(f) => f,
            Err(e) => {
                pb.suspend(|| eprintln!("error: {}", super::one_line(&e)));
                failed += 1;
                continue;
            }
        };
        let (rows, skipped) = features(&extractor, &frames);
        let lines: Vec<String> = skipped
            .iter()
            .map(|s| {
                format!(
                    "time_s {:.6}: skeleton {} skipped: {}",
                    seconds(s.time_nanos),
                    s.body,
                    s.reason
                )
            })
            .collect();
        warn_skipped(&pb, path, &lines, "skeletons");
        total_frames += frames.len();
        total_bodies += rows.len();
        total_skipped += skipped.len();
        if args.json {
            json.push(json_file(path, frames.len(), &rows, &skipped));
        } else {
            let name = path.display().to_string().replace(',', "_");
            let text = csv_rows(&name, &rows);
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
            "body: {} file(s), {total_frames} frames, {total_bodies} bodies, {total_skipped} skipped",
            args.files.len() - failed
        ),
    )?;
    Ok(Outcome::from_warnings(failed + total_skipped))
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
            "body",
            "a.csv",
            "b.mcap",
            "--json",
            "--smoothing-ms",
            "0",
            "--raw-stance",
        ])
        .unwrap();
        assert_eq!(
            cli.command,
            Command::Body(BodyArgs {
                files: vec!["a.csv".into(), "b.mcap".into()],
                json: true,
                topic: "/kinect/skeletons".into(),
                smoothing_ms: Some(0.0),
                raw_stance: true,
            })
        );
        assert!(Cli::try_parse_from(["engage", "body"]).is_err());
    }

    #[test]
    fn inferred_segments_are_named_from_the_mask() {
        assert_eq!(inferred_names(0), Vec::<&str>::new());
        assert_eq!(inferred_names(1 | 8), ["stance", "shoulder"]);
        assert_eq!(inferred_names(2 | 4), ["hip", "torso"]);
    }
}

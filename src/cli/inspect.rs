//! `engage inspect RECORDING.mcap`: channels, message counts, time span, rates, and which
//! sensors the extractors will find.

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;
use engage::recording::{Recording, Topics};

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct InspectArgs {
    /// The recording to inspect.
    pub recording: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(_ctx: &Context, args: InspectArgs) -> anyhow::Result<Outcome> {
    let rec = Recording::open(&args.recording, &Topics::default())?;
    let topics = rec.topics().clone();
    let channels = rec
        .channels()
        .with_context(|| format!("reading {}", args.recording.display()))?;
    let sensors = [
        ("laser (pedestrians)", &topics.laser),
        ("kinect skeletons (body)", &topics.skeletons),
        ("kinect rgb (faces)", &topics.rgb),
        ("kinect rgb compressed (faces)", &topics.rgb_compressed),
        ("kinect audio (speech, direction)", &topics.audio),
        ("kinect sound source report", &topics.sound_source),
        ("tablet touches (labels)", &topics.touches),
        ("sensor poses", &topics.tf_static),
        ("transforms (odom → base_link)", &topics.tf),
        ("odometry", &topics.odom),
    ];
    if args.json {
        let v = serde_json::json!({
            "path": args.recording,
            "session": {
                "id": rec.session.session_id,
                "scenario": rec.session.scenario,
                "participants": rec.session.participants,
                "kinect_clock_offset_nanos": rec.session.kinect_clock_offset_nanos,
            },
            "has_notes": rec.notes().is_some(),
            "channels": channels.iter().map(|c| serde_json::json!({
                "topic": c.topic, "schema": c.schema_name, "schema_encoding": c.schema_encoding,
                "message_encoding": c.message_encoding, "messages": c.message_count,
                "first_s": c.first_nanos as f64 / 1e9, "last_s": c.last_nanos as f64 / 1e9, "rate_hz": c.rate_hz(),
            })).collect::<Vec<_>>(),
            "sensors": sensors.iter().map(|(n, t)| serde_json::json!({"sensor": n, "topic": t, "present": rec.has_topic(t)})).collect::<Vec<_>>(),
            "found_by_type": rec.found_topics().iter().map(|f| serde_json::json!({"role": f.role, "default": f.default, "topic": f.found})).collect::<Vec<_>>(),
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(Outcome::Ok);
    }
    println!("{}", args.recording.display());
    if !rec.session.session_id.is_empty() {
        println!(
            "session {} (scenario {}), participants: {}",
            rec.session.session_id,
            rec.session.scenario,
            rec.session.participants.join(", ")
        );
    }
    let first = channels.iter().map(|c| c.first_nanos).min().unwrap_or(0);
    let last = channels.iter().map(|c| c.last_nanos).max().unwrap_or(0);
    println!(
        "span {:.3} s .. {:.3} s ({:.1} s)",
        first as f64 / 1e9,
        last as f64 / 1e9,
        (last - first) as f64 / 1e9
    );
    println!(
        "\n{:<28} {:<40} {:>9} {:>9}",
        "topic", "schema", "messages", "rate Hz"
    );
    for c in &channels {
        println!(
            "{:<28} {:<40} {:>9} {:>9.2}",
            c.topic,
            c.schema_name,
            c.message_count,
            c.rate_hz()
        );
    }
    println!("\nsensors the extractors will find:");
    for (name, topic) in sensors {
        let found = rec
            .found_topics()
            .iter()
            .find(|f| &f.found == topic)
            .map_or(String::new(), |f| {
                format!(" (the one channel of its type; default {})", f.default)
            });
        println!(
            "  [{}] {:<34} {}{found}",
            if rec.has_topic(topic) { "x" } else { " " },
            name,
            topic
        );
    }
    println!(
        "  [{}] experimenter notes",
        if rec.notes().is_some() { "x" } else { " " }
    );
    Ok(Outcome::Ok)
}

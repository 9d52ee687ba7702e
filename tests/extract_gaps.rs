//! Recordings as they come off a robot: a camera that stops for 10 s, a sensor that starts
//! late, messages out of log-time order across chunks. Extraction gives every frame of the
//! session, neutral values where a sensor has nothing to say, and no error; what the other
//! sensors give is unchanged.

use std::path::{Path, PathBuf};
mod common;
use common::engage;

use engage::recording::{Recording, RecordingWriter, Topics, WriterOptions};
use engage::table::{Column, Table};

fn run_ok(args: &[&str]) {
    let out = engage(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "engage {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The first session of the CI world, with RGB: faces and skeletons come and go in it.
fn session(dir: &Path) -> PathBuf {
    let c = dir.join("c");
    run_ok(&[
        "-q",
        "simulate",
        "--config",
        "experiments/sim/ci.toml",
        "--rgb",
        "--minutes",
        "1",
        "--sessions",
        "1",
        "--out",
        c.to_str().unwrap(),
    ]);
    c.join("recordings").join("S01.mcap")
}

struct Copied {
    topic: String,
    log_time: u64,
    publish_time: u64,
    channel: std::sync::Arc<mcap::Channel<'static>>,
    data: Vec<u8>,
}

/// The messages of `src` in file order.
fn messages(src: &Path) -> Vec<Copied> {
    let bytes = std::fs::read(src).unwrap();
    mcap::MessageStream::new(&bytes)
        .unwrap()
        .map(|m| {
            let m = m.unwrap();
            let channel = std::sync::Arc::new(mcap::Channel {
                id: m.channel.id,
                topic: m.channel.topic.clone(),
                schema: m.channel.schema.as_ref().map(|s| {
                    std::sync::Arc::new(mcap::Schema {
                        id: s.id,
                        name: s.name.clone(),
                        encoding: s.encoding.clone(),
                        data: std::borrow::Cow::Owned(s.data.to_vec()),
                    })
                }),
                message_encoding: m.channel.message_encoding.clone(),
                metadata: m.channel.metadata.clone(),
            });
            Copied {
                topic: m.channel.topic.clone(),
                log_time: m.log_time,
                publish_time: m.publish_time,
                channel,
                data: m.data.to_vec(),
            }
        })
        .collect()
}

/// Writes `msgs` (in the order given) to `dst` with `src`'s session and notes, in chunks of
/// `chunk_size` bytes.
fn rewrite(src: &Path, dst: &Path, msgs: &[&Copied], chunk_size: u64) {
    let rec = Recording::open(src, &Topics::default()).unwrap();
    let mut w = RecordingWriter::create(
        dst,
        &WriterOptions {
            chunk_size,
            ..WriterOptions::default()
        },
    )
    .unwrap();
    w.write_session(&rec.session).unwrap();
    if let Some(notes) = rec.notes() {
        w.write_notes(&notes.unwrap()).unwrap();
    }
    for m in msgs {
        w.write_copied(&m.channel, m.log_time, m.publish_time, &m.data)
            .unwrap();
    }
    w.finish().unwrap();
}

fn extract(rec: &Path, out: &Path) -> Table {
    run_ok(&[
        "-q",
        "extract",
        "--recording",
        rec.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let stem = rec.file_stem().unwrap().to_string_lossy().into_owned();
    Table::read(&out.join(format!("{stem}.parquet"))).unwrap()
}

fn times(t: &Table) -> Vec<i64> {
    match t.column("time_nanos").unwrap() {
        Column::Int(v) => v.clone(),
        c => panic!("time_nanos is {c:?}"),
    }
}

/// Frame indices whose time is in `[from_s, to_s)` seconds after the first frame.
fn frames_in(t: &Table, from_s: f64, to_s: f64) -> Vec<usize> {
    let ts = times(t);
    let t0 = ts[0];
    (0..ts.len())
        .filter(|&i| {
            let s = (ts[i] - t0) as f64 / 1e9;
            s >= from_s && s < to_s
        })
        .collect()
}

fn column_names_with(t: &Table, prefix: &[&str]) -> Vec<String> {
    t.names
        .iter()
        .filter(|n| prefix.iter().any(|p| n.starts_with(p)))
        .cloned()
        .collect()
}

/// Columns `names` of `a` and `b` equal (NaN equal to NaN) at rows `rows`.
fn assert_same_at(a: &Table, b: &Table, names: &[String], rows: &[usize], what: &str) {
    for n in names {
        let (x, y) = (a.numbers(n).unwrap(), b.numbers(n).unwrap());
        for &i in rows {
            assert!(
                x[i].to_bits() == y[i].to_bits(),
                "{what}: column {n} differs at frame {i}: {} vs {}",
                x[i],
                y[i]
            );
        }
    }
}

#[test]
fn a_camera_that_stops_a_sensor_that_starts_late_and_chunks_out_of_order() {
    let tmp = tempfile::tempdir().unwrap();
    let whole = session(tmp.path());
    // its first 45 s (faces from 17 s, skeletons from 17 s for the simulator's seed)
    let start = Recording::open(&whole, &Topics::default())
        .unwrap()
        .session
        .start_nanos as u64;
    let at = |s: f64| start + (s * 1e9) as u64;
    let src = tmp.path().join("S01.mcap");
    let head = messages(&whole);
    rewrite(
        &whole,
        &src,
        &head
            .iter()
            .filter(|m| m.log_time < at(45.0))
            .collect::<Vec<_>>(),
        1 << 20,
    );
    let base = extract(&src, &tmp.path().join("base"));
    let n = base.n_rows();
    assert!(n > 400, "{n} frames");
    let all = messages(&src);
    let t0 = times(&base)[0];
    let secs = |i: usize| (times(&base)[i] - t0) as f64 / 1e9;
    let faces = base.numbers("nb_faces").unwrap();
    let skeletons = base.numbers("nb_skeletons").unwrap();
    // the camera stops a second before the first face, the skeletons start 5 s after the
    // first skeleton
    let first_face = (0..n)
        .find(|&i| faces[i] > 0.0)
        .expect("the session shows faces");
    let first_body = (0..n)
        .find(|&i| skeletons[i] > 0.0)
        .expect("the session shows skeletons");
    let (gap_from, gap_to) = (secs(first_face) - 1.0, secs(first_face) + 9.0);
    let body_from = secs(first_body) + 5.0;
    assert!(gap_from > 0.0 && gap_to + 5.0 < secs(n - 1) && body_from + 5.0 < secs(n - 1));
    let laser = column_names_with(&base, &["nb_pedestrians", "cible_"]);

    // the camera stops for 10 s
    let gap = tmp.path().join("gap.mcap");
    let kept: Vec<&Copied> = all
        .iter()
        .filter(|m| {
            !(m.topic.starts_with("/kinect/rgb")
                && (at(gap_from)..at(gap_to)).contains(&m.log_time))
        })
        .collect();
    assert!(kept.len() < all.len());
    rewrite(&src, &gap, &kept, 1 << 20);
    let t = extract(&gap, &tmp.path().join("gap"));
    assert_eq!(times(&t), times(&base), "every frame of the session");
    let f = t.numbers("nb_faces").unwrap();
    let size = t.numbers("face_size").unwrap();
    // the last image before the gap is stale 0.25 s later
    for i in frames_in(&t, gap_from + 0.5, gap_to) {
        assert_eq!((f[i], size[i]), (0.0, 0.0), "neutral faces at frame {i}");
    }
    let everything: Vec<usize> = (0..n).collect();
    assert_same_at(&t, &base, &laser, &everything, "camera gap, laser");
    let after = frames_in(&t, gap_to + 1.0, 1e9);
    assert_same_at(
        &t,
        &base,
        &["nb_faces".into(), "face_size".into()],
        &after,
        "after the gap",
    );

    // the skeleton sensor starts late
    let late = tmp.path().join("late.mcap");
    let kept: Vec<&Copied> = all
        .iter()
        .filter(|m| !(m.topic == "/kinect/skeletons" && m.log_time < at(body_from)))
        .collect();
    rewrite(&src, &late, &kept, 1 << 20);
    let t = extract(&late, &tmp.path().join("late"));
    assert_eq!(times(&t), times(&base), "frames from the session start");
    let s = t.numbers("nb_skeletons").unwrap();
    let head = t.numbers("Head_x").unwrap();
    for i in frames_in(&t, 0.0, body_from - 0.1) {
        assert_eq!((s[i], head[i]), (0.0, 0.0), "neutral skeleton at frame {i}");
    }
    assert_same_at(&t, &base, &laser, &everything, "late skeletons, laser");
    let body = column_names_with(&base, &["nb_skeletons", "Head_", "HipCenter_"]);
    assert_same_at(
        &t,
        &base,
        &body,
        &frames_in(&t, body_from + 1.0, 1e9),
        "once skeletons come",
    );

    // every message up to 0.3 s out of log-time order in the file, chunks of 16 KiB that
    // overlap in time: the reader's reordering window puts them back
    let shuffled = tmp.path().join("shuffled.mcap");
    let mut order: Vec<(u64, &Copied)> = all
        .iter()
        .enumerate()
        .map(|(i, m)| {
            // a fixed scramble of the messages: 0 to 0.3 s added to their place in the file
            let jitter = (i as u64).wrapping_mul(2_654_435_761) % 300_000_000;
            (m.log_time + jitter, m)
        })
        .collect();
    order.sort_by_key(|(k, _)| *k);
    let msgs: Vec<&Copied> = order.into_iter().map(|(_, m)| m).collect();
    let inversions = msgs
        .windows(2)
        .filter(|w| w[1].log_time < w[0].log_time)
        .count();
    assert!(
        inversions > all.len() / 10,
        "{inversions} messages out of order"
    );
    rewrite(&src, &shuffled, &msgs, 16 << 10);
    let t = extract(&shuffled, &tmp.path().join("shuffled"));
    assert_eq!(t.names, base.names);
    assert_eq!(times(&t), times(&base));
    let features: Vec<String> = base
        .names
        .iter()
        .filter(|n| base.numbers(n).is_ok() && n.as_str() != "time_nanos")
        .cloned()
        .collect();
    assert_same_at(&t, &base, &features, &everything, "out of order");
}

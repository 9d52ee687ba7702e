//! The streaming extraction (one pass, one thread per extractor, frames written as made)
//! gives the frames of the whole-stream path: every extractor run over the whole recording,
//! then synchronised at once. Also: `--streams` runs resume, and `--memory-limit` is checked.

mod common;
use common::engage;

use engage::extract::ExtractConfig;
use engage::recording::Recording;
use engage::table::{Column, Table};

/// Equal columns, NaN equal to NaN.
fn same(a: &Column, b: &Column) -> bool {
    match (a, b) {
        (Column::Num(x), Column::Num(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits())
        }
        _ => a == b,
    }
}

fn ok(out: &std::process::Output) {
    assert!(
        matches!(out.status.code(), Some(0) | Some(3)),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn streaming_frames_equal_the_whole_stream_frames() {
    let tmp = tempfile::tempdir().unwrap();
    let corpus = tmp.path().join("c");
    let c = corpus.to_str().unwrap();
    ok(&engage(&[
        "-q",
        "simulate",
        "--config",
        "experiments/sim/ci.toml",
        "--rgb",
        // the first session of the CI world holds frontal faces (13 for its seed); the tiny
        // world's minute holds none
        "--sessions",
        "1",
        "--minutes",
        "2",
        "--out",
        c,
    ]));
    ok(&engage(&["-q", "extract", "--corpus", c, "--streams"]));
    let frames_dir = corpus.join("frames");
    // the longest session (S01, the passing-by one); directory order is arbitrary
    let mut files: Vec<_> = std::fs::read_dir(&frames_dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "parquet"))
        .collect();
    files.sort();
    let file = files.into_iter().next().unwrap();
    let streamed = Table::read(&file).unwrap();
    let stem = file.file_stem().unwrap().to_string_lossy().into_owned();
    let rec_path = corpus.join("recordings").join(format!("{stem}.mcap"));

    let cfg = ExtractConfig::default();
    let rec = Recording::open(&rec_path, &cfg.topics).unwrap();
    let mut streams = Vec::new();
    for e in engage::extract::extractors(&cfg).unwrap() {
        streams.extend(e.extract(&rec).unwrap());
    }
    let session = streamed.metadata["session"].clone();
    let whole = engage::frames::synchronise(&session, &streams, &cfg.sync).unwrap();
    assert!(whole.n_rows() > 500);
    assert_eq!(streamed.names, whole.names);
    assert_eq!(streamed.n_rows(), whole.n_rows());
    for (name, (a, b)) in whole
        .names
        .iter()
        .zip(streamed.columns.iter().zip(&whole.columns))
    {
        assert!(same(a, b), "column {name}");
    }
    let faces = whole.numbers("nb_faces").unwrap();
    assert!(faces.iter().any(|&f| f > 0.0), "faces are found");

    // An online replay (each camera image searched as soon as it can be, one after the
    // other, the recording fed at a pace) gives the same frames, bit for bit.
    let online = ExtractConfig {
        online: true,
        ..ExtractConfig::default()
    };
    // Frames become final as the images are searched, a camera period at a time (at this
    // world's 5 Hz about 2.5 frames an image, so 60 % of the frames with the one before),
    // not in the bursts of the parallel windows (a second or more of frames at once): the
    // share of frames final at the same instant as the frame before.
    let shared = |cfg: &ExtractConfig, frames: &mut Vec<(i64, Vec<f64>)>| {
        let (mut last, mut same, mut n) = (None, 0usize, 0usize);
        engage::extract::replay_timed(
            &rec_path,
            cfg,
            Some(engage::extract::Pacing::new(500.0)),
            &mut |f, ready| {
                same += usize::from(last == Some(ready));
                n += 1;
                last = Some(ready);
                frames.push((f.time_nanos, f.values.clone()));
                Ok(())
            },
        )
        .unwrap();
        same as f64 / n as f64
    };
    let mut replayed: Vec<(i64, Vec<f64>)> = Vec::new();
    let in_order = shared(&online, &mut replayed);
    let windowed = shared(&ExtractConfig::default(), &mut Vec::new());
    assert!(
        in_order < 0.75 && windowed > 0.85,
        "frames final with the one before: {in_order:.3} in order, {windowed:.3} in windows"
    );
    let times = streamed.ints("time_nanos").unwrap();
    assert_eq!(replayed.len(), times.len());
    let columns = engage::extract::frame_columns();
    for (k, name) in columns.iter().enumerate() {
        let col = streamed.numbers(name).unwrap();
        for (i, (t, v)) in replayed.iter().enumerate() {
            assert_eq!(*t, times[i]);
            assert_eq!(v[k].to_bits(), col[i].to_bits(), "{name} at frame {i}");
        }
    }
    for s in &streams {
        assert_eq!(
            streamed.metadata[&format!("skipped.{}", s.name)],
            s.skipped.len().to_string()
        );
        let t = Table::read(
            &corpus
                .join("streams")
                .join(&stem)
                .join(format!("{}.parquet", s.name)),
        )
        .unwrap();
        let whole = s.to_table();
        assert_eq!(t.names, whole.names);
        for (a, b) in t.columns.iter().zip(&whole.columns) {
            assert!(same(a, b), "stream {}", s.name);
        }
    }

    // --streams runs resume too
    let again = engage(&["extract", "--corpus", c, "--streams"]);
    ok(&again);
    assert!(
        String::from_utf8_lossy(&again.stdout).contains("up to date"),
        "{}",
        String::from_utf8_lossy(&again.stdout)
    );
    let bad = engage(&["extract", "--corpus", c, "--memory-limit", "lots"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("lots"));
}

//! Streaming extraction on small recordings written here: the frame clock whatever the
//! laser's rate, and bad input (a camera that stops, sensors that start late, chunks out
//! of order) giving neutral values and counted skips rather than errors.

use std::path::Path;

use super::*;
use crate::frames::DEFAULT_FRAME_PERIOD_NANOS;
use crate::recording::msgs::{Header, Image, LaserScan};
use crate::recording::{RecordingWriter, SessionInfo, Topics, WriterOptions};

const SEC: i64 = 1_000_000_000;
const T0: i64 = 1_400_000_000 * SEC;

fn scan(t: i64) -> LaserScan {
    let n = 181;
    LaserScan {
        header: Header::new(t, "laser"),
        angle_min: -std::f32::consts::FRAC_PI_2,
        angle_max: std::f32::consts::FRAC_PI_2,
        angle_increment: std::f32::consts::PI / (n - 1) as f32,
        time_increment: 0.0,
        scan_time: 0.1,
        range_min: 0.05,
        range_max: 8.0,
        ranges: (0..n).map(|i| 3.0 + 0.001 * i as f32).collect(),
        intensities: Vec::new(),
    }
}

/// The 96×96 astronaut portrait (one face for the default cascade), as a mono8 image.
fn face_image(t: i64) -> Image {
    let png = image::load_from_memory(include_bytes!(
        "../sensors/face/testdata/astronaut_face_96.png"
    ))
    .unwrap();
    let g = crate::sensors::face::extractor::gray_of_dynamic(&png);
    Image {
        header: Header::new(t, "kinect_rgb"),
        height: g.height as u32,
        width: g.width as u32,
        encoding: "mono8".into(),
        is_bigendian: 0,
        step: g.width as u32,
        data: g.data,
    }
}

/// What one test recording has: (log time, message) of each channel.
#[derive(Default)]
struct Plan {
    session: Option<(i64, i64)>,
    laser: Vec<i64>,
    camera: Vec<i64>,
    chunk_size: Option<u64>,
    /// Write order: a permutation of the messages sorted by log time.
    reorder: Option<Box<dyn Fn(&mut Vec<(i64, bool)>)>>,
}

fn times(from_s: f64, to_s: f64, hz: f64) -> Vec<i64> {
    let period = (1e9 / hz).round() as i64;
    let (a, b) = ((from_s * 1e9) as i64, (to_s * 1e9) as i64);
    (0..)
        .map(|k| a + k * period)
        .take_while(|&t| t < b)
        .map(|t| T0 + t)
        .collect()
}

fn write(path: &Path, plan: Plan) {
    let opts = WriterOptions {
        chunk_size: plan.chunk_size.unwrap_or(4 << 20),
        ..Default::default()
    };
    let mut w = RecordingWriter::create(path, &opts).unwrap();
    if let Some((s, e)) = plan.session {
        w.write_session(&SessionInfo {
            session_id: "s".into(),
            start_nanos: s,
            end_nanos: e,
            ..Default::default()
        })
        .unwrap();
    }
    let topics = Topics::default();
    let mut msgs: Vec<(i64, bool)> = plan.laser.iter().map(|&t| (t, true)).collect();
    msgs.extend(plan.camera.iter().map(|&t| (t, false)));
    msgs.sort();
    if let Some(f) = &plan.reorder {
        f(&mut msgs);
    }
    for (t, is_laser) in msgs {
        // logged 2 ms after the stamp, as a recorder receives them
        if is_laser {
            w.write(&topics.laser, t + 2_000_000, &scan(t)).unwrap();
        } else {
            w.write(&topics.rgb, t + 2_000_000, &face_image(t)).unwrap();
        }
    }
    w.finish().unwrap();
}

fn run(plan: Plan) -> (Table, Vec<SensorStream>) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.mcap");
    write(&path, plan);
    let (t, s, _) = extract_recording(&path, &ExtractConfig::default()).unwrap();
    (t, s)
}

#[test]
fn frames_are_80_ms_apart_whatever_the_laser_rate() {
    for hz in [7.5, 10.0, 12.5, 15.0, 25.0, 40.0] {
        let laser = times(0.0, 10.0, hz);
        let (first, last) = (laser[0], *laser.last().unwrap());
        let (t, _) = run(Plan {
            laser: laser.clone(),
            ..Default::default()
        });
        let times = t.ints("time_nanos").unwrap();
        assert_eq!(times[0], first, "{hz} Hz: frames start at the first scan");
        assert!(
            times
                .windows(2)
                .all(|w| w[1] - w[0] == DEFAULT_FRAME_PERIOD_NANOS),
            "{hz} Hz: frames every 80 ms"
        );
        let expected = ((last - first) / DEFAULT_FRAME_PERIOD_NANOS + 1) as usize;
        assert_eq!(times.len(), expected, "{hz} Hz: frames up to the last scan");
        if hz == 12.5 {
            assert_eq!(
                times, laser,
                "12.5 Hz: one frame per scan, at the scan's time"
            );
        }
    }
}

#[test]
fn a_camera_that_stops_for_ten_seconds_gives_neutral_faces() {
    let mut camera = times(0.0, 5.0, 10.0);
    camera.extend(times(15.0, 20.0, 10.0));
    let (t, _) = run(Plan {
        laser: times(0.0, 20.0, 12.5),
        camera,
        ..Default::default()
    });
    let times = t.ints("time_nanos").unwrap();
    let faces = t.numbers("nb_faces").unwrap();
    assert_eq!(times.len(), 250);
    let at = |s: f64| {
        faces[times
            .iter()
            .position(|&x| x >= T0 + (s * 1e9) as i64)
            .unwrap()]
    };
    assert_eq!(at(2.0), 1.0, "the face is seen while the camera runs");
    assert_eq!(at(17.0), 1.0);
    for s in [6.0, 10.0, 14.5] {
        assert_eq!(at(s), 0.0, "no camera at {s} s: neutral");
    }
    assert_eq!(t.metadata["skipped.face"], "0");
}

#[test]
fn sensors_that_start_late_leave_the_first_frames_neutral() {
    let (t, _) = run(Plan {
        session: Some((T0, T0 + 12 * SEC)),
        laser: times(3.0, 12.0, 12.5),
        camera: times(6.0, 12.0, 10.0),
        ..Default::default()
    });
    let times = t.ints("time_nanos").unwrap();
    assert_eq!(
        times[0], T0,
        "frames start at the session start, before the laser"
    );
    assert_eq!(times.len(), 150);
    let faces = t.numbers("nb_faces").unwrap();
    assert!(
        faces[..75].iter().all(|&f| f == 0.0),
        "camera not started yet"
    );
    assert_eq!(faces[100], 1.0);
}

#[test]
fn chunks_out_of_order_are_merged_or_counted() {
    let plan = |reorder: Option<Box<dyn Fn(&mut Vec<(i64, bool)>)>>| Plan {
        laser: times(0.0, 8.0, 12.5),
        camera: times(0.0, 8.0, 10.0),
        chunk_size: Some(16 << 10),
        reorder,
        ..Default::default()
    };
    // messages of [4, 4.3) s written after those of [4.3, 4.6) s: within the reordering window
    let swap = |a: f64, b: f64, c: f64| {
        move |m: &mut Vec<(i64, bool)>| {
            let at = |s: f64| m.iter().position(|x| x.0 >= T0 + (s * 1e9) as i64).unwrap();
            let (i, j, k) = (at(a), at(b), at(c));
            m[i..k].rotate_left(j - i);
        }
    };
    let (sorted, _) = run(plan(None));
    let (merged, _) = run(plan(Some(Box::new(swap(4.0, 4.3, 4.6)))));
    assert_eq!(
        sorted.columns, merged.columns,
        "put back in order: the same frames"
    );
    // a whole second late: delivered after later messages, its stamps go back in time
    let (late, _) = run(plan(Some(Box::new(swap(4.0, 5.0, 6.0)))));
    assert_eq!(late.n_rows(), sorted.n_rows());
    let skipped: usize = ["skipped.laser", "skipped.face"]
        .iter()
        .map(|k| late.metadata[*k].parse::<usize>().unwrap())
        .sum();
    assert!(
        skipped >= 20,
        "the late second's scans and images are counted: {skipped}"
    );
    let faces = late.numbers("nb_faces").unwrap();
    assert_eq!(faces.len(), sorted.n_rows());
    assert!(faces.iter().all(|f| *f == 0.0 || *f == 1.0));
}

#[test]
fn replay_gives_the_extracted_frames_one_by_one() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.mcap");
    write(
        &path,
        Plan {
            laser: times(0.0, 6.0, 7.5),
            camera: times(0.0, 6.0, 10.0),
            ..Default::default()
        },
    );
    let cfg = ExtractConfig::default();
    let (table, _, _) = extract_recording(&path, &cfg).unwrap();
    let mut frames = Vec::new();
    let r = replay(&path, &cfg, &mut |f| {
        frames.push(f.clone());
        Ok(())
    })
    .unwrap();
    assert_eq!(r.frames, table.n_rows());
    assert_eq!(frame_columns().len(), frames[0].values.len());
    let faces = table.numbers("nb_faces").unwrap();
    let k = frame_columns()
        .iter()
        .position(|c| c == "nb_faces")
        .unwrap();
    for (i, f) in frames.iter().enumerate() {
        assert_eq!(f.values[k], faces[i]);
    }
    assert!((r.duration_s - frames.len() as f64 * 0.08).abs() < 1e-9);
    // an error from the caller stops the replay
    let mut n = 0;
    let e = replay(&path, &cfg, &mut |_| {
        n += 1;
        if n == 3 {
            Err(ExtractError::Config("stop".into()))
        } else {
            Ok(())
        }
    });
    assert!(matches!(e, Err(ExtractError::Config(_))));
    assert_eq!(n, 3);
}

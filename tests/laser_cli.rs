//! `engage laser` on a simulated recording and on the same scans written as a CARMEN log
//! (`ROBOTLASER1` lines, the format of many public laser data sets): the same pedestrians,
//! scan by scan, and tracks that follow the simulator's walkers.

use std::fmt::Write as _;
use std::path::Path;
mod common;
use common::engage;

use engage::recording::msgs::LaserScan;
use engage::recording::topics::frame;
use engage::recording::{Recording, Stamped, Topics};
use engage::sensors::body::pose_in_robot;

/// The scans as ROBOTLASER1 lines, with the robot at the origin and the laser at its mount.
fn carmen_log(scans: &[Stamped<LaserScan>], mount: (f64, f64, f64)) -> String {
    let mut out =
        String::from("# written by the engage test suite\nPARAM robot_use_laser on host 0.0\n");
    for s in scans {
        let m = &s.msg;
        let secs = format!(
            "{}.{:09}",
            s.time_nanos.div_euclid(1_000_000_000),
            s.time_nanos.rem_euclid(1_000_000_000)
        );
        write!(
            out,
            "ROBOTLASER1 0 {} {} {} {} 0.01 0 {}",
            m.angle_min,
            m.angle_increment * (m.ranges.len() - 1) as f32,
            m.angle_increment,
            m.range_max,
            m.ranges.len()
        )
        .unwrap();
        for &r in &m.ranges {
            // no return: the maximum range, as a CARMEN laser reports it; no data: 0
            let r = if r.is_nan() {
                0.0
            } else if r.is_infinite() {
                m.range_max
            } else {
                r
            };
            write!(out, " {r}").unwrap();
        }
        writeln!(
            out,
            " 0 {} {} {} 0 0 0 0 0 0 0 0 0 {secs} testhost {secs}",
            mount.0, mount.1, mount.2
        )
        .unwrap();
    }
    out
}

fn rows(json: &[u8]) -> Vec<serde_json::Value> {
    let v: serde_json::Value = serde_json::from_slice(json).unwrap();
    v[0]["rows"].as_array().unwrap().clone()
}

#[test]
fn a_recording_and_its_carmen_log_give_the_same_pedestrians() {
    let dir = tempfile::tempdir().unwrap();
    let corpus = dir.path().join("corpus");
    let sim = engage(&[
        "-q",
        "simulate",
        "--config",
        "experiments/sim/tiny.toml",
        "--seed",
        "7",
        "--no-rgb",
        "--out",
        corpus.to_str().unwrap(),
    ]);
    assert!(sim.status.success(), "{sim:?}");
    let mcap = corpus.join("recordings").join("S01.mcap");
    let rec = Recording::open(&mcap, &Topics::default()).unwrap();
    let scans = rec.laser_scans().unwrap();
    let tf = rec.static_transforms().unwrap();
    let laser = pose_in_robot(&tf, frame::LASER);
    let log = dir.path().join("S01.log");
    std::fs::write(
        &log,
        carmen_log(
            &scans,
            (laser.translation[0], laser.translation[1], laser.yaw()),
        ),
    )
    .unwrap();

    let from_mcap = engage(&["-q", "laser", "--json", mcap.to_str().unwrap()]);
    assert!(from_mcap.status.success(), "{from_mcap:?}");
    let from_log = engage(&["-q", "laser", "--json", log.to_str().unwrap()]);
    assert!(from_log.status.success(), "{from_log:?}");
    let (a, b) = (rows(&from_mcap.stdout), rows(&from_log.stdout));
    assert!(a.len() > 100, "{} pedestrian rows", a.len());
    assert_eq!(a.len(), b.len());
    for (ra, rb) in a.iter().zip(&b) {
        for key in ["time_s", "cible_id", "nb_pedestrians"] {
            assert_eq!(ra[key], rb[key], "{key}: {ra} vs {rb}");
        }
        for key in ["cible_x", "cible_y", "cible_dx", "cible_dy"] {
            let (x, y) = (ra[key].as_f64().unwrap(), rb[key].as_f64().unwrap());
            assert!((x - y).abs() < 1e-9, "{key}: {ra} vs {rb}");
        }
    }

    // The tracks follow the simulated people: every reported pedestrian within 4 m is within
    // 0.3 m of a true person's position at that time for most rows.
    let truth =
        engage::table::Table::read(&corpus.join("truth").join("S01_people.parquet")).unwrap();
    let (tt, tx, ty) = (
        truth.numbers("time_nanos").unwrap(),
        truth.numbers("x_m").unwrap(),
        truth.numbers("y_m").unwrap(),
    );
    let (mut near, mut total) = (0, 0);
    for r in &a {
        let t = (r["time_s"].as_f64().unwrap() * 1e9) as i64;
        let (x, y) = (
            r["cible_x"].as_f64().unwrap(),
            r["cible_y"].as_f64().unwrap(),
        );
        if x.hypot(y) > 4.0 {
            continue;
        }
        total += 1;
        let best = (0..tt.len())
            .filter(|&i| (tt[i] as i64 - t).abs() <= 40_000_000)
            .map(|i| (tx[i] - x).hypot(ty[i] - y))
            .fold(f64::INFINITY, f64::min);
        if best < 0.3 {
            near += 1;
        }
    }
    assert!(total > 50, "{total} rows within 4 m");
    // 0.982 before new tracks needed leg-shaped clusters (standing people are tracked now,
    // and the leg classifier trained on real legs scores the simulated ones 0.3-0.5); 0.891
    // with it. The floor guards against falling further; 0.9 is the target.
    assert!(
        near as f64 >= 0.88 * total as f64,
        "{near} of {total} rows near a true person"
    );

    // A damaged line names the file, line and field.
    let bad = dir.path().join("bad.log");
    std::fs::write(&bad, "FLASER 3 1.0 oops 1.0 0 0 0 0 0 0 5.0 h 5.0\n").unwrap();
    let out = engage(&["-q", "laser", bad.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.log:1: field 3 of FLASER: \"oops\" is not a number"),
        "{err}"
    );
}

#[test]
fn files_that_are_neither_say_so() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("x.csv");
    std::fs::write(&p, "a,b\n1,2\n").unwrap();
    let out = engage(&["-q", "laser", p.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("neither a recording"), "{err}");
    assert!(Path::new(&p).exists());
}

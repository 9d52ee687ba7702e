//! The simulator's driving robot with people standing from the start
//! (`experiments/sim/driving.toml`): what the recording carries is what a real ROS robot
//! records (`/odom`, `/tf`), the truth is where the laser's returns are, and the laser
//! tracker is scored on it with `engage evaluate laser`.

use std::path::Path;
mod common;
use common::engage;

use engage::recording::msgs::{Odometry, TfMessage};
use engage::recording::{Recording, Topics};
use engage::table::Table;

fn simulate(out: &Path) {
    let sim = engage(&[
        "-q",
        "simulate",
        "--config",
        "experiments/sim/driving.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(sim.status.success(), "{sim:?}");
}

/// `engage evaluate laser --corpus --json` on `corpus`, with today's defaults.
fn evaluate_json(corpus: &Path) -> serde_json::Value {
    let ev = engage(&[
        "-q",
        "evaluate",
        "laser",
        "--json",
        "--corpus",
        corpus.to_str().unwrap(),
    ]);
    assert!(ev.status.success(), "{ev:?}");
    serde_json::from_slice(&ev.stdout).unwrap()
}

/// (MOTA, misses, false positives, identity switches, objects) over the whole corpus.
fn evaluate(corpus: &Path) -> (f64, u64, u64, u64, u64) {
    let v = evaluate_json(corpus);
    let o = &v["overall"];
    let u = |k: &str| o[k].as_u64().unwrap();
    (
        o["mota"].as_f64().unwrap(),
        u("misses"),
        u("false_positives"),
        u("id_switches"),
        u("objects"),
    )
}

#[test]
fn a_driving_robot_records_odometry_and_tf_that_agree_with_its_laser_and_truth() {
    let dir = tempfile::tempdir().unwrap();
    let corpus = dir.path();
    simulate(corpus);
    let mut travelled = 0.0;
    let (mut seen, mut near_rows) = (0usize, 0usize);
    let (mut standing_first, mut bystanders_met) = (0usize, 0usize);
    let (mut behind_rows, mut behind_with_returns) = (0usize, 0usize);
    let (mut reached_rows, mut reached_near) = (0usize, 0usize);
    for s in ["S01", "S02"] {
        let rec = Recording::open(
            &corpus.join("recordings").join(format!("{s}.mcap")),
            &Topics::default(),
        )
        .unwrap();
        let odom = rec
            .read::<Odometry>("/odom", |m| m.header.stamp_nanos)
            .unwrap()
            .expect("an /odom topic");
        let tf = rec
            .read::<TfMessage>("/tf", |_| 0)
            .unwrap()
            .expect("a /tf topic");
        assert_eq!(odom.len(), tf.len());
        for (o, t) in odom.iter().zip(&tf) {
            assert_eq!(o.msg.header.frame_id, "odom");
            assert_eq!(o.msg.child_frame_id, "base_link");
            let x = &t.msg.transforms[0];
            assert_eq!(
                (x.header.frame_id.as_str(), x.child_frame_id.as_str()),
                ("odom", "base_link")
            );
            assert_eq!(x.transform, o.msg.pose);
            assert_eq!(x.header.stamp_nanos, o.msg.header.stamp_nanos);
        }
        // 25 Hz, at most 0.4 m/s and 0.5 rad/s (plus the odometry's error)
        for w in odom.windows(2) {
            let dt = (w[1].msg.header.stamp_nanos - w[0].msg.header.stamp_nanos) as f64 / 1e9;
            assert!((dt - 0.04).abs() < 1e-6, "{dt}");
            let (a, b) = (&w[0].msg.pose, &w[1].msg.pose);
            let d =
                (b.translation[0] - a.translation[0]).hypot(b.translation[1] - a.translation[1]);
            assert!(d / dt < 0.45, "{} m/s", d / dt);
            let dyaw = (b.yaw() - a.yaw() + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            assert!(dyaw.abs() / dt < 0.56, "{} rad/s", dyaw / dt);
            travelled += d;
        }

        // Every true person within 3 m of the robot has laser returns at their shins: the
        // truth is in the robot frame of the scan's own time.
        let scans = rec.laser_scans().unwrap();
        let truth = Table::read(&corpus.join("truth").join(format!("{s}_people.parquet"))).unwrap();
        let (tt, tx, ty) = (
            truth.numbers("time_nanos").unwrap(),
            truth.numbers("x_m").unwrap(),
            truth.numbers("y_m").unwrap(),
        );
        let person = truth.texts("person").unwrap();
        let returns = truth.numbers("laser_returns").unwrap();
        let mut first_seen: std::collections::HashMap<String, bool> = Default::default();
        let vx = truth.numbers("vx_mps").unwrap();
        let vy = truth.numbers("vy_mps").unwrap();
        let mut k = 0;
        for sc in &scans {
            while k < tt.len() && (tt[k] as i64) < sc.time_nanos {
                k += 1;
            }
            let mut j = k;
            while j < tt.len() && tt[j] as i64 == sc.time_nanos {
                let (x, y) = (tx[j], ty[j]);
                let d = x.hypot(y);
                // The truth's returns are the scan's: none well behind the laser's 270° (a
                // person within 1 m beside it may have a leg in view), and where the truth
                // has some, the scan has a return near the person.
                let behind = (y.atan2(x - 0.10)).abs() > 150f64.to_radians() && d > 1.0;
                if behind {
                    behind_rows += 1;
                    behind_with_returns += (returns[j] > 0.0) as usize;
                } else if returns[j] >= 2.0 && d < 4.0 {
                    reached_rows += 1;
                    let m = &sc.msg;
                    reached_near += m.ranges.iter().enumerate().any(|(i, &r)| {
                        let a = m.angle_min as f64 + i as f64 * m.angle_increment as f64;
                        let (px, py) = (0.10 + r as f64 * a.cos(), r as f64 * a.sin());
                        r.is_finite() && (px - x).hypot(py - y) < 0.35
                    }) as usize;
                }
                if d < 3.0 && y.atan2(x).abs() < 2.3 {
                    near_rows += 1;
                    let m = &sc.msg;
                    let hit = m.ranges.iter().enumerate().any(|(i, &r)| {
                        if !r.is_finite() {
                            return false;
                        }
                        let a = m.angle_min as f64 + i as f64 * m.angle_increment as f64;
                        // laser at (0.10, 0) on the base, facing forward
                        let (px, py) = (0.10 + r as f64 * a.cos(), r as f64 * a.sin());
                        (px - x).hypot(py - y) < 0.3
                    });
                    seen += hit as usize;
                    if !first_seen.contains_key(&person[j]) {
                        first_seen.insert(person[j].clone(), vx[j].hypot(vy[j]) < 0.05);
                    }
                }
                j += 1;
            }
        }
        standing_first += first_seen
            .iter()
            .filter(|(p, &still)| p.contains('B') && still)
            .count();
        bystanders_met += first_seen.keys().filter(|p| p.contains('B')).count();
    }
    assert!(
        travelled > 30.0,
        "the robot drove {travelled:.1} m in 6 minutes"
    );
    eprintln!("{standing_first} of {bystanders_met} bystanders standing when first in view");
    assert!(
        behind_rows > 200 && behind_with_returns == 0,
        "{behind_with_returns} of {behind_rows} positions behind the laser have returns"
    );
    assert!(
        reached_rows > 2000 && reached_near as f64 >= 0.99 * reached_rows as f64,
        "{reached_near} of {reached_rows} positions with returns have one within 0.35 m"
    );
    let share = seen as f64 / near_rows.max(1) as f64;
    assert!(
        near_rows > 500 && share > 0.85,
        "{seen} of {near_rows} true positions within 3 m in front have a return within 0.3 m"
    );
    assert!(
        standing_first * 2 >= bystanders_met,
        "{standing_first} of {bystanders_met} bystanders were standing when they first came \
         into the laser's view within 3 m"
    );
}

/// Today's tracker on the driving robot with standing people (`driving.toml`: seed 11, two
/// sessions, six minutes, `realistic`, within 4 m and reached by at least 2 returns, gate
/// 0.5 m): measured 2026-12-25 MOTA 0.440, recall 0.659 (9313 objects, 3180 misses, 2004
/// false positives, 30 identity switches; MOTA 0.416 on 2026-12-23). The 1820 positions
/// within 4 m that no return reached, mostly people behind the driving robot, are not
/// counted; counting those too, as before the truth had `laser_returns`: 0.377 on 2026-12-24 (0.207 before
/// the simulated laser had the real scanners' noise).
/// The target of issue 15 is 0.90.
#[test]
#[ignore = "target; measured MOTA 0.440 with today's tracker"]
fn the_laser_tracker_follows_standing_people_from_a_driving_robot() {
    let dir = tempfile::tempdir().unwrap();
    simulate(dir.path());
    let (mota, misses, fp, idsw, objects) = evaluate(dir.path());
    assert!(
        mota >= 0.90,
        "MOTA {mota:.3}: {misses} misses, {fp} false positives, {idsw} switches of {objects}"
    );
}

/// A floor a little under today's figure (MOTA 0.440, see above), so that a regression shows.
#[test]
fn the_laser_tracker_on_a_driving_robot_keeps_its_floor() {
    let dir = tempfile::tempdir().unwrap();
    simulate(dir.path());
    let (mota, misses, fp, idsw, objects) = evaluate(dir.path());
    assert!(objects > 8000, "{objects} objects");
    assert!(
        mota >= 0.38,
        "MOTA {mota:.3}: {misses} misses, {fp} false positives, {idsw} switches of {objects}"
    );
}

/// The truth of `session` within 4 m that the scan reached, as the CSV `engage evaluate laser
/// --recording` reads (`scan_stamp_s,person_id,x,y`), in the robot frame or, shifted by the
/// laser's mount (0.10 m ahead of the base centre, facing forward), in the laser frame.
fn truth_csv(corpus: &Path, session: &str, laser_frame: bool) -> std::path::PathBuf {
    let t = Table::read(
        &corpus
            .join("truth")
            .join(format!("{session}_people.parquet")),
    )
    .unwrap();
    let (tt, x, y, n) = (
        t.numbers("time_nanos").unwrap(),
        t.numbers("x_m").unwrap(),
        t.numbers("y_m").unwrap(),
        t.numbers("laser_returns").unwrap(),
    );
    let person = t.texts("person").unwrap();
    let mut ids: Vec<&String> = person.iter().collect();
    ids.sort();
    ids.dedup();
    let mut csv = String::from("scan_stamp_s,person_id,x,y\n");
    for i in 0..tt.len() {
        if x[i].hypot(y[i]) <= 4.0 && n[i] >= 2.0 {
            let id = ids.binary_search(&&person[i]).unwrap();
            let dx = if laser_frame { 0.10 } else { 0.0 };
            csv.push_str(&format!(
                "{:.9},{id},{:.6},{:.6}\n",
                tt[i] / 1e9,
                x[i] - dx,
                y[i]
            ));
        }
    }
    let path = corpus.join(format!(
        "{session}_truth_{}.csv",
        if laser_frame { "laser" } else { "robot" }
    ));
    std::fs::write(&path, csv).unwrap();
    path
}

/// The robot-frame truth CSV `robot_csv` moved into the odometry frame by the odometry of
/// `rec` (its `/odom`, interpolated at each row's time).
fn odom_frame_csv(rec: &Path, robot_csv: &Path) -> std::path::PathBuf {
    use engage::sensors::laser::pose::OdomTrack;
    let r = Recording::open(rec, &Topics::default()).unwrap();
    let odom = r
        .read::<Odometry>("/odom", |m| m.header.stamp_nanos)
        .unwrap()
        .unwrap();
    let track = OdomTrack::new(&odom);
    let text = std::fs::read_to_string(robot_csv).unwrap();
    let mut out = String::from("scan_stamp_s,person_id,x,y\n");
    for line in text.lines().skip(1) {
        let v: Vec<&str> = line.split(',').collect();
        let t: f64 = v[0].parse().unwrap();
        let p = track
            .at((t * 1e9).round() as i64)
            .apply([v[2].parse().unwrap(), v[3].parse().unwrap()]);
        out.push_str(&format!("{},{},{:.6},{:.6}\n", v[0], v[1], p[0], p[1]));
    }
    let path = robot_csv.with_extension("odom.csv");
    std::fs::write(&path, out).unwrap();
    path
}

/// `engage evaluate laser --recording --json` with annotations in `frame`, at `gate` metres.
fn evaluate_recording_json(rec: &Path, truth: &Path, frame: &str, gate: &str) -> serde_json::Value {
    let ev = engage(&[
        "-q",
        "evaluate",
        "laser",
        "--json",
        "--recording",
        rec.to_str().unwrap(),
        "--truth",
        truth.to_str().unwrap(),
        "--truth-frame",
        frame,
        "--gate",
        gate,
    ]);
    assert!(ev.status.success(), "{ev:?}");
    serde_json::from_slice(&ev.stdout).unwrap()
}

/// ((objects, recall) standing, (objects, recall) walking) of `engage evaluate laser
/// --recording` on robot-frame annotations.
fn motion_parts(rec: &Path, truth: &Path) -> ((u64, f64), (u64, f64)) {
    let v = evaluate_recording_json(rec, truth, "robot", "0.75");
    let part = |k: &str| {
        let p = &v["scores"][k];
        (
            p["objects"].as_u64().unwrap(),
            p["recall"].as_f64().unwrap(),
        )
    };
    assert_eq!(v["has_odometry"], true);
    (part("recall_standing"), part("recall_walking"))
}

/// (misses, recall, median error) of `engage evaluate laser --recording` at a 0.5 m gate.
fn evaluate_recording(rec: &Path, truth: &Path, frame: &str) -> (u64, f64, f64) {
    let v = evaluate_recording_json(rec, truth, frame, "0.5");
    let s = &v["scores"];
    (
        s["misses"].as_u64().unwrap(),
        s["recall"].as_f64().unwrap(),
        s["median_error_m"].as_f64().unwrap(),
    )
}

/// The real-recording scoring on a driving robot (odometry on `/odom`, the laser's mount in
/// `/tf_static`): annotations in the laser frame score exactly as the same annotations in the
/// robot frame, annotations in the wrong frame show the mount's 10 cm in the median error,
/// and the misses agree with the corpus scoring of the same people (measured on S01: 2,271
/// against 2,310 of 7,139; recall 0.682, median error 0.021 m).
#[test]
fn a_driving_recording_scores_the_same_in_the_laser_and_the_robot_frame() {
    let dir = tempfile::tempdir().unwrap();
    let corpus = dir.path();
    simulate(corpus);
    let rec = corpus.join("recordings").join("S01.mcap");
    let robot = evaluate_recording(&rec, &truth_csv(corpus, "S01", false), "robot");
    let laser = evaluate_recording(&rec, &truth_csv(corpus, "S01", true), "laser");
    assert_eq!(robot, laser);
    let (misses, recall, median) = robot;
    assert!(recall > 0.62 && median < 0.05, "{robot:?}");
    let wrong = evaluate_recording(&rec, &truth_csv(corpus, "S01", false), "laser");
    assert!(
        (wrong.2 - median - 0.10).abs() < 0.03,
        "a 10 cm frame error shows in the median: {wrong:?} against {robot:?}"
    );
    // the same annotations moved into the odometry frame by the recorded odometry score the
    // same with --truth-frame odom, and badly when taken for the robot frame
    let odom_truth = odom_frame_csv(&rec, &truth_csv(corpus, "S01", false));
    let odom = evaluate_recording(&rec, &odom_truth, "odom");
    assert_eq!(
        (odom.0, odom.1),
        (misses, recall),
        "{odom:?} against {robot:?}"
    );
    assert!((odom.2 - median).abs() < 1e-4, "{odom:?} against {robot:?}");
    let as_robot = evaluate_recording(&rec, &odom_truth, "robot");
    assert!(as_robot.1 < 0.2 * recall, "{as_robot:?} against {robot:?}");
    // distances are from the robot in either frame
    let bands = |frame: &str, truth: &Path| {
        let v = evaluate_recording_json(&rec, truth, frame, "0.5");
        v["scores"]["recall_by_range"].clone()
    };
    let robot_truth = truth_csv(corpus, "S01", false);
    assert_eq!(bands("odom", &odom_truth), bands("robot", &robot_truth));
    // standing and walking people, by their annotated speed in the odometry frame
    // (measured: 6,332 standing, recall 0.657, and 739 walking, recall 0.851, against the
    // simulator's 6,389 and 750 by the people's true speed)
    let ((standing, _), (walking, _)) = motion_parts(&rec, &truth_csv(corpus, "S01", false));
    let t = Table::read(&corpus.join("truth").join("S01_people.parquet")).unwrap();
    let (x, y, vx, vy, n) = (
        t.numbers("x_m").unwrap(),
        t.numbers("y_m").unwrap(),
        t.numbers("vx_mps").unwrap(),
        t.numbers("vy_mps").unwrap(),
        t.numbers("laser_returns").unwrap(),
    );
    let (mut true_standing, mut true_walking) = (0u64, 0u64);
    for i in 0..x.len() {
        if x[i].hypot(y[i]) <= 4.0 && n[i] >= 2.0 {
            if vx[i].hypot(vy[i]) < 0.3 {
                true_standing += 1;
            } else {
                true_walking += 1;
            }
        }
    }
    let all = (true_standing + true_walking) as f64;
    assert!(
        standing.abs_diff(true_standing) as f64 <= 0.02 * all
            && walking.abs_diff(true_walking) as f64 <= 0.02 * all,
        "standing {standing} walking {walking}, truth {true_standing} {true_walking}"
    );
    let v = evaluate_json(corpus);
    let s1 = v["sessions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["session"] == "S01")
        .unwrap();
    let (corpus_misses, objects) = (
        s1["scores"]["misses"].as_u64().unwrap(),
        s1["scores"]["objects"].as_u64().unwrap(),
    );
    assert!(
        misses.abs_diff(corpus_misses) as f64 <= 0.03 * objects as f64,
        "recording scoring {misses} misses, corpus scoring {corpus_misses} of {objects}"
    );
}

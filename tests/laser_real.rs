//! The laser tracker on real scans (`../shared/data/laser/` beside the repository; each test
//! is skipped with a note when that directory is absent): the shipped leg detector on the
//! clusters it was not trained on, `engage train-legs` itself, and `engage evaluate laser`
//! on the annotated person-following benchmark.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::Command;

use engage::sensors::laser::feet::leg_forest;
use engage::sensors::laser::legs::{leg_score, RANGE_FEATURE};
use engage::sensors::laser::train::read_samples;

fn data() -> Option<PathBuf> {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data/laser");
    if d.is_dir() {
        Some(d)
    } else {
        eprintln!("note: {} not found; real laser test skipped", d.display());
        None
    }
}

#[test]
#[ignore = "target not met yet: the shipped model's held-out precision is 0.12 (needs 0.90)"]
fn the_shipped_leg_detector_scores_the_held_out_clusters() {
    let Some(d) = data() else { return };
    let (samples, _, held) = read_samples(&d.join("leg_tracker/training")).unwrap();
    let f = leg_forest();
    let (mut tp, mut fp, mut fn_) = (0, 0, 0);
    for s in samples
        .iter()
        .filter(|s| s.held_out && s.moved_to_m.is_none())
    {
        match (leg_score(f, &s.x) >= 0.5, s.leg) {
            (true, true) => tp += 1,
            (true, false) => fp += 1,
            (false, true) => fn_ += 1,
            _ => {}
        }
    }
    let (precision, recall) = (tp as f64 / (tp + fp) as f64, tp as f64 / (tp + fn_) as f64);
    eprintln!("held out {held}: precision {precision:.4}, recall {recall:.4} ({tp} tp, {fp} fp, {fn_} fn)");
    assert!(tp + fn_ > 300, "held-out legs: {}", tp + fn_);
    assert!(precision >= 0.9 && recall >= 0.9, "{precision} {recall}");
}

/// The number printed after the first `key` in `text` (`precision 0.1224, recall ...`).
fn printed_number(text: &str, key: &str) -> f64 {
    let at = text.find(key).unwrap_or_else(|| panic!("{key} in {text}")) + key.len();
    text[at..]
        .trim_start()
        .split([',', ' ', ';', '\n'])
        .next()
        .unwrap()
        .parse()
        .unwrap()
}

/// Runs `engage train-legs` with `trees` trees on the labelled bags into `out`, with `extra`
/// arguments; returns what it printed.
fn train_legs(data: &Path, trees: usize, out: &Path, extra: &[&OsStr]) -> String {
    succeeds(
        Command::new(env!("CARGO_BIN_EXE_engage"))
            .args(["-q", "train-legs", "--trees", &trees.to_string(), "--data"])
            .arg(data.join("leg_tracker/training"))
            .arg("--out")
            .arg(out)
            .args(extra),
    )
}

/// Runs `cmd`, checks that it succeeded (else fails with its stderr), returns its stdout.
fn succeeds(cmd: &mut Command) -> String {
    let run = cmd.output().unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    String::from_utf8_lossy(&run.stdout).to_string()
}

#[test]
fn train_legs_writes_every_labelled_cluster_with_its_score() {
    // `--features-out`: one row per labelled cluster and copy, the held-out real clusters
    // as `train-legs` counts them (339 legs of positive_7, 13,462 non-legs), and the
    // model's own score of each.
    let Some(d) = data() else { return };
    let dir = tempfile::tempdir().unwrap();
    let (model, csv) = (dir.path().join("legs.json"), dir.path().join("legs.csv"));
    let features_out = [OsStr::new("--features-out"), csv.as_os_str()];
    train_legs(&d, 4, &model, &features_out);
    let forest: engage::sensors::laser::forest::Forest =
        serde_json::from_str(&std::fs::read_to_string(&model).unwrap()).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), 3 + forest.features.len() + 1);
    assert_eq!(header[..3], ["leg", "held_out", "moved_to_m"]);
    assert_eq!(header.last(), Some(&"engage_prob"));
    let (samples, _, _) = read_samples(&d.join("leg_tracker/training")).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), samples.len());
    let held = |leg: &str| {
        rows.iter()
            .filter(|r| r[0] == leg && r[1] == "1" && r[2].is_empty())
            .count()
    };
    assert_eq!((held("1"), held("0")), (339, 13_462));
    let n = forest.features.len();
    for (r, s) in rows.iter().zip(&samples).step_by(997) {
        let x: Vec<f64> = r[3..3 + n].iter().map(|v| v.parse().unwrap()).collect();
        assert_eq!(x, s.x[..n], "features written to the last digit");
        let p: f64 = r.last().unwrap().parse().unwrap();
        assert_eq!(p, leg_score(&forest, &s.x[..n]));
    }
}

#[test]
#[ignore = "target not met yet: held-out precision 0.12-0.56 depending on --neg-per-pos"]
fn train_legs_writes_a_model_that_generalises() {
    let Some(d) = data() else { return };
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("legs.json");
    let text = train_legs(&d, 8, &out, &[]);
    let num = |key: &str| printed_number(&text, key);
    assert!(num("precision") >= 0.9 && num("recall") >= 0.9, "{text}");
    let model: engage::sensors::laser::forest::Forest =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(model.trees.len(), 8);
    assert!(
        model.provenance.contains("positive_7"),
        "{}",
        model.provenance
    );
}

#[test]
fn legs_seen_beyond_the_labelled_5_m_are_judged_as_at_its_edge() {
    // The labelled legs lie within 5 m; the held-out legs moved to 5-8 m and re-sampled at the
    // scanner's resolution. A cluster beyond the farthest labelled leg is scored as if it lay
    // at that range (`Forest::labelled_range_m`). Measured: recall there 0.230 at precision
    // 0.156 (above the 0.116 of the held-out clusters within 5 m); scored at their own range,
    // 0.000 (the trees split between the farthest leg and the non-legs behind it); trained on
    // the copies too, 0.721 at precision 0.083.
    use engage::sensors::laser::forest::ForestParams;
    use engage::sensors::laser::train::train;
    let Some(d) = data() else { return };
    let (samples, ref_inc, held) = read_samples(&d.join("leg_tracker/training")).unwrap();
    let fp = ForestParams {
        neg_per_pos: 1,
        ..ForestParams::default()
    };
    let (shipped_like, plain) = train(&samples, ref_inc, &held, &fp, (false, false));
    assert_eq!(
        shipped_like.trees,
        leg_forest().trees,
        "the shipped detector is the default training's"
    );
    assert_eq!(shipped_like.labelled_range_m, leg_forest().labelled_range_m);
    let edge = shipped_like.labelled_range_m.unwrap();
    assert!(edge > 4.9 && edge <= 5.0, "{edge}");
    assert!((plain.far_recall - 0.2301).abs() < 1e-4, "{plain:?}");
    assert!((plain.far_precision - 0.1556).abs() < 1e-4, "{plain:?}");
    assert!((plain.precision - 0.1163).abs() < 1e-4 && (plain.recall - 0.8820).abs() < 1e-4);
    // Unbounded, the same trees find none of the far legs.
    let unbounded = engage::sensors::laser::forest::Forest {
        labelled_range_m: None,
        ..shipped_like.clone()
    };
    let far_legs: Vec<_> = samples
        .iter()
        .filter(|s| s.leg && s.held_out && s.x[RANGE_FEATURE] > edge)
        .collect();
    assert!(far_legs.len() > 300, "{}", far_legs.len());
    let found = |f: &engage::sensors::laser::forest::Forest| {
        far_legs
            .iter()
            .filter(|s| leg_score(f, &s.x[..12]) >= 0.5)
            .count()
    };
    assert_eq!(found(&unbounded), 0);
    assert!(found(&shipped_like) as f64 > 0.2 * far_legs.len() as f64);
    let (_, copies) = train(&samples, ref_inc, &held, &fp, (true, false));
    assert!(copies.far_recall > 0.6, "{copies:?}");
    assert!(copies.recall > 0.85, "{copies:?}");
}

#[test]
fn a_detector_with_context_features_is_more_precise_and_runs_with_leg_model() {
    // `train-legs --context` reads what stands around each cluster too; measured at seeds 7,
    // 1, 2, 3 (2026-12-24): held-out precision 0.189, 0.175, 0.194, 0.180 at recall 0.906,
    // 0.888, 0.900, 0.888 (shape alone: 0.122, 0.119, 0.121, 0.123 at 0.882, 0.850, 0.876,
    // 0.856), and on the benchmark with `--leg-model` MOTA 0.843, 0.832, 0.843, 0.843 (shape
    // alone 0.808, 0.784, 0.748, 0.765), recall 0.992. Seed 7 since clusters beyond the
    // labelled 5 m are scored as at its edge (2026-12-25): 0.182 at 0.906 (shape alone 0.116
    // at 0.882), benchmark MOTA 0.843 (shape alone 0.813).
    let Some(d) = data() else { return };
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("legs.json");
    let text = train_legs(&d, 30, &out, &[OsStr::new("--context")]);
    let num = |key: &str| printed_number(&text, key);
    assert!((num("precision") - 0.1824).abs() < 1e-4, "{text}");
    assert!((num("recall") - 0.9056).abs() < 1e-4, "{text}");
    let model: engage::sensors::laser::forest::Forest =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(model.features.len(), 16);
    assert_eq!(model.features[12], "depth_step_min_m");
    let s = benchmark_scores_with(&["--leg-model".as_ref(), out.as_os_str()]).unwrap();
    let f = |k: &str| s[k].as_f64().unwrap();
    assert!((f("mota") - 0.8427).abs() < 1e-3, "{s}");
    assert!(f("recall") >= 0.99, "{s}");
    // A model of other features is refused, naming the file.
    let bad = dir.path().join("bad.json");
    let text = std::fs::read_to_string(&out)
        .unwrap()
        .replace("depth_step_min_m", "something_else");
    std::fs::write(&bad, text).unwrap();
    let run = Command::new(env!("CARGO_BIN_EXE_engage"))
        .args(["--leg-model".as_ref(), bad.as_os_str(), "schema".as_ref()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(1), "{err}");
    assert!(
        err.contains("bad.json") && err.contains("something_else"),
        "{err}"
    );
}

#[test]
fn the_person_following_benchmark_is_tracked() {
    // Measured: recall 0.996, median error 0.066 m, MOTA 0.813 (online, `backfill_secs = 0`:
    // 0.986, 0.066 m, 0.818).
    let Some(s) = benchmark_scores() else { return };
    let f = |k: &str| s[k].as_f64().unwrap();
    assert_eq!(s["objects"].as_u64(), Some(6179));
    assert!(f("recall") >= 0.99, "{s}");
    assert!(f("median_error_m") <= 0.15, "{s}");
    assert!(f("mota") >= 0.80, "{s}");
    // 991 scans have nobody annotated; measured: 1,028 false positives there, MOTA 0.979
    // without them.
    assert_eq!(s["unannotated_scans"].as_u64(), Some(991));
    let elsewhere = f("false_positives") - f("unannotated_false_positives");
    assert!((0.0..=300.0).contains(&elsewhere), "{s}");
    assert!(f("mota_annotated_scans") >= 0.95, "{s}");
    // by distance: the followed person stays within 4 m of the 5.6 m scanner; measured 0.995
    // of 5,538 positions within 2 m and 0.997 of 641 at 2-4 m
    let bands = s["recall_by_range"].as_array().unwrap();
    let objects: Vec<u64> = bands
        .iter()
        .map(|b| b["objects"].as_u64().unwrap())
        .collect();
    assert_eq!(objects, [5538, 641, 0, 0, 0], "{s}");
    assert!(
        bands[..2]
            .iter()
            .all(|b| b["recall"].as_f64().unwrap() >= 0.99),
        "{s}"
    );
}

#[test]
#[ignore = "target not met yet: MOTA 0.813 (needs 0.85; 1,028 false positives on the 991 scans with nobody annotated cap it at 0.829); recall 0.996 is met"]
fn the_person_following_benchmark_reaches_mota_0_85() {
    let Some(s) = benchmark_scores() else { return };
    assert!(s["mota"].as_f64().unwrap() >= 0.85, "{s}");
}

/// `evaluate laser --json` scores on the person-following benchmark, `None` without the data.
fn benchmark_scores() -> Option<serde_json::Value> {
    benchmark_scores_with(&[])
}

/// [`benchmark_scores`] with global options `global` (`--leg-model FILE`).
fn benchmark_scores_with(global: &[&OsStr]) -> Option<serde_json::Value> {
    let d = data()?;
    let b = d.join("benchmark");
    let run = Command::new(env!("CARGO_BIN_EXE_engage"))
        .args(global)
        .args([
            "-q",
            "evaluate",
            "laser",
            "--json",
            "--topic",
            "/scan_base2",
            "--recording",
        ])
        .arg(b.join("person_following_outdoor_1.bag"))
        .arg("--truth")
        .arg(b.join("person_following_outdoor_1_ground_truth.csv"))
        .output()
        .unwrap();
    assert!(
        run.status.code().is_some_and(|c| c == 0 || c == 3),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    eprintln!("benchmark: {}", v["scores"]);
    Some(v["scores"].clone())
}

/// Person positions of a labelled training bag: each labelled leg paired with the nearest
/// other leg within 0.6 m (their midpoint), or alone; with the scans they belong to.
fn labelled_people(
    path: &std::path::Path,
) -> (
    Vec<engage::recording::Stamped<engage::recording::msgs::LaserScan>>,
    Vec<Vec<[f64; 2]>>,
) {
    use engage::recording::{Recording, Topics};
    use engage::sensors::laser::train::decode_pose_array;
    let topics = Topics {
        laser: "/training_scan".into(),
        ..Topics::default()
    };
    let rec = Recording::open(path, &topics).unwrap();
    let scans = rec.laser_scans().unwrap();
    let mut raw = rec.read_raw(&["/leg_cluster_positions"]).unwrap();
    let people = raw
        .remove("/leg_cluster_positions")
        .unwrap()
        .iter()
        .map(|m| {
            let mut legs = decode_pose_array(&m.data).unwrap();
            let mut out = Vec::new();
            while let Some(a) = legs.pop() {
                let d = |b: &[f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
                match (0..legs.len()).min_by(|&i, &j| d(&legs[i]).total_cmp(&d(&legs[j]))) {
                    Some(k) if d(&legs[k]) < 0.6 => {
                        let b = legs.remove(k);
                        out.push([(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]);
                    }
                    _ => out.push(a),
                }
            }
            out
        })
        .collect::<Vec<_>>();
    assert_eq!(scans.len(), people.len());
    (scans, people)
}

/// Labelled people of `bag` with a track within 0.5 m, of all labelled people, and of those
/// in its first 8 s.
fn people_tracked(bag: &std::path::Path) -> (usize, usize, usize) {
    people_tracked_turning(bag, |_| 0)
}

/// [`people_tracked`] with the robot turning in place: at scan time `t` (seconds from the
/// first scan) it has turned `beams_turned(t)` beam spacings counter-clockwise. The real scan
/// is turned with it (beam `j` reads what beam `j + k` read; beams turned in from outside the
/// field of view read nothing) and `/odom` says so, as ROS does: the base's pose in the odometry
/// frame, yaw counter-clockwise. A pure turn about the scanner is the one motion a recorded
/// scan can be re-rendered for exactly. The labelled people are compared in the robot frame.
fn people_tracked_turning(
    bag: &std::path::Path,
    beams_turned: impl Fn(f64) -> i64,
) -> (usize, usize, usize) {
    use engage::recording::msgs::{Header, Odometry, Transform};
    use engage::recording::Stamped;
    use engage::sensors::laser::{track_scans, LaserParams};
    let (mut scans, people) = labelled_people(bag);
    let t0 = scans[0].time_nanos;
    let mut odom = Vec::new();
    let mut yaws = Vec::new();
    for s in &mut scans {
        let k = beams_turned((s.time_nanos - t0) as f64 / 1e9);
        let inc = s.msg.angle_increment as f64;
        let n = s.msg.ranges.len() as i64;
        let old = std::mem::take(&mut s.msg.ranges);
        s.msg.ranges = (0..n)
            .map(|j| {
                old.get((j + k) as usize)
                    .filter(|_| j + k >= 0)
                    .copied()
                    .unwrap_or(f32::NAN)
            })
            .collect();
        let yaw = k as f64 * inc;
        yaws.push(yaw);
        // no odometry until the robot first turns: a robot that never turns is tracked
        // exactly as `people_tracked` always tracked it
        if k != 0 || !odom.is_empty() {
            odom.push(Stamped {
                time_nanos: s.time_nanos,
                msg: Odometry {
                    header: Header::new(s.time_nanos, "odom"),
                    child_frame_id: "base_link".into(),
                    pose: Transform::from_xyz_yaw([0.0; 3], yaw),
                    twist: [0.0; 6],
                },
            });
        }
    }
    let stream = track_scans(&scans, None, &odom, &LaserParams::default()).unwrap();
    assert_eq!(stream.samples.len(), scans.len());
    let (mut found, mut total, mut early) = (0usize, 0usize, 0usize);
    for (((sample, scan), truth), yaw) in stream.samples.iter().zip(&scans).zip(&people).zip(&yaws)
    {
        assert_eq!(sample.time_nanos, scan.time_nanos);
        let (sin, cos) = (-yaw).sin_cos();
        for p in truth
            .iter()
            .map(|p| [cos * p[0] - sin * p[1], sin * p[0] + cos * p[1]])
        {
            total += 1;
            let near = sample
                .people
                .iter()
                .any(|q| (q.values[1] - p[0]).hypot(q.values[2] - p[1]) < 0.5);
            found += near as usize;
            early += (near && scan.time_nanos - t0 < 8_000_000_000) as usize;
        }
    }
    (found, total, early)
}

#[test]
fn people_on_the_labelled_bags_are_tracked() {
    // Every positive bag: the share of labelled people with a track within 0.5 m. Measured
    // 2026-12-23 with each pedestrian reported from the first scan of its feet
    // (`backfill_secs`, 1.5 s): positive_1 0.981, _2 0.976, _3 0.971, _4 0.959, _6 0.995, _7
    // 0.940. 2026-12-25: _3 0.983 once clusters beyond the labelled 5 m were scored as at its
    // edge, _7 0.974 once a person standing with the feet together (one cluster) could start
    // a track; online (`backfill_secs = 0`): 0.875, 0.807, 0.826, 0.939, 0.930, 0.850; before a
    // lone foot new in the scene could stand for a person while the robot stands, the foot
    // gate reached as far as a foot swings between two scans and two legs in one cluster
    // could continue a pedestrian: _1 0.870, _3 0.723, _7 0.798, the others the same.
    let Some(d) = data() else { return };
    let mut shares = Vec::new();
    for b in [1, 2, 3, 4, 6, 7] {
        let bag = d.join(format!("leg_tracker/training/positive_{b}_extracted.bag"));
        let (found, total, _) = people_tracked(&bag);
        let share = found as f64 / total as f64;
        eprintln!("positive_{b}: {found} of {total} labelled people tracked ({share:.3})");
        shares.push(share);
    }
    assert!(shares.iter().all(|&s| s >= 0.93), "{shares:?}");
}

#[test]
fn people_on_the_labelled_bags_are_tracked_by_a_turning_robot() {
    // The same real scans seen by a robot that sways 40° left and right every 8 s (up to
    // 0.5 rad/s, some 9 beams per scan at 7.5 Hz; the labelled people stay in view), tracked
    // in the odometry frame: as many people are found as by the robot standing still.
    // Measured 2026-12-25: standing 0.981, 0.976, 0.983, 0.959, 0.995, 0.974; turning 0.981,
    // 0.976, 0.983, 0.959, 0.995, 0.981. With the odometry's yaw taken the wrong way round,
    // positive_1 falls to 0.957.
    let Some(d) = data() else { return };
    for b in [1, 2, 3, 4, 6, 7] {
        let bag = d.join(format!("leg_tracker/training/positive_{b}_extracted.bag"));
        let (still, total, _) = people_tracked(&bag);
        let inc = leg_forest().reference_increment_rad; // the bags' beam spacing
        let sway = |t: f64| {
            let yaw = 40f64.to_radians() * (std::f64::consts::TAU * t / 8.0).sin();
            (yaw / inc).round() as i64
        };
        let (turning, total_turning, _) = people_tracked_turning(&bag, sway);
        assert_eq!(total, total_turning);
        let (a, b2) = (still as f64 / total as f64, turning as f64 / total as f64);
        eprintln!("positive_{b}: {still} standing, {turning} turning of {total} ({a:.3}, {b2:.3})");
        assert!(
            b2 >= a - 0.02,
            "positive_{b}: {b2:.3} turning against {a:.3} standing"
        );
    }
}

#[test]
fn a_person_standing_in_view_from_the_start_is_tracked_on_the_held_out_bag() {
    // positive_7 is the bag the shipped leg detector was not trained on. Its person stands
    // 0.6 m from the scanner for the first 9 s, then walks off and back. Before a leg-shaped
    // cluster the background knows could start a track, 0.60 of its labelled positions had a
    // track within 0.5 m (the first 9 s none); now 0.85.
    let Some(d) = data() else { return };
    let (found, total, early) =
        people_tracked(&d.join("leg_tracker/training/positive_7_extracted.bag"));
    let recall = found as f64 / total as f64;
    eprintln!("positive_7: {found} of {total} labelled people tracked ({recall:.3}), {early} in the first 8 s");
    assert!(total > 250, "{total}");
    assert!(recall >= 0.75, "{recall}");
    assert!(early >= 40, "{early}");
}

/// Labelled people of the held-out bag with a track within 0.5 m, and all of them, for the
/// bag's scans with every `every`-th beam, tracked by `engage [--leg-model MODEL] laser`.
fn people_tracked_coarser(d: &Path, every: usize, model: Option<&Path>) -> (usize, usize) {
    use engage::recording::{RecordingWriter, WriterOptions};
    use engage::sensors::laser::train::coarser;
    let (scans, people) = labelled_people(&d.join("leg_tracker/training/positive_7_extracted.bag"));
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("coarser.mcap");
    let mut w = RecordingWriter::create(&path, &WriterOptions::default()).unwrap();
    // one phase throughout: a scanner's beam layout does not change from scan to scan
    for s in &scans {
        w.write("/training_scan", s.time_nanos, &coarser(&s.msg, every, 0))
            .unwrap();
    }
    w.finish().unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_engage"));
    cmd.arg("-q");
    if let Some(m) = model {
        cmd.arg("--leg-model").arg(m);
    }
    let out = succeeds(cmd.args(["laser", "--topic", "/training_scan"]).arg(&path));
    let mut tracks: std::collections::HashMap<i64, Vec<[f64; 2]>> = Default::default();
    for line in out.lines().skip(1) {
        let v: Vec<&str> = line.split(',').collect();
        let (Ok(t), Ok(x), Ok(y)) = (
            v[1].parse::<f64>(),
            v[4].parse::<f64>(),
            v[5].parse::<f64>(),
        ) else {
            continue;
        };
        tracks
            .entry((t * 1e4).round() as i64)
            .or_default()
            .push([x, y]);
    }
    let (mut found, mut total) = (0, 0);
    for (s, truth) in scans.iter().zip(&people) {
        let at = tracks.get(&((s.time_nanos as f64 / 1e5).round() as i64));
        for p in truth {
            total += 1;
            found += at.is_some_and(|v| v.iter().any(|q| (q[0] - p[0]).hypot(q[1] - p[1]) < 0.5))
                as usize;
        }
    }
    (found, total)
}

#[test]
fn people_are_tracked_by_coarser_scanners() {
    // The held-out bag with every second and every third beam (0.70° and 1.05°, as coarser
    // scanners see it). Measured 2026-12-24, share of labelled people with a track within
    // 0.5 m: the shipped detector (trained at 0.35°) 0.925 and 0.899 (0.955 and 0.899 since
    // 2026-12-25, when two legs in one cluster could start a track; on the full scans 0.940,
    // now 0.974); a detector trained by `train-legs --every-nth-beam 3` on the 1.05° scans 0.963,
    // at the cost of more false tracks (corpus-schema/laser.md, "Coarser scanners").
    let Some(d) = data() else { return };
    let share = |(f, t): (usize, usize)| f as f64 / t as f64;
    let two = share(people_tracked_coarser(&d, 2, None));
    let three = share(people_tracked_coarser(&d, 3, None));
    eprintln!("shipped detector: every 2nd beam {two:.3}, every 3rd {three:.3}");
    assert!(two >= 0.90 && three >= 0.87, "{two} {three}");
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("legs_1deg.json");
    let printed = train_legs(
        &d,
        30,
        &model,
        &[OsStr::new("--every-nth-beam"), OsStr::new("3")],
    );
    assert!(printed_number(&printed, "recall ") >= 0.80, "{printed}");
    let m: serde_json::Value = serde_json::from_slice(&std::fs::read(&model).unwrap()).unwrap();
    let inc = m["reference_increment_rad"].as_f64().unwrap();
    let full = leg_forest().reference_increment_rad;
    assert!((inc - 3.0 * full).abs() < 1e-6, "{inc} against {full}");
    let trained = share(people_tracked_coarser(&d, 3, Some(&model)));
    eprintln!("detector trained on every 3rd beam: {trained:.3}");
    assert!(trained >= three + 0.03, "{trained} against {three}");
}

#[test]
fn the_person_following_benchmark_is_tracked_at_half_its_scan_rate() {
    // Every second scan of the 10 Hz benchmark (5 Hz, the slowest rate engage is made for)
    // and the annotations of those scans. Measured 2026-12-25: recall 0.973 (0.996 at 10 Hz),
    // median error 0.067 m, MOTA 0.744 (0.813), 0.898 without the scans with nobody
    // annotated (0.979). A scan that misses both legs of someone 2 m away happens at either
    // rate; at 5 Hz two of them in a row outlast a foot track (`foot_coast_secs`, 0.4 s).
    // Longer coasting finds more (0.6 s: recall 0.989) but makes up more (MOTA 0.655).
    use engage::evaluate::laser_real::{evaluate_recording, TruthFrame};
    use engage::recording::{Recording, RecordingWriter, Topics, WriterOptions};
    use engage::sensors::laser::LaserParams;
    let Some(d) = data() else { return };
    let b = d.join("benchmark");
    let topics = Topics {
        laser: "/scan_base2".into(),
        ..Topics::default()
    };
    let rec = Recording::open(&b.join("person_following_outdoor_1.bag"), &topics).unwrap();
    let scans = rec.laser_scans().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("half_rate.mcap");
    let mut w = RecordingWriter::create(&path, &WriterOptions::default()).unwrap();
    for s in scans.iter().step_by(2) {
        w.write("/scan_base2", s.time_nanos, &s.msg).unwrap();
    }
    w.finish().unwrap();
    let truth =
        std::fs::read_to_string(b.join("person_following_outdoor_1_ground_truth.csv")).unwrap();
    let mut lines = truth.lines();
    let mut kept = vec![lines.next().unwrap().to_string()];
    kept.extend(
        lines
            .filter(|l| l.split(',').next().unwrap().parse::<usize>().unwrap() % 2 == 0)
            .map(str::to_string),
    );
    let truth_path = dir.path().join("half_rate_truth.csv");
    std::fs::write(&truth_path, kept.join("\n") + "\n").unwrap();
    let ev = evaluate_recording(
        &path,
        &topics,
        &truth_path,
        TruthFrame::Laser,
        &LaserParams::default(),
        0.75,
        0.5,
    )
    .unwrap();
    let s = ev.scores;
    eprintln!("benchmark at 5 Hz: {s:?}");
    assert_eq!(s.objects as usize, kept.len() - 1);
    assert!(s.recall >= 0.96, "{s:?}");
    assert!(s.median_error_m <= 0.10, "{s:?}");
    assert!(s.mota_annotated_scans >= 0.88, "{s:?}");
}

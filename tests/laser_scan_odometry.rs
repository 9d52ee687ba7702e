//! The robot's motion from its own scans, for recordings without odometry, on real scans
//! (`../shared/data/laser/` beside the repository; skipped with a note when absent):
//! `negative_2.bag` was recorded by three scanners on one robot driving through empty rooms,
//! with no odometry, and the labelled bags by a scanner standing still.

use std::path::PathBuf;

use engage::recording::msgs::LaserScan;
use engage::recording::{Recording, Stamped, Topics};
use engage::sensors::laser::scan_match::ScanOdometry;
use engage::sensors::laser::{track_scans, LaserParams};

fn data() -> Option<PathBuf> {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data/laser/leg_tracker");
    if d.is_dir() {
        Some(d)
    } else {
        eprintln!("note: {} not found; real laser test skipped", d.display());
        None
    }
}

fn scans(bag: &std::path::Path, topic: &str) -> Vec<Stamped<LaserScan>> {
    let topics = Topics {
        laser: topic.into(),
        ..Topics::default()
    };
    Recording::open(bag, &topics)
        .unwrap()
        .laser_scans()
        .unwrap()
}

/// (time s, heading rad unwrapped, position) of the scanner at each scan.
fn path(scans: &[Stamped<LaserScan>]) -> (Vec<(f64, f64, [f64; 2])>, ScanOdometry) {
    let mut odo = ScanOdometry::default();
    let mut out: Vec<(f64, f64, [f64; 2])> = Vec::new();
    for s in scans {
        let pose = odo.track(&s.msg);
        let mut th = pose.a[1][0].atan2(pose.a[0][0]);
        if let Some(&(_, last, _)) = out.last() {
            th = last + (th - last + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
        }
        out.push((s.time_nanos as f64 / 1e9, th, pose.t));
    }
    (out, odo)
}

fn heading_at(p: &[(f64, f64, [f64; 2])], t: f64) -> Option<f64> {
    let k = p.partition_point(|x| x.0 < t);
    if k == 0 || k >= p.len() {
        return None;
    }
    let (a, b) = (p[k - 1], p[k]);
    let w = (t - a.0) / (b.0 - a.0);
    Some(a.1 + w * (b.1 - a.1))
}

#[test]
fn three_scanners_on_one_robot_agree_on_how_it_turned() {
    let Some(d) = data() else { return };
    let bag = d.join("training/negative_2.bag");
    let paths: Vec<_> = ["/left_scan", "/right_scan", "/rear_scan"]
        .iter()
        .map(|t| path(&scans(&bag, t)))
        .collect();
    let (left, _) = &paths[0];
    let turned = left.iter().map(|x| x.1).fold(f64::MIN, f64::max)
        - left.iter().map(|x| x.1).fold(f64::MAX, f64::min);
    // The robot turned through rooms: the test measures something.
    assert!(turned > 1.0, "heading spans only {turned} rad");
    for (name, (other, odo)) in ["right", "rear"].iter().zip(&paths[1..]) {
        assert!(
            odo.failed * 20 < odo.matched,
            "{name}: {} failed",
            odo.failed
        );
        let diffs: Vec<f64> = left
            .iter()
            .filter_map(|&(t, th, _)| {
                let o = heading_at(other, t)?;
                Some((th - left[0].1) - (o - other[0].1))
            })
            .collect();
        let rms = (diffs.iter().map(|d| d * d).sum::<f64>() / diffs.len() as f64).sqrt();
        let worst = diffs.iter().fold(0.0f64, |m, d| m.max(d.abs()));
        eprintln!(
            "left against {name}: heading difference RMS {:.2}°, worst {:.2}° over {:.0}° of turning, {} scans",
            rms.to_degrees(),
            worst.to_degrees(),
            turned.to_degrees(),
            diffs.len()
        );
        assert!(diffs.len() > 400, "{}", diffs.len());
        // Wheel odometry drifts in heading by a few per cent of the turning; scan matching of
        // each scanner alone should stay within 1 % (RMS) and 2 % (worst) of it.
        assert!(
            rms < 0.01 * turned && worst < 0.02 * turned,
            "{rms} {worst} of {turned}"
        );
    }
}

#[test]
fn a_scanner_standing_still_is_found_standing() {
    let Some(d) = data() else { return };
    for b in [1, 2, 3, 4, 6, 7] {
        let bag = d.join(format!("training/positive_{b}_extracted.bag"));
        let (p, odo) = path(&scans(&bag, "/training_scan"));
        let worst = p
            .iter()
            .map(|x| x.2[0].hypot(x.2[1]))
            .fold(0.0f64, f64::max);
        let turn = p.iter().map(|x| x.1.abs()).fold(0.0f64, f64::max);
        eprintln!(
            "positive_{b}: {} scans where the first was, {} matched, {:.3} m from it at most, {:.2}°",
            odo.still,
            odo.matched,
            worst,
            turn.to_degrees()
        );
        assert!(worst < 0.03 && turn.to_degrees() < 0.5, "{worst} {turn}");
    }
}

#[test]
fn a_robot_without_odometry_makes_fewer_false_tracks_in_an_empty_room() {
    let Some(d) = data() else { return };
    let bag = d.join("training/negative_2.bag");
    let off = LaserParams {
        scan_odometry: false,
        ..LaserParams::default()
    };
    for topic in ["/left_scan", "/right_scan", "/rear_scan"] {
        let s = scans(&bag, topic);
        let per_scan = |p: &LaserParams| {
            let stream = track_scans(&s, None, &[], p).unwrap();
            let rows: usize = stream.samples.iter().map(|x| x.people.len()).sum();
            rows as f64 / stream.samples.len() as f64
        };
        let (with, without) = (per_scan(&LaserParams::default()), per_scan(&off));
        eprintln!("{topic}: false tracks per scan {without:.2} taken as standing, {with:.2} with its motion from the scans");
        // nobody is in view: every track is false
        assert!(with < 0.9 * without, "{with} against {without}");
    }
}

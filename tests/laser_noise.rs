//! The simulated laser's range noise against real scanners' (`../shared/data/laser/`, the
//! `leg_tracker` recordings of a static 0.35° scanner; skipped with a note when absent).
//!
//! One estimator for both: each beam's median range over the recording is the static scene
//! there; the returns within 5 cm of it are that surface seen again, and their deviations
//! from it give the noise (robust σ = 1.4826 × the median absolute deviation) and its
//! correlation between neighbouring beams. People walking through a beam fall outside the
//! 5 cm and do not count. `corpus-schema/simulation.md` (*Profiles*) quotes these figures.

use std::path::{Path, PathBuf};

mod common;
use common::engage;

use engage::recording::{Recording, Topics};

fn data() -> Option<PathBuf> {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data/laser/leg_tracker");
    if d.is_dir() {
        Some(d)
    } else {
        eprintln!(
            "note: {} not found; real laser noise test skipped",
            d.display()
        );
        None
    }
}

/// Noise of the returns on the static scene between `lo` and `hi` metres.
#[derive(Debug)]
struct Noise {
    /// Robust standard deviation, metres.
    sigma_m: f64,
    /// Correlation of the deviations of neighbouring beams, and of beams two apart.
    corr1: f64,
    corr2: f64,
    samples: usize,
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn corr(pairs: &[(f64, f64)]) -> f64 {
    let n = pairs.len() as f64;
    let (ma, mb) = (
        pairs.iter().map(|p| p.0).sum::<f64>() / n,
        pairs.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (a, b) in pairs {
        sab += (a - ma) * (b - mb);
        saa += (a - ma).powi(2);
        sbb += (b - mb).powi(2);
    }
    sab / (saa * sbb).sqrt()
}

fn noise_of(path: &Path, topic: &str, lo: f64, hi: f64) -> Noise {
    let topics = Topics {
        laser: topic.into(),
        ..Topics::default()
    };
    let rec = Recording::open(path, &topics).unwrap();
    let scans = rec.laser_scans().unwrap();
    assert!(
        scans.len() > 100,
        "{}: {} scans",
        path.display(),
        scans.len()
    );
    let n = scans[0].msg.ranges.len();
    let valid = |r: f32, min: f32, max: f32| r.is_finite() && r > min.max(0.05) && r < max;
    let med: Vec<f64> = (0..n)
        .map(|i| {
            let mut v: Vec<f64> = scans
                .iter()
                .filter(|s| s.msg.ranges.len() == n)
                .map(|s| s.msg.ranges[i])
                .filter(|&r| valid(r, scans[0].msg.range_min, scans[0].msg.range_max))
                .map(f64::from)
                .collect();
            if v.len() * 2 < scans.len() {
                f64::NAN
            } else {
                median(&mut v)
            }
        })
        .collect();
    let dev = |s: &engage::recording::msgs::LaserScan, i: usize| -> Option<f64> {
        let r = s.ranges[i];
        let m = med[i];
        (m >= lo && m < hi && valid(r, s.range_min, s.range_max))
            .then(|| f64::from(r) - m)
            .filter(|d| d.abs() < 0.05)
    };
    let (mut devs, mut lag1, mut lag2) = (Vec::new(), Vec::new(), Vec::new());
    for s in scans.iter().filter(|s| s.msg.ranges.len() == n) {
        for i in 0..n {
            let Some(d) = dev(&s.msg, i) else { continue };
            devs.push(d);
            if let Some(e) = (i + 1 < n).then(|| dev(&s.msg, i + 1)).flatten() {
                lag1.push((d, e));
            }
            if let Some(e) = (i + 2 < n).then(|| dev(&s.msg, i + 2)).flatten() {
                lag2.push((d, e));
            }
        }
    }
    let samples = devs.len();
    let centre = median(&mut devs.clone());
    let mut abs: Vec<f64> = devs.iter().map(|d| (d - centre).abs()).collect();
    Noise {
        sigma_m: 1.4826 * median(&mut abs),
        corr1: corr(&lag1),
        corr2: corr(&lag2),
        samples,
    }
}

#[test]
fn the_simulated_laser_noise_is_the_real_scanners_noise() {
    let Some(d) = data() else { return };
    // Real: three labelled recordings and the stationary demo, static scene at 1–6 m.
    let real: Vec<Noise> = [
        ("training/positive_1_extracted.bag", "/training_scan"),
        ("training/positive_4_extracted.bag", "/training_scan"),
        ("training/positive_7_extracted.bag", "/training_scan"),
        ("demos/demo_stationary_simple_environment.bag", "/scan"),
    ]
    .iter()
    .map(|(f, t)| {
        let n = noise_of(&d.join(f), t, 1.0, 6.0);
        eprintln!("real {f}: {n:?}");
        assert!(n.samples > 10_000, "{f}: {n:?}");
        n
    })
    .collect();
    // What the simulator's numbers rest on: a few millimetres, correlated between neighbours.
    for n in &real {
        assert!(n.sigma_m > 0.002 && n.sigma_m < 0.007, "{n:?}");
        assert!(n.corr1 > 0.3 && n.corr1 < 0.7, "{n:?}");
    }
    let mut sig: Vec<f64> = real.iter().map(|n| n.sigma_m).collect();
    let real_sigma = median(&mut sig);
    let mut c1: Vec<f64> = real.iter().map(|n| n.corr1).collect();
    let real_corr = median(&mut c1);
    let mut c2: Vec<f64> = real.iter().map(|n| n.corr2).collect();
    let real_corr2 = median(&mut c2);

    // Simulated: the realistic world with the robot at home, the same estimator.
    let dir = tempfile::tempdir().unwrap();
    let sim = engage(&[
        "-q",
        "simulate",
        "--config",
        "experiments/sim/tiny.toml",
        "--profile",
        "realistic",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(sim.status.success(), "{sim:?}");
    let s = noise_of(&dir.path().join("recordings/S01.mcap"), "/scan", 1.0, 6.0);
    eprintln!("simulated: {s:?}; real: sigma {real_sigma:.4} m, corr {real_corr:.3}");
    assert!(s.samples > 10_000, "{s:?}");
    assert!(
        s.sigma_m > 0.7 * real_sigma && s.sigma_m < 1.4 * real_sigma,
        "simulated sigma {} m against the real scanners' {real_sigma} m",
        s.sigma_m
    );
    assert!(
        (s.corr1 - real_corr).abs() < 0.15,
        "simulated neighbour correlation {} against the real {real_corr}",
        s.corr1
    );
    assert!(
        (s.corr2 - real_corr2).abs() < 0.2,
        "simulated correlation two beams apart {} against the real {real_corr2}",
        s.corr2
    );
}

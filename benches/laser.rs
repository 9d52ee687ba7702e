//! `cargo bench --bench laser`: throughput of the laser pedestrian tracker (background
//! subtraction, clusters, leg detector, Kalman tracking, feet pairing) on ray-cast 1081-beam
//! scans of a room with three walkers, on the same room seen by a 768-beam 270° scanner, and,
//! when `../shared/data/laser/` is beside the repository, on the real 768-beam scans of the
//! `leg_tracker` training bags; as scans per second on one core and as a multiple of the
//! laser's 12.5 Hz. With `ENGAGE_BENCH_CORPUS=DIR`, also times the tracker on the scans of
//! DIR/recordings/*.mcap.

use std::time::Instant;

use engage::recording::msgs::{Header, LaserScan};
use engage::recording::{Recording, Stamped, Topics};
use engage::sensors::laser::{laser_mount, track_scans, LaserParams};

#[path = "../src/sensors/laser/testscene.rs"]
mod testscene;

use testscene::{Scene, Walker};

fn scans_of(scene: &Scene, frames: &[testscene::Frame]) -> Vec<Stamped<LaserScan>> {
    frames
        .iter()
        .map(|f| Stamped {
            time_nanos: f.time_nanos,
            msg: LaserScan {
                header: Header::new(f.time_nanos, "laser"),
                angle_min: scene.angle_min as f32,
                angle_max: (scene.angle_min + (scene.beams - 1) as f64 * scene.angle_increment)
                    as f32,
                angle_increment: scene.angle_increment as f32,
                scan_time: scene.period_s as f32,
                range_min: 0.02,
                range_max: scene.range_max as f32,
                ranges: f.ranges.clone(),
                ..Default::default()
            },
        })
        .collect()
}

fn time<F: FnMut() -> usize>(what: &str, n_scans: usize, mut f: F) {
    let mut best = f64::INFINITY;
    let mut people = 0;
    for _ in 0..5 {
        let t0 = Instant::now();
        people = f();
        best = best.min(t0.elapsed().as_secs_f64());
    }
    let rate = n_scans as f64 / best;
    println!(
        "laser {what}: {n_scans} scans in {:.3} s (best of 5): {:.0} scans/s per core, {:.0}x real time at 12.5 Hz ({people} pedestrian rows)",
        best,
        rate,
        rate / 12.5
    );
}

fn main() {
    let walkers = vec![
        Walker::new(vec![
            (0.5, 2.0, -5.5),
            (9.7, 2.0, 5.5),
            (12.0, 4.5, 4.0),
            (21.0, 4.5, -5.0),
        ]),
        Walker::new(vec![
            (2.0, 5.5, 3.0),
            (6.0, 1.0, 0.5),
            (26.0, 1.0, 0.5),
            (30.0, 4.0, -5.5),
        ]),
        Walker::new(vec![
            (0.0, -2.0, -5.5),
            (8.0, 4.0, 5.5),
            (16.0, -2.0, -5.5),
            (24.0, 4.0, 5.5),
        ]),
    ];
    let scene = Scene::room(walkers);
    let frames = scene.render(2500, 7);
    let scans = scans_of(&scene, &frames);
    let params = LaserParams::default();
    time("synthetic (3 walkers, 1081 beams)", scans.len(), || {
        let s = track_scans(&scans, None, &[], &params).expect("valid params");
        s.samples.iter().map(|x| x.people.len()).sum()
    });
    let mut scene768 = scene.clone();
    scene768.beams = 768;
    scene768.angle_increment = 270f64.to_radians() / 767.0;
    let frames768 = scene768.render(2500, 7);
    let scans768 = scans_of(&scene768, &frames768);
    time(
        "synthetic (3 walkers, 768 beams over 270°)",
        scans768.len(),
        || {
            let s = track_scans(&scans768, None, &[], &params).expect("valid params");
            s.samples.iter().map(|x| x.people.len()).sum()
        },
    );
    let training = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data/laser/leg_tracker/training");
    if training.is_dir() {
        let topics = Topics {
            laser: "/training_scan".into(),
            ..Topics::default()
        };
        let bags: Vec<Vec<Stamped<LaserScan>>> = (1..=7)
            .map(|k| training.join(format!("positive_{k}_extracted.bag")))
            .filter(|p| p.exists())
            .map(|p| {
                Recording::open(&p, &topics)
                    .and_then(|r| r.laser_scans())
                    .expect("training bag")
            })
            .collect();
        let n: usize = bags.iter().map(Vec::len).sum();
        time("real leg_tracker scans (768 beams over 270°)", n, || {
            bags.iter()
                .map(|b| {
                    track_scans(b, None, &[], &params)
                        .expect("valid")
                        .samples
                        .iter()
                        .map(|x| x.people.len())
                        .sum::<usize>()
                })
                .sum()
        });
    }
    if let Ok(dir) = std::env::var("ENGAGE_BENCH_CORPUS") {
        let rec_dir = std::path::Path::new(&dir).join("recordings");
        let mut sessions = Vec::new();
        let mut paths: Vec<_> = std::fs::read_dir(&rec_dir)
            .expect("DIR/recordings")
            .filter_map(|e| e.ok())
            .map(|e| e.path())
            .collect();
        paths.sort();
        for p in paths
            .into_iter()
            .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
        {
            let rec = Recording::open(&p, &Topics::default()).expect("recording");
            let scans = rec.laser_scans().expect("scans");
            let tf = rec.static_transforms().expect("tf");
            let frame = scans
                .first()
                .map(|s| s.msg.header.frame_id.clone())
                .unwrap_or_default();
            sessions.push((scans, laser_mount(&tf, &frame)));
        }
        let n: usize = sessions.iter().map(|s| s.0.len()).sum();
        time(
            &format!("corpus {dir} ({} sessions)", sessions.len()),
            n,
            || {
                sessions
                    .iter()
                    .map(|(s, m)| {
                        track_scans(s, m.as_ref(), &[], &params)
                            .expect("valid")
                            .samples
                            .iter()
                            .map(|x| x.people.len())
                            .sum::<usize>()
                    })
                    .sum()
            },
        );
    }
}

//! `cargo bench --bench body`: throughput of the body extractor (skeleton frames with two
//! tracked bodies to the 81 per-person values), as frames per second and as a multiple of
//! the Kinect's 30 Hz, one core. With `ENGAGE_SIM_DIR=DIR` (a corpus written by
//! `engage simulate`), also the errors against its truth.

use std::time::Instant;

use engage::recording::msgs::{
    body_state, joint_state, Body, Header, Joint, Skeletons, Transform, KINECT_JOINTS,
};
use engage::recording::Stamped;
use engage::sensors::body::BodyExtractor;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn body(rng: &mut ChaCha8Rng, id: u32) -> Body {
    let mut joints = [Joint::default(); KINECT_JOINTS];
    let (cx, cz) = (rng.gen_range(-1.0..1.0), rng.gen_range(1.0..3.5));
    for (i, j) in joints.iter_mut().enumerate() {
        *j = Joint {
            x: cx + rng.gen_range(-0.3..0.3),
            y: 1.0 - i as f32 * 0.1,
            z: cz + rng.gen_range(-0.1..0.1),
            state: if rng.gen_bool(0.9) {
                joint_state::TRACKED
            } else {
                joint_state::INFERRED
            },
        };
    }
    Body {
        tracking_id: id,
        tracking_state: body_state::TRACKED,
        joints,
    }
}

fn main() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let n = 30 * 600; // ten minutes at 30 Hz
    let frames: Vec<Stamped<Skeletons>> = (0..n)
        .map(|k| Stamped {
            time_nanos: k as i64 * 33_333_333,
            msg: Skeletons {
                header: Header::new(0, "kinect"),
                bodies: vec![body(&mut rng, 1), body(&mut rng, 2)],
            },
        })
        .collect();
    let ex = BodyExtractor::default();
    let tf = Transform::from_xyz_yaw([0.05, 0.0, 1.1], 0.0);
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let t0 = Instant::now();
        std::hint::black_box(ex.stream(&frames, &tf));
        best = best.min(t0.elapsed().as_secs_f64());
    }
    println!(
        "body extractor, {n} frames x 2 skeletons (best of 5): {:.1} ms, {:.0} frames/s, {:.0}x real time at 30 Hz",
        best * 1e3,
        n as f64 / best,
        n as f64 / best / 30.0
    );
    if let Ok(dir) = std::env::var("ENGAGE_SIM_DIR") {
        match engage::evaluate::body::evaluate_body(std::path::Path::new(&dir), &Default::default())
        {
            Ok(e) => println!(
                "{}",
                serde_json::to_string_pretty(&e).expect("serialisable")
            ),
            Err(e) => println!("evaluation on {dir} failed: {e}"),
        }
    }
}

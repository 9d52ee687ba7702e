//! Hand-checked skeletons: known segment yaws give those rotations and torques; tracking
//! states and NaN joints follow the documented policy; people land in the robot frame.

use super::*;
use crate::recording::msgs::{joint, joint_state, Body, Header, Joint, KINECT_JOINTS};
use crate::recording::Stamped;

/// A standing skeleton centred at (`x`, `z`) in the SDK frame whose stance, hips and
/// shoulders are turned by the given yaws: each segment's right-hand direction is
/// (cos ψ, 0, sin ψ), so its `rot` must come out as ψ (the torso follows from hips and
/// shoulders).
fn skeleton(x: f64, z: f64, yaws: [f64; 3]) -> Body {
    let mut j = [Joint {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        state: joint_state::TRACKED,
    }; KINECT_JOINTS];
    let mut put = |i: usize, half_width: f64, y: f64, yaw: f64, side: f64| {
        j[i] = Joint {
            x: (x + side * half_width * yaw.cos()) as f32,
            y: y as f32,
            z: (z + side * half_width * yaw.sin()) as f32,
            state: joint_state::TRACKED,
        };
    };
    let [stance, hip, shoulder] = yaws;
    put(joint::ANKLE_LEFT, 0.12, -0.9, stance, -1.0);
    put(joint::ANKLE_RIGHT, 0.12, -0.9, stance, 1.0);
    put(joint::FOOT_LEFT, 0.12, -0.95, stance, -1.0);
    put(joint::FOOT_RIGHT, 0.12, -0.95, stance, 1.0);
    put(joint::HIP_LEFT, 0.15, 0.0, hip, -1.0);
    put(joint::HIP_RIGHT, 0.15, 0.0, hip, 1.0);
    put(joint::SHOULDER_LEFT, 0.15, 0.45, shoulder, -1.0);
    put(joint::SHOULDER_RIGHT, 0.15, 0.45, shoulder, 1.0);
    for (i, y) in [
        (joint::HIP_CENTER, 0.0),
        (joint::SPINE, 0.2),
        (joint::SHOULDER_CENTER, 0.45),
        (joint::HEAD, 0.65),
    ] {
        j[i] = Joint {
            x: x as f32,
            y: y as f32,
            z: z as f32,
            state: joint_state::TRACKED,
        };
    }
    for i in [
        joint::ELBOW_LEFT,
        joint::WRIST_LEFT,
        joint::HAND_LEFT,
        joint::KNEE_LEFT,
    ] {
        j[i] = Joint {
            x: (x - 0.2) as f32,
            y: 0.1,
            z: z as f32,
            state: joint_state::TRACKED,
        };
    }
    for i in [
        joint::ELBOW_RIGHT,
        joint::WRIST_RIGHT,
        joint::HAND_RIGHT,
        joint::KNEE_RIGHT,
    ] {
        j[i] = Joint {
            x: (x + 0.2) as f32,
            y: 0.1,
            z: z as f32,
            state: joint_state::TRACKED,
        };
    }
    Body {
        tracking_id: 5,
        tracking_state: body_state::TRACKED,
        joints: j,
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() < tol
}

#[test]
fn known_yaws_give_rotations_and_torques() {
    let d = std::f64::consts::PI / 180.0;
    let f = body_features(&skeleton(0.3, 2.0, [10.0 * d, 25.0 * d, 40.0 * d])).unwrap();
    assert!(
        close(f.segments[0].rot, 10.0 * d, 1e-6),
        "stance {}",
        f.segments[0].rot / d
    );
    assert!(
        close(f.segments[1].rot, 25.0 * d, 1e-6),
        "hip {}",
        f.segments[1].rot / d
    );
    assert!(
        close(f.segments[3].rot, 40.0 * d, 1e-6),
        "shoulder {}",
        f.segments[3].rot / d
    );
    // torso = direction of the mid-points of (shoulder, hip) pairs; hip 25°, shoulder 40°
    // at equal half-widths: the mean of the two unit directions, i.e. 32.5°.
    assert!(
        close(f.segments[2].rot, 32.5 * d, 1e-6),
        "torso {}",
        f.segments[2].rot / d
    );
    assert!(close(f.torques[0], 15.0 * d, 1e-6));
    assert!(close(f.torques[1], 7.5 * d, 1e-6));
    assert!(close(f.torques[2], 7.5 * d, 1e-6));
    // centres: the hips' midpoint is the skeleton centre
    assert!(close(f.segments[1].centre[0], 0.3, 1e-6) && close(f.segments[1].centre[2], 2.0, 1e-6));
    assert!(close(f.segments[0].centre[1], -0.9, 1e-6));
    assert!(close(f.skl_dist, 2.0, 1e-6));
    let v = f.pose_values();
    assert!(close(v[3], 10.0 * d, 1e-6) && close(v[16], 15.0 * d, 1e-6) && close(v[19], 2.0, 1e-6));
}

#[test]
fn facing_the_sensor_is_zero_and_right_side_away_is_positive() {
    // right point on the sensor's left (+x), same depth: 0
    assert!(close(
        segment_rot([-0.2, 0.0, 2.0], [0.2, 0.0, 2.0]),
        0.0,
        1e-12
    ));
    // right point farther from the sensor: positive
    assert!(segment_rot([-0.2, 0.0, 2.0], [0.2, 0.0, 2.1]) > 0.0);
    // back to the sensor: ±π, wrapped into (−π, π]
    assert!(close(
        segment_rot([0.2, 0.0, 2.0], [-0.2, 0.0, 2.0]),
        std::f64::consts::PI,
        1e-12
    ));
}

#[test]
fn torques_wrap_across_pi() {
    let d = std::f64::consts::PI / 180.0;
    let f = body_features(&skeleton(0.0, 2.0, [170.0 * d, -170.0 * d, -170.0 * d])).unwrap();
    assert!(
        close(f.torques[0], 20.0 * d, 1e-6),
        "hipTorque {}",
        f.torques[0] / d
    );
    assert!(close(
        wrap_angle(3.0 * std::f64::consts::PI),
        std::f64::consts::PI,
        1e-12
    ));
    assert!(close(
        wrap_angle(-std::f64::consts::PI),
        std::f64::consts::PI,
        1e-12
    ));
}

#[test]
fn nan_joint_skips_the_body_and_is_counted() {
    let mut b = skeleton(0.0, 2.0, [0.0; 3]);
    b.joints[joint::WRIST_LEFT].y = f32::NAN;
    assert!(matches!(
        body_features(&b),
        Err(SkeletonSkip::NonFinite {
            name: "WristLeft",
            ..
        })
    ));
    let good = skeleton(0.5, 2.5, [0.0; 3]);
    let frames = vec![Stamped {
        time_nanos: 7,
        msg: Skeletons {
            header: Header::new(0, "kinect"),
            bodies: vec![b, good],
        },
    }];
    let s = BodyExtractor::default().stream(&frames, &Transform::default());
    assert_eq!(s.skipped.len(), 1);
    assert!(s.skipped[0].reason.contains("WristLeft"));
    assert_eq!(s.samples[0].scene, vec![1.0]);
    assert_eq!(s.samples[0].people.len(), 1);
    assert!(s.samples[0].people[0].values.iter().all(|v| v.is_finite()));
}

#[test]
fn untracked_and_inferred_joints_follow_the_policy() {
    let d = std::f64::consts::PI / 180.0;
    let mut b = skeleton(0.0, 2.0, [20.0 * d, 0.0, 0.0]);
    // ankles lost: the stance falls back to the feet, flagged
    b.joints[joint::ANKLE_LEFT].state = joint_state::NOT_TRACKED;
    // an inferred shoulder is used and flags the shoulder (and torso) segment
    b.joints[joint::SHOULDER_RIGHT].state = joint_state::INFERRED;
    // hips lost: hip and torso neutral, their torques neutral
    b.joints[joint::HIP_LEFT].state = joint_state::NOT_TRACKED;
    // head inferred: left out of skl_dist
    b.joints[joint::HEAD].state = joint_state::INFERRED;
    b.joints[joint::HEAD].z = 9.0;
    let f = body_features(&b).unwrap();
    assert!(
        f.segments[0].valid && f.segments[0].inferred && close(f.segments[0].rot, 20.0 * d, 1e-6)
    );
    assert!(!f.segments[1].valid && f.segments[1].rot == 0.0 && f.segments[1].centre == [0.0; 3]);
    assert!(!f.segments[2].valid);
    assert!(f.segments[3].valid && f.segments[3].inferred);
    assert_eq!(f.torques, [0.0, 0.0, 0.0]);
    assert_eq!(f.joints[joint::ANKLE_LEFT], [0.0; 3]);
    assert!(close(f.skl_dist, 2.0, 1e-6));
    assert_eq!((f.joints_inferred, f.joints_not_tracked), (2, 2));
    assert_eq!(f.segments_inferred(), 1 | 8);
}

#[test]
fn people_are_placed_in_the_robot_frame() {
    use crate::recording::msgs::TransformStamped;
    // Kinect 1.2 m up, 0.1 m forward, turned 90° left: a person 2 m in front of the Kinect
    // is 2 m to the robot's left.
    let tf = vec![TransformStamped {
        header: Header::new(0, "base_link"),
        child_frame_id: "kinect".into(),
        transform: Transform::from_xyz_yaw([0.1, 0.0, 1.2], std::f64::consts::FRAC_PI_2),
    }];
    let k = pose_in_robot(&tf, "kinect");
    let frames = vec![Stamped {
        time_nanos: 0,
        msg: Skeletons {
            header: Header::new(0, "kinect"),
            bodies: vec![skeleton(0.0, 2.0, [0.0; 3])],
        },
    }];
    let s = BodyExtractor::default().stream(&frames, &k);
    let p = &s.samples[0].people[0];
    assert!(close(
        p.bearing_rad.unwrap(),
        std::f64::consts::FRAC_PI_2 - (0.1f64).atan2(2.0),
        1e-6
    ));
    assert!(close(p.distance_m.unwrap(), (0.01f64 + 4.0).sqrt(), 1e-6));
    assert_eq!(s.person_columns.len(), 1 + 60 + 20 + EXTRA_COLUMNS.len());
    assert_eq!(s.person_columns[61], "stancePose_x");
    assert_eq!(p.values[0], 5.0);
    // absent transform: identity
    assert_eq!(pose_in_robot(&[], "kinect"), Transform::default());
    // chained transforms compose
    let chain = vec![
        TransformStamped {
            header: Header::new(0, "head"),
            child_frame_id: "kinect".into(),
            transform: Transform::from_xyz_yaw([1.0, 0.0, 0.0], 0.0),
        },
        TransformStamped {
            header: Header::new(0, "base_link"),
            child_frame_id: "head".into(),
            transform: Transform::from_xyz_yaw([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2),
        },
    ];
    let c = pose_in_robot(&chain, "kinect").apply([0.0; 3]);
    assert!(close(c[0], 0.0, 1e-12) && close(c[1], 1.0, 1e-12) && close(c[2], 1.0, 1e-12));
}

#[test]
fn catalogue_names_match() {
    let cat = crate::catalogue::catalogue();
    let cols = person_columns();
    for c in &cols[..81] {
        assert!(cat.index_of(c).is_some(), "{c} not in the catalogue");
    }
    let idx: Vec<usize> = cols[..81]
        .iter()
        .map(|c| cat.index_of(c).unwrap())
        .collect();
    assert!(idx.windows(2).all(|w| w[1] == w[0] + 1), "catalogue order");
}

/// A person 2.2 m from the sensor, stance and hips turned by `yaw`, straight legs (knee
/// halfway between hip and ankle), with the Kinect's errors: 1.5 cm on tracked joints,
/// 10 cm on the inferred ankles and feet.
fn noisy_standing(yaw: f64, rng: &mut rand_chacha::ChaCha8Rng) -> Body {
    use rand_distr::{Distribution, Normal};
    let mut b = skeleton(0.2, 2.2, [yaw, yaw, yaw]);
    for (knee, hip, ankle) in [
        (joint::KNEE_LEFT, joint::HIP_LEFT, joint::ANKLE_LEFT),
        (joint::KNEE_RIGHT, joint::HIP_RIGHT, joint::ANKLE_RIGHT),
    ] {
        let (h, a) = (b.joints[hip], b.joints[ankle]);
        b.joints[knee] = Joint {
            x: (h.x + a.x) / 2.0,
            y: (h.y + a.y) / 2.0,
            z: (h.z + a.z) / 2.0,
            state: joint_state::TRACKED,
        };
    }
    let tracked = Normal::new(0.0, 0.015).unwrap();
    let inferred = Normal::new(0.0, 0.10).unwrap();
    for (i, j) in b.joints.iter_mut().enumerate() {
        let feet = matches!(
            i,
            joint::ANKLE_LEFT | joint::ANKLE_RIGHT | joint::FOOT_LEFT | joint::FOOT_RIGHT
        );
        let n = if feet { &inferred } else { &tracked };
        j.x += n.sample(rng) as f32;
        j.y += n.sample(rng) as f32;
        j.z += n.sample(rng) as f32;
        if feet {
            j.state = joint_state::INFERRED;
        }
    }
    b
}

#[test]
fn stance_with_inferred_ankles_stays_within_5_degrees() {
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
    let raw = StanceParams {
        combine: false,
        ..StanceParams::default()
    };
    let (mut combined, mut reported) = (Vec::new(), Vec::new());
    for k in 0..400 {
        let yaw = (-40.0 + 0.2 * k as f64).to_radians();
        let b = noisy_standing(yaw, &mut rng);
        let f = body_features(&b).unwrap();
        assert!(f.segments[0].valid && f.segments[0].inferred);
        combined.push(wrap_angle(f.segments[0].rot - yaw).abs().to_degrees());
        let r = body_features_with(&b, &raw).unwrap();
        reported.push(wrap_angle(r.segments[0].rot - yaw).abs().to_degrees());
        // the centre stays near the true ankles' midpoint (0.2, -0.9, 2.2)
        let c = f.segments[0].centre;
        assert!((c[0] - 0.2).hypot(c[2] - 2.2) < 0.15, "{c:?}");
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (mc, mr) = (median(combined), median(reported));
    assert!(mc <= 5.0, "combined stance median error {mc:.2}°");
    assert!(mr > 10.0, "the inferred ankles alone: {mr:.2}°");
}

#[test]
fn sitting_legs_hang_below_the_knees() {
    // thighs horizontal toward the sensor, knees 0.4 m in front of the hips, shanks
    // vertical: the extrapolated ankles are under the knees, not 0.4 m further on
    let d = std::f64::consts::PI / 180.0;
    let mut b = skeleton(0.0, 2.5, [30.0 * d, 30.0 * d, 30.0 * d]);
    for (knee, hip) in [
        (joint::KNEE_LEFT, joint::HIP_LEFT),
        (joint::KNEE_RIGHT, joint::HIP_RIGHT),
    ] {
        let h = b.joints[hip];
        b.joints[knee] = Joint {
            x: h.x,
            y: h.y,
            z: h.z - 0.4,
            state: joint_state::TRACKED,
        };
    }
    for i in [
        joint::ANKLE_LEFT,
        joint::ANKLE_RIGHT,
        joint::FOOT_LEFT,
        joint::FOOT_RIGHT,
    ] {
        b.joints[i].state = joint_state::NOT_TRACKED;
    }
    let f = body_features(&b).unwrap();
    let s = f.segments[0];
    assert!(s.valid && s.inferred);
    assert!(close(s.rot, 30.0 * d, 1e-4), "{}", s.rot / d);
    assert!(
        close(s.centre[2], 2.1, 1e-4) && close(s.centre[1], -0.4, 1e-4),
        "{:?}",
        s.centre
    );
}

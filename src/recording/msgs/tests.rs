//! Round trips of every message type through CDR.

use super::*;

fn round_trip<T: RosMessage + PartialEq + std::fmt::Debug>(m: T) {
    let bytes = m.encode();
    assert_eq!(T::decode(&bytes).unwrap(), m);
    // a truncated payload must fail, not panic
    for cut in [5, bytes.len() / 2, bytes.len() - 1] {
        if cut < bytes.len() {
            let _ = T::decode(&bytes[..cut]);
        }
    }
}

#[test]
fn messages_round_trip() {
    round_trip(LaserScan {
        header: Header::new(1_500_000_001, "laser"),
        angle_min: -2.35,
        angle_max: 2.35,
        angle_increment: 0.01,
        ranges: vec![1.0, f32::NAN.min(2.0), 3.5],
        ..Default::default()
    });
    let mut body = Body {
        tracking_id: 7,
        tracking_state: 2,
        ..Default::default()
    };
    body.joints[3] = Joint {
        x: 0.1,
        y: 0.5,
        z: 2.0,
        state: 2,
    };
    round_trip(Skeletons {
        header: Header::new(33_000_000, "kinect"),
        bodies: vec![body],
    });
    round_trip(Image {
        header: Header::new(5, "rgb"),
        height: 2,
        width: 2,
        encoding: "mono8".into(),
        is_bigendian: 0,
        step: 2,
        data: vec![1, 2, 3, 4],
    });
    round_trip(TfMessage {
        transforms: vec![TransformStamped {
            header: Header::new(0, "base_link"),
            child_frame_id: "laser".into(),
            transform: Transform::from_xyz_yaw([0.1, 0.0, 0.2], 0.3),
        }],
    });
    round_trip(Odometry {
        header: Header::new(9, "odom"),
        child_frame_id: "base_link".into(),
        pose: Transform::from_xyz_yaw([1.0, 2.0, 0.0], 1.0),
        twist: [0.1, 0.0, 0.0, 0.0, 0.0, 0.2],
    });
    round_trip(AudioInfo {
        channels: 4,
        sample_rate: 16_000,
        sample_format: "S16LE".into(),
        bitrate: 0,
        coding_format: "wave".into(),
    });
}

#[test]
fn transform_yaw_rotates_points() {
    let t = Transform::from_xyz_yaw([1.0, 0.0, 0.0], std::f64::consts::FRAC_PI_2);
    let p = t.apply([1.0, 0.0, 0.0]);
    assert!((p[0] - 1.0).abs() < 1e-12 && (p[1] - 1.0).abs() < 1e-12);
    assert!((t.yaw() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
}

#[test]
fn transform_inverse_undoes_a_tilted_pose() {
    // yaw 0.7 rad then pitch 0.3 rad, as a tilted camera
    let (hy, hp) = (0.35f64, 0.15f64);
    let (qy, qp) = (
        [0.0, 0.0, hy.sin(), hy.cos()],
        [0.0, hp.sin(), 0.0, hp.cos()],
    );
    let mul = |a: [f64; 4], b: [f64; 4]| {
        [
            a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
            a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
            a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
            a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
        ]
    };
    let t = Transform {
        translation: [0.2, -0.1, 1.1],
        rotation: mul(qy, qp),
    };
    let p = [2.0, 0.5, -0.3];
    let back = t.apply_inverse(t.apply(p));
    for k in 0..3 {
        assert!((back[k] - p[k]).abs() < 1e-12);
    }
    // the camera's own axis points along its yaw in the robot frame
    let ahead = t.apply([1.0, 0.0, 0.0]);
    assert!(((ahead[1] + 0.1).atan2(ahead[0] - 0.2) - 0.7).abs() < 1e-12);
    assert!((ahead[2] - 1.1 + 0.3f64.sin()).abs() < 1e-12);
    assert!((t.apply_inverse([0.2, -0.1, 1.1]))
        .iter()
        .all(|c| c.abs() < 1e-12));
}

//! End-to-end tests of the laser extractor on written recordings: the mount from static
//! transforms, odometry from `/tf`, and the order in which the stream hands samples and
//! skips on.

use super::tests::{scans, score, straight_walker};
use super::testscene::Scene;
use super::*;
use crate::recording::msgs::{Header, TfMessage};
use crate::sensors::Emitted;

#[test]
fn the_extractor_reads_a_recording() {
    use crate::recording::{RecordingWriter, WriterOptions};
    let mut scene = Scene::room(vec![straight_walker()]);
    scene.mount = (0.2, 0.0, 0.0);
    let frames = scene.render(100, 18);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.mcap");
    let topics = Topics::default();
    let mut w = RecordingWriter::create(&path, &WriterOptions::default()).unwrap();
    let tf = TfMessage {
        transforms: vec![TransformStamped {
            header: Header::new(0, frame::ROBOT),
            child_frame_id: frame::LASER.into(),
            transform: Transform::from_xyz_yaw([0.2, 0.0, 0.2], 0.0),
        }],
    };
    w.write(&topics.tf_static, 0, &tf).unwrap();
    for s in scans(&scene, &frames) {
        w.write(&topics.laser, s.time_nanos, &s.msg).unwrap();
    }
    w.finish().unwrap();
    let rec = Recording::open(&path, &topics).unwrap();
    let ex = LaserExtractor::default();
    let out = ex.extract(&rec).unwrap();
    assert_eq!(out.len(), 1);
    assert_eq!(out[0].samples.len(), 100);
    assert_eq!(out[0].person_columns, PERSON_COLUMNS);
    let s = score(&out[0], &frames, 1, 4.0, 1.5);
    assert!(s.pos_rmse() < 0.05 && s.ids[0].len() == 1, "{s:?}");
    let table = out[0].to_table();
    assert_eq!(
        table.n_rows(),
        out[0]
            .samples
            .iter()
            .map(|x| x.people.len().max(1))
            .sum::<usize>()
    );
}

#[test]
fn a_skipped_scan_is_handed_on_after_the_held_samples_before_it() {
    use crate::recording::{RecordingWriter, WriterOptions};
    let scene = Scene::room(vec![straight_walker()]);
    let frames = scene.render(100, 18);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.mcap");
    let topics = Topics::default();
    let mut w = RecordingWriter::create(&path, &WriterOptions::default()).unwrap();
    let mut bad = None;
    for (k, mut s) in scans(&scene, &frames).into_iter().enumerate() {
        if k == 50 {
            s.msg.ranges.iter_mut().for_each(|r| *r = f32::NAN);
            bad = Some(s.time_nanos);
        }
        w.write(&topics.laser, s.time_nanos, &s.msg).unwrap();
    }
    w.finish().unwrap();
    let rec = Recording::open(&path, &topics).unwrap();
    let mut stream = LaserExtractor::default().start(&rec).unwrap();
    let raw = rec.read_raw(&[&topics.laser]).unwrap();
    // (time of the batch's newest scan pushed, times of the samples and skips it handed on)
    let mut batches = Vec::new();
    for m in &raw[&topics.laser] {
        let mut out = Emitted::default();
        stream
            .push(&topics.laser, m.log_time_nanos, &m.data, &mut out)
            .unwrap();
        batches.push((m.log_time_nanos, out));
    }
    let mut out = Emitted::default();
    stream.finish(&mut out).unwrap();
    batches.push((i64::MAX, out));
    let bad = bad.unwrap();
    let samples_before_skip: usize = batches
        .iter()
        .take_while(|(_, b)| b.skips.is_empty())
        .map(|(_, b)| b.samples.len())
        .sum();
    let (pushed, with_skip) = batches
        .iter()
        .find(|(_, b)| !b.skips.is_empty())
        .expect("the NaN scan is a skip");
    assert_eq!(with_skip.skips.len(), 1);
    assert_eq!(with_skip.skips[0].1.time_nanos, bad);
    // It leaves with the sample of the scan after it, when that one's wait is over: after
    // the samples of all the scans before it.
    assert_eq!(samples_before_skip, 50);
    let next = with_skip.samples[0].1.time_nanos;
    assert!(next > bad);
    let wait_s = (pushed - next) as f64 / 1e9;
    assert!(
        (1.5..1.6).contains(&wait_s),
        "handed on {wait_s} s after the scan"
    );
    let total: usize = batches.iter().map(|(_, b)| b.samples.len()).sum();
    assert_eq!(total, 99);
}

#[test]
fn the_mount_composes_a_chain_of_static_transforms() {
    let tf = |parent: &str, child: &str, t: Transform| TransformStamped {
        header: Header::new(0, parent),
        child_frame_id: child.into(),
        transform: t,
    };
    // base_link -> laser_mount (0.3 m ahead, turned 90°) -> /hokuyo (0.1 m further along it)
    let chain = vec![
        tf(
            "/laser_mount",
            "/hokuyo",
            Transform::from_xyz_yaw([0.1, 0.0, 0.0], 0.0),
        ),
        tf(
            "base_link",
            "laser_mount",
            Transform::from_xyz_yaw([0.3, 0.0, 0.2], std::f64::consts::FRAC_PI_2),
        ),
    ];
    let m = laser_mount(&chain, "hokuyo").unwrap();
    assert!((m.translation[0] - 0.3).abs() < 1e-12 && (m.translation[1] - 0.1).abs() < 1e-12);
    assert!((m.yaw() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    // a frame not in the tree: the conventional `laser` frame, else none
    assert!(laser_mount(&chain, "front_scan").is_none());
    let direct = vec![tf(
        "base_link",
        "laser",
        Transform::from_xyz_yaw([0.1, 0.0, 0.2], 0.0),
    )];
    let m = laser_mount(&direct, "front_scan").unwrap();
    assert!((m.translation[0] - 0.1).abs() < 1e-12);
    // a chain that ends at base_footprint stops there
    let footprint = vec![tf(
        "base_footprint",
        "laser",
        Transform::from_xyz_yaw([0.2, 0.0, 0.2], 0.0),
    )];
    assert!((laser_mount(&footprint, "laser").unwrap().translation[0] - 0.2).abs() < 1e-12);
    // a base frame by another name: the odometry transform above it is not part of the mount
    let named = vec![
        tf(
            "odom",
            "chair_base",
            Transform::from_xyz_yaw([4.0, -2.0, 0.0], 1.0),
        ),
        tf(
            "chair_base",
            "laser",
            Transform::from_xyz_yaw([0.4, 0.1, 0.3], 0.05),
        ),
    ];
    let m = laser_mount(&named, "laser").unwrap();
    assert!((m.translation[0] - 0.4).abs() < 1e-12 && (m.translation[1] - 0.1).abs() < 1e-12);
    assert!((m.yaw() - 0.05).abs() < 1e-12);
}

/// Writes to `path` a walker seen from a robot driving with its odometry only on `/tf`
/// (`odom → base_link`, just after each scan) and the laser's mount on `/tf_static` (once)
/// or, with `mount_on_tf`, beside the odometry on `/tf`; the robot's base frame is `base`.
/// Returns the scene's frames.
fn write_driving_with_tf(
    path: &std::path::Path,
    mount_on_tf: bool,
    base: &str,
) -> Vec<super::testscene::Frame> {
    use crate::recording::{RecordingWriter, WriterOptions};
    let mut scene = Scene::room(vec![straight_walker()]);
    scene.robot_motion = Some(([0.15, 0.05], 0.12));
    scene.mount = (0.25, 0.05, 0.3);
    let frames = scene.render(130, 19);
    let topics = Topics::default();
    let mount = |stamp| TransformStamped {
        header: Header::new(stamp, base),
        child_frame_id: frame::LASER.into(),
        transform: Transform::from_xyz_yaw([0.25, 0.05, 0.2], 0.3),
    };
    let mut w = RecordingWriter::create(path, &WriterOptions::default()).unwrap();
    if !mount_on_tf {
        let tf = TfMessage {
            transforms: vec![mount(0)],
        };
        w.write(&topics.tf_static, 0, &tf).unwrap();
    }
    for (s, f) in scans(&scene, &frames).iter().zip(&frames) {
        w.write(&topics.laser, s.time_nanos, &s.msg).unwrap();
        let mut tf = TfMessage {
            transforms: vec![TransformStamped {
                header: Header::new(f.time_nanos, frame::ODOM),
                child_frame_id: base.into(),
                transform: Transform::from_xyz_yaw([f.robot.0, f.robot.1, 0.0], f.robot.2),
            }],
        };
        if mount_on_tf {
            tf.transforms.push(mount(f.time_nanos));
        }
        w.write("/tf", s.time_nanos + 1_000_000, &tf).unwrap();
    }
    w.finish().unwrap();
    frames
}

/// The walker of [`write_driving_with_tf`] is tracked in the world: one id, no false track.
fn assert_tracked_in_world(out: &SensorStream, frames: &[super::testscene::Frame]) {
    assert_eq!(out.samples.len(), 130);
    let s = score(out, frames, 1, 4.0, 1.5);
    assert!(s.pos_rmse() < 0.06, "{s:?}");
    // 0.202 m/s measured (0.181 before clusters beyond the leg model's labelled 5 m were
    // scored as at its edge); the walker's path runs out to 5.8 m at either end.
    assert!(s.vel_rmse() < 0.21, "{s:?}");
    assert_eq!(s.false_positives, 0, "{s:?}");
    assert_eq!(s.ids[0].len(), 1, "{s:?}");
}

#[test]
fn a_robot_base_by_another_name_has_its_odometry_and_mount_read() {
    // `odom → chair_base` on /tf and `chair_base → laser` on /tf_static: the base is the
    // odometry frame's child whatever it is called. Tracked with `scan_odometry = false`, so
    // that only the odometry of /tf can place the walker in the world: before, with odometry
    // read only under `base_link` or `base_footprint`, the robot was taken for one standing.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("chair.mcap");
    let frames = write_driving_with_tf(&path, false, "chair_base");
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    let all = rec.transforms().unwrap();
    let odom = super::pose::odometry_from_tf(&all);
    assert_eq!(odom.len(), 130);
    assert_eq!(odom[0].msg.child_frame_id, "chair_base");
    let m = laser_mount(&all, frame::LASER).unwrap();
    assert!((m.translation[0] - 0.25).abs() < 1e-12 && (m.yaw() - 0.3).abs() < 1e-12);
    let from_tf_only = LaserExtractor {
        params: LaserParams {
            scan_odometry: false,
            ..LaserParams::default()
        },
    };
    let out = from_tf_only.extract(&rec).unwrap();
    assert_tracked_in_world(&out[0], &frames);
}

#[test]
fn a_recording_with_its_odometry_and_mount_only_on_tf_is_tracked_in_the_world() {
    // A ROS 1-era recording: no /odom and no /tf_static; /tf carries odom → base_link and the
    // laser's mount, each published just after the scan it belongs to.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tf1.mcap");
    let frames = write_driving_with_tf(&path, true, frame::ROBOT);
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    assert_eq!(rec.topics().tf_static, "/tf");
    let out = LaserExtractor::default().extract(&rec).unwrap();
    assert_tracked_in_world(&out[0], &frames);
    // the same through the whole-recording path of `engage evaluate laser`
    let odom = super::pose::odometry_from_tf(&rec.static_transforms().unwrap());
    assert_eq!(odom.len(), 130);
}

#[test]
fn odometry_on_tf_is_read_beside_a_mount_on_tf_static() {
    // `/scan`, `/tf` and `/tf_static` alone (a common way to record a moving robot): the
    // mount is static, the odometry is only the `odom → base_link` of `/tf`. Read from the
    // static topic alone, the robot would be taken for one standing still.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tf2.mcap");
    let frames = write_driving_with_tf(&path, false, frame::ROBOT);
    let topics = Topics::default();
    let rec = Recording::open(&path, &topics).unwrap();
    assert_eq!(
        (rec.topics().tf_static.as_str(), rec.topics().tf.as_str()),
        ("/tf_static", "/tf")
    );
    let out = LaserExtractor::default().extract(&rec).unwrap();
    assert_tracked_in_world(&out[0], &frames);
    // the whole-recording path of `engage evaluate laser` finds both
    let all = rec.transforms().unwrap();
    assert_eq!(super::pose::odometry_from_tf(&all).len(), 130);
    let m = laser_mount(&all, frame::LASER).unwrap();
    assert!((m.translation[0] - 0.25).abs() < 1e-12);
    assert!(super::pose::odometry_from_tf(&rec.static_transforms().unwrap()).is_empty());
    // With the static topic alone the recording has no odometry: the robot's motion comes
    // from its scans, and the walker is still followed. Taken for a robot standing still
    // (`scan_odometry = false`), the walker is off.
    let static_only = Topics {
        tf: topics.tf_static.clone(),
        ..Topics::default()
    };
    let rec = Recording::open(&path, &static_only).unwrap();
    let out = LaserExtractor::default().extract(&rec).unwrap();
    let s = score(&out[0], &frames, 1, 4.0, 1.5);
    assert!(
        s.misses == 0 && s.pos_rmse() < 0.06 && s.vel_rmse() < 0.25,
        "{s:?}"
    );
    let standing = LaserExtractor {
        params: LaserParams {
            scan_odometry: false,
            ..LaserParams::default()
        },
    };
    let out = standing.extract(&rec).unwrap();
    let s = score(&out[0], &frames, 1, 4.0, 1.5);
    assert!(s.misses * 2 > s.objects && s.vel_rmse() > 0.5, "{s:?}");
}

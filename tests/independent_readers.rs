//! A recording written by engage decodes message by message with independent readers: the
//! Python `mcap` and `mcap-ros2-support` packages. Skipped (with a note) when Python or the
//! packages are missing, except under CI (`CI=true`), where `.ci/run` installs them.

use std::process::Command;

use engage::recording::msgs::*;
use engage::recording::{RecordingWriter, SessionInfo, Topics, WriterOptions};

fn python_ready() -> bool {
    Command::new("python3")
        .args(["-c", "import mcap, mcap_ros2"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

#[test]
fn python_mcap_reads_every_message() {
    if !python_ready() {
        assert!(
            std::env::var("CI").is_err(),
            "CI must install the Python mcap readers (.ci/run)"
        );
        eprintln!("note: python3 with mcap + mcap-ros2-support not found; independent reader check skipped");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.mcap");
    let topics = Topics::default();
    let mut w = RecordingWriter::create(&path, &WriterOptions::default()).unwrap();
    w.write_session(&SessionInfo {
        session_id: "s".into(),
        scenario: 2,
        kinect_clock_offset_nanos: 7,
        ..Default::default()
    })
    .unwrap();
    w.write(
        &topics.tf_static,
        0,
        &TfMessage {
            transforms: vec![TransformStamped {
                header: Header::new(0, "base_link"),
                child_frame_id: "laser".into(),
                transform: Transform::from_xyz_yaw([0.1, 0.0, 0.2], 0.0),
            }],
        },
    )
    .unwrap();
    for i in 0..25 {
        let t = 1_000_000_000 + i * 80_000_000;
        let scan = LaserScan {
            header: Header::new(t, "laser"),
            angle_min: -2.356,
            angle_max: 2.356,
            angle_increment: 0.0087,
            scan_time: 0.08,
            range_min: 0.02,
            range_max: 30.0,
            ranges: (0..541).map(|k| 2.0 + k as f32 * 0.001).collect(),
            intensities: vec![],
            ..Default::default()
        };
        w.write(&topics.laser, t, &scan).unwrap();
        let mut body = Body {
            tracking_id: 42,
            tracking_state: 2,
            ..Default::default()
        };
        body.joints[3] = Joint {
            x: 0.1,
            y: 0.6,
            z: 2.5,
            state: 2,
        };
        w.write(
            &topics.skeletons,
            t,
            &Skeletons {
                header: Header::new(t - 7, "kinect"),
                bodies: vec![body],
            },
        )
        .unwrap();
        w.write(
            &topics.audio,
            t,
            &AudioDataStamped {
                header: Header::new(t - 7, "kinect"),
                data: vec![0u8; 1280],
            },
        )
        .unwrap();
    }
    w.finish().unwrap();
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/python/read_recording.py"
    );
    let out = Command::new("python3")
        .arg(script)
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "python reader failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["profile"], "ros2");
    assert_eq!(v["counts"]["/scan"], 25);
    assert_eq!(v["counts"]["/kinect/skeletons"], 25);
    assert_eq!(v["counts"]["/kinect/audio"], 25);
    assert_eq!(v["counts"]["/tf_static"], 1);
    assert_eq!(v["samples"]["/scan"]["n_ranges"], 541);
    assert!((v["samples"]["/scan"]["first_range"].as_f64().unwrap() - 2.0).abs() < 1e-6);
    assert_eq!(v["samples"]["/kinect/skeletons"]["tracking_id"], 42);
    assert_eq!(v["samples"]["/kinect/skeletons"]["n_joints"], 20);
    assert!(
        (v["samples"]["/kinect/skeletons"]["head_z"]
            .as_f64()
            .unwrap()
            - 2.5)
            .abs()
            < 1e-6
    );
    assert_eq!(v["samples"]["/tf_static"]["child"], "laser");
    assert_eq!(v["samples"]["/kinect/audio"]["bytes"], 1280);
    assert_eq!(v["metadata"]["engage_session"]["scenario"], "2");
    assert_eq!(v["chunk_compression"], serde_json::json!(["zstd"]));
}

use super::msgs::*;
use super::notes::{Note, NoteEvent};
use super::*;

fn scan(t: i64, n: usize) -> LaserScan {
    LaserScan {
        header: Header::new(t, "laser"),
        angle_min: -2.356,
        angle_max: 2.356,
        angle_increment: 4.712 / (n as f32 - 1.0),
        scan_time: 0.08,
        range_min: 0.02,
        range_max: 30.0,
        ranges: (0..n).map(|i| 1.0 + i as f32 * 0.01).collect(),
        ..Default::default()
    }
}

fn write_sample(path: &std::path::Path) {
    let topics = Topics::default();
    let mut w = RecordingWriter::create(path, &WriterOptions::default()).unwrap();
    let info = SessionInfo {
        session_id: "s01".into(),
        scenario: 1,
        participants: vec!["P01".into()],
        kinect_clock_offset_nanos: 5_000_000_000,
        start_nanos: 10_000_000_000,
        end_nanos: 20_000_000_000,
    };
    w.write_session(&info).unwrap();
    w.write_notes(&[Note {
        time_nanos: 10_000_000_000,
        participant: String::new(),
        event: NoteEvent::SessionStart,
        text: "start".into(),
    }])
    .unwrap();
    for i in 0..10 {
        let t = 10_000_000_000 + i * 80_000_000;
        w.write(&topics.laser, t, &scan(t, 541)).unwrap();
        // Kinect stamps are relative: robot time t is kinect time t - offset
        let k = Skeletons {
            header: Header::new(t - 5_000_000_000, "kinect"),
            bodies: vec![],
        };
        w.write(&topics.skeletons, t, &k).unwrap();
    }
    w.finish().unwrap();
}

#[test]
fn written_recording_reads_back_on_the_robot_clock() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s01.mcap");
    write_sample(&path);
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    assert_eq!(rec.session.session_id, "s01");
    assert_eq!(rec.notes().unwrap().unwrap().len(), 1);
    let scans = rec.laser_scans().unwrap();
    assert_eq!(scans.len(), 10);
    assert_eq!(scans[3].msg, scan(10_240_000_000, 541));
    let sk = rec
        .read::<Skeletons>("/kinect/skeletons", |m| m.header.stamp_nanos)
        .unwrap()
        .unwrap();
    assert_eq!(
        sk[0].time_nanos, 10_000_000_000,
        "kinect clock shifted by the offset"
    );
    let ch = rec.channels().unwrap();
    assert_eq!(ch.len(), 2);
    assert_eq!(ch[0].topic, "/kinect/skeletons");
    assert_eq!(ch[1].schema_name, "sensor_msgs/msg/LaserScan");
    assert!((ch[1].rate_hz() - 12.5).abs() < 1e-9);
    // no temporary file left behind
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn truncated_recording_reads_what_is_whole_and_a_stranger_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s01.mcap");
    write_sample(&path);
    let bytes = std::fs::read(&path).unwrap();
    let cut = dir.path().join("cut.mcap");
    // the only chunk is cut: nothing can be read, and the error says so
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let msg = match Recording::open(&cut, &Topics::default()) {
        Err(e) => e.to_string(),
        Ok(rec) => rec.each_message(&mut |_, _, _| {}).unwrap_err().to_string(),
    };
    assert!(
        msg.contains("cut.mcap") && msg.contains("cut short"),
        "{msg}"
    );
    std::fs::write(&cut, b"hello world, not mcap").unwrap();
    let msg = Recording::open(&cut, &Topics::default())
        .err()
        .unwrap()
        .to_string();
    assert!(msg.contains("bad magic"), "{msg}");
}

#[test]
fn wrong_schema_and_bad_payload_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("odd.mcap");
    let mut w = RecordingWriter::create(&path, &WriterOptions::default()).unwrap();
    // a Touch on the laser topic
    w.write(
        "/scan",
        1,
        &Touch {
            header: Header::new(1, "tablet"),
            x: 0.5,
            y: 0.5,
        },
    )
    .unwrap();
    w.finish().unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    let msg = rec.laser_scans().unwrap_err().to_string();
    assert!(
        msg.contains("/scan") && msg.contains("engage_msgs/msg/Touch"),
        "{msg}"
    );
    assert!(rec
        .read::<Skeletons>("/kinect/skeletons", |m| m.header.stamp_nanos)
        .unwrap()
        .is_none());

    // a Touch decoded as a Skeletons payload: decode error with topic and index
    let raw = vec![RawMessage {
        log_time_nanos: 7,
        data: vec![0, 1, 0, 0, 1],
    }];
    let e = rec
        .decode::<Touch>("/scan", &raw, |m| m.header.stamp_nanos)
        .unwrap_err()
        .to_string();
    assert!(e.contains("message 0") && e.contains("/scan"), "{e}");
}

#[test]
fn unsorted_stamps_are_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("u.mcap");
    let mut w = RecordingWriter::create(&path, &WriterOptions::default()).unwrap();
    w.write("/scan", 2, &scan(200, 10)).unwrap();
    w.write("/scan", 3, &scan(100, 10)).unwrap();
    w.finish().unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    let e = rec.laser_scans().unwrap_err().to_string();
    assert!(
        e.contains("message 1") && e.contains("before the previous"),
        "{e}"
    );
}

#[test]
fn ros1_laser_scans_read_too() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("r1.mcap");
    let file = std::io::BufWriter::new(std::fs::File::create(&path).unwrap());
    let mut w = mcap::WriteOptions::new()
        .profile("ros1")
        .create(file)
        .unwrap();
    let schema = w
        .add_schema(
            "sensor_msgs/LaserScan",
            "ros1msg",
            ros1::LASER_SCAN_DEF.as_bytes(),
        )
        .unwrap();
    let ch = w
        .add_channel(schema, "/scan", "ros1", &Default::default())
        .unwrap();
    let s = scan(1_000_000_000, 30);
    let header = mcap::records::MessageHeader {
        channel_id: ch,
        sequence: 1,
        log_time: 1_000_000_000,
        publish_time: 1_000_000_000,
    };
    w.write_to_known_channel(&header, &ros1::encode_laser_scan(&s))
        .unwrap();
    w.finish().unwrap();
    drop(w);
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    let scans = rec.laser_scans().unwrap();
    assert_eq!(scans.len(), 1);
    assert_eq!(scans[0].msg.ranges, s.ranges);
    assert_eq!(scans[0].time_nanos, 1_000_000_000);
}

fn test_bag(compression: &'static str) -> Vec<u8> {
    test_bag_on(compression, "/scan", "/tf_static", "tf2_msgs/TFMessage")
}

/// A bag of 10 scans on `scan_topic`, the laser's mount on `tf_topic` (of `tf_type`) and
/// odometry.
fn test_bag_on(
    compression: &'static str,
    scan_topic: &str,
    tf_topic: &str,
    tf_type: &str,
) -> Vec<u8> {
    let mut w = bag::BagWriter::new(compression, 4);
    let laser = w.connection(scan_topic, "sensor_msgs/LaserScan", ros1::LASER_SCAN_DEF);
    let tf = w.connection(tf_topic, tf_type, "");
    let odom = w.connection("/odom", "nav_msgs/Odometry", "");
    let static_tf = TfMessage {
        transforms: vec![TransformStamped {
            header: Header::new(0, "base_link"),
            child_frame_id: "laser".into(),
            transform: Transform {
                translation: [0.12, 0.0, 0.2],
                rotation: [0.0, 0.0, 0.0, 1.0],
            },
        }],
    };
    w.message(tf, 1_000_000_000, ros1::encode_tf_message(&static_tf));
    for i in 0..10 {
        let t = 1_000_000_000 + i * 80_000_000;
        w.message(laser, t + 1_000, ros1::encode_laser_scan(&scan(t, 271)));
        let o = Odometry {
            header: Header::new(t, "odom"),
            child_frame_id: "base_link".into(),
            pose: Transform {
                translation: [0.01 * i as f64, 0.0, 0.0],
                rotation: [0.0, 0.0, 0.0, 1.0],
            },
            twist: [0.125, 0.0, 0.0, 0.0, 0.0, 0.0],
        };
        w.message(odom, t + 2_000, ros1::encode_odometry(&o));
    }
    w.finish()
}

#[test]
fn ros1_bags_read_directly_plain_bz2_and_lz4() {
    let dir = tempfile::tempdir().unwrap();
    for compression in ["none", "bz2", "lz4"] {
        let path = dir.path().join(format!("walk_{compression}.bag"));
        std::fs::write(&path, test_bag(compression)).unwrap();
        let rec = Recording::open(&path, &Topics::default()).unwrap();
        let scans = rec.laser_scans().unwrap();
        assert_eq!(scans.len(), 10, "{compression}");
        assert_eq!(scans[3].time_nanos, 1_240_000_000);
        assert_eq!(scans[3].msg.ranges, scan(0, 271).ranges);
        let tf = rec.static_transforms().unwrap();
        assert_eq!(tf.len(), 1);
        assert_eq!(tf[0].child_frame_id, "laser");
        assert_eq!(tf[0].transform.translation, [0.12, 0.0, 0.2]);
        let odom = rec
            .read::<Odometry>("/odom", |m| m.header.stamp_nanos)
            .unwrap()
            .unwrap();
        assert_eq!(odom[9].msg.pose.translation[0], 0.09);
        let ch = rec.channels().unwrap();
        let scan_ch = ch.iter().find(|c| c.topic == "/scan").unwrap();
        assert_eq!(scan_ch.message_count, 10);
        assert_eq!(scan_ch.schema_name, "sensor_msgs/LaserScan");
        assert_eq!(scan_ch.message_encoding, "ros1");
        assert_eq!(scan_ch.first_nanos, 1_000_001_000);
        // a type with no ROS 1 form is refused by name
        let e = rec
            .read::<Skeletons>("/scan", |m| m.header.stamp_nanos)
            .unwrap_err()
            .to_string();
        assert!(e.contains("sensor_msgs/LaserScan (ros1)"), "{e}");
    }
}

#[test]
fn a_bag_on_other_topics_is_read_by_message_type() {
    // a tf1-era bag: scans on /base_scan, the mount on /tf as tf/tfMessage
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("robot.bag");
    std::fs::write(
        &path,
        test_bag_on("none", "/base_scan", "/tf", "tf/tfMessage"),
    )
    .unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    assert_eq!(rec.topics().laser, "/base_scan");
    assert_eq!(rec.topics().tf_static, "/tf");
    let roles: Vec<&str> = rec.found_topics().iter().map(|f| f.role).collect();
    assert_eq!(roles, ["laser", "tf_static"]);
    assert_eq!(rec.laser_scans().unwrap().len(), 10);
    assert_eq!(
        rec.static_transforms().unwrap()[0].transform.translation,
        [0.12, 0.0, 0.2]
    );
    // the whole extraction runs on it
    let (frames, _, extractors) =
        crate::extract::extract_recording(&path, &crate::extract::ExtractConfig::default())
            .unwrap();
    assert_eq!(extractors, ["laser"]);
    assert!(frames.n_rows() > 0);
}

#[test]
fn a_missing_scan_topic_names_the_scans_the_bag_has() {
    // Three scanners and no /scan: no one channel of the type to take, so the error says
    // where the scans are.
    let mut w = bag::BagWriter::new("none", 4);
    let chans: Vec<_> = ["/rear_scan", "/left_scan", "/right_scan"]
        .into_iter()
        .map(|t| w.connection(t, "sensor_msgs/LaserScan", ros1::LASER_SCAN_DEF))
        .collect();
    for (i, c) in chans.into_iter().enumerate() {
        let t = 1_000_000_000 + i as i64 * 1_000;
        w.message(c, t, ros1::encode_laser_scan(&scan(t, 271)));
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("three.bag");
    std::fs::write(&path, w.finish()).unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    let e = rec.laser_scans().unwrap_err().to_string();
    assert!(
        e.contains("three.bag")
            && e.contains("/scan is missing")
            && e.contains("on /left_scan, /rear_scan, /right_scan"),
        "{e}"
    );
    let e = crate::extract::extract_recording(&path, &crate::extract::ExtractConfig::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("/left_scan, /rear_scan, /right_scan"), "{e}");
    // one scanner of another name is simply taken
    let mut w = bag::BagWriter::new("none", 4);
    let c = w.connection("/left_scan", "sensor_msgs/LaserScan", ros1::LASER_SCAN_DEF);
    w.message(
        c,
        1_000_000_000,
        ros1::encode_laser_scan(&scan(1_000_000_000, 271)),
    );
    std::fs::write(&path, w.finish()).unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    assert_eq!(rec.laser_scans().unwrap().len(), 1);
}

#[test]
fn a_bag_cut_mid_chunk_yields_its_complete_chunks() {
    let dir = tempfile::tempdir().unwrap();
    for compression in ["none", "bz2", "lz4"] {
        let bytes = test_bag(compression);
        let path = dir.path().join(format!("cut_{compression}.bag"));
        // cut inside the chunks: the index is gone too
        std::fs::write(&path, &bytes[..bytes.len() * 2 / 3]).unwrap();
        let rec = Recording::open(&path, &Topics::default()).unwrap();
        let scans = rec.laser_scans().unwrap();
        // 21 messages, 4 to a chunk: the chunks before the cut are whole
        assert!(
            (3..10).contains(&scans.len()),
            "{compression}: {}",
            scans.len()
        );
        assert_eq!(scans[2].msg.ranges, scan(0, 271).ranges);
        let losses = rec.losses();
        assert_eq!(losses.len(), 1, "{losses:?}");
        let l = losses[0].to_string();
        assert!(
            l.contains(&format!("cut_{compression}.bag")) && l.contains("cut short"),
            "{l}"
        );
        assert_eq!(losses[0].end_offset, path.metadata().unwrap().len());
    }
}

#[test]
fn a_damaged_bz2_bag_chunk_is_lost_and_the_others_read() {
    let dir = tempfile::tempdir().unwrap();
    let mut bytes = test_bag("bz2");
    // a byte a third of the way into the chunks (after the 4 KiB bag header)
    let at = 4109 + (bytes.len() - 4109) / 3;
    bytes[at] ^= 0x04;
    let path = dir.path().join("flip.bag");
    std::fs::write(&path, &bytes).unwrap();
    let rec = Recording::open(&path, &Topics::default()).unwrap();
    let n = rec.laser_scans().unwrap().len();
    assert!((6..10).contains(&n), "{n}");
    let losses = rec.losses();
    assert_eq!(losses.len(), 1, "{losses:?}");
    assert!(losses[0].first_nanos.is_some() && losses[0].last_nanos.is_some());
}

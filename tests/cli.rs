//! Process behaviour of the `engage` binary: exit codes, files written, stdout/stderr.

use std::process::Command;

fn engage() -> Command {
    Command::new(env!("CARGO_BIN_EXE_engage"))
}

#[test]
fn usage_errors_exit_2_and_help_lists_the_commands() {
    let out = engage().arg("no-such-command").output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = engage().arg("--help").output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let help = String::from_utf8_lossy(&out.stdout);
    for cmd in ["inspect", "schema", "extract", "merge", "completions"] {
        assert!(help.contains(cmd), "--help lists {cmd}:\n{help}");
    }
}

#[test]
fn schema_json_has_99_features_and_5_labels() {
    let out = engage().args(["schema", "--json"]).output().unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["features"].as_array().unwrap().len(), 99);
    assert_eq!(v["multimodal"].as_array().unwrap().len(), 32);
    assert_eq!(v["multimodal"][0], "shoulderPose_rot");
    assert_eq!(v["labels"].as_array().unwrap().len(), 5);
}

#[test]
fn inspect_of_a_missing_or_bad_file_exits_1_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.mcap");
    std::fs::write(&bad, b"not an mcap").unwrap();
    let out = engage().arg("inspect").arg(&bad).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.mcap") && err.contains("bad magic"),
        "{err}"
    );
}

#[test]
fn completions_are_printed() {
    let out = engage().args(["completions", "bash"]).output().unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("engage"));
}

/// A JPEG of `img` with an APP1 EXIF segment holding only the orientation tag.
fn jpeg_with_orientation(img: &image::RgbImage, orientation: u16) -> Vec<u8> {
    let mut jpeg = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut jpeg, 95)
        .encode_image(img)
        .unwrap();
    // TIFF header (little endian), one IFD entry: 0x0112 SHORT count 1, no next IFD
    let mut tiff = b"II*\0\x08\0\0\0\x01\0".to_vec();
    tiff.extend(0x0112u16.to_le_bytes());
    tiff.extend(3u16.to_le_bytes());
    tiff.extend(1u32.to_le_bytes());
    tiff.extend(orientation.to_le_bytes());
    tiff.extend([0, 0, 0, 0, 0, 0]);
    let mut app1 = b"Exif\0\0".to_vec();
    app1.extend(tiff);
    let mut out = jpeg[..2].to_vec();
    out.extend([0xFF, 0xE1]);
    out.extend(((app1.len() + 2) as u16).to_be_bytes());
    out.extend(app1);
    out.extend(&jpeg[2..]);
    out
}

#[test]
fn faces_turns_exif_rotated_photos_upright_like_opencv() {
    let face = image::load_from_memory(include_bytes!(
        "../src/sensors/face/testdata/astronaut_face_96.png"
    ))
    .unwrap()
    .to_rgb8();
    let mut canvas = image::RgbImage::from_pixel(240, 200, image::Rgb([128, 128, 128]));
    image::imageops::overlay(&mut canvas, &face, 70, 50);
    // stored turned a quarter left; orientation 6 says "turn right to view"
    let stored = image::imageops::rotate270(&canvas);
    let dir = tempfile::tempdir().unwrap();
    // a misleading extension: the content decides the format
    let path = dir.path().join("photo.png");
    std::fs::write(&path, jpeg_with_orientation(&stored, 6)).unwrap();
    let count = |extra: &[&str]| {
        // extraction's minimum size (the command's default is OpenCV's: none)
        let out = engage()
            .arg("faces")
            .arg(&path)
            .args(["--min-size", "30"])
            .args(extra)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        (text.lines().count() - 1, text)
    };
    let (upright, text) = count(&[]);
    assert_eq!(upright, 1, "{text}");
    // the box is in the upright image: about where the face was pasted
    let fields: Vec<f64> = text
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .skip(1)
        .map(|v| v.parse().unwrap())
        .collect();
    assert!((fields[0] + fields[2] / 2.0 - 118.0).abs() < 15.0, "{text}");
    assert!((fields[1] + fields[3] / 2.0 - 98.0).abs() < 15.0, "{text}");
    let (sideways, text) = count(&["--ignore-orientation"]);
    assert_eq!(sideways, 0, "{text}");
}

#[test]
fn faces_reads_lossless_formats_as_opencv_does_with_the_same_boxes() {
    // The same picture as PNG, BMP, PGM/PPM, GIF (gray, so its palette is exact) and TIFF.
    let face = image::load_from_memory(include_bytes!(
        "../src/sensors/face/testdata/astronaut_face_96.png"
    ))
    .unwrap()
    .to_luma8();
    let mut canvas = image::GrayImage::from_pixel(200, 180, image::Luma([120]));
    image::imageops::overlay(&mut canvas, &face, 50, 40);
    let dir = tempfile::tempdir().unwrap();
    let mut boxes = Vec::new();
    for (name, format) in [
        ("a.png", image::ImageFormat::Png),
        ("a.bmp", image::ImageFormat::Bmp),
        ("a.pgm", image::ImageFormat::Pnm),
        ("a.gif", image::ImageFormat::Gif),
        ("a.tif", image::ImageFormat::Tiff),
    ] {
        let path = dir.path().join(name);
        let img = if format == image::ImageFormat::Png || format == image::ImageFormat::Pnm {
            image::DynamicImage::ImageLuma8(canvas.clone())
        } else {
            image::DynamicImage::ImageRgb8(
                image::DynamicImage::ImageLuma8(canvas.clone()).to_rgb8(),
            )
        };
        img.save_with_format(&path, format).unwrap();
        let out = engage()
            .args(["faces", "--min-size", "30"])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        let rows: Vec<String> = text
            .lines()
            .skip(1)
            .map(|l| l.split_once(',').unwrap().1.to_string())
            .collect();
        boxes.push((name, rows));
    }
    assert_eq!(boxes[0].1.len(), 1, "{boxes:?}");
    for (name, b) in &boxes[1..] {
        assert_eq!(b, &boxes[0].1, "{name} against PNG");
    }
}

/// Body-local joint positions of a standing person: (person's right, up, forward) in metres
/// and the segment whose yaw turns it (0 stance, 1 hips, 2 shoulders).
const BODY_MODEL: [([f64; 3], usize); 20] = [
    ([0.0, 0.95, 0.0], 1),    // HipCenter
    ([0.0, 1.15, 0.0], 1),    // Spine
    ([0.0, 1.45, 0.0], 2),    // ShoulderCenter
    ([0.0, 1.65, 0.0], 2),    // Head
    ([-0.2, 1.42, 0.0], 2),   // ShoulderLeft
    ([-0.25, 1.15, 0.0], 2),  // ElbowLeft
    ([-0.27, 0.9, 0.05], 2),  // WristLeft
    ([-0.27, 0.82, 0.07], 2), // HandLeft
    ([0.2, 1.42, 0.0], 2),    // ShoulderRight
    ([0.25, 1.15, 0.0], 2),   // ElbowRight
    ([0.27, 0.9, 0.05], 2),   // WristRight
    ([0.27, 0.82, 0.07], 2),  // HandRight
    ([-0.15, 0.92, 0.0], 1),  // HipLeft
    ([-0.14, 0.5, 0.02], 1),  // KneeLeft
    ([-0.13, 0.08, 0.0], 0),  // AnkleLeft
    ([-0.13, 0.03, 0.12], 0), // FootLeft
    ([0.15, 0.92, 0.0], 1),   // HipRight
    ([0.14, 0.5, 0.02], 1),   // KneeRight
    ([0.13, 0.08, 0.0], 0),   // AnkleRight
    ([0.13, 0.03, 0.12], 0),  // FootRight
];

/// The 20 joints (Kinect SDK frame) of a person standing at (`x`, 0, `z`) facing the sensor,
/// each segment group turned by its yaw (degrees; positive turns the right side away from
/// the sensor): the person's right axis is (cos θ, 0, sin θ), forward (sin θ, 0, −cos θ).
fn person(x: f64, z: f64, yaw_deg: [f64; 3]) -> [[f64; 3]; 20] {
    BODY_MODEL.map(|([u, y, f], g)| {
        let t = yaw_deg[g].to_radians();
        [
            x + u * t.cos() + f * t.sin(),
            y,
            z + u * t.sin() - f * t.cos(),
        ]
    })
}

/// Rows of the CSV on stdout as name → value maps.
fn csv_rows(stdout: &[u8]) -> Vec<std::collections::HashMap<String, String>> {
    let text = String::from_utf8_lossy(stdout);
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    lines
        .map(|l| {
            header
                .iter()
                .cloned()
                .zip(l.split(',').map(String::from))
                .collect()
        })
        .collect()
}

#[test]
fn body_rotations_of_a_csv_person_turned_30_degrees_match_hand_computed_values() {
    use engage::recording::msgs::KINECT_JOINT_NAMES;
    // stance 20°, hips 30°, shoulders 45°; a second person squarely facing the sensor
    let turned = person(0.3, 2.5, [20.0, 30.0, 45.0]);
    let square = person(-0.8, 3.0, [0.0, 0.0, 0.0]);
    // right side farther from the sensor than the left: the convention's positive rot
    assert!(turned[8][2] > turned[4][2] && turned[16][2] > turned[12][2]);
    // columns in another order than the documented one, an extra column, no states
    let mut header = vec!["note".to_string(), "body".to_string()];
    for n in KINECT_JOINT_NAMES.iter().rev() {
        header.extend(["z", "y", "x"].map(|a| format!("{n}_{a}")));
    }
    header.push("time_s".into());
    let mut text = header.join(",") + "\n";
    for k in 0..3 {
        for (id, joints) in [(7, &turned), (9, &square)] {
            let mut row = vec!["walk-in".to_string(), id.to_string()];
            for j in joints.iter().rev() {
                row.extend([j[2], j[1], j[0]].map(|v| format!("{v:.6}")));
            }
            row.push(format!("{:.4}", 12.0 + k as f64 / 30.0));
            text += &(row.join(",") + "\n");
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("people.csv");
    std::fs::write(&path, text).unwrap();
    let out = engage().arg("body").arg(&path).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(err.contains("3 frames, 6 bodies, 0 skipped"), "{err}");
    let rows = csv_rows(&out.stdout);
    assert_eq!(rows.len(), 6);
    // torso: L = (ShoulderLeft + HipLeft) / 2, R likewise, R − L = (0.4 e(45°) + 0.3 e(30°)) / 2
    let torso = (0.4 * 45f64.to_radians().sin() + 0.3 * 30f64.to_radians().sin())
        .atan2(0.4 * 45f64.to_radians().cos() + 0.3 * 30f64.to_radians().cos())
        .to_degrees();
    assert!((torso - 38.577).abs() < 1e-3);
    let deg = |r: &std::collections::HashMap<String, String>, c: &str| -> f64 {
        r[c].parse::<f64>().unwrap().to_degrees()
    };
    for r in &rows {
        assert_eq!(r["nb_skeletons"], "2");
        assert_eq!(r["segments_inferred"], "0");
        let want: [f64; 7] = if r["body"] == "7" {
            [20.0, 30.0, torso, 45.0, 10.0, torso - 30.0, 45.0 - torso]
        } else {
            assert_eq!(r["body"], "9");
            [0.0; 7]
        };
        let cols = [
            "stancePose_rot",
            "hipPose_rot",
            "torsoPose_rot",
            "shoulderPose_rot",
            "hipTorque",
            "torsoTorque",
            "shoulderTorque",
        ];
        for (c, w) in cols.iter().zip(want) {
            assert!((deg(r, c) - w).abs() < 1.0, "{c}: {} vs {w}", deg(r, c));
        }
        let (x, z) = if r["body"] == "7" {
            (0.3, 2.5)
        } else {
            (-0.8, 3.0)
        };
        let num = |c: &str| r[c].parse::<f64>().unwrap();
        assert!((num("skl_dist") - z).abs() < 1e-4);
        assert!((num("hipPose_x") - x).abs() < 1e-4 && (num("hipPose_y") - 0.92).abs() < 1e-4);
        assert!((num("stancePose_y") - 0.08).abs() < 1e-4);
    }
    assert_eq!(rows[0]["time_s"], "12.000000");
    assert_eq!(rows[5]["time_s"], "12.066700");
}

#[test]
fn body_of_a_csv_without_a_joint_column_exits_1_naming_file_and_column() {
    use engage::recording::msgs::KINECT_JOINT_NAMES;
    let mut header = vec!["time_s".to_string(), "body".to_string()];
    for n in KINECT_JOINT_NAMES {
        header.extend(["x", "y", "z"].map(|a| format!("{n}_{a}")));
    }
    header.retain(|c| c != "WristLeft_y");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("lab.csv");
    std::fs::write(&path, header.join(",") + "\n").unwrap();
    let out = engage().arg("body").arg(&path).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("lab.csv: missing column `WristLeft_y`"),
        "{err}"
    );
}

#[test]
fn body_features_of_a_recording_are_those_of_the_same_skeletons_as_csv() {
    use engage::recording::msgs::{Body, Header, Joint, Skeletons, KINECT_JOINT_NAMES};
    use engage::recording::{RecordingWriter, SessionInfo, Topics, WriterOptions};
    let offset = 5_000_000_000i64;
    // a person turning from 0° to 40° over 20 frames with the ankles and feet inferred (and
    // off by up to 8 cm) from frame 6 on, so that the combined stance pools frames; a second
    // person whose head is NaN in frame 10 (a counted skip)
    let mut frames = Vec::new();
    for k in 0..20i64 {
        let stamp = 1_000_000_000 + k * 33_333_333;
        let yaw = 2.0 * k as f64;
        let mut bodies = Vec::new();
        for (id, x, z, yaws) in [
            (3u32, 0.2, 2.2, [yaw, yaw + 5.0, yaw + 12.0]),
            (4u32, -0.9, 3.1, [-10.0, -10.0, -5.0]),
        ] {
            let joints = person(x, z, yaws);
            let mut b = Body {
                tracking_id: id,
                tracking_state: 2,
                ..Body::default()
            };
            for (j, p) in joints.iter().enumerate() {
                let legs = id == 3 && k >= 6 && matches!(j, 14 | 15 | 18 | 19);
                let wobble = if legs {
                    0.08 * ((k * 7 + j as i64) as f64).sin()
                } else {
                    0.0
                };
                b.joints[j] = Joint {
                    x: (p[0] + wobble) as f32,
                    y: p[1] as f32,
                    z: (p[2] - wobble) as f32,
                    state: if legs { 1 } else { 2 },
                };
            }
            if id == 4 && k == 10 {
                b.joints[3].y = f32::NAN;
            }
            bodies.push(b);
        }
        frames.push(Skeletons {
            header: Header::new(stamp, "kinect"),
            bodies,
        });
    }
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("s01.mcap");
    let topics = Topics::default();
    let mut w = RecordingWriter::create(&rec, &WriterOptions::default()).unwrap();
    w.write_session(&SessionInfo {
        session_id: "s01".into(),
        kinect_clock_offset_nanos: offset,
        ..SessionInfo::default()
    })
    .unwrap();
    for f in &frames {
        w.write(&topics.skeletons, f.header.stamp_nanos + offset, f)
            .unwrap();
    }
    w.finish().unwrap();
    // the same skeletons as CSV, on the Kinect clock, with every state column
    let mut header = vec!["time_s".to_string(), "body".to_string()];
    for n in KINECT_JOINT_NAMES {
        header.extend(["x", "y", "z", "state"].map(|a| format!("{n}_{a}")));
    }
    let mut text = header.join(",") + "\n";
    for f in &frames {
        for b in &f.bodies {
            let mut row = vec![
                format!("{:.9}", f.header.stamp_nanos as f64 / 1e9),
                b.tracking_id.to_string(),
            ];
            for j in &b.joints {
                row.extend([
                    j.x.to_string(),
                    j.y.to_string(),
                    j.z.to_string(),
                    j.state.to_string(),
                ]);
            }
            text += &(row.join(",") + "\n");
        }
    }
    let csv = dir.path().join("s01.csv");
    std::fs::write(&csv, text).unwrap();
    let run = |path: &std::path::Path| {
        let out = engage()
            .arg("body")
            .arg(path)
            .arg("--json")
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        assert_eq!(out.status.code(), Some(3), "one skipped skeleton: {err}");
        assert!(err.contains("20 frames, 39 bodies, 1 skipped"), "{err}");
        assert!(err.contains("skeleton 4 skipped: joint Head"), "{err}");
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v[0].clone()
    };
    let (from_rec, from_csv) = (run(&rec), run(&csv));
    let (a, b) = (
        from_rec["rows"].as_array().unwrap(),
        from_csv["rows"].as_array().unwrap(),
    );
    assert_eq!(a.len(), 39);
    assert_eq!(b.len(), 39);
    let mut pooled = 0;
    for (ra, rb) in a.iter().zip(b) {
        let (ta, tb) = (
            ra["time_s"].as_f64().unwrap(),
            rb["time_s"].as_f64().unwrap(),
        );
        assert!(
            (ta - tb - 5.0).abs() < 1e-6,
            "robot clock = Kinect clock + offset"
        );
        for (k, va) in ra.as_object().unwrap() {
            if k == "time_s" {
                continue;
            }
            match (va.as_f64(), rb[k].as_f64()) {
                (Some(x), Some(y)) => assert!((x - y).abs() < 1e-9, "{k}: {x} vs {y}"),
                _ => assert_eq!(va, &rb[k], "{k}"),
            }
        }
        if ra["body"] == 3 && ra["inferred_segments"][0] == "stance" {
            pooled += 1;
        }
    }
    assert_eq!(
        pooled, 14,
        "frames 6..20 of person 3 have a combined stance"
    );
    assert!((from_rec["skipped"][0]["time_s"].as_f64().unwrap() - 6.333333330).abs() < 1e-6);
}

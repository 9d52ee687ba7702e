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
        let out = engage()
            .arg("faces")
            .arg(&path)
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

//! `engage extract` on a small simulated corpus: frames with the catalogue's columns, no
//! temporary files left, and a second run that keeps the up-to-date outputs.

use std::process::Command;

fn engage(args: &[&str], dir: &std::path::Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_engage"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .arg(dir)
        .output()
        .unwrap()
}

#[test]
fn extract_writes_frames_and_resumes() {
    let tmp = tempfile::tempdir().unwrap();
    let corpus = tmp.path().join("c");
    let out = engage(
        &[
            "-q",
            "simulate",
            "--config",
            "experiments/sim/tiny.toml",
            "--no-rgb",
            "--out",
        ],
        &corpus,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let first = engage(&["-q", "extract", "--corpus"], &corpus);
    assert!(
        matches!(first.status.code(), Some(0) | Some(3)),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let frames_dir = corpus.join("frames");
    let files: Vec<_> = std::fs::read_dir(&frames_dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert!(!files.is_empty());
    assert!(
        files
            .iter()
            .all(|p| p.extension().is_some_and(|e| e == "parquet")),
        "only finished Parquet files: {files:?}"
    );
    let t = engage::table::Table::read(&files[0]).unwrap();
    let cat = engage::catalogue::catalogue();
    assert_eq!(
        &t.names[2..],
        cat.names().as_slice(),
        "the 99 catalogue columns in order"
    );
    assert!(t.metadata.contains_key("config_hash") && t.metadata.contains_key("input_hash"));
    let times = t.numbers("time_nanos").unwrap();
    assert!(
        times.windows(2).all(|w| w[1] > w[0]),
        "frames in time order"
    );

    let second = engage(&["extract", "--corpus"], &corpus);
    let stdout = String::from_utf8_lossy(&second.stdout);
    assert_eq!(
        stdout.matches("up to date").count(),
        files.len(),
        "every session resumed:\n{stdout}"
    );
}

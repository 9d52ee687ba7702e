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

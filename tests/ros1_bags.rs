//! A ROS 1 bag written by an independent writer (the Python `rosbags` package, plain, bz2 and
//! lz4 chunks) goes through `engage extract --recording` as it is: one walker crossing in
//! front of the laser is one track at the speed it was drawn with. Skipped (with a note) when
//! Python or `rosbags` is missing, except under CI (`CI=true`), where `.ci/run` installs it.

use std::path::Path;
use std::process::Command;

use engage::table::Table;

fn rosbags_ready() -> bool {
    Command::new("python3")
        .args(["-c", "import rosbags.rosbag1, numpy"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

#[test]
fn a_rosbags_bag_is_tracked_as_recorded() {
    if !rosbags_ready() {
        assert!(
            std::env::var("CI").is_err(),
            "CI must install the Python rosbags package (.ci/run)"
        );
        eprintln!("note: python3 with rosbags not found; ROS 1 bag check skipped");
        return;
    }
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/python/write_bag.py");
    let dir = tempfile::tempdir().unwrap();
    for compression in ["none", "bz2", "lz4"] {
        let bag = dir.path().join(format!("walk_{compression}.bag"));
        let st = Command::new("python3")
            .arg(&script)
            .arg(&bag)
            .arg(compression)
            .arg("1.2")
            .status()
            .unwrap();
        assert!(st.success(), "write_bag.py {compression}");
        let out = dir.path().join(format!("out_{compression}"));
        let run = Command::new(env!("CARGO_BIN_EXE_engage"))
            .args(["-q", "extract", "--streams", "--recording"])
            .arg(&bag)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let stem = bag.file_stem().unwrap().to_str().unwrap().to_string();
        let frames = Table::read(&out.join(format!("{stem}.parquet"))).unwrap();
        assert_eq!(frames.n_rows(), 100, "{compression}: one frame per scan");
        let t = Table::read(&out.join("streams").join(&stem).join("laser.parquet")).unwrap();
        let ids = t.numbers("cible_id").unwrap();
        let (x, y) = (t.numbers("cible_x").unwrap(), t.numbers("cible_y").unwrap());
        let dy = t.numbers("cible_dy").unwrap();
        let seen: Vec<usize> = (0..ids.len()).filter(|&i| !ids[i].is_nan()).collect();
        assert!(
            seen.len() >= 70,
            "{compression}: tracked in {} of 100 scans",
            seen.len()
        );
        let mut distinct: Vec<i64> = seen.iter().map(|&i| ids[i] as i64).collect();
        distinct.dedup();
        assert_eq!(
            distinct.len(),
            1,
            "{compression}: one walker, one id: {distinct:?}"
        );
        // robot frame: the laser is 0.1 m ahead of the base, the path at laser x = 1.9 m
        let steady: Vec<usize> = seen.iter().copied().filter(|&i| y[i].abs() < 3.0).collect();
        assert!(steady.len() > 30);
        let mean = |v: &[f64]| steady.iter().map(|&i| v[i]).sum::<f64>() / steady.len() as f64;
        assert!(
            (mean(&x) - 2.0).abs() < 0.05,
            "{compression}: x {:.3}",
            mean(&x)
        );
        assert!(
            (mean(&dy) - 1.2).abs() < 0.1,
            "{compression}: speed {:.3}",
            mean(&dy)
        );
        // `engage laser` on the bag reports the same track as the extractor
        let printed = Command::new(env!("CARGO_BIN_EXE_engage"))
            .args(["-q", "laser", "--json"])
            .arg(&bag)
            .output()
            .unwrap();
        assert!(printed.status.success(), "{printed:?}");
        let v: serde_json::Value = serde_json::from_slice(&printed.stdout).unwrap();
        assert_eq!(v[0]["format"], "bag");
        assert_eq!(v[0]["pedestrians"], 1, "{compression}");
        let rows = v[0]["rows"].as_array().unwrap();
        assert_eq!(rows.len(), seen.len(), "{compression}");
        for (r, &i) in rows.iter().zip(&seen) {
            assert!((r["cible_x"].as_f64().unwrap() - x[i]).abs() < 1e-9);
            assert!((r["cible_y"].as_f64().unwrap() - y[i]).abs() < 1e-9);
        }
    }
}

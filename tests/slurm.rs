//! The cluster path on a real Slurm (`.ci/slurm.sh up` starts a single node in CI): the
//! commands of README.md's "Scaling past one box", exactly as written there, run on the CI
//! corpus, then `experiments/slurm/paper.sh` on the same corpus. The frames are the bytes
//! `engage extract --corpus` writes, the joined labels the bytes of `engage label --corpus`,
//! the merged cv report the bytes of one `engage cv` run (timings aside). Skipped, and said
//! so, where `sbatch` is absent or no node answers.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

const ENGAGE: &str = env!("CARGO_BIN_EXE_engage");
const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn slurm_ready() -> Result<(), String> {
    let out = Command::new("sinfo")
        .args(["-h", "-o", "%t"])
        .output()
        .map_err(|e| format!("no sinfo ({e})"))?;
    let states = String::from_utf8_lossy(&out.stdout).to_string();
    if !out.status.success() || !(states.contains("idle") || states.contains("mix")) {
        return Err(format!("no idle Slurm node (sinfo: {:?})", states.trim()));
    }
    Ok(())
}

/// The shell block that follows the "Scaling past one box" heading.
fn readme_commands() -> String {
    let text = std::fs::read_to_string(Path::new(ROOT).join("README.md")).unwrap();
    let at = text
        .find("## Scaling past one box")
        .expect("README has a Scaling past one box section");
    let rest = &text[at..];
    let start = rest.find("```sh\n").expect("a ```sh block in the section") + 6;
    let len = rest[start..].find("```").unwrap();
    rest[start..start + len].to_string()
}

fn bash(dir: &Path, script: &str) -> String {
    let out = Command::new("bash")
        .current_dir(dir)
        .args(["-euo", "pipefail", "-c", script])
        .env_remove("ENGAGE")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "{script}\nexited {:?}\nstdout: {stdout}\nstderr: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

fn engage(dir: &Path, args: &[&str]) {
    let s = Command::new(ENGAGE)
        .current_dir(dir)
        .arg("-q")
        .args(args)
        .status()
        .unwrap();
    assert!(matches!(s.code(), Some(0 | 3)), "engage {args:?}: {s:?}");
}

/// Waits until no job of ours is queued; panics (after cancelling them) past `limit`.
fn wait_for_jobs(dir: &Path, limit: Duration) {
    let t0 = Instant::now();
    loop {
        let out = Command::new("squeue")
            .args(["-h", "-o", "%i %j %T %r"])
            .output()
            .unwrap();
        let q = String::from_utf8_lossy(&out.stdout).to_string();
        if q.trim().is_empty() {
            return;
        }
        if t0.elapsed() > limit {
            let _ = Command::new("scancel").arg("--user=root").status();
            panic!("jobs still queued after {limit:?}:\n{q}\n{}", job_logs(dir));
        }
        std::thread::sleep(Duration::from_secs(2));
    }
}

fn job_logs(dir: &Path) -> String {
    let mut s = String::new();
    for p in files(dir, "slurm-", ".out") {
        s.push_str(&format!(
            "== {}\n{}\n",
            p.display(),
            std::fs::read_to_string(&p).unwrap_or_default()
        ));
    }
    s
}

fn files(dir: &Path, prefix: &str, suffix: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n.starts_with(prefix) && n.ends_with(suffix)
        })
        .collect();
    v.sort();
    v
}

/// A report's JSON with the measured times (the only numbers two runs do not share) blanked.
fn without_timings(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .map(|l| {
            let t = l.trim_start();
            if [
                "\"train_seconds\"",
                "\"predict_seconds\"",
                "\"wall_seconds\"",
            ]
            .iter()
            .any(|k| t.starts_with(k))
            {
                let (key, _) = l.split_once(':').unwrap();
                format!("{key}: T{}", if l.ends_with(',') { "," } else { "" })
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn same_bytes(a: &Path, b: &Path) {
    let (x, y) = (std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
    assert!(x == y, "{} and {} differ", a.display(), b.display());
}

#[test]
fn readme_slurm_commands_run_the_ci_corpus() {
    if let Err(why) = slurm_ready() {
        println!("skipped: {why}; .ci/slurm.sh up starts a single-node Slurm");
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    // The layout the README's commands expect: a checkout (experiments/, the built binary)
    // with the corpus in corpus/ci.
    std::os::unix::fs::symlink(Path::new(ROOT).join("experiments"), dir.join("experiments"))
        .unwrap();
    std::fs::create_dir_all(dir.join("target/release")).unwrap();
    std::os::unix::fs::symlink(ENGAGE, dir.join("target/release/engage")).unwrap();
    engage(
        dir,
        &[
            "simulate",
            "--config",
            "experiments/sim/ci.toml",
            "--out",
            "corpus/ci",
        ],
    );

    let t0 = Instant::now();
    let submitted = bash(dir, &readme_commands());
    wait_for_jobs(dir, Duration::from_secs(900));
    println!(
        "README commands: {:.0} s on Slurm; submitted:\n{submitted}",
        t0.elapsed().as_secs_f64()
    );
    let logs = job_logs(dir);
    let merged = dir.join("results/svm_5class_telemeter.json");
    assert!(merged.exists(), "no merged report; job output:\n{logs}");

    // The same stages in one process each.
    engage(
        dir,
        &["extract", "--corpus", "corpus/ci", "--out", "frames-one"],
    );
    let frames = files(&dir.join("corpus/ci/frames"), "", ".parquet");
    assert_eq!(frames.len(), 3, "one frames file per session");
    for f in &frames {
        same_bytes(f, &dir.join("frames-one").join(f.file_name().unwrap()));
    }
    engage(
        dir,
        &[
            "label",
            "--corpus",
            "corpus/ci",
            "--no-review",
            "--out",
            "corpus-one.parquet",
        ],
    );
    same_bytes(
        &dir.join("corpus/ci/corpus.parquet"),
        &dir.join("corpus-one.parquet"),
    );
    engage(
        dir,
        &[
            "cv",
            "--config",
            "experiments/cv/svm_5class_telemeter.toml",
            "--input",
            "corpus/ci/corpus.parquet",
            "--out",
            "one.json",
        ],
    );
    let (a, b) = (
        without_timings(&merged),
        without_timings(&dir.join("one.json")),
    );
    assert!(a.contains("\"complete\": true"), "{a}");
    assert_eq!(a, b, "merged folds differ from one cv run");

    // The whole chain in one command, one classification (the corpus is extracted already).
    let t1 = Instant::now();
    bash(
        dir,
        "export ENGAGE=$PWD/target/release/engage RESULTS=results-paper CONFIGS=experiments/cv/svm_5class_telemeter.toml\nexperiments/slurm/paper.sh corpus/ci",
    );
    wait_for_jobs(dir, Duration::from_secs(900));
    println!("paper.sh: {:.0} s on Slurm", t1.elapsed().as_secs_f64());
    let paper = dir.join("results-paper/svm_5class_telemeter.json");
    assert!(
        paper.exists(),
        "paper.sh wrote no report:\n{}",
        job_logs(dir)
    );
    assert_eq!(without_timings(&paper), b);
    let tex = std::fs::read_to_string(dir.join("results-paper/tables/cv_classes.tex")).unwrap();
    engage::report::table::check_latex(&tex).unwrap();
    assert!(tex.contains("will\\_interact"), "{tex}");
}

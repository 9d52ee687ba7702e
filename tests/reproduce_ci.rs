//! CI reproduces the paper on a small simulated corpus (`experiments/ci.toml`) and checks
//! the outputs: every table and figure present, rates within [0, 1], confusion matrices that
//! sum to the fold sizes, LaTeX that parses, images that decode, and the same bytes twice;
//! and, on the same corpus, the face extractor's recall and false alarms against the truth.

use std::path::Path;
use std::process::Command;

use engage::report::table::check_latex;

fn reproduce(corpus: &Path, out: &Path) {
    reproduce_with(Path::new("experiments/ci.toml"), corpus, out)
}

fn reproduce_with(config: &Path, corpus: &Path, out: &Path) {
    let status = Command::new(env!("CARGO_BIN_EXE_engage"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["-q", "reproduce", "--config"])
        .arg(config)
        .arg("--corpus")
        .arg(corpus)
        .arg("--out")
        .arg(out)
        .status()
        .unwrap();
    // 0, or 3 when label contradictions remain for review
    assert!(
        matches!(status.code(), Some(0) | Some(3)),
        "reproduce exited {status:?}"
    );
}

fn simulate(corpus: &Path) {
    let status = Command::new(env!("CARGO_BIN_EXE_engage"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args([
            "-q",
            "simulate",
            "--config",
            "experiments/sim/ci.toml",
            "--out",
        ])
        .arg(corpus)
        .status()
        .unwrap();
    assert!(status.success());
}

fn files(dir: &Path, ext: &str) -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == ext))
        .collect();
    v.sort();
    v
}

/// Every table compiles with pdflatex in an article (skipped, and said so, without
/// pdflatex); tables wider than the text column are listed.
fn pdflatex_compiles(tables: &[std::path::PathBuf]) {
    if Command::new("pdflatex").arg("--version").output().is_err() {
        println!("skipped: pdflatex compile of the tables (no pdflatex; Debian: texlive-latex-recommended)");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for t in tables {
        let doc = format!(
            "\\documentclass{{article}}\n\\usepackage[table]{{xcolor}}\n\\begin{{document}}\n{}\n\\end{{document}}\n",
            std::fs::read_to_string(t).unwrap()
        );
        let stem = t.file_stem().unwrap().to_string_lossy().to_string();
        std::fs::write(dir.path().join(format!("{stem}.tex")), doc).unwrap();
        let out = Command::new("pdflatex")
            .current_dir(dir.path())
            .args(["-interaction=nonstopmode", "-halt-on-error"])
            .arg(format!("{stem}.tex"))
            .output()
            .unwrap();
        let log = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{}: pdflatex failed:\n{log}",
            t.display()
        );
        if log.contains("Overfull \\hbox") {
            println!("{}: wider than an article column", t.display());
        }
    }
}

fn check_rates(v: &serde_json::Value, path: &str) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                let p = format!("{path}.{k}");
                if ["precision", "recall", "f1", "accuracy", "kappa_free"].contains(&k.as_str()) {
                    if let Some(f) = x.as_f64() {
                        assert!((0.0..=1.0).contains(&f), "{p} = {f} is not a rate");
                    }
                }
                check_rates(x, &p);
            }
        }
        serde_json::Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| check_rates(x, &format!("{path}[{i}]"))),
        _ => {}
    }
}

#[test]
fn ci_reproduction_writes_every_table_and_figure() {
    let dir = tempfile::tempdir().unwrap();
    let corpus = dir.path().join("corpus");
    simulate(&corpus);
    let out = dir.path().join("out");
    reproduce(&corpus, &out);

    let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    for heading in [
        "The dataset in numbers",
        "First experiment",
        "MRMR",
        "k-means",
        "Second experiment",
        "Grouped folds",
        "Anticipation",
    ] {
        assert!(
            report.contains(heading),
            "REPORT.md has a section on {heading}"
        );
    }
    assert!(
        report.contains("simulated"),
        "the report says the corpus is simulated"
    );

    let tables = out.join("tables");
    let tex = files(&tables, "tex");
    assert!(tex.len() >= 8, "tables: {tex:?}");
    for t in &tex {
        let text = std::fs::read_to_string(t).unwrap();
        check_latex(&text).unwrap_or_else(|e| panic!("{}: {e}", t.display()));
        let stem = t.file_stem().unwrap().to_string_lossy().to_string();
        assert!(
            tables.join(format!("{stem}.md")).exists()
                && tables.join(format!("{stem}.csv")).exists()
        );
    }
    pdflatex_compiles(&tex);
    for name in [
        "mlp_5class",
        "svm_5class",
        "svm_3class",
        "mrmr32",
        "mrmr99",
        "kmeans",
    ] {
        assert!(tables.join(format!("{name}.tex")).exists(), "table {name}");
    }
    let figures = out.join("figures");
    let pngs = files(&figures, "png");
    for name in [
        "class_shares_5",
        "class_shares_3",
        "mrmr_precision",
        "mrmr_recall",
        "kmeans_separation",
    ] {
        assert!(
            figures.join(format!("{name}.png")).exists(),
            "figure {name}"
        );
        assert!(
            figures.join(format!("{name}.svg")).exists(),
            "figure {name} svg"
        );
    }
    for p in &pngs {
        image::open(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    }

    // confusion matrices sum to the test folds; every rate is a rate
    let results = out.join("results");
    let mut checked = 0;
    for j in files(&results, "json") {
        let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&j).unwrap()).unwrap();
        check_rates(&v, &j.display().to_string());
        if let (Some(confusions), Some(sizes)) = (
            v.get("fold_confusions").and_then(|c| c.as_array()),
            v.get("fold_test_sizes").and_then(|c| c.as_array()),
        ) {
            for (m, n) in confusions.iter().zip(sizes) {
                let total: u64 = m
                    .as_array()
                    .unwrap()
                    .iter()
                    .flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_u64().unwrap()))
                    .sum();
                assert_eq!(
                    total,
                    n.as_u64().unwrap(),
                    "{}: a fold's confusion matrix sums to its test size",
                    j.display()
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 10, "checked {checked} fold confusion matrices");

    // the extractor's faces (range check on) against the simulator's truth
    let faces = Command::new(env!("CARGO_BIN_EXE_engage"))
        .args(["-q", "evaluate", "faces", "--json", "--corpus"])
        .arg(&corpus)
        .output()
        .unwrap();
    assert!(faces.status.success(), "evaluate faces: {faces:?}");
    let v: serde_json::Value = serde_json::from_slice(&faces.stdout).unwrap();
    let all = &v["overall"];
    // The realistic world gives frontal-face truth only to heads within 25 degrees of the
    // camera axis, so fewer faces are eligible than in the clean world (seed 7: 16).
    assert!(all["eligible_faces"].as_u64().unwrap() >= 10, "{all}");
    assert!(all["recall"].as_f64().unwrap() >= 0.9, "{all}");
    assert!(
        all["false_positives_per_100_frames"].as_f64().unwrap() <= 1.0,
        "{all}"
    );

    curve_points_are_taken_from_the_first_experiment(dir.path(), &corpus);

    // deterministic: the same config gives byte-identical tables
    let again = dir.path().join("again");
    reproduce(&corpus, &again);
    for t in files(&tables, "md") {
        let other = again.join("tables").join(t.file_name().unwrap());
        assert_eq!(
            std::fs::read(&t).unwrap(),
            std::fs::read(&other).unwrap(),
            "{} differs between two runs",
            t.display()
        );
    }
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

/// With the curve's folds those of the first experiment, the curve's telemeter point and its
/// k = 32 point (the 32 multimodal features) are the first experiment's SVM
/// cross-validations, not fitted again; run without the first experiment, the telemeter
/// point is fitted and comes out the same to the bit.
fn curve_points_are_taken_from_the_first_experiment(dir: &Path, corpus: &Path) {
    let config = |run: &str| {
        let path = dir.join(format!("same_folds_{}.toml", run.len()));
        std::fs::write(
            &path,
            format!(
                "seed = 0\nrun = [{run}]\n[cv]\nfolds = 3\nfold_kind = \"paper\"\nsvm_max_train = 1500\nmlp_max_train = 1500\nmlp_epochs = 5\n[mrmr]\ncurve_max_k = 32\ncurve_folds = 3\ncurve_max_train = 1500\n"
            ),
        )
        .unwrap();
        path
    };
    let (both, alone) = (dir.join("both"), dir.join("alone"));
    reproduce_with(&config("\"first\", \"mrmr\""), corpus, &both);
    reproduce_with(&config("\"mrmr\""), corpus, &alone);
    let curve = json(&both.join("results/mrmr32.json"));
    let fitted = json(&alone.join("results/mrmr32.json"));
    let weighted = |name: &str| {
        let v = json(&both.join(format!("results/{name}.json")));
        let w = &v["report"]["pooled"]["weighted_avg"];
        (
            w["precision"].as_f64().unwrap(),
            w["recall"].as_f64().unwrap(),
        )
    };
    let pr = |p: &serde_json::Value| {
        (
            p["precision"].as_f64().unwrap(),
            p["recall"].as_f64().unwrap(),
        )
    };

    let tel = &curve["telemeter"];
    assert_eq!(tel["same_as"], "svm_5class_telemeter");
    assert_eq!(pr(tel), weighted("svm_5class_telemeter"));
    assert!(fitted["telemeter"]["same_as"].is_null());
    assert_eq!(
        pr(&fitted["telemeter"]),
        pr(tel),
        "the fitted telemeter point is the same"
    );
    assert_eq!(tel["fits"].as_array().unwrap().len(), 3);

    let points = curve["curve"].as_array().unwrap();
    assert_eq!(points.len(), 32);
    let top = points.iter().find(|p| p["k"] == 32).unwrap();
    assert_eq!(top["same_as"], "svm_5class_multimodal");
    assert_eq!(pr(top), weighted("svm_5class_multimodal"));
    // the other points are fitted, from k = 4 (`curve_warm_min_k`) each warm from the one
    // before, below it from zero
    for p in points.iter().filter(|p| p["k"] != 32) {
        assert!(p["same_as"].is_null(), "{p}");
        let warm = p["k"].as_u64().unwrap() >= 4;
        assert!(
            p["fits"]
                .as_array()
                .unwrap()
                .iter()
                .all(|f| f["warm_start"] == warm),
            "{p}"
        );
    }
    // fitted in the curve's feature order, warm from k = 31, the last point differs at most
    // by rounding and the solver's tolerance
    let top_fitted = fitted["curve"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["k"] == 32)
        .unwrap();
    assert!(top_fitted["same_as"].is_null());
    let ((p0, r0), (p1, r1)) = (pr(top), pr(top_fitted));
    assert!(
        (p0 - p1).abs() < 0.01 && (r0 - r1).abs() < 0.01,
        "{p0} {r0} / {p1} {r1}"
    );
    let report = std::fs::read_to_string(both.join("REPORT.md")).unwrap();
    assert!(
        report.contains("not fitted again"),
        "the report says which points were taken"
    );
}

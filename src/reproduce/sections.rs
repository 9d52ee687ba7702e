//! The prose parts of REPORT.md: the preamble (what was run, on what), "the dataset in
//! numbers" next to the paper's, and the appendix with timings and what the same run costs
//! with scikit-learn and Weka.

use std::path::{Path, PathBuf};

use super::data::{dataset_numbers, hms};
use super::{paper, FitRecord, ReproduceConfig, ReproduceError, Run};
use crate::extract::SessionReport;
use crate::labels::LabelSummary;
use crate::report::{BarChart, ReportTable};
use crate::simulate::SimSummary;

pub fn preamble(
    cfg: &ReproduceConfig,
    corpus_dir: &Path,
    simulated: Option<&(PathBuf, SimSummary)>,
    extracted: &[SessionReport],
    labeled: &LabelSummary,
) -> String {
    let mut s = String::from("# Starting engagement detection: a reproduction\n\n");
    s.push_str(&format!(
        "Vaufreydaz, Johal & Combe, *Starting Engagement Detection Toward a Companion Robot Using Multimodal Features*, reproduced by engage {} (`engage reproduce`), seed {}.\n\n",
        env!("CARGO_PKG_VERSION"),
        cfg.seed
    ));
    match simulated {
        Some((path, sim)) => s.push_str(&format!(
            "**The corpus is simulated.** The paper's 300 GB corpus is not available; `engage simulate` built a corpus in the same recording format from `{}` (seed {}, world profile `{}`): {} sessions, {} participants, {} interactions, {} frames ({}); {:.1} % of the frames have a tracked skeleton (the paper: \"more than 70 % of the frames have no information about a skeleton\"). Recordings, notes and ground truth are in `{}`. The extractors and the labeling read only the recordings and the notes, never the ground truth. The numbers below therefore test the method and the tool, not the paper's data: where they differ from the paper's, the simulated world is the first suspect.\n\n",
            path.display(), sim.seed, sim.profile, sim.sessions.len(), sim.participants, sim.interactions, sim.frames, hms(sim.duration_s), 100.0 * sim.frames_with_skeleton as f64 / sim.frames.max(1) as f64, corpus_dir.display()
        )),
        None if corpus_dir.join("truth").is_dir() => s.push_str(&format!(
            "**The corpus is simulated.** `{}` ({} recordings) was written by `engage simulate` (its ground truth is in `truth/`, which neither the extractors nor the labeling read). The numbers test the method and the tool, not the paper's data: where they differ from the paper's, the simulated world is the first suspect.\n\n",
            corpus_dir.display(), extracted.len()
        )),
        None => s.push_str(&format!("Corpus: `{}` ({} recordings).\n\n", corpus_dir.display(), extracted.len())),
    }
    let frames: usize = extracted.iter().map(|r| r.frames).sum();
    s.push_str(&format!(
        "Extraction: {} sessions, {} frames of 80 ms. Labeling: {} frames labeled, {} contradictions left for review (review sheets in `{}/review/`).\n\n",
        extracted.len(), frames, labeled.rows, labeled.unresolved(), corpus_dir.display()
    ));
    if !cfg.note.trim().is_empty() {
        s.push_str(&format!(
            "**What this configuration shortens.** {}\n\n",
            cfg.note.trim().replace('\n', " ")
        ));
    }
    s.push_str("Every table is also written as LaTeX (the paper's layout, the `will_interact` row highlighted) and CSV in `tables/`, every figure as SVG and PNG in `figures/`, and every number with its configuration as JSON in `results/`.\n");
    s
}

pub fn dataset(run: &mut Run) -> Result<(), ReproduceError> {
    run.stage("dataset", 1);
    let n = dataset_numbers(&run.corpus, run.cfg.cv.folds)?;
    let mut t = ReportTable::new(
        "dataset",
        "The dataset in numbers, this run and the paper",
        &["Measure", "This run", "Paper"],
    );
    let rows: Vec<(&str, String, String)> = vec![
        (
            "frames (80 ms)",
            n.frames.to_string(),
            paper::FRAMES.to_string(),
        ),
        ("recording time", hms(n.duration_s), paper::DURATION.into()),
        (
            "sessions (scenario 1 / 2)",
            format!(
                "{} ({} / {})",
                n.sessions,
                n.sessions_per_scenario.get(&1).unwrap_or(&0),
                n.sessions_per_scenario.get(&2).unwrap_or(&0)
            ),
            "–".into(),
        ),
        (
            "participants",
            n.participants.to_string(),
            paper::PARTICIPANTS.to_string(),
        ),
        (
            "interactions",
            n.interactions.to_string(),
            paper::INTERACTIONS.to_string(),
        ),
        (
            "participants who interacted",
            n.interacting_participants.to_string(),
            paper::INTERACTING_PARTICIPANTS.to_string(),
        ),
        (
            "participants in both scenarios",
            n.participants_in_both_scenarios.to_string(),
            paper::BOTH_SCENARIOS.to_string(),
        ),
        (
            "frames, 3-class corpus",
            n.frames3.to_string(),
            paper::FRAMES_THREE_CLASS.to_string(),
        ),
        (
            "fold train / test / let aside, 5 classes",
            format!(
                "{} / {} / {}",
                n.fold5.train, n.fold5.test, n.fold5.let_aside
            ),
            format!(
                "{} / {} / {}",
                paper::FOLD_5.0,
                paper::FOLD_5.1,
                paper::FOLD_5.2
            ),
        ),
        (
            "fold train / test / let aside, 3 classes",
            format!(
                "{} / {} / {}",
                n.fold3.train, n.fold3.test, n.fold3.let_aside
            ),
            format!("{} / {} / 0", paper::FOLD_3.0, paper::FOLD_3.1),
        ),
    ];
    for (a, b, c) in rows {
        t.push_row(vec![a.into(), b, c]);
    }
    let mut body = run.out.table(t);
    body.push_str("\nThe paper's fold sizes are not all consistent with one rule: 140,292 + 15,587 + 2,321 = 158,200, but 140,292 is not 9 × 15,587. engage's paper-faithful folds split each class into k equal parts and let the remainders aside; the let-aside count is reported with every classification.\n\n");
    let pct =
        |m: &std::collections::BTreeMap<String, usize>, total: usize| -> (Vec<String>, Vec<f64>) {
            let order: Vec<&str> = paper::CLASS_ORDER_5
                .iter()
                .copied()
                .filter(|c| m.contains_key(*c))
                .collect();
            (
                order.iter().map(|s| s.to_string()).collect(),
                order
                    .iter()
                    .map(|c| 100.0 * m[*c] as f64 / total.max(1) as f64)
                    .collect(),
            )
        };
    let (c5, v5) = pct(&n.counts5, n.frames);
    let mut shares = ReportTable::new(
        "class_shares",
        "Percentage of frames per class (5 classes, then 3 classes)",
        &["Class", "5 classes (%)", "3 classes (%)"],
    );
    for (i, c) in c5.iter().enumerate() {
        let three = n
            .counts3
            .get(c)
            .map(|&k| format!("{:.1}", 100.0 * k as f64 / n.frames3.max(1) as f64))
            .unwrap_or_else(|| "–".into());
        shares.push_row(vec![c.clone(), format!("{:.1}", v5[i]), three]);
        if c == "will_interact" {
            shares.highlight.push(i);
        }
    }
    body.push_str(&run.out.table(shares));
    let chart5 = BarChart {
        title: "Percentage of each class in the dataset".into(),
        y_label: "% of frames".into(),
        categories: c5.clone(),
        series: vec![("5 classes".into(), v5)],
    };
    body.push_str(&run.out.figure(
        "class_shares_5",
        "Percentage of each class in the dataset (the paper's first chart)",
        chart5.to_svg()?,
    ));
    let (c3, v3) = pct(&n.counts3, n.frames3);
    let chart3 = BarChart {
        title: "Percentage of frames per event, 3 classes".into(),
        y_label: "% of frames".into(),
        categories: c3,
        series: vec![("3 classes".into(), v3)],
    };
    body.push_str(&run.out.figure(
        "class_shares_3",
        "Percentage of frames per event with 3-classes labeling (the paper's second chart)",
        chart3.to_svg()?,
    ));
    body.push_str("\nThe paper's two class-distribution charts are images without numbers in its source, so only this run's shares are shown.\n");
    run.out.result("dataset", &n);
    run.out.section("The dataset in numbers", body);
    run.tick("dataset");
    Ok(())
}

/// scikit-learn's SVC and Weka's MultilayerPerceptron per-fit times measured on a 2-core
/// machine like this one: SVC 132 s to fit 80,000 x 32 frames and 40 s to predict 20,000;
/// Weka's MLP 50 s for 16,000 frames. Fit time is scaled as n^2 for the SVM (its kernel
/// work), prediction as n_test x n_train, the MLP linearly.
fn estimate_other_tools(fits: &[FitRecord]) -> (f64, f64) {
    let mut svc = 0.0;
    let mut weka = 0.0;
    for f in fits {
        let d = f.n_features as f64 / 32.0;
        if f.model == "svm" {
            let r = f.n_train as f64 / 80_000.0;
            svc += 132.0 * r * r * d + 40.0 * (f.n_test as f64 / 20_000.0) * r * d;
        } else {
            weka += 50.0 * (f.n_train as f64 / 16_000.0) * d.max(0.25);
        }
    }
    (svc, weka)
}

pub fn appendix(cfg: &ReproduceConfig, timings: &[(String, f64)], fits: &[FitRecord]) -> String {
    let mut s = String::from("\n## Run\n\n| stage | seconds |\n|---|---|\n");
    for (k, v) in timings {
        s.push_str(&format!("| {k} | {v:.1} |\n"));
    }
    let svm_s: f64 = fits
        .iter()
        .filter(|f| f.model == "svm")
        .map(|f| f.seconds)
        .sum::<f64>()
        + 0.0;
    // `+ 0.0`: an empty sum is -0.0, printed "-0".
    let mlp_s: f64 = fits
        .iter()
        .filter(|f| f.model != "svm")
        .map(|f| f.seconds)
        .sum::<f64>()
        + 0.0;
    let (svc, weka) = estimate_other_tools(fits);
    s.push_str(&format!(
        "\n**The same fits with other tools.** This run made {} SVM fits ({:.0} s in engage) and {} MLP fits ({:.0} s). From per-fit times measured on a 2-core machine like this one (scikit-learn's SVC: 132 s to fit 80,000 × 32 frames, 40 s to predict 20,000; Weka's MultilayerPerceptron: 50 s for 16,000 frames), scaled to each fit's size (SVM fit as n², prediction as n_test × n_train, MLP linearly), the same fits would take about {} with scikit-learn and {} with Weka.\n",
        fits.iter().filter(|f| f.model == "svm").count(), svm_s,
        fits.iter().filter(|f| f.model != "svm").count(), mlp_s,
        hms(svc), hms(weka)
    ));
    s.push_str(&format!(
        "\nConfig (seed {}):\n\n```toml\n{}```\n",
        cfg.seed,
        toml::to_string(cfg).unwrap_or_default()
    ));
    s
}

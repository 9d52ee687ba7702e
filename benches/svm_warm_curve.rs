//! `CORPUS=corpus.parquet RANKING=top.txt [MAX_TRAIN=20000] [KMAX=8] [FOLD=0] cargo bench
//! --bench svm_warm_curve`: one fold of the MRMR curve (SVM on the top-k features, k = 1 ..
//! KMAX, 5 classes, the paper's folds), each k fitted from zero and from the k - 1 fit's
//! solution; prints time, SMO iterations, test accuracy and the test frames whose class
//! differs. `RANKING` is a comma list of features, best first (`engage mrmr --json`).
//! `MAX_TRAIN=0` fits the whole training fold; `COLD=0` fits warm only (the curve as
//! `engage reproduce` runs it), with no comparison. `CACHE_MB` (default 1000) per binary
//! problem. `MERGE=0` solves identical rows one by one (`SvmParams::merge_identical`).
//! `WARM_MIN_K=4` fits the points below k = 4 from zero (`curve_warm_min_k`; default 2).

use std::path::Path;
use std::time::Instant;

use engage::learn::crossval::split;
use engage::learn::scale::{ScaleKind, Scaler};
use engage::learn::svm::{self, SvmParams};
use engage::learn::{Dataset, FoldKind, FoldSpec};
use engage::table::Table;

fn env(name: &str, default: usize) -> usize {
    std::env::var(name).map_or(default, |v| v.parse().expect("a number"))
}

fn main() {
    let (Ok(corpus), Ok(ranking)) = (std::env::var("CORPUS"), std::env::var("RANKING")) else {
        eprintln!("set CORPUS (a corpus.parquet) and RANKING (a file: features, comma-separated, best first)");
        return;
    };
    let table = Table::read(Path::new(&corpus)).expect("corpus table");
    let top: Vec<String> = std::fs::read_to_string(&ranking)
        .expect("ranking file")
        .trim()
        .split(',')
        .map(String::from)
        .collect();
    let (max_train, kmax, fold) = (env("MAX_TRAIN", 20_000), env("KMAX", 8), env("FOLD", 0));
    let spec = FoldSpec {
        kind: FoldKind::Paper,
        k: 10,
        max_train,
    };
    let first =
        Dataset::from_table(&table, "label", Some(&top[..1]), Some("session")).expect("dataset");
    let folds = split(&first, &spec, 0).expect("folds");
    let fold = &folds.folds[fold];
    let cold_too = env("COLD", 1) != 0;
    let p = SvmParams {
        cache_mb: env("CACHE_MB", 1000) as f64,
        merge_identical: env("MERGE", 1) != 0,
        ..SvmParams::default()
    };
    let iterations = |m: &svm::SvmModel| m.pairs.iter().map(|q| q.iterations).sum::<u64>();
    let warm_min_k = env("WARM_MIN_K", 2);
    let mut start: Option<svm::WarmStart> = None;
    let (mut cold_total, mut warm_total) = (0.0, 0.0);
    println!("k\tcold_s\tcold_iter\tcold_acc\twarm_s\twarm_iter\twarm_acc\tdiffer\ttest");
    for k in 1..=kmax.min(top.len()) {
        let d = Dataset::from_table(&table, "label", Some(&top[..k]), Some("session"))
            .expect("dataset");
        let (mut xtr, ytr) = (d.take_x(&fold.train), d.take_y(&fold.train));
        let (mut xte, yte) = (d.take_x(&fold.test), d.take_y(&fold.test));
        let scaler = Scaler::fit(ScaleKind::Standard, &xtr, k);
        scaler.apply(&mut xtr);
        scaler.apply(&mut xte);
        let accuracy = |pred: &[usize]| {
            pred.iter().zip(&yte).filter(|(a, b)| a == b).count() as f64 / yte.len() as f64
        };
        let cold = cold_too.then(|| {
            let t = Instant::now();
            let m = svm::train(&xtr, k, &ytr, d.n_classes(), &d.classes, &p).expect("fit");
            (m, t.elapsed().as_secs_f64())
        });
        let from = start.as_ref().filter(|_| k >= warm_min_k);
        let t = Instant::now();
        let (warm, solution) =
            svm::train_from(&xtr, k, &ytr, d.n_classes(), &d.classes, &p, from).expect("fit");
        let warm_s = t.elapsed().as_secs_f64();
        let pw = warm.predict(&xte, yte.len());
        let (cold_s, cold_cols) = match &cold {
            Some((m, s)) => {
                let pc = m.predict(&xte, yte.len());
                let differ = pc.iter().zip(&pw).filter(|(a, b)| a != b).count();
                (
                    *s,
                    [
                        format!("{s:.2}"),
                        iterations(m).to_string(),
                        format!("{:.5}", accuracy(&pc)),
                        differ.to_string(),
                    ],
                )
            }
            None => (0.0, ["-".into(), "-".into(), "-".into(), "-".into()]),
        };
        let [cs, ci, ca, differ] = cold_cols;
        println!(
            "{k}\t{cs}\t{ci}\t{ca}\t{warm_s:.2}\t{}\t{:.5}\t{differ}\t{}",
            iterations(&warm),
            accuracy(&pw),
            yte.len()
        );
        cold_total += cold_s;
        warm_total += warm_s;
        start = Some(solution);
    }
    println!(
        "total: from zero {cold_total:.1} s, warm {warm_total:.1} s ({:.2}x)",
        warm_total / cold_total
    );
}

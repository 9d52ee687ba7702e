//! The feature experiments: MRMR on the 32 multimodal features (the appendix ranking and
//! the precision/recall curves against the number of features), MRMR over all 99 features
//! (second experiment), and the k-means check of leave_interact vs someone_around.

use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::classify::{cross_validate_batch, Cv};
use super::output::f2;
use super::{paper, set_names, DoneSvmCv, ReproduceError, Run};
use crate::catalogue::catalogue;
use crate::learn::{CvReport, Dataset, FoldKind, FoldSpec};
use crate::report::{LineChart, ReportTable, Series};
use crate::select::mrmr::{rank, Method, MrmrParams, Ranked};
use crate::select::separation::{separation_sweep, SeparationParams};
use crate::select::FeatureMatrix;

fn mrmr(
    run: &Run,
    feats: &[String],
    labels_three: bool,
    k: usize,
) -> Result<Vec<Ranked>, ReproduceError> {
    let mut m = FeatureMatrix::from_table(&run.corpus, "label", Some(feats))?;
    if labels_three {
        let keep: Vec<String> = [
            "will_interact",
            "leave_interact",
            "no_one",
            "someone_around",
        ]
        .iter()
        .filter(|c| m.labels.contains(&c.to_string()))
        .map(|c| c.to_string())
        .collect();
        m = m.only_classes(&keep)?;
        // leave_interact becomes someone_around in the 3-class corpus
        let leave = m.labels.iter().position(|l| l == "leave_interact");
        let around = m.labels.iter().position(|l| l == "someone_around");
        if let (Some(l), Some(a)) = (leave, around) {
            for c in m.classes.iter_mut() {
                if *c == l {
                    *c = a;
                }
            }
        }
    }
    let method: Method = run
        .cfg
        .mrmr
        .method
        .parse()
        .map_err(ReproduceError::Config)?;
    let params = MrmrParams {
        threshold: Some(run.cfg.mrmr.threshold),
        ..MrmrParams::default()
    };
    Ok(rank(
        &m.column_refs(),
        &m.names,
        &m.classes,
        method,
        k.min(feats.len()),
        &params,
    )?)
}

/// One curve point: pooled weighted precision and recall, and those of will_interact.
type Point = (f64, f64, f64, f64);

/// One curve point's SVM cross-validation: its scores, per fit its support vectors, gamma
/// and seconds, and the name of the earlier results it was taken from, if it was.
struct Scored {
    point: Point,
    fits: serde_json::Value,
    same_as: Option<String>,
}

/// The folds of every curve point.
pub(super) fn curve_spec(run: &Run) -> FoldSpec {
    FoldSpec {
        kind: FoldKind::Paper,
        k: run.cfg.mrmr.curve_folds,
        max_train: run.cfg.mrmr.curve_max_train,
    }
}

/// The first experiment's SVM cross-validation with the features of `feats` (in any order:
/// the model is the same) under the folds of `spec`, if the run made one.
fn done_cv<'r>(run: &'r Run, feats: &[String], spec: &FoldSpec) -> Option<&'r DoneSvmCv> {
    run.svm_cvs.iter().find(|c| {
        c.spec == *spec
            && c.features.len() == feats.len()
            && feats.iter().all(|f| c.features.contains(f))
    })
}

/// SVM cross-validations on each feature list as one batch of fits (longest first). The
/// first `chained` lists, when they are nested, may each start from the one before it (warm
/// starts); a list the first experiment already cross-validated on the same folds is taken
/// from it, unless the next list warms from it.
fn svm_points(
    run: &mut Run,
    sets: &[(String, Vec<String>)],
    chained: usize,
) -> Result<Vec<Scored>, ReproduceError> {
    let spec = curve_spec(run);
    // list i (i + 1 features) starts from list i - 1
    let (warm, min_k) = (run.cfg.mrmr.curve_warm_start, run.cfg.mrmr.curve_warm_min_k);
    let warms = |i: usize| warm && i > 0 && i < chained && i + 1 >= min_k;
    let taken: Vec<Option<(String, CvReport)>> = sets
        .iter()
        .enumerate()
        .map(|(i, (_, f))| {
            let warms_next = warms(i + 1);
            (!warms_next)
                .then(|| done_cv(run, f, &spec))
                .flatten()
                .map(|c| (c.name.clone(), c.report.clone()))
        })
        .collect();
    let fitted: Vec<usize> = (0..sets.len()).filter(|&i| taken[i].is_none()).collect();
    let data = fitted
        .iter()
        .map(|&i| Dataset::from_table(&run.corpus, "label", Some(&sets[i].1), Some("session")))
        .collect::<Result<Vec<_>, _>>()?;
    // Every list that warms another is fitted, so the chain's lists keep their positions.
    let cvs: Vec<Cv> = fitted
        .iter()
        .zip(&data)
        .enumerate()
        .map(|(j, (&i, d))| Cv {
            name: sets[i].0.clone(),
            data: d,
            model: "svm",
            set: sets[i].0.clone(),
            map_three: false,
            spec: spec.clone(),
            warm_from: warms(i).then(|| {
                debug_assert_eq!(fitted[j - 1], i - 1);
                j - 1
            }),
        })
        .collect();
    let mut done = cross_validate_batch(run, &cvs, false)?.into_iter();
    let mut out = Vec::with_capacity(sets.len());
    for t in taken {
        let (report, same_as) = match t {
            Some((name, report)) => (report, Some(name)),
            None => (done.next().expect("one report per fitted list").0, None),
        };
        let w = report
            .pooled
            .per_class
            .iter()
            .find(|c| c.class == "will_interact");
        let point = (
            report.pooled.weighted_avg.precision,
            report.pooled.weighted_avg.recall,
            w.map_or(f64::NAN, |c| c.precision),
            w.map_or(f64::NAN, |c| c.recall),
        );
        let fits = serde_json::json!(report
            .folds
            .iter()
            .map(|f| serde_json::json!({
                "fold": f.fold,
                "train_size": f.train_size,
                "n_support": f.n_support,
                "gamma": f.gamma,
                "smo_iterations": f.smo_iterations,
                "warm_start": f.warm_start,
                "train_seconds": f.train_seconds,
                "predict_seconds": f.predict_seconds,
                "accuracy": f.metrics.accuracy,
            }))
            .collect::<Vec<_>>());
        out.push(Scored {
            point,
            fits,
            same_as,
        });
    }
    Ok(out)
}

pub fn mrmr32(run: &mut Run) -> Result<(), ReproduceError> {
    let kmax = run.cfg.mrmr.curve_max_k;
    run.stage("mrmr", 1);
    let mm = set_names("multimodal");
    let ranked = mrmr(run, &mm, false, 32)?;
    run.tick("ranking");
    let cat = catalogue();
    let mut t = ReportTable::new(
        "mrmr32",
        &format!(
            "MRMR ({}) output on the 32 features, next to the paper's order",
            run.cfg.mrmr.method.to_uppercase()
        ),
        &[
            "Order",
            "Short name",
            "Unit",
            "Score",
            "Paper order",
            "Paper's feature at this rank",
        ],
    );
    for (i, r) in ranked.iter().enumerate() {
        let f = &cat.features[cat.index_of(&r.name).expect("catalogue feature")];
        t.push_row(vec![
            (i + 1).to_string(),
            r.name.clone(),
            f.unit.clone(),
            format!("{:.4}", r.score),
            f.multimodal_rank.map(|x| x.to_string()).unwrap_or_default(),
            mm[i].clone(),
        ]);
    }
    let top: Vec<String> = ranked.iter().map(|r| r.name.clone()).collect();
    let top7: Vec<String> = top.iter().take(7).cloned().collect();
    let shared = top7
        .iter()
        .filter(|n| paper::MRMR_TOP7.contains(&n.as_str()))
        .count();
    let mut body = run.out.table(t);
    body.push_str(&format!(
        "\nThis run's seven highest-ranked features: {}. The paper's: {}. {shared} of the seven are shared.\n\n",
        top7.join(", "),
        paper::MRMR_TOP7.join(", ")
    ));
    run.top7 = Some(top7);

    // the curve: SVM on the top-k features for k = 1 .. kmax (each fold's fit starting from
    // the k - 1 fit's solution) and the telemeter reference, all folds of all points in one
    // batch; reported from kmax down
    let mut sets: Vec<(String, Vec<String>)> = (1..=kmax)
        .map(|k| (format!("top {k}"), top[..k].to_vec()))
        .collect();
    sets.push(("telemeter".into(), set_names("telemeter")));
    let mut scored = svm_points(run, &sets, kmax)?;
    let tel_scored = scored.pop().expect("telemeter point");
    let tel = tel_scored.point;
    let taken: Vec<String> = scored
        .iter()
        .zip(1..)
        .filter_map(|(s, k)| s.same_as.as_ref().map(|n| format!("k = {k} (`{n}`)")))
        .chain(
            tel_scored
                .same_as
                .as_ref()
                .map(|n| format!("the telemeter point (`{n}`)")),
        )
        .collect();
    let json_point = |s: &Scored, k: Option<usize>| {
        let p = s.point;
        let mut v = serde_json::json!({"precision": p.0, "recall": p.1, "will_interact_precision": p.2, "will_interact_recall": p.3, "fits": s.fits, "same_as": s.same_as});
        if let Some(k) = k {
            v["k"] = k.into();
        }
        v
    };
    let curve_json: Vec<serde_json::Value> = scored
        .iter()
        .zip(1..kmax + 1)
        .rev()
        .map(|(s, k)| json_point(s, Some(k)))
        .collect();
    let tel_json = json_point(&tel_scored, None);
    let points: Vec<(usize, Point)> = scored
        .iter()
        .zip(1..kmax + 1)
        .map(|(s, k)| (k, s.point))
        .rev()
        .collect();
    let mut curve = ReportTable::new("mrmr_curve", "SVM precision and recall on the top-k MRMR features (weighted over all classes, and for will_interact), with the telemeter condition", &["Features", "Precision (all)", "Recall (all)", "Precision (will_interact)", "Recall (will_interact)"]);
    for (k, (p, r, wp, wr)) in &points {
        curve.push_row(vec![k.to_string(), f2(*p), f2(*r), f2(*wp), f2(*wr)]);
    }
    curve.push_row(vec![
        "telemeter (5)".into(),
        f2(tel.0),
        f2(tel.1),
        f2(tel.2),
        f2(tel.3),
    ]);
    curve.highlight.push(curve.rows.len() - 1);
    let series =
        |sel: &dyn Fn(&(f64, f64, f64, f64)) -> f64, tsel: f64, what: &str| -> Vec<Series> {
            vec![
                Series {
                    name: format!("{what}, all events"),
                    points: points.iter().map(|(k, p)| (*k as f64, sel(p))).collect(),
                    reference: false,
                },
                Series {
                    name: format!("{what}, will_interact"),
                    points: points
                        .iter()
                        .map(|(k, p)| (*k as f64, if what == "precision" { p.2 } else { p.3 }))
                        .collect(),
                    reference: false,
                },
                Series {
                    name: "telemeter condition, all events".into(),
                    points: vec![(1.0, tsel), (kmax as f64, tsel)],
                    reference: true,
                },
                Series {
                    name: "telemeter condition, will_interact".into(),
                    points: vec![
                        (1.0, if what == "precision" { tel.2 } else { tel.3 }),
                        (kmax as f64, if what == "precision" { tel.2 } else { tel.3 }),
                    ],
                    reference: true,
                },
            ]
        };
    let chart = |what: &str, s: Vec<Series>| LineChart {
        title: format!(
            "{} with the decreasing number of multimodal features",
            if what == "precision" {
                "Precision"
            } else {
                "Recall"
            }
        ),
        x_label: "number of MRMR features".into(),
        y_label: what.into(),
        series: s,
        y_range: Some((0.0, 1.0)),
        log_x: false,
        reverse_x: true,
    };
    body.push_str(&run.out.table(curve));
    body.push_str(&run.out.figure("mrmr_precision", "Precision evolution with the decreasing number of multimodal features, against the telemeter condition", chart("precision", series(&|p| p.0, tel.0, "precision")).to_svg()?));
    body.push_str(&run.out.figure("mrmr_recall", "Recall evolution with the decreasing number of multimodal features, against the telemeter condition", chart("recall", series(&|p| p.1, tel.1, "recall")).to_svg()?));
    body.push_str(&format!("\nThe paper: {}. Each curve point here is an SVM under {}-fold stratified cross-validation{}.\n", paper::MRMR_CURVE_CLAIM, run.cfg.mrmr.curve_folds, if run.cfg.mrmr.curve_max_train > 0 { format!(" with at most {} training frames per fold", run.cfg.mrmr.curve_max_train) } else { String::new() }));
    if run.cfg.mrmr.curve_warm_start {
        body.push_str(&format!("Each fold's fit of a point from k = {} on starts from the previous point's solution on that fold (`curve_warm_start`, `curve_warm_min_k`): the same optimum to the solver's tolerance in fewer SMO iterations, so a fold's predictions may differ from a fit from zero in a frame or two near the boundary.\n", run.cfg.mrmr.curve_warm_min_k.max(2)));
    }
    if !taken.is_empty() {
        body.push_str(&format!("The first experiment cross-validated the same features on the same folds for {}: those points are its results, not fitted again (`same_as` in the JSON).\n", taken.join(" and ")));
    }
    run.out.result(
        "mrmr32",
        &serde_json::json!({ "ranking": ranked, "curve": curve_json, "telemeter": tel_json }),
    );
    run.out.section("MRMR on the 32 multimodal features", body);
    Ok(())
}

pub fn mrmr99(run: &mut Run) -> Result<(), ReproduceError> {
    run.stage("mrmr 99", 1);
    let full = set_names("full");
    let n = run.cfg.mrmr.top_full;
    let ranked = mrmr(run, &full, true, n)?;
    run.tick("ranking");
    let mut t = ReportTable::new(
        "mrmr99",
        &format!(
            "MRMR ({}) over all 99 features, 3 classes: the top {n}",
            run.cfg.mrmr.method.to_uppercase()
        ),
        &["Order", "Feature", "Group", "Score"],
    );
    let cat = catalogue();
    for (i, r) in ranked.iter().enumerate() {
        let f = &cat.features[cat.index_of(&r.name).expect("catalogue feature")];
        t.push_row(vec![
            (i + 1).to_string(),
            r.name.clone(),
            format!("{:?}", f.group),
            format!("{:.4}", r.score),
        ]);
    }
    let mut body = run.out.table(t);
    body.push_str(&format!(
        "\nThe paper: {}. Here the top feature is {}.\n",
        paper::MRMR99_CLAIM,
        ranked.first().map_or("–", |r| r.name.as_str())
    ));
    run.out.result("mrmr99", &ranked);
    let prev = run
        .out
        .sections
        .iter()
        .position(|s| s.title.starts_with("Second experiment"));
    match prev {
        Some(i) => run.out.sections[i]
            .body
            .push_str(&format!("\n### MRMR over all 99 features\n\n{body}")),
        None => run
            .out
            .section("Second experiment: MRMR over all 99 features", body),
    }
    Ok(())
}

pub fn kmeans(run: &mut Run) -> Result<(), ReproduceError> {
    let cfg = &run.cfg.kmeans;
    let feats: Vec<String> = match cfg.features.as_str() {
        "multimodal" => set_names("multimodal"),
        _ => run
            .top7
            .clone()
            .unwrap_or_else(|| paper::MRMR_TOP7.iter().map(|s| s.to_string()).collect()),
    };
    let mut m = FeatureMatrix::from_table(&run.corpus, "label", Some(&feats))?;
    let classes = [cfg.classes[0].clone(), cfg.classes[1].clone()];
    m = m.only_classes(&classes)?;
    if cfg.max_frames > 0 && m.classes.len() > cfg.max_frames {
        let mut rows: Vec<usize> = (0..m.classes.len()).collect();
        rows.shuffle(&mut ChaCha8Rng::seed_from_u64(run.cfg.seed));
        rows.truncate(cfg.max_frames);
        rows.sort_unstable();
        m.columns = m
            .columns
            .iter()
            .map(|c| rows.iter().map(|&r| c[r]).collect())
            .collect();
        m.classes = rows.iter().map(|&r| m.classes[r]).collect();
    }
    // standardised features: the 7 features have different units (m, m/s, px, rad)
    for c in m.columns.iter_mut() {
        let n = c.len().max(1) as f64;
        let mean = c.iter().sum::<f64>() / n;
        let sd = (c.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n).sqrt();
        if sd > 0.0 {
            c.iter_mut().for_each(|x| *x = (*x - mean) / sd);
        }
    }
    let distinct =
        crate::select::kmeans::Points::from_columns(&m.column_refs(), &m.names)?.distinct();
    let mut ks = run.cfg.kmeans_grid();
    let dropped: Vec<usize> = ks.iter().copied().filter(|&k| k > distinct).collect();
    ks.retain(|&k| k <= distinct);
    run.stage("kmeans", ks.len());
    let mut params = SeparationParams {
        classes: classes.clone(),
        ..SeparationParams::default()
    };
    params.kmeans.seed = run.cfg.seed;
    let on_event = run.on_event;
    let rows = separation_sweep(&m, &ks, &params, &|r| {
        on_event(super::Event::Tick(format!("k = {}", r.k)))
    })?;
    let mut t = ReportTable::new("kmeans", &format!("k-means on {} ({} frames of {} and {}): how the two classes distribute over the clusters", feats.join(", "), m.classes.len(), classes[0], classes[1]), &["k", "Clusters used", "Frames in dominated clusters (≥ 90%)", &format!("… of {}", classes[0]), &format!("… of {}", classes[1]), "NMI", "Cramér's V"]);
    for r in &rows {
        let x = &r.measures;
        t.push_row(vec![
            r.k.to_string(),
            x.clusters_used.to_string(),
            f2(x.dominated_share),
            f2(x.dominated_share_a),
            f2(x.dominated_share_b),
            format!("{:.3}", x.nmi),
            format!("{:.3}", x.cramers_v),
        ]);
    }
    let chart = crate::report::kmeans::separation_chart(&rows, &classes);
    let mut body = format!("Features z-scored; k-means++ seeding (seed {}), Lloyd iterations with bounds, one initialisation per k.\n\n", run.cfg.seed);
    body.push_str(&run.out.table(t));
    body.push_str(&run.out.figure(
        "kmeans_separation",
        "Cluster/class separation of leave_interact and someone_around against k",
        chart.to_svg()?,
    ));
    if !dropped.is_empty() {
        body.push_str(&format!("\nk = {dropped:?} exceed the {distinct} distinct points of this corpus and were not run.\n"));
    }
    body.push_str(&format!("\nThe paper: {}. A clustering separates the two classes when most frames sit in dominated clusters and NMI and Cramér's V are high; the share of dominated clusters grows with k by itself as clusters get small, so it is read against NMI and Cramér's V.\n", paper::KMEANS_CLAIM));
    run.out.result("kmeans", &rows);
    run.out
        .section("k-means check of leave_interact vs someone_around", body);
    Ok(())
}

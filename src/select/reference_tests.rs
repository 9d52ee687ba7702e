//! Rankings of the reference implementations on their own kind of data, feature for
//! feature. The expected lists were produced by the reference packages themselves:
//!
//! * `discrete_ties_120x25.csv`: three-state features (−1/0/1, like Peng's sample sets
//!   `test_colon_s3.csv`), with exact duplicates so that relevances tie. Expected: pymrmr
//!   0.1.11 (`pymrmr.mRMR(df, "MID"|"MIQ", 25)`), which wraps Peng's C++ program. A stable
//!   sort of the relevances would already differ from it at MIQ position 3 and MID
//!   position 13: the ties fall as the program's quicksort leaves them.
//! * `continuous_150x10.csv` (plus a constant column): mrmr_selection 0.2.8
//!   (`mrmr.mrmr_classif(X, y, K=11)`, i.e. F-test relevance, mean |r| redundancy, FCQ),
//!   which leaves the constant column out; and pymrmr on the table discretised as Peng's
//!   program does at t = 1 (z-score in single precision, ±1 sd), against engage's own
//!   discretisation of the raw values.
//!
//! `benches/compare_mrmr.py` regenerates such tables and repeats the comparison at larger
//! sizes.

use std::path::Path;

use super::*;

fn ranking(
    file: &str,
    method: Method,
    k: usize,
    params: &MrmrParams,
    features: Option<&[String]>,
) -> Vec<String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("src/select/testdata")
        .join(file);
    let t = Table::read(&path).unwrap();
    let m = FeatureMatrix::from_table(&t, "class", features).unwrap();
    rank(&m.column_refs(), &m.names, &m.classes, method, k, params)
        .unwrap()
        .into_iter()
        .map(|r| r.name)
        .collect()
}

fn list(s: &str) -> Vec<String> {
    s.split_whitespace().map(String::from).collect()
}

#[test]
fn pymrmr_on_discrete_data_with_ties() {
    let p = MrmrParams {
        threshold: None,
        pool: Some(5000),
        detect_discrete: false,
    };
    assert_eq!(
        ranking("discrete_ties_120x25.csv", Method::Mid, 25, &p, None),
        list("g15 g20 g10 g5 g0 g17 g22 g12 g7 g18 g8 g13 g6 g2 g23 g4 g3 g14 g9 g24 g19 g21 g16 g11 g1")
    );
    assert_eq!(
        ranking("discrete_ties_120x25.csv", Method::Miq, 25, &p, None),
        list("g15 g3 g6 g22 g8 g10 g0 g7 g20 g2 g17 g5 g18 g13 g12 g4 g23 g9 g14 g24 g19 g21 g16 g11 g1")
    );
}

#[test]
fn mrmr_selection_fcq_on_continuous_data() {
    assert_eq!(
        ranking(
            "continuous_150x10.csv",
            Method::Fcq,
            11,
            &MrmrParams::default(),
            None
        ),
        list("x4 x1 x5 x6 x2 x7 x0 x3 x8 x9")
    );
}

#[test]
fn pymrmr_after_peng_discretisation() {
    let xs: Vec<String> = (0..10).map(|i| format!("x{i}")).collect();
    let p = MrmrParams::default();
    assert_eq!(
        ranking("continuous_150x10.csv", Method::Mid, 10, &p, Some(&xs)),
        list("x4 x6 x3 x5 x0 x9 x7 x1 x8 x2")
    );
    assert_eq!(
        ranking("continuous_150x10.csv", Method::Miq, 10, &p, Some(&xs)),
        list("x4 x5 x3 x7 x0 x6 x1 x9 x2 x8")
    );
}

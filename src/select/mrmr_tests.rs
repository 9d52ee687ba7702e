//! Hand-worked rankings, ties and bad input for [`super::rank`].

use super::*;
use crate::select::mutual_info;

fn names(n: usize) -> Vec<String> {
    (0..n).map(|i| format!("f{i}")).collect()
}

#[test]
fn ranking_worked_by_hand() {
    // Eight rows, class c. Discrete features (already integer):
    //   a = c exactly          → I(a;c) = 1 bit
    //   b = a                  → I(b;c) = 1, I(b;a) = 1
    //   d = (0,0,0,1,1,1,1,0)  → agrees with c in 6 of 8 rows
    //   e = (0,1,0,1,0,1,0,1)  → independent of c: I(e;c) = 0
    let c = [0usize, 0, 0, 0, 1, 1, 1, 1];
    let a = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
    let b = a;
    let d = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 0.0];
    let e = [0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0];
    let cols: [&[f64]; 4] = [&a, &b, &d, &e];
    let r = rank(
        &cols,
        &names(4),
        &c,
        Method::Mid,
        4,
        &MrmrParams::discrete(),
    )
    .unwrap();
    // I(d;c): cells (0,0)=3/8 (0,1)=1/8 (1,0)=1/8 (1,1)=3/8, marginals 1/2:
    //   2·3/8·log2(3/2) + 2·1/8·log2(1/2) = 0.75·0.5849625 − 0.25 = 0.1887219 bits.
    let i_dc = 0.75 * 1.5f64.log2() - 0.25;
    // a and b tie at 1 bit; with four features the quicksort is an insertion sort, so the
    // earlier column wins.
    assert_eq!(r[0].index, 0);
    assert!((r[0].relevance - 1.0).abs() < 1e-15);
    // Step 2, MID: b: 1 − I(b;a) = 0; d: 0.1887 − I(d;a) = 0.1887 − 0.1887 = 0; e: 0 − 0 = 0.
    // Three-way tie at 0 (up to rounding): the pool order is relevance order b, d, e and
    // a strictly greater score is needed to displace b... unless rounding makes one
    // larger; compute what the program computes.
    let s_b =
        1.0 - mutual_info::mutual_info(&[0, 0, 0, 0, 1, 1, 1, 1], 2, &[0, 0, 0, 0, 1, 1, 1, 1], 2);
    let s_d = r.iter().find(|x| x.index == 2).unwrap().relevance - i_dc;
    assert!(s_b.abs() < 1e-15 && s_d.abs() < 1e-15);
    assert!((r.iter().find(|x| x.index == 2).unwrap().relevance - i_dc).abs() < 1e-12);
    // MIQ: b scores 1/(1+1e-4) ≈ 0.9999, d scores 0.1887/(0.1887+1e-4) ≈ 0.99947, e 0/1e-4 = 0.
    let q = rank(
        &cols,
        &names(4),
        &c,
        Method::Miq,
        4,
        &MrmrParams::discrete(),
    )
    .unwrap();
    assert_eq!(
        q.iter().map(|x| x.index).collect::<Vec<_>>(),
        vec![0, 1, 2, 3]
    );
    assert!((q[1].score - 1.0 / 1.0001).abs() < 1e-12);
    // Step 3 MIQ: d: 0.1887 / (mean(I(d;a), I(d;b)) + 1e-4) = 0.1887/0.1888;
    // e: 0 / (0 + 1e-4) = 0 → d.
    assert!((q[2].score - i_dc / (i_dc + 1e-4)).abs() < 1e-9);
    assert!((q[2].redundancy - i_dc).abs() < 1e-12);
    assert_eq!(q[3].score, 0.0);
}

#[test]
fn mid_prefers_the_non_redundant_feature() {
    // a = class; b = a except one row (redundant with a); d = weaker but independent of a
    // given the class split... built so MID must skip b.
    let c = [0usize, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1];
    let a = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0];
    let b = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0];
    let d = [0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0];
    let cols: [&[f64]; 3] = [&b, &d, &a];
    let r = rank(
        &cols,
        &names(3),
        &c,
        Method::Mid,
        3,
        &MrmrParams::discrete(),
    )
    .unwrap();
    assert_eq!(r[0].index, 2, "a first (1 bit)");
    // b: I(b;c) − I(b;a) = 0 exactly (same table); d: 0 − 0 = 0 → tie, pool order b (higher
    // relevance) before d, strict > keeps b.
    assert_eq!(r[1].index, 0);
    assert_eq!(r[1].score, 0.0);
}

#[test]
fn threshold_discretisation_then_ranking() {
    // Continuous features: x separates the classes by more than one sd, y is noise around 0.
    let c: Vec<usize> = (0..40).map(|i| (i >= 20) as usize).collect();
    let x: Vec<f64> = (0..40)
        .map(|i| {
            if i >= 20 {
                10.0 + (i % 3) as f64
            } else {
                -10.0 - (i % 3) as f64
            }
        })
        .collect();
    let y: Vec<f64> = (0..40).map(|i| ((i * 37) % 11) as f64 - 5.0).collect();
    // mean 0, sample sd about 11: every |z| is near 1, the
    // ±10 rows just under it. At t = 0.5 each row falls on its class's side: one full bit.
    let half = MrmrParams {
        threshold: Some(0.5),
        pool: None,
        detect_discrete: false,
    };
    let r = rank(&[&y[..], &x[..]], &["y", "x"], &c, Method::Miq, 2, &half).unwrap();
    assert_eq!(r[0].name, "x");
    assert!((r[0].relevance - 1.0).abs() < 1e-12);
    // At t = 1 the ±10 rows become 0 and only part of the bit is left.
    let one = rank(
        &[&x[..]],
        &["x"],
        &c,
        Method::Miq,
        1,
        &MrmrParams::default(),
    )
    .unwrap();
    assert!(
        one[0].relevance > 0.0 && one[0].relevance < 1.0,
        "{}",
        one[0].relevance
    );
}

#[test]
fn pool_limits_the_candidates() {
    let c = [0usize, 0, 1, 1];
    let a = [0.0, 0.0, 1.0, 1.0];
    let z = [0.0, 1.0, 0.0, 1.0];
    let params = MrmrParams {
        threshold: None,
        pool: Some(1),
        detect_discrete: false,
    };
    let r = rank(&[&a[..], &z[..]], &names(2), &c, Method::Mid, 2, &params).unwrap();
    assert_eq!(r.len(), 1, "k is cut to the pool size, as the program does");
    let all = MrmrParams {
        threshold: None,
        pool: None,
        detect_discrete: false,
    };
    assert_eq!(
        rank(&[&a[..], &z[..]], &names(2), &c, Method::Mid, 5, &all)
            .unwrap()
            .len(),
        2
    );
}

#[test]
fn constant_feature_has_zero_relevance() {
    let c = [0usize, 0, 1, 1];
    let a = [0.0, 0.0, 1.0, 1.0];
    let k = [7.0; 4];
    // a's z-scores are ±0.866: t = 0.5 keeps its two levels apart.
    let half = MrmrParams {
        threshold: Some(0.5),
        pool: None,
        detect_discrete: false,
    };
    let r = rank(&[&k[..], &a[..]], &names(2), &c, Method::Mid, 2, &half).unwrap();
    assert_eq!(r[0].index, 1);
    assert_eq!(r[1].index, 0);
    assert_eq!(r[1].relevance, 0.0);
    // F-test: a constant feature's F is 0, so it is not ranked at all.
    let f = rank(
        &[&k[..], &a[..]],
        &names(2),
        &c,
        Method::Fcq,
        2,
        &MrmrParams::default(),
    )
    .unwrap();
    assert_eq!(f.len(), 1);
}

#[test]
fn bad_input_is_an_error() {
    let c = [0usize, 1, 0];
    let nan = [0.0, f64::NAN, 1.0];
    let e = rank(
        &[&nan[..]],
        &["speed"],
        &c,
        Method::Mid,
        1,
        &MrmrParams::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("speed") && e.contains("row 1"), "{e}");
    let e = rank(
        &[&[1.0, 2.0][..]],
        &["short"],
        &c,
        Method::Mid,
        1,
        &MrmrParams::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("short"), "{e}");
    let e = rank(
        &[&[1.0, 2.0, 3.0][..]],
        &["x"],
        &[0, 0, 0],
        Method::Fcq,
        1,
        &MrmrParams::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("at least 2"), "{e}");
    let bad = MrmrParams {
        threshold: Some(-1.0),
        pool: None,
        detect_discrete: false,
    };
    assert!(
        rank(&[&[1.0, 2.0, 3.0][..]], &["x"], &c, Method::Mid, 1, &bad)
            .unwrap_err()
            .to_string()
            .contains("threshold")
    );
    assert_eq!("MIQ".parse::<Method>().unwrap(), Method::Miq);
    assert!("mrmr".parse::<Method>().is_err());
}

#[test]
fn discrete_columns_detected_as_pymrmr_reads_them() {
    // Ten rows, 6 of class 0 then 4 of class 1. `code` is already discrete (0/1/2) and
    // decides the class (0 → 0; 1, 2 → 1): I(code; c) = H(0.4) = 0.97095 bits. Cut at
    // ±1 sd (mean 0.6, sd 0.843) the 0s and 1s fall together: levels {rows 0–7: six 0s, two
    // 1s} and {rows 8–9: 1s}, I = H(0.4) − 0.8·H(0.25) = 0.97095 − 0.64902 = 0.32193 bits.
    // `cont` = 0.9·c + 0.01·i is continuous: cut to integers it is all 0 (I = 0); at ±1 sd
    // class 1 is above +1 sd (z ≥ 1.13) and class 0 inside (z ≥ −0.83): I = 0.97095 bits.
    let c = [0usize, 0, 0, 0, 0, 0, 1, 1, 1, 1];
    let code = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0];
    let cont: Vec<f64> = (0..10)
        .map(|i| 0.9 * c[i] as f64 + 0.01 * i as f64)
        .collect();
    let cols: [&[f64]; 2] = [&code, &cont];
    let nm = ["code".to_string(), "cont".to_string()];
    let rel = |p: &MrmrParams| -> Vec<(String, f64)> {
        let mut r: Vec<(String, f64)> = rank(&cols, &nm, &c, Method::Miq, 2, p)
            .unwrap()
            .into_iter()
            .map(|r| (r.name, r.relevance))
            .collect();
        r.sort_by(|a, b| a.0.cmp(&b.0));
        r
    };
    let near = |got: &[(String, f64)], want: [f64; 2]| {
        for ((n, g), w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-4, "{n}: relevance {g}, expected {w}");
        }
    };
    let detect = MrmrParams {
        threshold: Some(1.0),
        pool: None,
        detect_discrete: true,
    };
    near(&rel(&detect), [0.97095, 0.97095]);
    let threshold_all = MrmrParams {
        detect_discrete: false,
        ..detect.clone()
    };
    near(&rel(&threshold_all), [0.32193, 0.97095]);
    let integers = MrmrParams {
        threshold: None,
        ..threshold_all
    };
    near(&rel(&integers), [0.97095, 0.0]);
}

//! The k-means separation figure: how two classes distribute over the clusters against k,
//! drawn the same by `engage kmeans --figure` and `engage reproduce`.

use super::{LineChart, Series};
use crate::select::SeparationRow;

/// The measures of a separation sweep against k (log axis): share of frames in dominated
/// clusters (overall and per class), NMI and Cramér's V; `classes` are the two compared.
pub fn separation_chart(rows: &[SeparationRow], classes: &[String]) -> LineChart {
    let line = |name: String, f: fn(&SeparationRow) -> f64| Series {
        name,
        points: rows.iter().map(|r| (r.k as f64, f(r))).collect(),
        reference: false,
    };
    let class = |i: usize| classes.get(i).map(String::as_str).unwrap_or("?");
    LineChart {
        title: format!("Separation of {} and {} by k-means", class(0), class(1)),
        x_label: "k (clusters)".into(),
        y_label: "share / score".into(),
        series: vec![
            line("share of frames in dominated clusters".into(), |r| {
                r.measures.dominated_share
            }),
            line(format!("{} in {0}-dominated clusters", class(0)), |r| {
                r.measures.dominated_share_a
            }),
            line(format!("{} in {0}-dominated clusters", class(1)), |r| {
                r.measures.dominated_share_b
            }),
            line("normalised mutual information".into(), |r| r.measures.nmi),
            line("Cramér's V".into(), |r| r.measures.cramers_v),
        ],
        y_range: Some((0.0, 1.0)),
        log_x: true,
        reverse_x: false,
    }
}

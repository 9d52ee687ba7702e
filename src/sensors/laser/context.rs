//! A cluster's surroundings in its scan, the second half of the leg detector's input.
//!
//! Shape alone cannot tell a shin from a table leg, a bin or the edge of a door frame: on the
//! `leg_tracker` bags one cluster in six of a cluttered office is as leg-shaped as the legs.
//! What stands around it can help: a leg stands free (the beams beside it reach farther), a
//! person's other leg is close, and nothing but legs stands within a metre. Four numbers say
//! so: the depth step to the beam just outside each end (smaller and larger), the distance to
//! the nearest other cluster's centroid, and how many clusters that are not leg-sized (fewer
//! than 3 returns, or a chord wider than [`LEG_SIZED_MAX_WIDTH_M`]) have their centroid
//! within 1 m. Leg-sized neighbours are not counted: each leg of two people side by side has
//! three within 0.6 m, and the labelled people walk alone, so a count of every neighbour
//! would teach the detector that people in a group are clutter.
//!
//! Every number is bounded ([`STEP_BOUND_M`], [`NEAREST_BOUND_M`]) to what describes a leg and
//! its person, not the room: the labelled legs were recorded in an open hall and the
//! non-legs in an office, and a detector that could see how far the wall behind a cluster
//! is would learn the hall, and miss people who stand near a wall.

use super::background::{reading, Reading};
use super::legs::{dist, Clusterer};
use crate::recording::msgs::LaserScan;

/// Number of context features.
pub const N_CONTEXT: usize = 4;

/// Context feature names, in order.
pub const CONTEXT_NAMES: [&str; N_CONTEXT] = [
    "depth_step_min_m",
    "depth_step_max_m",
    "nearest_cluster_m",
    "non_leg_clusters_within_1m",
];

/// Bound of a depth step, either sign; also the step recorded when the beam beside a cluster
/// end has no return or the scan ends there (open space behind).
pub const STEP_BOUND_M: f64 = 0.5;
/// Bound of the nearest-cluster distance; also its value for a cluster alone in its scan.
pub const NEAREST_BOUND_M: f64 = 1.0;
/// The widest chord (end to end) of a leg-sized neighbour.
pub const LEG_SIZED_MAX_WIDTH_M: f64 = 0.25;

/// Context features of cluster `k` of the scan `c` last clustered (`scan`), its centroids
/// computed ([`Clusterer::compute_centroids`]).
pub fn context_features(c: &Clusterer, scan: &LaserScan, k: usize) -> [f64; N_CONTEXT] {
    assert_eq!(
        c.centroids.len(),
        c.spans.len(),
        "context features need the scan's cluster centroids"
    );
    let s = &c.spans[k];
    let range_at = |i: usize| match reading(scan.ranges[i], scan.range_min, scan.range_max) {
        Reading::Hit(r) => Some(r as f64),
        _ => None,
    };
    let step = |end: usize, beside: Option<usize>| match (range_at(end), beside.and_then(range_at))
    {
        (Some(e), Some(b)) => (b - e).clamp(-STEP_BOUND_M, STEP_BOUND_M),
        _ => STEP_BOUND_M,
    };
    let before = step(s.first, s.first.checked_sub(1));
    let after = step(
        s.last,
        (s.last + 1 < scan.ranges.len()).then_some(s.last + 1),
    );
    let centre = c.centroids[k];
    let (mut nearest, mut within_1m) = (NEAREST_BOUND_M, 0usize);
    for (j, (o, &oc)) in c.spans.iter().zip(&c.centroids).enumerate() {
        if j != k {
            let d = dist(centre, oc);
            nearest = nearest.min(d);
            if d < 1.0 {
                let q = c.points(o);
                let leg_sized = q.len() >= 3 && dist(q[0], q[q.len() - 1]) <= LEG_SIZED_MAX_WIDTH_M;
                within_1m += usize::from(!leg_sized);
            }
        }
    }
    [
        before.min(after),
        before.max(after),
        nearest,
        within_1m as f64,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensors::laser::params::LaserParams;

    #[test]
    fn steps_beside_and_neighbours_are_measured() {
        // A wall at 4 m; a leg at 2 m on beams 40..=47 (no return on beam 39); a second
        // cluster at 2 m on beams 60..=65 with a single nearer return at 1.5 m just after it.
        let (a0, inc) = (-0.5f64, 0.01f64);
        let mut ranges = vec![4.0f32; 100];
        ranges[39] = f32::NAN;
        ranges[40..=47].fill(2.0);
        ranges[60..=65].fill(2.0);
        ranges[66] = 1.5;
        let scan = super::super::legs::test_scan(a0 as f32, inc as f32, ranges);
        let mut c = Clusterer::default();
        c.cluster(&scan, None, &LaserParams::default());
        c.compute_centroids();
        let find = |first: usize| c.spans.iter().position(|s| s.first == first).unwrap();
        let (leg, other) = (find(40), find(60));
        assert_eq!(c.spans[find(66)].last, 66);
        let at = |beams: std::ops::RangeInclusive<usize>, r: f64| {
            let n = beams.clone().count() as f64;
            let a = beams.map(|i| a0 + i as f64 * inc as f32 as f64);
            let s = a.fold([0.0, 0.0], |s, a| [s[0] + r * a.cos(), s[1] + r * a.sin()]);
            [s[0] / n, s[1] / n]
        };
        let (c_leg, c_other, c_near) = (at(40..=47, 2.0), at(60..=65, 2.0), at(66..=66, 1.5));
        let gap = dist(c_leg, c_other);
        assert!((0.3..0.45).contains(&gap), "{gap}");
        // The leg: the wall 2 m behind on one side, nothing on the other: both bounded.
        let x = context_features(&c, &scan, leg);
        assert_eq!(x[..2], [STEP_BOUND_M, STEP_BOUND_M]);
        assert!((x[2] - gap).abs() < 1e-4, "{x:?} {gap}");
        // Within 1 m: the other, leg-sized cluster (not counted) and the single return
        // (counted); the wall's pieces are farther.
        assert!(dist(c_leg, c_near) < 1.0);
        assert_eq!(x[3], 1.0, "{x:?}");
        // The other: the return after it is 0.5 m nearer.
        let y = context_features(&c, &scan, other);
        assert_eq!(y[0], -STEP_BOUND_M);
        assert_eq!(y[1], STEP_BOUND_M);
        let nearest = gap.min(dist(c_other, c_near));
        assert!((y[2] - nearest).abs() < 1e-4, "{y:?}");
        assert_eq!(y[3], 1.0);
        // A step inside the bound is kept as measured.
        let mut closer = scan.clone();
        closer.ranges[66] = 1.8;
        let mut c = Clusterer::default();
        c.cluster(&closer, None, &LaserParams::default());
        c.compute_centroids();
        let other = c.spans.iter().position(|s| s.first == 60).unwrap();
        let z = context_features(&c, &closer, other);
        assert!((z[0] + 0.2).abs() < 1e-6, "{z:?}");
    }
}

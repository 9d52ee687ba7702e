//! Scan clusters and their shape: the leg detector's input.
//!
//! A scan is cut into clusters of consecutive returns (a jump between successive points
//! larger than `cluster_jump_m`, or than `cluster_jump_beams` beam spacings at that range,
//! starts a new cluster; up to `cluster_max_gap_beams` unusable beams may sit inside one).
//! Each cluster gets the shape features of Arras, Mozos and Burgard (2007), as the
//! `leg_tracker` project uses them: number of points, spread, deviation from the median,
//! width, linearity, circularity, fitted radius, boundary length and regularity, mean
//! curvature, mean angular difference, and its distance from the laser. The number of points
//! is expressed in beams of the resolution the classifier was trained at, so that a detector
//! trained at 0.35° keeps its meaning on a 0.25° or 1° scanner. Four features of what stands
//! around the cluster follow them ([`super::context`]); a detector uses either the shape
//! features alone (the shipped one) or all of them.

use super::background::{reading, Reading};
use super::context::{context_features, CONTEXT_NAMES, N_CONTEXT};
use super::forest::Forest;
use super::params::LaserParams;
use crate::recording::msgs::LaserScan;

/// Number of shape features of a cluster.
pub const N_SHAPE: usize = 12;
/// Number of features of a cluster: its shape, then its context.
pub const N_FEATURES: usize = N_SHAPE + N_CONTEXT;

/// Shape feature names, in order.
pub const SHAPE_NAMES: [&str; N_SHAPE] = [
    "points_at_reference_resolution",
    "std_m",
    "mean_deviation_from_median_m",
    "width_m",
    "linearity_rms_m",
    "circularity_rms_m",
    "radius_m",
    "boundary_length_m",
    "boundary_regularity_m",
    "mean_curvature_per_m",
    "mean_angular_difference_rad",
    "range_m",
];

/// Feature names, in order: [`SHAPE_NAMES`] then [`CONTEXT_NAMES`].
pub const FEATURE_NAMES: [&str; N_FEATURES] = {
    let mut names = [""; N_FEATURES];
    let mut k = 0;
    while k < N_FEATURES {
        names[k] = if k < N_SHAPE {
            SHAPE_NAMES[k]
        } else {
            CONTEXT_NAMES[k - N_SHAPE]
        };
        k += 1;
    }
    names
};

/// Index of `range_m` in [`FEATURE_NAMES`].
pub const RANGE_FEATURE: usize = 11;

/// One cluster of a scan: beams `first..=last`, its returns `pts` (laser frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    pub first: usize,
    pub last: usize,
    /// Index range into the point buffer.
    pub start: usize,
    pub end: usize,
}

/// Cuts scans into clusters; keeps the trigonometric tables of the last beam layout.
#[derive(Debug, Clone, Default)]
pub struct Clusterer {
    layout: Option<(usize, f32, f32)>,
    cos: Vec<f64>,
    sin: Vec<f64>,
    /// Returns of the last scan's clusters, laser frame.
    pub pts: Vec<[f64; 2]>,
    /// Clusters of the last scan.
    pub spans: Vec<Span>,
    /// Each cluster's centroid, once [`Self::compute_centroids`] ran on the last scan.
    pub centroids: Vec<[f64; 2]>,
}

pub(super) fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

impl Clusterer {
    fn tables(&mut self, scan: &LaserScan) {
        let key = (scan.ranges.len(), scan.angle_min, scan.angle_increment);
        if self.layout == Some(key) {
            return;
        }
        let (a0, inc) = (scan.angle_min as f64, scan.angle_increment as f64);
        self.cos = (0..key.0).map(|i| (a0 + i as f64 * inc).cos()).collect();
        self.sin = (0..key.0).map(|i| (a0 + i as f64 * inc).sin()).collect();
        self.layout = Some(key);
    }

    /// Clusters the returns of `scan` (all of them when `keep` is `None`, else those with
    /// `keep[i]`), farther than nothing and within `max_range_m`.
    pub fn cluster(&mut self, scan: &LaserScan, keep: Option<&[bool]>, p: &LaserParams) {
        self.tables(scan);
        self.pts.clear();
        self.spans.clear();
        let inc = (scan.angle_increment as f64).abs();
        let gap = p.cluster_max_gap_beams as usize;
        let mut cur: Option<Span> = None;
        for (i, &r) in scan.ranges.iter().enumerate() {
            let r = match reading(r, scan.range_min, scan.range_max) {
                Reading::Hit(r) if keep.is_none_or(|k| k[i]) => r as f64,
                _ => continue,
            };
            let pt = [r * self.cos[i], r * self.sin[i]];
            let jump = p.cluster_jump_m.max(p.cluster_jump_beams * r * inc);
            match cur.as_mut() {
                Some(c) if i - c.last - 1 <= gap && dist(pt, self.pts[c.end - 1]) < jump => {
                    c.last = i;
                    c.end += 1;
                }
                _ => {
                    if let Some(c) = cur.take() {
                        self.spans.push(c);
                    }
                    let start = self.pts.len();
                    cur = Some(Span {
                        first: i,
                        last: i,
                        start,
                        end: start + 1,
                    });
                }
            }
            self.pts.push(pt);
        }
        if let Some(c) = cur {
            self.spans.push(c);
        }
        self.centroids.clear();
    }

    /// Fills [`Self::centroids`] for the clusters of the last scan (the context features
    /// need them; a shape-only detector does not).
    pub fn compute_centroids(&mut self) {
        self.centroids.clear();
        let pts = &self.pts;
        let of_span = |s: &Span| centroid(&pts[s.start..s.end]);
        self.centroids.extend(self.spans.iter().map(of_span));
    }

    /// The returns of a cluster.
    pub fn points(&self, s: &Span) -> &[[f64; 2]] {
        &self.pts[s.start..s.end]
    }
}

/// Centroid of points.
pub fn centroid(pts: &[[f64; 2]]) -> [f64; 2] {
    let n = pts.len() as f64;
    let s = pts
        .iter()
        .fold([0.0, 0.0], |a, p| [a[0] + p[0], a[1] + p[1]]);
    [s[0] / n, s[1] / n]
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Least-squares circle (Kåsa) through centred points: (radius, rms residual), `None` when
/// the points are collinear.
fn circle_fit(pts: &[[f64; 2]], c: [f64; 2]) -> Option<(f64, f64)> {
    let (mut sxx, mut sxy, mut syy, mut sxz, mut syz, mut sz, mut sx, mut sy) =
        (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for p in pts {
        let (x, y) = (p[0] - c[0], p[1] - c[1]);
        let z = x * x + y * y;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
        sxz += x * z;
        syz += y * z;
        sz += z;
        sx += x;
        sy += y;
    }
    let n = pts.len() as f64;
    // Solve [sxx sxy sx; sxy syy sy; sx sy n] [a b c]ᵀ = −[sxz syz sz]ᵀ, circle
    // x² + y² + a x + b y + c = 0.
    let m = [[sxx, sxy, sx], [sxy, syy, sy], [sx, sy, n]];
    let rhs = [-sxz, -syz, -sz];
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&m);
    if d.abs() < 1e-18 {
        return None;
    }
    let mut sol = [0.0; 3];
    for (k, s) in sol.iter_mut().enumerate() {
        let mut mk = m;
        for row in 0..3 {
            mk[row][k] = rhs[row];
        }
        *s = det(&mk) / d;
    }
    let (cx, cy) = (-sol[0] / 2.0, -sol[1] / 2.0);
    let r2 = cx * cx + cy * cy - sol[2];
    if !(r2 > 0.0) {
        return None;
    }
    let r = r2.sqrt();
    let ss: f64 = pts
        .iter()
        .map(|p| {
            let e = ((p[0] - c[0] - cx).powi(2) + (p[1] - c[1] - cy).powi(2)).sqrt() - r;
            e * e
        })
        .sum();
    Some((r, (ss / n).sqrt()))
}

/// Shape and context features of cluster `k` of the scan `c` last clustered (`scan`), for a
/// detector trained at angular resolution `ref_inc_rad`; with `context` false the context
/// features are left at zero (for a shape-only detector, which never reads them).
pub fn cluster_features(
    c: &Clusterer,
    scan: &LaserScan,
    k: usize,
    ref_inc_rad: f64,
    context: bool,
) -> [f64; N_FEATURES] {
    let inc = (scan.angle_increment as f64).abs();
    let shape = shape_features(c.points(&c.spans[k]), inc, ref_inc_rad);
    let around = if context {
        context_features(c, scan, k)
    } else {
        [0.0; N_CONTEXT]
    };
    join(shape, around)
}

/// The probability `forest` gives a cluster of features `x` to be a leg, its range bounded
/// to the farthest leg the forest was trained on ([`Forest::labelled_range_m`]): beyond the
/// labelled range a cluster is judged by its shape as if it lay at the edge of that range.
/// Features past the forest's own are not read, as by [`Forest::predict`].
pub fn leg_score(forest: &Forest, x: &[f64]) -> f64 {
    match forest.labelled_range_m {
        Some(edge) if x.get(RANGE_FEATURE).is_some_and(|&r| r > edge) => {
            let mut y = [0.0; N_FEATURES];
            let n = x.len().min(N_FEATURES);
            y[..n].copy_from_slice(&x[..n]);
            y[RANGE_FEATURE] = edge;
            forest.predict(&y[..n])
        }
        _ => forest.predict(x),
    }
}

/// The feature vector of `shape` and `context`.
pub fn join(shape: [f64; N_SHAPE], context: [f64; N_CONTEXT]) -> [f64; N_FEATURES] {
    let mut x = [0.0; N_FEATURES];
    x[..N_SHAPE].copy_from_slice(&shape);
    x[N_SHAPE..].copy_from_slice(&context);
    x
}

/// Shape features of a cluster of `pts` (at least one) on a scanner of angular resolution
/// `inc_rad`, the classifier trained at `ref_inc_rad`.
pub fn shape_features(pts: &[[f64; 2]], inc_rad: f64, ref_inc_rad: f64) -> [f64; N_SHAPE] {
    let n = pts.len();
    let nf = n as f64;
    let c = centroid(pts);
    let std = (pts
        .iter()
        .map(|p| (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2))
        .sum::<f64>()
        / nf)
        .sqrt();
    let mut xs: Vec<f64> = pts.iter().map(|p| p[0]).collect();
    let mut ys: Vec<f64> = pts.iter().map(|p| p[1]).collect();
    let med = [median(&mut xs), median(&mut ys)];
    let mad = pts.iter().map(|p| dist(*p, med)).sum::<f64>() / nf;
    let width = dist(pts[0], pts[n - 1]);
    // Total least squares line: the smaller eigenvalue of the scatter matrix.
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for p in pts {
        let (x, y) = (p[0] - c[0], p[1] - c[1]);
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
    }
    let tr = sxx + syy;
    let disc = ((sxx - syy).powi(2) + 4.0 * sxy * sxy).sqrt();
    let lambda_min = ((tr - disc) / 2.0).max(0.0);
    let linearity = (lambda_min / nf).sqrt();
    let (radius, circularity) = if n >= 3 {
        circle_fit(pts, c).map_or((10.0, linearity), |(r, e)| (r.min(10.0), e))
    } else {
        (width / 2.0, 0.0)
    };
    let steps: Vec<f64> = pts.windows(2).map(|w| dist(w[0], w[1])).collect();
    let boundary: f64 = steps.iter().sum();
    let regularity = if steps.is_empty() {
        0.0
    } else {
        let m = boundary / steps.len() as f64;
        (steps.iter().map(|s| (s - m).powi(2)).sum::<f64>() / steps.len() as f64).sqrt()
    };
    let (mut curv, mut ang, mut k) = (0.0, 0.0, 0usize);
    for w in pts.windows(3) {
        let (a, b, cc) = (dist(w[0], w[1]), dist(w[1], w[2]), dist(w[0], w[2]));
        let cross =
            (w[1][0] - w[0][0]) * (w[2][1] - w[1][1]) - (w[1][1] - w[0][1]) * (w[2][0] - w[1][0]);
        let dot =
            (w[1][0] - w[0][0]) * (w[2][0] - w[1][0]) + (w[1][1] - w[0][1]) * (w[2][1] - w[1][1]);
        if a * b * cc > 1e-12 {
            curv += 2.0 * cross.abs() / (a * b * cc);
        }
        ang += cross.atan2(dot).abs();
        k += 1;
    }
    if k > 0 {
        curv /= k as f64;
        ang /= k as f64;
    }
    let range = (c[0] * c[0] + c[1] * c[1]).sqrt();
    [
        nf * inc_rad.abs() / ref_inc_rad,
        std,
        mad,
        width,
        linearity,
        circularity,
        radius,
        boundary,
        regularity,
        curv,
        ang,
        range,
    ]
}

/// A scan of `ranges` from `angle_min` in steps of `inc` (rad), returns 0.05–10 m.
#[cfg(test)]
pub(super) fn test_scan(angle_min: f32, inc: f32, ranges: Vec<f32>) -> LaserScan {
    LaserScan {
        angle_min,
        angle_increment: inc,
        range_min: 0.05,
        range_max: 10.0,
        ranges,
        ..Default::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensors::laser::forest::Tree;

    #[test]
    fn a_cluster_beyond_the_labelled_range_is_scored_at_its_edge() {
        // One stump on the range: a leg within 4.8 m, none beyond (as trees split between
        // the farthest labelled leg and the non-legs behind it).
        let stump = |labelled_range_m| Forest {
            features: SHAPE_NAMES.iter().map(|s| s.to_string()).collect(),
            reference_increment_rad: 0.006,
            provenance: String::new(),
            labelled_range_m,
            trees: vec![Tree {
                feature: vec![RANGE_FEATURE as u16, u16::MAX, u16::MAX],
                threshold: vec![4.8, 0.0, 0.0],
                left: vec![1, 0, 0],
                right: vec![2, 0, 0],
                value: vec![0.0, 0.75, 0.25],
            }],
        };
        let at = |r: f64| {
            let mut x = [0.0; N_SHAPE];
            x[RANGE_FEATURE] = r;
            x
        };
        let bounded = stump(Some(4.75));
        assert_eq!(leg_score(&bounded, &at(3.0)), 0.75);
        assert_eq!(leg_score(&bounded, &at(7.0)), 0.75);
        let unbounded = stump(None);
        assert_eq!(leg_score(&unbounded, &at(7.0)), 0.25);
        // A model file written before the field existed reads as unbounded.
        let mut json: serde_json::Value = serde_json::to_value(&bounded).unwrap();
        json.as_object_mut().unwrap().remove("labelled_range_m");
        let old: Forest = serde_json::from_value(json).unwrap();
        assert_eq!(old.labelled_range_m, None);
        assert_eq!(
            serde_json::to_value(&unbounded)
                .unwrap()
                .get("labelled_range_m"),
            None
        );
    }

    fn arc(cx: f64, cy: f64, r: f64, n: usize) -> Vec<[f64; 2]> {
        // The visible half of a circle seen from the origin.
        let base = cy.atan2(cx) + std::f64::consts::PI;
        (0..n)
            .map(|k| {
                let a = base - 1.2 + 2.4 * k as f64 / (n - 1) as f64;
                [cx + r * a.cos(), cy + r * a.sin()]
            })
            .collect()
    }

    #[test]
    fn a_circle_arc_has_its_radius_and_a_line_is_linear() {
        let f = shape_features(&arc(2.0, 0.5, 0.06, 9), 0.005, 0.005);
        assert!((f[6] - 0.06).abs() < 1e-6, "radius {}", f[6]);
        assert!(f[5] < 1e-9, "circularity {}", f[5]);
        assert!((f[11] - (4.25f64).sqrt()).abs() < 0.07);
        let line: Vec<[f64; 2]> = (0..10).map(|k| [3.0, -0.3 + 0.06 * k as f64]).collect();
        let g = shape_features(&line, 0.02, 0.005);
        assert!(g[4] < 1e-9, "linearity {}", g[4]);
        assert!((g[3] - 0.54).abs() < 1e-9);
        assert!((g[0] - 40.0).abs() < 1e-9, "points at reference {}", g[0]);
        assert!(g[9] < 1e-9 && g[10] < 1e-9, "straight: {g:?}");
    }

    #[test]
    fn clusters_split_at_jumps_and_skip_unusable_beams() {
        let mut ranges = vec![5.0f32; 60];
        for r in ranges.iter_mut().take(25).skip(20) {
            *r = 2.0;
        }
        ranges[22] = f32::NAN;
        ranges[40] = 0.0;
        let scan = test_scan(-0.3, 0.01, ranges);
        let mut c = Clusterer::default();
        c.cluster(&scan, None, &LaserParams::default());
        let spans: Vec<(usize, usize)> = c.spans.iter().map(|s| (s.first, s.last)).collect();
        assert_eq!(spans, vec![(0, 19), (20, 24), (25, 59)]);
        assert_eq!(c.points(&c.spans[1]).len(), 4);
    }
}

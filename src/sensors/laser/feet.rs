//! Feet detection: the scan is cut into clusters ([`Clusterer`]), clusters as wide as a shin
//! are kept, each is scored by the leg detector (a random forest on its shape, [`Forest`]),
//! and gives a foot position at the shin axis, in the laser frame.
//!
//! Which clusters are feet depends on what the background model can say. While the robot is
//! immobile (and a background exists), a foreground cluster is a foot as in the paper, and a
//! cluster the detector calls a leg is one too; a known (background) cluster starts a foot
//! track only when it is as leg-shaped as the confirmed legs of a standing person
//! (`leg_confirm_prob`), so that a person who stood in view from the start is found while
//! the chair and table legs there, less leg-shaped, make no new tracks. Otherwise (the robot
//! moves, or no background yet) a foot is a cluster the detector calls a leg.
//!
//! A cluster that something nearer cuts off at either end (a return beside it closer by more
//! than `cluster_jump_m`, on a cluster that is not itself leg-shaped) shows only part of its
//! outline: it starts a foot track only when as leg-shaped as a confirmed leg
//! (`leg_confirm_prob`). A leg hidden in part by the other leg of its person is not cut off.
//!
//! A leg-shaped cluster wider than a shin and up to `merged_max_width_m` is two legs side by
//! side (someone walking towards or away from the laser): it is kept as `merged`, to continue
//! a foot of a tracked pedestrian; scored at least `leg_confirm_prob`, it is someone standing
//! with the feet together and may start a foot of its own where no foot track is near.
//!
//! Beyond the range of the labelled legs the detector was trained on, a scanner as fine as
//! its own sees a leg as 3-4 returns, which it doubts. With odometry such a shin-wide cluster
//! is a leg as likely as not (`shapeless`), as a cluster of one or two returns always is, and
//! becomes a walking person only by walking ([`super::pedestrians`]).

use std::sync::OnceLock;

use super::background::{reading, Reading};
use super::forest::Forest;
use super::legs::{
    centroid, cluster_features, dist, leg_score, Clusterer, Span, FEATURE_NAMES, N_SHAPE,
};
use super::params::LaserParams;
use crate::recording::msgs::LaserScan;

/// One foot candidate of one scan.
#[derive(Debug, Clone, PartialEq)]
pub struct FootDetection {
    /// Shin axis position in the laser frame, metres.
    pub pos: [f64; 2],
    /// First and last beam of the cluster (inclusive).
    pub first_beam: usize,
    pub last_beam: usize,
    /// Chord between the end points plus one beam footprint, metres.
    pub width_m: f64,
    /// Probability that the cluster is a leg, by its shape.
    pub leg_prob: f64,
    /// May start a new foot track.
    pub fresh: bool,
    /// New in the scene: mostly foreground returns while the background model says what is
    /// new; always true without one (the robot moves), when nothing is known to be old.
    pub new_in_scene: bool,
    /// Two legs in one cluster (wider than `foot_max_width_m`): it may only continue a foot
    /// of a tracked pedestrian.
    pub merged: bool,
    /// Beyond the detector's labelled range and doubted by it: `leg_prob` is `leg_min_prob`
    /// in place of the detector's own.
    pub shapeless: bool,
}

static FOREST: OnceLock<Forest> = OnceLock::new();

/// A scanner at most this many times coarser than the leg detector's reference resolution
/// counts as one of that resolution: with the shipped detector's 0.35°, scanners up to 0.42°
/// (a 1,081-beam scanner's 0.25° and a 768-beam one's 0.35°, not a 0.5° one).
const FINE_SCANNER: f64 = 1.2;

/// The leg detector in use: one installed by [`install_leg_forest`], else the one engage
/// ships (`leg_forest.json`, made by `engage train-legs`).
pub fn leg_forest() -> &'static Forest {
    FOREST.get_or_init(|| {
        let f: Forest = serde_json::from_str(include_str!("leg_forest.json"))
            .expect("the shipped leg_forest.json parses");
        check_features(&f).expect("the shipped leg_forest.json has the detector's features");
        f
    })
}

/// Why a leg detector cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum LegModelError {
    #[error("{path}: {detail}")]
    File {
        path: std::path::PathBuf,
        detail: String,
    },
    #[error("a leg detector is already in use; install another before the first scan")]
    AlreadyInUse,
}

fn check_features(f: &Forest) -> Result<(), String> {
    let n = f.features.len();
    let names_ok = (n == N_SHAPE || n == FEATURE_NAMES.len())
        && f.features
            .iter()
            .map(String::as_str)
            .eq(FEATURE_NAMES[..n].iter().copied());
    if !names_ok {
        return Err(format!(
            "trained on features {:?}; engage's detector reads the first {N_SHAPE} or all of {:?}",
            f.features, FEATURE_NAMES
        ));
    }
    if !(f.reference_increment_rad > 0.0) || f.trees.is_empty() {
        return Err("no trees or no reference resolution".into());
    }
    Ok(())
}

/// Reads a leg detector written by `engage train-legs --out FILE`.
pub fn read_leg_forest(path: &std::path::Path) -> Result<Forest, LegModelError> {
    let err = |detail: String| LegModelError::File {
        path: path.into(),
        detail,
    };
    let text = std::fs::read_to_string(path).map_err(|e| err(e.to_string()))?;
    let f: Forest =
        serde_json::from_str(&text).map_err(|e| err(format!("not a leg detector: {e}")))?;
    check_features(&f).map_err(err)?;
    Ok(f)
}

/// Makes `f` the leg detector of every tracker of this process, in place of the shipped one;
/// only before the first scan is tracked.
pub fn install_leg_forest(f: Forest) -> Result<(), LegModelError> {
    FOREST.set(f).map_err(|_| LegModelError::AlreadyInUse)
}

/// The leg probability of cluster `k` of the scan `c` last clustered (`scan`).
fn leg_probability(c: &Clusterer, scan: &LaserScan, k: usize) -> f64 {
    let forest = leg_forest();
    let context = forest.features.len() > N_SHAPE;
    leg_score(
        forest,
        &cluster_features(c, scan, k, forest.reference_increment_rad, context),
    )
}

/// Clusters scans into feet.
#[derive(Debug, Clone, Default)]
pub struct FeetDetector {
    clusters: Clusterer,
    /// Whether a cluster beyond the detector's labelled range that it doubts is taken for a
    /// leg as likely as not ([`FootDetection::shapeless`]): only where the robot's motion is
    /// known from its odometry, so that walking tells people from clutter.
    pub far_by_motion: bool,
}

impl FeetDetector {
    /// Feet of `scan` appended to `out` (cleared first). `fg` is the background model's
    /// foreground mask when the robot is immobile (see the module doc), else `None`.
    pub fn detect(
        &mut self,
        scan: &LaserScan,
        fg: Option<&[bool]>,
        p: &LaserParams,
        out: &mut Vec<FootDetection>,
    ) {
        out.clear();
        let inc = (scan.angle_increment as f64).abs();
        // At the detector's own resolution a far leg gives the 3-4 returns it doubts; on a
        // coarser scanner it gives the 1-2 that are a leg as likely as not anyway.
        let fine = inc <= FINE_SCANNER * leg_forest().reference_increment_rad;
        self.clusters.cluster(scan, None, p);
        if leg_forest().features.len() > N_SHAPE {
            self.clusters.compute_centroids();
        }
        for (k, s) in self.clusters.spans.iter().enumerate() {
            let pts = self.clusters.points(s);
            let n = pts.len();
            let mean_r = pts.iter().map(|q| q[0].hypot(q[1])).sum::<f64>() / n as f64;
            if n < min_points(p, mean_r, inc) {
                continue;
            }
            let width = dist(pts[0], pts[n - 1]) + mean_r * inc;
            let merged = width > p.foot_max_width_m;
            if width < p.foot_min_width_m || (merged && width > p.merged_max_width_m) {
                continue;
            }
            let c = centroid(pts);
            let range = c[0].hypot(c[1]);
            if range <= 0.0 || range > p.max_range_m {
                continue;
            }
            let leg_prob = if n >= 3 {
                leg_probability(&self.clusters, scan, k)
            } else if min_points(p, mean_r, inc) < 3 {
                // Too far, or too coarse a scanner, for a shape: a shin-wide cluster is a leg
                // as likely as not.
                p.leg_min_prob
            } else {
                0.0
            };
            // Beyond the labelled range the detector has never seen a leg, and what it says of
            // a few returns there is an extrapolation: a shin-wide cluster it doubts is, like a
            // cluster of one or two returns, a leg as likely as not, and a walking person only
            // once it has walked (`shapeless_walk_m`).
            let shapeless = self.far_by_motion
                && fine
                && n >= 3
                && !merged
                && leg_prob < p.leg_min_prob
                && leg_forest()
                    .labelled_range_m
                    .is_some_and(|edge| range > edge);
            let leg_prob = if shapeless { p.leg_min_prob } else { leg_prob };
            let leg = leg_prob >= p.leg_min_prob;
            let is_fg = fg.map(|fg| 2 * (s.first..=s.last).filter(|&i| fg[i]).count() >= n);
            let (keep, fresh, new_in_scene) = match is_fg {
                // Two legs in one cluster: the continuation of a tracked foot or, as
                // leg-shaped as a standing person's confirmed legs, someone standing with the
                // feet together (real non-leg clusters this wide almost never score so high).
                _ if merged => (
                    leg && n >= 3,
                    n >= 3 && leg_prob >= p.leg_confirm_prob,
                    is_fg.unwrap_or(true),
                ),
                Some(is_fg) => {
                    // New in the scene and shaped like a leg: clutter uncovered or
                    // displaced by a moving scanner is new too, but not leg-shaped. A
                    // cluster as leg-shaped as a standing person's confirmed legs starts a
                    // track even where the background knows it: a person who stood there
                    // since the recording began is part of the first background.
                    let fresh =
                        (is_fg && leg_prob >= p.leg_fresh_prob) || leg_prob >= p.leg_confirm_prob;
                    (is_fg || leg, fresh, is_fg)
                }
                None => {
                    let fresh = leg_prob >= p.leg_fresh_prob;
                    (leg || fresh, fresh, true)
                }
            };
            if !keep {
                continue;
            }
            // Part of the outline is cut off by something nearer: only the shape evidence of a
            // confirmed leg may start a track on it (a wall or furniture seen between chair or
            // table legs makes leg-wide pieces that move as the robot does).
            let fresh = fresh
                && (leg_prob >= p.leg_confirm_prob
                    || !hidden_by_non_leg(&self.clusters, scan, s, p, inc));
            let push = std::f64::consts::FRAC_PI_4 * p.shin_radius_m;
            let k = (range + push) / range;
            out.push(FootDetection {
                pos: [c[0] * k, c[1] * k],
                first_beam: s.first,
                last_beam: s.last,
                width_m: width,
                leg_prob,
                fresh,
                new_in_scene,
                merged,
                shapeless,
            });
        }
    }
}

/// Whether something nearer that is not leg-shaped hides either end of cluster `s`: the
/// first return beside an end is closer than the end by more than `cluster_jump_m`, and the
/// cluster it belongs to is no leg (a leg hidden by the other leg of its person is not
/// counted).
fn hidden_by_non_leg(c: &Clusterer, scan: &LaserScan, s: &Span, p: &LaserParams, inc: f64) -> bool {
    let r = |i: usize| match reading(scan.ranges[i], scan.range_min, scan.range_max) {
        Reading::Hit(r) => Some(r as f64),
        _ => None,
    };
    let leg_at = |beam: usize| {
        let k = c.spans.partition_point(|o| o.last < beam);
        c.spans.get(k).filter(|o| o.first <= beam).is_some_and(|o| {
            let pts = c.points(o);
            let n = pts.len();
            let mean_r = pts.iter().map(|q| q[0].hypot(q[1])).sum::<f64>() / n as f64;
            let width = dist(pts[0], pts[n - 1]) + mean_r * inc;
            n >= 3
                && width >= p.foot_min_width_m
                && width <= p.merged_max_width_m
                && leg_probability(c, scan, k) >= p.leg_min_prob
        })
    };
    let hidden = |end: usize, beside: Option<usize>| match (r(end), beside) {
        (Some(e), Some(b)) => r(b).is_some_and(|rb| rb < e - p.cluster_jump_m) && !leg_at(b),
        _ => false,
    };
    hidden(s.first, s.first.checked_sub(1))
        || hidden(
            s.last,
            (s.last + 1 < scan.ranges.len()).then_some(s.last + 1),
        )
}

/// Returns a foot cluster needs at `range`: `foot_min_points`, but no more than the beams a
/// shin of `shin_radius_m` intercepts there (at 6 m a 10 cm shin spans one 0.5° beam), and at
/// least one.
pub fn min_points(p: &LaserParams, range: f64, inc: f64) -> usize {
    let across = (2.0 * p.shin_radius_m / (range * inc).max(1e-9)).floor();
    (p.foot_min_points as usize).min(across.max(1.0) as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_leg_model_file_is_read_and_checked() {
        let dir = tempfile::tempdir().unwrap();
        let good = dir.path().join("legs.json");
        std::fs::write(&good, include_str!("leg_forest.json")).unwrap();
        assert_eq!(read_leg_forest(&good).unwrap().trees, leg_forest().trees);
        let mut f = leg_forest().clone();
        f.features.swap(0, 1);
        let bad = dir.path().join("swapped.json");
        std::fs::write(&bad, serde_json::to_string(&f).unwrap()).unwrap();
        let e = read_leg_forest(&bad).unwrap_err().to_string();
        assert!(
            e.contains("swapped.json") && e.contains("trained on features"),
            "{e}"
        );
        let e = read_leg_forest(&dir.path().join("absent.json"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("absent.json"), "{e}");
        std::fs::write(&bad, "{\"trees\": 3}").unwrap();
        let e = read_leg_forest(&bad).unwrap_err().to_string();
        assert!(e.contains("not a leg detector"), "{e}");
    }

    /// Ray-casts circles of `radius` at `centres` into a scan of `n` beams over ±90°, wall at 6 m.
    fn scan_of(centres: &[[f64; 2]], radius: f64, n: usize) -> LaserScan {
        let amin = -std::f64::consts::FRAC_PI_2;
        let inc = std::f64::consts::PI / (n - 1) as f64;
        let ranges = (0..n)
            .map(|i| {
                let a = amin + i as f64 * inc;
                let d = [a.cos(), a.sin()];
                let mut best = 6.0f64;
                for c in centres {
                    let b = d[0] * c[0] + d[1] * c[1];
                    let disc = b * b - (c[0] * c[0] + c[1] * c[1] - radius * radius);
                    if disc >= 0.0 && b - disc.sqrt() > 0.0 {
                        best = best.min(b - disc.sqrt());
                    }
                }
                best as f32
            })
            .collect();
        LaserScan {
            angle_min: amin as f32,
            angle_increment: inc as f32,
            range_min: 0.05,
            range_max: 10.0,
            ranges,
            ..Default::default()
        }
    }

    #[test]
    fn two_shins_give_two_feet_at_their_axes() {
        let p = LaserParams::default();
        let shins = [[2.0, 0.2], [2.1, -0.1]];
        let s = scan_of(&shins, 0.05, 721);
        let fg: Vec<bool> = s.ranges.iter().map(|&r| r < 5.0).collect();
        let mut out = Vec::new();
        FeetDetector::default().detect(&s, Some(&fg), &p, &mut out);
        assert_eq!(out.len(), 2, "{out:?}");
        // Beams go from right (-y) to left (+y).
        for (f, c) in out.iter().zip([shins[1], shins[0]]) {
            let e = dist(f.pos, c);
            assert!(e < 0.015, "{f:?} vs {c:?}: {e}");
            assert!(f.width_m > 0.06 && f.width_m < 0.12, "{}", f.width_m);
        }
    }

    #[test]
    fn far_away_a_shin_one_beam_wide_is_a_foot() {
        let p = LaserParams::default();
        // 0.5° beams: a 10 cm shin at 6.5 m spans one beam, at 2 m about six.
        let inc = 0.5f64.to_radians();
        assert_eq!(min_points(&p, 6.5, inc), 1);
        assert_eq!(min_points(&p, 2.0, inc), 2);
        let s = scan_of(&[], 0.05, 361);
        let mut far = s.clone();
        far.ranges[180] = 6.5;
        let fg: Vec<bool> = (0..361).map(|i| i == 180).collect();
        let mut out = Vec::new();
        FeetDetector::default().detect(&far, Some(&fg), &p, &mut out);
        assert_eq!(out.len(), 1, "{out:?}");
        assert!((out[0].pos[0] - (6.5 + std::f64::consts::FRAC_PI_4 * 0.05)).abs() < 1e-9);
        let mut near = s;
        near.ranges[180] = 2.0;
        FeetDetector::default().detect(&near, Some(&fg), &p, &mut out);
        assert!(out.is_empty(), "{out:?}");
    }

    #[test]
    fn a_wall_segment_is_too_wide_and_a_single_beam_too_thin() {
        let p = LaserParams::default();
        let s = scan_of(&[[2.0, 0.0]], 0.05, 721);
        let mut fg: Vec<bool> = s.ranges.iter().map(|&r| r < 5.0).collect();
        // A long foreground run of the wall (0.5 rad at 6 m) is not a foot.
        for f in fg.iter_mut().take(200).skip(100) {
            *f = true;
        }
        let mut out = Vec::new();
        FeetDetector::default().detect(&s, Some(&fg), &p, &mut out);
        assert_eq!(out.len(), 1);
        let mut fg1 = vec![false; s.ranges.len()];
        fg1[10] = true;
        FeetDetector::default().detect(&s, Some(&fg1), &p, &mut out);
        // The lone foreground wall beam is no foot; the shin, leg-shaped, is kept and, old in
        // the scene, starts a track only when it is as leg-shaped as a standing person's
        // confirmed legs.
        assert!(
            out.iter()
                .all(|d| !(d.first_beam..=d.last_beam).contains(&10)),
            "{out:?}"
        );
        assert_eq!(out.len(), 1, "{out:?}");
        assert!(out[0].leg_prob >= p.leg_min_prob, "{out:?}");
        assert_eq!(
            out[0].fresh,
            out[0].leg_prob >= p.leg_confirm_prob,
            "{out:?}"
        );
        let strict = LaserParams {
            leg_confirm_prob: 1.01,
            ..p.clone()
        };
        FeetDetector::default().detect(&s, Some(&fg1), &strict, &mut out);
        assert!(out.iter().all(|d| !d.fresh), "{out:?}");
    }

    /// Ray-casts circles (centre, radius) and flat boards (end points) into `n` beams over
    /// ±90°, wall at 6 m.
    fn scan_with(
        circles: &[([f64; 2], f64)],
        boards: &[([f64; 2], [f64; 2])],
        n: usize,
    ) -> LaserScan {
        let mut s = scan_of(&[], 0.05, n);
        let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
        for (i, r) in s.ranges.iter_mut().enumerate() {
            let a = s.angle_min as f64 + i as f64 * s.angle_increment as f64;
            let d = [a.cos(), a.sin()];
            let mut best = *r as f64;
            for &(c, radius) in circles {
                let b = d[0] * c[0] + d[1] * c[1];
                let disc = b * b - (c[0] * c[0] + c[1] * c[1] - radius * radius);
                if disc >= 0.0 && b - disc.sqrt() > 0.0 {
                    best = best.min(b - disc.sqrt());
                }
            }
            for &(p0, p1) in boards {
                let e = [p1[0] - p0[0], p1[1] - p0[1]];
                let den = cross(d, e);
                let (t, u) = (cross(p0, e) / den, cross(p0, d) / den);
                if den.abs() > 1e-12 && t > 0.0 && (0.0..=1.0).contains(&u) {
                    best = best.min(t);
                }
            }
            *r = best as f32;
        }
        s
    }

    /// Whether each cluster of `scan` is cut off by something nearer that is not a leg,
    /// with the cluster's centroid.
    fn hidden_clusters(scan: &LaserScan, p: &LaserParams) -> Vec<([f64; 2], bool)> {
        let mut det = FeetDetector::default();
        det.clusters.cluster(scan, None, p);
        let inc = (scan.angle_increment as f64).abs();
        let c = &det.clusters;
        c.spans
            .iter()
            .map(|s| (centroid(c.points(s)), hidden_by_non_leg(c, scan, s, p, inc)))
            .collect()
    }

    fn near(v: &[([f64; 2], bool)], at: [f64; 2]) -> bool {
        v.iter()
            .filter(|(c, _)| dist(*c, at) < 0.12)
            .map(|(_, h)| *h)
            .next()
            .expect("a cluster there")
    }

    #[test]
    fn what_a_nearer_post_cuts_off_starts_a_track_only_on_the_shape_of_a_confirmed_leg() {
        let p = LaserParams::default();
        // A board 2 m ahead, 30 cm wide; a post 3 cm thick half a metre in front of it splits
        // it into two leg-wide pieces.
        let board = ([2.0, -0.08], [2.0, 0.22]);
        let post = ([1.5, 0.0], 0.015);
        let whole = hidden_clusters(&scan_with(&[], &[board], 721), &p);
        assert!(!near(&whole, [2.0, 0.07]), "{whole:?}");
        let cut = hidden_clusters(&scan_with(&[post], &[board], 721), &p);
        assert!(
            near(&cut, [2.0, -0.05]) && near(&cut, [2.0, 0.12]),
            "{cut:?}"
        );

        // A shin half hidden by the post: on a moving robot (no background), a foot, but a
        // track starts on it only if it still looks like a confirmed leg.
        let shin = ([2.0, 0.05], 0.05);
        let mut out = Vec::new();
        for (scan, hidden) in [
            (scan_with(&[shin], &[], 721), false),
            (scan_with(&[shin, ([1.5, 0.075], 0.015)], &[], 721), true),
        ] {
            assert_eq!(near(&hidden_clusters(&scan, &p), [2.0, 0.05]), hidden);
            FeetDetector::default().detect(&scan, None, &p, &mut out);
            let foot = out
                .iter()
                .find(|d| dist(d.pos, shin.0) < 0.1)
                .unwrap_or_else(|| panic!("hidden {hidden}: the shin is a foot: {out:?}"));
            let needed = if hidden {
                p.leg_confirm_prob
            } else {
                p.leg_fresh_prob
            };
            assert_eq!(
                foot.fresh,
                foot.leg_prob >= needed,
                "hidden {hidden}: {foot:?}"
            );
            // With no shape good enough for a confirmed leg, only the whole shin starts one.
            let strict = LaserParams {
                leg_confirm_prob: 1.01,
                ..p.clone()
            };
            FeetDetector::default().detect(&scan, None, &strict, &mut out);
            let foot = out
                .iter()
                .find(|d| dist(d.pos, shin.0) < 0.1)
                .expect("still a foot");
            assert_eq!(foot.fresh, !hidden, "{foot:?}");
        }
        assert!(
            out.iter().all(|d| dist(d.pos, [1.5, 0.075]) > 0.05),
            "the post is no foot: {out:?}"
        );

        // A far leg half hidden by the near leg of the same person is not cut off.
        let legs = scan_with(&[([1.75, 0.0], 0.05), ([2.0, 0.12], 0.05)], &[], 721);
        FeetDetector::default().detect(&legs, None, &p, &mut out);
        let near_leg = out
            .iter()
            .find(|d| dist(d.pos, [1.75, 0.0]) < 0.1)
            .expect("near leg");
        assert!(near_leg.leg_prob >= p.leg_min_prob, "{near_leg:?}");
        assert!(!near(&hidden_clusters(&legs, &p), [2.0, 0.14]));
    }
}

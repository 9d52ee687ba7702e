//! Laser odometry for recordings that carry none: the scanner's motion from its own scans.
//!
//! Without odometry a tracker must presume the robot stands still, and a robot that drives
//! (a person-following robot recorded with its laser only) then makes every wall, pole and
//! chair leg sweep across the scan: the background model calls them new, and pieces of
//! clutter that seem to move in step pass for walking legs. Each scan is therefore matched
//! to a key scan by point-to-line ICP (Censi 2008, without its refinements): every other
//! return of the scan, moved by the current estimate, is paired with the nearest return of
//! the key scan among the beams around its bearing, and with the line through that return and
//! its nearer neighbour; the rigid motion that minimises the distances to those lines is
//! solved by Gauss–Newton, with a gate on the distance of a pair that halves at every
//! iteration down to 5 cm (what moved since the key, a person who walks or a door that
//! opens, falls out of it). The key scan changes only when the scanner has moved
//! `KEY_MOVE_M` or turned `KEY_TURN_RAD` from it, so a robot that stands still keeps its first
//! scan as the key and its estimate does not drift. A match with too few pairs (the scanner
//! sees nothing but open space), or one that does not constrain all three degrees of freedom
//! (a long bare corridor), keeps the motion of the previous scan, and is counted.

use super::background::{reading, BeamGeometry, Reading};
use super::pose::Affine2;
use crate::recording::msgs::LaserScan;
use crate::sensors::body::pose::wrap_angle as wrap;

/// The key scan is replaced once the scanner is this far from it (metres) …
pub const KEY_MOVE_M: f64 = 0.3;
/// … or has turned this much (radians, 8°).
pub const KEY_TURN_RAD: f64 = 0.14;
/// A scan matched within this distance of the key (and a quarter of a beam of its heading)
/// is taken to be where the key was, metres.
pub const STILL_M: f64 = 0.01;
/// Share of the beams that must agree with the key's for a scan to be taken where the key
/// was, and the range difference within which two returns agree (metres, plus metres per
/// metre of range).
pub const UNMOVED_SHARE: f64 = 0.8;
pub const UNMOVED_M: f64 = 0.015;
pub const UNMOVED_PER_M: f64 = 0.0025;
/// Gauss–Newton iterations at most per scan.
const MAX_ITERATIONS: usize = 12;
/// Pairs a match needs.
const MIN_PAIRS: usize = 30;
/// Beams either side of a projected bearing searched for the nearest key return.
const SEARCH_BEAMS: isize = 4;
/// Largest distance of a pair in the first iteration, metres (a robot at 2 m/s and 7.5 Hz
/// moves 0.27 m between scans; the constant-velocity guess takes most of it).
const FIRST_GATE_M: f64 = 0.5;
/// The gate halves at every iteration down to this, metres: what is farther from the key's
/// returns once the match has converged (someone walking, a door) is left out.
const LAST_GATE_M: f64 = 0.05;
/// Returns beyond this range are not matched (sparse, noisy), metres.
const MAX_MATCH_RANGE_M: f64 = 20.0;

/// A planar rigid motion: translation (x, y) and rotation θ, applied as rotate-then-shift.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose2 {
    pub x: f64,
    pub y: f64,
    pub th: f64,
}

impl Pose2 {
    pub fn apply(&self, p: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.th.sin_cos();
        [c * p[0] - s * p[1] + self.x, s * p[0] + c * p[1] + self.y]
    }

    /// `self ∘ o`: first `o`, then `self`.
    pub fn compose(&self, o: &Pose2) -> Pose2 {
        let [x, y] = self.apply([o.x, o.y]);
        Pose2 {
            x,
            y,
            th: wrap(self.th + o.th),
        }
    }

    pub fn inverse(&self) -> Pose2 {
        let (s, c) = self.th.sin_cos();
        Pose2 {
            x: -(c * self.x + s * self.y),
            y: s * self.x - c * self.y,
            th: -self.th,
        }
    }

    pub fn to_affine(self) -> Affine2 {
        Affine2::from_xy_yaw(self.x, self.y, self.th)
    }
}

/// The key scan: its ranges (NaN: no return) and returns in its own laser frame, by beam
/// (`None`: no return).
#[derive(Debug, Clone)]
struct KeyScan {
    geometry: BeamGeometry,
    ranges: Vec<f32>,
    points: Vec<Option<[f64; 2]>>,
    /// Pose of the key's laser frame in the odometry frame this module builds.
    pose: Pose2,
}

/// The scanner's pose from scan matching, one scan at a time.
#[derive(Debug, Clone, Default)]
pub struct ScanOdometry {
    key: Option<KeyScan>,
    /// Pose of the latest scan relative to the key, and the motion between the two latest.
    rel: Pose2,
    step: Pose2,
    /// Scans whose match failed (the previous motion was kept).
    pub failed: u64,
    /// Scans matched.
    pub matched: u64,
    /// Scans that agreed with the key beam by beam (the scanner had not moved).
    pub still: u64,
    /// Distance the scanner travelled (the sum of the reported steps), metres.
    pub travelled_m: f64,
    reported: Option<Pose2>,
    /// Cosine and sine of each beam's angle, for the layout in `trig_of`.
    trig: Vec<(f64, f64)>,
    trig_of: Option<BeamGeometry>,
    current: Vec<[f64; 2]>,
}

impl ScanOdometry {
    /// The laser's pose (laser frame → this odometry frame) at `scan`. The first scan, and
    /// the first after a change of beam layout, is the origin of its own stretch.
    pub fn track(&mut self, scan: &LaserScan) -> Affine2 {
        let g = BeamGeometry::of(scan);
        if self.trig_of.is_none_or(|t| !t.same_as(&g)) {
            self.trig = (0..g.count)
                .map(|i| {
                    let a = g.angle_min + i as f64 * g.angle_increment;
                    (a.cos(), a.sin())
                })
                .collect();
            self.trig_of = Some(g);
        }
        let ranges = beam_ranges(scan);
        let Some(key) = self.key.as_ref().filter(|k| k.geometry.same_as(&g)) else {
            let pose = self
                .key
                .as_ref()
                .map_or(Pose2::default(), |k| k.pose.compose(&self.rel));
            self.key = Some(KeyScan {
                geometry: g,
                points: points_of(&ranges, &self.trig),
                ranges,
                pose,
            });
            self.rel = Pose2::default();
            self.step = Pose2::default();
            return pose.to_affine();
        };
        if unmoved(&key.ranges, &ranges) {
            // Where the key was: no match needed, and no jitter from matching.
            self.still += 1;
            self.rel = Pose2::default();
            self.step = Pose2::default();
            self.reported = Some(key.pose);
            return key.pose.to_affine();
        }
        let points = points_of(&ranges, &self.trig);
        self.current.clear();
        self.current
            .extend(points.iter().step_by(2).flatten().copied());
        let guess = self.rel.compose(&self.step);
        let rel = match match_to(key, &self.current, guess) {
            Some(rel) => {
                self.matched += 1;
                rel
            }
            None => {
                self.failed += 1;
                guess
            }
        };
        self.step = self.rel.inverse().compose(&rel);
        self.rel = rel;
        // Within the matching noise of the key, the scanner is where the key was: a robot
        // that stands keeps one pose exactly, as wheel odometry would give it.
        let turn_noise = 0.25 * g.angle_increment.abs();
        let still = rel.x.hypot(rel.y) < STILL_M && rel.th.abs() < turn_noise;
        let pose = if still {
            key.pose
        } else {
            key.pose.compose(&rel)
        };
        if let Some(last) = self.reported {
            self.travelled_m += (pose.x - last.x).hypot(pose.y - last.y);
        }
        self.reported = Some(pose);
        if rel.x.hypot(rel.y) > KEY_MOVE_M || rel.th.abs() > KEY_TURN_RAD {
            self.key = Some(KeyScan {
                geometry: g,
                ranges,
                points,
                pose,
            });
            self.rel = Pose2::default();
        }
        pose.to_affine()
    }
}

/// Whether the scan of `ranges` was taken where the key (of `key`) was: of the beams with a
/// return in both, at least [`UNMOVED_SHARE`] agree within [`UNMOVED_M`] plus
/// [`UNMOVED_PER_M`] of the range (some five times the range noise of real scanners, 3 mm
/// plus 0.5 mm per metre; people moving in view change the other beams). A scanner that moved
/// farther than that tolerance changes the range of most beams by more.
fn unmoved(key: &[f32], ranges: &[f32]) -> bool {
    let (mut both, mut agree) = (0usize, 0usize);
    for (&k, &c) in key.iter().zip(ranges) {
        // NaN (no return) fails every comparison
        if k >= 0.0 && c >= 0.0 {
            both += 1;
            if (k - c).abs() as f64 <= UNMOVED_M + UNMOVED_PER_M * k as f64 {
                agree += 1;
            }
        }
    }
    both >= MIN_PAIRS && agree as f64 >= UNMOVED_SHARE * both as f64
}

/// Each beam's range when it is a return within [`MAX_MATCH_RANGE_M`], else NaN.
fn beam_ranges(scan: &LaserScan) -> Vec<f32> {
    scan.ranges
        .iter()
        .map(|&r| match reading(r, scan.range_min, scan.range_max) {
            Reading::Hit(r) if (r as f64) <= MAX_MATCH_RANGE_M => r,
            _ => f32::NAN,
        })
        .collect()
}

/// Each beam's return as a point in the laser frame.
fn points_of(ranges: &[f32], trig: &[(f64, f64)]) -> Vec<Option<[f64; 2]>> {
    ranges
        .iter()
        .zip(trig)
        .map(|(&r, &(c, s))| (r >= 0.0).then_some([r as f64 * c, r as f64 * s]))
        .collect()
}

/// atan2 to within 1e-5 rad (a polynomial for the arctangent on [−1, 1]), for finding the
/// beam a point lies on: far finer than any scanner's beams.
fn fast_atan2(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI};
    if x == 0.0 && y == 0.0 {
        return 0.0;
    }
    let (ax, ay) = (x.abs(), y.abs());
    let (t, swap) = if ay > ax {
        (ax / ay, true)
    } else {
        (ay / ax, false)
    };
    let t2 = t * t;
    let mut a = t
        * (0.999_977_26
            + t2 * (-0.332_623_47
                + t2 * (0.193_543_46
                    + t2 * (-0.116_432_87 + t2 * (0.052_653_32 + t2 * -0.011_721_20)))));
    if swap {
        a = FRAC_PI_2 - a;
    }
    if x < 0.0 {
        a = PI - a;
    }
    if y < 0.0 {
        -a
    } else {
        a
    }
}

/// The pose of the scan whose returns are `pts` relative to `key`, from `guess`; `None` when
/// the match is too weak to trust.
fn match_to(key: &KeyScan, pts: &[[f64; 2]], guess: Pose2) -> Option<Pose2> {
    let g = &key.geometry;
    let n = g.count as isize;
    let mut pose = guess;
    let mut gate = FIRST_GATE_M;
    let mut pairs: Vec<([f64; 2], [f64; 2], [f64; 2], f64)> = Vec::with_capacity(pts.len());
    for _ in 0..MAX_ITERATIONS {
        pairs.clear();
        for &p in pts {
            let q = pose.apply(p);
            let Some(j) = g.beam_of(fast_atan2(q[1], q[0])) else {
                continue;
            };
            let j = j as isize;
            let mut best: Option<(f64, usize)> = None;
            for k in (j - SEARCH_BEAMS).max(0)..(j + SEARCH_BEAMS + 1).min(n) {
                if let Some(r) = key.points[k as usize] {
                    let d2 = (r[0] - q[0]).powi(2) + (r[1] - q[1]).powi(2);
                    if best.is_none_or(|b| d2 < b.0) {
                        best = Some((d2, k as usize));
                    }
                }
            }
            let Some((d2, k)) = best else { continue };
            if d2 > gate * gate {
                continue;
            }
            let a = key.points[k].expect("found above");
            // the line through the nearest return and its nearer neighbour on the surface
            let neighbour = [k.checked_sub(1), (k + 1 < g.count).then_some(k + 1)]
                .into_iter()
                .flatten()
                .filter_map(|m| key.points[m])
                .filter(|b| (b[0] - a[0]).hypot(b[1] - a[1]) < 0.2)
                .min_by(|b, c| {
                    let db = (b[0] - q[0]).powi(2) + (b[1] - q[1]).powi(2);
                    let dc = (c[0] - q[0]).powi(2) + (c[1] - q[1]).powi(2);
                    db.total_cmp(&dc)
                });
            let normal = match neighbour {
                Some(b) => {
                    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                    let l = dx.hypot(dy);
                    if l > 1e-9 {
                        [-dy / l, dx / l]
                    } else {
                        [0.0, 0.0]
                    }
                }
                None => [0.0, 0.0],
            };
            let dist = if normal == [0.0, 0.0] {
                d2.sqrt()
            } else {
                (normal[0] * (q[0] - a[0]) + normal[1] * (q[1] - a[1])).abs()
            };
            pairs.push((p, a, normal, dist));
        }
        if pairs.len() < MIN_PAIRS {
            return None;
        }
        // normal equations of the linearised residuals in (x, y, θ)
        let mut h = [[0.0f64; 3]; 3];
        let mut b = [0.0f64; 3];
        let (s, c) = pose.th.sin_cos();
        let mut used = 0usize;
        for &(p, a, nrm, dist) in &pairs {
            if dist > gate {
                continue;
            }
            let q = pose.apply(p);
            // d q / d θ
            let dq = [-s * p[0] - c * p[1], c * p[0] - s * p[1]];
            let mut rows: [([f64; 3], f64); 2] = [([0.0; 3], 0.0); 2];
            let count = if nrm == [0.0, 0.0] {
                rows[0] = ([1.0, 0.0, dq[0]], q[0] - a[0]);
                rows[1] = ([0.0, 1.0, dq[1]], q[1] - a[1]);
                2
            } else {
                let e = nrm[0] * (q[0] - a[0]) + nrm[1] * (q[1] - a[1]);
                rows[0] = ([nrm[0], nrm[1], nrm[0] * dq[0] + nrm[1] * dq[1]], e);
                1
            };
            for (jac, e) in &rows[..count] {
                for r in 0..3 {
                    b[r] -= jac[r] * e;
                    for q in 0..3 {
                        h[r][q] += jac[r] * jac[q];
                    }
                }
            }
            used += 1;
        }
        if used < MIN_PAIRS {
            return None;
        }
        let delta = solve3(&h, &b, used as f64)?;
        pose.x += delta[0];
        pose.y += delta[1];
        pose.th = wrap(pose.th + delta[2]);
        gate = (0.5 * gate).max(LAST_GATE_M);
        if delta[0].hypot(delta[1]) < 1e-4 && delta[2].abs() < 1e-4 {
            break;
        }
    }
    Some(pose)
}

/// Solves `h x = b` for the 3×3 normal matrix of `n` pairs; `None` when a direction of
/// motion is not constrained (the smallest pivot, per pair, is tiny).
fn solve3(h: &[[f64; 3]; 3], b: &[f64; 3], n: f64) -> Option<[f64; 3]> {
    let mut m = [[0.0f64; 4]; 3];
    for r in 0..3 {
        m[r][..3].copy_from_slice(&h[r]);
        m[r][3] = b[r];
    }
    for col in 0..3 {
        let piv = (col..3).max_by(|&x, &y| m[x][col].abs().total_cmp(&m[y][col].abs()))?;
        m.swap(col, piv);
        if m[col][col].abs() < 1e-3 * n {
            return None;
        }
        for r in 0..3 {
            if r != col {
                let f = m[r][col] / m[col][col];
                for k in col..4 {
                    m[r][k] -= f * m[col][k];
                }
            }
        }
    }
    Some([m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2]])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::recording::msgs::Header;

    /// A scan of a room (walls at x = ±4, y = ±3, a pillar) seen from laser pose `at`.
    fn room_scan(at: Pose2, beams: usize) -> LaserScan {
        let amin = -135f64.to_radians();
        let inc = 270f64.to_radians() / (beams - 1) as f64;
        let segs: [([f64; 2], [f64; 2]); 8] = [
            ([-4.0, -3.0], [4.0, -3.0]),
            ([4.0, -3.0], [4.0, 3.0]),
            ([4.0, 3.0], [-4.0, 3.0]),
            ([-4.0, 3.0], [-4.0, -3.0]),
            ([1.0, 1.0], [1.4, 1.0]),
            ([1.4, 1.0], [1.4, 1.4]),
            ([1.4, 1.4], [1.0, 1.4]),
            ([1.0, 1.4], [1.0, 1.0]),
        ];
        let ranges = (0..beams)
            .map(|i| {
                let a = at.th + amin + i as f64 * inc;
                let d = [a.cos(), a.sin()];
                segs.iter()
                    .filter_map(|(p, q)| {
                        let e = [q[0] - p[0], q[1] - p[1]];
                        let den = d[0] * e[1] - d[1] * e[0];
                        if den.abs() < 1e-12 {
                            return None;
                        }
                        let w = [p[0] - at.x, p[1] - at.y];
                        let t = (w[0] * e[1] - w[1] * e[0]) / den;
                        let u = (w[0] * d[1] - w[1] * d[0]) / den;
                        (t > 0.0 && (0.0..=1.0).contains(&u)).then_some(t)
                    })
                    .fold(f64::INFINITY, f64::min) as f32
            })
            .collect();
        LaserScan {
            header: Header::new(0, "laser"),
            angle_min: amin as f32,
            angle_max: 135f32.to_radians(),
            angle_increment: inc as f32,
            range_min: 0.02,
            range_max: 30.0,
            ranges,
            ..Default::default()
        }
    }

    #[test]
    fn a_scanner_driving_and_turning_through_a_room_is_followed() {
        let mut odo = ScanOdometry::default();
        let start = Pose2 {
            x: -2.0,
            y: -1.0,
            th: 0.2,
        };
        let mut truth = start;
        let mut worst: f64 = 0.0;
        // 0.8 m/s and 0.4 rad/s at 10 Hz for 4 s
        for k in 0..40 {
            if k > 0 {
                truth = truth.compose(&Pose2 {
                    x: 0.08,
                    y: 0.0,
                    th: 0.04,
                });
            }
            let est = odo.track(&room_scan(truth, 768));
            // the estimate starts at the first scan's pose: compare motions since then
            let t = start.inverse().compose(&truth);
            let p = est.apply([0.0, 0.0]);
            worst = worst.max((p[0] - t.x).hypot(p[1] - t.y));
            let th = est.a[1][0].atan2(est.a[0][0]);
            assert!(
                (wrap(th - t.th)).abs() < 0.005,
                "scan {k}: {th} against {}",
                t.th
            );
        }
        assert!(worst < 0.02, "{worst}");
        assert_eq!(odo.failed, 0);
        assert!(odo.matched == 39);
    }

    #[test]
    fn a_scanner_standing_still_keeps_its_first_scan_as_the_origin() {
        let mut odo = ScanOdometry::default();
        let at = Pose2 {
            x: 0.5,
            y: 0.3,
            th: -0.4,
        };
        let base = room_scan(at, 541);
        for k in 0..200u32 {
            let mut s = base.clone();
            // millimetre noise, different at every scan
            for (i, r) in s.ranges.iter_mut().enumerate() {
                let h = (i as u32)
                    .wrapping_mul(2_654_435_761)
                    .wrapping_add(k * 40_503);
                *r += ((h % 1000) as f32 / 1000.0 - 0.5) * 0.01;
            }
            let est = odo.track(&s);
            assert_eq!(est.apply([1.0, 2.0]), [1.0, 2.0], "scan {k}");
        }
        assert!(odo.key.as_ref().is_some_and(|k| k.pose == Pose2::default()));
        assert_eq!((odo.still, odo.matched, odo.failed), (199, 0, 0));
        // moved by 10 cm the scan disagrees with the key and is matched
        let moved = room_scan(Pose2 { x: 0.6, ..at }, 541);
        let p = odo.track(&moved).apply([0.0, 0.0]);
        let want = at.inverse().compose(&Pose2 { x: 0.6, ..at });
        assert!(
            (p[0] - want.x).hypot(p[1] - want.y) < 0.005,
            "{p:?} {want:?} {} {} {}",
            odo.still,
            odo.matched,
            odo.failed
        );
        assert_eq!(odo.matched, 1);
    }

    #[test]
    fn open_space_keeps_the_previous_motion() {
        let mut odo = ScanOdometry::default();
        let mut s = room_scan(Pose2::default(), 541);
        s.ranges.iter_mut().for_each(|r| *r = f32::INFINITY);
        odo.track(&s);
        let est = odo.track(&s);
        assert_eq!(odo.failed, 1);
        assert_eq!(est.apply([0.0, 0.0]), [0.0, 0.0]);
    }

    #[test]
    fn the_fast_arctangent_is_within_1e_5_rad() {
        for k in 0..10_000 {
            let a = -std::f64::consts::PI + (k as f64 + 0.5) * std::f64::consts::TAU / 10_000.0;
            for r in [0.01, 1.0, 30.0] {
                let (y, x) = (r * a.sin(), r * a.cos());
                assert!((fast_atan2(y, x) - y.atan2(x)).abs() < 1e-5, "{a} {r}");
            }
        }
        assert_eq!(fast_atan2(0.0, 0.0), 0.0);
    }

    #[test]
    fn poses_compose_and_invert() {
        let a = Pose2 {
            x: 1.0,
            y: -2.0,
            th: 0.7,
        };
        let b = Pose2 {
            x: -0.3,
            y: 0.5,
            th: -1.9,
        };
        let p = [0.4, 1.1];
        let ab = a.compose(&b).apply(p);
        let direct = a.apply(b.apply(p));
        assert!((ab[0] - direct[0]).abs() < 1e-12 && (ab[1] - direct[1]).abs() < 1e-12);
        let back = a.inverse().apply(a.apply(p));
        assert!((back[0] - p[0]).abs() < 1e-12 && (back[1] - p[1]).abs() < 1e-12);
        let m = a.to_affine().apply(p);
        assert_eq!(m, a.apply(p));
    }
}

//! Feet detection: consecutive foreground returns are grouped into clusters (split where
//! successive points jump apart), clusters as wide as a shin are kept, and each gives a foot
//! position at the shin axis, in the laser frame.

use super::background::{reading, BeamGeometry, Reading};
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
}

/// Clusters foreground returns into feet; keeps trigonometric tables of the beam layout.
#[derive(Debug, Clone, Default)]
pub struct FeetDetector {
    geometry: Option<BeamGeometry>,
    cos: Vec<f64>,
    sin: Vec<f64>,
}

struct Cluster {
    first: usize,
    last: usize,
    n: usize,
    sum: [f64; 2],
    sum_r: f64,
    first_pt: [f64; 2],
    last_pt: [f64; 2],
}

impl FeetDetector {
    fn tables(&mut self, g: &BeamGeometry) {
        if self.geometry.is_some_and(|h| h.same_as(g)) {
            return;
        }
        self.cos = (0..g.count)
            .map(|i| (g.angle_min + i as f64 * g.angle_increment).cos())
            .collect();
        self.sin = (0..g.count)
            .map(|i| (g.angle_min + i as f64 * g.angle_increment).sin())
            .collect();
        self.geometry = Some(*g);
    }

    /// Feet of `scan` given its foreground mask `fg`, appended to `out` (cleared first).
    pub fn detect(
        &mut self,
        scan: &LaserScan,
        fg: &[bool],
        p: &LaserParams,
        out: &mut Vec<FootDetection>,
    ) {
        out.clear();
        let g = BeamGeometry::of(scan);
        self.tables(&g);
        let inc = g.angle_increment.abs();
        let mut cur: Option<Cluster> = None;
        for i in 0..g.count {
            let hit = match (
                fg[i],
                reading(scan.ranges[i], scan.range_min, scan.range_max),
            ) {
                (true, Reading::Hit(r)) => Some(r as f64),
                _ => None,
            };
            match hit {
                Some(r) => {
                    let pt = [r * self.cos[i], r * self.sin[i]];
                    let jump = p.cluster_jump_m.max(p.cluster_jump_beams * r * inc);
                    let joins = cur.as_ref().is_some_and(|c| {
                        i - c.last - 1 <= p.cluster_max_gap_beams as usize
                            && dist(pt, c.last_pt) < jump
                    });
                    if joins {
                        let c = cur.as_mut().expect("checked");
                        c.last = i;
                        c.n += 1;
                        c.sum[0] += pt[0];
                        c.sum[1] += pt[1];
                        c.sum_r += r;
                        c.last_pt = pt;
                    } else {
                        if let Some(c) = cur.take() {
                            self.finish(&c, inc, p, out);
                        }
                        cur = Some(Cluster {
                            first: i,
                            last: i,
                            n: 1,
                            sum: pt,
                            sum_r: r,
                            first_pt: pt,
                            last_pt: pt,
                        });
                    }
                }
                None => {
                    if cur
                        .as_ref()
                        .is_some_and(|c| i - c.last > p.cluster_max_gap_beams as usize)
                    {
                        let c = cur.take().expect("checked");
                        self.finish(&c, inc, p, out);
                    }
                }
            }
        }
        if let Some(c) = cur.take() {
            self.finish(&c, inc, p, out);
        }
    }

    fn finish(&self, c: &Cluster, inc: f64, p: &LaserParams, out: &mut Vec<FootDetection>) {
        let mean_r = c.sum_r / c.n as f64;
        if c.n < min_points(p, mean_r, inc) {
            return;
        }
        let width = dist(c.first_pt, c.last_pt) + mean_r * inc;
        if width < p.foot_min_width_m || width > p.foot_max_width_m {
            return;
        }
        let centroid = [c.sum[0] / c.n as f64, c.sum[1] / c.n as f64];
        let range = (centroid[0] * centroid[0] + centroid[1] * centroid[1]).sqrt();
        if range <= 0.0 || range > p.max_range_m {
            return;
        }
        let push = std::f64::consts::FRAC_PI_4 * p.shin_radius_m;
        let k = (range + push) / range;
        out.push(FootDetection {
            pos: [centroid[0] * k, centroid[1] * k],
            first_beam: c.first,
            last_beam: c.last,
            width_m: width,
        });
    }
}

/// Returns a foot cluster needs at `range`: `foot_min_points`, but no more than the beams a
/// shin of `shin_radius_m` intercepts there (at 6 m a 10 cm shin spans one 0.5° beam), and at
/// least one.
pub fn min_points(p: &LaserParams, range: f64, inc: f64) -> usize {
    let across = (2.0 * p.shin_radius_m / (range * inc).max(1e-9)).floor();
    (p.foot_min_points as usize).min(across.max(1.0) as usize)
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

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
        FeetDetector::default().detect(&s, &fg, &p, &mut out);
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
        FeetDetector::default().detect(&far, &fg, &p, &mut out);
        assert_eq!(out.len(), 1, "{out:?}");
        assert!((out[0].pos[0] - (6.5 + std::f64::consts::FRAC_PI_4 * 0.05)).abs() < 1e-9);
        let mut near = s;
        near.ranges[180] = 2.0;
        FeetDetector::default().detect(&near, &fg, &p, &mut out);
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
        FeetDetector::default().detect(&s, &fg, &p, &mut out);
        assert_eq!(out.len(), 1);
        let mut fg1 = vec![false; s.ranges.len()];
        fg1[10] = true;
        FeetDetector::default().detect(&s, &fg1, &p, &mut out);
        assert!(out.is_empty());
    }
}

//! Adaptive background subtraction on laser ranges, one model per beam.
//!
//! Each beam keeps the range of the static scene behind it. A return closer than that range
//! by more than a margin (fixed plus proportional to the range) is foreground, a candidate
//! foot. The model adapts three ways:
//! - a return that agrees with the background (within the margin) moves it by a running mean;
//! - returns farther than the background on `bg_reveal_scans` consecutive scans replace it
//!   (something that stood there left, e.g. a person present when the recording started);
//!   a beam with no return at all opens only after `bg_open_reveal_secs` of consecutive
//!   open readings, because a missing return is far more often a dropout (a dark, shiny or
//!   grazing surface) than a sign that the scene behind changed;
//! - foreground that nobody tracked owns and that stays `bg_absorb_secs` becomes background
//!   (a moved chair). Beams that a tracked pedestrian owns restart that clock at every scan,
//!   so a person who stops, stands or sits for minutes is never absorbed while tracked.
//!
//! Readings: NaN, 0, −∞ and returns below `range_min` carry no information; +∞ and returns at
//! or beyond `range_max` mean "nothing in range" (an open beam). When odometry moves the
//! laser, the model is re-projected into the new laser pose through the odometry frame, so
//! the background stays put in the world while the robot moves.

use super::params::LaserParams;
use super::pose::Affine2;
use crate::recording::msgs::LaserScan;

/// The laser moves at least this far in the odometry frame before the model is re-projected
/// (metres; far under the foreground margin, `bg_margin_m`).
pub const ALIGN_SHIFT_M: f64 = 0.01;

/// Layout of a scan's beams.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamGeometry {
    pub count: usize,
    pub angle_min: f64,
    pub angle_increment: f64,
}

impl BeamGeometry {
    pub fn of(scan: &LaserScan) -> Self {
        Self {
            count: scan.ranges.len(),
            angle_min: scan.angle_min as f64,
            angle_increment: scan.angle_increment as f64,
        }
    }

    /// Same layout up to float noise.
    pub fn same_as(&self, o: &BeamGeometry) -> bool {
        self.count == o.count
            && (self.angle_min - o.angle_min).abs() < 1e-6
            && (self.angle_increment - o.angle_increment).abs() < 1e-9
    }

    fn wraps(&self) -> bool {
        self.count as f64 * self.angle_increment.abs()
            >= std::f64::consts::TAU - 1.5 * self.angle_increment.abs()
    }

    /// The beam nearest to `angle`, if inside the scan.
    pub fn beam_of(&self, angle: f64) -> Option<usize> {
        use std::f64::consts::{PI, TAU};
        let (n, inc) = (self.count, self.angle_increment);
        if n == 0 || inc == 0.0 {
            return None;
        }
        if self.wraps() {
            let rel = ((angle - self.angle_min) / inc).rem_euclid(TAU / inc.abs());
            return Some((rel.round() as usize) % n);
        }
        let center = self.angle_min + inc * (n - 1) as f64 / 2.0;
        let d = (angle - center + PI).rem_euclid(TAU) - PI;
        let j = ((center + d - self.angle_min) / inc).round();
        (j >= 0.0 && (j as usize) < n).then_some(j as usize)
    }
}

/// What one reading says.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reading {
    /// A return at this range (metres).
    Hit(f32),
    /// Nothing within `range_max`.
    Open,
    /// No information (NaN, 0, −∞, below `range_min`).
    Invalid,
}

pub fn reading(r: f32, range_min: f32, range_max: f32) -> Reading {
    if r.is_nan() || r <= 0.0 || r < range_min {
        Reading::Invalid
    } else if r.is_infinite() || (range_max > 0.0 && r >= range_max) {
        Reading::Open
    } else {
        Reading::Hit(r)
    }
}

/// The per-beam background model.
#[derive(Debug, Clone)]
pub struct Background {
    geometry: BeamGeometry,
    /// Static range per beam: NaN unknown, +∞ open.
    bg: Vec<f32>,
    /// Since when the beam has been unowned foreground (i64::MIN: not foreground).
    fg_since: Vec<i64>,
    far_count: Vec<u32>,
    /// Since when the beam has read open in a row while its background is a return
    /// (i64::MIN: not open).
    open_since: Vec<i64>,
    /// Laser to odometry map when the model was last aligned.
    laser_to_odom: Affine2,
    scratch: Vec<f32>,
}

impl Background {
    pub fn new(geometry: BeamGeometry, laser_to_odom: Affine2) -> Self {
        let n = geometry.count;
        Self {
            geometry,
            bg: vec![f32::NAN; n],
            fg_since: vec![i64::MIN; n],
            far_count: vec![0; n],
            open_since: vec![i64::MIN; n],
            laser_to_odom,
            scratch: Vec::new(),
        }
    }

    pub fn geometry(&self) -> &BeamGeometry {
        &self.geometry
    }

    /// Background range of beam `i` (NaN unknown, +∞ open).
    pub fn range(&self, i: usize) -> f32 {
        self.bg[i]
    }

    fn margin(p: &LaserParams, bg: f32) -> f32 {
        if bg.is_finite() {
            (p.bg_margin_m + p.bg_margin_ratio * bg as f64) as f32
        } else {
            p.bg_margin_m as f32
        }
    }

    /// Marks the foreground beams of `scan` in `fg` (no model change).
    pub fn classify(&self, scan: &LaserScan, p: &LaserParams, fg: &mut Vec<bool>) {
        fg.clear();
        fg.extend(scan.ranges.iter().zip(&self.bg).map(|(&r, &b)| {
            match reading(r, scan.range_min, scan.range_max) {
                Reading::Hit(r) => !b.is_nan() && r < b - Self::margin(p, b),
                _ => false,
            }
        }));
    }

    /// Learns from `scan` at `time_nanos`; `owned[i]` marks foreground beams that belong to a
    /// tracked pedestrian (never absorbed).
    pub fn update(&mut self, scan: &LaserScan, time_nanos: i64, owned: &[bool], p: &LaserParams) {
        let absorb_nanos = (p.bg_absorb_secs * 1e9) as i64;
        let open_nanos = (p.bg_open_reveal_secs * 1e9) as i64;
        for i in 0..self.bg.len() {
            let b = self.bg[i];
            match reading(scan.ranges[i], scan.range_min, scan.range_max) {
                Reading::Invalid => {}
                Reading::Open => {
                    self.fg_since[i] = i64::MIN;
                    self.far_count[i] = 0;
                    if b.is_nan() || b.is_infinite() {
                        self.bg[i] = f32::INFINITY;
                    } else if self.open_since[i] == i64::MIN {
                        self.open_since[i] = time_nanos;
                    } else if time_nanos - self.open_since[i] >= open_nanos {
                        self.bg[i] = f32::INFINITY;
                        self.open_since[i] = i64::MIN;
                    }
                }
                Reading::Hit(r) => {
                    self.open_since[i] = i64::MIN;
                    if b.is_nan() {
                        self.bg[i] = r;
                        continue;
                    }
                    let m = Self::margin(p, b);
                    if r < b - m {
                        self.far_count[i] = 0;
                        if owned.get(i).copied().unwrap_or(false) || self.fg_since[i] == i64::MIN {
                            self.fg_since[i] = time_nanos;
                        } else if time_nanos - self.fg_since[i] >= absorb_nanos {
                            self.bg[i] = r;
                            self.fg_since[i] = i64::MIN;
                        }
                    } else if r > b + m {
                        self.fg_since[i] = i64::MIN;
                        self.far_count[i] += 1;
                        if self.far_count[i] >= p.bg_reveal_scans {
                            self.bg[i] = r;
                            self.far_count[i] = 0;
                        }
                    } else {
                        self.fg_since[i] = i64::MIN;
                        self.far_count[i] = 0;
                        self.bg[i] = b + p.bg_learn_rate as f32 * (r - b);
                    }
                }
            }
        }
    }

    /// Re-projects the model when the laser moved in the odometry frame (no-op otherwise).
    /// A pose within [`ALIGN_SHIFT_M`] and a quarter of a beam of the model's own leaves the
    /// model as it is: re-projecting resamples every beam and restarts the reveal counters,
    /// and the scan-matched motion of a robot that stands jitters by millimetres.
    pub fn align(&mut self, laser_to_odom: &Affine2, range_max: f32) {
        let turn_tolerance = 0.25 * self.geometry.angle_increment.abs();
        let (a, b) = (&self.laser_to_odom, laser_to_odom);
        let shifted = (a.t[0] - b.t[0]).hypot(a.t[1] - b.t[1]) >= ALIGN_SHIFT_M;
        let turned =
            (0..2).any(|r| (0..2).any(|c| (a.a[r][c] - b.a[r][c]).abs() >= turn_tolerance));
        if !shifted && !turned {
            return;
        }
        let Some(inv) = laser_to_odom.inverse() else {
            return;
        };
        let rel = inv.compose(&self.laser_to_odom);
        let g = self.geometry;
        let n = g.count;
        let mut new = std::mem::take(&mut self.scratch);
        new.clear();
        new.resize(n, f32::NAN);
        for i in 0..n {
            let b = self.bg[i];
            if !b.is_finite() {
                continue;
            }
            let a = g.angle_min + i as f64 * g.angle_increment;
            let q = rel.apply([b as f64 * a.cos(), b as f64 * a.sin()]);
            let r = (q[0] * q[0] + q[1] * q[1]).sqrt() as f32;
            if let Some(j) = g.beam_of(q[1].atan2(q[0])) {
                let r = if range_max > 0.0 && r >= range_max {
                    f32::INFINITY
                } else {
                    r
                };
                if new[j].is_nan() || r < new[j] {
                    new[j] = r;
                }
            }
        }
        for j in 0..n {
            if new[j].is_nan() && self.bg[j].is_infinite() {
                new[j] = f32::INFINITY;
            }
        }
        // Beams that no projected point reached between two agreeing neighbours are filled in
        // (moving towards a wall spreads its points over more beams).
        for j in 1..n.saturating_sub(1) {
            if new[j].is_nan() {
                let (l, r) = (new[j - 1], new[j + 1]);
                if l.is_finite() && r.is_finite() && (l - r).abs() < 0.1 + 0.05 * l.min(r) {
                    new[j] = 0.5 * (l + r);
                }
            }
        }
        self.scratch = std::mem::replace(&mut self.bg, new);
        self.far_count.iter_mut().for_each(|c| *c = 0);
        self.open_since.iter_mut().for_each(|c| *c = i64::MIN);
        self.laser_to_odom = *laser_to_odom;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scan(ranges: Vec<f32>) -> LaserScan {
        let n = ranges.len();
        LaserScan {
            angle_min: -1.0,
            angle_max: 1.0,
            angle_increment: 2.0 / (n - 1) as f32,
            range_min: 0.05,
            range_max: 10.0,
            ranges,
            ..Default::default()
        }
    }

    #[test]
    fn readings_are_classified() {
        assert_eq!(reading(f32::NAN, 0.05, 10.0), Reading::Invalid);
        assert_eq!(reading(0.0, 0.05, 10.0), Reading::Invalid);
        assert_eq!(reading(0.01, 0.05, 10.0), Reading::Invalid);
        assert_eq!(reading(f32::NEG_INFINITY, 0.05, 10.0), Reading::Invalid);
        assert_eq!(reading(f32::INFINITY, 0.05, 10.0), Reading::Open);
        assert_eq!(reading(12.0, 0.05, 10.0), Reading::Open);
        assert_eq!(reading(3.0, 0.05, 10.0), Reading::Hit(3.0));
    }

    #[test]
    fn foreground_absorption_and_reveal() {
        let p = LaserParams {
            bg_absorb_secs: 1.0,
            ..Default::default()
        };
        let s0 = scan(vec![5.0; 11]);
        let mut bg = Background::new(BeamGeometry::of(&s0), Affine2::IDENTITY);
        bg.update(&s0, 0, &[], &p);
        let mut fg = Vec::new();
        let mut s1 = s0.clone();
        s1.ranges[3] = 2.0; // an object
        s1.ranges[4] = 4.9; // within the margin (0.10 + 0.03 * 5)
        s1.ranges[5] = f32::NAN;
        bg.classify(&s1, &p, &mut fg);
        assert_eq!(fg.iter().filter(|&&f| f).count(), 1);
        assert!(fg[3]);
        // Owned for 2 s: never absorbed.
        let owned: Vec<bool> = (0..11).map(|i| i == 3).collect();
        for k in 1..=25 {
            bg.update(&s1, k * 80_000_000, &owned, &p);
        }
        bg.classify(&s1, &p, &mut fg);
        assert!(fg[3]);
        // Unowned: absorbed after 1 s.
        for k in 26..=40 {
            bg.update(&s1, k * 80_000_000, &[], &p);
        }
        bg.classify(&s1, &p, &mut fg);
        assert!(!fg[3]);
        assert_eq!(bg.range(3), 2.0);
        // The object leaves: the wall is revealed after two scans.
        bg.update(&s0, 41 * 80_000_000, &[], &p);
        assert_eq!(bg.range(3), 2.0);
        bg.update(&s0, 42 * 80_000_000, &[], &p);
        assert_eq!(bg.range(3), 5.0);
        // Within-margin readings are averaged in.
        // 40 scans at 4.9 then 2 at 5.0 with weight 0.05: 5 - 0.1 (1 - 0.95^40) 0.95^2 = 4.9214.
        assert!((bg.range(4) - 4.9214).abs() < 0.001, "{}", bg.range(4));
    }

    #[test]
    fn rotation_reprojects_the_background() {
        // 360 beams, one per degree; a near object on beam 90, the rest at 4 m.
        let n = 360;
        let mut r = vec![4.0f32; n];
        r[90] = 1.0;
        let s = LaserScan {
            angle_min: 0.0,
            angle_increment: (std::f64::consts::TAU / n as f64) as f32,
            range_min: 0.05,
            range_max: 10.0,
            ranges: r,
            ..Default::default()
        };
        let mut bg = Background::new(BeamGeometry::of(&s), Affine2::IDENTITY);
        bg.update(&s, 0, &[], &LaserParams::default());
        // The laser turns 10 degrees to the left: the object is now at beam 80.
        bg.align(&Affine2::from_xy_yaw(0.0, 0.0, 10f64.to_radians()), 10.0);
        assert!((bg.range(80) - 1.0).abs() < 1e-4, "{}", bg.range(80));
        assert!((bg.range(90) - 4.0).abs() < 1e-4);
        assert_eq!(
            bg.geometry().beam_of(-0.1 * std::f64::consts::PI / 180.0),
            Some(0)
        );
    }

    #[test]
    fn millimetres_of_motion_leave_the_model_as_it_is() {
        let p = LaserParams::default();
        let s0 = scan(vec![5.0; 11]);
        let mut bg = Background::new(BeamGeometry::of(&s0), Affine2::IDENTITY);
        bg.update(&s0, 0, &[], &p);
        // An object stood on beam 3 and is absorbed; it leaves, and the wall behind is seen
        // once: one more scan reveals it, unless a re-projection restarts the count.
        let mut s1 = s0.clone();
        s1.ranges[3] = 2.0;
        for k in 1..=260 {
            bg.update(&s1, k * 80_000_000, &[], &p);
        }
        assert_eq!(bg.range(3), 2.0);
        bg.update(&s0, 261 * 80_000_000, &[], &p);
        // 5 mm and a tenth of a beam (0.2 rad): under the re-projection tolerance
        bg.align(&Affine2::from_xy_yaw(0.005, 0.0, 0.02), 10.0);
        bg.update(&s0, 262 * 80_000_000, &[], &p);
        assert_eq!(bg.range(3), 5.0);
        // 2 cm is re-projected: the model moves with the laser
        bg.align(&Affine2::from_xy_yaw(0.025, 0.0, 0.02), 10.0);
        assert!((bg.range(5) - 4.98).abs() < 0.01, "{}", bg.range(5));
    }
}

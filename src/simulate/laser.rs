//! The laser range finder at 20 cm: 270 degree scans every 80 ms, ray-cast against walls,
//! furniture legs and the participants' shins, with range noise, missing returns and the
//! occlusions that follow from the geometry (a near shin hides a far one).
//!
//! The `realistic` profile adds what real scans of people show ([`Realism`]): noise that
//! grows with range, mixed pixels at depth edges (a beam that grazes a shin returns a range
//! between the shin and what lies behind it), and missing returns on dark, low-reflectance
//! fabric that grow with range. Which people wear such clothes (and long coats or skirts
//! that join the two legs into one outline) is decided in `session/scan.rs`; trolleys and
//! suitcases pulled along ([`super::carried`]) are quadrilaterals among the targets.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use super::config::SensorParams;
use super::world::{ray_circle, ray_segment, wrap, Circle, Seg, World, P2};

/// The `realistic` laser's effects, each stated with its source in
/// `corpus-schema/simulation.md`: range noise and its correlation between neighbouring beams
/// as measured on real scans of the kind the tracker meets (`tests/laser_noise.rs`); the rest
/// guesses (Hebert & Krotkov 1992 for mixed pixels at edges; Hokuyo datasheets for lower
/// detection on dark surfaces; the exact rates are not published for fabric at shin height).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Realism {
    /// Extra range noise per metre of range (standard deviation), metres per metre.
    pub noise_per_m: f64,
    /// Correlation of the range noise of neighbouring beams (the noise is a first-order
    /// autoregression along the scan): real scanners' errors are not independent from beam
    /// to beam, so a surface keeps a smooth outline.
    pub noise_beam_corr: f64,
    /// Range jump between neighbouring beams that makes an edge, metres.
    pub edge_jump_m: f64,
    /// Chance that a beam on the near side of an edge returns a mixed range.
    pub mixed_pixel: f64,
    /// Missing-return chance on dark fabric: at 0 m, and added per metre of range.
    pub dark_dropout_0: f64,
    pub dark_dropout_per_m: f64,
}

/// The `realistic` profile's laser.
pub const REALISTIC: Realism = Realism {
    noise_per_m: 0.0005,
    noise_beam_corr: 0.5,
    edge_jump_m: 0.2,
    mixed_pixel: 0.5,
    dark_dropout_0: 0.05,
    dark_dropout_per_m: 0.08,
};

/// The outline of a target at laser height.
#[derive(Debug, Clone, Copy)]
pub enum Shape {
    /// A vertical cylinder: a shin, or a hem enclosing both.
    Circle(Circle),
    /// A convex quadrilateral, corners in order: a trolley or suitcase pulled along.
    Quad([P2; 4]),
}

impl Shape {
    /// A circle enclosing the shape.
    fn bound(&self) -> Circle {
        match self {
            Shape::Circle(c) => *c,
            Shape::Quad(q) => {
                let c = [
                    q.iter().map(|p| p[0]).sum::<f64>() / 4.0,
                    q.iter().map(|p| p[1]).sum::<f64>() / 4.0,
                ];
                let r = q
                    .iter()
                    .map(|p| (p[0] - c[0]).hypot(p[1] - c[1]))
                    .fold(0.0, f64::max);
                Circle { c, r }
            }
        }
    }

    /// Distance along the ray `o + t d` to the shape's near side, if hit in front.
    fn ray(&self, o: P2, d: P2) -> Option<f64> {
        match self {
            Shape::Circle(c) => ray_circle(o, d, c),
            Shape::Quad(q) => (0..4)
                .filter_map(|k| {
                    let s = Seg {
                        a: q[k],
                        b: q[(k + 1) % 4],
                    };
                    ray_segment(o, d, &s)
                })
                .reduce(f64::min),
        }
    }
}

/// Something the laser can hit besides the static scene.
#[derive(Debug, Clone, Copy)]
pub struct Target {
    pub shape: Shape,
    /// Dark, low-reflectance surface.
    pub dark: bool,
}

/// A laser with its static background precomputed.
#[derive(Debug, Clone)]
pub struct Laser {
    pub origin: P2,
    /// Direction of the laser's x axis in the coordinates of `origin`, rad (0 at home).
    pub heading: f64,
    pub angle_min: f64,
    pub increment: f64,
    pub range_min: f64,
    pub range_max: f64,
    noise: f64,
    dropout: f64,
    /// Range of each beam to the static scene (infinite when nothing is hit).
    background: Vec<f64>,
}

impl Laser {
    pub fn new(world: &World, p: &SensorParams) -> Self {
        Self::placed(world, p, [world.laser[0], world.laser[1]], 0.0)
    }

    /// The laser of a robot base at `pose` (room x, y, yaw): its mount on the base placed in
    /// the room, the static scene ray-cast from there.
    pub fn at_pose(world: &World, p: &SensorParams, pose: [f64; 3]) -> Self {
        let (s, c) = pose[2].sin_cos();
        let (lx, ly) = (world.laser[0], world.laser[1]);
        let origin = [pose[0] + c * lx - s * ly, pose[1] + s * lx + c * ly];
        Self::placed(world, p, origin, pose[2])
    }

    fn placed(world: &World, p: &SensorParams, origin: P2, heading: f64) -> Self {
        let half = 135f64.to_radians();
        let increment = p.laser_resolution_deg.to_radians();
        let n = (2.0 * half / increment).round() as usize + 1;
        let mut l = Self {
            origin,
            heading,
            angle_min: -half,
            increment,
            range_min: 0.02,
            range_max: p.laser_range_max_m,
            noise: p.laser_noise_m,
            dropout: p.laser_dropout,
            background: vec![f64::INFINITY; n],
        };
        for i in 0..n {
            let d = l.dir(i);
            let mut best = f64::INFINITY;
            for s in &world.walls {
                if let Some(t) = ray_segment(origin, d, s) {
                    best = best.min(t);
                }
            }
            for c in &world.legs {
                if let Some(t) = ray_circle(origin, d, c) {
                    best = best.min(t);
                }
            }
            l.background[i] = best;
        }
        l
    }

    pub fn beams(&self) -> usize {
        self.background.len()
    }

    fn dir(&self, i: usize) -> P2 {
        let mut a = self.angle_min + i as f64 * self.increment;
        if self.heading != 0.0 {
            a += self.heading;
        }
        [a.cos(), a.sin()]
    }

    /// Noise-free ranges with the given shins in the scene.
    pub fn trace(&self, shins: &[Circle]) -> Vec<f64> {
        let mut owner = vec![usize::MAX; self.background.len()];
        self.trace_owned(shins, &mut owner)
    }

    /// [`Laser::trace`], also naming the shin each beam ends on (`usize::MAX`: the static
    /// scene or nothing).
    pub fn trace_owned(&self, shins: &[Circle], owner: &mut [usize]) -> Vec<f64> {
        let shapes: Vec<Shape> = shins.iter().map(|&c| Shape::Circle(c)).collect();
        self.trace_shapes(&shapes, owner)
    }

    /// Noise-free ranges with the given shapes in the scene, naming the shape each beam ends
    /// on (`usize::MAX`: the static scene or nothing).
    pub fn trace_shapes(&self, shapes: &[Shape], owner: &mut [usize]) -> Vec<f64> {
        let mut r = self.background.clone();
        for (k, shape) in shapes.iter().enumerate() {
            let c = &shape.bound();
            let dx = c.c[0] - self.origin[0];
            let dy = c.c[1] - self.origin[1];
            let d = (dx * dx + dy * dy).sqrt();
            if d <= c.r {
                continue;
            }
            let mut bearing = dy.atan2(dx);
            if self.heading != 0.0 {
                bearing = wrap(bearing - self.heading);
            }
            let half = (c.r / d).asin();
            let lo = ((bearing - half - self.angle_min) / self.increment)
                .floor()
                .max(0.0) as usize;
            let hi = (((bearing + half - self.angle_min) / self.increment)
                .ceil()
                .max(0.0) as usize)
                .min(r.len() - 1);
            for (i, ri) in r.iter_mut().enumerate().take(hi + 1).skip(lo) {
                if let Some(t) = shape.ray(self.origin, self.dir(i)) {
                    if t < *ri {
                        *ri = t;
                        owner[i] = k;
                    }
                }
            }
        }
        r
    }

    /// One measured scan: noise, missing returns (+inf), nothing beyond the range limit.
    pub fn scan(&self, shins: &[Circle], rng: &mut ChaCha8Rng) -> Vec<f32> {
        let mut owner = vec![usize::MAX; self.background.len()];
        self.scan_owned(shins, rng, &mut owner)
    }

    /// [`Laser::scan`], also naming the shin each beam ends on (`usize::MAX`: the static
    /// scene or nothing).
    pub fn scan_owned(
        &self,
        shins: &[Circle],
        rng: &mut ChaCha8Rng,
        owner: &mut [usize],
    ) -> Vec<f32> {
        let normal = Normal::new(0.0, self.noise.max(1e-9)).expect("valid normal");
        self.trace_owned(shins, owner)
            .into_iter()
            .map(|t| {
                if !t.is_finite() || t > self.range_max || rng.gen_bool(self.dropout) {
                    f32::INFINITY
                } else {
                    (t + normal.sample(rng)).max(self.range_min) as f32
                }
            })
            .collect()
    }

    /// One measured scan of the `realistic` world: range-dependent noise, mixed pixels at
    /// depth edges and dropouts on dark targets, besides the [`Laser::scan`] effects.
    pub fn scan_realistic(
        &self,
        targets: &[Target],
        re: &Realism,
        rng: &mut ChaCha8Rng,
    ) -> Vec<f32> {
        let mut owner = vec![usize::MAX; self.background.len()];
        self.scan_realistic_owned(targets, re, rng, &mut owner)
    }

    /// [`Laser::scan_realistic`], also naming the target each beam ends on (`usize::MAX`: the
    /// static scene or nothing).
    pub fn scan_realistic_owned(
        &self,
        targets: &[Target],
        re: &Realism,
        rng: &mut ChaCha8Rng,
        owner: &mut [usize],
    ) -> Vec<f32> {
        let shapes: Vec<Shape> = targets.iter().map(|t| t.shape).collect();
        let truth = self.trace_shapes(&shapes, owner);
        let std = Normal::new(0.0, 1.0).expect("valid normal");
        let n = truth.len();
        let (rho, fresh) = (
            re.noise_beam_corr,
            (1.0 - re.noise_beam_corr.powi(2)).sqrt(),
        );
        let mut e = std.sample(rng);
        (0..n)
            .map(|i| {
                // unit-variance noise, correlated with the previous beam's
                e = rho * e + fresh * std.sample(rng);
                let t = truth[i];
                if !t.is_finite() || t > self.range_max || rng.gen_bool(self.dropout) {
                    return f32::INFINITY;
                }
                let dark = owner[i] != usize::MAX && targets[owner[i]].dark;
                let p_dark = (re.dark_dropout_0 + re.dark_dropout_per_m * t).min(0.9);
                if dark && rng.gen_bool(p_dark) {
                    return f32::INFINITY;
                }
                // the farther neighbour across an edge, when this beam is its near side
                let behind = [i.wrapping_sub(1), i + 1]
                    .into_iter()
                    .filter(|&j| j < n)
                    .map(|j| truth[j].min(self.range_max + 1.0))
                    .filter(|&f| f - t > re.edge_jump_m)
                    .fold(None, |m: Option<f64>, f| Some(m.map_or(f, |m| m.min(f))));
                let mut r = t;
                if let Some(far) = behind {
                    if rng.gen_bool(re.mixed_pixel) {
                        r = t + rng.gen::<f64>() * (far - t);
                    }
                }
                if r > self.range_max {
                    return f32::INFINITY;
                }
                let sd = self.noise + re.noise_per_m * r;
                (r + sd * e).max(self.range_min) as f32
            })
            .collect()
    }
}

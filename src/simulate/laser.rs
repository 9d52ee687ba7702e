//! The laser range finder at 20 cm: 270 degree scans every 80 ms, ray-cast against walls,
//! furniture legs and the participants' shins, with range noise, missing returns and the
//! occlusions that follow from the geometry (a near shin hides a far one).

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use super::config::SensorParams;
use super::world::{ray_circle, ray_segment, Circle, World, P2};

/// A laser with its static background precomputed.
#[derive(Debug, Clone)]
pub struct Laser {
    pub origin: P2,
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
        let half = 135f64.to_radians();
        let increment = p.laser_resolution_deg.to_radians();
        let n = (2.0 * half / increment).round() as usize + 1;
        let origin = [world.laser[0], world.laser[1]];
        let mut l = Self {
            origin,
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
        let a = self.angle_min + i as f64 * self.increment;
        [a.cos(), a.sin()]
    }

    /// Noise-free ranges with the given shins in the scene.
    pub fn trace(&self, shins: &[Circle]) -> Vec<f64> {
        let mut r = self.background.clone();
        for c in shins {
            let dx = c.c[0] - self.origin[0];
            let dy = c.c[1] - self.origin[1];
            let d = (dx * dx + dy * dy).sqrt();
            if d <= c.r {
                continue;
            }
            let bearing = dy.atan2(dx);
            let half = (c.r / d).asin();
            let lo = ((bearing - half - self.angle_min) / self.increment)
                .floor()
                .max(0.0) as usize;
            let hi = (((bearing + half - self.angle_min) / self.increment)
                .ceil()
                .max(0.0) as usize)
                .min(r.len() - 1);
            for (i, ri) in r.iter_mut().enumerate().take(hi + 1).skip(lo) {
                if let Some(t) = ray_circle(self.origin, self.dir(i), c) {
                    if t < *ri {
                        *ri = t;
                    }
                }
            }
        }
        r
    }

    /// One measured scan: noise, missing returns (+inf), nothing beyond the range limit.
    pub fn scan(&self, shins: &[Circle], rng: &mut ChaCha8Rng) -> Vec<f32> {
        let normal = Normal::new(0.0, self.noise.max(1e-9)).expect("valid normal");
        self.trace(shins)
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
}

//! Test bench of the laser tracker: ray-cast laser scans of walls, posts and walking people
//! (two shins each, with a stance/swing gait), with range noise and dropouts, and the truth
//! of every frame. Self-contained (std and rand only) so the benchmark can include it too.
#![allow(dead_code)]

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// A person following timed waypoints `(time_s, x, y)` in the world; equal consecutive
/// positions mean standing. Absent before the first and after the last waypoint.
#[derive(Debug, Clone)]
pub struct Walker {
    pub waypoints: Vec<(f64, f64, f64)>,
    /// Lateral separation of the shin axes (m).
    pub leg_space_m: f64,
    /// Step length (m).
    pub step_m: f64,
    pub shin_radius_m: f64,
    /// Foot (0 or 1) hidden from the laser during `[from_s, to_s)`.
    pub hidden: Vec<(usize, f64, f64)>,
}

impl Walker {
    pub fn new(waypoints: Vec<(f64, f64, f64)>) -> Self {
        Self {
            waypoints,
            leg_space_m: 0.25,
            step_m: 0.6,
            shin_radius_m: 0.055,
            hidden: Vec::new(),
        }
    }

    /// Body position, velocity, heading and distance walked at `t`; `None` when absent.
    fn body(&self, t: f64) -> Option<([f64; 2], [f64; 2], f64, f64)> {
        let w = &self.waypoints;
        if w.is_empty() || t < w[0].0 || t > w[w.len() - 1].0 {
            return None;
        }
        let mut walked = 0.0;
        let mut heading = 0.0;
        for k in 0..w.len() - 1 {
            let (a, b) = (w[k], w[k + 1]);
            let len = ((b.1 - a.1).powi(2) + (b.2 - a.2).powi(2)).sqrt();
            if len > 1e-9 {
                heading = (b.2 - a.2).atan2(b.1 - a.1);
            }
            if t <= b.0 {
                let f = if b.0 > a.0 {
                    (t - a.0) / (b.0 - a.0)
                } else {
                    0.0
                };
                let v = if b.0 > a.0 {
                    [(b.1 - a.1) / (b.0 - a.0), (b.2 - a.2) / (b.0 - a.0)]
                } else {
                    [0.0, 0.0]
                };
                return Some((
                    [a.1 + f * (b.1 - a.1), a.2 + f * (b.2 - a.2)],
                    v,
                    heading,
                    walked + f * len,
                ));
            }
            walked += len;
        }
        let l = w[w.len() - 1];
        Some(([l.1, l.2], [0.0, 0.0], heading, walked))
    }

    /// Shin axes at `t`: each foot stands still for 60 % of a stride and swings forward
    /// (smoothly) for 40 %, the two feet half a stride apart; their mean follows the body.
    pub fn feet(&self, t: f64) -> Option<[[f64; 2]; 2]> {
        let (c, _, h, d) = self.body(t)?;
        let stride = 2.0 * self.step_m;
        let (u, n) = ([h.cos(), h.sin()], [-h.sin(), h.cos()]);
        let mut out = [[0.0; 2]; 2];
        for (k, o) in out.iter_mut().enumerate() {
            let dk = d + k as f64 * self.step_m;
            let cyc = (dk / stride).rem_euclid(1.0);
            let s = ((cyc - 0.6) / 0.4).clamp(0.0, 1.0);
            let g = s * s * (3.0 - 2.0 * s);
            // Foot's along-track coordinate relative to the body (mean zero over a stride).
            let along = (dk / stride).floor() * stride + g * stride - dk + 0.3 * stride;
            let side = if k == 0 { 0.5 } else { -0.5 } * self.leg_space_m;
            *o = [
                c[0] + along * u[0] + side * n[0],
                c[1] + along * u[1] + side * n[1],
            ];
        }
        Some(out)
    }
}

/// The room, the people and the laser.
#[derive(Debug, Clone)]
pub struct Scene {
    pub walls: Vec<([f64; 2], [f64; 2])>,
    /// Static cylinders (table legs): centre, radius.
    pub posts: Vec<([f64; 2], f64)>,
    pub walkers: Vec<Walker>,
    pub noise_m: f64,
    pub dropout: f64,
    /// Dropouts are reported as "no return" (+inf, as many drivers do) instead of NaN.
    pub dropout_open: bool,
    pub beams: usize,
    pub angle_min: f64,
    pub angle_increment: f64,
    pub range_max: f64,
    pub period_s: f64,
    /// Robot motion from the world origin: velocity (world axes, m/s) and yaw rate (rad/s).
    pub robot_motion: Option<([f64; 2], f64)>,
    /// Laser pose on the robot: x, y, yaw.
    pub mount: (f64, f64, f64),
}

/// One rendered scan with its truth.
#[derive(Debug, Clone)]
pub struct Frame {
    pub time_nanos: i64,
    pub ranges: Vec<f32>,
    /// Robot pose in the world: x, y, yaw.
    pub robot: (f64, f64, f64),
    pub truth: Vec<Truth>,
}

/// A person present in a frame, in the robot frame.
#[derive(Debug, Clone)]
pub struct Truth {
    pub walker: usize,
    /// Midpoint of the shin axes.
    pub pos: [f64; 2],
    /// Body speed (world speed in robot axes).
    pub vel: [f64; 2],
}

impl Scene {
    /// A 9 m × 12 m room around a Hokuyo-like laser (1081 beams over 270°, 12.5 Hz).
    pub fn room(walkers: Vec<Walker>) -> Self {
        let (x0, x1, y0, y1) = (-2.5, 6.5, -6.0, 6.0);
        Self {
            walls: vec![
                ([x0, y0], [x1, y0]),
                ([x1, y0], [x1, y1]),
                ([x1, y1], [x0, y1]),
                ([x0, y1], [x0, y0]),
                ([4.0, 2.5], [5.5, 2.5]),
            ],
            posts: vec![
                ([3.0, -2.5], 0.03),
                ([3.6, -2.5], 0.03),
                ([3.0, -3.1], 0.03),
            ],
            walkers,
            noise_m: 0.01,
            dropout: 0.005,
            dropout_open: false,
            beams: 1081,
            angle_min: -135f64.to_radians(),
            angle_increment: 0.25f64.to_radians(),
            range_max: 30.0,
            period_s: 0.08,
            robot_motion: None,
            mount: (0.0, 0.0, 0.0),
        }
    }

    fn robot_pose(&self, t: f64) -> (f64, f64, f64) {
        match self.robot_motion {
            None => (0.0, 0.0, 0.0),
            Some((v, w)) => (v[0] * t, v[1] * t, w * t),
        }
    }

    /// `frames` scans from time 0, deterministic given `seed`.
    pub fn render(&self, frames: usize, seed: u64) -> Vec<Frame> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let noise = Normal::new(0.0, self.noise_m.max(1e-12)).expect("finite sigma");
        (0..frames)
            .map(|k| {
                let t = k as f64 * self.period_s;
                let robot = self.robot_pose(t);
                let (rs, rc) = robot.2.sin_cos();
                let lx = robot.0 + rc * self.mount.0 - rs * self.mount.1;
                let ly = robot.1 + rs * self.mount.0 + rc * self.mount.1;
                let lyaw = robot.2 + self.mount.2;
                let mut circles: Vec<([f64; 2], f64)> = self.posts.clone();
                let mut truth = Vec::new();
                for (wi, w) in self.walkers.iter().enumerate() {
                    let Some(f) = w.feet(t) else { continue };
                    for (fi, foot) in f.iter().enumerate() {
                        if !w.hidden.iter().any(|&(h, a, b)| h == fi && t >= a && t < b) {
                            circles.push((*foot, w.shin_radius_m));
                        }
                    }
                    let (_, v, _, _) = w.body(t).expect("present");
                    let mid = [
                        (f[0][0] + f[1][0]) / 2.0 - robot.0,
                        (f[0][1] + f[1][1]) / 2.0 - robot.1,
                    ];
                    truth.push(Truth {
                        walker: wi,
                        pos: [rc * mid[0] + rs * mid[1], -rs * mid[0] + rc * mid[1]],
                        vel: [rc * v[0] + rs * v[1], -rs * v[0] + rc * v[1]],
                    });
                }
                let ranges = (0..self.beams)
                    .map(|i| {
                        if rng.gen::<f64>() < self.dropout {
                            return if self.dropout_open {
                                f32::INFINITY
                            } else {
                                f32::NAN
                            };
                        }
                        let a = lyaw + self.angle_min + i as f64 * self.angle_increment;
                        let d = [a.cos(), a.sin()];
                        let mut best = f64::INFINITY;
                        for (c, r) in &circles {
                            let o = [c[0] - lx, c[1] - ly];
                            let b = d[0] * o[0] + d[1] * o[1];
                            let disc = b * b - (o[0] * o[0] + o[1] * o[1] - r * r);
                            if disc >= 0.0 && b - disc.sqrt() > 0.0 {
                                best = best.min(b - disc.sqrt());
                            }
                        }
                        for (p, q) in &self.walls {
                            // Ray (l + s d) against segment p + u (q - p).
                            let e = [q[0] - p[0], q[1] - p[1]];
                            let den = d[0] * e[1] - d[1] * e[0];
                            if den.abs() < 1e-12 {
                                continue;
                            }
                            let w0 = [p[0] - lx, p[1] - ly];
                            let s = (w0[0] * e[1] - w0[1] * e[0]) / den;
                            let u = (w0[0] * d[1] - w0[1] * d[0]) / den;
                            if s > 0.0 && (0.0..=1.0).contains(&u) {
                                best = best.min(s);
                            }
                        }
                        if best >= self.range_max {
                            f32::INFINITY
                        } else {
                            (best + noise.sample(&mut rng)) as f32
                        }
                    })
                    .collect();
                Frame {
                    time_nanos: (t * 1e9).round() as i64 + 1_000_000_000,
                    ranges,
                    robot,
                    truth,
                }
            })
            .collect()
    }
}

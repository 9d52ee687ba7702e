//! A robot that drives (`[drive]`, off by default): the base follows a closed route of
//! waypoints through the room, turning in place at each one and driving straight between
//! them with bounded speed, acceleration and turn rate, and waits while someone stands in
//! its way. It is home (the origin, facing +x) whenever a participant approaches, plays or
//! leaves the game, so the interactions happen where they always did.
//!
//! The true path is sampled every [`STEP_NANOS`]; the wheel odometry integrates its
//! increments with a per-session systematic error (wheel-diameter and wheelbase
//! calibration, the dominant odometry errors of Borenstein & Feng 1996) and random noise
//! that grows with the motion (the odometry motion model of Thrun, Burgard & Fox 2005,
//! *Probabilistic Robotics*, 5.4). Every number is in `corpus-schema/simulation.md`.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};

use super::motion::state;
use super::plan::{SessionPlan, SEC};
use super::world::{wrap, World, P2};
use crate::config::ParamError;

/// Time step of the true path and rate of the odometry (25 Hz), nanoseconds.
pub const STEP_NANOS: i64 = 40_000_000;
const STEP_S: f64 = STEP_NANOS as f64 / 1e9;

/// `[drive]`: the driving robot. Every default is in `corpus-schema/simulation.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DriveParams {
    /// Drive at all. Default false (the robot stays at the origin).
    pub enabled: bool,
    /// The route, room coordinates (m), driven in order from home and back to it. Default:
    /// a patrol of the living room and the kitchen arm ([`DEFAULT_ROUTE`]).
    pub route: Vec<P2>,
    /// Cruise speed, m/s. Default 0.4.
    pub speed_mps: f64,
    /// Linear acceleration and deceleration, m/s². Default 0.5.
    pub accel_mps2: f64,
    /// Largest turn rate, rad/s. Default 0.5.
    pub turn_rate_radps: f64,
    /// Angular acceleration, rad/s². Default 1.0.
    pub turn_accel_radps2: f64,
    /// Seconds at home between two rounds. Default 8.
    pub home_pause_s: f64,
    /// The robot stops while a person's shin midpoint is nearer than this (m) and within
    /// `stop_field_deg` of its heading. Defaults 0.9 m and 50°.
    pub stop_distance_m: f64,
    pub stop_field_deg: f64,
    /// Home before an approach and after a game's way out, seconds. Defaults 4 and 2.
    pub home_before_s: f64,
    pub home_after_s: f64,
    /// Odometry: systematic scale error of distance and of rotation, the largest magnitude
    /// of a per-session uniform draw. Defaults 0.01 and 0.015.
    pub odom_scale_error: f64,
    pub odom_turn_error: f64,
    /// Odometry random noise (standard deviation per 40 ms step): rotation per radian
    /// turned and per metre driven, distance per metre driven. Defaults 0.02, 0.01, 0.02.
    pub odom_rot_per_rad: f64,
    pub odom_rot_per_m: f64,
    pub odom_trans_per_m: f64,
}

/// The default route (room coordinates, m): out along the front of the robot, east through
/// the living room between the table and the wall, round the sofa end and back, north past
/// the table into the kitchen arm, and home past the empty space. At least 0.5 m from every
/// wall, piece of furniture and chair leg (`drive` tests).
pub const DEFAULT_ROUTE: [P2; 11] = [
    [2.3, 0.2],
    [2.6, -0.7],
    [5.8, -0.7],
    [6.1, 0.5],
    [5.8, -0.7],
    [2.6, -0.7],
    [2.4, 1.3],
    [0.4, 2.0],
    [0.3, 4.0],
    [-0.2, 2.6],
    [-0.2, 1.0],
];

impl Default for DriveParams {
    fn default() -> Self {
        Self {
            enabled: false,
            route: DEFAULT_ROUTE.to_vec(),
            speed_mps: 0.4,
            accel_mps2: 0.5,
            turn_rate_radps: 0.5,
            turn_accel_radps2: 1.0,
            home_pause_s: 8.0,
            stop_distance_m: 0.9,
            stop_field_deg: 50.0,
            home_before_s: 4.0,
            home_after_s: 2.0,
            odom_scale_error: 0.01,
            odom_turn_error: 0.015,
            odom_rot_per_rad: 0.02,
            odom_rot_per_m: 0.01,
            odom_trans_per_m: 0.02,
        }
    }
}

impl DriveParams {
    /// Names the first bad value.
    pub fn check(&self) -> Result<(), ParamError> {
        let pos = |name: &str, v: f64, hi: f64| {
            if v > 0.0 && v <= hi {
                Ok(())
            } else {
                Err(ParamError::new(name, v, format!("must be in (0, {hi}]")))
            }
        };
        pos("drive.speed_mps", self.speed_mps, 2.0)?;
        pos("drive.accel_mps2", self.accel_mps2, 5.0)?;
        pos("drive.turn_rate_radps", self.turn_rate_radps, 3.0)?;
        pos("drive.turn_accel_radps2", self.turn_accel_radps2, 10.0)?;
        pos("drive.stop_distance_m", self.stop_distance_m, 3.0)?;
        pos("drive.stop_field_deg", self.stop_field_deg, 180.0)?;
        for (name, v) in [
            ("drive.home_pause_s", self.home_pause_s),
            ("drive.home_before_s", self.home_before_s),
            ("drive.home_after_s", self.home_after_s),
        ] {
            if !(0.0..=600.0).contains(&v) {
                return Err(ParamError::new(name, v, "is outside 0..600"));
            }
        }
        for (name, v) in [
            ("drive.odom_scale_error", self.odom_scale_error),
            ("drive.odom_turn_error", self.odom_turn_error),
            ("drive.odom_rot_per_rad", self.odom_rot_per_rad),
            ("drive.odom_rot_per_m", self.odom_rot_per_m),
            ("drive.odom_trans_per_m", self.odom_trans_per_m),
        ] {
            if !(0.0..=0.5).contains(&v) {
                return Err(ParamError::new(name, v, "is outside 0..0.5"));
            }
        }
        if self.enabled {
            if self.route.is_empty() {
                return Err(ParamError::new("drive.route", "[]", "needs a waypoint"));
            }
            if let Some(p) = self.route.iter().find(|p| !World::in_room(**p)) {
                return Err(ParamError::new(
                    "drive.route",
                    format!("{p:?}"),
                    "is outside the room",
                ));
            }
        }
        Ok(())
    }
}

/// A planar pose (x, y, yaw) in room coordinates.
pub type Pose = [f64; 3];

/// The robot base's true path over a session, one pose per [`STEP_NANOS`].
#[derive(Debug, Clone, PartialEq)]
pub struct RobotPath {
    pub poses: Vec<Pose>,
}

/// Where the driving is: turning toward waypoint `k`, or driving to it.
#[derive(Clone, Copy)]
enum Phase {
    Turn(usize),
    Drive(usize),
}

/// The state of the base while a round is planned.
#[derive(Clone, Copy)]
struct Base {
    pose: Pose,
    v: f64,
    w: f64,
}

impl RobotPath {
    /// The path of session `plan`: rounds of the route from home whenever one fits between
    /// the interaction episodes, at home otherwise.
    pub fn plan(p: &DriveParams, world: &World, plan: &SessionPlan) -> Self {
        let n = (plan.duration_nanos() / STEP_NANOS + 2) as usize;
        // Times the robot must be at home, step indices [from, to).
        let windows: Vec<(usize, usize)> = plan
            .episodes
            .iter()
            .map(|e| {
                let a = e.decide - (p.home_before_s * SEC as f64) as i64;
                let b = e.leave_end + (p.home_after_s * SEC as f64) as i64;
                (
                    (a.max(0) / STEP_NANOS) as usize,
                    (b.max(0) / STEP_NANOS) as usize + 1,
                )
            })
            .collect();
        let pause = (p.home_pause_s * SEC as f64 / STEP_NANOS as f64).round() as usize;
        let home: Pose = [0.0, 0.0, 0.0];
        let mut poses: Vec<Pose> = Vec::with_capacity(n);
        // A short wait at home before the first round, then rounds that fit.
        let mut k = pause.min(n);
        poses.resize(k, home);
        while k < n {
            if let Some(&(_, to)) = windows.iter().find(|w| w.0 <= k && k < w.1) {
                let to = to.min(n);
                poses.resize(to, home);
                k = to;
                continue;
            }
            let round = drive_round(p, world, plan, k);
            let end = k + round.len();
            if windows.iter().any(|w| w.0 < end && w.1 > k) {
                // does not fit before the next episode: wait until it is over
                let next = windows
                    .iter()
                    .filter(|w| w.1 > k)
                    .map(|w| w.1)
                    .min()
                    .unwrap_or(n)
                    .min(n);
                poses.resize(next, home);
                k = next;
                continue;
            }
            poses.extend(round);
            let rest = (end + pause).min(n);
            poses.resize(rest, home);
            k = rest;
        }
        poses.truncate(n);
        Self { poses }
    }

    /// The true pose at session time `t` (linear between steps, shortest-arc yaw).
    pub fn at(&self, t: i64) -> Pose {
        let t = t.max(0);
        let i = (t / STEP_NANOS) as usize;
        let last = self.poses.len() - 1;
        if i >= last {
            return self.poses[last];
        }
        let (a, b) = (self.poses[i], self.poses[i + 1]);
        let w = (t - i as i64 * STEP_NANOS) as f64 / STEP_NANOS as f64;
        if w == 0.0 {
            return a;
        }
        [
            a[0] + w * (b[0] - a[0]),
            a[1] + w * (b[1] - a[1]),
            wrap(a[2] + w * wrap(b[2] - a[2])),
        ]
    }

    /// Whether the robot is away from home or moving at any time.
    pub fn moves(&self) -> bool {
        self.poses.iter().any(|q| q != &[0.0, 0.0, 0.0])
    }
}

/// One round of the route starting at home at step `k0`, one pose per step, ending at home
/// facing +x (the last pose is home).
fn drive_round(p: &DriveParams, world: &World, plan: &SessionPlan, k0: usize) -> Vec<Pose> {
    let mut pts: Vec<P2> = p.route.clone();
    pts.push([0.0, 0.0]);
    let mut b = Base {
        pose: [0.0, 0.0, 0.0],
        v: 0.0,
        w: 0.0,
    };
    let mut out = Vec::new();
    let mut phase = Phase::Turn(0);
    let field = p.stop_field_deg.to_radians();
    // an upper bound on a round, in steps, in case someone blocks the way for long
    let cap = 20 * 60 * SEC / STEP_NANOS;
    for step in 0..cap {
        let t = (k0 as i64 + step) * STEP_NANOS;
        match phase {
            Phase::Turn(i) => {
                let goal = if i < pts.len() {
                    let q = pts[i];
                    (q[1] - b.pose[1]).atan2(q[0] - b.pose[0])
                } else {
                    0.0
                };
                let e = wrap(goal - b.pose[2]);
                if e.abs() < 2e-3 && b.w.abs() < 0.05 {
                    b.pose[2] = wrap(goal);
                    b.w = 0.0;
                    if i >= pts.len() {
                        break;
                    }
                    phase = Phase::Drive(i);
                } else {
                    let want = e.signum()
                        * p.turn_rate_radps
                            .min((2.0 * p.turn_accel_radps2 * e.abs()).sqrt());
                    let dw = p.turn_accel_radps2 * STEP_S;
                    b.w += (want - b.w).clamp(-dw, dw);
                    let turn = b.w * STEP_S;
                    b.pose[2] = wrap(
                        b.pose[2]
                            + if turn.abs() > e.abs() && turn.signum() == e.signum() {
                                e
                            } else {
                                turn
                            },
                    );
                }
            }
            Phase::Drive(i) => {
                let q = pts[i];
                let (dx, dy) = (q[0] - b.pose[0], q[1] - b.pose[1]);
                let d = dx.hypot(dy);
                if d < 5e-3 {
                    b.pose[0] = q[0];
                    b.pose[1] = q[1];
                    b.v = 0.0;
                    phase = Phase::Turn(i + 1);
                } else {
                    let blocked = plan.people.iter().any(|pp| {
                        state(pp, world, t).is_some_and(|s| {
                            let (ox, oy) = (s.pos[0] - b.pose[0], s.pos[1] - b.pose[1]);
                            ox.hypot(oy) < p.stop_distance_m
                                && wrap(oy.atan2(ox) - b.pose[2]).abs() < field
                        })
                    });
                    let want = if blocked {
                        0.0
                    } else {
                        p.speed_mps.min((2.0 * p.accel_mps2 * d).sqrt())
                    };
                    let dv = p.accel_mps2 * STEP_S;
                    b.v += (want - b.v).clamp(-dv, dv);
                    let s = (b.v * STEP_S).min(d);
                    // keep the heading on the waypoint (corrects the last rounding)
                    if d > 0.05 {
                        b.pose[2] = dy.atan2(dx);
                    }
                    b.pose[0] += s * dx / d;
                    b.pose[1] += s * dy / d;
                }
            }
        }
        out.push(b.pose);
    }
    out
}

/// One odometry reading: the time (session nanoseconds), the pose in the odometry frame
/// (the robot's pose at the session start is its origin) and the twist (forward m/s, yaw
/// rad/s) over the last step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OdomReading {
    pub t: i64,
    pub pose: Pose,
    pub forward_mps: f64,
    pub yaw_rate_radps: f64,
}

/// The wheel odometry of `path`, one reading per step, with a per-session systematic
/// error and per-step noise proportional to the motion (none while the robot stands).
pub fn odometry(p: &DriveParams, path: &RobotPath, rng: &mut ChaCha8Rng) -> Vec<OdomReading> {
    let scale = 1.0 + p.odom_scale_error * (2.0 * rng.gen::<f64>() - 1.0);
    let turn_scale = 1.0 + p.odom_turn_error * (2.0 * rng.gen::<f64>() - 1.0);
    let std = Normal::new(0.0, 1.0).expect("valid normal");
    let mut o: Pose = path.poses[0];
    let mut out = Vec::with_capacity(path.poses.len());
    out.push(OdomReading {
        t: 0,
        pose: o,
        forward_mps: 0.0,
        yaw_rate_radps: 0.0,
    });
    for (k, w) in path.poses.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let (c, s) = (a[2].cos(), a[2].sin());
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        // the step in the robot frame at its start
        let fwd = c * dx + s * dy;
        let side = -s * dx + c * dy;
        let ds = fwd.signum() * fwd.hypot(side);
        let dth = wrap(b[2] - a[2]);
        let (mut ms, mut mth) = (0.0, 0.0);
        if ds != 0.0 || dth != 0.0 {
            let sd_s = p.odom_trans_per_m * ds.abs();
            let sd_th = p.odom_rot_per_rad * dth.abs() + p.odom_rot_per_m * ds.abs();
            ms = ds * scale + sd_s * std.sample(rng);
            mth = dth * turn_scale + sd_th * std.sample(rng);
        }
        let mid = o[2] + mth / 2.0;
        o = [
            o[0] + ms * mid.cos(),
            o[1] + ms * mid.sin(),
            wrap(o[2] + mth),
        ];
        out.push(OdomReading {
            t: (k as i64 + 1) * STEP_NANOS,
            pose: o,
            forward_mps: ms / STEP_S,
            yaw_rate_radps: mth / STEP_S,
        });
    }
    out
}

/// A room point in the robot frame of pose `r`.
pub fn to_robot(r: &Pose, p: P2) -> P2 {
    let (c, s) = (r[2].cos(), r[2].sin());
    let (dx, dy) = (p[0] - r[0], p[1] - r[1]);
    [c * dx + s * dy, -s * dx + c * dy]
}

/// A room vector (a velocity) in the robot axes of pose `r`.
pub fn vec_to_robot(r: &Pose, v: P2) -> P2 {
    let (c, s) = (r[2].cos(), r[2].sin());
    [c * v[0] + s * v[1], -s * v[0] + c * v[1]]
}

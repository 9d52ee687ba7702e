//! Where every body part of a participant is at a given time: the shin-level legs that
//! swing while walking, the yaw of stance, hips, torso, shoulders and head, the head's pitch
//! (from what the person looks at, [`super::gaze`]), sitting or not, and the 20 Kinect
//! joints of that pose (in the robot frame, noise-free; the pitch moves no joint).

use std::f64::consts::PI;

use super::behaviour::{GLANCE_FIELD_RAD, GLANCE_RANGE_M};
use super::gaze::{head_pitch, PitchCtx};
use super::plan::{Activity, Attention, PersonPlan, Segment, SEC};
use super::world::{wrap, World, P2};
use crate::recording::msgs::{joint, KINECT_JOINTS};

/// The true pose of one person at one time (robot frame).
#[derive(Debug, Clone, PartialEq)]
pub struct BodyState {
    /// Midpoint between the two shins at laser height.
    pub pos: P2,
    /// Left and right shin centres.
    pub legs: [P2; 2],
    /// Facing yaw of stance, hip, torso, shoulders, head.
    pub yaw: [f64; 5],
    /// Head pitch, radians: 0 level, positive looking up ([`super::gaze`]).
    pub pitch: f64,
    pub sitting: bool,
    /// Floor point under the hips.
    pub seat: P2,
    pub att: Attention,
}

pub const STANCE: usize = 0;
pub const HIP: usize = 1;
pub const TORSO: usize = 2;
pub const SHOULDER: usize = 3;
pub const HEAD: usize = 4;

fn left(yaw: f64) -> P2 {
    [-yaw.sin(), yaw.cos()]
}
fn fwd(yaw: f64) -> P2 {
    [yaw.cos(), yaw.sin()]
}
fn add(p: P2, v: P2, k: f64) -> P2 {
    [p[0] + k * v[0], p[1] + k * v[1]]
}

/// Largest acceleration of a pedestrian starting or stopping, m/s². Gait initiation reaches
/// the steady speed within two or three steps (about a second), so about 1 m/s²; a walker
/// who stops or starts instantly would be infinitely fast to accelerate.
pub const WALK_ACCEL_MPS2: f64 = 1.0;
/// Largest change of direction between two walks that a walker takes without slowing, rad.
const STRAIGHT_ON_RAD: f64 = 0.35;
/// Corners of a path are rounded over this arc length either side, m: a walker turns over
/// about one step rather than at a point.
const CORNER_ROUNDING_M: f64 = 0.3;

/// Peak speed of a walk of `len` m at cruise `speed` from and to a standstill (lower than
/// `speed` when the walk is too short to reach it).
fn peak_speed(len: f64, speed: f64) -> f64 {
    speed.min((len * WALK_ACCEL_MPS2).sqrt())
}

/// Duration, s, of a walk of `len` m at cruise `speed`, from and to a standstill.
pub fn walk_duration(len: f64, speed: f64) -> f64 {
    let v = peak_speed(len, speed);
    if v <= 0.0 {
        0.0
    } else {
        len / v + v / WALK_ACCEL_MPS2
    }
}

/// Time, s, at which that walk has covered `c` m.
pub fn walk_time_at(c: f64, len: f64, speed: f64) -> f64 {
    let a = WALK_ACCEL_MPS2;
    let v = peak_speed(len, speed);
    if v <= 0.0 {
        return 0.0;
    }
    let ramp = v * v / (2.0 * a);
    let c = c.clamp(0.0, len);
    if c < ramp {
        (2.0 * c / a).sqrt()
    } else if c <= len - ramp {
        v / a + (c - ramp) / v
    } else {
        walk_duration(len, speed) - (2.0 * (len - c) / a).sqrt()
    }
}

/// Arc length walked `tau` s into a walk of `len` m lasting `dur` s: speeding up from a
/// standstill when `ramp_in`, slowing to a stop when `ramp_out` (at [`WALK_ACCEL_MPS2`]),
/// cruising in between, and ending at `dur`.
fn walked(tau: f64, dur: f64, len: f64, ramp_in: bool, ramp_out: bool) -> f64 {
    if dur <= 0.0 || len <= 0.0 {
        return len.max(0.0);
    }
    let a = WALK_ACCEL_MPS2;
    let tau = tau.clamp(0.0, dur);
    let ramps = ramp_in as u8 + ramp_out as u8;
    // cruise speed v and ramp time r that cover len in dur
    let (v, r) = match ramps {
        0 => (len / dur, 0.0),
        n => {
            let k = if n == 2 { 4.0 } else { 2.0 };
            let disc = (a * dur).powi(2) - k * a * len;
            if disc >= 0.0 {
                let v = if n == 2 {
                    (a * dur - disc.sqrt()) / 2.0
                } else {
                    a * dur - disc.sqrt()
                };
                (v, v / a)
            } else {
                // too short a time for the acceleration: speed up (and down) throughout
                let r = if n == 2 { dur / 2.0 } else { dur };
                (2.0 * len / dur, r)
            }
        }
    };
    let (ri, ro) = (
        if ramp_in { r } else { 0.0 },
        if ramp_out { r } else { 0.0 },
    );
    if ri > 0.0 && tau < ri {
        0.5 * v * tau * tau / ri
    } else if ro > 0.0 && tau > dur - ro {
        len - 0.5 * v * (dur - tau).powi(2) / ro
    } else {
        v * (tau - ri / 2.0)
    }
}

fn raw(p: &PersonPlan, world: &World, seg: &Segment, t: i64, ramps: (bool, bool)) -> BodyState {
    let tr = &p.traits;
    let ts = t as f64 / SEC as f64;
    let ph0 = tr.stature_m * 37.0; // a per-person phase for idle motions
    let to_robot = |q: P2| (-q[1]).atan2(-q[0]);
    match &seg.act {
        Activity::Walk { path, cum, speed } => {
            let len = *cum.last().unwrap_or(&0.0);
            let dur = (seg.t1 - seg.t0) as f64 / SEC as f64;
            let _ = speed; // the planned duration already holds the speed
            let s = walked((t - seg.t0) as f64 / SEC as f64, dur, len, ramps.0, ramps.1);
            let at = |s: f64| -> P2 {
                let s = s.clamp(0.0, len);
                let i = cum
                    .partition_point(|&c| c <= s)
                    .saturating_sub(1)
                    .min(path.len().saturating_sub(2));
                if path.len() < 2 {
                    return path[0];
                }
                let seg_len = (cum[i + 1] - cum[i]).max(1e-9);
                let u = ((s - cum[i]) / seg_len).clamp(0.0, 1.0);
                [
                    path[i][0] + u * (path[i + 1][0] - path[i][0]),
                    path[i][1] + u * (path[i + 1][1] - path[i][1]),
                ]
            };
            // rounded corners: the mean of the path over a window that shrinks to nothing at
            // the walk's ends, so that it still starts and ends where planned
            let w = CORNER_ROUNDING_M.min(s).min(len - s).max(0.0);
            let pos = if w > 1e-6 {
                let k = 8;
                let mut acc = [0.0, 0.0];
                for j in -k..=k {
                    let q = at(s + w * j as f64 / k as f64);
                    acc[0] += q[0];
                    acc[1] += q[1];
                }
                [acc[0] / (2 * k + 1) as f64, acc[1] / (2 * k + 1) as f64]
            } else {
                at(s)
            };
            let (a, b) = (at(s - 0.35), at(s + 0.35));
            let h = (b[1] - a[1]).atan2(b[0] - a[0]);
            let n_steps = (len / tr.step_m).round().max(1.0);
            let phase = PI * s * n_steps / len.max(1e-9);
            let off = 0.4 * (len / n_steps) * phase.sin();
            let l = left(h);
            let f = fwd(h);
            let legs = [
                add(add(pos, l, tr.leg_gap_m / 2.0), f, off),
                add(add(pos, l, -tr.leg_gap_m / 2.0), f, -off),
            ];
            let mut yaw = [
                h,
                h + 0.06 * phase.sin(),
                h + 0.03 * phase.sin(),
                h - 0.07 * phase.sin(),
                h + 0.25 * (0.8 * ts + ph0).sin(),
            ];
            let mut glanced = 0.0;
            if seg.att == Attention::Glance {
                let (y, w) = glance(pos, h, yaw[HEAD]);
                yaw[HEAD] = y;
                glanced = w;
            }
            if seg.att == Attention::Robot {
                let d = wrap(to_robot(pos) - h).clamp(-1.0, 1.0);
                yaw[TORSO] += 0.3 * d;
                yaw[SHOULDER] += 0.6 * d;
                yaw[HEAD] = h + wrap(to_robot(pos) - h).clamp(-1.3, 1.3);
            }
            let b = BodyState {
                pos,
                legs,
                yaw,
                pitch: 0.0,
                sitting: false,
                seat: pos,
                att: seg.att,
            };
            let c = PitchCtx {
                ts,
                ph0,
                gait: Some(phase),
                glance: glanced,
            };
            with_pitch(b, tr.stature_m, world, &c)
        }
        Activity::Stand { pos, yaw } => {
            let y = *yaw;
            let sway = 0.03 * (0.5 * ts + ph0).sin();
            let head = match seg.att {
                Attention::Play | Attention::Watch => y + 0.08 * (0.7 * ts + ph0).sin(),
                Attention::Sink => y + 0.1 * (0.4 * ts + ph0).sin(),
                _ => y + 0.35 * (0.6 * ts + ph0).sin(),
            };
            let l = left(y);
            let legs = [
                add(*pos, l, tr.leg_gap_m / 2.0),
                add(*pos, l, -tr.leg_gap_m / 2.0),
            ];
            let b = BodyState {
                pos: *pos,
                legs,
                yaw: [y, y + sway, y + sway, y + 1.5 * sway, head],
                pitch: 0.0,
                sitting: false,
                seat: *pos,
                att: seg.att,
            };
            with_pitch(b, tr.stature_m, world, &still(ts, ph0))
        }
        Activity::Sit { chair } => {
            let c = world.chairs[*chair];
            let y = c.yaw;
            let l = left(y);
            let legs = [add(c.feet, l, 0.1), add(c.feet, l, -0.1)];
            let torso = y + 0.1 * (0.2 * ts + ph0).sin();
            let head = y + 0.25 * (0.3 * ts + ph0).sin();
            let b = BodyState {
                pos: c.feet,
                legs,
                yaw: [y, y, torso, torso, head],
                pitch: 0.0,
                sitting: true,
                seat: c.seat,
                att: seg.att,
            };
            with_pitch(b, tr.stature_m, world, &still(ts, ph0))
        }
    }
}

/// The pitch context of a body that does not walk.
fn still(ts: f64, ph0: f64) -> PitchCtx {
    PitchCtx {
        ts,
        ph0,
        gait: None,
        glance: 0.0,
    }
}

/// `b` with its head pitch set.
fn with_pitch(mut b: BodyState, stature: f64, world: &World, c: &PitchCtx) -> BodyState {
    b.pitch = head_pitch(&b, stature, world, c);
    b
}

/// Head yaw of a walker at `pos` heading `h` who glances at the robot: turned toward it
/// (at most 75° from the heading) when it is within [`GLANCE_RANGE_M`] and
/// [`GLANCE_FIELD_RAD`] of the heading, `idle` otherwise, with a turn spread over the
/// last 0.6 m and 0.4 rad of that zone (about half a second at walking speed); and how far
/// the head has turned (0-1).
fn glance(pos: P2, h: f64, idle: f64) -> (f64, f64) {
    let to = (-pos[1]).atan2(-pos[0]);
    let rel = wrap(to - h);
    let d = (pos[0] * pos[0] + pos[1] * pos[1]).sqrt();
    let w = ((GLANCE_RANGE_M - d) / 0.6).clamp(0.0, 1.0)
        * ((GLANCE_FIELD_RAD - rel.abs()) / 0.4).clamp(0.0, 1.0);
    let w = w * w * (3.0 - 2.0 * w);
    (lerp_angle(idle, h + rel.clamp(-1.3, 1.3), w), w)
}

fn lerp_angle(a: f64, b: f64, w: f64) -> f64 {
    wrap(a + w * wrap(b - a))
}

/// The pose of `p` at session time `t`, or `None` when they are not in the world (outside).
pub fn state(p: &PersonPlan, world: &World, t: i64) -> Option<BodyState> {
    let i = p.segments.partition_point(|s| s.t0 <= t).checked_sub(1)?;
    let seg = &p.segments[i];
    if t >= seg.t1 {
        return None;
    }
    // a walk flows on into the next one without slowing only when the two go on nearly
    // straight; a sharper turn, or any other activity, means slowing down to a stop
    let flows = |a: usize, b: usize| {
        let (sa, sb) = (&p.segments[a], &p.segments[b]);
        match (&sa.act, &sb.act) {
            (Activity::Walk { path: pa, .. }, Activity::Walk { path: pb, .. })
                if sa.t1 == sb.t0 && pa.len() >= 2 && pb.len() >= 2 =>
            {
                let (u, v) = (pa[pa.len() - 1], pa[pa.len() - 2]);
                let da = (u[1] - v[1]).atan2(u[0] - v[0]);
                let db = (pb[1][1] - pb[0][1]).atan2(pb[1][0] - pb[0][0]);
                wrap(db - da).abs() < STRAIGHT_ON_RAD
            }
            _ => false,
        }
    };
    let ramp_in = !(i > 0 && flows(i - 1, i));
    let ramp_out = !(i + 1 < p.segments.len() && flows(i, i + 1));
    let mut b = raw(p, world, seg, t, (ramp_in, ramp_out));
    // Turn smoothly into a new segment instead of snapping.
    let blend = SEC * 8 / 10;
    if i > 0 && p.segments[i - 1].t1 == seg.t0 && t - seg.t0 < blend {
        let prev = raw(p, world, &p.segments[i - 1], seg.t0 - 1, (true, true));
        let u = (t - seg.t0) as f64 / blend as f64;
        let w = u * u * (3.0 - 2.0 * u);
        for k in 0..5 {
            b.yaw[k] = lerp_angle(prev.yaw[k], b.yaw[k], w);
        }
        b.pitch = prev.pitch + w * (b.pitch - prev.pitch);
    }
    for y in b.yaw.iter_mut() {
        *y = wrap(*y);
    }
    Some(b)
}

/// Whether the person speaks at `t`.
pub fn speaking(p: &PersonPlan, t: i64) -> bool {
    let i = p.utterances.partition_point(|u| u.0 <= t);
    i > 0 && t < p.utterances[i - 1].1
}

/// Per leg: side sign (+1 left), hip, knee, ankle and foot joints, and the index into
/// [`BodyState::legs`].
const LEG_JOINTS: [(f64, usize, usize, usize, usize, usize); 2] = [
    (
        1.0,
        joint::HIP_LEFT,
        joint::KNEE_LEFT,
        joint::ANKLE_LEFT,
        joint::FOOT_LEFT,
        0,
    ),
    (
        -1.0,
        joint::HIP_RIGHT,
        joint::KNEE_RIGHT,
        joint::ANKLE_RIGHT,
        joint::FOOT_RIGHT,
        1,
    ),
];

/// The 20 Kinect v1 joints of a pose, robot frame (x, y, z), noise-free.
pub fn joints(b: &BodyState, stature: f64) -> [[f64; 3]; KINECT_JOINTS] {
    let h = stature;
    let mut j = [[0.0; 3]; KINECT_JOINTS];
    let p3 = |p: P2, z: f64| [p[0], p[1], z];
    let [ys, yh, _yt, ysh, yhead] = b.yaw;
    let playing = b.att == Attention::Play;
    if b.sitting {
        let base = b.seat;
        j[joint::HIP_CENTER] = p3(base, 0.47);
        j[joint::SPINE] = p3(base, 0.47 + 0.1 * h);
        j[joint::SHOULDER_CENTER] = p3(base, 0.47 + 0.3 * h);
        j[joint::HEAD] = p3(add(base, fwd(yhead), 0.03), 0.47 + 0.41 * h);
        for (side, hip, knee, ankle, foot, leg) in LEG_JOINTS {
            j[hip] = p3(add(base, left(yh), side * 0.085 * h), 0.47);
            j[knee] = p3(add(add(base, fwd(ys), 0.3 * h), left(ys), side * 0.1), 0.5);
            j[ankle] = p3(b.legs[leg], 0.08);
            j[foot] = p3(add(b.legs[leg], fwd(ys), 0.1), 0.03);
        }
    } else {
        let base = b.pos;
        j[joint::HIP_CENTER] = p3(base, 0.52 * h);
        j[joint::SPINE] = p3(base, 0.62 * h);
        j[joint::SHOULDER_CENTER] = p3(base, 0.81 * h);
        j[joint::HEAD] = p3(add(base, fwd(yhead), 0.03), 0.93 * h);
        for (side, hip, knee, ankle, foot, leg) in LEG_JOINTS {
            j[hip] = p3(add(base, left(yh), side * 0.085 * h), 0.52 * h);
            let hipxy = [j[hip][0], j[hip][1]];
            let knee_xy = [
                (hipxy[0] + b.legs[leg][0]) / 2.0,
                (hipxy[1] + b.legs[leg][1]) / 2.0,
            ];
            j[knee] = p3(knee_xy, 0.28 * h);
            j[ankle] = p3(b.legs[leg], 0.08);
            j[foot] = p3(add(b.legs[leg], fwd(ys), 0.1), 0.03);
        }
    }
    let sc = j[joint::SHOULDER_CENTER];
    let sh_z = sc[2] - 0.01 * h;
    for (side, sh, el, wr, ha) in [
        (
            1.0,
            joint::SHOULDER_LEFT,
            joint::ELBOW_LEFT,
            joint::WRIST_LEFT,
            joint::HAND_LEFT,
        ),
        (
            -1.0,
            joint::SHOULDER_RIGHT,
            joint::ELBOW_RIGHT,
            joint::WRIST_RIGHT,
            joint::HAND_RIGHT,
        ),
    ] {
        let s = add([sc[0], sc[1]], left(ysh), side * 0.12 * h);
        j[sh] = p3(s, sh_z);
        let (reach, drop) = if playing && side < 0.0 {
            (0.25, 0.12)
        } else {
            (0.03, 0.18)
        };
        let e = add(s, fwd(ysh), reach * 0.6);
        j[el] = p3(e, sh_z - drop * h);
        let (wreach, wz) = if playing && side < 0.0 {
            (0.42, sh_z - 0.15 * h)
        } else {
            (0.05, sh_z - 0.32 * h)
        };
        let w = add(s, fwd(ysh), wreach);
        j[wr] = p3(w, wz);
        j[ha] = p3(add(w, fwd(ysh), 0.06), wz - 0.03);
    }
    j
}

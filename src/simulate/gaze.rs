//! Head pitch: how far each person's head is tilted up or down (a nod), from what they look
//! at. Walkers look a little down at the way ahead, with the small nod of the gait;
//! people heading for, glancing at or watching the robot look at its head (the Kinect);
//! players look down at the tablet where their hand touches it; card players look down at
//! the table and up at whoever speaks; at the sink people look down into the basin.
//!
//! A gaze shift up or down is made partly by the eyes and partly by the head
//! ([`HEAD_SHARE`]); the head's part is its pitch, within the human range
//! ([`PITCH_RANGE_DEG`]). Every number is from the source named beside it or marked as a
//! guess (the list is in `corpus-schema/simulation.md`, "Profiles"). Nothing here was set
//! from what an extractor makes of the corpus. The pitch is part of the world in both
//! profiles; only the `realistic` camera draws it (the `clean` camera draws every face
//! upright and level, as before pitch existed).

use super::motion::{joints, BodyState, HEAD};
use super::plan::Attention;
use super::world::{World, P2};
use crate::recording::msgs::joint;

/// Share of a vertical gaze shift that the head makes; the eyes make the rest. Guess: in
/// gaze shifts the eyes lead and the head adds a growing part of larger shifts (Freedman and
/// Sparks 1997, *Eye-head coordination during head-unrestrained gaze shifts in rhesus
/// monkeys*, J Neurophysiol 77, for horizontal shifts); people reading a tablet flex the head
/// and neck well beyond the neutral posture (Young et al. 2012, *Touch-screen tablet user
/// configurations and case-supported tilt affect head and neck flexion angles*, Work 41).
pub const HEAD_SHARE: f64 = 0.6;
/// Active range of head pitch, degrees, flexion (down) to extension (up): -60.4 to +69.6
/// (Ferrario et al. 2002, *Active range of motion of the head and cervical spine*, J Orthop
/// Res 20, as cited in Murphy-Chutorian and Trivedi 2009, *Head pose estimation in computer
/// vision: a survey*, IEEE TPAMI 31).
pub const PITCH_RANGE_DEG: (f64, f64) = (-60.4, 69.6);
/// A walker's mean pitch, degrees (down at the way a few steps ahead). Guess: walkers fixate
/// the ground two steps ahead when they must place their feet (Patla and Vickers 2003, *How
/// far ahead do we look when required to step on specific locations in the travel path
/// during locomotion?*, Exp Brain Res 148) and mostly look ahead on a familiar level floor.
pub const WALK_PITCH_DEG: f64 = -8.0;
/// Amplitude of the nod at the step frequency while walking, degrees. The head is
/// stabilised in pitch within a few degrees during walking (Pozzo, Berthoz and Lefort 1990,
/// *Head stabilization during various locomotor tasks in humans*, Exp Brain Res 82); the
/// value a guess within that.
pub const WALK_NOD_DEG: f64 = 2.0;
/// Amplitude of the slow up-and-down of a head that looks at nothing in particular (a walker
/// or standing person looking around), degrees; period about 15-17 s. Guess.
pub const IDLE_PITCH_DEG: f64 = 5.0;
/// Small up-and-down of a head fixed on something (tablet, robot, basin), degrees. Guess.
pub const FIXED_PITCH_DEG: f64 = 2.0;
/// Height of the card table's top and of the kitchen counter's basin, metres: a dining
/// table 0.72-0.76 m and a kitchen worktop 0.85-0.95 m are the common heights (guess).
pub const TABLE_TOP_M: f64 = 0.74;
pub const BASIN_M: f64 = 0.85;
/// How far in front of the head the cards on the table and the basin are, metres. Guess.
pub const CARDS_AHEAD_M: f64 = 0.35;
pub const BASIN_AHEAD_M: f64 = 0.35;
/// A card player alternates between the cards and the others; this share of the cycle
/// (period about 25 s) is spent on the cards. Guess.
pub const CARDS_SHARE: f64 = 0.5;

/// Pitch of a head at `from` that looks at `to` (both 3-D), radians: [`HEAD_SHARE`] of the
/// line's elevation, within [`PITCH_RANGE_DEG`].
pub fn look_pitch(from: [f64; 3], to: [f64; 3]) -> f64 {
    let d = (to[0] - from[0]).hypot(to[1] - from[1]);
    clamp_pitch(HEAD_SHARE * (to[2] - from[2]).atan2(d))
}

fn clamp_pitch(p: f64) -> f64 {
    p.clamp(
        PITCH_RANGE_DEG.0.to_radians(),
        PITCH_RANGE_DEG.1.to_radians(),
    )
}

/// What a person's pitch is driven by at one time, besides the pose.
pub struct PitchCtx {
    /// Session time, seconds.
    pub ts: f64,
    /// A per-person phase of the idle motions.
    pub ph0: f64,
    /// Gait phase (radians, half a turn a step) while walking.
    pub gait: Option<f64>,
    /// How far a glancing walker's head has turned to the robot (0-1).
    pub glance: f64,
}

/// The head pitch of `b` (a pose whose pitch is not yet set), radians, positive up.
pub fn head_pitch(b: &BodyState, stature: f64, world: &World, c: &PitchCtx) -> f64 {
    let j = joints(b, stature);
    let head = j[joint::HEAD];
    let at_robot = look_pitch(head, world.kinect);
    let fixed = FIXED_PITCH_DEG.to_radians() * (0.7 * c.ts + c.ph0).sin();
    let idle = IDLE_PITCH_DEG.to_radians() * (0.4 * c.ts + 1.7 * c.ph0).sin();
    let ahead = |k: f64, z: f64| -> [f64; 3] {
        let f: P2 = [b.yaw[HEAD].cos(), b.yaw[HEAD].sin()];
        [head[0] + k * f[0], head[1] + k * f[1], z]
    };
    let p = match (b.att, c.gait) {
        (Attention::Robot | Attention::Watch, _) => at_robot + fixed,
        (_, Some(g)) => {
            let walk =
                WALK_PITCH_DEG.to_radians() + WALK_NOD_DEG.to_radians() * (2.0 * g).sin() + idle;
            walk + c.glance * (at_robot - walk)
        }
        (Attention::Play, None) => look_pitch(head, j[joint::HAND_RIGHT]) + fixed,
        (Attention::Sink, None) => look_pitch(head, ahead(BASIN_AHEAD_M, BASIN_M)) + fixed,
        (Attention::Table, None) if b.sitting => {
            let cards = look_pitch(head, ahead(CARDS_AHEAD_M, TABLE_TOP_M));
            // a smooth alternation: `CARDS_SHARE` of the cycle near the cards
            let s = (0.25 * c.ts + c.ph0).sin();
            let edge = (std::f64::consts::PI * (CARDS_SHARE - 0.5)).sin();
            let w = ((s + edge) / 0.3 + 0.5).clamp(0.0, 1.0);
            let w = w * w * (3.0 - 2.0 * w);
            w * cards + (1.0 - w) * (idle * 0.5) + fixed
        }
        _ => idle,
    };
    clamp_pitch(p)
}

//! Things people take with them that the laser sees (`realistic` profile only). The laser
//! scans a plane 20 cm above the floor: a handbag, a basket or a shopping bag hangs from a
//! hand at about 0.75 m (knuckle height is about 0.43 of stature) and ends well above that
//! plane, so what the laser meets is what rolls on the floor: a wheeled shopping trolley or
//! a rolling suitcase pulled behind the walker by its handle. At 20 cm its body is a
//! rectangle, about the size of the bag or case, trailing behind and to the side of the hand
//! that pulls it ([`Pulled`]).
//!
//! Who pulls one is decided per crossing of the room (a walk in by one door and out by
//! another without playing, sitting or going to the sink; [`crossings`]) from a hash of the
//! person's id and the crossing's start, so it draws nothing from the session's random
//! streams. Every number is a guess stated as such (`corpus-schema/simulation.md`,
//! "Profiles"); none was set from what an extractor makes of the scans.

use super::laser::{Shape, Target};
use super::motion::{BodyState, STANCE};
use super::plan::{Activity, Attention, PersonPlan};
use super::world::{World, P2};
use crate::recording::notes::Door;

/// Share of crossings on which the walker pulls a trolley or a suitcase (coming home from
/// shopping or a trip, taking it to another room). Guess.
pub const PULL_SHARE: f64 = 0.15;
/// Width (across the walking direction) and depth (along it) of the pulled body's section
/// at laser height, metres, each uniform in its range. Guess: a two-wheeled shopping
/// trolley's bag or a cabin suitcase is about 0.35 x 0.25 m (0.55 m tall).
pub const WIDTH_M: (f64, f64) = (0.30, 0.40);
pub const DEPTH_M: (f64, f64) = (0.20, 0.28);
/// How far the section's centre trails behind the midpoint between the shins, metres.
/// Guess: a handle of about 1 m held at about 0.75 m puts the wheels some 0.6 m behind
/// the hand, which hangs a little behind the hips.
pub const TRAIL_M: (f64, f64) = (0.55, 0.75);
/// How far it is to the side of the pulling hand, metres (left or right hand, even odds).
/// Guess: the hand hangs beside the hip, about 0.2 m from the body's midline.
pub const SIDE_M: (f64, f64) = (0.15, 0.25);

/// A trolley or suitcase pulled through one crossing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pulled {
    /// Session time of the crossing, nanoseconds, [t0, t1).
    pub t0: i64,
    pub t1: i64,
    pub width_m: f64,
    pub depth_m: f64,
    pub trail_m: f64,
    /// Sideways offset, metres, positive to the walker's left.
    pub side_m: f64,
}

impl Pulled {
    /// The corners of its section at laser height (counter-clockwise) for the body `b`: a
    /// rectangle across the body's stance direction, behind and beside it.
    pub fn footprint(&self, b: &BodyState) -> [P2; 4] {
        let y = b.yaw[STANCE];
        let (f, l) = ([y.cos(), y.sin()], [-y.sin(), y.cos()]);
        let c = [
            b.pos[0] - self.trail_m * f[0] + self.side_m * l[0],
            b.pos[1] - self.trail_m * f[1] + self.side_m * l[1],
        ];
        let (hw, hd) = (self.width_m / 2.0, self.depth_m / 2.0);
        let at = |a: f64, s: f64| [c[0] + a * f[0] + s * l[0], c[1] + a * f[1] + s * l[1]];
        [at(hd, -hw), at(hd, hw), at(-hd, hw), at(-hd, -hw)]
    }
}

/// Uniform numbers in [0, 1) from a hash of `id` and `t` (FNV-1a, then the session seed's
/// mixer), 16 bits each.
fn draws(id: &str, t: i64) -> [f64; 4] {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in id.bytes().chain(t.to_le_bytes()) {
        h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
    }
    let h = super::plan::session_seed(h, 0, 9);
    [0, 16, 32, 48].map(|k| ((h >> k) & 0xffff) as f64 / 65536.0)
}

/// The crossings of `p`: runs of back-to-back segments that enter from outside a door
/// (the first a walk from a door's outside waypoint), never sit, and attend to nothing but
/// the way or a look at the robot (no play, approach, card table or sink).
pub fn crossings(p: &PersonPlan, world: &World) -> Vec<(i64, i64)> {
    let outside: Vec<P2> = [Door::A, Door::B, Door::C]
        .iter()
        .map(|&d| world.nodes[World::door_nodes(d).1])
        .collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < p.segments.len() {
        let mut j = i;
        while j + 1 < p.segments.len() && p.segments[j + 1].t0 == p.segments[j].t1 {
            j += 1;
        }
        let run = &p.segments[i..=j];
        let from_door = match &run[0].act {
            Activity::Walk { path, .. } => outside
                .iter()
                .any(|o| (o[0] - path[0][0]).hypot(o[1] - path[0][1]) < 1e-6),
            _ => false,
        };
        let passing = run.iter().all(|s| {
            !matches!(s.act, Activity::Sit { .. })
                && matches!(
                    s.att,
                    Attention::Ignore | Attention::Glance | Attention::Watch
                )
        });
        if from_door && passing {
            out.push((run[0].t0, run[run.len() - 1].t1));
        }
        i = j + 1;
    }
    out
}

/// What `p` pulls on each of their crossings that has something ([`PULL_SHARE`]).
pub fn pulled(p: &PersonPlan, world: &World) -> Vec<Pulled> {
    crossings(p, world)
        .into_iter()
        .filter_map(|(t0, t1)| {
            let u = draws(&p.id, t0);
            let v = draws(&p.id, t1);
            (u[0] < PULL_SHARE).then(|| Pulled {
                t0,
                t1,
                width_m: WIDTH_M.0 + u[1] * (WIDTH_M.1 - WIDTH_M.0),
                depth_m: DEPTH_M.0 + u[2] * (DEPTH_M.1 - DEPTH_M.0),
                trail_m: TRAIL_M.0 + u[3] * (TRAIL_M.1 - TRAIL_M.0),
                side_m: (SIDE_M.0 + v[0] * (SIDE_M.1 - SIDE_M.0))
                    * if v[1] < 0.5 { 1.0 } else { -1.0 },
            })
        })
        .collect()
}

/// The one of `list` pulled at session time `t`, if any.
pub fn at(list: &[Pulled], t: i64) -> Option<&Pulled> {
    list.iter().find(|c| c.t0 <= t && t < c.t1)
}

/// The laser targets of what is pulled at session time `t`: one quadrilateral per person of
/// the scene `st` (by plan index, as `pulled`) who pulls something then.
pub fn targets(st: &[Option<BodyState>], pulled: &[Vec<Pulled>], t: i64) -> Vec<Target> {
    st.iter()
        .zip(pulled)
        .filter_map(|(b, list)| {
            let b = b.as_ref()?;
            let c = at(list, t)?;
            Some(Target {
                shape: Shape::Quad(c.footprint(b)),
                dark: false,
            })
        })
        .collect()
}

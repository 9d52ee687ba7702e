//! People who are already standing in the room when the session starts (`[bystanders]`, none
//! by default): each stands at a spot by a wall or a piece of furniture, turned toward the
//! robot's route or into the room, walks after a while to another free spot by the walking
//! graph, and stands there, until the session ends. A driving robot meets them standing:
//! they come into its laser's view without having walked.
//!
//! Their draws come from a random stream of their own (stream 10 of the session), so a
//! config without bystanders plans exactly what it planned before.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::config::SimConfig;
use super::motion::walk_duration;
use super::plan::{session_seed, Activity, Attention, PersonPlan, Segment, SessionPlan, SEC};
use super::world::{dist2, wrap, World, P2};
use crate::config::ParamError;

/// `[bystanders]`. Every default is in `corpus-schema/simulation.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BystanderParams {
    /// Bystanders per session. Default 0.
    pub count: usize,
    /// How long a bystander stands at one spot, seconds (uniform). Defaults 40 and 150.
    pub stand_min_s: f64,
    pub stand_max_s: f64,
    /// Share of the stands turned toward the nearest point of the robot's route (the others
    /// face into the room, within 60° of the spot's outward direction). Default 0.5.
    pub facing_route: f64,
}

impl Default for BystanderParams {
    fn default() -> Self {
        Self {
            count: 0,
            stand_min_s: 40.0,
            stand_max_s: 150.0,
            facing_route: 0.5,
        }
    }
}

impl BystanderParams {
    pub fn check(&self) -> Result<(), ParamError> {
        if self.count > SPOTS.len() - 1 {
            return Err(ParamError::new(
                "bystanders.count",
                self.count,
                format!("exceeds {} (the spots less one)", SPOTS.len() - 1),
            ));
        }
        if !(self.stand_min_s >= 5.0 && self.stand_max_s >= self.stand_min_s) {
            return Err(ParamError::new(
                "bystanders.stand_min_s",
                self.stand_min_s,
                format!(
                    "/ stand_max_s = {} must satisfy 5 <= min <= max",
                    self.stand_max_s
                ),
            ));
        }
        if !(0.0..=1.0).contains(&self.facing_route) {
            return Err(ParamError::new(
                "bystanders.facing_route",
                self.facing_route,
                "is outside 0..1",
            ));
        }
        Ok(())
    }
}

/// Where a bystander stands (room coordinates, m) and the direction into the room there
/// (rad): beside walls and furniture, 0.3–0.5 m from them, at least 0.6 m from every edge
/// of the walking graph and from the chairs (`bystanders` tests).
pub const SPOTS: [(P2, f64); 7] = [
    ([-0.6, -0.8], 0.8),            // the back-right corner, beside the robot's home
    ([1.3, -0.95], FRAC_PI_2),      // against the right wall, in front of the robot
    ([6.5, 1.4], PI),               // in front of the sofa
    ([5.6, 2.25], -FRAC_PI_2),      // by the far wall, behind the table
    ([7.1, -0.8], 2.8),             // the corner beside the sofa
    ([-0.6, 4.6], 0.0),             // by the kitchen's left wall
    ([2.3, 2.4], -3.0 * FRAC_PI_4), // between the sideboard and the kitchen island
];

/// Adds `cfg.bystanders.count` bystanders to session `plan` (named `<session>B1`, ...).
pub fn add(cfg: &SimConfig, world: &World, plan: &mut SessionPlan) {
    let bp = &cfg.bystanders;
    if bp.count == 0 {
        return;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(session_seed(cfg.seed, plan.index, 10));
    let end = plan.duration_nanos();
    let route: Vec<P2> = cfg.drive.route.clone();
    let mut spots: Vec<usize> = (0..SPOTS.len()).collect();
    spots.shuffle(&mut rng);
    // each bystander's current spot, and a spare one to walk to
    let mut at: Vec<usize> = spots[..bp.count].to_vec();
    let mut free: Vec<usize> = spots[bp.count..].to_vec();
    let mut people: Vec<(PersonPlan, i64)> = (0..bp.count)
        .map(|k| {
            let traits = super::plan::traits(&mut rng);
            let p = PersonPlan {
                id: format!("{}B{}", plan.id, k + 1),
                traits,
                segments: Vec::new(),
                utterances: Vec::new(),
                touches: Vec::new(),
            };
            (p, 0)
        })
        .collect();
    // stands and walks in time order across bystanders, so spots are never shared
    while let Some(k) = (0..people.len())
        .filter(|&k| people[k].1 < end)
        .min_by_key(|&k| people[k].1)
    {
        let t0 = people[k].1;
        let (pos, out) = SPOTS[at[k]];
        let yaw = if rng.gen_bool(bp.facing_route) {
            let q = nearest_on(&route, pos);
            (q[1] - pos[1]).atan2(q[0] - pos[0])
        } else {
            wrap(out + rng.gen_range(-1.05..1.05))
        };
        let dur = (rng.gen_range(bp.stand_min_s..=bp.stand_max_s) * SEC as f64) as i64;
        let t1 = (t0 + dur).min(end);
        let person = &mut people[k].0;
        person.segments.push(Segment {
            t0,
            t1,
            act: Activity::Stand { pos, yaw },
            att: Attention::Ignore,
        });
        if t1 >= end {
            people[k].1 = end;
            continue;
        }
        // walk to a free spot by the graph
        let j = rng.gen_range(0..free.len());
        std::mem::swap(&mut free[j], &mut at[k]);
        let to = at[k];
        let target = SPOTS[to].0;
        let mut path = vec![pos];
        for q in world.route(world.nearest_node(pos), world.nearest_node(target)) {
            path.push(q);
        }
        path.push(target);
        path.dedup_by(|a, b| dist2(*a, *b) < 1e-6);
        let mut cum = vec![0.0];
        for w in path.windows(2) {
            cum.push(cum[cum.len() - 1] + dist2(w[0], w[1]).sqrt());
        }
        let len = cum[cum.len() - 1];
        let speed = person.traits.speed_mps;
        let wd = (walk_duration(len, speed) * SEC as f64).round() as i64;
        // a walk that outlasts the session keeps its pace (it is cut by the session's end)
        let t2 = t1 + wd;
        person.segments.push(Segment {
            t0: t1,
            t1: t2,
            act: Activity::Walk { path, cum, speed },
            att: Attention::Ignore,
        });
        people[k].1 = t2;
    }
    plan.people.extend(people.into_iter().map(|(p, _)| p));
}

/// The point of the closed route (home, waypoints, home) nearest to `p`.
pub fn nearest_on(route: &[P2], p: P2) -> P2 {
    let mut pts = vec![[0.0, 0.0]];
    pts.extend_from_slice(route);
    pts.push([0.0, 0.0]);
    let mut best = (f64::INFINITY, pts[0]);
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let ab = [b[0] - a[0], b[1] - a[1]];
        let l2 = ab[0] * ab[0] + ab[1] * ab[1];
        let u = if l2 > 0.0 {
            (((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let q = [a[0] + u * ab[0], a[1] + u * ab[1]];
        let d = dist2(p, q);
        if d < best.0 {
            best = (d, q);
        }
    }
    best.1
}

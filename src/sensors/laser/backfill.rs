//! Fixed-lag output: a pedestrian is reported from the scans before its confirmation too.
//!
//! A pedestrian is confirmed only after its feet were tracked for a while (a pair over
//! `pair_window_secs`, a lone leg over `lone_confirm_secs`), so an online tracker misses
//! everyone for the first second or so of their presence. Extraction is offline: each
//! scan's sample is held back `backfill_secs`, and when a pedestrian is confirmed, the held
//! scans in which its feet were already tracked, owned by nobody, get it too: at the mean of
//! those feet's filtered positions, with the pedestrian's speed at its confirmation and no
//! acceleration, back to the first held scan in which none of its feet was tracked. Samples
//! leave in scan order, each `backfill_secs` after its scan (all of them at the end of the
//! recording); 0 reports each scan as it is tracked.

use std::collections::VecDeque;

use super::pedestrians::PedestrianTracker;
use super::pose::Affine2;
use super::tracker::FootTracker;
use crate::frames::{Person, Sample};

/// What one foot track was in a held scan (tracking frame).
#[derive(Debug, Clone, Copy)]
struct FootState {
    id: u64,
    pos: [f64; 2],
    seen: bool,
}

/// A scan's sample waiting for pedestrians confirmed later.
#[derive(Debug, Clone)]
struct Held {
    sample: Sample,
    /// Tracking frame → robot frame at that scan.
    to_robot: Affine2,
    /// The foot tracks that belonged to no pedestrian.
    free_feet: Vec<FootState>,
}

/// The delay line of samples.
#[derive(Debug, Clone, Default)]
pub struct Backfill {
    lag_nanos: i64,
    held: VecDeque<Held>,
    /// Largest pedestrian id seen so far: ids only grow, so a larger one is new.
    newest_id: u64,
    /// Foot lists of released scans, reused.
    spare: Vec<Vec<FootState>>,
}

/// The row of one pedestrian, robot frame.
pub fn person(id: u64, pos: [f64; 2], vel: [f64; 2], acc: [f64; 2], feet_seen: u8) -> Person {
    let dist = pos[0].hypot(pos[1]);
    Person {
        id: id as i64,
        bearing_rad: Some(pos[1].atan2(pos[0])),
        distance_m: Some(dist),
        values: vec![
            id as f64,
            pos[0],
            pos[1],
            vel[0],
            vel[1],
            acc[0],
            acc[1],
            dist,
            feet_seen as f64,
        ],
    }
}

impl Backfill {
    pub fn new(lag_secs: f64) -> Self {
        Self {
            lag_nanos: (lag_secs * 1e9).round() as i64,
            ..Self::default()
        }
    }

    /// Forgets the held scans' feet (the trackers were cleared): nothing confirmed from now on
    /// reaches back before this.
    pub fn cut(&mut self) {
        for h in &mut self.held {
            h.free_feet.clear();
        }
    }

    /// Takes the sample of the scan just tracked (`feet` and `peds` as they are after it;
    /// `to_robot` maps the tracking frame to the robot frame at that scan) and appends to
    /// `ready` the samples whose wait is over.
    pub fn push(
        &mut self,
        sample: Sample,
        to_robot: Affine2,
        feet: &FootTracker,
        peds: &PedestrianTracker,
        ready: &mut Vec<Sample>,
    ) {
        let newest = self.newest_id;
        for ped in peds.peds.iter().filter(|q| q.id > newest) {
            self.reach_back(ped.id, &ped.feet, ped.kf.vel());
        }
        self.newest_id = peds
            .peds
            .iter()
            .map(|q| q.id)
            .fold(self.newest_id, u64::max);
        let time = sample.time_nanos;
        let mut free_feet = self.spare.pop().unwrap_or_default();
        free_feet.clear();
        free_feet.extend(
            feet.tracks
                .iter()
                .filter(|f| f.owner.is_none())
                .map(|f| FootState {
                    id: f.id,
                    pos: f.kf.pos(),
                    seen: f.detection.is_some(),
                }),
        );
        self.held.push_back(Held {
            sample,
            to_robot,
            free_feet,
        });
        while self
            .held
            .front()
            .is_some_and(|h| time - h.sample.time_nanos >= self.lag_nanos)
        {
            let h = self.held.pop_front().expect("front exists");
            self.spare.push(h.free_feet);
            ready.push(h.sample);
        }
    }

    /// All held samples, in scan order (the end of the recording).
    pub fn finish(&mut self, ready: &mut Vec<Sample>) {
        ready.extend(self.held.drain(..).map(|h| h.sample));
    }

    /// Reports pedestrian `id`, confirmed now on the foot tracks `feet` and moving at `vel`
    /// (tracking frame), in the held scans where those feet were free, newest first, until a
    /// scan had none of them. The speed is the pedestrian's, not its feet's: a new foot track's
    /// speed is that of a swinging or standing foot, from a filter that started at rest.
    fn reach_back(&mut self, id: u64, feet: &[u64], vel: [f64; 2]) {
        for h in self.held.iter_mut().rev() {
            let states: Vec<&FootState> = h
                .free_feet
                .iter()
                .filter(|f| feet.contains(&f.id))
                .collect();
            if states.is_empty() {
                break;
            }
            let n = states.len() as f64;
            let sum = states
                .iter()
                .fold([0.0, 0.0], |a, f| [a[0] + f.pos[0], a[1] + f.pos[1]]);
            let pos = h.to_robot.apply([sum[0] / n, sum[1] / n]);
            let vel = h.to_robot.apply_vec(vel);
            let seen = states.iter().filter(|f| f.seen).count() as u8;
            let people = &mut h.sample.people;
            if people.iter().all(|q| q.id != id as i64) {
                people.push(person(id, pos, vel, [0.0, 0.0], seen));
                people.sort_by_key(|q| q.id);
                h.sample.scene[0] = people.len() as f64;
            }
        }
    }
}

//! Pedestrians by feet pairing, as in the paper's two-stage filter:
//! 1. every scan, free feet (owned by no pedestrian) less than `pair_max_m` apart form
//!    candidate pairs;
//! 2. a moving candidate becomes a pedestrian when, over `pair_window_secs`, its space between
//!    legs stays about constant and plausible. The space between legs is the sum of the
//!    distances of both feet to the main direction vector, the sum of the two foot direction
//!    vectors, drawn through the feet midpoint; that sum is the feet separation across the
//!    walking direction. The mean leg score of its feet must reach `walk_confirm_prob`; a
//!    candidate on a far foot the leg detector doubts (`shapeless`, with odometry only) must
//!    also have walked `shapeless_walk_m`, about straight, since the pair was first seen;
//! 3. a candidate that stands (slower than `init_min_speed_mps`) becomes a pedestrian when
//!    both its feet were seen over the whole window, their distance stayed below
//!    `stand_max_m`, and the leg detector scores both as legs (leg score at least
//!    `leg_confirm_prob`): people who stand are found by the shape of their legs;
//! 4. a free foot that stands alone (no other free foot within `stand_max_m`), seen in every
//!    scan for `lone_confirm_secs` as new in the scene with a leg score of at least
//!    `lone_confirm_prob`, becomes a pedestrian on that leg: someone side-on to the laser,
//!    whose far leg is hidden behind the near one, or at the edge of the field of view.
//!    A foot started on two legs in one cluster (someone standing with the feet together)
//!    needs only `leg_confirm_prob`: it carries two legs' evidence.
//!    While the robot moves every detection is new; while it stands, only what the
//!    background model does not know is: one leg-shaped outline that stood there from the
//!    start is more likely furniture.
//!
//! A pedestrian that loses a foot keeps going on the other and pairs a free foot back when
//! one appears near it; with both feet lost it coasts `ped_grace_secs`, then it is deleted.
//! Its position is the feet midpoint smoothed by its own two-mode filter ([`Imm`]: steady
//! walking or manoeuvre; one foot seen: that foot stands for the midpoint with a larger
//! measurement noise), with speed and acceleration.

use std::collections::VecDeque;

use super::imm::Imm;
use super::params::{LaserParams, MotionModel};
use super::tracker::{FootTrack, FootTracker};

/// One tracked pedestrian.
#[derive(Debug, Clone)]
pub struct Pedestrian {
    /// Stable track id, from 1.
    pub id: u64,
    /// Motion filter of the feet midpoint (steady walking / manoeuvre): speed and
    /// acceleration.
    pub kf: Imm,
    /// Reported position: the midpoint of the two filtered feet when both are seen, else the
    /// motion filter's position.
    pub pos: [f64; 2],
    /// Ids of its foot tracks (at most two).
    pub feet: Vec<u64>,
    pub last_seen_nanos: i64,
    /// Feet seen in the current scan.
    pub feet_seen: u8,
}

#[derive(Debug, Clone)]
struct Candidate {
    a: u64,
    b: u64,
    /// Time of the first scan of the pair (s).
    since: f64,
    /// Timed spaces between legs and feet distances over the window.
    spaces: VecDeque<(f64, f64)>,
    dists: VecDeque<(f64, f64)>,
    /// Smoothed main direction vector (sum of the foot speeds).
    dir: [f64; 2],
    /// Feet midpoints over the window (time in seconds, position): the initial speed of a
    /// confirmed pedestrian is their least-squares slope.
    mids: VecDeque<(f64, [f64; 2])>,
    /// The feet midpoint of the pair's first scan, and the length of the path the midpoint
    /// took since.
    first_mid: [f64; 2],
    path_m: f64,
    updated: bool,
}

/// All pedestrians and candidate pairs.
#[derive(Debug, Clone, Default)]
pub struct PedestrianTracker {
    pub peds: Vec<Pedestrian>,
    candidates: Vec<Candidate>,
    next_id: u64,
}

/// Least share of the path a walk covers in net displacement: the feet midpoint of a
/// walker goes one way, that of clutter to and fro.
const STRAIGHT_WALK: f64 = 0.7;

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// Space between legs: distances of both feet to the line through their midpoint along `dir`.
pub fn leg_space(a: [f64; 2], b: [f64; 2], dir: [f64; 2]) -> Option<f64> {
    let n = (dir[0] * dir[0] + dir[1] * dir[1]).sqrt();
    if n < 1e-6 {
        return None;
    }
    let u = [dir[0] / n, dir[1] / n];
    let m = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
    let d = |p: [f64; 2]| ((p[0] - m[0]) * u[1] - (p[1] - m[1]) * u[0]).abs();
    Some(d(a) + d(b))
}

/// Least-squares slope of timed positions (m/s); `None` with fewer than two distinct times.
fn slope(pts: &VecDeque<(f64, [f64; 2])>) -> Option<[f64; 2]> {
    let n = pts.len() as f64;
    if pts.len() < 2 {
        return None;
    }
    let tm = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let xm = pts.iter().map(|p| p.1[0]).sum::<f64>() / n;
    let ym = pts.iter().map(|p| p.1[1]).sum::<f64>() / n;
    let stt: f64 = pts.iter().map(|p| (p.0 - tm).powi(2)).sum();
    if stt <= 0.0 {
        return None;
    }
    let sx: f64 = pts.iter().map(|p| (p.0 - tm) * (p.1[0] - xm)).sum();
    let sy: f64 = pts.iter().map(|p| (p.0 - tm) * (p.1[1] - ym)).sum();
    Some([sx / stt, sy / stt])
}

impl PedestrianTracker {
    pub fn clear(&mut self) {
        self.peds.clear();
        self.candidates.clear();
    }

    /// Pairs, confirms, updates and deletes pedestrians after the feet of the scan at
    /// `time_nanos` were associated (`dt` seconds after the previous scan).
    pub fn step(&mut self, time_nanos: i64, dt: f64, feet: &mut FootTracker, p: &LaserParams) {
        let grace = (p.ped_grace_secs * 1e9) as i64;
        for ped in &mut self.peds {
            ped.kf.predict(dt);
        }
        self.prune_feet(feet, p);
        self.reattach(time_nanos, feet, p);
        self.pair(time_nanos, feet, p);
        self.confirm(time_nanos, feet, p);
        self.confirm_lone(time_nanos, feet, p);
        // scans closer than the decorrelation time share their errors (parameter doc)
        let inflate = if dt > 0.0 {
            (p.ped_meas_decorrelation_secs / dt).max(1.0).sqrt()
        } else {
            1.0
        };
        for ped in &mut self.peds {
            let seen: Vec<[f64; 2]> = ped
                .feet
                .iter()
                .filter_map(|&f| feet.get(f))
                .filter(|f| f.seen())
                .map(|f| f.kf.pos())
                .collect();
            ped.feet_seen = seen.len() as u8;
            match seen.as_slice() {
                [a, b] => {
                    let mid = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
                    ped.kf.update(mid, p.ped_meas_sigma_two_m * inflate);
                    ped.pos = mid;
                }
                [a] => {
                    ped.kf.update(*a, p.ped_meas_sigma_one_m * inflate);
                    ped.pos = ped.kf.pos();
                }
                _ => ped.pos = ped.kf.pos(),
            }
            if !seen.is_empty() {
                ped.last_seen_nanos = time_nanos;
            }
        }
        self.peds
            .retain(|ped| time_nanos - ped.last_seen_nanos <= grace);
        self.merge(p);
        // Ownership follows the surviving pedestrians.
        for f in &mut feet.tracks {
            f.owner = None;
            f.walk_dir = None;
        }
        for ped in &self.peds {
            let v = ped.kf.vel();
            let speed = (v[0] * v[0] + v[1] * v[1]).sqrt();
            let dir = (speed >= p.init_min_speed_mps).then(|| [v[0] / speed, v[1] / speed]);
            for &fid in &ped.feet {
                if let Some(f) = feet.get_mut(fid) {
                    f.owner = Some(ped.id);
                    f.walk_dir = dir;
                }
            }
        }
    }

    /// Drops deleted feet, and a foot that drifted too far from its partner.
    fn prune_feet(&mut self, feet: &FootTracker, p: &LaserParams) {
        for ped in &mut self.peds {
            ped.feet.retain(|&f| feet.get(f).is_some());
            if let [a, b] = ped.feet[..] {
                let (pa, pb) = (
                    feet.get(a).expect("kept").kf.pos(),
                    feet.get(b).expect("kept").kf.pos(),
                );
                if dist(pa, pb) > p.pair_max_m {
                    let c = ped.kf.pos();
                    let drop = if dist(pa, c) > dist(pb, c) { a } else { b };
                    ped.feet.retain(|&f| f != drop);
                }
            }
        }
    }

    /// Gives free feet seen in this scan to nearby pedestrians that miss a foot (lost, or
    /// unseen: the new foot then replaces the coasting one).
    fn reattach(&mut self, time_nanos: i64, feet: &FootTracker, p: &LaserParams) {
        let owned: Vec<u64> = self
            .peds
            .iter()
            .flat_map(|q| q.feet.iter().copied())
            .collect();
        let mut pairs: Vec<(f64, usize, u64)> = Vec::new();
        for (k, ped) in self.peds.iter().enumerate() {
            let seen: Vec<[f64; 2]> = ped
                .feet
                .iter()
                .filter_map(|&f| feet.get(f))
                .filter(|f| f.seen())
                .map(|f| f.kf.pos())
                .collect();
            if seen.len() >= 2 {
                continue;
            }
            let c = ped.kf.pos();
            let v = ped.kf.vel();
            let moving = (v[0] * v[0] + v[1] * v[1]).sqrt() >= p.init_min_speed_mps;
            let partner = seen.first().copied();
            // While no foot is seen the person may walk off from the filter's prediction
            // (starting to walk, turning): the reach grows at a brisk walking speed.
            let unseen_s = (time_nanos - ped.last_seen_nanos).max(0) as f64 / 1e9;
            let reach = p.reattach_max_m + p.ped_max_speed_mps * unseen_s;
            for f in feet
                .tracks
                .iter()
                .filter(|f| f.seen() && !owned.contains(&f.id))
            {
                let d = dist(f.kf.pos(), c);
                let fits_partner = partner.is_none_or(|q| {
                    dist(q, f.kf.pos()) < p.pair_max_m
                        && (!moving
                            || leg_space(q, f.kf.pos(), v).is_none_or(|s| s <= p.leg_space_max_m))
                });
                if d < reach && fits_partner {
                    pairs.push((d, k, f.id));
                }
            }
        }
        pairs.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
        let mut taken: Vec<u64> = Vec::new();
        for (_, k, fid) in pairs {
            let ped = &mut self.peds[k];
            let n_seen = ped
                .feet
                .iter()
                .filter(|&&f| feet.get(f).is_some_and(|t| t.seen()))
                .count();
            if taken.contains(&fid) || n_seen >= 2 {
                continue;
            }
            if ped.feet.len() >= 2 {
                // Replace a coasting foot.
                if let Some(i) = ped
                    .feet
                    .iter()
                    .position(|&f| !feet.get(f).is_some_and(|t| t.seen()))
                {
                    ped.feet.remove(i);
                }
            }
            ped.feet.push(fid);
            taken.push(fid);
        }
        self.candidates
            .retain(|c| !taken.contains(&c.a) && !taken.contains(&c.b));
    }

    /// The foot tracks no pedestrian owns.
    fn free_feet<'f>(&self, feet: &'f FootTracker) -> Vec<&'f FootTrack> {
        let owned: Vec<u64> = self
            .peds
            .iter()
            .flat_map(|q| q.feet.iter().copied())
            .collect();
        feet.tracks
            .iter()
            .filter(|f| !owned.contains(&f.id))
            .collect()
    }

    /// Updates the candidate pairs of free feet.
    fn pair(&mut self, time_nanos: i64, feet: &FootTracker, p: &LaserParams) {
        let free = self.free_feet(feet);
        for c in &mut self.candidates {
            c.updated = false;
        }
        let now = time_nanos as f64 / 1e9;
        // Entries older than the window go (1 ms of slack for stamp jitter).
        let oldest = now - p.pair_window_secs - 1e-3;
        for (i, fa) in free.iter().enumerate() {
            for fb in &free[i + 1..] {
                if !(fa.seen() || fb.seen()) {
                    continue;
                }
                let (pa, pb) = (fa.kf.pos(), fb.kf.pos());
                if dist(pa, pb) >= p.pair_max_m {
                    continue;
                }
                let (a, b) = if fa.id < fb.id {
                    (fa.id, fb.id)
                } else {
                    (fb.id, fa.id)
                };
                let d = [
                    fa.direction()[0] + fb.direction()[0],
                    fa.direction()[1] + fb.direction()[1],
                ];
                let idx = match self.candidates.iter().position(|c| c.a == a && c.b == b) {
                    Some(k) => k,
                    None => {
                        self.candidates.push(Candidate {
                            a,
                            b,
                            since: now,
                            spaces: VecDeque::new(),
                            dists: VecDeque::new(),
                            dir: d,
                            mids: VecDeque::new(),
                            first_mid: [(pa[0] + pb[0]) / 2.0, (pa[1] + pb[1]) / 2.0],
                            path_m: 0.0,
                            updated: false,
                        });
                        self.candidates.len() - 1
                    }
                };
                let c = &mut self.candidates[idx];
                let w = p.direction_smoothing;
                c.dir = [
                    (1.0 - w) * c.dir[0] + w * d[0],
                    (1.0 - w) * c.dir[1] + w * d[1],
                ];
                if let Some(s) = leg_space(pa, pb, c.dir) {
                    c.spaces.push_back((now, s));
                }
                if fa.seen() && fb.seen() {
                    c.dists.push_back((now, dist(pa, pb)));
                }
                let mid = [(pa[0] + pb[0]) / 2.0, (pa[1] + pb[1]) / 2.0];
                c.path_m += c.mids.back().map_or(0.0, |m| dist(m.1, mid));
                c.mids.push_back((now, mid));
                while c.spaces.front().is_some_and(|e| e.0 < oldest) {
                    c.spaces.pop_front();
                }
                while c.dists.front().is_some_and(|e| e.0 < oldest) {
                    c.dists.pop_front();
                }
                while c.mids.front().is_some_and(|e| e.0 < oldest) {
                    c.mids.pop_front();
                }
                c.updated = true;
            }
        }
        self.candidates.retain(|c| c.updated);
    }

    /// Turns stable candidates into pedestrians (moving: on their space between legs;
    /// standing: on the shape of their legs), best leg space first.
    fn confirm(&mut self, time_nanos: i64, feet: &FootTracker, p: &LaserParams) {
        let now = time_nanos as f64 / 1e9;
        let full = |c: &Candidate| now - c.since >= p.pair_window_secs - 1e-3;
        let stats = |v: &VecDeque<(f64, f64)>| -> Option<(f64, f64)> {
            if v.len() < 2 {
                return None;
            }
            let n = v.len() as f64;
            let mean = v.iter().map(|e| e.1).sum::<f64>() / n;
            let std = (v.iter().map(|e| (e.1 - mean).powi(2)).sum::<f64>() / n).sqrt();
            Some((mean, std))
        };
        let walking = |c: &Candidate| -> Option<(f64, f64)> {
            stats(&c.spaces).filter(|&(mean, std)| {
                std <= p.leg_space_std_m && mean >= p.leg_space_min_m && mean <= p.leg_space_max_m
            })
        };
        let legs_ok = |id: u64| {
            feet.get(id).is_some_and(|f| {
                f.leg_score >= p.leg_confirm_prob
                    && now - f.born_nanos as f64 / 1e9 >= p.pair_window_secs - 1e-3
            })
        };
        let walk_legs_ok = |c: &Candidate| {
            let score = |id: u64| feet.get(id).map_or(0.0, |f| f.leg_score);
            let shapeless = |id: u64| feet.get(id).is_some_and(|f| f.shapeless);
            // A walk that pose noise cannot make of clutter: a long, straight displacement.
            let walked = || {
                c.mids.back().is_some_and(|m| {
                    let net = dist(m.1, c.first_mid);
                    net >= p.shapeless_walk_m && net >= STRAIGHT_WALK * c.path_m
                })
            };
            0.5 * (score(c.a) + score(c.b)) >= p.walk_confirm_prob
                && (!(shapeless(c.a) || shapeless(c.b)) || walked())
        };
        let standing = |c: &Candidate| -> Option<(f64, f64)> {
            let (mean, std) = stats(&c.dists)?;
            let seen_all = c.dists.len() + 1 >= c.mids.len();
            (seen_all
                && c.dists.iter().all(|e| e.1 <= p.stand_max_m)
                && legs_ok(c.a)
                && legs_ok(c.b))
            .then_some((mean.min(p.leg_space_max_m), std))
        };
        let plausible = |c: &Candidate| walking(c).or_else(|| standing(c));
        let mut ready: Vec<(f64, usize)> = Vec::new();
        for (k, c) in self.candidates.iter().enumerate() {
            if !full(c) {
                continue;
            }
            // The two foot speeds sum to twice the walking speed on average.
            let speed = 0.5 * (c.dir[0] * c.dir[0] + c.dir[1] * c.dir[1]).sqrt();
            let found = if speed >= p.init_min_speed_mps {
                walking(c).filter(|_| walk_legs_ok(c))
            } else {
                standing(c)
            };
            let Some((mean, std)) = found else {
                continue;
            };
            // Two people side by side: the inner feet look like a pedestrian too, but pairing
            // them would leave both outer feet alone while each has a plausible partner.
            let partners = |f: u64| -> Vec<u64> {
                self.candidates
                    .iter()
                    .filter(|o| {
                        (o.a == f || o.b == f)
                            && !(o.a == c.a && o.b == c.b)
                            && plausible(o).is_some()
                    })
                    .map(|o| if o.a == f { o.b } else { o.a })
                    .collect()
            };
            let (pa, pb) = (partners(c.a), partners(c.b));
            let blocked = pa
                .iter()
                .any(|x| pb.iter().any(|y| x != y && *x != c.b && *y != c.a));
            if !blocked {
                ready.push(((mean - p.leg_space_nominal_m).abs() + std, k));
            }
        }
        ready.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        let mut taken: Vec<u64> = Vec::new();
        for (_, k) in ready {
            let (a, b) = (self.candidates[k].a, self.candidates[k].b);
            if taken.contains(&a) || taken.contains(&b) {
                continue;
            }
            let (fa, fb) = (
                feet.get(a).expect("free foot"),
                feet.get(b).expect("free foot"),
            );
            let (pa, pb) = (fa.kf.pos(), fb.kf.pos());
            let mid = [(pa[0] + pb[0]) / 2.0, (pa[1] + pb[1]) / 2.0];
            let c = &self.candidates[k];
            let vel = slope(&c.mids).unwrap_or([0.5 * c.dir[0], 0.5 * c.dir[1]]);
            self.start(mid, vel, vec![a, b], time_nanos, p);
            taken.push(a);
            taken.push(b);
        }
        self.candidates
            .retain(|c| !taken.contains(&c.a) && !taken.contains(&c.b));
    }

    /// Turns a free foot that stands alone, leg-shaped, seen in every scan for
    /// `lone_confirm_secs` as new in the scene, into a pedestrian on one leg (a person side-on
    /// to the laser).
    fn confirm_lone(&mut self, time_nanos: i64, feet: &FootTracker, p: &LaserParams) {
        let free = self.free_feet(feet);
        let window = (p.lone_confirm_secs * 1e9) as i64;
        let mut lone: Vec<u64> = Vec::new();
        for f in &free {
            let v = f.kf.vel();
            let standing = (v[0] * v[0] + v[1] * v[1]).sqrt() < p.init_min_speed_mps;
            let steady = f.new_since_nanos != i64::MAX
                && time_nanos - f.new_since_nanos >= window - 1_000_000;
            let alone = free
                .iter()
                .all(|o| o.id == f.id || dist(o.kf.pos(), f.kf.pos()) >= p.stand_max_m);
            // Two legs in one cluster are two legs' evidence: the two-leg threshold.
            let needs = if f.merged_start {
                p.leg_confirm_prob
            } else {
                p.lone_confirm_prob
            };
            if standing && steady && alone && f.leg_score >= needs {
                lone.push(f.id);
            }
        }
        for id in lone {
            let f = feet.get(id).expect("free foot");
            let pos = f.kf.pos();
            // A person already there (coasting on lost feet) takes the foot back instead.
            if self
                .peds
                .iter()
                .any(|q| dist(q.kf.pos(), pos) < p.reattach_max_m)
            {
                continue;
            }
            self.start(pos, [0.0, 0.0], vec![id], time_nanos, p);
            self.candidates.retain(|c| c.a != id && c.b != id);
        }
    }

    /// A new pedestrian at `pos` moving at `vel`, on `feet` (two, or one: its position is then
    /// known less well).
    fn start(
        &mut self,
        pos: [f64; 2],
        vel: [f64; 2],
        feet: Vec<u64>,
        time_nanos: i64,
        p: &LaserParams,
    ) {
        self.next_id += 1;
        let acc_sigma = if p.ped_model == MotionModel::ConstantAcceleration {
            1.0
        } else {
            0.0
        };
        let sigma = if feet.len() >= 2 {
            p.ped_meas_sigma_two_m
        } else {
            p.ped_meas_sigma_one_m
        };
        self.peds.push(Pedestrian {
            id: self.next_id,
            kf: Imm::new(
                p.ped_model,
                p.ped_process_noise,
                p.ped_manoeuvre_noise,
                p.ped_manoeuvre_rate_hz,
                pos,
                vel,
                sigma,
                0.5,
                acc_sigma,
            ),
            pos,
            feet,
            last_seen_nanos: time_nanos,
            feet_seen: 0,
        });
    }

    /// Two pedestrians on the same spot are one: the older keeps its id and takes the feet.
    fn merge(&mut self, p: &LaserParams) {
        let mut k = 0;
        while k < self.peds.len() {
            let dup = (0..self.peds.len()).find(|&j| {
                j != k
                    && self.peds[j].id < self.peds[k].id
                    && dist(self.peds[j].kf.pos(), self.peds[k].kf.pos()) < p.ped_merge_m
            });
            match dup {
                Some(j) => {
                    let young = self.peds.remove(k);
                    let j = if j > k { j - 1 } else { j };
                    for f in young.feet {
                        if self.peds[j].feet.len() < 2 && !self.peds[j].feet.contains(&f) {
                            self.peds[j].feet.push(f);
                        }
                    }
                }
                None => k += 1,
            }
        }
    }
}

#[cfg(test)]
#[path = "pedestrians_tests.rs"]
mod tests;

//! Greedy k-means++ seeding (Arthur & Vassilvitskii 2007, in scikit-learn's greedy form):
//! the first centre is a uniformly drawn point; each next one is the best of `trials`
//! candidates drawn with probability proportional to the squared distance to the nearest
//! centre so far, "best" meaning the lowest resulting potential (sum of those squared
//! distances).
//!
//! The potentials are computed exactly but without visiting every point for every
//! candidate: points are kept grouped by their nearest centre, and by the triangle
//! inequality a candidate q cannot come closer to any point of centre c's group when
//! ‖q − c‖ ≥ 2 · (largest distance of the group to c), nor to a single point x when
//! ‖q − c‖ ≥ 2‖x − c‖. Candidates are drawn by first choosing a group by its share of the
//! potential, then a point inside it, which is the same distribution.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use super::kmeans::{sqdist, Points};

struct Group {
    members: Vec<u32>,
    /// Largest distance (not squared) of a member to the group's centre.
    radius: f64,
    /// Sum of the members' squared distances.
    pot: f64,
}

impl Group {
    fn refresh(&mut self, closest: &[f64]) {
        let mut r2 = 0.0f64;
        let mut pot = 0.0f64;
        for &m in &self.members {
            let c = closest[m as usize];
            r2 = r2.max(c);
            pot += c;
        }
        self.radius = r2.sqrt();
        self.pot = pot;
    }
}

/// Point indices of `k` seeds.
pub(crate) fn kmeans_plus_plus(points: &Points, k: usize, trials: usize, seed: u64) -> Vec<usize> {
    let n = points.n;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let first = rng.gen_range(0..n);
    let mut seeds = vec![first];
    let c0 = points.padded(first);
    let mut closest: Vec<f64> = (0..n)
        .into_par_iter()
        .map(|i| sqdist(points.padded(i), c0))
        .collect();
    let mut groups = vec![Group {
        members: (0..n as u32).collect(),
        radius: 0.0,
        pot: 0.0,
    }];
    groups[0].refresh(&closest);
    while seeds.len() < k {
        let total: f64 = groups.iter().map(|g| g.pot).sum();
        let candidates: Vec<usize> = (0..trials)
            .map(|_| draw(&groups, &closest, total, &mut rng))
            .collect();
        // Distances from each candidate to every seed so far, then the potential it leaves.
        let evals: Vec<(f64, Vec<f64>)> = candidates
            .par_iter()
            .map(|&q| {
                let xq = points.padded(q);
                let dc: Vec<f64> = seeds
                    .iter()
                    .map(|&s| sqdist(xq, points.padded(s)).sqrt())
                    .collect();
                let mut pot = 0.0f64;
                for (g, &d) in groups.iter().zip(&dc) {
                    if d >= 2.0 * g.radius {
                        pot += g.pot;
                        continue;
                    }
                    let lim = 0.25 * d * d;
                    for &m in &g.members {
                        let c = closest[m as usize];
                        pot += if lim >= c {
                            c
                        } else {
                            c.min(sqdist(points.padded(m as usize), xq))
                        };
                    }
                }
                (pot, dc)
            })
            .collect();
        let mut best = 0;
        for t in 1..evals.len() {
            if evals[t].0 < evals[best].0 {
                best = t;
            }
        }
        let q = candidates[best];
        let dc = &evals[best].1;
        let xq = points.padded(q);
        // Move the points that the new centre takes over.
        let moved: Vec<(usize, Vec<u32>, Vec<u32>)> = groups
            .par_iter()
            .zip(dc.par_iter())
            .enumerate()
            .filter(|(_, (g, &d))| d < 2.0 * g.radius)
            .map(|(gi, (g, &d))| {
                let lim = 0.25 * d * d;
                let (mut keep, mut take) = (Vec::new(), Vec::new());
                for &m in &g.members {
                    let c = closest[m as usize];
                    if lim < c && sqdist(points.padded(m as usize), xq) < c {
                        take.push(m);
                    } else {
                        keep.push(m);
                    }
                }
                (gi, keep, take)
            })
            .collect();
        let mut taken = Vec::new();
        for (gi, keep, take) in moved {
            if take.is_empty() {
                continue;
            }
            for &m in &take {
                closest[m as usize] = sqdist(points.padded(m as usize), xq);
            }
            groups[gi].members = keep;
            groups[gi].refresh(&closest);
            taken.extend(take);
        }
        taken.sort_unstable();
        let mut g = Group {
            members: taken,
            radius: 0.0,
            pot: 0.0,
        };
        g.refresh(&closest);
        groups.push(g);
        seeds.push(q);
    }
    seeds
}

/// A point drawn with probability proportional to its squared distance to its centre.
fn draw(groups: &[Group], closest: &[f64], total: f64, rng: &mut ChaCha8Rng) -> usize {
    let mut v = rng.gen::<f64>() * total;
    let mut last_positive = None;
    for g in groups {
        if g.pot <= 0.0 {
            continue;
        }
        last_positive = Some(g);
        if v < g.pot {
            return pick_in(g, closest, v);
        }
        v -= g.pot;
    }
    // Rounding left `v` past the end: the last point with positive weight.
    let g = last_positive.expect("k <= distinct points leaves positive potential");
    pick_in(g, closest, g.pot)
}

fn pick_in(g: &Group, closest: &[f64], mut v: f64) -> usize {
    let mut last = None;
    for &m in &g.members {
        let c = closest[m as usize];
        if c <= 0.0 {
            continue;
        }
        last = Some(m);
        if v < c {
            return m as usize;
        }
        v -= c;
    }
    last.expect("group with positive potential has a positive member") as usize
}

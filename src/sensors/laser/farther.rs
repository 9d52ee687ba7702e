//! Labelled clusters seen from farther away: the leg detector's training augmentation.
//!
//! The labelled legs of the `leg_tracker` bags all lie within 5 m of the scanner (the
//! labelling box), while the tracker follows people to `max_range_m` (8 m) and real
//! recordings have walkers at 2–8 m. A detector trained on those bags alone has never seen a
//! leg beyond 5 m, and a leg there has fewer, noisier returns: the shipped detector of before
//! gave real legs moved to 6 m a probability of 0 in the median. So every training cluster
//! (legs and non-legs alike, so that distance alone tells nothing) is also used as the same
//! object farther along its bearing: its outline (the polyline through its returns) is moved
//! away from the scanner, cut again by beams of the scanner's own angular spacing (at a random
//! phase), and given the extra range noise of the longer distance, as measured on real scans
//! (σ = 3 mm + 0.5 mm per metre, `tests/laser_noise.rs`). The same outline at range r' seen at
//! increment δ is the outline at range r seen at δ·r'/r, so this also covers coarser scanners.
//! What it does not model: incidence-angle changes, and neighbours that would join or split
//! the cluster at the new range.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// Range noise of a real scanner at range `r` (metres): 3 mm + 0.5 mm/m, measured on the
/// `leg_tracker` recordings (see `tests/laser_noise.rs`).
pub fn range_sigma_m(r: f64) -> f64 {
    0.003 + 0.0005 * r
}

/// The returns of outline `pts` (consecutive returns of one cluster, laser frame) moved
/// along its centroid's bearing to `range_m`, as a scanner of angular increment `inc_rad`
/// sees it: one return per beam that crosses the outline (the nearest crossing), beams at a
/// random phase, each range with the extra noise of the longer distance. Empty when no beam
/// crosses it.
pub fn seen_at(
    pts: &[[f64; 2]],
    range_m: f64,
    inc_rad: f64,
    rng: &mut ChaCha8Rng,
) -> Vec<[f64; 2]> {
    let c = super::legs::centroid(pts);
    let r0 = c[0].hypot(c[1]);
    if pts.len() < 2 || r0 <= 0.0 || inc_rad <= 0.0 {
        return Vec::new();
    }
    let shift = [(range_m - r0) * c[0] / r0, (range_m - r0) * c[1] / r0];
    let moved: Vec<[f64; 2]> = pts
        .iter()
        .map(|p| [p[0] + shift[0], p[1] + shift[1]])
        .collect();
    let bearings = moved.iter().map(|p| p[1].atan2(p[0]));
    let lo = bearings.clone().fold(f64::INFINITY, f64::min);
    let hi = bearings.fold(f64::NEG_INFINITY, f64::max);
    let extra = (range_sigma_m(range_m).powi(2) - range_sigma_m(r0).powi(2))
        .max(0.0)
        .sqrt();
    let noise = Normal::new(0.0, extra).expect("a finite sigma");
    let mut out = Vec::new();
    let mut a = lo + rng.gen_range(0.0..inc_rad);
    while a <= hi {
        if let Some(t) = nearest_crossing(&moved, [a.cos(), a.sin()]) {
            let t = t + noise.sample(rng);
            out.push([t * a.cos(), t * a.sin()]);
        }
        a += inc_rad;
    }
    out
}

/// Distance along the ray from the origin in direction `d` (unit) to its nearest crossing of
/// polyline `line`.
fn nearest_crossing(line: &[[f64; 2]], d: [f64; 2]) -> Option<f64> {
    let mut best: Option<f64> = None;
    for w in line.windows(2) {
        let e = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
        // t·d = w0 + s·e, by Cramer's rule.
        let den = e[0] * d[1] - e[1] * d[0];
        if den.abs() < 1e-12 {
            continue;
        }
        let t = (e[0] * w[0][1] - e[1] * w[0][0]) / den;
        let s = (d[0] * w[0][1] - d[1] * w[0][0]) / den;
        if (0.0..=1.0).contains(&s) && t > 0.0 && best.is_none_or(|b| t < b) {
            best = Some(t);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn a_flat_plate_moved_twice_as_far_keeps_its_width_and_has_half_the_returns() {
        // A 0.2 m plate across the beam at 2 m, 0.35° beams: about 16 returns.
        let inc = 0.35f64.to_radians();
        let pts: Vec<[f64; 2]> = (0..=16)
            .map(|k| [2.0, -0.1 + 0.2 * k as f64 / 16.0])
            .collect();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let far = seen_at(&pts, 4.0, inc, &mut rng);
        // 0.2 m at 4 m spans 0.05 rad: 8.2 beam spacings, so 8 or 9 returns.
        assert!((8..=9).contains(&far.len()), "{}", far.len());
        for p in &far {
            // On the plate moved 2 m along its bearing (x = 4, up to the noise).
            assert!((p[0] - 4.0).abs() < 0.03, "{p:?}");
            assert!(p[1].abs() <= 0.1 + 1e-9, "{p:?}");
        }
        let sd = (far.iter().map(|p| (p[0] - 4.0).powi(2)).sum::<f64>() / far.len() as f64).sqrt();
        let want = (range_sigma_m(4.0).powi(2) - range_sigma_m(2.0).powi(2)).sqrt();
        assert!(sd < 3.0 * want && sd > 0.2 * want, "{sd} against {want}");
    }

    #[test]
    fn a_ray_crosses_the_nearest_segment() {
        let line = [[3.0, -1.0], [3.0, 1.0], [5.0, 1.0], [5.0, -1.0]];
        assert!((nearest_crossing(&line, [1.0, 0.0]).unwrap() - 3.0).abs() < 1e-12);
        assert_eq!(nearest_crossing(&line, [-1.0, 0.0]), None);
    }
}

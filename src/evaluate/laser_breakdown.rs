//! Where an evaluation against hand annotations loses people: recall by the annotated
//! person's distance, and for the people standing and those walking (their speed from their
//! own annotations). `engage evaluate laser --recording` reports both beside CLEAR-MOT.

use std::collections::HashMap;

use serde::Serialize;

use super::laser_real::d;

/// Recall over the truth rows of one kind of motion.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct MotionPart {
    pub objects: u64,
    pub found: u64,
    pub recall: f64,
}

/// Recall of the truth rows whose distance lies in `[from_m, to_m)`.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct RangeBand {
    pub from_m: f64,
    pub to_m: f64,
    pub objects: u64,
    pub found: u64,
    pub recall: f64,
}

/// Edges of the range bands of [`super::laser_real::RealScores::recall_by_range`], metres; the last band is open.
pub const RANGE_BAND_EDGES_M: [f64; 5] = [0.0, 2.0, 4.0, 6.0, 8.0];

/// `found` over `objects`; NaN when there is nothing to count.
fn share(found: u64, objects: u64) -> f64 {
    if objects > 0 {
        found as f64 / objects as f64
    } else {
        f64::NAN
    }
}

/// Recall by range band of truth rows at distances `ranges`, found or not (`found`), both
/// per frame.
pub(super) fn recall_by_range(ranges: &[Vec<f64>], found: &[Vec<bool>]) -> Vec<RangeBand> {
    let mut bands: Vec<RangeBand> = RANGE_BAND_EDGES_M
        .iter()
        .enumerate()
        .map(|(i, &from_m)| RangeBand {
            from_m,
            to_m: RANGE_BAND_EDGES_M
                .get(i + 1)
                .copied()
                .unwrap_or(f64::INFINITY),
            ..Default::default()
        })
        .collect();
    for (r, f) in ranges.iter().flatten().zip(found.iter().flatten()) {
        let b = &mut bands[RANGE_BAND_EDGES_M
            .iter()
            .rposition(|&e| *r >= e)
            .unwrap_or(0)];
        b.objects += 1;
        b.found += u64::from(*f);
    }
    for b in &mut bands {
        b.recall = share(b.found, b.objects);
    }
    bands
}

/// An annotated person moving slower than this counts as standing (m/s).
pub const STANDING_MAX_MPS: f64 = 0.3;

/// Speed of each truth row: the person's displacement between its annotations about
/// `half_window` before and after (the nearest ones within twice that), over the time
/// between them; `None` for a row with no annotation of the person on one side.
pub(super) fn truth_speeds(rows: &[(i64, i64, [f64; 2])], half_window: i64) -> Vec<Option<f64>> {
    let mut by_person: HashMap<i64, Vec<usize>> = HashMap::new();
    for (i, r) in rows.iter().enumerate() {
        by_person.entry(r.1).or_default().push(i);
    }
    let mut out = vec![None; rows.len()];
    for idx in by_person.values() {
        for (k, &i) in idx.iter().enumerate() {
            let t = rows[i].0;
            let near = |j: &&usize| (rows[**j].0 - t).abs() <= 2 * half_window;
            let before = idx[..k]
                .iter()
                .rev()
                .filter(near)
                .min_by_key(|&&j| (t - rows[j].0 - half_window).abs());
            let after = idx[k + 1..]
                .iter()
                .filter(near)
                .min_by_key(|&&j| (rows[j].0 - t - half_window).abs());
            if let (Some(&a), Some(&b)) = (before, after) {
                let dt = (rows[b].0 - rows[a].0) as f64 / 1e9;
                out[i] = Some(d(rows[a].2, rows[b].2) / dt);
            }
        }
    }
    out
}

/// Recall of the standing and of the walking truth rows, given each row's speed (`None`: in
/// neither) and whether it was found, both per frame.
pub(super) fn recall_by_motion(
    speeds: &[Vec<Option<f64>>],
    found: &[Vec<bool>],
) -> (MotionPart, MotionPart) {
    let (mut standing, mut walking) = (MotionPart::default(), MotionPart::default());
    for (speed, found) in speeds.iter().flatten().zip(found.iter().flatten()) {
        let part = match speed {
            Some(v) if *v < STANDING_MAX_MPS => &mut standing,
            Some(_) => &mut walking,
            None => continue,
        };
        part.objects += 1;
        part.found += u64::from(*found);
    }
    for part in [&mut standing, &mut walking] {
        part.recall = share(part.found, part.objects);
    }
    (standing, walking)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn truth_speeds_by_hand() {
        // Person 1 walks 1 m/s along x, annotated every 0.25 s; person 2 stands. A row needs
        // annotations on both sides.
        let mut rows = Vec::new();
        for k in 0..9i64 {
            let t = k * 250_000_000;
            rows.push((t, 1, [k as f64 * 0.25, 0.0]));
            rows.push((t, 2, [2.0, 1.0]));
        }
        let v = truth_speeds(&rows, 500_000_000);
        for (r, v) in rows.iter().zip(&v) {
            let edge = r.0 == 0 || r.0 == 2_000_000_000;
            match (edge, v) {
                (true, None) => {}
                (false, Some(v)) if r.1 == 1 => assert!((v - 1.0).abs() < 1e-9, "{v}"),
                (false, Some(v)) => assert!(v.abs() < 1e-12),
                _ => panic!("{r:?}: {v:?}"),
            }
        }
    }

    #[test]
    fn rows_without_a_speed_are_in_neither_part() {
        let speeds = vec![vec![Some(0.1), Some(1.2), None], vec![Some(0.0)]];
        let found = vec![vec![true, false, true], vec![false]];
        let (standing, walking) = recall_by_motion(&speeds, &found);
        assert_eq!(
            (standing.objects, standing.found, walking.objects),
            (2, 1, 1)
        );
        assert!((standing.recall - 0.5).abs() < 1e-12 && walking.recall == 0.0);
    }
}

//! Unit tests of feet pairing and lone-leg pedestrians.

use super::*;

/// Feeds still foot detections with leg probability `prob` at 12.5 Hz for `secs`; returns
/// the time of the first pedestrian (seconds), if any.
fn first_pedestrian(feet_at: &[[f64; 2]], prob: f64, secs: f64, lone: bool) -> Option<f64> {
    let p = LaserParams::default();
    let (mut feet, mut peds) = (FootTracker::default(), PedestrianTracker::default());
    let info = vec![(prob, true); feet_at.len()];
    let n = (secs / 0.08).round() as i64;
    for k in 0..=n {
        let t = k * 80_000_000;
        let dt = if k == 0 { 0.0 } else { 0.08 };
        feet.step(t, dt, feet_at, &info, &p);
        peds.step(t, dt, &mut feet, &p, lone);
        if !peds.peds.is_empty() {
            return Some(t as f64 / 1e9);
        }
    }
    None
}

#[test]
fn a_lone_standing_leg_is_a_pedestrian_after_a_second_only_while_the_robot_moves() {
    let leg = [[2.0, 0.5]];
    let t = first_pedestrian(&leg, 0.9, 3.0, true).expect("a pedestrian");
    assert!((t - 1.0).abs() < 0.09, "{t}");
    // With a background model, or too little like a leg, it stays a free foot.
    assert_eq!(first_pedestrian(&leg, 0.9, 3.0, false), None);
    assert_eq!(first_pedestrian(&leg, 0.7, 3.0, true), None);
    // Two legs 0.3 m apart are a standing pair, confirmed on the two-leg path sooner
    // (its leg threshold is lower, its window shorter).
    let pair = [[2.0, 0.5], [2.0, 0.8]];
    let t = first_pedestrian(&pair, 0.7, 3.0, false).expect("a pair");
    assert!(t < 0.5, "{t}");
}

#[test]
fn leg_space_is_the_separation_across_the_walking_direction() {
    // Walking along +x, feet 0.5 m apart along x and 0.24 m across.
    let s = leg_space([1.0, 0.12], [1.5, -0.12], [1.0, 0.0]).unwrap();
    assert!((s - 0.24).abs() < 1e-12);
    // Diagonal walk: the direction (1, 1) and feet offset (0.3, 0.3) + (0.1, -0.1).
    let s = leg_space([0.0, 0.0], [0.4, 0.2], [1.0, 1.0]).unwrap();
    assert!((s - 0.2 / 2f64.sqrt()).abs() < 1e-12, "{s}");
    assert!(leg_space([0.0, 0.0], [1.0, 0.0], [0.0, 0.0]).is_none());
}

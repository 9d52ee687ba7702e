//! Unit tests of feet pairing and lone-leg pedestrians.

use super::*;
use crate::sensors::laser::tracker::DetectionInfo;

/// Feeds still foot detections with leg probability `prob` at 12.5 Hz for `secs`, new in the
/// scene from `new_after` seconds on (`None`: never); returns the time of the first
/// pedestrian (seconds), if any.
fn first_pedestrian(
    feet_at: &[[f64; 2]],
    prob: f64,
    secs: f64,
    new_after: Option<f64>,
) -> Option<f64> {
    let p = LaserParams::default();
    let (mut feet, mut peds) = (FootTracker::default(), PedestrianTracker::default());
    let n = (secs / 0.08).round() as i64;
    for k in 0..=n {
        let t = k * 80_000_000;
        let dt = if k == 0 { 0.0 } else { 0.08 };
        let info = vec![
            DetectionInfo {
                leg_prob: prob,
                fresh: true,
                new_in_scene: new_after.is_some_and(|s| t as f64 / 1e9 >= s - 1e-9),
                merged: false,
                shapeless: false,
            };
            feet_at.len()
        ];
        feet.step(t, dt, feet_at, &info, &p);
        peds.step(t, dt, &mut feet, &p);
        if !peds.peds.is_empty() {
            return Some(t as f64 / 1e9);
        }
    }
    None
}

#[test]
fn a_lone_standing_leg_is_a_pedestrian_after_a_second_new_in_the_scene() {
    let leg = [[2.0, 0.5]];
    let t = first_pedestrian(&leg, 0.9, 3.0, Some(0.0)).expect("a pedestrian");
    assert!((t - 1.0).abs() < 0.09, "{t}");
    // Known to the background model all along, or too little like a leg, it stays a free
    // foot.
    assert_eq!(first_pedestrian(&leg, 0.9, 3.0, None), None);
    assert_eq!(first_pedestrian(&leg, 0.7, 3.0, Some(0.0)), None);
    // Old for its first 0.8 s (the background knew the spot), then new: a second after that.
    let t = first_pedestrian(&leg, 0.9, 3.0, Some(0.8)).expect("a pedestrian");
    assert!((t - 1.8).abs() < 0.09, "{t}");
    // Two legs 0.3 m apart are a standing pair, confirmed on the two-leg path sooner
    // (its leg threshold is lower, its window shorter).
    let pair = [[2.0, 0.5], [2.0, 0.8]];
    let t = first_pedestrian(&pair, 0.7, 3.0, None).expect("a pair");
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

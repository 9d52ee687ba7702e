//! Tests of the simulated-corpus laser scoring ([`super::laser`]): CLEAR-MOT counted by hand.

use super::laser::*;
use crate::frames::{Person, Sample, SensorStream};
use crate::sensors::laser::{PERSON_COLUMNS, SCENE_COLUMNS};

fn stream(samples: Vec<(i64, Vec<(i64, f64, f64)>)>) -> SensorStream {
    let mut s = SensorStream::new("laser", &SCENE_COLUMNS, &PERSON_COLUMNS);
    for (t, people) in samples {
        let people: Vec<Person> = people
            .into_iter()
            .map(|(id, x, y)| Person {
                id,
                bearing_rad: None,
                distance_m: None,
                values: vec![
                    id as f64,
                    x,
                    y,
                    1.0,
                    0.0,
                    0.0,
                    0.0,
                    (x * x + y * y).sqrt(),
                    2.0,
                ],
            })
            .collect();
        s.samples.push(Sample {
            time_nanos: t,
            scene: vec![people.len() as f64],
            people,
        });
    }
    s
}

fn tp(t: i64, p: &str, x: f64, y: f64) -> TruePerson {
    TruePerson {
        time_nanos: t,
        person: p.into(),
        pos: [x, y],
        vel: [1.0, 0.0],
        returns: None,
    }
}

const C4: Counted = Counted {
    radius_m: 4.0,
    min_returns: 2,
};

#[test]
fn people_the_scan_did_not_reach_are_neither_missed_nor_false_positives() {
    // A is tracked by 1, then has one return for two scans (a track coasts on them in the
    // first, none in the second), then is seen again by track 2: a switch, against the id
    // of the last scan that counted. B never has a return and no track is near them.
    let seen = |t, p, x, n| TruePerson {
        returns: Some(n),
        ..tp(t, p, x, 0.0)
    };
    let truth = vec![
        seen(0, "A", 1.0, 12),
        seen(1, "A", 1.0, 1),
        seen(2, "A", 1.0, 1),
        seen(3, "A", 1.0, 8),
        seen(0, "B", 3.0, 0),
        seen(1, "B", 3.0, 0),
    ];
    let st = stream(vec![
        (0, vec![(1, 1.05, 0.0)]),
        (1, vec![(1, 1.1, 0.0)]),
        (2, vec![]),
        (3, vec![(2, 1.0, 0.0)]),
    ]);
    let s = score_stream(&st, &truth, C4, 0.5);
    assert_eq!(
        (
            s.objects,
            s.unseen,
            s.matched,
            s.misses,
            s.false_positives,
            s.id_switches
        ),
        (2, 4, 2, 0, 0, 1)
    );
    assert!((s.mota - 0.5).abs() < 1e-12);
    // Counting everyone (0 returns needed), the same scans have 6 objects and 3 misses.
    let all = score_stream(
        &st,
        &truth,
        Counted {
            min_returns: 0,
            ..C4
        },
        0.5,
    );
    assert_eq!((all.objects, all.unseen, all.misses), (6, 0, 3));
}

#[test]
fn clear_mot_counts_by_hand() {
    // Scan 0: A matched by track 1 (0.1 m off). Scan 1: A matched by track 2 (switch),
    // track 1 a false positive. Scan 2: A missed; B at 5 m (outside) matched, not counted;
    // track 3 at 6 m unmatched (outside: no false positive).
    let truth = vec![
        tp(0, "A", 1.0, 0.0),
        tp(1, "A", 1.1, 0.0),
        tp(2, "A", 1.2, 0.0),
        tp(2, "B", 5.0, 0.0),
    ];
    let st = stream(vec![
        (0, vec![(1, 1.1, 0.0)]),
        (1, vec![(1, 2.0, 0.0), (2, 1.1, 0.0)]),
        (2, vec![(3, 6.0, 0.0), (4, 5.0, 0.1)]),
    ]);
    let s = score_stream(&st, &truth, C4, 0.5);
    assert_eq!(
        (
            s.objects,
            s.matched,
            s.misses,
            s.false_positives,
            s.id_switches
        ),
        (3, 2, 1, 1, 1)
    );
    assert!((s.mota - (1.0 - 3.0 / 3.0)).abs() < 1e-12);
    assert!((s.position_rmse_m - (0.01f64 / 2.0).sqrt()).abs() < 1e-12);
    assert_eq!(s.true_tracks, 1);
    assert_eq!(s.id_switches_per_true_track, 1.0);
    assert_eq!(s.speed_rmse_mps, 0.0);
}

#[test]
fn leaving_the_room_starts_a_new_trajectory() {
    // A: track 1, then out of the room for 5 s, back with track 2 (a new trajectory, not a
    // switch); then track 3 after a gap of 0.5 s only (a switch).
    let s = |k: i64| k * 80_000_000;
    let truth = vec![
        tp(s(0), "A", 1.0, 0.0),
        tp(s(1), "A", 1.0, 0.0),
        tp(s(70), "A", 1.0, 0.0),
        tp(s(71), "A", 1.0, 0.0),
        tp(s(78), "A", 1.0, 0.0),
    ];
    let st = stream(vec![
        (s(0), vec![(1, 1.0, 0.0)]),
        (s(1), vec![(1, 1.0, 0.0)]),
        (s(70), vec![(2, 1.0, 0.0)]),
        (s(71), vec![(2, 1.0, 0.0)]),
        (s(78), vec![(3, 1.0, 0.0)]),
    ]);
    let r = score_stream(&st, &truth, C4, 0.5);
    assert_eq!((r.true_tracks, r.id_switches, r.reentry_new_ids), (2, 1, 1));
    assert!((r.mota - (1.0 - 1.0 / 5.0)).abs() < 1e-12);
    assert_eq!(r.id_switches_per_true_track, 0.5);
}

#[test]
fn a_kept_correspondence_beats_a_closer_newcomer() {
    // Track 1 follows A; at scan 1 track 2 is closer but track 1 is still inside the gate.
    let truth = vec![tp(0, "A", 1.0, 0.0), tp(1, "A", 1.0, 0.0)];
    let st = stream(vec![
        (0, vec![(1, 1.0, 0.0)]),
        (1, vec![(1, 1.4, 0.0), (2, 1.0, 0.05)]),
    ]);
    let s = score_stream(&st, &truth, C4, 0.5);
    assert_eq!((s.id_switches, s.false_positives, s.matched), (0, 1, 2));
}

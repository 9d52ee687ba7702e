//! Hand-built sessions with known label boundaries.

use std::path::Path;

use crate::catalogue::Label;
use crate::recording::msgs::{Header, Touch};
use crate::recording::notes::{Door, Note, NoteEvent, Task};
use crate::recording::{RecordingWriter, SessionInfo, Topics, WriterOptions};
use crate::table::{Column, Table};

use super::*;

const FRAME: i64 = 80_000_000;
const S: i64 = 1_000_000_000;

/// Frames every 80 ms from 0 to `end_s`; `at(t_s)` gives the target's (track id, x, y) or
/// `None` when nobody is tracked.
fn frames(session: &str, end_s: f64, at: impl Fn(f64) -> Option<(i64, f64, f64)>) -> Table {
    let n = (end_s * 12.5) as usize + 1;
    let times: Vec<i64> = (0..n as i64).map(|i| i * FRAME).collect();
    let (mut nb, mut id, mut x, mut y, mut d) = (vec![], vec![], vec![], vec![], vec![]);
    for &t in &times {
        match at(t as f64 / 1e9) {
            Some((k, px, py)) => {
                nb.push(1.0);
                id.push(k as f64);
                x.push(px);
                y.push(py);
                d.push(px.hypot(py));
            }
            None => {
                for v in [&mut nb, &mut id, &mut x, &mut y, &mut d] {
                    v.push(0.0);
                }
            }
        }
    }
    let mut t = Table::new();
    t.push("session", Column::Str(vec![session.to_string(); n]));
    t.push("time_nanos", Column::Int(times));
    t.push("nb_pedestrians", Column::Num(nb));
    t.push("cible_id", Column::Num(id));
    t.push("cible_x", Column::Num(x));
    t.push("cible_y", Column::Num(y));
    t.push("cible_dist", Column::Num(d));
    t
}

fn note(t_s: f64, who: &str, event: NoteEvent) -> Note {
    Note {
        time_nanos: (t_s * 1e9).round() as i64,
        participant: who.into(),
        event,
        text: String::new(),
    }
}

/// Runs of equal labels as (label, first frame, end frame exclusive).
fn runs(labels: &[Label]) -> Vec<(Label, usize, usize)> {
    let mut out: Vec<(Label, usize, usize)> = Vec::new();
    for (i, &l) in labels.iter().enumerate() {
        match out.last_mut() {
            Some(r) if r.0 == l => r.2 = i + 1,
            _ => out.push((l, i, i + 1)),
        }
    }
    out
}

/// Nobody until 10 s; stands at 4 m until 12 s; walks straight in at 0.85 m/s to 0.6 m
/// (16 s); touches every second from 17 s to 46 s; walks straight out at 1 m/s from 47 s
/// and is gone after 51 s. The notes are 1.5 s late on the enter and 2 s late on the leave.
fn straight_session() -> (Table, Vec<i64>, Vec<Note>) {
    let f = frames("s1", 70.0, |t| {
        let x = if t < 10.0 {
            return None;
        } else if t < 12.0 {
            4.0
        } else if t < 16.0 {
            4.0 - 0.85 * (t - 12.0)
        } else if t < 47.0 {
            0.6
        } else if t <= 51.0 {
            0.6 + (t - 47.0)
        } else {
            return None;
        };
        Some((7, x, 0.0))
    });
    let touches: Vec<i64> = (17..=46).map(|s| s * S).collect();
    let notes = vec![
        note(0.0, "", NoteEvent::SessionStart),
        note(11.5, "P01", NoteEvent::Enter(Door::A)),
        note(12.5, "P01", NoteEvent::TaskAsked(Task::Interact)),
        note(47.5, "P01", NoteEvent::TaskDone(Task::Interact)),
        note(53.0, "P01", NoteEvent::Leave(Door::A)),
        note(70.0, "", NoteEvent::SessionEnd),
    ];
    (f, touches, notes)
}

#[test]
fn straight_approach_gives_the_expected_boundaries() {
    let (f, touches, notes) = straight_session();
    let l = label_session(&f, &touches, &notes, &LabelParams::default()).unwrap();
    // Entry refined from the note (11.5 s) to the first laser detection (10.0 s = frame 125);
    // the approach starts at 12.16 s (frame 152), the first frame whose last 0.4 s moved more
    // than 0.08 m (0.2 m/s) at 0.85 m/s; interact 17.04 s (first frame at or after 17 s) to
    // 46.00 s; the track ends at 51.04 s (frame 638, first untracked), which less the 0.9 s
    // of tracker coasting is 50.14 s: leave to 50.08 s (frame 626), and the exit note (53 s)
    // is refined to 50.14 s, so the room is empty from frame 627 (50.16 s).
    assert_eq!(
        runs(&l.labels),
        vec![
            (Label::NoOne, 0, 125),
            (Label::SomeoneAround, 125, 152),
            (Label::WillInteract, 152, 213),
            (Label::Interact, 213, 576),
            (Label::LeaveInteract, 576, 627),
            (Label::NoOne, 627, 876),
        ]
    );
    assert_eq!(
        l.refinements,
        vec![
            (11_500_000_000, 10 * S),
            (53 * S, 638 * FRAME - 900_000_000)
        ]
    );
    assert!(l.contradictions.is_empty(), "{:?}", l.contradictions);
    assert_eq!(l.episodes.len(), 1);
    let e = &l.episodes[0];
    assert_eq!(
        (
            e.episode.first_touch_nanos,
            e.episode.last_touch_nanos,
            e.episode.touches
        ),
        (17 * S, 46 * S, 30)
    );
    assert_eq!(e.participant, "P01");
    assert_eq!(e.approach_start_nanos, Some(152 * FRAME));
    assert_eq!(e.approach_end, approach::PathEnd::Stopped);
    assert_eq!(e.leave_end_nanos, Some(626 * FRAME));
    assert_eq!(e.leave_end, approach::PathEnd::Lost);
    assert_eq!(l.participants[124], "");
    assert_eq!(l.participants[125], "P01");
    assert_eq!(l.participants[626], "P01");
    assert_eq!(l.participants[627], "");
    assert_eq!(l.target_participant[151], "");
    assert_eq!(l.target_participant[152], "P01");
    assert_eq!(l.target_participant[626], "P01");
}

#[test]
fn a_wanderer_gets_only_the_final_approach() {
    // Enters at 5 s, crosses the room at 3 m (0.4 m/s sideways), sits at (3, 2) from 15 s
    // to 25 s, then walks straight at the robot at 0.9 m/s to 0.8 m and touches from 29 s.
    let d0 = 3.0f64.hypot(2.0);
    let f = frames("s2", 60.0, |t| {
        let (x, y) = if t < 5.0 {
            return None;
        } else if t < 15.0 {
            (3.0, -2.0 + 0.4 * (t - 5.0))
        } else if t < 25.0 {
            (3.0, 2.0)
        } else {
            let d = (d0 - 0.9 * (t - 25.0)).max(0.8);
            (3.0 * d / d0, 2.0 * d / d0)
        };
        Some((3, x, y))
    });
    let touches: Vec<i64> = (29..=40).map(|s| s * S).collect();
    let notes = vec![
        note(5.0, "P02", NoteEvent::Enter(Door::B)),
        note(26.0, "P02", NoteEvent::TaskAsked(Task::Interact)),
    ];
    let l = label_session(&f, &touches, &notes, &LabelParams::default()).unwrap();
    let r = runs(&l.labels);
    // Will from 25.12 s (frame 314: the first frame whose last 0.4 s moved more than
    // 0.08 m at 0.9 m/s) to the first touch frame 29.04 s (363); nothing of the crossing or
    // the sitting.
    assert_eq!(r[0], (Label::NoOne, 0, 63));
    assert_eq!(r[1], (Label::SomeoneAround, 63, 314));
    assert_eq!(r[2], (Label::WillInteract, 314, 363));
    assert_eq!(r[3], (Label::Interact, 363, 501));
    assert_eq!(l.episodes[0].approach_end, approach::PathEnd::Stopped);
    // The person stays seated at the robot after the last touch: 10 s of dwell is leave.
    assert_eq!(r[4].0, Label::LeaveInteract);
    assert_eq!(l.episodes[0].leave_end, approach::PathEnd::Dwell);
    assert_eq!(l.episodes[0].participant, "P02");
}

#[test]
fn overrides_apply_last_and_mark_contradictions_reviewed() {
    let (f, mut touches, notes) = straight_session();
    touches.push(S); // nobody is in the room at 1 s (a lone touch, 16 s before the others)
    let mut l = label_session(&f, &touches, &notes, &LabelParams::default()).unwrap();
    assert_eq!(l.contradictions.len(), 1);
    assert_eq!(l.contradictions[0].kind, ContradictionKind::TouchWithNobody);
    assert_eq!(l.contradictions[0].time_nanos, S);
    let text = "session,start_s,end_s,label\n# a reviewed span\ns1,20.0,21.0,someone_around\nother,0,1,no_one\ns1,0.5,1.5,no_one\n";
    let o = parse_overrides(text, Path::new("o.csv")).unwrap();
    assert_eq!(o.len(), 3);
    assert_eq!(o[0].line, 3);
    let before = l.labels.clone();
    let (changed, reviewed) = apply_overrides("s1", &mut l, &o);
    // 20.00 s .. 21.00 s inclusive is frames 250..=262, interact before.
    assert!(before[250..=262].iter().all(|&x| x == Label::Interact));
    assert!(l.labels[250..=262]
        .iter()
        .all(|&x| x == Label::SomeoneAround));
    assert_eq!(l.labels[249], Label::Interact);
    assert_eq!(l.labels[263], Label::Interact);
    assert_eq!(changed, 13);
    assert_eq!(reviewed.len(), 1);
    assert!(l.contradictions.is_empty());
    assert!(l.target_participant[250].is_empty());
    assert_eq!(l.target_participant[249], "P01");

    let e = parse_overrides(
        "session,start_s,end_s,label\ns1,5,4,interact\n",
        Path::new("o.csv"),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("o.csv:2") && e.contains("before start_s"), "{e}");
    let e = parse_overrides(
        "session,start_s,end_s,label\ns1,1,4,dancing\n",
        Path::new("o.csv"),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("o.csv:2") && e.contains("dancing"), "{e}");
}

#[test]
fn contradictions_are_found_with_their_times() {
    let (f, touches, _) = straight_session();
    let notes = vec![
        note(11.5, "P01", NoteEvent::Enter(Door::A)),
        note(12.5, "P01", NoteEvent::TaskAsked(Task::Interact)),
        note(47.5, "P01", NoteEvent::TaskDone(Task::Interact)),
        note(53.0, "P01", NoteEvent::Leave(Door::A)),
        // Out of order, and a second interact task with no touch.
        note(52.0, "P03", NoteEvent::Enter(Door::C)),
        note(54.0, "P03", NoteEvent::TaskAsked(Task::Interact)),
        note(60.0, "P03", NoteEvent::TaskDone(Task::Interact)),
        note(61.0, "P03", NoteEvent::TaskDone(Task::Sink)),
        note(65.0, "P03", NoteEvent::Leave(Door::C)),
        note(66.0, "P03", NoteEvent::Leave(Door::C)),
    ];
    let l = label_session(&f, &touches, &notes, &LabelParams::default()).unwrap();
    let got: Vec<(ContradictionKind, i64, &str)> = l
        .contradictions
        .iter()
        .map(|c| (c.kind, c.time_nanos, c.participant.as_str()))
        .collect();
    assert_eq!(
        got,
        vec![
            (ContradictionKind::NotesOutOfOrder, 52 * S, "P03"),
            (ContradictionKind::InteractWithoutTouches, 60 * S, "P03"),
            (ContradictionKind::NotesOutOfOrder, 61 * S, "P03"),
            (ContradictionKind::NotesOutOfOrder, 66 * S, "P03"),
        ]
    );
    // P03 is in the room from 52 s to 65 s: someone_around after P01 left at 51.04 s.
    assert_eq!(l.labels[(55 * S / FRAME) as usize], Label::SomeoneAround);
    assert_eq!(l.participants[(55 * S / FRAME) as usize], "P03");
}

#[test]
fn overlapping_episodes_are_reported_and_cut() {
    // Two bursts of touches 16 s apart with the target walking away and back in between.
    let f = frames("s4", 60.0, |t| {
        let x = if t < 20.0 {
            0.6
        } else if t < 28.0 {
            0.6 + 0.4 * (t - 20.0)
        } else if t < 36.0 {
            3.8 - 0.4 * (t - 28.0)
        } else {
            0.6
        };
        Some((1, x, 0.0))
    });
    let mut touches: Vec<i64> = (10..=20).map(|s| s * S).collect();
    touches.extend((36..=45).map(|s| s * S));
    let notes = vec![note(0.0, "P01", NoteEvent::Enter(Door::A))];
    // An arrival zone covering the whole room accepts every frame between the episodes.
    let p = LabelParams {
        arrival_zone_m: 5.0,
        max_dwell_s: 30.0,
        ..LabelParams::default()
    };
    let l = label_session(&f, &touches, &notes, &p).unwrap();
    assert_eq!(l.episodes.len(), 2);
    let c: Vec<_> = l
        .contradictions
        .iter()
        .map(|c| (c.kind, c.time_nanos))
        .collect();
    assert_eq!(
        c,
        vec![(ContradictionKind::OverlappingEpisodes, 251 * FRAME)]
    );
    // The approach keeps its frames (back to the first frame after the last touch at 20 s);
    // the path away is left with none.
    assert_eq!(l.episodes[1].approach_start_nanos, Some(251 * FRAME));
    assert_eq!(l.episodes[0].leave_end_nanos, None);
    let defaults = label_session(&f, &touches, &notes, &LabelParams::default()).unwrap();
    assert!(
        defaults.contradictions.is_empty(),
        "{:?}",
        defaults.contradictions
    );
    // With the defaults the turn at 28 s ends the leave and starts the approach.
    assert_eq!(defaults.episodes[0].leave_end, approach::PathEnd::Turned);
    let i28 = (28 * S / FRAME) as usize;
    assert_eq!(defaults.labels[i28 - 10], Label::LeaveInteract);
    assert_eq!(defaults.labels[i28 + 10], Label::WillInteract);
}

fn write_corpus(dir: &Path) {
    let (f, touches, notes) = straight_session();
    f.write_parquet(&dir.join("frames").join("s1.parquet"))
        .unwrap();
    let topics = Topics::default();
    let mut w = RecordingWriter::create(
        &dir.join("recordings").join("s1.mcap"),
        &WriterOptions::default(),
    )
    .unwrap();
    w.write_session(&SessionInfo {
        session_id: "s1".into(),
        scenario: 2,
        participants: vec!["P01".into()],
        kinect_clock_offset_nanos: 0,
        start_nanos: 0,
        end_nanos: 70 * S,
    })
    .unwrap();
    w.write_notes(&notes).unwrap();
    for &t in &touches {
        w.write(
            &topics.touches,
            t,
            &Touch {
                header: Header::new(t, "tablet"),
                x: 0.5,
                y: 0.5,
            },
        )
        .unwrap();
    }
    w.finish().unwrap();
}

#[test]
fn corpus_five_and_three_classes_with_review_sheets() {
    let dir = tempfile::tempdir().unwrap();
    write_corpus(dir.path());
    let s = label_corpus(dir.path(), &LabelParams::default(), None, false).unwrap();
    assert_eq!(s.rows, 876);
    assert_eq!(s.unresolved(), 0);
    let t = Table::read(&dir.path().join("corpus.parquet")).unwrap();
    let labels = t.texts("label").unwrap();
    assert_eq!(
        labels.iter().filter(|l| *l == "interact").count(),
        576 - 213
    );
    assert_eq!(t.texts("scenario").unwrap()[0], "2");
    assert_eq!(t.texts("participants").unwrap()[200], "P01");
    assert_eq!(t.texts("target_participant").unwrap()[200], "P01");
    assert_eq!(
        t.metadata.get("label_params_hash").unwrap(),
        &LabelParams::default().hash()
    );
    assert!(t.metadata.contains_key("engage_version"));
    let svg = std::fs::read_to_string(dir.path().join("review").join("s1.svg")).unwrap();
    assert!(
        svg.contains("P01 enter A") && svg.contains("will_interact (61)"),
        "review sheet text"
    );
    assert!(roxmltree::Document::parse(&svg).is_ok());
    let png = std::fs::read(dir.path().join("review").join("s1.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");

    let s3 = label_corpus(dir.path(), &LabelParams::default(), None, true).unwrap();
    assert_eq!(s3.out, dir.path().join("corpus3.parquet"));
    let t3 = Table::read(&s3.out).unwrap();
    assert_eq!(t3.n_rows(), 876 - (576 - 213));
    let l3 = t3.texts("label").unwrap();
    assert!(!l3.iter().any(|l| l == "interact" || l == "leave_interact"));
    // The 51 leave frames are someone_around now, next to the 27 that were already.
    assert_eq!(
        l3.iter().filter(|l| *l == "someone_around").count(),
        27 + 51
    );
    assert_eq!(l3.iter().filter(|l| *l == "will_interact").count(), 61);
}

/// Position along `pts` walked at `speed` m/s from `t0`; the last point after the end.
fn along(pts: &[(f64, f64)], t0: f64, speed: f64, t: f64) -> (f64, f64) {
    let mut left = (t - t0).max(0.0) * speed;
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        if left <= len {
            let f = left / len;
            return (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1));
        }
        left -= len;
    }
    *pts.last().unwrap()
}

#[test]
fn a_way_out_round_the_robot_is_one_leave() {
    // After the last touch at 20 s the player stands 1 s, then walks at 1 m/s past the
    // robot's side to a door behind it: sideways at about 1.5 m, never straight away.
    let pts: [(f64, f64); 4] = [(0.7, 0.1), (0.9, 1.3), (-0.6, 1.45), (-1.8, 1.45)];
    let total: f64 = pts
        .windows(2)
        .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
        .sum();
    let f = frames("s5", 40.0, |t| {
        let (x, y) = along(&pts, 21.0, 1.0, t);
        // The laser loses the player at the door line (x = -1).
        (x > -1.0 && t < 21.0 + total).then_some((4, x, y))
    });
    let touches: Vec<i64> = (10..=20).map(|s| s * S).collect();
    let notes = vec![
        note(0.0, "P01", NoteEvent::Enter(Door::A)),
        note(28.0, "P01", NoteEvent::Leave(Door::A)),
    ];
    let l = label_session(&f, &touches, &notes, &LabelParams::default()).unwrap();
    let ids = f.numbers("cible_id").unwrap();
    let gone = (0..ids.len()).rev().find(|&i| ids[i] != 0.0).unwrap() + 1;
    // The path ends 0.9 s (tracker coasting) before the first untracked frame.
    let leave_last = l
        .time_nanos
        .partition_point(|&t| t < l.time_nanos[gone] - 900_000_000)
        - 1;
    assert_eq!(l.episodes[0].leave_end, approach::PathEnd::Lost);
    assert_eq!(
        l.episodes[0].leave_end_nanos,
        Some(leave_last as i64 * FRAME)
    );
    assert!(l.labels[251..=leave_last]
        .iter()
        .all(|&x| x == Label::LeaveInteract));
    // The room is empty right after (the leave note, 4 s late, is refined the same way).
    assert_eq!(l.labels[leave_last + 1], Label::NoOne);
}

//! Who is in the room, from the experimenter's notes: each participant is present from an
//! `enter` to the next `leave` (from the session start when their first such note is a
//! `leave`; the whole session when they have only task notes). The note-taker is a few
//! seconds off, so every time the room becomes empty or occupied the boundary is moved to
//! where the laser's pedestrian count changes within `note_slack_s` of the note, when the
//! laser shows the change clearly there. Also reads the `interact` tasks (ask, done).

use std::collections::BTreeMap;

use crate::recording::notes::{Note, NoteEvent, Task};

use super::contradictions::{Contradiction, ContradictionKind};
use super::params::{nanos, LabelParams};
use super::track::Track;

/// One stay of one participant in the room: `enter_nanos <= t < leave_nanos`
/// (`i64::MIN` / `i64::MAX` when open at the session's start / end).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Presence {
    pub participant: String,
    pub enter_nanos: i64,
    pub leave_nanos: i64,
}

impl Presence {
    pub fn contains(&self, t: i64) -> bool {
        self.enter_nanos <= t && t < self.leave_nanos
    }
}

/// An `interact` task from the notes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InteractTask {
    pub participant: String,
    pub asked_nanos: i64,
    /// `None` when the notes never say it was done.
    pub done_nanos: Option<i64>,
}

/// What the notes say, and where they contradict themselves.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NotesReading {
    pub presence: Vec<Presence>,
    pub tasks: Vec<InteractTask>,
    pub contradictions: Vec<Contradiction>,
}

fn contradiction(kind: ContradictionKind, n: &Note, detail: String) -> Contradiction {
    Contradiction {
        kind,
        time_nanos: n.time_nanos,
        participant: n.participant.clone(),
        detail,
    }
}

/// Reads presence and interact tasks from the notes (any order; out-of-order notes are
/// reported and then read in time order).
pub fn read_notes(notes: &[Note]) -> NotesReading {
    let mut out = NotesReading::default();
    for (i, w) in notes.windows(2).enumerate() {
        if w[1].time_nanos < w[0].time_nanos {
            out.contradictions.push(contradiction(
                ContradictionKind::NotesOutOfOrder,
                &w[1],
                format!(
                    "note {} is before the previous note ({:.3} s)",
                    i + 2,
                    w[0].time_nanos as f64 / 1e9
                ),
            ));
        }
    }
    let mut sorted: Vec<&Note> = notes.iter().collect();
    sorted.sort_by_key(|n| n.time_nanos);
    #[derive(Default)]
    struct State {
        inside: Option<i64>,
        seen_door: bool,
        open_tasks: BTreeMap<Task, i64>,
    }
    let mut state: BTreeMap<String, State> = BTreeMap::new();
    for n in sorted {
        if n.participant.is_empty() {
            continue;
        }
        let s = state.entry(n.participant.clone()).or_default();
        let t = n.time_nanos;
        match n.event {
            NoteEvent::Enter(_) => {
                if let Some(e) = s.inside {
                    let detail = format!(
                        "enter while already in the room (entered at {:.3} s)",
                        e as f64 / 1e9
                    );
                    out.contradictions.push(contradiction(
                        ContradictionKind::NotesOutOfOrder,
                        n,
                        detail,
                    ));
                } else {
                    s.inside = Some(t);
                }
                s.seen_door = true;
            }
            NoteEvent::Leave(_) => {
                match s.inside.take() {
                    Some(e) => out.presence.push(Presence {
                        participant: n.participant.clone(),
                        enter_nanos: e,
                        leave_nanos: t,
                    }),
                    None if !s.seen_door => out.presence.push(Presence {
                        participant: n.participant.clone(),
                        enter_nanos: i64::MIN,
                        leave_nanos: t,
                    }),
                    None => out.contradictions.push(contradiction(
                        ContradictionKind::NotesOutOfOrder,
                        n,
                        "leave without being in the room".into(),
                    )),
                }
                s.seen_door = true;
            }
            NoteEvent::TaskAsked(task) => {
                if let Some(prev) = s.open_tasks.insert(task, t) {
                    if task == Task::Interact {
                        out.tasks.push(InteractTask {
                            participant: n.participant.clone(),
                            asked_nanos: prev,
                            done_nanos: None,
                        });
                    }
                    let detail = format!(
                        "task {} asked again before the one asked at {:.3} s was done",
                        task.as_str(),
                        prev as f64 / 1e9
                    );
                    let kind = if task == Task::Interact {
                        ContradictionKind::OverlappingEpisodes
                    } else {
                        ContradictionKind::NotesOutOfOrder
                    };
                    out.contradictions.push(contradiction(kind, n, detail));
                }
            }
            NoteEvent::TaskDone(task) => match s.open_tasks.remove(&task) {
                Some(a) => {
                    if task == Task::Interact {
                        out.tasks.push(InteractTask {
                            participant: n.participant.clone(),
                            asked_nanos: a,
                            done_nanos: Some(t),
                        });
                    }
                }
                None => out.contradictions.push(contradiction(
                    ContradictionKind::NotesOutOfOrder,
                    n,
                    format!("task_done {} without a task_asked before it", task.as_str()),
                )),
            },
            NoteEvent::SessionStart | NoteEvent::SessionEnd | NoteEvent::Comment => {}
        }
    }
    for (who, s) in state {
        if let Some(e) = s.inside {
            out.presence.push(Presence {
                participant: who.clone(),
                enter_nanos: e,
                leave_nanos: i64::MAX,
            });
        } else if !s.seen_door {
            out.presence.push(Presence {
                participant: who.clone(),
                enter_nanos: i64::MIN,
                leave_nanos: i64::MAX,
            });
        }
        if let Some(&a) = s.open_tasks.get(&Task::Interact) {
            out.tasks.push(InteractTask {
                participant: who,
                asked_nanos: a,
                done_nanos: None,
            });
        }
    }
    out.presence
        .sort_by(|a, b| (a.enter_nanos, &a.participant).cmp(&(b.enter_nanos, &b.participant)));
    out.tasks
        .sort_by(|a, b| (a.asked_nanos, &a.participant).cmp(&(b.asked_nanos, &b.participant)));
    out.contradictions.sort_by_key(|c| (c.time_nanos, c.kind));
    out
}

/// Stretches of time with somebody in the room: merged presence, as (start, end, members).
fn blocks(presence: &[Presence]) -> Vec<(i64, i64, Vec<usize>)> {
    let mut idx: Vec<usize> = (0..presence.len())
        .filter(|&i| presence[i].enter_nanos < presence[i].leave_nanos)
        .collect();
    idx.sort_by_key(|&i| presence[i].enter_nanos);
    let mut out: Vec<(i64, i64, Vec<usize>)> = Vec::new();
    for i in idx {
        let r = &presence[i];
        match out.last_mut() {
            Some(b) if r.enter_nanos <= b.1 => {
                b.1 = b.1.max(r.leave_nanos);
                b.2.push(i);
            }
            _ => out.push((r.enter_nanos, r.leave_nanos, vec![i])),
        }
    }
    out
}

/// A room boundary moved by the laser: (note time, refined time).
pub type Refinement = (i64, i64);

/// Moves each time the room becomes occupied or empty to where the laser's pedestrian
/// count changes, within `note_slack_s` of the note (and halfway to the neighbouring
/// boundaries). The change point minimises the frames that disagree with "empty on one
/// side, occupied on the other"; it needs `refine_min_frames` agreeing frames on each side,
/// else the note's time is kept. Returns the boundaries moved.
pub fn refine_with_laser(
    presence: &mut [Presence],
    track: &Track,
    p: &LabelParams,
) -> Vec<Refinement> {
    let bl = blocks(presence);
    // (time, is_entry, block index)
    let mut bounds: Vec<(i64, bool, usize)> = Vec::new();
    for (k, b) in bl.iter().enumerate() {
        if b.0 != i64::MIN {
            bounds.push((b.0, true, k));
        }
        if b.1 != i64::MAX {
            bounds.push((b.1, false, k));
        }
    }
    let slack = nanos(p.note_slack_s);
    let mut moved = Vec::new();
    for (j, &(b, entry, k)) in bounds.iter().enumerate() {
        let lo = if j > 0 {
            b - (b - bounds[j - 1].0) / 2
        } else {
            i64::MIN
        };
        let hi = if j + 1 < bounds.len() {
            b + (bounds[j + 1].0 - b) / 2
        } else {
            i64::MAX
        };
        let (w0, w1) = ((b - slack).max(lo), (b + slack).min(hi));
        // Keep the order of the block's other enter/leave times.
        let members = &bl[k].2;
        let (w0, w1) = if entry {
            let inner = members
                .iter()
                .flat_map(|&m| [presence[m].leave_nanos, presence[m].enter_nanos])
                .filter(|&t| t > b)
                .min()
                .unwrap_or(i64::MAX);
            (w0, w1.min(inner - 1))
        } else {
            let inner = members
                .iter()
                .flat_map(|&m| [presence[m].enter_nanos, presence[m].leave_nanos])
                .filter(|&t| t < b)
                .max()
                .unwrap_or(i64::MIN);
            (w0.max(inner + 1), w1)
        };
        if w1 <= w0 {
            continue;
        }
        let a = track.first_at_or_after(w0);
        let z = track.time_nanos.partition_point(|&t| t <= w1);
        // The laser count drops to zero only once the tracker stops coasting.
        let shift = |t: i64| {
            if entry {
                t
            } else {
                (t - nanos(p.track_coast_s)).max(w0)
            }
        };
        if let Some(t_new) = change_point(track, a, z, entry, b, p.refine_min_frames).map(shift) {
            if t_new != b {
                for &m in members {
                    if entry && presence[m].enter_nanos == b {
                        presence[m].enter_nanos = t_new;
                    }
                    if !entry && presence[m].leave_nanos == b {
                        presence[m].leave_nanos = t_new;
                    }
                }
                moved.push((b, t_new));
            }
        }
    }
    moved
}

/// Best change point among frames `a..z`: the time of the first frame on the occupied
/// (entry) or empty (exit) side.
fn change_point(
    track: &Track,
    a: usize,
    z: usize,
    entry: bool,
    note: i64,
    min_frames: usize,
) -> Option<i64> {
    if z <= a {
        return None;
    }
    let occ: Vec<bool> = (a..z).map(|i| track.nb_pedestrians[i] > 0.5).collect();
    let n = occ.len();
    // before[j]: occupied frames among the first j.
    let mut before = vec![0usize; n + 1];
    for j in 0..n {
        before[j + 1] = before[j] + occ[j] as usize;
    }
    let total = before[n];
    let mut best: Option<(usize, i64, usize)> = None;
    for (j, &occ_before) in before.iter().enumerate().take(n).skip(1) {
        let occ_after = total - occ_before;
        let (empty_before, empty_after) = (j - occ_before, (n - j) - occ_after);
        let (agree_before, agree_after, cost) = if entry {
            (empty_before, occ_after, occ_before + empty_after)
        } else {
            (occ_before, empty_after, empty_before + occ_after)
        };
        if agree_before < min_frames || agree_after < min_frames {
            continue;
        }
        let t = track.time_nanos[a + j];
        let key = (cost, (t - note).abs(), j);
        if best.is_none_or(|b| (key.0, key.1) < (b.0, b.1)) {
            best = Some(key);
        }
    }
    best.map(|(_, _, j)| track.time_nanos[a + j])
}

/// Comma-separated, sorted ids of the participants present at `t`.
pub fn present_at(presence: &[Presence], t: i64) -> String {
    let mut who: Vec<&str> = presence
        .iter()
        .filter(|r| r.contains(t))
        .map(|r| r.participant.as_str())
        .collect();
    who.sort_unstable();
    who.dedup();
    who.join(",")
}

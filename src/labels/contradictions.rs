//! Contradictions between the notes, the touches and the tracks: reported per session with
//! their times so that an expert can check them on the review sheet. An override covering a
//! contradiction's time marks it as reviewed.

use std::fmt;

use serde::Serialize;

use super::episodes::TouchEpisode;
use super::occupancy::{InteractTask, Presence};
use super::params::{nanos, LabelParams};

/// What disagrees.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ContradictionKind {
    /// A tablet touch while the notes say nobody is in the room.
    TouchWithNobody,
    /// Two episodes whose direct paths overlap, or one participant's interact tasks overlapping.
    OverlappingEpisodes,
    /// Notes not in time order, or events that cannot follow each other (a leave without an
    /// enter, a task done that was not asked).
    NotesOutOfOrder,
    /// A `task_done interact` with no touch between its ask and itself.
    InteractWithoutTouches,
}

impl ContradictionKind {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::TouchWithNobody => "touch_with_nobody",
            Self::OverlappingEpisodes => "overlapping_episodes",
            Self::NotesOutOfOrder => "notes_out_of_order",
            Self::InteractWithoutTouches => "interact_without_touches",
        }
    }
}

/// One contradiction, at a robot-clock time.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Contradiction {
    pub kind: ContradictionKind,
    pub time_nanos: i64,
    /// The participant concerned, empty when none.
    pub participant: String,
    pub detail: String,
}

impl fmt::Display for Contradiction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{:.3} s {}",
            self.time_nanos as f64 / 1e9,
            self.kind.as_str()
        )?;
        if !self.participant.is_empty() {
            write!(f, " ({})", self.participant)?;
        }
        write!(f, ": {}", self.detail)
    }
}

/// Touches at which no participant was in the room, per the notes, within the note slack.
pub fn touches_with_nobody(
    touches_nanos: &[i64],
    presence: &[Presence],
    p: &LabelParams,
) -> Vec<Contradiction> {
    let slack = nanos(p.note_slack_s);
    let mut out: Vec<Contradiction> = Vec::new();
    let mut sorted = touches_nanos.to_vec();
    sorted.sort_unstable();
    for t in sorted {
        let someone = presence
            .iter()
            .any(|r| r.enter_nanos - slack <= t && t <= r.leave_nanos.saturating_add(slack));
        // One report per run of such touches is enough for a reviewer.
        let continues = out
            .last()
            .is_some_and(|c| t - c.time_nanos < nanos(p.episode_gap_s));
        if !someone && !continues {
            out.push(Contradiction {
                kind: ContradictionKind::TouchWithNobody,
                time_nanos: t,
                participant: String::new(),
                detail: "tablet touched while the notes say the room is empty".into(),
            });
        }
    }
    out
}

/// Interact tasks the notes say were done, with no touch episode between ask and done.
pub fn interact_without_touches(
    tasks: &[InteractTask],
    episodes: &[TouchEpisode],
    p: &LabelParams,
) -> Vec<Contradiction> {
    let slack = nanos(p.note_slack_s);
    tasks
        .iter()
        .filter_map(|task| {
            let done = task.done_nanos?;
            let touched = episodes.iter().any(|e| {
                e.first_touch_nanos <= done + slack
                    && e.last_touch_nanos >= task.asked_nanos - slack
            });
            (!touched).then(|| Contradiction {
                kind: ContradictionKind::InteractWithoutTouches,
                time_nanos: done,
                participant: task.participant.clone(),
                detail: format!(
                    "task_done interact with no tablet touch since the task was asked at {:.3} s",
                    task.asked_nanos as f64 / 1e9
                ),
            })
        })
        .collect()
}

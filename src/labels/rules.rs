//! The labeling rules for one session, as a pure function of its frames, touches and notes:
//! `interact` from the first to the last touch of each episode, `will_interact` the direct
//! approach before it, `leave_interact` the direct path away after it, `no_one` while the
//! notes (refined by the laser) say the room is empty, `someone_around` the rest.

use serde::Serialize;

use crate::catalogue::Label;
use crate::recording::notes::Note;
use crate::table::Table;

use super::approach::{direct_path, Heading, PathEnd};
use super::contradictions::{self, Contradiction, ContradictionKind};
use super::episodes::{touch_episodes, TouchEpisode};
use super::occupancy::{self, InteractTask, Presence, Refinement};
use super::params::{nanos, LabelParams};
use super::track::Track;
use super::LabelError;

/// One touch episode with the direct paths found around it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeLabels {
    pub episode: TouchEpisode,
    /// Time of the first `will_interact` frame, when an approach was found.
    pub approach_start_nanos: Option<i64>,
    pub approach_end: PathEnd,
    /// Time of the last `leave_interact` frame, when a path away was found.
    pub leave_end_nanos: Option<i64>,
    pub leave_end: PathEnd,
    /// Who interacted, from the notes' interact tasks; empty when unknown.
    pub participant: String,
}

/// The labels of one session, one entry per frame, and how they were reached.
#[derive(Debug, Clone, PartialEq)]
pub struct SessionLabels {
    pub time_nanos: Vec<i64>,
    pub labels: Vec<Label>,
    /// Comma-separated ids of the participants in the room.
    pub participants: Vec<String>,
    /// Who interacts, on `will_interact`, `interact` and `leave_interact` frames.
    pub target_participant: Vec<String>,
    pub episodes: Vec<EpisodeLabels>,
    /// Touch groups with fewer than `min_touches` touches, not labeled.
    pub dropped_episodes: Vec<TouchEpisode>,
    /// Stays in the room after laser refinement.
    pub presence: Vec<Presence>,
    pub refinements: Vec<Refinement>,
    pub contradictions: Vec<Contradiction>,
}

/// Labels one session. `frames` needs `time_nanos` and the laser target columns
/// ([`super::track::REQUIRED_COLUMNS`]); `touches_nanos` and `notes` are on the robot clock.
pub fn label_session(
    frames: &Table,
    touches_nanos: &[i64],
    notes: &[Note],
    params: &LabelParams,
) -> Result<SessionLabels, LabelError> {
    params.check()?;
    let session = frames
        .column("session")
        .ok()
        .filter(|c| !c.is_empty())
        .map(|c| c.text(0))
        .unwrap_or_else(|| frames.source.display().to_string());
    let track = Track::from_frames(frames, &session, params)?;
    let n = track.len();
    let (episodes, dropped_episodes) = touch_episodes(touches_nanos, params);
    let reading = occupancy::read_notes(notes);
    let mut presence = reading.presence.clone();
    let refinements = occupancy::refine_with_laser(&mut presence, &track, params);

    let mut participants: Vec<String> = track
        .time_nanos
        .iter()
        .map(|&t| occupancy::present_at(&presence, t))
        .collect();
    let mut labels: Vec<Label> = participants
        .iter()
        .map(|p| {
            if p.is_empty() {
                Label::NoOne
            } else {
                Label::SomeoneAround
            }
        })
        .collect();
    let mut target = vec![String::new(); n];
    let mut contradictions = reading.contradictions.clone();

    // Frame ranges [start, end) per episode: will, interact, leave.
    let spans: Vec<(usize, usize)> = episodes
        .iter()
        .map(|e| {
            (
                track.first_at_or_after(e.first_touch_nanos),
                track.first_at_or_after(e.last_touch_nanos + 1),
            )
        })
        .collect();
    let mut ranges = Vec::with_capacity(episodes.len());
    let mut out_episodes = Vec::with_capacity(episodes.len());
    for (k, e) in episodes.iter().enumerate() {
        let (i0, i1) = spans[k];
        let back_bound = if k > 0 { spans[k - 1].1 } else { 0 };
        let (will, approach_end) = if i0 < n {
            match direct_path(&track, i0, back_bound, Heading::Toward, params) {
                (Some(s), end) if s < i0 => (s, end),
                (_, end) => (i0, end),
            }
        } else {
            (i0, PathEnd::Bound)
        };
        let fwd_bound = if k + 1 < episodes.len() {
            spans[k + 1].0.saturating_sub(1)
        } else {
            n.saturating_sub(1)
        };
        let (leave, leave_end) = match i1.checked_sub(1) {
            Some(anchor) if i1 < n => {
                match direct_path(&track, anchor, fwd_bound, Heading::Away, params) {
                    (Some(z), end) if z >= i1 => (z + 1, end),
                    (_, end) => (i1, end),
                }
            }
            _ => (i1, PathEnd::Bound),
        };
        ranges.push((will, i0, i1, leave));
        out_episodes.push(EpisodeLabels {
            episode: *e,
            approach_start_nanos: (will < i0).then(|| track.time_nanos[will]),
            approach_end,
            leave_end_nanos: (leave > i1).then(|| track.time_nanos[leave - 1]),
            leave_end,
            participant: target_of(e, &reading.tasks, &presence, params),
        });
    }
    // A path away running into the next approach: the approach keeps the frames.
    for k in 0..ranges.len().saturating_sub(1) {
        let next_will = ranges[k + 1].0;
        if ranges[k].3 > next_will {
            contradictions.push(Contradiction {
                kind: ContradictionKind::OverlappingEpisodes,
                time_nanos: track.time_nanos[next_will],
                participant: String::new(),
                detail: format!(
                    "the path away after the episode ending at {:.3} s overlaps the approach to the episode starting at {:.3} s",
                    episodes[k].last_touch_nanos as f64 / 1e9,
                    episodes[k + 1].first_touch_nanos as f64 / 1e9
                ),
            });
            ranges[k].3 = next_will.max(ranges[k].2);
            out_episodes[k].leave_end_nanos =
                (ranges[k].3 > ranges[k].2).then(|| track.time_nanos[ranges[k].3 - 1]);
        }
    }
    for (k, &(will, i0, i1, leave)) in ranges.iter().enumerate() {
        let who = &out_episodes[k].participant;
        for (range, label) in [
            (i1..leave, Label::LeaveInteract),
            (will..i0, Label::WillInteract),
            (i0..i1, Label::Interact),
        ] {
            for i in range {
                labels[i] = label;
                target[i] = who.clone();
                if participants[i].is_empty() && !who.is_empty() {
                    participants[i] = who.clone();
                }
            }
        }
    }
    contradictions.extend(contradictions::touches_with_nobody(
        touches_nanos,
        &reading.presence,
        params,
    ));
    contradictions.extend(contradictions::interact_without_touches(
        &reading.tasks,
        &episodes,
        params,
    ));
    contradictions.sort_by(|a, b| {
        (a.time_nanos, a.kind, &a.participant).cmp(&(b.time_nanos, b.kind, &b.participant))
    });

    Ok(SessionLabels {
        time_nanos: track.time_nanos.clone(),
        labels,
        participants,
        target_participant: target,
        episodes: out_episodes,
        dropped_episodes,
        presence,
        refinements,
        contradictions,
    })
}

/// Who interacted in an episode: the participant whose interact task (ask to done, with the
/// note slack) overlaps the episode most, the latest asked on a tie; else the only
/// participant in the room at the first touch; else nobody.
fn target_of(
    e: &TouchEpisode,
    tasks: &[InteractTask],
    presence: &[Presence],
    p: &LabelParams,
) -> String {
    let slack = nanos(p.note_slack_s);
    let mut best: Option<(i64, i64, &str)> = None;
    for t in tasks {
        let lo = (t.asked_nanos - slack).max(e.first_touch_nanos);
        let hi = t
            .done_nanos
            .map_or(i64::MAX, |d| d + slack)
            .min(e.last_touch_nanos);
        if hi < lo {
            continue;
        }
        let key = (hi - lo, t.asked_nanos, t.participant.as_str());
        if best.is_none_or(|b| (key.0, key.1) > (b.0, b.1)) {
            best = Some(key);
        }
    }
    if let Some((_, _, who)) = best {
        return who.to_string();
    }
    let here = occupancy::present_at(presence, e.first_touch_nanos);
    if !here.is_empty() && !here.contains(',') {
        here
    } else {
        String::new()
    }
}

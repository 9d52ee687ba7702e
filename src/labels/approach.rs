//! Direct-path detection along the target track: from a touch, walk back in time while the
//! target was coming straight at the robot (the `will_interact` approach: velocity within
//! `heading_tolerance_deg` of the direction to the robot), or forward while it walks away
//! (the `leave_interact` path: moving, and never coming back more than `leave_return_m`
//! toward the robot, so a way out that rounds the robot to a door stays one path). A walk
//! follows one track id (a new id
//! starting within `max_jump_m` of the last position continues it), accepts standing at
//! the tablet for up to `max_dwell_s`, and ends when the target is lost for longer than
//! `lost_tolerance_s`, stopped for longer than `pause_tolerance_s`, or heading elsewhere
//! for longer than `deviation_tolerance_s`. Only frames up to the last accepted one count,
//! so someone who wandered or sat first gets only their final direct approach.

use super::params::{nanos, LabelParams};
use super::track::Track;

/// Which way a direct path goes relative to the robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Heading {
    /// Toward the robot (walking back in time from the first touch).
    Toward,
    /// Away from the robot (walking forward from the last touch).
    Away,
}

/// Why a walk ended (shown on review sheets and kept in the episode summary).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PathEnd {
    /// The target was lost (left the laser's view or the room) or the walk hit its bound.
    Lost,
    /// The target stood still.
    Stopped,
    /// The target moved off the direct heading (approach) or came back toward the robot (leave).
    Turned,
    /// Another track took the target's place.
    Switched,
    /// Stayed at the tablet longer than `max_dwell_s`.
    Dwell,
    /// Reached the neighbouring episode or the end of the frames.
    Bound,
}

/// Walks from frame `anchor` (not itself part of the path) toward `bound` (inclusive):
/// backward for [`Heading::Toward`], forward for [`Heading::Away`]. Returns the farthest
/// accepted frame index, if any, and why the walk ended.
pub fn direct_path(
    track: &Track,
    anchor: usize,
    bound: usize,
    heading: Heading,
    p: &LabelParams,
) -> (Option<usize>, PathEnd) {
    let n = track.len();
    if n == 0 {
        return (None, PathEnd::Bound);
    }
    let backward = heading == Heading::Toward;
    let anchor = anchor.min(n - 1);
    let next = |i: usize| -> Option<usize> {
        if backward {
            (i > bound && i > 0).then(|| i - 1)
        } else {
            (i < bound && i + 1 < n).then(|| i + 1)
        }
    };
    // The person at the tablet: the target at the anchor or the nearest frame to it.
    let lost_tol = nanos(p.lost_tolerance_s);
    let mut tid = 0;
    let mut last_pos = (0.0, 0.0);
    for k in [anchor]
        .into_iter()
        .chain(search_near(track, anchor, lost_tol))
    {
        if track.present(k) {
            tid = track.id[k];
            last_pos = (track.x[k], track.y[k]);
            break;
        }
    }
    if tid == 0 {
        return (None, PathEnd::Lost);
    }
    let cos_tol = p.heading_tolerance_deg.to_radians().cos();
    let (pause, dev, dwell_max) = (
        nanos(p.pause_tolerance_s),
        nanos(p.deviation_tolerance_s),
        nanos(p.max_dwell_s),
    );
    let (mut lost, mut stopped, mut off, mut dwell) = (0i64, 0i64, 0i64, 0i64);
    let mut accepted = None;
    let mut farthest = 0.0f64;
    let mut farthest_at = None;
    let mut prev_t = track.time_nanos[anchor];
    let mut i = anchor;
    let end = loop {
        let Some(k) = next(i) else {
            break PathEnd::Bound;
        };
        i = k;
        let dt = (track.time_nanos[i] - prev_t).abs();
        prev_t = track.time_nanos[i];
        if !track.present(i) {
            lost += dt;
            if lost > lost_tol {
                break PathEnd::Lost;
            }
            continue;
        }
        if track.id[i] != tid {
            let jump = (track.x[i] - last_pos.0).hypot(track.y[i] - last_pos.1);
            if jump > p.max_jump_m {
                break PathEnd::Switched;
            }
            tid = track.id[i];
        }
        lost = 0;
        last_pos = (track.x[i], track.y[i]);
        if track.dist[i] <= p.arrival_zone_m {
            if track.dist[i] > farthest {
                farthest = track.dist[i];
                farthest_at = Some(i);
            }
            dwell += dt;
            if dwell > dwell_max {
                break PathEnd::Dwell;
            }
            accepted = Some(i);
            stopped = 0;
            off = 0;
            continue;
        }
        let (vx, vy) = (track.vx[i], track.vy[i]);
        let speed = vx.hypot(vy);
        let edge = if backward {
            track.speed_before[i]
        } else {
            track.speed_after[i]
        };
        if speed < p.stop_speed_mps || edge < p.stop_speed_mps {
            stopped += dt;
            if stopped > pause {
                break PathEnd::Stopped;
            }
            continue;
        }
        // Approach: the velocity within the heading tolerance of the direction to the robot.
        // Leave: still moving, and not come back more than `leave_return_m` toward it.
        let on_path = if backward {
            -(track.x[i] * vx + track.y[i] * vy) / (track.dist[i] * speed) >= cos_tol
        } else {
            track.dist[i] >= farthest - p.leave_return_m
        };
        if track.dist[i] > farthest {
            farthest = track.dist[i];
            farthest_at = Some(i);
        }
        if on_path {
            accepted = Some(i);
            stopped = 0;
            off = 0;
        } else {
            off += dt;
            if off > dev {
                break PathEnd::Turned;
            }
        }
    };
    // Someone who came back toward the robot left it only as far as they got.
    if !backward && end == PathEnd::Turned {
        accepted = farthest_at.min(accepted);
    }
    // A track that ended outlived the person by the tracker's coasting time.
    if !backward && end == PathEnd::Lost {
        if let Some(a) = accepted {
            let gone = (a + 1..track.len())
                .find(|&k| !track.present(k))
                .unwrap_or(a);
            let real_end = track.time_nanos[gone] - nanos(p.track_coast_s);
            let k = track.time_nanos.partition_point(|&t| t < real_end);
            accepted = (k > anchor + 1).then(|| k - 1).map(|k| k.min(a));
        }
    }
    (accepted, end)
}

/// Frame indices around `anchor` within `tol` nanoseconds, nearest first.
fn search_near(track: &Track, anchor: usize, tol: i64) -> Vec<usize> {
    let t0 = track.time_nanos[anchor];
    let mut v: Vec<usize> = (anchor.saturating_sub(50)..(anchor + 51).min(track.len()))
        .filter(|&k| k != anchor && (track.time_nanos[k] - t0).abs() <= tol)
        .collect();
    v.sort_by_key(|&k| ((track.time_nanos[k] - t0).abs(), k));
    v
}

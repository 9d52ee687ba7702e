//! The target track of a session as the labeling rules see it: per 80 ms frame, the laser's
//! target person (nearest the robot: `cible_id`, `cible_x`, `cible_y`, `cible_dist`), the
//! number of people the laser tracks, and a velocity measured from the target's positions.

use crate::table::Table;

use super::params::LabelParams;
use super::LabelError;

/// Frame columns the rules read.
pub const REQUIRED_COLUMNS: [&str; 6] = [
    "time_nanos",
    "nb_pedestrians",
    "cible_id",
    "cible_x",
    "cible_y",
    "cible_dist",
];

/// The target per frame. A frame without a target has `id == 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    pub time_nanos: Vec<i64>,
    pub nb_pedestrians: Vec<f64>,
    pub id: Vec<i64>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub dist: Vec<f64>,
    /// Velocity from the target's positions over ± `velocity_half_window_s` within one
    /// track id, m/s; 0 where it cannot be measured.
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    /// Speed over the `velocity_half_window_s` before the frame (same id), m/s: low right
    /// after a start, so an approach starts when the walk does, not half a window earlier.
    pub speed_before: Vec<f64>,
    /// Speed over the window after the frame, m/s: low right before a stop.
    pub speed_after: Vec<f64>,
}

impl Track {
    /// Reads the frame columns; times must increase strictly.
    pub fn from_frames(
        frames: &Table,
        session: &str,
        params: &LabelParams,
    ) -> Result<Self, LabelError> {
        let bad = |detail: String| LabelError::Frames {
            session: session.to_string(),
            detail,
        };
        let time_nanos: Vec<i64> = match frames.column("time_nanos")? {
            crate::table::Column::Int(v) => v.clone(),
            _ => return Err(bad("column time_nanos is not integer nanoseconds".into())),
        };
        for w in time_nanos.windows(2).enumerate() {
            let (i, w) = w;
            if w[1] <= w[0] {
                return Err(bad(format!(
                    "frame {} time {:.3} s is not after the previous frame ({:.3} s)",
                    i + 1,
                    w[1] as f64 / 1e9,
                    w[0] as f64 / 1e9
                )));
            }
        }
        let nb_pedestrians = frames.numbers("nb_pedestrians")?;
        let raw_id = frames.numbers("cible_id")?;
        let x = frames.numbers("cible_x")?;
        let y = frames.numbers("cible_y")?;
        let mut dist = frames.numbers("cible_dist")?;
        let id: Vec<i64> = (0..time_nanos.len())
            .map(|i| {
                let ok = raw_id[i].is_finite() && x[i].is_finite() && y[i].is_finite();
                if ok && raw_id[i] != 0.0 {
                    raw_id[i] as i64
                } else {
                    0
                }
            })
            .collect();
        for i in 0..dist.len() {
            if id[i] != 0 && !(dist[i].is_finite() && dist[i] > 0.0) {
                dist[i] = x[i].hypot(y[i]);
            }
        }
        let mut t = Track {
            time_nanos,
            nb_pedestrians,
            id,
            x,
            y,
            dist,
            vx: Vec::new(),
            vy: Vec::new(),
            speed_before: Vec::new(),
            speed_after: Vec::new(),
        };
        t.measure_velocity(super::params::nanos(params.velocity_half_window_s));
        Ok(t)
    }

    pub fn len(&self) -> usize {
        self.time_nanos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.time_nanos.is_empty()
    }

    pub fn present(&self, i: usize) -> bool {
        self.id[i] != 0
    }

    /// Index of the first frame at or after `t` (`len()` when none).
    pub fn first_at_or_after(&self, t: i64) -> usize {
        self.time_nanos.partition_point(|&x| x < t)
    }

    fn measure_velocity(&mut self, half: i64) {
        let n = self.len();
        self.vx = vec![0.0; n];
        self.vy = vec![0.0; n];
        self.speed_before = vec![0.0; n];
        self.speed_after = vec![0.0; n];
        let mut run_start = 0;
        for i in 0..n {
            if i == 0 || self.id[i] != self.id[i - 1] {
                run_start = i;
            }
            if self.id[i] == 0 {
                continue;
            }
            let mut j0 = i;
            while j0 > run_start && self.time_nanos[i] - self.time_nanos[j0 - 1] <= half {
                j0 -= 1;
            }
            let mut j1 = i;
            while j1 + 1 < n
                && self.id[j1 + 1] == self.id[i]
                && self.time_nanos[j1 + 1] - self.time_nanos[i] <= half
            {
                j1 += 1;
            }
            let speed = |a: usize, b: usize| {
                let dt = (self.time_nanos[b] - self.time_nanos[a]) as f64 / 1e9;
                (self.x[b] - self.x[a]).hypot(self.y[b] - self.y[a]) / dt
            };
            if j1 > j0 {
                let dt = (self.time_nanos[j1] - self.time_nanos[j0]) as f64 / 1e9;
                self.vx[i] = (self.x[j1] - self.x[j0]) / dt;
                self.vy[i] = (self.y[j1] - self.y[j0]) / dt;
            }
            // At a track's first or last frame the one-sided speed is the other side's.
            let (before, after) = (
                (i > j0).then(|| speed(j0, i)),
                (j1 > i).then(|| speed(i, j1)),
            );
            self.speed_before[i] = before.or(after).unwrap_or(0.0);
            self.speed_after[i] = after.or(before).unwrap_or(0.0);
        }
    }
}

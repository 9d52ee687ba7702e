//! The labeling parameters: every threshold and tolerance of the rules in
//! `corpus-schema/labels.md`, with its default, read from TOML and checked before use.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use super::LabelError;

/// Thresholds and tolerances of the labeling rules. Times are seconds, distances metres,
/// speeds metres per second, angles degrees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LabelParams {
    /// Touches closer together than this belong to one episode. Default 15 s.
    pub episode_gap_s: f64,
    /// An episode needs at least this many touches. Default 1.
    pub min_touches: usize,
    /// Half-width of the window over which the target's velocity is measured from its
    /// positions. Default 0.4 s.
    pub velocity_half_window_s: f64,
    /// Below this speed the target counts as stopped. Default 0.2 m/s.
    pub stop_speed_mps: f64,
    /// A moving target is on its direct approach when its velocity is within this angle of
    /// the direction to the robot. Default 50°.
    pub heading_tolerance_deg: f64,
    /// A target walking away is still leaving while it is no more than this much closer to
    /// the robot than the farthest it got since the last touch. Default 1.0 m.
    pub leave_return_m: f64,
    /// Stopped time a direct path may contain before it is cut. Default 0.8 s.
    pub pause_tolerance_s: f64,
    /// Time spent moving off the direct heading that a direct path may contain. Default 0.8 s.
    pub deviation_tolerance_s: f64,
    /// Within this distance of the robot the target is at the tablet: standing there still
    /// belongs to the approach or the leave. Default 1.3 m.
    pub arrival_zone_m: f64,
    /// Longest stay in the arrival zone counted as approach (before the first touch) or
    /// leave (after the last). Default 10 s.
    pub max_dwell_s: f64,
    /// How long the target track may be lost inside a direct path. Default 0.5 s.
    pub lost_tolerance_s: f64,
    /// How long the laser tracker keeps a person it no longer sees (engage's tracker:
    /// `foot_coast_secs` 0.4 s + `ped_grace_secs` 0.5 s). A path away that ends because the
    /// track ended, and a room boundary refined to where the laser count drops to zero,
    /// are moved this much earlier. Default 0.9 s.
    pub track_coast_s: f64,
    /// A new track id continues the target when it starts within this distance of the
    /// target's last position. Default 0.5 m.
    pub max_jump_m: f64,
    /// How far off the note-taker's times may be: the window, either side of a note, in
    /// which room-empty boundaries are refined with the laser and notes are matched to
    /// touches. Default 5 s.
    pub note_slack_s: f64,
    /// A laser-refined room boundary needs this many frames on each side of it in the
    /// window. Default 3.
    pub refine_min_frames: usize,
}

impl Default for LabelParams {
    fn default() -> Self {
        Self {
            episode_gap_s: 15.0,
            min_touches: 1,
            velocity_half_window_s: 0.4,
            stop_speed_mps: 0.2,
            heading_tolerance_deg: 50.0,
            leave_return_m: 1.0,
            pause_tolerance_s: 0.8,
            deviation_tolerance_s: 0.8,
            arrival_zone_m: 1.3,
            max_dwell_s: 10.0,
            lost_tolerance_s: 0.5,
            track_coast_s: 0.9,
            max_jump_m: 0.5,
            note_slack_s: 5.0,
            refine_min_frames: 3,
        }
    }
}

impl LabelParams {
    /// Reads parameters from TOML text; unknown keys and bad values are errors.
    pub fn from_toml(text: &str) -> Result<Self, LabelError> {
        let p: Self = toml::from_str(text).map_err(|e| LabelError::Params(e.to_string()))?;
        p.check()?;
        Ok(p)
    }

    /// Checks every value, naming the first bad one.
    pub fn check(&self) -> Result<(), LabelError> {
        let positive = [
            ("episode_gap_s", self.episode_gap_s),
            ("velocity_half_window_s", self.velocity_half_window_s),
            ("stop_speed_mps", self.stop_speed_mps),
            ("arrival_zone_m", self.arrival_zone_m),
            ("max_jump_m", self.max_jump_m),
        ];
        let non_negative_m = [("leave_return_m", self.leave_return_m)];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(LabelError::Params(format!(
                    "{name} = {v} must be a positive number"
                )));
            }
        }
        let non_negative = [
            ("pause_tolerance_s", self.pause_tolerance_s),
            ("deviation_tolerance_s", self.deviation_tolerance_s),
            ("max_dwell_s", self.max_dwell_s),
            ("lost_tolerance_s", self.lost_tolerance_s),
            ("track_coast_s", self.track_coast_s),
            ("note_slack_s", self.note_slack_s),
        ];
        for (name, v) in non_negative.into_iter().chain(non_negative_m) {
            if !(v.is_finite() && v >= 0.0) {
                return Err(LabelError::Params(format!(
                    "{name} = {v} must be zero or positive"
                )));
            }
        }
        if !(self.heading_tolerance_deg > 0.0 && self.heading_tolerance_deg < 90.0) {
            return Err(LabelError::Params(format!(
                "heading_tolerance_deg = {} must be between 0 and 90 (exclusive)",
                self.heading_tolerance_deg
            )));
        }
        if self.min_touches == 0 {
            return Err(LabelError::Params(
                "min_touches = 0 must be at least 1".into(),
            ));
        }
        Ok(())
    }

    /// A short stable hash of the parameters (first 16 hex digits of SHA-256 of their JSON).
    pub fn hash(&self) -> String {
        let json = serde_json::to_string(self).expect("params serialise");
        let d = Sha256::digest(json.as_bytes());
        d.iter().take(8).map(|b| format!("{b:02x}")).collect()
    }
}

/// Seconds to nanoseconds.
pub(crate) fn nanos(s: f64) -> i64 {
    (s * 1e9).round() as i64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_reads_checks_and_rejects_unknown_keys() {
        let p =
            LabelParams::from_toml("episode_gap_s = 20.0\nheading_tolerance_deg = 30.0\n").unwrap();
        assert_eq!(p.episode_gap_s, 20.0);
        assert_eq!(p.heading_tolerance_deg, 30.0);
        assert_eq!(p.stop_speed_mps, LabelParams::default().stop_speed_mps);
        let e = LabelParams::from_toml("episode_gap = 2.0\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("episode_gap"), "{e}");
        let e = LabelParams::from_toml("heading_tolerance_deg = 95.0\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("heading_tolerance_deg = 95"), "{e}");
        let e = LabelParams::from_toml("pause_tolerance_s = -1.0\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("pause_tolerance_s = -1"), "{e}");
        assert_ne!(p.hash(), LabelParams::default().hash());
        assert_eq!(LabelParams::default().hash(), LabelParams::default().hash());
        assert_eq!(LabelParams::default().hash().len(), 16);
    }
}

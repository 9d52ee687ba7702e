//! Every tunable of the laser pedestrian tracker, with its documented default and a
//! `check()` that names a bad value. Read from TOML (`[laser]` tables) or built in code.

use crate::config::ParamError;
use serde::{Deserialize, Serialize};

/// Motion model of a Kalman filter (per axis: position, speed, acceleration).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MotionModel {
    /// Constant velocity; the process noise is a white acceleration (PSD in m²/s³) and the
    /// acceleration state stays zero.
    ConstantVelocity,
    /// Constant acceleration; the process noise is a white jerk (PSD in m²/s⁵).
    ConstantAcceleration,
}

/// Parameters of background subtraction, feet detection, foot tracking and feet pairing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LaserParams {
    // --- background (per beam) ---
    /// Use the background model while the robot stands still (`still_secs`). Turn it off for
    /// a robot that moves without publishing odometry: engage would take it for standing.
    /// Default true.
    pub background: bool,
    /// A recording without odometry (no `/odom`, no `odom → base_link` transform) has its
    /// robot's motion estimated from the scans themselves, by matching each scan to a key scan
    /// (`src/sensors/laser/scan_match.rs`): tracking then runs in that scan-matched frame, and
    /// the background model knows when the robot stands. False: a robot without odometry is
    /// taken to stand still, and tracking runs in the scanner frame. Default true.
    pub scan_odometry: bool,
    /// Fixed part of the foreground margin: a return is foreground when it is closer than the
    /// beam's background by more than `bg_margin_m + bg_margin_ratio * background`.
    /// Default 0.10 m.
    pub bg_margin_m: f64,
    /// Range-proportional part of the foreground margin (range noise grows with range).
    /// Default 0.03.
    pub bg_margin_ratio: f64,
    /// Weight of a return that agrees with the background (within the margin) in the beam's
    /// running mean. Default 0.05 per scan.
    pub bg_learn_rate: f64,
    /// Foreground that no tracked pedestrian owns and that stays this long on a beam becomes
    /// background (a moved chair, a closed door). Beams owned by a tracked pedestrian never
    /// are absorbed, so a person who stops, stands or sits stays tracked. Default 20 s.
    pub bg_absorb_secs: f64,
    /// Consecutive scans with a return farther than the background (beyond the margin) after
    /// which the background recedes to it (an object left). Default 2.
    pub bg_reveal_scans: u32,
    /// A beam whose background is a return opens (its background becomes "nothing in range")
    /// only after reading no return for this long without interruption. Lasers drop returns
    /// on dark, shiny or grazing surfaces (and drivers report those as +inf or `range_max`),
    /// so isolated open readings say nothing about the scene; someone who walks out of a beam
    /// with nothing behind within range leaves it open for good. Default 1.0 s.
    pub bg_open_reveal_secs: f64,

    // --- feet detection ---
    /// Minimum distance between successive points that splits a cluster. Default 0.10 m.
    pub cluster_jump_m: f64,
    /// The split distance grows with range to at least this many beam spacings
    /// (`range * angle_increment`). Default 3.0.
    pub cluster_jump_beams: f64,
    /// Invalid or background beams tolerated inside one cluster. Default 1.
    pub cluster_max_gap_beams: u32,
    /// Minimum number of returns in a foot cluster. Default 2. Far away, where a shin of
    /// `shin_radius_m` spans fewer beams than that, the minimum is the beams it spans (at
    /// least one).
    pub foot_min_points: u32,
    /// Width bounds of a foot cluster (chord plus one beam footprint). Defaults 0.05 m and 0.35 m.
    pub foot_min_width_m: f64,
    pub foot_max_width_m: f64,
    /// Two legs side by side in one cluster (someone walking towards or away from the laser,
    /// the legs passing each other): a cluster wider than `foot_max_width_m` and up to this
    /// wide that the leg detector calls a leg (`leg_min_prob`) continues a foot of a tracked
    /// pedestrian, and never starts a foot track. Default 0.50 m.
    pub merged_max_width_m: f64,
    /// Shin radius: a cluster centroid lies `π/4 · r` in front of the shin axis (mean depth of
    /// the visible half of a circle), so it is pushed back along the beam by that much.
    /// Default 0.05 m.
    pub shin_radius_m: f64,
    /// Feet farther than this from the laser are ignored. Default 8 m.
    pub max_range_m: f64,
    /// A cluster is a leg when the leg detector gives it at least this probability.
    /// Default 0.5.
    pub leg_min_prob: f64,
    /// A cluster starts a new foot track only when the leg detector gives it at least this
    /// (with a background: and it is new in the scene). Lower than `leg_min_prob`: it only
    /// has to be not clearly something else, since a person is confirmed over several scans.
    /// Default 0.25.
    pub leg_fresh_prob: f64,
    /// The robot counts as immobile (and the background model is used) once its odometry
    /// pose has stayed within 5 cm and 3° for this long; without odometry it always is.
    /// Default 2 s.
    pub still_secs: f64,

    // --- foot tracks ---
    /// Foot Kalman filter model. Default constant velocity.
    pub foot_model: MotionModel,
    /// Process noise PSD of a foot filter (m²/s³ for constant velocity). Default 60.
    pub foot_process_noise: f64,
    /// Standard deviation of a foot position measurement. Default 0.03 m.
    pub foot_meas_sigma_m: f64,
    /// Standard deviation of a new foot's unknown speed. Default 1.0 m/s.
    pub foot_init_speed_sigma_mps: f64,
    /// Squared Mahalanobis gate of foot association (2 degrees of freedom). Default 11.8 (99.7 %).
    pub foot_gate_chi2: f64,
    /// Hard Euclidean cap of the foot gate: the larger of `foot_gate_max_m` and the distance
    /// a foot covers at `foot_max_speed_mps` in the time since the previous scan. A swinging
    /// foot moves at about twice the walking speed, so between two scans of a slow scanner
    /// (7.5 Hz: 0.13 s) the foot of someone walking at 2 m/s moves some 0.5 m. Defaults
    /// 0.45 m and 4.0 m/s (at 10 Hz and faster the 0.45 m rules; 0 m/s: the fixed cap).
    pub foot_gate_max_m: f64,
    pub foot_max_speed_mps: f64,
    /// A foot of a walking pedestrian moves along the walk: a detection farther than this
    /// across the pedestrian's direction from the foot's prediction is not that foot (this
    /// keeps the feet of people walking side by side apart). Default 0.20 m.
    pub foot_lateral_gate_m: f64,
    /// A foot track unseen this long is deleted. Default 0.4 s.
    pub foot_coast_secs: f64,
    /// Time constant of a foot track's leg score, the running mean of its detections' leg
    /// probabilities. Default 0.5 s.
    pub leg_score_secs: f64,

    // --- pedestrians (feet pairing) ---
    /// Feet closer than this form a candidate pedestrian. Default 1.0 m (the paper's value).
    pub pair_max_m: f64,
    /// Expected space between legs, used to rank competing candidates. Default 0.30 m.
    pub leg_space_nominal_m: f64,
    /// Bounds of the mean space between legs of a candidate. Defaults 0.02 m and 0.50 m.
    pub leg_space_min_m: f64,
    pub leg_space_max_m: f64,
    /// Largest standard deviation of the space between legs over the window. Default 0.07 m.
    pub leg_space_std_m: f64,
    /// Length of the confirmation window. Default 0.32 s (5 scans at 12.5 Hz).
    pub pair_window_secs: f64,
    /// A candidate moving at least this fast is confirmed on its space between legs (the
    /// paper initialises pedestrians in movement); a slower one, a person standing, on the
    /// shape of its legs. Default 0.20 m/s.
    pub init_min_speed_mps: f64,
    /// A standing candidate is confirmed when both feet have a leg score of at least this
    /// and were seen over the whole window; a cluster the background already knows starts a
    /// foot track only when its leg probability reaches this, as do two legs in one cluster
    /// (which then need no more to become a pedestrian alone). Default 0.6.
    pub leg_confirm_prob: f64,
    /// A walking candidate is confirmed only when the mean leg score of its two feet is at
    /// least this: clutter that moves in the scanner frame (a scanner on a robot that drives
    /// without odometry) has the motion of a person but not the shape of legs. Default 0.5.
    pub walk_confirm_prob: f64,
    /// With odometry, a cluster beyond the leg detector's labelled range that the detector
    /// doubts is taken for a leg as likely as not (`leg_min_prob`); a walking candidate on
    /// such a foot is confirmed only once its feet midpoint has moved this far, and straight,
    /// from where the pair was first seen: pose noise makes far clutter jump, not travel.
    /// Default 0.6 m (half a second of a brisk walk); 0: on the walk alone.
    pub shapeless_walk_m: f64,
    /// Largest distance between the feet of a standing candidate. Default 0.6 m.
    pub stand_max_m: f64,
    /// A person who stands side-on to the laser shows one leg: the other is behind it. A
    /// free foot track that stands, has no other free foot within `stand_max_m`, was seen
    /// in every scan for `lone_confirm_secs` and has a leg score of at least
    /// `lone_confirm_prob` becomes a pedestrian on that one leg (the other is paired back
    /// when it shows). One leg is weaker evidence than two, so it must be more leg-shaped
    /// and seen for longer. Defaults 1.0 s and 0.8.
    pub lone_confirm_secs: f64,
    pub lone_confirm_prob: f64,
    /// Smoothing weight of the newest main direction vector. Default 0.4.
    pub direction_smoothing: f64,
    /// A free foot this close to a pedestrian that has lost a foot is paired back to it (when
    /// its space to the remaining foot across the walking direction is plausible).
    /// Default 0.5 m.
    pub reattach_max_m: f64,
    /// While a pedestrian has no foot seen, the reattach reach grows by this speed times the
    /// time since a foot was last seen: a person may set off or turn while both feet are
    /// hidden, and brisk indoor walking stays below 2 m/s. Default 2.0 m/s.
    pub ped_max_speed_mps: f64,
    /// A pedestrian with both feet lost coasts this long before it is deleted. Default 0.5 s.
    pub ped_grace_secs: f64,
    /// Model of both modes of the pedestrian filter. Default constant velocity: the feet
    /// midpoint of a walker moves at the walking speed, which changes by starting, stopping
    /// and turning.
    pub ped_model: MotionModel,
    /// Process noise PSD of the *steady walking* mode (m²/s³ for constant velocity, a white
    /// acceleration). Walking speed drifts by about 0.1–0.2 m/s over a few seconds
    /// (q ≈ Δv²/T ≈ 0.03 m²/s³); somewhat more leaves room for gentle curves. Low enough that
    /// the speed rides over the back-and-forth of the feet midpoint within each step (one
    /// foot stands while the other swings). Default 0.1.
    pub ped_process_noise: f64,
    /// Process noise PSD of the *manoeuvre* mode. Starting, stopping or turning a corner
    /// changes velocity by up to about 1.4 m/s (walking speed; a right-angle turn) within
    /// half a second or so: q ≈ Δv²/T ≈ 4–10 m²/s³. Default 8.
    pub ped_manoeuvre_noise: f64,
    /// Rate at which a pedestrian switches between steady walking and a manoeuvre (per
    /// second; indoors people start, stop or turn every few seconds). Default 0.5 Hz.
    pub ped_manoeuvre_rate_hz: f64,
    /// Measurement sigma of the feet midpoint when both feet are seen. Default 0.06 m.
    pub ped_meas_sigma_two_m: f64,
    /// Measurement sigma when only one foot is seen (its position stands for the midpoint).
    /// Default 0.30 m.
    pub ped_meas_sigma_one_m: f64,
    /// The midpoint's measurement errors come from the gait and the legs' shape, which last
    /// longer than one scan of a fast scanner: scans closer together than this are not
    /// independent measurements. When scans come faster, the measurement variances above are
    /// multiplied by this interval over the time between scans, so that a 50 Hz scanner
    /// weighs the walk as much per second as the scanners the sigmas were set for, and its
    /// speed does not follow every step. 0 treats every scan as independent. Default 0.08 s
    /// (12.5 Hz; slower scanners unchanged).
    pub ped_meas_decorrelation_secs: f64,
    /// Two pedestrians closer than this are one: the younger is dropped. Default 0.25 m.
    pub ped_merge_m: f64,
    /// A gap between scans longer than this clears all tracks. Default 1.0 s.
    pub max_gap_secs: f64,
    /// Each scan's pedestrians are reported this long after the scan, so that a pedestrian
    /// confirmed meanwhile is reported from the scans its feet were already tracked in
    /// (`src/sensors/laser/backfill.rs`): the longest confirmation window
    /// (`lone_confirm_secs`, 1.0 s) plus the time a foot track coasts unseen
    /// (`foot_coast_secs`, 0.4 s), rounded up. 0 reports each scan as it is tracked, as a
    /// robot would online. Default 1.5 s.
    pub backfill_secs: f64,
}

impl Default for LaserParams {
    fn default() -> Self {
        Self {
            background: true,
            scan_odometry: true,
            bg_margin_m: 0.10,
            bg_margin_ratio: 0.03,
            bg_learn_rate: 0.05,
            bg_absorb_secs: 20.0,
            bg_reveal_scans: 2,
            bg_open_reveal_secs: 1.0,
            cluster_jump_m: 0.13,
            cluster_jump_beams: 3.0,
            cluster_max_gap_beams: 1,
            foot_min_points: 2,
            foot_min_width_m: 0.05,
            foot_max_width_m: 0.35,
            merged_max_width_m: 0.50,
            shin_radius_m: 0.05,
            max_range_m: 8.0,
            leg_min_prob: 0.5,
            leg_fresh_prob: 0.25,
            still_secs: 2.0,
            foot_model: MotionModel::ConstantVelocity,
            foot_process_noise: 60.0,
            foot_meas_sigma_m: 0.03,
            foot_init_speed_sigma_mps: 1.0,
            foot_gate_chi2: 11.8,
            foot_gate_max_m: 0.45,
            foot_max_speed_mps: 4.0,
            foot_lateral_gate_m: 0.20,
            foot_coast_secs: 0.4,
            leg_score_secs: 0.5,
            pair_max_m: 1.0,
            leg_space_nominal_m: 0.30,
            leg_space_min_m: 0.02,
            leg_space_max_m: 0.50,
            leg_space_std_m: 0.07,
            pair_window_secs: 0.32,
            init_min_speed_mps: 0.20,
            leg_confirm_prob: 0.6,
            walk_confirm_prob: 0.5,
            shapeless_walk_m: 0.6,
            stand_max_m: 0.6,
            lone_confirm_secs: 1.0,
            lone_confirm_prob: 0.8,
            direction_smoothing: 0.4,
            reattach_max_m: 0.5,
            ped_max_speed_mps: 2.0,
            ped_grace_secs: 0.5,
            ped_model: MotionModel::ConstantVelocity,
            ped_process_noise: 0.1,
            ped_manoeuvre_noise: 8.0,
            ped_manoeuvre_rate_hz: 0.5,
            ped_meas_sigma_two_m: 0.06,
            ped_meas_sigma_one_m: 0.30,
            ped_meas_decorrelation_secs: 0.08,
            ped_merge_m: 0.25,
            max_gap_secs: 1.0,
            backfill_secs: 1.5,
        }
    }
}

impl LaserParams {
    /// Checks every value; the error names the field and the value.
    pub fn check(&self) -> Result<(), ParamError> {
        let positive = [
            ("bg_margin_m", self.bg_margin_m),
            ("bg_absorb_secs", self.bg_absorb_secs),
            ("bg_open_reveal_secs", self.bg_open_reveal_secs),
            ("cluster_jump_m", self.cluster_jump_m),
            ("foot_max_width_m", self.foot_max_width_m),
            ("max_range_m", self.max_range_m),
            ("foot_process_noise", self.foot_process_noise),
            ("foot_meas_sigma_m", self.foot_meas_sigma_m),
            ("foot_init_speed_sigma_mps", self.foot_init_speed_sigma_mps),
            ("foot_gate_chi2", self.foot_gate_chi2),
            ("foot_gate_max_m", self.foot_gate_max_m),
            ("foot_lateral_gate_m", self.foot_lateral_gate_m),
            ("foot_coast_secs", self.foot_coast_secs),
            ("pair_max_m", self.pair_max_m),
            ("leg_space_max_m", self.leg_space_max_m),
            ("leg_space_std_m", self.leg_space_std_m),
            ("reattach_max_m", self.reattach_max_m),
            ("ped_process_noise", self.ped_process_noise),
            ("ped_manoeuvre_noise", self.ped_manoeuvre_noise),
            ("ped_manoeuvre_rate_hz", self.ped_manoeuvre_rate_hz),
            ("ped_meas_sigma_two_m", self.ped_meas_sigma_two_m),
            ("ped_meas_sigma_one_m", self.ped_meas_sigma_one_m),
            ("max_gap_secs", self.max_gap_secs),
            ("leg_score_secs", self.leg_score_secs),
            ("pair_window_secs", self.pair_window_secs),
            ("stand_max_m", self.stand_max_m),
            ("lone_confirm_secs", self.lone_confirm_secs),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(ParamError::new(
                    format!("laser.{name}"),
                    v,
                    "must be a positive number",
                ));
            }
        }
        let non_negative = [
            ("bg_margin_ratio", self.bg_margin_ratio),
            ("cluster_jump_beams", self.cluster_jump_beams),
            ("foot_min_width_m", self.foot_min_width_m),
            ("merged_max_width_m", self.merged_max_width_m),
            ("foot_max_speed_mps", self.foot_max_speed_mps),
            ("shin_radius_m", self.shin_radius_m),
            ("leg_space_nominal_m", self.leg_space_nominal_m),
            ("leg_space_min_m", self.leg_space_min_m),
            ("init_min_speed_mps", self.init_min_speed_mps),
            ("ped_max_speed_mps", self.ped_max_speed_mps),
            ("ped_grace_secs", self.ped_grace_secs),
            ("ped_merge_m", self.ped_merge_m),
            ("still_secs", self.still_secs),
            ("shapeless_walk_m", self.shapeless_walk_m),
            ("backfill_secs", self.backfill_secs),
            (
                "ped_meas_decorrelation_secs",
                self.ped_meas_decorrelation_secs,
            ),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ParamError::new(
                    format!("laser.{name}"),
                    v,
                    "must be a non-negative number",
                ));
            }
        }
        for (name, v) in [
            ("leg_min_prob", self.leg_min_prob),
            ("leg_confirm_prob", self.leg_confirm_prob),
            ("walk_confirm_prob", self.walk_confirm_prob),
            ("leg_fresh_prob", self.leg_fresh_prob),
            ("lone_confirm_prob", self.lone_confirm_prob),
            ("bg_learn_rate", self.bg_learn_rate),
            ("direction_smoothing", self.direction_smoothing),
        ] {
            if !(v > 0.0 && v <= 1.0) {
                return Err(ParamError::new(
                    format!("laser.{name}"),
                    v,
                    "must be in (0, 1]",
                ));
            }
        }
        if self.foot_min_width_m >= self.foot_max_width_m {
            return Err(ParamError::new(
                "laser.foot_min_width_m",
                self.foot_min_width_m,
                format!("must be below foot_max_width_m = {}", self.foot_max_width_m),
            ));
        }
        if self.leg_space_min_m >= self.leg_space_max_m {
            return Err(ParamError::new(
                "laser.leg_space_min_m",
                self.leg_space_min_m,
                format!("must be below leg_space_max_m = {}", self.leg_space_max_m),
            ));
        }
        if self.foot_min_points == 0 {
            return Err(ParamError::new(
                "laser.foot_min_points",
                0,
                "must be at least 1",
            ));
        }
        if self.bg_reveal_scans == 0 {
            return Err(ParamError::new(
                "laser.bg_reveal_scans",
                0,
                "must be at least 1",
            ));
        }
        Ok(())
    }
}

//! The simulator's configuration: what corpus to plan (participants, interactions, duration)
//! and how the robot's sensors behave. Loaded from `experiments/sim/*.toml`.

use crate::config::ParamError;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::SimError;

/// Length of one laser scan period (the corpus frame), nanoseconds: the extraction's
/// default frame period.
pub const FRAME_NANOS: i64 = crate::catalogue::FRAME_PERIOD_NANOS;
/// The same, seconds.
pub const FRAME_S: f64 = FRAME_NANOS as f64 / 1e9;

/// Which world the sensors observe (`corpus-schema/simulation.md`, "Profiles").
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Profile {
    /// The plain world: ideal laser returns with Gaussian noise, a Kinect that tracks anyone
    /// in its view and range. Kept to tell the extractors' errors from the world's.
    Clean,
    /// The harder world of real sensors: laser mixed pixels, range-dependent noise and dark
    /// clothing; a Kinect that is slow to acquire and loses side-on, seated and near people.
    #[default]
    Realistic,
}

impl Profile {
    pub fn as_str(self) -> &'static str {
        match self {
            Profile::Clean => "clean",
            Profile::Realistic => "realistic",
        }
    }
}

/// Everything `engage simulate` needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimConfig {
    /// Seed of the whole corpus; session `i` uses a stream derived from (seed, i). Default 2015.
    pub seed: u64,
    /// `realistic` (default) or `clean`.
    pub profile: Profile,
    pub plan: PlanParams,
    pub sensors: SensorParams,
    /// The room the microphones hear (`[acoustics]`, `src/simulate/room.rs`).
    pub acoustics: super::room::AcousticsParams,
    /// A robot that drives (`[drive]`, `src/simulate/drive.rs`); off by default.
    pub drive: super::drive::DriveParams,
    /// People standing in the room from the start (`[bystanders]`,
    /// `src/simulate/bystanders.rs`); none by default.
    pub bystanders: super::bystanders::BystanderParams,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            seed: 2015,
            profile: Profile::default(),
            plan: PlanParams::default(),
            sensors: SensorParams::default(),
            acoustics: super::room::AcousticsParams::default(),
            drive: super::drive::DriveParams::default(),
            bystanders: super::bystanders::BystanderParams::default(),
        }
    }
}

/// What the corpus contains. Defaults are the paper's corpus.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlanParams {
    /// Distinct participants. Default 19.
    pub participants: usize,
    /// Interactions (tablet game episodes) in the corpus. Default 29.
    pub interactions: usize,
    /// Distinct participants with at least one interaction. Default 15.
    pub interacting_participants: usize,
    /// Participants recorded in both scenarios. Default 9.
    pub both_scenarios: usize,
    /// Total frames of 80 ms summed over sessions. Default 158200 (3 h 30 min 56 s).
    pub total_frames: u64,
    /// Smallest and largest card-playing group (scenario 2). Defaults 3 and 4.
    pub group_min: usize,
    pub group_max: usize,
    /// Sink tasks the phone asks per scenario-2 session, besides the interactions. Default 1.
    pub sink_tasks_per_group: usize,
    /// Shortest and longest game play, seconds. Defaults 120 and 600 (2 to 10 min).
    pub play_min_s: f64,
    pub play_max_s: f64,
    /// Crossings before the game in scenario 1, inclusive range. Defaults 3 and 6.
    pub crossings_min: usize,
    pub crossings_max: usize,
}

impl Default for PlanParams {
    fn default() -> Self {
        Self {
            participants: 19,
            interactions: 29,
            interacting_participants: 15,
            both_scenarios: 9,
            total_frames: 158_200,
            group_min: 3,
            group_max: 4,
            sink_tasks_per_group: 1,
            play_min_s: 120.0,
            play_max_s: 600.0,
            crossings_min: 3,
            crossings_max: 6,
        }
    }
}

/// How the robot's sensors behave.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensorParams {
    /// Laser angular resolution, degrees. Default 0.5 (541 beams over 270 degrees).
    pub laser_resolution_deg: f64,
    /// Laser range limit, metres. Default 8.0.
    pub laser_range_max_m: f64,
    /// Laser range noise (standard deviation), metres. Default 0.003, as measured on real
    /// 0.35° scanners (`corpus-schema/simulation.md`, *Sensors*).
    pub laser_noise_m: f64,
    /// Probability that a beam returns nothing. Default 0.01.
    pub laser_dropout: f64,
    /// Kinect skeleton rate, Hz. Default 30.
    pub kinect_rate_hz: f64,
    /// Noise of a tracked joint at 2 m (grows with depth squared), metres. Default 0.012.
    pub joint_noise_m: f64,
    /// Extra noise of an inferred joint, metres. Default 0.05.
    pub inferred_noise_m: f64,
    /// Write RGB frames. Default false.
    pub rgb: bool,
    /// RGB frame size, pixels. Defaults 320 x 240.
    pub rgb_width: u32,
    pub rgb_height: u32,
    /// RGB rate, Hz. Default 10.
    pub rgb_rate_hz: f64,
    /// `jpeg` (CompressedImage on the compressed topic) or `raw` (rgb8 Image). Default `jpeg`.
    pub rgb_format: String,
    /// JPEG quality, 1..=100. Default 85.
    pub jpeg_quality: u8,
    /// Side of the face box in the world, metres (what the pasted sprite covers). Default 0.22.
    pub face_box_m: f64,
    /// Write the 4-channel audio. Default true.
    pub audio: bool,
    /// Audio block length, milliseconds. Default 100.
    pub audio_block_ms: u32,
    /// Room noise standard deviation, in 16-bit sample units. Default 40.
    pub noise_level: f64,
    /// RMS of speech at 1 m, in 16-bit sample units. Default 2500.
    pub speech_level: f64,
    /// zstd level of the recordings. Default 3.
    pub zstd_level: u32,
}

impl Default for SensorParams {
    fn default() -> Self {
        Self {
            laser_resolution_deg: 0.5,
            laser_range_max_m: 8.0,
            laser_noise_m: 0.003,
            laser_dropout: 0.01,
            kinect_rate_hz: 30.0,
            joint_noise_m: 0.012,
            inferred_noise_m: 0.05,
            rgb: false,
            rgb_width: 320,
            rgb_height: 240,
            rgb_rate_hz: 10.0,
            rgb_format: "jpeg".into(),
            jpeg_quality: 85,
            face_box_m: 0.22,
            audio: true,
            audio_block_ms: 100,
            noise_level: 40.0,
            speech_level: 2500.0,
            zstd_level: 3,
        }
    }
}

impl SimConfig {
    /// Parses a TOML config and checks it.
    pub fn from_toml_str(text: &str, source: &Path) -> Result<Self, SimError> {
        let c: SimConfig = crate::config::parse(source, text)?;
        c.check().map_err(|e| SimError::Param {
            path: source.to_path_buf(),
            source: e,
        })?;
        Ok(c)
    }

    /// Reads and checks a TOML config file.
    pub fn load(path: &Path) -> Result<Self, SimError> {
        Self::from_toml_str(&crate::config::read(path)?, path)
    }

    /// Names the first bad value.
    pub fn check(&self) -> Result<(), ParamError> {
        self.plan.check()?;
        self.acoustics.check()?;
        self.drive.check()?;
        self.bystanders.check()?;
        if self.drive.enabled && self.sensors.rgb {
            return Err(ParamError::new(
                "sensors.rgb",
                true,
                "is not simulated for a driving robot (drive.enabled): the camera's background is the room seen from home",
            ));
        }
        if self.drive.enabled && self.sensors.audio && self.acoustics.reverberant(self.profile) {
            return Err(ParamError::new(
                "acoustics.room",
                "reverberant",
                "is not simulated for a driving robot (drive.enabled): set acoustics.room = \"anechoic\" or sensors.audio = false",
            ));
        }
        self.sensors.check()
    }
}

impl PlanParams {
    /// Names the first bad value of `[plan]`.
    pub fn check(&self) -> Result<(), ParamError> {
        let p = self;
        if p.participants == 0 {
            return Err(ParamError::new(
                "plan.participants",
                p.participants,
                "must be at least 1",
            ));
        }
        if p.both_scenarios > p.participants {
            return Err(ParamError::new(
                "plan.both_scenarios",
                p.both_scenarios,
                format!("exceeds plan.participants = {}", p.participants),
            ));
        }
        if p.interacting_participants > p.participants
            || p.interacting_participants > p.interactions
        {
            return Err(ParamError::new(
                "plan.interacting_participants",
                p.interacting_participants,
                format!(
                    "must be at most participants ({}) and interactions ({})",
                    p.participants, p.interactions
                ),
            ));
        }
        if p.interactions > 2 * p.interacting_participants {
            return Err(ParamError::new(
                "plan.interactions",
                p.interactions,
                "exceeds 2 per interacting participant",
            ));
        }
        if p.group_min < 2 || p.group_max < p.group_min {
            return Err(ParamError::new(
                "plan.group_min",
                p.group_min,
                format!("/ group_max = {} must satisfy 2 <= min <= max", p.group_max),
            ));
        }
        if !(p.play_min_s > 5.0 && p.play_max_s >= p.play_min_s) {
            return Err(ParamError::new(
                "plan.play_min_s",
                p.play_min_s,
                format!(
                    "/ play_max_s = {} must satisfy 5 < min <= max",
                    p.play_max_s
                ),
            ));
        }
        if p.crossings_max < p.crossings_min {
            return Err(ParamError::new(
                "plan.crossings_max",
                p.crossings_max,
                format!("is below crossings_min = {}", p.crossings_min),
            ));
        }
        if p.total_frames < 100 {
            return Err(ParamError::new(
                "plan.total_frames",
                p.total_frames,
                "is too short (at least 100)",
            ));
        }
        Ok(())
    }
}

impl SensorParams {
    /// Names the first bad value of `[sensors]`.
    pub fn check(&self) -> Result<(), ParamError> {
        let s = self;
        if !(0.05..=2.0).contains(&s.laser_resolution_deg) {
            return Err(ParamError::new(
                "sensors.laser_resolution_deg",
                s.laser_resolution_deg,
                "is outside 0.05..2",
            ));
        }
        if !(1.0..=60.0).contains(&s.laser_range_max_m) {
            return Err(ParamError::new(
                "sensors.laser_range_max_m",
                s.laser_range_max_m,
                "is outside 1..60",
            ));
        }
        if !(0.0..0.5).contains(&s.laser_dropout) || s.laser_noise_m < 0.0 {
            return Err(ParamError::new(
                "sensors.laser_dropout",
                s.laser_dropout,
                format!("/ laser_noise_m = {} out of range", s.laser_noise_m),
            ));
        }
        if !(1.0..=60.0).contains(&s.kinect_rate_hz) {
            return Err(ParamError::new(
                "sensors.kinect_rate_hz",
                s.kinect_rate_hz,
                "is outside 1..60",
            ));
        }
        if s.joint_noise_m < 0.0 || s.inferred_noise_m < 0.0 {
            return Err(ParamError::new(
                "sensors.joint_noise_m/inferred_noise_m",
                format!("{}/{}", s.joint_noise_m, s.inferred_noise_m),
                "must be >= 0",
            ));
        }
        if s.rgb_width < 64 || s.rgb_height < 48 || s.rgb_width > 1920 || s.rgb_height > 1080 {
            return Err(ParamError::new(
                "sensors.rgb_width x rgb_height",
                s.rgb_width,
                format!("x {} is outside 64x48..1920x1080", s.rgb_height),
            ));
        }
        if !(0.5..=30.0).contains(&s.rgb_rate_hz) {
            return Err(ParamError::new(
                "sensors.rgb_rate_hz",
                s.rgb_rate_hz,
                "is outside 0.5..30",
            ));
        }
        if s.rgb_format != "jpeg" && s.rgb_format != "raw" {
            return Err(ParamError::new(
                "sensors.rgb_format",
                format!("{:?}", s.rgb_format),
                "is not \"jpeg\" or \"raw\"",
            ));
        }
        if !(1..=100).contains(&s.jpeg_quality) {
            return Err(ParamError::new(
                "sensors.jpeg_quality",
                s.jpeg_quality,
                "is outside 1..100",
            ));
        }
        if !(0.05..=0.5).contains(&s.face_box_m) {
            return Err(ParamError::new(
                "sensors.face_box_m",
                s.face_box_m,
                "is outside 0.05..0.5",
            ));
        }
        if !(10..=1000).contains(&s.audio_block_ms) || 16_000 * s.audio_block_ms % 1000 != 0 {
            return Err(ParamError::new(
                "sensors.audio_block_ms",
                s.audio_block_ms,
                "must be 10..1000",
            ));
        }
        if s.noise_level < 0.0 || s.speech_level <= 0.0 || s.speech_level > 20_000.0 {
            return Err(ParamError::new(
                "sensors.noise_level",
                s.noise_level,
                format!("/ speech_level = {} out of range", s.speech_level),
            ));
        }
        if !(1..=19).contains(&s.zstd_level) {
            return Err(ParamError::new(
                "sensors.zstd_level",
                s.zstd_level,
                "is outside 1..19",
            ));
        }
        Ok(())
    }
}

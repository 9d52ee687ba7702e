//! The `[extract]` configuration: topic names, synchronisation and each extractor's
//! parameters, read from TOML with unknown keys rejected.

use crate::config::ParamError;
use serde::{Deserialize, Serialize};

use crate::frames::SyncParams;
use crate::recording::Topics;
use crate::sensors::audio::{AudioExtractor, AudioParams};
use crate::sensors::body::{BodyExtractor, BodyParams};
use crate::sensors::face::{FaceExtractor, FaceParams};
use crate::sensors::laser::{LaserExtractor, LaserParams};
use crate::sensors::Extractor;

/// Everything `engage extract` can be told. Every field defaults as documented on its type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct ExtractConfig {
    /// Topic names (defaults: `corpus-schema/recording.md`).
    pub topics: Topics,
    /// 80 ms synchronisation (defaults: `corpus-schema/sync.md`).
    pub sync: SyncParams,
    /// Pedestrian tracking (defaults: `corpus-schema/laser.md`).
    pub laser: LaserParams,
    /// Body pose (defaults: `corpus-schema/body.md`).
    pub body: BodyParams,
    /// Face detection (defaults: `corpus-schema/faces.md`).
    pub face: FaceParams,
    /// Speech activity and sound source (defaults: `corpus-schema/audio.md`).
    pub audio: AudioParams,
    /// Not a configuration key: set by `engage detect`, which replays a recording as a robot
    /// would see it. The face extractor then searches each camera image as soon as the
    /// range sensors have reported past it, instead of gathering windows of images to search
    /// in parallel; the features are the same, each frame is final sooner.
    #[serde(skip)]
    pub online: bool,
}

impl ExtractConfig {
    /// Checks every section; the message names the bad value.
    pub fn check(&self) -> Result<(), ParamError> {
        self.sync.check()?;
        self.laser.check()?;
        self.body.check().map_err(|e| e.to_string())?;
        self.face.check().map_err(|e| e.to_string())?;
        self.audio.check()?;
        Ok(())
    }
}

pub(super) fn build_extractors(cfg: &ExtractConfig) -> Result<Vec<Box<dyn Extractor>>, String> {
    Ok(vec![
        Box::new(LaserExtractor {
            params: cfg.laser.clone(),
        }),
        Box::new(BodyExtractor::new(cfg.body.clone()).map_err(|e| e.to_string())?),
        Box::new(
            FaceExtractor::new(cfg.face.clone())
                .map_err(|e| e.to_string())?
                .searching_in_order(cfg.online),
        ),
        Box::new(AudioExtractor::new(cfg.audio.clone()).map_err(|e| e.to_string())?),
    ])
}

//! The `[extract]` configuration: topic names, synchronisation and each extractor's
//! parameters, read from TOML with unknown keys rejected.

use serde::{Deserialize, Serialize};

use crate::frames::SyncParams;
use crate::recording::Topics;
use crate::sensors::Extractor;

/// Everything `engage extract` can be told. Every field defaults as documented on its type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct ExtractConfig {
    /// Topic names (defaults: `corpus-schema/recording.md`).
    pub topics: Topics,
    /// 80 ms synchronisation (defaults: `corpus-schema/sync.md`).
    pub sync: SyncParams,
}

impl ExtractConfig {
    pub fn check(&self) -> Result<(), String> {
        self.sync.check()
    }

    /// Reads a TOML file holding an `[extract]` table or the bare fields.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        toml::from_str(text).map_err(|e| e.to_string())
    }
}

pub(super) fn build_extractors(_cfg: &ExtractConfig) -> Vec<Box<dyn Extractor>> {
    Vec::new()
}

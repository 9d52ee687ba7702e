//! One way to read a parameter file: every command's TOML goes through [`load`] (or
//! [`read`] and [`parse`] for files with their own structure), and every parameter check
//! reports a [`ParamError`].
//!
//! A parameter file holds either the bare fields of one parameter set, or a whole
//! experiment config (`experiments/*.toml`) from which the set's table is taken
//! (`[extract]`, `[label]`, `[extract.laser]`, ...). Unknown keys are refused (every
//! parameter type is `deny_unknown_fields`), and the checked values are returned, so a
//! typo or a value out of range stops the command with the file, the key and the value.

use std::fmt;
use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;

/// A parameter value out of its allowed range: which parameter, its value, and why it is
/// refused. Parameter checks return it, in the spirit of linfa's `ParamGuard`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct ParamError {
    /// Dotted name of the parameter (`sync.settle_s`); empty for a message that names
    /// the parameter itself (see [`ParamError::from`]).
    pub name: String,
    /// The refused value as written.
    pub value: String,
    /// The allowed range, or why the value is refused (`must be positive`).
    pub why: String,
}

impl ParamError {
    /// `name = value why`.
    pub fn new(name: impl Into<String>, value: impl fmt::Display, why: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value: value.to_string(),
            why: why.into(),
        }
    }

    /// The same error with the parameter's name prefixed by `section.` (the checks of a
    /// nested parameter set name their fields relative to it).
    pub fn within(mut self, section: &str) -> Self {
        if !self.name.is_empty() && !self.name.starts_with(&format!("{section}.")) {
            self.name = format!("{section}.{}", self.name);
        }
        self
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.name.is_empty() {
            write!(f, "{}", self.why)
        } else {
            write!(f, "{} = {} {}", self.name, self.value, self.why)
        }
    }
}

/// A check that still reports a sentence (`"laser.min_points = 0 must be at least 1"`)
/// becomes a `ParamError` whose `why` is that sentence.
impl From<String> for ParamError {
    fn from(message: String) -> Self {
        Self {
            name: String::new(),
            value: String::new(),
            why: message,
        }
    }
}

/// Why a parameter file could not be used. Every variant names the file.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("reading {path}: {source}")]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    /// Not TOML, an unknown key, or a value of the wrong type (the message names it).
    #[error("{path}: {detail}")]
    Parse { path: PathBuf, detail: String },
    /// A value out of range.
    #[error("{path}: {source}")]
    Invalid {
        path: PathBuf,
        source: Box<dyn std::error::Error + Send + Sync>,
    },
}

/// A parameter set read from a file: its place in an experiment config and its check.
pub trait Params: DeserializeOwned + Default {
    /// The table holding it in an experiment config, dotted (`extract.laser`).
    const TABLE: &'static str;
    type Error: std::error::Error + Send + Sync + 'static;
    /// Checks every value, naming the first bad one.
    fn check_params(&self) -> Result<(), Self::Error>;
}

/// Reads a file's text; the error names the file.
pub fn read(path: &Path) -> Result<String, ConfigError> {
    std::fs::read_to_string(path).map_err(|source| ConfigError::Read {
        path: path.to_path_buf(),
        source,
    })
}

/// Parses TOML text into `T` (unknown keys refused where `T` says so); the error names
/// `path`, and the TOML parser's message names the line, the key and the value.
pub fn parse<T: DeserializeOwned>(path: &Path, text: &str) -> Result<T, ConfigError> {
    toml::from_str(text).map_err(|e| ConfigError::Parse {
        path: path.to_path_buf(),
        detail: e.to_string().trim_end().to_string(),
    })
}

/// Checked parameters from TOML `text` read from `path`: its `T::TABLE` table when the
/// text is an experiment config that has one, or else the bare fields.
pub fn from_str<T: Params>(path: &Path, text: &str) -> Result<T, ConfigError> {
    let value: toml::Value = parse(path, text)?;
    let mut table = Some(&value);
    for key in T::TABLE.split('.') {
        table = table.and_then(|t| t.get(key));
    }
    let params: T = match table {
        // The table's own error has no line; say which table it came from.
        Some(t) => t.clone().try_into().map_err(|e| ConfigError::Parse {
            path: path.to_path_buf(),
            detail: format!("[{}]: {}", T::TABLE, e.to_string().trim_end()),
        })?,
        None => parse(path, text)?,
    };
    params.check_params().map_err(|e| ConfigError::Invalid {
        path: path.to_path_buf(),
        source: Box::new(e),
    })?;
    Ok(params)
}

/// Checked parameters from the file at `path`, or the defaults without one.
pub fn load<T: Params>(path: Option<&Path>) -> Result<T, ConfigError> {
    match path {
        None => Ok(T::default()),
        Some(p) => from_str(p, &read(p)?),
    }
}

macro_rules! params {
    ($t:ty, $table:literal, $err:ty) => {
        impl Params for $t {
            const TABLE: &'static str = $table;
            type Error = $err;
            fn check_params(&self) -> Result<(), $err> {
                self.check().map_err(<$err>::from)
            }
        }
    };
}

params!(crate::extract::ExtractConfig, "extract", ParamError);
params!(crate::frames::SyncParams, "extract.sync", ParamError);
params!(
    crate::sensors::laser::LaserParams,
    "extract.laser",
    ParamError
);
params!(
    crate::sensors::body::BodyParams,
    "extract.body",
    crate::sensors::SensorError
);
params!(
    crate::sensors::face::FaceParams,
    "extract.face",
    crate::sensors::face::FaceError
);
params!(
    crate::sensors::audio::AudioParams,
    "extract.audio",
    ParamError
);
params!(
    crate::labels::LabelParams,
    "label",
    crate::labels::LabelError
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::extract::ExtractConfig;
    use crate::labels::LabelParams;

    fn write(text: &str) -> (tempfile::TempDir, PathBuf) {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("params.toml");
        std::fs::write(&p, text).unwrap();
        (dir, p)
    }

    #[test]
    fn a_bad_value_names_the_file_the_key_and_the_value() {
        let (_d, p) = write("[extract.sync]\nsettle_s = 99.0\n");
        let e = load::<ExtractConfig>(Some(&p)).unwrap_err().to_string();
        assert!(e.contains("params.toml"), "{e}");
        assert!(e.contains("sync.settle_s = 99"), "{e}");
        // The same value in a bare [sync] table of an extract file.
        let (_d, p) = write("[sync]\nsettle_s = -1.0\n");
        let e = load::<ExtractConfig>(Some(&p)).unwrap_err();
        let ConfigError::Invalid { source, .. } = &e else {
            panic!("{e}")
        };
        let pe = source.downcast_ref::<ParamError>().expect("a ParamError");
        assert_eq!(
            (pe.name.as_str(), pe.value.as_str()),
            ("sync.settle_s", "-1")
        );
    }

    #[test]
    fn an_unknown_key_is_refused_with_its_name() {
        let (_d, p) = write("[extract.sync]\nsettle = 1.0\n");
        let e = load::<ExtractConfig>(Some(&p)).unwrap_err().to_string();
        assert!(e.contains("params.toml") && e.contains("`settle`"), "{e}");
        let (_d, p) = write("max_dwel_s = 3.0\n");
        let e = load::<LabelParams>(Some(&p)).unwrap_err().to_string();
        assert!(e.contains("params.toml") && e.contains("max_dwel_s"), "{e}");
        // A value of the wrong type is named with its line.
        let (_d, p) = write("\nmax_dwell_s = \"long\"\n");
        let e = load::<LabelParams>(Some(&p)).unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("long"), "{e}");
    }

    #[test]
    fn a_table_of_an_experiment_config_or_the_bare_fields() {
        let (_d, p) = write("seed = 3\n[label]\nepisode_gap_s = 9.0\n[cv]\nfolds = 5\n");
        assert_eq!(load::<LabelParams>(Some(&p)).unwrap().episode_gap_s, 9.0);
        let (_d, p) = write("[extract.sync]\nsettle_s = 2.0\n");
        assert_eq!(
            load::<crate::frames::SyncParams>(Some(&p))
                .unwrap()
                .settle_s,
            2.0
        );
        let (_d, p) = write("settle_s = 3.0\n");
        assert_eq!(
            load::<crate::frames::SyncParams>(Some(&p))
                .unwrap()
                .settle_s,
            3.0
        );
        assert_eq!(load::<LabelParams>(None).unwrap(), LabelParams::default());
        let e = load::<LabelParams>(Some(Path::new("/nonexistent/p.toml"))).unwrap_err();
        assert!(e.to_string().contains("/nonexistent/p.toml"), "{e}");
    }

    #[test]
    fn a_sentence_becomes_a_param_error() {
        let e = ParamError::from("laser.min_points = 0 must be at least 1".to_string());
        assert_eq!(e.to_string(), "laser.min_points = 0 must be at least 1");
        let e = ParamError::new("settle_s", 99.0, "must be between 0 and 60 seconds");
        assert_eq!(
            e.within("sync").to_string(),
            "sync.settle_s = 99 must be between 0 and 60 seconds"
        );
    }
}

//! Expert corrections that survive re-runs: a CSV file `session,start_s,end_s,label`
//! (robot-clock seconds, like the notes; blank lines and lines starting with `#` are
//! skipped; ids and labels hold no commas); every frame of `session` with
//! `start_s <= time <= end_s` gets `label`, after all rules. Rows apply in file order, so a
//! later row wins where two overlap. A contradiction inside an override's span counts as
//! reviewed.

use std::path::{Path, PathBuf};

use crate::catalogue::Label;

use super::params::nanos;
use super::rules::SessionLabels;
use super::LabelError;

/// One correction.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    pub session: String,
    pub start_nanos: i64,
    pub end_nanos: i64,
    pub label: Label,
    /// 1-based line in the file (header = 1).
    pub line: usize,
}

/// Reads an overrides file; errors name the line.
pub fn read_overrides(path: &Path) -> Result<Vec<Override>, LabelError> {
    let text = std::fs::read_to_string(path).map_err(|e| LabelError::Io {
        path: path.to_path_buf(),
        source: e,
    })?;
    parse_overrides(&text, path)
}

/// Parses overrides CSV text; `source` names the file in errors.
pub fn parse_overrides(text: &str, source: &Path) -> Result<Vec<Override>, LabelError> {
    let err = |line: usize, detail: String| LabelError::Overrides {
        path: PathBuf::from(source),
        line,
        detail,
    };
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let header: Vec<&str> = lines
        .next()
        .map(|(_, l)| l.split(',').map(str::trim).collect())
        .unwrap_or_default();
    if header != ["session", "start_s", "end_s", "label"] {
        return Err(err(
            1,
            format!(
                "header is {header:?}, expected [\"session\", \"start_s\", \"end_s\", \"label\"]"
            ),
        ));
    }
    let mut out = Vec::new();
    for (line, l) in lines {
        let rec: Vec<&str> = l.split(',').map(str::trim).collect();
        if rec.len() != 4 {
            return Err(err(
                line,
                format!(
                    "{} fields, expected 4 (session,start_s,end_s,label)",
                    rec.len()
                ),
            ));
        }
        let num = |k: usize, name: &str| -> Result<f64, LabelError> {
            rec[k]
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| err(line, format!("{name} {:?} is not a number", &rec[k])))
        };
        let (start, end) = (num(1, "start_s")?, num(2, "end_s")?);
        if end < start {
            return Err(err(line, format!("end_s {end} is before start_s {start}")));
        }
        let label = Label::parse(rec[3]).ok_or_else(|| {
            err(line, format!("label {:?} is not one of will_interact, interact, leave_interact, no_one, someone_around", &rec[3]))
        })?;
        if rec[0].is_empty() {
            return Err(err(line, "session is empty".into()));
        }
        out.push(Override {
            session: rec[0].to_string(),
            start_nanos: nanos(start),
            end_nanos: nanos(end),
            label,
            line,
        });
    }
    Ok(out)
}

/// Applies the overrides of `session` to its labels; returns the number of frames whose
/// label changed, and marks contradictions inside an override's span as reviewed by
/// removing them (returned apart).
pub fn apply_overrides(
    session: &str,
    labels: &mut SessionLabels,
    overrides: &[Override],
) -> (usize, Vec<super::Contradiction>) {
    let mine: Vec<&Override> = overrides.iter().filter(|o| o.session == session).collect();
    let mut changed = 0;
    for o in &mine {
        let a = labels.time_nanos.partition_point(|&t| t < o.start_nanos);
        let z = labels.time_nanos.partition_point(|&t| t <= o.end_nanos);
        for i in a..z {
            if labels.labels[i] != o.label {
                changed += 1;
                labels.labels[i] = o.label;
            }
            if !matches!(
                o.label,
                Label::WillInteract | Label::Interact | Label::LeaveInteract
            ) {
                labels.target_participant[i].clear();
            }
        }
    }
    let (reviewed, remaining): (Vec<_>, Vec<_>) = std::mem::take(&mut labels.contradictions)
        .into_iter()
        .partition(|c| {
            mine.iter()
                .any(|o| o.start_nanos <= c.time_nanos && c.time_nanos <= o.end_nanos)
        });
    labels.contradictions = remaining;
    (changed, reviewed)
}

//! Labeling a corpus directory: for every `frames/<session>.parquet`, the touches and the
//! session metadata of `recordings/<session>.mcap` and the notes of `notes/<session>.csv`
//! (or, without that file, the notes carried in the recording), the rules, the overrides,
//! a review sheet, and one `corpus.parquet` with every frame plus `label`,
//! `participants`, `target_participant` and `scenario`, sorted by session and time.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use rayon::prelude::*;
use serde::Serialize;

use crate::catalogue::Label;
use crate::recording::msgs::Touch;
use crate::recording::notes::{self, Note};
use crate::recording::{Recording, Topics};
use crate::table::{Column, Table};

use super::overrides::{apply_overrides, read_overrides, Override};
use super::params::LabelParams;
use super::rules::{label_session, EpisodeLabels};
use super::{review, Contradiction, LabelError};

/// How to label a corpus.
#[derive(Clone, Default)]
pub struct LabelOptions<'a> {
    pub params: LabelParams,
    /// An overrides CSV applied after the rules.
    pub overrides: Option<PathBuf>,
    /// Write the 3-class corpus (interact dropped, leave_interact as someone_around).
    pub three_class: bool,
    /// Output file; default `DIR/corpus.parquet`, or `DIR/corpus3.parquet` for three classes
    /// (with `session`: `DIR/labels/<session>.parquet`, or `DIR/labels3/...`).
    pub out: Option<PathBuf>,
    /// Label only this session (one job of a cluster array); the per-session tables, joined
    /// in session order by `engage merge`, are the corpus table, byte for byte.
    pub session: Option<String>,
    /// Skip the review sheets.
    pub no_review: bool,
    /// Called with each session id once it is labeled.
    pub progress: Option<&'a (dyn Fn(&str) + Sync)>,
}

/// What happened to one session.
#[derive(Debug, Clone, Serialize)]
pub struct SessionSummary {
    pub session: String,
    pub scenario: i64,
    pub frames: usize,
    /// Frames per label (five classes, before the 3-class map).
    pub counts: BTreeMap<String, usize>,
    pub episodes: Vec<EpisodeLabels>,
    /// Contradictions left after the overrides.
    pub contradictions: Vec<Contradiction>,
    /// Contradictions inside an override's span.
    pub reviewed: Vec<Contradiction>,
    pub overridden_frames: usize,
    pub review_sheet: Option<PathBuf>,
}

/// What a labeling run wrote.
#[derive(Debug, Clone, Serialize)]
pub struct LabelSummary {
    pub out: PathBuf,
    pub three_class: bool,
    pub params_hash: String,
    /// Rows written.
    pub rows: usize,
    pub sessions: Vec<SessionSummary>,
    /// Override lines naming a session the corpus does not have.
    pub unused_override_lines: Vec<usize>,
}

impl LabelSummary {
    /// Contradictions left in all sessions.
    pub fn unresolved(&self) -> usize {
        self.sessions.iter().map(|s| s.contradictions.len()).sum()
    }
}

/// Labels `corpus_dir` with the default output path and review sheets.
pub fn label_corpus(
    corpus_dir: &Path,
    params: &LabelParams,
    overrides: Option<&Path>,
    three_class: bool,
) -> Result<LabelSummary, LabelError> {
    let opts = LabelOptions {
        params: params.clone(),
        overrides: overrides.map(Path::to_path_buf),
        three_class,
        ..LabelOptions::default()
    };
    label_corpus_with(corpus_dir, &opts)
}

/// Session ids of a corpus: the stems of `frames/*.parquet`, sorted.
pub fn sessions(corpus_dir: &Path) -> Result<Vec<String>, LabelError> {
    let dir = corpus_dir.join("frames");
    let rd = std::fs::read_dir(&dir).map_err(|e| LabelError::Io {
        path: dir.clone(),
        source: e,
    })?;
    let mut out = Vec::new();
    for e in rd {
        let p = e
            .map_err(|e| LabelError::Io {
                path: dir.clone(),
                source: e,
            })?
            .path();
        if p.extension().and_then(|x| x.to_str()) == Some("parquet") {
            if let Some(s) = p.file_stem().and_then(|s| s.to_str()) {
                if !s.starts_with('.') {
                    out.push(s.to_string());
                }
            }
        }
    }
    out.sort();
    Ok(out)
}

/// Labels every session of `corpus_dir` and writes the corpus Parquet.
pub fn label_corpus_with(
    corpus_dir: &Path,
    opts: &LabelOptions,
) -> Result<LabelSummary, LabelError> {
    opts.params.check()?;
    let mut ids = sessions(corpus_dir)?;
    if ids.is_empty() {
        return Err(LabelError::NoSessions {
            dir: corpus_dir.to_path_buf(),
        });
    }
    if let Some(one) = &opts.session {
        if !ids.contains(one) {
            return Err(LabelError::MissingInput {
                session: one.clone(),
                detail: format!(
                    "no frames {}",
                    corpus_dir
                        .join("frames")
                        .join(format!("{one}.parquet"))
                        .display()
                ),
            });
        }
        ids = vec![one.clone()];
    }
    let overrides = match &opts.overrides {
        Some(p) => read_overrides(p)?,
        None => Vec::new(),
    };
    let unused_override_lines: Vec<usize> = overrides
        .iter()
        .filter(|o| opts.session.is_none() && !ids.contains(&o.session))
        .map(|o| o.line)
        .collect();
    let results: Vec<Result<(SessionSummary, Table), LabelError>> = ids
        .par_iter()
        .map(|id| {
            let r = label_one(corpus_dir, id, opts, &overrides);
            if let Some(f) = opts.progress {
                f(id);
            }
            r
        })
        .collect();
    let mut summaries = Vec::with_capacity(ids.len());
    let mut tables = Vec::with_capacity(ids.len());
    for r in results {
        let (s, t) = r?;
        summaries.push(s);
        tables.push(t);
    }
    let mut table = concat(&tables, &ids)?;
    let params_json = serde_json::to_string(&opts.params).expect("params serialise");
    table
        .metadata
        .insert("engage_version".into(), env!("CARGO_PKG_VERSION").into());
    table
        .metadata
        .insert("catalogue_hash".into(), crate::catalogue::catalogue_hash());
    table
        .metadata
        .insert("label_params_hash".into(), opts.params.hash());
    table.metadata.insert("label_params".into(), params_json);
    table.metadata.insert(
        "label_classes".into(),
        if opts.three_class { "3" } else { "5" }.into(),
    );
    if let Some(p) = &opts.overrides {
        table
            .metadata
            .insert("label_overrides".into(), p.display().to_string());
    }
    let out = opts
        .out
        .clone()
        .unwrap_or_else(|| default_out(corpus_dir, opts));
    table.write_parquet(&out)?;
    Ok(LabelSummary {
        out,
        three_class: opts.three_class,
        params_hash: opts.params.hash(),
        rows: table.n_rows(),
        sessions: summaries,
        unused_override_lines,
    })
}

fn default_out(corpus_dir: &Path, opts: &LabelOptions) -> PathBuf {
    match (&opts.session, opts.three_class) {
        (Some(s), false) => corpus_dir.join("labels").join(format!("{s}.parquet")),
        (Some(s), true) => corpus_dir.join("labels3").join(format!("{s}.parquet")),
        (None, false) => corpus_dir.join("corpus.parquet"),
        (None, true) => corpus_dir.join("corpus3.parquet"),
    }
}

/// Touches (robot clock, sorted) and the session's scenario and notes from its recording.
fn recording_inputs(corpus_dir: &Path, id: &str) -> Result<(Vec<i64>, i64, Vec<Note>), LabelError> {
    let mcap = corpus_dir.join("recordings").join(format!("{id}.mcap"));
    let bag = mcap.with_extension("bag");
    let rec_path = if !mcap.exists() && bag.exists() {
        bag
    } else {
        mcap
    };
    if !rec_path.exists() {
        return Err(LabelError::MissingInput {
            session: id.into(),
            detail: format!("no recording {}", rec_path.display()),
        });
    }
    let topics = Topics::default();
    let rec = Recording::open(&rec_path, &topics)?;
    let mut touches: Vec<i64> = rec
        .read::<Touch>(&topics.touches, |m| m.header.stamp_nanos)?
        .unwrap_or_default()
        .into_iter()
        .map(|s| s.time_nanos)
        .collect();
    touches.sort_unstable();
    let span = (rec.session.end_nanos > rec.session.start_nanos)
        .then_some((rec.session.start_nanos, rec.session.end_nanos));
    let notes_path = corpus_dir.join("notes").join(format!("{id}.csv"));
    let notes = if notes_path.exists() {
        notes::read_file(&notes_path, span)?
    } else {
        match rec.notes() {
            Some(n) => n?,
            None => {
                return Err(LabelError::MissingInput {
                    session: id.into(),
                    detail: format!(
                        "no notes: neither {} nor notes in {}",
                        notes_path.display(),
                        rec_path.display()
                    ),
                })
            }
        }
    };
    Ok((touches, rec.session.scenario as i64, notes))
}

fn label_one(
    corpus_dir: &Path,
    id: &str,
    opts: &LabelOptions,
    overrides: &[Override],
) -> Result<(SessionSummary, Table), LabelError> {
    let mut frames = Table::read(&corpus_dir.join("frames").join(format!("{id}.parquet")))?;
    if frames.column("session").is_err() {
        let n = frames.n_rows();
        frames.names.insert(0, "session".into());
        frames
            .columns
            .insert(0, Column::Str(vec![id.to_string(); n]));
    }
    let (touches, scenario, notes) = recording_inputs(corpus_dir, id)?;
    let mut labels = label_session(&frames, &touches, &notes, &opts.params)?;
    let (overridden_frames, reviewed) = apply_overrides(id, &mut labels, overrides);
    let review_sheet = if opts.no_review {
        None
    } else {
        let dir = corpus_dir.join("review");
        let svg_path = dir.join(format!("{id}.svg"));
        let svg = review::review_svg(id, &frames, &touches, &notes, &labels)?;
        crate::fsio::write_bytes_atomic(&svg_path, svg.as_bytes()).map_err(|e| LabelError::Io {
            path: svg_path.clone(),
            source: e,
        })?;
        review::write_png(&svg, &dir.join(format!("{id}.png")))?;
        Some(svg_path)
    };
    let mut counts = BTreeMap::new();
    for l in &labels.labels {
        *counts.entry(l.as_str().to_string()).or_insert(0) += 1;
    }
    let n = labels.labels.len();
    let keep: Vec<usize> = (0..n)
        .filter(|&i| !opts.three_class || labels.labels[i].three_class().is_some())
        .collect();
    let mut out = Table::new();
    for (name, col) in frames.names.iter().zip(&frames.columns) {
        out.push(name, select(col, &keep));
    }
    let label_text = |l: Label| {
        if opts.three_class {
            l.three_class().unwrap_or(l)
        } else {
            l
        }
        .as_str()
        .to_string()
    };
    out.push(
        "label",
        Column::Str(keep.iter().map(|&i| label_text(labels.labels[i])).collect()),
    );
    out.push(
        "participants",
        Column::Str(
            keep.iter()
                .map(|&i| labels.participants[i].clone())
                .collect(),
        ),
    );
    out.push(
        "target_participant",
        Column::Str(
            keep.iter()
                .map(|&i| labels.target_participant[i].clone())
                .collect(),
        ),
    );
    out.push("scenario", Column::Int(vec![scenario; keep.len()]));
    let summary = SessionSummary {
        session: id.to_string(),
        scenario,
        frames: n,
        counts,
        episodes: labels.episodes.clone(),
        contradictions: labels.contradictions.clone(),
        reviewed,
        overridden_frames,
        review_sheet,
    };
    Ok((summary, out))
}

fn select(col: &Column, keep: &[usize]) -> Column {
    match col {
        Column::Num(v) => Column::Num(keep.iter().map(|&i| v[i]).collect()),
        Column::Int(v) => Column::Int(keep.iter().map(|&i| v[i]).collect()),
        Column::Str(v) => Column::Str(keep.iter().map(|&i| v[i].clone()).collect()),
    }
}

/// Joins session tables that must have the same columns with the same types.
fn concat(tables: &[Table], ids: &[String]) -> Result<Table, LabelError> {
    let first = &tables[0];
    let mut out = Table::new();
    for (c, name) in first.names.iter().enumerate() {
        let mut col = match &first.columns[c] {
            Column::Num(_) => Column::Num(Vec::new()),
            Column::Int(_) => Column::Int(Vec::new()),
            Column::Str(_) => Column::Str(Vec::new()),
        };
        for (t, id) in tables.iter().zip(ids) {
            let mismatch = || LabelError::Frames {
                session: id.clone(),
                detail: format!(
                    "columns differ from session {} (at column {name:?})",
                    ids[0]
                ),
            };
            if t.names.len() != first.names.len() || t.names[c] != *name {
                return Err(mismatch());
            }
            match (&mut col, &t.columns[c]) {
                (Column::Num(a), Column::Num(b)) => a.extend_from_slice(b),
                (Column::Num(a), Column::Int(b)) => a.extend(b.iter().map(|&x| x as f64)),
                (Column::Int(a), Column::Int(b)) => a.extend_from_slice(b),
                (Column::Str(a), Column::Str(b)) => a.extend_from_slice(b),
                _ => return Err(mismatch()),
            }
        }
        out.push(name, col);
    }
    Ok(out)
}

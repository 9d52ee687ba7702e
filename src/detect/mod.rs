//! `engage detect`: a trained model applied to a recording the way a robot would run it
//! online at 12.5 Hz. The recording is replayed in time order through the extractors, the
//! synchroniser and the model, frame by frame, each decision using only what was known at
//! that frame; `will_interact` decisions are smoothed into detections (onsets). Where the
//! recording has touches (and notes), each interaction's lead before its first touch is
//! reported: online (the last onset before the touch) and by the anticipation figure's rule
//! of `engage reproduce` (k consecutive frames inside the labelled approach). Optionally
//! writes an annotated MCAP ([`annotate`]) and the per-frame predictions.

pub mod annotate;
pub mod replay;
pub mod smooth;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::Serialize;

use crate::catalogue::{catalogue, Label};
use crate::extract::{ExtractConfig, Pacing};
use crate::labels::{label_session, touch_episodes, LabelParams};
use crate::learn::anticipation::{anticipation, AnticipationParams, AnticipationReport, Roles};
use crate::learn::model::{ModelError, TrainedModel};
use crate::recording::msgs::Touch;
use crate::recording::{notes, Recording};
use crate::table::{Column, Table};

use annotate::{Annotator, Decision};
use smooth::{Smoother, Smoothing};

/// Why detection failed.
#[derive(Debug, thiserror::Error)]
pub enum DetectError {
    #[error(transparent)]
    Extract(#[from] crate::extract::ExtractError),
    #[error(transparent)]
    Recording(#[from] crate::recording::RecordingError),
    #[error(transparent)]
    Table(#[from] crate::table::TableError),
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error(transparent)]
    Label(#[from] crate::labels::LabelError),
    #[error(transparent)]
    Notes(#[from] notes::NotesError),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{0}")]
    Frames(String),
    #[error(
        "the model has no will_interact class (classes: {0}): it cannot anticipate interactions"
    )]
    NoWillInteract(String),
}

/// How to run a detection.
#[derive(Debug, Clone, Default)]
pub struct DetectOptions {
    pub extract: ExtractConfig,
    pub smoothing: Smoothing,
    /// Consecutive frames of the anticipation figure's rule; default 5 (as `engage reproduce`).
    pub k: usize,
    pub labels: LabelParams,
    /// Notes file; default `notes/<stem>.csv` beside the recordings directory, else the
    /// notes the recording carries.
    pub notes: Option<PathBuf>,
    /// Annotated MCAP to write.
    pub out: Option<PathBuf>,
    /// Per-frame predictions table to write (.parquet or .csv).
    pub predictions: Option<PathBuf>,
    /// An onset counts as announcing a touch when it is at most this many seconds before it.
    pub max_lead_s: f64,
    /// Replay at this many times the recording's speed (1: as the robot received it), with
    /// each camera image searched as soon as it can be; `None`: as fast as it can be read,
    /// with the camera's images gathered into windows searched in parallel. The features
    /// are the same.
    pub pace: Option<f64>,
}

/// Per-frame latency, ms.
#[derive(Debug, Clone, Serialize)]
pub struct Latency {
    pub median_ms: f64,
    pub p99_ms: f64,
    pub max_ms: f64,
}

/// An interaction's first touch and the detection that announced it online.
#[derive(Debug, Clone, Serialize)]
pub struct TouchLead {
    pub first_touch_nanos: i64,
    /// The last onset at most `max_lead_s` before the touch.
    pub onset_nanos: Option<i64>,
    pub lead_s: Option<f64>,
}

/// Leads against the labels the notes and touches give.
#[derive(Debug, Clone, Serialize)]
pub struct Evaluation {
    /// Where the notes came from.
    pub notes: String,
    /// The anticipation figure of `engage reproduce` on this recording's predictions.
    pub anticipation: AnticipationReport,
}

/// What a detection run found and how fast it ran.
#[derive(Debug, Clone, Serialize)]
pub struct DetectReport {
    pub session: String,
    pub recording: PathBuf,
    pub model_config_hash: String,
    pub frames: usize,
    /// Recording time covered by the frames (80 ms each).
    pub duration_s: f64,
    pub wall_seconds: f64,
    /// Wall seconds of the replay outside the decisions: waiting for the reader, the
    /// extractors and the synchroniser (which run alongside the decisions).
    pub extract_seconds: f64,
    /// Wall seconds in the decisions and the annotated recording.
    pub decide_seconds: f64,
    /// Recording seconds per wall second.
    pub realtime_factor: f64,
    /// From the instant a frame is final (the last extractor it waited for has done with
    /// the input that completed it) to its smoothed decision: what a robot waits for.
    pub latency: Latency,
    /// Of which the decision itself (feature selection, scaling, model, smoothing).
    pub compute: Latency,
    /// Paced replays only: from the instant the frame's time came on the paced clock to its
    /// decision, so including the wait for every sensor to report past it (the
    /// synchroniser's settling, the camera's next image): how far a robot's decisions
    /// trail the world.
    pub behind: Option<Latency>,
    pub smoothing: Smoothing,
    /// Times of the detections' onsets (robot clock).
    pub onsets_nanos: Vec<i64>,
    pub first_frame_nanos: i64,
    /// Frames per predicted class.
    pub predicted: BTreeMap<String, usize>,
    /// One entry per touch episode, when the recording has touches.
    pub touch_leads: Vec<TouchLead>,
    /// When notes were found.
    pub evaluation: Option<Evaluation>,
    pub annotated: Option<PathBuf>,
}

/// Per-frame outputs kept for the evaluation and the predictions table.
#[derive(Default)]
struct Kept {
    times: Vec<i64>,
    class: Vec<usize>,
    scores: Vec<f64>,
    active: Vec<bool>,
    /// The label rules' columns ([`crate::labels::track::REQUIRED_COLUMNS`] but time).
    track: Vec<Vec<f64>>,
    latency: Vec<f64>,
    compute: Vec<f64>,
    behind: Vec<f64>,
}

/// Runs `model` over the recording at `path`.
pub fn detect(
    path: &Path,
    model: &TrainedModel,
    opts: &DetectOptions,
) -> Result<DetectReport, DetectError> {
    let start = Instant::now();
    let classes = &model.header.classes;
    let will = classes
        .iter()
        .position(|c| c == Label::WillInteract.as_str())
        .ok_or_else(|| DetectError::NoWillInteract(classes.join(", ")))?;
    let cat = catalogue();
    let feat_idx = model.feature_indices(
        &cat.names()
            .iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>(),
        path,
    )?;
    let track_cols: Vec<usize> = crate::labels::track::REQUIRED_COLUMNS[1..]
        .iter()
        .map(|c| {
            cat.index_of(c)
                .expect("label columns are catalogue features")
        })
        .collect();
    let target_col = cat.index_of("cible_id");
    let is_mcap = std::fs::File::open(path)
        .and_then(|mut f| {
            let mut m = [0u8; 8];
            std::io::Read::read_exact(&mut f, &mut m).map(|_| m == *b"\x89MCAP0\r\n")
        })
        .unwrap_or(false);
    let file;
    let map = match (&opts.out, is_mcap) {
        (Some(_), true) => {
            file = std::fs::File::open(path).map_err(|e| io(path, e))?;
            // SAFETY: the recording is only read; engage does not write to its inputs.
            Some(unsafe { memmap2::Mmap::map(&file) }.map_err(|e| io(path, e))?)
        }
        _ => None,
    };
    let meta = BTreeMap::from([
        (
            "model_config_hash".to_string(),
            model.header.config_hash.clone(),
        ),
        ("classes".to_string(), classes.join(",")),
        ("features".to_string(), model.header.features.join(",")),
        (
            "smoothing".to_string(),
            serde_json::to_string(&opts.smoothing).unwrap_or_default(),
        ),
        (
            "engage_version".to_string(),
            env!("CARGO_PKG_VERSION").to_string(),
        ),
    ]);
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut annotator = match &opts.out {
        Some(out) => Some(Annotator::create(
            out,
            map.as_deref().map(|m| (m, path)),
            &model.header.features,
            classes,
            &stem,
            meta,
        )?),
        None => None,
    };
    let mut smoother = Smoother::new(opts.smoothing);
    let mut kept = Kept {
        track: vec![Vec::new(); track_cols.len()],
        ..Kept::default()
    };
    let mut onsets = Vec::new();
    let mut x = vec![0.0; feat_idx.len()];
    // paced as a robot would be, each camera image is searched as soon as it can be
    let pacing = opts.pace.map(Pacing::new);
    let cfg = ExtractConfig {
        online: pacing.is_some(),
        ..opts.extract.clone()
    };
    let replayed = replay::replay(path, &cfg, pacing.clone(), &mut |f, ready| {
        let t0 = Instant::now();
        for (v, &j) in x.iter_mut().zip(&feat_idx) {
            *v = f.values[j];
        }
        let (c, s) = model.predict(&x, 1);
        let step = smoother.step(Some(c[0] == will));
        if step.onset {
            onsets.push(f.time_nanos);
        }
        // the decision itself; writing the annotation is not what a robot waits for
        kept.compute.push(t0.elapsed().as_secs_f64() * 1e3);
        kept.latency.push(ready.elapsed().as_secs_f64() * 1e3);
        if let Some(due) = pacing.as_ref().and_then(|p| p.due(f.time_nanos)) {
            kept.behind.push(due.elapsed().as_secs_f64() * 1e3);
        }
        if let Some(a) = annotator.as_mut() {
            let target = target_col.map(|j| f.values[j]).filter(|v| *v >= 0.0);
            a.frame(
                f,
                &Decision {
                    features: &x,
                    class: &classes[c[0]],
                    scores: &s,
                    active: step.active,
                    onset: step.onset,
                    target_id: target.map(|v| v as i64),
                },
            )?;
        }
        kept.times.push(f.time_nanos);
        kept.class.push(c[0]);
        kept.scores.extend_from_slice(&s);
        kept.active.push(step.active);
        for (col, &j) in kept.track.iter_mut().zip(&track_cols) {
            col.push(f.values[j]);
        }
        Ok(())
    })?;
    let annotated = annotator.map(|a| a.finish()).transpose()?;
    let session = if replayed.session.is_empty() {
        stem
    } else {
        replayed.session.clone()
    };
    let (touches, notes_found) = touches_and_notes(path, opts)?;
    let eps = touch_episodes(&touches, &opts.labels).0;
    let touch_leads = eps
        .iter()
        .map(|e| online_lead(e.first_touch_nanos, &onsets, opts.max_lead_s))
        .collect();
    let evaluation = match notes_found {
        Some((notes, from)) => Some(evaluate(
            &session, &kept, &touches, &notes, from, model, opts,
        )?),
        None => None,
    };
    if let Some(p) = &opts.predictions {
        write_predictions(p, &session, &kept, model)?;
    }
    let mut predicted = BTreeMap::new();
    for &c in &kept.class {
        *predicted.entry(classes[c].clone()).or_insert(0) += 1;
    }
    let wall = start.elapsed().as_secs_f64();
    let duration_s = kept.times.len() as f64 * 0.08;
    Ok(DetectReport {
        session,
        recording: path.to_path_buf(),
        model_config_hash: model.header.config_hash.clone(),
        frames: replayed.frames,
        duration_s,
        wall_seconds: wall,
        extract_seconds: replayed.seconds - replayed.on_frame_seconds,
        decide_seconds: replayed.on_frame_seconds,
        realtime_factor: if wall > 0.0 { duration_s / wall } else { 0.0 },
        latency: latency(&kept.latency),
        compute: latency(&kept.compute),
        behind: pacing.map(|_| latency(&kept.behind)),
        smoothing: opts.smoothing,
        onsets_nanos: onsets,
        first_frame_nanos: kept.times.first().copied().unwrap_or(0),
        predicted,
        touch_leads,
        evaluation,
        annotated,
    })
}

fn io(path: &Path, source: std::io::Error) -> DetectError {
    DetectError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// The last onset at most `max_lead_s` before the touch.
fn online_lead(touch: i64, onsets: &[i64], max_lead_s: f64) -> TouchLead {
    let window = (max_lead_s * 1e9) as i64;
    let onset = onsets
        .iter()
        .rev()
        .find(|&&o| o <= touch && touch - o <= window)
        .copied();
    TouchLead {
        first_touch_nanos: touch,
        onset_nanos: onset,
        lead_s: onset.map(|o| (touch - o) as f64 / 1e9),
    }
}

fn latency(ms: &[f64]) -> Latency {
    let mut v = ms.to_vec();
    v.sort_by(f64::total_cmp);
    let at = |q: f64| {
        if v.is_empty() {
            0.0
        } else {
            v[((v.len() - 1) as f64 * q).round() as usize]
        }
    };
    Latency {
        median_ms: at(0.5),
        p99_ms: at(0.99),
        max_ms: at(1.0),
    }
}

/// Touches of the recording, and its notes with where they came from (`None` without notes).
#[allow(clippy::type_complexity)]
fn touches_and_notes(
    path: &Path,
    opts: &DetectOptions,
) -> Result<(Vec<i64>, Option<(Vec<notes::Note>, String)>), DetectError> {
    let rec = Recording::open(path, &opts.extract.topics)?;
    let mut touches: Vec<i64> = rec
        .read::<Touch>(&opts.extract.topics.touches, |m| m.header.stamp_nanos)?
        .unwrap_or_default()
        .into_iter()
        .map(|s| s.time_nanos)
        .collect();
    touches.sort_unstable();
    let span = (rec.session.end_nanos > rec.session.start_nanos)
        .then_some((rec.session.start_nanos, rec.session.end_nanos));
    // the corpus layout `engage label` reads: DIR/recordings/S.mcap and DIR/notes/S.csv
    let beside = path.parent().and_then(Path::parent).map(|d| {
        d.join("notes").join(format!(
            "{}.csv",
            path.file_stem().unwrap_or_default().to_string_lossy()
        ))
    });
    let file = opts.notes.clone().or(beside.filter(|p| p.exists()));
    let notes = match file {
        Some(f) => Some((notes::read_file(&f, span)?, f.display().to_string())),
        None => rec
            .notes()
            .transpose()?
            .map(|n| (n, "recording".to_string())),
    };
    Ok((touches, notes))
}

fn evaluate(
    session: &str,
    kept: &Kept,
    touches: &[i64],
    notes: &[notes::Note],
    from: String,
    model: &TrainedModel,
    opts: &DetectOptions,
) -> Result<Evaluation, DetectError> {
    let mut frames = Table::new();
    let n = kept.times.len();
    frames.push("session", Column::Str(vec![session.to_string(); n]));
    frames.push("time_nanos", Column::Int(kept.times.clone()));
    for (name, col) in crate::labels::track::REQUIRED_COLUMNS[1..]
        .iter()
        .zip(&kept.track)
    {
        frames.push(name, Column::Num(col.clone()));
    }
    let labels = label_session(&frames, touches, notes, &opts.labels)?;
    let classes = &model.header.classes;
    // labels the model does not know (another label map) never match a prediction
    let truth: Vec<usize> = labels
        .labels
        .iter()
        .map(|l| {
            classes
                .iter()
                .position(|c| c == l.as_str())
                .unwrap_or(usize::MAX)
        })
        .collect();
    let idx = |l: Label| {
        classes
            .iter()
            .position(|c| c == l.as_str())
            .unwrap_or(usize::MAX - 1)
    };
    let report = anticipation(
        &kept.times,
        &vec![session.to_string(); n],
        &truth,
        &kept.class.iter().map(|&c| Some(c)).collect::<Vec<_>>(),
        Roles {
            will_interact: idx(Label::WillInteract),
            interact: idx(Label::Interact),
            someone_around: idx(Label::SomeoneAround),
        },
        &AnticipationParams { k: opts.k.max(1) },
    );
    Ok(Evaluation {
        notes: from,
        anticipation: report,
    })
}

fn write_predictions(
    path: &Path,
    session: &str,
    kept: &Kept,
    model: &TrainedModel,
) -> Result<(), DetectError> {
    let n = kept.times.len();
    let classes = &model.header.classes;
    let nc = classes.len();
    let mut t = Table::new();
    t.push("session", Column::Str(vec![session.to_string(); n]));
    t.push("time_nanos", Column::Int(kept.times.clone()));
    t.push(
        "predicted",
        Column::Str(kept.class.iter().map(|&c| classes[c].clone()).collect()),
    );
    for (c, name) in classes.iter().enumerate() {
        t.push(
            &format!("score_{name}"),
            Column::Num((0..n).map(|i| kept.scores[i * nc + c]).collect()),
        );
    }
    t.push(
        "detection",
        Column::Int(kept.active.iter().map(|&a| i64::from(a)).collect()),
    );
    t.metadata
        .insert("model_config_hash".into(), model.header.config_hash.clone());
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"))
    {
        t.write_csv(path)?;
    } else {
        t.write_parquet(path)?;
    }
    Ok(())
}

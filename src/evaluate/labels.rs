//! Agreement of a labeled corpus with the simulator's ground truth
//! (`DIR/truth/<session>_frames.parquet`, label from the true intentions): frame agreement,
//! Cohen's kappa, per-class agreement and the confusion matrix, overall and per session.
//! This is the only place labels meet the truth; labeling never reads it.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::catalogue::Label;
use crate::table::{Column, Table, TableError};

/// Why an agreement could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum LabelEvalError {
    #[error(transparent)]
    Table(#[from] TableError),
    #[error("{path}: row {row}: label {value:?} is not one of the five classes")]
    BadLabel {
        path: PathBuf,
        row: usize,
        value: String,
    },
    #[error("{path}: no truth for session {session}")]
    MissingTruth { path: PathBuf, session: String },
    #[error("{path}: no corpus frame matches a truth frame (are the times on the same clock?)")]
    NoMatch { path: PathBuf },
}

/// Agreement on one class: of the frames the truth puts in it, how many the labels do too
/// (recall), and of the frames labeled with it, how many the truth agrees with (precision).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClassAgreement {
    pub label: String,
    pub truth_frames: u64,
    pub labeled_frames: u64,
    pub agreed: u64,
    pub recall: f64,
    pub precision: f64,
}

/// Agreement over a set of frames.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Agreement {
    pub frames: u64,
    /// Fraction of frames with the same label.
    pub agreement: f64,
    pub kappa: f64,
    /// Classes in [`Label::ALL`] order (the 3-class corpus leaves interact and
    /// leave_interact empty).
    pub classes: Vec<ClassAgreement>,
    /// `confusion[truth][labeled]`, classes in [`Label::ALL`] order.
    pub confusion: Vec<Vec<u64>>,
}

/// Agreement of a corpus with the truth, overall and per session.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LabelAgreement {
    pub corpus: PathBuf,
    pub three_class: bool,
    pub overall: Agreement,
    pub sessions: BTreeMap<String, Agreement>,
    /// Corpus frames with no truth frame within half a frame period.
    pub unmatched_frames: u64,
}

fn index(l: Label) -> usize {
    Label::ALL
        .iter()
        .position(|&x| x == l)
        .expect("label in ALL")
}

/// Cohen's kappa of a square confusion matrix: (p_o − p_e) / (1 − p_e); 1 when p_e = 1.
pub fn kappa(m: &[Vec<u64>]) -> f64 {
    let n: u64 = m.iter().flatten().sum();
    if n == 0 {
        return 0.0;
    }
    let n = n as f64;
    let po = (0..m.len()).map(|i| m[i][i]).sum::<u64>() as f64 / n;
    let pe: f64 = (0..m.len())
        .map(|i| m[i].iter().sum::<u64>() as f64 * m.iter().map(|r| r[i]).sum::<u64>() as f64)
        .sum::<f64>()
        / (n * n);
    if pe >= 1.0 {
        1.0
    } else {
        (po - pe) / (1.0 - pe)
    }
}

/// Agreement of paired labels (truth, labeled).
pub fn agreement(pairs: &[(Label, Label)]) -> Agreement {
    let k = Label::ALL.len();
    let mut m = vec![vec![0u64; k]; k];
    for &(t, l) in pairs {
        m[index(t)][index(l)] += 1;
    }
    agreement_of(m)
}

fn agreement_of(m: Vec<Vec<u64>>) -> Agreement {
    let n: u64 = m.iter().flatten().sum();
    let diag: u64 = (0..m.len()).map(|i| m[i][i]).sum();
    let ratio = |a: u64, b: u64| if b == 0 { 0.0 } else { a as f64 / b as f64 };
    let classes = Label::ALL
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let truth_frames: u64 = m[i].iter().sum();
            let labeled_frames: u64 = m.iter().map(|r| r[i]).sum();
            ClassAgreement {
                label: l.as_str().to_string(),
                truth_frames,
                labeled_frames,
                agreed: m[i][i],
                recall: ratio(m[i][i], truth_frames),
                precision: ratio(m[i][i], labeled_frames),
            }
        })
        .collect();
    Agreement {
        frames: n,
        agreement: ratio(diag, n),
        kappa: kappa(&m),
        classes,
        confusion: m,
    }
}

fn labels_of(t: &Table, column: &str) -> Result<Vec<Label>, LabelEvalError> {
    t.texts(column)?
        .into_iter()
        .enumerate()
        .map(|(row, v)| {
            Label::parse(&v).ok_or(LabelEvalError::BadLabel {
                path: t.source.clone(),
                row,
                value: v,
            })
        })
        .collect()
}

fn times_of(t: &Table) -> Result<Vec<i64>, LabelEvalError> {
    Ok(match t.column("time_nanos")? {
        Column::Int(v) => v.clone(),
        _ => t
            .numbers("time_nanos")?
            .into_iter()
            .map(|x| x as i64)
            .collect(),
    })
}

/// Compares a labeled corpus (`corpus.parquet` or the 3-class `corpus3.parquet`, as the
/// metadata key `label_classes` says) with `truth_dir/<session>_frames.parquet`. Corpus
/// frames are matched to the truth frame nearest in time within 40 ms; for the 3-class
/// corpus the truth goes through the same map.
pub fn label_agreement(
    corpus_path: &Path,
    truth_dir: &Path,
) -> Result<LabelAgreement, LabelEvalError> {
    let corpus = Table::read(corpus_path)?;
    let three_class = corpus
        .metadata
        .get("label_classes")
        .is_some_and(|v| v == "3");
    let sessions = corpus.texts("session")?;
    let times = times_of(&corpus)?;
    let labels = labels_of(&corpus, "label")?;
    let mut by_session: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    for (i, s) in sessions.iter().enumerate() {
        by_session.entry(s.as_str()).or_default().push(i);
    }
    let half_frame = 40_000_000;
    let mut all = Vec::with_capacity(times.len());
    let mut per = BTreeMap::new();
    let mut unmatched = 0u64;
    for (session, rows) in by_session {
        let path = truth_dir.join(format!("{session}_frames.parquet"));
        if !path.exists() {
            return Err(LabelEvalError::MissingTruth {
                path,
                session: session.to_string(),
            });
        }
        let truth = Table::read(&path)?;
        let tt = times_of(&truth)?;
        let tl = labels_of(&truth, "label")?;
        let mut pairs = Vec::with_capacity(rows.len());
        for i in rows {
            let t = times[i];
            let k = tt.partition_point(|&x| x < t);
            let best = [k.checked_sub(1), (k < tt.len()).then_some(k)]
                .into_iter()
                .flatten()
                .min_by_key(|&j| (tt[j] - t).abs())
                .filter(|&j| (tt[j] - t).abs() <= half_frame);
            let Some(j) = best else {
                unmatched += 1;
                continue;
            };
            let truth_label = if three_class {
                tl[j].three_class()
            } else {
                Some(tl[j])
            };
            if let Some(tlab) = truth_label {
                pairs.push((tlab, labels[i]));
            }
        }
        all.extend_from_slice(&pairs);
        per.insert(session.to_string(), agreement(&pairs));
    }
    if all.is_empty() {
        return Err(LabelEvalError::NoMatch {
            path: corpus_path.to_path_buf(),
        });
    }
    Ok(LabelAgreement {
        corpus: corpus_path.to_path_buf(),
        three_class,
        overall: agreement(&all),
        sessions: per,
        unmatched_frames: unmatched,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kappa_and_per_class_agreement_by_hand() {
        use Label::*;
        // 10 frames: truth 5 no_one, 5 interact; labels agree on 8.
        let mut pairs = vec![(NoOne, NoOne); 4];
        pairs.push((NoOne, Interact));
        pairs.extend(vec![(Interact, Interact); 4]);
        pairs.push((Interact, SomeoneAround));
        let a = agreement(&pairs);
        assert_eq!(a.frames, 10);
        assert!((a.agreement - 0.8).abs() < 1e-12);
        // p_o = 0.8; p_e = 0.5*0.4 + 0.5*0.5 + 0*0.1 = 0.45; kappa = 0.35 / 0.55.
        assert!((a.kappa - 0.35 / 0.55).abs() < 1e-12, "{}", a.kappa);
        let inter = &a.classes[1];
        assert_eq!(
            (inter.truth_frames, inter.labeled_frames, inter.agreed),
            (5, 5, 4)
        );
        assert!((inter.recall - 0.8).abs() < 1e-12);
        assert_eq!(a.confusion[index(NoOne)][index(Interact)], 1);
    }

    #[test]
    fn corpus_matches_truth_by_time_and_session() {
        let dir = tempfile::tempdir().unwrap();
        let truth_dir = dir.path().join("truth");
        let mut truth = Table::new();
        truth.push(
            "time_nanos",
            Column::Int(vec![0, 80_000_000, 160_000_000, 240_000_000]),
        );
        truth.push(
            "label",
            Column::Str(
                ["no_one", "will_interact", "interact", "leave_interact"]
                    .map(String::from)
                    .to_vec(),
            ),
        );
        truth
            .write_parquet(&truth_dir.join("s1_frames.parquet"))
            .unwrap();
        let mut c = Table::new();
        c.push("session", Column::Str(vec!["s1".into(); 4]));
        // Corpus frames 1 ms late, one frame far from any truth frame.
        c.push(
            "time_nanos",
            Column::Int(vec![1_000_000, 81_000_000, 241_000_000, 900_000_000]),
        );
        c.push(
            "label",
            Column::Str(
                ["no_one", "someone_around", "leave_interact", "no_one"]
                    .map(String::from)
                    .to_vec(),
            ),
        );
        let p = dir.path().join("corpus.parquet");
        c.write_parquet(&p).unwrap();
        let a = label_agreement(&p, &truth_dir).unwrap();
        assert_eq!(a.unmatched_frames, 1);
        assert_eq!(a.overall.frames, 3);
        assert!((a.overall.agreement - 2.0 / 3.0).abs() < 1e-12);
        assert_eq!(a.sessions["s1"].frames, 3);
        c.names[0] = "session".into();
        c.columns[0] = Column::Str(vec!["s2".into(); 4]);
        c.write_parquet(&p).unwrap();
        let e = label_agreement(&p, &truth_dir).unwrap_err().to_string();
        assert!(e.contains("s2"), "{e}");
    }
}

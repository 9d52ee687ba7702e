//! Writing one session as it is extracted: frame rows (and, on request, every stream's
//! rows) go into Parquet files as they are made; the streams are renamed into place first
//! and the frames last, so a frames file whose hashes match means the session is complete.

use std::collections::BTreeMap;
use std::path::Path;

use super::{frame_columns, session_id, ExtractConfig, ExtractError, RunReport};
use crate::frames::{Person, Sample, SensorStream};
use crate::recording::Recording;
use crate::table::rows::{Kind, ParquetRows, Value};

/// Extracts `path`, writing the frames to `out` and the streams under `stream_dir`.
pub(super) fn write_session(
    path: &Path,
    cfg: &ExtractConfig,
    out: &Path,
    stream_dir: Option<&Path>,
    hashes: &[(&str, &String)],
) -> Result<RunReport, ExtractError> {
    cfg.check()?;
    let rec = Recording::open(path, &cfg.topics)?;
    let all = super::extractors(cfg)?;
    let on = super::enabled(&rec, &all)?;
    let session = session_id(&rec, path);
    let mut cols = vec![
        ("session".to_string(), Kind::Str),
        ("time_nanos".to_string(), Kind::Int),
    ];
    cols.extend(frame_columns().into_iter().map(|c| (c, Kind::Num)));
    let mut frames = ParquetRows::create(out, &cols)?;
    let mut row: Vec<Value> = Vec::with_capacity(cols.len());
    let mut on_frame = |f: &crate::frames::Frame, _| -> Result<(), ExtractError> {
        row.clear();
        row.push(Value::Str(&session));
        row.push(Value::Int(f.time_nanos));
        row.extend(f.values.iter().map(|&v| Value::Num(v)));
        frames.push(&row)?;
        Ok(())
    };
    let shapes: Vec<SensorStream> = on
        .iter()
        .map(|e| e.start(&rec).map(|r| r.streams()))
        .collect::<Result<Vec<_>, _>>()?
        .into_iter()
        .flatten()
        .collect();
    let mut writers: Vec<StreamRows> = match stream_dir {
        Some(d) => shapes
            .iter()
            .map(|s| StreamRows::create(&d.join(format!("{}.parquet", s.name)), s))
            .collect::<Result<_, _>>()?,
        None => Vec::new(),
    };
    let mut on_sample = |i: usize, s: &Sample| -> Result<(), ExtractError> {
        if let Some(w) = writers.get_mut(i) {
            w.push(s)?;
        }
        Ok(())
    };
    let sample_cb: Option<&mut dyn FnMut(usize, &Sample) -> Result<(), ExtractError>> =
        if stream_dir.is_some() {
            Some(&mut on_sample)
        } else {
            None
        };
    let summary = super::pipeline::run(
        &rec,
        &on,
        &cfg.sync,
        super::session_start(&rec),
        None,
        &mut on_frame,
        sample_cb,
    )?;
    for (w, s) in writers.into_iter().zip(&summary.streams) {
        let mut md: BTreeMap<String, String> = BTreeMap::new();
        md.insert("engage_stream".into(), s.name.clone());
        md.insert("skipped_messages".into(), s.skipped.len().to_string());
        for (k, v) in hashes {
            md.insert(k.to_string(), v.to_string());
        }
        w.rows.finish(&md)?;
    }
    let mut md = super::frame_metadata(&rec, &session, &summary.streams, &summary.late);
    for (k, v) in hashes {
        md.insert(k.to_string(), v.to_string());
    }
    frames.finish(&md)?;
    Ok(RunReport {
        session,
        frames: summary.frames,
        duration_s: summary.duration_s,
        extractors: on.iter().map(|e| e.name().to_string()).collect(),
        skipped: summary
            .streams
            .iter()
            .zip(&summary.late)
            .map(|(s, late)| (s.name.clone(), s.skipped.len() + late))
            .collect(),
        warnings: super::warnings::warnings(&summary.streams, &summary.late),
    })
}

/// A native-rate stream written row by row, in the layout of [`SensorStream::to_table`].
struct StreamRows {
    rows: ParquetRows,
    scene: usize,
    person: usize,
}

impl StreamRows {
    fn create(path: &Path, s: &SensorStream) -> Result<Self, ExtractError> {
        let mut cols = vec![("time_nanos".to_string(), Kind::Int)];
        cols.extend(s.scene_columns.iter().map(|c| (c.clone(), Kind::Num)));
        if !s.person_columns.is_empty() {
            cols.push(("person_id".into(), Kind::Int));
            cols.push(("bearing_rad".into(), Kind::Num));
            cols.push(("distance_m".into(), Kind::Num));
            cols.extend(s.person_columns.iter().map(|c| (c.clone(), Kind::Num)));
        }
        Ok(Self {
            rows: ParquetRows::create(path, &cols)?,
            scene: s.scene_columns.len(),
            person: s.person_columns.len(),
        })
    }

    fn push(&mut self, s: &Sample) -> Result<(), ExtractError> {
        let people: Vec<Option<&Person>> = if s.people.is_empty() {
            vec![None]
        } else {
            s.people.iter().map(Some).collect()
        };
        let mut row = Vec::with_capacity(4 + self.scene + self.person);
        for p in people {
            row.clear();
            row.push(Value::Int(s.time_nanos));
            for c in 0..self.scene {
                row.push(Value::Num(s.scene.get(c).copied().unwrap_or(f64::NAN)));
            }
            if self.person > 0 {
                row.push(Value::Int(p.map_or(-1, |p| p.id)));
                row.push(Value::Num(
                    p.and_then(|p| p.bearing_rad).unwrap_or(f64::NAN),
                ));
                row.push(Value::Num(p.and_then(|p| p.distance_m).unwrap_or(f64::NAN)));
                for c in 0..self.person {
                    row.push(Value::Num(
                        p.and_then(|p| p.values.get(c).copied()).unwrap_or(f64::NAN),
                    ));
                }
            }
            self.rows.push(&row)?;
        }
        Ok(())
    }
}

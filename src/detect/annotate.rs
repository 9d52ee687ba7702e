//! The annotated recording of `engage detect --out`: every message of the input MCAP
//! copied as it was (channels, schemas, times, metadata records), interleaved in time order
//! with what engage decided at each frame: `/engage/pedestrians`
//! (`visualization_msgs/msg/MarkerArray`, one cylinder and one label per tracked person in
//! `base_link`), `/engage/features` and `/engage/scores` (`std_msgs/msg/Float64MultiArray`,
//! the dimension label naming the values) and `/engage/prediction`
//! (`diagnostic_msgs/msg/DiagnosticArray`: the class, the scores, the detection state).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::recording::msgs::{
    DiagnosticArray, Float64MultiArray, Header, Marker, MarkerArray, MARKER_CYLINDER,
    MARKER_DELETEALL, MARKER_TEXT,
};
use crate::recording::{RecordingError, RecordingWriter, WriterOptions};

use super::replay::Frame;

/// Topics engage adds.
pub const PEDESTRIANS: &str = "/engage/pedestrians";
pub const FEATURES: &str = "/engage/features";
pub const SCORES: &str = "/engage/scores";
pub const PREDICTION: &str = "/engage/prediction";

/// What was decided at one frame.
#[derive(Debug, Clone)]
pub struct Decision<'a> {
    /// The model's features of the frame, in model order.
    pub features: &'a [f64],
    pub class: &'a str,
    pub scores: &'a [f64],
    /// The smoothed detection is on.
    pub active: bool,
    pub onset: bool,
    /// Laser track id of the person the features describe (`cible_id`), if any.
    pub target_id: Option<i64>,
}

/// Writes the annotated recording as frames come.
pub struct Annotator<'a> {
    out: RecordingWriter,
    input: Option<std::iter::Peekable<mcap::MessageStream<'a>>>,
    input_path: PathBuf,
    feature_label: String,
    score_label: String,
    score_keys: Vec<String>,
    session: String,
}

fn mcap_err(path: &Path, e: mcap::McapError) -> RecordingError {
    RecordingError::mcap(path, e)
}

impl<'a> Annotator<'a> {
    /// Starts `out`; `input` is the input recording's bytes when it is an MCAP file (a
    /// ROS 1 bag's messages are not copied). Metadata records of the input are copied first,
    /// then `meta` as record `engage_detect`.
    pub fn create(
        out: &Path,
        input: Option<(&'a [u8], &Path)>,
        features: &[String],
        classes: &[String],
        session: &str,
        meta: BTreeMap<String, String>,
    ) -> Result<Self, RecordingError> {
        let mut w = RecordingWriter::create(out, &WriterOptions::default())?;
        let mut stream = None;
        let mut input_path = PathBuf::new();
        if let Some((buf, path)) = input {
            input_path = path.to_path_buf();
            if let Some(summary) = mcap::Summary::read(buf).map_err(|e| mcap_err(path, e))? {
                for idx in &summary.metadata_indexes {
                    let m = mcap::read::metadata(buf, idx).map_err(|e| mcap_err(path, e))?;
                    w.write_metadata(&m.name, m.metadata)?;
                }
            }
            stream = Some(
                mcap::MessageStream::new(buf)
                    .map_err(|e| mcap_err(path, e))?
                    .peekable(),
            );
        }
        w.write_metadata("engage_detect", meta)?;
        Ok(Self {
            out: w,
            input: stream,
            input_path,
            feature_label: features.join(","),
            score_label: classes.join(","),
            score_keys: classes.iter().map(|c| format!("score_{c}")).collect(),
            session: session.to_string(),
        })
    }

    /// Copies input messages logged up to `until_nanos` (all of them when `None`).
    fn copy_until(&mut self, until_nanos: Option<i64>) -> Result<(), RecordingError> {
        let Some(stream) = self.input.as_mut() else {
            return Ok(());
        };
        loop {
            let due = match stream.peek() {
                None => return Ok(()),
                Some(Err(_)) => true,
                Some(Ok(m)) => until_nanos.is_none_or(|t| m.log_time as i64 <= t),
            };
            if !due {
                return Ok(());
            }
            let m = stream
                .next()
                .expect("peeked")
                .map_err(|e| mcap_err(&self.input_path, e))?;
            self.out
                .write_copied(&m.channel, m.log_time, m.publish_time, &m.data)?;
        }
    }

    /// Writes one frame's decision (after the input messages up to its time).
    pub fn frame(&mut self, f: &Frame, d: &Decision) -> Result<(), RecordingError> {
        self.copy_until(Some(f.time_nanos))?;
        let t = f.time_nanos;
        let header = Header::new(t, "base_link");
        self.out
            .write(PEDESTRIANS, t, &pedestrians(f, d, &header))?;
        self.out.write(
            FEATURES,
            t,
            &Float64MultiArray {
                label: self.feature_label.clone(),
                data: d.features.to_vec(),
            },
        )?;
        self.out.write(
            SCORES,
            t,
            &Float64MultiArray {
                label: self.score_label.clone(),
                data: d.scores.to_vec(),
            },
        )?;
        let mut values: Vec<(String, String)> = self
            .score_keys
            .iter()
            .zip(d.scores)
            .map(|(k, s)| (k.clone(), format!("{s:.6}")))
            .collect();
        values.push((
            "detection".into(),
            if d.active { "on" } else { "off" }.into(),
        ));
        values.push(("onset".into(), d.onset.to_string()));
        self.out.write(
            PREDICTION,
            t,
            &DiagnosticArray {
                header,
                level: u8::from(d.active),
                name: "engage/will_interact".into(),
                message: d.class.to_string(),
                hardware_id: self.session.clone(),
                values,
            },
        )
    }

    /// Copies the rest of the input and moves the file into place.
    pub fn finish(mut self) -> Result<PathBuf, RecordingError> {
        self.copy_until(None)?;
        self.out.finish()
    }
}

/// One cylinder and one text per tracked person; a DELETEALL first clears the last frame's.
fn pedestrians(f: &Frame, d: &Decision, header: &Header) -> MarkerArray {
    let mut markers = vec![Marker {
        header: header.clone(),
        ns: "engage".into(),
        action: MARKER_DELETEALL,
        ..Marker::default()
    }];
    for p in &f.people {
        let (Some(b), Some(r)) = (p.bearing_rad, p.distance_m) else {
            continue;
        };
        let (x, y) = (r * b.cos(), r * b.sin());
        let target = d.target_id == Some(p.id);
        let color = match (target, d.active) {
            (true, true) => [1.0, 0.45, 0.0, 0.9],
            (true, false) => [0.1, 0.7, 0.2, 0.9],
            _ => [0.6, 0.6, 0.6, 0.7],
        };
        let base = Marker {
            header: header.clone(),
            ns: "engage".into(),
            orientation: [0.0, 0.0, 0.0, 1.0],
            color,
            // three frames, so a track that ends does not linger
            lifetime_nanos: 240_000_000,
            ..Marker::default()
        };
        markers.push(Marker {
            id: (2 * p.id) as i32,
            kind: MARKER_CYLINDER,
            position: [x, y, 0.85],
            scale: [0.35, 0.35, 1.7],
            ..base.clone()
        });
        markers.push(Marker {
            id: (2 * p.id + 1) as i32,
            kind: MARKER_TEXT,
            position: [x, y, 1.95],
            scale: [0.0, 0.0, 0.25],
            color: [1.0, 1.0, 1.0, 1.0],
            text: if target {
                format!("#{} {}", p.id, d.class)
            } else {
                format!("#{}", p.id)
            },
            ..base
        });
    }
    MarkerArray { markers }
}

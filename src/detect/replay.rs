//! The frame source of `engage detect`: a recording's 80 ms frames in time order, each with
//! the pedestrians the laser tracks at that scan. Every frame's values depend only on
//! messages up to its time (the extractors and the synchroniser are causal), so handing
//! frames over one by one is what a robot running online would see.

use std::path::Path;
use std::time::Instant;

use crate::extract::{extract_recording, ExtractConfig};
use crate::frames::Person;
use crate::table::Column;

use super::DetectError;

/// One synchronised frame.
#[derive(Debug, Clone, Copy)]
pub struct Frame<'a> {
    pub time_nanos: i64,
    /// Values in the order of the catalogue's features (`corpus-schema/features.csv`).
    pub values: &'a [f64],
    /// The laser's pedestrians at this scan (robot frame).
    pub people: &'a [Person],
}

/// What a replay went through.
#[derive(Debug, Clone)]
pub struct Replayed {
    pub session: String,
    pub frames: usize,
    /// Extractors that ran.
    pub extractors: Vec<String>,
    /// Seconds spent in the extractors and the synchroniser.
    pub extract_seconds: f64,
}

/// Replays `path` frame by frame through `on_frame`, in time order.
pub fn replay(
    path: &Path,
    cfg: &ExtractConfig,
    on_frame: &mut dyn FnMut(&Frame) -> Result<(), DetectError>,
) -> Result<Replayed, DetectError> {
    let t0 = Instant::now();
    let (table, streams, extractors) = extract_recording(path, cfg)?;
    let extract_seconds = t0.elapsed().as_secs_f64();
    let times = table.ints("time_nanos")?;
    let mut columns = Vec::new();
    let mut cols: Vec<&[f64]> = Vec::new();
    for (name, col) in table.names.iter().zip(&table.columns) {
        if let Column::Num(v) = col {
            columns.push(name.clone());
            cols.push(v);
        }
    }
    let names: Vec<&str> = crate::catalogue::catalogue().names();
    if columns != names {
        return Err(DetectError::Frames(format!(
            "{}: the extracted frames' columns are not the feature catalogue's",
            path.display()
        )));
    }
    let no_people: Vec<Person> = Vec::new();
    let laser = streams.iter().find(|s| s.name == "laser");
    let mut row = vec![0.0; cols.len()];
    for (i, &t) in times.iter().enumerate() {
        for (r, c) in row.iter_mut().zip(&cols) {
            *r = c[i];
        }
        let people = laser
            .and_then(|l| l.samples.get(i))
            .filter(|s| s.time_nanos == t)
            .map_or(no_people.as_slice(), |s| s.people.as_slice());
        on_frame(&Frame {
            time_nanos: t,
            values: &row,
            people,
        })?;
    }
    Ok(Replayed {
        session: table.metadata.get("session").cloned().unwrap_or_default(),
        frames: times.len(),
        extractors,
        extract_seconds,
    })
}

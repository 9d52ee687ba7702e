//! Native-rate sensor streams: what each extractor hands to the 80 ms synchronisation.
//!
//! A stream is a list of timed samples; a sample has scene-wide values (counts, speech
//! activity, sound direction) and the people the sensor sees, each with a bearing in the
//! robot frame (radians, 0 = straight ahead, positive to the left) so that the sync can
//! associate one person's laser, body and face features.

use crate::table::{Column, Table};

/// One person seen by a sensor at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct Person {
    /// The sensor's own id for this person (laser track id, Kinect tracking id, face index).
    pub id: i64,
    /// Bearing in the robot frame, radians, when the sensor knows it.
    pub bearing_rad: Option<f64>,
    /// Distance to the robot centre, metres, when the sensor knows it.
    pub distance_m: Option<f64>,
    /// Values in the order of the stream's `person_columns`.
    pub values: Vec<f64>,
}

/// Everything one sensor reported at one time (robot clock).
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub time_nanos: i64,
    /// Values in the order of the stream's `scene_columns`.
    pub scene: Vec<f64>,
    pub people: Vec<Person>,
}

/// A message an extractor could not use, kept and counted rather than crashing the run.
#[derive(Debug, Clone, PartialEq)]
pub struct Skip {
    pub time_nanos: i64,
    pub reason: String,
}

/// The native-rate output of one extractor.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SensorStream {
    /// Short name: `laser`, `body`, `face`, `sad`, `sound_source`.
    pub name: String,
    /// Column names of `Sample::scene`; catalogue names where they are catalogue features.
    pub scene_columns: Vec<String>,
    /// Column names of `Person::values`; catalogue names where they are catalogue features,
    /// extra columns (e.g. `feet_seen`) are kept in the native stream only.
    pub person_columns: Vec<String>,
    pub samples: Vec<Sample>,
    pub skipped: Vec<Skip>,
}

impl SensorStream {
    pub fn new(name: &str, scene_columns: &[&str], person_columns: &[&str]) -> Self {
        Self {
            name: name.to_string(),
            scene_columns: scene_columns.iter().map(|s| s.to_string()).collect(),
            person_columns: person_columns.iter().map(|s| s.to_string()).collect(),
            samples: Vec::new(),
            skipped: Vec::new(),
        }
    }

    /// One row per sample and person (a sample with nobody gives one row with person columns
    /// NaN): `time_nanos`, scene columns, `person_id`, `bearing_rad`, `distance_m`, person columns.
    pub fn to_table(&self) -> Table {
        let mut time = Vec::new();
        let mut scene: Vec<Vec<f64>> = vec![Vec::new(); self.scene_columns.len()];
        let mut pid = Vec::new();
        let mut bearing = Vec::new();
        let mut dist = Vec::new();
        let mut person: Vec<Vec<f64>> = vec![Vec::new(); self.person_columns.len()];
        for s in &self.samples {
            let rows: Vec<Option<&Person>> = if s.people.is_empty() {
                vec![None]
            } else {
                s.people.iter().map(Some).collect()
            };
            for p in rows {
                time.push(s.time_nanos);
                for (c, v) in scene.iter_mut().enumerate() {
                    v.push(s.scene.get(c).copied().unwrap_or(f64::NAN));
                }
                pid.push(p.map_or(-1, |p| p.id));
                bearing.push(p.and_then(|p| p.bearing_rad).unwrap_or(f64::NAN));
                dist.push(p.and_then(|p| p.distance_m).unwrap_or(f64::NAN));
                for (c, v) in person.iter_mut().enumerate() {
                    v.push(p.and_then(|p| p.values.get(c).copied()).unwrap_or(f64::NAN));
                }
            }
        }
        let mut t = Table::new();
        t.push("time_nanos", Column::Int(time));
        for (n, v) in self.scene_columns.iter().zip(scene) {
            t.push(n, Column::Num(v));
        }
        if !self.person_columns.is_empty() {
            t.push("person_id", Column::Int(pid));
            t.push("bearing_rad", Column::Num(bearing));
            t.push("distance_m", Column::Num(dist));
            for (n, v) in self.person_columns.iter().zip(person) {
                t.push(n, Column::Num(v));
            }
        }
        t.metadata.insert("engage_stream".into(), self.name.clone());
        t.metadata
            .insert("skipped_messages".into(), self.skipped.len().to_string());
        t
    }
}

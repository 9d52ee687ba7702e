//! Synchronisation of native-rate sensor streams onto the laser's 80 ms clock.
//!
//! For every laser scan (one frame) and every feature, the last value at or before the
//! frame time is carried (no interpolation, as the paper does); a value older than its
//! stream's staleness limit, or a sensor that saw nothing, gives the catalogue's neutral
//! value. When several people are seen, the frame carries one target person (the nearest
//! to the robot by default) and the body and face features of that same person when they
//! can be associated by bearing. The policy is written down in `corpus-schema/sync.md`.

use serde::{Deserialize, Serialize};

use super::stream::{Person, Sample, SensorStream};
use crate::catalogue::catalogue;
use crate::table::{Column, Table};

/// Which person a frame carries when several are seen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TargetPolicy {
    /// The pedestrian nearest the robot (default, the paper's choice).
    #[default]
    Nearest,
    /// The nearest pedestrian inside the Kinect's horizontal field of view, else the nearest.
    InKinectView,
}

/// Parameters of the 80 ms synchronisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SyncParams {
    /// Oldest laser sample still carried, seconds. Default 0.25 (about three scans).
    pub stale_laser_s: f64,
    /// Oldest skeleton sample still carried, seconds. Default 0.2 (six Kinect frames).
    pub stale_body_s: f64,
    /// Oldest face-detection sample still carried, seconds. Default 0.25.
    pub stale_face_s: f64,
    /// Oldest speech-activity decision still carried, seconds. Default 0.1 (ten SAD frames).
    pub stale_sad_s: f64,
    /// Oldest sound-source report still carried, seconds. Default 0.3 (two 8 Hz reports).
    pub stale_sound_source_s: f64,
    /// Which person a frame carries. Default `nearest`.
    pub target: TargetPolicy,
    /// Largest bearing difference, degrees, for a skeleton or face to be taken as the laser
    /// target's. Default 20.
    pub association_deg: f64,
    /// Yaw of the Kinect on the robot, degrees, for the `in_kinect_view` policy. Default 0.
    pub kinect_yaw_deg: f64,
    /// Horizontal field of view of the Kinect depth camera, degrees. Default 57.
    pub kinect_hfov_deg: f64,
    /// When no laser target exists, still carry the nearest skeleton and the largest face.
    /// Default true (the Kinect may see someone the laser does not track).
    pub unassociated_fallback: bool,
}

impl Default for SyncParams {
    fn default() -> Self {
        Self {
            stale_laser_s: 0.25,
            stale_body_s: 0.2,
            stale_face_s: 0.25,
            stale_sad_s: 0.1,
            stale_sound_source_s: 0.3,
            target: TargetPolicy::Nearest,
            association_deg: 20.0,
            kinect_yaw_deg: 0.0,
            kinect_hfov_deg: 57.0,
            unassociated_fallback: true,
        }
    }
}

impl SyncParams {
    /// Checks every value; the message names the bad one.
    pub fn check(&self) -> Result<(), String> {
        for (name, v) in [
            ("stale_laser_s", self.stale_laser_s),
            ("stale_body_s", self.stale_body_s),
            ("stale_face_s", self.stale_face_s),
            ("stale_sad_s", self.stale_sad_s),
            ("stale_sound_source_s", self.stale_sound_source_s),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!(
                    "sync.{name} = {v} must be a non-negative number of seconds"
                ));
            }
        }
        if !(self.association_deg > 0.0 && self.association_deg <= 180.0) {
            return Err(format!(
                "sync.association_deg = {} must be in (0, 180]",
                self.association_deg
            ));
        }
        if !(self.kinect_hfov_deg > 0.0 && self.kinect_hfov_deg < 360.0) {
            return Err(format!(
                "sync.kinect_hfov_deg = {} must be in (0, 360)",
                self.kinect_hfov_deg
            ));
        }
        Ok(())
    }

    fn stale_nanos(&self, stream: &str) -> i64 {
        let s = match stream {
            "laser" => self.stale_laser_s,
            "body" => self.stale_body_s,
            "face" => self.stale_face_s,
            "sad" => self.stale_sad_s,
            "sound_source" => self.stale_sound_source_s,
            _ => self.stale_body_s,
        };
        (s * 1e9).round() as i64
    }
}

/// Why frames could not be built.
#[derive(Debug, thiserror::Error)]
pub enum SyncError {
    #[error("no laser stream: the laser scans are the 80 ms clock that frames are built on")]
    NoLaser,
    #[error("{0}")]
    Params(String),
}

/// Where a stream's columns go in the 99-feature row.
struct Mapping<'a> {
    stream: &'a SensorStream,
    scene: Vec<(usize, usize)>,
    person: Vec<(usize, usize)>,
    stale_nanos: i64,
    cursor: usize,
}

impl<'a> Mapping<'a> {
    fn new(stream: &'a SensorStream, stale_nanos: i64) -> Self {
        let cat = catalogue();
        let map = |cols: &[String]| {
            cols.iter()
                .enumerate()
                .filter_map(|(i, n)| cat.index_of(n).map(|f| (i, f)))
                .collect()
        };
        Self {
            stream,
            scene: map(&stream.scene_columns),
            person: map(&stream.person_columns),
            stale_nanos,
            cursor: 0,
        }
    }

    /// The last sample at or before `t` that is not stale. Frame times only increase, so
    /// the cursor moves forward only.
    fn at(&mut self, t: i64) -> Option<&'a Sample> {
        let s = &self.stream.samples;
        while self.cursor < s.len() && s[self.cursor].time_nanos <= t {
            self.cursor += 1;
        }
        let last = s[..self.cursor].last()?;
        (t - last.time_nanos <= self.stale_nanos).then_some(last)
    }
}

fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

fn write_person(row: &mut [f64], m: &Mapping, p: &Person) {
    for &(src, dst) in &m.person {
        if let Some(&v) = p.values.get(src) {
            if v.is_finite() {
                row[dst] = v;
            }
        }
    }
}

fn write_scene(row: &mut [f64], m: &Mapping, s: &Sample) {
    for &(src, dst) in &m.scene {
        if let Some(&v) = s.scene.get(src) {
            if v.is_finite() {
                row[dst] = v;
            }
        }
    }
}

/// The person of `people` to carry, given the laser target's bearing.
fn associate<'p>(
    people: &'p [Person],
    target_bearing: Option<f64>,
    params: &SyncParams,
    fallback: impl Fn(&'p [Person]) -> Option<&'p Person>,
) -> Option<&'p Person> {
    match target_bearing {
        Some(b) => {
            let tol = params.association_deg.to_radians();
            people
                .iter()
                .filter_map(|p| p.bearing_rad.map(|pb| (angle_diff(pb, b), p)))
                .filter(|(d, _)| *d <= tol)
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|(_, p)| p)
        }
        None if params.unassociated_fallback => fallback(people),
        None => None,
    }
}

fn nearest(people: &[Person]) -> Option<&Person> {
    people.iter().min_by(|a, b| {
        a.distance_m
            .unwrap_or(f64::INFINITY)
            .total_cmp(&b.distance_m.unwrap_or(f64::INFINITY))
    })
}

/// Builds the frame table of one session: `session`, `time_nanos` and the 99 catalogue
/// features in order, one row per laser scan.
pub fn synchronise(
    session: &str,
    streams: &[SensorStream],
    params: &SyncParams,
) -> Result<Table, SyncError> {
    params.check().map_err(SyncError::Params)?;
    let cat = catalogue();
    let nf = cat.features.len();
    let neutral: Vec<f64> = cat.features.iter().map(|f| f.neutral).collect();
    let laser = streams
        .iter()
        .find(|s| s.name == "laser")
        .ok_or(SyncError::NoLaser)?;
    let mut laser_map = Mapping::new(laser, params.stale_nanos("laser"));
    let mut others: Vec<Mapping> = streams
        .iter()
        .filter(|s| s.name != "laser")
        .map(|s| Mapping::new(s, params.stale_nanos(&s.name)))
        .collect();
    let n = laser.samples.len();
    let mut cols: Vec<Vec<f64>> = vec![Vec::with_capacity(n); nf];
    let mut times = Vec::with_capacity(n);
    let half_fov = params.kinect_hfov_deg.to_radians() / 2.0;
    let kinect_yaw = params.kinect_yaw_deg.to_radians();
    let mut row = vec![0.0; nf];
    for sample in &laser.samples {
        let t = sample.time_nanos;
        row.copy_from_slice(&neutral);
        let mut target_bearing = None;
        if let Some(ls) = laser_map.at(t) {
            write_scene(&mut row, &laser_map, ls);
            let target = match params.target {
                TargetPolicy::Nearest => nearest(&ls.people),
                TargetPolicy::InKinectView => {
                    let in_view: Vec<Person> = ls
                        .people
                        .iter()
                        .filter(|p| {
                            p.bearing_rad
                                .is_some_and(|b| angle_diff(b, kinect_yaw) <= half_fov)
                        })
                        .cloned()
                        .collect();
                    nearest(&in_view)
                        .and_then(|p| ls.people.iter().find(|q| q.id == p.id))
                        .or_else(|| nearest(&ls.people))
                }
            };
            if let Some(p) = target {
                write_person(&mut row, &laser_map, p);
                target_bearing = p.bearing_rad;
            }
        }
        for m in others.iter_mut() {
            let Some(s) = m.at(t) else { continue };
            write_scene(&mut row, m, s);
            if m.person.is_empty() {
                continue;
            }
            let fallback: fn(&[Person]) -> Option<&Person> = if m.stream.name == "face" {
                // faces come largest first; the largest face is the paper's choice
                |p| p.first()
            } else {
                nearest
            };
            if let Some(p) = associate(&s.people, target_bearing, params, fallback) {
                write_person(&mut row, m, p);
            }
        }
        times.push(t);
        for (c, v) in cols.iter_mut().zip(&row) {
            c.push(*v);
        }
    }
    let mut table = Table::new();
    table.push("session", Column::Str(vec![session.to_string(); n]));
    table.push("time_nanos", Column::Int(times));
    for (f, c) in cat.features.iter().zip(cols) {
        table.push(&f.name, Column::Num(c));
    }
    Ok(table)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn person(id: i64, bearing_deg: f64, dist: f64, values: Vec<f64>) -> Person {
        Person {
            id,
            bearing_rad: Some(bearing_deg.to_radians()),
            distance_m: Some(dist),
            values,
        }
    }

    fn laser() -> SensorStream {
        let mut s = SensorStream::new(
            "laser",
            &["nb_pedestrians"],
            &["cible_id", "cible_x", "cible_dist", "feet_seen"],
        );
        for i in 0..5 {
            let t = i * 80_000_000;
            let people = if i == 2 {
                vec![]
            } else {
                vec![
                    person(1, 10.0, 3.0, vec![1.0, 2.9, 3.0, 2.0]),
                    person(2, -40.0, 2.0, vec![2.0, 1.5, 2.0, 1.0]),
                ]
            };
            s.samples.push(Sample {
                time_nanos: t,
                scene: vec![people.len() as f64],
                people,
            });
        }
        s
    }

    #[test]
    fn last_value_is_held_and_stale_values_become_neutral() {
        let mut sad = SensorStream::new("sad", &["sad_event"], &[]);
        // speech decided at 0.15 s only: held at 0.16 s and 0.24 s (ages 0.01, 0.09 <= 0.1),
        // neutral at 0.32 s (age 0.17 > 0.1)
        sad.samples.push(Sample {
            time_nanos: 150_000_000,
            scene: vec![1.0],
            people: vec![],
        });
        let t = synchronise("s", &[laser(), sad], &SyncParams::default()).unwrap();
        assert_eq!(t.n_rows(), 5);
        assert_eq!(
            t.numbers("sad_event").unwrap(),
            vec![0.0, 0.0, 1.0, 1.0, 0.0]
        );
        // nearest pedestrian (id 2 at 2 m) is carried; frame 2 has nobody: neutral 0
        assert_eq!(
            t.numbers("cible_id").unwrap(),
            vec![2.0, 2.0, 0.0, 2.0, 2.0]
        );
        assert_eq!(
            t.numbers("nb_pedestrians").unwrap(),
            vec![2.0, 2.0, 0.0, 2.0, 2.0]
        );
        assert_eq!(t.names.len(), 2 + 99);
    }

    #[test]
    fn body_features_follow_the_laser_target_by_bearing() {
        let mut body = SensorStream::new("body", &["nb_skeletons"], &["skl_id", "skl_dist"]);
        body.samples.push(Sample {
            time_nanos: 70_000_000,
            scene: vec![2.0],
            people: vec![
                person(11, 12.0, 3.1, vec![11.0, 3.1]),
                person(12, -30.0, 2.1, vec![12.0, 2.1]),
            ],
        });
        let t = synchronise("s", &[laser(), body.clone()], &SyncParams::default()).unwrap();
        // frame 1 (80 ms): target id 2 at -40 deg; skeleton 12 at -30 deg is within 20 deg
        assert_eq!(t.numbers("skl_id").unwrap()[1], 12.0);
        assert_eq!(t.numbers("nb_skeletons").unwrap()[1], 2.0);
        let far = SyncParams {
            association_deg: 5.0,
            ..Default::default()
        };
        let t = synchronise("s", &[laser(), body.clone()], &far).unwrap();
        assert_eq!(
            t.numbers("skl_id").unwrap()[1],
            0.0,
            "no skeleton within 5 deg"
        );
        assert_eq!(
            t.numbers("nb_skeletons").unwrap()[1],
            2.0,
            "scene count still carried"
        );
        let view = SyncParams {
            target: TargetPolicy::InKinectView,
            ..Default::default()
        };
        let t = synchronise("s", &[laser(), body], &view).unwrap();
        // only id 1 (10 deg) is inside the 57 deg view: it becomes the target, skeleton 11 follows
        assert_eq!(t.numbers("cible_id").unwrap()[1], 1.0);
        assert_eq!(t.numbers("skl_id").unwrap()[1], 11.0);
    }

    #[test]
    fn no_laser_is_an_error() {
        let e = synchronise("s", &[], &SyncParams::default()).unwrap_err();
        assert!(e.to_string().contains("laser"));
    }
}

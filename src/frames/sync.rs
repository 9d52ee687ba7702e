//! Synchronisation of native-rate sensor streams onto the 80 ms frame clock.
//!
//! Frames run every `frame_period_s` from the session start on the robot clock, whatever the
//! sensors' rates (see [`super::clock`]). For every frame and every feature, the last value at or before the
//! frame time is carried (no interpolation, as the paper does); a value older than its
//! stream's staleness limit, or a sensor that saw nothing, gives the catalogue's neutral
//! value. When several people are seen, the frame carries one target person (the nearest
//! to the robot by default) and the body and face features of that same person when they
//! can be associated by bearing. The policy is written down in `corpus-schema/sync.md`.

use crate::config::ParamError;
use serde::{Deserialize, Serialize};

use super::stream::{Person, Sample, SensorStream};
use super::DEFAULT_FRAME_PERIOD_NANOS;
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
    /// Time between frames, seconds. Default 0.08 (the paper's 80 ms,
    /// [`DEFAULT_FRAME_PERIOD_NANOS`]). Frames run every period from the session start on the
    /// robot clock, whatever each sensor's rate.
    pub frame_period_s: f64,
    /// How long after a frame's time (on the recording's log clock) extraction waits for
    /// its inputs before the frame is final, seconds. Default 1. A sample that arrives later
    /// than that still counts for later frames, never for a frame already written.
    pub settle_s: f64,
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
            frame_period_s: DEFAULT_FRAME_PERIOD_NANOS as f64 / 1e9,
            settle_s: 1.0,
        }
    }
}

impl SyncParams {
    /// Checks every value; the message names the bad one.
    pub fn check(&self) -> Result<(), ParamError> {
        for (name, v) in [
            ("stale_laser_s", self.stale_laser_s),
            ("stale_body_s", self.stale_body_s),
            ("stale_face_s", self.stale_face_s),
            ("stale_sad_s", self.stale_sad_s),
            ("stale_sound_source_s", self.stale_sound_source_s),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ParamError::new(
                    format!("sync.{name}"),
                    v,
                    "must be a non-negative number of seconds",
                ));
            }
        }
        if !(self.frame_period_s.is_finite() && (0.001..=10.0).contains(&self.frame_period_s)) {
            return Err(ParamError::new(
                "sync.frame_period_s",
                self.frame_period_s,
                "must be between 0.001 and 10 seconds",
            ));
        }
        if !(self.settle_s.is_finite() && (0.0..=60.0).contains(&self.settle_s)) {
            return Err(ParamError::new(
                "sync.settle_s",
                self.settle_s,
                "must be between 0 and 60 seconds",
            ));
        }
        if !(self.association_deg > 0.0 && self.association_deg <= 180.0) {
            return Err(ParamError::new(
                "sync.association_deg",
                self.association_deg,
                "must be in (0, 180]",
            ));
        }
        if !(self.kinect_hfov_deg > 0.0 && self.kinect_hfov_deg < 360.0) {
            return Err(ParamError::new(
                "sync.kinect_hfov_deg",
                self.kinect_hfov_deg,
                "must be in (0, 360)",
            ));
        }
        Ok(())
    }

    /// The frame period in nanoseconds.
    pub fn frame_period_nanos(&self) -> i64 {
        (self.frame_period_s * 1e9).round() as i64
    }

    /// The settling time in nanoseconds.
    pub fn settle_nanos(&self) -> i64 {
        (self.settle_s * 1e9).round() as i64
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
    #[error("no laser stream: frames follow the pedestrians the laser tracks")]
    NoLaser,
    #[error(transparent)]
    Params(#[from] ParamError),
}

/// Where a stream's columns go in the 99-feature row.
pub(crate) struct Mapping {
    pub(crate) name: String,
    scene: Vec<(usize, usize)>,
    person: Vec<(usize, usize)>,
    stale_nanos: i64,
}

impl Mapping {
    pub(crate) fn new(stream: &SensorStream, stale_nanos: i64) -> Self {
        let cat = catalogue();
        let map = |cols: &[String]| {
            cols.iter()
                .enumerate()
                .filter_map(|(i, n)| cat.index_of(n).map(|f| (i, f)))
                .collect()
        };
        Self {
            name: stream.name.clone(),
            scene: map(&stream.scene_columns),
            person: map(&stream.person_columns),
            stale_nanos,
        }
    }

    pub(crate) fn for_stream(stream: &SensorStream, params: &SyncParams) -> Self {
        Self::new(stream, params.stale_nanos(&stream.name))
    }

    /// `last` if it is not stale at `t`.
    pub(crate) fn fresh<'s>(&self, last: Option<&'s Sample>, t: i64) -> Option<&'s Sample> {
        last.filter(|s| t - s.time_nanos <= self.stale_nanos)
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

/// The target pedestrian of a laser sample under `params.target`.
fn target<'s>(ls: &'s Sample, params: &SyncParams) -> Option<&'s Person> {
    match params.target {
        TargetPolicy::Nearest => nearest(&ls.people),
        TargetPolicy::InKinectView => {
            let half_fov = params.kinect_hfov_deg.to_radians() / 2.0;
            let kinect_yaw = params.kinect_yaw_deg.to_radians();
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
    }
}

/// One frame's 99 catalogue values at `t` from the laser's last sample and every other
/// stream's last sample at or before `t` (already chosen by the caller), each checked for
/// staleness here. Also returns the laser sample carried (its pedestrians are the frame's).
pub(crate) fn frame_row<'s>(
    t: i64,
    laser: (&Mapping, Option<&'s Sample>),
    others: &[(&Mapping, Option<&Sample>)],
    params: &SyncParams,
    row: &mut [f64],
) -> Option<&'s Sample> {
    let cat = catalogue();
    for (r, f) in row.iter_mut().zip(&cat.features) {
        *r = f.neutral;
    }
    let mut target_bearing = None;
    let (laser_map, laser_last) = laser;
    let ls = laser_map.fresh(laser_last, t);
    if let Some(ls) = ls {
        write_scene(row, laser_map, ls);
        if let Some(p) = target(ls, params) {
            write_person(row, laser_map, p);
            target_bearing = p.bearing_rad;
        }
    }
    for (m, last) in others {
        let Some(s) = m.fresh(*last, t) else { continue };
        write_scene(row, m, s);
        if m.person.is_empty() {
            continue;
        }
        let fallback: fn(&[Person]) -> Option<&Person> = if m.name == "face" {
            // faces come largest first; the largest face is the paper's choice
            |p| p.first()
        } else {
            nearest
        };
        if let Some(p) = associate(&s.people, target_bearing, params, fallback) {
            write_person(row, m, p);
        }
    }
    ls
}

/// Builds the frame table of one session from whole streams: `session`, `time_nanos` and
/// the 99 catalogue features in order, one row per frame of the clock, from the first to
/// the last laser scan (the streaming extraction gives the same rows, see
/// [`super::clock::FrameClock`]).
pub fn synchronise(
    session: &str,
    streams: &[SensorStream],
    params: &SyncParams,
) -> Result<Table, SyncError> {
    params.check()?;
    let laser = streams
        .iter()
        .find(|s| s.name == "laser")
        .ok_or(SyncError::NoLaser)?;
    let first = laser.samples.first().map(|s| s.time_nanos);
    let mut clock = super::clock::FrameClock::new(streams, params, first)?;
    let mut times = Vec::new();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut sink = |f: &super::clock::Frame| {
        times.push(f.time_nanos);
        rows.push(f.values.clone());
    };
    for (i, s) in streams.iter().enumerate() {
        for sample in &s.samples {
            clock.push(i, sample.clone());
        }
    }
    clock.finish(&mut sink);
    let cat = catalogue();
    let n = times.len();
    let mut table = Table::new();
    table.push("session", Column::Str(vec![session.to_string(); n]));
    table.push("time_nanos", Column::Int(times));
    for (k, f) in cat.features.iter().enumerate() {
        table.push(&f.name, Column::Num(rows.iter().map(|r| r[k]).collect()));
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

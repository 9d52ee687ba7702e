//! How well the laser tracker recovers the simulator's people (`DIR/truth/<session>_people
//! .parquet`: `time_nanos`, `person`, `x_m`, `y_m`, `vx_mps`, `vy_mps`, robot frame).
//!
//! CLEAR MOT per scan: a true person and a track correspond when their positions are within
//! the gate (0.5 m); a correspondence of the previous scan is kept while it stays within the
//! gate, the others are made by the Hungarian algorithm on distance. Only true people within
//! `radius_m` of the robot that the scan reached (at least `min_returns` of its returns end on
//! them, the truth's `laser_returns`) count as objects (misses, identity switches, errors),
//! and only unmatched tracks within that radius count as false positives. A person the scan
//! did not reach (behind the robot, outside the field of view, hidden behind someone) is
//! neither a miss nor, when a track coasts on them, a false positive: `unseen` counts them,
//! as hand annotations of a real recording leave out people with no returns. MOTA = 1 − (misses + false
//! positives + identity switches) / objects. Identity switches are also given per true
//! trajectory: one stay of a person in the room. A person who leaves the room (no truth row
//! for more than [`REENTRY_GAP_NANOS`]) and comes back later starts a new trajectory, since
//! nothing the laser measures links the two stays; a different track id after such a return
//! is counted apart (`reentry_new_ids`), not as a switch.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use rayon::prelude::*;
use serde::Serialize;

use crate::frames::SensorStream;
use crate::recording::{Recording, RecordingError, Topics};
use crate::sensors::laser::{assign::assign, LaserExtractor, LaserParams};
use crate::sensors::{Extractor, SensorError};
use crate::table::{Table, TableError};

/// Why a laser evaluation could not run.
#[derive(Debug, thiserror::Error)]
pub enum LaserEvalError {
    #[error(transparent)]
    Table(#[from] TableError),
    #[error(transparent)]
    Recording(#[from] RecordingError),
    #[error(transparent)]
    Sensor(#[from] SensorError),
    #[error("{dir}: no recordings (expected DIR/recordings/<session>.mcap)")]
    NoSessions { dir: PathBuf },
    #[error("{path}: missing truth file (expected DIR/truth/<session>_people.parquet)")]
    MissingTruth { path: PathBuf },
    #[error("{path}: line {line}: {detail}")]
    Truth {
        path: PathBuf,
        line: usize,
        detail: String,
    },
    #[error("{path}: the truth is in the odometry frame, but the recording has no odometry (no odometry topic, no odom → base_link transform on /tf)")]
    NoOdometry { path: PathBuf },
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
}

/// A person absent from the truth (out of the room) for longer than this who comes back
/// starts a new true trajectory. Shorter absences (a step into a doorway) keep it.
pub const REENTRY_GAP_NANOS: i64 = 1_000_000_000;

/// A true person at one scan time.
#[derive(Debug, Clone, PartialEq)]
pub struct TruePerson {
    pub time_nanos: i64,
    pub person: String,
    pub pos: [f64; 2],
    pub vel: [f64; 2],
    /// Returns of the scan that end on this person (`laser_returns`); `None` in a truth
    /// table without that column (written before it existed): then every person counts.
    pub returns: Option<u32>,
}

/// Scores of a set of scans.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct LaserScores {
    pub scans: u64,
    /// True people within the radius that the scan reached, summed over scans.
    pub objects: u64,
    /// True people within the radius with fewer than `min_returns` returns on them, summed
    /// over scans: not objects.
    pub unseen: u64,
    pub matched: u64,
    pub misses: u64,
    pub false_positives: u64,
    /// Changes of the matched track id within a true trajectory.
    pub id_switches: u64,
    /// True trajectories (a person's stays in the room) seen within the radius at least once.
    pub true_tracks: u64,
    /// People matched, after leaving the room and coming back, to another id than before they
    /// left (not identity switches: see the module doc).
    pub reentry_new_ids: u64,
    pub id_switches_per_true_track: f64,
    pub mota: f64,
    /// Over matched pairs within the radius.
    pub position_rmse_m: f64,
    pub speed_rmse_mps: f64,
    /// Scans the tracker skipped (documented skips).
    pub skipped_scans: u64,
}

#[derive(Debug, Clone, Default)]
struct Tally {
    s: LaserScores,
    pos_sq: f64,
    vel_sq: f64,
}

impl Tally {
    fn add(&mut self, o: &Tally) {
        let (a, b) = (&mut self.s, &o.s);
        a.scans += b.scans;
        a.objects += b.objects;
        a.unseen += b.unseen;
        a.matched += b.matched;
        a.misses += b.misses;
        a.false_positives += b.false_positives;
        a.id_switches += b.id_switches;
        a.true_tracks += b.true_tracks;
        a.reentry_new_ids += b.reentry_new_ids;
        a.skipped_scans += b.skipped_scans;
        self.pos_sq += o.pos_sq;
        self.vel_sq += o.vel_sq;
    }

    fn finish(&self) -> LaserScores {
        let mut s = self.s.clone();
        let nan_div = |a: f64, b: u64| if b > 0 { a / b as f64 } else { f64::NAN };
        s.mota = 1.0
            - nan_div(
                (s.misses + s.false_positives + s.id_switches) as f64,
                s.objects,
            );
        s.id_switches_per_true_track = nan_div(s.id_switches as f64, s.true_tracks);
        s.position_rmse_m = nan_div(self.pos_sq, s.matched).sqrt();
        s.speed_rmse_mps = nan_div(self.vel_sq, s.matched).sqrt();
        s
    }
}

/// One session's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SessionLaser {
    pub session: String,
    pub scenario: u8,
    pub scores: LaserScores,
}

/// The whole evaluation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LaserEvaluation {
    pub dir: PathBuf,
    pub radius_m: f64,
    pub min_returns: u32,
    pub gate_m: f64,
    pub params: LaserParams,
    pub sessions: Vec<SessionLaser>,
    /// Per scenario (SessionInfo.scenario), sorted.
    pub by_scenario: Vec<(u8, LaserScores)>,
    pub overall: LaserScores,
}

/// Reads a `<session>_people.parquet` truth table, sorted by time then person.
pub fn read_truth(path: &Path) -> Result<Vec<TruePerson>, LaserEvalError> {
    let t = Table::read(path)?;
    let times = t.numbers("time_nanos")?;
    let person = t.texts("person")?;
    let (x, y, vx, vy) = (
        t.numbers("x_m")?,
        t.numbers("y_m")?,
        t.numbers("vx_mps")?,
        t.numbers("vy_mps")?,
    );
    let returns = t
        .column("laser_returns")
        .is_ok()
        .then(|| t.numbers("laser_returns"))
        .transpose()?;
    let mut out: Vec<TruePerson> = (0..t.n_rows())
        .filter(|&i| x[i].is_finite() && y[i].is_finite())
        .map(|i| TruePerson {
            time_nanos: times[i] as i64,
            person: person[i].clone(),
            pos: [x[i], y[i]],
            vel: [vx[i], vy[i]],
            returns: returns.as_ref().map(|r| r[i].max(0.0) as u32),
        })
        .collect();
    out.sort_by(|a, b| {
        a.time_nanos
            .cmp(&b.time_nanos)
            .then_with(|| a.person.cmp(&b.person))
    });
    Ok(out)
}

/// Where and when a true person counts: within `radius_m` of the robot, and reached by at
/// least `min_returns` returns of the scan.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Counted {
    pub radius_m: f64,
    pub min_returns: u32,
}

/// Scores one session's laser stream against its truth.
pub fn score_stream(
    stream: &SensorStream,
    truth: &[TruePerson],
    counted: Counted,
    gate_m: f64,
) -> LaserScores {
    tally_stream(stream, truth, counted, gate_m).finish()
}

fn tally_stream(
    stream: &SensorStream,
    truth: &[TruePerson],
    counted: Counted,
    gate_m: f64,
) -> Tally {
    let radius_m = counted.radius_m;
    let cols = &stream.person_columns;
    let col = |n: &str| cols.iter().position(|c| c == n);
    let (ix, iy, idx, idy) = (
        col("cible_x"),
        col("cible_y"),
        col("cible_dx"),
        col("cible_dy"),
    );
    let mut by_time: BTreeMap<i64, (Vec<&TruePerson>, Vec<(i64, [f64; 2], [f64; 2])>)> =
        BTreeMap::new();
    for tp in truth {
        by_time.entry(tp.time_nanos).or_default().0.push(tp);
    }
    for s in &stream.samples {
        let e = by_time.entry(s.time_nanos).or_default();
        for p in &s.people {
            let v = |i: Option<usize>| i.and_then(|i| p.values.get(i).copied()).unwrap_or(f64::NAN);
            e.1.push((p.id, [v(ix), v(iy)], [v(idx), v(idy)]));
        }
    }
    let mut t = Tally::default();
    t.s.scans = stream.samples.len() as u64;
    t.s.skipped_scans = stream.skipped.len() as u64;
    // Per person: the last matched track id in the current trajectory, the one before the
    // person last left the room, the trajectory index and the last time in the truth.
    let mut last: HashMap<String, i64> = HashMap::new();
    let mut before_leaving: HashMap<String, i64> = HashMap::new();
    let mut stay: HashMap<String, (u32, i64)> = HashMap::new();
    let mut prev: HashMap<String, i64> = HashMap::new();
    let mut seen_inside: Vec<(String, u32)> = Vec::new();
    for (&time, (gts, tracks)) in &by_time {
        for g in gts {
            let e = stay.entry(g.person.clone()).or_insert((0, time));
            if time - e.1 > REENTRY_GAP_NANOS {
                e.0 += 1;
                if let Some(id) = last.remove(&g.person) {
                    before_leaving.insert(g.person.clone(), id);
                }
            }
            e.1 = time;
        }
        let d = |g: &TruePerson, k: usize| {
            ((tracks[k].1[0] - g.pos[0]).powi(2) + (tracks[k].1[1] - g.pos[1]).powi(2)).sqrt()
        };
        let mut m: Vec<Option<usize>> = vec![None; gts.len()];
        let mut taken = vec![false; tracks.len()];
        // Keep last scan's correspondences that are still inside the gate.
        for (gi, g) in gts.iter().enumerate() {
            if let Some(&id) = prev.get(&g.person) {
                if let Some(k) = tracks.iter().position(|tr| tr.0 == id) {
                    if !taken[k] && d(g, k) <= gate_m {
                        m[gi] = Some(k);
                        taken[k] = true;
                    }
                }
            }
        }
        match_rest(
            gts.len(),
            tracks.len(),
            |g, k| d(gts[g], k),
            gate_m,
            &mut m,
            &mut taken,
        );
        prev.clear();
        for (gi, g) in gts.iter().enumerate() {
            if let Some(k) = m[gi] {
                prev.insert(g.person.clone(), tracks[k].0);
            }
            if (g.pos[0].powi(2) + g.pos[1].powi(2)).sqrt() > radius_m {
                continue;
            }
            if g.returns.is_some_and(|n| n < counted.min_returns) {
                t.s.unseen += 1;
                continue;
            }
            let key = (g.person.clone(), stay[&g.person].0);
            if !seen_inside.contains(&key) {
                seen_inside.push(key);
            }
            t.s.objects += 1;
            let Some(k) = m[gi] else {
                t.s.misses += 1;
                continue;
            };
            let (id, pos, vel) = tracks[k];
            t.s.matched += 1;
            t.pos_sq += (pos[0] - g.pos[0]).powi(2) + (pos[1] - g.pos[1]).powi(2);
            if vel[0].is_finite()
                && vel[1].is_finite()
                && g.vel[0].is_finite()
                && g.vel[1].is_finite()
            {
                t.vel_sq += (vel[0] - g.vel[0]).powi(2) + (vel[1] - g.vel[1]).powi(2);
            }
            if last.get(&g.person).is_some_and(|&l| l != id) {
                t.s.id_switches += 1;
            }
            if !last.contains_key(&g.person) {
                if let Some(old) = before_leaving.remove(&g.person) {
                    if old != id {
                        t.s.reentry_new_ids += 1;
                    }
                }
            }
            last.insert(g.person.clone(), id);
        }
        for (k, tr) in tracks.iter().enumerate() {
            if !taken[k] && (tr.1[0].powi(2) + tr.1[1].powi(2)).sqrt() <= radius_m {
                t.s.false_positives += 1;
            }
        }
    }
    t.s.true_tracks = seen_inside.len() as u64;
    t
}

/// One CLEAR-MOT frame's new correspondences: the Hungarian assignment, on `dist(truth,
/// track)` within `gate`, of the `n_truth` true people not yet matched in `m` to the
/// `n_tracks` tracks not yet `taken` (both scorers keep the previous frame's correspondences
/// first, then call this).
pub(crate) fn match_rest(
    n_truth: usize,
    n_tracks: usize,
    dist: impl Fn(usize, usize) -> f64,
    gate: f64,
    m: &mut [Option<usize>],
    taken: &mut [bool],
) {
    let rows: Vec<usize> = (0..n_truth).filter(|&g| m[g].is_none()).collect();
    let free: Vec<usize> = (0..n_tracks).filter(|&k| !taken[k]).collect();
    let cost: Vec<f64> = rows
        .iter()
        .flat_map(|&g| free.iter().map(move |&k| (g, k)))
        .map(|(g, k)| dist(g, k))
        .collect();
    for (r, c) in rows.iter().zip(assign(&cost, rows.len(), free.len(), gate)) {
        if let Some(c) = c {
            m[*r] = Some(free[c]);
            taken[free[c]] = true;
        }
    }
}

/// Runs the laser extractor on every session of a simulated corpus and scores it; with
/// `tracks_out`, also writes each session's native-rate tracks to `<tracks_out>/<session>_laser.parquet`.
pub fn evaluate_laser(
    dir: &Path,
    params: &LaserParams,
    counted: Counted,
    gate_m: f64,
    tracks_out: Option<&Path>,
) -> Result<LaserEvaluation, LaserEvalError> {
    params.check().map_err(SensorError::from)?;
    let ids = super::sessions(dir).map_err(|source| LaserEvalError::Io {
        path: dir.join("recordings"),
        source,
    })?;
    if ids.is_empty() {
        return Err(LaserEvalError::NoSessions {
            dir: dir.to_path_buf(),
        });
    }
    let ex = LaserExtractor {
        params: params.clone(),
    };
    let results: Vec<Result<(SessionLaser, Tally), LaserEvalError>> = ids
        .par_iter()
        .map(|id| {
            let tpath = dir.join("truth").join(format!("{id}_people.parquet"));
            if !tpath.exists() {
                return Err(LaserEvalError::MissingTruth { path: tpath });
            }
            let truth = read_truth(&tpath)?;
            let rec = Recording::open(
                &dir.join("recordings").join(format!("{id}.mcap")),
                &Topics::default(),
            )?;
            let stream = ex.extract(&rec)?.remove(0);
            if let Some(out) = tracks_out {
                stream
                    .to_table()
                    .write_parquet(&out.join(format!("{id}_laser.parquet")))?;
            }
            let tally = tally_stream(&stream, &truth, counted, gate_m);
            Ok((
                SessionLaser {
                    session: id.clone(),
                    scenario: rec.session.scenario,
                    scores: tally.finish(),
                },
                tally,
            ))
        })
        .collect();
    let mut sessions = Vec::new();
    let mut overall = Tally::default();
    let mut by: BTreeMap<u8, Tally> = BTreeMap::new();
    for r in results {
        let (s, t) = r?;
        overall.add(&t);
        by.entry(s.scenario).or_default().add(&t);
        sessions.push(s);
    }
    Ok(LaserEvaluation {
        dir: dir.to_path_buf(),
        radius_m: counted.radius_m,
        min_returns: counted.min_returns,
        gate_m,
        params: params.clone(),
        sessions,
        by_scenario: by.into_iter().map(|(k, t)| (k, t.finish())).collect(),
        overall: overall.finish(),
    })
}

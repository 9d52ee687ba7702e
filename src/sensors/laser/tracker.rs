//! Foot tracks: one Kalman filter per foot in the tracking frame (odometry, or the robot
//! frame without odometry), associated scan to scan by the Hungarian algorithm on the squared
//! Mahalanobis distance inside a gate, in two rounds: tracks seen in the previous scan first,
//! then tracks that are coasting (whose grown uncertainty would otherwise let them take the
//! detections of well-tracked feet). Unmatched detections start tracks; tracks unseen for
//! `foot_coast_secs` are deleted. Each track's speed is its direction vector for pairing.

use super::assign::assign;
use super::kalman::Kalman;
use super::params::{LaserParams, MotionModel};

/// One tracked foot.
#[derive(Debug, Clone)]
pub struct FootTrack {
    pub id: u64,
    pub kf: Kalman,
    pub last_seen_nanos: i64,
    /// Scans in which the foot was seen.
    pub hits: u32,
    /// Consecutive scans in which it was not seen.
    pub missed: u32,
    /// Index of the detection it was matched to in the current scan.
    pub detection: Option<usize>,
    /// The pedestrian this foot belongs to.
    pub owner: Option<u64>,
    /// Unit walking direction of that pedestrian when it moves (narrows the gate across it).
    pub walk_dir: Option<[f64; 2]>,
    /// Running mean of the leg probabilities of its detections (time constant
    /// `leg_score_secs`).
    pub leg_score: f64,
    /// When it was first seen.
    pub born_nanos: i64,
    /// Since when it has been seen in every scan as new in the scene
    /// ([`DetectionInfo::new_in_scene`]); `i64::MAX` after a miss or an old detection.
    pub new_since_nanos: i64,
    /// Started on two legs in one cluster (a person standing with the feet together): while
    /// free it may go on with such clusters, which no other free foot takes.
    pub merged_start: bool,
    /// Its latest detection's leg probability was not the detector's
    /// ([`DetectionInfo::shapeless`]).
    pub shapeless: bool,
}

/// What the feet detector says of one detection besides its position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetectionInfo {
    /// Probability that the cluster is a leg.
    pub leg_prob: f64,
    /// May start a new foot track.
    pub fresh: bool,
    /// New in the scene (foreground of the background model, or no model).
    pub new_in_scene: bool,
    /// Two legs in one cluster: matches only a foot that belongs to a pedestrian or was
    /// itself started on such a cluster.
    pub merged: bool,
    /// Its leg probability is not the detector's (see [`super::feet::FootDetection::shapeless`]).
    pub shapeless: bool,
}

impl Default for DetectionInfo {
    /// A detection nothing is known of: a leg, new.
    fn default() -> Self {
        Self {
            leg_prob: 1.0,
            fresh: true,
            new_in_scene: true,
            merged: false,
            shapeless: false,
        }
    }
}

impl FootTrack {
    pub fn seen(&self) -> bool {
        self.detection.is_some()
    }
    /// Direction vector: the foot's speed (m/s).
    pub fn direction(&self) -> [f64; 2] {
        self.kf.vel()
    }
}

/// All foot tracks.
#[derive(Debug, Clone, Default)]
pub struct FootTracker {
    pub tracks: Vec<FootTrack>,
    next_id: u64,
    cost: Vec<f64>,
}

impl FootTracker {
    pub fn clear(&mut self) {
        self.tracks.clear();
    }

    pub fn get(&self, id: u64) -> Option<&FootTrack> {
        self.tracks.iter().find(|t| t.id == id)
    }

    pub fn get_mut(&mut self, id: u64) -> Option<&mut FootTrack> {
        self.tracks.iter_mut().find(|t| t.id == id)
    }

    /// Advances every track by `dt` seconds and associates the detections `dets`
    /// (tracking-frame positions) seen at `time_nanos`; `info` gives each detection's leg
    /// probability, whether it may start a track and whether it is new in the scene (empty:
    /// [`DetectionInfo::default`]).
    pub fn step(
        &mut self,
        time_nanos: i64,
        dt: f64,
        dets: &[[f64; 2]],
        info: &[DetectionInfo],
        p: &LaserParams,
    ) {
        let info_of = |j: usize| info.get(j).copied().unwrap_or_default();
        let blend = 1.0 - (-dt / p.leg_score_secs).exp();
        let sigma = p.foot_meas_sigma_m;
        for t in &mut self.tracks {
            t.kf.predict(dt);
            t.detection = None;
        }
        let cap = p.foot_gate_max_m.max(p.foot_max_speed_mps * dt);
        let mut used = vec![false; dets.len()];
        for round in 0..2 {
            let rows: Vec<usize> = (0..self.tracks.len())
                .filter(|&k| (self.tracks[k].missed == 0) == (round == 0))
                .collect();
            let cols: Vec<usize> = (0..dets.len()).filter(|&j| !used[j]).collect();
            self.cost.clear();
            for &k in &rows {
                let t = &self.tracks[k];
                let pos = t.kf.pos();
                for &j in &cols {
                    let d = dets[j];
                    let e2 = (d[0] - pos[0]).powi(2) + (d[1] - pos[1]).powi(2);
                    let lateral = t.walk_dir.map_or(0.0, |u| {
                        ((d[0] - pos[0]) * u[1] - (d[1] - pos[1]) * u[0]).abs()
                    });
                    let inside = e2 <= cap * cap
                        && lateral <= p.foot_lateral_gate_m
                        && (t.owner.is_some() || t.merged_start || !info_of(j).merged);
                    let c = if inside {
                        t.kf.mahalanobis2(d, sigma)
                    } else {
                        f64::INFINITY
                    };
                    self.cost.push(c);
                }
            }
            let matched = assign(&self.cost, rows.len(), cols.len(), p.foot_gate_chi2);
            for (&k, m) in rows.iter().zip(&matched) {
                if let Some(c) = *m {
                    let j = cols[c];
                    let t = &mut self.tracks[k];
                    t.kf.update(dets[j], sigma);
                    if t.merged_start && !info_of(j).merged {
                        // The feet have parted: from now on one foot, scored as one.
                        t.merged_start = false;
                        t.leg_score = info_of(j).leg_prob;
                    }
                    t.leg_score += blend * (info_of(j).leg_prob - t.leg_score);
                    t.shapeless = info_of(j).shapeless;
                    if !info_of(j).new_in_scene {
                        t.new_since_nanos = i64::MAX;
                    } else if t.new_since_nanos == i64::MAX {
                        t.new_since_nanos = time_nanos;
                    }
                    t.detection = Some(j);
                    t.last_seen_nanos = time_nanos;
                    t.hits += 1;
                    used[j] = true;
                }
            }
        }
        for t in &mut self.tracks {
            t.missed = if t.seen() { 0 } else { t.missed + 1 };
            if !t.seen() {
                t.new_since_nanos = i64::MAX;
            }
        }
        for (j, d) in dets.iter().enumerate() {
            // Two legs in one cluster within reach of a foot track are that foot's and its
            // partner's, though no foot took them in this scan (a free foot cannot).
            let claimed = |d: &[f64; 2]| {
                self.tracks.iter().any(|t| {
                    let q = t.kf.pos();
                    (d[0] - q[0]).powi(2) + (d[1] - q[1]).powi(2) <= cap * cap
                })
            };
            if !used[j] && info_of(j).fresh && !(info_of(j).merged && claimed(d)) {
                self.next_id += 1;
                let acc_sigma = if p.foot_model == MotionModel::ConstantAcceleration {
                    5.0
                } else {
                    0.0
                };
                self.tracks.push(FootTrack {
                    id: self.next_id,
                    kf: Kalman::new(
                        p.foot_model,
                        p.foot_process_noise,
                        *d,
                        [0.0, 0.0],
                        sigma,
                        p.foot_init_speed_sigma_mps,
                        acc_sigma,
                    ),
                    last_seen_nanos: time_nanos,
                    hits: 1,
                    missed: 0,
                    detection: Some(j),
                    owner: None,
                    walk_dir: None,
                    leg_score: info_of(j).leg_prob,
                    born_nanos: time_nanos,
                    new_since_nanos: if info_of(j).new_in_scene {
                        time_nanos
                    } else {
                        i64::MAX
                    },
                    merged_start: info_of(j).merged,
                    shapeless: info_of(j).shapeless,
                });
            }
        }
        let coast = (p.foot_coast_secs * 1e9) as i64;
        self.tracks
            .retain(|t| time_nanos - t.last_seen_nanos <= coast);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_feet_keep_their_tracks() {
        let p = LaserParams::default();
        let mut ft = FootTracker::default();
        let dt = 0.08;
        // Two feet 0.4 m apart moving in opposite directions along y at 0.5 m/s.
        let mut ids = Vec::new();
        for k in 0..30 {
            let t = k as f64 * dt;
            let dets = [[2.0, -0.6 + 0.5 * t], [2.4, 0.6 - 0.5 * t]];
            ft.step(
                (t * 1e9) as i64,
                if k == 0 { 0.0 } else { dt },
                &dets,
                &[],
                &p,
            );
            let mut by_det: Vec<(usize, u64)> = ft
                .tracks
                .iter()
                .filter_map(|tr| tr.detection.map(|d| (d, tr.id)))
                .collect();
            by_det.sort();
            ids.push(by_det.iter().map(|x| x.1).collect::<Vec<_>>());
        }
        assert!(ids.iter().all(|v| v == &ids[0]), "{ids:?}");
        let v = ft.get(ids[0][0]).unwrap().direction();
        assert!((v[1] - 0.5).abs() < 0.1, "{v:?}");
    }

    /// Ids of the tracks a foot walking stop-go (stands one scan, swings `step_m` in the
    /// next) had over 12 scans `dt` seconds apart.
    fn stop_go_ids(p: &LaserParams, dt: f64, step_m: f64) -> Vec<u64> {
        let mut ft = FootTracker::default();
        let mut ids = Vec::new();
        for k in 0..12 {
            let x = 1.0 + step_m * (k / 2) as f64;
            let t = (k as f64 * dt * 1e9) as i64;
            ft.step(t, if k == 0 { 0.0 } else { dt }, &[[x, 0.0]], &[], p);
            ids.extend(ft.tracks.iter().filter(|f| f.seen()).map(|f| f.id));
        }
        ids.dedup();
        ids
    }

    #[test]
    fn the_foot_gate_reaches_as_far_as_a_swinging_foot_moves_between_scans() {
        // 0.4 m in one scan: a walker's swing at 7.5 Hz. One track with the gate that grows
        // with the time between scans; with the fixed 0.45 m cap alone the foot's
        // prediction (it swung the scan before) overshoots and it gets a new track each step.
        let p = LaserParams::default();
        let fixed = LaserParams {
            foot_max_speed_mps: 0.0,
            ..Default::default()
        };
        assert_eq!(stop_go_ids(&p, 1.0 / 7.5, 0.4).len(), 1);
        assert_eq!(stop_go_ids(&fixed, 1.0 / 7.5, 0.4).len(), 6);
        // At 12.5 Hz 4 m/s is 0.32 m: the 0.45 m cap rules, as before.
        for step in [0.3, 0.4, 0.5] {
            assert_eq!(stop_go_ids(&p, 0.08, step), stop_go_ids(&fixed, 0.08, step));
        }
    }

    #[test]
    fn two_legs_in_one_cluster_continue_a_pedestrian_foot_and_start_nothing() {
        let p = LaserParams::default();
        let merged = DetectionInfo {
            leg_prob: 0.8,
            fresh: false,
            new_in_scene: false,
            merged: true,
            shapeless: false,
        };
        let mut ft = FootTracker::default();
        ft.step(0, 0.0, &[[1.0, 0.0], [3.0, 0.0]], &[], &p);
        ft.tracks[0].owner = Some(7);
        let dt = 0.1;
        ft.step(
            100_000_000,
            dt,
            &[[1.05, 0.0], [3.05, 0.0]],
            &[merged; 2],
            &p,
        );
        // The pedestrian's foot takes its cluster; the free foot does not, and no track is
        // made of it.
        assert_eq!(ft.tracks.len(), 2);
        assert_eq!(ft.tracks[0].detection, Some(0));
        assert_eq!(ft.tracks[1].detection, None);
    }

    #[test]
    fn two_legs_in_one_cluster_as_leg_shaped_as_confirmed_legs_start_their_own_foot() {
        // Someone standing with the feet together: a free foot starts on the cluster and
        // keeps it, while an ordinary free foot would not take it; within reach of another
        // foot track the same cluster starts nothing (it is that foot's and its partner's).
        let p = LaserParams::default();
        let together = DetectionInfo {
            leg_prob: 0.7,
            fresh: true,
            new_in_scene: true,
            merged: true,
            shapeless: false,
        };
        let mut ft = FootTracker::default();
        ft.step(0, 0.0, &[[2.0, 0.0]], &[together], &p);
        assert_eq!(ft.tracks.len(), 1);
        assert!(ft.tracks[0].merged_start);
        ft.step(100_000_000, 0.1, &[[2.02, 0.0]], &[together], &p);
        assert_eq!((ft.tracks.len(), ft.tracks[0].detection), (1, Some(0)));
        // the feet part: the track goes on as one foot, scored as one
        let apart = DetectionInfo {
            leg_prob: 0.9,
            ..Default::default()
        };
        ft.step(
            200_000_000,
            0.1,
            &[[2.0, 0.1], [2.0, -0.12]],
            &[apart; 2],
            &p,
        );
        assert!(!ft.tracks[0].merged_start);
        assert!(ft.tracks[0].leg_score > 0.85, "{}", ft.tracks[0].leg_score);

        let mut near = FootTracker::default();
        near.step(0, 0.0, &[[2.0, 0.0]], &[], &p);
        let (dets, info) = ([[2.0, 0.15], [2.0, -0.2]], [apart, together]);
        near.step(100_000_000, 0.1, &dets, &info, &p);
        assert_eq!(near.tracks.len(), 1, "{:?}", near.tracks);
        // out of its reach the same cluster starts a foot of its own
        near.step(200_000_000, 0.1, &[[2.0, 0.15], [2.0, -0.9]], &info, &p);
        assert_eq!(near.tracks.len(), 2, "{:?}", near.tracks);
        assert!(near.tracks[1].merged_start);
    }

    #[test]
    fn unseen_tracks_coast_then_die() {
        let p = LaserParams {
            foot_coast_secs: 0.2,
            ..Default::default()
        };
        let mut ft = FootTracker::default();
        ft.step(0, 0.0, &[[1.0, 0.0]], &[], &p);
        ft.step(80_000_000, 0.08, &[], &[], &p);
        ft.step(160_000_000, 0.08, &[], &[], &p);
        assert_eq!(ft.tracks.len(), 1);
        ft.step(240_000_000, 0.08, &[], &[], &p);
        assert!(ft.tracks.is_empty());
    }
}

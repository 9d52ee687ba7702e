//! The laser extractor: pedestrians around the robot from a single-row laser range finder,
//! as in the paper's "Spacial features" — adaptive background subtraction per beam
//! ([`background`]), feet as shin-wide clusters of foreground returns ([`feet`]), a Kalman
//! filter per foot with gated Hungarian association ([`tracker`]), and pedestrians by feet
//! pairing on a constant space between legs ([`pedestrians`]). Tracking runs in the odometry
//! frame when the recording has odometry (`/odom`, or `odom → base_link` on `/tf`), else in
//! a frame that the scans' own motion builds ([`scan_match`]), so a moving robot works either
//! way, and reports pedestrians in the robot frame: `cible_x`, `cible_y`, speed,
//! acceleration, distance, one sample per scan.
//!
//! Documented skips (counted in [`SensorStream::skipped`], no sample for that scan): a scan
//! with no usable reading (all NaN/0/below `range_min`), a scan not later than the previous
//! one, a scan with an empty or degenerate beam layout, and a scan whose beam layout
//! (count, `angle_min`, `angle_increment`) differs from the previous one — that scan resets
//! the background model, which it initialises; tracks carry on.

pub mod assign;
pub mod backfill;
pub mod background;
pub mod context;
pub mod farther;
pub mod feet;
pub mod forest;
pub mod imm;
pub mod kalman;
pub mod legs;
pub mod params;
pub mod pedestrians;
pub mod pose;
pub mod scan_match;
pub mod streaming;
pub mod tracker;
pub mod train;

#[cfg(test)]
mod far_tests;
#[cfg(test)]
mod recording_tests;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod testscene;

use backfill::{person, Backfill};
use background::{reading, Background, BeamGeometry, Reading};
use feet::{FeetDetector, FootDetection};
use pedestrians::PedestrianTracker;
use pose::{Affine2, OdomTrack};
use scan_match::ScanOdometry;
use tracker::{DetectionInfo, FootTracker};

pub use params::{LaserParams, MotionModel};

use super::{Extractor, SensorError, StreamingExtractor};
use crate::frames::{Person, Sample, SensorStream, Skip};
use crate::recording::msgs::{LaserScan, Odometry, Transform, TransformStamped};
use crate::recording::topics::frame;
use crate::recording::{Recording, Stamped, Topics};

/// Scene columns of the laser stream.
pub const SCENE_COLUMNS: [&str; 1] = ["nb_pedestrians"];
/// Person columns of the laser stream (robot frame; speeds are world speeds in robot axes).
pub const PERSON_COLUMNS: [&str; 9] = [
    "cible_id",
    "cible_x",
    "cible_y",
    "cible_dx",
    "cible_dy",
    "cible_ddx",
    "cible_ddy",
    "cible_dist",
    "feet_seen",
];

/// Frames of the world, not of the robot: the odometry's, the map's and the usual fixed ones.
const WORLD_FRAMES: [&str; 4] = [frame::ODOM, "map", "world", "odom_combined"];

/// The laser's pose on the robot from `/tf_static`: the transforms from the scans' frame id
/// (else `laser`) up to `base_link` or `base_footprint`, to the frame below the odometry or
/// map frame, or to the top of its chain, composed; `None` when neither frame is present
/// (the laser frame is then the robot frame).
pub fn laser_mount(transforms: &[TransformStamped], scan_frame_id: &str) -> Option<Transform> {
    let norm = |s: &str| s.trim_start_matches('/').to_string();
    let parent_of = |child: &str| transforms.iter().find(|t| norm(&t.child_frame_id) == child);
    let want = norm(scan_frame_id);
    let mut cur = if !want.is_empty() && parent_of(&want).is_some() {
        want
    } else if parent_of(frame::LASER).is_some() {
        frame::LASER.to_string()
    } else {
        return None;
    };
    let mut chain = Vec::new();
    for _ in 0..16 {
        if cur == frame::ROBOT || cur == "base_footprint" {
            break;
        }
        let Some(t) = parent_of(&cur) else {
            break;
        };
        // A transform from the odometry or map frame is where the robot is, not how the
        // laser sits on it: a base frame by another name ends the chain there.
        if WORLD_FRAMES.contains(&norm(&t.header.frame_id).as_str()) {
            break;
        }
        chain.push(t.transform);
        cur = norm(&t.header.frame_id);
    }
    Some(crate::sensors::body::compose_chain(&chain))
}

/// Scan-by-scan pedestrian tracker.
pub struct LaserTracker {
    params: LaserParams,
    mount: Affine2,
    mount_inverse: Affine2,
    background: Option<Background>,
    feet: FeetDetector,
    foot_tracks: FootTracker,
    peds: PedestrianTracker,
    last_time: Option<i64>,
    fg: Vec<bool>,
    dets: Vec<FootDetection>,
    world: Vec<[f64; 2]>,
    info: Vec<DetectionInfo>,
    owned: Vec<bool>,
    /// The base pose where the robot last stopped, and since when it stands there.
    still: Option<(Affine2, i64)>,
    backfill: Backfill,
    /// The robot's motion from the scans, for scans that come without odometry.
    scan_odometry: ScanOdometry,
}

impl LaserTracker {
    /// A tracker for a laser mounted at `laser_pose` on the robot (`None`: laser frame =
    /// robot frame). Checks the parameters.
    pub fn new(params: LaserParams, laser_pose: Option<&Transform>) -> Result<Self, SensorError> {
        params.check()?;
        let mount = laser_pose.map_or(Affine2::IDENTITY, Affine2::from_transform);
        let Some(mount_inverse) = mount.inverse() else {
            return Err(SensorError::Config(
                "the laser pose in /tf_static does not scan a horizontal plane".into(),
            ));
        };
        Ok(Self {
            mount_inverse,
            backfill: Backfill::new(params.backfill_secs),
            params,
            mount,
            background: None,
            feet: FeetDetector::default(),
            foot_tracks: FootTracker::default(),
            peds: PedestrianTracker::default(),
            last_time: None,
            fg: Vec::new(),
            dets: Vec::new(),
            world: Vec::new(),
            info: Vec::new(),
            owned: Vec::new(),
            still: None,
            scan_odometry: ScanOdometry::default(),
        })
    }

    /// The pedestrian tracks (tracking frame) after the last scan.
    pub fn pedestrians(&self) -> &PedestrianTracker {
        &self.peds
    }

    /// The foot tracks (tracking frame) after the last scan.
    pub fn foot_tracks(&self) -> &FootTracker {
        &self.foot_tracks
    }

    /// The feet detected in the last scan, tracking frame (indexed like
    /// [`tracker::FootTrack::detection`]).
    pub fn detections(&self) -> &[[f64; 2]] {
        &self.world
    }

    /// Processes one scan taken at `time_nanos` while the robot base was at `base_to_odom`
    /// (`None`: the recording has no odometry; the scans' own motion, or a robot standing
    /// still when `scan_odometry` is off), or returns the documented skip. The scan's sample is
    /// appended to `ready` `backfill_secs` later (by the scan that ends its wait, or by
    /// [`Self::finish`]), with the pedestrians confirmed meanwhile.
    pub fn process(
        &mut self,
        time_nanos: i64,
        scan: &LaserScan,
        base_to_odom: Option<&Affine2>,
        ready: &mut Vec<Sample>,
    ) -> Result<(), Skip> {
        let skip = |reason: String| Skip { time_nanos, reason };
        if let Some(last) = self.last_time {
            if time_nanos <= last {
                return Err(skip(format!(
                    "scan time {:.3} s is not after the previous scan ({:.3} s)",
                    time_nanos as f64 / 1e9,
                    last as f64 / 1e9
                )));
            }
        }
        let g = BeamGeometry::of(scan);
        if g.count == 0
            || !g.angle_increment.is_finite()
            || g.angle_increment == 0.0
            || !g.angle_min.is_finite()
        {
            return Err(skip(format!(
                "unusable beam layout ({} beams, increment {})",
                g.count, g.angle_increment
            )));
        }
        if !scan
            .ranges
            .iter()
            .any(|&r| reading(r, scan.range_min, scan.range_max) != Reading::Invalid)
        {
            return Err(skip(
                "no usable range in the scan (all NaN, zero or below range_min)".into(),
            ));
        }
        // Walking tells far people from clutter only where the robot's motion is known.
        self.feet.far_by_motion = base_to_odom.is_some();
        let base_to_odom = &match base_to_odom {
            Some(pose) => *pose,
            None if self.params.scan_odometry => {
                let laser = self.scan_odometry.track(scan);
                laser.compose(&self.mount_inverse)
            }
            None => Affine2::IDENTITY,
        };
        let laser_to_odom = base_to_odom.compose(&self.mount);
        let immobile = self.immobile(time_nanos, base_to_odom);
        let p = &self.params;
        let dt = self
            .last_time
            .map_or(0.0, |l| (time_nanos - l) as f64 / 1e9);
        self.last_time = Some(time_nanos);
        if dt > p.max_gap_secs {
            self.foot_tracks.clear();
            self.peds.clear();
            self.backfill.cut();
        }
        match &mut self.background {
            Some(bg) if bg.geometry().same_as(&g) => bg.align(&laser_to_odom, scan.range_max),
            Some(bg) => {
                let old = *bg.geometry();
                let mut fresh = Background::new(g, laser_to_odom);
                fresh.update(scan, time_nanos, &[], p);
                self.background = Some(fresh);
                return Err(skip(format!(
                    "beam layout changed from {} beams at {:.5} rad to {} beams at {:.5} rad: background reset",
                    old.count, old.angle_increment, g.count, g.angle_increment
                )));
            }
            None => {
                let mut fresh = Background::new(g, laser_to_odom);
                fresh.update(scan, time_nanos, &[], p);
                self.background = Some(fresh);
                self.emit(time_nanos, base_to_odom, ready);
                return Ok(());
            }
        }
        let bg = self.background.as_mut().expect("set above");
        bg.classify(scan, p, &mut self.fg);
        let fg = immobile.then_some(&self.fg[..]);
        self.feet.detect(scan, fg, p, &mut self.dets);
        self.world.clear();
        self.world
            .extend(self.dets.iter().map(|d| laser_to_odom.apply(d.pos)));
        self.info.clear();
        self.info.extend(self.dets.iter().map(|d| DetectionInfo {
            leg_prob: d.leg_prob,
            fresh: d.fresh,
            new_in_scene: d.new_in_scene,
            merged: d.merged,
            shapeless: d.shapeless,
        }));
        self.foot_tracks
            .step(time_nanos, dt, &self.world, &self.info, p);
        self.peds.step(time_nanos, dt, &mut self.foot_tracks, p);
        // Beams of feet that belong to pedestrians are never absorbed into the background.
        self.owned.clear();
        self.owned.resize(g.count, false);
        for f in self.foot_tracks.tracks.iter().filter(|f| f.owner.is_some()) {
            if let Some(d) = f.detection.map(|j| &self.dets[j]) {
                self.owned[d.first_beam..=d.last_beam]
                    .iter_mut()
                    .for_each(|o| *o = true);
            }
        }
        bg.update(scan, time_nanos, &self.owned, p);
        self.emit(time_nanos, base_to_odom, ready);
        Ok(())
    }

    /// Whether the robot has stood still (within 5 cm and 3°) for `still_secs`: only then
    /// does the background model say what is new in the scene.
    fn immobile(&mut self, time_nanos: i64, base_to_odom: &Affine2) -> bool {
        let moved = |a: &Affine2| {
            let d = (a.t[0] - base_to_odom.t[0]).hypot(a.t[1] - base_to_odom.t[1]);
            let turn = (a.a[0][0] * base_to_odom.a[1][0] - a.a[1][0] * base_to_odom.a[0][0])
                .atan2(a.a[0][0] * base_to_odom.a[0][0] + a.a[1][0] * base_to_odom.a[1][0]);
            d > 0.05 || turn.abs() > 3f64.to_radians()
        };
        // A recording starts with the robot presumed standing, until odometry says otherwise.
        let start = time_nanos - (self.params.still_secs * 1e9) as i64;
        match self.still {
            Some((pose, _)) if !moved(&pose) => {}
            Some(_) => self.still = Some((*base_to_odom, time_nanos)),
            None => self.still = Some((*base_to_odom, start)),
        }
        let since = self.still.map_or(time_nanos, |s| s.1);
        self.params.background && (time_nanos - since) as f64 / 1e9 >= self.params.still_secs
    }

    /// The sample of the scan just tracked, handed to the delay line; appends the samples
    /// whose wait is over to `ready`.
    fn emit(&mut self, time_nanos: i64, base_to_odom: &Affine2, ready: &mut Vec<Sample>) {
        let to_robot = base_to_odom.inverse().unwrap_or(Affine2::IDENTITY);
        let mut people: Vec<Person> = self
            .peds
            .peds
            .iter()
            .map(|ped| {
                let pos = to_robot.apply(ped.pos);
                let vel = to_robot.apply_vec(ped.kf.vel());
                let acc = to_robot.apply_vec(ped.kf.acc());
                person(ped.id, pos, vel, acc, ped.feet_seen)
            })
            .collect();
        people.sort_by_key(|q| q.id);
        let sample = Sample {
            time_nanos,
            scene: vec![people.len() as f64],
            people,
        };
        self.backfill
            .push(sample, to_robot, &self.foot_tracks, &self.peds, ready);
    }

    /// The samples still held back (the recording has ended), in scan order.
    pub fn finish(&mut self, ready: &mut Vec<Sample>) {
        let so = &self.scan_odometry;
        if so.matched + so.failed + so.still > 0 {
            tracing::info!(
                "laser: no odometry; the robot's motion from its scans: {} scans where the one before was, {} matched, {} kept the motion before them (too little to match); {:.2} m travelled",
                so.still,
                so.matched,
                so.failed,
                so.travelled_m
            );
        }
        self.backfill.finish(ready);
    }
}

/// Tracks pedestrians over a session's scans. `laser_pose` is the laser's pose on the robot
/// (`None`: laser frame = robot frame); `odom` the robot's odometry (empty: a fixed robot).
pub fn track_scans(
    scans: &[Stamped<LaserScan>],
    laser_pose: Option<&Transform>,
    odom: &[Stamped<Odometry>],
    params: &LaserParams,
) -> Result<SensorStream, SensorError> {
    let mut tracker = LaserTracker::new(params.clone(), laser_pose)?;
    let odom = OdomTrack::new(odom);
    let mut stream = SensorStream::new("laser", &SCENE_COLUMNS, &PERSON_COLUMNS);
    stream.samples.reserve(scans.len());
    for s in scans {
        let pose = (!odom.is_empty()).then(|| odom.at(s.time_nanos));
        if let Err(skip) = tracker.process(s.time_nanos, &s.msg, pose.as_ref(), &mut stream.samples)
        {
            stream.skipped.push(skip);
        }
    }
    tracker.finish(&mut stream.samples);
    Ok(stream)
}

/// The laser [`Extractor`]: reads the scans, `/tf_static`, `/tf` and `/odom`.
#[derive(Debug, Clone, Default)]
pub struct LaserExtractor {
    pub params: LaserParams,
}

impl Extractor for LaserExtractor {
    fn name(&self) -> &'static str {
        "laser"
    }

    fn topics(&self, topics: &Topics) -> Vec<String> {
        let mut t = vec![
            topics.laser.clone(),
            topics.tf_static.clone(),
            topics.odom.clone(),
        ];
        if topics.tf != topics.tf_static {
            t.push(topics.tf.clone());
        }
        t
    }

    fn start(&self, recording: &Recording) -> Result<Box<dyn StreamingExtractor>, SensorError> {
        Ok(Box::new(streaming::LaserStream::new(
            self.params.clone(),
            recording,
        )?))
    }
}

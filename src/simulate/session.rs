//! Simulates one planned session: walks the timeline in 80 ms steps, lets every sensor
//! observe the scene, writes the recording (only through `RecordingWriter`), the notes CSV
//! and the session's ground-truth tables.
//!
//! Each sensor is a stage in `session/` (laser scan and frame truth, Kinect skeletons, RGB,
//! audio, tablet): a stage owns its random stream and its state between frames, and posts
//! timestamped messages to an [`Outbox`] that writes them in log-time order.

mod audio_stage;
mod camera;
mod odom;
mod outbox;
mod scan;
mod skeleton;
mod tables;
mod touch;

use std::path::Path;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::config::{SimConfig, FRAME_NANOS};
use super::drive::{to_robot, RobotPath};
use super::gaze::look_pitch;
use super::motion::{joints, speaking, state, BodyState, HEAD, TORSO};
use super::plan::{session_seed, Attention, SessionPlan};
use super::world::{wrap, World};
use super::SimError;
use crate::recording::msgs::joint;
use crate::recording::RecordingWriter;

pub use outbox::{Msg, Outbox};

/// What one simulated session produced.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SessionSummary {
    pub session: String,
    pub scenario: u8,
    pub participants: Vec<String>,
    pub frames: u64,
    pub duration_s: f64,
    pub interactions: usize,
    pub recording_bytes: u64,
    /// Frames of 80 ms in which the Kinect tracked at least one skeleton.
    pub frames_with_skeleton: u64,
}

/// What every stage reads: the config, the world, the plan and the session's clock.
pub struct Ctx<'a> {
    pub cfg: &'a SimConfig,
    pub world: &'a World,
    pub plan: &'a SessionPlan,
    /// Robot-clock time of session time 0, nanoseconds.
    pub start: i64,
    /// Session length, nanoseconds.
    pub dur: i64,
    /// The base's true path when the robot drives (`None`: at the origin throughout, where
    /// the room's coordinates are the robot frame).
    pub robot: Option<RobotPath>,
}

impl Ctx<'_> {
    /// The random stream `stream` of this session.
    pub fn rng(&self, stream: u64) -> ChaCha8Rng {
        ChaCha8Rng::seed_from_u64(session_seed(self.cfg.seed, self.plan.index, stream))
    }

    /// The scene at session time `t`, in the robot frame (what the sensors see).
    pub fn scene(&self, t: i64) -> (Vec<Option<BodyState>>, Vec<bool>) {
        let (mut st, sp) = scene(self.plan, self.world, t);
        if let Some(r) = &self.robot {
            let pose = r.at(t);
            for b in st.iter_mut().flatten() {
                *b = in_robot_frame(b, &pose);
            }
        }
        (st, sp)
    }

    /// The scene at session time `t` in room coordinates (the robot frame when it does not
    /// drive).
    pub fn scene_room(&self, t: i64) -> (Vec<Option<BodyState>>, Vec<bool>) {
        scene(self.plan, self.world, t)
    }

    /// Session time `t` on the Kinect's clock.
    pub fn kinect_stamp(&self, t: i64) -> i64 {
        t + self.plan.kinect_lead_nanos
    }
}

/// A body given in room coordinates, seen from the robot at `pose`.
pub fn in_robot_frame(b: &BodyState, pose: &super::drive::Pose) -> BodyState {
    BodyState {
        pos: to_robot(pose, b.pos),
        legs: [to_robot(pose, b.legs[0]), to_robot(pose, b.legs[1])],
        yaw: b.yaw.map(|y| wrap(y - pose[2])),
        pitch: b.pitch,
        sitting: b.sitting,
        seat: to_robot(pose, b.seat),
        att: b.att,
    }
}

/// The scene at one time: each person's pose (None when outside) and whether they speak.
fn scene(plan: &SessionPlan, world: &World, t: i64) -> (Vec<Option<BodyState>>, Vec<bool>) {
    let mut st: Vec<Option<BodyState>> = plan.people.iter().map(|p| state(p, world, t)).collect();
    let sp: Vec<bool> = plan.people.iter().map(|p| speaking(p, t)).collect();
    // Listeners at the table look at whoever speaks (turn the head to them, raise it to
    // their head).
    if let Some(s) = (0..st.len()).find(|&i| sp[i] && st[i].is_some()) {
        let (at, face) = {
            let speaker = st[s].as_ref().expect("checked");
            let head = joints(speaker, plan.people[s].traits.stature_m)[joint::HEAD];
            (speaker.seat, head)
        };
        for (i, b) in st.iter_mut().enumerate() {
            if let Some(b) = b {
                if i != s && b.att == Attention::Table {
                    let look = (at[1] - b.seat[1]).atan2(at[0] - b.seat[0]);
                    b.yaw[HEAD] = wrap(b.yaw[TORSO] + wrap(look - b.yaw[TORSO]).clamp(-1.4, 1.4));
                    let head = joints(b, plan.people[i].traits.stature_m)[joint::HEAD];
                    b.pitch = look_pitch(head, face);
                }
            }
        }
    }
    (st, sp)
}

/// The mouth of a person, robot frame: 8 cm below the head joint.
fn mouth(b: &BodyState, stature: f64) -> [f64; 3] {
    let h = joints(b, stature)[joint::HEAD];
    [h[0], h[1], h[2] - 0.08]
}

/// Simulates session `plan` into `out` (recordings/, notes/, truth/).
pub fn simulate(
    cfg: &SimConfig,
    world: &World,
    plan: &SessionPlan,
    out: &Path,
) -> Result<SessionSummary, SimError> {
    let sp = &cfg.sensors;
    let ctx = Ctx {
        cfg,
        world,
        plan,
        start: plan.start_nanos,
        dur: plan.duration_nanos(),
        robot: cfg
            .drive
            .enabled
            .then(|| RobotPath::plan(&cfg.drive, world, plan)),
    };
    let rec_path = out.join("recordings").join(format!("{}.mcap", plan.id));
    let (mut w, abs_notes) = tables::open_recording(&ctx, &rec_path)?;

    let mut scan = scan::ScanStage::new(&ctx);
    let mut kinect = skeleton::KinectStage::new(&ctx);
    let mut sound = sp.audio.then(|| audio_stage::AudioStage::new(&ctx));
    let mut rgb = sp.rgb.then(|| camera::RgbStage::new(&ctx));
    let mut tablet = touch::TouchStage::new(&ctx);
    let mut wheels = ctx.robot.as_ref().map(|r| odom::OdomStage::new(&ctx, r));
    let mut outbox = Outbox::default();

    for f in 0..plan.n_frames as i64 {
        let t = f * FRAME_NANOS;
        let t_end = t + FRAME_NANOS;
        scan.step(&ctx, t, &kinect, &mut outbox);
        kinect.step(&ctx, t_end, &mut outbox);
        if let Some(r) = rgb.as_mut() {
            r.step(&ctx, t_end, &mut outbox)?;
        }
        if let Some(a) = sound.as_mut() {
            a.step(&ctx, t_end, &mut outbox);
        }
        tablet.step(&ctx, t_end, &mut outbox);
        if let Some(o) = wheels.as_mut() {
            o.step(&ctx, t_end, &mut outbox);
        }
        outbox.write_before(&mut w, ctx.start + t_end)?;
    }
    outbox.write_all(&mut w)?;
    let recording_bytes = finish(w)?;

    tables::write_notes(out, plan, &abs_notes)?;
    let tdir = tables::truth_dir(out)?;
    let id = &plan.id;
    let frames_with_skeleton = scan.frames_with_skeleton;
    scan.write_truth(&tdir, id)?;
    kinect.write_truth(&tdir, id)?;
    if let Some(r) = rgb {
        r.write_truth(&tdir, id)?;
    }
    tables::write_speech(&ctx, &tdir)?;
    tables::write_episodes(&ctx, &tdir)?;

    Ok(SessionSummary {
        session: plan.id.clone(),
        scenario: plan.scenario,
        participants: plan.participants(),
        frames: plan.n_frames,
        duration_s: ctx.dur as f64 / 1e9,
        interactions: plan.episodes.len(),
        recording_bytes,
        frames_with_skeleton,
    })
}

/// Closes the recording; its size in bytes.
fn finish(w: RecordingWriter) -> Result<u64, SimError> {
    let rec = w.finish()?;
    Ok(std::fs::metadata(&rec).map(|m| m.len()).unwrap_or(0))
}

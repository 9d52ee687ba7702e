//! What a session writes besides the sensor stream: the recording's header (session info,
//! notes, static transforms, audio format), the notes CSV and the plan-level truth tables
//! (speech and episodes).

use std::path::{Path, PathBuf};

use super::Ctx;
use crate::recording::msgs::{AudioInfo, Header, TfMessage, Transform, TransformStamped};
use crate::recording::topics::frame;
use crate::recording::{notes, RecordingWriter, SessionInfo, Topics, WriterOptions};
use crate::simulate::audio::{CHANNELS, RATE};
use crate::simulate::motion::state;
use crate::simulate::plan::SessionPlan;
use crate::simulate::truth::{self, Cell, Rows};
use crate::simulate::SimError;

/// Creates the recording at `path` and writes its header; also returns the notes on the
/// robot clock.
pub fn open_recording(
    ctx: &Ctx,
    path: &Path,
) -> Result<(RecordingWriter, Vec<notes::Note>), SimError> {
    let (plan, start) = (ctx.plan, ctx.start);
    let sp = &ctx.cfg.sensors;
    let topics = Topics::default();
    let mut w = RecordingWriter::create(
        path,
        &WriterOptions {
            zstd_level: sp.zstd_level,
            ..Default::default()
        },
    )?;
    w.write_session(&SessionInfo {
        session_id: plan.id.clone(),
        scenario: plan.scenario,
        participants: plan.participants(),
        // robot = kinect + offset
        kinect_clock_offset_nanos: start - plan.kinect_lead_nanos,
        start_nanos: start,
        end_nanos: start + ctx.dur,
    })?;
    let abs_notes: Vec<notes::Note> = plan
        .notes
        .iter()
        .map(|n| notes::Note {
            time_nanos: n.time_nanos + start,
            ..n.clone()
        })
        .collect();
    w.write_notes(&abs_notes)?;
    w.write(&topics.tf_static, start, &static_tf(ctx))?;
    if sp.audio {
        let ai = AudioInfo {
            channels: CHANNELS as u8,
            sample_rate: RATE,
            sample_format: "S16LE".into(),
            bitrate: RATE * 16 * CHANNELS as u32,
            coding_format: "wave".into(),
        };
        w.write(&topics.audio_info, start, &ai)?;
    }
    Ok((w, abs_notes))
}

/// Where the laser and the Kinect sit on the robot.
fn static_tf(ctx: &Ctx) -> TfMessage {
    let at = |child: &str, xyz: [f64; 3]| TransformStamped {
        header: Header::new(ctx.start, frame::ROBOT),
        child_frame_id: child.into(),
        transform: Transform::from_xyz_yaw(xyz, 0.0),
    };
    TfMessage {
        transforms: vec![
            at(frame::LASER, ctx.world.laser),
            at(frame::KINECT, ctx.world.kinect),
        ],
    }
}

/// Writes `notes/<session>.csv`.
pub fn write_notes(
    out: &Path,
    plan: &SessionPlan,
    abs_notes: &[notes::Note],
) -> Result<(), SimError> {
    let path = out.join("notes").join(format!("{}.csv", plan.id));
    crate::fsio::write_bytes_atomic(&path, notes::to_csv(abs_notes).as_bytes())
        .map_err(|e| SimError::Io { path, source: e })
}

/// Creates `truth/` under `out`.
pub fn truth_dir(out: &Path) -> Result<PathBuf, SimError> {
    let tdir = out.join("truth");
    std::fs::create_dir_all(&tdir).map_err(|e| SimError::Io {
        path: tdir.clone(),
        source: e,
    })?;
    Ok(tdir)
}

/// Writes the speech table: every utterance in start order, with the speaker's bearing.
pub fn write_speech(ctx: &Ctx, tdir: &Path) -> Result<(), SimError> {
    let (plan, id) = (ctx.plan, &ctx.plan.id);
    let mut speech = Rows::new(truth::SPEECH);
    let mut all_utt: Vec<(i64, usize, i64)> = plan
        .people
        .iter()
        .enumerate()
        .flat_map(|(i, p)| p.utterances.iter().map(move |u| (u.0, i, u.1)))
        .collect();
    all_utt.sort();
    for (s, i, e) in all_utt {
        let b = state(&plan.people[i], ctx.world, s)
            .map(|b| match &ctx.robot {
                Some(r) => crate::simulate::drive::to_robot(&r.at(s), b.pos),
                None => b.pos,
            })
            .map(|p| p[1].atan2(p[0]))
            .unwrap_or(f64::NAN);
        speech.push(vec![
            Cell::S(plan.people[i].id.clone()),
            Cell::I(ctx.start + s),
            Cell::I(ctx.start + e),
            Cell::N(b),
        ]);
    }
    speech.write(&tdir.join(format!("{id}_speech.parquet")), id)
}

/// Writes the episodes table (decision, first and last touch, end of leaving).
pub fn write_episodes(ctx: &Ctx, tdir: &Path) -> Result<(), SimError> {
    let id = &ctx.plan.id;
    let mut eps = Rows::new(truth::EPISODES);
    for e in &ctx.plan.episodes {
        eps.push(vec![
            Cell::S(e.person.clone()),
            Cell::I(ctx.start + e.decide),
            Cell::I(ctx.start + e.first_touch),
            Cell::I(ctx.start + e.last_touch),
            Cell::I(ctx.start + e.leave_end),
        ]);
    }
    eps.write(&tdir.join(format!("{id}_episodes.parquet")), id)
}

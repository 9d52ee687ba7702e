//! Simulates one planned session: walks the timeline in 80 ms steps, lets every sensor
//! observe the scene, writes the recording (only through `RecordingWriter`), the notes CSV
//! and the session's ground-truth tables.

use std::collections::HashMap;
use std::path::Path;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::audio::{
    self, add_delayed, fractional_filters, mic_delay, synth_utterance, RoomNoise, CHANNELS, RATE,
};
use super::config::{SimConfig, FRAME_NANOS};
use super::kinect::{segments, views, Tracker};
use super::laser::Laser;
use super::motion::{joints, speaking, state, BodyState, HEAD, HIP, SHOULDER, STANCE, TORSO};
use super::plan::{session_seed, Attention, SessionPlan, SEC};
use super::rgb::{Camera, Figure, Renderer};
use super::truth::{self, label_at, Cell, Rows};
use super::world::{wrap, Circle, World};
use super::SimError;
use crate::recording::msgs::{
    joint, AudioDataStamped, AudioInfo, CompressedImage, Header, Image, LaserScan, Skeletons,
    SoundSource, TfMessage, Touch, Transform, TransformStamped,
};
use crate::recording::topics::frame;
use crate::recording::{notes, RecordingWriter, SessionInfo, Topics, WriterOptions};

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
}

/// The scene at one time: each person's pose (None when outside) and whether they speak.
fn scene(plan: &SessionPlan, world: &World, t: i64) -> (Vec<Option<BodyState>>, Vec<bool>) {
    let mut st: Vec<Option<BodyState>> = plan.people.iter().map(|p| state(p, world, t)).collect();
    let sp: Vec<bool> = plan.people.iter().map(|p| speaking(p, t)).collect();
    // Listeners at the table look at whoever speaks.
    if let Some(s) = (0..st.len()).find(|&i| sp[i] && st[i].is_some()) {
        let at = st[s].as_ref().map(|b| b.seat).expect("checked");
        for (i, b) in st.iter_mut().enumerate() {
            if let Some(b) = b {
                if i != s && b.att == Attention::Table {
                    let look = (at[1] - b.seat[1]).atan2(at[0] - b.seat[0]);
                    b.yaw[HEAD] = wrap(b.yaw[TORSO] + wrap(look - b.yaw[TORSO]).clamp(-1.4, 1.4));
                }
            }
        }
    }
    (st, sp)
}

fn shins(st: &[Option<BodyState>], plan: &SessionPlan) -> Vec<Circle> {
    let mut v = Vec::new();
    for (b, p) in st.iter().zip(&plan.people) {
        if let Some(b) = b {
            for l in b.legs {
                v.push(Circle {
                    c: l,
                    r: p.traits.shin_radius_m,
                });
            }
        }
    }
    v
}

fn mouth(b: &BodyState, stature: f64) -> [f64; 3] {
    let h = joints(b, stature)[joint::HEAD];
    [h[0], h[1], h[2] - 0.08]
}

enum Msg {
    Scan(LaserScan),
    Skel(Skeletons),
    Audio(AudioDataStamped),
    Sound(SoundSource),
    Touch(Touch),
    Raw(Image),
    Jpeg(CompressedImage),
}

/// Simulates session `plan` into `out` (recordings/, notes/, truth/).
pub fn simulate(
    cfg: &SimConfig,
    world: &World,
    plan: &SessionPlan,
    out: &Path,
) -> Result<SessionSummary, SimError> {
    let sp = &cfg.sensors;
    let topics = Topics::default();
    let seed = |s: u64| ChaCha8Rng::seed_from_u64(session_seed(cfg.seed, plan.index, s));
    let (mut rng_laser, mut rng_kin, mut rng_audio, mut rng_rgb, mut rng_touch) =
        (seed(3), seed(4), seed(5), seed(6), seed(7));
    let start = plan.start_nanos;
    let offset = start - plan.kinect_lead_nanos; // robot = kinect + offset
    let dur = plan.duration_nanos();
    let rec_path = out.join("recordings").join(format!("{}.mcap", plan.id));
    let mut w = RecordingWriter::create(
        &rec_path,
        &WriterOptions {
            zstd_level: sp.zstd_level,
            ..Default::default()
        },
    )?;
    let info = SessionInfo {
        session_id: plan.id.clone(),
        scenario: plan.scenario,
        participants: plan.participants(),
        kinect_clock_offset_nanos: offset,
        start_nanos: start,
        end_nanos: start + dur,
    };
    w.write_session(&info)?;
    let abs_notes: Vec<notes::Note> = plan
        .notes
        .iter()
        .map(|n| notes::Note {
            time_nanos: n.time_nanos + start,
            ..n.clone()
        })
        .collect();
    w.write_notes(&abs_notes)?;
    let tf = TfMessage {
        transforms: vec![
            TransformStamped {
                header: Header::new(start, frame::ROBOT),
                child_frame_id: frame::LASER.into(),
                transform: Transform::from_xyz_yaw(world.laser, 0.0),
            },
            TransformStamped {
                header: Header::new(start, frame::ROBOT),
                child_frame_id: frame::KINECT.into(),
                transform: Transform::from_xyz_yaw(world.kinect, 0.0),
            },
        ],
    };
    w.write(&topics.tf_static, start, &tf)?;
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

    let laser = Laser::new(world, sp);
    let mut tracker = Tracker::new(plan.people.len(), sp, &mut rng_kin);
    let kin_period = (SEC as f64 / sp.kinect_rate_hz).round() as i64;
    let block = (RATE * sp.audio_block_ms / 1000) as usize;
    let block_nanos = sp.audio_block_ms as i64 * 1_000_000;
    let filters = fractional_filters();
    let mut noise = RoomNoise::new(&mut rng_audio, sp.noise_level);
    let mut utt_cache: HashMap<(usize, usize), Vec<f32>> = HashMap::new();
    let mut prev_angle = 0.0;
    let renderer = sp.rgb.then(|| {
        Renderer::new(
            Camera::new(sp.rgb_width, sp.rgb_height, world.kinect),
            sp.face_box_m,
            &mut rng_rgb,
        )
    });
    let rgb_period = (SEC as f64 / sp.rgb_rate_hz).round() as i64;
    let all_touches: Vec<i64> = {
        let mut v: Vec<i64> = plan
            .people
            .iter()
            .flat_map(|p| p.touches.iter().copied())
            .collect();
        v.sort();
        v
    };
    let statures: Vec<f64> = plan.people.iter().map(|p| p.traits.stature_m).collect();
    // Kinect frames are on the Kinect clock grid: kinect time k * period.
    let mut next_kin = {
        let k0 = (plan.kinect_lead_nanos + kin_period - 1) / kin_period;
        k0 * kin_period - plan.kinect_lead_nanos
    };
    let (mut next_block, mut next_sound, mut next_rgb, mut touch_i) = (0i64, 0i64, 0i64, 0usize);
    let mut tracked_now = vec![false; plan.people.len()];
    let mut in_view_now = vec![false; plan.people.len()];
    let mut people_rows = Rows::new(truth::PEOPLE);
    let mut frame_rows = Rows::new(truth::FRAMES);
    let mut skel_rows = Rows::new(truth::SKELETONS);
    let mut face_rows = Rows::new(truth::FACES);
    let mut msgs: Vec<(i64, Msg)> = Vec::new();

    for f in 0..plan.n_frames as i64 {
        let t = f * FRAME_NANOS;
        let t_end = t + FRAME_NANOS;
        // Laser scan and per-scan truth.
        let (st, spk) = scene(plan, world, t);
        let ranges = laser.scan(&shins(&st, plan), &mut rng_laser);
        let n = ranges.len();
        msgs.push((
            start + t + 2_000_000,
            Msg::Scan(LaserScan {
                header: Header::new(start + t, frame::LASER),
                angle_min: laser.angle_min as f32,
                angle_max: (laser.angle_min + (n - 1) as f64 * laser.increment) as f32,
                angle_increment: laser.increment as f32,
                time_increment: (0.08 / (n as f64 * 4.0 / 3.0)) as f32,
                scan_time: 0.08,
                range_min: laser.range_min as f32,
                range_max: laser.range_max as f32,
                ranges,
                intensities: Vec::new(),
            }),
        ));
        let (st_a, _) = scene(plan, world, (t - 40_000_000).max(0));
        let (st_b, _) = scene(plan, world, t + 40_000_000);
        let mut present = 0usize;
        let mut nearest: Option<(f64, usize)> = None;
        for (i, b) in st.iter().enumerate() {
            let Some(b) = b else { continue };
            if !World::in_room(b.pos) {
                continue;
            }
            present += 1;
            let d = b.pos[0].hypot(b.pos[1]);
            if nearest.is_none_or(|(nd, _)| d < nd) {
                nearest = Some((d, i));
            }
            let v = match (&st_a[i], &st_b[i]) {
                (Some(a), Some(c)) => [(c.pos[0] - a.pos[0]) / 0.08, (c.pos[1] - a.pos[1]) / 0.08],
                _ => [0.0, 0.0],
            };
            let to_robot = (-b.pos[1]).atan2(-b.pos[0]);
            people_rows.push(vec![
                Cell::I(start + t),
                Cell::S(plan.people[i].id.clone()),
                Cell::N(b.pos[0]),
                Cell::N(b.pos[1]),
                Cell::N(v[0]),
                Cell::N(v[1]),
                Cell::N(d),
                Cell::N(b.pos[1].atan2(b.pos[0])),
                Cell::N(b.yaw[STANCE]),
                Cell::N(b.yaw[HIP]),
                Cell::N(b.yaw[TORSO]),
                Cell::N(b.yaw[SHOULDER]),
                Cell::N(b.yaw[HEAD]),
                Cell::I(b.sitting as i64),
                Cell::I(spk[i] as i64),
                Cell::I(in_view_now[i] as i64),
                Cell::I(tracked_now[i] as i64),
                Cell::I((wrap(b.yaw[HEAD] - to_robot).abs() < 20f64.to_radians()) as i64),
            ]);
        }
        let label = label_at(plan, present, t);
        frame_rows.push(vec![
            Cell::I(start + t),
            Cell::S(label.as_str().into()),
            Cell::I(present as i64),
            Cell::S(
                nearest
                    .map(|(_, i)| plan.people[i].id.clone())
                    .unwrap_or_default(),
            ),
        ]);

        // Kinect skeleton frames in this step.
        while next_kin < t_end {
            let tk = next_kin;
            next_kin += kin_period;
            if tk < 0 || tk >= dur {
                continue;
            }
            let (st, _) = scene(plan, world, tk);
            let input: Vec<Option<(BodyState, f64)>> = st
                .iter()
                .zip(&statures)
                .map(|(b, &h)| b.clone().map(|b| (b, h)))
                .collect();
            let vs = views(world.kinect, &input);
            let sitting: Vec<bool> = st
                .iter()
                .map(|b| b.as_ref().is_some_and(|b| b.sitting))
                .collect();
            let bodies = tracker.frame(tk, &vs, &sitting, &mut rng_kin);
            tracked_now = vec![false; plan.people.len()];
            for (i, v) in vs.iter().enumerate() {
                in_view_now[i] = v.as_ref().is_some_and(|v| v.in_view);
            }
            for (p, body) in &bodies {
                tracked_now[*p] = true;
                let v = vs[*p].as_ref().expect("tracked people are seen");
                let (c, r) = segments(&v.sdk);
                let mut cells = vec![
                    Cell::I(start + tk),
                    Cell::S(plan.people[*p].id.clone()),
                    Cell::I(body.tracking_id as i64),
                ];
                for s in c {
                    cells.extend(s.iter().map(|&x| Cell::N(x)));
                }
                cells.extend(r.iter().map(|&x| Cell::N(x)));
                skel_rows.push(cells);
            }
            let stamp = tk + plan.kinect_lead_nanos;
            msgs.push((
                start + tk + 20_000_000,
                Msg::Skel(Skeletons {
                    header: Header::new(stamp, frame::KINECT),
                    bodies: bodies.into_iter().map(|(_, b)| b).collect(),
                }),
            ));
        }

        // RGB frames.
        if let Some(r) = &renderer {
            while next_rgb < t_end {
                let tr = next_rgb;
                next_rgb += rgb_period;
                if tr >= dur {
                    continue;
                }
                let (st, _) = scene(plan, world, tr);
                let figs: Vec<Figure> = st
                    .iter()
                    .enumerate()
                    .filter_map(|(i, b)| {
                        let b = b.as_ref()?;
                        let p = &plan.people[i];
                        Some(Figure {
                            person: i,
                            body: b,
                            joints: joints(b, p.traits.stature_m),
                            shirt: p.traits.shirt,
                            trousers: p.traits.trousers,
                        })
                    })
                    .collect();
                let (data, faces) = r.render(&figs, &mut rng_rgb);
                for fc in faces {
                    face_rows.push(vec![
                        Cell::I(start + tr),
                        Cell::S(plan.people[fc.person].id.clone()),
                        Cell::N(fc.cx_px),
                        Cell::N(fc.cy_px),
                        Cell::N(fc.size_px),
                        Cell::I(fc.frontal as i64),
                    ]);
                }
                let header = Header::new(tr + plan.kinect_lead_nanos, "kinect_rgb");
                let (wd, ht) = (r.cam.width, r.cam.height);
                let m = if sp.rgb_format == "raw" {
                    Msg::Raw(Image {
                        header,
                        height: ht,
                        width: wd,
                        encoding: "rgb8".into(),
                        is_bigendian: 0,
                        step: wd * 3,
                        data,
                    })
                } else {
                    let mut buf = Vec::new();
                    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut buf, sp.jpeg_quality)
                        .encode(&data, wd, ht, image::ExtendedColorType::Rgb8)
                        .map_err(|e| SimError::Encode {
                            session: plan.id.clone(),
                            detail: e.to_string(),
                        })?;
                    Msg::Jpeg(CompressedImage {
                        header,
                        format: "jpeg".into(),
                        data: buf,
                    })
                };
                msgs.push((start + tr + 30_000_000, m));
            }
        }

        // Audio blocks and the SDK's sound-source report.
        if sp.audio {
            while next_block < t_end {
                let tb = next_block;
                next_block += block_nanos;
                if tb >= dur {
                    continue;
                }
                let s0 = tb / (SEC / RATE as i64);
                let mut chans: [Vec<f32>; CHANNELS] = std::array::from_fn(|_| vec![0.0f32; block]);
                noise.fill(&mut chans);
                let (st, _) = scene(plan, world, tb + block_nanos / 2);
                for (pi, p) in plan.people.iter().enumerate() {
                    let Some(b) = &st[pi] else { continue };
                    let lo = p.utterances.partition_point(|u| u.1 < tb - 50_000_000);
                    for (ui, u) in p.utterances.iter().enumerate().skip(lo) {
                        if u.0 >= tb + block_nanos {
                            break;
                        }
                        let us = u.0 / (SEC / RATE as i64);
                        let src = utt_cache.entry((pi, ui)).or_insert_with(|| {
                            let mut r = ChaCha8Rng::seed_from_u64(session_seed(
                                cfg.seed,
                                plan.index,
                                1000 + (pi as u64) * 1_000_000 + ui as u64,
                            ));
                            synth_utterance(
                                ((u.1 - u.0) / (SEC / RATE as i64)) as usize,
                                p.traits.f0_hz,
                                &mut r,
                            )
                        });
                        let m = mouth(b, p.traits.stature_m);
                        for (c, ch) in chans.iter_mut().enumerate() {
                            let (delay, d) = mic_delay(world.kinect, m, c);
                            let g = (sp.speech_level * p.traits.voice_gain / d.max(0.3)) as f32;
                            add_delayed(ch, s0, src, us, delay, g, &filters);
                        }
                    }
                }
                utt_cache
                    .retain(|&(pi, ui), _| plan.people[pi].utterances[ui].1 > tb - 100_000_000);
                msgs.push((
                    start + tb + block_nanos + 5_000_000,
                    Msg::Audio(AudioDataStamped {
                        header: Header::new(tb + plan.kinect_lead_nanos, frame::KINECT),
                        data: audio::to_s16le(&chans),
                    }),
                ));
            }
            while next_sound < t_end {
                let ts = next_sound;
                next_sound += 125_000_000;
                if ts >= dur {
                    continue;
                }
                let (st, spk) = scene(plan, world, ts);
                let mut best: Option<(f64, f64)> = None;
                for (i, b) in st.iter().enumerate() {
                    let Some(b) = b else { continue };
                    if !spk[i] {
                        continue;
                    }
                    let m = mouth(b, statures[i]);
                    let (dx, dy) = (m[0] - world.kinect[0], m[1] - world.kinect[1]);
                    let d = dx.hypot(dy);
                    let level = sp.speech_level * plan.people[i].traits.voice_gain / d.max(0.3);
                    let snr = 20.0 * (level / sp.noise_level.max(1.0)).log10();
                    let mut a = dy.atan2(dx);
                    // A linear array cannot tell front from back.
                    if a.abs() > std::f64::consts::FRAC_PI_2 {
                        a = a.signum() * std::f64::consts::PI - a;
                    }
                    if best.is_none_or(|(_, s)| snr > s) {
                        best = Some((a, snr));
                    }
                }
                let (beam, angle, conf) = audio::sound_source(best, prev_angle, &mut rng_audio);
                prev_angle = angle as f64;
                msgs.push((
                    start + ts + 10_000_000,
                    Msg::Sound(SoundSource {
                        header: Header::new(ts + plan.kinect_lead_nanos, frame::KINECT),
                        beam_angle: beam,
                        source_angle: angle,
                        confidence: conf,
                    }),
                ));
            }
        }

        // Tablet touches.
        while touch_i < all_touches.len() && all_touches[touch_i] < t_end {
            let tt = all_touches[touch_i];
            touch_i += 1;
            let (gx, gy) = (rng_touch.gen_range(0..3), rng_touch.gen_range(0..3));
            let x = (gx as f32 + 0.5) / 3.0 + rng_touch.gen_range(-0.08..0.08f32);
            let y = (gy as f32 + 0.5) / 3.0 + rng_touch.gen_range(-0.08..0.08f32);
            msgs.push((
                start + tt,
                Msg::Touch(Touch {
                    header: Header::new(start + tt, "tablet"),
                    x,
                    y,
                }),
            ));
        }

        msgs.sort_by_key(|m| m.0);
        let keep_from = msgs.partition_point(|m| m.0 < start + t_end);
        for (lt, m) in msgs.drain(..keep_from) {
            match m {
                Msg::Scan(x) => w.write(&topics.laser, lt, &x)?,
                Msg::Skel(x) => w.write(&topics.skeletons, lt, &x)?,
                Msg::Audio(x) => w.write(&topics.audio, lt, &x)?,
                Msg::Sound(x) => w.write(&topics.sound_source, lt, &x)?,
                Msg::Touch(x) => w.write(&topics.touches, lt, &x)?,
                Msg::Raw(x) => w.write(&topics.rgb, lt, &x)?,
                Msg::Jpeg(x) => w.write(&topics.rgb_compressed, lt, &x)?,
            }
        }
    }
    msgs.sort_by_key(|m| m.0);
    for (lt, m) in msgs.drain(..) {
        match m {
            Msg::Scan(x) => w.write(&topics.laser, lt, &x)?,
            Msg::Skel(x) => w.write(&topics.skeletons, lt, &x)?,
            Msg::Audio(x) => w.write(&topics.audio, lt, &x)?,
            Msg::Sound(x) => w.write(&topics.sound_source, lt, &x)?,
            Msg::Touch(x) => w.write(&topics.touches, lt, &x)?,
            Msg::Raw(x) => w.write(&topics.rgb, lt, &x)?,
            Msg::Jpeg(x) => w.write(&topics.rgb_compressed, lt, &x)?,
        }
    }
    let rec = w.finish()?;
    let recording_bytes = std::fs::metadata(&rec).map(|m| m.len()).unwrap_or(0);

    let notes_path = out.join("notes").join(format!("{}.csv", plan.id));
    crate::fsio::write_bytes_atomic(&notes_path, notes::to_csv(&abs_notes).as_bytes()).map_err(
        |e| SimError::Io {
            path: notes_path.clone(),
            source: e,
        },
    )?;

    let tdir = out.join("truth");
    std::fs::create_dir_all(&tdir).map_err(|e| SimError::Io {
        path: tdir.clone(),
        source: e,
    })?;
    let id = &plan.id;
    people_rows.write(&tdir.join(format!("{id}_people.parquet")), id)?;
    frame_rows.write(&tdir.join(format!("{id}_frames.parquet")), id)?;
    skel_rows.write(&tdir.join(format!("{id}_skeletons.parquet")), id)?;
    if sp.rgb {
        face_rows.write(&tdir.join(format!("{id}_faces.parquet")), id)?;
    }
    let mut speech = Rows::new(truth::SPEECH);
    let mut all_utt: Vec<(i64, usize, i64)> = plan
        .people
        .iter()
        .enumerate()
        .flat_map(|(i, p)| p.utterances.iter().map(move |u| (u.0, i, u.1)))
        .collect();
    all_utt.sort();
    for (s, i, e) in all_utt {
        let b = state(&plan.people[i], world, s)
            .map(|b| b.pos[1].atan2(b.pos[0]))
            .unwrap_or(f64::NAN);
        speech.push(vec![
            Cell::S(plan.people[i].id.clone()),
            Cell::I(start + s),
            Cell::I(start + e),
            Cell::N(b),
        ]);
    }
    speech.write(&tdir.join(format!("{id}_speech.parquet")), id)?;
    let mut eps = Rows::new(truth::EPISODES);
    for e in &plan.episodes {
        eps.push(vec![
            Cell::S(e.person.clone()),
            Cell::I(start + e.decide),
            Cell::I(start + e.first_touch),
            Cell::I(start + e.last_touch),
            Cell::I(start + e.leave_end),
        ]);
    }
    eps.write(&tdir.join(format!("{id}_episodes.parquet")), id)?;

    Ok(SessionSummary {
        session: plan.id.clone(),
        scenario: plan.scenario,
        participants: plan.participants(),
        frames: plan.n_frames,
        duration_s: dur as f64 / 1e9,
        interactions: plan.episodes.len(),
        recording_bytes,
    })
}

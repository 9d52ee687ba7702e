//! Physics and plan checks of the simulator on small, hand-computable cases.

use std::path::Path;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::audio::{
    add_delayed, fractional_filters, mic_delay, synth_utterance, RoomNoise, CHANNELS, MIC_X_M,
};
use super::config::SimConfig;
use super::face_sprites::Look;
use super::kinect::{views, Tracker, TrackerRules, CLEAN, REALISTIC};
use super::laser::Laser;
use super::motion::BodyState;
use super::plan::{Attention, SEC};
use super::rgb::{face_truth, Camera, Figure, Renderer};
use super::truth::frame_labels;
use super::world::{Circle, World};
use crate::catalogue::Label;

pub(super) fn standing(pos: [f64; 2], yaw: f64) -> BodyState {
    let l = [-yaw.sin(), yaw.cos()];
    BodyState {
        pos,
        legs: [
            [pos[0] + 0.15 * l[0], pos[1] + 0.15 * l[1]],
            [pos[0] - 0.15 * l[0], pos[1] - 0.15 * l[1]],
        ],
        yaw: [yaw; 5],
        pitch: 0.0,
        sitting: false,
        seat: pos,
        att: Attention::Ignore,
    }
}

pub(super) fn experiments(name: &str) -> SimConfig {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("experiments/sim")
        .join(name);
    SimConfig::load(&p).unwrap()
}

#[test]
fn laser_sees_a_leg_at_its_distance_and_legs_hide_legs() {
    let world = World::home();
    let laser = Laser::new(&world, &SimConfig::default().sensors);
    let o = laser.origin;
    let near = Circle {
        c: [o[0] + 2.0, o[1] + 0.5],
        r: 0.06,
    };
    let bearing = (0.5f64).atan2(2.0);
    let beam = ((bearing - laser.angle_min) / laser.increment).round() as usize;
    let empty = laser.trace(&[]);
    let r = laser.trace(&[near]);
    let expected = (2.0f64.powi(2) + 0.25).sqrt() - 0.06;
    assert!(
        (r[beam] - expected).abs() < 0.003,
        "range {} expected {expected}",
        r[beam]
    );
    // A 6 cm shin at ~2 m covers a short arc: a few beams at 0.5 degrees.
    let hit = (0..r.len()).filter(|&i| r[i] < empty[i] - 0.5).count();
    assert!((5..=9).contains(&hit), "{hit} beams on the shin");
    // The same leg 1 m further along the same bearing is hidden by the near one.
    let far = Circle {
        c: [o[0] + 4.0, o[1] + 1.0],
        r: 0.06,
    };
    let both = laser.trace(&[near, far]);
    assert!((both[beam] - expected).abs() < 0.003);
    let alone = laser.trace(&[far]);
    assert!((alone[beam] - ((16.0f64 + 1.0).sqrt() - 0.06)).abs() < 0.003);
    // Walls: straight ahead the beam ends on the far wall of the living room, x = 6.9 (sofa).
    let ahead = ((0.0 - laser.angle_min) / laser.increment).round() as usize;
    assert!(
        (empty[ahead] - (6.9 - o[0])).abs() < 1e-6,
        "{}",
        empty[ahead]
    );
}

#[test]
fn a_person_outside_the_kinect_view_has_no_skeleton() {
    let world = World::home();
    let cfg = SimConfig::default();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    // Person 0 at 2 m straight ahead, person 1 at 2 m but 60 degrees to the left.
    let people = vec![
        Some((standing([2.0, 0.0], std::f64::consts::PI), 1.75)),
        Some((standing([1.0, 1.73], -2.0), 1.75)),
    ];
    let mut tracker = Tracker::new(2, &cfg.sensors, CLEAN, &mut rng);
    let mut seen = [0usize; 2];
    for k in 0..60 {
        let vs = views(world.kinect, &people);
        assert!(vs[0].as_ref().unwrap().in_view && !vs[1].as_ref().unwrap().in_view);
        for (p, body) in tracker.frame(k * SEC / 30, &vs, &[false, false], &mut rng) {
            seen[p] += 1;
            // Spine near z = 2 - 0.05 in front of the sensor, x = 0.
            let s = body.joints[crate::recording::msgs::joint::SPINE];
            assert!((s.z - 1.95).abs() < 0.1 && s.x.abs() < 0.1, "{s:?}");
        }
    }
    assert_eq!(seen[1], 0);
    // Tracked after the acquisition delay (0.5 s = 15 frames) for the rest of the 2 s.
    assert!((44..=46).contains(&seen[0]), "{seen:?}");
    // Too close: 0.6 m from the sensor is below the 0.8 m depth limit.
    let close = vec![Some((standing([0.65, 0.0], std::f64::consts::PI), 1.75))];
    let vs = views(world.kinect, &close);
    assert!(!vs[0].as_ref().unwrap().in_view);
}

#[test]
fn a_face_pixel_size_falls_with_distance() {
    let world = World::home();
    let cam = Camera::new(320, 240, world.kinect);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let r = Renderer::new(cam, 0.22, &mut rng);
    let mut size = Vec::new();
    for d in [1.5, 3.0] {
        let b = standing([d, 0.0], std::f64::consts::PI);
        let fig = Figure {
            person: 0,
            body: &b,
            joints: super::motion::joints(&b, 1.75),
            shirt: [200, 30, 30],
            trousers: [20, 20, 90],
            look: Look::plain(0),
            exposure: None,
        };
        let (img, faces) = r.render(&[fig], &mut rng);
        assert_eq!(img.len(), 320 * 240 * 3);
        assert_eq!(faces.len(), 1);
        assert!(faces[0].frontal);
        assert!(faces[0].cx_px.abs() < 1.0, "centred: {}", faces[0].cx_px);
        // Head at 0.93 * 1.75 m, camera at 1.10 m: above the image centre.
        let f = cam.f;
        let head = 0.93 * 1.75 - 1.10;
        // The head joint is 3 cm in front of the body (toward the camera), the face 9.5 cm in
        // front of the head joint; the camera is 5 cm in.
        let depth = d - 0.03 - 0.095 - 0.05;
        assert!(
            (faces[0].cy_px - f * head / depth).abs() < 0.5,
            "{} vs {}",
            faces[0].cy_px,
            f * head / depth
        );
        // The truth box is the 0.14 m face width seen at that depth.
        assert!((faces[0].size_px - f * 0.14 / depth).abs() < 1e-6);
        size.push(faces[0].size_px);
    }
    let ratio = size[0] / size[1];
    assert!(
        (ratio - (3.0 - 0.175) / (1.5 - 0.175)).abs() < 1e-6,
        "ratio {ratio}"
    );
    // Turned away: the face is in the frame but not frontal.
    let b = standing([2.0, 0.0], 0.0);
    let fig = Figure {
        person: 0,
        body: &b,
        joints: super::motion::joints(&b, 1.75),
        shirt: [0; 3],
        trousers: [0; 3],
        look: Look::plain(0),
        exposure: None,
    };
    let (_, faces) = r.render(&[fig], &mut rng);
    assert!(!faces[0].frontal);
}

/// Lag (samples, sub-sample by parabolic interpolation) that best aligns `b` to `a`.
fn xcorr_lag(a: &[f32], b: &[f32], max: i64) -> f64 {
    let c = |lag: i64| -> f64 {
        let mut s = 0.0;
        for i in 0..a.len() as i64 {
            let j = i + lag;
            if j >= 0 && (j as usize) < b.len() {
                s += a[i as usize] as f64 * b[j as usize] as f64;
            }
        }
        s
    };
    let best = (-max..=max).max_by(|&x, &y| c(x).total_cmp(&c(y))).unwrap();
    let (y0, y1, y2) = (c(best - 1), c(best), c(best + 1));
    best as f64 + 0.5 * (y0 - y2) / (y0 - 2.0 * y1 + y2)
}

#[test]
fn the_delay_between_two_microphones_matches_the_source_angle() {
    let world = World::home();
    let filters = fractional_filters();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let src = synth_utterance(16_000, 140.0, &mut rng);
    for deg in [30.0f64, -45.0] {
        let a = deg.to_radians();
        let k = world.kinect;
        let mouth = [k[0] + 3.0 * a.cos(), k[1] + 3.0 * a.sin(), k[2] - 0.03];
        let mut ch: Vec<Vec<f32>> = vec![vec![0.0; 16_000]; CHANNELS];
        for (m, c) in ch.iter_mut().enumerate() {
            let (delay, _) = mic_delay(k, mouth, m);
            add_delayed(c, 0, &src, 0, delay, 1.0, &filters);
        }
        // Channel 3 (x = -113 mm) lags channel 0 (x = +113 mm) by d sin(a) / c for a far source.
        let lag = xcorr_lag(&ch[0], &ch[3], 20);
        let expected = (MIC_X_M[0] - MIC_X_M[3]) * a.sin() / 343.0 * 16_000.0;
        assert!(
            (lag - expected).abs() < 0.25,
            "angle {deg}: lag {lag} expected {expected}"
        );
    }
}

#[test]
fn synthetic_speech_is_speech_for_webrtc_vad_and_noise_is_not() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let speech = synth_utterance(48_000, 120.0, &mut rng);
    let mut noise = RoomNoise::new(&mut rng, 40.0);
    let mut chans: [Vec<f32>; CHANNELS] = std::array::from_fn(|_| vec![0.0; 48_000]);
    noise.fill(&mut chans);
    let mut vad = webrtc_vad::Vad::new_with_rate_and_mode(
        webrtc_vad::SampleRate::Rate16kHz,
        webrtc_vad::VadMode::Aggressive,
    );
    let frac = |vad: &mut webrtc_vad::Vad, x: &[f32]| {
        let s: Vec<i16> = x
            .iter()
            .map(|v| v.round().clamp(-32768.0, 32767.0) as i16)
            .collect();
        let frames: Vec<bool> = s
            .chunks_exact(160)
            .map(|f| vad.is_voice_segment(f).unwrap())
            .collect();
        frames.iter().filter(|&&v| v).count() as f64 / frames.len() as f64
    };
    let mixed: Vec<f32> = speech
        .iter()
        .zip(&chans[0])
        .map(|(s, n)| 1200.0 * s + n)
        .collect();
    let v_speech = frac(&mut vad, &mixed);
    let v_noise = frac(&mut vad, &chans[0]);
    assert!(v_speech > 0.6, "speech voiced fraction {v_speech}");
    assert!(v_noise < 0.1, "noise voiced fraction {v_noise}");
}

#[test]
fn the_paper_plan_has_the_paper_numbers() {
    let cfg = experiments("paper.toml");
    let world = World::home();
    let plan = super::plan::plan(&cfg, &world).unwrap();
    assert_eq!(plan.total_frames(), 158_200);
    let mut participants: Vec<&String> = plan
        .sessions
        .iter()
        .flat_map(|s| s.people.iter().map(|p| &p.id))
        .collect();
    participants.sort();
    participants.dedup();
    assert_eq!(participants.len(), 19);
    let episodes: Vec<&String> = plan
        .sessions
        .iter()
        .flat_map(|s| s.episodes.iter().map(|e| &e.person))
        .collect();
    assert_eq!(episodes.len(), 29);
    let mut interactors = episodes.clone();
    interactors.sort();
    interactors.dedup();
    assert_eq!(interactors.len(), 15);
    for p in &interactors {
        let n = episodes.iter().filter(|e| e == &p).count();
        assert!((1..=2).contains(&n));
    }
    let in_scenario = |sc: u8| {
        let mut v: Vec<&String> = plan
            .sessions
            .iter()
            .filter(|s| s.scenario == sc)
            .flat_map(|s| s.people.iter().map(|p| &p.id))
            .collect();
        v.sort();
        v.dedup();
        v
    };
    let (s1, s2) = (in_scenario(1), in_scenario(2));
    assert_eq!(s1.iter().filter(|p| s2.contains(p)).count(), 9);
    for s in plan.sessions.iter().filter(|s| s.scenario == 2) {
        assert!((3..=4).contains(&s.people.len()));
    }
    // Games last as the config says; touches about every second.
    for s in &plan.sessions {
        for e in &s.episodes {
            let play = (e.last_touch - e.first_touch) as f64 / 1e9;
            assert!(
                (cfg.plan.play_min_s..=cfg.plan.play_max_s).contains(&play),
                "{play}"
            );
            assert!(e.decide < e.first_touch && e.last_touch < e.leave_end);
            let p = s.people.iter().find(|p| p.id == e.person).unwrap();
            let n = p
                .touches
                .iter()
                .filter(|&&t| t >= e.first_touch && t <= e.last_touch)
                .count() as f64;
            assert!((play / n - 1.0).abs() < 0.15, "{} s per touch", play / n);
        }
    }
    // Class proportions from the plan.
    let mut counts = std::collections::BTreeMap::new();
    for s in &plan.sessions {
        for (_, l, _, _) in frame_labels(s, &world) {
            *counts.entry(l.as_str()).or_insert(0usize) += 1;
        }
    }
    let total = 158_200.0;
    let share = |l: Label| *counts.get(l.as_str()).unwrap_or(&0) as f64 / total;
    eprintln!("class shares: {counts:?}");
    // the paper's counts: 158,200 - 124,282 = 33,918 interact frames, 21.4 %
    assert!((0.17..0.26).contains(&share(Label::Interact)), "{counts:?}");
    assert!(
        (0.3..0.8).contains(&share(Label::SomeoneAround)),
        "{counts:?}"
    );
    assert!(
        (0.005..0.05).contains(&share(Label::WillInteract)),
        "{counts:?}"
    );
    assert!(
        (0.005..0.05).contains(&share(Label::LeaveInteract)),
        "{counts:?}"
    );
    assert!((0.02..0.3).contains(&share(Label::NoOne)), "{counts:?}");
}

#[test]
fn the_same_seed_gives_the_same_bytes() {
    let cfg = experiments("tiny.toml");
    let dirs = [tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap()];
    let mut sums = Vec::new();
    for d in &dirs {
        let s = super::run(&cfg, None, d.path(), &|_, _| {}).unwrap();
        assert_eq!(s.frames, 1500);
        sums.push(s);
    }
    assert_eq!(sums[0], sums[1]);
    let mut files: Vec<std::path::PathBuf> = Vec::new();
    for sub in ["recordings", "notes", "truth"] {
        for e in std::fs::read_dir(dirs[0].path().join(sub)).unwrap() {
            files.push(Path::new(sub).join(e.unwrap().file_name()));
        }
    }
    files.sort();
    assert!(files.len() >= 2 + 2 + 10, "{files:?}");
    for f in &files {
        let a = std::fs::read(dirs[0].path().join(f)).unwrap();
        let b = std::fs::read(dirs[1].path().join(f)).unwrap();
        assert!(a == b, "{} differs", f.display());
    }
    // A different seed gives a different corpus.
    let mut other = cfg.clone();
    other.seed += 1;
    let d = tempfile::tempdir().unwrap();
    super::run(&other, Some(1), d.path(), &|_, _| {}).unwrap();
    let first = &files.iter().find(|f| f.starts_with("recordings")).unwrap();
    let a = std::fs::read(dirs[0].path().join(first)).unwrap();
    let b = std::fs::read(d.path().join(first));
    assert!(b.map_or(true, |b| b != a));
}

#[test]
fn the_face_truth_of_a_placed_head_is_its_hand_computed_projection() {
    // Kinect camera at (0.05, 0, 1.10); the Kinect v1 RGB focal length is 525 px at 640 x 480,
    // so 262.5 px at 320 x 240.
    let cam = Camera::new(320, 240, [0.05, 0.0, 1.10]);
    assert_eq!(Camera::new(640, 480, [0.0; 3]).f, 525.0);
    assert_eq!(cam.f, 262.5);
    // A head centre at (2.145, 0.5, 1.30) facing -x: its face centre is 0.095 m in front,
    // (2.05, 0.5, 1.30), i.e. 2.0 m ahead of the camera, 0.5 m left, 0.2 m up.
    let g = face_truth(&cam, [2.145, 0.5, 1.30], std::f64::consts::PI, None).unwrap();
    assert!((g.depth_m - 2.0).abs() < 1e-9);
    // u = 160 - 262.5 * 0.5 / 2 = 94.375 (left of centre); v = 120 - 262.5 * 0.2 / 2 = 93.75
    // (above); side = 262.5 * 0.14 / 2 = 18.375 px.
    assert!((g.u_px - 94.375).abs() < 1e-9, "{g:?}");
    assert!((g.v_px - 93.75).abs() < 1e-9, "{g:?}");
    assert!((g.side_px - 18.375).abs() < 1e-9, "{g:?}");
    // The line from the head to the camera is at atan2(-0.5, -2.095) = -166.58 degrees:
    // 13.42 degrees off the facing, so frontal (limit 25 degrees).
    assert!(
        (g.yaw_off_rad.to_degrees().abs() - 13.42).abs() < 0.01,
        "{g:?}"
    );
    assert!(g.frontal());
    // Turned 20 degrees further (33.4 degrees off the camera): beyond the limit.
    let turned = face_truth(&cam, [2.145, 0.5, 1.30], std::f64::consts::PI - 0.349, None).unwrap();
    assert!(!turned.frontal(), "{turned:?}");
    // The same head turned to its left (profile) or away has no frontal face.
    let side = face_truth(&cam, [2.145, 0.5, 1.30], -std::f64::consts::FRAC_PI_2, None).unwrap();
    assert!(!side.frontal());
    let away = face_truth(&cam, [2.145, 0.5, 1.30], 0.0, None).unwrap();
    assert!(!away.frontal() && away.depth_m > 2.0);
    // Behind the camera: no face in the image.
    assert!(face_truth(&cam, [-1.0, 0.0, 1.3], 0.0, None).is_none());
}

#[test]
fn the_realistic_kinect_is_slower_and_drops_side_on_and_seated_people() {
    let world = World::home();
    let cfg = SimConfig::default();
    // Facing the robot at 2.5 m; side-on at 2.5 m; seated (facing it) at 2.5 m.
    let people = vec![
        Some((standing([2.5, 0.3], std::f64::consts::PI), 1.75)),
        Some((standing([2.5, -0.6], std::f64::consts::FRAC_PI_2), 1.75)),
        Some((standing([3.0, 0.9], std::f64::consts::PI), 1.75)),
    ];
    let sitting = [false, false, true];
    let count = |rules: TrackerRules| {
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut tracker = Tracker::new(3, &cfg.sensors, rules, &mut rng);
        let mut seen = [0usize; 3];
        for k in 0..60 {
            let vs = views(world.kinect, &people);
            for (p, _) in tracker.frame(k * SEC / 30, &vs, &sitting, &mut rng) {
                seen[p] += 1;
            }
        }
        seen
    };
    let vs = views(world.kinect, &people);
    assert!(vs.iter().all(|v| v.as_ref().unwrap().in_view));
    assert!((vs[1].as_ref().unwrap().side_rad.to_degrees() - 76.5).abs() < 1.0);
    // Clean: the first two in view are acquired after 0.5 s (15 frames) and kept (at most
    // two skeletons).
    let clean = count(CLEAN);
    assert_eq!(clean, [45, 45, 0], "{clean:?}");
    // Realistic: only the frontal standing person, after 1 s (30 frames).
    let real = count(REALISTIC);
    assert_eq!(real, [30, 0, 0], "{real:?}");
}

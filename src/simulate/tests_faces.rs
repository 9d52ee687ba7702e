//! The camera's faces, light and blur on hand-computable cases.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::face_sprites::{motion_blur, portraits, HeadLayer, Lighting, Look, FACES, GAIN, SHADE};
use super::motion::joints;
use super::rgb::{face_truth, Camera, Figure, Renderer};
use super::tests::standing;
use crate::recording::msgs::joint;

#[test]
fn every_portrait_loads_and_differs_from_the_others() {
    let ps = portraits();
    assert_eq!(ps.len(), FACES);
    const { assert!(FACES >= 4) };
    for p in ps {
        assert_eq!((p.image.width(), p.image.height()), (96, 96), "{}", p.name);
    }
    for (a, pa) in ps.iter().enumerate() {
        for pb in &ps[a + 1..] {
            let mad: f64 = pa
                .image
                .as_raw()
                .iter()
                .zip(pb.image.as_raw())
                .map(|(x, y)| (*x as f64 - *y as f64).abs())
                .sum::<f64>()
                / pa.image.as_raw().len() as f64;
            // Two photographs of one face would differ by a few grey levels.
            assert!(
                mad > 20.0,
                "{} vs {}: mean difference {mad:.1}",
                pa.name,
                pb.name
            );
        }
    }
    // The neck colours come from each portrait's cheeks: a light and a dark skin differ.
    let lum = |c: [u8; 3]| c.iter().map(|&v| v as f64).sum::<f64>() / 3.0;
    let l: Vec<f64> = ps.iter().map(|p| lum(p.skin)).collect();
    let spread =
        l.iter().cloned().fold(f64::MIN, f64::max) - l.iter().cloned().fold(f64::MAX, f64::min);
    assert!(spread > 15.0, "{l:?}");
}

#[test]
fn a_seed_gives_each_participant_one_face_and_people_of_a_session_differ() {
    let draw = |seed: u64, n: usize| Lighting::draw(n, true, &mut ChaCha8Rng::seed_from_u64(seed));
    assert_eq!(draw(3, 4), draw(3, 4));
    let mut firsts = std::collections::BTreeSet::new();
    for seed in 0..40 {
        let l = draw(seed, 4);
        let mut faces: Vec<usize> = l.looks.iter().map(|k| k.face).collect();
        firsts.insert(faces[0]);
        faces.sort();
        assert_eq!(
            faces,
            vec![0, 1, 2, 3],
            "seed {seed}: four people, four faces"
        );
        for k in &l.looks {
            assert!((GAIN.0..GAIN.1).contains(&k.gain));
            assert!(k.shade.abs() < SHADE.1);
        }
        assert!((0.010..0.033).contains(&l.exposure_s));
        // The clean world draws the same faces and gains, without shading or exposure.
        let c = Lighting::draw(4, false, &mut ChaCha8Rng::seed_from_u64(seed));
        for (a, b) in c.looks.iter().zip(&l.looks) {
            assert_eq!((a.face, a.gain, a.shade), (b.face, b.gain, 0.0));
        }
        assert_eq!(c.exposure_s, 0.0);
    }
    assert_eq!(firsts.len(), FACES, "every face comes first for some seed");
    // More people than faces: the shuffle repeats.
    let l = draw(5, 6);
    assert_eq!(l.looks[4].face, l.looks[0].face);
}

#[test]
fn the_shading_darkens_one_side_linearly() {
    let k = Look {
        face: 0,
        gain: 1.1,
        shade: 0.3,
    };
    assert!((k.light(-1.0) - 1.1).abs() < 1e-12);
    assert!((k.light(1.0) - 1.1 * 0.7).abs() < 1e-12);
    assert!((k.light(0.0) - 1.1 * 0.85).abs() < 1e-12);
    let m = Look { shade: -0.3, ..k };
    assert!((m.light(-1.0) - 1.1 * 0.7).abs() < 1e-12);
    assert!((m.light(1.0) - 1.1).abs() < 1e-12);
}

/// Mean and variance of `img` (one channel) along the unit direction `e`.
fn moments(img: &[f32], w: usize, e: (f64, f64)) -> (f64, f64, f64) {
    let (mut s, mut m1, mut m2) = (0.0, 0.0, 0.0);
    for (k, &v) in img.iter().enumerate() {
        let (x, y) = ((k % w) as f64, (k / w) as f64);
        let t = x * e.0 + y * e.1;
        s += v as f64;
        m1 += v as f64 * t;
        m2 += v as f64 * t * t;
    }
    let mean = m1 / s;
    (s, mean, m2 / s - mean * mean)
}

#[test]
fn blur_keeps_the_brightness_and_draws_a_point_into_a_line_of_the_motion() {
    let (w, h) = (64usize, 64usize);
    // A point at the centre.
    let mut pt = vec![0.0f32; w * h];
    pt[32 * w + 32] = 1.0;
    for d in [(12.0, 0.0), (0.0, 9.0), (7.0, 7.0), (-10.0, 4.0)] {
        let len: f64 = f64::hypot(d.0, d.1);
        let e = (d.0 / len, d.1 / len);
        let n = (-e.1, e.0);
        let b = motion_blur(&pt, w, h, 1, d);
        let (s, mean, var) = moments(&b, w, e);
        assert!((s - 1.0).abs() < 1e-5, "{d:?}: sum {s}");
        // centred on the point
        let c = 32.0 * e.0 + 32.0 * e.1;
        assert!((mean - c).abs() < 0.05, "{d:?}: centre {mean} vs {c}");
        // a box of length L has variance L^2 / 12 (n midpoint samples: times 1 - 1/n^2);
        // bilinear sampling adds at most 1/4 in each axis
        let ns = len.ceil() + 1.0;
        let want = len * len / 12.0 * (1.0 - 1.0 / (ns * ns));
        assert!(
            var > want - 0.01 && var < want + 0.35,
            "{d:?}: var {var} vs {want}"
        );
        // and stays thin across the motion
        let (_, _, across) = moments(&b, w, n);
        assert!(across < 0.4, "{d:?}: across {across}");
        // every lit pixel lies within L/2 + 1.5 px of the point along the motion
        for (k, &v) in b.iter().enumerate() {
            if v > 1e-6 {
                let t = ((k % w) as f64 - 32.0) * e.0 + ((k / w) as f64 - 32.0) * e.1;
                assert!(t.abs() <= len / 2.0 + 1.5, "{d:?}: lit at {t}");
            }
        }
    }
    // A textured patch away from the edges keeps its mean, per channel.
    let mut tex = vec![0.0f32; w * h * 3];
    for y in 16..48 {
        for x in 16..48 {
            for c in 0..3 {
                tex[(y * w + x) * 3 + c] = ((x * 37 + y * 11 + c * 50) % 200) as f32;
            }
        }
    }
    let b = motion_blur(&tex, w, h, 3, (9.5, -3.0));
    for c in 0..3 {
        let sum = |v: &[f32]| v.iter().skip(c).step_by(3).map(|&x| x as f64).sum::<f64>();
        let (a, z) = (sum(&tex), sum(&b));
        assert!((a - z).abs() < 1e-4 * a, "channel {c}: {a} vs {z}");
    }
    // No motion, no blur.
    assert_eq!(motion_blur(&tex, w, h, 3, (0.2, 0.1)), tex);
}

#[test]
fn a_hand_placed_moving_lit_head_keeps_the_hand_computed_truth_box() {
    // The camera at (0, 0, 1.1), facing +x; a head at (2.0, 0.3, 1.6) facing the camera.
    let cam = Camera::new(640, 480, [0.0, 0.0, 1.1]);
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let r = Renderer::new(cam, 0.22, &mut rng).with_oval_head(true);
    let b = standing([2.05, 0.3], std::f64::consts::PI);
    let still = head_at_2_m(&b, 2);
    // 1.5 m/s sideways over a 30 ms exposure; or still and shaded on one side.
    let yaw = std::f64::consts::PI;
    let moving = Figure {
        exposure: Some([
            ([2.0, 0.3 - 0.0225, 1.6], yaw, 0.0),
            ([2.0, 0.3 + 0.0225, 1.6], yaw, 0.0),
        ]),
        ..still
    };
    let shaded = Figure {
        look: Look {
            face: 2,
            gain: 0.9,
            shade: 0.4,
        },
        ..still
    };
    // Face centre 0.095 m in front of the head, toward the camera: (1.905, 0.3, 1.6).
    let (x, y, z) = (1.905, 0.3, 0.5);
    let (cx, cy, side) = (-525.0 * y / x, 525.0 * z / x, 525.0 * 0.14 / x);
    let (img_still, f_still) = r.render(std::slice::from_ref(&still), &mut rng);
    let (img_moving, f_moving) = r.render(&[moving], &mut rng);
    let (img_shaded, f_shaded) = r.render(&[shaded], &mut rng);
    for f in [&f_still, &f_moving, &f_shaded] {
        assert_eq!(f.len(), 1);
        assert!(f[0].frontal);
        assert!((f[0].cx_px - cx).abs() < 1e-9, "{} vs {cx}", f[0].cx_px);
        assert!((f[0].cy_px - cy).abs() < 1e-9, "{} vs {cy}", f[0].cy_px);
        assert!(
            (f[0].size_px - side).abs() < 1e-9,
            "{} vs {side}",
            f[0].size_px
        );
    }
    // The moving head is blurred along u (less horizontal detail); the shading darkens the
    // image-right half of the face relative to the unshaded one.
    let (u0, v0) = (320.0 + cx, 240.0 - cy);
    let grad = |img: &[u8]| {
        let mut g = 0.0;
        for v in (v0 - side / 2.0) as usize..(v0 + side / 2.0) as usize {
            for u in (u0 - side / 2.0) as usize..(u0 + side / 2.0) as usize {
                let i = (v * 640 + u) * 3;
                g += (img[i + 3] as f64 - img[i] as f64).abs();
            }
        }
        g
    };
    assert!(
        grad(&img_moving) < 0.8 * grad(&img_still),
        "{} vs {}",
        grad(&img_moving),
        grad(&img_still)
    );
    let half_mean = |img: &[u8], right: bool| {
        let (ua, ub) = if right {
            (u0 + 2.0, u0 + side / 2.0)
        } else {
            (u0 - side / 2.0, u0 - 2.0)
        };
        let mut s = (0.0, 0.0);
        for v in (v0 - side / 2.0) as usize..(v0 + side / 2.0) as usize {
            for u in ua as usize..ub as usize {
                let i = (v * 640 + u) * 3;
                s.0 += img[i..i + 3].iter().map(|&c| c as f64).sum::<f64>();
                s.1 += 3.0;
            }
        }
        s.0 / s.1
    };
    let ratio = |img: &[u8]| half_mean(img, true) / half_mean(img, false);
    // the light runs from s = -1 to 1 over 0.56 of the 0.22 m portrait's side either way
    // (34 px); the halves, 2 to 19.3 px from the centre, average |s| = 0.313
    let half_px = 0.56 * 525.0 * 0.22 / x;
    let s_mean = (2.0 + side / 2.0) / 2.0 / half_px;
    assert!((s_mean - 0.313).abs() < 0.002, "{s_mean}");
    let want = ratio(&img_still) * (1.0 - 0.2 * (1.0 + s_mean)) / (1.0 - 0.2 * (1.0 - s_mean));
    assert!(
        (ratio(&img_shaded) - want).abs() < 0.04,
        "{} vs {want}",
        ratio(&img_shaded)
    );
}

use super::jpeg::tests::psnr;

#[test]
fn a_rendered_frame_decodes_alike_from_libjpeg_turbo_and_the_previous_encoder() {
    let cam = Camera::new(640, 480, [0.0, 0.0, 1.1]);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let r = Renderer::new(cam, 0.22, &mut rng).with_oval_head(true);
    let (a, b) = (standing([2.05, 0.3], 3.1), standing([3.2, -0.6], 2.8));
    fn fig(body: &crate::simulate::motion::BodyState, face: usize) -> Figure<'_> {
        Figure {
            person: face,
            body,
            joints: joints(body, 1.75),
            shirt: [200, 30, 30],
            trousers: [20, 20, 90],
            look: Look {
                face,
                gain: 1.1,
                shade: 0.3,
            },
            exposure: None,
        }
    }
    let (img, faces) = r.render(&[fig(&a, 1), fig(&b, 3)], &mut rng);
    assert_eq!(faces.len(), 2);
    let ours = crate::simulate::jpeg::encode_rgb(&img, 640, 480, 85).unwrap();
    let mut theirs = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut theirs, 85)
        .encode(&img, 640, 480, image::ExtendedColorType::Rgb8)
        .unwrap();
    let da = image::load_from_memory(&ours).unwrap().to_rgb8();
    let db = image::load_from_memory(&theirs).unwrap().to_rgb8();
    let between = psnr(da.as_raw(), db.as_raw());
    let (to_src_a, to_src_b) = (psnr(da.as_raw(), &img), psnr(db.as_raw(), &img));
    eprintln!(
        "PSNR between the decoded frames {between:.2} dB; against the rendered frame: \
         libjpeg-turbo {to_src_a:.2} dB, previous encoder {to_src_b:.2} dB; sizes {} and {} bytes",
        ours.len(),
        theirs.len()
    );
    assert!(between >= 40.0, "{between:.2} dB");
    assert!(
        to_src_a >= to_src_b - 0.5,
        "{to_src_a:.2} vs {to_src_b:.2} dB"
    );
}

#[test]
fn the_face_truth_of_a_placed_nodding_head_is_its_hand_computed_projection() {
    // Camera at (0.05, 0, 1.10), 320 x 240, f = 262.5 px. A Head joint at (2.145, 0.5, 1.60)
    // facing -x (toward the camera's side of the room).
    let cam = Camera::new(320, 240, [0.05, 0.0, 1.10]);
    let (head, yaw) = ([2.145, 0.5, 1.60], std::f64::consts::PI);
    // The line from the head to the camera falls atan2(-0.5, hypot(2.095, 0.5)) =
    // atan2(-0.5, 2.1538) = -13.07 degrees.
    let elev = -13.069_f64;
    // Nodded 30 degrees down: the face centre is 0.095 cos 30 = 0.0823 m in front of the
    // joint and 0.095 sin 30 = 0.0475 m below it, at (2.0627, 0.5, 1.5525): depth 2.0127 m,
    // u = 160 - 262.5 * 0.5 / 2.0127 = 94.79, v = 120 - 262.5 * 0.4525 / 2.0127 = 60.98,
    // side 262.5 * 0.14 / 2.0127 = 18.26 px. Upright it would be at v = 54.37 (6.6 px higher).
    let down = face_truth(&cam, head, yaw, Some(-30f64.to_radians())).unwrap();
    assert!((down.depth_m - 2.01273).abs() < 1e-5, "{down:?}");
    assert!((down.u_px - 94.790).abs() < 1e-3, "{down:?}");
    assert!((down.v_px - 60.985).abs() < 1e-3, "{down:?}");
    assert!((down.side_px - 18.259).abs() < 1e-3, "{down:?}");
    // -30 - (-13.07) = -16.93 degrees from the line to the camera: frontal (limit 25).
    assert!((down.pitch_off_rad.to_degrees() - (-30.0 - elev)).abs() < 1e-3);
    assert!(down.frontal() && down.drawn());
    // Upright and level: the face is 13.07 degrees above the line (seen from below), frontal;
    // without a pitch (the clean camera) the offset is not judged.
    let level = face_truth(&cam, head, yaw, Some(0.0)).unwrap();
    assert!(
        (level.v_px - 54.375).abs() < 1e-9
            && (level.pitch_off_rad.to_degrees() + elev).abs() < 1e-3
    );
    assert!(level.frontal());
    let clean = face_truth(&cam, head, yaw, None).unwrap();
    assert_eq!(
        (clean.u_px, clean.v_px, clean.pitch_off_rad),
        (level.u_px, level.v_px, 0.0)
    );
    // Nodded 45 degrees down (31.9 degrees off the line) or 15 up (28.1 off): drawn, not
    // frontal. At 75 degrees down (62 off) not even drawn.
    let deep = face_truth(&cam, head, yaw, Some(-45f64.to_radians())).unwrap();
    assert!(
        (deep.v_px - 63.971).abs() < 1e-3 && !deep.frontal() && deep.drawn(),
        "{deep:?}"
    );
    let up = face_truth(&cam, head, yaw, Some(15f64.to_radians())).unwrap();
    assert!(
        (up.v_px - 51.259).abs() < 1e-3 && !up.frontal() && up.drawn(),
        "{up:?}"
    );
    let crown = face_truth(&cam, head, yaw, Some(-75f64.to_radians())).unwrap();
    assert!(!crown.frontal() && !crown.drawn());
    // A level face 0.85 m in front of the camera, 0.55 m above it, is seen 32.9 degrees from
    // below: not frontal until it looks down at the camera (20 degrees down: 12.9 off).
    let near = [0.90, 0.0, 1.65];
    assert!(!face_truth(&cam, near, yaw, Some(0.0)).unwrap().frontal());
    let near_down = face_truth(&cam, near, yaw, Some(-20f64.to_radians())).unwrap();
    assert!((near_down.pitch_off_rad.to_degrees() + 20.0 - 32.905).abs() < 1e-2);
    assert!(near_down.frontal());
}

#[test]
fn a_nodding_head_is_drawn_where_its_truth_box_is_and_foreshortened() {
    let cam = Camera::new(640, 480, [0.0, 0.0, 1.1]);
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let r = Renderer::new(cam, 0.22, &mut rng)
        .with_oval_head(true)
        .with_head_pitch(true);
    let mut b = standing([2.05, 0.3], std::f64::consts::PI);
    b.pitch = -30f64.to_radians();
    let fig = head_at_2_m(&b, 1);
    let (_, faces) = r.render(std::slice::from_ref(&fig), &mut rng);
    // Face centre (2.0 - 0.0823, 0.3, 1.6 - 0.0475) = (1.9177, 0.3, 1.5525): from the image
    // centre cx = -525 * 0.3 / 1.9177 = -82.13, cy = 525 * 0.4525 / 1.9177 = 123.88 px; the
    // head to the camera is at atan2(-0.5, 2.022) = -13.89 degrees, so 16.1 off: frontal.
    assert_eq!(faces.len(), 1);
    let f = &faces[0];
    let x = 2.0 - 0.095 * 30f64.to_radians().cos();
    assert!((f.cx_px - (-525.0 * 0.3 / x)).abs() < 1e-9, "{f:?}");
    assert!((f.cy_px - 525.0 * 0.4525 / x).abs() < 1e-9, "{f:?}");
    assert!((f.cx_px + 82.13).abs() < 0.01 && (f.cy_px - 123.88).abs() < 0.01);
    assert!(f.frontal);
    // The same head in a camera that does not draw pitch: upright, 0.0475 m higher.
    let flat = Renderer::new(cam, 0.22, &mut rng).with_oval_head(true);
    let (_, upright) = flat.render(&[fig], &mut rng);
    assert!((upright[0].cy_px - 525.0 * 0.5 / 1.905).abs() < 1e-9);
    // Foreshortening: a 40 px portrait drawn 20 px tall covers 20 rows of 40 columns.
    let mut l = HeadLayer::new(50.0, 50.0, 30.0, 30.0, 0.0);
    l.portrait(&portraits()[0].image, (50.0, 50.0), (40.0, 20.0), None);
    let mut img = vec![0u8; 100 * 100 * 3];
    let mut own = vec![u16::MAX; 100 * 100];
    l.composite(&mut img, 100, 100, (&mut own, 7));
    let rows = (0..100)
        .filter(|y| own[y * 100..y * 100 + 100].contains(&7))
        .count();
    let cols = (0..100)
        .filter(|x| (0..100).any(|y| own[y * 100 + x] == 7))
        .count();
    assert_eq!((cols, rows), (40, 20));
}

/// A plain figure of `body` with face `face`, its head joint placed by hand at
/// (2.0, 0.3, 1.6), 2 m in front of the test camera.
fn head_at_2_m(body: &crate::simulate::motion::BodyState, face: usize) -> Figure<'_> {
    let mut js = joints(body, 1.75);
    js[joint::HEAD] = [2.0, 0.3, 1.6];
    Figure {
        person: 0,
        body,
        joints: js,
        shirt: [200, 30, 30],
        trousers: [20, 20, 90],
        look: Look::plain(face),
        exposure: None,
    }
}

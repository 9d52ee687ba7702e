//! The Kinect RGB camera (optional): a pinhole camera at the Kinect origin (the Kinect v1
//! RGB intrinsics, [`FOCAL_640_PX`]) that draws a textured room, the participants' bodies, and, when a
//! participant faces the camera, their face photograph (one of several public-domain
//! portraits, [`super::face_sprites`]) scaled to the face's projected size, lit with the
//! participant's gain and shading and blurred along the head's image motion during the
//! exposure, then adds the sensor's temporal noise. Each face's truth box comes from the
//! head's geometry through the camera model ([`face_truth`]), never from what a detector
//! finds on the picture.

use std::sync::OnceLock;

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::face_sprites::{portraits, HeadLayer, Look, Portrait};
use super::motion::{BodyState, HEAD};
use super::world::wrap;
use crate::recording::msgs::{joint, KINECT_JOINTS};

/// Focal length of the Kinect v1 RGB camera at its 640 x 480 resolution, pixels: the default
/// intrinsics of ROS's `openni_camera` driver (fx = fy = 525, principal point at the image
/// centre), which the TUM RGB-D benchmark (Sturm et al. 2012) lists as the Kinect's "ROS
/// default"; calibrated units give 517-529 px. Other frame sizes scale it with the width.
/// The horizontal view is 2 atan(320 / 525) = 62.7 degrees.
pub const FOCAL_640_PX: f64 = 525.0;
/// Largest head-yaw offset from the camera direction at which a face is drawn frontal.
pub const FRONTAL_DEG: f64 = 25.0;
/// Largest head-pitch offset from the line to the camera (the face tilted up or down from
/// it, or seen from below or above) at which a face counts as frontal, degrees. Guess: the
/// yaw's limit applied to the vertical; a face nodded that far still shows both eyes, nose
/// and mouth.
pub const FRONTAL_PITCH_DEG: f64 = 25.0;
/// Largest pitch offset at which the portrait is still drawn (foreshortened), degrees;
/// beyond it the crown or the underside of the chin fills the view and the head is drawn
/// plain. Guess. Between [`FRONTAL_PITCH_DEG`] and this a face is drawn but has no frontal
/// truth.
pub const DRAWN_PITCH_DEG: f64 = 60.0;
/// Width of the face truth box, metres: the adult bizygomatic (cheekbone-to-cheekbone)
/// breadth, about 0.13 m for women and 0.14 m for men (Farkas, *Anthropometry of the Head
/// and Face*, 1994). The box is a square of that side in the face's plane.
pub const FACE_WIDTH_M: f64 = 0.14;
/// The face's centre lies this far in front of the Head joint (the head's centre), along
/// the head's yaw: half a head length (glabella to back of the head, about 0.19 m, Farkas).
pub const FACE_FORWARD_M: f64 = 0.095;
/// Share of a face box that must show the person's own head for the face to count as in the
/// frame (less: hidden behind someone nearer), and for it to count as frontal (less: a
/// partly hidden face, which no frontal detector is expected to find).
pub const FACE_VISIBLE_MIN: f64 = 0.5;
pub const FACE_FRONTAL_VISIBLE_MIN: f64 = 0.9;
/// Temporal noise of the camera, standard deviation in grey levels (8 bits) per channel and
/// frame: the read and shot noise of a consumer CMOS colour sensor such as the Kinect v1's in
/// indoor light (signal-to-noise near 40 dB). Without it every frame of a still scene would
/// be bit-identical, which no camera delivers.
pub const SENSOR_NOISE_SD: f64 = 2.5;

/// Semi-axes of the oval face mask as fractions of the portrait side, and its feathered
/// edge as a fraction of the radius: a face about 0.20 m wide (with the ears' shadow) and
/// 0.24 m tall (chin to crown, hair included) on the 0.22 m portrait, close to the adult
/// head breadth and the chin-to-hairline height plus forehead hair (Farkas 1994).
const OVAL: (f64, f64, f64) = (0.44, 0.52, 0.12);
/// Background owner of a pixel in the ownership buffer.
const NOBODY: u16 = u16::MAX;

static NOISE: OnceLock<Vec<i8>> = OnceLock::new();

/// 65536 rounded normal samples of [`SENSOR_NOISE_SD`] (fixed seed), indexed by 16 random
/// bits per pixel value: a frame's noise costs one ChaCha word per four values.
fn noise_table() -> &'static [i8] {
    NOISE.get_or_init(|| {
        use rand::SeedableRng;
        use rand_distr::{Distribution, Normal};
        let mut r = ChaCha8Rng::seed_from_u64(0x5e45_0a15);
        let n = Normal::new(0.0, SENSOR_NOISE_SD).expect("positive sd");
        (0..1 << 16)
            .map(|_| n.sample(&mut r).round().clamp(-127.0, 127.0) as i8)
            .collect()
    })
}

/// Pinhole model of the RGB camera.
#[derive(Debug, Clone, Copy)]
pub struct Camera {
    pub width: u32,
    pub height: u32,
    /// Focal length, pixels.
    pub f: f64,
    pub origin: [f64; 3],
}

impl Camera {
    pub fn new(width: u32, height: u32, origin: [f64; 3]) -> Self {
        Self {
            width,
            height,
            f: FOCAL_640_PX * width as f64 / 640.0,
            origin,
        }
    }
    /// Pixel (u right, v down, origin top-left) and depth of a robot-frame point.
    pub fn project(&self, p: [f64; 3]) -> Option<(f64, f64, f64)> {
        let (x, y, z) = (
            p[0] - self.origin[0],
            p[1] - self.origin[1],
            p[2] - self.origin[2],
        );
        (x > 0.3).then(|| {
            (
                self.width as f64 / 2.0 - self.f * y / x,
                self.height as f64 / 2.0 - self.f * z / x,
                x,
            )
        })
    }
}

/// The truth of a face: where the head's geometry puts it in the image.
///
/// Convention: the face is a square of side [`FACE_WIDTH_M`] facing along the head's yaw and
/// pitch, centred [`FACE_FORWARD_M`] in front of the Head joint along that facing (the head
/// nods about the Head joint: a pitch `p` puts the centre `FACE_FORWARD_M × sin p` above the
/// joint and `FACE_FORWARD_M × cos p` in front of it). Its box is the projection of that
/// centre (pixel u right, v down) with side `f × FACE_WIDTH_M / depth` (the size it has seen
/// face-on). `yaw_off_rad` is the angle between the head's facing and the line from the head
/// to the camera, seen from above; `pitch_off_rad` the head's pitch less the elevation of
/// that line (0 for an upright face level with the camera; a level face seen from below is
/// tilted up from the line). A face is frontal when its yaw offset is within
/// [`FRONTAL_DEG`] and its pitch offset within [`FRONTAL_PITCH_DEG`]. `None` when the face
/// centre is behind or too near the camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaceGeometry {
    pub u_px: f64,
    pub v_px: f64,
    pub depth_m: f64,
    pub side_px: f64,
    pub yaw_off_rad: f64,
    pub pitch_off_rad: f64,
}

impl FaceGeometry {
    pub fn frontal(&self) -> bool {
        self.yaw_off_rad.abs() < FRONTAL_DEG.to_radians()
            && self.pitch_off_rad.abs() < FRONTAL_PITCH_DEG.to_radians()
    }
    /// Whether the portrait is drawn (turned to the camera, not nodded beyond
    /// [`DRAWN_PITCH_DEG`]).
    pub fn drawn(&self) -> bool {
        self.yaw_off_rad.abs() < FRONTAL_DEG.to_radians()
            && self.pitch_off_rad.abs() < DRAWN_PITCH_DEG.to_radians()
    }
}

/// The face of a head whose Head joint is at `head` (robot frame) with yaw `head_yaw` and
/// pitch `head_pitch` (radians, positive up). `None` for the pitch is the `clean` camera's
/// upright face, whose vertical angle to the camera is not judged (`pitch_off_rad` 0); with
/// a pitch of 0 the face is upright too but its offset is the line's elevation.
pub fn face_truth(
    cam: &Camera,
    head: [f64; 3],
    head_yaw: f64,
    head_pitch: Option<f64>,
) -> Option<FaceGeometry> {
    let (sp, cp) = head_pitch.unwrap_or(0.0).sin_cos();
    let c = [
        head[0] + FACE_FORWARD_M * cp * head_yaw.cos(),
        head[1] + FACE_FORWARD_M * cp * head_yaw.sin(),
        head[2] + FACE_FORWARD_M * sp,
    ];
    let (u, v, depth) = cam.project(c)?;
    let (dx, dy) = (cam.origin[0] - head[0], cam.origin[1] - head[1]);
    let to_cam = dy.atan2(dx);
    let elevation = (cam.origin[2] - head[2]).atan2(dx.hypot(dy));
    Some(FaceGeometry {
        u_px: u,
        v_px: v,
        depth_m: depth,
        side_px: cam.f * FACE_WIDTH_M / depth,
        yaw_off_rad: wrap(head_yaw - to_cam),
        pitch_off_rad: head_pitch.map_or(0.0, |p| p - elevation),
    })
}

/// A face in a frame: centre relative to the image centre (x right, y up), box side, frontal.
#[derive(Debug, Clone, PartialEq)]
pub struct Face {
    pub person: usize,
    pub cx_px: f64,
    pub cy_px: f64,
    pub size_px: f64,
    pub frontal: bool,
}

/// Someone to draw.
pub struct Figure<'a> {
    pub person: usize,
    pub body: &'a BodyState,
    pub joints: [[f64; 3]; KINECT_JOINTS],
    pub shirt: [u8; 3],
    pub trousers: [u8; 3],
    /// Face, gain and shading for the session.
    pub look: Look,
    /// The Head joint, the head's yaw and its pitch at the start and at the end of the
    /// exposure (`None`: no exposure time, no blur).
    pub exposure: Option<[([f64; 3], f64, f64); 2]>,
}

/// Draws frames of one session.
pub struct Renderer {
    pub cam: Camera,
    background: Vec<u8>,
    face_box_m: f64,
    /// Draw the oval head (face through an oval mask over hair, a neck) instead of the
    /// square portrait over a hair ellipse (the `clean` world's).
    oval: bool,
    /// Draw and judge the head's pitch (`realistic`); else every face upright.
    pitch: bool,
}

impl Renderer {
    pub fn new(cam: Camera, face_box_m: f64, rng: &mut ChaCha8Rng) -> Self {
        let (w, h) = (cam.width as usize, cam.height as usize);
        let mut bg = vec![0u8; w * h * 3];
        let wall: [f64; 3] = [
            rng.gen_range(150.0..210.0),
            rng.gen_range(140.0..200.0),
            rng.gen_range(120.0..190.0),
        ];
        let floor: [f64; 3] = [
            rng.gen_range(80.0..130.0),
            rng.gen_range(60.0..110.0),
            rng.gen_range(40.0..90.0),
        ];
        let horizon = h as f64 * 0.62;
        let rects: Vec<(usize, usize, usize, usize, [f64; 3])> = (0..6)
            .map(|_| {
                let x0 = rng.gen_range(0..w);
                let y0 = rng.gen_range(0..h * 2 / 3);
                (
                    x0,
                    y0,
                    rng.gen_range(w / 16..w / 4),
                    rng.gen_range(h / 16..h / 3),
                    [
                        rng.gen_range(40.0..220.0),
                        rng.gen_range(40.0..220.0),
                        rng.gen_range(40.0..220.0),
                    ],
                )
            })
            .collect();
        for y in 0..h {
            for x in 0..w {
                let (base, k) = if (y as f64) < horizon {
                    (wall, 0.75 + 0.35 * y as f64 / horizon)
                } else {
                    (
                        floor,
                        0.8 + 0.4 * (y as f64 - horizon) / (h as f64 - horizon),
                    )
                };
                let mut c = base.map(|v| v * k * (1.0 - 0.15 * (x as f64 / w as f64)));
                for &(x0, y0, rw, rh, col) in &rects {
                    if x >= x0 && x < x0 + rw && y >= y0 && y < y0 + rh {
                        c = col.map(|v| v * (0.9 + 0.1 * ((x + y) % 7) as f64 / 7.0));
                    }
                }
                let grain = ((x * 7919 + y * 104_729) % 23) as f64 - 11.0;
                for ch in 0..3 {
                    bg[(y * w + x) * 3 + ch] = (c[ch] + grain).clamp(0.0, 255.0) as u8;
                }
            }
        }
        Self {
            cam,
            background: bg,
            face_box_m,
            oval: false,
            pitch: false,
        }
    }

    /// The same renderer drawing oval heads with hair and neck (`realistic` world).
    pub fn with_oval_head(mut self, oval: bool) -> Self {
        self.oval = oval;
        self
    }

    /// The same renderer drawing each head's pitch (`realistic` world): the face nodded up
    /// or down, foreshortened, with truth judged on its pitch ([`face_truth`]).
    pub fn with_head_pitch(mut self, pitch: bool) -> Self {
        self.pitch = pitch;
        self
    }

    #[allow(clippy::too_many_arguments)]
    fn fill_rect(
        &self,
        img: &mut [u8],
        own: (&mut [u16], u16),
        x0: f64,
        y0: f64,
        x1: f64,
        y1: f64,
        col: [u8; 3],
        shade: f64,
    ) {
        let (w, h) = (self.cam.width as i64, self.cam.height as i64);
        let (xa, xb) = (
            (x0.min(x1).floor() as i64).max(0),
            (x0.max(x1).ceil() as i64).min(w),
        );
        let (ya, yb) = (
            (y0.min(y1).floor() as i64).max(0),
            (y0.max(y1).ceil() as i64).min(h),
        );
        if xa >= xb {
            return;
        }
        // the colour depends on the column only
        let row: Vec<u8> = (xa..xb)
            .flat_map(|x| {
                let k = shade * (0.85 + 0.15 * ((x - xa) as f64 / (xb - xa).max(1) as f64));
                col.map(|c| (c as f64 * k).clamp(0.0, 255.0) as u8)
            })
            .collect();
        for y in ya..yb {
            let i = (y * w + xa) as usize;
            img[i * 3..(i + row.len() / 3) * 3].copy_from_slice(&row);
            own.0[i..i + row.len() / 3].fill(own.1);
        }
    }

    /// The head of a face drawn turned to the camera: the hair ellipse around where the
    /// upright face `up` would be, and the portrait at the face `g`, foreshortened by the
    /// cosine of its pitch offset (a nodded face moves on the hair and shrinks vertically).
    fn face_layer(
        &self,
        g: FaceGeometry,
        up: FaceGeometry,
        portrait: &Portrait,
        look: &Look,
        margin: f64,
    ) -> HeadLayer {
        let vscale = g.pitch_off_rad.cos();
        let side = self.cam.f * self.face_box_m / g.depth_m;
        // hair around the face: wider and taller than the face oval
        let (ry, rx, lift): (f64, f64, f64) = if self.oval {
            (0.62, 0.56, 0.08)
        } else {
            (0.6, 0.5, 0.1)
        };
        let (hx, hy) = (
            side * rx.max(0.5),
            side * (ry + lift).max(0.5) + (g.v_px - up.v_px).abs(),
        );
        let mut l = HeadLayer::new(up.u_px, up.v_px, hx, hy, margin);
        l.ellipse(
            up.u_px,
            up.v_px - side * lift,
            side * rx,
            side * ry,
            portrait.hair,
        );
        l.portrait(
            &portrait.image,
            (g.u_px, g.v_px),
            (side, side * vscale),
            self.oval.then_some(OVAL),
        );
        l.light(look, g.u_px, side * rx);
        l
    }

    /// Image motion of the head during the exposure, pixels (u right, v down): of the face
    /// centre when the face is drawn, else of the Head joint.
    fn head_motion(&self, fig: &Figure, face: bool) -> (f64, f64) {
        let Some([(h0, y0, p0), (h1, y1, p1)]) = fig.exposure else {
            return (0.0, 0.0);
        };
        let at = |h: [f64; 3], yaw: f64, pitch: f64| {
            if face {
                face_truth(&self.cam, h, yaw, self.pitch.then_some(pitch)).map(|g| (g.u_px, g.v_px))
            } else {
                self.cam.project(h).map(|p| (p.0, p.1))
            }
        };
        match (at(h0, y0, p0), at(h1, y1, p1)) {
            (Some(a), Some(b)) => (b.0 - a.0, b.1 - a.1),
            _ => (0.0, 0.0),
        }
    }

    /// Renders one frame (rgb8, row-major) and the faces in it.
    pub fn render(&self, figures: &[Figure], rng: &mut ChaCha8Rng) -> (Vec<u8>, Vec<Face>) {
        let mut img = self.background.clone();
        let mut owner = vec![NOBODY; (self.cam.width * self.cam.height) as usize];
        let cam = &self.cam;
        let mut order: Vec<(f64, usize)> = figures
            .iter()
            .enumerate()
            .filter_map(|(i, f)| cam.project(f.joints[joint::SPINE]).map(|p| (p.2, i)))
            .collect();
        order.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut faces = Vec::new();
        for &(depth, i) in &order {
            let fig = &figures[i];
            let id = i as u16;
            let j = &fig.joints;
            let px = |k: usize| cam.project(j[k]);
            let (Some(sc), Some(hc), Some(head)) = (
                px(joint::SHOULDER_CENTER),
                px(joint::HIP_CENTER),
                px(joint::HEAD),
            ) else {
                continue;
            };
            let half = cam.f * 0.2 / depth;
            let feet_v = px(joint::ANKLE_LEFT).map_or(hc.1 + (hc.1 - sc.1), |a| a.1);
            self.fill_rect(
                &mut img,
                (&mut owner, id),
                hc.0 - half * 0.8,
                hc.1,
                hc.0 + half * 0.8,
                feet_v,
                fig.trousers,
                0.9,
            );
            self.fill_rect(
                &mut img,
                (&mut owner, id),
                sc.0 - half,
                sc.1,
                hc.0 + half,
                hc.1,
                fig.shirt,
                1.0,
            );
            let side = cam.f * self.face_box_m / head.2;
            let pitch = self.pitch.then_some(fig.body.pitch);
            let geo = face_truth(cam, j[joint::HEAD], fig.body.yaw[HEAD], pitch);
            let turned_to_cam = geo.is_some_and(|g| g.frontal());
            let look = fig.look;
            let portrait = &portraits()[look.face % portraits().len()];
            if self.oval {
                // the neck, from under the chin to the shoulders, in the portrait's skin
                self.fill_rect(
                    &mut img,
                    (&mut owner, id),
                    head.0 - side * 0.17,
                    head.1 + side * 0.3,
                    head.0 + side * 0.17,
                    sc.1,
                    portrait.skin,
                    0.9 * look.gain,
                );
            }
            let drawn_geo = geo.filter(|g| g.drawn());
            let motion = self.head_motion(fig, drawn_geo.is_some());
            let margin = 0.5 * motion.0.hypot(motion.1) + 1.0;
            let layer = match drawn_geo {
                Some(g) => {
                    // the hair stays where the upright face's would be
                    let up = match pitch {
                        Some(_) => {
                            face_truth(cam, j[joint::HEAD], fig.body.yaw[HEAD], None).unwrap_or(g)
                        }
                        None => g,
                    };
                    self.face_layer(g, up, portrait, &look, margin)
                }
                None => {
                    let mut l = HeadLayer::new(head.0, head.1, side * 0.45, side * 0.55, margin);
                    let back = portrait.hair.map(|c| (c as f64 * 0.85) as u8);
                    l.ellipse(head.0, head.1, side * 0.45, side * 0.55, back);
                    l.light(&look, head.0, side * 0.45);
                    l
                }
            };
            let mut layer = layer;
            layer.blur(motion);
            layer.composite(&mut img, cam.width, cam.height, (&mut owner, id));
            let Some(g) = geo else { continue };
            let inside = g.u_px >= 0.0
                && g.u_px < cam.width as f64
                && g.v_px >= 0.0
                && g.v_px < cam.height as f64;
            if inside {
                faces.push((
                    i,
                    (g.u_px, g.v_px, g.depth_m),
                    turned_to_cam,
                    Face {
                        person: fig.person,
                        cx_px: g.u_px - cam.width as f64 / 2.0,
                        cy_px: cam.height as f64 / 2.0 - g.v_px,
                        size_px: g.side_px,
                        frontal: false,
                    },
                ));
            }
        }
        // What shows of each face once everyone nearer has been drawn over it.
        let visible = faces
            .into_iter()
            .filter_map(|(i, head, turned, mut face)| {
                let shown = self.shown_fraction(&owner, i as u16, head, face.size_px);
                face.frontal = turned && shown >= FACE_FRONTAL_VISIBLE_MIN;
                (shown >= FACE_VISIBLE_MIN).then_some(face)
            })
            .collect();
        self.add_noise(&mut img, rng);
        (img, visible)
    }

    /// Share of the in-frame pixels of the face box (side `size` centred at `head`) that
    /// figure `id` painted last (1 when the box is wholly outside the frame).
    fn shown_fraction(&self, owner: &[u16], id: u16, head: (f64, f64, f64), size: f64) -> f64 {
        let (w, h) = (self.cam.width as i64, self.cam.height as i64);
        let (x0, y0) = (head.0 - size / 2.0, head.1 - size / 2.0);
        let (mut mine, mut all) = (0u64, 0u64);
        for y in (y0.floor() as i64).max(0)..((y0 + size).ceil() as i64).min(h) {
            for x in (x0.floor() as i64).max(0)..((x0 + size).ceil() as i64).min(w) {
                all += 1;
                mine += (owner[(y * w + x) as usize] == id) as u64;
            }
        }
        if all == 0 {
            1.0
        } else {
            mine as f64 / all as f64
        }
    }

    /// Adds [`SENSOR_NOISE_SD`] noise to every value, rounded and clamped to 8 bits.
    fn add_noise(&self, img: &mut [u8], rng: &mut ChaCha8Rng) {
        let table: &[i8; 1 << 16] = noise_table().try_into().expect("65536 samples");
        let add = |chunk: &mut [u8], mut bits: u64| {
            for v in chunk {
                let n = table[(bits & 0xffff) as usize] as i16;
                *v = (*v as i16 + n).clamp(0, 255) as u8;
                bits >>= 16;
            }
        };
        let mut chunks = img.chunks_exact_mut(4);
        for chunk in &mut chunks {
            add(chunk, rng.gen::<u64>());
        }
        let rest = chunks.into_remainder();
        if !rest.is_empty() {
            add(rest, rng.gen::<u64>());
        }
    }
}

//! Faces, light and motion blur of the simulated RGB camera. Four real portraits, all in the
//! public domain (`assets/LICENCES.md` names each photograph, its author and the package it
//! came from), are cropped to the same framing (`assets/crop_faces.py`). Each participant
//! gets one of them for the whole session ([`Lighting::draw`]: a shuffle, so people of one
//! session look different while there are no more of them than faces), with an illumination
//! gain and, in the `realistic` world, a shading that darkens one side of the head. A head is
//! drawn on a [`HeadLayer`] (premultiplied colour and coverage), blurred along its image
//! motion during the exposure ([`motion_blur`]) and composited over what is behind it, so a
//! moving head smears over the still background as on a real camera.

use std::sync::OnceLock;

use image::RgbImage;
use rand::seq::SliceRandom;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// The portraits (`assets/LICENCES.md`), each 96 x 96 and framed alike: the eye midpoint at
/// 0.50 of the width and 0.40 of the height, the eyes 0.35 of the width apart; with the
/// hair colour around it, chosen by eye from the photograph (a cap's for Hopper's).
const PORTRAITS: [(&str, &[u8], [u8; 3]); 4] = [
    ("collins", include_bytes!("assets/face.png"), [70, 50, 35]),
    (
        "hopper",
        include_bytes!("assets/face_hopper.png"),
        [35, 35, 45],
    ),
    (
        "obama",
        include_bytes!("assets/face_obama.png"),
        [45, 40, 38],
    ),
    (
        "biden",
        include_bytes!("assets/face_biden.png"),
        [195, 190, 185],
    ),
];
/// How many distinct faces there are.
pub const FACES: usize = PORTRAITS.len();

/// Illumination gain of a participant's head for a session (multiplies the portrait's grey
/// levels on its lit side): uniform in this range. A guess, the range of the per-frame gain
/// the camera used before; a head's light varies with where the person stands relative to
/// the room's lamps and windows while the camera's auto-exposure follows the whole frame.
pub const GAIN: (f64, f64) = (0.75, 1.2);
/// Directional shading (`realistic` only): one side of the head, left or right at random,
/// darker than the lit side by a share uniform in this range, falling linearly across the
/// head. A guess: a lamp or window to one side; one-sided light is the common indoor case
/// that face data sets with controlled light (e.g. Yale Face Database B, Georghiades et al.
/// 2001) vary far more strongly.
pub const SHADE: (f64, f64) = (0.0, 0.4);
/// Exposure time of the RGB camera for a session, seconds (`realistic` only; the `clean`
/// camera has none, so no blur): uniform in this range. The Kinect v1 runs its colour
/// camera on auto-exposure (Kinect for Windows SDK 1.6-1.8 `ColorCameraSettings`,
/// `ExposureTime` 1-4000 in units of 0.1 ms), which at 30 frames a second cannot exceed the
/// 33 ms frame interval and indoors, in dim light, runs long; the 10 ms lower end is a guess
/// for a bright room.
pub const EXPOSURE_S: (f64, f64) = (0.010, 0.033);

/// One portrait, decoded, with its hair and skin (the neck's) colours.
pub struct Portrait {
    pub name: &'static str,
    pub image: RgbImage,
    pub hair: [u8; 3],
    /// Mean colour of the cheek band (rows 0.55-0.70, columns 0.30-0.70 of the portrait).
    pub skin: [u8; 3],
}

static LOADED: OnceLock<Vec<Portrait>> = OnceLock::new();

/// The decoded portraits, in a fixed order.
pub fn portraits() -> &'static [Portrait] {
    LOADED.get_or_init(|| {
        PORTRAITS
            .iter()
            .map(|&(name, png, hair)| {
                let image = image::load_from_memory(png)
                    .expect("embedded face portrait is a valid PNG")
                    .to_rgb8();
                let (w, h) = (image.width() as f64, image.height() as f64);
                let (xs, ys) = (
                    (0.30 * w) as u32..(0.70 * w) as u32,
                    (0.55 * h) as u32..(0.70 * h) as u32,
                );
                let mut sum = [0.0f64; 3];
                let mut n = 0.0;
                for y in ys {
                    for x in xs.clone() {
                        let p = image.get_pixel(x, y);
                        for ch in 0..3 {
                            sum[ch] += p[ch] as f64;
                        }
                        n += 1.0;
                    }
                }
                Portrait {
                    name,
                    image,
                    hair,
                    skin: sum.map(|s| (s / n).round() as u8),
                }
            })
            .collect()
    })
}

/// How one participant looks on the camera for a session.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Look {
    /// Index into [`portraits`].
    pub face: usize,
    /// Illumination gain of the lit side.
    pub gain: f64,
    /// Share by which the darker side is darker: > 0 the image's right side, < 0 its left.
    pub shade: f64,
}

impl Look {
    /// A plain look: portrait `face`, gain 1, no shading.
    pub fn plain(face: usize) -> Self {
        Self {
            face,
            gain: 1.0,
            shade: 0.0,
        }
    }

    /// Light factor at `s` across the head, -1 at its image-left edge to 1 at its right.
    pub fn light(&self, s: f64) -> f64 {
        let toward_dark = 0.5 * (1.0 + s.clamp(-1.0, 1.0) * self.shade.signum());
        self.gain * (1.0 - self.shade.abs() * toward_dark)
    }
}

/// The session's looks (one per participant, by plan index) and the camera's exposure.
#[derive(Debug, Clone, PartialEq)]
pub struct Lighting {
    pub looks: Vec<Look>,
    pub exposure_s: f64,
}

impl Lighting {
    /// Draws the looks of `people` participants and the exposure from `rng` (a stream of the
    /// session's own for this). The faces are a shuffle of the portraits, repeated when there
    /// are more people than faces. Both profiles draw the same numbers, so a participant has
    /// the same face and gain in either; `realistic = false` then drops the shading and the
    /// exposure.
    pub fn draw(people: usize, realistic: bool, rng: &mut ChaCha8Rng) -> Self {
        let mut order: Vec<usize> = (0..FACES).collect();
        order.shuffle(rng);
        let looks = (0..people)
            .map(|i| {
                let gain = rng.gen_range(GAIN.0..GAIN.1);
                let shade =
                    rng.gen_range(SHADE.0..SHADE.1) * if rng.gen_bool(0.5) { 1.0 } else { -1.0 };
                Look {
                    face: order[i % FACES],
                    gain,
                    shade: if realistic { shade } else { 0.0 },
                }
            })
            .collect();
        let exposure_s = rng.gen_range(EXPOSURE_S.0..EXPOSURE_S.1);
        Self {
            looks,
            exposure_s: if realistic { exposure_s } else { 0.0 },
        }
    }
}

/// Linear motion blur of a `w` x `h` image of `ch` interleaved channels: each output pixel is
/// the mean of the input along the segment from `-d/2` to `+d/2` around it (`d` in pixels,
/// x right, y down), sampled at the midpoints of slices under a pixel long with bilinear
/// interpolation; outside the
/// image counts as zero. A point becomes a line of length |d| along `d`; the sum of each
/// channel is kept while the blurred content stays inside the image.
pub fn motion_blur(src: &[f32], w: usize, h: usize, ch: usize, d: (f64, f64)) -> Vec<f32> {
    let len = d.0.hypot(d.1);
    if len < 0.5 {
        return src.to_vec();
    }
    let n = len.ceil() as usize + 1;
    let mut out = vec![0.0f32; src.len()];
    if w == 0 || h == 0 {
        return out;
    }
    // The source inside a border of zeros wider than any shift (at most |d| / 2, plus the
    // interpolation's next pixel): every sample reads the padded copy, where outside the
    // image reads 0, the same values as testing each sample's bounds.
    let m = (len / 2.0).ceil() as usize + 2;
    let (pw, ph) = (w + 2 * m, h + 2 * m);
    let mut pad = vec![0.0f32; pw * ph * ch];
    for (y, row) in src.chunks_exact(w * ch).enumerate() {
        let o = ((y + m) * pw + m) * ch;
        pad[o..o + w * ch].copy_from_slice(row);
    }
    let wk = 1.0 / n as f32;
    let span = w * ch;
    for k in 0..n {
        // the midpoints of n equal slices of the segment
        let t = (k as f64 + 0.5) / n as f64 - 0.5;
        // out(p) += in(p - t d): a shift of the whole image by t d.
        let (sx, sy) = (-t * d.0, -t * d.1);
        let (ix, iy) = (sx.floor() as i64, sy.floor() as i64);
        let (fx, fy) = ((sx - ix as f64) as f32, (sy - iy as f64) as f32);
        let (gx, gy) = (1.0 - fx, 1.0 - fy);
        // column of the first sample of a row in the padded copy
        let c0 = (m as i64 + ix) as usize * ch;
        for (y, o) in out.chunks_exact_mut(span).enumerate() {
            let r0 = (y as i64 + iy + m as i64) as usize * pw * ch + c0;
            let r1 = r0 + pw * ch;
            let (a, b) = (&pad[r0..r0 + span], &pad[r0 + ch..r0 + ch + span]);
            let (c, e) = (&pad[r1..r1 + span], &pad[r1 + ch..r1 + ch + span]);
            for q in 0..span {
                let v = (a[q] * gx + b[q] * fx) * gy + (c[q] * gx + e[q] * fx) * fy;
                o[q] += wk * v;
            }
        }
    }
    out
}

/// A head drawn apart from the frame: premultiplied colour and coverage over a box of frame
/// pixels (top-left `x0`, `y0`), and which pixels it covers before any blur (they become the
/// figure's in the frame's ownership buffer, as a head drawn straight into the frame did).
pub struct HeadLayer {
    x0: i64,
    y0: i64,
    w: usize,
    h: usize,
    /// r, g, b (premultiplied by coverage), coverage; per pixel.
    px: Vec<f32>,
    drawn: Vec<bool>,
}

impl HeadLayer {
    /// A transparent layer over the box centred at (`cx`, `cy`) with half sizes `rx`, `ry`,
    /// widened by `margin` pixels on every side (room for the blur).
    pub fn new(cx: f64, cy: f64, rx: f64, ry: f64, margin: f64) -> Self {
        let x0 = (cx - rx - margin).floor() as i64 - 1;
        let y0 = (cy - ry - margin).floor() as i64 - 1;
        let w = ((2.0 * (rx + margin)).ceil() as usize + 3).min(4096);
        let h = ((2.0 * (ry + margin)).ceil() as usize + 3).min(4096);
        Self {
            x0,
            y0,
            w,
            h,
            px: vec![0.0; w * h * 4],
            drawn: vec![false; w * h],
        }
    }

    /// Paints `col` over pixel (`i`, `j`) of the layer with opacity `a`.
    fn over(&mut self, i: usize, j: usize, col: [f64; 3], a: f64) {
        let k = j * self.w + i;
        let p = &mut self.px[k * 4..k * 4 + 4];
        let a = a as f32;
        for c in 0..3 {
            p[c] = a * col[c] as f32 + (1.0 - a) * p[c];
        }
        p[3] = a + (1.0 - a) * p[3];
        self.drawn[k] = true;
    }

    /// The layer pixels whose centres fall in frame pixels `x` in [xa, xb), `y` in [ya, yb).
    fn span(
        &self,
        xa: f64,
        xb: f64,
        ya: f64,
        yb: f64,
    ) -> (std::ops::Range<i64>, std::ops::Range<i64>) {
        let (w, h) = (self.w as i64, self.h as i64);
        (
            ((xa.floor() as i64 - self.x0).max(0))..((xb.ceil() as i64 - self.x0).min(w)),
            ((ya.floor() as i64 - self.y0).max(0))..((yb.ceil() as i64 - self.y0).min(h)),
        )
    }

    /// A solid ellipse (hair, the back of a head).
    pub fn ellipse(&mut self, cx: f64, cy: f64, rx: f64, ry: f64, col: [u8; 3]) {
        let (xs, ys) = self.span(cx - rx, cx + rx, cy - ry, cy + ry);
        let col = col.map(|c| c as f64);
        for j in ys {
            for i in xs.clone() {
                let (x, y) = ((i + self.x0) as f64 + 0.5, (j + self.y0) as f64 + 0.5);
                let (dx, dy) = ((x - cx) / rx, (y - cy) / ry);
                if dx * dx + dy * dy <= 1.0 {
                    self.over(i as usize, j as usize, col, 1.0);
                }
            }
        }
    }

    /// The portrait bilinearly scaled to `size` = (width, height) pixels, centred at `c`; a
    /// height under the width is a face nodded up or down, foreshortened. Through an oval
    /// mask when `oval` = (semi-axes as shares of the width and of the height, feathered edge
    /// as a share of the radius) is given.
    pub fn portrait(
        &mut self,
        s: &RgbImage,
        c: (f64, f64),
        size: (f64, f64),
        oval: Option<(f64, f64, f64)>,
    ) {
        let ((cx, cy), (side, tall)) = (c, size);
        let (sw, sh) = (s.width() as f64, s.height() as f64);
        let (x0, y0) = (cx - side / 2.0, cy - tall / 2.0);
        let (xs, ys) = self.span(x0, x0 + side, y0, y0 + tall);
        let (raw, sw_px) = (s.as_raw(), s.width() as usize);
        for j in ys {
            for i in xs.clone() {
                let (x, y) = ((i + self.x0) as f64 + 0.5, (j + self.y0) as f64 + 0.5);
                let alpha = match oval {
                    Some((ax, ay, feather)) => {
                        let r = (((x - cx) / (ax * side)).powi(2)
                            + ((y - cy) / (ay * tall)).powi(2))
                        .sqrt();
                        ((1.0 - r) / feather + 0.5).clamp(0.0, 1.0)
                    }
                    None => 1.0,
                };
                if alpha <= 0.0 {
                    continue;
                }
                let u = ((x - x0) / side * sw - 0.5).clamp(0.0, sw - 1.0);
                let v = ((y - y0) / tall * sh - 0.5).clamp(0.0, sh - 1.0);
                let (ui, vi) = (u.floor() as u32, v.floor() as u32);
                let (u1, v1) = ((ui + 1).min(s.width() - 1), (vi + 1).min(s.height() - 1));
                let (fu, fv) = (u - ui as f64, v - vi as f64);
                let col = [0, 1, 2].map(|ch| {
                    let p = |a: u32, b: u32| raw[(b as usize * sw_px + a as usize) * 3 + ch] as f64;
                    (p(ui, vi) * (1.0 - fu) + p(u1, vi) * fu) * (1.0 - fv)
                        + (p(ui, v1) * (1.0 - fu) + p(u1, v1) * fu) * fv
                });
                self.over(i as usize, j as usize, col, alpha);
            }
        }
    }

    /// Lights the layer with `look`: its light factor across the head, `s` = -1 at
    /// `cx - half` to 1 at `cx + half`.
    pub fn light(&mut self, look: &Look, cx: f64, half: f64) {
        // the factor depends on the column only
        let ks: Vec<f32> = (0..self.w)
            .map(|i| {
                let x = (i as i64 + self.x0) as f64 + 0.5;
                look.light((x - cx) / half.max(1e-9)) as f32
            })
            .collect();
        for row in self.px.chunks_exact_mut(self.w * 4) {
            for (p, &k) in row.chunks_exact_mut(4).zip(&ks) {
                p[..3].iter_mut().for_each(|v| *v *= k);
            }
        }
    }

    /// Blurs colour and coverage along `d` pixels (the head's image motion during the
    /// exposure).
    pub fn blur(&mut self, d: (f64, f64)) {
        self.px = motion_blur(&self.px, self.w, self.h, 4, d);
    }

    /// Composites the layer over the rgb8 frame of width `fw`, height `fh`, and marks the
    /// pixels it drew (before blur) as `own.1`'s.
    pub fn composite(&self, img: &mut [u8], fw: u32, fh: u32, own: (&mut [u16], u16)) {
        let (fw, fh) = (fw as i64, fh as i64);
        for j in 0..self.h {
            let y = j as i64 + self.y0;
            if y < 0 || y >= fh {
                continue;
            }
            for i in 0..self.w {
                let x = i as i64 + self.x0;
                if x < 0 || x >= fw {
                    continue;
                }
                let k = j * self.w + i;
                let p = &self.px[k * 4..k * 4 + 4];
                let a = p[3].clamp(0.0, 1.0);
                if a > 0.0 {
                    let o = ((y * fw + x) * 3) as usize;
                    for c in 0..3 {
                        let under = img[o + c] as f32;
                        img[o + c] = (p[c] + (1.0 - a) * under).round().clamp(0.0, 255.0) as u8;
                    }
                }
                if self.drawn[k] {
                    own.0[(y * fw + x) as usize] = own.1;
                }
            }
        }
    }
}

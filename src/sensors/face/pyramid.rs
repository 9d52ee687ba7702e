//! 8-bit grayscale images and the two pixel operations the detector needs, computed with
//! OpenCV's fixed-point arithmetic so that every pyramid level is bit-identical to
//! OpenCV's: colour to gray (`cvtColor` `COLOR_BGR2GRAY`) and bilinear down-scaling
//! (`resize` `INTER_LINEAR_EXACT`, including its 2x2-average shortcut for an exact halving).

/// A row-major 8-bit grayscale image.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct GrayImage {
    pub width: usize,
    pub height: usize,
    pub data: Vec<u8>,
}

/// Order of the colour channels in a packed 3-channel image.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChannelOrder {
    Rgb,
    Bgr,
}

// OpenCV's 15-bit luma weights for 8-bit images (0.114, 0.587, 0.299; they sum to 2^15).
const B2Y: u32 = 3735;
const G2Y: u32 = 19235;
const R2Y: u32 = 9798;
const GRAY_SHIFT: u32 = 15;

impl GrayImage {
    /// A gray image from its pixels; `None` when `data` is not `width * height` long.
    pub fn new(width: usize, height: usize, data: Vec<u8>) -> Option<Self> {
        (data.len() == width * height).then_some(Self {
            width,
            height,
            data,
        })
    }

    /// Luma of a packed 3-channel image whose rows are `step` bytes apart.
    pub fn from_color(
        width: usize,
        height: usize,
        step: usize,
        data: &[u8],
        order: ChannelOrder,
    ) -> Option<Self> {
        if step < width * 3 || (height > 0 && data.len() < step * (height - 1) + width * 3) {
            return None;
        }
        let (ri, bi) = match order {
            ChannelOrder::Rgb => (0, 2),
            ChannelOrder::Bgr => (2, 0),
        };
        let mut out = Vec::with_capacity(width * height);
        for y in 0..height {
            let row = &data[y * step..y * step + width * 3];
            out.extend(row.chunks_exact(3).map(|p| {
                let v = p[bi] as u32 * B2Y + p[1] as u32 * G2Y + p[ri] as u32 * R2Y;
                ((v + (1 << (GRAY_SHIFT - 1))) >> GRAY_SHIFT) as u8
            }));
        }
        Some(Self {
            width,
            height,
            data: out,
        })
    }

    /// A single-channel image whose rows are `step` bytes apart.
    pub fn from_mono(width: usize, height: usize, step: usize, data: &[u8]) -> Option<Self> {
        if step < width || (height > 0 && data.len() < step * (height - 1) + width) {
            return None;
        }
        let mut out = Vec::with_capacity(width * height);
        for y in 0..height {
            out.extend_from_slice(&data[y * step..y * step + width]);
        }
        Some(Self {
            width,
            height,
            data: out,
        })
    }

    /// Pixel at (x, y).
    pub fn at(&self, x: usize, y: usize) -> u8 {
        self.data[y * self.width + x]
    }

    /// This image resampled to `width` x `height` exactly as OpenCV's `resize` with
    /// `INTER_LINEAR_EXACT` does for 8-bit images (the interpolation `detectMultiScale`
    /// builds its pyramid with): coefficients from `f64` source coordinates rounded to 8
    /// fractional bits, rows and columns past the image edge repeating the edge.
    pub fn resize_linear_exact(&self, width: usize, height: usize) -> GrayImage {
        if width == self.width && height == self.height {
            return self.clone();
        }
        self.resize_crop(width, height, Crop::all(width, height))
    }

    /// The pixels `crop` of this image resampled to `width` x `height`: bit for bit the same
    /// pixels as that part of [`Self::resize_linear_exact`], computed without the rest (the
    /// guided face search scans parts of pyramid levels).
    pub fn resize_crop(&self, width: usize, height: usize, crop: Crop) -> GrayImage {
        let c = crop.clamp(width, height);
        let (cw, ch) = (c.x1 - c.x0, c.y1 - c.y0);
        if width == self.width && height == self.height {
            let mut data = Vec::with_capacity(cw * ch);
            for y in c.y0..c.y1 {
                data.extend_from_slice(&self.data[y * self.width + c.x0..y * self.width + c.x1]);
            }
            return GrayImage {
                width: cw,
                height: ch,
                data,
            };
        }
        if width == 0 || height == 0 || self.width == 0 || self.height == 0 {
            return GrayImage {
                width: cw,
                height: ch,
                data: vec![0; cw * ch],
            };
        }
        if self.width as f64 / width as f64 == 2.0 && self.height as f64 / height as f64 == 2.0 {
            return self.halve(c);
        }
        let xs = exact_axis(self.width, width);
        let ys = exact_axis(self.height, height);
        // Horizontal pass of one source row into 8.8 fixed point, for the crop's columns.
        let hrow = |sy: usize, out: &mut [u32]| {
            let s = &self.data[sy * self.width..(sy + 1) * self.width];
            let last = s[xs.ofs[width - 1]] as u32 * 256;
            for (o, dx) in out.iter_mut().zip(c.x0..c.x1) {
                *o = if dx < xs.min {
                    s[0] as u32 * 256
                } else if dx < xs.max {
                    let (i, (c0, c1)) = (xs.ofs[dx], xs.coef[dx]);
                    s[i] as u32 * c0 + s[i + 1] as u32 * c1
                } else {
                    last
                };
            }
        };
        let mut data = vec![0u8; cw * ch];
        let mut r0 = vec![0u32; cw];
        let mut r1 = vec![0u32; cw];
        let mut rows = (usize::MAX, usize::MAX);
        for dy in c.y0..c.y1 {
            let (s0, s1, (b0, b1)) = if dy < ys.min {
                (0, 0, (256, 0))
            } else if dy < ys.max {
                (ys.ofs[dy], ys.ofs[dy] + 1, ys.coef[dy])
            } else {
                (self.height - 1, self.height - 1, (256, 0))
            };
            if rows.0 != s0 {
                if rows.1 == s0 {
                    std::mem::swap(&mut r0, &mut r1);
                    rows.1 = usize::MAX;
                } else {
                    hrow(s0, &mut r0);
                }
                rows.0 = s0;
            }
            if rows.1 != s1 {
                if s1 == s0 {
                    r1.copy_from_slice(&r0);
                } else {
                    hrow(s1, &mut r1);
                }
                rows.1 = s1;
            }
            let y = dy - c.y0;
            for (d, (&a, &b)) in data[y * cw..(y + 1) * cw]
                .iter_mut()
                .zip(r0.iter().zip(&r1))
            {
                *d = ((a * b0 + b * b1 + (1 << 15)) >> 16).min(255) as u8;
            }
        }
        GrayImage {
            width: cw,
            height: ch,
            data,
        }
    }

    /// The exact-halving shortcut (OpenCV switches to area averaging of 2x2 blocks), for the
    /// destination pixels `c`.
    fn halve(&self, c: Crop) -> GrayImage {
        let mut data = Vec::with_capacity((c.x1 - c.x0) * (c.y1 - c.y0));
        for y in c.y0..c.y1 {
            let a = &self.data[2 * y * self.width..];
            let b = &self.data[(2 * y + 1) * self.width..];
            data.extend((c.x0..c.x1).map(|x| {
                let s =
                    a[2 * x] as u32 + a[2 * x + 1] as u32 + b[2 * x] as u32 + b[2 * x + 1] as u32;
                ((s + 2) >> 2) as u8
            }));
        }
        GrayImage {
            width: c.x1 - c.x0,
            height: c.y1 - c.y0,
            data,
        }
    }
}

/// A rectangle of destination pixels, `[x0, x1) x [y0, y1)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Crop {
    pub x0: usize,
    pub y0: usize,
    pub x1: usize,
    pub y1: usize,
}

impl Crop {
    /// The whole of a `width` x `height` image.
    pub fn all(width: usize, height: usize) -> Self {
        Self {
            x0: 0,
            y0: 0,
            x1: width,
            y1: height,
        }
    }

    fn clamp(self, width: usize, height: usize) -> Self {
        let (x1, y1) = (self.x1.min(width), self.y1.min(height));
        Self {
            x0: self.x0.min(x1),
            y0: self.y0.min(y1),
            x1,
            y1,
        }
    }
}

/// One axis of `INTER_LINEAR_EXACT`: per destination pixel the first source pixel and the
/// two 8-bit weights; pixels before `min` repeat the first source pixel, from `max` on the last.
struct ExactAxis {
    ofs: Vec<usize>,
    coef: Vec<(u32, u32)>,
    min: usize,
    max: usize,
}

fn exact_axis(src: usize, dst: usize) -> ExactAxis {
    let scale = 1.0 / (dst as f64 / src as f64);
    let mut a = ExactAxis {
        ofs: Vec::with_capacity(dst),
        coef: Vec::with_capacity(dst),
        min: 0,
        max: dst,
    };
    for d in 0..dst {
        let f = scale * (d as f64 + 0.5) - 0.5;
        let i = f.floor();
        if i >= 0.0 && src > 1 {
            let i = i as usize;
            if i < src - 1 {
                let c1 = ((f - i as f64) * 256.0).round_ties_even() as u32;
                a.ofs.push(i);
                a.coef.push((256 - c1, c1));
            } else {
                a.ofs.push(src - 1);
                a.coef.push((256, 0));
                a.max = a.max.min(d);
            }
        } else {
            a.ofs.push(0);
            a.coef.push((256, 0));
            a.min = a.min.max(d + 1);
        }
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gray_uses_opencv_fixed_point_weights() {
        // (B, G, R) = (2, 64, 96) is exactly 66.5 with real weights; OpenCV's 15-bit
        // weights give 66.50009 and round up.
        let g = GrayImage::from_color(1, 1, 3, &[96, 64, 2], ChannelOrder::Rgb).unwrap();
        assert_eq!(g.data, vec![67]);
        let g =
            GrayImage::from_color(2, 1, 6, &[2, 64, 96, 255, 255, 255], ChannelOrder::Bgr).unwrap();
        assert_eq!(g.data, vec![67, 255]);
        assert!(GrayImage::from_color(2, 2, 6, &[0; 11], ChannelOrder::Rgb).is_none());
    }

    #[test]
    fn resize_matches_hand_computed_bilinear() {
        // An exact halving of both axes averages 2x2 blocks: 4x2 -> 2x1.
        let img = GrayImage::new(4, 2, vec![0, 100, 200, 255, 0, 100, 200, 255]).unwrap();
        assert_eq!(img.resize_linear_exact(2, 1).data, vec![50, 228]); // (200+2)/4, (910+2)/4
                                                                       // 3x1 -> 2x1: source x = 0.25 and 1.75, weights (192, 64) and (64, 192) of 256:
                                                                       // 0*192 + 100*64 = 6400 = 25.0 in 8.8 fixed point; 100*64 + 200*192 = 44800 = 175.0.
        let img = GrayImage::new(3, 1, vec![0, 100, 200]).unwrap();
        assert_eq!(img.resize_linear_exact(2, 1).data, vec![25, 175]);
        // 1x3 -> 1x2 vertically: same weights on rows.
        let col = GrayImage::new(1, 3, vec![0, 100, 200]).unwrap();
        assert_eq!(col.resize_linear_exact(1, 2).data, vec![25, 175]);
        // 5 -> 2 (x = 0.75, 3.25): 10 * 0.75 = 7.5 and 30 * 0.75 + 40 * 0.25 = 32.5, halves
        // rounded up by the final (v + 2^15) >> 16.
        let img = GrayImage::new(5, 1, vec![0, 10, 20, 30, 40]).unwrap();
        assert_eq!(img.resize_linear_exact(2, 1).data, vec![8, 33]);
        assert_eq!(img.resize_linear_exact(5, 1), img);
    }

    #[test]
    fn crops_are_the_pixels_of_the_whole_resize() {
        let data = (0..97 * 61).map(|i| ((i * 37 + i / 97 * 11) % 256) as u8).collect();
        let img = GrayImage::new(97, 61, data).unwrap();
        for (w, h) in [(80, 50), (48, 30), (97, 61), (33, 21), (120, 70)] {
            let whole = img.resize_linear_exact(w, h);
            for crop in [
                Crop::all(w, h),
                Crop { x0: 3, y0: 5, x1: 20, y1: 17 },
                Crop { x0: 0, y0: 0, x1: 1, y1: h },
                Crop { x0: w - 7, y0: h - 2, x1: w + 9, y1: h + 1 },
            ] {
                let part = img.resize_crop(w, h, crop);
                let c = crop.clamp(w, h);
                assert_eq!((part.width, part.height), (c.x1 - c.x0, c.y1 - c.y0));
                for y in c.y0..c.y1 {
                    for x in c.x0..c.x1 {
                        assert_eq!(part.at(x - c.x0, y - c.y0), whole.at(x, y), "{w}x{h} {crop:?}");
                    }
                }
            }
        }
        // the exact-halving shortcut too
        let even = GrayImage::new(96, 60, img.data[..96 * 60].to_vec()).unwrap();
        let half = even.resize_crop(48, 30, Crop { x0: 10, y0: 4, x1: 30, y1: 20 });
        let whole = even.resize_linear_exact(48, 30);
        for y in 4..20 {
            for x in 10..30 {
                assert_eq!(half.at(x - 10, y - 4), whole.at(x, y));
            }
        }
    }
}

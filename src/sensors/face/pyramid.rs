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

/// OpenCV's fixed-point luma of an 8-bit RGB pixel.
#[inline(always)]
pub(crate) fn luma(r: u32, g: u32, b: u32) -> u8 {
    ((b * B2Y + g * G2Y + r * R2Y + (1 << (GRAY_SHIFT - 1))) >> GRAY_SHIFT) as u8
}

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
            out.extend(
                row.chunks_exact(3)
                    .map(|p| luma(p[ri] as u32, p[1] as u32, p[bi] as u32)),
            );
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
        // Both passes are exact integer arithmetic (8.8 fixed point each way, one rounding
        // at the end), so the vertical pass can come first: it runs along contiguous source
        // rows (vectorised), and the gathering horizontal pass then runs once per
        // destination pixel.
        let xs = axis(self.width, width, c.x0, c.x1);
        let ys = axis(self.height, height, c.y0, c.y1);
        // source columns the crop reads: `sx0..=sx1`, plus one zero for the weight-0 reads
        // past the last column
        let sx0 = xs.first().map_or(0, |t| t.ofs as usize);
        let sx1 = xs
            .last()
            .map_or(0, |t| (t.ofs as usize + 1).min(self.width - 1));
        let mut vert = vec![0u16; sx1 + 2 - sx0];
        let mut data = vec![0u8; cw * ch];
        for (y, ty) in ys.iter().enumerate() {
            let s0 = ty.ofs as usize * self.width;
            let r0 = &self.data[s0 + sx0..=s0 + sx1];
            let v = &mut vert[..=sx1 - sx0];
            if ty.c1 == 0 {
                for (v, &a) in v.iter_mut().zip(r0) {
                    *v = a as u16 * 256;
                }
            } else {
                let s1 = s0 + self.width;
                let r1 = &self.data[s1 + sx0..=s1 + sx1];
                let (b0, b1) = (ty.c0, ty.c1);
                for ((v, &a), &b) in v.iter_mut().zip(r0).zip(r1) {
                    *v = a as u16 * b0 + b as u16 * b1;
                }
            }
            let out = &mut data[y * cw..(y + 1) * cw];
            for (d, t) in out.iter_mut().zip(&xs) {
                let i = t.ofs as usize - sx0;
                let (a, b) = (vert[i] as u32, vert[i + 1] as u32);
                *d = ((a * t.c0 as u32 + b * t.c1 as u32 + (1 << 15)) >> 16) as u8;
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

/// One destination pixel of an `INTER_LINEAR_EXACT` axis: the first source pixel and the two
/// 8-bit weights (summing to 256) of it and the next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Tap {
    ofs: u32,
    c0: u16,
    c1: u16,
}

/// The taps of destination pixels `d0..d1` of an axis of `src` pixels scaled to `dst`
/// (OpenCV's coefficients: `f64` source coordinates rounded to 8 fractional bits). Pixels
/// left of the first source pixel's centre repeat it, and so do those right of the last
/// one's, as weight (256, 0) taps; the second tap of an edge pixel may lie past the source.
fn axis(src: usize, dst: usize, d0: usize, d1: usize) -> Vec<Tap> {
    let scale = 1.0 / (dst as f64 / src as f64);
    let edge = |ofs: usize| Tap {
        ofs: ofs as u32,
        c0: 256,
        c1: 0,
    };
    (d0..d1)
        .map(|d| {
            let f = scale * (d as f64 + 0.5) - 0.5;
            let i = f.floor();
            if i < 0.0 || src <= 1 {
                edge(0)
            } else if (i as usize) < src - 1 {
                let c1 = ((f - i) * 256.0).round_ties_even() as u16;
                Tap {
                    ofs: i as u32,
                    c0: 256 - c1,
                    c1,
                }
            } else {
                edge(src - 1)
            }
        })
        .collect()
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

    /// `INTER_LINEAR_EXACT` written out per destination pixel, horizontal pass first as
    /// OpenCV computes it: the weights of source coordinate `f`, edges clamped.
    fn reference(img: &GrayImage, w: usize, h: usize) -> GrayImage {
        let taps = |src: usize, dst: usize, d: usize| -> (usize, usize, u32, u32) {
            let f = src as f64 / dst as f64 * (d as f64 + 0.5) - 0.5;
            let i = f.floor();
            if i < 0.0 || src == 1 {
                (0, 0, 256, 0)
            } else if i as usize >= src - 1 {
                (src - 1, src - 1, 256, 0)
            } else {
                let c1 = ((f - i) * 256.0).round_ties_even() as u32;
                (i as usize, i as usize + 1, 256 - c1, c1)
            }
        };
        let mut data = Vec::with_capacity(w * h);
        for dy in 0..h {
            let (y0, y1, b0, b1) = taps(img.height, h, dy);
            for dx in 0..w {
                let (x0, x1, c0, c1) = taps(img.width, w, dx);
                let row = |y: usize| img.at(x0, y) as u32 * c0 + img.at(x1, y) as u32 * c1;
                data.push(((row(y0) * b0 + row(y1) * b1 + (1 << 15)) >> 16) as u8);
            }
        }
        GrayImage::new(w, h, data).unwrap()
    }

    #[test]
    fn resize_is_the_horizontal_first_fixed_point_bilinear() {
        let mut s = 99u32;
        let data = (0..211 * 157)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                s as u8
            })
            .collect();
        let img = GrayImage::new(211, 157, data).unwrap();
        // the detector's pyramid (1.1^k), odd factors, up-scaling and one-pixel sides
        let mut sizes: Vec<(usize, usize)> = (1..30)
            .map(|k| {
                let f = 1.1f64.powi(k);
                ((211.0 / f).round() as usize, (157.0 / f).round() as usize)
            })
            .collect();
        sizes.extend([
            (1, 1),
            (1, 40),
            (60, 1),
            (300, 200),
            (212, 157),
            (105, 79),
            (2, 3),
        ]);
        for (w, h) in sizes {
            assert_eq!(
                img.resize_linear_exact(w, h),
                reference(&img, w, h),
                "{w}x{h}"
            );
        }
        let thin = GrayImage::new(1, 5, vec![0, 50, 100, 150, 255]).unwrap();
        assert_eq!(thin.resize_linear_exact(3, 2), reference(&thin, 3, 2));
    }

    #[test]
    fn crops_are_the_pixels_of_the_whole_resize() {
        let data = (0..97 * 61)
            .map(|i| ((i * 37 + i / 97 * 11) % 256) as u8)
            .collect();
        let img = GrayImage::new(97, 61, data).unwrap();
        for (w, h) in [(80, 50), (48, 30), (97, 61), (33, 21), (120, 70)] {
            let whole = img.resize_linear_exact(w, h);
            for crop in [
                Crop::all(w, h),
                Crop {
                    x0: 3,
                    y0: 5,
                    x1: 20,
                    y1: 17,
                },
                Crop {
                    x0: 0,
                    y0: 0,
                    x1: 1,
                    y1: h,
                },
                Crop {
                    x0: w - 7,
                    y0: h - 2,
                    x1: w + 9,
                    y1: h + 1,
                },
            ] {
                let part = img.resize_crop(w, h, crop);
                let c = crop.clamp(w, h);
                assert_eq!((part.width, part.height), (c.x1 - c.x0, c.y1 - c.y0));
                for y in c.y0..c.y1 {
                    for x in c.x0..c.x1 {
                        assert_eq!(
                            part.at(x - c.x0, y - c.y0),
                            whole.at(x, y),
                            "{w}x{h} {crop:?}"
                        );
                    }
                }
            }
        }
        // the exact-halving shortcut too
        let even = GrayImage::new(96, 60, img.data[..96 * 60].to_vec()).unwrap();
        let half = even.resize_crop(
            48,
            30,
            Crop {
                x0: 10,
                y0: 4,
                x1: 30,
                y1: 20,
            },
        );
        let whole = even.resize_linear_exact(48, 30);
        for y in 4..20 {
            for x in 10..30 {
                assert_eq!(half.at(x - 10, y - 4), whole.at(x, y));
            }
        }
    }
}

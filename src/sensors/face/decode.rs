//! Image files and compressed camera frames decoded to exactly the pixels OpenCV's `imread`
//! gives, so that the detector's boxes on a researcher's JPEG photos are OpenCV's boxes.
//!
//! JPEG goes through libjpeg-turbo's decoder (the `mozjpeg` build of it, with its SIMD code
//! when `nasm` was installed at build time, else its C code; the two are bit-exact, and its
//! integer IDCT and "fancy" chroma upsampling are OpenCV's defaults); decoders differ by ±1
//! on some pixels otherwise, which moves boxes. Camera frames go straight to gray
//! ([`decode_jpeg_gray`]), tested against OpenCV's own decoding of OpenCV-written files.
//! PNG and the other formats go through the `image` crate (lossless, so identical). The
//! EXIF orientation is applied as `imread` does unless asked not to.

use std::io::Cursor;

use image::{DynamicImage, ImageDecoder as _, ImageFormat, ImageReader};

use super::pyramid::{ChannelOrder, GrayImage};

/// Why an image could not be decoded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DecodeError {
    #[error("not a readable image: {0}")]
    Format(String),
    #[error("JPEG: {0}")]
    Jpeg(String),
    #[error(
        "{width}×{height} pixels is over the limit of {} pixels ({} a side); a damaged header?",
        MAX_PIXELS,
        MAX_SIDE
    )]
    TooLarge { width: u64, height: u64 },
}

/// Largest image decoded: 200 megapixels (600 MB of RGB), no side over 65535 (JPEG's own
/// bound). A header claiming more is refused before any pixel buffer is allocated.
pub const MAX_PIXELS: u64 = 200_000_000;
pub const MAX_SIDE: u64 = 65_535;

fn check_size(width: u64, height: u64) -> Result<(), DecodeError> {
    if width > MAX_SIDE || height > MAX_SIDE || width * height > MAX_PIXELS {
        return Err(DecodeError::TooLarge { width, height });
    }
    Ok(())
}

/// The colour pixels of an encoded image (any format the `image` crate knows), upright by
/// its EXIF orientation when `upright`.
pub fn decode_image(bytes: &[u8], upright: bool) -> Result<DynamicImage, DecodeError> {
    let fmt = |e: image::ImageError| DecodeError::Format(e.to_string());
    let reader = ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| DecodeError::Format(e.to_string()))?;
    let is_jpeg = reader.format() == Some(ImageFormat::Jpeg);
    let mut decoder = reader.into_decoder().map_err(fmt)?;
    let (w, h) = decoder.dimensions();
    check_size(w as u64, h as u64)?;
    let orientation = decoder
        .orientation()
        .unwrap_or(image::metadata::Orientation::NoTransforms);
    let mut img = if is_jpeg {
        drop(decoder);
        decode_jpeg(bytes)?
    } else {
        DynamicImage::from_decoder(decoder).map_err(fmt)?
    };
    if upright {
        img.apply_orientation(orientation);
    }
    Ok(img)
}

/// A JPEG's pixels as libjpeg-turbo decodes them: gray for a one-component file, RGB
/// otherwise (CMYK and YCCK converted by libjpeg).
pub fn decode_jpeg(bytes: &[u8]) -> Result<DynamicImage, DecodeError> {
    // libjpeg reports fatal errors by unwinding out of the decoder
    let run = std::panic::catch_unwind(|| -> std::io::Result<DynamicImage> {
        let d = mozjpeg::Decompress::new_mem(bytes)?;
        let gray = d.color_space() == mozjpeg::ColorSpace::JCS_GRAYSCALE;
        let (w, h) = (d.width() as u32, d.height() as u32);
        check_size(w as u64, h as u64).map_err(std::io::Error::other)?;
        if gray {
            let mut s = d.grayscale()?;
            let px: Vec<u8> = s.read_scanlines()?;
            s.finish()?;
            Ok(DynamicImage::ImageLuma8(
                image::GrayImage::from_raw(w, h, px).ok_or_else(short)?,
            ))
        } else {
            let mut s = d.rgb()?;
            let px: Vec<[u8; 3]> = s.read_scanlines()?;
            s.finish()?;
            let flat: Vec<u8> = px.into_iter().flatten().collect();
            Ok(DynamicImage::ImageRgb8(
                image::RgbImage::from_raw(w, h, flat).ok_or_else(short)?,
            ))
        }
    });
    match run {
        Ok(Ok(img)) => Ok(img),
        Ok(Err(e)) => Err(DecodeError::Jpeg(e.to_string())),
        Err(payload) => Err(libjpeg_panic(payload)),
    }
}

/// A JPEG's gray pixels: what [`decode_jpeg`] then OpenCV's `COLOR_RGB2GRAY` give, bit for
/// bit, without the RGB image. A colour (YCbCr) file is decoded to libjpeg's upsampled
/// YCbCr rows (its colour conversion is then a copy) and each row goes to gray through
/// libjpeg's own YCbCr-to-RGB integer tables and clamping, then OpenCV's luma weights
/// ([`ycc_to_gray`]); a gray file is its luma; CMYK, YCCK and RGB files take the RGB path.
pub fn decode_jpeg_gray(bytes: &[u8]) -> Result<GrayImage, DecodeError> {
    let run = std::panic::catch_unwind(|| -> std::io::Result<Option<GrayImage>> {
        let d = mozjpeg::Decompress::new_mem(bytes)?;
        let space = d.color_space();
        let (w, h) = (d.width(), d.height());
        check_size(w as u64, h as u64).map_err(std::io::Error::other)?;
        if space == mozjpeg::ColorSpace::JCS_GRAYSCALE {
            let mut s = d.grayscale()?;
            let px: Vec<u8> = s.read_scanlines()?;
            s.finish()?;
            return Ok(Some(GrayImage::new(w, h, px).ok_or_else(short)?));
        }
        if space != mozjpeg::ColorSpace::JCS_YCbCr {
            return Ok(None);
        }
        let mut s = d.to_colorspace(mozjpeg::ColorSpace::JCS_YCbCr)?;
        let mut row = vec![0u8; w * 3];
        let mut gray = vec![0u8; w * h];
        for out in gray.chunks_exact_mut(w.max(1)) {
            s.read_scanlines_into(&mut row[..])?;
            ycc_row_to_gray(&row, out);
        }
        s.finish()?;
        Ok(Some(GrayImage::new(w, h, gray).ok_or_else(short)?))
    });
    match run {
        Ok(Ok(Some(g))) => Ok(g),
        Ok(Ok(None)) => {
            let img = decode_jpeg(bytes)?.to_rgb8();
            let (w, h) = (img.width() as usize, img.height() as usize);
            Ok(
                GrayImage::from_color(w, h, w * 3, img.as_raw(), ChannelOrder::Rgb)
                    .expect("rgb8 buffer fills the image"),
            )
        }
        Ok(Err(e)) => Err(DecodeError::Jpeg(e.to_string())),
        Err(payload) => Err(libjpeg_panic(payload)),
    }
}

/// libjpeg's YCbCr-to-RGB tables (`jdcolor.c`, `build_ycc_rgb_table`: 16 fractional bits,
/// `FIX(x) = x * 65536 + 0.5` truncated).
struct YccTables {
    cr_r: [i32; 256],
    cb_b: [i32; 256],
    cr_g: [i32; 256],
    cb_g: [i32; 256],
}

impl YccTables {
    fn new() -> Self {
        const SCALEBITS: u32 = 16;
        const ONE_HALF: i64 = 1 << (SCALEBITS - 1);
        let mut t = Self {
            cr_r: [0; 256],
            cb_b: [0; 256],
            cr_g: [0; 256],
            cb_g: [0; 256],
        };
        for i in 0..256usize {
            let x = i as i64 - 128;
            t.cr_r[i] = ((FIX_1_402 as i64 * x + ONE_HALF) >> SCALEBITS) as i32;
            t.cb_b[i] = ((FIX_1_772 as i64 * x + ONE_HALF) >> SCALEBITS) as i32;
            t.cr_g[i] = (-(FIX_0_714 as i64) * x) as i32;
            t.cb_g[i] = (-(FIX_0_344 as i64) * x + ONE_HALF) as i32;
        }
        t
    }

    /// [`ycc_to_gray`] with these tables.
    #[inline(always)]
    fn gray(&self, y: u8, cb: u8, cr: u8) -> u8 {
        let (y, cb, cr) = (y as i32, cb as usize, cr as usize);
        // libjpeg's range limit is a clamp to 0..=255 for these sums
        let lim = |v: i32| v.clamp(0, 255) as u32;
        let r = lim(y + self.cr_r[cr]);
        let g = lim(y + ((self.cb_g[cb] + self.cr_g[cr]) >> 16));
        let b = lim(y + self.cb_b[cb]);
        super::pyramid::luma(r, g, b)
    }
}

/// libjpeg's YCbCr-to-RGB multipliers, `FIX(x) = x * 65536 + 0.5` truncated (`jdcolor.c`)
/// for x = 1.402, 1.772, 0.71414 and 0.34414: the tables' entries are these times `x - 128`.
const FIX_1_402: i32 = 91_881;
const FIX_1_772: i32 = 116_130;
const FIX_0_714: i32 = 46_802;
const FIX_0_344: i32 = 22_554;

/// One row of interleaved YCbCr to gray: [`ycc_to_gray`] pixel by pixel, with the tables'
/// entries computed instead of looked up, so that the loop vectorises (the same integers:
/// a test compares every pixel value with the tables).
fn ycc_row_to_gray(ycc: &[u8], out: &mut [u8]) {
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx2")]
        unsafe fn avx2(ycc: &[u8], out: &mut [u8]) {
            ycc_row_plain(ycc, out)
        }
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports the features `avx2` is compiled for.
            return unsafe { avx2(ycc, out) };
        }
    }
    ycc_row_plain(ycc, out)
}

#[inline(always)]
fn ycc_row_plain(ycc: &[u8], out: &mut [u8]) {
    const HALF: i32 = 1 << 15;
    for (o, p) in out.iter_mut().zip(ycc.chunks_exact(3)) {
        let (y, cb, cr) = (p[0] as i32, p[1] as i32 - 128, p[2] as i32 - 128);
        let lim = |v: i32| v.clamp(0, 255) as u32;
        let r = lim(y + ((FIX_1_402 * cr + HALF) >> 16));
        let g = lim(y + ((-FIX_0_344 * cb + HALF - FIX_0_714 * cr) >> 16));
        let b = lim(y + ((FIX_1_772 * cb + HALF) >> 16));
        *o = super::pyramid::luma(r, g, b);
    }
}

/// The gray level OpenCV's `COLOR_RGB2GRAY` gives for the RGB pixel libjpeg's
/// `ycc_rgb_convert` makes of (`y`, `cb`, `cr`).
pub fn ycc_to_gray(y: u8, cb: u8, cr: u8) -> u8 {
    YccTables::new().gray(y, cb, cr)
}

fn short() -> std::io::Error {
    std::io::Error::new(
        std::io::ErrorKind::UnexpectedEof,
        "fewer scanlines than the header says",
    )
}

/// The error of a libjpeg failure, which mozjpeg raises as a panic: its message.
fn libjpeg_panic(payload: Box<dyn std::any::Any + Send>) -> DecodeError {
    DecodeError::Jpeg(crate::libjpeg::panic_message(payload))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn computed_ycc_rows_are_the_tables_pixels() {
        let t = YccTables::new();
        let fix = |x: f64| (x * 65536.0 + 0.5) as i32;
        assert_eq!(
            [FIX_1_402, FIX_1_772, FIX_0_714, FIX_0_344],
            [fix(1.402), fix(1.772), fix(0.71414), fix(0.34414)]
        );
        // every (y, cb, cr), a row per (y, cb)
        let mut row = vec![0u8; 256 * 3];
        let mut out = vec![0u8; 256];
        for y in 0..=255u8 {
            for cb in 0..=255u8 {
                for (cr, p) in row.chunks_exact_mut(3).enumerate() {
                    p.copy_from_slice(&[y, cb, cr as u8]);
                }
                ycc_row_to_gray(&row, &mut out);
                for cr in 0..=255u8 {
                    assert_eq!(out[cr as usize], t.gray(y, cb, cr), "{y} {cb} {cr}");
                }
            }
        }
    }

    fn test_jpeg() -> Vec<u8> {
        let face = image::load_from_memory(include_bytes!("testdata/astronaut_face_96.png"))
            .unwrap()
            .to_rgb8();
        let mut out = Vec::new();
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut out, 80)
            .encode_image(&face)
            .unwrap();
        out
    }

    /// A colourful `w` x `h` picture: gradients, saturated patches (libjpeg's clamping) and
    /// noise, JPEG-encoded by libjpeg with chroma blocks of `cb` and `cr` pixels.
    fn ycc_jpeg(w: usize, h: usize, cb: (u8, u8), cr: (u8, u8), quality: f32) -> Vec<u8> {
        let mut s = 7u32;
        let mut px = Vec::with_capacity(w * h * 3);
        for y in 0..h {
            for x in 0..w {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                let n = (s % 48) as usize;
                let patch = (x / 9 + y / 7) % 4;
                let rgb = match patch {
                    0 => [255, (x * 5 % 256) as u8, 0],
                    1 => [0, 0, 255 - (y * 3 % 200) as u8],
                    _ => [
                        ((x * 255 / w + n) % 256) as u8,
                        ((y * 255 / h + 2 * n) % 256) as u8,
                        ((x + y + 3 * n) % 256) as u8,
                    ],
                };
                px.extend(rgb);
            }
        }
        let mut c = mozjpeg::Compress::new(mozjpeg::ColorSpace::JCS_RGB);
        c.set_size(w, h);
        c.set_quality(quality);
        c.set_chroma_sampling_pixel_sizes(cb, cr);
        let mut c = c.start_compress(Vec::new()).unwrap();
        c.write_scanlines(&px).unwrap();
        c.finish().unwrap()
    }

    /// The gray image of the RGB decoding, with OpenCV's weights (what `imread` then
    /// `cvtColor` give).
    fn gray_via_rgb(bytes: &[u8]) -> GrayImage {
        let rgb = decode_jpeg(bytes).unwrap().to_rgb8();
        let (w, h) = (rgb.width() as usize, rgb.height() as usize);
        GrayImage::from_color(w, h, w * 3, rgb.as_raw(), ChannelOrder::Rgb).unwrap()
    }

    #[test]
    fn gray_from_ycbcr_rows_is_gray_of_the_rgb_decoding() {
        let mut differ = 0usize;
        for (w, h) in [(97, 61), (64, 48), (1, 1), (33, 130)] {
            for (cb, cr) in [
                ((1, 1), (1, 1)),
                ((2, 2), (2, 2)),
                ((2, 1), (2, 1)),
                ((1, 2), (1, 2)),
            ] {
                for q in [30.0, 85.0, 100.0] {
                    let jpg = ycc_jpeg(w, h, cb, cr, q);
                    let want = gray_via_rgb(&jpg);
                    let got = decode_jpeg_gray(&jpg).unwrap();
                    assert_eq!(got, want, "{w}x{h} chroma {cb:?} quality {q}");
                    // the gray is not the luma plane: the clamped RGB moves it
                    let mut y = mozjpeg::Decompress::new_mem(&jpg)
                        .unwrap()
                        .to_colorspace(mozjpeg::ColorSpace::JCS_YCbCr)
                        .unwrap();
                    let ycc: Vec<u8> = y.read_scanlines().unwrap();
                    differ += ycc
                        .chunks_exact(3)
                        .zip(&got.data)
                        .filter(|(p, &g)| p[0] != g)
                        .count();
                }
            }
        }
        assert!(
            differ > 1000,
            "{differ} pixels whose gray is not their luma"
        );
        // a gray JPEG is its luma
        let g = gray_via_rgb(&test_jpeg());
        let mut c = mozjpeg::Compress::new(mozjpeg::ColorSpace::JCS_GRAYSCALE);
        c.set_size(g.width, g.height);
        let mut c = c.start_compress(Vec::new()).unwrap();
        c.write_scanlines(&g.data).unwrap();
        let jpg = c.finish().unwrap();
        assert_eq!(
            decode_jpeg_gray(&jpg).unwrap().data,
            decode_jpeg(&jpg).unwrap().to_luma8().into_raw()
        );
        assert!(decode_jpeg_gray(&jpg[..40]).is_err());
        assert!(decode_jpeg_gray(b"not a jpeg").is_err());
    }

    /// JPEGs written by OpenCV 4.14 (`cv2.imencode`, quality 85, chroma 4:2:0, 4:4:4 and
    /// 4:2:2) of the astronaut crop with saturated patches, and OpenCV's gray of each
    /// (`cv2.imdecode` in colour, its libjpeg-turbo 3.1 with SIMD, then `COLOR_BGR2GRAY`).
    #[test]
    fn jpeg_gray_is_opencv_imdecode_then_cvtcolor() {
        let cases: [(&[u8], &[u8]); 3] = [
            (
                include_bytes!("testdata/astronaut_420.jpg"),
                include_bytes!("testdata/astronaut_420_opencv_gray.png"),
            ),
            (
                include_bytes!("testdata/astronaut_444.jpg"),
                include_bytes!("testdata/astronaut_444_opencv_gray.png"),
            ),
            (
                include_bytes!("testdata/astronaut_422.jpg"),
                include_bytes!("testdata/astronaut_422_opencv_gray.png"),
            ),
        ];
        for (jpg, png) in cases {
            let want = image::load_from_memory(png).unwrap().to_luma8();
            let got = decode_jpeg_gray(jpg).unwrap();
            assert_eq!((got.width, got.height), (131, 97));
            assert!(
                got.data == want.as_raw().as_slice(),
                "pixels differ from OpenCV's"
            );
            assert_eq!(gray_via_rgb(jpg), got);
        }
    }

    #[test]
    fn a_header_claiming_a_huge_image_is_refused_before_allocating() {
        let mut png = include_bytes!("testdata/astronaut_face_96.png").to_vec();
        // IHDR: width and height, then its CRC over type and data
        png[16..20].copy_from_slice(&100_000u32.to_be_bytes());
        png[20..24].copy_from_slice(&100_000u32.to_be_bytes());
        let crc = crc32fast::hash(&png[12..29]);
        png[29..33].copy_from_slice(&crc.to_be_bytes());
        let e = decode_image(&png, true).unwrap_err();
        assert_eq!(
            e,
            DecodeError::TooLarge {
                width: 100_000,
                height: 100_000
            }
        );
        // a JPEG's 16-bit sides stay under the side limit; the pixel count is what bounds it
        assert!(check_size(65_535, 65_535).is_err());
        assert!(check_size(8_192, 6_144).is_ok());
    }

    #[test]
    fn jpeg_pixels_are_close_to_another_decoder_and_errors_are_values() {
        let bytes = test_jpeg();
        let ours = decode_image(&bytes, true).unwrap().to_rgb8();
        let other = image::load_from_memory(&bytes).unwrap().to_rgb8();
        assert_eq!(ours.dimensions(), other.dimensions());
        // decoders may differ by one level in places, never more
        let worst = ours
            .as_raw()
            .iter()
            .zip(other.as_raw())
            .map(|(&a, &b)| (a as i32 - b as i32).abs())
            .max()
            .unwrap();
        assert!(worst <= 2, "worst difference {worst}");
        // a cut file is decoded as far as it goes or refused, never a panic
        let _ = decode_image(&bytes[..bytes.len() / 3], true);
        assert!(decode_image(b"\xFF\xD8\xFF\xE0garbage", true).is_err());
        assert!(decode_image(b"not an image", true).is_err());
    }
}

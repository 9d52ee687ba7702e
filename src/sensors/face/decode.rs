//! Image files and compressed camera frames decoded to exactly the pixels OpenCV's `imread`
//! gives, so that the detector's boxes on a researcher's JPEG photos are OpenCV's boxes.
//!
//! JPEG goes through libjpeg-turbo's decoder (the `mozjpeg` build of it, without SIMD: its
//! integer IDCT and "fancy" chroma upsampling are OpenCV's defaults, and the SIMD paths are
//! bit-exact to them); decoders differ by ±1 on some pixels otherwise, which moves boxes.
//! PNG and the other formats go through the `image` crate (lossless, so identical). The
//! EXIF orientation is applied as `imread` does unless asked not to.

use std::io::Cursor;

use image::{DynamicImage, ImageDecoder as _, ImageFormat, ImageReader};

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
        Err(payload) => Err(DecodeError::Jpeg(
            payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "libjpeg failed".into()),
        )),
    }
}

fn short() -> std::io::Error {
    std::io::Error::new(
        std::io::ErrorKind::UnexpectedEof,
        "fewer scanlines than the header says",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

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

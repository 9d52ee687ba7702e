//! JPEG encoding of the simulated camera's frames with libjpeg-turbo's compressor (the
//! `mozjpeg` build of it, with its SIMD code when `nasm` was installed at build time).
//!
//! The settings are those of the encoder the simulator used before (the `image` crate's):
//! baseline sequential JPEG, JFIF header, YCbCr with no chroma subsampling (4:4:4: every
//! component sampled 1 × 1), the IJG quantisation tables scaled by the libjpeg quality
//! formula, the standard Huffman tables of the JPEG specification (Annex K, no optimised
//! tables), no restart markers. libjpeg-turbo's "fastest" profile is its own libjpeg 6b
//! behaviour (no trellis quantisation, no progressive scans: the mozjpeg extras are off);
//! its forward DCT is the accurate integer one (`JDCT_ISLOW`).

/// Why a frame could not be encoded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum JpegError {
    #[error("{width}×{height} frame: JPEG needs sides of 1 to 65535 pixels")]
    Size { width: u32, height: u32 },
    #[error("{got} bytes of rgb8 for a {width}×{height} frame ({} expected)", *width as u64 * *height as u64 * 3)]
    Buffer { width: u32, height: u32, got: usize },
    #[error("quality {0} is outside 1-100")]
    Quality(u8),
    /// libjpeg reported an error (its message).
    #[error("libjpeg: {0}")]
    Libjpeg(String),
}

/// The rgb8 frame `px` (row-major, `width` × `height`) as a JPEG of `quality` (1-100).
pub fn encode_rgb(px: &[u8], width: u32, height: u32, quality: u8) -> Result<Vec<u8>, JpegError> {
    if !(1..=65_535).contains(&width) || !(1..=65_535).contains(&height) {
        return Err(JpegError::Size { width, height });
    }
    if px.len() as u64 != width as u64 * height as u64 * 3 {
        return Err(JpegError::Buffer {
            width,
            height,
            got: px.len(),
        });
    }
    if !(1..=100).contains(&quality) {
        return Err(JpegError::Quality(quality));
    }
    // libjpeg reports fatal errors by unwinding out of the compressor (the crate's error
    // manager panics with libjpeg's message)
    let run = std::panic::catch_unwind(|| -> std::io::Result<Vec<u8>> {
        let mut c = mozjpeg::Compress::new(mozjpeg::ColorSpace::JCS_RGB);
        c.set_fastest_defaults();
        c.set_size(width as usize, height as usize);
        c.set_quality(quality as f32);
        c.set_chroma_sampling_pixel_sizes((1, 1), (1, 1));
        c.set_optimize_coding(false);
        // a noisy 640 × 480 frame at quality 85 takes about 100 kB
        let out = Vec::with_capacity(px.len() / 6);
        let mut s = c.start_compress(out)?;
        s.write_scanlines(px)?;
        s.finish()
    });
    match run {
        Ok(Ok(bytes)) => Ok(bytes),
        Ok(Err(e)) => Err(JpegError::Libjpeg(e.to_string())),
        Err(payload) => Err(JpegError::Libjpeg(crate::libjpeg::panic_message(payload))),
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A picture with gradients, edges, saturated patches and noise, like a camera frame.
    fn picture(w: u32, h: u32) -> Vec<u8> {
        let mut px = Vec::with_capacity((w * h * 3) as usize);
        let mut s = 12_345u32;
        for y in 0..h {
            for x in 0..w {
                s = s.wrapping_mul(1_103_515_245).wrapping_add(12_345);
                let n = ((s >> 16) % 9) as i32 - 4;
                let base = if (x / 40 + y / 40) % 2 == 0 { 200 } else { 40 };
                for v in [
                    base + (x as i32 * 50 / w as i32),
                    (y * 255 / h) as i32,
                    if x > w / 2 && y < h / 3 { 255 } else { 90 },
                ] {
                    px.push((v + n).clamp(0, 255) as u8);
                }
            }
        }
        px
    }

    /// Peak signal-to-noise ratio of `a` against `b`, dB.
    pub(crate) fn psnr(a: &[u8], b: &[u8]) -> f64 {
        let mse = a
            .iter()
            .zip(b)
            .map(|(&x, &y)| (x as f64 - y as f64).powi(2))
            .sum::<f64>()
            / a.len() as f64;
        10.0 * (255.0f64.powi(2) / mse).log10()
    }

    #[test]
    fn frames_decode_as_the_previous_encoders_frames_do() {
        let (w, h) = (160u32, 120u32);
        let px = picture(w, h);
        let ours = encode_rgb(&px, w, h, 85).unwrap();
        let mut theirs = Vec::new();
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut theirs, 85)
            .encode(&px, w, h, image::ExtendedColorType::Rgb8)
            .unwrap();
        let a = image::load_from_memory(&ours).unwrap().to_rgb8();
        let b = image::load_from_memory(&theirs).unwrap().to_rgb8();
        assert_eq!((a.width(), a.height()), (w, h));
        // the same frame to within JPEG's own rounding of each other
        let between = psnr(a.as_raw(), b.as_raw());
        assert!(between >= 40.0, "{between:.1} dB between the encoders");
        // and as close to the source as the previous encoder's
        let (ea, eb) = (psnr(a.as_raw(), &px), psnr(b.as_raw(), &px));
        assert!(ea >= eb - 0.5, "{ea:.1} dB against {eb:.1} dB");
        // baseline, 4:4:4: each component's sampling factors (SOF0) are 1 × 1
        let sof = ours.windows(2).position(|m| m == [0xff, 0xc0]).unwrap();
        let comps = &ours[sof + 10..sof + 19];
        assert_eq!([comps[1], comps[4], comps[7]], [0x11, 0x11, 0x11]);
        assert!(
            !ours.windows(2).any(|m| m == [0xff, 0xc2]),
            "not progressive"
        );
    }

    #[test]
    fn the_same_frame_gives_the_same_bytes() {
        let px = picture(64, 48);
        assert_eq!(
            encode_rgb(&px, 64, 48, 85).unwrap(),
            encode_rgb(&px, 64, 48, 85).unwrap()
        );
    }

    #[test]
    fn bad_frames_are_refused_before_libjpeg_sees_them() {
        let px = picture(8, 8);
        assert_eq!(
            encode_rgb(&px[..10], 8, 8, 85),
            Err(JpegError::Buffer {
                width: 8,
                height: 8,
                got: 10
            })
        );
        assert_eq!(
            encode_rgb(&[], 0, 8, 85),
            Err(JpegError::Size {
                width: 0,
                height: 8
            })
        );
        assert_eq!(encode_rgb(&px, 8, 8, 0), Err(JpegError::Quality(0)));
    }
}

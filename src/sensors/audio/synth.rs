//! Array signals of a known direction: a source signal delayed per microphone by its exact
//! far-field (fractional) delay, applied as a phase shift in the frequency domain, plus
//! independent Gaussian noise per channel. For tests, benchmarks and for checking an array
//! geometry file against a known source.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use rustfft::num_complex::Complex64;
use rustfft::FftPlanner;

use super::geometry::ArrayGeometry;

/// White Gaussian noise, standard deviation `std`, deterministic for a seed.
pub fn white_noise(n: usize, std: f64, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let d = Normal::new(0.0, std.max(0.0)).expect("finite std");
    (0..n).map(|_| d.sample(&mut rng)).collect()
}

/// `source` as received by each microphone from azimuth `theta_rad` (far field), one
/// vector per microphone, same length as `source`. The delays are exact fractional delays
/// (the source is zero-padded, so nothing wraps around).
pub fn plane_wave(
    source: &[f64],
    geometry: &ArrayGeometry,
    theta_rad: f64,
    sample_rate: u32,
) -> Vec<Vec<f64>> {
    let n = source.len();
    let fs = sample_rate as f64;
    let arrivals = geometry.arrival_s(theta_rad);
    let max_delay = arrivals.iter().fold(0.0f64, |m, a| m.max(a.abs())) * fs;
    let len = (n + 2 * max_delay.ceil() as usize + 64).next_power_of_two();
    let mut planner = FftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(len);
    let ifft = planner.plan_fft_inverse(len);
    let mut spec: Vec<Complex64> = source.iter().map(|&s| Complex64::new(s, 0.0)).collect();
    spec.resize(len, Complex64::default());
    fft.process(&mut spec);
    // shift everything so the earliest arrival is not before sample 0
    let offset = max_delay.ceil() / fs;
    arrivals
        .iter()
        .map(|&a| {
            let d = a + offset;
            let mut y: Vec<Complex64> = spec
                .iter()
                .enumerate()
                .map(|(k, &x)| {
                    if k == len / 2 {
                        return Complex64::default();
                    }
                    let f = if k < len / 2 {
                        k as f64
                    } else {
                        k as f64 - len as f64
                    } * fs
                        / len as f64;
                    x * Complex64::from_polar(1.0, -2.0 * std::f64::consts::PI * f * d)
                })
                .collect();
            ifft.process(&mut y);
            y.iter().take(n).map(|v| v.re / len as f64).collect()
        })
        .collect()
}

/// Interleaves channels as S16LE-ready samples, adding independent noise of standard
/// deviation `noise_std` to each channel; values are clamped to the 16-bit range.
pub fn interleave_i16(channels: &[Vec<f64>], noise_std: f64, seed: u64) -> Vec<i16> {
    let n = channels.iter().map(|c| c.len()).min().unwrap_or(0);
    let noise: Vec<Vec<f64>> = (0..channels.len())
        .map(|c| white_noise(n, noise_std, seed.wrapping_add(c as u64 + 1)))
        .collect();
    let mut out = Vec::with_capacity(n * channels.len());
    for i in 0..n {
        for (c, ch) in channels.iter().enumerate() {
            out.push((ch[i] + noise[c][i]).round().clamp(-32768.0, 32767.0) as i16);
        }
    }
    out
}

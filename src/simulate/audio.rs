//! The Kinect v1 microphone array: 4 microphones on the SDK x axis (+113, -36, -76, -113 mm),
//! 16 kHz, S16LE interleaved. Speech is synthesised (glottal pulses with pitch jitter and
//! intonation through moving formant resonators, syllables at ~4-5 Hz, unvoiced bursts),
//! delayed to each microphone by a fractional-delay filter, attenuated with distance, and
//! mixed with room noise. Also the SDK's own sound-source report (beam, angle, confidence).

use std::f64::consts::PI;

use rand::Rng;
use rand_chacha::ChaCha8Rng;

pub const RATE: u32 = 16_000;
pub const CHANNELS: usize = 4;
/// Microphone positions along the Kinect SDK x axis, metres.
pub const MIC_X_M: [f64; CHANNELS] = [0.113, -0.036, -0.076, -0.113];
const SOUND_MPS: f64 = 343.0;
pub const TAPS: usize = 8;
const PHASES: usize = 64;

/// Vowel formant targets (F1, F2, F3), Hz.
const VOWELS: [[f64; 3]; 7] = [
    [730.0, 1090.0, 2440.0],
    [270.0, 2290.0, 3010.0],
    [530.0, 1840.0, 2480.0],
    [660.0, 1720.0, 2410.0],
    [300.0, 870.0, 2240.0],
    [570.0, 840.0, 2410.0],
    [440.0, 1020.0, 2240.0],
];

/// A fast noise source (xorshift64*), seeded from the session stream.
#[derive(Debug, Clone)]
pub struct FastNoise(u64);

impl FastNoise {
    pub fn new(rng: &mut ChaCha8Rng) -> Self {
        Self(rng.gen::<u64>() | 1)
    }
    #[inline]
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Approximately standard normal (sum of four uniforms).
    #[inline]
    pub fn gauss(&mut self) -> f32 {
        let x = self.next();
        let s = (x & 0xFFFF) + ((x >> 16) & 0xFFFF) + ((x >> 32) & 0xFFFF) + (x >> 48);
        (s as f32 / 65535.0 - 2.0) * 1.732
    }
}

struct Resonator {
    y1: f64,
    y2: f64,
}

impl Resonator {
    #[inline]
    fn step(&mut self, x: f64, a1: f64, a2: f64, g: f64) -> f64 {
        let y = g * x + a1 * self.y1 + a2 * self.y2;
        self.y2 = self.y1;
        self.y1 = y;
        y
    }
}

fn coeffs(f: f64, bw: f64) -> (f64, f64, f64) {
    let r = (-PI * bw / RATE as f64).exp();
    let a1 = 2.0 * r * (2.0 * PI * f / RATE as f64).cos();
    let a2 = -r * r;
    (a1, a2, 1.0 - r)
}

/// A speech-like utterance of `n` samples at pitch `f0`, unit RMS over its voiced parts.
pub fn synth_utterance(n: usize, f0: f64, rng: &mut ChaCha8Rng) -> Vec<f32> {
    let fs = RATE as f64;
    let mut out = vec![0.0f32; n];
    let mut noise = FastNoise::new(rng);
    let mut res = [
        Resonator { y1: 0.0, y2: 0.0 },
        Resonator { y1: 0.0, y2: 0.0 },
        Resonator { y1: 0.0, y2: 0.0 },
    ];
    let bws = [80.0, 100.0, 150.0];
    let mut prev_v = VOWELS[rng.gen_range(0..VOWELS.len())];
    let mut phase = 0.0f64;
    let mut u_prev = 0.0f64;
    let mut period_scale = 1.0;
    let into = rng.gen_range(0.0..2.0 * PI);
    let mut i = 0usize;
    while i < n {
        let syl = ((rng.gen_range(0.14..0.28) * fs) as usize).min(n - i);
        let burst = if rng.gen_bool(0.4) {
            (rng.gen_range(0.02..0.06) * fs) as usize
        } else {
            0
        }
        .min(syl / 2);
        let gap = if rng.gen_bool(0.25) {
            (rng.gen_range(0.03..0.08) * fs) as usize
        } else {
            0
        };
        let v = VOWELS[rng.gen_range(0..VOWELS.len())];
        let amp = rng.gen_range(0.6..1.0);
        let mut c = [(0.0, 0.0, 0.0); 3];
        for k in 0..syl {
            let s = i + k;
            let u = k as f64 / syl as f64;
            if k % 32 == 0 {
                let w = (u / 0.3).min(1.0);
                for f in 0..3 {
                    c[f] = coeffs(prev_v[f] + w * (v[f] - prev_v[f]), bws[f]);
                }
            }
            let env = (PI * u).sin().powf(0.6) * amp;
            let x = if k < burst {
                // Unvoiced onset: differentiated noise.
                0.5 * (noise.gauss() as f64) * (PI * k as f64 / burst as f64).sin()
            } else {
                let tt = s as f64 / fs;
                let f = f0
                    * (1.0 - 0.15 * (s as f64 / n as f64))
                    * (1.0 + 0.08 * (2.0 * PI * 0.6 * tt + into).sin());
                phase += f * period_scale / fs;
                if phase >= 1.0 {
                    phase -= 1.0;
                    period_scale = 1.0 + 0.01 * noise.gauss() as f64;
                }
                let g = if phase < 0.6 {
                    0.5 * (1.0 - (PI * phase / 0.6).cos())
                } else if phase < 0.8 {
                    (PI * (phase - 0.6) / 0.4).cos()
                } else {
                    0.0
                };
                let d = g - u_prev;
                u_prev = g;
                d * 8.0 + 0.02 * noise.gauss() as f64
            };
            let mut y = x * env;
            for (r, &(a1, a2, gg)) in res.iter_mut().zip(c.iter()) {
                y = r.step(y, a1, a2, gg) * 3.0;
            }
            out[s] = y as f32;
        }
        prev_v = v;
        i += syl + gap;
    }
    let (mut e, mut m) = (0.0f64, 0usize);
    for &x in &out {
        if x != 0.0 {
            e += (x as f64) * (x as f64);
            m += 1;
        }
    }
    let rms = (e / m.max(1) as f64).sqrt().max(1e-9);
    for x in out.iter_mut() {
        *x = (*x as f64 / rms) as f32;
    }
    out
}

/// Windowed-sinc fractional-delay filters: `table[p]` delays by `p / PHASES` of a sample
/// (plus `TAPS / 2 - 1` samples of latency, accounted for by the caller).
pub fn fractional_filters() -> Vec<[f32; TAPS]> {
    (0..PHASES)
        .map(|p| {
            let frac = p as f64 / PHASES as f64;
            let mut h = [0.0f32; TAPS];
            let mut sum = 0.0;
            for (k, hk) in h.iter_mut().enumerate() {
                let x = k as f64 - (TAPS / 2 - 1) as f64 - frac;
                let sinc = if x.abs() < 1e-9 {
                    1.0
                } else {
                    (PI * x).sin() / (PI * x)
                };
                let w = 0.5 * (1.0 + (PI * x / (TAPS as f64 / 2.0 + 1.0)).cos());
                *hk = (sinc * w) as f32;
                sum += sinc * w;
            }
            for hk in h.iter_mut() {
                *hk /= sum as f32;
            }
            h
        })
        .collect()
}

/// Latency (samples) of the fractional filters.
pub const FILTER_LATENCY: i64 = (TAPS / 2 - 1) as i64;

/// Adds `src` (which starts at session sample `src_start`) as heard by one microphone into
/// `out` (session samples `out_start..out_start + out.len()`), delayed by `delay` samples,
/// with gain `gain`.
pub fn add_delayed(
    out: &mut [f32],
    out_start: i64,
    src: &[f32],
    src_start: i64,
    delay: f64,
    gain: f32,
    filters: &[[f32; TAPS]],
) {
    let d_int = delay.floor() as i64;
    let p = (((delay - d_int as f64) * PHASES as f64).round() as usize).min(PHASES - 1);
    let h = &filters[p];
    // out[n] = sum_k h[k] * src[n - d_int - k + latency]
    let off = out_start - src_start - d_int + FILTER_LATENCY;
    for (i, o) in out.iter_mut().enumerate() {
        let base = off + i as i64;
        if base < 0 || base - (TAPS as i64 - 1) >= src.len() as i64 {
            continue;
        }
        let mut acc = 0.0f32;
        for (k, hk) in h.iter().enumerate() {
            let j = base - k as i64;
            if j >= 0 && (j as usize) < src.len() {
                acc += hk * src[j as usize];
            }
        }
        *o += gain * acc;
    }
}

/// Delay (samples) and distance from a mouth at `mouth` (robot frame) to microphone `m` of a
/// Kinect at `kinect`.
pub fn mic_delay(kinect: [f64; 3], mouth: [f64; 3], m: usize) -> (f64, f64) {
    let mic = [kinect[0], kinect[1] + MIC_X_M[m], kinect[2] - 0.03];
    let d =
        ((mouth[0] - mic[0]).powi(2) + (mouth[1] - mic[1]).powi(2) + (mouth[2] - mic[2]).powi(2))
            .sqrt();
    (d / SOUND_MPS * RATE as f64, d)
}

/// Room noise: a diffuse low-frequency component shared by the microphones plus each
/// microphone's own hiss.
#[derive(Debug, Clone)]
pub struct RoomNoise {
    src: FastNoise,
    lp: f32,
    level: f32,
}

impl RoomNoise {
    pub fn new(rng: &mut ChaCha8Rng, level: f64) -> Self {
        Self {
            src: FastNoise::new(rng),
            lp: 0.0,
            level: level as f32,
        }
    }
    /// Fills `chans` (one buffer per microphone, equal lengths) with noise.
    pub fn fill(&mut self, chans: &mut [Vec<f32>; CHANNELS]) {
        let n = chans[0].len();
        for i in 0..n {
            self.lp = 0.97 * self.lp + 0.24 * self.src.gauss();
            let common = self.lp * self.level * 0.8;
            for c in chans.iter_mut() {
                c[i] = common + 0.6 * self.level * self.src.gauss();
            }
        }
    }
}

/// Interleaves float channels into S16LE bytes.
pub fn to_s16le(chans: &[Vec<f32>; CHANNELS]) -> Vec<u8> {
    let n = chans[0].len();
    let mut out = Vec::with_capacity(n * CHANNELS * 2);
    for i in 0..n {
        for c in chans {
            let v = c[i].round().clamp(-32768.0, 32767.0) as i16;
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    out
}

/// The SDK's sound-source report for a speaker at Kinect-relative bearing `angle` (radians,
/// positive toward SDK +x) with signal-to-noise ratio `snr_db`, or none speaking.
pub fn sound_source(angle: Option<(f64, f64)>, prev: f64, rng: &mut ChaCha8Rng) -> (f32, f32, f32) {
    let lim = 50f64.to_radians();
    let (a, conf) = match angle {
        Some((a, snr)) if snr > 6.0 => {
            let noisy = a.clamp(-lim, lim) + rng.gen_range(-1.0..1.0) * 3f64.to_radians();
            let conf = ((0.3 + 0.02 * snr) * rng.gen_range(0.8..1.0)).clamp(0.0, 1.0);
            (noisy.clamp(-lim, lim), conf)
        }
        _ => (
            (prev * 0.8 + rng.gen_range(-0.3..0.3)).clamp(-lim, lim),
            rng.gen_range(0.0..0.15),
        ),
    };
    let step = 10f64.to_radians();
    let beam = ((a / step).round() * step).clamp(-lim, lim);
    (beam as f32, a as f32, conf as f32)
}

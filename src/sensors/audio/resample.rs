//! Streaming sample-rate conversion of one channel, for feeding audio recorded at a rate
//! WebRTC's detector does not take (44.1 kHz, 22.05 kHz, 96 kHz, ...) to the detector at
//! 16 kHz.
//!
//! Band-limited interpolation: each output sample is the input convolved with a
//! Blackman-windowed sinc whose cut-off is 0.45 of the lower of the two rates (below the
//! output's Nyquist frequency, so nothing aliases into the speech band). The kernel is
//! tabulated at 512 phases per input sample and interpolated linearly between phases. Output
//! sample `k` is the signal at input time `k / to_rate` exactly: the conversion adds latency
//! (it waits for the kernel's right half) but no delay to the timeline.

use std::f64::consts::PI;

/// Zero crossings of the sinc on each side of the centre, counted at the lower rate.
const ZERO_CROSSINGS: usize = 12;
/// Kernel phases tabulated per input sample.
const PHASES: usize = 512;

/// A running converter from `from` Hz to `to` Hz.
#[derive(Debug, Clone)]
pub struct Resampler {
    /// Input samples per output sample.
    step: f64,
    /// Kernel half-width, input samples.
    half: usize,
    /// Kernel values at `PHASES` points per input sample from 0 to `half` (symmetric).
    table: Vec<f32>,
    /// Input not yet fully used; `history[0]` is input sample number `offset`.
    history: Vec<f32>,
    offset: u64,
    /// Input samples seen so far.
    seen: u64,
    /// Outputs produced so far.
    produced: u64,
}

impl Resampler {
    /// A converter between two positive rates.
    pub fn new(from: u32, to: u32) -> Self {
        assert!(from > 0 && to > 0, "sample rates must be positive");
        let step = from as f64 / to as f64;
        // cut-off as a fraction of the input rate
        let cutoff = 0.45 * (to.min(from) as f64) / from as f64;
        let half = ((ZERO_CROSSINGS as f64) / (2.0 * cutoff)).ceil() as usize;
        let n = half * PHASES + 1;
        let mut table = Vec::with_capacity(n + 1);
        for i in 0..n {
            let x = i as f64 / PHASES as f64; // input samples from the centre
            let sinc = if i == 0 {
                1.0
            } else {
                (2.0 * PI * cutoff * x).sin() / (2.0 * PI * cutoff * x)
            };
            // Blackman window over [-half, half]
            let w = 0.42
                + 0.5 * (PI * x / half as f64).cos()
                + 0.08 * (2.0 * PI * x / half as f64).cos();
            table.push((2.0 * cutoff * sinc * w) as f32);
        }
        table.push(0.0);
        Self {
            step,
            half,
            table,
            history: Vec::new(),
            offset: 0,
            seen: 0,
            produced: 0,
        }
    }

    /// Latency, input samples: how far past an output's time the input must reach.
    pub fn latency(&self) -> usize {
        self.half
    }

    fn kernel(&self, distance: f64) -> f32 {
        let p = distance.abs() * PHASES as f64;
        let i = p as usize;
        if i >= self.table.len() - 1 {
            return 0.0;
        }
        let f = (p - i as f64) as f32;
        self.table[i] * (1.0 - f) + self.table[i + 1] * f
    }

    /// Feeds input samples, appending every output sample whose kernel is now complete.
    /// Before the first input sample the signal is taken as silence.
    pub fn push(&mut self, input: &[i16], out: &mut Vec<i16>) {
        self.history.extend(input.iter().map(|&s| s as f32));
        self.seen += input.len() as u64;
        loop {
            let centre = self.produced as f64 * self.step;
            let last = centre.floor() as i64 + self.half as i64;
            if last >= self.seen as i64 {
                break;
            }
            let first = (centre.ceil() as i64 - self.half as i64).max(0);
            let mut acc = 0.0f32;
            for j in first..=last {
                let x = self.history[(j as u64 - self.offset) as usize];
                acc += x * self.kernel(j as f64 - centre);
            }
            out.push(acc.round().clamp(-32768.0, 32767.0) as i16);
            self.produced += 1;
        }
        // drop input that no later output can reach
        let next_centre = self.produced as f64 * self.step;
        let keep_from = (next_centre.ceil() as i64 - self.half as i64).max(0) as u64;
        if keep_from > self.offset {
            let drop = ((keep_from - self.offset) as usize).min(self.history.len());
            self.history.drain(..drop);
            self.offset += drop as u64;
        }
    }

    /// Starts over, as after a gap in the audio.
    pub fn reset(&mut self) {
        self.history.clear();
        self.offset = 0;
        self.seen = 0;
        self.produced = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tone(rate: u32, hz: f64, secs: f64, amp: f64) -> Vec<i16> {
        let n = (rate as f64 * secs) as usize;
        (0..n)
            .map(|i| (amp * (2.0 * PI * hz * i as f64 / rate as f64).sin()).round() as i16)
            .collect()
    }

    fn rms(x: &[i16]) -> f64 {
        (x.iter().map(|&v| (v as f64).powi(2)).sum::<f64>() / x.len() as f64).sqrt()
    }

    #[test]
    fn a_tone_keeps_its_phase_and_amplitude_across_rates() {
        let input = tone(44_100, 440.0, 1.0, 10_000.0);
        let mut r = Resampler::new(44_100, 16_000);
        let mut out = Vec::new();
        // uneven blocks, as blocks of a recording come
        for chunk in input.chunks(1_237) {
            r.push(chunk, &mut out);
        }
        let expect = tone(16_000, 440.0, 1.0, 10_000.0);
        assert!(out.len() >= 16_000 - r.latency());
        // past the start-up (silence before the first sample), within 0.2 % of full scale
        let skip = 200;
        let worst = out[skip..]
            .iter()
            .zip(&expect[skip..])
            .map(|(&a, &b)| (a as f64 - b as f64).abs())
            .fold(0.0, f64::max);
        assert!(worst < 20.0, "worst error {worst}");
    }

    #[test]
    fn a_tone_above_the_output_band_is_removed() {
        // 10 kHz is above the 8 kHz Nyquist frequency of 16 kHz
        let input = tone(48_000, 10_000.0, 0.5, 10_000.0);
        let mut r = Resampler::new(48_000, 16_000);
        let mut out = Vec::new();
        r.push(&input, &mut out);
        assert!(
            rms(&out[100..]) < 10_000.0 * 0.01,
            "rms {}",
            rms(&out[100..])
        );
    }

    #[test]
    fn upsampling_counts_and_reset() {
        let input = tone(8_000, 300.0, 0.25, 5_000.0);
        let mut r = Resampler::new(8_000, 16_000);
        let mut out = Vec::new();
        r.push(&input, &mut out);
        assert_eq!(out.len(), 2 * input.len() - 2 * r.latency());
        r.reset();
        let mut again = Vec::new();
        r.push(&input, &mut again);
        assert_eq!(out, again);
    }
}

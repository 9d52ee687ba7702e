//! Sound-source localisation by SRP-PHAT: per window, the cross-spectrum of every
//! microphone pair, averaged over short frames, less the stationary noise's cross-spectrum,
//! less its diffuse (reverberant) part by a coherent-to-diffuse ratio estimate,
//! PHAT-normalised and weighted per bin by the Wiener gains against a minimum-statistics
//! noise floor and by the direct sound's share, turned into an interpolated generalised cross-correlation by an inverse
//! FFT; the steered response power of an azimuth is the mean over pairs of those
//! correlations at the pair's far-field delay. The azimuth is the maximum over a grid
//! refined by golden-section search on the exact response; the confidence is how far that
//! peak stands above the mean response (see `corpus-schema/audio.md`).

use crate::config::ParamError;
use std::f64::consts::PI;
use std::sync::Arc;

use rustfft::num_complex::Complex32;
use rustfft::{Fft, FftPlanner};
use serde::{Deserialize, Serialize};

use super::geometry::{ArrayGeometry, Coverage};
use super::AudioError;

mod spectra;
pub(crate) use spectra::direct_part;
use spectra::{diffuse_coherence, NoiseFloor};

/// Tunables of the localiser.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SslParams {
    /// Analysis frame, samples (power of two). Default 512 (32 ms at 16 kHz).
    pub frame_len: usize,
    /// Hop between frames inside a window, samples. Default 256.
    pub hop: usize,
    /// Upsampling of the correlations (inverse FFT of `frame_len × interp`). Default 4.
    pub interp: usize,
    /// Band used, Hz. Defaults 200 and 4000 (cut at the Nyquist frequency); 4000 rather
    /// than 7000 measured better on the simulated corpus (median error 5.2° vs 6.1°).
    pub min_freq_hz: f64,
    pub max_freq_hz: f64,
    /// Azimuth grid step before refinement, degrees. Default 1.
    pub grid_deg: f64,
    /// Windows whose RMS over all channels is below this (in 16-bit units) report the
    /// neutral direction with confidence 0. Default 2.
    pub min_rms: f64,
    /// Weight each frequency bin of a pair by the product of the two channels' Wiener
    /// gains `max(0, 1 − N/P)` against a tracked stationary noise floor N (minimum
    /// statistics), instead of weighting every bin alike. Bins where the noise dominates —
    /// between the harmonics of voiced speech, and at low frequencies where diffuse room
    /// noise is coherent across a small array and so points to broadside — then no longer
    /// pull the peak toward 0°. Default `true`.
    pub noise_weighting: bool,
    /// Windows over which the noise floor is the minimum of the per-window mean power, per
    /// channel and bin. Default 16 (2 s at the 125 ms window): longer than a word, so the
    /// minimum falls in the pauses of continuous speech.
    pub noise_windows: usize,
    /// Factor from that minimum to the mean noise power. Default 2 (the minimum of 16
    /// averages of ~6 overlapping periodograms is about half their mean).
    pub noise_floor_factor: f64,
    /// Weight every bin keeps on top of its Wiener gain, so that windows with no bin above
    /// the noise fall back to plain PHAT. Default 0.01.
    pub noise_weight_floor: f64,
    /// Subtract the stationary noise's cross-spectrum from each pair's cross-spectrum
    /// before the PHAT normalisation. The noise cross-spectrum is averaged (factor
    /// `noise_csd_smoothing` per window) over the bins where every channel is within
    /// `noise_only_ratio` of its noise floor. This removes the part of a coherent noise
    /// field (diffuse low-frequency noise, a fan) that survives in bins shared with speech.
    /// Default `true`; needs `noise_weighting`.
    pub noise_csd_subtraction: bool,
    /// Default 0.9 (time constant ~1.2 s at 125 ms windows).
    pub noise_csd_smoothing: f64,
    /// Default 2 (a bin at most 3 dB above the noise floor counts as noise only).
    pub noise_only_ratio: f64,
    /// Remove the diffuse (reverberant) part of each pair's cross-spectrum before the
    /// PHAT step: from the window's coherence Γ and the coherence of a spherically
    /// isotropic field at the pair's spacing, sinc(ω d / c), the coherent-to-diffuse ratio
    /// CDR is estimated without knowing the direction (Schwarz & Kellermann 2015,
    /// *Coherent-to-diffuse power ratio estimation for dereverberation*, IEEE/ACM TASLP
    /// 23(6)); the bin keeps the phase of `Γ (CDR + 1) − sinc` (the direct sound's) and is
    /// weighted by `(CDR / (CDR + 1))²`. Reverberation and diffuse noise are coherent at
    /// low frequencies across an array as small as the Kinect's and, being real-valued,
    /// pull every pair toward zero lag (broadside). Default `true`.
    pub diffuse_removal: bool,
}

impl Default for SslParams {
    fn default() -> Self {
        Self {
            frame_len: 512,
            hop: 256,
            interp: 4,
            min_freq_hz: 200.0,
            max_freq_hz: 4000.0,
            grid_deg: 1.0,
            min_rms: 2.0,
            noise_weighting: true,
            noise_windows: 16,
            noise_floor_factor: 2.0,
            noise_weight_floor: 0.01,
            noise_csd_subtraction: true,
            noise_csd_smoothing: 0.9,
            noise_only_ratio: 2.0,
            diffuse_removal: true,
        }
    }
}

impl SslParams {
    pub fn check(&self) -> Result<(), ParamError> {
        if !self.frame_len.is_power_of_two() || !(64..=16384).contains(&self.frame_len) {
            return Err(ParamError::new(
                "ssl.frame_len",
                self.frame_len,
                "is not a power of two in 64..=16384",
            ));
        }
        if self.hop == 0 || self.hop > self.frame_len {
            return Err(ParamError::new(
                "ssl.hop",
                self.hop,
                format!("is not in 1..=frame_len ({})", self.frame_len),
            ));
        }
        if !(1..=32).contains(&self.interp) {
            return Err(ParamError::new(
                "ssl.interp",
                self.interp,
                "is not in 1..=32",
            ));
        }
        if !(self.min_freq_hz >= 0.0 && self.max_freq_hz > self.min_freq_hz) {
            return Err(ParamError::new(
                "ssl.min_freq_hz..max_freq_hz",
                format!("{}..{}", self.min_freq_hz, self.max_freq_hz),
                "must be a non-empty band (0 <= min < max Hz)",
            ));
        }
        if !(self.grid_deg > 0.0 && self.grid_deg <= 30.0) {
            return Err(ParamError::new(
                "ssl.grid_deg",
                self.grid_deg,
                "is not in (0, 30]",
            ));
        }
        if !(self.min_rms >= 0.0) {
            return Err(ParamError::new("ssl.min_rms", self.min_rms, "is negative"));
        }
        if !(1..=1000).contains(&self.noise_windows) {
            return Err(ParamError::new(
                "ssl.noise_windows",
                self.noise_windows,
                "is not in 1..=1000",
            ));
        }
        if !(self.noise_floor_factor >= 1.0 && self.noise_floor_factor <= 100.0) {
            return Err(ParamError::new(
                "ssl.noise_floor_factor",
                self.noise_floor_factor,
                "is not in 1..=100",
            ));
        }
        if !(0.0..1.0).contains(&self.noise_csd_smoothing) {
            return Err(ParamError::new(
                "ssl.noise_csd_smoothing",
                self.noise_csd_smoothing,
                "is not in [0, 1)",
            ));
        }
        if !(self.noise_only_ratio >= 1.0 && self.noise_only_ratio <= 100.0) {
            return Err(ParamError::new(
                "ssl.noise_only_ratio",
                self.noise_only_ratio,
                "is not in 1..=100",
            ));
        }
        if !(self.noise_weight_floor > 0.0 && self.noise_weight_floor <= 1.0) {
            return Err(ParamError::new(
                "ssl.noise_weight_floor",
                self.noise_weight_floor,
                "is not in (0, 1]",
            ));
        }
        Ok(())
    }
}

/// One direction estimate, radians in the array (Kinect SDK) frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Direction {
    /// Source azimuth, (−π, π].
    pub angle_rad: f64,
    /// The nearest Kinect SDK beam (−50°..+50° in 10° steps).
    pub beam_rad: f64,
    /// Confidence in [0, 1].
    pub confidence: f64,
}

/// The nearest of the Kinect SDK's eleven beams, −50°..+50° in 10° steps, radians.
pub fn nearest_beam(angle_rad: f64) -> f64 {
    ((angle_rad.to_degrees() / 10.0).round() * 10.0)
        .clamp(-50.0, 50.0)
        .to_radians()
}

/// A localiser for one geometry and sample rate; reusable across windows. With
/// [`SslParams::noise_weighting`] it keeps a noise floor across windows, so feed it the
/// windows of one stream in time order.
pub struct Localizer {
    channels: usize,
    frame_len: usize,
    hop: usize,
    m: usize,
    bins: std::ops::Range<usize>,
    pairs: Vec<(usize, usize)>,
    window: Vec<f32>,
    fft: Arc<dyn Fft<f32>>,
    ifft: Arc<dyn Fft<f32>>,
    grid: Vec<f64>,
    full_circle: bool,
    step_rad: f64,
    /// Per grid point and pair: the delay as a fractional index into the correlation.
    grid_lags: Vec<f32>,
    geometry: ArrayGeometry,
    lag_scale: f64,
    min_rms: f64,
    noise: Option<NoiseFloor>,
    /// The weighted, normalised PHAT spectrum of each pair over the band (for the exact
    /// response used in the refinement).
    phat: Vec<Vec<Complex32>>,
    /// Angular frequency step between FFT bins, rad/s.
    bin_step_rad: f64,
    /// Per pair and band bin: the coherence of a diffuse field, when it is removed.
    diffuse: Option<Vec<Vec<f32>>>,
    /// The window's mean power per channel and band bin.
    auto: Vec<Vec<f32>>,
    // scratch
    spectra: Vec<Vec<Complex32>>,
    cross: Vec<Vec<Complex32>>,
    buf: Vec<Complex32>,
    gcc: Vec<Vec<f32>>,
    scratch: Vec<Complex32>,
}

impl Localizer {
    pub fn new(
        geometry: &ArrayGeometry,
        params: &SslParams,
        sample_rate: u32,
    ) -> Result<Self, AudioError> {
        params.check()?;
        geometry
            .check()
            .map_err(|e| AudioError::Geometry(e.to_string()))?;
        let n = params.frame_len;
        let m = n * params.interp;
        let fs = sample_rate as f64;
        let lo = ((params.min_freq_hz * n as f64 / fs).ceil() as usize).max(1);
        let hi = ((params.max_freq_hz.min(fs / 2.0) * n as f64 / fs).floor() as usize).min(n / 2);
        if lo >= hi {
            return Err(AudioError::Params(format!(
                "ssl band {}..{} Hz holds no FFT bin at {sample_rate} Hz",
                params.min_freq_hz, params.max_freq_hz
            )));
        }
        let channels = geometry.mics.len();
        let mut pairs = Vec::new();
        for i in 0..channels {
            for j in i + 1..channels {
                pairs.push((i, j));
            }
        }
        let step_rad = params.grid_deg.to_radians();
        let (grid, full_circle): (Vec<f64>, bool) = match geometry.coverage() {
            Coverage::HalfCircle { start_rad } => {
                let k = (PI / step_rad).round() as usize;
                (
                    (0..=k)
                        .map(|i| start_rad + PI * i as f64 / k as f64)
                        .collect(),
                    false,
                )
            }
            Coverage::FullCircle => {
                let k = (2.0 * PI / step_rad).round() as usize;
                (
                    (0..k)
                        .map(|i| -PI + 2.0 * PI * (i + 1) as f64 / k as f64)
                        .collect(),
                    true,
                )
            }
        };
        let step_rad = if full_circle {
            2.0 * PI / grid.len() as f64
        } else {
            PI / (grid.len() - 1) as f64
        };
        let lag_scale = fs * params.interp as f64;
        let mut planner = FftPlanner::new();
        let fft = planner.plan_fft_forward(n);
        let ifft = planner.plan_fft_inverse(m);
        let window = (0..n)
            .map(|i| (0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos()) as f32)
            .collect();
        let scratch_len = fft
            .get_inplace_scratch_len()
            .max(ifft.get_inplace_scratch_len());
        let mut l = Self {
            channels,
            frame_len: n,
            hop: params.hop,
            m,
            bins: lo..hi + 1,
            pairs: pairs.clone(),
            window,
            fft,
            ifft,
            grid: grid.clone(),
            full_circle,
            step_rad,
            grid_lags: Vec::new(),
            geometry: geometry.clone(),
            lag_scale,
            min_rms: params.min_rms,
            noise: params.noise_weighting.then(|| NoiseFloor {
                history: std::collections::VecDeque::new(),
                windows: params.noise_windows,
                factor: params.noise_floor_factor as f32,
                floor: params.noise_weight_floor as f32,
                power: vec![vec![0.0; hi + 1 - lo]; channels],
                gain: vec![vec![1.0; hi + 1 - lo]; channels],
                floor_power: vec![vec![0.0; hi + 1 - lo]; channels],
                csd: params
                    .noise_csd_subtraction
                    .then(|| vec![vec![Complex32::default(); hi + 1 - lo]; pairs.len()]),
                csd_smoothing: params.noise_csd_smoothing as f32,
                noise_only_ratio: params.noise_only_ratio as f32,
            }),
            phat: vec![vec![Complex32::default(); hi + 1 - lo]; pairs.len()],
            bin_step_rad: 2.0 * PI * fs / n as f64,
            diffuse: params
                .diffuse_removal
                .then(|| diffuse_coherence(geometry, &pairs, lo..hi + 1, fs / n as f64)),
            auto: vec![vec![0.0; hi + 1 - lo]; channels],
            spectra: vec![vec![Complex32::default(); n]; channels],
            cross: vec![vec![Complex32::default(); hi + 1 - lo]; pairs.len()],
            buf: vec![Complex32::default(); m],
            gcc: vec![vec![0.0; m]; pairs.len()],
            scratch: vec![Complex32::default(); scratch_len],
        };
        l.grid_lags = grid.iter().flat_map(|&t| l.lags(t)).collect();
        Ok(l)
    }

    /// Number of channels (microphones) a window must have.
    pub fn channels(&self) -> usize {
        self.channels
    }

    /// Fractional correlation indices of every pair for azimuth `theta`.
    fn lags(&self, theta: f64) -> Vec<f32> {
        let a = self.geometry.arrival_s(theta);
        self.pairs
            .iter()
            .map(|&(i, j)| ((a[i] - a[j]) * self.lag_scale) as f32)
            .collect()
    }

    fn response_at(&self, lags: &[f32]) -> f64 {
        let m = self.m as f32;
        let mut s = 0.0f32;
        for (p, &lag) in lags.iter().enumerate() {
            let f = lag.rem_euclid(m);
            let i0 = f.floor() as usize % self.m;
            let i1 = (i0 + 1) % self.m;
            let w = f - f.floor();
            s += self.gcc[p][i0] * (1.0 - w) + self.gcc[p][i1] * w;
        }
        (s / lags.len() as f32) as f64
    }

    /// The steered response at `theta` evaluated exactly from the PHAT spectra (no lag
    /// interpolation): `mean_p Σ_k Re(Ĝ_p(k) e^{jω_k τ_p})`.
    fn response(&self, theta: f64) -> f64 {
        let a = self.geometry.arrival_s(theta);
        let lo = self.bins.start as f64;
        let mut s = 0.0;
        for (p, &(i, j)) in self.pairs.iter().enumerate() {
            let tau = a[i] - a[j];
            let (mut re, mut im) = (
                (lo * self.bin_step_rad * tau).cos(),
                (lo * self.bin_step_rad * tau).sin(),
            );
            let (sr, si) = (
                (self.bin_step_rad * tau).cos(),
                (self.bin_step_rad * tau).sin(),
            );
            for g in &self.phat[p] {
                s += g.re as f64 * re - g.im as f64 * im;
                (re, im) = (re * sr - im * si, re * si + im * sr);
            }
        }
        s / self.pairs.len() as f64
    }

    /// Direction of the dominant source in one window of interleaved samples (any length
    /// of at least one frame; channels as in the geometry).
    pub fn locate(&mut self, interleaved: &[i16]) -> Direction {
        let c = self.channels;
        let len = interleaved.len() / c;
        let rms = (interleaved
            .iter()
            .map(|&s| (s as f64) * (s as f64))
            .sum::<f64>()
            / interleaved.len().max(1) as f64)
            .sqrt();
        if len < self.frame_len || rms < self.min_rms {
            return Direction::default();
        }
        for x in self.cross.iter_mut() {
            x.iter_mut().for_each(|v| *v = Complex32::default());
        }
        if let Some(nf) = self.noise.as_mut() {
            nf.power
                .iter_mut()
                .for_each(|p| p.iter_mut().for_each(|v| *v = 0.0));
        }
        self.auto
            .iter_mut()
            .for_each(|p| p.iter_mut().for_each(|v| *v = 0.0));
        let mut start = 0;
        let mut frames = 0;
        while start + self.frame_len <= len {
            frames += 1;
            for ch in 0..c {
                let sp = &mut self.spectra[ch];
                for (i, v) in sp.iter_mut().enumerate() {
                    *v = Complex32::new(
                        interleaved[(start + i) * c + ch] as f32 * self.window[i],
                        0.0,
                    );
                }
                self.fft.process_with_scratch(sp, &mut self.scratch);
                for (k, p) in self.bins.clone().zip(self.auto[ch].iter_mut()) {
                    *p += sp[k].norm_sqr();
                }
            }
            for (p, &(i, j)) in self.pairs.iter().enumerate() {
                let (xi, xj) = (&self.spectra[i], &self.spectra[j]);
                for (k, acc) in self.bins.clone().zip(self.cross[p].iter_mut()) {
                    *acc += xi[k] * xj[k].conj();
                }
            }
            start += self.hop;
        }
        let scale = 1.0 / frames.max(1) as f32;
        self.auto
            .iter_mut()
            .for_each(|p| p.iter_mut().for_each(|v| *v *= scale));
        self.cross
            .iter_mut()
            .for_each(|p| p.iter_mut().for_each(|v| *v *= scale));
        if let Some(nf) = self.noise.as_mut() {
            nf.power.clone_from(&self.auto);
            nf.update(1);
            nf.subtract_csd(&self.pairs, &mut self.cross);
        }
        for (p, &(i, j)) in self.pairs.iter().enumerate() {
            self.buf.iter_mut().for_each(|v| *v = Complex32::default());
            let mut total = 0.0f32;
            for (b, (k, g)) in self.bins.clone().zip(self.cross[p].iter()).enumerate() {
                let mut w = match &self.noise {
                    Some(nf) => nf.floor + nf.gain[i][b] * nf.gain[j][b],
                    None => 1.0,
                };
                let g = match &self.diffuse {
                    Some(d) => {
                        let (z, direct) =
                            direct_part(*g, self.auto[i][b], self.auto[j][b], d[p][b]);
                        w *= direct * direct;
                        z
                    }
                    None => *g,
                };
                let mag = g.norm();
                if mag > 1e-20 && w > 0.0 {
                    self.buf[k] = g * (w / mag);
                    total += w;
                } else {
                    self.buf[k] = Complex32::default();
                }
            }
            let norm = if total > 0.0 { 1.0 / total } else { 0.0 };
            for (k, ph) in self.bins.clone().zip(self.phat[p].iter_mut()) {
                *ph = self.buf[k] * norm;
            }
            self.ifft
                .process_with_scratch(&mut self.buf, &mut self.scratch);
            for (o, v) in self.gcc[p].iter_mut().zip(self.buf.iter()) {
                *o = v.re * norm;
            }
        }
        let np = self.pairs.len();
        let resp: Vec<f64> = (0..self.grid.len())
            .map(|g| self.response_at(&self.grid_lags[g * np..(g + 1) * np]))
            .collect();
        let (best, _) =
            resp.iter().enumerate().fold(
                (0, &f64::NEG_INFINITY),
                |a, b| if b.1 > a.1 { b } else { a },
            );
        let mean = resp.iter().sum::<f64>() / resp.len() as f64;
        // golden-section refinement around the grid maximum
        let theta0 = self.grid[best];
        let (mut a, mut b) = (theta0 - self.step_rad, theta0 + self.step_rad);
        if !self.full_circle {
            a = a.max(self.grid[0]);
            b = b.min(self.grid[self.grid.len() - 1]);
        }
        let g = 0.618_033_988_75;
        let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
        let (mut f1, mut f2) = (self.response(x1), self.response(x2));
        for _ in 0..16 {
            if f1 < f2 {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + g * (b - a);
                f2 = self.response(x2);
            } else {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - g * (b - a);
                f1 = self.response(x1);
            }
        }
        let f0 = self.response(theta0);
        let (theta, peak_refined) = if f1.max(f2) > f0 {
            (if f1 > f2 { x1 } else { x2 }, f1.max(f2))
        } else {
            (theta0, f0)
        };
        let angle_rad = super::wrap(theta);
        let confidence = if mean < 1.0 {
            ((peak_refined - mean) / (1.0 - mean)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        Direction {
            angle_rad,
            beam_rad: nearest_beam(angle_rad),
            confidence,
        }
    }
}

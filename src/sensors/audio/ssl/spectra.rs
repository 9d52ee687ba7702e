//! The spectral statistics the localiser keeps beside its correlations: the stationary
//! noise floor (minimum statistics) with its Wiener gains and noise cross-spectra, the
//! diffuse field's coherence between microphones, and the direct part of a pair's
//! cross-spectrum by its coherent-to-diffuse ratio.

use std::f64::consts::PI;

use rustfft::num_complex::Complex32;

use super::super::geometry::{ArrayGeometry, SPEED_OF_SOUND_MPS};

/// The stationary noise floor of each channel and bin (minimum statistics over the last
/// windows) and the Wiener gains of the current window against it.
pub(super) struct NoiseFloor {
    /// Per-window mean power, per channel and band bin, newest last.
    pub(super) history: std::collections::VecDeque<Vec<Vec<f32>>>,
    pub(super) windows: usize,
    pub(super) factor: f32,
    pub(super) floor: f32,
    /// The current window's summed power (scratch, then kept in the history).
    pub(super) power: Vec<Vec<f32>>,
    pub(super) gain: Vec<Vec<f32>>,
    /// The noise floor of the current window, per channel and bin.
    pub(super) floor_power: Vec<Vec<f32>>,
    /// Noise cross-spectrum per pair and bin (per-frame scale), when subtracted.
    pub(super) csd: Option<Vec<Vec<Complex32>>>,
    pub(super) csd_smoothing: f32,
    pub(super) noise_only_ratio: f32,
}

impl NoiseFloor {
    /// Enters the current window's power into the history and computes its gains.
    pub(super) fn update(&mut self, frames: usize) {
        let scale = 1.0 / frames.max(1) as f32;
        self.power
            .iter_mut()
            .for_each(|p| p.iter_mut().for_each(|v| *v *= scale));
        let mut slot = if self.history.len() == self.windows {
            self.history.pop_front().unwrap_or_default()
        } else {
            Vec::new()
        };
        slot.clone_from(&self.power);
        self.history.push_back(slot);
        for (ch, gains) in self.gain.iter_mut().enumerate() {
            for (b, g) in gains.iter_mut().enumerate() {
                let now = self.power[ch][b];
                let min = self
                    .history
                    .iter()
                    .map(|w| w[ch][b])
                    .fold(f32::INFINITY, f32::min);
                let floor = self.factor * min;
                self.floor_power[ch][b] = floor;
                *g = if now > 0.0 {
                    (1.0 - floor / now).max(0.0)
                } else {
                    0.0
                };
            }
        }
    }

    /// Updates the noise cross-spectra with the noise-only bins of this window's
    /// cross-spectra `cross` (per-frame means), then subtracts them from `cross`.
    pub(super) fn subtract_csd(&mut self, pairs: &[(usize, usize)], cross: &mut [Vec<Complex32>]) {
        let Some(csd) = self.csd.as_mut() else {
            return;
        };
        let a = self.csd_smoothing;
        for b in 0..self.power[0].len() {
            let noise_only = (0..self.power.len())
                .all(|ch| self.power[ch][b] <= self.noise_only_ratio * self.floor_power[ch][b]);
            for (p, _) in pairs.iter().enumerate() {
                let g = cross[p][b];
                if noise_only {
                    csd[p][b] = csd[p][b] * a + g * (1.0 - a);
                }
                cross[p][b] = g - csd[p][b];
            }
        }
    }
}

/// Coherence of a spherically isotropic (diffuse) field between the microphones of each
/// pair, `sinc(ω d / c)`, for the band bins starting at `bins.start` spaced `bin_hz`.
pub(super) fn diffuse_coherence(
    geometry: &ArrayGeometry,
    pairs: &[(usize, usize)],
    bins: std::ops::Range<usize>,
    bin_hz: f64,
) -> Vec<Vec<f32>> {
    pairs
        .iter()
        .map(|&(i, j)| {
            let (a, b) = (geometry.mics[i], geometry.mics[j]);
            let d = ((a.x - b.x).powi(2) + (a.y - b.y).powi(2) + (a.z - b.z).powi(2)).sqrt();
            bins.clone()
                .map(|k| {
                    let x = 2.0 * PI * k as f64 * bin_hz * d / SPEED_OF_SOUND_MPS;
                    if x.abs() < 1e-9 {
                        1.0
                    } else {
                        (x.sin() / x) as f32
                    }
                })
                .collect()
        })
        .collect()
}

/// The direct (coherent) part of a pair's cross-spectrum `g` given the two channels' powers
/// and the diffuse field's coherence `gd`: the direction-independent CDR estimate of
/// Schwarz & Kellermann (2015) solves `|Γ (CDR + 1) − gd| = CDR` (the direct part has unit
/// coherence magnitude). Returns the direct part (its phase is what matters) and its share
/// of the power, `CDR / (CDR + 1)`.
pub(crate) fn direct_part(g: Complex32, pi: f32, pj: f32, gd: f32) -> (Complex32, f32) {
    let den = (pi * pj).sqrt();
    if den <= 0.0 {
        return (g, 0.0);
    }
    let a = g / den;
    let m = a.norm();
    if m < 1e-12 {
        return (g, 0.0);
    }
    let mc = m.min(0.999);
    let a = a * (mc / m);
    // (|Γ|² − 1) u² + 2 (1 − gd Re Γ) u + gd² − 1 = 0, u = CDR + 1 ≥ 1: the larger root.
    let qa = mc * mc - 1.0;
    let qb = 2.0 - 2.0 * gd * a.re;
    let qc = gd * gd - 1.0;
    let disc = (qb * qb - 4.0 * qa * qc).max(0.0);
    let u = (-qb - disc.sqrt()) / (2.0 * qa);
    let cdr = (u - 1.0).max(0.0);
    (a * (cdr + 1.0) - gd, cdr / (cdr + 1.0))
}

//! Pedestrian motion as an interacting multiple model (IMM) of two Kalman filters with the
//! same motion model and different process noise: *steady* walking (low noise, so the
//! estimate rides over the back-and-forth of the feet midpoint within each step) and
//! *manoeuvring* (high noise: starting, stopping, turning). Each scan the two filters are
//! mixed by their mode probabilities, predicted, updated with the same measurement, and the
//! probabilities re-weighted by how well each predicted it; the reported state is the
//! probability-weighted mean. Both filters keep the isotropic shared-axis covariance of
//! [`Kalman`], so mixing stays a 3×3 operation.

use super::kalman::Kalman;
use super::params::MotionModel;

/// Two-mode IMM estimate of one pedestrian.
#[derive(Debug, Clone, PartialEq)]
pub struct Imm {
    /// Steady and manoeuvring filters.
    pub modes: [Kalman; 2],
    /// Probability of each mode.
    pub prob: [f64; 2],
    /// Rate (per second) at which a pedestrian switches between steady walking and a
    /// manoeuvre.
    switch_rate: f64,
}

impl Imm {
    /// Both modes start at the same state (`Kalman::new` arguments) with process noises
    /// `q_steady` and `q_manoeuvre`; the manoeuvring mode is the likelier one at first (a new
    /// pedestrian has just started moving).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        model: MotionModel,
        q_steady: f64,
        q_manoeuvre: f64,
        switch_rate: f64,
        pos: [f64; 2],
        vel: [f64; 2],
        pos_sigma: f64,
        vel_sigma: f64,
        acc_sigma: f64,
    ) -> Self {
        let kf = |q| Kalman::new(model, q, pos, vel, pos_sigma, vel_sigma, acc_sigma);
        Self {
            modes: [kf(q_steady), kf(q_manoeuvre)],
            prob: [0.5, 0.5],
            switch_rate,
        }
    }

    fn mean(&self, f: impl Fn(&Kalman) -> [f64; 2]) -> [f64; 2] {
        let (a, b) = (f(&self.modes[0]), f(&self.modes[1]));
        let (pa, pb) = (self.prob[0], self.prob[1]);
        [pa * a[0] + pb * b[0], pa * a[1] + pb * b[1]]
    }

    pub fn pos(&self) -> [f64; 2] {
        self.mean(Kalman::pos)
    }
    pub fn vel(&self) -> [f64; 2] {
        self.mean(Kalman::vel)
    }
    pub fn acc(&self) -> [f64; 2] {
        self.mean(Kalman::acc)
    }
    /// Probability that the pedestrian is manoeuvring.
    pub fn manoeuvring(&self) -> f64 {
        self.prob[1]
    }

    /// Mixes the two modes and moves both `dt` seconds ahead.
    pub fn predict(&mut self, dt: f64) {
        if dt <= 0.0 {
            return;
        }
        let s = 0.5 * (1.0 - (-2.0 * self.switch_rate * dt).exp());
        let trans = [[1.0 - s, s], [s, 1.0 - s]];
        let mut mixed = self.modes.clone();
        let mut c = [0.0; 2];
        for j in 0..2 {
            c[j] = (0..2).map(|i| trans[i][j] * self.prob[i]).sum::<f64>();
            let w: [f64; 2] = [0, 1].map(|i| trans[i][j] * self.prob[i] / c[j].max(1e-300));
            let m = &mut mixed[j];
            for k in 0..3 {
                m.x[k] = w[0] * self.modes[0].x[k] + w[1] * self.modes[1].x[k];
                m.y[k] = w[0] * self.modes[0].y[k] + w[1] * self.modes[1].y[k];
            }
            for r in 0..3 {
                for cc in 0..3 {
                    let mut v = 0.0;
                    for (i, wi) in w.iter().enumerate() {
                        let src = &self.modes[i];
                        // Spread of the mode means, averaged over both axes (isotropic).
                        let dx = [src.x[r] - m.x[r], src.x[cc] - m.x[cc]];
                        let dy = [src.y[r] - m.y[r], src.y[cc] - m.y[cc]];
                        let spread = 0.5 * (dx[0] * dx[1] + dy[0] * dy[1]);
                        v += wi * (src.p[r][cc] + spread);
                    }
                    m.p[r][cc] = v;
                }
            }
        }
        self.modes = mixed;
        self.prob = c;
        for m in &mut self.modes {
            m.predict(dt);
        }
    }

    /// Updates both modes with a position measurement of noise `r_sigma` and re-weights them
    /// by their likelihood.
    pub fn update(&mut self, z: [f64; 2], r_sigma: f64) {
        let mut like = [0.0; 2];
        for (l, m) in like.iter_mut().zip(&self.modes) {
            let s = m.p[0][0] + r_sigma * r_sigma;
            *l = (-0.5 * m.mahalanobis2(z, r_sigma)).exp() / s;
        }
        let total = self.prob[0] * like[0] + self.prob[1] * like[1];
        if total > 1e-300 && total.is_finite() {
            self.prob = [
                self.prob[0] * like[0] / total,
                self.prob[1] * like[1] / total,
            ];
        }
        for m in &mut self.modes {
            m.update(z, r_sigma);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn imm() -> Imm {
        Imm::new(
            MotionModel::ConstantVelocity,
            0.1,
            8.0,
            0.5,
            [0.0, 0.0],
            [1.0, 0.0],
            0.05,
            0.3,
            0.0,
        )
    }

    #[test]
    fn a_steady_walk_is_steady_and_a_sharp_turn_a_manoeuvre() {
        let mut f = imm();
        let mut alone = f.modes[0].clone();
        let dt = 0.08;
        let mut p = [0.0, 0.0];
        for _ in 0..50 {
            p[0] += 1.0 * dt;
            f.predict(dt);
            f.update(p, 0.05);
            alone.predict(dt);
            alone.update(p, 0.05);
        }
        let steady = f.manoeuvring();
        assert!(steady < 0.2, "{:?}", f.prob);
        let v = f.vel();
        assert!((v[0] - 1.0).abs() < 0.03 && v[1].abs() < 0.03, "{v:?}");
        // A right-angle turn: the manoeuvre mode gains weight and the estimate follows the
        // new velocity (0, 1) faster than the steady filter alone.
        let (mut e_imm, mut e_alone) = (0.0, 0.0);
        for _ in 0..8 {
            p[1] += 1.0 * dt;
            f.predict(dt);
            f.update(p, 0.05);
            alone.predict(dt);
            alone.update(p, 0.05);
            let err = |v: [f64; 2]| v[0].powi(2) + (v[1] - 1.0).powi(2);
            e_imm += err(f.vel());
            e_alone += err(alone.vel());
        }
        assert!(f.manoeuvring() > steady + 0.1, "{steady} -> {:?}", f.prob);
        assert!(e_imm < 0.8 * e_alone, "{e_imm} vs {e_alone}");
        // Probabilities stay a distribution.
        assert!((f.prob[0] + f.prob[1] - 1.0).abs() < 1e-9);
    }

    #[test]
    fn mixing_equal_modes_changes_nothing_but_the_prediction() {
        let mut a = imm();
        a.modes[1] = a.modes[0].clone();
        let mut single = a.modes[0].clone();
        a.predict(0.08);
        single.predict(0.08);
        assert!((a.pos()[0] - single.pos()[0]).abs() < 1e-12);
        assert!((a.modes[0].p[0][0] - single.p[0][0]).abs() < 1e-12);
    }
}

//! A planar Kalman filter for one moving point (a foot or a pedestrian): per axis the state
//! is position, speed and acceleration, under a constant-velocity or constant-acceleration
//! model with continuous white-noise process noise, and positions are measured with an
//! isotropic noise. Because both axes share the same dynamics and the same measurement
//! noise, they share one 3×3 covariance, which keeps the filter cheap (no matrix inverse).

use super::params::MotionModel;

type M3 = [[f64; 3]; 3];

/// State and covariance of one tracked point.
#[derive(Debug, Clone, PartialEq)]
pub struct Kalman {
    model: MotionModel,
    /// Process noise power spectral density (m²/s³ for constant velocity, m²/s⁵ for
    /// constant acceleration).
    q: f64,
    /// [position, speed, acceleration] along x and along y.
    pub x: [f64; 3],
    pub y: [f64; 3],
    /// Covariance shared by both axes.
    pub p: M3,
}

impl Kalman {
    /// Starts at `pos` with speed `vel`; `pos_sigma`, `vel_sigma` and `acc_sigma` are the
    /// initial standard deviations.
    pub fn new(
        model: MotionModel,
        q: f64,
        pos: [f64; 2],
        vel: [f64; 2],
        pos_sigma: f64,
        vel_sigma: f64,
        acc_sigma: f64,
    ) -> Self {
        let acc_var = if model == MotionModel::ConstantAcceleration {
            acc_sigma * acc_sigma
        } else {
            0.0
        };
        Self {
            model,
            q,
            x: [pos[0], vel[0], 0.0],
            y: [pos[1], vel[1], 0.0],
            p: [
                [pos_sigma * pos_sigma, 0.0, 0.0],
                [0.0, vel_sigma * vel_sigma, 0.0],
                [0.0, 0.0, acc_var],
            ],
        }
    }

    pub fn pos(&self) -> [f64; 2] {
        [self.x[0], self.y[0]]
    }
    pub fn vel(&self) -> [f64; 2] {
        [self.x[1], self.y[1]]
    }
    pub fn acc(&self) -> [f64; 2] {
        [self.x[2], self.y[2]]
    }
    /// Variance of the position along one axis.
    pub fn pos_var(&self) -> f64 {
        self.p[0][0]
    }

    /// Moves the state `dt` seconds ahead.
    pub fn predict(&mut self, dt: f64) {
        if dt <= 0.0 {
            return;
        }
        let (f, q) = self.transition(dt);
        self.x = mul_v(&f, &self.x);
        self.y = mul_v(&f, &self.y);
        let fp = mul(&f, &self.p);
        let mut p = mul_t(&fp, &f);
        for (r, row) in p.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v += q[r][c];
            }
        }
        self.p = p;
    }

    /// Squared Mahalanobis distance of a position measurement with noise sigma `r_sigma`
    /// (summed over both axes, so 2 degrees of freedom).
    pub fn mahalanobis2(&self, z: [f64; 2], r_sigma: f64) -> f64 {
        let s = self.p[0][0] + r_sigma * r_sigma;
        let (dx, dy) = (z[0] - self.x[0], z[1] - self.y[0]);
        (dx * dx + dy * dy) / s
    }

    /// Corrects the state with a position measurement of noise sigma `r_sigma`.
    pub fn update(&mut self, z: [f64; 2], r_sigma: f64) {
        let s = self.p[0][0] + r_sigma * r_sigma;
        let k = [self.p[0][0] / s, self.p[1][0] / s, self.p[2][0] / s];
        let (ix, iy) = (z[0] - self.x[0], z[1] - self.y[0]);
        for i in 0..3 {
            self.x[i] += k[i] * ix;
            self.y[i] += k[i] * iy;
        }
        let row0 = self.p[0];
        for (r, row) in self.p.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v -= k[r] * row0[c];
            }
        }
        // Keep the covariance symmetric against rounding.
        for r in 0..3 {
            for c in 0..r {
                let m = 0.5 * (self.p[r][c] + self.p[c][r]);
                self.p[r][c] = m;
                self.p[c][r] = m;
            }
        }
    }

    fn transition(&self, dt: f64) -> (M3, M3) {
        let q = self.q;
        match self.model {
            MotionModel::ConstantVelocity => (
                [[1.0, dt, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]],
                [
                    [q * dt.powi(3) / 3.0, q * dt * dt / 2.0, 0.0],
                    [q * dt * dt / 2.0, q * dt, 0.0],
                    [0.0, 0.0, 0.0],
                ],
            ),
            MotionModel::ConstantAcceleration => (
                [[1.0, dt, dt * dt / 2.0], [0.0, 1.0, dt], [0.0, 0.0, 1.0]],
                [
                    [
                        q * dt.powi(5) / 20.0,
                        q * dt.powi(4) / 8.0,
                        q * dt.powi(3) / 6.0,
                    ],
                    [
                        q * dt.powi(4) / 8.0,
                        q * dt.powi(3) / 3.0,
                        q * dt * dt / 2.0,
                    ],
                    [q * dt.powi(3) / 6.0, q * dt * dt / 2.0, q * dt],
                ],
            ),
        }
    }
}

fn mul_v(a: &M3, v: &[f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|r| a[r][0] * v[0] + a[r][1] * v[1] + a[r][2] * v[2])
}

fn mul(a: &M3, b: &M3) -> M3 {
    let mut o = [[0.0; 3]; 3];
    for r in 0..3 {
        for c in 0..3 {
            o[r][c] = (0..3).map(|k| a[r][k] * b[k][c]).sum();
        }
    }
    o
}

/// `a · bᵀ`.
fn mul_t(a: &M3, b: &M3) -> M3 {
    let mut o = [[0.0; 3]; 3];
    for r in 0..3 {
        for c in 0..3 {
            o[r][c] = (0..3).map(|k| a[r][k] * b[c][k]).sum();
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_velocity_converges_on_a_straight_walk() {
        let mut kf = Kalman::new(
            MotionModel::ConstantVelocity,
            0.5,
            [0.0, 0.0],
            [0.0, 0.0],
            0.05,
            1.0,
            0.0,
        );
        let dt = 0.08;
        for k in 1..60 {
            kf.predict(dt);
            let t = k as f64 * dt;
            kf.update([1.2 * t, -0.5 * t], 0.02);
        }
        let v = kf.vel();
        assert!(
            (v[0] - 1.2).abs() < 0.02 && (v[1] + 0.5).abs() < 0.02,
            "{v:?}"
        );
        assert_eq!(kf.acc(), [0.0, 0.0]);
    }

    #[test]
    fn constant_acceleration_recovers_the_acceleration() {
        let mut kf = Kalman::new(
            MotionModel::ConstantAcceleration,
            0.1,
            [0.0, 0.0],
            [0.0, 0.0],
            0.05,
            1.0,
            2.0,
        );
        let dt = 0.08;
        for k in 1..100 {
            kf.predict(dt);
            let t = k as f64 * dt;
            kf.update([0.5 * 0.6 * t * t, 0.3 * t], 0.005);
        }
        let (v, a) = (kf.vel(), kf.acc());
        let t = 99.0 * dt;
        assert!((v[0] - 0.6 * t).abs() < 0.05, "{v:?}");
        assert!((a[0] - 0.6).abs() < 0.05 && a[1].abs() < 0.05, "{a:?}");
    }

    #[test]
    fn update_shrinks_the_position_variance_by_the_textbook_gain() {
        let mut kf = Kalman::new(
            MotionModel::ConstantVelocity,
            1.0,
            [0.0, 0.0],
            [0.0, 0.0],
            0.1,
            1.0,
            0.0,
        );
        // P00 = 0.01, R = 0.01 -> gain 0.5, posterior 0.005, estimate halfway.
        kf.update([0.2, -0.2], 0.1);
        assert!((kf.pos()[0] - 0.1).abs() < 1e-12 && (kf.pos()[1] + 0.1).abs() < 1e-12);
        assert!((kf.pos_var() - 0.005).abs() < 1e-12);
        assert!((kf.mahalanobis2([0.1 + 0.1, -0.1], 0.0) - 0.01 / 0.005).abs() < 1e-9);
    }
}

//! Microphone-array geometry: positions in the array's frame, the far-field delay of each
//! microphone for a source azimuth, and whether the array resolves the full circle.
//!
//! Axes are those of the Kinect SDK: x to the array's left (seen from behind the array,
//! looking where it looks), y up, z forward. The azimuth θ is measured in the horizontal
//! x–z plane from +z toward +x: the source direction is (sin θ, 0, cos θ), so θ > 0 is to
//! the array's left, counter-clockwise seen from above, the same as a ROS bearing in the
//! `kinect` frame.

use crate::config::ParamError;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::AudioError;

/// Speed of sound used for the delays, m/s (dry air at 20 °C).
pub const SPEED_OF_SOUND_MPS: f64 = 343.0;

/// One microphone, metres in the array frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mic {
    pub x: f64,
    #[serde(default)]
    pub y: f64,
    #[serde(default)]
    pub z: f64,
}

/// An array: microphones in channel order.
///
/// TOML form (`engage audio --array FILE.toml`):
/// ```toml
/// name = "my-array"        # optional
/// [[mic]]
/// x = 0.05                 # metres; y and z default to 0
/// [[mic]]
/// x = -0.05
/// z = 0.03
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArrayGeometry {
    #[serde(default)]
    pub name: String,
    #[serde(rename = "mic")]
    pub mics: Vec<Mic>,
}

/// Which azimuths an array can tell apart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Coverage {
    /// Collinear microphones (in the horizontal plane): a half circle, from
    /// `start_rad` to `start_rad + π` (−90°..+90° for an array along x).
    HalfCircle { start_rad: f64 },
    /// Non-collinear: the full circle (−180°, 180°].
    FullCircle,
}

impl Default for ArrayGeometry {
    fn default() -> Self {
        Self::kinect_v1()
    }
}

impl ArrayGeometry {
    /// The Kinect v1 array: four microphones on the SDK x axis at +113, −36, −76, −113 mm,
    /// in channel order.
    pub fn kinect_v1() -> Self {
        Self {
            name: "kinect".into(),
            mics: [0.113, -0.036, -0.076, -0.113]
                .iter()
                .map(|&x| Mic { x, y: 0.0, z: 0.0 })
                .collect(),
        }
    }

    /// Reads and checks a geometry TOML file.
    pub fn from_toml_file(path: &Path) -> Result<Self, AudioError> {
        let bad = |e: crate::config::ConfigError| AudioError::Geometry(e.to_string());
        let g: Self =
            crate::config::parse(path, &crate::config::read(path).map_err(bad)?).map_err(bad)?;
        g.check()
            .map_err(|e| AudioError::Geometry(format!("{}: {e}", path.display())))?;
        Ok(g)
    }

    /// At least two microphones, finite positions, not all in one horizontal point.
    pub fn check(&self) -> Result<(), ParamError> {
        if self.mics.len() < 2 {
            return Err(ParamError::new(
                "geometry.mic (count)",
                self.mics.len(),
                "must be at least 2 (the array needs at least 2 microphones)",
            ));
        }
        for (i, m) in self.mics.iter().enumerate() {
            if !(m.x.is_finite() && m.y.is_finite() && m.z.is_finite()) {
                return Err(ParamError::new(
                    format!("geometry.mic[{i}]"),
                    format!("({}, {}, {})", m.x, m.y, m.z),
                    "must be a finite position",
                ));
            }
        }
        if self.aperture_m() < 1e-3 {
            return Err(ParamError::new("geometry.aperture_m", self.aperture_m(), "must be at least 0.001 (the microphones are less than 1 mm apart in the horizontal plane)"));
        }
        Ok(())
    }

    /// Largest horizontal distance between two microphones, metres.
    pub fn aperture_m(&self) -> f64 {
        let mut best: f64 = 0.0;
        for a in &self.mics {
            for b in &self.mics {
                best = best.max((a.x - b.x).hypot(a.z - b.z));
            }
        }
        best
    }

    /// Whether the horizontal projections are collinear (within 1 mm of a line) and so
    /// which azimuths the array resolves.
    pub fn coverage(&self) -> Coverage {
        let n = self.mics.len() as f64;
        let (mx, mz) = (
            self.mics.iter().map(|m| m.x).sum::<f64>() / n,
            self.mics.iter().map(|m| m.z).sum::<f64>() / n,
        );
        let (mut sxx, mut sxz, mut szz) = (0.0, 0.0, 0.0);
        for m in &self.mics {
            let (dx, dz) = (m.x - mx, m.z - mz);
            sxx += dx * dx;
            sxz += dx * dz;
            szz += dz * dz;
        }
        // principal axis of the 2×2 scatter matrix
        let angle = 0.5 * (2.0 * sxz).atan2(sxx - szz);
        let (ax, az) = (angle.cos(), angle.sin());
        let off_axis = self
            .mics
            .iter()
            .map(|m| ((m.x - mx) * az - (m.z - mz) * ax).abs())
            .fold(0.0, f64::max);
        if off_axis > 1e-3 {
            return Coverage::FullCircle;
        }
        // canonical axis direction: toward +z, or +x when the axis is along x
        let (ax, az) = if az < -1e-12 || (az.abs() <= 1e-12 && ax < 0.0) {
            (-ax, -az)
        } else {
            (ax, az)
        };
        let axis_az = ax.atan2(az); // azimuth of the axis direction
        Coverage::HalfCircle {
            start_rad: axis_az - std::f64::consts::PI,
        }
    }

    /// Arrival time of a far-field wave from azimuth `theta_rad` at each microphone,
    /// relative to the array origin, seconds (negative = earlier than the origin).
    pub fn arrival_s(&self, theta_rad: f64) -> Vec<f64> {
        let (ux, uz) = (theta_rad.sin(), theta_rad.cos());
        self.mics
            .iter()
            .map(|m| -(m.x * ux + m.z * uz) / SPEED_OF_SOUND_MPS)
            .collect()
    }
}

//! Planar poses of the laser: its mount on the robot (from `/tf_static`, projected onto the
//! floor plane so that a tilted or upside-down laser still maps correctly) and the robot's
//! pose in the odometry frame at any scan time (interpolated between odometry messages, or
//! between the `odom → base_link` transforms of `/tf`, whatever the base is called, when a
//! recording has no odometry topic, as many ROS 1 recordings do).

use crate::recording::msgs::{Header, Odometry, Transform, TransformStamped};
use crate::recording::topics::frame;
use crate::recording::Stamped;

/// Picks the robot's odometry out of the transforms of `/tf`: the `odom → base` transforms,
/// the base being the first child of `odom` seen (`base_link` or `base_footprint` in most
/// recordings, but any name: in a tf tree the robot is the odometry frame's child).
#[derive(Debug, Clone, Default)]
pub struct TfOdometry {
    base: Option<String>,
}

impl TfOdometry {
    /// The robot's pose as odometry when `t` is an `odom → base` transform: stamped with its
    /// header stamp, no twist.
    pub fn take(&mut self, t: &TransformStamped) -> Option<Stamped<Odometry>> {
        let norm = |s: &str| s.trim_start_matches('/').to_string();
        if norm(&t.header.frame_id) != frame::ODOM {
            return None;
        }
        let child = norm(&t.child_frame_id);
        if self.base.get_or_insert_with(|| child.clone()) != &child {
            return None;
        }
        Some(Stamped {
            time_nanos: t.header.stamp_nanos,
            msg: Odometry {
                header: Header::new(t.header.stamp_nanos, frame::ODOM),
                child_frame_id: child,
                pose: t.transform,
                twist: [0.0; 6],
            },
        })
    }
}

/// The odometry carried by a recording's transforms (see [`TfOdometry`]), in time order.
pub fn odometry_from_tf(transforms: &[TransformStamped]) -> Vec<Stamped<Odometry>> {
    let mut tf = TfOdometry::default();
    let mut out: Vec<Stamped<Odometry>> = transforms.iter().filter_map(|t| tf.take(t)).collect();
    out.sort_by_key(|o| o.time_nanos);
    out
}

/// A planar affine map `p ↦ A p + t` (a rigid motion, or a projected 3-D rotation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Affine2 {
    pub a: [[f64; 2]; 2],
    pub t: [f64; 2],
}

impl Affine2 {
    pub const IDENTITY: Affine2 = Affine2 {
        a: [[1.0, 0.0], [0.0, 1.0]],
        t: [0.0, 0.0],
    };

    /// The rigid motion of yaw `yaw` then translation `(x, y)`.
    pub fn from_xy_yaw(x: f64, y: f64, yaw: f64) -> Self {
        let (s, c) = yaw.sin_cos();
        Self {
            a: [[c, -s], [s, c]],
            t: [x, y],
        }
    }

    /// The floor-plane part of a 3-D transform: the images of the child's x and y axes
    /// projected on the parent's x-y plane, and the translation's x and y.
    pub fn from_transform(tf: &Transform) -> Self {
        let o = tf.apply([0.0, 0.0, 0.0]);
        let ex = tf.apply([1.0, 0.0, 0.0]);
        let ey = tf.apply([0.0, 1.0, 0.0]);
        Self {
            a: [[ex[0] - o[0], ey[0] - o[0]], [ex[1] - o[1], ey[1] - o[1]]],
            t: [o[0], o[1]],
        }
    }

    pub fn apply(&self, p: [f64; 2]) -> [f64; 2] {
        [
            self.a[0][0] * p[0] + self.a[0][1] * p[1] + self.t[0],
            self.a[1][0] * p[0] + self.a[1][1] * p[1] + self.t[1],
        ]
    }

    /// Applies the linear part only (for velocities).
    pub fn apply_vec(&self, v: [f64; 2]) -> [f64; 2] {
        [
            self.a[0][0] * v[0] + self.a[0][1] * v[1],
            self.a[1][0] * v[0] + self.a[1][1] * v[1],
        ]
    }

    /// `self ∘ other`: first `other`, then `self`.
    pub fn compose(&self, other: &Affine2) -> Affine2 {
        let a = self.a;
        let b = other.a;
        Affine2 {
            a: [
                [
                    a[0][0] * b[0][0] + a[0][1] * b[1][0],
                    a[0][0] * b[0][1] + a[0][1] * b[1][1],
                ],
                [
                    a[1][0] * b[0][0] + a[1][1] * b[1][0],
                    a[1][0] * b[0][1] + a[1][1] * b[1][1],
                ],
            ],
            t: self.apply(other.t),
        }
    }

    /// The inverse map; `None` when the linear part is singular (a laser scanning vertically).
    pub fn inverse(&self) -> Option<Affine2> {
        let [[a, b], [c, d]] = self.a;
        let det = a * d - b * c;
        if det.abs() < 1e-9 {
            return None;
        }
        let inv = [[d / det, -b / det], [-c / det, a / det]];
        let t = [
            -(inv[0][0] * self.t[0] + inv[0][1] * self.t[1]),
            -(inv[1][0] * self.t[0] + inv[1][1] * self.t[1]),
        ];
        Some(Affine2 { a: inv, t })
    }
}

/// The robot's planar pose in the odometry frame over time.
#[derive(Debug, Clone, Default)]
pub struct OdomTrack {
    times: Vec<i64>,
    poses: Vec<(f64, f64, f64)>,
}

impl OdomTrack {
    /// From odometry messages sorted by time (messages with a non-finite pose are dropped).
    pub fn new(odom: &[Stamped<Odometry>]) -> Self {
        let mut t = OdomTrack::default();
        for m in odom {
            let p = &m.msg.pose;
            let yaw = p.yaw();
            if p.translation[0].is_finite() && p.translation[1].is_finite() && yaw.is_finite() {
                t.times.push(m.time_nanos);
                t.poses.push((p.translation[0], p.translation[1], yaw));
            }
        }
        t
    }

    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Robot (base) to odometry map at `time_nanos`: linear interpolation of position and
    /// shortest-arc interpolation of yaw between the surrounding messages, held constant
    /// before the first and after the last message. Identity when there is no odometry.
    pub fn at(&self, time_nanos: i64) -> Affine2 {
        let n = self.times.len();
        if n == 0 {
            return Affine2::IDENTITY;
        }
        let i = self.times.partition_point(|&t| t <= time_nanos);
        let (x, y, yaw) = if i == 0 {
            self.poses[0]
        } else if i == n {
            self.poses[n - 1]
        } else {
            let (t0, t1) = (self.times[i - 1], self.times[i]);
            let w = if t1 > t0 {
                (time_nanos - t0) as f64 / (t1 - t0) as f64
            } else {
                0.0
            };
            let (a, b) = (self.poses[i - 1], self.poses[i]);
            let mut dyaw = b.2 - a.2;
            dyaw = (dyaw + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            (a.0 + w * (b.0 - a.0), a.1 + w * (b.1 - a.1), a.2 + w * dyaw)
        };
        Affine2::from_xy_yaw(x, y, yaw)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::recording::msgs::Header;

    #[test]
    fn the_odometry_of_tf_is_the_first_child_of_odom() {
        let tf = |parent: &str, child: &str, t: i64| TransformStamped {
            header: Header::new(t, parent),
            child_frame_id: child.into(),
            transform: Transform::from_xyz_yaw([t as f64, 0.0, 0.0], 0.0),
        };
        let all = [
            tf("base", "laser", 0),
            tf("/odom", "/base", 2),
            tf("odom", "other", 3),
            tf("odom", "base", 1),
            tf("map", "odom", 4),
        ];
        let odom = odometry_from_tf(&all);
        let got: Vec<(i64, &str)> = odom
            .iter()
            .map(|o| (o.time_nanos, o.msg.child_frame_id.as_str()))
            .collect();
        assert_eq!(got, [(1, "base"), (2, "base")]);
        assert_eq!(odom[1].msg.pose.translation[0], 2.0);
    }

    #[test]
    fn mount_of_an_upside_down_laser_mirrors_y() {
        // Roll of pi: quaternion (1, 0, 0, 0).
        let tf = Transform {
            translation: [0.2, 0.0, 0.2],
            rotation: [1.0, 0.0, 0.0, 0.0],
        };
        let m = Affine2::from_transform(&tf);
        let p = m.apply([1.0, 0.5]);
        assert!(
            (p[0] - 1.2).abs() < 1e-12 && (p[1] + 0.5).abs() < 1e-12,
            "{p:?}"
        );
        let back = m.inverse().unwrap().apply(p);
        assert!((back[0] - 1.0).abs() < 1e-12 && (back[1] - 0.5).abs() < 1e-12);
    }

    #[test]
    fn odometry_interpolates_across_the_yaw_wrap() {
        let msg = |t: i64, x: f64, yaw: f64| Stamped {
            time_nanos: t,
            msg: Odometry {
                header: Header::new(t, "odom"),
                child_frame_id: "base_link".into(),
                pose: Transform::from_xyz_yaw([x, 0.0, 0.0], yaw),
                twist: [0.0; 6],
            },
        };
        let pi = std::f64::consts::PI;
        let odom = OdomTrack::new(&[msg(0, 0.0, pi - 0.1), msg(100, 1.0, -pi + 0.1)]);
        let m = odom.at(50);
        let yaw = m.a[1][0].atan2(m.a[0][0]);
        assert!((yaw.abs() - pi).abs() < 1e-9, "{yaw}");
        assert!((m.t[0] - 0.5).abs() < 1e-12);
        assert_eq!(odom.at(1000).t, [1.0, 0.0]);
        assert_eq!(OdomTrack::default().at(5), Affine2::IDENTITY);
    }
}

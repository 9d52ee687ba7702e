//! Messages of the robot itself: tablet touches, static transforms and odometry.

use super::{with_deps, Header, RosMessage, HEADER_DEF, TIME_DEF};
use crate::recording::cdr::{CdrError, CdrReader, CdrWriter};

/// `engage_msgs/msg/Touch`: one touch on the robot's tablet.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Touch {
    pub header: Header,
    /// Screen position, normalised to [0, 1] from the top-left corner.
    pub x: f32,
    pub y: f32,
}

impl RosMessage for Touch {
    const SCHEMA_NAME: &'static str = "engage_msgs/msg/Touch";
    fn definition() -> String {
        with_deps(
            "# A touch on the tablet; x, y normalised to [0, 1] from the top-left corner\nstd_msgs/Header header\nfloat32 x\nfloat32 y\n",
            &[HEADER_DEF, TIME_DEF],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.header.write(&mut w);
        w.f32(self.x);
        w.f32(self.y);
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        Ok(Self {
            header: Header::read(&mut r)?,
            x: r.f32()?,
            y: r.f32()?,
        })
    }
}

/// A rigid transform: translation in metres, rotation as a unit quaternion (x, y, z, w).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform {
    pub translation: [f64; 3],
    pub rotation: [f64; 4],
}

impl Default for Transform {
    fn default() -> Self {
        Self {
            translation: [0.0; 3],
            rotation: [0.0, 0.0, 0.0, 1.0],
        }
    }
}

impl Transform {
    /// A transform from a translation and a rotation about z (yaw, radians).
    pub fn from_xyz_yaw(translation: [f64; 3], yaw_rad: f64) -> Self {
        let h = yaw_rad / 2.0;
        Self {
            translation,
            rotation: [0.0, 0.0, h.sin(), h.cos()],
        }
    }
    /// Rotation about z, radians.
    pub fn yaw(&self) -> f64 {
        let [x, y, z, w] = self.rotation;
        (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z))
    }
    /// Rotation about y (pitch), radians.
    pub fn pitch(&self) -> f64 {
        let [x, y, z, w] = self.rotation;
        (2.0 * (w * y - z * x)).clamp(-1.0, 1.0).asin()
    }
    /// Applies the transform to a point of the child frame, giving the parent frame.
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let [qx, qy, qz, qw] = self.rotation;
        // v' = v + 2w (q x v) + 2 q x (q x v)
        let q = [qx, qy, qz];
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let t = cross(q, p).map(|c| 2.0 * c);
        let u = cross(q, t);
        [
            p[0] + qw * t[0] + u[0] + self.translation[0],
            p[1] + qw * t[1] + u[1] + self.translation[1],
            p[2] + qw * t[2] + u[2] + self.translation[2],
        ]
    }
    /// Inverse of [`Transform::apply`]: a point of the parent frame in the child frame.
    pub fn apply_inverse(&self, p: [f64; 3]) -> [f64; 3] {
        let [x, y, z, w] = self.rotation;
        let conjugate = Transform {
            translation: [0.0; 3],
            rotation: [-x, -y, -z, w],
        };
        conjugate.apply([
            p[0] - self.translation[0],
            p[1] - self.translation[1],
            p[2] - self.translation[2],
        ])
    }
}

/// `geometry_msgs/msg/TransformStamped`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TransformStamped {
    pub header: Header,
    pub child_frame_id: String,
    pub transform: Transform,
}

/// `tf2_msgs/msg/TFMessage`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TfMessage {
    pub transforms: Vec<TransformStamped>,
}

const VECTOR3_DEF: (&str, &str) = ("geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n");
const QUAT_DEF: (&str, &str) = (
    "geometry_msgs/Quaternion",
    "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n",
);

fn write_f64s(w: &mut CdrWriter, v: &[f64]) {
    for &x in v {
        w.f64(x);
    }
}

fn read_f64s<const N: usize>(r: &mut CdrReader) -> Result<[f64; N], CdrError> {
    let mut out = [0.0; N];
    for o in out.iter_mut() {
        *o = r.f64()?;
    }
    Ok(out)
}

impl RosMessage for TfMessage {
    const SCHEMA_NAME: &'static str = "tf2_msgs/msg/TFMessage";
    fn definition() -> String {
        with_deps(
            "geometry_msgs/TransformStamped[] transforms\n",
            &[
                (
                    "geometry_msgs/TransformStamped",
                    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n",
                ),
                (
                    "geometry_msgs/Transform",
                    "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n",
                ),
                QUAT_DEF,
                VECTOR3_DEF,
                HEADER_DEF,
                TIME_DEF,
            ],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        w.seq_len(self.transforms.len());
        for t in &self.transforms {
            t.header.write(&mut w);
            w.string(&t.child_frame_id);
            write_f64s(&mut w, &t.transform.translation);
            write_f64s(&mut w, &t.transform.rotation);
        }
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        let n = r.seq_len(10_000)?;
        let mut transforms = Vec::with_capacity(n);
        for _ in 0..n {
            let header = Header::read(&mut r)?;
            let child_frame_id = r.string()?;
            let translation = read_f64s::<3>(&mut r)?;
            let rotation = read_f64s::<4>(&mut r)?;
            transforms.push(TransformStamped {
                header,
                child_frame_id,
                transform: Transform {
                    translation,
                    rotation,
                },
            });
        }
        Ok(Self { transforms })
    }
    fn decode_ros1(payload: &[u8]) -> Option<Result<Self, CdrError>> {
        Some(crate::recording::ros1::decode_tf_message(payload))
    }
}

/// `nav_msgs/msg/Odometry` (covariances are carried but unused).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Odometry {
    pub header: Header,
    pub child_frame_id: String,
    /// Pose of the robot base in the odometry frame.
    pub pose: Transform,
    /// Linear (x, y, z) then angular (x, y, z) velocity in the base frame.
    pub twist: [f64; 6],
}

impl RosMessage for Odometry {
    const SCHEMA_NAME: &'static str = "nav_msgs/msg/Odometry";
    fn definition() -> String {
        with_deps(
            "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist\n",
            &[
                ("geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist twist\nfloat64[36] covariance\n"),
                ("geometry_msgs/Twist", "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n"),
                VECTOR3_DEF,
                ("geometry_msgs/PoseWithCovariance", "geometry_msgs/Pose pose\nfloat64[36] covariance\n"),
                ("geometry_msgs/Pose", "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n"),
                QUAT_DEF,
                ("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"),
                HEADER_DEF,
                TIME_DEF,
            ],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.header.write(&mut w);
        w.string(&self.child_frame_id);
        write_f64s(&mut w, &self.pose.translation);
        write_f64s(&mut w, &self.pose.rotation);
        write_f64s(&mut w, &[0.0; 36]);
        write_f64s(&mut w, &self.twist);
        write_f64s(&mut w, &[0.0; 36]);
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        let header = Header::read(&mut r)?;
        let child_frame_id = r.string()?;
        let translation = read_f64s::<3>(&mut r)?;
        let rotation = read_f64s::<4>(&mut r)?;
        let _ = read_f64s::<36>(&mut r)?;
        let twist = read_f64s::<6>(&mut r)?;
        let _ = read_f64s::<36>(&mut r)?;
        Ok(Self {
            header,
            child_frame_id,
            pose: Transform {
                translation,
                rotation,
            },
            twist,
        })
    }
    fn decode_ros1(payload: &[u8]) -> Option<Result<Self, CdrError>> {
        Some(crate::recording::ros1::decode_odometry(payload))
    }
}

//! The message types of an engage recording, mirroring their ROS 2 `.msg` definitions.
//!
//! Each type knows its schema name, its `ros2msg` definition text (with dependent types
//! appended the way `ros2 bag` writes them) and how to encode and decode itself as CDR.

use super::cdr::{CdrError, CdrReader, CdrWriter};

/// Number of joints in a Kinect v1 skeleton.
pub const KINECT_JOINTS: usize = 20;

/// Kinect v1 joint names in SDK order (`NUI_SKELETON_POSITION_INDEX`).
pub const KINECT_JOINT_NAMES: [&str; KINECT_JOINTS] = [
    "HipCenter",
    "Spine",
    "ShoulderCenter",
    "Head",
    "ShoulderLeft",
    "ElbowLeft",
    "WristLeft",
    "HandLeft",
    "ShoulderRight",
    "ElbowRight",
    "WristRight",
    "HandRight",
    "HipLeft",
    "KneeLeft",
    "AnkleLeft",
    "FootLeft",
    "HipRight",
    "KneeRight",
    "AnkleRight",
    "FootRight",
];

/// Index of a Kinect v1 joint, in SDK order.
#[allow(missing_docs)]
pub mod joint {
    pub const HIP_CENTER: usize = 0;
    pub const SPINE: usize = 1;
    pub const SHOULDER_CENTER: usize = 2;
    pub const HEAD: usize = 3;
    pub const SHOULDER_LEFT: usize = 4;
    pub const ELBOW_LEFT: usize = 5;
    pub const WRIST_LEFT: usize = 6;
    pub const HAND_LEFT: usize = 7;
    pub const SHOULDER_RIGHT: usize = 8;
    pub const ELBOW_RIGHT: usize = 9;
    pub const WRIST_RIGHT: usize = 10;
    pub const HAND_RIGHT: usize = 11;
    pub const HIP_LEFT: usize = 12;
    pub const KNEE_LEFT: usize = 13;
    pub const ANKLE_LEFT: usize = 14;
    pub const FOOT_LEFT: usize = 15;
    pub const HIP_RIGHT: usize = 16;
    pub const KNEE_RIGHT: usize = 17;
    pub const ANKLE_RIGHT: usize = 18;
    pub const FOOT_RIGHT: usize = 19;
}

/// Kinect SDK skeleton-space axes (x to the sensor's left, y up, z out of the sensor) to
/// the ROS body convention of the `kinect` frame in `/tf_static` (x forward, y left, z up).
pub fn kinect_sdk_to_ros(p: [f64; 3]) -> [f64; 3] {
    [p[2], p[0], p[1]]
}

/// Inverse of [`kinect_sdk_to_ros`].
pub fn ros_to_kinect_sdk(p: [f64; 3]) -> [f64; 3] {
    [p[1], p[2], p[0]]
}

/// A message type that can live on an MCAP channel.
pub trait RosMessage: Sized {
    /// ROS 2 type name, e.g. `sensor_msgs/msg/LaserScan`.
    const SCHEMA_NAME: &'static str;
    /// Full `ros2msg` definition text.
    fn definition() -> String;
    fn encode(&self) -> Vec<u8>;
    fn decode(payload: &[u8]) -> Result<Self, CdrError>;
}

const SEP: &str =
    "================================================================================\n";

fn with_deps(main: &str, deps: &[(&str, &str)]) -> String {
    let mut s = main.to_string();
    for (name, text) in deps {
        s.push_str(SEP);
        s.push_str("MSG: ");
        s.push_str(name);
        s.push('\n');
        s.push_str(text);
    }
    s
}

const TIME_DEF: (&str, &str) = ("builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n");
const HEADER_DEF: (&str, &str) = (
    "std_msgs/Header",
    "builtin_interfaces/Time stamp\nstring frame_id\n",
);

/// `std_msgs/Header`: a stamp in nanoseconds on the clock of the sensor that made it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Header {
    pub stamp_nanos: i64,
    pub frame_id: String,
}

impl Header {
    pub fn new(stamp_nanos: i64, frame_id: &str) -> Self {
        Self {
            stamp_nanos,
            frame_id: frame_id.to_string(),
        }
    }
    fn write(&self, w: &mut CdrWriter) {
        let sec = self.stamp_nanos.div_euclid(1_000_000_000);
        let nsec = self.stamp_nanos.rem_euclid(1_000_000_000);
        w.i32(sec as i32);
        w.u32(nsec as u32);
        w.string(&self.frame_id);
    }
    fn read(r: &mut CdrReader) -> Result<Self, CdrError> {
        let sec = r.i32()? as i64;
        let nsec = r.u32()? as i64;
        let frame_id = r.string()?;
        Ok(Self {
            stamp_nanos: sec * 1_000_000_000 + nsec,
            frame_id,
        })
    }
}

/// `sensor_msgs/msg/LaserScan`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LaserScan {
    pub header: Header,
    pub angle_min: f32,
    pub angle_max: f32,
    pub angle_increment: f32,
    pub time_increment: f32,
    pub scan_time: f32,
    pub range_min: f32,
    pub range_max: f32,
    pub ranges: Vec<f32>,
    pub intensities: Vec<f32>,
}

impl LaserScan {
    /// Bearing of beam `i` in the laser frame, radians.
    pub fn beam_angle(&self, i: usize) -> f64 {
        self.angle_min as f64 + i as f64 * self.angle_increment as f64
    }
}

impl RosMessage for LaserScan {
    const SCHEMA_NAME: &'static str = "sensor_msgs/msg/LaserScan";
    fn definition() -> String {
        with_deps(
            "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\nfloat32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities\n",
            &[HEADER_DEF, TIME_DEF],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.header.write(&mut w);
        for v in [
            self.angle_min,
            self.angle_max,
            self.angle_increment,
            self.time_increment,
            self.scan_time,
            self.range_min,
            self.range_max,
        ] {
            w.f32(v);
        }
        w.f32_seq(&self.ranges);
        w.f32_seq(&self.intensities);
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        Ok(Self {
            header: Header::read(&mut r)?,
            angle_min: r.f32()?,
            angle_max: r.f32()?,
            angle_increment: r.f32()?,
            time_increment: r.f32()?,
            scan_time: r.f32()?,
            range_min: r.f32()?,
            range_max: r.f32()?,
            ranges: r.f32_seq()?,
            intensities: r.f32_seq()?,
        })
    }
}

/// Kinect v1 per-joint tracking state (`NUI_SKELETON_POSITION_TRACKING_STATE`).
pub mod joint_state {
    pub const NOT_TRACKED: u8 = 0;
    pub const INFERRED: u8 = 1;
    pub const TRACKED: u8 = 2;
}

/// Kinect v1 per-body tracking state (`NUI_SKELETON_TRACKING_STATE`).
pub mod body_state {
    pub const NOT_TRACKED: u8 = 0;
    pub const POSITION_ONLY: u8 = 1;
    pub const TRACKED: u8 = 2;
}

/// One joint: position in metres in the Kinect sensor frame (x to the sensor's left as the
/// SDK defines it seen from the sensor, i.e. right in the image mirrored; y up; z away from
/// the sensor) and its tracking state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Joint {
    pub x: f32,
    pub y: f32,
    pub z: f32,
    pub state: u8,
}

/// One tracked body.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Body {
    pub tracking_id: u32,
    pub tracking_state: u8,
    pub joints: [Joint; KINECT_JOINTS],
}

/// `engage_msgs/msg/Skeletons`: every body the Kinect reports in one depth frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Skeletons {
    pub header: Header,
    pub bodies: Vec<Body>,
}

impl RosMessage for Skeletons {
    const SCHEMA_NAME: &'static str = "engage_msgs/msg/Skeletons";
    fn definition() -> String {
        with_deps(
            "# Bodies reported by a Kinect v1 in one depth frame (NUI_SKELETON_FRAME).\nstd_msgs/Header header\nengage_msgs/Body[] bodies\n",
            &[
                (
                    "engage_msgs/Body",
                    "# NUI_SKELETON_DATA: tracking id, state (0 not tracked, 1 position only, 2 tracked)\nuint32 tracking_id\nuint8 tracking_state\n# Joints in NUI_SKELETON_POSITION_INDEX order (HipCenter .. FootRight)\nengage_msgs/Joint[20] joints\n",
                ),
                (
                    "engage_msgs/Joint",
                    "# Metres in the sensor frame; state 0 not tracked, 1 inferred, 2 tracked\nfloat32 x\nfloat32 y\nfloat32 z\nuint8 state\n",
                ),
                HEADER_DEF,
                TIME_DEF,
            ],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.header.write(&mut w);
        w.seq_len(self.bodies.len());
        for b in &self.bodies {
            w.u32(b.tracking_id);
            w.u8(b.tracking_state);
            for j in &b.joints {
                w.f32(j.x);
                w.f32(j.y);
                w.f32(j.z);
                w.u8(j.state);
            }
        }
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        let header = Header::read(&mut r)?;
        let n = r.seq_len(64)?;
        let mut bodies = Vec::with_capacity(n);
        for _ in 0..n {
            let tracking_id = r.u32()?;
            let tracking_state = r.u8()?;
            let mut joints = [Joint::default(); KINECT_JOINTS];
            for j in joints.iter_mut() {
                j.x = r.f32()?;
                j.y = r.f32()?;
                j.z = r.f32()?;
                j.state = r.u8()?;
            }
            bodies.push(Body {
                tracking_id,
                tracking_state,
                joints,
            });
        }
        Ok(Self { header, bodies })
    }
}

/// `sensor_msgs/msg/Image`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Image {
    pub header: Header,
    pub height: u32,
    pub width: u32,
    pub encoding: String,
    pub is_bigendian: u8,
    pub step: u32,
    pub data: Vec<u8>,
}

impl RosMessage for Image {
    const SCHEMA_NAME: &'static str = "sensor_msgs/msg/Image";
    fn definition() -> String {
        with_deps(
            "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data\n",
            &[HEADER_DEF, TIME_DEF],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.header.write(&mut w);
        w.u32(self.height);
        w.u32(self.width);
        w.string(&self.encoding);
        w.u8(self.is_bigendian);
        w.u32(self.step);
        w.bytes(&self.data);
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        Ok(Self {
            header: Header::read(&mut r)?,
            height: r.u32()?,
            width: r.u32()?,
            encoding: r.string()?,
            is_bigendian: r.u8()?,
            step: r.u32()?,
            data: r.bytes()?,
        })
    }
}

/// `sensor_msgs/msg/CompressedImage` (`format` is `jpeg` or `png`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CompressedImage {
    pub header: Header,
    pub format: String,
    pub data: Vec<u8>,
}

impl RosMessage for CompressedImage {
    const SCHEMA_NAME: &'static str = "sensor_msgs/msg/CompressedImage";
    fn definition() -> String {
        with_deps(
            "std_msgs/Header header\nstring format\nuint8[] data\n",
            &[HEADER_DEF, TIME_DEF],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.header.write(&mut w);
        w.string(&self.format);
        w.bytes(&self.data);
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        Ok(Self {
            header: Header::read(&mut r)?,
            format: r.string()?,
            data: r.bytes()?,
        })
    }
}

/// `audio_common_msgs/msg/AudioDataStamped`: a block of interleaved PCM as described by the
/// channel's [`AudioInfo`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AudioDataStamped {
    pub header: Header,
    pub data: Vec<u8>,
}

impl RosMessage for AudioDataStamped {
    const SCHEMA_NAME: &'static str = "audio_common_msgs/msg/AudioDataStamped";
    fn definition() -> String {
        with_deps(
            "std_msgs/Header header\naudio_common_msgs/AudioData audio\n",
            &[
                ("audio_common_msgs/AudioData", "uint8[] data\n"),
                HEADER_DEF,
                TIME_DEF,
            ],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.header.write(&mut w);
        w.bytes(&self.data);
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        Ok(Self {
            header: Header::read(&mut r)?,
            data: r.bytes()?,
        })
    }
}

/// `audio_common_msgs/msg/AudioInfo`: format of the PCM on the audio channel.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AudioInfo {
    pub channels: u8,
    pub sample_rate: u32,
    /// `S16LE` for the Kinect's array.
    pub sample_format: String,
    pub bitrate: u32,
    /// `wave` for raw PCM.
    pub coding_format: String,
}

impl RosMessage for AudioInfo {
    const SCHEMA_NAME: &'static str = "audio_common_msgs/msg/AudioInfo";
    fn definition() -> String {
        "uint8 channels\nuint32 sample_rate\nstring sample_format\nuint32 bitrate\nstring coding_format\n"
            .to_string()
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        w.u8(self.channels);
        w.u32(self.sample_rate);
        w.string(&self.sample_format);
        w.u32(self.bitrate);
        w.string(&self.coding_format);
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        Ok(Self {
            channels: r.u8()?,
            sample_rate: r.u32()?,
            sample_format: r.string()?,
            bitrate: r.u32()?,
            coding_format: r.string()?,
        })
    }
}

/// `engage_msgs/msg/SoundSource`: what the Kinect SDK's own audio beam reports (8 Hz).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SoundSource {
    pub header: Header,
    /// Beam angle, radians, one of -50..+50 degrees in 10 degree steps.
    pub beam_angle: f32,
    /// Source angle, radians.
    pub source_angle: f32,
    /// Source confidence in [0, 1].
    pub confidence: f32,
}

impl RosMessage for SoundSource {
    const SCHEMA_NAME: &'static str = "engage_msgs/msg/SoundSource";
    fn definition() -> String {
        with_deps(
            "# INuiAudioBeam: beam and source angle in radians (positive to the sensor's left), confidence in [0, 1]\nstd_msgs/Header header\nfloat32 beam_angle\nfloat32 source_angle\nfloat32 confidence\n",
            &[HEADER_DEF, TIME_DEF],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.header.write(&mut w);
        w.f32(self.beam_angle);
        w.f32(self.source_angle);
        w.f32(self.confidence);
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        Ok(Self {
            header: Header::read(&mut r)?,
            beam_angle: r.f32()?,
            source_angle: r.f32()?,
            confidence: r.f32()?,
        })
    }
}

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
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip<T: RosMessage + PartialEq + std::fmt::Debug>(m: T) {
        let bytes = m.encode();
        assert_eq!(T::decode(&bytes).unwrap(), m);
        // a truncated payload must fail, not panic
        for cut in [5, bytes.len() / 2, bytes.len() - 1] {
            if cut < bytes.len() {
                let _ = T::decode(&bytes[..cut]);
            }
        }
    }

    #[test]
    fn messages_round_trip() {
        round_trip(LaserScan {
            header: Header::new(1_500_000_001, "laser"),
            angle_min: -2.35,
            angle_max: 2.35,
            angle_increment: 0.01,
            ranges: vec![1.0, f32::NAN.min(2.0), 3.5],
            ..Default::default()
        });
        let mut body = Body {
            tracking_id: 7,
            tracking_state: 2,
            ..Default::default()
        };
        body.joints[3] = Joint {
            x: 0.1,
            y: 0.5,
            z: 2.0,
            state: 2,
        };
        round_trip(Skeletons {
            header: Header::new(33_000_000, "kinect"),
            bodies: vec![body],
        });
        round_trip(Image {
            header: Header::new(5, "rgb"),
            height: 2,
            width: 2,
            encoding: "mono8".into(),
            is_bigendian: 0,
            step: 2,
            data: vec![1, 2, 3, 4],
        });
        round_trip(TfMessage {
            transforms: vec![TransformStamped {
                header: Header::new(0, "base_link"),
                child_frame_id: "laser".into(),
                transform: Transform::from_xyz_yaw([0.1, 0.0, 0.2], 0.3),
            }],
        });
        round_trip(Odometry {
            header: Header::new(9, "odom"),
            child_frame_id: "base_link".into(),
            pose: Transform::from_xyz_yaw([1.0, 2.0, 0.0], 1.0),
            twist: [0.1, 0.0, 0.0, 0.0, 0.0, 0.2],
        });
        round_trip(AudioInfo {
            channels: 4,
            sample_rate: 16_000,
            sample_format: "S16LE".into(),
            bitrate: 0,
            coding_format: "wave".into(),
        });
    }

    #[test]
    fn transform_yaw_rotates_points() {
        let t = Transform::from_xyz_yaw([1.0, 0.0, 0.0], std::f64::consts::FRAC_PI_2);
        let p = t.apply([1.0, 0.0, 0.0]);
        assert!((p[0] - 1.0).abs() < 1e-12 && (p[1] - 1.0).abs() < 1e-12);
        assert!((t.yaw() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }
}

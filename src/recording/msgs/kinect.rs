//! Kinect v1 messages: the skeleton joints in SDK order, tracked bodies, and the SDK's own
//! sound-source report.

use super::{with_deps, Header, RosMessage, HEADER_DEF, TIME_DEF};
use crate::recording::cdr::{CdrError, CdrReader, CdrWriter};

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

//! Sensor messages of `sensor_msgs`: laser scans and camera images.

use super::{with_deps, Header, RosMessage, HEADER_DEF, TIME_DEF};
use crate::recording::cdr::{CdrError, CdrReader, CdrWriter};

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
    fn decode_ros1(payload: &[u8]) -> Option<Result<Self, CdrError>> {
        Some(crate::recording::ros1::decode_laser_scan(payload))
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
    fn decode_ros1(payload: &[u8]) -> Option<Result<Self, CdrError>> {
        Some(crate::recording::ros1::decode_image(payload))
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
    fn decode_ros1(payload: &[u8]) -> Option<Result<Self, CdrError>> {
        Some(crate::recording::ros1::decode_compressed_image(payload))
    }
}

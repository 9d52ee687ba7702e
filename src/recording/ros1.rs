//! ROS 1 serialisation of the message types engage reads from a ROS 1 bag or a converted one
//! (MCAP profile `ros1`, as `mcap convert` writes it): plain little-endian, no alignment,
//! `uint32` length prefixes, and a `uint32 seq` in every `std_msgs/Header`.
//!
//! Decoding covers `sensor_msgs/LaserScan`, `Image`, `CompressedImage`,
//! `tf2_msgs/TFMessage`, `nav_msgs/Odometry`, `audio_common_msgs/AudioInfo` and
//! `AudioDataStamped`; the Kinect skeleton and sound-source types have no ROS 1 form.
//! The small writer is for tests of the readers.

use super::cdr::CdrError;
use super::msgs::{
    AudioDataStamped, AudioInfo, CompressedImage, Header, Image, LaserScan, Odometry, TfMessage,
    Transform, TransformStamped,
};

/// The ROS 1 name of a ROS 2 type name: `sensor_msgs/msg/LaserScan` → `sensor_msgs/LaserScan`.
pub fn ros1_type_name(ros2: &str) -> String {
    ros2.replacen("/msg/", "/", 1)
}

/// Whether a ROS 1 channel's type `found` carries the ROS 2 type `ros2`: its ROS 1 name, the
/// ROS 2 name itself, or an older ROS 1 type of the same layout (`tf/tfMessage`, which
/// bags recorded with tf rather than tf2 carry on `/tf`).
pub fn ros1_type_matches(found: &str, ros2: &str) -> bool {
    found == ros1_type_name(ros2)
        || found == ros2
        || (ros2 == "tf2_msgs/msg/TFMessage" && found == "tf/tfMessage")
}

pub(crate) struct Ros1Reader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Ros1Reader<'a> {
    pub(crate) fn new(data: &'a [u8]) -> Self {
        Self { data, pos: 0 }
    }
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], CdrError> {
        if n > self.data.len() - self.pos {
            return Err(CdrError {
                offset: self.pos,
                what: format!(
                    "{what}: needs {n} bytes, {} left",
                    self.data.len() - self.pos
                ),
            });
        }
        let s = &self.data[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, CdrError> {
        Ok(self.take(1, "uint8")?[0])
    }
    fn u32(&mut self) -> Result<u32, CdrError> {
        Ok(u32::from_le_bytes(
            self.take(4, "uint32")?.try_into().unwrap(),
        ))
    }
    fn f32(&mut self) -> Result<f32, CdrError> {
        Ok(f32::from_le_bytes(
            self.take(4, "float32")?.try_into().unwrap(),
        ))
    }
    fn f64(&mut self) -> Result<f64, CdrError> {
        Ok(f64::from_le_bytes(
            self.take(8, "float64")?.try_into().unwrap(),
        ))
    }
    fn f64s<const N: usize>(&mut self) -> Result<[f64; N], CdrError> {
        let mut out = [0.0; N];
        for o in out.iter_mut() {
            *o = self.f64()?;
        }
        Ok(out)
    }
    fn string(&mut self) -> Result<String, CdrError> {
        let n = self.u32()? as usize;
        let raw = self.take(n, "string")?;
        Ok(String::from_utf8_lossy(raw).into_owned())
    }
    fn bytes(&mut self) -> Result<Vec<u8>, CdrError> {
        let n = self.u32()? as usize;
        Ok(self.take(n, "uint8[]")?.to_vec())
    }
    fn f32_seq(&mut self) -> Result<Vec<f32>, CdrError> {
        let n = self.u32()? as usize;
        let raw = self.take(n.saturating_mul(4), "float32[]")?;
        Ok(raw
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
            .collect())
    }
    fn header(&mut self) -> Result<Header, CdrError> {
        let _seq = self.u32()?;
        let sec = self.u32()? as i64;
        let nsec = self.u32()? as i64;
        let frame_id = self.string()?;
        Ok(Header {
            stamp_nanos: sec * 1_000_000_000 + nsec,
            frame_id,
        })
    }
}

/// Decodes a ROS 1 `sensor_msgs/LaserScan`.
pub fn decode_laser_scan(payload: &[u8]) -> Result<LaserScan, CdrError> {
    let mut r = Ros1Reader::new(payload);
    Ok(LaserScan {
        header: r.header()?,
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

/// Decodes a ROS 1 `sensor_msgs/Image`.
pub fn decode_image(payload: &[u8]) -> Result<Image, CdrError> {
    let mut r = Ros1Reader::new(payload);
    Ok(Image {
        header: r.header()?,
        height: r.u32()?,
        width: r.u32()?,
        encoding: r.string()?,
        is_bigendian: r.u8()?,
        step: r.u32()?,
        data: r.bytes()?,
    })
}

/// Decodes a ROS 1 `sensor_msgs/CompressedImage`.
pub fn decode_compressed_image(payload: &[u8]) -> Result<CompressedImage, CdrError> {
    let mut r = Ros1Reader::new(payload);
    Ok(CompressedImage {
        header: r.header()?,
        format: r.string()?,
        data: r.bytes()?,
    })
}

/// Decodes a ROS 1 `tf2_msgs/TFMessage` (also `tf/tfMessage`, which has the same layout).
pub fn decode_tf_message(payload: &[u8]) -> Result<TfMessage, CdrError> {
    let mut r = Ros1Reader::new(payload);
    let n = r.u32()? as usize;
    let mut transforms = Vec::with_capacity(n.min(1024));
    for _ in 0..n {
        transforms.push(TransformStamped {
            header: r.header()?,
            child_frame_id: r.string()?,
            transform: Transform {
                translation: r.f64s::<3>()?,
                rotation: r.f64s::<4>()?,
            },
        });
    }
    Ok(TfMessage { transforms })
}

/// Decodes a ROS 1 `nav_msgs/Odometry` (covariances are skipped).
pub fn decode_odometry(payload: &[u8]) -> Result<Odometry, CdrError> {
    let mut r = Ros1Reader::new(payload);
    let header = r.header()?;
    let child_frame_id = r.string()?;
    let translation = r.f64s::<3>()?;
    let rotation = r.f64s::<4>()?;
    let _ = r.f64s::<36>()?;
    let twist = r.f64s::<6>()?;
    let _ = r.f64s::<36>()?;
    Ok(Odometry {
        header,
        child_frame_id,
        pose: Transform {
            translation,
            rotation,
        },
        twist,
    })
}

/// Decodes a ROS 1 `audio_common_msgs/AudioInfo`.
pub fn decode_audio_info(payload: &[u8]) -> Result<AudioInfo, CdrError> {
    let mut r = Ros1Reader::new(payload);
    Ok(AudioInfo {
        channels: r.u8()?,
        sample_rate: r.u32()?,
        sample_format: r.string()?,
        bitrate: r.u32()?,
        coding_format: r.string()?,
    })
}

/// Decodes a ROS 1 `audio_common_msgs/AudioDataStamped` (a header and `AudioData audio`).
pub fn decode_audio_data_stamped(payload: &[u8]) -> Result<AudioDataStamped, CdrError> {
    let mut r = Ros1Reader::new(payload);
    Ok(AudioDataStamped {
        header: r.header()?,
        data: r.bytes()?,
    })
}

/// A ROS 1 serialiser, for writing test bags and test MCAPs.
#[derive(Debug, Default)]
pub struct Ros1Writer {
    buf: Vec<u8>,
}

impl Ros1Writer {
    pub fn new() -> Self {
        Self::default()
    }
    pub fn u8(&mut self, v: u8) -> &mut Self {
        self.buf.push(v);
        self
    }
    pub fn u32(&mut self, v: u32) -> &mut Self {
        self.buf.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn f32(&mut self, v: f32) -> &mut Self {
        self.buf.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn f64(&mut self, v: f64) -> &mut Self {
        self.buf.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn string(&mut self, s: &str) -> &mut Self {
        self.bytes(s.as_bytes())
    }
    pub fn bytes(&mut self, b: &[u8]) -> &mut Self {
        self.u32(b.len() as u32);
        self.buf.extend_from_slice(b);
        self
    }
    pub fn header(&mut self, h: &Header) -> &mut Self {
        self.u32(0)
            .u32(h.stamp_nanos.div_euclid(1_000_000_000) as u32)
            .u32(h.stamp_nanos.rem_euclid(1_000_000_000) as u32)
            .string(&h.frame_id)
    }
    pub fn finish(&mut self) -> Vec<u8> {
        std::mem::take(&mut self.buf)
    }
}

/// Encodes a ROS 1 `sensor_msgs/LaserScan`.
pub fn encode_laser_scan(m: &LaserScan) -> Vec<u8> {
    let mut w = Ros1Writer::new();
    w.header(&m.header);
    for v in [
        m.angle_min,
        m.angle_max,
        m.angle_increment,
        m.time_increment,
        m.scan_time,
        m.range_min,
        m.range_max,
    ] {
        w.f32(v);
    }
    for seq in [&m.ranges, &m.intensities] {
        w.u32(seq.len() as u32);
        for &v in seq.iter() {
            w.f32(v);
        }
    }
    w.finish()
}

/// Encodes a ROS 1 `tf2_msgs/TFMessage`.
pub fn encode_tf_message(m: &TfMessage) -> Vec<u8> {
    let mut w = Ros1Writer::new();
    w.u32(m.transforms.len() as u32);
    for t in &m.transforms {
        w.header(&t.header).string(&t.child_frame_id);
        for &v in t.transform.translation.iter().chain(&t.transform.rotation) {
            w.f64(v);
        }
    }
    w.finish()
}

/// Encodes a ROS 1 `nav_msgs/Odometry` (zero covariances).
pub fn encode_odometry(m: &Odometry) -> Vec<u8> {
    let mut w = Ros1Writer::new();
    w.header(&m.header).string(&m.child_frame_id);
    for &v in m.pose.translation.iter().chain(&m.pose.rotation) {
        w.f64(v);
    }
    for _ in 0..36 {
        w.f64(0.0);
    }
    for &v in &m.twist {
        w.f64(v);
    }
    for _ in 0..36 {
        w.f64(0.0);
    }
    w.finish()
}

/// The ROS 1 definition text of `sensor_msgs/LaserScan` (schema encoding `ros1msg`).
pub const LASER_SCAN_DEF: &str = "Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\nfloat32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities\n================================================================================\nMSG: std_msgs/Header\nuint32 seq\ntime stamp\nstring frame_id\n";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ros1_type_names_and_the_tf1_alias() {
        assert!(ros1_type_matches(
            "sensor_msgs/LaserScan",
            "sensor_msgs/msg/LaserScan"
        ));
        assert!(ros1_type_matches(
            "sensor_msgs/msg/LaserScan",
            "sensor_msgs/msg/LaserScan"
        ));
        assert!(ros1_type_matches("tf/tfMessage", "tf2_msgs/msg/TFMessage"));
        assert!(!ros1_type_matches("tf/tfMessage", "nav_msgs/msg/Odometry"));
        assert!(!ros1_type_matches(
            "sensor_msgs/MultiEchoLaserScan",
            "sensor_msgs/msg/LaserScan"
        ));
    }

    #[test]
    fn messages_round_trip_and_truncation_is_an_error() {
        let tf = TfMessage {
            transforms: vec![TransformStamped {
                header: Header::new(12_000_000_345, "base_link"),
                child_frame_id: "laser".into(),
                transform: Transform {
                    translation: [0.1, -0.02, 0.2],
                    rotation: [0.0, 0.0, 0.6, 0.8],
                },
            }],
        };
        let bytes = encode_tf_message(&tf);
        assert_eq!(decode_tf_message(&bytes).unwrap(), tf);
        assert!(decode_tf_message(&bytes[..bytes.len() - 3]).is_err());
        let odom = Odometry {
            header: Header::new(5, "odom"),
            child_frame_id: "base_link".into(),
            pose: Transform {
                translation: [1.0, 2.0, 0.0],
                rotation: [0.0, 0.0, 0.0, 1.0],
            },
            twist: [0.3, 0.0, 0.0, 0.0, 0.0, 0.1],
        };
        let bytes = encode_odometry(&odom);
        assert_eq!(
            bytes.len(),
            4 + 8 + 4 + 4 + 4 + 9 + 7 * 8 + 36 * 8 + 6 * 8 + 36 * 8
        );
        assert_eq!(decode_odometry(&bytes).unwrap(), odom);
        let scan = LaserScan {
            header: Header::new(1_500_000_001, "laser"),
            angle_min: -2.0,
            angle_increment: 0.5,
            ranges: vec![1.0, 2.0],
            ..Default::default()
        };
        assert_eq!(decode_laser_scan(&encode_laser_scan(&scan)).unwrap(), scan);
        // a length prefix larger than what is left
        let mut w = Ros1Writer::new();
        w.header(&Header::new(1, "cam"))
            .u32(480)
            .u32(640)
            .string("rgb8")
            .u8(0)
            .u32(1920)
            .u32(1 << 30);
        let err = decode_image(&w.finish()).unwrap_err();
        assert!(err.what.contains("uint8[]"), "{err:?}");
    }
}

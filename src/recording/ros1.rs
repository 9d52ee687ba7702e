//! ROS 1 serialisation of the messages engage can read from a converted bag (profile `ros1`,
//! as `mcap convert` writes it): plain little-endian, no alignment, `uint32` length prefixes.

use super::cdr::CdrError;
use super::msgs::{Header, LaserScan};

struct Ros1Reader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Ros1Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], CdrError> {
        if self.pos + n > self.data.len() {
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
    fn string(&mut self) -> Result<String, CdrError> {
        let n = self.u32()? as usize;
        let raw = self.take(n, "string")?;
        Ok(String::from_utf8_lossy(raw).into_owned())
    }
    fn f32_seq(&mut self) -> Result<Vec<f32>, CdrError> {
        let n = self.u32()? as usize;
        let raw = self.take(n * 4, "float32[]")?;
        Ok(raw
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
            .collect())
    }
}

/// Decodes a ROS 1 `sensor_msgs/LaserScan`.
pub fn decode_laser_scan(payload: &[u8]) -> Result<LaserScan, CdrError> {
    let mut r = Ros1Reader {
        data: payload,
        pos: 0,
    };
    let _seq = r.u32()?;
    let sec = r.u32()? as i64;
    let nsec = r.u32()? as i64;
    let frame_id = r.string()?;
    Ok(LaserScan {
        header: Header {
            stamp_nanos: sec * 1_000_000_000 + nsec,
            frame_id,
        },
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

/// Encodes a ROS 1 `sensor_msgs/LaserScan` (for tests of the reader).
pub fn encode_laser_scan(m: &LaserScan) -> Vec<u8> {
    let mut b = Vec::new();
    b.extend_from_slice(&0u32.to_le_bytes());
    b.extend_from_slice(&(m.header.stamp_nanos.div_euclid(1_000_000_000) as u32).to_le_bytes());
    b.extend_from_slice(&(m.header.stamp_nanos.rem_euclid(1_000_000_000) as u32).to_le_bytes());
    b.extend_from_slice(&(m.header.frame_id.len() as u32).to_le_bytes());
    b.extend_from_slice(m.header.frame_id.as_bytes());
    for v in [
        m.angle_min,
        m.angle_max,
        m.angle_increment,
        m.time_increment,
        m.scan_time,
        m.range_min,
        m.range_max,
    ] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    for seq in [&m.ranges, &m.intensities] {
        b.extend_from_slice(&(seq.len() as u32).to_le_bytes());
        for v in seq.iter() {
            b.extend_from_slice(&v.to_le_bytes());
        }
    }
    b
}

/// The ROS 1 definition text of `sensor_msgs/LaserScan` (schema encoding `ros1msg`).
pub const LASER_SCAN_DEF: &str = "Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\nfloat32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities\n================================================================================\nMSG: std_msgs/Header\nuint32 seq\ntime stamp\nstring frame_id\n";

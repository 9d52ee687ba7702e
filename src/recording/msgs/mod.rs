//! The message types of an engage recording, mirroring their ROS 2 `.msg` definitions.
//!
//! Each type knows its schema name, its `ros2msg` definition text (with dependent types
//! appended the way `ros2 bag` writes them) and how to encode and decode itself as CDR.

use super::cdr::{CdrError, CdrReader, CdrWriter};

mod audio;
mod kinect;
mod robot;
mod sensor;
#[cfg(test)]
mod tests;
mod viz;

pub use audio::*;
pub use kinect::*;
pub use robot::*;
pub use sensor::*;
pub use viz::*;

/// A message type that can live on an MCAP channel.
pub trait RosMessage: Sized {
    /// ROS 2 type name, e.g. `sensor_msgs/msg/LaserScan`.
    const SCHEMA_NAME: &'static str;
    /// Full `ros2msg` definition text.
    fn definition() -> String;
    fn encode(&self) -> Vec<u8>;
    fn decode(payload: &[u8]) -> Result<Self, CdrError>;
    /// Decodes the ROS 1 serialisation (a ROS 1 bag, or MCAP profile `ros1`); `None` for
    /// types that have no ROS 1 form.
    fn decode_ros1(_payload: &[u8]) -> Option<Result<Self, CdrError>> {
        None
    }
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

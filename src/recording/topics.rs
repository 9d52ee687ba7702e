//! Default topic names of an engage recording, remappable from a config so that a
//! researcher's own bag reads as well.

use serde::{Deserialize, Serialize};

/// Where each sensor's messages are found. Every field has the default shown in
/// `corpus-schema/recording.md`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Topics {
    /// `sensor_msgs/msg/LaserScan`, robot clock. Default `/scan`.
    pub laser: String,
    /// `engage_msgs/msg/Skeletons`, Kinect clock. Default `/kinect/skeletons`.
    pub skeletons: String,
    /// `sensor_msgs/msg/Image`, Kinect clock. Default `/kinect/rgb/image_raw`.
    pub rgb: String,
    /// `sensor_msgs/msg/CompressedImage`, Kinect clock. Default `/kinect/rgb/compressed`.
    pub rgb_compressed: String,
    /// `audio_common_msgs/msg/AudioDataStamped`, Kinect clock. Default `/kinect/audio`.
    pub audio: String,
    /// `audio_common_msgs/msg/AudioInfo`. Default `/kinect/audio/info`.
    pub audio_info: String,
    /// `engage_msgs/msg/SoundSource`, Kinect clock. Default `/kinect/sound_source`.
    pub sound_source: String,
    /// `engage_msgs/msg/Touch`, robot clock. Default `/tablet/touch`.
    pub touches: String,
    /// `tf2_msgs/msg/TFMessage`. Default `/tf_static`.
    pub tf_static: String,
    /// `nav_msgs/msg/Odometry`, robot clock. Default `/odom`.
    pub odom: String,
}

impl Default for Topics {
    fn default() -> Self {
        Self {
            laser: "/scan".into(),
            skeletons: "/kinect/skeletons".into(),
            rgb: "/kinect/rgb/image_raw".into(),
            rgb_compressed: "/kinect/rgb/compressed".into(),
            audio: "/kinect/audio".into(),
            audio_info: "/kinect/audio/info".into(),
            sound_source: "/kinect/sound_source".into(),
            touches: "/tablet/touch".into(),
            tf_static: "/tf_static".into(),
            odom: "/odom".into(),
        }
    }
}

impl Topics {
    /// Topics whose header stamps are on the Kinect's relative clock.
    pub fn on_kinect_clock(&self, topic: &str) -> bool {
        [
            &self.skeletons,
            &self.rgb,
            &self.rgb_compressed,
            &self.audio,
            &self.sound_source,
        ]
        .iter()
        .any(|t| t.as_str() == topic)
    }
}

/// Frame ids used by engage's recordings (`/tf_static` links them to `base_link`).
pub mod frame {
    /// The robot body; x forward, y left, z up, origin on the floor at the robot centre.
    pub const ROBOT: &str = "base_link";
    pub const LASER: &str = "laser";
    /// The Kinect depth sensor, ROS optical convention is NOT used: the Kinect SDK frame
    /// (x left from the sensor's view, y up, z forward).
    pub const KINECT: &str = "kinect";
    pub const ODOM: &str = "odom";
}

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
    /// `tf2_msgs/msg/TFMessage`, the fixed poses of the sensors. Default `/tf_static`.
    pub tf_static: String,
    /// `tf2_msgs/msg/TFMessage`, the transforms that change: the robot's `odom → base_link`
    /// (its odometry when there is no odometry topic) and, in many ROS 1 recordings, the
    /// sensors' mounts republished all along. Default `/tf`.
    pub tf: String,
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
            tf: "/tf".into(),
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
    /// The Kinect (and its RGB camera), in ROS body axes: x forward along the optical axis,
    /// y left, z up (not the optical convention). Skeletons arrive in the SDK's frame (x to
    /// the sensor's left, y up, z forward) and are mapped onto these axes by
    /// `msgs::kinect_sdk_to_ros`.
    pub const KINECT: &str = "kinect";
    pub const ODOM: &str = "odom";
}

/// A topic found by its message type because the default one is absent.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FoundTopic {
    /// What the topic carries, as `engage inspect` names it (`laser`, `odom`, ...).
    pub role: &'static str,
    pub default: String,
    pub found: String,
}

impl Topics {
    /// The topics to read from a recording whose channels are `(topic, message type)`: a
    /// topic still at its default that the recording lacks is replaced by the one channel
    /// of its message type, when there is exactly one (images on topics naming depth or
    /// infrared do not count). `type_matches(found, wanted)` compares a channel's type with
    /// the ROS 2 name engage expects. Returns the topics and the replacements made.
    pub fn resolve_by_type<'a>(
        &self,
        channels: impl Iterator<Item = (&'a str, &'a str)> + Clone,
        type_matches: impl Fn(&str, &str) -> bool,
    ) -> (Topics, Vec<FoundTopic>) {
        let defaults = Topics::default();
        let mut out = self.clone();
        let mut found = Vec::new();
        let roles: [(&'static str, fn(&mut Topics) -> &mut String, &str); 10] = [
            ("laser", |t| &mut t.laser, "sensor_msgs/msg/LaserScan"),
            (
                "skeletons",
                |t| &mut t.skeletons,
                "engage_msgs/msg/Skeletons",
            ),
            ("rgb", |t| &mut t.rgb, "sensor_msgs/msg/Image"),
            (
                "rgb_compressed",
                |t| &mut t.rgb_compressed,
                "sensor_msgs/msg/CompressedImage",
            ),
            (
                "audio",
                |t| &mut t.audio,
                "audio_common_msgs/msg/AudioDataStamped",
            ),
            (
                "audio_info",
                |t| &mut t.audio_info,
                "audio_common_msgs/msg/AudioInfo",
            ),
            (
                "sound_source",
                |t| &mut t.sound_source,
                "engage_msgs/msg/SoundSource",
            ),
            ("touches", |t| &mut t.touches, "engage_msgs/msg/Touch"),
            ("tf_static", |t| &mut t.tf_static, "tf2_msgs/msg/TFMessage"),
            ("odom", |t| &mut t.odom, "nav_msgs/msg/Odometry"),
        ];
        let mut defaults = defaults;
        for (role, field, wanted) in roles {
            let default = field(&mut defaults).clone();
            let current = field(&mut out);
            if *current != default || channels.clone().any(|(t, _)| t == default) {
                continue;
            }
            let image = wanted.starts_with("sensor_msgs/msg/") && wanted.ends_with("Image");
            let candidates: Vec<&str> = channels
                .clone()
                .filter(|(_, ty)| type_matches(ty, wanted))
                .map(|(t, _)| t)
                .filter(|t| {
                    let l = t.to_ascii_lowercase();
                    !(image && (l.contains("depth") || l.contains("/ir")))
                })
                .collect();
            if let [only] = candidates[..] {
                *current = only.to_string();
                found.push(FoundTopic {
                    role,
                    default,
                    found: only.to_string(),
                });
            }
        }
        (out, found)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn resolve(channels: &[(&str, &str)]) -> (Topics, Vec<FoundTopic>) {
        Topics::default().resolve_by_type(channels.iter().copied(), |a, b| {
            a == b || a == b.replacen("/msg/", "/", 1)
        })
    }

    #[test]
    fn an_absent_default_topic_is_found_by_its_unique_type() {
        let (t, found) = resolve(&[
            ("/base_scan", "sensor_msgs/LaserScan"),
            ("/camera/rgb/image_color", "sensor_msgs/Image"),
            ("/camera/depth/image_raw", "sensor_msgs/Image"),
            (
                "/camera/depth/image_raw/compressedDepth",
                "sensor_msgs/CompressedImage",
            ),
            ("/tf", "tf2_msgs/TFMessage"),
        ]);
        assert_eq!(t.laser, "/base_scan");
        assert_eq!(t.rgb, "/camera/rgb/image_color");
        assert_eq!(t.tf_static, "/tf");
        // the only compressed images are depth: none is taken
        assert_eq!(t.rgb_compressed, "/kinect/rgb/compressed");
        assert_eq!(t.odom, "/odom");
        assert_eq!(found.len(), 3);
        assert_eq!(
            found[0],
            FoundTopic {
                role: "laser",
                default: "/scan".into(),
                found: "/base_scan".into()
            }
        );
    }

    #[test]
    fn present_defaults_configured_topics_and_ambiguity_are_left_alone() {
        let (t, found) = resolve(&[
            ("/scan", "sensor_msgs/msg/LaserScan"),
            ("/scan_rear", "sensor_msgs/msg/LaserScan"),
            ("/odom_wheels", "nav_msgs/msg/Odometry"),
            ("/odom_visual", "nav_msgs/msg/Odometry"),
        ]);
        assert_eq!((t.laser.as_str(), t.odom.as_str()), ("/scan", "/odom"));
        assert!(found.is_empty());
        let configured = Topics {
            laser: "/front".into(),
            ..Topics::default()
        };
        let (t, found) = configured.resolve_by_type(
            [("/rear", "sensor_msgs/msg/LaserScan")].into_iter(),
            |a, b| a == b,
        );
        assert_eq!(t.laser, "/front");
        assert!(found.is_empty());
    }
}

//! Session metadata carried in a recording (`engage_session` MCAP metadata record).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// Name of the MCAP metadata record holding [`SessionInfo`].
pub const SESSION_METADATA: &str = "engage_session";
/// Name of the MCAP metadata record holding the experimenter notes (key `csv`).
pub const NOTES_METADATA: &str = "engage_notes";

/// What a recording says about itself.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct SessionInfo {
    pub session_id: String,
    /// 1 = passing by, 2 = playing cards; 0 when unknown.
    pub scenario: u8,
    /// Participant ids present in the session, sorted.
    pub participants: Vec<String>,
    /// Robot-clock time of the Kinect clock's zero: robot = kinect + offset.
    pub kinect_clock_offset_nanos: i64,
    /// Robot-clock start and end of the session.
    pub start_nanos: i64,
    pub end_nanos: i64,
}

impl SessionInfo {
    pub fn to_metadata(&self) -> BTreeMap<String, String> {
        let mut m = BTreeMap::new();
        m.insert("session_id".into(), self.session_id.clone());
        m.insert("scenario".into(), self.scenario.to_string());
        m.insert("participants".into(), self.participants.join(","));
        m.insert(
            "kinect_clock_offset_nanos".into(),
            self.kinect_clock_offset_nanos.to_string(),
        );
        m.insert("start_nanos".into(), self.start_nanos.to_string());
        m.insert("end_nanos".into(), self.end_nanos.to_string());
        m
    }

    /// Reads the record back; a missing key keeps its default, a malformed number is an error
    /// naming the key.
    pub fn from_metadata(m: &BTreeMap<String, String>) -> Result<Self, String> {
        fn num<T: std::str::FromStr + Default>(
            m: &BTreeMap<String, String>,
            k: &str,
        ) -> Result<T, String> {
            match m.get(k) {
                None => Ok(T::default()),
                Some(v) => v
                    .parse()
                    .map_err(|_| format!("metadata key {k}={v:?} is not a number")),
            }
        }
        Ok(Self {
            session_id: m.get("session_id").cloned().unwrap_or_default(),
            scenario: num(m, "scenario")?,
            participants: m
                .get("participants")
                .map(|p| {
                    p.split(',')
                        .filter(|s| !s.is_empty())
                        .map(String::from)
                        .collect()
                })
                .unwrap_or_default(),
            kinect_clock_offset_nanos: num(m, "kinect_clock_offset_nanos")?,
            start_nanos: num(m, "start_nanos")?,
            end_nanos: num(m, "end_nanos")?,
        })
    }
}

//! Messages the stages produce, held until every stage has posted what falls before a
//! time, then written in log-time order (ties keep the order of posting).

use crate::recording::msgs::{
    AudioDataStamped, CompressedImage, Image, LaserScan, Odometry, Skeletons, SoundSource,
    TfMessage, Touch,
};
use crate::recording::{RecordingWriter, Topics};
use crate::simulate::SimError;

/// One message of the recording.
pub enum Msg {
    Scan(LaserScan),
    Skel(Skeletons),
    Audio(AudioDataStamped),
    Sound(SoundSource),
    Touch(Touch),
    Raw(Image),
    Jpeg(CompressedImage),
    Odom(Odometry),
    /// On `/tf` (the dynamic transforms).
    Tf(TfMessage),
}

/// Messages waiting to be written, with their log times (robot clock, nanoseconds).
#[derive(Default)]
pub struct Outbox {
    topics: Topics,
    msgs: Vec<(i64, Msg)>,
}

impl Outbox {
    /// Posts `m` to be logged at `log_time`.
    pub fn post(&mut self, log_time: i64, m: Msg) {
        self.msgs.push((log_time, m));
    }

    /// Writes every message logged before `until`.
    pub fn write_before(&mut self, w: &mut RecordingWriter, until: i64) -> Result<(), SimError> {
        self.msgs.sort_by_key(|m| m.0);
        let n = self.msgs.partition_point(|m| m.0 < until);
        let due: Vec<(i64, Msg)> = self.msgs.drain(..n).collect();
        self.write(w, due)
    }

    /// Writes everything left.
    pub fn write_all(&mut self, w: &mut RecordingWriter) -> Result<(), SimError> {
        self.msgs.sort_by_key(|m| m.0);
        let due = std::mem::take(&mut self.msgs);
        self.write(w, due)
    }

    fn write(&self, w: &mut RecordingWriter, due: Vec<(i64, Msg)>) -> Result<(), SimError> {
        let t = &self.topics;
        for (lt, m) in due {
            match m {
                Msg::Scan(x) => w.write(&t.laser, lt, &x)?,
                Msg::Skel(x) => w.write(&t.skeletons, lt, &x)?,
                Msg::Audio(x) => w.write(&t.audio, lt, &x)?,
                Msg::Sound(x) => w.write(&t.sound_source, lt, &x)?,
                Msg::Touch(x) => w.write(&t.touches, lt, &x)?,
                Msg::Raw(x) => w.write(&t.rgb, lt, &x)?,
                Msg::Jpeg(x) => w.write(&t.rgb_compressed, lt, &x)?,
                Msg::Odom(x) => w.write(&t.odom, lt, &x)?,
                Msg::Tf(x) => w.write(super::odom::TF_TOPIC, lt, &x)?,
            }
        }
        Ok(())
    }
}

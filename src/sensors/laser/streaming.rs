//! The laser extractor as a stream: scans are tracked one at a time as they arrive. A scan
//! waits only for the odometry message after it (its pose is interpolated between the
//! surrounding ones, as [`OdomTrack`] does), at most [`ODOM_WAIT_NANOS`]. The laser's mount
//! comes from the transforms (of `/tf_static` and `/tf`) received before the first scan is
//! tracked; that scan waits for a transform of its frame as long as for odometry, since a
//! ROS 1 recording republishes its static transforms on `/tf` and may begin with scans.
//! Without an odometry topic, the `odom → base_link` transforms of either are the odometry
//! (a recording of `/scan`, `/tf` and `/tf_static` alone has it only there). Only the newest
//! transform of each child frame is kept, so memory does not grow with a `/tf` that streams
//! all along.

use std::collections::VecDeque;

use super::pose::{OdomTrack, TfOdometry};
use super::{laser_mount, LaserParams, LaserTracker, PERSON_COLUMNS, SCENE_COLUMNS};
use crate::frames::{Sample, SensorStream, Skip};
use crate::recording::msgs::{LaserScan, Odometry, TfMessage, TransformStamped};
use crate::recording::{Recording, Stamped, TopicDecoder};
use crate::sensors::{Emitted, SensorError, StreamingExtractor};

/// Longest a scan waits for the odometry after it, nanoseconds of scan time.
pub const ODOM_WAIT_NANOS: i64 = 1_000_000_000;

/// The running laser extractor of one recording.
pub struct LaserStream {
    params: LaserParams,
    scans: Option<TopicDecoder<LaserScan>>,
    /// `/tf_static`, and `/tf` when it is another topic.
    tf: Vec<TopicDecoder<TfMessage>>,
    odom_dec: Option<TopicDecoder<Odometry>>,
    transforms: Vec<TransformStamped>,
    /// Which of `/tf` is the odometry (when the recording has no odometry topic).
    tf_odometry: TfOdometry,
    odom: VecDeque<Stamped<Odometry>>,
    pending: VecDeque<Stamped<LaserScan>>,
    tracker: Option<LaserTracker>,
    /// Samples whose wait (`backfill_secs`) is over, for the caller.
    ready: Vec<Sample>,
    /// Skipped scans not yet handed on.
    skips: VecDeque<Skip>,
}

impl LaserStream {
    pub fn new(params: LaserParams, recording: &Recording) -> Result<Self, SensorError> {
        params.check()?;
        let t = recording.topics();
        let mut tf_topics = vec![&t.tf_static];
        if t.tf != t.tf_static {
            tf_topics.push(&t.tf);
        }
        Ok(Self {
            params,
            scans: TopicDecoder::new(recording, &t.laser, |m: &LaserScan| m.header.stamp_nanos)?,
            tf: tf_topics
                .into_iter()
                .map(|topic| TopicDecoder::new(recording, topic, |_: &TfMessage| 0))
                .collect::<Result<Vec<_>, _>>()?
                .into_iter()
                .flatten()
                .collect(),
            odom_dec: TopicDecoder::new(recording, &t.odom, |m: &Odometry| m.header.stamp_nanos)?,
            transforms: Vec::new(),
            tf_odometry: TfOdometry::default(),
            odom: VecDeque::new(),
            pending: VecDeque::new(),
            tracker: None,
            ready: Vec::new(),
            skips: VecDeque::new(),
        })
    }

    /// Tracks the pending scans whose odometry is known (all of them when `all`).
    fn drain(&mut self, all: bool, out: &mut Emitted) -> Result<(), SensorError> {
        let newest = self.pending.back().map_or(i64::MIN, |s| s.time_nanos);
        let odom_last = self.odom.back().map(|o| o.time_nanos);
        while let Some(s) = self.pending.front() {
            let t = s.time_nanos;
            // Odometry from `/tf` is awaited for the first scan too, so that the track does
            // not start at an identity pose and jump.
            let expects_odom = self.odom_dec.is_some()
                || !self.odom.is_empty()
                || (!self.tf.is_empty() && self.tracker.is_none());
            let expects_mount = self.tracker.is_none()
                && !self.tf.is_empty()
                && laser_mount(&self.transforms, &s.msg.header.frame_id).is_none();
            let ready = all
                || ((!expects_odom || odom_last.is_some_and(|o| o > t)) && !expects_mount)
                || newest - t > ODOM_WAIT_NANOS;
            if !ready {
                break;
            }
            let s = self.pending.pop_front().expect("front exists");
            if self.tracker.is_none() {
                let mount = laser_mount(&self.transforms, &s.msg.header.frame_id);
                self.tracker = Some(LaserTracker::new(self.params.clone(), mount.as_ref())?);
            }
            // the odometry around t: the last message at or before it and those after
            while self.odom.len() >= 2 && self.odom[1].time_nanos <= t {
                self.odom.pop_front();
            }
            let pose =
                (!self.odom.is_empty()).then(|| OdomTrack::new(self.odom.make_contiguous()).at(t));
            let tracker = self.tracker.as_mut().expect("set above");
            if let Err(skip) = tracker.process(t, &s.msg, pose.as_ref(), &mut self.ready) {
                self.skips.push_back(skip);
            }
        }
        if all {
            if let Some(tracker) = self.tracker.as_mut() {
                tracker.finish(&mut self.ready);
            }
        }
        // A skipped scan moves the frame clock on as a sample does: it leaves only after the
        // samples of the scans before it, which wait `backfill_secs`.
        let released = self.ready.last().map(|s| s.time_nanos);
        while let Some(k) = self.skips.front() {
            if !all && released.is_none_or(|r| k.time_nanos > r) {
                break;
            }
            out.skips
                .push((0, self.skips.pop_front().expect("front exists")));
        }
        out.samples.extend(self.ready.drain(..).map(|s| (0, s)));
        Ok(())
    }
}

impl StreamingExtractor for LaserStream {
    fn streams(&self) -> Vec<SensorStream> {
        vec![SensorStream::new("laser", &SCENE_COLUMNS, &PERSON_COLUMNS)]
    }

    fn push(
        &mut self,
        topic: &str,
        log_time_nanos: i64,
        payload: &[u8],
        out: &mut Emitted,
    ) -> Result<(), SensorError> {
        if let Some(d) = self.scans.as_mut().filter(|d| d.topic() == topic) {
            match d.decode(log_time_nanos, payload)? {
                Ok(s) => self.pending.push_back(s),
                Err(skip) => out.skips.push((0, skip)),
            }
        } else if let Some(d) = self.odom_dec.as_mut().filter(|d| d.topic() == topic) {
            match d.decode(log_time_nanos, payload)? {
                Ok(o) => self.odom.push_back(o),
                Err(skip) => out.skips.push((0, skip)),
            }
        } else if let Some(d) = self.tf.iter_mut().find(|d| d.topic() == topic) {
            if let Ok(m) = d.decode(log_time_nanos, payload)? {
                for tf in m.msg.transforms {
                    if let Some(o) = self
                        .tf_odometry
                        .take(&tf)
                        .filter(|_| self.odom_dec.is_none())
                    {
                        if self.odom.back().is_none_or(|b| b.time_nanos < o.time_nanos) {
                            self.odom.push_back(o);
                        }
                        continue;
                    }
                    match self
                        .transforms
                        .iter_mut()
                        .find(|k| k.child_frame_id == tf.child_frame_id)
                    {
                        Some(known) => *known = tf,
                        None => self.transforms.push(tf),
                    }
                }
            }
        }
        self.drain(false, out)
    }

    fn finish(&mut self, out: &mut Emitted) -> Result<(), SensorError> {
        self.drain(true, out)
    }
}

//! The body extractor as a stream: each skeleton frame's features are computed when it
//! arrives; a frame is handed on once frames `stance.smoothing_ms` after it are in, since
//! the combined stance pools the evidence of the same tracking id within that window on
//! both sides (see [`super::smooth_stances`]). Only that window is held.

use std::collections::VecDeque;

use super::{
    body_features_with, empty_stream, pose_in_robot, smooth_stances, BodyExtractor, BodyFeatures,
    SkeletonSkip,
};
use crate::frames::SensorStream;
use crate::recording::msgs::{Skeletons, TfMessage, Transform, TransformStamped};
use crate::recording::topics::frame;
use crate::recording::{Recording, Stamped, TopicDecoder};
use crate::sensors::{Emitted, SensorError, StreamingExtractor};

type Features = Vec<Option<Result<BodyFeatures, SkeletonSkip>>>;

/// The running body extractor of one recording.
pub struct BodyStream {
    ex: BodyExtractor,
    skeletons: Option<TopicDecoder<Skeletons>>,
    tf: Option<TopicDecoder<TfMessage>>,
    transforms: Vec<TransformStamped>,
    kinect: Option<Transform>,
    /// Frames not yet handed on (from `next`) and those before them still in the window.
    window: VecDeque<(Stamped<Skeletons>, Features)>,
    next: usize,
}

impl BodyStream {
    pub fn new(ex: BodyExtractor, recording: &Recording) -> Result<Self, SensorError> {
        let t = recording.topics();
        Ok(Self {
            ex,
            skeletons: TopicDecoder::new(recording, &t.skeletons, |m: &Skeletons| {
                m.header.stamp_nanos
            })?,
            tf: TopicDecoder::new(recording, &t.tf_static, |_: &TfMessage| 0)?,
            transforms: Vec::new(),
            kinect: None,
            window: VecDeque::new(),
            next: 0,
        })
    }

    fn half_nanos(&self) -> i64 {
        (self.ex.params.stance.smoothing_ms * 1e6) as i64
    }

    /// The features of frame `k` of the window with its stances pooled over the window.
    fn smoothed(&self, k: usize) -> Features {
        let mut row = self.window[k].1.clone();
        let frame = &self.window[k].0;
        for (bi, b) in frame.msg.bodies.iter().enumerate() {
            if !matches!(row[bi], Some(Ok(_))) {
                continue;
            }
            // the same tracking id's features in the window, in time order
            let mut members: Vec<(i64, BodyFeatures, bool)> = Vec::new();
            for (fi, (f, feats)) in self.window.iter().enumerate() {
                for (bj, c) in f.msg.bodies.iter().enumerate() {
                    if c.tracking_id == b.tracking_id {
                        if let Some(Ok(x)) = &feats[bj] {
                            members.push((f.time_nanos, x.clone(), fi == k && bj == bi));
                        }
                    }
                }
            }
            members.sort_by_key(|m| m.0);
            let times: Vec<i64> = members.iter().map(|m| m.0).collect();
            let me = members.iter().position(|m| m.2).expect("the body itself");
            let mut feats: Vec<BodyFeatures> = members.into_iter().map(|m| m.1).collect();
            let mut refs: Vec<&mut BodyFeatures> = feats.iter_mut().collect();
            smooth_stances(&mut refs, &times, &self.ex.params.stance);
            row[bi] = Some(Ok(feats.swap_remove(me)));
        }
        row
    }

    /// Hands on the frames whose smoothing window is complete (all when `all`).
    fn drain(&mut self, all: bool, out: &mut Emitted) {
        let half = self.half_nanos();
        let newest = self.window.back().map_or(i64::MIN, |f| f.0.time_nanos);
        while self.next < self.window.len() {
            let t = self.window[self.next].0.time_nanos;
            if !all && newest - t <= half {
                break;
            }
            let feats = self.smoothed(self.next);
            let kinect = *self
                .kinect
                .get_or_insert_with(|| pose_in_robot(&self.transforms, frame::KINECT));
            let mut skipped = Vec::new();
            let sample = self
                .ex
                .sample(&self.window[self.next].0, feats, &kinect, &mut skipped);
            out.samples.push((0, sample));
            out.skips.extend(skipped.into_iter().map(|s| (0, s)));
            self.next += 1;
            // frames older than the window of the next one are no longer needed
            let keep_from = self
                .window
                .get(self.next)
                .map_or(i64::MAX, |f| f.0.time_nanos - half);
            while self.next > 0 && self.window[0].0.time_nanos < keep_from {
                self.window.pop_front();
                self.next -= 1;
            }
        }
    }
}

impl StreamingExtractor for BodyStream {
    fn streams(&self) -> Vec<SensorStream> {
        vec![empty_stream()]
    }

    fn push(
        &mut self,
        topic: &str,
        log_time_nanos: i64,
        payload: &[u8],
        out: &mut Emitted,
    ) -> Result<(), SensorError> {
        if let Some(d) = self.skeletons.as_mut().filter(|d| d.topic() == topic) {
            match d.decode(log_time_nanos, payload)? {
                Ok(f) => {
                    let feats: Features = f
                        .msg
                        .bodies
                        .iter()
                        .map(|b| {
                            self.ex
                                .reported(b.tracking_state)
                                .then(|| body_features_with(b, &self.ex.params.stance))
                        })
                        .collect();
                    self.window.push_back((f, feats));
                }
                Err(skip) => out.skips.push((0, skip)),
            }
        } else if let Some(d) = self.tf.as_mut().filter(|d| d.topic() == topic) {
            if let Ok(m) = d.decode(log_time_nanos, payload)? {
                self.transforms.extend(m.msg.transforms);
            }
        }
        self.drain(false, out);
        Ok(())
    }

    fn finish(&mut self, out: &mut Emitted) -> Result<(), SensorError> {
        self.drain(true, out);
        Ok(())
    }
}

//! The face extractor as a stream. A camera frame waits until the range sensors have
//! reported past it (the range check and the guided search take the scan and skeletons
//! nearest in time, up to [`MAX_TIME_GAP_NANOS`] on either side); frames are then searched a
//! window of [`WINDOW_NANOS`] at a time by [`FaceExtractor::stream`] (the newest image at each
//! frame tick), or, when the extractor searches in order (paced `engage detect`), one image
//! at a time by [`FaceExtractor::stream_in_order`] as soon as the next image shows it is its
//! tick's newest, the search's state carried between them. Only the window in flight and
//! the scans and skeletons around it are held.

use std::collections::VecDeque;

use super::extractor::{decode_compressed, decode_image, FaceExtractor};
use super::extractor::{PERSON_COLUMNS, SCENE_COLUMNS};
use super::guided::{full_interval_nanos, FrameTicks, SearchMode, SearchState};
use super::range::{camera_pose, RangeIndex, MAX_TIME_GAP_NANOS};
use crate::frames::SensorStream;
use crate::recording::msgs::{
    CompressedImage, Image, LaserScan, Skeletons, TfMessage, Transform, TransformStamped,
};
use crate::recording::{Recording, Stamped, TopicDecoder};
use crate::sensors::laser::laser_mount;
use crate::sensors::{Emitted, SensorError, StreamingExtractor};

/// How long past a frame's time a missing range sensor is waited for, nanoseconds.
const EVIDENCE_WAIT_NANOS: i64 = 500_000_000;
/// Least camera time gathered before a search, nanoseconds. A window holds as many
/// full-scan intervals as there are worker threads, so that they are searched in parallel.
pub const WINDOW_NANOS: i64 = 1_000_000_000;

enum Picture {
    Raw(Image),
    Compressed(CompressedImage),
}

/// The running face extractor of one recording.
pub struct FaceStream {
    ex: FaceExtractor,
    rgb: Option<TopicDecoder<Image>>,
    jpeg: Option<TopicDecoder<CompressedImage>>,
    scans: Option<TopicDecoder<LaserScan>>,
    skeletons: Option<TopicDecoder<Skeletons>>,
    tf: Option<TopicDecoder<TfMessage>>,
    transforms: Vec<TransformStamped>,
    /// Camera pose and whether the laser can be related to the image (fixed at the first frame).
    camera: Option<(Transform, bool)>,
    laser_pose: Option<Transform>,
    scan_window: VecDeque<Stamped<LaserScan>>,
    skeleton_window: VecDeque<Stamped<Skeletons>>,
    pending: VecDeque<Stamped<Picture>>,
    newest: i64,
    origin: i64,
    /// Where the search stands between images searched in order.
    search: SearchState,
}

impl FaceStream {
    pub fn new(ex: FaceExtractor, recording: &Recording) -> Result<Self, SensorError> {
        let t = recording.topics();
        let check = ex.params.range_check || ex.params.search == SearchMode::Guided;
        let rgb = TopicDecoder::new(recording, &t.rgb, |m: &Image| m.header.stamp_nanos)?;
        let jpeg = match rgb {
            Some(_) => None,
            None => TopicDecoder::new(recording, &t.rgb_compressed, |m: &CompressedImage| {
                m.header.stamp_nanos
            })?,
        };
        let scans = match check {
            true => TopicDecoder::new(recording, &t.laser, |m: &LaserScan| m.header.stamp_nanos)?,
            false => None,
        };
        let skeletons = match check {
            true => TopicDecoder::new(recording, &t.skeletons, |m: &Skeletons| {
                m.header.stamp_nanos
            })?,
            false => None,
        };
        Ok(Self {
            ex,
            rgb,
            jpeg,
            scans,
            skeletons,
            tf: TopicDecoder::new(recording, &t.tf_static, |_: &TfMessage| 0)?,
            transforms: Vec::new(),
            camera: None,
            laser_pose: None,
            scan_window: VecDeque::new(),
            skeleton_window: VecDeque::new(),
            pending: VecDeque::new(),
            newest: i64::MIN,
            origin: recording.session.start_nanos,
            search: SearchState::default(),
        })
    }

    fn camera(&mut self) -> (Transform, bool) {
        if let Some(c) = self.camera {
            return c;
        }
        let frame = &self.ex.params.camera_frame;
        let c = match camera_pose(&self.transforms, frame) {
            Some(c) => (c, true),
            None => {
                if self.ex.params.range_check {
                    tracing::info!(
                        "no pose of the camera frame {frame:?} in the static transforms: \
                         the face range check uses the skeletons only"
                    );
                }
                (Transform::default(), false)
            }
        };
        self.camera = Some(c);
        c
    }

    /// Whether the range sensors have reported far enough past `t`.
    fn evidence_complete(&self, t: i64, use_laser: bool) -> bool {
        let check = self.ex.params.range_check || self.ex.params.search == SearchMode::Guided;
        if !check || self.newest > t + MAX_TIME_GAP_NANOS + EVIDENCE_WAIT_NANOS {
            return true;
        }
        let past = |w: Option<i64>| w.is_some_and(|x| x > t + MAX_TIME_GAP_NANOS);
        let laser_ok = !use_laser
            || self.scans.is_none()
            || past(self.scan_window.back().map(|s| s.time_nanos));
        let body_ok =
            self.skeletons.is_none() || past(self.skeleton_window.back().map(|s| s.time_nanos));
        laser_ok && body_ok
    }

    /// Searches the frames whose evidence is complete once they span a window (all when
    /// `all`).
    fn drain(&mut self, all: bool, out: &mut Emitted) {
        if self.pending.is_empty() {
            return;
        }
        let (camera, use_laser) = self.camera();
        let ready = self
            .pending
            .iter()
            .take_while(|p| all || self.evidence_complete(p.time_nanos, use_laser))
            .count();
        let span = match ready {
            0 => 0,
            n => self.pending[n - 1].time_nanos - self.pending[0].time_nanos,
        };
        let in_order = self.ex.in_order() && self.ex.params.frame_stride <= 1;
        let window = match in_order {
            // an image waits only for the next one, which shows that it is its tick's newest
            true => 0,
            false => (full_interval_nanos(&self.ex.params)
                .saturating_mul(rayon::current_num_threads() as i64))
            .max(WINDOW_NANOS),
        };
        if ready == 0 || (!all && span < window) {
            return;
        }
        // A window ends between two frame ticks and two full-scan intervals, so that it holds
        // the newest image of each of its ticks and the whole of each of its intervals: the
        // search then picks and carries what the search over the whole recording does.
        let ticks = FrameTicks::<()>::new(self.origin, self.ex.frame_period_nanos());
        let interval = full_interval_nanos(&self.ex.params);
        let apart = |a: i64, b: i64| {
            ticks.tick_index(a) != ticks.tick_index(b)
                && (in_order
                    || (a - self.origin).div_euclid(interval)
                        != (b - self.origin).div_euclid(interval))
        };
        let mut take = ready;
        if in_order && !all && take == self.pending.len() {
            take -= 1;
        }
        if !all && take < self.pending.len() {
            while take > 0
                && !apart(
                    self.pending[take - 1].time_nanos,
                    self.pending[take].time_nanos,
                )
            {
                take -= 1;
            }
            if take == 0 {
                return;
            }
        }
        let batch: Vec<Stamped<Picture>> = self.pending.drain(..take).collect();
        if self.laser_pose.is_none() {
            let frame_id = self
                .scan_window
                .front()
                .map_or("", |s| s.msg.header.frame_id.as_str());
            self.laser_pose = Some(laser_mount(&self.transforms, frame_id).unwrap_or_default());
        }
        let scans: &[Stamped<LaserScan>] = if use_laser {
            self.scan_window.make_contiguous()
        } else {
            &[]
        };
        let ranges = RangeIndex::new(
            scans,
            self.laser_pose.unwrap_or_default(),
            self.skeleton_window.make_contiguous(),
            camera,
        );
        let to_gray = |p: &Picture| match p {
            Picture::Raw(m) => decode_image(m),
            Picture::Compressed(m) => decode_compressed(m),
        };
        let s = match in_order {
            true => self.ex.stream_in_order(
                &batch,
                to_gray,
                camera,
                &ranges,
                self.origin,
                &mut self.search,
            ),
            false => self
                .ex
                .stream(&batch, to_gray, camera, &ranges, self.origin),
        };
        out.samples.extend(s.samples.into_iter().map(|x| (0, x)));
        out.skips.extend(s.skipped.into_iter().map(|x| (0, x)));
        self.prune();
    }

    /// Drops scans and skeletons no pending frame can use.
    fn prune(&mut self) {
        let Some(oldest) = self
            .pending
            .front()
            .map(|p| p.time_nanos)
            .or(Some(self.newest))
        else {
            return;
        };
        let keep = oldest - MAX_TIME_GAP_NANOS;
        while self.scan_window.len() > 1 && self.scan_window[0].time_nanos < keep {
            self.scan_window.pop_front();
        }
        while self.skeleton_window.len() > 1 && self.skeleton_window[0].time_nanos < keep {
            self.skeleton_window.pop_front();
        }
    }

    /// Keeps `p`, dropping the image before it when both fall to the same frame tick: only
    /// the newest image at each tick is searched.
    fn picture(&mut self, p: Stamped<Picture>) {
        let ticks = FrameTicks::<()>::new(self.origin, self.ex.frame_period_nanos());
        if self.ex.params.frame_stride <= 1
            && self.pending.back().is_some_and(|b| {
                b.time_nanos <= p.time_nanos
                    && ticks.tick_index(b.time_nanos) == ticks.tick_index(p.time_nanos)
            })
        {
            self.pending.pop_back();
        }
        self.pending.push_back(p);
    }
}

impl StreamingExtractor for FaceStream {
    fn streams(&self) -> Vec<SensorStream> {
        vec![SensorStream::new("face", &SCENE_COLUMNS, &PERSON_COLUMNS)]
    }

    fn push(
        &mut self,
        topic: &str,
        log_time_nanos: i64,
        payload: &[u8],
        out: &mut Emitted,
    ) -> Result<(), SensorError> {
        let mut time = None;
        if let Some(d) = self.rgb.as_mut().filter(|d| d.topic() == topic) {
            match d.decode(log_time_nanos, payload)? {
                Ok(m) => {
                    time = Some(m.time_nanos);
                    self.picture(Stamped {
                        time_nanos: m.time_nanos,
                        msg: Picture::Raw(m.msg),
                    });
                }
                Err(skip) => out.skips.push((0, skip)),
            }
        } else if let Some(d) = self.jpeg.as_mut().filter(|d| d.topic() == topic) {
            match d.decode(log_time_nanos, payload)? {
                Ok(m) => {
                    time = Some(m.time_nanos);
                    self.picture(Stamped {
                        time_nanos: m.time_nanos,
                        msg: Picture::Compressed(m.msg),
                    });
                }
                Err(skip) => out.skips.push((0, skip)),
            }
        } else if let Some(d) = self.scans.as_mut().filter(|d| d.topic() == topic) {
            if let Ok(m) = d.decode(log_time_nanos, payload)? {
                time = Some(m.time_nanos);
                self.scan_window.push_back(m);
            }
        } else if let Some(d) = self.skeletons.as_mut().filter(|d| d.topic() == topic) {
            if let Ok(m) = d.decode(log_time_nanos, payload)? {
                time = Some(m.time_nanos);
                self.skeleton_window.push_back(m);
            }
        } else if let Some(d) = self.tf.as_mut().filter(|d| d.topic() == topic) {
            if let Ok(m) = d.decode(log_time_nanos, payload)? {
                self.transforms.extend(m.msg.transforms);
            }
        }
        if let Some(t) = time {
            self.newest = self.newest.max(t);
        }
        self.drain(false, out);
        if self.pending.is_empty() {
            self.prune();
        }
        Ok(())
    }

    fn finish(&mut self, out: &mut Emitted) -> Result<(), SensorError> {
        self.drain(true, out);
        Ok(())
    }

    fn held_since(&self) -> Option<i64> {
        self.pending.front().map(|p| p.time_nanos)
    }
}

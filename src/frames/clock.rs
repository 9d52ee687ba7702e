//! The frame clock: frames every `frame_period_s` from the session start on the robot clock,
//! built as the extractors' samples arrive. A frame at time `T` carries, for every stream,
//! the last sample at or before `T` (subject to the staleness limits of `sync.md`); it is
//! final once every extractor has read the recording `settle_s` past `T` (or the recording
//! ended), and is then handed on at once, so memory holds only the samples still needed.
//!
//! Frames run from the session start (the recording's metadata; else the first laser scan)
//! to the last laser scan.

use std::collections::VecDeque;

use super::stream::{Person, Sample, SensorStream};
use super::sync::{frame_row, Mapping, SyncError, SyncParams};
use crate::catalogue::catalogue;

/// One frame: its time on the robot clock, the 99 catalogue values (the frames table's
/// columns after `session` and `time_nanos`, see [`feature_columns`]) and the pedestrians
/// the laser tracker reports at that time, in the robot frame (values in the order of the
/// laser stream's person columns; empty when the laser sample is stale).
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub time_nanos: i64,
    pub values: Vec<f64>,
    pub people: Vec<Person>,
}

/// Names of [`Frame::values`], in order: the catalogue's 99 features.
pub fn feature_columns() -> Vec<String> {
    catalogue()
        .features
        .iter()
        .map(|f| f.name.clone())
        .collect()
}

/// Streaming synchronisation of one session's streams onto the frame clock.
pub struct FrameClock {
    params: SyncParams,
    period: i64,
    settle: i64,
    start: Option<i64>,
    next: i64,
    laser: usize,
    maps: Vec<Mapping>,
    queues: Vec<VecDeque<Sample>>,
    laser_seen: Option<i64>,
    late: Vec<usize>,
    row: Vec<f64>,
}

impl FrameClock {
    /// A clock for streams shaped like `streams` (names and columns; samples are ignored),
    /// starting at `start` (the session start), or at the first laser scan when `None`.
    pub fn new(
        streams: &[SensorStream],
        params: &SyncParams,
        start: Option<i64>,
    ) -> Result<Self, SyncError> {
        params.check()?;
        let laser = streams
            .iter()
            .position(|s| s.name == "laser")
            .ok_or(SyncError::NoLaser)?;
        Ok(Self {
            params: params.clone(),
            period: params.frame_period_nanos(),
            settle: params.settle_nanos(),
            start,
            next: 0,
            laser,
            maps: streams
                .iter()
                .map(|s| Mapping::for_stream(s, params))
                .collect(),
            queues: vec![VecDeque::new(); streams.len()],
            laser_seen: None,
            late: vec![0; streams.len()],
            row: vec![0.0; catalogue().features.len()],
        })
    }

    /// Notes that the laser scanned at `time_nanos` (a sample or a skipped scan): frames
    /// run up to the last scan.
    pub fn laser_scan(&mut self, time_nanos: i64) {
        self.laser_seen = Some(self.laser_seen.map_or(time_nanos, |t| t.max(time_nanos)));
        if self.start.is_none() {
            self.start = Some(time_nanos);
        }
    }

    /// Adds a sample of stream `stream`. A sample older than one already received on that
    /// stream is dropped and counted ([`Self::late`]).
    pub fn push(&mut self, stream: usize, sample: Sample) {
        if stream == self.laser {
            self.laser_scan(sample.time_nanos);
        }
        let q = &mut self.queues[stream];
        if q.back().is_some_and(|b| b.time_nanos > sample.time_nanos) {
            self.late[stream] += 1;
            return;
        }
        q.push_back(sample);
    }

    /// Samples dropped per stream because they arrived after a later one.
    pub fn late(&self) -> &[usize] {
        &self.late
    }

    /// Frames made so far.
    pub fn frames(&self) -> usize {
        self.next as usize
    }

    /// Seconds covered by the frames made so far (frames × period).
    pub fn duration_s(&self) -> f64 {
        self.next as f64 * self.period as f64 / 1e9
    }

    /// Time of the next frame, once the clock has a start.
    fn next_time(&self) -> Option<i64> {
        self.start.map(|s| s + self.next * self.period)
    }

    /// Makes every frame that is final once all inputs up to log time `watermark` are in.
    pub fn advance(&mut self, watermark: i64, sink: &mut dyn FnMut(&Frame)) {
        while let (Some(t), Some(seen)) = (self.next_time(), self.laser_seen) {
            if t > seen || t.saturating_add(self.settle) > watermark {
                break;
            }
            self.emit(t, sink);
        }
    }

    /// Makes the remaining frames (the recording has ended).
    pub fn finish(&mut self, sink: &mut dyn FnMut(&Frame)) {
        while let (Some(t), Some(seen)) = (self.next_time(), self.laser_seen) {
            if t > seen {
                break;
            }
            self.emit(t, sink);
        }
    }

    fn emit(&mut self, t: i64, sink: &mut dyn FnMut(&Frame)) {
        for q in self.queues.iter_mut() {
            while q.len() >= 2 && q[1].time_nanos <= t {
                q.pop_front();
            }
        }
        fn last(q: &VecDeque<Sample>, t: i64) -> Option<&Sample> {
            q.front().filter(|s| s.time_nanos <= t)
        }
        let others: Vec<(&Mapping, Option<&Sample>)> = (0..self.maps.len())
            .filter(|&i| i != self.laser)
            .map(|i| (&self.maps[i], last(&self.queues[i], t)))
            .collect();
        let laser_sample = frame_row(
            t,
            (&self.maps[self.laser], last(&self.queues[self.laser], t)),
            &others,
            &self.params,
            &mut self.row,
        );
        let frame = Frame {
            time_nanos: t,
            values: self.row.clone(),
            people: laser_sample.map(|s| s.people.clone()).unwrap_or_default(),
        };
        self.next += 1;
        sink(&frame);
    }
}

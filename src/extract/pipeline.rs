//! One pass over a recording: a reader thread walks the file and hands each message, in
//! log-time order, to the extractors that read its channel (each on its own thread, behind a
//! bounded queue); their samples come back to the caller's thread, where the frame clock
//! makes each frame as soon as it is final and hands it on. Memory holds the queues, a
//! short reordering window and what each extractor needs to go on, whatever the
//! recording's length.
//!
//! Order: messages are released in log-time order within [`REORDER_NANOS`] (chunks that
//! overlap in time are merged); a message later than that is still delivered, and the
//! extractor counts it as a skip when its stamp goes back in time. The latched channels
//! (`/tf_static`, the audio format) recorded in the first [`LATCH_NANOS`] are delivered
//! before everything else, since the extractors need them first.

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::sync::mpsc::{sync_channel, Receiver, SyncSender};
use std::sync::Arc;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use super::ExtractError;
use crate::frames::{Frame, FrameClock, Sample, SensorStream};
use crate::recording::Recording;
use crate::sensors::{Emitted, Extractor, SensorError, StreamingExtractor};

/// How far out of log-time order messages are put back in order, nanoseconds.
pub const REORDER_NANOS: i64 = 500_000_000;
/// How long into a recording latched channels are looked for before the rest is delivered.
pub const LATCH_NANOS: i64 = 1_000_000_000;
/// Messages queued for each extractor.
const QUEUE: usize = 32;
/// Longest log time between progress reports to an extractor that gets no message.
const TICK_NANOS: i64 = 20_000_000;

struct Message {
    topic: usize,
    log_time: i64,
    data: Vec<u8>,
}

enum ToExtractor {
    Message(Arc<Message>),
    Tick(i64),
}

enum Event {
    Out {
        ex: usize,
        emitted: Emitted,
        progress: i64,
        /// When the extractor had done with the input this reports.
        at: Instant,
    },
    Done {
        ex: usize,
        emitted: Emitted,
        at: Instant,
    },
    Failed(SensorError),
}

/// What a run produced, besides the frames.
pub struct RunSummary {
    /// The streams' names and columns with their skips (no samples).
    pub streams: Vec<SensorStream>,
    /// Frames made.
    pub frames: usize,
    /// Seconds the frames cover (frames × period).
    pub duration_s: f64,
    /// Samples that arrived after a later one of their stream, per stream, not used.
    pub late: Vec<usize>,
}

/// Runs `extractors` over `rec` in one pass. `start` is the session start on the robot
/// clock (`None`: the first laser scan). Each frame goes to `on_frame` as soon as it is
/// final, with the instant it became final (when the last extractor it waited for had
/// done with the input that completed it); each sample to `on_sample` (stream index in
/// [`RunSummary::streams`]) when given. `pace`: hand the messages over at that many times
/// their recording speed (1: as they arrived on the robot) instead of as fast as possible.
#[allow(clippy::too_many_arguments)]
pub fn run(
    rec: &Recording,
    extractors: &[&dyn Extractor],
    sync: &crate::frames::SyncParams,
    start: Option<i64>,
    pace: Option<Pacing>,
    on_frame: &mut dyn FnMut(&Frame, Instant) -> Result<(), ExtractError>,
    mut on_sample: Option<&mut dyn FnMut(usize, &Sample) -> Result<(), ExtractError>>,
) -> Result<RunSummary, ExtractError> {
    let topics_all = rec.topics().clone();
    let mut runs: Vec<Box<dyn StreamingExtractor>> = Vec::new();
    let mut topic_names: Vec<String> = Vec::new();
    let mut wants: Vec<Vec<usize>> = Vec::new();
    for e in extractors {
        runs.push(e.start(rec)?);
        let mut t = e.topics(&topics_all);
        t.extend(e.context_topics(&topics_all));
        let mut ids = Vec::new();
        for name in t.into_iter().filter(|t| rec.has_topic(t)) {
            let id = match topic_names.iter().position(|x| *x == name) {
                Some(i) => i,
                None => {
                    topic_names.push(name);
                    topic_names.len() - 1
                }
            };
            if !ids.contains(&id) {
                ids.push(id);
            }
        }
        wants.push(ids);
    }
    // global stream index of each extractor's streams
    let mut streams: Vec<SensorStream> = Vec::new();
    let mut offsets = Vec::new();
    for r in &runs {
        offsets.push(streams.len());
        streams.extend(r.streams());
    }
    let mut clock =
        FrameClock::new(&streams, sync, start).map_err(|source| ExtractError::Sync {
            path: rec.path().to_path_buf(),
            source,
        })?;
    let latched: Vec<bool> = topic_names
        .iter()
        .map(|t| *t == topics_all.tf_static || *t == topics_all.audio_info)
        .collect();
    let n = runs.len();
    let (ev_tx, ev_rx) = sync_channel::<Event>(4 * QUEUE);
    let mut inputs = Vec::new();
    let mut outputs = Vec::new();
    for _ in 0..n {
        let (tx, rx) = sync_channel::<ToExtractor>(QUEUE);
        inputs.push(tx);
        outputs.push(rx);
    }
    let mut failure: Option<ExtractError> = None;
    std::thread::scope(|scope| {
        let names = &topic_names;
        let reader = scope.spawn(move || read(rec, names, &latched, &wants, inputs, pace));
        for (ex, (run, rx)) in runs.into_iter().zip(outputs).enumerate() {
            let tx = ev_tx.clone();
            let names = &topic_names;
            scope.spawn(move || extract(ex, run, rx, tx, names));
        }
        drop(ev_tx);
        let mut progress = vec![i64::MIN; n];
        let mut done = vec![false; n];
        let sink_err: std::cell::RefCell<Option<ExtractError>> = Default::default();
        let ready = std::cell::Cell::new(Instant::now());
        let mut sink = |f: &Frame| {
            if sink_err.borrow().is_none() {
                if let Err(e) = on_frame(f, ready.get()) {
                    *sink_err.borrow_mut() = Some(e);
                }
            }
        };
        for event in ev_rx.iter() {
            let (ex, emitted) = match event {
                Event::Out {
                    ex,
                    emitted,
                    progress: p,
                    at,
                } => {
                    // not monotone: an extractor may start holding input back
                    progress[ex] = p;
                    ready.set(at);
                    (ex, emitted)
                }
                Event::Done { ex, emitted, at } => {
                    done[ex] = true;
                    ready.set(at);
                    (ex, emitted)
                }
                Event::Failed(e) => {
                    failure = Some(e.into());
                    break;
                }
            };
            for (i, s) in emitted.skips {
                let g = offsets[ex] + i;
                if streams[g].name == "laser" {
                    clock.laser_scan(s.time_nanos);
                }
                streams[g].skipped.push(s);
            }
            for (i, s) in emitted.samples {
                let g = offsets[ex] + i;
                if let Some(f) = on_sample.as_mut() {
                    if let Err(e) = f(g, &s) {
                        failure = Some(e);
                    }
                }
                clock.push(g, s);
            }
            if failure.is_some() {
                break;
            }
            let watermark = (0..n)
                .map(|i| if done[i] { i64::MAX } else { progress[i] })
                .min()
                .unwrap_or(i64::MAX);
            if watermark < i64::MAX {
                clock.advance(watermark, &mut sink);
            }
            if let Some(e) = sink_err.borrow_mut().take() {
                failure = Some(e);
                break;
            }
        }
        // an early stop drops the queues: the other threads see it and end
        drop(ev_rx);
        match reader.join() {
            Ok(Err(e)) if failure.is_none() => failure = Some(e),
            Err(p) => std::panic::resume_unwind(p),
            _ => {}
        }
        if failure.is_none() {
            ready.set(Instant::now());
            clock.finish(&mut sink);
            if let Some(e) = sink_err.borrow_mut().take() {
                failure = Some(e);
            }
        }
    });
    if let Some(e) = failure {
        return Err(e);
    }
    Ok(RunSummary {
        frames: clock.frames(),
        duration_s: clock.duration_s(),
        late: clock.late().to_vec(),
        streams,
    })
}

/// The reader: one pass over the file, in log-time order within the reordering window.
fn read(
    rec: &Recording,
    topics: &[String],
    latched: &[bool],
    wants: &[Vec<usize>],
    inputs: Vec<SyncSender<ToExtractor>>,
    pace: Option<Pacing>,
) -> Result<(), ExtractError> {
    let mut d = Dispatch {
        wants,
        inputs,
        last_tick: vec![i64::MIN; wants.len()],
        stopped: false,
        pace,
    };
    let mut heap: BinaryHeap<Reverse<Queued>> = BinaryHeap::new();
    let mut seq = 0u64;
    let mut first: Option<i64> = None;
    let mut newest = i64::MIN;
    let mut gate_open = false;
    rec.each_message(&mut |topic, t, data| {
        if d.stopped {
            return;
        }
        let Some(id) = topics.iter().position(|x| x == topic) else {
            return;
        };
        let m = Message {
            topic: id,
            log_time: t,
            data: data.to_vec(),
        };
        seq += 1;
        heap.push(Reverse(Queued { time: t, seq, m }));
        newest = newest.max(t);
        let f = *first.get_or_insert(t);
        if !gate_open {
            if newest - f < LATCH_NANOS {
                return;
            }
            gate_open = true;
            release_latched(&mut heap, latched, &mut d);
        }
        while heap
            .peek()
            .is_some_and(|q| q.0.time <= newest - REORDER_NANOS)
        {
            let q = heap.pop().expect("peeked").0;
            d.send(q.m);
        }
    })?;
    if !gate_open {
        release_latched(&mut heap, latched, &mut d);
    }
    while let Some(q) = heap.pop() {
        d.send(q.0.m);
    }
    Ok(())
}

/// Moves the latched channels' messages to the front.
fn release_latched(heap: &mut BinaryHeap<Reverse<Queued>>, latched: &[bool], d: &mut Dispatch) {
    let mut all: Vec<Queued> = std::mem::take(heap).into_iter().map(|r| r.0).collect();
    all.sort();
    let (first, rest): (Vec<Queued>, Vec<Queued>) =
        all.into_iter().partition(|q| latched[q.m.topic]);
    for q in first {
        d.send(q.m);
    }
    heap.extend(rest.into_iter().map(Reverse));
}

struct Queued {
    time: i64,
    seq: u64,
    m: Message,
}

impl PartialEq for Queued {
    fn eq(&self, o: &Self) -> bool {
        (self.time, self.seq) == (o.time, o.seq)
    }
}
impl Eq for Queued {}
impl PartialOrd for Queued {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Queued {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        (self.time, self.seq).cmp(&(o.time, o.seq))
    }
}

struct Dispatch<'a> {
    wants: &'a [Vec<usize>],
    inputs: Vec<SyncSender<ToExtractor>>,
    last_tick: Vec<i64>,
    stopped: bool,
    pace: Option<Pacing>,
}

/// A replay's pace: each message handed over when its log time, at `factor` times the
/// recording's speed, has come on the wall clock since the first message. Clones share that
/// origin, so a caller can tell when a recording time was due.
#[derive(Debug, Clone)]
pub struct Pacing {
    factor: f64,
    origin: Arc<OnceLock<(Instant, i64)>>,
}

impl Pacing {
    /// A pace of `factor` (> 0) times the recording's speed.
    pub fn new(factor: f64) -> Self {
        Self {
            factor,
            origin: Arc::default(),
        }
    }

    /// The wall instant at which recording time `t` is due; `None` before the first message.
    pub fn due(&self, t: i64) -> Option<Instant> {
        let (wall0, t0) = *self.origin.get()?;
        // latched messages released first may be stamped later than what follows them
        let ahead = (t - t0).max(0) as f64 / self.factor;
        Some(wall0 + Duration::from_nanos(ahead as u64))
    }

    fn wait_for(&self, t: i64) {
        self.origin.get_or_init(|| (Instant::now(), t));
        if let Some(wait) = self
            .due(t)
            .and_then(|due| due.checked_duration_since(Instant::now()))
        {
            std::thread::sleep(wait);
        }
    }
}

impl Dispatch<'_> {
    fn send(&mut self, m: Message) {
        if self.stopped {
            return;
        }
        let t = m.log_time;
        if let Some(p) = &self.pace {
            p.wait_for(t);
        }
        let m = Arc::new(m);
        for (i, w) in self.wants.iter().enumerate() {
            let msg = if w.contains(&m.topic) {
                self.last_tick[i] = self.last_tick[i].max(t);
                ToExtractor::Message(m.clone())
            } else if t - self.last_tick[i] >= TICK_NANOS {
                self.last_tick[i] = t;
                ToExtractor::Tick(t)
            } else {
                continue;
            };
            if self.inputs[i].send(msg).is_err() {
                self.stopped = true;
                return;
            }
        }
    }
}

/// One extractor's thread.
fn extract(
    ex: usize,
    mut run: Box<dyn StreamingExtractor>,
    rx: Receiver<ToExtractor>,
    tx: SyncSender<Event>,
    topics: &[String],
) {
    let mut progress = i64::MIN;
    for m in rx.iter() {
        let mut emitted = Emitted::default();
        match m {
            ToExtractor::Message(m) => {
                progress = progress.max(m.log_time);
                if let Err(e) = run.push(&topics[m.topic], m.log_time, &m.data, &mut emitted) {
                    let _ = tx.send(Event::Failed(e));
                    return;
                }
            }
            ToExtractor::Tick(t) => progress = progress.max(t),
        }
        // frames from the oldest held input on wait for what it gives
        let event = Event::Out {
            ex,
            emitted,
            progress: run.held_since().map_or(progress, |h| progress.min(h)),
            at: Instant::now(),
        };
        if tx.send(event).is_err() {
            return;
        }
    }
    let mut emitted = Emitted::default();
    let event = match run.finish(&mut emitted) {
        Ok(()) => Event::Done {
            ex,
            emitted,
            at: Instant::now(),
        },
        Err(e) => Event::Failed(e),
    };
    let _ = tx.send(event);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pacing_holds_each_message_to_its_scaled_log_time() {
        let p = Pacing::new(4.0);
        assert!(p.due(0).is_none(), "no origin before the first message");
        let start = Instant::now();
        p.wait_for(1_000_000_000);
        // 0.2 s of recording at 4 times its speed: 50 ms of wall time
        p.wait_for(1_200_000_000);
        assert!(start.elapsed() >= Duration::from_millis(50));
        let shared = p.clone();
        assert_eq!(
            shared.due(1_400_000_000).unwrap() - p.due(1_000_000_000).unwrap(),
            Duration::from_millis(100)
        );
        // a message stamped before the first one is not held at all
        assert_eq!(p.due(0), p.due(1_000_000_000));
    }
}

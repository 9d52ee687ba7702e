//! The Kinect stage: skeleton frames on the Kinect's own clock grid, and the skeleton
//! truth table (noise-free segment centres of every tracked body).

use std::path::Path;

use rand_chacha::ChaCha8Rng;

use super::{Ctx, Msg, Outbox};
use crate::recording::msgs::{Header, Skeletons};
use crate::recording::topics::frame;
use crate::simulate::kinect::{segments, views, Tracker, TrackerRules, View};
use crate::simulate::motion::BodyState;
use crate::simulate::plan::SEC;
use crate::simulate::truth::{self, Cell, Rows};
use crate::simulate::SimError;

/// Delay from a depth frame to its message in the log, nanoseconds.
const LOG_DELAY_NANOS: i64 = 20_000_000;

/// The skeleton tracker between frames.
pub struct KinectStage {
    tracker: Tracker,
    rng: ChaCha8Rng,
    period: i64,
    /// Session time of the next depth frame.
    next: i64,
    tracked_now: Vec<bool>,
    in_view_now: Vec<bool>,
    rows: Rows,
}

impl KinectStage {
    pub fn new(ctx: &Ctx) -> Self {
        let n = ctx.plan.people.len();
        let mut rng = ctx.rng(4);
        let rules = TrackerRules::of(ctx.cfg.profile);
        let tracker = Tracker::new(n, &ctx.cfg.sensors, rules, &mut rng);
        let period = (SEC as f64 / ctx.cfg.sensors.kinect_rate_hz).round() as i64;
        // Kinect frames are on the Kinect clock grid: kinect time k * period.
        let lead = ctx.plan.kinect_lead_nanos;
        let next = (lead + period - 1) / period * period - lead;
        Self {
            tracker,
            rng,
            period,
            next,
            tracked_now: vec![false; n],
            in_view_now: vec![false; n],
            rows: Rows::new(truth::SKELETONS),
        }
    }

    /// Whether person `i` was (in the view, tracked) at the latest depth frame.
    pub fn seen(&self, i: usize) -> (bool, bool) {
        (self.in_view_now[i], self.tracked_now[i])
    }

    /// Every depth frame before session time `t_end`.
    pub fn step(&mut self, ctx: &Ctx, t_end: i64, out: &mut Outbox) {
        while self.next < t_end {
            let tk = self.next;
            self.next += self.period;
            if tk < 0 || tk >= ctx.dur {
                continue;
            }
            self.frame(ctx, tk, out);
        }
    }

    fn frame(&mut self, ctx: &Ctx, tk: i64, out: &mut Outbox) {
        let (st, _) = ctx.scene(tk);
        let input: Vec<Option<(BodyState, f64)>> = st
            .iter()
            .zip(&ctx.plan.people)
            .map(|(b, p)| b.clone().map(|b| (b, p.traits.stature_m)))
            .collect();
        let vs = views(ctx.world.kinect, &input);
        let sitting: Vec<bool> = st
            .iter()
            .map(|b| b.as_ref().is_some_and(|b| b.sitting))
            .collect();
        let bodies = self.tracker.frame(tk, &vs, &sitting, &mut self.rng);
        self.tracked_now.iter_mut().for_each(|x| *x = false);
        for (i, v) in vs.iter().enumerate() {
            self.in_view_now[i] = v.as_ref().is_some_and(|v| v.in_view);
        }
        for (p, body) in &bodies {
            self.tracked_now[*p] = true;
            let v = vs[*p].as_ref().expect("tracked people are seen");
            self.rows
                .push(skeleton_row(ctx, tk, *p, body.tracking_id, v));
        }
        out.post(
            ctx.start + tk + LOG_DELAY_NANOS,
            Msg::Skel(Skeletons {
                header: Header::new(ctx.kinect_stamp(tk), frame::KINECT),
                bodies: bodies.into_iter().map(|(_, b)| b).collect(),
            }),
        );
    }

    /// Writes the skeletons table.
    pub fn write_truth(self, tdir: &Path, id: &str) -> Result<(), SimError> {
        self.rows
            .write(&tdir.join(format!("{id}_skeletons.parquet")), id)
    }
}

/// One row of the skeletons table: the noise-free segments of a tracked body.
fn skeleton_row(ctx: &Ctx, tk: i64, person: usize, tracking_id: u32, v: &View) -> Vec<Cell> {
    let (c, r) = segments(&v.sdk);
    let mut cells = vec![
        Cell::I(ctx.start + tk),
        Cell::S(ctx.plan.people[person].id.clone()),
        Cell::I(tracking_id as i64),
    ];
    for s in c {
        cells.extend(s.iter().map(|&x| Cell::N(x)));
    }
    cells.extend(r.iter().map(|&x| Cell::N(x)));
    cells
}

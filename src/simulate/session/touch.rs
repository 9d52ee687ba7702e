//! The tablet stage: every planned touch, at a random cell of the game's 3 x 3 grid.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::{Ctx, Msg, Outbox};
use crate::recording::msgs::{Header, Touch};

/// The session's touches in time order and how many were posted.
pub struct TouchStage {
    times: Vec<i64>,
    next: usize,
    rng: ChaCha8Rng,
}

impl TouchStage {
    pub fn new(ctx: &Ctx) -> Self {
        let mut times: Vec<i64> = ctx
            .plan
            .people
            .iter()
            .flat_map(|p| p.touches.iter().copied())
            .collect();
        times.sort();
        Self {
            times,
            next: 0,
            rng: ctx.rng(7),
        }
    }

    /// Every touch before session time `t_end`.
    pub fn step(&mut self, ctx: &Ctx, t_end: i64, out: &mut Outbox) {
        while self.next < self.times.len() && self.times[self.next] < t_end {
            let tt = self.times[self.next];
            self.next += 1;
            let rng = &mut self.rng;
            let (gx, gy) = (rng.gen_range(0..3), rng.gen_range(0..3));
            let x = (gx as f32 + 0.5) / 3.0 + rng.gen_range(-0.08..0.08f32);
            let y = (gy as f32 + 0.5) / 3.0 + rng.gen_range(-0.08..0.08f32);
            out.post(
                ctx.start + tt,
                Msg::Touch(Touch {
                    header: Header::new(ctx.start + tt, "tablet"),
                    x,
                    y,
                }),
            );
        }
    }
}

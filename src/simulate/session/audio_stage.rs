//! The microphone-array stage: 4-channel audio blocks (room noise plus every utterance,
//! delayed and attenuated to each microphone) and the Kinect SDK's sound-source reports.

use std::collections::HashMap;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::{mouth, Ctx, Msg, Outbox};
use crate::recording::msgs::{AudioDataStamped, Header, SoundSource};
use crate::recording::topics::frame;
use crate::simulate::audio::{
    self, add_delayed, fractional_filters, mic_delay, synth_utterance, RoomNoise, CHANNELS, RATE,
};
use crate::simulate::plan::{session_seed, SEC};

/// Period of the SDK's sound-source reports, nanoseconds (8 Hz).
const SOURCE_PERIOD_NANOS: i64 = 125_000_000;
/// Nanoseconds per audio sample.
const SAMPLE_NANOS: i64 = SEC / RATE as i64;

/// The array between blocks.
pub struct AudioStage {
    rng: ChaCha8Rng,
    noise: RoomNoise,
    filters: Vec<[f32; audio::TAPS]>,
    /// Synthesised utterances still being heard, by (person, utterance).
    utt_cache: HashMap<(usize, usize), Vec<f32>>,
    block: usize,
    block_nanos: i64,
    next_block: i64,
    next_source: i64,
    prev_angle: f64,
}

impl AudioStage {
    pub fn new(ctx: &Ctx) -> Self {
        let sp = &ctx.cfg.sensors;
        let mut rng = ctx.rng(5);
        let noise = RoomNoise::new(&mut rng, sp.noise_level);
        Self {
            rng,
            noise,
            filters: fractional_filters(),
            utt_cache: HashMap::new(),
            block: (RATE * sp.audio_block_ms / 1000) as usize,
            block_nanos: sp.audio_block_ms as i64 * 1_000_000,
            next_block: 0,
            next_source: 0,
            prev_angle: 0.0,
        }
    }

    /// Every audio block and sound-source report before session time `t_end`.
    pub fn step(&mut self, ctx: &Ctx, t_end: i64, out: &mut Outbox) {
        while self.next_block < t_end {
            let tb = self.next_block;
            self.next_block += self.block_nanos;
            if tb < ctx.dur {
                self.audio_block(ctx, tb, out);
            }
        }
        while self.next_source < t_end {
            let ts = self.next_source;
            self.next_source += SOURCE_PERIOD_NANOS;
            if ts < ctx.dur {
                self.source_report(ctx, ts, out);
            }
        }
    }

    fn audio_block(&mut self, ctx: &Ctx, tb: i64, out: &mut Outbox) {
        let mut chans: [Vec<f32>; CHANNELS] = std::array::from_fn(|_| vec![0.0f32; self.block]);
        self.noise.fill(&mut chans);
        let (st, _) = ctx.scene(tb + self.block_nanos / 2);
        for (pi, p) in ctx.plan.people.iter().enumerate() {
            let Some(b) = &st[pi] else { continue };
            let lo = p.utterances.partition_point(|u| u.1 < tb - 50_000_000);
            for (ui, u) in p.utterances.iter().enumerate().skip(lo) {
                if u.0 >= tb + self.block_nanos {
                    break;
                }
                let src = self
                    .utt_cache
                    .entry((pi, ui))
                    .or_insert_with(|| utterance(ctx, pi, ui));
                let m = mouth(b, p.traits.stature_m);
                let gain = ctx.cfg.sensors.speech_level * p.traits.voice_gain;
                for (c, ch) in chans.iter_mut().enumerate() {
                    let (delay, d) = mic_delay(ctx.world.kinect, m, c);
                    let g = (gain / d.max(0.3)) as f32;
                    add_delayed(
                        ch,
                        tb / SAMPLE_NANOS,
                        src,
                        u.0 / SAMPLE_NANOS,
                        delay,
                        g,
                        &self.filters,
                    );
                }
            }
        }
        let plan = ctx.plan;
        self.utt_cache
            .retain(|&(pi, ui), _| plan.people[pi].utterances[ui].1 > tb - 100_000_000);
        out.post(
            ctx.start + tb + self.block_nanos + 5_000_000,
            Msg::Audio(AudioDataStamped {
                header: Header::new(ctx.kinect_stamp(tb), frame::KINECT),
                data: audio::to_s16le(&chans),
            }),
        );
    }

    /// The SDK's report: the bearing of the loudest speaker (by SNR at the array).
    fn source_report(&mut self, ctx: &Ctx, ts: i64, out: &mut Outbox) {
        let sp = &ctx.cfg.sensors;
        let (st, spk) = ctx.scene(ts);
        let mut best: Option<(f64, f64)> = None;
        for (i, b) in st.iter().enumerate() {
            let Some(b) = b else { continue };
            if !spk[i] {
                continue;
            }
            let p = &ctx.plan.people[i];
            let m = mouth(b, p.traits.stature_m);
            let (dx, dy) = (m[0] - ctx.world.kinect[0], m[1] - ctx.world.kinect[1]);
            let d = dx.hypot(dy);
            let level = sp.speech_level * p.traits.voice_gain / d.max(0.3);
            let snr = 20.0 * (level / sp.noise_level.max(1.0)).log10();
            let mut a = dy.atan2(dx);
            // A linear array cannot tell front from back.
            if a.abs() > std::f64::consts::FRAC_PI_2 {
                a = a.signum() * std::f64::consts::PI - a;
            }
            if best.is_none_or(|(_, s)| snr > s) {
                best = Some((a, snr));
            }
        }
        let (beam, angle, conf) = audio::sound_source(best, self.prev_angle, &mut self.rng);
        self.prev_angle = angle as f64;
        out.post(
            ctx.start + ts + 10_000_000,
            Msg::Sound(SoundSource {
                header: Header::new(ctx.kinect_stamp(ts), frame::KINECT),
                beam_angle: beam,
                source_angle: angle,
                confidence: conf,
            }),
        );
    }
}

/// The waveform of utterance `ui` of person `pi`, from its own random stream.
fn utterance(ctx: &Ctx, pi: usize, ui: usize) -> Vec<f32> {
    let p = &ctx.plan.people[pi];
    let u = p.utterances[ui];
    let stream = 1000 + (pi as u64) * 1_000_000 + ui as u64;
    let mut r = ChaCha8Rng::seed_from_u64(session_seed(ctx.cfg.seed, ctx.plan.index, stream));
    synth_utterance(
        ((u.1 - u.0) / SAMPLE_NANOS) as usize,
        p.traits.f0_hz,
        &mut r,
    )
}

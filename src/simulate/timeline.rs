//! Builds each session's timeline from the scenario rules: the walks through doors and
//! waypoints, stops, sitting at the card table, the approach to the robot, the game, the
//! way back, plus touches, utterances and the experimenter's notes.

use std::f64::consts::PI;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use super::behaviour::{Behaviour, Crossing};
use super::config::{SimConfig, FRAME_NANOS};
use super::motion::{walk_duration, walk_time_at};
use super::plan::{
    session_seed, Activity, Attention, Episode, PersonPlan, Segment, SessionPlan, Traits, SEC,
};
use super::world::{dist2, node, World, P2};
use crate::recording::notes::{Door, Note, NoteEvent, Task};

mod scenario2;
pub use scenario2::build_scenario2;

/// Stretch factors used to fit the corpus duration: free time (outside gaps, card playing)
/// is multiplied by `k`, game durations by `play`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elastic {
    pub k: f64,
    pub play: f64,
}

fn secs(s: f64) -> i64 {
    (s * SEC as f64).round() as i64
}

/// One person's timeline under construction.
struct Tl<'a> {
    world: &'a World,
    speed: f64,
    segs: Vec<Segment>,
    t: i64,
    pos: P2,
    node: usize,
    sit_since: Option<(i64, usize)>,
}

impl<'a> Tl<'a> {
    fn new(world: &'a World, traits: &Traits) -> Self {
        Self {
            world,
            speed: traits.speed_mps,
            segs: Vec::new(),
            t: 0,
            pos: [0.0, 0.0],
            node: 0,
            sit_since: None,
        }
    }

    /// Walks through `pts` (prepending the current position); returns the time at each point.
    fn walk(&mut self, pts: &[P2], att: Attention) -> Vec<i64> {
        let mut path = vec![self.pos];
        for &p in pts {
            if dist2(p, *path.last().expect("non-empty")) > 1e-6 {
                path.push(p);
            }
        }
        let mut cum = vec![0.0];
        for w in path.windows(2) {
            cum.push(cum.last().expect("non-empty") + dist2(w[0], w[1]).sqrt());
        }
        let len = *cum.last().expect("non-empty");
        let t0 = self.t;
        // from and to a standstill at a pedestrian's acceleration (`motion::walked`)
        let dur = secs(walk_duration(len, self.speed));
        let times: Vec<i64> = cum
            .iter()
            .map(|&c| t0 + secs(walk_time_at(c, len, self.speed)))
            .collect();
        if dur > 0 {
            self.segs.push(Segment {
                t0,
                t1: t0 + dur,
                act: Activity::Walk {
                    path: path.clone(),
                    cum,
                    speed: self.speed,
                },
                att,
            });
            self.t += dur;
        }
        self.pos = *path.last().expect("non-empty");
        times
    }

    fn walk_to_node(&mut self, to: usize, att: Attention) {
        let r = self.world.route(self.node, to);
        self.walk(&r, att);
        self.node = to;
    }

    fn stand(&mut self, dur: i64, yaw: f64, att: Attention) {
        if dur > 0 {
            self.segs.push(Segment {
                t0: self.t,
                t1: self.t + dur,
                act: Activity::Stand { pos: self.pos, yaw },
                att,
            });
            self.t += dur;
        }
    }

    /// Enters by `door` starting now; returns the time the door line is crossed.
    fn enter(&mut self, door: Door, att: Attention) -> i64 {
        let (inside, outside) = World::door_nodes(door);
        self.pos = self.world.nodes[outside];
        let times = self.walk(&[World::door_point(door), self.world.nodes[inside]], att);
        self.node = inside;
        times[1]
    }

    /// Leaves by `door` from the current node; returns the time the door line is crossed.
    fn exit(&mut self, door: Door, att: Attention) -> i64 {
        let (inside, outside) = World::door_nodes(door);
        self.walk_to_node(inside, att);
        let times = self.walk(&[World::door_point(door), self.world.nodes[outside]], att);
        self.node = outside;
        times[1]
    }

    fn sit_open(&mut self, chair: usize) {
        self.sit_since = Some((self.t, chair));
    }

    fn sit_close(&mut self, until: i64) {
        if let Some((t0, chair)) = self.sit_since.take() {
            if until > t0 {
                self.segs.push(Segment {
                    t0,
                    t1: until,
                    act: Activity::Sit { chair },
                    att: Attention::Table,
                });
            }
            self.t = until.max(self.t);
        }
    }
}

fn random_door(rng: &mut ChaCha8Rng, not: Option<Door>) -> Door {
    loop {
        let d = [Door::A, Door::B, Door::C][rng.gen_range(0..3)];
        if Some(d) != not {
            return d;
        }
    }
}

fn play_duration(cfg: &SimConfig, rng: &mut ChaCha8Rng, e: Elastic) -> i64 {
    let u: f64 = rng.gen();
    let p = &cfg.plan;
    secs((p.play_min_s + (p.play_max_s - p.play_min_s) * u.powf(1.7)) * e.play)
}

/// Goes from where `tl` is to the robot, plays, and stands a moment; returns the episode
/// times (decide, first touch, last touch) and the touches. In the `realistic` world the
/// approach may curve and pause, and the player may turn away before the last touch
/// (`behaviour.rs`).
fn approach_and_play(
    tl: &mut Tl,
    traits: &Traits,
    rng: &mut ChaCha8Rng,
    bh: &mut Behaviour,
    play: i64,
) -> (i64, i64, i64) {
    let bearing: f64 = rng.gen_range(-0.25..0.25);
    let spot = [
        traits.play_distance_m * bearing.cos(),
        traits.play_distance_m * bearing.sin(),
    ];
    let pre_first = secs(rng.gen_range(1.5..3.0));
    let after_last = secs(rng.gen_range(1.0..2.5));
    let decide = tl.t;
    let mut pts = Vec::new();
    if tl.node == node::TABLE_SE {
        pts.push(tl.world.nodes[node::LIVING]);
    }
    match bh.approach(tl.pos, &pts, spot) {
        None => {
            pts.push(spot);
            tl.walk(&pts, Attention::Robot);
        }
        Some(a) => match a.pause {
            None => {
                tl.walk(&a.path, Attention::Robot);
            }
            Some((i, wait)) => {
                tl.walk(&a.path[..=i], Attention::Robot);
                let yaw = (-tl.pos[1]).atan2(-tl.pos[0]);
                tl.stand(wait, yaw, Attention::Robot);
                tl.walk(&a.path[i + 1..], Attention::Robot);
            }
        },
    }
    tl.node = node::FRONT;
    let yaw = (-spot[1]).atan2(-spot[0]);
    let first = tl.t + pre_first;
    let last = first + play;
    let early = bh.early_leave();
    let stay = if early > 0 { -early } else { after_last };
    tl.stand(pre_first + play + stay, yaw, Attention::Play);
    (decide, first, last)
}

fn touches(rng: &mut ChaCha8Rng, first: i64, last: i64) -> Vec<i64> {
    let mut v = vec![first];
    let mut t = first;
    loop {
        t += secs(rng.gen_range(0.55..1.5));
        if t >= last - secs(0.4) {
            break;
        }
        v.push(t);
    }
    v.push(last);
    v
}

fn note(t: i64, who: &str, event: NoteEvent) -> Note {
    Note {
        time_nanos: t,
        participant: who.to_string(),
        event,
        text: String::new(),
    }
}

/// Adds the note-taker's slack and the session bounds; fills the session fields.
#[allow(clippy::too_many_arguments)]
fn finish(
    cfg: &SimConfig,
    index: usize,
    scenario: u8,
    end: i64,
    mut people: Vec<PersonPlan>,
    episodes: Vec<Episode>,
    mut notes: Vec<Note>,
    elastic: i64,
    play: i64,
) -> SessionPlan {
    let n_frames = (end + FRAME_NANOS - 1) / FRAME_NANOS;
    let end = n_frames * FRAME_NANOS;
    let mut rng = ChaCha8Rng::seed_from_u64(session_seed(cfg.seed, index, 2));
    let slack = Normal::new(0.0, 1.5).expect("valid normal");
    for n in notes.iter_mut() {
        let s: f64 = slack.sample(&mut rng);
        n.time_nanos = (n.time_nanos + secs(s.clamp(-4.0, 4.0))).clamp(0, end);
    }
    notes.push(note(0, "", NoteEvent::SessionStart));
    notes.push(note(end, "", NoteEvent::SessionEnd));
    notes.sort_by_key(|n| n.time_nanos);
    for p in people.iter_mut() {
        p.utterances.sort();
        p.touches.sort();
    }
    people.sort_by(|a, b| a.id.cmp(&b.id));
    SessionPlan {
        id: format!("S{:02}", index + 1),
        index,
        scenario,
        n_frames: n_frames as u64,
        start_nanos: (1_400_000_000 + index as i64 * 86_400 + 9 * 3600) * SEC,
        kinect_lead_nanos: secs(rng.gen_range(5.0..60.0)),
        people,
        episodes,
        notes,
        elastic_nanos: elastic,
        play_nanos: play,
    }
}

/// Occasional remarks to oneself while playing: about one every 20 s, 30 % of the time.
fn play_remarks(rng: &mut ChaCha8Rng, first: i64, last: i64, out: &mut Vec<(i64, i64)>) {
    let mut t = first + secs(rng.gen_range(2.0..20.0));
    while t < last {
        if rng.gen_bool(0.3) {
            out.push((t, t + secs(rng.gen_range(0.5..1.5))));
        }
        t += secs(20.0);
    }
}

/// Scenario 1, passing by: crossings through random doors ignoring the robot, then the game.
pub fn build_scenario1(
    cfg: &SimConfig,
    world: &World,
    index: usize,
    who: &(String, Traits),
    e: Elastic,
) -> SessionPlan {
    let mut rng = ChaCha8Rng::seed_from_u64(session_seed(cfg.seed, index, 0));
    let mut rng_t = ChaCha8Rng::seed_from_u64(session_seed(cfg.seed, index, 1));
    let (id, traits) = who;
    let mut tl = Tl::new(world, traits);
    let mut bh = Behaviour::new(cfg, index);
    let mut notes = Vec::new();
    let mut elastic = 0i64;
    let stretch = |s: f64, el: &mut i64| {
        let d = secs(s * e.k);
        *el += d;
        d
    };
    tl.t = stretch(rng.gen_range(4.0..15.0), &mut elastic);
    let n_cross = rng.gen_range(cfg.plan.crossings_min..=cfg.plan.crossings_max);
    for _ in 0..n_cross {
        let din = random_door(&mut rng, None);
        let dout = random_door(&mut rng, Some(din));
        let pause = rng.gen_bool(0.3);
        let stop_node = [node::EMPTY, node::HUB, node::KITCHEN, node::LIVING][rng.gen_range(0..4)];
        let stop = secs(rng.gen_range(1.0..4.0));
        let gap = rng.gen_range(5.0..25.0);
        let crossing = bh.crossing();
        let att = match crossing {
            Crossing::Ignore => Attention::Ignore,
            _ => Attention::Glance,
        };
        let t_in = tl.enter(din, att);
        notes.push(note(t_in, id, NoteEvent::Enter(din)));
        if let Crossing::Watch { spot, watch } = crossing {
            let near = world.nearest_node(spot);
            tl.walk_to_node(near, att);
            tl.walk(&[spot], att);
            let yaw = (-spot[1]).atan2(-spot[0]);
            tl.stand(watch, yaw, Attention::Watch);
            tl.walk(&[world.nodes[near]], att);
        }
        if pause {
            tl.walk_to_node(stop_node, att);
            let yaw = rng_t.gen_range(-PI..PI);
            tl.stand(stop, yaw, Attention::Ignore);
        }
        let t_out = tl.exit(dout, att);
        notes.push(note(t_out, id, NoteEvent::Leave(dout)));
        tl.t += stretch(gap, &mut elastic);
    }
    let din = random_door(&mut rng, None);
    let dout = random_door(&mut rng, None);
    let wander = rng.gen_bool(0.5);
    let wander_node = [node::EMPTY, node::HUB, node::KITCHEN, node::LIVING][rng.gen_range(0..4)];
    let wander_stand = secs(rng.gen_range(2.0..8.0));
    let wander_yaw = rng.gen_range(-PI..PI);
    let invite = secs(rng.gen_range(2.0..5.0));
    let play = play_duration(cfg, &mut rng, e);
    notes.push(note(
        tl.t - invite,
        id,
        NoteEvent::TaskAsked(Task::Interact),
    ));
    let t_in = tl.enter(din, Attention::Ignore);
    notes.push(note(t_in, id, NoteEvent::Enter(din)));
    if wander {
        tl.walk_to_node(wander_node, Attention::Ignore);
        tl.stand(wander_stand, wander_yaw, Attention::Ignore);
    }
    let (decide, first, last) = approach_and_play(&mut tl, traits, &mut rng, &mut bh, play);
    notes.push(note(last, id, NoteEvent::TaskDone(Task::Interact)));
    let near = if tl.pos[1] > 0.0 {
        node::HUB
    } else {
        node::FRONT
    };
    tl.walk(&[world.nodes[near]], Attention::Ignore);
    tl.node = near;
    let leave_end = tl.exit(dout, Attention::Ignore);
    notes.push(note(leave_end, id, NoteEvent::Leave(dout)));
    let end = tl.t + secs(4.0);
    let mut utterances = Vec::new();
    play_remarks(&mut rng_t, first, last, &mut utterances);
    let person = PersonPlan {
        id: id.clone(),
        traits: traits.clone(),
        segments: tl.segs,
        utterances,
        touches: touches(&mut rng_t, first, last),
    };
    let ep = Episode {
        person: id.clone(),
        decide,
        first_touch: first,
        last_touch: last,
        leave_end,
    };
    finish(
        cfg,
        index,
        1,
        end,
        vec![person],
        vec![ep],
        notes,
        elastic,
        play,
    )
}

//! The scenario plan: who takes part in which session, what each participant does and when
//! (walks, stands, sits, plays the game, speaks), the true interaction episodes and the
//! experimenter's notes. Everything here is decided before any sensor is simulated, so the
//! corpus's numbers (participants, interactions, frames, classes) come from the plan alone.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::config::{SimConfig, FRAME_NANOS};
use super::timeline::{build_scenario1, build_scenario2, Elastic};
use super::world::{World, P2};
use super::SimError;
use crate::recording::notes::Note;

pub const SEC: i64 = 1_000_000_000;

/// What a participant looks and moves like; the same in every session they are in.
#[derive(Debug, Clone, PartialEq)]
pub struct Traits {
    pub stature_m: f64,
    pub speed_mps: f64,
    pub step_m: f64,
    /// Lateral distance between the two shins, metres (~0.3).
    pub leg_gap_m: f64,
    pub shin_radius_m: f64,
    /// Mean voice pitch, Hz.
    pub f0_hz: f64,
    /// Voice loudness factor.
    pub voice_gain: f64,
    /// How far from the robot centre the participant stands to play, metres.
    pub play_distance_m: f64,
    pub shirt: [u8; 3],
    pub trousers: [u8; 3],
}

/// What a body does during a segment.
#[derive(Debug, Clone, PartialEq)]
pub enum Activity {
    /// Walks `path` at `speed` m/s; `cum[i]` is the arc length at `path[i]`.
    Walk {
        path: Vec<P2>,
        cum: Vec<f64>,
        speed: f64,
    },
    Stand {
        pos: P2,
        yaw: f64,
    },
    /// Sits on chair `chair` of the world.
    Sit {
        chair: usize,
    },
}

/// Where attention goes during a segment (drives shoulders and head).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Attention {
    /// Going about one's business; the robot is ignored.
    Ignore,
    /// Going about one's business, looking at the robot when near it (`realistic` world).
    Glance,
    /// Standing near the robot, watching it, without playing (`realistic` world).
    Watch,
    /// Heading for the robot: shoulders and head turn toward it.
    Robot,
    /// Playing the tablet game.
    Play,
    /// At the card table: looking at the table or at whoever speaks.
    Table,
    /// At the sink.
    Sink,
}

/// A time span of one person's plan, session-relative nanoseconds [t0, t1).
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub t0: i64,
    pub t1: i64,
    pub act: Activity,
    pub att: Attention,
}

/// One participant in one session.
#[derive(Debug, Clone, PartialEq)]
pub struct PersonPlan {
    pub id: String,
    pub traits: Traits,
    /// Sorted, non-overlapping; outside the room between segments with a gap.
    pub segments: Vec<Segment>,
    /// Utterances (start, end), sorted.
    pub utterances: Vec<(i64, i64)>,
    /// Tablet touch times, sorted.
    pub touches: Vec<i64>,
}

/// A true interaction episode (session-relative nanoseconds).
#[derive(Debug, Clone, PartialEq)]
pub struct Episode {
    pub person: String,
    /// Start of the final direct approach to the robot.
    pub decide: i64,
    pub first_touch: i64,
    pub last_touch: i64,
    /// End of the direct path away.
    pub leave_end: i64,
}

/// One planned session.
#[derive(Debug, Clone, PartialEq)]
pub struct SessionPlan {
    pub id: String,
    pub index: usize,
    /// 1 = passing by, 2 = playing cards.
    pub scenario: u8,
    pub n_frames: u64,
    /// Robot-clock time of the session start.
    pub start_nanos: i64,
    /// Seconds the Kinect ran before the session started (its clock's zero).
    pub kinect_lead_nanos: i64,
    pub people: Vec<PersonPlan>,
    pub episodes: Vec<Episode>,
    /// Experimenter notes with the note-taker's slack, session-relative times.
    pub notes: Vec<Note>,
    /// Elastic (stretchable) time and play time, used to fit the corpus duration.
    pub elastic_nanos: i64,
    pub play_nanos: i64,
}

impl SessionPlan {
    pub fn duration_nanos(&self) -> i64 {
        self.n_frames as i64 * FRAME_NANOS
    }
    pub fn participants(&self) -> Vec<String> {
        let mut v: Vec<String> = self.people.iter().map(|p| p.id.clone()).collect();
        v.sort();
        v
    }
}

/// Who does what, before timing: one entry per session.
#[derive(Debug, Clone, PartialEq)]
pub struct SessionSpec {
    pub scenario: u8,
    /// Indices into the participant list.
    pub people: Vec<usize>,
    /// Scenario 2: participants asked to interact (one entry per interaction).
    pub interactions: Vec<usize>,
    /// Scenario 2: participants asked to use the sink.
    pub sink: Vec<usize>,
}

/// The whole corpus plan.
#[derive(Debug, Clone, PartialEq)]
pub struct CorpusPlan {
    pub participants: Vec<(String, Traits)>,
    pub sessions: Vec<SessionPlan>,
}

impl CorpusPlan {
    pub fn total_frames(&self) -> u64 {
        self.sessions.iter().map(|s| s.n_frames).sum()
    }
}

/// A seed for stream `stream` of session `index`.
pub fn session_seed(seed: u64, index: usize, stream: u64) -> u64 {
    let mut x = seed
        ^ 0x9E37_79B9_7F4A_7C15u64.wrapping_mul(index as u64 + 1)
        ^ stream.wrapping_mul(0xD1B5_4A32_D192_ED03);
    // splitmix64 finaliser
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

pub(super) fn traits(rng: &mut ChaCha8Rng) -> Traits {
    let stature_m: f64 = rng.gen_range(1.55..1.92);
    let colour = |rng: &mut ChaCha8Rng| {
        [
            rng.gen_range(30..230u8),
            rng.gen_range(30..230u8),
            rng.gen_range(30..230u8),
        ]
    };
    Traits {
        stature_m,
        speed_mps: rng.gen_range(0.9..1.45),
        step_m: 0.41 * stature_m * rng.gen_range(0.9..1.1),
        leg_gap_m: rng.gen_range(0.26..0.34),
        shin_radius_m: rng.gen_range(0.05..0.07),
        f0_hz: if rng.gen_bool(0.5) {
            rng.gen_range(95.0..140.0)
        } else {
            rng.gen_range(170.0..240.0)
        },
        voice_gain: rng.gen_range(0.7..1.3),
        play_distance_m: rng.gen_range(0.75..1.05),
        shirt: colour(rng),
        trousers: colour(rng),
    }
}

/// Decides who is in which scenario and who interacts how often, meeting the counts of
/// `PlanParams` exactly: every scenario-1 participant plays once in their passing-by
/// session; the rest of the interactions happen in scenario 2.
pub fn allocate(cfg: &SimConfig, rng: &mut ChaCha8Rng) -> Result<Vec<SessionSpec>, SimError> {
    let p = &cfg.plan;
    let (n, i_tot, q_tot, b) = (
        p.participants,
        p.interactions,
        p.interacting_participants,
        p.both_scenarios,
    );
    // x = scenario-1-only participants; choose the largest feasible.
    let feasible = |x: usize| -> Option<(usize, usize, usize)> {
        let z = n.checked_sub(b + x)?; // scenario-2-only
        let s1 = x + b;
        let r = i_tot.checked_sub(s1)?; // interactions in scenario 2
        let q = q_tot.checked_sub(s1)?; // scenario-2-only participants who interact
        (q <= z
            && r >= q
            && r - q <= b + q
            && (b + z == 0 || b + z >= p.group_min)
            && (r == 0 || b + z > 0))
            .then_some((z, r, q))
    };
    let x = (0..=n - b).rev().find(|&x| feasible(x).is_some()).ok_or_else(|| SimError::Plan {
        detail: format!(
            "no assignment gives {n} participants, {i_tot} interactions by {q_tot} participants, {b} in both scenarios \
             (each scenario-1 participant plays once; at most 2 interactions each)"
        ),
    })?;
    let (z, r, q) = feasible(x).expect("checked");
    let mut ids: Vec<usize> = (0..n).collect();
    ids.shuffle(rng);
    let s1_only: Vec<usize> = ids[..x].to_vec();
    let both: Vec<usize> = ids[x..x + b].to_vec();
    let s2_only: Vec<usize> = ids[x + b..x + b + z].to_vec();
    // Scenario-2 interactions: the q scenario-2-only interactors once each, then extra ones
    // (second interaction of a scenario-2-only interactor, or a both-scenarios participant).
    let mut s2_inter: Vec<usize> = s2_only[..q].to_vec();
    let mut extra: Vec<usize> = s2_only[..q].iter().chain(both.iter()).copied().collect();
    extra.shuffle(rng);
    s2_inter.extend(extra.into_iter().take(r - q));
    let mut specs = Vec::new();
    for &pid in s1_only.iter().chain(both.iter()) {
        specs.push(SessionSpec {
            scenario: 1,
            people: vec![pid],
            interactions: vec![pid],
            sink: vec![],
        });
    }
    // Groups of group_min..=group_max.
    let mut s2_people: Vec<usize> = both.iter().chain(s2_only.iter()).copied().collect();
    s2_people.shuffle(rng);
    let m = s2_people.len();
    if m > 0 {
        let groups = m.div_ceil(p.group_max);
        if groups * p.group_min > m {
            return Err(SimError::Plan {
                detail: format!(
                    "{m} scenario-2 participants cannot form groups of {}..{}",
                    p.group_min, p.group_max
                ),
            });
        }
        let mut start = 0;
        for g in 0..groups {
            let size = m / groups + usize::from(g < m % groups);
            let people = s2_people[start..start + size].to_vec();
            start += size;
            specs.push(SessionSpec {
                scenario: 2,
                people,
                interactions: vec![],
                sink: vec![],
            });
        }
        let first_s2 = specs.len() - groups;
        for pid in s2_inter {
            let s = specs[first_s2..]
                .iter_mut()
                .find(|s| s.people.contains(&pid))
                .expect("every scenario-2 participant has a group");
            s.interactions.push(pid);
        }
        for s in specs[first_s2..].iter_mut() {
            for _ in 0..p.sink_tasks_per_group {
                let who = s.people[rng.gen_range(0..s.people.len())];
                s.sink.push(who);
            }
            s.interactions.shuffle(rng);
        }
    }
    specs.shuffle(rng);
    Ok(specs)
}

/// Plans the corpus: participants, sessions, timelines stretched so that the frames add up
/// to `plan.total_frames` exactly.
pub fn plan(cfg: &SimConfig, world: &World) -> Result<CorpusPlan, SimError> {
    let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
    let participants: Vec<(String, Traits)> = (0..cfg.plan.participants)
        .map(|i| (format!("P{:02}", i + 1), traits(&mut rng)))
        .collect();
    let specs = allocate(cfg, &mut rng)?;
    let build = |e: Elastic| -> Vec<SessionPlan> {
        specs
            .iter()
            .enumerate()
            .map(|(i, spec)| {
                let people: Vec<(String, Traits)> = spec
                    .people
                    .iter()
                    .map(|&p| participants[p].clone())
                    .collect();
                if spec.scenario == 1 {
                    build_scenario1(cfg, world, i, &people[0], e)
                } else {
                    let inter: Vec<String> = spec
                        .interactions
                        .iter()
                        .map(|&p| participants[p].0.clone())
                        .collect();
                    let sink: Vec<String> = spec
                        .sink
                        .iter()
                        .map(|&p| participants[p].0.clone())
                        .collect();
                    build_scenario2(cfg, world, i, &people, &inter, &sink, e)
                }
            })
            .collect()
    };
    let target = cfg.plan.total_frames as i64 * FRAME_NANOS;
    let mut e = Elastic { k: 1.0, play: 1.0 };
    let mut sessions = build(e);
    for _ in 0..5 {
        let total: i64 = sessions.iter().map(|s| s.duration_nanos()).sum();
        if (total - target).abs() < 10 * FRAME_NANOS * sessions.len() as i64 {
            break;
        }
        // Built lengths are already scaled by the current factors: undo them.
        let el = sessions.iter().map(|s| s.elastic_nanos).sum::<i64>() as f64 / e.k;
        let pl = sessions.iter().map(|s| s.play_nanos).sum::<i64>() as f64 / e.play;
        let fixed = total as f64 - e.k * el - e.play * pl;
        let need = target as f64 - fixed;
        // Stretch the free time first; shorten the games only when free time would vanish.
        if need - pl >= 0.25 * el {
            e.k = (need - pl) / el.max(1.0);
            e.play = 1.0;
        } else {
            e.k = 0.25;
            e.play = ((need - 0.25 * el) / pl.max(1.0)).clamp(0.02, 1.0);
        }
        sessions = build(e);
    }
    // The last session's quiet tail absorbs what is left (rounding), or is cut.
    let total: u64 = sessions.iter().map(|s| s.n_frames).sum();
    if let Some(last) = sessions.last_mut() {
        let want = last.n_frames as i64 + cfg.plan.total_frames as i64 - total as i64;
        last.n_frames = want.max(1) as u64;
        let end = last.duration_nanos();
        if let Some(n) = last
            .notes
            .iter_mut()
            .find(|n| matches!(n.event, crate::recording::notes::NoteEvent::SessionEnd))
        {
            n.time_nanos = end;
        }
        for n in last.notes.iter_mut() {
            n.time_nanos = n.time_nanos.min(end);
        }
    }
    for s in sessions.iter_mut() {
        super::bystanders::add(cfg, world, s);
    }
    Ok(CorpusPlan {
        participants,
        sessions,
    })
}

//! Scenario 2, the card game: arrivals, the phone's tasks (play with the robot, use the
//! sink), the players' talk at the table, departures.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::*;

/// Scenario 2, playing cards: the group enters and sits; the phone asks one at a time to do
/// a task (play with the robot, use the sink), done when they like; everyone leaves.
pub fn build_scenario2(
    cfg: &SimConfig,
    world: &World,
    index: usize,
    people: &[(String, Traits)],
    interactions: &[String],
    sink: &[String],
    e: Elastic,
) -> SessionPlan {
    let mut rng = ChaCha8Rng::seed_from_u64(session_seed(cfg.seed, index, 0));
    let mut rng_t = ChaCha8Rng::seed_from_u64(session_seed(cfg.seed, index, 1));
    let mut tls: Vec<Tl> = people.iter().map(|(_, t)| Tl::new(world, t)).collect();
    let mut bh = Behaviour::new(cfg, index);
    let mut chairs: Vec<usize> = (0..world.chairs.len()).collect();
    chairs.shuffle(&mut rng);
    let mut notes = Vec::new();
    let mut elastic = 0i64;
    let stretch = |s: f64, el: &mut i64| {
        let d = secs(s * e.k);
        *el += d;
        d
    };
    let t = stretch(rng.gen_range(5.0..15.0), &mut elastic);
    let mut order: Vec<usize> = (0..people.len()).collect();
    order.shuffle(&mut rng);
    let seated_at = enter_and_sit(
        world, people, &mut tls, &order, &chairs, t, &mut rng, &mut notes,
    );
    let mut tasks: Vec<(String, Task)> = interactions
        .iter()
        .map(|p| (p.clone(), Task::Interact))
        .collect();
    for s in sink {
        let pos = rng.gen_range(0..=tasks.len());
        tasks.insert(pos, (s.clone(), Task::Sink));
    }
    let mut t = seated_at + stretch(rng.gen_range(30.0..120.0), &mut elastic);
    let mut play_total = 0i64;
    let mut episodes = Vec::new();
    let mut plays = Vec::new();
    for (who, task) in &tasks {
        let i = people
            .iter()
            .position(|p| &p.0 == who)
            .expect("task for a group member");
        let delay = secs(rng.gen_range(5.0..40.0));
        let play = play_duration(cfg, &mut rng, e);
        let sink_time = secs(rng.gen_range(10.0..30.0));
        let gap = rng.gen_range(20.0..90.0);
        notes.push(note(t, who, NoteEvent::TaskAsked(*task)));
        let tl = &mut tls[i];
        let (_, chair_idx) = tl.sit_since.expect("seated when asked");
        let chair = world.chairs[chair_idx];
        tl.sit_close(t + delay);
        tl.node = chair.node;
        let linger = match task {
            Task::Interact => bh.linger(),
            _ => 0,
        };
        if linger > 0 {
            // the approach starts at the table: up, turned to the robot, then walking
            let yaw = (-tl.pos[1]).atan2(-tl.pos[0]);
            tl.stand(linger, yaw, Attention::Robot);
            tl.walk(&[world.nodes[chair.node]], Attention::Robot);
        } else {
            tl.walk(&[world.nodes[chair.node]], Attention::Ignore);
        }
        match task {
            Task::Interact => {
                play_total += play;
                let (decide, first, last) =
                    approach_and_play(tl, &people[i].1, &mut rng, &mut bh, play);
                // The direct approach starts when the participant gets up.
                let decide = decide.min(t + delay);
                tl.walk(&[world.nodes[chair.node]], Attention::Ignore);
                tl.walk(&[chair.feet], Attention::Table);
                notes.push(note(
                    first + (last - first),
                    who,
                    NoteEvent::TaskDone(*task),
                ));
                episodes.push(Episode {
                    person: who.clone(),
                    decide,
                    first_touch: first,
                    last_touch: last,
                    leave_end: tl.t,
                });
                plays.push((i, first, last));
            }
            _ => {
                tl.node = chair.node;
                tl.walk_to_node(node::SINK, Attention::Ignore);
                tl.stand(sink_time, world.sink_yaw, Attention::Sink);
                notes.push(note(tl.t, who, NoteEvent::TaskDone(*task)));
                tl.walk_to_node(chair.node, Attention::Ignore);
                tl.walk(&[chair.feet], Attention::Table);
            }
        }
        tl.sit_open(chair_idx);
        t = tl.t + stretch(gap, &mut elastic);
    }
    order.shuffle(&mut rng);
    let end = leave_all(world, people, &mut tls, &order, t, &mut rng, &mut notes) + secs(4.0);
    let mut plans: Vec<PersonPlan> = people
        .iter()
        .zip(tls)
        .map(|((id, traits), tl)| PersonPlan {
            id: id.clone(),
            traits: traits.clone(),
            segments: tl.segs,
            utterances: vec![],
            touches: vec![],
        })
        .collect();
    for &(i, first, last) in &plays {
        let mut tch = touches(&mut rng_t, first, last);
        plans[i].touches.append(&mut tch);
        let mut u = Vec::new();
        play_remarks(&mut rng_t, first, last, &mut u);
        plans[i].utterances.extend(u);
    }
    conversation(&mut rng_t, &mut plans, end);
    finish(
        cfg, index, 2, end, plans, episodes, notes, elastic, play_total,
    )
}

/// Scenario 2's arrivals: each member of the group in `order` enters (most by door B), walks
/// to a chair and sits, from `t` on; returns when the last one is seated.
#[allow(clippy::too_many_arguments)]
fn enter_and_sit(
    world: &World,
    people: &[(String, Traits)],
    tls: &mut [Tl],
    order: &[usize],
    chairs: &[usize],
    mut t: i64,
    rng: &mut ChaCha8Rng,
    notes: &mut Vec<Note>,
) -> i64 {
    let mut seated_at = 0i64;
    for &i in order {
        let door = if rng.gen_bool(0.6) {
            Door::B
        } else {
            random_door(rng, None)
        };
        t += secs(rng.gen_range(3.0..15.0));
        let tl = &mut tls[i];
        tl.t = t;
        let chair = world.chairs[chairs[i % chairs.len()]];
        let t_in = tl.enter(door, Attention::Ignore);
        notes.push(note(t_in, &people[i].0, NoteEvent::Enter(door)));
        tl.walk_to_node(chair.node, Attention::Ignore);
        tl.walk(&[chair.feet], Attention::Table);
        tl.sit_open(chairs[i % chairs.len()]);
        seated_at = seated_at.max(tl.t);
    }
    seated_at
}

/// Scenario 2's end: each member in `order` gets up and leaves by a door, from `t` on;
/// returns when the last one is out.
fn leave_all(
    world: &World,
    people: &[(String, Traits)],
    tls: &mut [Tl],
    order: &[usize],
    mut t: i64,
    rng: &mut ChaCha8Rng,
    notes: &mut Vec<Note>,
) -> i64 {
    let mut end = t;
    for &i in order {
        let door = random_door(rng, None);
        t += secs(rng.gen_range(2.0..10.0));
        let tl = &mut tls[i];
        let (_, chair_idx) = tl.sit_since.expect("seated at the end");
        tl.sit_close(t);
        let chair = world.chairs[chair_idx];
        tl.walk(&[world.nodes[chair.node]], Attention::Ignore);
        tl.node = chair.node;
        let t_out = tl.exit(door, Attention::Ignore);
        notes.push(note(t_out, &people[i].0, NoteEvent::Leave(door)));
        end = end.max(tl.t);
    }
    end
}

fn seated_through(p: &PersonPlan, t0: i64, t1: i64) -> bool {
    p.segments
        .iter()
        .any(|s| matches!(s.act, Activity::Sit { .. }) && s.t0 <= t0 && s.t1 >= t1)
}

/// Turn-taking talk among the seated players: utterances of 0.5-4 s, short gaps between
/// turns, sometimes a longer silence.
fn conversation(rng: &mut ChaCha8Rng, people: &mut [PersonPlan], end: i64) {
    let mut t = 0i64;
    let mut last: Option<usize> = None;
    while t < end {
        let dur = secs(rng.gen_range(0.5..4.0));
        let seated: Vec<usize> = (0..people.len())
            .filter(|&i| seated_through(&people[i], t, t + dur))
            .collect();
        if seated.len() >= 2 {
            let mut who = seated[rng.gen_range(0..seated.len())];
            if Some(who) == last && rng.gen_bool(0.7) {
                who = seated
                    [(seated.iter().position(|&s| s == who).expect("member") + 1) % seated.len()];
            }
            people[who].utterances.push((t, t + dur));
            last = Some(who);
            t += dur;
        } else {
            t += secs(0.5);
            continue;
        }
        t += if rng.gen_bool(0.15) {
            secs(rng.gen_range(3.0..8.0))
        } else {
            secs(rng.gen_range(0.15..1.5))
        };
    }
}

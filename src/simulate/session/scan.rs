//! The laser stage: one scan per 80 ms frame, and the per-frame truth that goes with it
//! (each person's pose and motion, the frame's label, who is nearest).
//!
//! In the `realistic` profile some people wear dark trousers (low reflectance: the laser
//! misses more of their shins) and some long coats or skirts that reach below laser height
//! and join their two legs into one outline ([`Clothing`]); on some crossings people pull a
//! trolley or a suitcase behind them ([`crate::simulate::carried`]).

use std::path::Path;

use rand_chacha::ChaCha8Rng;

use super::skeleton::KinectStage;
use super::{in_robot_frame, Ctx, Msg, Outbox};
use crate::recording::msgs::{Header, LaserScan};
use crate::recording::topics::frame;
use crate::simulate::carried::{self, Pulled};
use crate::simulate::config::{Profile, FRAME_NANOS, FRAME_S};
use crate::simulate::drive::{vec_to_robot, Pose};
use crate::simulate::laser::{self, Laser, Shape, Target};
use crate::simulate::motion::{BodyState, HEAD, HIP, SHOULDER, STANCE, TORSO};
use crate::simulate::plan::PersonPlan;
use crate::simulate::plan::SessionPlan;
use crate::simulate::truth::{self, label_at, Cell, Rows};
use crate::simulate::world::{wrap, Circle, World};
use crate::simulate::SimError;

/// Half the frame: velocities are central differences over one frame.
const HALF_FRAME_NANOS: i64 = FRAME_NANOS / 2;

/// The laser and the truth tables written at its rate.
pub struct ScanStage {
    laser: Laser,
    /// The base pose `laser` was placed at (a driving robot only).
    pose: Option<Pose>,
    rng: ChaCha8Rng,
    people_rows: Rows,
    frame_rows: Rows,
    realistic: bool,
    clothing: Vec<Clothing>,
    /// What each person pulls along on their crossings (`realistic` only).
    pulled: Vec<Vec<Pulled>>,
    /// Frames in which at least one skeleton was tracked.
    pub frames_with_skeleton: u64,
}

/// What a person wears at laser height (the same in every session).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Clothing {
    /// Dark, low-reflectance trousers or tights.
    pub dark: bool,
    /// A long coat or skirt whose hem is below laser height (20 cm).
    pub long_hem: bool,
}

/// Share of participants in dark trousers, and in long coats or skirts (guesses:
/// `corpus-schema/simulation.md`).
pub const DARK_SHARE: f64 = 0.25;
pub const LONG_HEM_SHARE: f64 = 0.1;

impl Clothing {
    /// The clothing of person `id`, from a hash of the id (so it is the same in every
    /// session and draws nothing from the session's random streams).
    pub fn of(id: &str) -> Self {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in id.bytes() {
            h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
        let h = crate::simulate::plan::session_seed(h, 0, 8);
        let u = |k: u32| ((h >> k) & 0xffff) as f64 / 65536.0;
        Self {
            dark: u(0) < DARK_SHARE,
            long_hem: u(16) < LONG_HEM_SHARE,
        }
    }
}

impl ScanStage {
    pub fn new(ctx: &Ctx) -> Self {
        Self {
            laser: Laser::new(ctx.world, &ctx.cfg.sensors),
            pose: None,
            rng: ctx.rng(3),
            people_rows: Rows::new(truth::PEOPLE),
            frame_rows: Rows::new(truth::FRAMES),
            realistic: ctx.cfg.profile == Profile::Realistic,
            clothing: ctx
                .plan
                .people
                .iter()
                .map(|p| Clothing::of(&p.id))
                .collect(),
            pulled: ctx
                .plan
                .people
                .iter()
                .map(|p| match ctx.cfg.profile {
                    Profile::Realistic => carried::pulled(p, ctx.world),
                    Profile::Clean => Vec::new(),
                })
                .collect(),
            frames_with_skeleton: 0,
        }
    }

    /// The scan of frame `t` and its truth rows; the Kinect columns of the people table
    /// come from `kinect`'s latest depth frame.
    pub fn step(&mut self, ctx: &Ctx, t: i64, kinect: &KinectStage, out: &mut Outbox) {
        // the laser casts in room coordinates, from wherever the base is
        let (st, spk) = ctx.scene_room(t);
        let pose = ctx.robot.as_ref().map(|r| r.at(t));
        if let Some(p) = pose {
            if self.pose != Some(p) {
                self.laser = Laser::at_pose(ctx.world, &ctx.cfg.sensors, p);
                self.pose = Some(p);
            }
        }
        // which person each target (shin, hem) belongs to; carried objects come after
        let mut whose = Vec::new();
        let mut owner = vec![usize::MAX; self.laser.beams()];
        let ranges = if self.realistic {
            let mut targets = targets(&st, &ctx.plan.people, &self.clothing, &mut whose);
            targets.extend(carried::targets(&st, &self.pulled, t));
            self.laser
                .scan_realistic_owned(&targets, &laser::REALISTIC, &mut self.rng, &mut owner)
        } else {
            let shins = shins(&st, ctx.plan, &mut whose);
            self.laser.scan_owned(&shins, &mut self.rng, &mut owner)
        };
        let mut returns = vec![0u32; st.len()];
        for (r, &k) in ranges.iter().zip(&owner) {
            if r.is_finite() {
                if let Some(&i) = whose.get(k) {
                    returns[i] += 1;
                }
            }
        }
        if (0..st.len()).any(|i| kinect.seen(i).1) {
            self.frames_with_skeleton += 1;
        }
        out.post(
            ctx.start + t + 2_000_000,
            Msg::Scan(self.message(ctx, t, ranges)),
        );
        self.truth(ctx, t, &st, &spk, kinect, pose, &returns);
    }

    fn message(&self, ctx: &Ctx, t: i64, ranges: Vec<f32>) -> LaserScan {
        let l = &self.laser;
        let n = ranges.len();
        LaserScan {
            header: Header::new(ctx.start + t, frame::LASER),
            angle_min: l.angle_min as f32,
            angle_max: (l.angle_min + (n - 1) as f64 * l.increment) as f32,
            angle_increment: l.increment as f32,
            time_increment: (FRAME_S / (n as f64 * 4.0 / 3.0)) as f32,
            scan_time: FRAME_S as f32,
            range_min: l.range_min as f32,
            range_max: l.range_max as f32,
            ranges,
            intensities: Vec::new(),
        }
    }

    /// The truth rows of scan `t`; `st` is the scene in room coordinates, `pose` the base's
    /// true pose when it drives (the rows are in its robot frame, velocities in its axes),
    /// `returns` the scan's returns off each person.
    #[allow(clippy::too_many_arguments)]
    fn truth(
        &mut self,
        ctx: &Ctx,
        t: i64,
        st: &[Option<BodyState>],
        spk: &[bool],
        kinect: &KinectStage,
        pose: Option<Pose>,
        returns: &[u32],
    ) {
        let plan = ctx.plan;
        let (st_a, _) = ctx.scene_room((t - HALF_FRAME_NANOS).max(0));
        let (st_b, _) = ctx.scene_room(t + HALF_FRAME_NANOS);
        let mut present = 0usize;
        let mut nearest: Option<(f64, usize)> = None;
        for (i, b) in st.iter().enumerate() {
            let Some(b) = b else { continue };
            if !World::in_room(b.pos) {
                continue;
            }
            present += 1;
            let v = match (&st_a[i], &st_b[i]) {
                (Some(a), Some(c)) => [
                    (c.pos[0] - a.pos[0]) / FRAME_S,
                    (c.pos[1] - a.pos[1]) / FRAME_S,
                ],
                _ => [0.0, 0.0],
            };
            let (b, v) = match &pose {
                Some(p) => (in_robot_frame(b, p), vec_to_robot(p, v)),
                None => (b.clone(), v),
            };
            let d = b.pos[0].hypot(b.pos[1]);
            if nearest.is_none_or(|(nd, _)| d < nd) {
                nearest = Some((d, i));
            }
            let mut row = person_row(ctx, t, i, &b, v, spk[i], kinect.seen(i));
            row.push(Cell::I(returns[i] as i64));
            self.people_rows.push(row);
        }
        let label = label_at(plan, present, t);
        self.frame_rows.push(vec![
            Cell::I(ctx.start + t),
            Cell::S(label.as_str().into()),
            Cell::I(present as i64),
            Cell::S(
                nearest
                    .map(|(_, i)| plan.people[i].id.clone())
                    .unwrap_or_default(),
            ),
        ]);
    }

    /// Writes the people and frames tables.
    pub fn write_truth(self, tdir: &Path, id: &str) -> Result<(), SimError> {
        self.people_rows
            .write(&tdir.join(format!("{id}_people.parquet")), id)?;
        self.frame_rows
            .write(&tdir.join(format!("{id}_frames.parquet")), id)
    }
}

/// One row of the people table (`corpus-schema/truth.md`); `seen` is (in the Kinect's
/// view, skeleton tracked) at the latest depth frame.
fn person_row(
    ctx: &Ctx,
    t: i64,
    i: usize,
    b: &BodyState,
    v: [f64; 2],
    speaking: bool,
    seen: (bool, bool),
) -> Vec<Cell> {
    let (in_view, tracked) = seen;
    let d = b.pos[0].hypot(b.pos[1]);
    let to_robot = (-b.pos[1]).atan2(-b.pos[0]);
    vec![
        Cell::I(ctx.start + t),
        Cell::S(ctx.plan.people[i].id.clone()),
        Cell::N(b.pos[0]),
        Cell::N(b.pos[1]),
        Cell::N(v[0]),
        Cell::N(v[1]),
        Cell::N(d),
        Cell::N(b.pos[1].atan2(b.pos[0])),
        Cell::N(b.yaw[STANCE]),
        Cell::N(b.yaw[HIP]),
        Cell::N(b.yaw[TORSO]),
        Cell::N(b.yaw[SHOULDER]),
        Cell::N(b.yaw[HEAD]),
        Cell::I(b.sitting as i64),
        Cell::I(speaking as i64),
        Cell::I(in_view as i64),
        Cell::I(tracked as i64),
        Cell::I((wrap(b.yaw[HEAD] - to_robot).abs() < 20f64.to_radians()) as i64),
    ]
}

/// The shins the laser sees: two circles per person in the scene; `whose` gets the person
/// of each.
fn shins(st: &[Option<BodyState>], plan: &SessionPlan, whose: &mut Vec<usize>) -> Vec<Circle> {
    let mut v = Vec::new();
    for (i, (b, p)) in st.iter().zip(&plan.people).enumerate() {
        if let Some(b) = b {
            for l in b.legs {
                whose.push(i);
                v.push(Circle {
                    c: l,
                    r: p.traits.shin_radius_m,
                });
            }
        }
    }
    v
}

/// What the `realistic` laser sees of each person: two shins, or one hem enclosing both,
/// dark or not; `whose` gets the person of each.
fn targets(
    st: &[Option<BodyState>],
    people: &[PersonPlan],
    clothing: &[Clothing],
    whose: &mut Vec<usize>,
) -> Vec<Target> {
    let mut v = Vec::new();
    for (i, ((b, p), c)) in st.iter().zip(people).zip(clothing).enumerate() {
        let Some(b) = b else { continue };
        let r = p.traits.shin_radius_m;
        if c.long_hem && !b.sitting {
            let [l, q] = b.legs;
            let mid = [(l[0] + q[0]) / 2.0, (l[1] + q[1]) / 2.0];
            let half = (l[0] - q[0]).hypot(l[1] - q[1]) / 2.0;
            whose.push(i);
            v.push(Target {
                shape: Shape::Circle(Circle {
                    c: mid,
                    r: half + r,
                }),
                dark: c.dark,
            });
        } else {
            for l in b.legs {
                whose.push(i);
                v.push(Target {
                    shape: Shape::Circle(Circle { c: l, r }),
                    dark: c.dark,
                });
            }
        }
    }
    v
}

//! Ground truth, kept apart from the recordings: the true label of every 80 ms frame from
//! the participants' intentions, and the tables of `corpus-schema/truth.md` (people,
//! frames, speech, episodes, faces, skeletons), written as Parquet.

use std::path::Path;

use super::config::FRAME_NANOS;
use super::motion::{state, BodyState};
use super::plan::SessionPlan;
use super::world::World;
use super::SimError;
use crate::catalogue::Label;
use crate::table::{Column, Table};

/// The true label of a frame at session time `t` from the episodes and who is in the room.
pub fn label_at(plan: &SessionPlan, in_room: usize, t: i64) -> Label {
    let mut best: Option<(u8, Label)> = None;
    for e in &plan.episodes {
        let l = if t >= e.decide && t < e.first_touch {
            Some((1, Label::WillInteract))
        } else if t >= e.first_touch && t <= e.last_touch {
            Some((2, Label::Interact))
        } else if t > e.last_touch && t <= e.leave_end {
            Some((0, Label::LeaveInteract))
        } else {
            None
        };
        if let Some(l) = l {
            if best.is_none_or(|b| l.0 > b.0) {
                best = Some(l);
            }
        }
    }
    match best {
        Some((_, l)) => l,
        None if in_room > 0 => Label::SomeoneAround,
        None => Label::NoOne,
    }
}

/// Who is in the room at `t` (index, state), from the plan alone.
pub fn in_room(plan: &SessionPlan, world: &World, t: i64) -> Vec<(usize, BodyState)> {
    plan.people
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            state(p, world, t)
                .filter(|b| World::in_room(b.pos))
                .map(|b| (i, b))
        })
        .collect()
}

/// One row per frame: (session time, label, people in the room, nearest person index).
pub fn frame_labels(plan: &SessionPlan, world: &World) -> Vec<(i64, Label, usize, Option<usize>)> {
    (0..plan.n_frames as i64)
        .map(|k| {
            let t = k * FRAME_NANOS;
            let present = in_room(plan, world, t);
            let nearest = present
                .iter()
                .min_by(|a, b| {
                    (a.1.pos[0].hypot(a.1.pos[1])).total_cmp(&b.1.pos[0].hypot(b.1.pos[1]))
                })
                .map(|(i, _)| *i);
            (t, label_at(plan, present.len(), t), present.len(), nearest)
        })
        .collect()
}

/// Column-wise builder of a truth table.
#[derive(Default)]
pub struct Rows {
    names: Vec<&'static str>,
    cols: Vec<Column>,
}

/// One cell of a row.
pub enum Cell {
    I(i64),
    N(f64),
    S(String),
}

impl Rows {
    pub fn new(schema: &[(&'static str, char)]) -> Self {
        let mut r = Rows::default();
        for &(n, k) in schema {
            r.names.push(n);
            r.cols.push(match k {
                'i' => Column::Int(Vec::new()),
                's' => Column::Str(Vec::new()),
                _ => Column::Num(Vec::new()),
            });
        }
        r
    }
    pub fn push(&mut self, cells: Vec<Cell>) {
        debug_assert_eq!(cells.len(), self.cols.len());
        for (c, v) in self.cols.iter_mut().zip(cells) {
            match (c, v) {
                (Column::Int(x), Cell::I(v)) => x.push(v),
                (Column::Num(x), Cell::N(v)) => x.push(v),
                (Column::Num(x), Cell::I(v)) => x.push(v as f64),
                (Column::Str(x), Cell::S(v)) => x.push(v),
                _ => panic!("truth row cell of the wrong kind"),
            }
        }
    }
    pub fn write(self, path: &Path, session: &str) -> Result<(), SimError> {
        let mut t = Table::new();
        for (n, c) in self.names.into_iter().zip(self.cols) {
            t.push(n, c);
        }
        t.metadata.insert("engage_truth".into(), "1".into());
        t.metadata.insert("session".into(), session.into());
        t.write_parquet(path).map_err(SimError::from)
    }
}

pub const PEOPLE: &[(&str, char)] = &[
    ("time_nanos", 'i'),
    ("person", 's'),
    ("x_m", 'n'),
    ("y_m", 'n'),
    ("vx_mps", 'n'),
    ("vy_mps", 'n'),
    ("distance_m", 'n'),
    ("bearing_rad", 'n'),
    ("stance_yaw_rad", 'n'),
    ("hip_yaw_rad", 'n'),
    ("torso_yaw_rad", 'n'),
    ("shoulder_yaw_rad", 'n'),
    ("head_yaw_rad", 'n'),
    ("sitting", 'n'),
    ("speaking", 'n'),
    ("in_kinect_view", 'n'),
    ("skeleton_tracked", 'n'),
    ("facing_robot", 'n'),
    ("laser_returns", 'n'),
];
pub const FRAMES: &[(&str, char)] = &[
    ("time_nanos", 'i'),
    ("label", 's'),
    ("n_people", 'n'),
    ("target", 's'),
];
pub const SPEECH: &[(&str, char)] = &[
    ("person", 's'),
    ("start_nanos", 'i'),
    ("end_nanos", 'i'),
    ("bearing_rad", 'n'),
];
pub const EPISODES: &[(&str, char)] = &[
    ("person", 's'),
    ("decide_nanos", 'i'),
    ("first_touch_nanos", 'i'),
    ("last_touch_nanos", 'i'),
    ("leave_end_nanos", 'i'),
];
pub const FACES: &[(&str, char)] = &[
    ("time_nanos", 'i'),
    ("person", 's'),
    ("cx_px", 'n'),
    ("cy_px", 'n'),
    ("size_px", 'n'),
    ("frontal", 'n'),
];
pub const SKELETONS: &[(&str, char)] = &[
    ("time_nanos", 'i'),
    ("person", 's'),
    ("tracking_id", 'i'),
    ("stance_x", 'n'),
    ("stance_y", 'n'),
    ("stance_z", 'n'),
    ("hip_x", 'n'),
    ("hip_y", 'n'),
    ("hip_z", 'n'),
    ("torso_x", 'n'),
    ("torso_y", 'n'),
    ("torso_z", 'n'),
    ("shoulder_x", 'n'),
    ("shoulder_y", 'n'),
    ("shoulder_z", 'n'),
    ("stance_rot_rad", 'n'),
    ("hip_rot_rad", 'n'),
    ("torso_rot_rad", 'n'),
    ("shoulder_rot_rad", 'n'),
];

//! The wheel odometry of a driving robot: `/odom` (`nav_msgs/Odometry`, frame `odom`, child
//! `base_link`) and the same pose on `/tf` (`odom` → `base_link`), as a ROS base controller
//! publishes them, every 40 ms on the robot clock, logged 1 ms after their stamp.

use super::{Ctx, Msg, Outbox};
use crate::recording::msgs::{Header, Odometry, TfMessage, Transform, TransformStamped};
use crate::recording::topics::frame;
use crate::simulate::drive::{odometry, OdomReading, RobotPath};

/// Topic of the dynamic transforms (ROS's `/tf`).
pub const TF_TOPIC: &str = "/tf";
/// Delay between an odometry reading's stamp and its log time, nanoseconds.
const LOG_DELAY_NANOS: i64 = 1_000_000;

/// The odometry readings of a session and the next one to post.
pub struct OdomStage {
    readings: Vec<OdomReading>,
    next: usize,
}

impl OdomStage {
    pub fn new(ctx: &Ctx, path: &RobotPath) -> Self {
        let mut rng = ctx.rng(9);
        Self {
            readings: odometry(&ctx.cfg.drive, path, &mut rng),
            next: 0,
        }
    }

    /// Every reading stamped before session time `t_end`.
    pub fn step(&mut self, ctx: &Ctx, t_end: i64, out: &mut Outbox) {
        while self.next < self.readings.len() && self.readings[self.next].t < t_end {
            let r = self.readings[self.next];
            self.next += 1;
            if r.t > ctx.dur {
                continue;
            }
            let stamp = ctx.start + r.t;
            let pose = Transform::from_xyz_yaw([r.pose[0], r.pose[1], 0.0], r.pose[2]);
            out.post(
                stamp + LOG_DELAY_NANOS,
                Msg::Odom(Odometry {
                    header: Header::new(stamp, frame::ODOM),
                    child_frame_id: frame::ROBOT.into(),
                    pose,
                    twist: [r.forward_mps, 0.0, 0.0, 0.0, 0.0, r.yaw_rate_radps],
                }),
            );
            out.post(
                stamp + LOG_DELAY_NANOS,
                Msg::Tf(TfMessage {
                    transforms: vec![TransformStamped {
                        header: Header::new(stamp, frame::ODOM),
                        child_frame_id: frame::ROBOT.into(),
                        transform: pose,
                    }],
                }),
            );
        }
    }
}

//! Frames: native-rate sensor streams and their synchronisation onto the 80 ms frame clock,
//! giving one row of the 99-feature catalogue per frame.

pub mod clock;
pub mod stream;
pub mod sync;

pub use clock::{feature_columns, Frame, FrameClock};
pub use stream::{Person, Sample, SensorStream, Skip};
pub use sync::{synchronise, SyncParams, TargetPolicy};

/// The paper's frame period, 80 ms: the default of `sync.frame_period_s` (defined with the
/// catalogue, which the simulator shares).
pub use crate::catalogue::FRAME_PERIOD_NANOS as DEFAULT_FRAME_PERIOD_NANOS;

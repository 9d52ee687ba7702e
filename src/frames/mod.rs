//! Frames: native-rate sensor streams and their synchronisation onto the laser's 80 ms
//! clock, giving one row of the 99-feature catalogue per frame.

pub mod stream;
pub mod sync;

pub use stream::{Person, Sample, SensorStream, Skip};
pub use sync::{synchronise, SyncParams, TargetPolicy};

/// The paper's frame period, 80 ms: the default of `sync.frame_period_s`, and the period of
/// the simulator's laser and frame-level truth.
pub const DEFAULT_FRAME_PERIOD_NANOS: i64 = 80_000_000;

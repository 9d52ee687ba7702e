//! Frames: native-rate sensor streams and their synchronisation onto the laser's 80 ms
//! clock, giving one row of the 99-feature catalogue per frame.

pub mod stream;
pub mod sync;

pub use stream::{Person, Sample, SensorStream, Skip};
pub use sync::{synchronise, SyncParams, TargetPolicy};

//! Evaluations against the simulator's ground truth (`DIR/truth/`): how well each stage of
//! engage recovers what really happened. Only evaluations read the truth.

pub mod audio;
pub mod body;
pub mod faces;
pub mod labels;
pub mod laser;

//! engage turns what a companion robot recorded (laser range finder, Kinect v1 skeletons,
//! RGB frames, 4-microphone audio, tablet touches) plus the experimenter's notes into a
//! labeled 80 ms feature corpus, and runs the experiments of Vaufreydaz, Johal & Combe,
//! "Starting Engagement Detection Toward a Companion Robot Using Multimodal Features":
//! stratified 10-fold SVM and MLP, MRMR feature ranking, k-means checks, tables and figures.
//!
//! Modules, from the foundations up: [`catalogue`] (features and labels), [`recording`]
//! (MCAP in and out), [`table`] (CSV/Parquet), [`frames`] (streams and 80 ms sync),
//! [`learn`], [`report`]; the stages [`sensors`], [`simulate`], [`labels`], [`select`];
//! and the orchestration that joins them.

// Numeric kernels index several arrays in step; NaN-rejecting checks are written `!(x > 0)`
// on purpose; evaluation tables are keyed by tuples.
#![allow(
    clippy::needless_range_loop,
    clippy::neg_cmp_op_on_partial_ord,
    clippy::type_complexity,
    clippy::too_many_arguments
)]

pub mod catalogue;
pub mod config;
pub mod detect;
pub mod evaluate;
pub mod extract;
pub mod frames;
pub mod fsio;
pub mod labels;
pub mod learn;
pub mod libjpeg;
pub mod recording;
pub mod report;
pub mod reproduce;
pub mod select;
pub mod sensors;
pub mod simulate;
pub mod table;

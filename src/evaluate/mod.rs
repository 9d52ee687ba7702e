//! Evaluations against the simulator's ground truth (`DIR/truth/`): how well each stage of
//! engage recovers what really happened. Only evaluations read the truth.

pub mod audio;
pub mod body;
pub mod faces;
pub mod labels;
pub mod laser;
pub mod laser_breakdown;
pub mod laser_real;
#[cfg(test)]
mod laser_tests;

use std::path::Path;

/// Sorted session ids of a simulated corpus: the stems of `DIR/recordings/*.mcap`.
pub fn sessions(dir: &Path) -> Result<Vec<String>, std::io::Error> {
    let mut s: Vec<String> = std::fs::read_dir(dir.join("recordings"))?
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    s.sort();
    Ok(s)
}

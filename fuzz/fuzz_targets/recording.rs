//! Any bytes as a recording (MCAP or ROS 1 bag): opening and reading every message must
//! end in a value or an error, never a panic, an abort or an unbounded allocation.
#![no_main]

use engage::recording::{Recording, Topics};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let dir = tempfile::tempdir().expect("temporary directory");
    let path = dir.path().join("fuzz.mcap");
    std::fs::write(&path, data).expect("write input");
    if let Ok(rec) = Recording::open(&path, &Topics::default()) {
        let mut n = 0usize;
        let _ = rec.each_message(&mut |_, _, d| n += d.len());
        let _ = rec.laser_scans();
        let _ = rec.notes();
    }
});

//! Any text as experimenter notes: parsed or refused with a line number, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = engage::recording::notes::parse_csv(
            text,
            std::path::Path::new("fuzz.csv"),
            Some((0, 100_000_000_000)),
        );
    }
});

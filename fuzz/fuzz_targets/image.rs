//! Any bytes as an image file or camera frame: decoded within the size limits or refused,
//! never a panic or an allocation a header asked for.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = engage::sensors::face::decode::decode_image(data, true);
});

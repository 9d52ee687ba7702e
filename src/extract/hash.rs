//! Content hashes that make extraction resumable: the recording's bytes and the
//! configuration (with the engage version) that produced a frames file.

use std::io::Read;
use std::path::Path;

use sha2::{Digest, Sha256};

use super::ExtractConfig;

fn hex(d: &[u8]) -> String {
    d.iter().map(|b| format!("{b:02x}")).collect()
}

/// SHA-256 of a file's bytes.
pub fn file_hash(path: &Path) -> std::io::Result<String> {
    let mut f = std::fs::File::open(path)?;
    let mut h = Sha256::new();
    let mut buf = vec![0u8; 1 << 20];
    loop {
        let n = f.read(&mut buf)?;
        if n == 0 {
            break;
        }
        h.update(&buf[..n]);
    }
    Ok(hex(&h.finalize()))
}

/// SHA-256 of the configuration as canonical JSON, with the engage version.
pub fn config_hash(cfg: &ExtractConfig) -> String {
    let mut h = Sha256::new();
    h.update(env!("CARGO_PKG_VERSION").as_bytes());
    h.update(serde_json::to_vec(cfg).expect("config serialises"));
    hex(&h.finalize())
}

//! What the MCAP and bag readers share: the read options (CRC checks, length limits), the
//! report of what a damaged recording lost, a positioned buffered file reader, a bounds
//! checked byte cursor, and decompression into a buffer of a declared size that never grows
//! past it. Recordings are read chunk by chunk with ordinary reads, so memory is bounded by
//! the largest chunk whatever the size of the file.

use std::fmt;
use std::fs::File;
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::RwLock;

use super::RecordingError;

/// How recordings are read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReadOptions {
    /// Check each MCAP chunk's CRC (and the data and summary section CRCs) before using its
    /// messages. Default `true`; `engage --skip-crc` turns it off for trusted copies (damage
    /// inside a chunk then goes unnoticed when the decompressor does not notice it).
    pub verify_crcs: bool,
    /// Largest record or chunk (stored or decompressed) read into memory, bytes. A longer
    /// one is the error [`RecordingError::TooLarge`]. Default 1 GiB.
    pub max_record_bytes: u64,
}

impl Default for ReadOptions {
    fn default() -> Self {
        Self {
            verify_crcs: true,
            max_record_bytes: 1 << 30,
        }
    }
}

static DEFAULT_OPTIONS: RwLock<ReadOptions> = RwLock::new(ReadOptions {
    verify_crcs: true,
    max_record_bytes: 1 << 30,
});

/// Losses found by every recording read in this process (the command's exit code).
static LOSSES_SEEN: AtomicUsize = AtomicUsize::new(0);

impl ReadOptions {
    /// The options [`super::Recording::open`] uses (set once by the command line).
    pub fn current() -> Self {
        *DEFAULT_OPTIONS.read().unwrap_or_else(|e| e.into_inner())
    }

    /// Makes `self` the options of every later [`super::Recording::open`].
    pub fn set_default(self) {
        *DEFAULT_OPTIONS.write().unwrap_or_else(|e| e.into_inner()) = self;
    }
}

/// How many stretches of recordings were found damaged by the reads of this process.
pub fn losses_seen() -> usize {
    LOSSES_SEEN.load(Ordering::Relaxed)
}

/// A stretch of a recording that could not be read: its bytes, the messages it held (as far
/// as the file tells) and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Loss {
    pub path: PathBuf,
    /// Byte offset of the first byte not read, and of the byte reading went on from (the end
    /// of the file when it did not).
    pub offset: u64,
    pub end_offset: u64,
    /// Log times of the first and last message lost, when known (from the chunk's header
    /// or index), else of the last message read before and the first after.
    pub first_nanos: Option<i64>,
    pub last_nanos: Option<i64>,
    pub reason: String,
}

impl Loss {
    /// The bytes from a damaged record at `at` to where reading resumed (`resume`; `None`:
    /// nowhere before `file_len`). `span` is the log-time span of the messages the readers'
    /// indexes place in those bytes, when known; else the loss starts after `last_read`, the
    /// last message read before it.
    pub fn skipped(
        path: &std::path::Path,
        at: u64,
        resume: Option<u64>,
        file_len: u64,
        span: Option<(i64, i64)>,
        last_read: Option<i64>,
        reason: String,
    ) -> Self {
        Self {
            path: path.to_path_buf(),
            offset: at,
            end_offset: resume.unwrap_or(file_len),
            first_nanos: span.map(|s| s.0).or(last_read),
            last_nanos: span.map(|s| s.1),
            reason,
        }
    }
}

fn secs(t: i64) -> String {
    format!("{:.3} s", t as f64 / 1e9)
}

impl fmt::Display for Loss {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: bytes {}..{} not read ({})",
            self.path.display(),
            self.offset,
            self.end_offset,
            self.reason
        )?;
        match (self.first_nanos, self.last_nanos) {
            (Some(a), Some(b)) => write!(f, "; messages from {} to {} lost", secs(a), secs(b)),
            (Some(a), None) => write!(f, "; messages after {} lost", secs(a)),
            (None, Some(b)) => write!(f, "; messages before {} lost", secs(b)),
            (None, None) => Ok(()),
        }
    }
}

/// The losses of one pass over a recording.
#[derive(Debug, Default)]
pub(crate) struct LossLog {
    pub losses: Vec<Loss>,
    /// Losses still waiting for the time of the first message read after them.
    open: Vec<usize>,
}

impl LossLog {
    pub fn push(&mut self, loss: Loss) {
        if loss.last_nanos.is_none() {
            self.open.push(self.losses.len());
        }
        self.losses.push(loss);
    }

    /// A message at `t` was read: the losses before it end there.
    pub fn message_at(&mut self, t: i64) {
        for i in std::mem::take(&mut self.open) {
            self.losses[i].last_nanos = Some(t);
        }
    }

    pub fn is_empty(&self) -> bool {
        self.losses.is_empty()
    }

    pub fn finish(self) -> Vec<Loss> {
        self.losses
    }
}

/// Warns of a loss once and counts it for the exit code.
pub(crate) fn announce(l: &Loss) {
    LOSSES_SEEN.fetch_add(1, Ordering::Relaxed);
    tracing::warn!("{l}");
}

/// ` (after 12.345 s)` when `t` is known.
pub(crate) fn at_time(t: Option<i64>) -> String {
    t.map(|t| format!(" (after {})", secs(t)))
        .unwrap_or_default()
}

/// A file read forward with a buffer, knowing its position and length.
pub(crate) struct FileCursor {
    pub path: PathBuf,
    inner: BufReader<File>,
    pub pos: u64,
    pub len: u64,
}

impl FileCursor {
    pub fn open(path: &Path) -> Result<Self, RecordingError> {
        let file = File::open(path).map_err(|e| RecordingError::io(path, e))?;
        let meta = file.metadata().map_err(|e| RecordingError::io(path, e))?;
        if meta.is_dir() {
            return Err(RecordingError::Corrupt {
                path: path.to_path_buf(),
                detail: "is a directory, not a recording".into(),
            });
        }
        Ok(Self {
            path: path.to_path_buf(),
            inner: BufReader::with_capacity(1 << 20, file),
            pos: 0,
            len: meta.len(),
        })
    }

    pub fn remaining(&self) -> u64 {
        self.len.saturating_sub(self.pos)
    }

    pub fn seek(&mut self, to: u64) -> Result<(), RecordingError> {
        if to != self.pos {
            let delta = to as i128 - self.pos as i128;
            if let Ok(d) = i64::try_from(delta) {
                self.inner.seek_relative(d)
            } else {
                self.inner.seek(SeekFrom::Start(to)).map(|_| ())
            }
            .map_err(|e| RecordingError::io(&self.path, e))?;
            self.pos = to;
        }
        Ok(())
    }

    /// Reads exactly `out.len()` bytes; `false` when the file ends first.
    pub fn read_into(&mut self, out: &mut [u8]) -> Result<bool, RecordingError> {
        if (out.len() as u64) > self.remaining() {
            return Ok(false);
        }
        self.inner
            .read_exact(out)
            .map_err(|e| RecordingError::io(&self.path, e))?;
        self.pos += out.len() as u64;
        Ok(true)
    }

    /// Reads `n` bytes into `buf` (replacing its contents); `n` is checked against the file's
    /// remaining length first, so a damaged length never allocates.
    pub fn read_vec(&mut self, n: u64, buf: &mut Vec<u8>) -> Result<bool, RecordingError> {
        if n > self.remaining() {
            return Ok(false);
        }
        buf.clear();
        buf.resize(n as usize, 0);
        self.read_into(buf)
    }

    /// Reads forward `n` bytes, handing them to `f` in pieces (hashing what is skipped).
    pub fn skip_through(
        &mut self,
        n: u64,
        f: &mut dyn FnMut(&[u8]),
    ) -> Result<bool, RecordingError> {
        if n > self.remaining() {
            return Ok(false);
        }
        let mut left = n;
        let mut piece = vec![0u8; (64 << 10).min(n as usize)];
        while left > 0 {
            let k = (left as usize).min(piece.len());
            self.read_into(&mut piece[..k])?;
            f(&piece[..k]);
            left -= k as u64;
        }
        Ok(true)
    }
}

/// Little-endian fields of a record, every read bounds checked (`None` past the end).
pub(crate) struct Cur<'a> {
    pub b: &'a [u8],
    pub at: usize,
}

impl<'a> Cur<'a> {
    pub fn new(b: &'a [u8]) -> Self {
        Self { b, at: 0 }
    }
    pub fn bytes(&mut self, n: usize) -> Option<&'a [u8]> {
        let s = self.b.get(self.at..self.at.checked_add(n)?)?;
        self.at += n;
        Some(s)
    }
    pub fn u8(&mut self) -> Option<u8> {
        self.bytes(1).map(|s| s[0])
    }
    pub fn u16(&mut self) -> Option<u16> {
        self.bytes(2).map(|s| u16::from_le_bytes([s[0], s[1]]))
    }
    pub fn u32(&mut self) -> Option<u32> {
        self.bytes(4)
            .map(|s| u32::from_le_bytes(s.try_into().unwrap()))
    }
    pub fn u64(&mut self) -> Option<u64> {
        self.bytes(8)
            .map(|s| u64::from_le_bytes(s.try_into().unwrap()))
    }
    /// A `u32`-prefixed UTF-8 string.
    pub fn string(&mut self) -> Option<String> {
        let n = self.u32()? as usize;
        String::from_utf8(self.bytes(n)?.to_vec()).ok()
    }
    /// A `u32`-prefixed byte array.
    pub fn blob(&mut self) -> Option<&'a [u8]> {
        let n = self.u32()? as usize;
        self.bytes(n)
    }
    pub fn rest(&self) -> &'a [u8] {
        &self.b[self.at.min(self.b.len())..]
    }
}

/// Decompresses `input` (`zstd`, `lz4`, `bz2` or `none`) into `out`, which must come to
/// exactly `size` bytes; `size` is checked against the limit by the caller, and `out` never
/// holds more than `size` bytes whatever the compressed stream claims.
pub(crate) fn decompress(
    compression: &str,
    input: &[u8],
    size: u64,
    out: &mut Vec<u8>,
) -> Result<(), String> {
    out.clear();
    let size = usize::try_from(size).map_err(|_| "size does not fit in memory".to_string())?;
    out.try_reserve_exact(size)
        .map_err(|_| format!("cannot allocate {size} bytes"))?;
    fn drain(mut r: impl Read, size: usize, out: &mut Vec<u8>) -> std::io::Result<bool> {
        (&mut r).take(size as u64).read_to_end(out)?;
        let mut one = [0u8; 1];
        Ok(out.len() == size && r.read(&mut one)? == 0)
    }
    let exact = match compression {
        "" | "none" => {
            if input.len() != size {
                return Err(format!(
                    "holds {} bytes, its header says {size}",
                    input.len()
                ));
            }
            out.extend_from_slice(input);
            Ok(true)
        }
        "zstd" => zstd::stream::read::Decoder::with_buffer(input).and_then(|d| drain(d, size, out)),
        "lz4" => lz4::Decoder::new(input).and_then(|d| drain(d, size, out)),
        "bz2" => drain(bzip2::read::BzDecoder::new(input), size, out),
        other => return Err(format!("unknown compression {other:?}")),
    }
    .map_err(|e| format!("does not decompress ({compression}): {e}"))?;
    if !exact {
        return Err(format!(
            "decompresses to {} bytes, its header says {size}",
            if out.len() < size {
                out.len().to_string()
            } else {
                "more".into()
            }
        ));
    }
    Ok(())
}

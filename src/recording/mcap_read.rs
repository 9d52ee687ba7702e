//! MCAP files read with ordinary file reads: the summary (when the file has one and its CRC
//! holds) for channels, metadata and chunk positions, and the parsers of the records it
//! holds; a file cut short (no summary) or with a damaged one has its channels gathered from
//! the data section instead, whose walk is in `mcap_data`. Every length is checked against
//! the record, the file and the limit before anything is allocated.

use std::collections::{BTreeMap, HashMap};
use std::path::Path;

use super::stream::{at_time, Cur, FileCursor, LossLog, ReadOptions};
use super::RecordingError;

pub const MAGIC: &[u8] = b"\x89MCAP0\r\n";

pub(super) mod op {
    pub const FOOTER: u8 = 0x02;
    pub const SCHEMA: u8 = 0x03;
    pub const CHANNEL: u8 = 0x04;
    pub const MESSAGE: u8 = 0x05;
    pub const CHUNK: u8 = 0x06;
    pub const CHUNK_INDEX: u8 = 0x08;
    pub const METADATA: u8 = 0x0C;
    pub const METADATA_INDEX: u8 = 0x0D;
    pub const DATA_END: u8 = 0x0F;
    /// The largest opcode the specification defines.
    pub const LAST: u8 = 0x10;
}

/// Opcode and length of a record.
pub(super) const OPLEN: u64 = 9;

/// A channel: topic, schema (name, encoding) and message encoding.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct McapChannel {
    pub topic: String,
    pub schema_name: String,
    pub schema_encoding: String,
    pub message_encoding: String,
}

/// Where a chunk is and the log times of its messages, from the summary's chunk index.
#[derive(Debug, Clone, Copy)]
pub(super) struct ChunkSpan {
    pub(super) offset: u64,
    pub(super) length: u64,
    pub(super) start: u64,
    pub(super) end: u64,
}

/// What the summary (or a scan of the data section) tells of an MCAP file.
#[derive(Debug, Clone)]
pub struct McapFile {
    pub(super) opts: ReadOptions,
    pub channels: HashMap<u16, McapChannel>,
    pub(super) schemas: HashMap<u16, (String, String)>,
    /// Metadata records (name, key/value pairs) in file order.
    pub metadata: Vec<(String, BTreeMap<String, String>)>,
    pub(super) chunks: Vec<ChunkSpan>,
    /// Where the data section ends (summary start or footer), when the file has a footer.
    pub(super) data_end: Option<u64>,
    /// Why the summary was not used, when it was not.
    pub summary_problem: Option<String>,
}

impl McapFile {
    /// Reads the summary, or scans the data section when there is none (a file cut short)
    /// or it is damaged.
    pub fn open(path: &Path, opts: ReadOptions) -> Result<Self, RecordingError> {
        let mut f = FileCursor::open(path)?;
        let mut magic = [0u8; 8];
        if !f.read_into(&mut magic)? || magic != MAGIC {
            return Err(corrupt(
                path,
                "neither an MCAP file nor a ROS 1 bag (bad magic)",
            ));
        }
        let mut m = Self {
            opts,
            channels: HashMap::new(),
            schemas: HashMap::new(),
            metadata: Vec::new(),
            chunks: Vec::new(),
            data_end: None,
            summary_problem: None,
        };
        match m.read_summary(&mut f) {
            Ok(true) => {}
            Ok(false) => {
                m.summary_problem = Some("no summary section (was the recording cut short?)".into())
            }
            Err(why) => m.summary_problem = Some(why),
        }
        if let Some(why) = &m.summary_problem {
            tracing::warn!(
                "{}: {why}; reading channels from the data section",
                path.display()
            );
            m.schemas.clear();
            m.channels.clear();
            m.metadata.clear();
            m.chunks.clear();
            // channels, schemas and metadata gathered on the way; the messages are dropped
            m.each_message(&mut f, &mut LossLog::default(), &mut |_, _, _| {})?;
        }
        Ok(m)
    }

    pub(super) fn limit(
        &self,
        path: &Path,
        at: u64,
        what: &str,
        len: u64,
        after: Option<i64>,
    ) -> Result<(), RecordingError> {
        if len > self.opts.max_record_bytes {
            return Err(RecordingError::TooLarge {
                path: path.to_path_buf(),
                offset: at,
                what: what.to_string(),
                len,
                limit: self.opts.max_record_bytes,
                time: at_time(after),
            });
        }
        Ok(())
    }

    /// Footer, summary records and metadata; `Ok(false)` without a footer, `Err` (why) when
    /// the summary is damaged.
    fn read_summary(&mut self, f: &mut FileCursor) -> Result<bool, String> {
        let io = |e: RecordingError| e.to_string();
        let footer_len = OPLEN + 20 + MAGIC.len() as u64;
        if f.len < MAGIC.len() as u64 + footer_len {
            return Ok(false);
        }
        let footer_at = f.len - footer_len;
        f.seek(footer_at).map_err(io)?;
        let mut tail = [0u8; 37];
        f.read_into(&mut tail).map_err(io)?;
        if &tail[29..] != MAGIC || tail[0] != op::FOOTER {
            return Ok(false);
        }
        let mut c = Cur::new(&tail[1..29]);
        let (len, start, _offsets, crc) = (c.u64(), c.u64(), c.u64(), c.u32());
        let (Some(20), Some(start), Some(crc)) = (len, start, crc) else {
            return Err("footer is damaged".into());
        };
        let region_start = if start == 0 { footer_at } else { start };
        if region_start < MAGIC.len() as u64 || region_start > footer_at {
            return Err(format!(
                "footer points outside the file (summary at byte {start})"
            ));
        }
        let summary_len = footer_at - region_start;
        if summary_len > self.opts.max_record_bytes {
            return Err(format!(
                "summary section of {summary_len} bytes is over the limit"
            ));
        }
        f.seek(region_start).map_err(io)?;
        let mut buf = Vec::new();
        f.read_vec(summary_len, &mut buf).map_err(io)?;
        if self.opts.verify_crcs && crc != 0 {
            let mut h = crc32fast::Hasher::new();
            h.update(&buf);
            h.update(&tail[..25]);
            if h.finalize() != crc {
                return Err("summary section CRC mismatch (damaged)".into());
            }
        }
        self.data_end = Some(region_start);
        let mut metadata_at = Vec::new();
        let mut at = 0usize;
        while at < buf.len() {
            let mut c = Cur::new(&buf[at..]);
            let (Some(opc), Some(len)) = (c.u8(), c.u64()) else {
                return Err(format!(
                    "summary record at byte {} cut short",
                    region_start + at as u64
                ));
            };
            let body = usize::try_from(len)
                .ok()
                .and_then(|n| c.bytes(n))
                .ok_or_else(|| {
                    format!(
                        "summary record at byte {} cut short",
                        region_start + at as u64
                    )
                })?;
            let bad = || {
                format!(
                    "summary record (opcode {opc:#04x}) at byte {} is malformed",
                    region_start + at as u64
                )
            };
            match opc {
                op::SCHEMA | op::CHANNEL => self.definition(opc, body).ok_or_else(bad)?,
                op::CHUNK_INDEX => {
                    let mut r = Cur::new(body);
                    let (start, end, offset, length) = (r.u64(), r.u64(), r.u64(), r.u64());
                    let (Some(start), Some(end), Some(offset), Some(length)) =
                        (start, end, offset, length)
                    else {
                        return Err(bad());
                    };
                    self.chunks.push(ChunkSpan {
                        offset,
                        length,
                        start,
                        end,
                    });
                }
                op::METADATA_INDEX => {
                    let mut r = Cur::new(body);
                    let (Some(off), Some(len)) = (r.u64(), r.u64()) else {
                        return Err(bad());
                    };
                    metadata_at.push((off, len));
                }
                _ => {}
            }
            at += OPLEN as usize + body.len();
        }
        self.chunks.sort_by_key(|c| c.offset);
        for (off, len) in metadata_at {
            if len < OPLEN
                || len > self.opts.max_record_bytes
                || off.checked_add(len).is_none_or(|e| e > region_start)
            {
                return Err(format!(
                    "metadata index points outside the data section (byte {off})"
                ));
            }
            f.seek(off).map_err(io)?;
            f.read_vec(len, &mut buf).map_err(io)?;
            let mut c = Cur::new(&buf);
            if c.u8() != Some(op::METADATA) || c.u64() != Some(len - OPLEN) {
                return Err(format!(
                    "metadata index points to no metadata record (byte {off})"
                ));
            }
            let md = parse_metadata(c.rest())
                .ok_or_else(|| format!("metadata record at byte {off} is malformed"))?;
            self.metadata.push(md);
        }
        Ok(true)
    }

    /// Registers a schema or channel record; `None` when it is malformed.
    pub(super) fn definition(&mut self, opc: u8, body: &[u8]) -> Option<()> {
        let mut c = Cur::new(body);
        if opc == op::SCHEMA {
            let id = c.u16()?;
            let name = c.string()?;
            let encoding = c.string()?;
            c.blob()?;
            self.schemas.insert(id, (name, encoding));
        } else {
            let id = c.u16()?;
            let schema_id = c.u16()?;
            let topic = c.string()?;
            let message_encoding = c.string()?;
            let (schema_name, schema_encoding) =
                self.schemas.get(&schema_id).cloned().unwrap_or_default();
            self.channels.insert(
                id,
                McapChannel {
                    topic,
                    schema_name,
                    schema_encoding,
                    message_encoding,
                },
            );
        }
        Some(())
    }
}

fn corrupt(path: &Path, detail: &str) -> RecordingError {
    RecordingError::Corrupt {
        path: path.to_path_buf(),
        detail: detail.into(),
    }
}

/// Name and key/value pairs of a metadata record body.
pub(super) fn parse_metadata(b: &[u8]) -> Option<(String, BTreeMap<String, String>)> {
    let mut c = Cur::new(b);
    let name = c.string()?;
    let mut m = Cur::new(c.blob()?);
    let mut out = BTreeMap::new();
    while m.at < m.b.len() {
        let k = m.string()?;
        let v = m.string()?;
        out.insert(k, v);
    }
    Some((name, out))
}

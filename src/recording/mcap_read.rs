//! MCAP files read chunk by chunk with ordinary file reads: the summary (when the file has
//! one and its CRC holds) for channels, metadata and chunk positions; then the data section
//! record by record, each chunk read into a reused buffer, its CRC checked, decompressed to
//! exactly its declared size and walked before any of its messages is handed out. A chunk
//! that fails is reported as a [`Loss`] (offset, time span, why) and reading goes on at the
//! next intact chunk (found from the chunk index, or by its header's signature); a file cut
//! short (no summary) yields its complete chunks. Records are parsed here, with every length
//! checked against the record, the file and the limit before anything is allocated.

use std::collections::{BTreeMap, HashMap};
use std::path::Path;

use super::stream::{at_time, decompress, Cur, FileCursor, Loss, LossLog, ReadOptions};
use super::RecordingError;

pub const MAGIC: &[u8] = b"\x89MCAP0\r\n";

mod op {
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
const OPLEN: u64 = 9;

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
struct ChunkSpan {
    offset: u64,
    length: u64,
    start: u64,
    end: u64,
}

/// What the summary (or a scan of the data section) tells of an MCAP file.
#[derive(Debug, Clone)]
pub struct McapFile {
    opts: ReadOptions,
    pub channels: HashMap<u16, McapChannel>,
    schemas: HashMap<u16, (String, String)>,
    /// Metadata records (name, key/value pairs) in file order.
    pub metadata: Vec<(String, BTreeMap<String, String>)>,
    chunks: Vec<ChunkSpan>,
    /// Where the data section ends (summary start or footer), when the file has a footer.
    data_end: Option<u64>,
    /// Why the summary was not used, when it was not.
    pub summary_problem: Option<String>,
}

/// One record read whole; `None` with its reason when it could not be.
enum Next {
    Record {
        op: u8,
        at: u64,
        len: u64,
    },
    /// The data section ended (data end record, footer, summary start or end of file).
    End,
    /// Bytes that do not make a record (damage, or the file was cut short).
    Bad {
        at: u64,
        why: String,
    },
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

    fn limit(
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
    fn definition(&mut self, opc: u8, body: &[u8]) -> Option<()> {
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

    /// Calls `f(channel id, log time, payload)` on every message of every intact chunk, in
    /// file order; what could not be read goes to `log`.
    pub(crate) fn each_message(
        &mut self,
        f: &mut FileCursor,
        log: &mut LossLog,
        out: &mut dyn FnMut(u16, i64, &[u8]),
    ) -> Result<(), RecordingError> {
        let path = f.path.clone();
        f.seek(MAGIC.len() as u64)?;
        let end = self.data_end.unwrap_or(f.len);
        let mut crc = self.opts.verify_crcs.then(|| {
            let mut h = crc32fast::Hasher::new();
            h.update(MAGIC);
            h
        });
        let mut stored = Vec::new();
        let mut plain = Vec::new();
        let mut last_time: Option<i64> = None;
        let mut messages = Vec::new();
        loop {
            let next = self.next_record(f, end)?;
            let (opc, at, len) = match next {
                Next::End => break,
                Next::Record { op, at, len } => (op, at, len),
                Next::Bad { at, why } => {
                    crc = None;
                    let resume = self.resync(f, at + 1, end)?;
                    let span = self.span_between(at, resume);
                    log.push(Loss::skipped(
                        &path, at, resume, f.len, span, last_time, why,
                    ));
                    match resume {
                        Some(r) => {
                            f.seek(r)?;
                            continue;
                        }
                        None => break,
                    }
                }
            };
            if opc == op::DATA_END {
                let mut b = [0u8; 4];
                if len == 4 && f.read_into(&mut b)? {
                    let saved = u32::from_le_bytes(b);
                    if let Some(h) = crc.take() {
                        let computed = h.finalize();
                        if saved != 0 && saved != computed && log.is_empty() {
                            log.push(Loss {
                                path: path.clone(),
                                offset: 0,
                                end_offset: at,
                                first_nanos: None,
                                last_nanos: None,
                                reason: "data section CRC mismatch: damage outside the chunks (metadata, channel or index records)".into(),
                            });
                        }
                    }
                }
                break;
            }
            let mut head = [0u8; 9];
            head[0] = opc;
            head[1..].copy_from_slice(&len.to_le_bytes());
            if let Some(h) = crc.as_mut() {
                h.update(&head);
            }
            let wanted = matches!(
                opc,
                op::CHUNK | op::MESSAGE | op::SCHEMA | op::CHANNEL | op::METADATA
            );
            if !wanted {
                let ok = match crc.as_mut() {
                    Some(h) => f.skip_through(len, &mut |b| h.update(b))?,
                    None => {
                        f.seek(at + OPLEN + len)?;
                        true
                    }
                };
                debug_assert!(ok);
                continue;
            }
            self.limit(&path, at, "record", len, last_time)?;
            f.read_vec(len, &mut stored)?;
            if let Some(h) = crc.as_mut() {
                h.update(&stored);
            }
            match opc {
                op::CHUNK => {
                    messages.clear();
                    match self.chunk(&path, at, &stored, &mut plain, &mut messages, last_time)? {
                        Ok(()) => {
                            for &(ch, t, ref r) in &messages {
                                log.message_at(t);
                                last_time = Some(t);
                                out(ch, t, &plain[r.clone()]);
                            }
                        }
                        Err((why, span)) => log.push(Loss {
                            path: path.clone(),
                            offset: at,
                            end_offset: at + OPLEN + len,
                            first_nanos: span.map(|s| s.0).or(last_time),
                            last_nanos: span.map(|s| s.1),
                            reason: format!("chunk {why}"),
                        }),
                    }
                }
                op::MESSAGE => {
                    match parse_message(&stored).filter(|m| self.channels.contains_key(&m.0)) {
                        Some((ch, t, body)) => {
                            log.message_at(t);
                            last_time = Some(t);
                            out(ch, t, &stored[body]);
                        }
                        None => log.push(Loss {
                            path: path.clone(),
                            offset: at,
                            end_offset: at + OPLEN + len,
                            first_nanos: last_time,
                            last_nanos: None,
                            reason: "message record is malformed or of an unknown channel".into(),
                        }),
                    }
                }
                op::METADATA => {
                    if self.summary_problem.is_some() {
                        if let Some(md) = parse_metadata(&stored) {
                            self.metadata.push(md);
                        }
                    }
                }
                _ => {
                    let _ = self.definition(opc, &stored);
                }
            }
        }
        Ok(())
    }

    /// The record at the file position, read up to its body.
    fn next_record(&self, f: &mut FileCursor, end: u64) -> Result<Next, RecordingError> {
        let at = f.pos;
        if at >= end {
            return Ok(Next::End);
        }
        let mut head = [0u8; 9];
        if !f.read_into(&mut head)? {
            return Ok(Next::Bad {
                at,
                why: "the file ends inside a record (cut short)".into(),
            });
        }
        let opc = head[0];
        let len = u64::from_le_bytes(head[1..].try_into().unwrap());
        if opc == op::FOOTER && self.data_end.is_none() {
            return Ok(Next::End);
        }
        if opc == 0 || opc > op::LAST || opc == op::FOOTER {
            return Ok(Next::Bad {
                at,
                why: format!("no record starts here (opcode {opc:#04x})"),
            });
        }
        if len > end.saturating_sub(at + OPLEN) {
            let why = if self.data_end.is_none() {
                "the file ends inside a record (cut short)".to_string()
            } else {
                format!("record length {len} runs past the data section")
            };
            return Ok(Next::Bad { at, why });
        }
        if opc == op::CHUNK {
            if let Some(c) = self.chunks.iter().find(|c| c.offset == at) {
                if c.length != OPLEN + len {
                    return Ok(Next::Bad {
                        at,
                        why: "chunk length differs from the chunk index".into(),
                    });
                }
            }
        }
        Ok(Next::Record { op: opc, at, len })
    }

    /// Validates, decompresses and walks one chunk; its messages as (channel, time, range
    /// in `plain`). The inner `Err` is damage (why, time span from the header or index).
    #[allow(clippy::type_complexity)]
    fn chunk(
        &mut self,
        path: &Path,
        at: u64,
        stored: &[u8],
        plain: &mut Vec<u8>,
        messages: &mut Vec<(u16, i64, std::ops::Range<usize>)>,
        last_time: Option<i64>,
    ) -> Result<Result<(), (String, Option<(i64, i64)>)>, RecordingError> {
        let indexed = self
            .chunks
            .iter()
            .find(|c| c.offset == at)
            .map(|c| (c.start as i64, c.end as i64));
        let mut c = Cur::new(stored);
        let head = (|| {
            Some((
                c.u64()?,
                c.u64()?,
                c.u64()?,
                c.u32()?,
                c.string()?,
                c.u64()?,
            ))
        })();
        let Some((start, end, size, crc, compression, compressed)) = head else {
            return Ok(Err(("header is malformed".into(), indexed)));
        };
        let span = indexed.or(Some((start as i64, end as i64)));
        if compressed != c.rest().len() as u64 {
            return Ok(Err((
                format!(
                    "holds {} bytes, its header says {compressed}",
                    c.rest().len()
                ),
                span,
            )));
        }
        self.limit(
            path,
            at,
            "decompressed chunk",
            size,
            last_time.or(span.map(|s| s.0)),
        )?;
        if let Err(why) = decompress(&compression, c.rest(), size, plain) {
            return Ok(Err((why, span)));
        }
        if self.opts.verify_crcs && crc != 0 && crc32fast::hash(plain) != crc {
            return Ok(Err(("CRC mismatch (damaged)".into(), span)));
        }
        let mut pos = 0usize;
        while pos < plain.len() {
            let mut r = Cur::new(&plain[pos..]);
            let (Some(opc), Some(len)) = (r.u8(), r.u64()) else {
                return Ok(Err((format!("record at chunk byte {pos} cut short"), span)));
            };
            let Some(body) = usize::try_from(len).ok().and_then(|n| r.bytes(n)) else {
                return Ok(Err((
                    format!("record at chunk byte {pos} runs past the chunk"),
                    span,
                )));
            };
            let body_at = pos + OPLEN as usize;
            match opc {
                op::SCHEMA | op::CHANNEL if self.definition(opc, body).is_none() => {
                    return Ok(Err((
                        format!("definition at chunk byte {pos} is malformed"),
                        span,
                    )));
                }
                op::MESSAGE => {
                    match parse_message(body).filter(|m| self.channels.contains_key(&m.0)) {
                        Some((ch, t, r)) => {
                            messages.push((ch, t, body_at + r.start..body_at + r.end))
                        }
                        None => {
                            return Ok(Err((
                                format!(
                                "message at chunk byte {pos} is malformed or of an unknown channel"
                            ),
                                span,
                            )))
                        }
                    }
                }
                _ => {}
            }
            pos = body_at + body.len();
        }
        Ok(Ok(()))
    }

    /// Where reading can go on after damage at `from`: the next chunk of the index, or the
    /// next bytes that look like a chunk header; `None` when nothing follows.
    fn resync(
        &self,
        f: &mut FileCursor,
        from: u64,
        end: u64,
    ) -> Result<Option<u64>, RecordingError> {
        if self.data_end.is_some() && !self.chunks.is_empty() {
            return Ok(self.chunks.iter().map(|c| c.offset).find(|&o| o >= from));
        }
        const WINDOW: usize = 1 << 20;
        const HEAD: usize = 64;
        let mut buf = vec![0u8; WINDOW + HEAD];
        let mut base = from;
        while base < end {
            let n = ((end - base) as usize).min(buf.len());
            f.seek(base)?;
            if !f.read_into(&mut buf[..n])? {
                return Ok(None);
            }
            for i in 0..n.min(WINDOW) {
                if buf[i] == op::CHUNK && self.looks_like_chunk(&buf[i..n], base + i as u64, end) {
                    return Ok(Some(base + i as u64));
                }
            }
            base += WINDOW as u64;
        }
        Ok(None)
    }

    /// Whether `b` (at file offset `at`) starts with a chunk record whose header is
    /// consistent: lengths that add up, a known compression, ordered times.
    fn looks_like_chunk(&self, b: &[u8], at: u64, end: u64) -> bool {
        let mut c = Cur::new(b);
        let head = (|| {
            c.u8()?;
            Some((
                c.u64()?,
                c.u64()?,
                c.u64()?,
                c.u64()?,
                c.u32()?,
                c.string()?,
                c.u64()?,
            ))
        })();
        let Some((len, start, stop, size, _crc, compression, compressed)) = head else {
            return false;
        };
        let fields = 8 * 3 + 4 + 4 + compression.len() as u64 + 8;
        matches!(compression.as_str(), "" | "zstd" | "lz4")
            && start <= stop
            && size <= self.opts.max_record_bytes
            && compressed.checked_add(fields) == Some(len)
            && at.checked_add(OPLEN + len).is_some_and(|e| e <= end)
    }

    /// The log times of the indexed chunks between two offsets.
    fn span_between(&self, from: u64, to: Option<u64>) -> Option<(i64, i64)> {
        let to = to.unwrap_or(u64::MAX);
        let inside: Vec<_> = self
            .chunks
            .iter()
            .filter(|c| c.offset >= from && c.offset < to)
            .collect();
        Some((
            inside.iter().map(|c| c.start).min()? as i64,
            inside.iter().map(|c| c.end).max()? as i64,
        ))
    }
}

fn corrupt(path: &Path, detail: &str) -> RecordingError {
    RecordingError::Corrupt {
        path: path.to_path_buf(),
        detail: detail.into(),
    }
}

/// Channel, log time and payload range of a message record body.
fn parse_message(b: &[u8]) -> Option<(u16, i64, std::ops::Range<usize>)> {
    let mut c = Cur::new(b);
    let ch = c.u16()?;
    c.u32()?;
    let t = c.u64()?;
    c.u64()?;
    Some((ch, i64::try_from(t).ok()?, c.at..b.len()))
}

/// Name and key/value pairs of a metadata record body.
fn parse_metadata(b: &[u8]) -> Option<(String, BTreeMap<String, String>)> {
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

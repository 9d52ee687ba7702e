//! The data section of an MCAP file, walked record by record: each chunk read into a reused
//! buffer, its CRC checked, decompressed to exactly its declared size and walked before any of
//! its messages is handed out. A chunk that fails becomes a [`Loss`] (offset, time span, why)
//! and the walk resumes at the next intact chunk, found from the summary's chunk index or by
//! a chunk header's signature.

use std::path::Path;

use super::mcap_read::{op, parse_metadata, McapFile, MAGIC, OPLEN};
use super::stream::{decompress, Cur, FileCursor, Loss, LossLog};
use super::RecordingError;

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

/// Channel, log time and payload range of a message record body.
fn parse_message(b: &[u8]) -> Option<(u16, i64, std::ops::Range<usize>)> {
    let mut c = Cur::new(b);
    let ch = c.u16()?;
    c.u32()?;
    let t = c.u64()?;
    c.u64()?;
    Some((ch, i64::try_from(t).ok()?, c.at..b.len()))
}

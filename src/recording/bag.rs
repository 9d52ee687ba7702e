//! ROS 1 bags (format 2.0, as `rosbag record` writes them), read directly so that a lab's
//! existing laser, camera and audio bags need no conversion: the connections (topic, type,
//! definition) and every message with its receipt time, from chunks stored plain, `bz2` or
//! `lz4`. Messages are decoded by [`super::ros1`].
//!
//! Layout: the magic line `#ROSBAG V2.0\n`, then records of `header_len: u32, header,
//! data_len: u32, data`, where a header is a run of `field_len: u32, name=value` fields and
//! the field `op` says what the record is (0x02 message, 0x03 bag header, 0x04 index,
//! 0x05 chunk, 0x06 chunk info, 0x07 connection).
//!
//! The file is read chunk by chunk with ordinary reads into reused buffers. A chunk that
//! does not decompress to its declared size or whose records do not parse is a [`Loss`]
//! (bz2 and framed lz4 carry checksums; a plain chunk has none, so damage to its message
//! bytes cannot be seen); reading goes on at the next chunk, found from the index's chunk
//! infos or by the shape of a chunk header. A bag cut short (no index) yields its complete
//! chunks; when its header says how many chunks it had (a bag closed, then cut), the missing
//! ones are a [`Loss`]. A message whose receipt time lies outside its chunk's indexed span
//! (damage a plain chunk cannot show otherwise) makes the chunk a [`Loss`]. An index that
//! disagrees with the header's counts or points outside the chunks is not used.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::stream::{at_time, decompress, FileCursor, Loss, LossLog, ReadOptions};
use super::RecordingError;

mod records;
use records::{
    connection, field, fields, looks_like_chunk, record, time_of, u32_of, u64_of, Record,
};

pub use super::bag_write::BagWriter;

/// The first bytes of a ROS 1 bag.
pub const BAG_MAGIC: &[u8] = b"#ROSBAG V2.0\n";

pub(super) const OP_MESSAGE: u8 = 0x02;
pub(super) const OP_BAG_HEADER: u8 = 0x03;
pub(super) const OP_CHUNK: u8 = 0x05;
pub(super) const OP_CHUNK_INFO: u8 = 0x06;
pub(super) const OP_CONNECTION: u8 = 0x07;

/// Longest record header read; real ones are a few hundred bytes.
const MAX_HEADER: u32 = 1 << 20;

/// One connection (a topic with its type) of a bag.
#[derive(Debug, Clone, PartialEq)]
pub struct BagConnection {
    pub id: u32,
    pub topic: String,
    /// ROS 1 type name, e.g. `sensor_msgs/LaserScan`.
    pub msg_type: String,
    pub definition: String,
}

/// A chunk's position and receipt-time span, from the index section.
#[derive(Debug, Clone, Copy)]
struct ChunkInfo {
    pos: u64,
    start: i64,
    end: i64,
}

/// A bag's connections and chunk positions, read at open.
#[derive(Debug, Clone)]
pub struct Bag {
    path: PathBuf,
    opts: ReadOptions,
    pub connections: BTreeMap<u32, BagConnection>,
    chunks: Vec<ChunkInfo>,
    /// Where the chunks end: the index position when the index was read, else the file end.
    data_end: u64,
    /// Chunks the bag header counts (0 for a bag never closed).
    chunk_count: u32,
    /// The index position of the header when it lies past the end of the file.
    index_past_end: Option<u64>,
}

/// A top-level record read from the file: header and data bytes (data left unread for
/// index records, which engage does not need).
struct FileRecord {
    at: u64,
    header: Vec<u8>,
    data: Vec<u8>,
    next: u64,
}

enum Next {
    Record(FileRecord),
    End,
    Bad { at: u64, why: String },
}

impl Bag {
    /// Whether `bytes` start like a ROS 1 bag.
    pub fn is_bag(bytes: &[u8]) -> bool {
        bytes.starts_with(BAG_MAGIC)
    }

    /// Reads the connections and chunk positions of the bag at `path` (from its index, or
    /// from its chunks when the index is missing or damaged).
    pub fn open(path: &Path, opts: ReadOptions) -> Result<Self, RecordingError> {
        let mut f = FileCursor::open(path)?;
        let mut bag = Self {
            path: path.to_path_buf(),
            opts,
            connections: BTreeMap::new(),
            chunks: Vec::new(),
            data_end: f.len,
            chunk_count: 0,
            index_past_end: None,
        };
        let mut magic = [0u8; 13];
        if !f.read_into(&mut magic)? || magic != BAG_MAGIC {
            return Err(bag.corrupt(0, "not a ROS 1 bag (format 2.0)"));
        }
        let start = BAG_MAGIC.len() as u64;
        let file_len = f.len;
        let head = match bag.next_record(&mut f, file_len, false)? {
            Next::Record(r) => r,
            _ => return Err(bag.corrupt(start, "bag header record cut short")),
        };
        let hf = fields(&head.header).unwrap_or_default();
        if field(&hf, "op").and_then(|v| v.first().copied()) != Some(OP_BAG_HEADER) {
            return Err(bag.corrupt(start, "first record is not the bag header"));
        }
        let index_pos = field(&hf, "index_pos").and_then(u64_of).unwrap_or(0);
        bag.chunk_count = field(&hf, "chunk_count").and_then(u32_of).unwrap_or(0);
        let conn_count = field(&hf, "conn_count").and_then(u32_of).unwrap_or(0);
        // an indexed bag lists its connections after the chunks; a bag whose recording was
        // cut short (index_pos 0) has them only inside the chunks
        let indexed = index_pos >= head.next && index_pos < f.len;
        if index_pos >= f.len {
            bag.index_past_end = Some(index_pos);
        }
        if indexed {
            let read = bag
                .read_index(&mut f, index_pos)?
                .and_then(|()| bag.check_index(head.next, index_pos, conn_count));
            match read {
                Ok(()) => bag.data_end = index_pos,
                Err(why) => {
                    tracing::warn!(
                        "{}: {why}; reading connections from the chunks",
                        path.display()
                    );
                    bag.connections.clear();
                    bag.chunks.clear();
                }
            }
        }
        if bag.connections.is_empty() {
            let mut found = BTreeMap::new();
            // the connections that carry messages (one without any has nothing to read)
            bag.for_each_message(&mut LossLog::default(), &mut |c, _, _| {
                found.entry(c.id).or_insert_with(|| c.clone());
            })?;
            bag.connections = found;
        }
        Ok(bag)
    }

    /// The connection and chunk info records of the index section; `Err` (why) when damaged.
    fn read_index(
        &mut self,
        f: &mut FileCursor,
        at: u64,
    ) -> Result<Result<(), String>, RecordingError> {
        f.seek(at)?;
        while f.pos < f.len {
            let end = f.len;
            let r = match self.next_record(f, end, true)? {
                Next::Record(r) => r,
                Next::End => break,
                Next::Bad { at, why } => {
                    return Ok(Err(format!("index record at byte {at}: {why}")))
                }
            };
            let Some(fl) = fields(&r.header) else {
                return Ok(Err(format!("index record at byte {} is malformed", r.at)));
            };
            let rec = Record {
                at: r.at,
                fields: fl,
                data: &r.data,
            };
            match rec.op() {
                Some(OP_CONNECTION) => match connection(&rec) {
                    Ok(c) => {
                        self.connections.insert(c.id, c);
                    }
                    Err(why) => return Ok(Err(format!("byte {}: {why}", r.at))),
                },
                Some(OP_CHUNK_INFO) => {
                    let pos = rec.field("chunk_pos").and_then(u64_of);
                    let start = rec.field("start_time").and_then(time_of);
                    let end = rec.field("end_time").and_then(time_of);
                    match (pos, start, end) {
                        (Some(pos), Some(start), Some(end)) => {
                            self.chunks.push(ChunkInfo { pos, start, end })
                        }
                        _ => return Ok(Err(format!("chunk info at byte {} is malformed", r.at))),
                    }
                }
                _ => {}
            }
        }
        self.chunks.sort_by_key(|c| c.pos);
        Ok(Ok(()))
    }

    /// Whether the index agrees with the header's counts and points into the chunks
    /// (`first..index_pos`); `Err` (why) when not.
    fn check_index(&self, first: u64, index_pos: u64, conn_count: u32) -> Result<(), String> {
        if self.connections.len() != conn_count as usize {
            return Err(format!(
                "the bag header counts {conn_count} connections, its index at byte {index_pos} has {}",
                self.connections.len()
            ));
        }
        if self.chunks.len() != self.chunk_count as usize {
            return Err(format!(
                "the bag header counts {} chunks, its index at byte {index_pos} has {}",
                self.chunk_count,
                self.chunks.len()
            ));
        }
        if let Some(c) = self
            .chunks
            .iter()
            .find(|c| c.pos < first || c.pos >= index_pos || c.start > c.end)
        {
            return Err(format!(
                "a chunk info of the index points to byte {} (the chunks lie in bytes {first}..{index_pos}) or spans times backwards",
                c.pos
            ));
        }
        Ok(())
    }

    fn corrupt(&self, at: u64, what: &str) -> RecordingError {
        RecordingError::Corrupt {
            path: self.path.clone(),
            detail: format!("ROS 1 bag, byte {at}: {what}"),
        }
    }

    fn limit(
        &self,
        at: u64,
        what: &str,
        len: u64,
        after: Option<i64>,
    ) -> Result<(), RecordingError> {
        if len > self.opts.max_record_bytes {
            return Err(RecordingError::TooLarge {
                path: self.path.clone(),
                offset: at,
                what: what.into(),
                len,
                limit: self.opts.max_record_bytes,
                time: at_time(after),
            });
        }
        Ok(())
    }

    /// The record at the file position (its data read unless it is index data, op 0x04).
    fn next_record(&self, f: &mut FileCursor, end: u64, all: bool) -> Result<Next, RecordingError> {
        let at = f.pos;
        if at >= end {
            return Ok(Next::End);
        }
        let cut = |why: &str| {
            Ok(Next::Bad {
                at,
                why: why.into(),
            })
        };
        let mut n = [0u8; 4];
        if !f.read_into(&mut n)? {
            return cut("the file ends inside a record (cut short)");
        }
        let hlen = u32::from_le_bytes(n);
        if hlen > MAX_HEADER {
            return cut(&format!("record header of {hlen} bytes (damaged)"));
        }
        let mut header = Vec::new();
        if !f.read_vec(hlen as u64, &mut header)? || !f.read_into(&mut n)? {
            return cut("the file ends inside a record (cut short)");
        }
        let dlen = u32::from_le_bytes(n) as u64;
        let Some(fl) = fields(&header) else {
            return cut("record header is malformed");
        };
        let op = field(&fl, "op").and_then(|v| v.first().copied());
        if dlen > end.saturating_sub(f.pos) {
            return cut("the file ends inside a record (cut short)");
        }
        let mut data = Vec::new();
        if all || matches!(op, Some(OP_MESSAGE | OP_CHUNK | OP_CONNECTION)) {
            self.limit(at, "record", dlen, None)?;
            f.read_vec(dlen, &mut data)?;
        } else {
            f.seek(f.pos + dlen)?;
        }
        Ok(Next::Record(FileRecord {
            at,
            header,
            data,
            next: f.pos,
        }))
    }

    /// Calls `f(connection, receipt time, payload)` for every message of the file in file
    /// order, those of each intact chunk included (a chunk's records are all checked before
    /// the first is handed out); what could not be read goes to `log`.
    pub(crate) fn for_each_message(
        &self,
        log: &mut LossLog,
        f: &mut dyn FnMut(&BagConnection, i64, &[u8]),
    ) -> Result<(), RecordingError> {
        let mut file = FileCursor::open(&self.path)?;
        let start = BAG_MAGIC.len() as u64;
        file.seek(start)?;
        // the bag header
        if let Next::Record(r) = self.next_record(&mut file, self.data_end, false)? {
            file.seek(r.next)?;
        }
        let mut plain = Vec::new();
        let mut last_time = None;
        let mut chunks_seen = 0u64;
        // connections met in the data section but missing from the index
        let mut extra: BTreeMap<u32, BagConnection> = BTreeMap::new();
        loop {
            let r = match self.next_record(&mut file, self.data_end, false)? {
                Next::End => break,
                Next::Record(r) => r,
                Next::Bad { at, why } => {
                    let resume = self.resync(&mut file, at + 1)?;
                    let span = self.span_between(at, resume);
                    log.push(Loss::skipped(
                        &self.path, at, resume, file.len, span, last_time, why,
                    ));
                    match resume {
                        Some(p) => {
                            file.seek(p)?;
                            continue;
                        }
                        None => break,
                    }
                }
            };
            let fl = fields(&r.header).expect("checked by next_record");
            let rec = Record {
                at: r.at,
                fields: fl,
                data: &r.data,
            };
            if rec.op() != Some(OP_CHUNK) {
                match self.admit(&rec, "byte", &mut extra) {
                    Ok(()) => self.hand_out(&rec, &extra, f),
                    Err(why) => log.push(Loss {
                        path: self.path.clone(),
                        offset: r.at,
                        end_offset: r.next,
                        first_nanos: last_time,
                        last_nanos: None,
                        reason: why,
                    }),
                }
                continue;
            }
            chunks_seen += 1;
            let span = self
                .chunks
                .iter()
                .find(|c| c.pos == r.at)
                .map(|c| (c.start, c.end));
            let parsed = self
                .unchunk(&rec, &mut plain, last_time.or(span.map(|s| s.0)))?
                .and_then(|inner| within_span(inner, span))
                .and_then(|inner| {
                    for ir in &inner {
                        self.admit(ir, "chunk byte", &mut extra)?;
                    }
                    Ok(inner)
                });
            match parsed {
                Ok(inner) => {
                    for ir in &inner {
                        if let Some(t) = ir
                            .field("time")
                            .and_then(time_of)
                            .filter(|_| ir.op() == Some(OP_MESSAGE))
                        {
                            log.message_at(t);
                            last_time = Some(t);
                        }
                        self.hand_out(ir, &extra, f);
                    }
                }
                Err(why) => log.push(Loss {
                    path: self.path.clone(),
                    offset: r.at,
                    end_offset: r.next,
                    first_nanos: span.map(|s| s.0).or(last_time),
                    last_nanos: span.map(|s| s.1),
                    reason: format!("chunk {why}"),
                }),
            }
        }
        if log.is_empty() && chunks_seen < self.chunk_count as u64 {
            let end = self.data_end;
            let why = match self.index_past_end {
                Some(ix) => format!(
                    "the file ends at byte {end}, before the index its header puts at byte {ix} (cut short)"
                ),
                None => "chunks are missing".to_string(),
            };
            log.push(Loss {
                path: self.path.clone(),
                offset: end,
                end_offset: end,
                first_nanos: last_time,
                last_nanos: None,
                reason: format!(
                    "{why}: the bag header counts {} chunks, {chunks_seen} were found",
                    self.chunk_count
                ),
            });
        }
        Ok(())
    }

    /// Decompresses a chunk into `plain` and parses all its records; `Err` (why) when the
    /// chunk is damaged.
    fn unchunk<'p>(
        &self,
        r: &Record,
        plain: &'p mut Vec<u8>,
        after: Option<i64>,
    ) -> Result<Result<Vec<Record<'p>>, String>, RecordingError> {
        let Some(size) = r.field("size").and_then(u32_of) else {
            return Ok(Err("header has no size".into()));
        };
        self.limit(r.at, "decompressed chunk", size as u64, after)?;
        let compression =
            String::from_utf8_lossy(r.field("compression").unwrap_or(b"none")).into_owned();
        if let Err(why) = decompress(&compression, r.data, size as u64, plain) {
            return Ok(Err(why));
        }
        let plain: &'p Vec<u8> = plain;
        let mut out = Vec::new();
        let mut inner = 0;
        while inner < plain.len() {
            let Some((ir, next)) = record(plain, inner) else {
                return Ok(Err(format!(
                    "record at chunk byte {inner} is cut short or malformed"
                )));
            };
            out.push(ir);
            inner = next;
        }
        Ok(Ok(out))
    }

    /// Where reading can go on after damage at `from`: the next chunk of the index, or the
    /// next bytes shaped like a chunk record; `None` when nothing follows.
    fn resync(&self, f: &mut FileCursor, from: u64) -> Result<Option<u64>, RecordingError> {
        if !self.chunks.is_empty() {
            return Ok(self.chunks.iter().map(|c| c.pos).find(|&p| p >= from));
        }
        const WINDOW: usize = 1 << 20;
        const HEAD: usize = 4096;
        let mut buf = vec![0u8; WINDOW + HEAD];
        let mut base = from;
        while base < self.data_end {
            let n = ((self.data_end - base) as usize).min(buf.len());
            f.seek(base)?;
            if !f.read_into(&mut buf[..n])? {
                return Ok(None);
            }
            for i in 0..n.min(WINDOW) {
                if looks_like_chunk(&buf[i..n], base + i as u64, self.data_end) {
                    return Ok(Some(base + i as u64));
                }
            }
            base += WINDOW as u64;
        }
        Ok(None)
    }

    fn span_between(&self, from: u64, to: Option<u64>) -> Option<(i64, i64)> {
        let to = to.unwrap_or(u64::MAX);
        let inside: Vec<_> = self
            .chunks
            .iter()
            .filter(|c| c.pos >= from && c.pos < to)
            .collect();
        Some((
            inside.iter().map(|c| c.start).min()?,
            inside.iter().map(|c| c.end).max()?,
        ))
    }

    /// Checks that a record can be handed out: a message names a declared connection and has
    /// a receipt time; a connection record not in the index joins `extra`. `Err` (why, at
    /// `place` offset) otherwise.
    fn admit(
        &self,
        r: &Record,
        place: &str,
        extra: &mut BTreeMap<u32, BagConnection>,
    ) -> Result<(), String> {
        match r.op() {
            Some(OP_CONNECTION) => {
                if let Ok(c) = connection(r) {
                    if !self.connections.contains_key(&c.id) {
                        extra.entry(c.id).or_insert(c);
                    }
                }
                Ok(())
            }
            Some(OP_MESSAGE) => {
                let at = r.at;
                let conn = r.field("conn").and_then(u32_of);
                match conn {
                    None => Err(format!("message at {place} {at} has no connection id")),
                    Some(c) if !self.connections.contains_key(&c) && !extra.contains_key(&c) => {
                        Err(format!(
                            "message at {place} {at} names connection {c}, which the bag does not declare"
                        ))
                    }
                    Some(_) if r.field("time").and_then(time_of).is_none() => {
                        Err(format!("message at {place} {at} has no receipt time"))
                    }
                    Some(_) => Ok(()),
                }
            }
            _ => Ok(()),
        }
    }

    /// Hands an admitted message record to `f`; other records are skipped.
    fn hand_out(
        &self,
        r: &Record,
        extra: &BTreeMap<u32, BagConnection>,
        f: &mut dyn FnMut(&BagConnection, i64, &[u8]),
    ) {
        if r.op() != Some(OP_MESSAGE) {
            return;
        }
        let conn = r.field("conn").and_then(u32_of);
        let known = conn.and_then(|c| self.connections.get(&c).or_else(|| extra.get(&c)));
        if let (Some(c), Some(t)) = (known, r.field("time").and_then(time_of)) {
            f(c, t, r.data);
        }
    }
}

/// The records of a chunk when every message's receipt time lies in the chunk's indexed
/// span (when the index gives one); `Err` (why) naming the first that does not.
fn within_span(
    inner: Vec<Record<'_>>,
    span: Option<(i64, i64)>,
) -> Result<Vec<Record<'_>>, String> {
    let Some((start, end)) = span else {
        return Ok(inner);
    };
    let outside = inner.iter().find_map(|r| {
        let t = r.field("time").and_then(time_of)?;
        (r.op() == Some(OP_MESSAGE) && !(start..=end).contains(&t)).then_some((r.at, t))
    });
    match outside {
        Some((at, t)) => Err(format!(
            "message at chunk byte {at} has receipt time {:.3} s, outside the chunk's indexed span {:.3}..{:.3} s (damaged)",
            t as f64 / 1e9,
            start as f64 / 1e9,
            end as f64 / 1e9
        )),
        None => Ok(inner),
    }
}

//! ROS 1 bags (format 2.0, as `rosbag record` writes them), read directly so that a lab's
//! existing laser, camera and audio bags need no conversion: the connections (topic, type,
//! definition) and every message with its receipt time, from chunks stored plain, `bz2` or
//! `lz4`. Messages are decoded by [`super::ros1`].
//!
//! Layout: the magic line `#ROSBAG V2.0\n`, then records of `header_len: u32, header,
//! data_len: u32, data`, where a header is a run of `field_len: u32, name=value` fields and
//! the field `op` says what the record is (0x02 message, 0x03 bag header, 0x04 index,
//! 0x05 chunk, 0x06 chunk info, 0x07 connection).

use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};

use super::RecordingError;

/// The first bytes of a ROS 1 bag.
pub const BAG_MAGIC: &[u8] = b"#ROSBAG V2.0\n";

const OP_MESSAGE: u8 = 0x02;
const OP_BAG_HEADER: u8 = 0x03;
const OP_CHUNK: u8 = 0x05;
const OP_CONNECTION: u8 = 0x07;

/// One connection (a topic with its type) of a bag.
#[derive(Debug, Clone, PartialEq)]
pub struct BagConnection {
    pub id: u32,
    pub topic: String,
    /// ROS 1 type name, e.g. `sensor_msgs/LaserScan`.
    pub msg_type: String,
    pub definition: String,
}

/// A bag's connections, read at open.
#[derive(Debug, Clone)]
pub struct Bag {
    path: PathBuf,
    pub connections: BTreeMap<u32, BagConnection>,
}

struct Record<'a> {
    /// Byte offset of the record in its buffer.
    at: usize,
    fields: Vec<(&'a [u8], &'a [u8])>,
    data: &'a [u8],
}

impl<'a> Record<'a> {
    fn field(&self, name: &str) -> Option<&'a [u8]> {
        self.fields
            .iter()
            .find(|(n, _)| *n == name.as_bytes())
            .map(|(_, v)| *v)
    }
    fn op(&self) -> Option<u8> {
        self.field("op").and_then(|v| v.first().copied())
    }
}

fn u32_at(b: &[u8], at: usize) -> Option<u32> {
    b.get(at..at + 4)
        .map(|s| u32::from_le_bytes(s.try_into().unwrap()))
}

fn u32_of(v: &[u8]) -> Option<u32> {
    (v.len() == 4).then(|| u32::from_le_bytes(v.try_into().unwrap()))
}

/// Robot-clock nanoseconds of a ROS 1 `time` field (sec, nsec).
fn time_of(v: &[u8]) -> Option<i64> {
    (v.len() == 8).then(|| {
        let sec = u32::from_le_bytes(v[..4].try_into().unwrap()) as i64;
        let nsec = u32::from_le_bytes(v[4..].try_into().unwrap()) as i64;
        sec * 1_000_000_000 + nsec
    })
}

/// `name=value` fields of a header or connection block.
fn fields(b: &[u8]) -> Option<Vec<(&[u8], &[u8])>> {
    let mut out = Vec::new();
    let mut pos = 0;
    while pos < b.len() {
        let n = u32_at(b, pos)? as usize;
        let f = b.get(pos + 4..(pos + 4).checked_add(n)?)?;
        let eq = f.iter().position(|&c| c == b'=')?;
        out.push((&f[..eq], &f[eq + 1..]));
        pos += 4 + n;
    }
    Some(out)
}

/// The record at `at` and where the next one starts; `None` when it runs past the end.
fn record(b: &[u8], at: usize) -> Option<(Record<'_>, usize)> {
    let hlen = u32_at(b, at)? as usize;
    let hstart = at + 4;
    let header = b.get(hstart..hstart.checked_add(hlen)?)?;
    let dlen_at = hstart + hlen;
    let dlen = u32_at(b, dlen_at)? as usize;
    let dstart = dlen_at + 4;
    let data = b.get(dstart..dstart.checked_add(dlen)?)?;
    Some((
        Record {
            at,
            fields: fields(header)?,
            data,
        },
        dstart + dlen,
    ))
}

impl Bag {
    /// Whether `bytes` start like a ROS 1 bag.
    pub fn is_bag(bytes: &[u8]) -> bool {
        bytes.starts_with(BAG_MAGIC)
    }

    /// Reads the connections of the bag in `bytes` (the whole file).
    pub fn open(path: &Path, bytes: &[u8]) -> Result<Self, RecordingError> {
        let mut bag = Self {
            path: path.to_path_buf(),
            connections: BTreeMap::new(),
        };
        if !Self::is_bag(bytes) {
            return Err(bag.corrupt(0, "not a ROS 1 bag (format 2.0)"));
        }
        let start = BAG_MAGIC.len();
        let (head, _) = record(bytes, start)
            .ok_or_else(|| bag.corrupt(start, "bag header record cut short"))?;
        if head.op() != Some(OP_BAG_HEADER) {
            return Err(bag.corrupt(start, "first record is not the bag header"));
        }
        let index_pos = head
            .field("index_pos")
            .filter(|v| v.len() == 8)
            .map(|v| u64::from_le_bytes(v.try_into().unwrap()) as usize)
            .unwrap_or(0);
        // an indexed bag lists its connections after the chunks; a bag whose recording was
        // cut short (index_pos 0) has them only inside the chunks
        let mut connections = Vec::new();
        if index_pos > start && index_pos < bytes.len() {
            let mut at = index_pos;
            while at < bytes.len() {
                let (r, next) =
                    record(bytes, at).ok_or_else(|| bag.corrupt(at, "index record cut short"))?;
                if r.op() == Some(OP_CONNECTION) {
                    connections.push(bag.connection(&r)?);
                }
                at = next;
            }
        } else {
            bag.each_record(bytes, &mut |r| {
                if r.op() == Some(OP_CONNECTION) {
                    connections.push(bag.connection(r)?);
                }
                Ok(())
            })?;
        }
        for c in connections {
            bag.connections.insert(c.id, c);
        }
        Ok(bag)
    }

    fn corrupt(&self, at: usize, what: &str) -> RecordingError {
        RecordingError::Corrupt {
            path: self.path.clone(),
            detail: format!("ROS 1 bag, byte {at}: {what}"),
        }
    }

    fn connection(&self, r: &Record) -> Result<BagConnection, RecordingError> {
        let id = r
            .field("conn")
            .and_then(u32_of)
            .ok_or_else(|| self.corrupt(r.at, "connection record without a conn id"))?;
        let block =
            fields(r.data).ok_or_else(|| self.corrupt(r.at, "connection header is malformed"))?;
        let get = |name: &str| {
            block
                .iter()
                .find(|(n, _)| *n == name.as_bytes())
                .map(|(_, v)| String::from_utf8_lossy(v).into_owned())
        };
        let topic = get("topic")
            .or_else(|| {
                r.field("topic")
                    .map(|v| String::from_utf8_lossy(v).into_owned())
            })
            .ok_or_else(|| self.corrupt(r.at, "connection without a topic"))?;
        Ok(BagConnection {
            id,
            topic,
            msg_type: get("type").unwrap_or_default(),
            definition: get("message_definition").unwrap_or_default(),
        })
    }

    /// Calls `f` on every record of the file, chunk contents included, in file order.
    fn each_record(
        &self,
        bytes: &[u8],
        f: &mut dyn FnMut(&Record) -> Result<(), RecordingError>,
    ) -> Result<(), RecordingError> {
        let mut at = BAG_MAGIC.len();
        let mut plain = Vec::new();
        while at < bytes.len() {
            let (r, next) =
                record(bytes, at).ok_or_else(|| self.corrupt(at, "record cut short"))?;
            if r.op() == Some(OP_CHUNK) {
                self.unchunk(&r, &mut plain)?;
                let mut inner = 0;
                while inner < plain.len() {
                    let (ir, inext) = record(&plain, inner).ok_or_else(|| {
                        self.corrupt(r.at, &format!("chunk record at offset {inner} cut short"))
                    })?;
                    f(&ir)?;
                    inner = inext;
                }
            } else {
                f(&r)?;
            }
            at = next;
        }
        Ok(())
    }

    fn unchunk(&self, r: &Record, out: &mut Vec<u8>) -> Result<(), RecordingError> {
        let size = r.field("size").and_then(u32_of).unwrap_or(0) as usize;
        let compression = r.field("compression").unwrap_or(b"none");
        out.clear();
        out.reserve(size);
        let result = match compression {
            b"none" => {
                out.extend_from_slice(r.data);
                Ok(())
            }
            b"bz2" => bzip2::read::BzDecoder::new(r.data)
                .read_to_end(out)
                .map(|_| ()),
            b"lz4" => lz4::Decoder::new(r.data).and_then(|mut d| d.read_to_end(out).map(|_| ())),
            other => {
                return Err(self.corrupt(
                    r.at,
                    &format!(
                        "chunk compression {:?} is not none, bz2 or lz4",
                        String::from_utf8_lossy(other)
                    ),
                ))
            }
        };
        result.map_err(|e| self.corrupt(r.at, &format!("chunk does not decompress: {e}")))?;
        if size != 0 && out.len() != size {
            return Err(self.corrupt(
                r.at,
                &format!("chunk holds {} bytes, its header says {size}", out.len()),
            ));
        }
        Ok(())
    }

    /// Calls `f(connection, receipt time, payload)` for every message, in file order.
    pub fn for_each_message(
        &self,
        bytes: &[u8],
        f: &mut dyn FnMut(&BagConnection, i64, &[u8]),
    ) -> Result<(), RecordingError> {
        self.each_record(bytes, &mut |r| {
            if r.op() != Some(OP_MESSAGE) {
                return Ok(());
            }
            let conn = r.field("conn").and_then(u32_of);
            let time = r.field("time").and_then(time_of);
            match (conn.and_then(|c| self.connections.get(&c)), time) {
                (Some(c), Some(t)) => {
                    f(c, t, r.data);
                    Ok(())
                }
                (None, _) => Err(self.corrupt(r.at, "message of an unknown connection")),
                (_, None) => Err(self.corrupt(r.at, "message without a receipt time")),
            }
        })
    }
}

/// Writes ROS 1 bags, for tests of the reader: one chunk per `chunk_size` messages, the
/// connections and chunk infos in the index section, as `rosbag` lays them out.
#[derive(Debug)]
pub struct BagWriter {
    compression: &'static str,
    chunk_size: usize,
    connections: Vec<BagConnection>,
    messages: Vec<(u32, i64, Vec<u8>)>,
}

fn put_field(h: &mut Vec<u8>, name: &str, value: &[u8]) {
    h.extend(((name.len() + 1 + value.len()) as u32).to_le_bytes());
    h.extend(name.as_bytes());
    h.push(b'=');
    h.extend(value);
}

fn put_record(out: &mut Vec<u8>, header: &[u8], data: &[u8]) {
    out.extend((header.len() as u32).to_le_bytes());
    out.extend(header);
    out.extend((data.len() as u32).to_le_bytes());
    out.extend(data);
}

fn time_bytes(t: i64) -> [u8; 8] {
    let mut b = [0u8; 8];
    b[..4].copy_from_slice(&(t.div_euclid(1_000_000_000) as u32).to_le_bytes());
    b[4..].copy_from_slice(&(t.rem_euclid(1_000_000_000) as u32).to_le_bytes());
    b
}

impl BagWriter {
    /// `compression`: `none`, `bz2` or `lz4`.
    pub fn new(compression: &'static str, chunk_size: usize) -> Self {
        Self {
            compression,
            chunk_size: chunk_size.max(1),
            connections: Vec::new(),
            messages: Vec::new(),
        }
    }

    /// Adds a connection; returns its id.
    pub fn connection(&mut self, topic: &str, msg_type: &str, definition: &str) -> u32 {
        let id = self.connections.len() as u32;
        self.connections.push(BagConnection {
            id,
            topic: topic.into(),
            msg_type: msg_type.into(),
            definition: definition.into(),
        });
        id
    }

    pub fn message(&mut self, conn: u32, time_nanos: i64, payload: Vec<u8>) {
        self.messages.push((conn, time_nanos, payload));
    }

    fn connection_record(out: &mut Vec<u8>, c: &BagConnection) {
        let mut h = Vec::new();
        put_field(&mut h, "op", &[OP_CONNECTION]);
        put_field(&mut h, "conn", &c.id.to_le_bytes());
        put_field(&mut h, "topic", c.topic.as_bytes());
        let mut d = Vec::new();
        put_field(&mut d, "topic", c.topic.as_bytes());
        put_field(&mut d, "type", c.msg_type.as_bytes());
        put_field(&mut d, "md5sum", b"*");
        put_field(&mut d, "message_definition", c.definition.as_bytes());
        put_record(out, &h, &d);
    }

    /// The bag's bytes.
    pub fn finish(self) -> Vec<u8> {
        let mut body = Vec::new();
        let mut chunks = 0u32;
        for group in self.messages.chunks(self.chunk_size) {
            let mut plain = Vec::new();
            for c in &self.connections {
                Self::connection_record(&mut plain, c);
            }
            for (conn, t, payload) in group {
                let mut h = Vec::new();
                put_field(&mut h, "op", &[OP_MESSAGE]);
                put_field(&mut h, "conn", &conn.to_le_bytes());
                put_field(&mut h, "time", &time_bytes(*t));
                put_record(&mut plain, &h, payload);
            }
            let packed = match self.compression {
                "bz2" => {
                    let mut e =
                        bzip2::write::BzEncoder::new(Vec::new(), bzip2::Compression::default());
                    std::io::Write::write_all(&mut e, &plain).unwrap();
                    e.finish().unwrap()
                }
                "lz4" => {
                    let mut e = lz4::EncoderBuilder::new().build(Vec::new()).unwrap();
                    std::io::Write::write_all(&mut e, &plain).unwrap();
                    let (v, r) = e.finish();
                    r.unwrap();
                    v
                }
                _ => plain.clone(),
            };
            let mut h = Vec::new();
            put_field(&mut h, "op", &[OP_CHUNK]);
            put_field(&mut h, "compression", self.compression.as_bytes());
            put_field(&mut h, "size", &(plain.len() as u32).to_le_bytes());
            put_record(&mut body, &h, &packed);
            chunks += 1;
        }
        let mut index = Vec::new();
        for c in &self.connections {
            Self::connection_record(&mut index, c);
        }
        // the bag header record is padded to 4096 bytes so it can be rewritten in place
        let header_len = 4096;
        let index_pos = (BAG_MAGIC.len() + header_len + body.len()) as u64;
        let mut h = Vec::new();
        put_field(&mut h, "op", &[OP_BAG_HEADER]);
        put_field(&mut h, "index_pos", &index_pos.to_le_bytes());
        put_field(
            &mut h,
            "conn_count",
            &(self.connections.len() as u32).to_le_bytes(),
        );
        put_field(&mut h, "chunk_count", &chunks.to_le_bytes());
        let pad = header_len - 8 - h.len();
        let mut out = BAG_MAGIC.to_vec();
        put_record(&mut out, &h, &vec![b' '; pad]);
        out.extend(body);
        out.extend(index);
        out
    }
}

//! The ROS 1 bag record format: a record's header fields (`name=value` runs), the
//! little-endian numbers and times in them, the recognition of a chunk header by its shape
//! (to resume after damage), and connection records.

use super::{BagConnection, OP_CHUNK};

pub(super) struct Record<'a> {
    /// Byte offset of the record in the file, or in its chunk.
    pub(super) at: u64,
    pub(super) fields: Vec<(&'a [u8], &'a [u8])>,
    pub(super) data: &'a [u8],
}

impl<'a> Record<'a> {
    pub(super) fn field(&self, name: &str) -> Option<&'a [u8]> {
        field(&self.fields, name)
    }
    pub(super) fn op(&self) -> Option<u8> {
        self.field("op").and_then(|v| v.first().copied())
    }
}

pub(super) fn field<'a>(fields: &[(&'a [u8], &'a [u8])], name: &str) -> Option<&'a [u8]> {
    fields
        .iter()
        .find(|(n, _)| *n == name.as_bytes())
        .map(|(_, v)| *v)
}

pub(super) fn u32_at(b: &[u8], at: usize) -> Option<u32> {
    b.get(at..at.checked_add(4)?)
        .map(|s| u32::from_le_bytes(s.try_into().unwrap()))
}

pub(super) fn u32_of(v: &[u8]) -> Option<u32> {
    (v.len() == 4).then(|| u32::from_le_bytes(v.try_into().unwrap()))
}

pub(super) fn u64_of(v: &[u8]) -> Option<u64> {
    (v.len() == 8).then(|| u64::from_le_bytes(v.try_into().unwrap()))
}

/// Robot-clock nanoseconds of a ROS 1 `time` field (sec, nsec).
pub(super) fn time_of(v: &[u8]) -> Option<i64> {
    (v.len() == 8).then(|| {
        let sec = u32::from_le_bytes(v[..4].try_into().unwrap()) as i64;
        let nsec = u32::from_le_bytes(v[4..].try_into().unwrap()) as i64;
        sec * 1_000_000_000 + nsec
    })
}

/// `name=value` fields of a header or connection block.
pub(super) fn fields(b: &[u8]) -> Option<Vec<(&[u8], &[u8])>> {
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

/// The record at `at` of an in-memory chunk and where the next one starts.
pub(super) fn record(b: &[u8], at: usize) -> Option<(Record<'_>, usize)> {
    let hlen = u32_at(b, at)? as usize;
    let hstart = at + 4;
    let header = b.get(hstart..hstart.checked_add(hlen)?)?;
    let dlen_at = hstart + hlen;
    let dlen = u32_at(b, dlen_at)? as usize;
    let dstart = dlen_at + 4;
    let data = b.get(dstart..dstart.checked_add(dlen)?)?;
    Some((
        Record {
            at: at as u64,
            fields: fields(header)?,
            data,
        },
        dstart + dlen,
    ))
}

/// Whether `b` (at file offset `at`) starts with a chunk record: a short header of
/// well-formed fields with `op=0x05`, a known compression and a size, and data that fits.
pub(super) fn looks_like_chunk(b: &[u8], at: u64, end: u64) -> bool {
    let Some(hlen) = u32_at(b, 0).filter(|&n| (8..4096).contains(&n)) else {
        return false;
    };
    let Some(header) = b.get(4..4 + hlen as usize) else {
        return false;
    };
    let Some(fl) = fields(header) else {
        return false;
    };
    let Some(dlen) = u32_at(b, 4 + hlen as usize) else {
        return false;
    };
    field(&fl, "op") == Some(&[OP_CHUNK])
        && matches!(field(&fl, "compression"), Some(b"none" | b"bz2" | b"lz4"))
        && field(&fl, "size").and_then(u32_of).is_some()
        && at + 8 + hlen as u64 + dlen as u64 <= end
}

pub(super) fn connection(r: &Record) -> Result<BagConnection, String> {
    let id = r
        .field("conn")
        .and_then(u32_of)
        .ok_or("connection record without a conn id")?;
    let block = fields(r.data).ok_or("connection header is malformed")?;
    let get = |name: &str| field(&block, name).map(|v| String::from_utf8_lossy(v).into_owned());
    let topic = get("topic")
        .or_else(|| {
            r.field("topic")
                .map(|v| String::from_utf8_lossy(v).into_owned())
        })
        .ok_or("connection without a topic")?;
    Ok(BagConnection {
        id,
        topic,
        msg_type: get("type").unwrap_or_default(),
        definition: get("message_definition").unwrap_or_default(),
    })
}

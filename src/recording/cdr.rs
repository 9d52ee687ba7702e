//! Little-endian CDR (XCDR1) serialisation, as ROS 2 writes it on the wire and in MCAP.
//!
//! A payload starts with the 4-byte encapsulation header `00 01 00 00` (CDR_LE); every
//! primitive is aligned to its own size, counted from the end of that header.

use std::fmt;

/// Why a CDR payload could not be decoded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CdrError {
    /// Byte offset (after the encapsulation header) where decoding stopped.
    pub offset: usize,
    /// What was expected there.
    pub what: String,
}

impl fmt::Display for CdrError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "CDR decode failed at byte {}: {}",
            self.offset, self.what
        )
    }
}

impl std::error::Error for CdrError {}

/// Builds one CDR little-endian payload.
#[derive(Debug, Default)]
pub struct CdrWriter {
    buf: Vec<u8>,
}

impl CdrWriter {
    pub fn new() -> Self {
        let mut buf = Vec::with_capacity(256);
        buf.extend_from_slice(&[0x00, 0x01, 0x00, 0x00]);
        Self { buf }
    }

    fn align(&mut self, n: usize) {
        let pos = self.buf.len() - 4;
        let pad = (n - pos % n) % n;
        self.buf.extend(std::iter::repeat_n(0u8, pad));
    }

    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }
    pub fn u16(&mut self, v: u16) {
        self.align(2);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u32(&mut self, v: u32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn i32(&mut self, v: i32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f32(&mut self, v: f32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        self.align(8);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn string(&mut self, s: &str) {
        self.u32(s.len() as u32 + 1);
        self.buf.extend_from_slice(s.as_bytes());
        self.buf.push(0);
    }
    /// A `uint8[]` sequence.
    pub fn bytes(&mut self, b: &[u8]) {
        self.u32(b.len() as u32);
        self.buf.extend_from_slice(b);
    }
    /// A `float32[]` sequence.
    pub fn f32_seq(&mut self, v: &[f32]) {
        self.u32(v.len() as u32);
        for &x in v {
            self.buf.extend_from_slice(&x.to_le_bytes());
        }
    }
    /// The length prefix of a sequence of structs.
    pub fn seq_len(&mut self, n: usize) {
        self.u32(n as u32);
    }
    pub fn finish(self) -> Vec<u8> {
        self.buf
    }
}

/// Reads one CDR payload; checks the encapsulation header.
pub struct CdrReader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> CdrReader<'a> {
    pub fn new(payload: &'a [u8]) -> Result<Self, CdrError> {
        if payload.len() < 4 {
            return Err(CdrError {
                offset: 0,
                what: format!(
                    "payload of {} bytes has no encapsulation header",
                    payload.len()
                ),
            });
        }
        if payload[1] != 0x01 {
            return Err(CdrError {
                offset: 0,
                what: format!(
                    "encapsulation {:02x}{:02x} is not CDR little-endian (0001)",
                    payload[0], payload[1]
                ),
            });
        }
        Ok(Self {
            data: &payload[4..],
            pos: 0,
        })
    }

    fn err(&self, what: impl Into<String>) -> CdrError {
        CdrError {
            offset: self.pos,
            what: what.into(),
        }
    }

    fn align(&mut self, n: usize) {
        self.pos += (n - self.pos % n) % n;
    }

    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], CdrError> {
        if self.pos + n > self.data.len() {
            return Err(self.err(format!(
                "{what}: needs {n} bytes, {} left",
                self.data.len().saturating_sub(self.pos)
            )));
        }
        let s = &self.data[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    pub fn u8(&mut self) -> Result<u8, CdrError> {
        Ok(self.take(1, "uint8")?[0])
    }
    pub fn u16(&mut self) -> Result<u16, CdrError> {
        self.align(2);
        Ok(u16::from_le_bytes(
            self.take(2, "uint16")?.try_into().unwrap(),
        ))
    }
    pub fn u32(&mut self) -> Result<u32, CdrError> {
        self.align(4);
        Ok(u32::from_le_bytes(
            self.take(4, "uint32")?.try_into().unwrap(),
        ))
    }
    pub fn i32(&mut self) -> Result<i32, CdrError> {
        self.align(4);
        Ok(i32::from_le_bytes(
            self.take(4, "int32")?.try_into().unwrap(),
        ))
    }
    pub fn f32(&mut self) -> Result<f32, CdrError> {
        self.align(4);
        Ok(f32::from_le_bytes(
            self.take(4, "float32")?.try_into().unwrap(),
        ))
    }
    pub fn f64(&mut self) -> Result<f64, CdrError> {
        self.align(8);
        Ok(f64::from_le_bytes(
            self.take(8, "float64")?.try_into().unwrap(),
        ))
    }
    pub fn string(&mut self) -> Result<String, CdrError> {
        let n = self.u32()? as usize;
        let raw = self.take(n, "string")?;
        let body = raw.strip_suffix(&[0]).unwrap_or(raw);
        String::from_utf8(body.to_vec()).map_err(|_| self.err("string is not UTF-8"))
    }
    pub fn bytes(&mut self) -> Result<Vec<u8>, CdrError> {
        let n = self.u32()? as usize;
        Ok(self.take(n, "uint8[]")?.to_vec())
    }
    pub fn f32_seq(&mut self) -> Result<Vec<f32>, CdrError> {
        let n = self.u32()? as usize;
        let raw = self.take(
            n.checked_mul(4)
                .ok_or_else(|| self.err("length overflow"))?,
            "float32[]",
        )?;
        Ok(raw
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
            .collect())
    }
    pub fn seq_len(&mut self, max: usize) -> Result<usize, CdrError> {
        let n = self.u32()? as usize;
        if n > max {
            return Err(self.err(format!("sequence length {n} exceeds {max}")));
        }
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alignment_counts_from_after_header() {
        let mut w = CdrWriter::new();
        w.u8(7);
        w.f64(1.5);
        w.string("ab");
        let b = w.finish();
        // header 4 + u8 1 + pad 7 + f64 8 + len 4 + "ab\0" 3
        assert_eq!(b.len(), 4 + 1 + 7 + 8 + 4 + 3);
        let mut r = CdrReader::new(&b).unwrap();
        assert_eq!(r.u8().unwrap(), 7);
        assert_eq!(r.f64().unwrap(), 1.5);
        assert_eq!(r.string().unwrap(), "ab");
        assert!(r.u32().is_err());
    }
}

//! Serialized FMU states: versioned, pointer-free little-endian bytes with a
//! GUID check, so that a state saved by one process restores in another.
//!
//! Layout: magic `QFMUSTAT`, format version (u32), GUID (string), then the
//! export layer's fields (machine state, time, stop time) and the model's own
//! payload. Every value is written explicitly; f64 as its IEEE bits, so a
//! restore is bit-exact.

/// Magic bytes at the start of every serialized state.
pub const MAGIC: &[u8; 8] = b"QFMUSTAT";
/// Bump when the layout changes; older states are refused with a message.
pub const FORMAT_VERSION: u32 = 1;

/// Appends values to a byte buffer.
#[derive(Default)]
pub struct StateWriter {
    bytes: Vec<u8>,
}

impl StateWriter {
    /// An empty writer.
    pub fn new() -> Self {
        Self::default()
    }
    /// The bytes written so far.
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }
    /// Raw bytes (no length prefix).
    pub fn raw(&mut self, b: &[u8]) {
        self.bytes.extend_from_slice(b);
    }
    /// A u8.
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }
    /// A u32, little endian.
    pub fn u32(&mut self, v: u32) {
        self.raw(&v.to_le_bytes());
    }
    /// An i32, little endian.
    pub fn i32(&mut self, v: i32) {
        self.raw(&v.to_le_bytes());
    }
    /// An f64 by its bits.
    pub fn f64(&mut self, v: f64) {
        self.raw(&v.to_bits().to_le_bytes());
    }
    /// A slice of f64, length-prefixed.
    pub fn f64s(&mut self, v: &[f64]) {
        self.u32(v.len() as u32);
        for x in v {
            self.f64(*x);
        }
    }
    /// A bool as one byte.
    pub fn bool(&mut self, v: bool) {
        self.u8(v as u8);
    }
    /// A UTF-8 string, length-prefixed.
    pub fn str(&mut self, s: &str) {
        self.u32(s.len() as u32);
        self.raw(s.as_bytes());
    }
}

/// Reads values back, failing with a message at the first inconsistency.
pub struct StateReader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    /// Read from `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        StateReader { bytes, pos: 0 }
    }
    /// Raw bytes.
    pub fn raw(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| {
                format!(
                    "truncated FMU state: needed {n} bytes at offset {} of {}",
                    self.pos,
                    self.bytes.len()
                )
            })?;
        let out = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(out)
    }
    /// A u8.
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.raw(1)?[0])
    }
    /// A u32.
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.raw(4)?.try_into().expect("4 bytes")))
    }
    /// An i32.
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.raw(4)?.try_into().expect("4 bytes")))
    }
    /// An f64.
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(u64::from_le_bytes(
            self.raw(8)?.try_into().expect("8 bytes"),
        )))
    }
    /// A length-prefixed slice of f64 of exactly `expected` elements.
    pub fn f64s_into(&mut self, out: &mut [f64]) -> Result<(), String> {
        let n = self.u32()? as usize;
        if n != out.len() {
            return Err(format!("FMU state holds {n} values where {} are expected", out.len()));
        }
        for x in out.iter_mut() {
            *x = self.f64()?;
        }
        Ok(())
    }
    /// A bool.
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!(
                "corrupt FMU state: boolean byte {b} at offset {}",
                self.pos - 1
            )),
        }
    }
    /// A string.
    pub fn string(&mut self) -> Result<String, String> {
        let n = self.u32()? as usize;
        let b = self.raw(n)?;
        String::from_utf8(b.to_vec()).map_err(|_| "corrupt FMU state: string is not UTF-8".to_owned())
    }
    /// Fail unless every byte was consumed.
    pub fn finish(&self) -> Result<(), String> {
        if self.pos == self.bytes.len() {
            Ok(())
        } else {
            Err(format!("FMU state has {} trailing bytes", self.bytes.len() - self.pos))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_round_trip_bit_exactly() {
        let mut w = StateWriter::new();
        w.f64(-0.0);
        w.f64(f64::MIN_POSITIVE / 3.0);
        w.i32(-7);
        w.bool(true);
        w.str("ünï");
        w.f64s(&[1.0, 2.5]);
        let bytes = w.into_bytes();
        let mut r = StateReader::new(&bytes);
        assert_eq!(r.f64().unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(r.f64().unwrap().to_bits(), (f64::MIN_POSITIVE / 3.0).to_bits());
        assert_eq!(r.i32().unwrap(), -7);
        assert!(r.bool().unwrap());
        assert_eq!(r.string().unwrap(), "ünï");
        let mut v = [0.0; 2];
        r.f64s_into(&mut v).unwrap();
        assert_eq!(v, [1.0, 2.5]);
        r.finish().unwrap();
    }

    #[test]
    fn truncation_and_garbage_are_reported() {
        let mut r = StateReader::new(&[1, 2]);
        assert!(r.u32().unwrap_err().contains("truncated"));
        let mut r = StateReader::new(&[7]);
        assert!(r.bool().unwrap_err().contains("boolean"));
        let mut w = StateWriter::new();
        w.f64s(&[1.0]);
        let b = w.into_bytes();
        let mut r = StateReader::new(&b);
        assert!(r.f64s_into(&mut [0.0; 2]).unwrap_err().contains("expected"));
    }
}

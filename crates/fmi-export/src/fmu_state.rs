//! Serialized FMU states: versioned, pointer-free, checksummed bytes, so that
//! a state saved by one process restores in another and a damaged or foreign
//! buffer is refused with a message, never restored.
//!
//! Layout (all integers little endian):
//!
//! | bytes | what |
//! |---|---|
//! | 8 | magic `QFMUSTAT` |
//! | 4 | format version ([`FORMAT_VERSION`]) |
//! | 4 | n, the length of the payload |
//! | 4 | CRC-32 (IEEE) of the payload |
//! | n | the [`Envelope`] encoded by postcard (serde's compact binary format) |
//!
//! The envelope carries the FMU's GUID (an instance refuses a state of
//! another FMU), the export layer's fields (machine state, time, stop time)
//! and the model's own state, whatever its serde derive writes: a new field of
//! a model is saved and restored without a line of code here. Floats are
//! written by their IEEE bits, so a restore is bit-exact. The checksum comes
//! first on reading: any changed byte of the payload (a bit flip, an 8-byte
//! word overwritten with a NaN) is refused before anything is decoded, and
//! decoding never allocates more than the buffer holds.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

/// Magic bytes at the start of every serialized state.
const MAGIC: &[u8; 8] = b"QFMUSTAT";
/// Bump when the layout or a model's state changes incompatibly; other
/// versions are refused with a message naming both.
pub const FORMAT_VERSION: u32 = 3;

const HEADER: usize = 8 + 4 + 4 + 4;

/// Everything a serialized FMU state holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Envelope<S> {
    /// The GUID of the FMU that wrote it.
    pub guid: String,
    /// The instance's machine state, as a tag.
    pub machine_state: u8,
    /// Current time \[s\].
    pub time: f64,
    /// Stop time of fmi2SetupExperiment \[s\], if one was given.
    pub stop_time: Option<f64>,
    /// Time of the last successful step \[s\].
    pub last_successful_time: f64,
    /// Were start values changed since the outputs were last computed?
    pub initial_state_stale: bool,
    /// The model's state.
    pub model: S,
}

/// The bytes of `envelope`.
pub fn encode<S: Serialize>(envelope: &Envelope<S>) -> Result<Vec<u8>, String> {
    let payload = postcard::to_stdvec(envelope).map_err(|e| format!("the FMU state cannot be encoded: {e}"))?;
    let mut bytes = Vec::with_capacity(HEADER + payload.len());
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    let n = u32::try_from(payload.len()).map_err(|_| "the FMU state is larger than 4 GiB".to_owned())?;
    bytes.extend_from_slice(&n.to_le_bytes());
    bytes.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
    bytes.extend_from_slice(&payload);
    Ok(bytes)
}

/// The envelope in `bytes`, or why they are not a state of this format.
pub fn decode<S: DeserializeOwned>(bytes: &[u8]) -> Result<Envelope<S>, String> {
    if bytes.len() < HEADER {
        return Err(format!(
            "truncated FMU state: {} bytes, the header alone has {HEADER}",
            bytes.len()
        ));
    }
    if &bytes[..8] != MAGIC {
        return Err("the bytes are not a serialized FMU state of this FMU family (wrong magic)".into());
    }
    let word = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().expect("4 bytes"));
    let version = word(8);
    if version != FORMAT_VERSION {
        return Err(format!(
            "FMU state format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let payload = &bytes[HEADER..];
    let n = word(12) as usize;
    if payload.len() != n {
        return Err(format!(
            "{} FMU state: the header announces {n} payload bytes, the buffer holds {}",
            if payload.len() < n { "truncated" } else { "corrupt" },
            payload.len()
        ));
    }
    let (stored, computed) = (word(16), crc32fast::hash(payload));
    if stored != computed {
        return Err(format!(
            "corrupt FMU state: checksum {computed:08x} of the {} payload bytes does not match the stored {stored:08x}",
            payload.len()
        ));
    }
    let (envelope, rest) = postcard::take_from_bytes(payload).map_err(|e| format!("corrupt FMU state: {e}"))?;
    if !rest.is_empty() {
        return Err(format!("corrupt FMU state: {} trailing bytes", rest.len()));
    }
    Ok(envelope)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    struct Model {
        x: [f64; 3],
        name: String,
        on: bool,
        code: i32,
    }

    fn sample() -> Envelope<Model> {
        Envelope {
            guid: "{guid}".into(),
            machine_state: 3,
            time: 1.25,
            stop_time: None,
            last_successful_time: 1.25,
            initial_state_stale: false,
            model: Model {
                x: [-0.0, f64::MIN_POSITIVE / 3.0, f64::NAN],
                name: "ünï".into(),
                on: true,
                code: -7,
            },
        }
    }

    #[test]
    fn values_round_trip_bit_exactly() {
        let bytes = encode(&sample()).unwrap();
        let back: Envelope<Model> = decode(&bytes).unwrap();
        let bits = |m: &Model| m.x.map(f64::to_bits);
        assert_eq!(bits(&back.model), bits(&sample().model));
        assert_eq!(
            (back.model.name.as_str(), back.model.on, back.model.code),
            ("ünï", true, -7)
        );
        assert_eq!(back.guid, "{guid}");
        // the same state, the same bytes
        assert_eq!(encode(&back).unwrap(), bytes);
    }

    /// Every single-byte change and every 8-byte word overwritten with a NaN
    /// is refused: the CRC-32 detects every error burst of up to 32 bits, and
    /// longer ones but for 2⁻³² of them (none here: every case is checked).
    #[test]
    fn any_damaged_byte_or_word_is_refused() {
        let bytes = encode(&sample()).unwrap();
        for i in 0..bytes.len() {
            for flip in [0x01u8, 0x80, 0xff] {
                let mut b = bytes.clone();
                b[i] ^= flip;
                assert!(decode::<Model>(&b).is_err(), "byte {i} ^ {flip:#x} accepted");
            }
        }
        for i in HEADER..bytes.len().saturating_sub(8) {
            let mut b = bytes.clone();
            b[i..i + 8].copy_from_slice(&f64::NAN.to_bits().to_le_bytes());
            if b != bytes {
                let e = decode::<Model>(&b).unwrap_err();
                assert!(e.contains("checksum"), "{e}");
            }
        }
    }

    #[test]
    fn truncation_version_and_magic_are_named() {
        let bytes = encode(&sample()).unwrap();
        assert!(decode::<Model>(&bytes[..5]).unwrap_err().contains("truncated"));
        let e = decode::<Model>(&bytes[..bytes.len() - 1]).unwrap_err();
        assert!(e.contains("truncated") && e.contains("announces"), "{e}");
        let mut b = bytes.clone();
        b[8] = 1;
        assert!(decode::<Model>(&b).unwrap_err().contains("version 1"));
        let mut b = bytes.clone();
        b[0] = b'X';
        assert!(decode::<Model>(&b).unwrap_err().contains("magic"));
        // a valid checksum over a payload of the wrong shape
        let mut b = bytes[..HEADER].to_vec();
        let junk = [0xffu8; 3];
        b[12..16].copy_from_slice(&3u32.to_le_bytes());
        b[16..20].copy_from_slice(&crc32fast::hash(&junk).to_le_bytes());
        b.extend_from_slice(&junk);
        assert!(decode::<Model>(&b).unwrap_err().contains("corrupt"));
    }
}

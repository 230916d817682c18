//! The binary form of a load map (docs/ARCHITECTURE.md §3.5): the same
//! numbers as the JSON form, laid out so that reading is a bounds check,
//! a checksum and a copy instead of parsing 4 MB of decimal text.
//!
//! **Layout** (all integers and floats little-endian; the JSON form stays
//! the documented, human-readable source and this file is derived from it):
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 8 | magic [`MAGIC`] = `QFMULMAP` (ASCII) |
//! | 8 | 4 | u32 format version [`VERSION`] |
//! | 12 | 4 | u32 n_omega |
//! | 16 | 4 | u32 n_inplane |
//! | 20 | 4 | u32 n_axial |
//! | 24 | 8 | u64 meta_len, bytes of the metadata below |
//! | 32 | 8 | f64 reference density ρ_ref [kg/m³] |
//! | 40 | 8·(n_omega + n_inplane + n_axial) | f64 axes `omega` [rad/s], `v_inplane`, `v_axial` [m/s] |
//! | … | meta_len | metadata: UTF-8 JSON of the JSON form with `axes` and `loads` emptied (format, generator, propeller, airfoils, calibration, stations, layout) |
//! | … | 6 · 8·n | f64 tables `thrust`, `h_force`, `side_force` \[N\], `torque`, `roll_moment`, `pitch_moment` [N·m], each n = n_omega·n_inplane·n_axial values in the JSON form's flattening order |
//! | end − 4 | 4 | u32 CRC-32 (IEEE 802.3, as zlib's `crc32`) of every byte before it |
//!
//! A file is refused, with a message naming it and the fault, when it is
//! shorter than its header, has another magic or version, is not exactly
//! as long as its header's sizes say (truncated or with trailing bytes),
//! or fails the checksum; its contents then get the same validation as a
//! JSON map ([`crate::loadmap::LoadMap::from_file`]). Floats are copied as
//! their bit patterns, so a binary map holds the very same values as the
//! JSON map it was made from.

use crate::loadmap::{Axes, LoadArrays, LoadMapFile};

/// The first 8 bytes of a binary load map.
pub const MAGIC: [u8; 8] = *b"QFMULMAP";
/// The binary format version this code reads and writes.
pub const VERSION: u32 = 1;
/// Bytes before the axes.
const HEADER: usize = 40;
/// Bytes of the trailing checksum.
const CHECKSUM: usize = 4;

/// Does `bytes` start like a binary load map (its magic, or a non-empty
/// beginning of it: a file cut inside the magic is a truncated binary map)?
pub fn is_binary(bytes: &[u8]) -> bool {
    !bytes.is_empty() && MAGIC.starts_with(&bytes[..bytes.len().min(MAGIC.len())])
}

/// Encode a map file (not validated here: encode what a reader would
/// refuse and the reader refuses it). Fails only when the metadata does
/// not serialize or a count does not fit the header.
pub fn encode(file: &LoadMapFile) -> Result<Vec<u8>, String> {
    let meta = LoadMapFile {
        format: file.format.clone(),
        format_version: file.format_version,
        generator: file.generator.clone(),
        propeller: file.propeller.clone(),
        airfoils: file.airfoils.clone(),
        calibration: file.calibration.clone(),
        radial_stations: file.radial_stations,
        azimuth_stations: file.azimuth_stations,
        reference_density: file.reference_density,
        axes: Axes {
            omega: vec![],
            v_inplane: vec![],
            v_axial: vec![],
        },
        layout: file.layout.clone(),
        loads: LoadArrays {
            thrust: vec![],
            h_force: vec![],
            side_force: vec![],
            torque: vec![],
            roll_moment: vec![],
            pitch_moment: vec![],
        },
    };
    let meta = serde_json::to_vec(&meta).map_err(|e| format!("load-map metadata: {e}"))?;
    let a = &file.axes;
    let count = |name: &str, n: usize| u32::try_from(n).map_err(|_| format!("axis {name}: {n} nodes do not fit"));
    let l = &file.loads;
    let tables = [
        &l.thrust,
        &l.h_force,
        &l.side_force,
        &l.torque,
        &l.roll_moment,
        &l.pitch_moment,
    ];
    let floats = a.omega.len() + a.v_inplane.len() + a.v_axial.len() + tables.iter().map(|t| t.len()).sum::<usize>();
    let mut out = Vec::with_capacity(HEADER + meta.len() + 8 * floats + CHECKSUM);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&count("omega", a.omega.len())?.to_le_bytes());
    out.extend_from_slice(&count("v_inplane", a.v_inplane.len())?.to_le_bytes());
    out.extend_from_slice(&count("v_axial", a.v_axial.len())?.to_le_bytes());
    out.extend_from_slice(&(meta.len() as u64).to_le_bytes());
    out.extend_from_slice(&file.reference_density.to_le_bytes());
    for axis in [&a.omega, &a.v_inplane, &a.v_axial] {
        axis.iter().for_each(|x| out.extend_from_slice(&x.to_le_bytes()));
    }
    out.extend_from_slice(&meta);
    for t in tables {
        t.iter().for_each(|x| out.extend_from_slice(&x.to_le_bytes()));
    }
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    Ok(out)
}

/// The length of the whole file that a header declares \[bytes\] (`None`
/// when `header` is shorter than [`HEADER`]): computed in u128, so no count
/// wraps.
fn declared_len(header: &[u8]) -> Option<u128> {
    if header.len() < HEADER {
        return None;
    }
    let (no, ni, na) = (
        u32_at(header, 12) as u128,
        u32_at(header, 16) as u128,
        u32_at(header, 20) as u128,
    );
    let meta_len = u64::from_le_bytes(header[24..32].try_into().expect("8 bytes")) as u128;
    Some(HEADER as u128 + 8 * (no + ni + na) + meta_len + 48 * no * ni * na + CHECKSUM as u128)
}

/// Read the rest of a binary map whose first bytes `head` (its magic) were
/// read from `source`, holding no more than the header declares, and
/// decode it ([`decode`]). A header that declares more than `max_bytes`
/// is refused before the body is read; a file longer than its header says
/// is refused after one byte more.
pub(crate) fn read_rest(
    head: &[u8],
    source: &mut dyn std::io::Read,
    max_bytes: u64,
    name: &str,
    io_fault: &dyn Fn(&std::io::Error) -> String,
) -> Result<LoadMapFile, String> {
    let fail = |m: String| Err(format!("load map {name}: {m}"));
    let mut bytes = head.to_vec();
    let fill = |bytes: &mut Vec<u8>, upto: usize, source: &mut dyn std::io::Read| -> Result<(), String> {
        let need = upto.saturating_sub(bytes.len()) as u64;
        std::io::Read::take(source, need)
            .read_to_end(bytes)
            .map(|_| ())
            .map_err(|e| io_fault(&e))
    };
    use std::io::Read;
    fill(&mut bytes, HEADER, source)?;
    let Some(declared) = declared_len(&bytes) else {
        return decode(&bytes, name);
    };
    if declared > max_bytes as u128 {
        return fail(format!(
            "its header declares {declared} bytes, more than the {max_bytes} a load-map file may have: refused before reading its body"
        ));
    }
    let declared = declared as usize;
    bytes
        .try_reserve_exact(declared - bytes.len())
        .map_err(|_| format!("load map {name}: out of memory for its {declared} bytes"))?;
    fill(&mut bytes, declared, source)?;
    if bytes.len() < declared {
        // truncated: decode says so, with the figures
        return decode(&bytes, name);
    }
    let mut one = [0u8; 1];
    let more = loop {
        match source.read(&mut one) {
            Ok(n) => break n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(io_fault(&e)),
        }
    };
    if more > 0 {
        return fail(format!(
            "over-long binary load map: more than the {declared} bytes its header declares"
        ));
    }
    decode(&bytes, name)
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(b[at..at + 4].try_into().expect("4 bytes"))
}

fn floats(b: &[u8]) -> Vec<f64> {
    b.chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect()
}

/// Decode a binary map (not yet validated: [`crate::loadmap::LoadMap::from_file`]
/// does that, as for JSON). `source` names it in messages.
pub fn decode(bytes: &[u8], source: &str) -> Result<LoadMapFile, String> {
    let fail = |m: String| Err(format!("load map {source}: {m}"));
    if !is_binary(bytes) {
        return fail(format!(
            "not a binary load map: its first 8 bytes are not the magic {:?}",
            String::from_utf8_lossy(&MAGIC)
        ));
    }
    if bytes.len() < HEADER + CHECKSUM {
        return fail(format!(
            "truncated binary load map: {} bytes, its header alone needs {}",
            bytes.len(),
            HEADER + CHECKSUM
        ));
    }
    let version = u32_at(bytes, 8);
    if version != VERSION {
        return fail(format!(
            "binary format version {version} is not supported (this FMU reads binary version {VERSION})"
        ));
    }
    let (no, ni, na) = (
        u32_at(bytes, 12) as u64,
        u32_at(bytes, 16) as u64,
        u32_at(bytes, 20) as u64,
    );
    let meta_len = u64::from_le_bytes(bytes[24..32].try_into().expect("8 bytes"));
    let reference_density = f64::from_le_bytes(bytes[32..40].try_into().expect("8 bytes"));
    // The sizes come from the file: computed in u128, so no count wraps.
    let n = no as u128 * ni as u128 * na as u128;
    let expected = declared_len(bytes).expect("the header is there");
    if expected != bytes.len() as u128 {
        return fail(format!(
            "{} binary load map: {} bytes, its header ({no} × {ni} × {na} nodes, {meta_len} bytes of metadata) needs {expected}",
            if (bytes.len() as u128) < expected { "truncated" } else { "over-long" },
            bytes.len()
        ));
    }
    // Every size now fits in the file, hence in usize.
    let (body, stored) = bytes.split_at(bytes.len() - CHECKSUM);
    let stored = u32::from_le_bytes(stored.try_into().expect("4 bytes"));
    let computed = crc32fast::hash(body);
    if stored != computed {
        return fail(format!(
            "checksum mismatch (CRC-32 stored {stored:08x}, computed {computed:08x}): the file is corrupt"
        ));
    }
    let (no, ni, na, n) = (no as usize, ni as usize, na as usize, n as usize);
    let mut at = HEADER;
    let mut take = |len: usize| {
        let s = &body[at..at + len];
        at += len;
        s
    };
    let omega = floats(take(8 * no));
    let v_inplane = floats(take(8 * ni));
    let v_axial = floats(take(8 * na));
    let meta = take(meta_len as usize);
    let mut file: LoadMapFile = match serde_json::from_slice(meta) {
        Ok(f) => f,
        Err(e) => return fail(format!("metadata is not valid: {}", crate::loadmap::json_fault(&e))),
    };
    file.reference_density = reference_density;
    file.axes = Axes {
        omega,
        v_inplane,
        v_axial,
    };
    file.loads = LoadArrays {
        thrust: floats(take(8 * n)),
        h_force: floats(take(8 * n)),
        side_force: floats(take(8 * n)),
        torque: floats(take(8 * n)),
        roll_moment: floats(take(8 * n)),
        pitch_moment: floats(take(8 * n)),
    };
    Ok(file)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_inputs_are_refused_without_panicking() {
        for len in 0..HEADER + CHECKSUM {
            let mut b = MAGIC.to_vec();
            b.resize(len, 0);
            let e = decode(&b, "short.bin").unwrap_err();
            assert!(e.contains("short.bin"), "{e}");
            assert!(e.contains("truncated") || e.contains("are not the magic"), "{len}: {e}");
        }
    }
}

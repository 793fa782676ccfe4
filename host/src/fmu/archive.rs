//! The FMU archive: a ZIP file (PKWARE APPNOTE 6.3, the subset every unzip reads: deflate,
//! no ZIP64, one disk). Written here in a few lines rather than through a ZIP crate: the
//! format's write side is three fixed headers, and flate2 and crc32fast are already in the
//! build (through png). Timestamps are fixed (1980-01-01 00:00), so the same inputs give the
//! same bytes.

use std::io::Write;

/// One file of the archive.
#[derive(Debug, Clone)]
pub struct Entry {
    /// Path inside the archive, `/`-separated.
    pub name: String,
    /// Contents.
    pub bytes: Vec<u8>,
    /// Whether to mark it executable (the shared library).
    pub executable: bool,
}

/// DOS date of 1980-01-01 (year 0 since 1980, month 1, day 1).
const DOS_DATE: u16 = (1 << 5) | 1;

/// Deflate (8).
const METHOD_DEFLATE: u16 = 8;

/// "Version needed to extract" 2.0: deflate.
const VERSION: u16 = 20;

/// "Version made by": Unix (3) in the high byte, so the external attributes carry the mode.
const MADE_BY_UNIX: u16 = (3 << 8) | VERSION;

/// The ZIP bytes of `entries`.
///
/// # Errors
///
/// An entry or the archive larger than 4 GiB (no ZIP64 here), or a deflate failure.
pub fn zip(entries: &[Entry]) -> std::io::Result<Vec<u8>> {
    let too_big = || std::io::Error::other("an FMU larger than 4 GiB needs ZIP64");
    let u32_of = |n: usize| u32::try_from(n).map_err(|_| too_big());
    let mut out = Vec::new();
    let mut central = Vec::new();
    for e in entries {
        let mut enc = flate2::write::DeflateEncoder::new(Vec::new(), flate2::Compression::fast());
        enc.write_all(&e.bytes)?;
        let data = enc.finish()?;
        let crc = crc32fast::hash(&e.bytes);
        let offset = u32_of(out.len())?;
        let name = e.name.as_bytes();
        let name_len = u16::try_from(name.len()).map_err(|_| std::io::Error::other("name"))?;
        let (csize, usize_) = (u32_of(data.len())?, u32_of(e.bytes.len())?);
        // Local file header.
        out.extend_from_slice(&0x0403_4b50_u32.to_le_bytes());
        for v in [VERSION, 0, METHOD_DEFLATE, 0, DOS_DATE] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        for v in [crc, csize, usize_] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&name_len.to_le_bytes());
        out.extend_from_slice(&0_u16.to_le_bytes());
        out.extend_from_slice(name);
        out.extend_from_slice(&data);
        // Central directory record.
        let mode: u32 = if e.executable { 0o100_755 } else { 0o100_644 };
        central.extend_from_slice(&0x0201_4b50_u32.to_le_bytes());
        for v in [MADE_BY_UNIX, VERSION, 0, METHOD_DEFLATE, 0, DOS_DATE] {
            central.extend_from_slice(&v.to_le_bytes());
        }
        for v in [crc, csize, usize_] {
            central.extend_from_slice(&v.to_le_bytes());
        }
        for v in [name_len, 0, 0, 0, 0] {
            central.extend_from_slice(&v.to_le_bytes());
        }
        central.extend_from_slice(&(mode << 16).to_le_bytes());
        central.extend_from_slice(&offset.to_le_bytes());
        central.extend_from_slice(name);
    }
    let count = u16::try_from(entries.len()).map_err(|_| too_big())?;
    let (cd_offset, cd_size) = (u32_of(out.len())?, u32_of(central.len())?);
    out.extend_from_slice(&central);
    // End of central directory.
    out.extend_from_slice(&0x0605_4b50_u32.to_le_bytes());
    for v in [0, 0, count, count] {
        out.extend_from_slice(&u16::to_le_bytes(v));
    }
    out.extend_from_slice(&cd_size.to_le_bytes());
    out.extend_from_slice(&cd_offset.to_le_bytes());
    out.extend_from_slice(&0_u16.to_le_bytes());
    u32_of(out.len())?;
    Ok(out)
}

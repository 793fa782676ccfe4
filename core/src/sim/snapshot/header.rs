//! The snapshot header: magic, format version, configuration hash, payload length and CRC,
//! little-endian (layout in the [module docs](super)).

use super::crc32::Crc32;
use super::error::SnapshotError;

/// The first four bytes of every snapshot.
pub const MAGIC: [u8; 4] = *b"RSNP";

/// The format version this build writes and reads. Bump it when the payload's layout
/// changes (a field added to `State`, say); an old snapshot is then refused by version
/// instead of failing to decode.
pub const FORMAT_VERSION: u16 = 1;

/// Bytes before the payload.
pub const HEADER_LEN: usize = 22;

/// Where the CRC sits in the header; it covers the bytes before it and the payload.
pub const CRC_OFFSET: usize = 18;

/// A parsed header.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Header {
    /// Format version ([`FORMAT_VERSION`] for every snapshot this build accepts).
    pub version: u16,
    /// The configuration hash of the simulation that wrote it.
    pub config_hash: u64,
    /// Payload bytes after the header.
    pub payload_len: usize,
    /// CRC-32 of the header's first [`CRC_OFFSET`] bytes and the payload.
    pub crc: u32,
}

impl Header {
    /// Reads the header of `bytes` and checks magic, version, length and CRC. It does not
    /// check the configuration, which needs the simulation.
    ///
    /// # Errors
    ///
    /// [`SnapshotError::Length`] for fewer bytes than a header or than header plus payload
    /// (or more), [`SnapshotError::NotASnapshot`], [`SnapshotError::Version`],
    /// [`SnapshotError::Crc`], in that order.
    pub fn read(bytes: &[u8]) -> Result<Self, SnapshotError> {
        let head: &[u8; HEADER_LEN] = bytes
            .get(..HEADER_LEN)
            .and_then(|h| h.try_into().ok())
            .ok_or(SnapshotError::Length {
                len: bytes.len(),
                expected: HEADER_LEN,
            })?;
        if head[..4] != MAGIC {
            return Err(SnapshotError::NotASnapshot);
        }
        let version = u16::from_le_bytes([head[4], head[5]]);
        if version != FORMAT_VERSION {
            return Err(SnapshotError::Version {
                found: version,
                supported: FORMAT_VERSION,
            });
        }
        let mut hash = [0; 8];
        hash.copy_from_slice(&head[6..14]);
        let payload_len = u32::from_le_bytes([head[14], head[15], head[16], head[17]]) as usize;
        let crc = u32::from_le_bytes([head[18], head[19], head[20], head[21]]);
        let expected = HEADER_LEN.saturating_add(payload_len);
        if bytes.len() != expected {
            return Err(SnapshotError::Length {
                len: bytes.len(),
                expected,
            });
        }
        let computed = checksum(head, &bytes[HEADER_LEN..]);
        if computed != crc {
            return Err(SnapshotError::Crc {
                stored: crc,
                computed,
            });
        }
        Ok(Self {
            version,
            config_hash: u64::from_le_bytes(hash),
            payload_len,
            crc,
        })
    }

    /// Writes a version-[`FORMAT_VERSION`] header for `payload` (already in place after
    /// it) into `head`, CRC included.
    pub(super) fn write(head: &mut [u8; HEADER_LEN], config_hash: u64, payload: &[u8]) {
        head[..4].copy_from_slice(&MAGIC);
        head[4..6].copy_from_slice(&FORMAT_VERSION.to_le_bytes());
        head[6..14].copy_from_slice(&config_hash.to_le_bytes());
        // NOTE: the payload of the largest size the host builds (256 modes) is about 60 KiB;
        // saturating keeps an impossible 4 GiB payload from wrapping into a valid length.
        let len = u32::try_from(payload.len()).unwrap_or(u32::MAX);
        head[14..18].copy_from_slice(&len.to_le_bytes());
        let crc = checksum(head, payload);
        head[CRC_OFFSET..].copy_from_slice(&crc.to_le_bytes());
    }
}

/// The CRC of the header's bytes before the CRC field and of the payload.
pub fn checksum(head: &[u8; HEADER_LEN], payload: &[u8]) -> u32 {
    let mut c = Crc32::new();
    c.update(&head[..CRC_OFFSET]);
    c.update(payload);
    c.finish()
}

//! CRC-32 as in IEEE 802.3, zlib and PNG: reflected polynomial 0xEDB88320, initial value
//! and final XOR 0xFFFFFFFF. Check value: `"123456789"` → 0xCBF43926 (the catalogue of
//! parametrised CRC algorithms, "CRC-32/ISO-HDLC").
//!
//! Written here rather than pulled in: 30 lines, `const`-built table (1 KiB of flash), and
//! no dependency whose features could drag in `std`.

/// One byte's CRC per value, built at compile time.
const TABLE: [u32; 256] = table();

const fn table() -> [u32; 256] {
    let mut t = [0u32; 256];
    let mut i = 0;
    while i < 256 {
        let mut c = i as u32;
        let mut k = 0;
        while k < 8 {
            c = if c & 1 == 1 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
            k += 1;
        }
        t[i] = c;
        i += 1;
    }
    t
}

/// An incremental CRC-32 (IEEE). Feed bytes with [`Crc32::update`], read with
/// [`Crc32::finish`].
///
/// ```
/// use railslip_core::sim::snapshot::Crc32;
/// let mut c = Crc32::new();
/// c.update(b"1234");
/// c.update(b"56789");
/// assert_eq!(c.finish(), 0xCBF4_3926);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Crc32 {
    state: u32,
}

impl Default for Crc32 {
    fn default() -> Self {
        Self::new()
    }
}

impl Crc32 {
    /// A CRC over no bytes yet.
    pub const fn new() -> Self {
        Self { state: 0xFFFF_FFFF }
    }

    /// Feeds `bytes`.
    pub fn update(&mut self, bytes: &[u8]) {
        for &b in bytes {
            let i = (self.state ^ u32::from(b)) & 0xFF;
            self.state = TABLE[i as usize] ^ (self.state >> 8);
        }
    }

    /// The CRC of everything fed so far.
    pub const fn finish(&self) -> u32 {
        self.state ^ 0xFFFF_FFFF
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn crc(bytes: &[u8]) -> u32 {
        let mut c = Crc32::new();
        c.update(bytes);
        c.finish()
    }

    /// The catalogue's check value, the empty input, and zlib's value for a pangram.
    #[test]
    fn reference_values() {
        assert_eq!(crc(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc(b""), 0);
        assert_eq!(
            crc(b"The quick brown fox jumps over the lazy dog"),
            0x414F_A339
        );
    }

    #[test]
    fn every_single_bit_flip_changes_it() {
        let data = *b"railslip snapshot payload";
        let reference = crc(&data);
        for byte in 0..data.len() {
            for bit in 0..8 {
                let mut d = data;
                d[byte] ^= 1 << bit;
                assert_ne!(crc(&d), reference, "byte {byte} bit {bit}");
            }
        }
    }
}

//! One signal of a message: where its bits sit, how raw integers map to physical values,
//! and the range it saturates to. This is the only place where CAN scaling happens.
//!
//! A signal is little-endian (Intel, DBC `@1`): bit `start_bit` of the 64-bit
//! little-endian payload is its least significant bit. Raw values are unsigned, or two's
//! complement when `signed`. physical = raw · factor + offset; a physical value is encoded
//! as raw = round((value − offset) / factor) (half away from zero, `libm::round`), then
//! clamped to the raw equivalents of `[min, max]`. A clamp is reported, so the caller can
//! set the message's `clipped` flag; values never wrap.

/// A fixed-point signal of a railslip message.
///
/// # Invariants
///
/// `size` is 1–32, `start_bit + size ≤ 64`, `factor > 0`, and `min`/`max` are exact
/// multiples of `factor` from `offset` whose raw values fit in `size` bits (checked by the
/// unit tests of every message table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Signal {
    /// Name, as in the DBC (lower case, unit suffix where it has one).
    pub name: &'static str,
    /// Position of the least significant bit in the little-endian payload.
    pub start_bit: u8,
    /// Width in bits.
    pub size: u8,
    /// Two's-complement raw value (DBC `-`), else unsigned (`+`).
    pub signed: bool,
    /// Physical units per raw count.
    pub factor: f64,
    /// Physical value of raw 0.
    pub offset: f64,
    /// Smallest physical value sent; smaller values saturate here.
    pub min: f64,
    /// Largest physical value sent; larger values saturate here.
    pub max: f64,
    /// Unit (DBC unit string, empty when dimensionless).
    pub unit: &'static str,
    /// Named raw values (the DBC `VAL_` table), empty for plain numbers.
    pub values: &'static [(i64, &'static str)],
    /// What the signal means, for the DBC `CM_` comment.
    pub comment: &'static str,
}

impl Signal {
    /// An unsigned integer signal counting in ones from 0 to `max`.
    pub const fn count(
        name: &'static str,
        start_bit: u8,
        size: u8,
        max: f64,
        comment: &'static str,
    ) -> Self {
        Self {
            name,
            start_bit,
            size,
            signed: false,
            factor: 1.0,
            offset: 0.0,
            min: 0.0,
            max,
            unit: "",
            values: &[],
            comment,
        }
    }

    /// A one-bit flag (0 or 1).
    pub const fn flag(name: &'static str, start_bit: u8, comment: &'static str) -> Self {
        Self::count(name, start_bit, 1, 1.0, comment)
    }

    /// The raw value of `min`.
    pub fn raw_min(&self) -> i64 {
        self.raw_of(self.min)
    }

    /// The raw value of `max`.
    pub fn raw_max(&self) -> i64 {
        self.raw_of(self.max)
    }

    fn raw_of(&self, value: f64) -> i64 {
        libm::round((value - self.offset) / self.factor) as i64
    }

    /// The smallest and largest raw values the bit width can hold.
    pub const fn bit_range(&self) -> (i64, i64) {
        if self.signed {
            (-(1i64 << (self.size - 1)), (1i64 << (self.size - 1)) - 1)
        } else {
            (0, (1i64 << self.size) - 1)
        }
    }

    /// Whether physical values are whole numbers (factor 1, offset 0): counters, flags,
    /// enumerations.
    pub fn is_integer(&self) -> bool {
        self.factor == 1.0 && self.offset == 0.0
    }

    /// The raw value for `value`, saturated to `[min, max]`, and whether it had to be.
    /// NaN saturates to the raw value nearest 0.
    pub fn to_raw(&self, value: f64) -> (i64, bool) {
        let (lo, hi) = (self.raw_min(), self.raw_max());
        if value.is_nan() {
            return (0.clamp(lo, hi), true);
        }
        let r = libm::round((value - self.offset) / self.factor);
        if r < lo as f64 {
            (lo, true)
        } else if r > hi as f64 {
            (hi, true)
        } else {
            (r as i64, false)
        }
    }

    /// The physical value of `raw`.
    pub fn physical(&self, raw: i64) -> f64 {
        raw as f64 * self.factor + self.offset
    }

    /// Writes `raw` into the payload's bits (the caller has saturated it).
    pub fn write(&self, payload: &mut u64, raw: i64) {
        let mask = self.mask();
        *payload =
            (*payload & !(mask << self.start_bit)) | (((raw as u64) & mask) << self.start_bit);
    }

    /// Reads the raw value from the payload (sign-extended when `signed`).
    pub fn read(&self, payload: u64) -> i64 {
        let bits = (payload >> self.start_bit) & self.mask();
        if self.signed && bits >> (self.size - 1) & 1 == 1 {
            (bits | !self.mask()) as i64
        } else {
            bits as i64
        }
    }

    /// Encodes `value` into the payload; returns whether it saturated.
    pub fn put(&self, payload: &mut u64, value: f64) -> bool {
        let (raw, clipped) = self.to_raw(value);
        self.write(payload, raw);
        clipped
    }

    /// The physical value the payload holds.
    pub fn get(&self, payload: u64) -> f64 {
        self.physical(self.read(payload))
    }

    /// Whether a decoded physical value lies inside `[min, max]` (commands use this to
    /// reject out-of-range settings).
    pub fn in_range(&self, value: f64) -> bool {
        let lo = self.physical(self.raw_min());
        let hi = self.physical(self.raw_max());
        value >= lo && value <= hi
    }

    const fn mask(&self) -> u64 {
        if self.size >= 64 {
            u64::MAX
        } else {
            (1u64 << self.size) - 1
        }
    }
}

/// The little-endian payload of up to 8 data bytes (missing bytes read as 0).
pub fn payload_of(data: &[u8]) -> u64 {
    let mut b = [0u8; 8];
    let n = data.len().min(8);
    b[..n].copy_from_slice(&data[..n]);
    u64::from_le_bytes(b)
}

/// Writes the status bits that close a contact or point frame into `payload`: its `slip`,
/// `clipped` and publish counter (taken mod 16) signals.
pub(crate) fn write_status(
    payload: &mut u64,
    [slip_signal, clipped_signal, counter_signal]: [&Signal; 3],
    (slip, clipped, counter): (bool, bool, u8),
) {
    slip_signal.write(payload, i64::from(slip));
    clipped_signal.write(payload, i64::from(clipped));
    counter_signal.write(payload, i64::from(counter & 0x0F));
}

#[cfg(test)]
mod tests {
    use super::*;

    const FORCE: Signal = Signal {
        name: "f_n",
        start_bit: 5,
        size: 13,
        signed: true,
        factor: 20.0,
        offset: 0.0,
        min: -81920.0,
        max: 81900.0,
        unit: "N",
        values: &[],
        comment: "",
    };

    /// An offset signal, as a DBC may describe a temperature: raw 0 is −40.
    const OFFSET: Signal = Signal {
        name: "t",
        start_bit: 50,
        size: 8,
        signed: false,
        factor: 0.5,
        offset: -40.0,
        min: -40.0,
        max: 87.5,
        unit: "degC",
        values: &[],
        comment: "",
    };

    #[test]
    fn signed_values_round_trip_at_their_limits() {
        for v in [-81920.0, -20.0, 0.0, 20.0, 81900.0] {
            let mut p = 0;
            assert!(!FORCE.put(&mut p, v), "{v}");
            assert_eq!(FORCE.get(p), v);
        }
    }

    #[test]
    fn out_of_range_saturates_instead_of_wrapping() {
        let mut p = 0;
        assert!(FORCE.put(&mut p, 81920.0));
        assert_eq!(FORCE.get(p), 81900.0);
        assert!(FORCE.put(&mut p, -1e9));
        assert_eq!(FORCE.get(p), -81920.0);
        assert!(FORCE.put(&mut p, f64::NAN));
        assert_eq!(FORCE.get(p), 0.0);
        assert!(FORCE.put(&mut p, f64::INFINITY));
        assert_eq!(FORCE.get(p), 81900.0);
    }

    #[test]
    fn offsets_apply_both_ways() {
        let mut p = 0;
        assert!(!OFFSET.put(&mut p, -40.0));
        assert_eq!(OFFSET.read(p), 0);
        assert!(!OFFSET.put(&mut p, 87.5));
        assert_eq!(OFFSET.read(p), 255);
        assert_eq!(OFFSET.get(p), 87.5);
        assert!(OFFSET.put(&mut p, 100.0));
        assert_eq!(OFFSET.get(p), 87.5);
    }

    #[test]
    fn neighbouring_signals_keep_their_bits() {
        let mut p = u64::MAX;
        FORCE.write(&mut p, 0);
        assert_eq!(p, !(((1u64 << 13) - 1) << 5));
        OFFSET.write(&mut p, 0x5A);
        assert_eq!(FORCE.read(p), 0);
        assert_eq!(OFFSET.read(p), 0x5A);
    }

    #[test]
    fn rounding_is_half_away_from_zero() {
        assert_eq!(FORCE.to_raw(30.0).0, 2);
        assert_eq!(FORCE.to_raw(-30.0).0, -2);
        assert_eq!(FORCE.to_raw(29.9).0, 1);
    }
}

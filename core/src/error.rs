//! Parameter validation errors shared by every law and constructor in core.
//!
//! An error names the quantity (with its unit suffix, as the parameter is spelled), the bad
//! value and the range it should have been in, so that a line in a sweep log is enough to
//! find and fix the input: `hertz.load_n = -1 is outside (0, inf)`.

use core::fmt;

/// The interval a parameter must lie in. Bounds may be open or closed, and infinite.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ValidRange {
    /// Lower bound, in the parameter's unit (may be `-inf`).
    pub min: f64,
    /// Upper bound, in the parameter's unit (may be `inf`).
    pub max: f64,
    /// Whether `min` itself is allowed.
    pub min_inclusive: bool,
    /// Whether `max` itself is allowed.
    pub max_inclusive: bool,
}

impl ValidRange {
    /// `(0, inf)`: strictly positive and finite.
    pub const POSITIVE: Self = Self::open(0.0, f64::INFINITY);
    /// `[0, inf)`: non-negative and finite.
    pub const NON_NEGATIVE: Self = Self {
        min: 0.0,
        max: f64::INFINITY,
        min_inclusive: true,
        max_inclusive: false,
    };
    /// `(-inf, inf)`: any finite value.
    pub const FINITE: Self = Self::open(f64::NEG_INFINITY, f64::INFINITY);

    /// The open interval `(min, max)`.
    pub const fn open(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_inclusive: false,
            max_inclusive: false,
        }
    }

    /// The closed interval `[min, max]`.
    pub const fn closed(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_inclusive: true,
            max_inclusive: true,
        }
    }

    /// The half-open interval `[min, max)`.
    pub const fn closed_open(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_inclusive: true,
            max_inclusive: false,
        }
    }

    /// Whether `value` is finite and inside the interval. NaN and ±inf never are.
    pub fn contains(&self, value: f64) -> bool {
        if !value.is_finite() {
            return false;
        }
        let above = if self.min_inclusive {
            value >= self.min
        } else {
            value > self.min
        };
        let below = if self.max_inclusive {
            value <= self.max
        } else {
            value < self.max
        };
        above && below
    }
}

impl fmt::Display for ValidRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let open = if self.min_inclusive { '[' } else { '(' };
        let close = if self.max_inclusive { ']' } else { ')' };
        write!(f, "{open}{}, {}{close}", Bound(self.min), Bound(self.max))
    }
}

/// Prints a bound: infinities as `inf`/`-inf`, everything else in [`Short`] form.
struct Bound(f64);

impl fmt::Display for Bound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        Short(self.0).fmt(f)
    }
}

/// A number in the short form every message uses: the fewest significant digits (up to six)
/// that read back to the same value, otherwise four; positional from 0.001 to below 10⁶
/// and in exponent form outside it; `inf`, `-inf`, `NaN`.
///
/// So a value a user wrote prints as written (`1e300`, `0.00050001`, `240`) and a derived
/// one stays short (`16.68`, `3.142`): a message line never runs to hundreds of digits.
///
/// ```
/// use railslip_core::Short;
/// assert_eq!(Short(1e300).to_string(), "1e300");
/// assert_eq!(Short(16.676_28).to_string(), "16.68");
/// assert_eq!(Short(core::f64::consts::PI).to_string(), "3.142");
/// assert_eq!(Short(50.0).to_string(), "50");
/// assert_eq!(Short(1e-4).to_string(), "1e-4");
/// assert_eq!(Short(-0.25).to_string(), "-0.25");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Short(pub f64);

/// Significant digits of a number that reads back exactly, at most.
const EXACT_DIGITS: usize = 6;
/// Significant digits of a number that does not.
const ROUNDED_DIGITS: usize = 4;

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            return f.write_str("NaN");
        }
        if x.is_infinite() {
            return f.write_str(if x > 0.0 { "inf" } else { "-inf" });
        }
        if x == 0.0 {
            return f.write_str("0");
        }
        let digits = (1..=EXACT_DIGITS)
            .find(|&d| {
                let mut b = Buf::new();
                write_sci(&mut b, x, d).is_ok() && b.as_str().parse::<f64>() == Ok(x)
            })
            .unwrap_or(ROUNDED_DIGITS);
        let mut sci = Buf::new();
        write_sci(&mut sci, x, digits)?;
        let (mantissa, exponent) = sci.as_str().split_once('e').unwrap_or((sci.as_str(), "0"));
        let exponent: i32 = exponent.parse().unwrap_or(0);
        if (-3..6).contains(&exponent) {
            let rounded: f64 = sci.as_str().parse().unwrap_or(x);
            let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
            let mut b = Buf::new();
            fmt::write(&mut b, format_args!("{rounded:.decimals$}"))?;
            f.write_str(trim_zeros(b.as_str()))
        } else {
            write!(f, "{}e{exponent}", trim_zeros(mantissa))
        }
    }
}

fn write_sci(b: &mut Buf, x: f64, digits: usize) -> fmt::Result {
    let decimals = digits.saturating_sub(1);
    fmt::write(b, format_args!("{x:.decimals$e}"))
}

/// `1.500` → `1.5`, `2.000` → `2`; text without a decimal point is returned as it is.
fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// A small stack buffer for formatting without an allocator (a number's text is under 32
/// bytes; longer writes fail rather than truncate).
struct Buf {
    bytes: [u8; 32],
    len: usize,
}

impl Buf {
    const fn new() -> Self {
        Self {
            bytes: [0; 32],
            len: 0,
        }
    }

    fn as_str(&self) -> &str {
        core::str::from_utf8(&self.bytes[..self.len]).unwrap_or("")
    }
}

impl fmt::Write for Buf {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let end = self.len + s.len();
        let dst = self.bytes.get_mut(self.len..end).ok_or(fmt::Error)?;
        dst.copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// A parameter outside its valid range, or not a finite number.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ParamError {
    /// The parameter as it is spelled in code, with its unit suffix, e.g. `hertz.load_n`.
    pub name: &'static str,
    /// The value that was rejected, in the parameter's unit.
    pub value: f64,
    /// Where it should have been.
    pub valid: ValidRange,
}

impl ParamError {
    /// Checks `value` against `valid`, naming the parameter `name` in the error.
    ///
    /// # Errors
    ///
    /// [`ParamError`] when `value` is NaN, infinite or outside `valid`.
    pub fn check(name: &'static str, value: f64, valid: ValidRange) -> Result<f64, Self> {
        if valid.contains(value) {
            Ok(value)
        } else {
            Err(Self { name, value, valid })
        }
    }

    /// Shorthand for [`check`](Self::check) with [`ValidRange::POSITIVE`].
    ///
    /// # Errors
    ///
    /// [`ParamError`] unless `value` is finite and strictly positive.
    pub fn positive(name: &'static str, value: f64) -> Result<f64, Self> {
        Self::check(name, value, ValidRange::POSITIVE)
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.value.is_nan() {
            write!(
                f,
                "{} is NaN, expected a number in {}",
                self.name, self.valid
            )
        } else {
            write!(
                f,
                "{} = {} is outside {}",
                self.name,
                Short(self.value),
                self.valid
            )
        }
    }
}

impl core::error::Error for ParamError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_quantity_value_and_range() {
        let e = ParamError::positive("hertz.load_n", -1.0).unwrap_err();
        assert_eq!(e.to_string(), "hertz.load_n = -1 is outside (0, inf)");
        let e = ParamError::positive("hertz.load_n", f64::NAN).unwrap_err();
        assert_eq!(
            e.to_string(),
            "hertz.load_n is NaN, expected a number in (0, inf)"
        );
        let e = ParamError::check("nu", 0.5, ValidRange::closed_open(0.0, 0.5)).unwrap_err();
        assert_eq!(e.to_string(), "nu = 0.5 is outside [0, 0.5)");
    }

    #[test]
    fn short_numbers_are_short_and_exact_when_they_can_be() {
        for (x, text) in [
            (1e300, "1e300"),
            (-1e300, "-1e300"),
            (16.676_280_5, "16.68"),
            (0.000_500_01, "5.0001e-4"),
            (0.001, "0.001"),
            (240.0, "240"),
            (999_999.0, "999999"),
            (1e6, "1e6"),
            (123_456.7, "123500"),
            (9_223_372_036_854_775_807.0, "9.223e18"),
            (5e-324, "5e-324"),
            (-0.0, "0"),
            (f64::NEG_INFINITY, "-inf"),
            (f64::NAN, "NaN"),
        ] {
            assert_eq!(Short(x).to_string(), text, "{x:e}");
        }
        let e = ParamError::check(
            "a.b_m",
            50.0,
            ValidRange::closed(0.0, core::f64::consts::PI),
        )
        .unwrap_err();
        assert_eq!(e.to_string(), "a.b_m = 50 is outside [0, 3.142]");
    }

    #[test]
    fn infinities_are_never_valid() {
        assert!(!ValidRange::POSITIVE.contains(f64::INFINITY));
        assert!(!ValidRange::FINITE.contains(f64::NEG_INFINITY));
        assert!(ValidRange::NON_NEGATIVE.contains(0.0));
        assert!(!ValidRange::POSITIVE.contains(0.0));
    }
}

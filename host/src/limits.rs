//! Resource limits on what input numbers may ask for.
//!
//! A number in the input (a step count, an output rate, a sweep's value lists, a profile's
//! coordinates) can ask for more time or memory than any machine has. Each such request is
//! checked against a stated limit before anything runs, and refused with one line that
//! says what was asked, the limit, and how to raise it, rather than aborting on a failed
//! allocation half-way through.
//!
//! | limit | default | raise with |
//! |---|---|---|
//! | [`STEPS`]: simulation steps of one run | 10⁹ (10⁵ s at h = 10⁻⁴ s) | `RAILSLIP_MAX_STEPS` |
//! | [`MEMORY_MIB`]: a run's record and arc series | 4096 MiB | `RAILSLIP_MAX_MEMORY_MIB` |
//! | [`CASES`]: cases of one sweep | 100 000 | `RAILSLIP_MAX_CASES` |
//! | [`INPUT_MIB`]: one input file (scenario, profile, snapshot, CAN log) | 256 MiB | `RAILSLIP_MAX_INPUT_MIB` |
//!
//! Profiles have a physical bound instead ([`crate::contact_table::profile::MAX_EXTENT_M`]).

use crate::show::num;

/// One limit: its default, the environment variable that overrides it, and its unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limit {
    /// The default value.
    pub default: u64,
    /// The environment variable that sets another value (a positive integer).
    pub env: &'static str,
    /// The unit the value counts, plural (`steps`, `MiB`, `cases`).
    pub unit: &'static str,
}

/// Simulation steps of one run (`run`, each case of `sweep` and `report`).
pub const STEPS: Limit = Limit {
    default: 1_000_000_000,
    env: "RAILSLIP_MAX_STEPS",
    unit: "steps",
};

/// Memory a run keeps for its record (`timeseries.csv`, the figures) and its arc series
/// (the spectra), MiB.
pub const MEMORY_MIB: Limit = Limit {
    default: 4096,
    env: "RAILSLIP_MAX_MEMORY_MIB",
    unit: "MiB",
};

/// Cases of one sweep (the product of its `--param` value counts).
pub const CASES: Limit = Limit {
    default: 100_000,
    env: "RAILSLIP_MAX_CASES",
    unit: "cases",
};

/// One input file read whole (a scenario, a profile, a snapshot, a candump log), MiB: a
/// device such as `/dev/zero` or a runaway pipe never ends, so reading stops here.
pub const INPUT_MIB: Limit = Limit {
    default: 256,
    env: "RAILSLIP_MAX_INPUT_MIB",
    unit: "MiB",
};

/// Reads the whole of `path` (a file, a pipe or a device), at most [`INPUT_MIB`].
///
/// # Errors
///
/// The reading's own error, [`std::io::ErrorKind::FileTooLarge`] when there is more, or
/// an invalid limit variable.
pub fn read_input(path: &std::path::Path) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    let limit_mib = INPUT_MIB.value().map_err(std::io::Error::other)?;
    let limit = limit_mib.saturating_mul(1 << 20);
    let mut bytes = Vec::new();
    std::fs::File::open(path)?
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        let message = format!(
            "larger than {limit_mib} MiB, the limit for one input file (set {} to raise it)",
            INPUT_MIB.env
        );
        return Err(std::io::Error::new(
            std::io::ErrorKind::FileTooLarge,
            message,
        ));
    }
    Ok(bytes)
}

/// [`read_input`] as UTF-8 text.
///
/// # Errors
///
/// As [`read_input`], and [`std::io::ErrorKind::InvalidData`] for text that is not UTF-8.
pub fn read_input_text(path: &std::path::Path) -> std::io::Result<String> {
    String::from_utf8(read_input(path)?).map_err(|_| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "stream did not contain valid UTF-8",
        )
    })
}

impl Limit {
    /// The value in force: the environment variable's, or the default.
    ///
    /// # Errors
    ///
    /// The message naming the variable when it is set but not a positive integer.
    pub fn value(&self) -> Result<u64, String> {
        let bad = |text: &str| {
            format!(
                "{}={}: expected a positive whole number of {}",
                self.env,
                crate::show::excerpt(text),
                self.unit
            )
        };
        match std::env::var(self.env) {
            Err(std::env::VarError::NotPresent) => Ok(self.default),
            Ok(text) => match text.trim().parse::<u64>() {
                Ok(v) if v > 0 => Ok(v),
                _ => Err(bad(&text)),
            },
            Err(std::env::VarError::NotUnicode(_)) => Err(bad("…")),
        }
    }

    /// Refuses `needed` (any number, also huge, infinite or NaN) above the limit;
    /// `what` says what needs it, as the start of a sentence, and `instead` (may be empty)
    /// what else the user can do.
    ///
    /// # Errors
    ///
    /// The message: "{what} needs N {unit}; the limit is L {unit} (set {env} to raise it
    /// {instead})", or the error of [`Limit::value`].
    pub fn check(&self, needed: f64, what: &str, instead: &str) -> Result<(), String> {
        let limit = self.value()?;
        if needed <= limit as f64 {
            return Ok(());
        }
        let instead = if instead.is_empty() {
            String::new()
        } else {
            format!(", or {instead}")
        };
        Err(format!(
            "{what} needs {} {unit}; the limit is {} {unit} (set {} to raise it{instead})",
            num(needed),
            num(limit as f64),
            self.env,
            unit = self.unit,
        ))
    }
}

/// Bytes in a MiB.
pub const MIB: f64 = 1024.0 * 1024.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_above_the_limit_names_it_and_how_to_raise_it() {
        assert!(STEPS.check(1e9, "the run", "").is_ok());
        let e = STEPS.check(1.8e19, "the run", "").unwrap_err();
        assert_eq!(
            e,
            "the run needs 1.8e19 steps; the limit is 1e9 steps (set RAILSLIP_MAX_STEPS to raise it)"
        );
        assert!(STEPS.check(f64::NAN, "x", "").is_err());
        assert!(STEPS.check(f64::INFINITY, "x", "").is_err());
        let e = MEMORY_MIB
            .check(1e5, "the record", "lower --output-hz")
            .unwrap_err();
        assert!(
            e.ends_with("RAILSLIP_MAX_MEMORY_MIB to raise it, or lower --output-hz)"),
            "{e}"
        );
    }
}

//! `railslip fmu --scenario NAME|FILE --out railslip.fmu`: the plant as an FMI 3.0
//! co-simulation FMU (`crate::fmu`).

use std::path::PathBuf;

use clap::Args;

use super::output::{Report, emit};
use crate::HostError;
use crate::fmu::{self, FmuReport};
use crate::scenario::Scenario;

/// Arguments of `railslip fmu`.
#[derive(Debug, Clone, Args)]
pub struct FmuArgs {
    /// Built-in scenario or scenario file.
    #[arg(long, default_value = "paper-240m")]
    pub scenario: String,
    /// The FMU file to write.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Modes per rail field (32, 64, 128, 256), overriding the scenario's (128 in the
    /// built-in ones). 32 is the real-time plant of `railslip hil` and the firmware.
    #[arg(long)]
    pub modes: Option<usize>,
    /// The FMU binary (default: librailslip_fmu.so beside this executable, which
    /// `cargo build -p railslip-fmu` puts there).
    #[arg(long, value_name = "FILE")]
    pub lib: Option<PathBuf>,
}

impl Report for FmuReport {
    fn human(&self) -> String {
        format!(
            "{}: FMI 3.0 co-simulation FMU of {} ({} modes per rail field, h = {} s), \
             {} variables, {} bytes\ndefault experiment: 0 to {} s; every communication \
             step must be a whole number of h\n",
            self.fmu,
            self.scenario,
            self.modes,
            self.step_s,
            self.variables,
            self.bytes,
            self.stop_time_s
        )
    }
}

/// Runs `railslip fmu`.
///
/// # Errors
///
/// A bad scenario or mode count, no FMU binary, an unwritable output.
pub fn run(args: &FmuArgs, json: bool) -> Result<(), HostError> {
    let mut scenario = Scenario::resolve(&args.scenario)?;
    if let Some(m) = args.modes {
        scenario = scenario.with("modes", &m.to_string())?;
    }
    let library = fmu::find_library(args.lib.as_deref())?;
    let report = fmu::write_fmu(&scenario, &library, &args.out)?;
    emit(&report, json)
}

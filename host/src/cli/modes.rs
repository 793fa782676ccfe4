//! `railslip modes SCENARIO --at-m DIST`: the modes of the coupled model linearised about
//! the running state at a station ([`crate::modes`]).

use clap::Args;

use super::output::{Report, emit};
use crate::HostError;
use crate::modes::{self, ContactRegime, ModesOptions, ModesResult, Perturbation};
use crate::scenario::Scenario;

/// Arguments of `railslip modes`.
#[derive(Debug, Clone, Args)]
pub struct ModesArgs {
    /// A built-in scenario (`railslip scenarios` lists them) or a scenario TOML file.
    pub scenario: String,
    /// Car-body station to linearise at, m (`railslip scenarios --show` gives the
    /// alignment: the arc starts at lead_in_m + transition_m).
    #[arg(long, value_name = "DIST", allow_hyphen_values = true)]
    pub at_m: f64,
    /// Lowest frequency listed, Hz.
    #[arg(
        long,
        default_value_t = 10.0,
        value_name = "HZ",
        allow_hyphen_values = true
    )]
    pub from_hz: f64,
    /// Highest frequency listed, Hz.
    #[arg(
        long,
        default_value_t = 60.0,
        value_name = "HZ",
        allow_hyphen_values = true
    )]
    pub to_hz: f64,
    /// The wheel–rail contact regime held while differentiating: linear (every point
    /// sticks, unsaturated Kalker creep), stick (every point sticks, Kalker saturated by
    /// Johnson–Vermeulen at μs) or frozen (each point as the run left it).
    #[arg(long, value_enum, default_value_t = ContactRegime::Linear)]
    pub contact: ContactRegime,
    /// Scales every finite-difference step (for convergence checks), > 0.
    #[arg(
        long,
        default_value_t = 1.0,
        value_name = "K",
        allow_hyphen_values = true
    )]
    pub perturbation_scale: f64,
}

impl Report for ModesResult {
    fn human(&self) -> String {
        let mut s = format!(
            "modes of {} at car-body station {:.2} m ({} rail modes, h = {} s, contact {:?})\n\
             speed {:.3} m/s, sleeper passing {:.2} Hz; linearised map of dimension {}, \
             adhesion changes in perturbed steps: {}\n",
            self.scenario,
            self.station_m,
            self.rail_modes,
            self.step_s,
            self.contact,
            self.speed_m_s,
            self.sleeper_passing_hz,
            self.dimension,
            self.adhesion_changes,
        );
        for w in &self.wheelsets {
            s += &format!(
                "  wheelset {} at {:.2} m{}, run: left {}, right {}\n",
                w.wheelset,
                w.station_m,
                if w.on_arc { " (arc)" } else { "" },
                w.run_adhesion[0],
                w.run_adhesion[1],
            );
        }
        s += &format!(
            "\n{:>9}  {:>8}  dominant DOF groups (kinetic energy share), {}–{} Hz\n",
            "freq Hz", "damping", self.from_hz, self.to_hz
        );
        for m in &self.modes {
            let groups: Vec<String> = m
                .groups
                .iter()
                .take(4)
                .map(|g| format!("{} {:.0} %", g.group, 100.0 * g.share))
                .collect();
            s += &format!(
                "{:9.2}  {:8.4}  {}\n",
                m.frequency_hz,
                m.damping_ratio,
                groups.join(", ")
            );
        }
        s
    }
}

/// Resolves, checks and analyses.
///
/// # Errors
///
/// [`HostError::Usage`] for a non-finite or off-alignment station, a bad band or scale;
/// the scenario's errors; [`HostError::Simulation`] when the run diverges,
/// [`HostError::Modes`] when the eigenproblem fails.
pub fn modes(args: &ModesArgs) -> Result<ModesResult, HostError> {
    if !(args.perturbation_scale.is_finite() && args.perturbation_scale > 0.0) {
        return Err(HostError::Usage(format!(
            "--perturbation-scale {} is not a positive number",
            crate::show::num(args.perturbation_scale)
        )));
    }
    let scenario = Scenario::resolve(&args.scenario)?;
    let opts = ModesOptions {
        at_m: args.at_m,
        from_hz: args.from_hz,
        to_hz: args.to_hz,
        contact: args.contact,
        perturbation: Perturbation::DEFAULT.scaled(args.perturbation_scale),
    };
    modes::analyse(&scenario, &opts)
}

pub(super) fn run(args: &ModesArgs, json: bool) -> Result<(), HostError> {
    emit(&modes(args)?, json)
}

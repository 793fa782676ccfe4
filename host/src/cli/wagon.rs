//! `railslip wagon …`: the static wheel loads and the linearised modes of the 78-DOF wagon
//! (core::wagon), analysed by [`crate::analysis::wagon`].

use clap::{Args, Subcommand, ValueEnum};
use railslip_core::wagon::WagonParams;
use serde::Serialize;

use super::output::{Report, emit};
use crate::HostError;
use crate::analysis::wagon::{self as wa, WedgeLinearisation};

/// Wagon subcommands.
#[derive(Debug, Subcommand)]
pub enum WagonCommand {
    /// Linearised modes about the static equilibrium on straight track (wheels standing on
    /// rigid rails, no creep): frequency and damping ratio of every elastic mode, with the
    /// car-body, bogie-warp and wheelset-torsion modes named.
    Modes(ModesArgs),
    /// Static wheel loads on straight level track.
    Statics(LoadArgs),
}

/// Which parameter set.
#[derive(Debug, Clone, Copy, Args)]
pub struct LoadArgs {
    /// The empty wagon (default: loaded, 106 t).
    #[arg(long)]
    pub tare: bool,
}

impl LoadArgs {
    fn params(self) -> WagonParams {
        if self.tare {
            WagonParams::tare()
        } else {
            WagonParams::loaded()
        }
    }

    fn label(self) -> &'static str {
        if self.tare { "tare" } else { "loaded" }
    }
}

/// How the friction wedges are linearised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum WedgeArg {
    /// Sliding (column friction off): the ride modes' regime.
    Slide,
    /// Sticking (pre-sliding stiffness): the locked suspension of very small amplitudes.
    Stick,
}

/// Arguments of `railslip wagon modes`.
#[derive(Debug, Clone, Copy, Args)]
pub struct ModesArgs {
    /// Which parameter set.
    #[command(flatten)]
    pub load: LoadArgs,
    /// Wedge linearisation.
    #[arg(long, value_enum, default_value = "slide")]
    pub wedges: WedgeArg,
}

pub(super) fn run(cmd: WagonCommand, json: bool) -> Result<(), HostError> {
    match cmd {
        WagonCommand::Modes(args) => emit(&modes(args)?, json),
        WagonCommand::Statics(args) => emit(&statics(args)?, json),
    }
}

// ----- statics -----------------------------------------------------------------------

/// `railslip wagon statics`.
#[derive(Debug, Clone, Serialize)]
pub struct StaticsReport {
    /// `loaded` or `tare`.
    pub load: &'static str,
    /// Wheel names, in the order of `wheel_loads_n`.
    pub wheels: [&'static str; 8],
    /// Vertical load of each wheel, N.
    pub wheel_loads_n: [f64; 8],
    /// Wagon weight, N.
    pub total_weight_n: f64,
    /// Sum of the wheel loads, N.
    pub wheel_load_sum_n: f64,
    /// max |N − mean| / mean, dimensionless.
    pub max_imbalance: f64,
    /// Total mass, kg.
    pub total_mass_kg: f64,
    /// Linear contact stiffness per wheel (Hertz tangent at W/8), N/m.
    pub contact_stiffness_n_per_m: f64,
    /// Car body vertical displacement from nominal at equilibrium, m.
    pub carbody_z_m: f64,
}

impl Report for StaticsReport {
    fn human(&self) -> String {
        let mut s = format!(
            "static wheel loads ({} wagon, straight level track)\n",
            self.load
        );
        for (name, n) in self.wheels.iter().zip(self.wheel_loads_n) {
            s.push_str(&format!("  wheel {name}: {:.1} N\n", n));
        }
        s.push_str(&format!(
            "total weight: {:.1} N ({:.1} kg)\nsum of wheel loads: {:.1} N\nmax imbalance: {:.3e}\n\
             contact stiffness: {:.4e} N/m\ncar body settles: {:.3} mm\n",
            self.total_weight_n,
            self.total_mass_kg,
            self.wheel_load_sum_n,
            self.max_imbalance,
            self.contact_stiffness_n_per_m,
            self.carbody_z_m * 1e3,
        ));
        s
    }
}

/// Runs `railslip wagon statics`.
///
/// # Errors
///
/// As [`wa::wagon_statics`].
pub fn statics(args: LoadArgs) -> Result<StaticsReport, HostError> {
    let p = args.params();
    let s = wa::wagon_statics(&p)?;
    Ok(StaticsReport {
        load: args.label(),
        wheels: wa::statics::WHEELS,
        wheel_loads_n: s.wheel_loads_n,
        total_weight_n: s.total_weight_n,
        wheel_load_sum_n: s.wheel_loads_n.iter().sum(),
        max_imbalance: s.max_imbalance,
        total_mass_kg: p.total_mass_kg(),
        contact_stiffness_n_per_m: s.equilibrium.contact_stiffness_n_per_m,
        carbody_z_m: s.equilibrium.q
            [railslip_core::wagon::dof::carbody(railslip_core::wagon::dof::Axis::Z).get()],
    })
}

// ----- modes -------------------------------------------------------------------------

/// One mode as printed.
#[derive(Debug, Clone, Serialize)]
pub struct ModeReport {
    /// Name (see `analysis::wagon::modes`).
    pub name: String,
    /// Undamped natural frequency, Hz.
    pub frequency_hz: f64,
    /// Modal damping ratio, dimensionless.
    pub damping_ratio: f64,
    /// DOF with the largest share of the mode's kinetic energy.
    pub dominant_dof: &'static str,
    /// Participation in the name's pattern (or the dominant DOF's share), dimensionless.
    pub participation: f64,
}

/// `railslip wagon modes`.
#[derive(Debug, Clone, Serialize)]
pub struct ModesReport {
    /// `loaded` or `tare`.
    pub load: &'static str,
    /// `slide` or `stick`.
    pub wedges: &'static str,
    /// Elastic modes, ascending in frequency.
    pub modes: Vec<ModeReport>,
    /// Rigid-body modes left out (longitudinal translation, common wheel spins).
    pub rigid_modes: usize,
    /// Vertical contact stiffness per wheel, N/m.
    pub contact_vertical_n_per_m: f64,
    /// Lateral contact stiffness per wheel, N/m.
    pub contact_lateral_n_per_m: f64,
}

impl Report for ModesReport {
    fn human(&self) -> String {
        let mut s = format!(
            "linearised modes ({} wagon, wedges {}, standing on rigid rails; {} rigid-body modes \
             not listed)\n",
            self.load, self.wedges, self.rigid_modes
        );
        for m in &self.modes {
            s.push_str(&format!(
                "  {:<18} {:>9.3} Hz  ζ = {:.4}  ({}, {:.2})\n",
                m.name, m.frequency_hz, m.damping_ratio, m.dominant_dof, m.participation
            ));
        }
        s
    }
}

/// Runs `railslip wagon modes`.
///
/// # Errors
///
/// As [`wa::linearise`].
pub fn modes(args: ModesArgs) -> Result<ModesReport, HostError> {
    let wedges = match args.wedges {
        WedgeArg::Slide => WedgeLinearisation::Slide,
        WedgeArg::Stick => WedgeLinearisation::Stick,
    };
    let lin = wa::linearise(&args.load.params(), wedges)?;
    let set = wa::wagon_modes(&lin);
    Ok(ModesReport {
        load: args.load.label(),
        wedges: wedges.as_str(),
        modes: set
            .modes
            .into_iter()
            .map(|m| ModeReport {
                name: m.name,
                frequency_hz: m.frequency_hz,
                damping_ratio: m.damping_ratio,
                dominant_dof: m.dominant_dof,
                participation: m.participation,
            })
            .collect(),
        rigid_modes: set.rigid_modes,
        contact_vertical_n_per_m: lin.contact_vertical_n_per_m,
        contact_lateral_n_per_m: lin.contact_lateral_n_per_m,
    })
}

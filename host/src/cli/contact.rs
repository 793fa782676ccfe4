//! `railslip contact …`: Hertz, Kalker, creep forces and contact-geometry tables.
//!
//! Each handler validates its inputs through core's constructors, so a bad value gets the
//! same typed error (naming the quantity and the range) as it would inside a simulation.

use clap::{Args, Subcommand};
use railslip_core::ParamError;
use railslip_core::contact::hertz::{Curvatures, Elastic, HertzContact};
use railslip_core::contact::kalker::{self, Creepage, KalkerCoefficients};
use railslip_core::contact::saturation;
use serde::Serialize;

use super::contact_table::{self, TableArgs};
use super::output::{Report, emit};
use crate::HostError;

/// Contact-mechanics subcommands.
#[derive(Debug, Subcommand)]
pub enum ContactCommand {
    /// Hertz contact ellipse, peak pressure, approach and stiffness for a load.
    Hertz(HertzArgs),
    /// Kalker's linear creep coefficients C11, C22, C23, C33.
    Kalker(KalkerArgs),
    /// Kalker linear creep forces, saturated by Johnson–Vermeulen to μN.
    Creep(CreepArgs),
    /// Contact-geometry table of a wheel/rail profile pair against lateral shift.
    Table(TableArgs),
}

pub(super) fn run(cmd: ContactCommand, json: bool) -> Result<(), HostError> {
    match cmd {
        ContactCommand::Hertz(args) => emit(&hertz(&args)?, json),
        ContactCommand::Kalker(args) => emit(&kalker(&args)?, json),
        ContactCommand::Creep(args) => emit(&creep(&args)?, json),
        ContactCommand::Table(args) => contact_table::run(args, json),
    }
}

/// Arguments of `railslip contact hertz`.
#[derive(Debug, Clone, Args)]
#[command(allow_negative_numbers = true)]
// NOTE: the field docs are the `--help` text, which clap prints verbatim, so their unit
// brackets ([N], [m]) stay unescaped; rustdoc would read them as links.
#[allow(rustdoc::broken_intra_doc_links)]
pub struct HertzArgs {
    /// Normal load N [N].
    #[arg(long = "load", value_name = "N")]
    pub load_n: f64,
    /// Wheel rolling radius [m].
    #[arg(long = "wheel-radius", value_name = "M")]
    pub wheel_radius_m: f64,
    /// Wheel transverse profile radius at the contact [m]; `inf` for a conical tread,
    /// negative for a concave (hollow) profile.
    #[arg(long = "wheel-profile-radius", value_name = "M|inf")]
    pub wheel_profile_radius_m: f64,
    /// Rail transverse (crown) radius at the contact [m].
    #[arg(long = "rail-profile-radius", value_name = "M")]
    pub rail_profile_radius_m: f64,
    /// Young's modulus of wheel and rail steel [Pa].
    #[arg(long = "young", value_name = "PA", default_value_t = Elastic::default().young_pa)]
    pub young_pa: f64,
    /// Poisson's ratio of wheel and rail steel [-].
    #[arg(long = "poisson", value_name = "NU", default_value_t = Elastic::default().poisson)]
    pub poisson: f64,
}

/// The result of `railslip contact hertz`.
#[derive(Debug, Clone, Serialize)]
pub struct HertzReport {
    /// Semi-axis in the rolling direction \[m\].
    pub a_m: f64,
    /// Lateral semi-axis \[m\].
    pub b_m: f64,
    /// Maximum contact pressure \[Pa\].
    pub p0_pa: f64,
    /// Approach (mutual approach of distant points) δ(N) \[m\].
    pub approach_m: f64,
    /// Linearised contact stiffness dN/dδ at the load \[N/m\].
    pub stiffness_n_per_m: f64,
}

/// Computes `railslip contact hertz`.
///
/// # Errors
///
/// [`HostError::Param`] for a non-positive or non-finite load, radius, modulus, a Poisson's
/// ratio outside `[0, 0.5)`, or a geometry with no positive relative curvature.
pub fn hertz(args: &HertzArgs) -> Result<HertzReport, HostError> {
    let curvatures = Curvatures::from_radii(
        args.wheel_radius_m,
        args.wheel_profile_radius_m,
        args.rail_profile_radius_m,
    )?;
    let elastic = Elastic {
        young_pa: args.young_pa,
        poisson: args.poisson,
    };
    let contact = HertzContact::new(curvatures, elastic)?;
    let ellipse = contact.ellipse_checked(args.load_n)?;
    Ok(HertzReport {
        a_m: ellipse.a_m,
        b_m: ellipse.b_m,
        p0_pa: ellipse.p0_pa,
        approach_m: contact.approach_m(args.load_n),
        stiffness_n_per_m: contact.stiffness_n_per_m(args.load_n),
    })
}

impl Report for HertzReport {
    fn human(&self) -> String {
        format!(
            "Hertz contact\n  a (rolling)   {:.4} mm\n  b (lateral)   {:.4} mm\n  a/b           {:.4}\n  p0            {:.1} MPa\n  approach      {:.4} µm\n  stiffness     {:.4e} N/m",
            self.a_m * 1e3,
            self.b_m * 1e3,
            self.a_m / self.b_m,
            self.p0_pa * 1e-6,
            self.approach_m * 1e6,
            self.stiffness_n_per_m
        )
    }
}

/// Arguments of `railslip contact kalker`.
#[derive(Debug, Clone, Args)]
#[command(allow_negative_numbers = true)]
// NOTE: the field docs are the `--help` text, which clap prints verbatim, so their unit
// brackets ([N], [m]) stay unescaped; rustdoc would read them as links.
#[allow(rustdoc::broken_intra_doc_links)]
pub struct KalkerArgs {
    /// Ellipse semi-axis ratio a/b (a in the rolling direction) [-].
    #[arg(long = "a-over-b", value_name = "G")]
    pub a_over_b: f64,
    /// Poisson's ratio [-], in [0, 0.5).
    #[arg(long = "poisson", value_name = "NU")]
    pub poisson: f64,
}

/// The result of `railslip contact kalker`: dimensionless creep coefficients.
#[derive(Debug, Clone, Serialize)]
pub struct KalkerReport {
    /// Longitudinal coefficient C11 \[-\].
    pub c11: f64,
    /// Lateral coefficient C22 \[-\].
    pub c22: f64,
    /// Lateral–spin coupling coefficient C23 \[-\].
    pub c23: f64,
    /// Spin coefficient C33 \[-\].
    pub c33: f64,
}

/// Computes `railslip contact kalker`.
///
/// # Errors
///
/// [`HostError::Param`] for a/b ≤ 0 or non-finite, or ν outside `[0, 0.5)`.
pub fn kalker(args: &KalkerArgs) -> Result<KalkerReport, HostError> {
    let c = KalkerCoefficients::new(args.a_over_b, args.poisson)?;
    Ok(KalkerReport {
        c11: c.c11,
        c22: c.c22,
        c23: c.c23,
        c33: c.c33,
    })
}

impl Report for KalkerReport {
    fn human(&self) -> String {
        format!(
            "Kalker linear creep coefficients\n  C11  {:.4}\n  C22  {:.4}\n  C23  {:.4}\n  C33  {:.4}",
            self.c11, self.c22, self.c23, self.c33
        )
    }
}

/// Arguments of `railslip contact creep`.
#[derive(Debug, Clone, Args)]
#[command(allow_negative_numbers = true)]
// NOTE: the field docs are the `--help` text, which clap prints verbatim, so their unit
// brackets ([N], [m]) stay unescaped; rustdoc would read them as links.
#[allow(rustdoc::broken_intra_doc_links)]
pub struct CreepArgs {
    /// Normal load N [N].
    #[arg(long = "load", value_name = "N")]
    pub load_n: f64,
    /// Contact-ellipse semi-axis in the rolling direction [m].
    #[arg(long = "a", value_name = "M")]
    pub a_m: f64,
    /// Lateral contact-ellipse semi-axis [m].
    #[arg(long = "b", value_name = "M")]
    pub b_m: f64,
    /// Longitudinal creepage ξx [-].
    #[arg(long = "creepage-x", value_name = "X")]
    pub creepage_x: f64,
    /// Lateral creepage ξy [-].
    #[arg(long = "creepage-y", value_name = "Y")]
    pub creepage_y: f64,
    /// Spin creepage φ [rad/m].
    #[arg(long = "spin", value_name = "PHI")]
    pub spin_per_m: f64,
    /// Friction coefficient μ [-].
    #[arg(long = "mu", value_name = "MU")]
    pub mu: f64,
    /// Combined shear modulus G [Pa]; defaults to E/(2(1+ν)) of the default steel.
    #[arg(long = "shear-modulus", value_name = "PA")]
    pub shear_modulus_pa: Option<f64>,
    /// Poisson's ratio [-], in [0, 0.5).
    #[arg(long = "poisson", value_name = "NU", default_value_t = Elastic::default().poisson)]
    pub poisson: f64,
}

/// The result of `railslip contact creep`.
#[derive(Debug, Clone, Serialize)]
pub struct CreepReport {
    /// Longitudinal creep force after saturation \[N\].
    pub fx_n: f64,
    /// Lateral creep force after saturation \[N\].
    pub fy_n: f64,
    /// Spin moment after saturation \[N m\].
    pub mz_nm: f64,
    /// Longitudinal force of Kalker's linear theory \[N\].
    pub linear_fx_n: f64,
    /// Lateral force of Kalker's linear theory \[N\].
    pub linear_fy_n: f64,
    /// Whether the force has reached μN (Johnson–Vermeulen u ≥ 3).
    pub saturated: bool,
}

/// Computes `railslip contact creep`.
///
/// # Errors
///
/// [`HostError::Param`] for a non-positive or non-finite load, semi-axis, shear modulus or
/// μ, a non-finite creepage, or ν outside `[0, 0.5)`.
pub fn creep(args: &CreepArgs) -> Result<CreepReport, HostError> {
    let a_m = ParamError::positive("creep.a_m", args.a_m)?;
    let b_m = ParamError::positive("creep.b_m", args.b_m)?;
    let creepage = Creepage {
        longitudinal: ParamError::check(
            "creep.creepage_x",
            args.creepage_x,
            railslip_core::ValidRange::FINITE,
        )?,
        lateral: ParamError::check(
            "creep.creepage_y",
            args.creepage_y,
            railslip_core::ValidRange::FINITE,
        )?,
        spin_per_m: ParamError::check(
            "creep.spin_per_m",
            args.spin_per_m,
            railslip_core::ValidRange::FINITE,
        )?,
    };
    let coefficients = KalkerCoefficients::new(a_m / b_m, args.poisson)?;
    let shear_modulus_pa = match args.shear_modulus_pa {
        Some(g) => ParamError::positive("creep.shear_modulus_pa", g)?,
        None => Elastic {
            poisson: args.poisson,
            ..Elastic::default()
        }
        .shear_modulus_pa(),
    };
    let linear = kalker::linear_forces(&coefficients, shear_modulus_pa, a_m, b_m, creepage);
    let sat = saturation::saturate_checked(linear, args.mu, args.load_n)?;
    Ok(CreepReport {
        fx_n: sat.forces.fx_n,
        fy_n: sat.forces.fy_n,
        mz_nm: sat.forces.mz_n_m,
        linear_fx_n: linear.fx_n,
        linear_fy_n: linear.fy_n,
        saturated: sat.saturated,
    })
}

impl Report for CreepReport {
    fn human(&self) -> String {
        format!(
            "Creep forces (Kalker linear, Johnson–Vermeulen saturation)\n  Fx          {:.1} N   (linear {:.1} N)\n  Fy          {:.1} N   (linear {:.1} N)\n  Mz          {:.3} N m\n  saturated   {}",
            self.fx_n,
            self.linear_fx_n,
            self.fy_n,
            self.linear_fy_n,
            self.mz_nm,
            if self.saturated {
                "yes (|F| = μN)"
            } else {
                "no"
            }
        )
    }
}

//! `railslip track …`: pinned-pinned frequencies, receptance and static deflection of the
//! modal track (core::track), analysed by [`crate::analysis::track`].

use clap::{Args, Subcommand, ValueEnum};
use railslip_core::sim::DEFAULT_STEP_S;
use railslip_core::track::timoshenko::{Plane, pinned_pinned_closed_form_hz};
use railslip_core::track::{TrackParams, newmark};
use railslip_core::{ParamError, ValidRange};
use serde::Serialize;

use super::output::{Report, emit};
use crate::HostError;
use crate::analysis::track::{
    self as ta, DEFAULT_BAYS, DEFAULT_MODES, Direction, Position, TrackModel,
};

/// Track subcommands.
#[derive(Debug, Subcommand)]
pub enum TrackCommand {
    /// Pinned-pinned frequencies (by eigen-analysis of the modal model) and the track's
    /// parameters.
    Modes(SizeArgs),
    /// Point receptance of one rail at mid-span or above a sleeper near the window centre.
    Receptance(ReceptanceArgs),
    /// Static deflection of one rail under a vertical point load.
    Deflection(DeflectionArgs),
}

/// The size of the modal track.
#[derive(Debug, Clone, Copy, Args)]
pub struct SizeArgs {
    /// Modes per field, n_m: 16, 32, 64, 128 or 256.
    #[arg(long, default_value_t = DEFAULT_MODES)]
    pub modes: usize,
    /// Window length in sleeper bays: 8, 16, 30 (the simulation's), 32, 64, 128 or 256, at
    /// most --modes.
    #[arg(long = "window-bays", default_value_t = DEFAULT_BAYS)]
    pub window_bays: usize,
}

/// Where the point load acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum At {
    /// Mid-way between two sleepers near the window centre.
    Midspan,
    /// Above the window's centre sleeper.
    Sleeper,
}

impl From<At> for Position {
    fn from(at: At) -> Self {
        match at {
            At::Midspan => Position::Midspan,
            At::Sleeper => Position::Sleeper,
        }
    }
}

/// Load and response direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum DirectionArg {
    /// Vertical force and deflection at the shear centre.
    Vertical,
    /// Lateral force and displacement at the rail head (bending and torsion).
    Lateral,
}

impl From<DirectionArg> for Direction {
    fn from(d: DirectionArg) -> Self {
        match d {
            DirectionArg::Vertical => Direction::Vertical,
            DirectionArg::Lateral => Direction::Lateral,
        }
    }
}

/// Arguments of `railslip track receptance`.
#[derive(Debug, Clone, Copy, Args)]
pub struct ReceptanceArgs {
    /// Where the force acts and the response is read.
    #[arg(long, value_enum)]
    pub at: At,
    /// Force and response direction.
    #[arg(long, value_enum)]
    pub direction: DirectionArg,
    /// Lowest frequency, Hz (≥ 0).
    #[arg(long = "from", allow_hyphen_values = true)]
    pub from_hz: f64,
    /// Highest frequency, Hz (> --from).
    #[arg(long = "to", allow_hyphen_values = true)]
    pub to_hz: f64,
    /// Number of frequencies, evenly spaced from --from to --to inclusive (2 … 100000).
    #[arg(long, default_value_t = 200, allow_hyphen_values = true)]
    pub points: i64,
    /// Track size.
    #[command(flatten)]
    pub size: SizeArgs,
}

/// Arguments of `railslip track deflection`.
#[derive(Debug, Clone, Copy, Args)]
pub struct DeflectionArgs {
    /// Vertical point load, N (> 0, downwards).
    #[arg(long = "load", allow_hyphen_values = true)]
    pub load_n: f64,
    /// Where the load acts.
    #[arg(long, value_enum, default_value = "midspan")]
    pub at: At,
    /// Track size.
    #[command(flatten)]
    pub size: SizeArgs,
}

pub(super) fn run(cmd: TrackCommand, json: bool) -> Result<(), HostError> {
    match cmd {
        TrackCommand::Modes(size) => emit(&modes(size)?, json),
        TrackCommand::Receptance(args) => emit(&receptance(args)?, json),
        TrackCommand::Deflection(args) => emit(&deflection(args)?, json),
    }
}

fn model(size: SizeArgs) -> Result<TrackModel, HostError> {
    Ok(ta::build_model(
        size.modes,
        size.window_bays,
        TrackParams::default(),
    )?)
}

// ----- modes -------------------------------------------------------------------------

/// The rail section as printed (SI).
#[derive(Debug, Clone, Serialize)]
pub struct RailReport {
    /// E, Pa.
    pub young_pa: f64,
    /// G, Pa.
    pub shear_modulus_pa: f64,
    /// ρ, kg/m³.
    pub density_kg_m3: f64,
    /// A, m².
    pub area_m2: f64,
    /// I for vertical bending, m⁴.
    pub i_vertical_m4: f64,
    /// I for lateral bending, m⁴.
    pub i_lateral_m4: f64,
    /// J, m⁴.
    pub torsion_constant_m4: f64,
    /// κ vertical, dimensionless.
    pub shear_coefficient_vertical: f64,
    /// κ lateral, dimensionless.
    pub shear_coefficient_lateral: f64,
    /// Head contact point above the shear centre, m.
    pub head_offset_m: f64,
    /// Foot below the shear centre, m.
    pub foot_offset_m: f64,
}

/// The one-layer support per sleeper and rail, as printed.
#[derive(Debug, Clone, Serialize)]
pub struct SupportReport {
    /// N/m.
    pub vertical_stiffness_n_per_m: f64,
    /// N s/m.
    pub vertical_damping_ns_per_m: f64,
    /// N/m.
    pub lateral_stiffness_n_per_m: f64,
    /// N s/m.
    pub lateral_damping_ns_per_m: f64,
    /// N m/rad.
    pub roll_stiffness_nm_per_rad: f64,
    /// N m s/rad.
    pub roll_damping_nms_per_rad: f64,
}

/// The closed-form references, for comparison only.
#[derive(Debug, Clone, Serialize)]
pub struct ClosedForm {
    /// Timoshenko pinned-pinned, vertical, Hz (docs/models.md §4 formula).
    pub timoshenko_vertical_hz: f64,
    /// Timoshenko pinned-pinned, lateral, Hz.
    pub timoshenko_lateral_hz: f64,
}

/// Result of `railslip track modes`.
#[derive(Debug, Clone, Serialize)]
pub struct ModesReport {
    /// Vertical pinned-pinned frequency from the modal model's eigen-analysis, Hz.
    pub pinned_pinned_vertical_hz: f64,
    /// Lateral pinned-pinned frequency from the modal model's eigen-analysis, Hz.
    pub pinned_pinned_lateral_hz: f64,
    /// Torsional pinned-pinned frequency from the modal model, Hz.
    pub pinned_pinned_torsion_hz: f64,
    /// Closed-form values for the same section and spacing.
    pub closed_form: ClosedForm,
    /// The rail section.
    pub rail: RailReport,
    /// The support.
    pub support: SupportReport,
    /// s, m.
    pub sleeper_spacing_m: f64,
    /// n_m.
    pub modes: usize,
    /// Bays in the window.
    pub window_bays: usize,
    /// L_w, m.
    pub window_m: f64,
    /// The default time step, s ([`DEFAULT_STEP_S`]).
    pub time_step_s: f64,
    /// The explicit-support stability ratio ρ_e at that step (< 1 to time-step).
    pub newmark_explicit_ratio: f64,
}

/// `railslip track modes`: eigen-analysis of the modal model.
///
/// # Errors
///
/// [`HostError::Usage`] for an unsupported size, or if the model has no pinned-pinned mode.
pub fn modes(size: SizeArgs) -> Result<ModesReport, HostError> {
    let model = model(size)?;
    let find = |dir: Direction| {
        let modes = ta::natural_modes(&model, dir);
        ta::pinned_pinned(&model, dir, &modes)
            .map(|p| (p.frequency_hz, modes))
            .ok_or_else(|| HostError::Usage(format!("no {dir:?} pinned-pinned mode found")))
    };
    let (vertical_hz, _) = find(Direction::Vertical)?;
    let (lateral_hz, lateral_modes) = find(Direction::Lateral)?;
    let torsion_hz = ta::torsion_pinned_pinned(&model, &lateral_modes)
        .map(|p| p.frequency_hz)
        .ok_or_else(|| HostError::Usage("no torsional pinned-pinned mode found".into()))?;
    let defaults = TrackParams::default();
    let r = model.rail;
    let s = model.support;
    Ok(ModesReport {
        pinned_pinned_vertical_hz: vertical_hz,
        pinned_pinned_lateral_hz: lateral_hz,
        pinned_pinned_torsion_hz: torsion_hz,
        closed_form: ClosedForm {
            timoshenko_vertical_hz: pinned_pinned_closed_form_hz(
                &r,
                Plane::Vertical,
                model.spacing_m,
            ),
            timoshenko_lateral_hz: pinned_pinned_closed_form_hz(
                &r,
                Plane::Lateral,
                model.spacing_m,
            ),
        },
        rail: RailReport {
            young_pa: r.young_pa,
            shear_modulus_pa: r.shear_modulus_pa(),
            density_kg_m3: r.density_kg_m3,
            area_m2: r.area_m2,
            i_vertical_m4: r.i_vertical_m4,
            i_lateral_m4: r.i_lateral_m4,
            torsion_constant_m4: r.torsion_constant_m4,
            shear_coefficient_vertical: r.shear_coefficient_vertical,
            shear_coefficient_lateral: r.shear_coefficient_lateral,
            head_offset_m: r.head_offset_m,
            foot_offset_m: r.foot_offset_m,
        },
        support: SupportReport {
            vertical_stiffness_n_per_m: s.vertical_stiffness_n_per_m,
            vertical_damping_ns_per_m: s.vertical_damping_n_s_per_m,
            lateral_stiffness_n_per_m: s.lateral_stiffness_n_per_m,
            lateral_damping_ns_per_m: s.lateral_damping_n_s_per_m,
            roll_stiffness_nm_per_rad: s.roll_stiffness_n_m_per_rad,
            roll_damping_nms_per_rad: s.roll_damping_n_m_s_per_rad,
        },
        sleeper_spacing_m: model.spacing_m,
        modes: model.modes,
        window_bays: model.bays,
        window_m: model.window_m,
        time_step_s: DEFAULT_STEP_S,
        newmark_explicit_ratio: newmark::support_ratio(
            &defaults,
            DEFAULT_STEP_S,
            model.modes,
            model.bays,
        ),
    })
}

impl Report for ModesReport {
    fn human(&self) -> String {
        let r = &self.rail;
        let s = &self.support;
        format!(
            "modal track: {} modes per field, window {} bays = {:.3} m, sleeper spacing {} m\n\
             pinned-pinned, vertical:  {:.1} Hz (closed-form Timoshenko {:.1} Hz)\n\
             pinned-pinned, lateral:   {:.1} Hz (closed-form Timoshenko {:.1} Hz)\n\
             pinned-pinned, torsion:   {:.1} Hz\n\
             rail: E {:e} Pa, G {:e} Pa, rho {} kg/m3, A {:e} m2, Iv {:e} m4, Il {:e} m4, \
             J {:e} m4, kappa_v {}, kappa_l {}, head offset {} m, foot offset {} m\n\
             support per sleeper and rail: vertical {:e} N/m, {:e} N s/m; lateral {:e} N/m, \
             {:e} N s/m; roll {:e} N m/rad, {:e} N m s/rad\n\
             explicit-support ratio at h = {:e} s: {:.3} (must be < 1)",
            self.modes,
            self.window_bays,
            self.window_m,
            self.sleeper_spacing_m,
            self.pinned_pinned_vertical_hz,
            self.closed_form.timoshenko_vertical_hz,
            self.pinned_pinned_lateral_hz,
            self.closed_form.timoshenko_lateral_hz,
            self.pinned_pinned_torsion_hz,
            r.young_pa,
            r.shear_modulus_pa,
            r.density_kg_m3,
            r.area_m2,
            r.i_vertical_m4,
            r.i_lateral_m4,
            r.torsion_constant_m4,
            r.shear_coefficient_vertical,
            r.shear_coefficient_lateral,
            r.head_offset_m,
            r.foot_offset_m,
            s.vertical_stiffness_n_per_m,
            s.vertical_damping_ns_per_m,
            s.lateral_stiffness_n_per_m,
            s.lateral_damping_ns_per_m,
            s.roll_stiffness_nm_per_rad,
            s.roll_damping_nms_per_rad,
            self.time_step_s,
            self.newmark_explicit_ratio,
        )
    }
}

// ----- receptance ----------------------------------------------------------------------

/// Result of `railslip track receptance`.
#[derive(Debug, Clone, Serialize)]
pub struct ReceptanceReport {
    /// Force and response direction.
    pub direction: DirectionArg,
    /// Where.
    pub at: At,
    /// Window coordinate of the point, m.
    pub position_m: f64,
    /// n_m.
    pub modes: usize,
    /// Bays in the window.
    pub window_bays: usize,
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// |H|, m/N.
    pub magnitude_m_per_n: Vec<f64>,
    /// arg H, rad (e^{iωt} convention: 0 static, → −π above resonance).
    pub phase_rad: Vec<f64>,
}

/// `railslip track receptance`.
///
/// # Errors
///
/// [`HostError::Param`] for a negative or non-finite frequency, [`HostError::Usage`] for
/// `--from ≥ --to`, a point count outside 2 … 100000 or an unsupported size.
pub fn receptance(args: ReceptanceArgs) -> Result<ReceptanceReport, HostError> {
    let from = ParamError::check(
        "track.receptance.from_hz",
        args.from_hz,
        ValidRange::NON_NEGATIVE,
    )?;
    let to = ParamError::check("track.receptance.to_hz", args.to_hz, ValidRange::POSITIVE)?;
    if from >= to {
        return Err(HostError::Usage(format!(
            "--from {} Hz must be below --to {} Hz",
            crate::show::num(from),
            crate::show::num(to)
        )));
    }
    if !(2..=100_000).contains(&args.points) {
        return Err(HostError::Usage(format!(
            "--points {} is outside 2..=100000",
            args.points
        )));
    }
    let points = args.points as usize;
    let model = model(args.size)?;
    let dir = Direction::from(args.direction);
    let xi = Position::from(args.at).window_coordinate_m(&model);
    let frequency_hz: Vec<f64> = (0..points)
        .map(|i| from + (to - from) * i as f64 / (points - 1) as f64)
        .collect();
    let h = ta::receptance(&model, dir, xi, &frequency_hz);
    Ok(ReceptanceReport {
        direction: args.direction,
        at: args.at,
        position_m: xi,
        modes: model.modes,
        window_bays: model.bays,
        magnitude_m_per_n: h.iter().map(|z| z.norm()).collect(),
        phase_rad: h.iter().map(|z| z.arg()).collect(),
        frequency_hz,
    })
}

impl Report for ReceptanceReport {
    fn human(&self) -> String {
        let mut out = format!(
            "{:?} point receptance at {:?} (window coordinate {:.4} m), {} modes, {} bays\n\
             frequency_hz  magnitude_m_per_n  phase_rad\n",
            self.direction, self.at, self.position_m, self.modes, self.window_bays
        );
        for ((f, m), p) in self
            .frequency_hz
            .iter()
            .zip(&self.magnitude_m_per_n)
            .zip(&self.phase_rad)
        {
            out.push_str(&format!("{f:12.3}  {m:17.6e}  {p:9.5}\n"));
        }
        out
    }
}

// ----- deflection ----------------------------------------------------------------------

/// Result of `railslip track deflection`.
#[derive(Debug, Clone, Serialize)]
pub struct DeflectionReport {
    /// The load, N.
    pub load_n: f64,
    /// Where.
    pub at: At,
    /// Window coordinate of the load, m.
    pub position_m: f64,
    /// Static vertical deflection under the load, m (down positive).
    pub deflection_m: f64,
    /// n_m.
    pub modes: usize,
    /// Bays in the window.
    pub window_bays: usize,
}

/// `railslip track deflection`.
///
/// # Errors
///
/// [`HostError::Param`] for a load that is not finite and > 0; [`HostError::Usage`] for an
/// unsupported size.
pub fn deflection(args: DeflectionArgs) -> Result<DeflectionReport, HostError> {
    let load = ParamError::positive("track.deflection.load_n", args.load_n)?;
    let model = model(args.size)?;
    let xi = Position::from(args.at).window_coordinate_m(&model);
    let w = ta::static_deflection(&model, Direction::Vertical, xi, load)
        .ok_or_else(|| HostError::Usage("track stiffness is not positive definite".into()))?;
    Ok(DeflectionReport {
        load_n: load,
        at: args.at,
        position_m: xi,
        deflection_m: w,
        modes: model.modes,
        window_bays: model.bays,
    })
}

impl Report for DeflectionReport {
    fn human(&self) -> String {
        format!(
            "static deflection under {} N at {:?} (window coordinate {:.4} m): {:.6e} m \
             ({} modes, {} bays)",
            self.load_n, self.at, self.position_m, self.deflection_m, self.modes, self.window_bays
        )
    }
}

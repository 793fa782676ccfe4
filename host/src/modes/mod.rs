//! `railslip modes`: the modes of the coupled wagon–track–contact model, linearised about
//! the running state at a station of a scenario.
//!
//! # Method
//!
//! 1. Run the scenario from its static equilibrium until the car body's centre reaches the
//!    station (the state of `railslip run` there, bit for bit).
//! 2. Fix the contact regime ([`ContactRegime`]): by default every wheel–rail point sticks
//!    with Kalker's linear creep forces unsaturated — the stick phase of the cycle, in which
//!    one step is a smooth function of the state.
//! 3. Form the Jacobian of one step by central differences of `step()` on clones
//!    ([`linearise()`]), in the predicted coordinates, which drops the Newmark acceleration
//!    states' eigenvalues (exactly zero) without filtering.
//! 4. Eigenvalues μ and eigenvectors of the Jacobian ([`eigen`]); λ = ln(μ)/h gives the
//!    frequency Im λ/2π and the damping ratio −Re λ/|λ|.
//! 5. Name each mode in the band by its kinetic energy per DOF group ([`groups`]).
//!
//! The state is not an equilibrium: on a curve the wagon runs through the sleepers'
//! stiffness variation and, at the leading wheelset, stick–slip. The Jacobian is that of
//! the step at that instant (a frozen-time linearisation), with the contact's regime
//! fixed; its modes are the system's natural motions about that state, with creep
//! damping, not a periodic-orbit stability analysis.

pub mod eigen;
pub mod groups;
pub mod linearise;

use nalgebra::Complex;
use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::state_vector::StickHold;
use railslip_core::sim::{Simulation, StepError};
use railslip_core::wagon::body_loads::mass_diagonal;
use serde::Serialize;

pub use self::eigen::{EigenError, Eigenpair};
pub use self::groups::Share;
pub use self::linearise::{Linearisation, Perturbation, linearise};
use crate::HostError;
use crate::run::stations::{CurveStations, end_station_m, left_is_high, wheelset_offsets_m};
use crate::scenario::Scenario;
use crate::show::num;

/// The friction coefficient that stands for "no saturation" in [`ContactRegime::Linear`],
/// dimensionless: the Johnson–Vermeulen factor then differs from 1 by |F|/(3·1000·N),
/// below 1e-3 for any creep force up to the normal force.
pub const UNSATURATED_MU: f64 = 1000.0;

/// Steps the base state may be advanced to keep the track window from jumping inside the
/// linearised step (a jump remaps the modal state; it falls once every few hundred steps).
const MAX_JUMP_DODGES: usize = 4;

/// How the wheel–rail contacts are held while the step is differentiated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactRegime {
    /// Every point sticks, Kalker's linear creep forces unsaturated (the stick phase).
    Linear,
    /// Every point sticks, the law in force: Kalker saturated by Johnson–Vermeulen at μs,
    /// whose slope falls towards zero at saturation.
    Stick,
    /// Every point as the run left it (sliding points carry μk·N along the linear force).
    Frozen,
}

/// What to analyse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModesOptions {
    /// Car-body station to linearise at, m.
    pub at_m: f64,
    /// Lowest frequency reported, Hz.
    pub from_hz: f64,
    /// Highest frequency reported, Hz.
    pub to_hz: f64,
    /// The contact regime.
    pub contact: ContactRegime,
    /// The finite-difference steps.
    pub perturbation: Perturbation,
}

/// One mode of the linearised system.
#[derive(Debug, Clone, Serialize)]
pub struct Mode {
    /// Damped natural frequency Im λ/2π, Hz.
    pub frequency_hz: f64,
    /// −Re λ/|λ|, dimensionless (negative: the mode grows).
    pub damping_ratio: f64,
    /// Re λ, 1/s.
    pub lambda_re_per_s: f64,
    /// Im λ, rad/s.
    pub lambda_im_rad_s: f64,
    /// Kinetic-energy shares of the groups holding at least 1 %, largest first.
    pub groups: Vec<Share>,
}

/// One wheelset where the linearisation is taken.
#[derive(Debug, Clone, Serialize)]
pub struct WheelsetAt {
    /// 1 (leading) … 4.
    pub wheelset: usize,
    /// Its station, m.
    pub station_m: f64,
    /// Whether it is on the circular arc.
    pub on_arc: bool,
    /// Its left and right wheels' tread-point adhesion in the run there, `stick` or
    /// `slip`.
    pub run_adhesion: [&'static str; 2],
}

/// The result of `railslip modes`.
#[derive(Debug, Clone, Serialize)]
pub struct ModesResult {
    /// The scenario's name.
    pub scenario: String,
    /// Modes per rail field.
    pub rail_modes: usize,
    /// Time step h, s.
    pub step_s: f64,
    /// Car-body station asked for, m.
    pub at_m: f64,
    /// Car-body station of the linearised state, m (the first step at or past `at_m`,
    /// moved on by a step or two if the track window was due to jump).
    pub station_m: f64,
    /// Running speed, m/s.
    pub speed_m_s: f64,
    /// Speed over sleeper spacing, Hz.
    pub sleeper_passing_hz: f64,
    /// The wheelsets there.
    pub wheelsets: Vec<WheelsetAt>,
    /// The contact regime of the linearisation.
    pub contact: ContactRegime,
    /// Dimension of the linearised map (predicted coordinates).
    pub dimension: usize,
    /// Perturbed steps in which a contact point's adhesion changed (0: the regime held).
    pub adhesion_changes: usize,
    /// The band reported, Hz.
    pub from_hz: f64,
    /// See `from_hz`.
    pub to_hz: f64,
    /// The modes in the band, ascending frequency.
    pub modes: Vec<Mode>,
}

/// Linearises `scenario` at `opts.at_m` and returns its modes in the band.
///
/// # Errors
///
/// [`HostError::Usage`] for a station off the alignment or a band that is not one;
/// the scenario's errors; [`HostError::Simulation`] when the run diverges,
/// [`HostError::Modes`] when the eigenproblem fails.
pub fn analyse(scenario: &Scenario, opts: &ModesOptions) -> Result<ModesResult, HostError> {
    check(scenario, opts)?;
    match scenario.spec.modes {
        32 => analyse_sized::<32>(scenario, opts),
        64 => analyse_sized::<64>(scenario, opts),
        128 => analyse_sized::<128>(scenario, opts),
        256 => analyse_sized::<256>(scenario, opts),
        other => Err(HostError::Usage(format!(
            "modes = {other} is not a built size"
        ))),
    }
}

/// The station range a linearisation can be taken on: from the start to where a full run
/// stops (the track window ahead of the leading wheelset stays on the alignment), m.
pub fn station_range_m(scenario: &Scenario) -> (f64, f64) {
    let p = &scenario.params;
    (p.start_m, end_station_m(p))
}

fn check(scenario: &Scenario, opts: &ModesOptions) -> Result<(), HostError> {
    let (lo, hi) = station_range_m(scenario);
    if !opts.at_m.is_finite() || opts.at_m < lo || opts.at_m > hi {
        return Err(HostError::Usage(format!(
            "--at-m {} is outside the car-body stations {} ..= {} m of scenario {}",
            num(opts.at_m),
            num(lo),
            num(hi),
            scenario.name
        )));
    }
    if !(opts.from_hz.is_finite()
        && opts.to_hz.is_finite()
        && opts.from_hz >= 0.0
        && opts.to_hz > opts.from_hz)
    {
        return Err(HostError::Usage(format!(
            "--from-hz {} --to-hz {} is not a band of frequencies (0 <= from < to, Hz)",
            num(opts.from_hz),
            num(opts.to_hz)
        )));
    }
    Ok(())
}

/// Runs `sim` from its start to car-body station `at_m`.
///
/// # Errors
///
/// The divergence of a step, as [`HostError::Simulation`].
pub fn run_to<const M: usize, const S: usize>(
    sim: &mut Simulation<M, S>,
    at_m: f64,
    scenario: &str,
) -> Result<(), HostError> {
    while sim.state().distance_m < at_m {
        sim.step().map_err(|e| step_error(scenario, e))?;
    }
    Ok(())
}

/// Puts `sim`'s contacts in `regime` ([`ContactRegime`]).
pub fn hold<const M: usize, const S: usize>(sim: &mut Simulation<M, S>, regime: ContactRegime) {
    match regime {
        ContactRegime::Linear => {
            sim.hold_contacts_in_stick(StickHold::Linear { mu: UNSATURATED_MU });
        }
        ContactRegime::Stick => sim.hold_contacts_in_stick(StickHold::Saturated),
        ContactRegime::Frozen => {}
    }
}

/// Advances `sim` (in its held regime) until its next step does not jump the track window.
///
/// # Errors
///
/// A divergence, or a window that jumps `MAX_JUMP_DODGES` steps running.
pub fn dodge_window_jump<const M: usize, const S: usize>(
    sim: &mut Simulation<M, S>,
    regime: ContactRegime,
    scenario: &str,
) -> Result<(), HostError> {
    for _ in 0..MAX_JUMP_DODGES {
        let mut next = sim.clone();
        next.step().map_err(|e| step_error(scenario, e))?;
        if next.track().state().jumps == sim.track().state().jumps {
            return Ok(());
        }
        *sim = next;
        hold(sim, regime);
    }
    Err(modes_error(
        scenario,
        "the track window jumps in every step near the station",
    ))
}

/// The eigenpairs of `lin` whose frequency is in the band, with their groups.
///
/// # Errors
///
/// The eigenproblem's failure, as [`HostError::Modes`].
pub fn modes_of<const M: usize, const S: usize>(
    sim: &Simulation<M, S>,
    lin: &Linearisation,
    (from_hz, to_hz): (f64, f64),
    scenario: &str,
) -> Result<Vec<Mode>, HostError> {
    let two_pi = 2.0 * std::f64::consts::PI;
    let keep = |l: Complex<f64>| l.im > 0.0 && (from_hz..=to_hz).contains(&(l.im / two_pi));
    let pairs = eigen::eigenpairs(&lin.jacobian, lin.step_s, keep)
        .map_err(|e| modes_error(scenario, &e.to_string()))?;
    let wagon_mass = mass_diagonal(&sim.params().wagon);
    let track_mass = groups::track_masses(sim.track());
    let high = left_is_high(sim.params());
    let l = &lin.layout;
    Ok(pairs
        .iter()
        .map(|p| {
            let wv: Vec<_> = p.vector.as_slice()[l.wagon_v.clone()].to_vec();
            let tv: Vec<_> = p.vector.as_slice()[l.track_v.clone()].to_vec();
            let shares = groups::kinetic_shares(&wv, &tv, &wagon_mass, &track_mass, M, high);
            Mode {
                frequency_hz: p.frequency_hz(),
                damping_ratio: p.damping_ratio(),
                lambda_re_per_s: p.lambda.re,
                lambda_im_rad_s: p.lambda.im,
                groups: shares.into_iter().filter(|s| s.share >= 0.01).collect(),
            }
        })
        .collect())
}

fn analyse_sized<const M: usize>(
    scenario: &Scenario,
    opts: &ModesOptions,
) -> Result<ModesResult, HostError> {
    let name = scenario.name.as_str();
    let mut sim = scenario.simulation::<M>()?;
    run_to(&mut sim, opts.at_m, name)?;
    let run = sim.output().wheels.map(|w| w.adhesion);
    hold(&mut sim, opts.contact);
    dodge_window_jump(&mut sim, opts.contact, name)?;
    let lin = linearise(&sim, &opts.perturbation).map_err(|e| step_error(name, e))?;
    let modes = modes_of(&sim, &lin, (opts.from_hz, opts.to_hz), name)?;
    let p = sim.params();
    let station_m = sim.state().distance_m;
    let stations = CurveStations::of(p);
    let offsets = wheelset_offsets_m(p);
    let wheelsets = offsets
        .iter()
        .enumerate()
        .map(|(w, off)| {
            let s = station_m + off;
            let word = |i: usize| match run[i] {
                Adhesion::Stick => "stick",
                Adhesion::Slip => "slip",
            };
            WheelsetAt {
                wheelset: w + 1,
                station_m: s,
                on_arc: stations.on_arc(s),
                run_adhesion: [word(2 * w), word(2 * w + 1)],
            }
        })
        .collect();
    Ok(ModesResult {
        scenario: scenario.name.clone(),
        rail_modes: M,
        step_s: p.step_s,
        at_m: opts.at_m,
        station_m,
        speed_m_s: sim.state().speed_mps,
        sleeper_passing_hz: sim.state().speed_mps / p.track.sleeper_spacing_m,
        wheelsets,
        contact: opts.contact,
        dimension: lin.layout.len(),
        adhesion_changes: lin.adhesion_changes,
        from_hz: opts.from_hz,
        to_hz: opts.to_hz,
        modes,
    })
}

fn step_error(scenario: &str, source: StepError) -> HostError {
    HostError::Simulation {
        scenario: scenario.to_owned(),
        context: String::new(),
        source,
    }
}

fn modes_error(scenario: &str, message: &str) -> HostError {
    HostError::Modes {
        scenario: scenario.to_owned(),
        message: message.to_owned(),
    }
}

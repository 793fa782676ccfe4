//! The coupled wagon–track simulation: [`Simulation`] owns the state and calls the laws
//! in a fixed order every step.
//!
//! # Pipeline of one step (`step.rs`)
//!
//! 1. **predict**: Newmark predictors for the wagon (ũ = u + h v + h²/4 a, ṽ = v + h/2 a)
//!    and the track;
//! 2. **contact_forces**: at each wheelset's station, the rail's predicted motion, then
//!    each wheel's contact (`crate::contact::wheel`): geometry from the table at the wheel's
//!    shift relative to its deflected rail head, Hertz normal force, creepages with the
//!    rail's velocities, Kalker linear forces, the stick–slip law; the reactions go to the
//!    rails as loads;
//! 3. **element_forces**: every connection element of the wagon at the predicted state,
//!    with the frames of the bodies on the alignment (curve yaw and versine), plus gravity,
//!    centrifugal and gyroscopic loads;
//! 4. **solve** the wagon (diagonal mass: a = F/m) and the track (per-mode implicit blocks,
//!    supports at the predicted state), **correct** both;
//! 5. **shift_window_if_due**: the track window jumps when the leading wheelset nears its
//!    front;
//! 6. **guard**: NaN, infinity or runaway penetration ends the run with a [`StepError`];
//! 7. **write_output**.
//!
//! ## State, hash and snapshot
//!
//! Everything that evolves is in [`State`], the track's [`TrackState`] and the fault;
//! [`Simulation::state_hash`] hashes it and, with the `serde` feature, `snapshot()` and
//! `restore()` (module `snapshot`) write and read it.
//!
//! ## The integrator
//!
//! The paper's "modified Newmark-β" is read as average-acceleration Newmark (β = ¼, γ = ½)
//! with every nonlinear force evaluated at the predicted state and moved to the
//! right-hand side (docs/models.md §6; an assumption, since the original could not be
//! read). The wagon's mass matrix is diagonal, so its solve is a division; the rails'
//! beam stiffness stays implicit per mode (`crate::track`). The explicit terms make the
//! scheme conditionally stable: `new()` checks every explicit term against the step
//! (`stability.rs`): the wagon's elements, the creep damping, which grows as 1/V and so
//! sets the lowest speed, and the Hertz contact against the rail's modal mass. The cost per step is the same every step (the rare window
//! jump aside) and no iteration has a variable count.
//!
//! ## Static equilibrium
//!
//! `new()` starts the run from the static equilibrium on the straight lead-in at the
//! running speed: the wagon's displacements solve element + gravity + contact forces = 0
//! (modified Newton, fixed count, `crate::wagon::statics::solve_static` on
//! `crate::numerics::newton`) with the rails at their static deflection under the
//! resulting wheel loads (conjugate gradients, `crate::numerics::cg`, in `equilibrium.rs`),
//! alternated a fixed number of times. So t = 0 carries no start-up transient.

mod command;
mod energy;
mod equilibrium;
mod error;
mod hash;
mod output;
mod params;
#[cfg(feature = "serde")]
pub mod snapshot;
mod stability;
mod state;
pub mod state_vector;
mod step;

pub use self::command::{COMMAND_SPEED_RANGE_MPS, Command, CommandKind};
pub use self::energy::Energy;
pub use self::equilibrium::StaticStart;
pub use self::error::{ConfigError, Divergence, StepError};
pub use self::hash::StateHasher;
pub use self::output::{FLANGE, PointOutput, StepOutput, TREAD, WHEELS, WheelOutput};
pub use self::params::{DEFAULT_STEP_S, SPEED_RANGE_MPS, STEP_RANGE_S, SimParams};
#[cfg(feature = "serde")]
pub use self::snapshot::SnapshotError;
pub use self::stability::{ExplicitTerm, RATIO_LIMIT, TermRatio};
pub use self::state::State;
pub use self::step::MAX_PENETRATION_M;

use crate::Side;
use crate::alignment::Alignment;
use crate::contact::node_laws::ContactLaws;
use crate::contact::stick_slip::StickSlipState;
use crate::contact::table::ContactTable;
use crate::contact::wheel::{ContactConditions, StaticContact};
use crate::track::{ModalTrack, TrackState};
use crate::wagon::assembly::ElementState;
use crate::wagon::body_loads::mass_diagonal;
use crate::wagon::dof::{DofIndex, WAGON_DOF};

/// The largest ρ = (h·ω)²/4 accepted for a wheel's Hertz contact against the rail's modal
/// mass (dimensionless): h·ω < 1, half the undamped bound h·ω < 2, which leaves room for
/// the stiffening of Hertz contact under dynamic load (k ∝ N^{1/3}).
pub const HERTZ_ON_RAIL_LIMIT: f64 = 0.25;

/// The microcontroller size: 32 modes per field over a 30-bay (20.55 m) window, which holds
/// the wagon's 11.7 m of wheelsets with the margins the window needs; it is the Cortex-M
/// firmware's plant and runs the paper case at h = 1e-4 s. It keeps only 6 % of the
/// sleeper support's stiffness variation under a wheel; the host's scenarios run 128 modes
/// (README, "Resolution and convergence").
pub type PaperSim = Simulation<32, 29>;

/// The coupled wagon–track simulation. See the [module docs](self) for the step.
///
/// `MODES` is the number of Fourier modes per rail field, `SUPPORTS` the number of
/// sleepers inside the track window (the window has `SUPPORTS + 1` bays). Everything is
/// inline; the caller places the struct (static, stack or `Box`).
#[derive(Debug, Clone)]
pub struct Simulation<const MODES: usize, const SUPPORTS: usize> {
    params: SimParams,
    alignment: Alignment,
    table: ContactTable,
    laws: ContactLaws,
    track: ModalTrack<MODES, SUPPORTS>,
    inverse_mass: [f64; WAGON_DOF],
    conditions: ContactConditions,
    statics: [StaticContact; WHEELS],
    static_load_n: [f64; WHEELS],
    start: StaticStart,
    state: State,
    initial: (State, TrackState<MODES>),
    output: StepOutput,
    fault: Option<StepError>,
}

impl<const MODES: usize, const SUPPORTS: usize> Simulation<MODES, SUPPORTS> {
    /// Validates everything, places the track window around the wagon and finds the
    /// static equilibrium. Nothing after this can fail except divergence.
    ///
    /// # Errors
    ///
    /// [`ConfigError`] naming the first bad parameter, a table that does not cover the
    /// wheels' lateral range, a window too short for the wagon, or a step too large for
    /// the explicit terms.
    pub fn new(params: SimParams, table: &ContactTable) -> Result<Self, ConfigError> {
        params.validate()?;
        let alignment = Alignment::new(params.curve)?;
        let laws = ContactLaws::new(table, params.elastic)?;
        let conditions = contact_conditions(&params, table)?;
        let mass = mass_diagonal(&params.wagon);
        let mut inverse_mass = [0.0; WAGON_DOF];
        for (inv, m) in inverse_mass.iter_mut().zip(mass.iter()) {
            *inv = 1.0 / *m;
        }
        let track = equilibrium::place_track::<MODES, SUPPORTS>(&params)?;
        let state = State {
            q: [0.0; WAGON_DOF],
            v: [0.0; WAGON_DOF],
            a: [0.0; WAGON_DOF],
            elements: ElementState::default(),
            friction: [[StickSlipState::default(); 2]; WHEELS],
            lateral_prev_n: [[0.0; 2]; WHEELS],
            law: params.friction,
            speed_mps: params.speed_mps,
            distance_m: params.start_m,
            step: 0,
            paused: false,
        };
        let mut sim = Self {
            params,
            alignment,
            table: table.clone(),
            laws,
            initial: (state, *track.state()),
            track,
            inverse_mass,
            conditions,
            statics: [StaticContact::default(); WHEELS],
            static_load_n: [0.0; WHEELS],
            start: StaticStart::Free,
            state,
            output: StepOutput::default(),
            fault: None,
        };
        // NOTE: after the statics: the check needs the static wheel loads.
        equilibrium::settle(&mut sim)?;
        sim.check_stability()?;
        sim.initial = (sim.state, *sim.track.state());
        sim.write_output(false);
        Ok(sim)
    }

    /// The parameters in force at construction (commands change speed and friction in
    /// the state, not here).
    pub fn params(&self) -> &SimParams {
        &self.params
    }

    /// The output of the last step (of the static equilibrium before the first).
    pub fn output(&self) -> &StepOutput {
        &self.output
    }

    /// How the run starts: from the full static equilibrium or with the wheelsets'
    /// guidance released ([`StaticStart`]).
    pub fn static_start(&self) -> StaticStart {
        self.start
    }

    /// The wagon's state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The track.
    pub fn track(&self) -> &ModalTrack<MODES, SUPPORTS> {
        &self.track
    }

    /// The alignment.
    pub fn alignment(&self) -> &Alignment {
        &self.alignment
    }

    /// Each wheel's static vertical load at the start (N), wheel order 1L, 1R, 2L, …: the
    /// divisor of the creep force factor and saturation value.
    pub fn static_wheel_loads_n(&self) -> &[f64; WHEELS] {
        &self.static_load_n
    }

    /// The fault that stopped the run, if any.
    pub fn fault(&self) -> Option<StepError> {
        self.fault
    }

    /// Applies a command before the next step. Commands are valid by construction.
    pub fn apply(&mut self, command: Command) {
        match command.kind() {
            CommandKind::Speed { speed_mps } => self.state.speed_mps = speed_mps,
            CommandKind::Friction {
                mu_static,
                mu_kinetic,
            } => self.state.law = self.state.law.with_coefficients(mu_static, mu_kinetic),
            CommandKind::Pause => self.state.paused = true,
            CommandKind::Resume => self.state.paused = false,
        }
    }

    /// Moves wagon DOF `dof` by `by_m_or_rad` (m or rad) from where it is, between steps:
    /// the initial condition of free-vibration and stability studies (a wheelset offset
    /// laterally on straight track, say). Velocities are kept. The next step's predictor
    /// still uses the last acceleration; the mismatch is one step's worth of force, far
    /// below the disturbance itself.
    pub fn displace(&mut self, dof: DofIndex, by_m_or_rad: f64) {
        self.state.q[dof.get()] += by_m_or_rad;
    }

    /// Returns to the state at construction (the static equilibrium) and clears a fault.
    pub fn reset(&mut self) {
        self.state = self.initial.0;
        // NOTE: a step that faulted may have left the track predicted with loads pending.
        self.track.reset();
        *self.track.state_mut() = self.initial.1;
        self.fault = None;
        self.write_output(false);
    }

    /// A hash of the bit pattern of every state variable, FNV-1a-64 ([`StateHasher`]), NaN
    /// payloads canonicalised: the wagon's [`State`] (displacements, velocities,
    /// accelerations, friction sliders, contact states, friction law, speed, distance,
    /// step counter, pause), the track's [`TrackState`] (modal state, window position and
    /// jump count) and the fault, if any.
    ///
    /// The fault is hashed because it is state: a faulted simulation refuses to step, so
    /// two runs that differ only in it go on differently. Not hashed: the last
    /// [`StepOutput`], which no later step reads (it is recomputed every step), and what
    /// `new()` derives from the configuration (the snapshot's configuration hash covers
    /// that).
    pub fn state_hash(&self) -> u64 {
        let mut h = StateHasher::new();
        self.state.hash_into(&mut h);
        state::hash_track(self.track.state(), &mut h);
        state::hash_fault(self.fault.as_ref(), &mut h);
        h.finish()
    }

    /// Every explicit term against the step (`stability` module): the wagon's elements and
    /// contacts, and the Hertz contact against the rail's modal mass.
    fn check_stability(&self) -> Result<(), ConfigError> {
        let h = self.params.step_s;
        let rail = self.hertz_on_rail_ratio();
        if rail.ratio.is_nan() || rail.ratio >= HERTZ_ON_RAIL_LIMIT {
            return Err(ConfigError::StepTooLarge {
                step_s: h,
                term: rail.term,
                dof: None,
                ratio: rail.ratio,
                limit: HERTZ_ON_RAIL_LIMIT,
                largest_step_s: rail.largest_step_s(h, HERTZ_ON_RAIL_LIMIT),
            });
        }
        let [elements, creep] = self.explicit_ratios();
        if elements.ratio.is_nan() || elements.ratio >= RATIO_LIMIT {
            return Err(ConfigError::StepTooLarge {
                step_s: h,
                term: elements.term,
                dof: elements.dof,
                ratio: elements.ratio,
                limit: RATIO_LIMIT,
                largest_step_s: elements.largest_step_s(h, RATIO_LIMIT),
            });
        }
        if creep.ratio.is_nan() || creep.ratio >= RATIO_LIMIT {
            // The damping part scales as h/V, the stiffness part as h²: the lowest speed
            // is where the damping part fits beside the stiffness part.
            let damping = creep.ratio - creep.stiffness_part;
            let room = RATIO_LIMIT - creep.stiffness_part;
            let speed = self.state.speed_mps;
            let lowest_mps = if room > 0.0 && damping > 0.0 {
                speed * damping / room
            } else {
                f64::INFINITY
            };
            return Err(ConfigError::SpeedTooLow {
                speed_mps: speed,
                step_s: h,
                lowest_mps,
                largest_step_s: creep.largest_step_s(h, RATIO_LIMIT),
            });
        }
        Ok(())
    }

    /// ρ of a wheel's Hertz contact against the rail's effective modal mass at a point,
    /// ρA·L_w/MODES (the mass one mode's half-wave carries), at twice the largest static
    /// wheel load (the dynamic peaks of the paper's curves, flange contact on the 240 m
    /// curve, stay below it) on the stiffest point of the table (the tread's Hertz constant
    /// at the centre would pass steps at which a flange contact rings): ρ = (h·ω)²/4.
    fn hertz_on_rail_ratio(&self) -> TermRatio {
        let h = self.params.step_s;
        let rail = &self.params.track.rail;
        let window_m = self.track.window_length_m();
        let rail_mass_kg = rail.density_kg_m3 * rail.area_m2 * window_m / MODES as f64;
        let peak_load_n = 2.0 * self.static_load_n.iter().fold(0.0_f64, |m, &x| m.max(x));
        let g = self.laws.stiffest_approach_m_per_n23();
        let stiffness = 1.5 * libm::cbrt(peak_load_n) / g;
        let h_omega = h * libm::sqrt(stiffness / rail_mass_kg);
        let ratio = 0.25 * h_omega * h_omega;
        TermRatio {
            term: ExplicitTerm::HertzOnRail,
            ratio,
            stiffness_part: ratio,
            dof: None,
        }
    }
}

/// The running constants of the contacts: nominal radius from the table at zero shift (so
/// that a centred wheelset rolls free of longitudinal creep), half contact spacing from
/// the wagon, G from the steel.
fn contact_conditions(
    params: &SimParams,
    table: &ContactTable,
) -> Result<ContactConditions, ConfigError> {
    let centre = table.at(Side::Left, 0.0)?;
    let r0 = centre
        .rigid()
        .map_or(params.wagon.wheelset.wheel_radius_m, |p| p.rolling_radius_m);
    // The wheels reach the flange and a little beyond; the table must cover that.
    let required_m = 0.015;
    let covered_m = table.grid().max_shift_m();
    if covered_m < required_m {
        return Err(ConfigError::TableRange {
            covered_m,
            required_m,
        });
    }
    Ok(ContactConditions {
        speed_mps: params.speed_mps,
        inverse_speed_s_per_m: 1.0 / params.speed_mps,
        nominal_spin_rad_s: params.speed_mps / r0,
        curvature_per_m: 0.0,
        nominal_radius_m: r0,
        half_contact_spacing_m: params.wagon.wheelset.contact_half_spacing_m,
        shear_modulus_pa: params.elastic.shear_modulus_pa(),
        gamma_h_s: 0.5 * params.step_s,
        roll_shift_radius_m: r0,
    })
}

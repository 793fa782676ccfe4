//! The per-contact stick–slip rule of the paper, and a smooth falling-friction law as a
//! selectable alternative.
//!
//! # Law 1: stick–slip with static and kinetic friction ([`FrictionLaw::StickSlip`])
//!
//! Source: the paper, §2 and Figure 1 ("before the creep saturation point μs Nc … after
//! the saturation point, the wheel slides on the rail and the friction force will be
//! μk Nc"), §4.3 (the wheel keeps slipping while "the calculated creep force is still
//! larger than the static friction force"); docs/models.md §3.3.
//!
//! With the linear Kalker forces F_lin = (Fx, Fy, Mz) of [`super::kalker`], the normal force
//! N, and the *stick force* F_stick = Johnson–Vermeulen saturation of F_lin at μs
//! ([`super::saturation`]), u = |F_lin|/(μs N):
//!
//! | state now | u < 3·μk/μs                     | 3·μk/μs ≤ u < 3   | u ≥ 3                    |
//! |-----------|---------------------------------|-------------------|--------------------------|
//! | Stick     | Stick, force F_stick            | Stick, F_stick    | → Slip (StickToSlip), F_slide |
//! | Slip      | → Stick (SlipToStick), F_stick  | Slip, F_slide     | Slip, F_slide            |
//!
//! F_slide = (μk N/|F_lin|)·F_lin: magnitude μk N, directed along the linear creep force,
//! which opposes the slip.
//!
//! - **Onset (the paper).** A sticking contact starts to slide when the creep force
//!   computed as for sticking reaches μs N (u ≥ 3 at μs): the paper's saturation point.
//! - **Re-adhesion (docs/models.md §3.3, option (a)).** The paper states only the onset.
//!   A sliding contact adheres again when the same linear creep force would no longer
//!   saturate at the friction that now acts, μk: |F_lin| < 3·μk·N, i.e. the creepage has
//!   fallen below the full-slip creepage of the kinetic coefficient, so an adhesion zone
//!   reappears at the patch's leading edge. A reversal of the slip passes through
//!   F_lin = 0 and re-sticks too. The band 3·μk/μs ≤ u < 3 is the hysteresis of the
//!   static/kinetic drop: a contact inside it keeps the state it had. Testing both switches
//!   at u = 3 instead makes a contact that hovers at saturation switch on every other
//!   step, so the count of onsets grows as the step shrinks; with the band, a cycle has
//!   to carry the creepage across a finite interval, and its count converges with h.
//! - **The force drop** μs N → μk N at onset is what releases the wheelset and rail
//!   flexibilities, lets the creepage fall and the wheel re-stick, and so drives the cycle.
//!   On re-adhesion the force returns to F_stick (JV at μs), between 0.98·μs N and μk N for
//!   the paper's μk/μs = 0.73.
//! - **Direction.** Along F_lin rather than exactly against the slip-velocity vector
//!   (they differ when C11 ≠ C22 or with spin). This is the direction JV saturation keeps,
//!   so at a switch only the magnitude jumps (μs N ↔ μk N), never the direction.
//!   `slip_velocity_mps` is not used by this law.
//! - **Moment.** Mz is scaled like Fx and Fy, by μk N/|F_lin| while sliding (as JV's ε,
//!   see [`super::saturation`]).
//! - **Threshold exactness.** u ≥ 3 is tested on the same floating-point u that
//!   [`super::saturation::saturate`] uses, so "saturated" and "slides" never disagree.
//!
//! # Law 2: falling friction ([`FrictionLaw::FallingFriction`])
//!
//! μ(w) = μk + (μs − μk)·exp(−B w), with w the slip-velocity magnitude in m/s and the decay
//! B in s/m. This is Polach's form μ = μs((1 − A)e^{−Bw} + A) with A = μk/μs (Polach 2005;
//! docs/models.md §3.3, option (b)). The force is JV saturation at μ(w). It has no
//! discrete state, so it gives smooth forces for step-size convergence studies; stick or
//! slip is only reported, as JV u ≥ 3 at μ(w), and transitions are reported when that
//! changes between updates. B defaults to [`DEFAULT_DECAY_S_PER_M`] = 0.4 s/m, the middle
//! of the 0.2–0.6 s/m range of docs/models.md §3.3 (Polach's wet and dry values are 0.2
//! and 0.6 s/m). μ(0) = μs, μ(w → ∞) = μk, and μ decreases monotonically in w.
//!
//! # Loss of contact
//!
//! N ≤ 0: zero force and moment, the state resets to Stick (a wheel that lands again
//! starts adhering, and must reach μs N again to slide), and no transition is reported,
//! since no re-adhesion happened. A NaN normal force yields NaN forces for the step guard.
//!
//! # Units and conventions
//!
//! μ dimensionless, N and forces in N, Mz in N m, slip velocity in m/s, B in s/m. Frame and
//! signs as in [`super::kalker`] (forces on the wheel).

use libm::exp;

use super::kalker::CreepForces;
use super::saturation::{saturate, saturates};
use crate::{ParamError, ValidRange};

/// Default decay B of the falling-friction law, in s/m: the middle of the 0.2–0.6 s/m range
/// of docs/models.md §3.3 (Polach 2005).
pub const DEFAULT_DECAY_S_PER_M: f64 = 0.4;

/// The tangential friction law of a wheel–rail contact.
///
/// Build with [`FrictionLaw::new_stick_slip`] or [`FrictionLaw::new_falling`]; a value
/// from elsewhere (a deserialised scenario) goes through [`FrictionLaw::validated`].
/// [`StickSlipState::update`] never panics on an unvalidated law, but its forces are then
/// meaningless.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum FrictionLaw {
    /// The paper's rule: JV at μs while sticking, μk N while sliding (module doc, law 1).
    StickSlip {
        /// μs, static friction coefficient, dimensionless; the paper's case uses 0.3.
        mu_static: f64,
        /// μk, kinetic friction coefficient, dimensionless, 0 < μk ≤ μs; the paper's case
        /// uses 0.22.
        mu_kinetic: f64,
    },
    /// Smooth μ(w) = μk + (μs − μk) exp(−B w), then JV saturation (module doc, law 2).
    FallingFriction {
        /// μs = μ(0), dimensionless.
        mu_static: f64,
        /// μk = μ(∞), dimensionless, 0 < μk ≤ μs.
        mu_kinetic: f64,
        /// B, decay of μ with slip velocity, in s/m, ≥ 0; default
        /// [`DEFAULT_DECAY_S_PER_M`], typical 0.2–0.6.
        decay_s_per_m: f64,
    },
}

impl FrictionLaw {
    /// The paper's stick–slip law with μs = `mu_static` and μk = `mu_kinetic`
    /// (dimensionless).
    ///
    /// # Errors
    ///
    /// [`ParamError`] named `friction.mu_static` unless μs is finite and > 0, and
    /// `friction.mu_kinetic` unless 0 < μk ≤ μs.
    ///
    /// # Example
    ///
    /// ```
    /// use railslip_core::contact::stick_slip::FrictionLaw;
    /// let paper = FrictionLaw::new_stick_slip(0.3, 0.22)?;
    /// assert_eq!(paper.mu_kinetic(), 0.22);
    /// assert!(FrictionLaw::new_stick_slip(0.22, 0.3).is_err()); // μk > μs
    /// # Ok::<(), railslip_core::ParamError>(())
    /// ```
    pub fn new_stick_slip(mu_static: f64, mu_kinetic: f64) -> Result<Self, ParamError> {
        Self::StickSlip {
            mu_static,
            mu_kinetic,
        }
        .validated()
    }

    /// The falling-friction law with μs, μk (dimensionless) and decay B in s/m.
    ///
    /// # Errors
    ///
    /// As [`new_stick_slip`](Self::new_stick_slip), and `friction.decay_s_per_m` unless B
    /// is finite and ≥ 0.
    ///
    /// # Example
    ///
    /// ```
    /// use railslip_core::contact::stick_slip::{FrictionLaw, DEFAULT_DECAY_S_PER_M};
    /// let law = FrictionLaw::new_falling(0.3, 0.22, DEFAULT_DECAY_S_PER_M)?;
    /// assert_eq!(law.mu_static(), 0.3);
    /// assert!(FrictionLaw::new_falling(0.3, 0.22, -0.1).is_err());
    /// # Ok::<(), railslip_core::ParamError>(())
    /// ```
    pub fn new_falling(
        mu_static: f64,
        mu_kinetic: f64,
        decay_s_per_m: f64,
    ) -> Result<Self, ParamError> {
        Self::FallingFriction {
            mu_static,
            mu_kinetic,
            decay_s_per_m,
        }
        .validated()
    }

    /// `self` if its parameters are valid (see the constructors).
    ///
    /// # Errors
    ///
    /// The first invalid parameter, as in [`new_falling`](Self::new_falling).
    pub fn validated(self) -> Result<Self, ParamError> {
        let mu_s = ParamError::positive("friction.mu_static", self.mu_static())?;
        let kinetic_range = ValidRange {
            min: 0.0,
            max: mu_s,
            min_inclusive: false,
            max_inclusive: true,
        };
        ParamError::check("friction.mu_kinetic", self.mu_kinetic(), kinetic_range)?;
        if let Self::FallingFriction { decay_s_per_m, .. } = self {
            ParamError::check(
                "friction.decay_s_per_m",
                decay_s_per_m,
                ValidRange::NON_NEGATIVE,
            )?;
        }
        Ok(self)
    }

    /// μs, dimensionless: the saturation coefficient of both laws.
    pub fn mu_static(&self) -> f64 {
        match *self {
            Self::StickSlip { mu_static, .. } | Self::FallingFriction { mu_static, .. } => {
                mu_static
            }
        }
    }

    /// μk, dimensionless: the sliding coefficient, or the w → ∞ limit of the falling law.
    pub fn mu_kinetic(&self) -> f64 {
        match *self {
            Self::StickSlip { mu_kinetic, .. } | Self::FallingFriction { mu_kinetic, .. } => {
                mu_kinetic
            }
        }
    }

    /// The same law with new coefficients μs, μk (the falling law keeps its decay). The
    /// caller has validated them (a friction command is valid by construction).
    pub fn with_coefficients(self, mu_static: f64, mu_kinetic: f64) -> Self {
        match self {
            Self::StickSlip { .. } => Self::StickSlip {
                mu_static,
                mu_kinetic,
            },
            Self::FallingFriction { decay_s_per_m, .. } => Self::FallingFriction {
                mu_static,
                mu_kinetic,
                decay_s_per_m,
            },
        }
    }
}

/// μ(w) = μk + (μs − μk)·exp(−B·|w|), dimensionless: the falling-friction law in Polach's
/// form with A = μk/μs (docs/models.md §3.3). `decay_s_per_m` is B in s/m and
/// `slip_velocity_mps` is w in m/s (its sign is ignored).
///
/// # Example
///
/// ```
/// use railslip_core::contact::stick_slip::falling_friction_mu;
/// assert_eq!(falling_friction_mu(0.3, 0.22, 0.4, 0.0), 0.3); // μ(0) = μs
/// // At B·w = ln 2 half of μs − μk is left.
/// let w = core::f64::consts::LN_2 / 0.4;
/// assert!((falling_friction_mu(0.3, 0.22, 0.4, w) - 0.26).abs() < 1e-12);
/// ```
pub fn falling_friction_mu(
    mu_static: f64,
    mu_kinetic: f64,
    decay_s_per_m: f64,
    slip_velocity_mps: f64,
) -> f64 {
    mu_kinetic + (mu_static - mu_kinetic) * exp(-decay_s_per_m * slip_velocity_mps.abs())
}

/// Whether a contact adheres or slides.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Adhesion {
    /// Sticking: the force is the JV-saturated creep force, below μs N.
    #[default]
    Stick,
    /// Sliding: the force is μk N (stick–slip law), or JV has saturated at μ(w) (falling
    /// law).
    Slip,
}

/// A change of [`Adhesion`] within one update.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Transition {
    /// The stick force reached μs N: the wheel starts to slide.
    StickToSlip,
    /// The linear creep force fell below 3·μk N (module doc): the wheel adheres again.
    SlipToStick,
}

/// The per-contact state of the stick–slip rule: part of the simulation state (snapshot,
/// hash). Default: [`Adhesion::Stick`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct StickSlipState {
    /// Adhesion after the last update.
    pub adhesion: Adhesion,
}

/// The tangential contact force of one update and how it arose.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TangentialForce {
    /// Fx, Fy in N and Mz in N m applied to the wheel (module-doc frame).
    pub forces: CreepForces,
    /// Adhesion after this update.
    pub adhesion: Adhesion,
    /// The switch that happened in this update, if any.
    pub transition: Option<Transition>,
    /// μs N in N: the paper's "saturation value" (before division by the static wheel
    /// load). 0 without contact.
    pub saturation_n: f64,
    /// The friction coefficient that bounded the force in this update, dimensionless: μs
    /// (sticking) or μk (sliding) for the stick–slip law, μ(w) for the falling law; μs
    /// without contact.
    pub mu: f64,
    /// The factor the linear forces were multiplied by, `forces = scale · linear`,
    /// dimensionless in [0, 1]: JV's ε while sticking, μk N/|F_lin| while sliding, 0 without
    /// contact. The equivalent single contact of a two-point wheel applies it to each point
    /// (`super::equivalent`).
    pub scale: f64,
}

impl StickSlipState {
    /// Applies `law` to the linear Kalker forces `linear` at normal force `normal_n` (N) and
    /// slip-velocity magnitude `slip_velocity_mps` (m/s; used by the falling law only), and
    /// advances the state. Fixed cost, no iteration, no panics.
    ///
    /// # Example
    ///
    /// ```
    /// use railslip_core::contact::kalker::CreepForces;
    /// use railslip_core::contact::stick_slip::{
    ///     Adhesion, FrictionLaw, StickSlipState, Transition,
    /// };
    /// let law = FrictionLaw::new_stick_slip(0.3, 0.22)?;
    /// let mut state = StickSlipState::default();
    /// let n = 100_000.0;
    /// // |F_lin| = 3.3 μs N: the JV force has reached μs N, so the wheel slides at μk N.
    /// let linear = CreepForces { fx_n: -100_000.0, fy_n: 0.0, mz_n_m: 0.0 };
    /// let t = state.update(&law, linear, n, 0.05);
    /// assert_eq!((t.adhesion, t.transition), (Adhesion::Slip, Some(Transition::StickToSlip)));
    /// assert!((t.forces.fx_n + 0.22 * n).abs() < 1e-9);
    /// // Creepage falls: the stick force drops below μs N and the wheel adheres again.
    /// let linear = CreepForces { fx_n: -30_000.0, fy_n: 0.0, mz_n_m: 0.0 };
    /// let t = state.update(&law, linear, n, 0.0);
    /// assert_eq!(t.transition, Some(Transition::SlipToStick));
    /// # Ok::<(), railslip_core::ParamError>(())
    /// ```
    pub fn update(
        &mut self,
        law: &FrictionLaw,
        linear: CreepForces,
        normal_n: f64,
        slip_velocity_mps: f64,
    ) -> TangentialForce {
        let mu_s = law.mu_static();
        // NOTE: `<=` so that a NaN normal force takes the contact branch and its NaN reaches
        // the output, where the step guard detects it.
        if normal_n <= 0.0 {
            self.adhesion = Adhesion::Stick;
            return TangentialForce {
                forces: CreepForces::ZERO,
                adhesion: Adhesion::Stick,
                transition: None,
                saturation_n: 0.0,
                mu: mu_s,
                scale: 0.0,
            };
        }
        let (forces, scale, adhesion, mu) = match *law {
            FrictionLaw::StickSlip {
                mu_static,
                mu_kinetic,
            } => {
                // The creep force computed as for sticking, from the current creepages.
                let stick = saturate(linear, mu_static, normal_n);
                let slides = match self.adhesion {
                    // Onset: the stick force reaches μs N.
                    Adhesion::Stick => stick.saturated,
                    // Re-adhesion only once the linear force would not saturate at μk.
                    Adhesion::Slip => stick.saturated || saturates(linear, mu_kinetic, normal_n),
                };
                if slides {
                    let scale = sliding_scale(linear, mu_kinetic * normal_n);
                    (linear.scaled(scale), scale, Adhesion::Slip, mu_kinetic)
                } else {
                    (stick.forces, stick.ratio, Adhesion::Stick, mu_static)
                }
            }
            FrictionLaw::FallingFriction {
                mu_static,
                mu_kinetic,
                decay_s_per_m,
            } => {
                let mu =
                    falling_friction_mu(mu_static, mu_kinetic, decay_s_per_m, slip_velocity_mps);
                let s = saturate(linear, mu, normal_n);
                let adhesion = if s.saturated {
                    Adhesion::Slip
                } else {
                    Adhesion::Stick
                };
                (s.forces, s.ratio, adhesion, mu)
            }
        };
        let transition = match (self.adhesion, adhesion) {
            (Adhesion::Stick, Adhesion::Slip) => Some(Transition::StickToSlip),
            (Adhesion::Slip, Adhesion::Stick) => Some(Transition::SlipToStick),
            _ => None,
        };
        self.adhesion = adhesion;
        TangentialForce {
            forces,
            adhesion,
            transition,
            saturation_n: mu_s * normal_n,
            mu,
            scale,
        }
    }
}

/// The factor that rescales `linear` to the sliding force of resultant `limit_n` (N),
/// moment alike.
fn sliding_scale(linear: CreepForces, limit_n: f64) -> f64 {
    let f = linear.tangential_n();
    // Only reached with u ≥ 3, so f > 0; the guard keeps a degenerate call free of 0/0.
    if f > 0.0 { limit_n / f } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    // NOTE: binary-exact μs, μk and N, so that u = 3 is hit exactly in the threshold tests.
    const MU_S: f64 = 0.375;
    const MU_K: f64 = 0.25;
    const N: f64 = 80_000.0;

    fn law() -> FrictionLaw {
        FrictionLaw::new_stick_slip(MU_S, MU_K).unwrap()
    }

    /// Linear forces with resultant u·μs·N at angle `angle_rad`, and a moment.
    fn at_u(u: f64, angle_rad: f64) -> CreepForces {
        let f = u * MU_S * N;
        CreepForces {
            fx_n: f * libm::cos(angle_rad),
            fy_n: f * libm::sin(angle_rad),
            mz_n_m: -0.02 * f,
        }
    }

    fn slipping() -> StickSlipState {
        StickSlipState {
            adhesion: Adhesion::Slip,
        }
    }

    #[test]
    fn default_state_is_stick() {
        assert_eq!(StickSlipState::default().adhesion, Adhesion::Stick);
    }

    /// Below μs N a sticking contact stays stuck, with exactly the JV force at μs.
    #[test]
    fn stick_stays_stick_below_saturation() {
        let mut st = StickSlipState::default();
        for k in 0..3000 {
            let u = k as f64 * 1e-3; // 0 … 2.999
            let lin = at_u(u, 0.8);
            let t = st.update(&law(), lin, N, 0.0);
            assert_eq!((t.adhesion, t.transition), (Adhesion::Stick, None), "u={u}");
            assert_eq!(t.forces, saturate(lin, MU_S, N).forces);
            assert!(t.forces.tangential_n() < MU_S * N);
            assert_eq!((t.saturation_n, t.mu), (MU_S * N, MU_S));
        }
    }

    /// Stick → slip exactly when the saturated force reaches μs N: u = 3 − 1 ulp sticks,
    /// u = 3 slides.
    #[test]
    fn stick_to_slip_exactly_at_saturation() {
        let just_below = f64::from_bits(3.0f64.to_bits() - 1);
        let lin = CreepForces {
            fx_n: -just_below * MU_S * N,
            fy_n: 0.0,
            mz_n_m: 0.0,
        };
        let mut st = StickSlipState::default();
        let t = st.update(&law(), lin, N, 0.0);
        assert_eq!((t.adhesion, t.transition), (Adhesion::Stick, None));
        assert!(!saturate(lin, MU_S, N).saturated);
        let lin = CreepForces {
            fx_n: -3.0 * MU_S * N,
            fy_n: 0.0,
            mz_n_m: 0.0,
        };
        assert!(saturate(lin, MU_S, N).saturated);
        let t = st.update(&law(), lin, N, 0.0);
        assert_eq!(t.adhesion, Adhesion::Slip);
        assert_eq!(t.transition, Some(Transition::StickToSlip));
        assert_eq!(t.mu, MU_K);
    }

    /// Sliding force: magnitude μk N (1e-12), along the linear force (cross product 0, dot
    /// > 0), hence opposite the slip; Mz scaled by the same μk N/|F_lin|.
    #[test]
    fn sliding_force_is_mu_k_n_along_linear_force() {
        for angle in [0.0, 0.5, 2.0, -2.5] {
            let lin = at_u(4.0, angle);
            let t = StickSlipState::default().update(&law(), lin, N, 0.1);
            let f = t.forces;
            assert!((f.tangential_n() / (MU_K * N) - 1.0).abs() < 1e-12);
            let cross = lin.fx_n * f.fy_n - lin.fy_n * f.fx_n;
            let dot = lin.fx_n * f.fx_n + lin.fy_n * f.fy_n;
            assert!(cross.abs() < 1e-12 * lin.tangential_n() * f.tangential_n() && dot > 0.0);
            let scale = MU_K * N / lin.tangential_n();
            assert!((f.mz_n_m - scale * lin.mz_n_m).abs() < 1e-12 * lin.mz_n_m.abs());
        }
        // Opposite the slip: a positive longitudinal creepage (isotropic, no spin) has a
        // negative linear force, so the sliding force is negative too.
        let lin = CreepForces {
            fx_n: -5.0 * MU_S * N,
            fy_n: 0.0,
            mz_n_m: 0.0,
        };
        let t = StickSlipState::default().update(&law(), lin, N, 0.2);
        assert!((t.forces.fx_n + MU_K * N).abs() < 1e-9);
    }

    /// While sliding, the wheel stays sliding as long as the force computed as for
    /// sticking is at μs N (u ≥ 3), even though the applied force μk N is below μs N.
    #[test]
    fn slip_stays_slip_while_stick_force_at_mu_s_n() {
        let mut st = slipping();
        for u in [3.0, 3.0001, 5.0, 100.0, 3.0] {
            let t = st.update(&law(), at_u(u, 1.0), N, 0.3);
            assert_eq!((t.adhesion, t.transition), (Adhesion::Slip, None), "u={u}");
            assert!(t.forces.tangential_n() < MU_S * N);
            assert!((t.forces.tangential_n() / (MU_K * N) - 1.0).abs() < 1e-12);
        }
    }

    /// Slip → stick once the linear force falls below 3·μk N (u < 3·μk/μs = 2 here); the
    /// force is then the JV force at μs.
    #[test]
    fn slip_to_stick_when_linear_force_falls_below_kinetic_saturation() {
        for u in [1.9999, 1.0, 0.5, 0.0] {
            let mut st = slipping();
            let lin = at_u(u, -0.3);
            let t = st.update(&law(), lin, N, 0.0);
            assert_eq!(t.adhesion, Adhesion::Stick, "u={u}");
            assert_eq!(t.transition, Some(Transition::SlipToStick));
            assert_eq!(t.forces, saturate(lin, MU_S, N).forces);
            assert_eq!(st.adhesion, Adhesion::Stick);
        }
    }

    /// Inside the band 3·μk/μs ≤ u < 3 each state holds: a sliding contact slides on at
    /// μk N, a sticking one sticks at the JV force.
    #[test]
    fn hysteresis_band_keeps_either_state() {
        for u in [2.0, 2.5, 2.9999] {
            let mut sliding = slipping();
            let t = sliding.update(&law(), at_u(u, 0.4), N, 0.1);
            assert_eq!((t.adhesion, t.transition), (Adhesion::Slip, None), "u={u}");
            assert!((t.forces.tangential_n() / (MU_K * N) - 1.0).abs() < 1e-12);
            let mut sticking = StickSlipState::default();
            let lin = at_u(u, 0.4);
            let t = sticking.update(&law(), lin, N, 0.0);
            assert_eq!((t.adhesion, t.transition), (Adhesion::Stick, None), "u={u}");
            assert_eq!(t.forces, saturate(lin, MU_S, N).forces);
        }
    }

    /// The count of onsets does not depend on how finely a cycle is sampled: a creepage
    /// oscillating from u = 1 to u = 4 and back gives one onset per cycle at any sampling,
    /// even with a small superposed ripple around u = 3 that the single-threshold rule
    /// would count on every crossing.
    #[test]
    fn onsets_per_cycle_independent_of_sampling() {
        for samples_per_cycle in [40, 400, 4000] {
            let mut st = StickSlipState::default();
            let mut onsets = 0;
            let cycles = 5;
            for i in 0..cycles * samples_per_cycle {
                let phase = 2.0 * core::f64::consts::PI * i as f64 / samples_per_cycle as f64;
                let ripple = 0.05 * libm::sin(37.0 * phase);
                let u = 2.5 - 1.5 * libm::cos(phase) + ripple;
                let t = st.update(&law(), at_u(u, 0.1), N, 0.0);
                if t.transition == Some(Transition::StickToSlip) {
                    onsets += 1;
                }
            }
            assert_eq!(onsets, cycles, "{samples_per_cycle} samples per cycle");
        }
    }

    /// A full cycle (u ramps 0 → 4 → 0): exactly one StickToSlip at the first u ≥ 3 and one
    /// SlipToStick at the first u < 3·μk/μs = 2 after it; the force drops from just below μs N to
    /// μk N at the switch and jumps back to the JV value on re-sticking.
    #[test]
    fn full_cycle_has_two_transitions() {
        let mut st = StickSlipState::default();
        let ramp = (0..=400).chain((0..400).rev()).map(|k| k as f64 * 0.01);
        let mut events = Vec::new();
        let mut prev = 0.0;
        for (i, u) in ramp.enumerate() {
            let t = st.update(&law(), at_u(u, 0.2), N, 0.0);
            if let Some(tr) = t.transition {
                events.push((i, u, tr, prev, t.forces.tangential_n()));
            }
            prev = t.forces.tangential_n();
        }
        assert_eq!(events.len(), 2, "{events:?}");
        let (_, u_up, tr, before, after) = events[0];
        assert_eq!(tr, Transition::StickToSlip);
        assert!((3.0..=3.01).contains(&u_up), "u_up={u_up}");
        assert!(before < MU_S * N && before > 0.999 * MU_S * N);
        assert!((after / (MU_K * N) - 1.0).abs() < 1e-12);
        let (_, u_down, tr, before, after) = events[1];
        assert_eq!(tr, Transition::SlipToStick);
        assert!((1.98..=2.0).contains(&u_down), "u_down={u_down}");
        assert!((before / (MU_K * N) - 1.0).abs() < 1e-12 && after > before);
    }

    /// Loss of contact (N ≤ 0) resets to stick with zero force and no transition; the next
    /// contact starts from stick. A NaN normal force gives NaN forces and no switch.
    #[test]
    fn loss_of_contact_resets_to_stick() {
        for n in [0.0, -5.0] {
            let mut st = slipping();
            let t = st.update(&law(), at_u(10.0, 0.0), n, 1.0);
            assert_eq!(t.forces, CreepForces::ZERO);
            assert_eq!((t.adhesion, t.transition), (Adhesion::Stick, None));
            assert_eq!((t.saturation_n, st.adhesion), (0.0, Adhesion::Stick));
            let t = st.update(&law(), at_u(1.0, 0.0), N, 0.0);
            assert_eq!((t.adhesion, t.transition), (Adhesion::Stick, None));
        }
        let mut st = StickSlipState::default();
        let t = st.update(&law(), at_u(1.0, 0.0), f64::NAN, 0.0);
        assert!(t.forces.fx_n.is_nan(), "NaN must reach the guard");
        assert_eq!(
            (t.adhesion, t.transition),
            (Adhesion::Stick, None),
            "and switch nothing"
        );
    }

    /// Falling law: μ(0) = μs exactly, μ(w) → μk (1e-12 at w = 1e3 m/s), monotone
    /// decreasing over a dense sweep, Polach's form with A = μk/μs (1e-15), B = 0 is
    /// constant μs, and the sign of w is ignored.
    #[test]
    fn falling_mu_shape() {
        let (s, k, b) = (0.3, 0.22, DEFAULT_DECAY_S_PER_M);
        assert_eq!(falling_friction_mu(s, k, b, 0.0), s);
        assert!((falling_friction_mu(s, k, b, 1e3) - k).abs() < 1e-12);
        assert_eq!(falling_friction_mu(s, k, b, f64::INFINITY), k);
        let mut prev = f64::INFINITY;
        for i in 0..10_000 {
            let w = i as f64 * 0.01; // 0 … 100 m/s
            let mu = falling_friction_mu(s, k, b, w);
            // Strictly falling while the decrement is above rounding (w ≤ 50 m/s); beyond,
            // the exponential term drops below an ulp of μk and μ may stay equal.
            assert!(mu <= prev && mu <= s && mu >= k, "w={w}");
            if i > 0 && w <= 50.0 {
                assert!(mu < prev, "w={w}");
            }
            let a = k / s;
            let polach = s * ((1.0 - a) * libm::exp(-b * w) + a);
            assert!((mu - polach).abs() < 1e-15);
            assert_eq!(mu, falling_friction_mu(s, k, b, -w));
            prev = mu;
        }
        assert_eq!(falling_friction_mu(s, k, 0.0, 7.0), s);
    }

    /// One `update` input of the falling-law property: linear forces, N, w.
    fn falling_input() -> impl proptest::strategy::Strategy<Value = (CreepForces, f64, f64)> {
        use proptest::strategy::Strategy;
        (
            -1e5..1e5_f64,
            -1e5..1e5_f64,
            -50.0..50.0_f64,
            1e3..1.51e5_f64,
            0.0..5.0_f64,
        )
            .prop_map(|(fx_n, fy_n, mz_n_m, n, w)| (CreepForces { fx_n, fy_n, mz_n_m }, n, w))
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(500))]

        /// Falling law through `update`, over sequences of inputs (state carried from one
        /// to the next): JV at μ(w), never above μs N (rounding allowance 1e-15), stick/slip
        /// reported as JV u ≥ 3 at μ(w), transitions reported on change. Each sequence
        /// starts sticking (no creep force) and ends far past saturation, so it holds at
        /// least one stick → slip transition, which must be reported.
        #[test]
        fn falling_law_force_bounded_and_reported(
            inputs in proptest::collection::vec(falling_input(), 0..100),
        ) {
            let law = FrictionLaw::new_falling(0.3, 0.22, 0.6).unwrap();
            let mut st = StickSlipState::default();
            let stick = (CreepForces::default(), 8e4, 0.0);
            let slip = (CreepForces { fx_n: 1e6, fy_n: 0.0, mz_n_m: 0.0 }, 8e4, 1.0);
            let mut transitions = 0;
            for (lin, n, w) in core::iter::once(stick).chain(inputs).chain([slip]) {
                let before = st.adhesion;
                let t = st.update(&law, lin, n, w);
                let mu = falling_friction_mu(0.3, 0.22, 0.6, w);
                let s = saturate(lin, mu, n);
                proptest::prop_assert_eq!(t.forces, s.forces);
                proptest::prop_assert_eq!(t.mu, mu);
                proptest::prop_assert!(t.forces.tangential_n() <= 0.3 * n * (1.0 + 1e-15));
                proptest::prop_assert_eq!(t.adhesion == Adhesion::Slip, s.saturated);
                proptest::prop_assert_eq!(t.transition.is_some(), before != t.adhesion);
                transitions += usize::from(t.transition.is_some());
            }
            proptest::prop_assert!(transitions > 0);
        }
    }

    /// At zero slip velocity the falling law is plain JV at μs.
    #[test]
    fn falling_law_at_zero_slip_is_jv_at_mu_s() {
        let law = FrictionLaw::new_falling(MU_S, MU_K, 0.4).unwrap();
        let lin = at_u(2.0, 0.0);
        let t = StickSlipState::default().update(&law, lin, N, 0.0);
        assert_eq!(t.forces, saturate(lin, MU_S, N).forces);
    }

    #[test]
    fn invalid_laws_rejected_naming_the_quantity() {
        let name = |r: Result<FrictionLaw, ParamError>| r.unwrap_err().name;
        assert_eq!(
            name(FrictionLaw::new_stick_slip(0.22, 0.3)),
            "friction.mu_kinetic"
        );
        for mu_s in [0.0, -0.3, f64::NAN, f64::INFINITY] {
            assert_eq!(
                name(FrictionLaw::new_stick_slip(mu_s, 0.2)),
                "friction.mu_static"
            );
        }
        for mu_k in [0.0, -0.1, f64::NAN] {
            assert_eq!(
                name(FrictionLaw::new_stick_slip(0.3, mu_k)),
                "friction.mu_kinetic"
            );
        }
        for b in [-0.1, f64::NAN, f64::INFINITY] {
            assert_eq!(
                name(FrictionLaw::new_falling(0.3, 0.22, b)),
                "friction.decay_s_per_m"
            );
        }
        assert_eq!(
            name(FrictionLaw::new_falling(0.3, 0.31, 0.4)),
            "friction.mu_kinetic"
        );
        assert!(FrictionLaw::new_stick_slip(0.3, 0.3).is_ok());
        assert!(FrictionLaw::new_falling(0.3, 0.22, 0.0).is_ok());
        let unchecked = FrictionLaw::StickSlip {
            mu_static: 0.3,
            mu_kinetic: 0.5,
        };
        assert!(unchecked.validated().is_err());
    }
}

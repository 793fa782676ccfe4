//! The inputs that define one curve: lengths, radius, cant and hand.

use core::f64::consts::PI;

use crate::{ParamError, ValidRange};

/// Default cant reference base `b_c`, in m: the lateral distance between the two rails'
/// contact points (or rail-head centres) over which the cant `h` is measured.
///
/// 1.135 m = 1065 mm gauge (the paper's figure, §3) + a 70 mm rail head (AS60 head width,
/// docs/parameters.md §2.1), following docs/parameters.md §1.2 (row "contact-point lateral spacing
/// 2b0") and docs/models.md §7. The alternative [`CANT_BASE_GAUGE_M`] measures cant over the gauge itself;
/// the choice moves the equilibrium cant of the paper's curve from 93 to 87 mm.
pub const DEFAULT_CANT_BASE_M: f64 = 1.135;

/// Cant base equal to the paper's 1065 mm gauge, in m: the other column of docs/models.md §7.
pub const CANT_BASE_GAUGE_M: f64 = 1.065;

/// Which way the curve turns, seen in the direction of increasing `s`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum CurveDirection {
    /// Turns toward +y (counter-clockwise in plan): curvature and heading positive; the right
    /// rail is the outer (high) rail.
    Left,
    /// Turns toward −y (clockwise in plan): curvature and heading negative; the left rail is
    /// the outer (high) rail.
    Right,
}

impl CurveDirection {
    /// +1 for [`Left`](Self::Left), −1 for [`Right`](Self::Right): the sign of the curvature.
    pub const fn sign(self) -> f64 {
        match self {
            Self::Left => 1.0,
            Self::Right => -1.0,
        }
    }
}

/// One curve between two tangents: tangent → clothoid with a linear cant ramp → circular arc
/// → clothoid with a linear cant run-off → tangent.
///
/// All lengths are measured along the track centre line, in m. The entry and exit transitions
/// are equal (the paper's curves are symmetric). See [`CurveParams::paper_240m`] for the
/// paper's case.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct CurveParams {
    /// Tangent track before the entry transition, m, ≥ 0. Paper case: 50 m (railslip's choice,
    /// see [`CurveParams::paper_240m`]).
    pub lead_in_m: f64,
    /// Length of each clothoid transition (and of each cant ramp), m, in [0, π·radius_m]
    /// (a transition turns by `transition_m / (2 radius_m)` rad, at most π/2). 0 joins tangent
    /// and arc directly, with a step in curvature and cant. Paper case: 50 m (§3).
    pub transition_m: f64,
    /// Length of the circular arc at full curvature and full cant, m, ≥ 0. Paper case: 100 m.
    pub arc_m: f64,
    /// Radius of the circular arc, m, > 0. Paper case: 240 m (also 420 m in §4.1).
    pub radius_m: f64,
    /// Cant (superelevation of the outer rail over the inner one) on the arc, m, in
    /// [0, cant_base_m). Paper case: 0.065 m (also 75 and 90 mm in §4.2).
    pub cant_m: f64,
    /// Cant reference base `b_c`, m, > 0: the roll angle is `asin(cant_m / cant_base_m)`.
    /// Default [`DEFAULT_CANT_BASE_M`].
    pub cant_base_m: f64,
    /// Tangent track after the exit transition, m, ≥ 0. Paper case: 50 m (railslip's choice).
    pub lead_out_m: f64,
    /// Which way the curve turns. Paper case: not stated; railslip uses [`CurveDirection::Left`].
    pub direction: CurveDirection,
}

impl CurveParams {
    /// The paper's curve (§3): R = 240 m, 50 m transitions, 100 m arc, 65 mm cant on 1065 mm
    /// gauge, measured over [`DEFAULT_CANT_BASE_M`].
    ///
    /// The paper gives neither the tangents nor the hand. railslip uses 50 m of tangent on
    /// each side (3.6 s at 50 km/h, over three wagon lengths, for the wagon to settle before
    /// the curve and to be seen recovering after it) and a left-hand curve (right rail high);
    /// the mirror case is [`CurveDirection::Right`].
    pub const fn paper_240m() -> Self {
        Self {
            lead_in_m: 50.0,
            transition_m: 50.0,
            arc_m: 100.0,
            radius_m: 240.0,
            cant_m: 0.065,
            cant_base_m: DEFAULT_CANT_BASE_M,
            lead_out_m: 50.0,
            direction: CurveDirection::Left,
        }
    }

    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`ParamError`] named `alignment.<field>` for the first field that is NaN, infinite or
    /// out of its documented range, and `alignment.total_length_m` if the lengths overflow.
    pub fn validate(&self) -> Result<(), ParamError> {
        ParamError::check(
            "alignment.lead_in_m",
            self.lead_in_m,
            ValidRange::NON_NEGATIVE,
        )?;
        ParamError::positive("alignment.radius_m", self.radius_m)?;
        // NOTE: the bound keeps the transition's deflection ≤ π/2, where the Fresnel series in
        // clothoid.rs is accurate to rounding with its fixed term count.
        ParamError::check(
            "alignment.transition_m",
            self.transition_m,
            ValidRange::closed(0.0, PI * self.radius_m),
        )?;
        ParamError::check("alignment.arc_m", self.arc_m, ValidRange::NON_NEGATIVE)?;
        ParamError::check(
            "alignment.lead_out_m",
            self.lead_out_m,
            ValidRange::NON_NEGATIVE,
        )?;
        ParamError::positive("alignment.cant_base_m", self.cant_base_m)?;
        ParamError::check(
            "alignment.cant_m",
            self.cant_m,
            ValidRange::closed_open(0.0, self.cant_base_m),
        )?;
        ParamError::check(
            "alignment.total_length_m",
            self.total_length_m(),
            ValidRange::NON_NEGATIVE,
        )?;
        Ok(())
    }

    /// Sum of the five lengths, m.
    pub fn total_length_m(&self) -> f64 {
        self.lead_in_m + 2.0 * self.transition_m + self.arc_m + self.lead_out_m
    }
}

impl Default for CurveParams {
    /// [`CurveParams::paper_240m`].
    fn default() -> Self {
        Self::paper_240m()
    }
}

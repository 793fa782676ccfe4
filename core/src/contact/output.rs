//! What one wheel's contact reports after a step: its points' forces, creepages and
//! adhesion ([`PointOutput`]) and the wheel's totals in the track frame ([`WheelOutput`]).
//! The contact law (`super::wheel`) fills them; `crate::sim::StepOutput` holds one per wheel.

use super::kalker::Creepage;
use super::stick_slip::Adhesion;

/// One contact point after a step, in its own contact frame: x along the rolling
/// direction, t the lateral tangent of its contact plane, n its normal
/// (`docs/contact-accounting.md`). Forces act on the wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PointOutput {
    /// Whether the contact table has this point at the wheel's shift (it may still be
    /// open: then `normal_n` is 0).
    pub present: bool,
    /// Normal force along the point's normal, N (≥ 0).
    pub normal_n: f64,
    /// Longitudinal creep force, N.
    pub fx_n: f64,
    /// Lateral creep force along the point's lateral tangent, N.
    pub fy_n: f64,
    /// Spin creep moment about the point's normal, N m.
    pub mz_n_m: f64,
    /// Creepages: ξx, ξy dimensionless, φ in 1/m.
    pub creepage: Creepage,
    /// Stick or slip of this point (under the `wheel` saturation rule, the wheel's).
    pub adhesion: Adhesion,
    /// Slip-velocity magnitude V·√(ξx² + ξy²), m/s.
    pub slip_velocity_mps: f64,
    /// Frictional power −V·(Fx·ξx + Fy·ξy + Mz·φ), W (≥ 0): the creep forces' work on the
    /// slip per second, the Tγ wear number times V (Pearce & Sherratt 1991).
    pub frictional_power_w: f64,
    /// This point's creep force factor √(Fx² + Fy²) / static wheel load, dimensionless.
    pub creep_force_factor: f64,
    /// This point's own saturation value μs·N_p / static wheel load, dimensionless.
    pub saturation_value: f64,
    /// Contact angle γ, rad (+ for a contact plane tilted towards the flange).
    pub contact_angle_rad: f64,
    /// Position of the point on the wheel profile, from the flange back, m.
    pub wheel_y_m: f64,
}

/// One wheel's contact after a step. Per-wheel forces are in the track frame of the
/// wheelset (x forward, y left, z up), each point's tangential force resolved into it
/// before the points are combined (`docs/contact-accounting.md`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct WheelOutput {
    /// Sum of the points' normal forces N_tread + N_flange, N (≥ 0): the paper's N_c.
    pub normal_n: f64,
    /// Longitudinal component of the tangential (creep) resultant, N.
    pub fx_n: f64,
    /// Lateral (y, +left) component of the tangential resultant, track frame, N.
    pub fy_n: f64,
    /// Magnitude of the tangential resultant (all three track-frame components), N.
    pub tangential_n: f64,
    /// Total lateral force of the rail on the wheel (creep and normal forces of both
    /// points), track frame, N (+left). Its reaction is the rail's lateral load Y.
    pub lateral_n: f64,
    /// Total vertical force of the rail on the wheel, track frame, N (+up): Q.
    pub vertical_n: f64,
    /// Slip when any point in contact slips (`point` rule), or the equivalent contact's
    /// state (`wheel` rule).
    pub adhesion: Adhesion,
    /// Lateral shift of the wheel relative to its (deflected) rail head, m, +left.
    pub contact_shift_m: f64,
    /// Yaw of the wheel relative to the track's tangent at the step's predicted state
    /// (the angle of attack), rad, + turning left.
    pub yaw_rad: f64,
    /// Creep force factor: `tangential_n` / static wheel load, dimensionless.
    pub creep_force_factor: f64,
    /// Saturation value μs·`normal_n` / static wheel load, dimensionless.
    pub saturation_value: f64,
    /// The tread ([`TREAD`](super::table::TREAD)) and flange ([`FLANGE`](super::table::FLANGE))
    /// points.
    pub points: [PointOutput; 2],
}

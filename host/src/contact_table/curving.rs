//! The rolling-radius difference a rigid bogie needs to curve, and where a table meets it.
//!
//! # Law
//!
//! A bogie whose two wheelsets are held parallel (no warp, no wheelset yaw in the bogie),
//! half a wheelbase `l` either side of its centre, curves on radius `R` in pure creep (no
//! flange force) at the lateral shift `y` where the rolling-radius difference is
//!
//! ```text
//! Δr_req = 2·r0·(b0 + (C22/C11)·l²/b0) / R
//! ```
//!
//! with `r0` the nominal rolling radius, `b0` half the lateral distance between the
//! contact points, and C11, C22 Kalker's longitudinal and lateral creep coefficients at
//! the contact's ellipse ratio. The first term is the radius difference that pure rolling
//! of a radial wheelset needs (`Δr = 2·r0·b0/R`); the second is the extra longitudinal
//! creep force couple that must balance the lateral creep forces of the two wheelsets,
//! which run at an angle of attack of about ±l/R when the bogie cannot steer them.
//!
//! SOURCE: the steady-state curving of a rigid two-axle bogie, as in Boocock (1969,
//! "Steady-state motion of railway vehicles on curved track", J. Mech. Eng. Sci. 11) and
//! Wickens (2003, "Fundamentals of rail vehicle dynamics", ch. 8) \[L\]; 5.8–6.4 mm is the
//! acceptance range on R 240 m for a coned tread. Linear creep, small angles, no cant
//! deficiency force, no flange contact: a three-piece bogie that warps needs more.
//!
//! Units: SI (m). Sign: the requirement is a magnitude; the table's Δr is left minus
//! right, so the outer wheel's side decides the sign of the shift that meets it.
//!
//! # Where a table meets it
//!
//! [`reach`] walks the table from zero shift towards the outer wheel's flange and stops at
//! the first node where one of these holds, checked in this order:
//!
//! 1. the outer wheel has a flange point within the gap tolerance, or its rigid contact
//!    has a flange contact angle ([`FLANGE_ANGLE_RAD`]): **flange first** (two-point or
//!    flange contact before the requirement is met);
//! 2. either wheel's rigid contact moves by more than [`MAX_CONTACT_STEP_M`] across its
//!    profile between neighbouring nodes: **jump** (the rolling radius is not continuous);
//! 3. |Δr| ≥ Δr_req: **reached**.
//!
//! The criterion was fixed before the shipped pairs were checked against it.

use railslip_core::Side;
use railslip_core::contact::hertz::{Curvatures, Elastic, HertzContact};
use railslip_core::contact::kalker::KalkerCoefficients;
use railslip_core::contact::table::{CENTRE, ContactPoint, FLANGE_ANGLE_RAD, LEN};
use railslip_core::wagon::WagonParams;

use super::build::BuiltTable;

/// The largest move of a rigid contact across its wheel profile between neighbouring
/// nodes (0.25 mm of shift) that still counts as continuous: 4 mm.
///
/// SOURCE: railslip's choice, fixed with the criterion. A contact moves across the wheel
/// by the shift times R_w/(R_w − R_r) for concave wheel and convex rail radii; the most
/// conformal pair railslip ships (R350 hollow on the R300 crown) gives 7, i.e. 1.75 mm per
/// node. A move of more than 16 times the shift is a jump to another part of the profile.
pub const MAX_CONTACT_STEP_M: f64 = 4.0e-3;

/// The paper's sharp curve, m (§3): the radius at which `railslip contact table` states
/// the requirement by default.
pub const PAPER_RADIUS_M: f64 = 240.0;

/// The inputs of the requirement, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBogie {
    /// Curve radius R, m.
    pub radius_m: f64,
    /// Nominal rolling radius r0, m.
    pub wheel_radius_m: f64,
    /// Half the lateral distance between the contact points b0, m.
    pub contact_half_spacing_m: f64,
    /// Half the bogie wheelbase l, m.
    pub half_wheelbase_m: f64,
    /// Kalker C22/C11 at the contact's ellipse ratio, dimensionless.
    pub c22_over_c11: f64,
    /// The ellipse ratio a/b the coefficients were taken at, dimensionless.
    pub a_over_b: f64,
}

impl RigidBogie {
    /// The requirement for `table` on radius `radius_m`, with the default loaded wagon's
    /// geometry (b0 and l of [`WagonParams::loaded`]) and static wheel load (its weight over 8),
    /// Kalker's coefficients (ν of [`Elastic::STEEL`]) at the Hertz ellipse of the `outer`
    /// wheel's tread contact at zero shift.
    ///
    /// # Errors
    ///
    /// A message when the centred contact gives no Hertz ellipse (a curvature out of range).
    pub fn for_table(table: &BuiltTable, outer: Side, radius_m: f64) -> Result<Self, String> {
        let wagon = WagonParams::loaded();
        let load_n = wagon.total_weight_n() / 8.0;
        let centred = table.nodes(outer)[CENTRE];
        let point = centred
            .tread
            .or(centred.flange)
            .ok_or("the centred wheelset has no contact point")?;
        let curv = Curvatures {
            wheel_rolling_per_m: 1.0 / point.rolling_radius_m,
            wheel_transverse_per_m: point.wheel_curvature_per_m,
            rail_transverse_per_m: point.rail_curvature_per_m,
        };
        let hertz = HertzContact::new(curv, Elastic::STEEL).map_err(|e| e.to_string())?;
        let a_over_b = hertz.ellipse_checked(load_n).map_err(|e| e.to_string())?;
        let a_over_b = a_over_b.a_m / a_over_b.b_m;
        let k =
            KalkerCoefficients::new(a_over_b, Elastic::STEEL.poisson).map_err(|e| e.to_string())?;
        Ok(Self {
            radius_m,
            wheel_radius_m: table.wheelset.wheel_radius_m,
            contact_half_spacing_m: wagon.wheelset.contact_half_spacing_m,
            half_wheelbase_m: wagon.geometry.half_wheelbase_m,
            c22_over_c11: k.c22 / k.c11,
            a_over_b,
        })
    }

    /// Δr_req, m (see the [module docs](self)).
    pub fn required_m(&self) -> f64 {
        let b0 = self.contact_half_spacing_m;
        let l = self.half_wheelbase_m;
        2.0 * self.wheel_radius_m * (b0 + self.c22_over_c11 * l * l / b0) / self.radius_m
    }
}

/// Where a table meets the requirement, walking from zero shift towards the outer flange.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reach {
    /// |Δr| reaches the requirement at this shift (m) on the tread, continuously.
    Reached {
        /// The first shift at which it does, m.
        shift_m: f64,
    },
    /// The outer wheel touches with its flange (or has a second, flange point) first.
    FlangeFirst {
        /// The shift, m.
        shift_m: f64,
        /// |Δr| at the node before, m: the most the tread gives.
        tread_dr_m: f64,
    },
    /// A rigid contact jumps across its profile first.
    Jump {
        /// The shift, m.
        shift_m: f64,
        /// |Δr| at the node before, m.
        tread_dr_m: f64,
    },
    /// Neither within the table's range.
    NotInRange,
}

/// Walks `table` towards the `outer` wheel's flange and reports which criterion of the
/// [module docs](self) holds first against `required_m`.
pub fn reach(table: &BuiltTable, outer: Side, required_m: f64) -> Reach {
    let order: Vec<usize> = match outer {
        Side::Left => (CENTRE..LEN).collect(),
        Side::Right => (0..=CENTRE).rev().collect(),
    };
    let rigid =
        |side: Side, i: usize| -> Option<ContactPoint> { table.nodes(side)[i].rigid().copied() };
    let mut before: Option<usize> = None;
    for i in order {
        let dr = table.rolling_radius_difference_m[i].abs();
        let shift_m = table.shift_m[i];
        let tread_dr_m = before.map_or(0.0, |b| table.rolling_radius_difference_m[b].abs());
        let g = &table.nodes(outer)[i];
        let on_flange = g.flange.is_some()
            || rigid(outer, i).is_none_or(|p| p.contact_angle_rad >= FLANGE_ANGLE_RAD);
        if on_flange {
            return Reach::FlangeFirst {
                shift_m,
                tread_dr_m,
            };
        }
        if let Some(b) = before {
            let jumped = Side::BOTH
                .iter()
                .any(|&s| match (rigid(s, b), rigid(s, i)) {
                    (Some(p), Some(q)) => (p.wheel_y_m - q.wheel_y_m).abs() > MAX_CONTACT_STEP_M,
                    _ => true,
                });
            if jumped {
                return Reach::Jump {
                    shift_m,
                    tread_dr_m,
                };
            }
        }
        if dr >= required_m {
            return Reach::Reached { shift_m };
        }
        before = Some(i);
    }
    Reach::NotInRange
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requirement_is_the_formula() {
        let b = RigidBogie {
            radius_m: 240.0,
            wheel_radius_m: 0.425,
            contact_half_spacing_m: 0.5675,
            half_wheelbase_m: 0.838,
            c22_over_c11: 1.0,
            a_over_b: 1.0,
        };
        let expected = 2.0 * 0.425 * (0.5675 + 0.838 * 0.838 / 0.5675) / 240.0;
        assert!((b.required_m() - expected).abs() < 1e-15);
        // Without the creep term it is the radial wheelset's 2·r0·b0/R.
        let radial = RigidBogie {
            c22_over_c11: 0.0,
            ..b
        };
        assert!((radial.required_m() - 2.0 * 0.425 * 0.5675 / 240.0).abs() < 1e-15);
    }
}

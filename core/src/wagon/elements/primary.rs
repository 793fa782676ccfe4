//! Primary suspension: the bearing adapter between a wheelset's axle box and a side frame.
//!
//! # Law
//!
//! A linear spring–damper in five directions, uncoupled, about the nominal position. With
//! `d` and `ḋ` the displacement and velocity of the side frame (upper body B) relative to the
//! wheelset (lower body A) at the adapter, the load on the side frame is
//!
//! ```text
//! F_j = −(k_j·d_j + c_j·ḋ_j)     j ∈ {longitudinal x, lateral y, vertical z, roll, yaw}
//! ```
//!
//! and the wheelset receives the opposite. Pitch is free: the roller bearing lets the side
//! frame turn about the axle, so the adapter transmits no pitch moment. There is no preload
//! term: the vertical static load is carried by `k_z` deflecting to the static position,
//! which the assembly finds; the law is the same loaded and tare (its defaults do not depend
//! on the load).
//!
//! SOURCE: the stiffnesses are the Barber-truck "wheelbox" values of the public MBSim model
//! (docs/parameters.md §1.1, leo-bart/mbsim-wagons `src/barbertruck.cpp`), which §1.2 recommends
//! for the primary. That model has no adapter damping; the damping here is railslip's, a
//! stiffness-proportional `c_j = β·k_j` with β = 1e-4 s (see the fields).
//!
//! Assumptions and range: linear, so no adapter clearance or friction (docs/parameters.md §1.2's
//! alternative, a stiff vertical link with lateral clearance and friction, is not modelled);
//! small rotations; displacements of a few millimetres.

use super::motion::{Displacement, Load, Velocity};
use super::stored_energy::linear_j;
use crate::{ParamError, ValidRange};

/// Stiffness-proportional damping factor β (s) of the default adapter, `c = β·k`.
/// Calibrated: the adapter has no damper; β = 1e-4 s gives ζ = β·ω/2 ≈ 4 % in the stiffest
/// mode it carries (a 450 kg side frame bouncing on its two adapters,
/// ω = √(2·175 MN/m / 450 kg) ≈ 880 rad/s, 140 Hz) and ≈ 1 % longitudinally, enough to keep
/// those modes from ringing undamped without damping the wheelset's low-frequency motion.
pub const DEFAULT_DAMPING_FACTOR_S: f64 = 1.0e-4;

/// Parameters of one bearing adapter.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Params {
    /// Longitudinal stiffness (N/m), > 0. Default 13 134 500 N/m (docs/parameters.md §1.1,
    /// Barber wheelbox, longitudinal).
    pub longitudinal_n_per_m: f64,
    /// Lateral stiffness (N/m), > 0. Default 8 756 300 N/m (§1.1, Barber wheelbox, lateral).
    pub lateral_n_per_m: f64,
    /// Vertical stiffness (N/m), > 0. Default 175 127 000 N/m (§1.1, Barber wheelbox,
    /// vertical).
    pub vertical_n_per_m: f64,
    /// Roll stiffness (N m/rad), > 0. Default 55 475 N m/rad (§1.1, Barber wheelbox, roll).
    pub roll_n_m_per_rad: f64,
    /// Yaw stiffness (N m/rad), > 0. Default 55 475 N m/rad (§1.1, Barber wheelbox, yaw).
    pub yaw_n_m_per_rad: f64,
    /// Longitudinal damping (N s/m), ≥ 0. Default β·k = 1 313.45 N s/m (calibrated,
    /// [`DEFAULT_DAMPING_FACTOR_S`]).
    pub longitudinal_n_s_per_m: f64,
    /// Lateral damping (N s/m), ≥ 0. Default β·k = 875.63 N s/m (calibrated, as above).
    pub lateral_n_s_per_m: f64,
    /// Vertical damping (N s/m), ≥ 0. Default β·k = 17 512.7 N s/m (calibrated, as above).
    pub vertical_n_s_per_m: f64,
    /// Roll damping (N m s/rad), ≥ 0. Default β·k = 5.5475 N m s/rad (calibrated, as above).
    pub roll_n_m_s_per_rad: f64,
    /// Yaw damping (N m s/rad), ≥ 0. Default β·k = 5.5475 N m s/rad (calibrated, as above).
    pub yaw_n_m_s_per_rad: f64,
}

impl Default for Params {
    fn default() -> Self {
        let beta = DEFAULT_DAMPING_FACTOR_S;
        let (kx, ky, kz, kr, kw) = (13_134_500.0, 8_756_300.0, 175_127_000.0, 55_475.0, 55_475.0);
        Self {
            longitudinal_n_per_m: kx,
            lateral_n_per_m: ky,
            vertical_n_per_m: kz,
            roll_n_m_per_rad: kr,
            yaw_n_m_per_rad: kw,
            longitudinal_n_s_per_m: beta * kx,
            lateral_n_s_per_m: beta * ky,
            vertical_n_s_per_m: beta * kz,
            roll_n_m_s_per_rad: beta * kr,
            yaw_n_m_s_per_rad: beta * kw,
        }
    }
}

impl Params {
    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`ParamError`] naming the first stiffness that is not > 0 (e.g.
    /// `primary.vertical_n_per_m`) or damping that is negative (e.g.
    /// `primary.yaw_n_m_s_per_rad`), or NaN.
    pub fn validate(&self) -> Result<(), ParamError> {
        ParamError::positive("primary.longitudinal_n_per_m", self.longitudinal_n_per_m)?;
        ParamError::positive("primary.lateral_n_per_m", self.lateral_n_per_m)?;
        ParamError::positive("primary.vertical_n_per_m", self.vertical_n_per_m)?;
        ParamError::positive("primary.roll_n_m_per_rad", self.roll_n_m_per_rad)?;
        ParamError::positive("primary.yaw_n_m_per_rad", self.yaw_n_m_per_rad)?;
        let nn = ValidRange::NON_NEGATIVE;
        ParamError::check(
            "primary.longitudinal_n_s_per_m",
            self.longitudinal_n_s_per_m,
            nn,
        )?;
        ParamError::check("primary.lateral_n_s_per_m", self.lateral_n_s_per_m, nn)?;
        ParamError::check("primary.vertical_n_s_per_m", self.vertical_n_s_per_m, nn)?;
        ParamError::check("primary.roll_n_m_s_per_rad", self.roll_n_m_s_per_rad, nn)?;
        ParamError::check("primary.yaw_n_m_s_per_rad", self.yaw_n_m_s_per_rad, nn)?;
        Ok(())
    }

    /// The load on the side frame (N, N m) at the adapter, for the side frame's displacement
    /// `d` and velocity `v` relative to the wheelset. Pitch components are ignored. The
    /// wheelset receives [`Load::reaction`].
    ///
    /// ```
    /// use railslip_core::wagon::elements::motion::{Displacement, Velocity};
    /// use railslip_core::wagon::elements::primary::Params;
    /// let p = Params::default();
    /// // The side frame 1 mm low on the adapter is pushed up by k_z·1 mm ≈ 175 kN.
    /// let d = Displacement { z_m: -1e-3, ..Displacement::ZERO };
    /// let load = p.load(&d, &Velocity::ZERO);
    /// assert!((load.z_n - 175_127.0).abs() < 1e-6);
    /// ```
    pub fn load(&self, d: &Displacement, v: &Velocity) -> Load {
        Load {
            x_n: -(self.longitudinal_n_per_m * d.x_m + self.longitudinal_n_s_per_m * v.x_mps),
            y_n: -(self.lateral_n_per_m * d.y_m + self.lateral_n_s_per_m * v.y_mps),
            z_n: -(self.vertical_n_per_m * d.z_m + self.vertical_n_s_per_m * v.z_mps),
            roll_n_m: -(self.roll_n_m_per_rad * d.roll_rad
                + self.roll_n_m_s_per_rad * v.roll_rad_s),
            pitch_n_m: 0.0,
            yaw_n_m: -(self.yaw_n_m_per_rad * d.yaw_rad + self.yaw_n_m_s_per_rad * v.yaw_rad_s),
        }
    }

    /// The elastic energy of the five springs at displacement `d` (J), `½Σ k_j·d_j²`: the
    /// potential of [`Self::load`] without its damping.
    pub fn stored_energy_j(&self, d: &Displacement) -> f64 {
        linear_j(self.longitudinal_n_per_m, d.x_m)
            + linear_j(self.lateral_n_per_m, d.y_m)
            + linear_j(self.vertical_n_per_m, d.z_m)
            + linear_j(self.roll_n_m_per_rad, d.roll_rad)
            + linear_j(self.yaw_n_m_per_rad, d.yaw_rad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> (Displacement, Velocity) {
        (
            Displacement {
                x_m: 1.0e-3,
                y_m: -2.0e-3,
                z_m: 0.5e-3,
                roll_rad: 2.0e-3,
                pitch_rad: 0.3,
                yaw_rad: -1.0e-3,
            },
            Velocity {
                x_mps: 0.01,
                y_mps: 0.02,
                z_mps: -0.03,
                roll_rad_s: 0.1,
                pitch_rad_s: 5.0,
                yaw_rad_s: -0.2,
            },
        )
    }

    #[test]
    fn load_matches_hand_values() {
        let p = Params::default();
        let (d, v) = sample();
        let l = p.load(&d, &v);
        // Hand values: k·d + β·k·v, negated, with the §1.1 stiffnesses and β = 1e-4 s.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
        assert!(close(l.x_n, -(13_134.5 + 13.1345)), "{}", l.x_n); // −13 147.6345 N
        assert!(close(l.y_n, -(-17_512.6 + 17.5126)), "{}", l.y_n); // 17 495.0874 N
        assert!(close(l.z_n, -(87_563.5 - 525.381)), "{}", l.z_n); // −87 038.119 N
        assert!(close(l.roll_n_m, -(110.95 + 0.55475)), "{}", l.roll_n_m);
        assert!(close(l.yaw_n_m, -(-55.475 - 1.1095)), "{}", l.yaw_n_m);
        assert_eq!(l.pitch_n_m, 0.0, "the bearing leaves pitch free");
    }

    #[test]
    fn reciprocal_and_antisymmetric() {
        // Force on the wheelset = −force on the side frame, and describing the same motion
        // from the other body (d → −d) gives the other body's load.
        let p = Params::default();
        let (d, v) = sample();
        let on_b = p.load(&d, &v);
        let on_a = on_b.reaction();
        assert_eq!(on_a.plus(&on_b), Load::ZERO);
        let neg_d = Displacement {
            x_m: -d.x_m,
            y_m: -d.y_m,
            z_m: -d.z_m,
            roll_rad: -d.roll_rad,
            pitch_rad: -d.pitch_rad,
            yaw_rad: -d.yaw_rad,
        };
        let neg_v = Velocity {
            x_mps: -v.x_mps,
            y_mps: -v.y_mps,
            z_mps: -v.z_mps,
            roll_rad_s: -v.roll_rad_s,
            pitch_rad_s: -v.pitch_rad_s,
            yaw_rad_s: -v.yaw_rad_s,
        };
        assert_eq!(p.load(&neg_d, &neg_v), on_a);
    }

    #[test]
    fn damping_only_dissipates() {
        let p = Params::default();
        let (_, v) = sample();
        let l = p.load(&Displacement::ZERO, &v);
        let power = l.x_n * v.x_mps
            + l.y_n * v.y_mps
            + l.z_n * v.z_mps
            + l.roll_n_m * v.roll_rad_s
            + l.pitch_n_m * v.pitch_rad_s
            + l.yaw_n_m * v.yaw_rad_s;
        assert!(power < 0.0);
        assert_eq!(p.load(&Displacement::ZERO, &Velocity::ZERO), Load::ZERO);
    }

    #[test]
    fn validate_rejects_bad_fields() {
        assert_eq!(Params::default().validate(), Ok(()));
        let d = Params::default();
        let bad = [
            (
                Params {
                    vertical_n_per_m: 0.0,
                    ..d
                },
                "primary.vertical_n_per_m",
            ),
            (
                Params {
                    roll_n_m_per_rad: -1.0,
                    ..d
                },
                "primary.roll_n_m_per_rad",
            ),
            (
                Params {
                    lateral_n_per_m: f64::NAN,
                    ..d
                },
                "primary.lateral_n_per_m",
            ),
            (
                Params {
                    yaw_n_m_s_per_rad: -1.0,
                    ..d
                },
                "primary.yaw_n_m_s_per_rad",
            ),
            (
                Params {
                    longitudinal_n_s_per_m: f64::INFINITY,
                    ..d
                },
                "primary.longitudinal_n_s_per_m",
            ),
        ];
        for (p, name) in bad {
            assert_eq!(p.validate().map_err(|e| e.name), Err(name));
        }
        // Zero damping is allowed.
        let undamped = Params {
            vertical_n_s_per_m: 0.0,
            ..d
        };
        assert_eq!(undamped.validate(), Ok(()));
    }
}

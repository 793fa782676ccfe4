//! Secondary suspension: the coil spring nest between a side frame and the bolster end.
//!
//! # Law
//!
//! With `d`, `ḋ` the displacement and velocity of the bolster (upper body B) relative to the
//! side frame's spring seat (lower body A), from the nominal position, and the compression
//! `δ = −d_z`, the force on the bolster is
//!
//! ```text
//! spring in contact iff   P + k_z·δ > 0
//! vertical     F_z = max(0, P + k_z·δ + β·k_z·δ̇)      (pushes the bolster up, never pulls)
//! lateral      F_y = −(k_y·d_y + β·k_y·ḋ_y)             (coil shear)
//! longitudinal F_x = −(k_x·d_x + β·k_x·ḋ_x)
//! all three    F = 0 when the nest is out of contact
//! ```
//!
//! `P` is the nest's share of the static load at the nominal position
//! ([`static_load`](super::static_load)); `P/k_z` is the compression from the free height.
//! The side frame receives the opposite force.
//!
//! **Why compression-only.** The coils stand in the spring seats, located by bosses, and are
//! not fastened to the bolster. If the bolster rises by more than the static deflection
//! (≈ 51 mm loaded, ≈ 7 mm tare) the nest unloads completely and the bolster lifts off it;
//! a bilateral spring would instead pull the bolster down and hide a wheel-unloading
//! mechanism. The coils' shear stiffness also needs the coils to be loaded, so the shear
//! force vanishes with the vertical one. The total vertical force, damping included, is
//! clamped at zero so that the damper cannot pull either.
//!
//! Assumptions and range: the nest is a point at the nest centre (the group's rotational
//! stiffness comes from the assembly placing the nests at their positions); the shear
//! stiffness does not fall with the vertical load (no Haringx effect); the coils do not go
//! solid (solid height not modelled: valid for compressions up to the loaded static
//! deflection plus a few centimetres).
//!
//! **Checks.** Loaded static deflection 50.9 mm (60.9 mm if the nest carried the whole side
//! load alone), inside docs/parameters.md §1.2's 45–65 mm. Loaded car-body bounce
//! `f = (1/2π)·√(4k/m)` = 2.03 Hz on the four nests, 2.22 Hz with the wedge springs in
//! parallel, inside the issue's 1.5–4 Hz band. docs/parameters.md §8's "≈ 2.9 Hz loaded with
//! 4 MN/m per nest" does not follow from its own §1.2 numbers (45–65 mm of static deflection
//! means 1.95–2.35 Hz); 2.9 Hz is what eight such nests would give. The stiffness and the
//! deflection are kept; the 2.9 Hz figure is flagged, not matched.
//!
//! SOURCE: stiffnesses docs/parameters.md §1.2 ("bolster spring nest, vertical, per side 4.0e6",
//! "lateral, per side 2.0e6"); proportional damping §1.1 (Barber model, 0.002–0.004 × k).

use super::static_load::StaticBasis;
use super::stored_energy::{linear_j, preloaded_compression_j};
use super::wedge;
use crate::{ParamError, ValidRange};

/// Default vertical stiffness of one nest (N/m). SOURCE: docs/parameters.md §1.2 (3.5–5 MN/m per
/// side, suggested 4.0e6).
pub const DEFAULT_VERTICAL_N_PER_M: f64 = 4.0e6;

/// Parameters of one spring nest (one per bogie side).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Params {
    /// Vertical stiffness `k_z` (N/m), > 0. Default 4.0e6 N/m (docs/parameters.md §1.2).
    pub vertical_n_per_m: f64,
    /// Lateral shear stiffness `k_y` (N/m), > 0. Default 2.0e6 N/m (docs/parameters.md §1.2,
    /// lateral/vertical ≈ 0.4–0.6 for coil nests).
    pub lateral_n_per_m: f64,
    /// Longitudinal shear stiffness `k_x` (N/m), > 0. Default 2.0e6 N/m (calibrated: a coil
    /// nest shears alike in both horizontal directions, so the §1.2 lateral value).
    pub longitudinal_n_per_m: f64,
    /// Vertical force at the nominal position `P` (N), ≥ 0, pushing the bolster up. Default:
    /// loaded 203 534 N, tare 29 311 N: the nest's share `k_z·δ_s` of the side load, the nest
    /// and its two wedge springs deflecting together ([`StaticBasis::secondary_deflection_m`];
    /// loaded δ_s = 50.9 mm, tare 7.3 mm).
    pub preload_n: f64,
    /// Stiffness-proportional damping factor β (s), ≥ 0: `c = β·k` in every direction.
    /// Default 0.002 s (docs/parameters.md §1.1, lower end of the Barber model's 0.002–0.004:
    /// coil nests are nearly undamped; the wedges damp the suspension). Gives ζ ≈ 1.2 % in
    /// the loaded car-body bounce.
    pub damping_factor_s: f64,
}

impl Default for Params {
    /// The loaded nest, [`Params::loaded`].
    fn default() -> Self {
        Self::loaded()
    }
}

impl Params {
    /// The loaded nest (docs/parameters.md §1.2 loads, [`StaticBasis::LOADED`]).
    pub fn loaded() -> Self {
        Self::for_basis(&StaticBasis::LOADED)
    }

    /// The tare nest ([`StaticBasis::TARE`]). Only the preload differs from loaded.
    pub fn tare() -> Self {
        Self::for_basis(&StaticBasis::TARE)
    }

    /// The default nest with its preload balanced for `basis`, sharing the side load with
    /// two default wedge springs ([`wedge::DEFAULT_SPRING_N_PER_M`]).
    pub fn for_basis(basis: &StaticBasis) -> Self {
        let k = DEFAULT_VERTICAL_N_PER_M;
        let deflection = basis.secondary_deflection_m(k, wedge::DEFAULT_SPRING_N_PER_M);
        Self {
            vertical_n_per_m: k,
            lateral_n_per_m: 2.0e6,
            longitudinal_n_per_m: 2.0e6,
            preload_n: k * deflection,
            damping_factor_s: 0.002,
        }
    }

    /// The compression from the free height at the nominal position (m), `P/k_z`: the
    /// nest's static deflection.
    pub fn static_deflection_m(&self) -> f64 {
        self.preload_n / self.vertical_n_per_m
    }

    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`ParamError`] naming `spring_nest.vertical_n_per_m`, `.lateral_n_per_m` or
    /// `.longitudinal_n_per_m` (not > 0), `spring_nest.preload_n` or
    /// `spring_nest.damping_factor_s` (negative), or any NaN.
    pub fn validate(&self) -> Result<(), ParamError> {
        ParamError::positive("spring_nest.vertical_n_per_m", self.vertical_n_per_m)?;
        ParamError::positive("spring_nest.lateral_n_per_m", self.lateral_n_per_m)?;
        ParamError::positive(
            "spring_nest.longitudinal_n_per_m",
            self.longitudinal_n_per_m,
        )?;
        let nn = ValidRange::NON_NEGATIVE;
        ParamError::check("spring_nest.preload_n", self.preload_n, nn)?;
        ParamError::check("spring_nest.damping_factor_s", self.damping_factor_s, nn)?;
        Ok(())
    }

    /// The force on the bolster (N, `[x, y, z]`) for the bolster's displacement `d_m` (m) and
    /// velocity `v_mps` (m/s) relative to the spring seat, from nominal. The side frame
    /// receives the opposite.
    ///
    /// ```
    /// use railslip_core::wagon::elements::spring_nest::Params;
    /// let p = Params::loaded();
    /// // At the nominal position the nest carries its preload.
    /// assert_eq!(p.force([0.0; 3], [0.0; 3]), [0.0, 0.0, p.preload_n]);
    /// // Lifted past the static deflection it carries nothing.
    /// let lift = p.static_deflection_m() + 1e-3;
    /// assert_eq!(p.force([0.0, 0.01, lift], [0.0; 3]), [0.0; 3]);
    /// ```
    pub fn force(&self, d_m: [f64; 3], v_mps: [f64; 3]) -> [f64; 3] {
        let compression = -d_m[2];
        let spring = self.preload_n + self.vertical_n_per_m * compression;
        if spring.is_nan() {
            return [f64::NAN; 3];
        }
        if spring <= 0.0 {
            return [0.0; 3];
        }
        let beta = self.damping_factor_s;
        let total = spring - beta * self.vertical_n_per_m * v_mps[2];
        // NOTE: `if total < 0` rather than `total.max(0.0)`, which would turn a NaN into 0.
        let vertical = if total < 0.0 { 0.0 } else { total };
        [
            -self.longitudinal_n_per_m * (d_m[0] + beta * v_mps[0]),
            -self.lateral_n_per_m * (d_m[1] + beta * v_mps[1]),
            vertical,
        ]
    }

    /// The elastic energy at displacement `d_m` (m, `[x, y, z]`, from nominal) (J): the
    /// vertical spring's `−P·d_z + ½k_z·d_z²` (constant past lift-off) and, while the nest
    /// is loaded, the coils' shear `½k_x·d_x² + ½k_y·d_y²`. The potential of
    /// [`Self::force`] without its damping. Lift-off releases the shear energy, which
    /// [`Self::force`] drops with the shear force.
    pub fn stored_energy_j(&self, d_m: [f64; 3]) -> f64 {
        let vertical = preloaded_compression_j(self.preload_n, self.vertical_n_per_m, d_m[2]);
        if self.preload_n - self.vertical_n_per_m * d_m[2] <= 0.0 {
            return vertical;
        }
        vertical
            + linear_j(self.longitudinal_n_per_m, d_m[0])
            + linear_j(self.lateral_n_per_m, d_m[1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn loaded_static_deflection_is_in_the_documented_45_to_65_mm() {
        let p = Params::loaded();
        let d = p.static_deflection_m();
        // Hand value: 243 533.25 N / (4.0e6 + 2·393 046) N/m = 50.88 mm.
        assert!((d - 0.050_884).abs() < 1e-6, "{d}");
        assert!((0.045..=0.065).contains(&d));
        // docs/parameters.md §1.2's own basis, the whole ≈245 kN side load on the nest alone:
        // 243 533 / 4.0e6 = 60.9 mm, also inside the range.
        let alone = StaticBasis::LOADED.side_load_n() / p.vertical_n_per_m;
        assert!((0.045..=0.065).contains(&alone), "{alone}");
        // Tare: 7.3 mm.
        let t = Params::tare().static_deflection_m();
        assert!((t - 0.007_328).abs() < 1e-6, "{t}");
    }

    #[test]
    fn nest_and_wedge_springs_carry_the_side_load_at_nominal() {
        for basis in [StaticBasis::LOADED, StaticBasis::TARE] {
            let nest = Params::for_basis(&basis);
            let w = wedge::Params::for_basis(&basis);
            let sum = nest.force([0.0; 3], [0.0; 3])[2] + 2.0 * w.spring_preload_n;
            assert!((sum - basis.side_load_n()).abs() < 1e-9 * sum);
        }
    }

    #[test]
    fn car_body_bounce_frequency() {
        // f = (1/2π)·√(4k/m), 98 t car body on 4 nests (docs/parameters.md §8 check formula).
        let m = StaticBasis::LOADED.car_body_mass_kg;
        let k = Params::loaded().vertical_n_per_m;
        let f = libm::sqrt(4.0 * k / m) / (2.0 * PI);
        // Hand value: √(16e6/98 000)/2π = 2.034 Hz.
        assert!((f - 2.0336).abs() < 1e-3, "{f}");
        // Inside the issue's car-body bounce band, 1.5–4 Hz.
        assert!((1.5..=4.0).contains(&f));
        // With the two wedge springs per side in parallel (friction sliding freely): 2.22 Hz.
        let kw = wedge::DEFAULT_SPRING_N_PER_M;
        let f_w = libm::sqrt(4.0 * (k + 2.0 * kw) / m) / (2.0 * PI);
        assert!((f_w - 2.2245).abs() < 1e-3, "{f_w}");
        // Consistent with the static deflection of the same springs: f = (1/2π)·√(g/δ),
        // within the 1 % that the bolsters' own weight on the nests accounts for.
        let g = StaticBasis::LOADED.gravity_mps2;
        let f_static = libm::sqrt(g / Params::loaded().static_deflection_m()) / (2.0 * PI);
        assert!((f_static / f_w - 1.0).abs() < 0.01, "{f_static} vs {f_w}");
    }

    #[test]
    fn physics_data_2_9_hz_counts_eight_nests() {
        // docs/parameters.md §1.2/§8 quote "≈ 2.9 Hz loaded with 4 MN/m per nest", but a 98 t body
        // on 4 nests of 4 MN/m bounces at 2.03 Hz, and 45–65 mm of static deflection means
        // 1.95–2.35 Hz. The 2.9 Hz figure is what 8 such nests give. We keep the documented
        // stiffness and deflection and flag the frequency; this test records the arithmetic.
        let m = StaticBasis::LOADED.car_body_mass_kg;
        let f8 = libm::sqrt(8.0 * DEFAULT_VERTICAL_N_PER_M / m) / (2.0 * PI);
        assert!((f8 / 2.9 - 1.0).abs() < 0.05, "{f8}");
        let f4 = libm::sqrt(4.0 * DEFAULT_VERTICAL_N_PER_M / m) / (2.0 * PI);
        assert!(f4 / 2.9 - 1.0 < -0.2, "{f4}");
    }

    #[test]
    fn linear_in_compression_and_shear() {
        let p = Params {
            damping_factor_s: 0.0,
            ..Params::loaded()
        };
        let f0 = p.force([0.0; 3], [0.0; 3]);
        let f1 = p.force([0.0, 0.0, -0.01], [0.0; 3]);
        assert!((f1[2] - f0[2] - 40_000.0).abs() < 1e-6, "k_z·10 mm = 40 kN");
        let f = p.force([3e-3, -2e-3, 0.0], [0.0; 3]);
        assert_eq!(f[0], -2.0e6 * 3e-3);
        assert_eq!(f[1], 2.0e6 * 2e-3);
    }

    #[test]
    fn compression_only_never_pulls() {
        let p = Params::loaded();
        let d = p.static_deflection_m();
        // Just below lift-off: a small push.
        let f = p.force([0.0, 0.0, d - 1e-4], [0.0; 3]);
        assert!((f[2] - 400.0).abs() < 1e-6, "{}", f[2]);
        // Past the free height: nothing, shear included.
        assert_eq!(p.force([1e-3, 1e-3, d + 1e-4], [0.0; 3]), [0.0; 3]);
        // Fast extension near lift-off: the damper cannot pull the bolster down.
        let f = p.force([0.0, 0.0, d - 1e-4], [0.0, 0.0, 5.0]);
        assert_eq!(f[2], 0.0);
    }

    #[test]
    fn damping_is_proportional() {
        let p = Params::loaded();
        let f0 = p.force([0.0; 3], [0.0; 3]);
        let f = p.force([0.0; 3], [0.1, 0.2, -0.05]);
        let beta = p.damping_factor_s;
        assert!((f[0] + beta * 2.0e6 * 0.1).abs() < 1e-9);
        assert!((f[1] + beta * 2.0e6 * 0.2).abs() < 1e-9);
        assert!((f[2] - f0[2] - beta * 4.0e6 * 0.05).abs() < 1e-6);
    }

    #[test]
    fn nan_in_gives_nan_out() {
        let p = Params::loaded();
        assert!(p.force([0.0, 0.0, f64::NAN], [0.0; 3])[2].is_nan());
        assert!(p.force([0.0; 3], [0.0, 0.0, f64::NAN])[2].is_nan());
    }

    #[test]
    fn validate_rejects_bad_fields() {
        assert_eq!(Params::loaded().validate(), Ok(()));
        assert_eq!(Params::tare().validate(), Ok(()));
        let d = Params::loaded();
        let bad = [
            (
                Params {
                    vertical_n_per_m: 0.0,
                    ..d
                },
                "spring_nest.vertical_n_per_m",
            ),
            (
                Params {
                    lateral_n_per_m: -2.0e6,
                    ..d
                },
                "spring_nest.lateral_n_per_m",
            ),
            (
                Params {
                    longitudinal_n_per_m: f64::NAN,
                    ..d
                },
                "spring_nest.longitudinal_n_per_m",
            ),
            (
                Params {
                    preload_n: -1.0,
                    ..d
                },
                "spring_nest.preload_n",
            ),
            (
                Params {
                    damping_factor_s: -0.001,
                    ..d
                },
                "spring_nest.damping_factor_s",
            ),
        ];
        for (p, name) in bad {
            assert_eq!(p.validate().map_err(|e| e.name), Err(name));
        }
    }
}

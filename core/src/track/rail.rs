//! Rail section and material: the constants of one Timoshenko beam with St Venant torsion.
//!
//! # What the numbers mean
//!
//! One rail is a straight prismatic beam along x. Its cross-section is described about the
//! **shear centre** (the axis about which it twists); bending and torsion are uncoupled in the
//! beam itself, so the rail's vertical bending (w, θy), lateral bending (v, θz) and torsion
//! (θx) are three separate Timoshenko/St Venant problems. They couple only through forces
//! applied away from the shear centre:
//!
//! - a lateral force on the rail head acts `head_offset_m` above the shear centre, so it
//!   twists the rail, and the head moves laterally by v + e_head·θx;
//! - the fastening's lateral restraint acts `foot_offset_m` below it, at the foot.
//!
//! # Assumptions
//!
//! - The mass centroid is taken at the shear centre for the inertia (for AS 60 they are ≈ 34
//!   mm apart, \[D\]). Bending–torsion inertia coupling is therefore neglected; the pinned-pinned
//!   checks of docs/models.md §4 make the same assumption.
//! - Warping torsion (E·Γ·θx'''') is neglected: St Venant torsion only.
//! - The torsional inertia per metre is ρ·I_p, with I_p the polar moment about the shear
//!   centre, approximated by I_vertical + I_lateral (docs/parameters.md §2.1, Hindawi ACE 2021
//!   table: "polar = Iy + Iz").
//!
//! # Defaults: AS 60 kg rail (docs/parameters.md §2.1)
//!
//! | field | default | source |
//! |---|---|---|
//! | `young_pa` | 2.07e11 Pa | docs/models.md §4 (the pinned-pinned table's value; docs/parameters.md §2.1 gives 2.06–2.1e11) |
//! | `poisson` | 0.3 | §2.1 |
//! | `density_kg_m3` | 7850 kg/m³ | §2.1 |
//! | `area_m2` | 7.725e-3 m² (7725 mm²) | §2.1 \[V\] |
//! | `i_vertical_m4` | 29.3e-6 m⁴ | §2.1 \[V\] |
//! | `i_lateral_m4` | 4.90e-6 m⁴ | §2.1 \[V\] |
//! | `torsion_constant_m4` | 2.3e-6 m⁴ | §2.1 \[D\], middle of 2.1–2.5e-6 |
//! | `polar_moment_m4` | 34.2e-6 m⁴ | \[D\] I_vertical + I_lateral |
//! | `shear_coefficient_vertical` | 0.4 | docs/models.md §4 table (docs/parameters.md §2.1: 0.34–0.40) |
//! | `shear_coefficient_lateral` | 0.5 | docs/models.md §4 table (docs/parameters.md §2.1: ≈ 0.5) |
//! | `head_offset_m` | 0.124 m | \[D\] rail height 170 mm \[V\] minus shear-centre height 46 mm |
//! | `foot_offset_m` | 0.046 m | \[D\] shear-centre height above the foot base |
//! | `stiffness_damping_s` | 3.77e-6 s | \[L\] loss factor η = αω = 0.02 at the 844 Hz vertical pinned-pinned frequency |
//!
//! The shear-centre height is railslip's own estimate \[D\]: the section as two flanges joined
//! by the web, head ≈ 70 × 45 mm (I_z ≈ 1.29e6 mm⁴) and foot ≈ 146 × 13 mm (I_z ≈ 3.37e6 mm⁴),
//! their centroids 141 mm apart; the shear centre lies 141·1.29/(1.29 + 3.37) ≈ 39 mm above
//! the foot's centroid (6.5 mm above the base), i.e. ≈ 46 mm above the base. The two flange
//! moments add up to 4.7e6 mm⁴, close to the published I_lateral = 4.90e6 mm⁴.
//!
//! # Rail damping
//!
//! The rail's material and fastening-independent damping is stiffness-proportional
//! (Rayleigh): C_beam = α·K_beam, a loss factor η = α·ω that grows with frequency. It matters
//! because the pinned-pinned modes have nodes at every sleeper, so no support damper acts on
//! them; without rail damping they would ring for ever. The default α = 0.02/(2π·844.4 Hz)
//! gives η = 0.02 at the vertical pinned-pinned frequency, the order of the rail loss factors
//! of rolling-noise models (Thompson, *Railway Noise and Vibration*, 2009) \[L\], railslip's
//! choice. It is treated implicitly by the integrator, so it does not affect stability.
//!
//! Units: SI. Mass per metre ρA = 60.6 kg/m for the default, as published for AS 60.

use crate::{ParamError, ValidRange};

/// Section and material constants of one rail (both rails are identical).
///
/// Plain `Copy` data; validated once by [`RailSection::validate`], which the track
/// constructor calls.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RailSection {
    /// Young's modulus E, Pa. Default 2.07e11 (docs/models.md §4).
    pub young_pa: f64,
    /// Poisson's ratio ν, dimensionless; the shear modulus is G = E/(2(1 + ν)). Default 0.3
    /// (docs/parameters.md §2.1).
    pub poisson: f64,
    /// Density ρ, kg/m³. Default 7850 (docs/parameters.md §2.1).
    pub density_kg_m3: f64,
    /// Cross-section area A, m². Default 7.725e-3 (AS 60, docs/parameters.md §2.1 \[V\]).
    pub area_m2: f64,
    /// Second moment of area for vertical bending (about the horizontal axis), m⁴.
    /// Default 29.3e-6 (AS 60 \[V\]).
    pub i_vertical_m4: f64,
    /// Second moment of area for lateral bending (about the vertical axis), m⁴.
    /// Default 4.90e-6 (AS 60 \[V\]).
    pub i_lateral_m4: f64,
    /// St Venant torsion constant J, m⁴. Default 2.3e-6 (\[D\], docs/parameters.md §2.1 gives
    /// 2.1–2.5e-6 for AS 60 and 2.092e-6 \[V\] for UIC 60).
    pub torsion_constant_m4: f64,
    /// Polar moment of area about the shear centre I_p, m⁴, for the torsional inertia ρ·I_p.
    /// Default 34.2e-6 = I_vertical + I_lateral (\[D\], docs/parameters.md §2.1).
    pub polar_moment_m4: f64,
    /// Timoshenko shear coefficient κ for vertical bending, dimensionless. Default 0.4
    /// (docs/models.md §4).
    pub shear_coefficient_vertical: f64,
    /// Timoshenko shear coefficient κ for lateral bending, dimensionless. Default 0.5
    /// (docs/models.md §4).
    pub shear_coefficient_lateral: f64,
    /// Height of the rail-head contact point above the shear centre, m (≥ 0). A lateral
    /// force F on the head twists the rail by the moment F·e_head. Default 0.124 (\[D\], module
    /// doc).
    pub head_offset_m: f64,
    /// Depth of the foot (where the fastening's lateral restraint acts) below the shear
    /// centre, m (≥ 0). Default 0.046 (\[D\], module doc).
    pub foot_offset_m: f64,
    /// Stiffness-proportional rail damping α, s (≥ 0): C_beam = α·K_beam, loss factor
    /// η = α·ω. Default 3.77e-6 (\[L\], module doc: η = 0.02 at 844 Hz).
    pub stiffness_damping_s: f64,
}

impl RailSection {
    /// The AS 60 kg rail of docs/parameters.md §2.1, with the material of docs/models.md §4.
    pub const AS60: Self = Self {
        young_pa: 2.07e11,
        poisson: 0.3,
        density_kg_m3: 7850.0,
        area_m2: 7.725e-3,
        i_vertical_m4: 29.3e-6,
        i_lateral_m4: 4.90e-6,
        torsion_constant_m4: 2.3e-6,
        polar_moment_m4: 29.3e-6 + 4.90e-6,
        shear_coefficient_vertical: 0.4,
        shear_coefficient_lateral: 0.5,
        head_offset_m: 0.124,
        foot_offset_m: 0.046,
        stiffness_damping_s: 0.02 / (2.0 * core::f64::consts::PI * 844.4),
    };

    /// Shear modulus G = E/(2(1 + ν)), Pa.
    pub fn shear_modulus_pa(&self) -> f64 {
        self.young_pa / (2.0 * (1.0 + self.poisson))
    }

    /// The same rail without material damping (α = 0), for conservation checks.
    pub fn undamped(self) -> Self {
        Self {
            stiffness_damping_s: 0.0,
            ..self
        }
    }

    /// Mass per metre ρA, kg/m.
    pub fn mass_per_length_kg_per_m(&self) -> f64 {
        self.density_kg_m3 * self.area_m2
    }

    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`ParamError`] named `track.rail.<field>` for the first field that is not finite or
    /// outside its range: moduli, density, area and moments must be > 0; ν in `[0, 0.5)`;
    /// shear coefficients in `(0, 1]`; offsets in `[0, 0.5)` m; α in `[0, 0.01]` s.
    pub fn validate(&self) -> Result<(), ParamError> {
        ParamError::positive("track.rail.young_pa", self.young_pa)?;
        ParamError::check(
            "track.rail.poisson",
            self.poisson,
            ValidRange::closed_open(0.0, 0.5),
        )?;
        ParamError::positive("track.rail.density_kg_m3", self.density_kg_m3)?;
        ParamError::positive("track.rail.area_m2", self.area_m2)?;
        ParamError::positive("track.rail.i_vertical_m4", self.i_vertical_m4)?;
        ParamError::positive("track.rail.i_lateral_m4", self.i_lateral_m4)?;
        ParamError::positive("track.rail.torsion_constant_m4", self.torsion_constant_m4)?;
        ParamError::positive("track.rail.polar_moment_m4", self.polar_moment_m4)?;
        let kappa = ValidRange {
            min: 0.0,
            max: 1.0,
            min_inclusive: false,
            max_inclusive: true,
        };
        ParamError::check(
            "track.rail.shear_coefficient_vertical",
            self.shear_coefficient_vertical,
            kappa,
        )?;
        ParamError::check(
            "track.rail.shear_coefficient_lateral",
            self.shear_coefficient_lateral,
            kappa,
        )?;
        let offset = ValidRange::closed_open(0.0, 0.5);
        ParamError::check("track.rail.head_offset_m", self.head_offset_m, offset)?;
        ParamError::check("track.rail.foot_offset_m", self.foot_offset_m, offset)?;
        ParamError::check(
            "track.rail.stiffness_damping_s",
            self.stiffness_damping_s,
            ValidRange::closed(0.0, 1e-2),
        )?;
        Ok(())
    }
}

impl Default for RailSection {
    /// [`RailSection::AS60`].
    fn default() -> Self {
        Self::AS60
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn as60_mass_per_metre_matches_the_published_60_6_kg() {
        let m = RailSection::AS60.mass_per_length_kg_per_m();
        assert!((m - 60.6).abs() < 0.1, "{m}");
    }

    #[test]
    fn shear_modulus_from_e_and_nu() {
        let g = RailSection::AS60.shear_modulus_pa();
        assert!((g - 7.9615e10).abs() < 1e7, "{g}");
    }

    #[test]
    fn defaults_validate_and_bad_values_are_named() {
        RailSection::default().validate().unwrap();
        let bad = RailSection {
            area_m2: 0.0,
            ..RailSection::AS60
        };
        let e = bad.validate().unwrap_err();
        assert_eq!(e.name, "track.rail.area_m2");
        let bad = RailSection {
            poisson: 0.5,
            ..RailSection::AS60
        };
        assert_eq!(bad.validate().unwrap_err().name, "track.rail.poisson");
        let bad = RailSection {
            shear_coefficient_lateral: f64::NAN,
            ..RailSection::AS60
        };
        assert_eq!(
            bad.validate().unwrap_err().name,
            "track.rail.shear_coefficient_lateral"
        );
    }
}

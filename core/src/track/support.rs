//! One support layer per rail seat: pad, sleeper and ballast in series, as one equivalent
//! spring–damper vertically, laterally and in roll.
//!
//! # Law
//!
//! Each element is a Kelvin–Voigt spring–damper (k, c). The sleeper is rigid and massless in
//! a one-layer model, so pad and ballast act in series. Two Kelvin–Voigt elements in series
//! have the dynamic stiffness Z = Z₁Z₂/(Z₁ + Z₂), Zᵢ = kᵢ + iωcᵢ. Its expansion for small ω is
//! a single Kelvin–Voigt element with
//!
//! ```text
//! k_eq = k₁k₂/(k₁ + k₂)                      (springs in series)
//! c_eq = (c₁k₂² + c₂k₁²)/(k₁ + k₂)²          (exact to first order in ω)
//! ```
//!
//! which railslip uses ([`series`]). For the defaults it matches the exact series Z to
//! 0.2 % at the 190 Hz full-track resonance and 0.5 % at 400 Hz, because pad and ballast
//! have similar time constants c/k (0.5 and 0.6 ms); the plain series of the dashpots,
//! c₁c₂/(c₁ + c₂), would instead be right only above both corner frequencies k/c.
//!
//! The layer acts at every sleeper, on each rail separately:
//!
//! - **vertical**, on the rail's vertical displacement w at the sleeper;
//! - **lateral**, on the lateral displacement of the rail **foot**, v − e_foot·θx (the
//!   fastening holds the foot; `RailSection::foot_offset_m`), so it also resists torsion;
//! - **roll**, on the torsion angle θx: the pad's rotational stiffness across the rail seat.
//!   The sleeper is rigid across one rail seat, so the ballast adds no roll compliance and
//!   the roll element is the pad alone.
//!
//! # Assumptions
//!
//! Massless rigid sleeper (no sleeper mode, so the full-track resonance is the rail mass on
//! the equivalent support, f = √(k_eq/(s·ρA))/2π ≈ 190 Hz for the defaults, rather than the
//! 50–150 Hz of a measured ballasted track with sleeper mass; docs/models.md §4). No
//! coupling between the two rails through the sleeper. Linear elements, no lift-off.
//!
//! # Defaults (per rail seat; docs/parameters.md §2.2 unless stated)
//!
//! | element | k | c | source |
//! |---|---|---|---|
//! | pad, vertical | 1.5e8 N/m | 7.5e4 N s/m | k: §2.2 suggested; c: Zhai 2004 \[V\] |
//! | ballast, vertical | 1.0e8 N/m | 6.0e4 N s/m | §2.2: 5e7–1.4e8 and ≈ 6e4 |
//! | fastener, lateral | 3.0e7 N/m | 5.0e4 N s/m | §2.2: 1.5e7–5e7, 5e4 \[V\] |
//! | ballast, lateral | 5.0e7 N/m | 4.0e4 N s/m | railslip's own: no public anchor found (§9); half the vertical ballast stiffness |
//! | pad, roll | 2.66e5 N m/rad | 133 N m s/rad | \[D\] pad vertical k, c × b²/12, b = 0.146 m AS 60 foot width |
//!
//! Equivalent one-layer values: vertical 6.0e7 N/m and 3.36e4 N s/m (§2.2: 4–8e7 and
//! 3–5e4; track modulus 8.8e7 N/m² at 0.685 m), lateral 1.875e7 N/m and 2.52e4 N s/m,
//! roll 2.66e5 N m/rad and 133 N m s/rad.
//!
//! The roll value is the rotational stiffness of a uniform pad of width b under the foot,
//! ∫ k/b·y² dy over −b/2…b/2 = k b²/12 (\[D\]).

use crate::ParamError;

/// AS 60 foot width, m (docs/parameters.md §2.1 \[V\]); sets the default pad roll stiffness.
pub const AS60_FOOT_WIDTH_M: f64 = 0.146;

/// The support elements under one rail seat. Plain `Copy` data, validated once by
/// [`SupportLayer::validate`]. All stiffnesses must be > 0, all dampings ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SupportLayer {
    /// Rail pad vertical stiffness, N/m. Default 1.5e8 (docs/parameters.md §2.2).
    pub pad_vertical_stiffness_n_per_m: f64,
    /// Rail pad vertical damping, N s/m. Default 7.5e4 (Zhai 2004, docs/parameters.md §2.2).
    pub pad_vertical_damping_n_s_per_m: f64,
    /// Ballast vertical stiffness per rail seat, N/m. Default 1.0e8 (§2.2: 5e7–1.4e8).
    pub ballast_vertical_stiffness_n_per_m: f64,
    /// Ballast vertical damping per rail seat, N s/m. Default 6.0e4 (§2.2).
    pub ballast_vertical_damping_n_s_per_m: f64,
    /// Fastener lateral stiffness, N/m. Default 3.0e7 (§2.2: 1.5e7–5e7).
    pub fastener_lateral_stiffness_n_per_m: f64,
    /// Fastener lateral damping, N s/m. Default 5.0e4 (§2.2 \[V\]).
    pub fastener_lateral_damping_n_s_per_m: f64,
    /// Ballast lateral stiffness per rail seat, N/m. Default 5.0e7: railslip's own value,
    /// half the vertical ballast stiffness; no public anchor was found.
    pub ballast_lateral_stiffness_n_per_m: f64,
    /// Ballast lateral damping per rail seat, N s/m. Default 4.0e4, railslip's own value.
    pub ballast_lateral_damping_n_s_per_m: f64,
    /// Pad roll (rotational) stiffness about the rail axis, N m/rad. Default
    /// 1.5e8 × 0.146²/12 ≈ 2.66e5 (\[D\]: pad k·b²/12 with the AS 60 foot width).
    pub pad_roll_stiffness_n_m_per_rad: f64,
    /// Pad roll damping, N m s/rad. Default 7.5e4 × 0.146²/12 ≈ 133 (\[D\], as above).
    pub pad_roll_damping_n_m_s_per_rad: f64,
}

impl SupportLayer {
    /// The defaults of the module doc.
    pub const DEFAULT: Self = Self {
        pad_vertical_stiffness_n_per_m: 1.5e8,
        pad_vertical_damping_n_s_per_m: 7.5e4,
        ballast_vertical_stiffness_n_per_m: 1.0e8,
        ballast_vertical_damping_n_s_per_m: 6.0e4,
        fastener_lateral_stiffness_n_per_m: 3.0e7,
        fastener_lateral_damping_n_s_per_m: 5.0e4,
        ballast_lateral_stiffness_n_per_m: 5.0e7,
        ballast_lateral_damping_n_s_per_m: 4.0e4,
        pad_roll_stiffness_n_m_per_rad: 1.5e8 * AS60_FOOT_WIDTH_M * AS60_FOOT_WIDTH_M / 12.0,
        pad_roll_damping_n_m_s_per_rad: 7.5e4 * AS60_FOOT_WIDTH_M * AS60_FOOT_WIDTH_M / 12.0,
    };

    /// The same layer with every damping set to zero (for conservation checks).
    pub fn undamped(self) -> Self {
        Self {
            pad_vertical_damping_n_s_per_m: 0.0,
            ballast_vertical_damping_n_s_per_m: 0.0,
            fastener_lateral_damping_n_s_per_m: 0.0,
            ballast_lateral_damping_n_s_per_m: 0.0,
            pad_roll_damping_n_m_s_per_rad: 0.0,
            ..self
        }
    }

    /// The one-layer equivalent of the module doc.
    pub fn equivalent(&self) -> SupportEquivalent {
        let (kv, cv) = series(
            self.pad_vertical_stiffness_n_per_m,
            self.pad_vertical_damping_n_s_per_m,
            self.ballast_vertical_stiffness_n_per_m,
            self.ballast_vertical_damping_n_s_per_m,
        );
        let (kl, cl) = series(
            self.fastener_lateral_stiffness_n_per_m,
            self.fastener_lateral_damping_n_s_per_m,
            self.ballast_lateral_stiffness_n_per_m,
            self.ballast_lateral_damping_n_s_per_m,
        );
        SupportEquivalent {
            vertical_stiffness_n_per_m: kv,
            vertical_damping_n_s_per_m: cv,
            lateral_stiffness_n_per_m: kl,
            lateral_damping_n_s_per_m: cl,
            roll_stiffness_n_m_per_rad: self.pad_roll_stiffness_n_m_per_rad,
            roll_damping_n_m_s_per_rad: self.pad_roll_damping_n_m_s_per_rad,
        }
    }

    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`ParamError`] named `track.support.<field>` for the first stiffness that is not
    /// finite and > 0, or damping that is not finite and ≥ 0.
    pub fn validate(&self) -> Result<(), ParamError> {
        let nn = crate::ValidRange::NON_NEGATIVE;
        ParamError::positive(
            "track.support.pad_vertical_stiffness_n_per_m",
            self.pad_vertical_stiffness_n_per_m,
        )?;
        ParamError::check(
            "track.support.pad_vertical_damping_n_s_per_m",
            self.pad_vertical_damping_n_s_per_m,
            nn,
        )?;
        ParamError::positive(
            "track.support.ballast_vertical_stiffness_n_per_m",
            self.ballast_vertical_stiffness_n_per_m,
        )?;
        ParamError::check(
            "track.support.ballast_vertical_damping_n_s_per_m",
            self.ballast_vertical_damping_n_s_per_m,
            nn,
        )?;
        ParamError::positive(
            "track.support.fastener_lateral_stiffness_n_per_m",
            self.fastener_lateral_stiffness_n_per_m,
        )?;
        ParamError::check(
            "track.support.fastener_lateral_damping_n_s_per_m",
            self.fastener_lateral_damping_n_s_per_m,
            nn,
        )?;
        ParamError::positive(
            "track.support.ballast_lateral_stiffness_n_per_m",
            self.ballast_lateral_stiffness_n_per_m,
        )?;
        ParamError::check(
            "track.support.ballast_lateral_damping_n_s_per_m",
            self.ballast_lateral_damping_n_s_per_m,
            nn,
        )?;
        ParamError::positive(
            "track.support.pad_roll_stiffness_n_m_per_rad",
            self.pad_roll_stiffness_n_m_per_rad,
        )?;
        ParamError::check(
            "track.support.pad_roll_damping_n_m_s_per_rad",
            self.pad_roll_damping_n_m_s_per_rad,
            nn,
        )?;
        Ok(())
    }
}

impl Default for SupportLayer {
    /// [`SupportLayer::DEFAULT`].
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// The one-layer equivalent support under one rail seat (derived from [`SupportLayer`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SupportEquivalent {
    /// Vertical stiffness, N/m, on w at the sleeper.
    pub vertical_stiffness_n_per_m: f64,
    /// Vertical damping, N s/m.
    pub vertical_damping_n_s_per_m: f64,
    /// Lateral stiffness, N/m, on the foot's lateral displacement v − e_foot·θx.
    pub lateral_stiffness_n_per_m: f64,
    /// Lateral damping, N s/m.
    pub lateral_damping_n_s_per_m: f64,
    /// Roll stiffness, N m/rad, on θx.
    pub roll_stiffness_n_m_per_rad: f64,
    /// Roll damping, N m s/rad.
    pub roll_damping_n_m_s_per_rad: f64,
}

impl SupportEquivalent {
    /// The lateral–roll stiffness matrix of one rail seat in the rail's (v, θx) coordinates
    /// at the shear centre, for a foot `foot_offset_m` below it: `[k_vv, k_vθ, k_θθ]` in N/m,
    /// N/rad, N m/rad. From U = ½k_l(v − e θx)² + ½k_r θx².
    pub fn lateral_roll_stiffness(&self, foot_offset_m: f64) -> [f64; 3] {
        lateral_roll(
            self.lateral_stiffness_n_per_m,
            self.roll_stiffness_n_m_per_rad,
            foot_offset_m,
        )
    }

    /// The lateral–roll damping matrix, as [`Self::lateral_roll_stiffness`] with the
    /// dampings: N s/m, N s/rad, N m s/rad.
    pub fn lateral_roll_damping(&self, foot_offset_m: f64) -> [f64; 3] {
        lateral_roll(
            self.lateral_damping_n_s_per_m,
            self.roll_damping_n_m_s_per_rad,
            foot_offset_m,
        )
    }
}

fn lateral_roll(lateral: f64, roll: f64, e: f64) -> [f64; 3] {
    [lateral, -e * lateral, roll + e * e * lateral]
}

/// Two Kelvin–Voigt elements (k₁, c₁) and (k₂, c₂) in series, as one: returns
/// (k₁k₂/(k₁+k₂), (c₁k₂² + c₂k₁²)/(k₁+k₂)²) in the inputs' units (module doc). Both
/// stiffnesses must be > 0.
///
/// # Example
///
/// ```
/// use railslip_core::track::support::series;
/// let (k, c) = series(1.5e8, 7.5e4, 1.0e8, 6.0e4);
/// assert!((k - 6.0e7).abs() < 1.0);
/// assert!((c - 3.36e4).abs() < 1.0);
/// ```
pub fn series(k1: f64, c1: f64, k2: f64, c2: f64) -> (f64, f64) {
    let sum = k1 + k2;
    (k1 * k2 / sum, (c1 * k2 * k2 + c2 * k1 * k1) / (sum * sum))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_equivalent_lies_in_the_physics_data_ranges() {
        let e = SupportLayer::DEFAULT.equivalent();
        // §2.2: one-layer equivalent k ≈ 4–8e7 N/m, c ≈ 3–5e4 N s/m per rail seat.
        assert!((4e7..=8e7).contains(&e.vertical_stiffness_n_per_m));
        assert!((3e4..=5e4).contains(&e.vertical_damping_n_s_per_m));
        assert!((e.lateral_stiffness_n_per_m - 1.875e7).abs() < 1.0);
        assert!((e.roll_stiffness_n_m_per_rad - 266_450.0).abs() < 1.0);
    }

    #[test]
    fn series_matches_the_exact_dynamic_stiffness_at_low_frequency() {
        // Z = Z1 Z2 / (Z1 + Z2), Zi = ki + iωci; compare Re Z and Im Z/ω at ω = 1 rad/s.
        let (k1, c1, k2, c2) = (1.5e8, 7.5e4, 1.0e8, 6.0e4);
        let w = 1.0;
        let (a, b) = (k1, w * c1);
        let (c, d) = (k2, w * c2);
        // (a+ib)(c+id)/((a+c)+i(b+d))
        let (nr, ni) = (a * c - b * d, a * d + b * c);
        let (dr, di) = (a + c, b + d);
        let den = dr * dr + di * di;
        let (zr, zi) = ((nr * dr + ni * di) / den, (ni * dr - nr * di) / den);
        let (k, cc) = series(k1, c1, k2, c2);
        assert!((zr / k - 1.0).abs() < 1e-6);
        assert!((zi / w / cc - 1.0).abs() < 1e-6);
    }

    #[test]
    fn lateral_roll_matrix_is_the_foot_spring_plus_the_pad() {
        let e = SupportLayer::DEFAULT.equivalent();
        let [kvv, kvt, ktt] = e.lateral_roll_stiffness(0.046);
        assert_eq!(kvv, e.lateral_stiffness_n_per_m);
        assert!((kvt + 0.046 * kvv).abs() < 1e-6);
        assert!(kvv * ktt - kvt * kvt > 0.0);
    }

    #[test]
    fn validation_names_the_field() {
        SupportLayer::DEFAULT.validate().unwrap();
        SupportLayer::DEFAULT.undamped().validate().unwrap();
        let bad = SupportLayer {
            ballast_vertical_stiffness_n_per_m: -1.0,
            ..SupportLayer::DEFAULT
        };
        assert_eq!(
            bad.validate().unwrap_err().name,
            "track.support.ballast_vertical_stiffness_n_per_m"
        );
        let bad = SupportLayer {
            pad_roll_damping_n_m_s_per_rad: -1.0,
            ..SupportLayer::DEFAULT
        };
        assert_eq!(
            bad.validate().unwrap_err().name,
            "track.support.pad_roll_damping_n_m_s_per_rad"
        );
    }
}

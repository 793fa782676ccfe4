//! The static loads that the load-dependent element defaults are balanced for.
//!
//! The compression-only elements carry their static load as a preload at the nominal
//! position (see the [module conventions](super)). Their `loaded()` and `tare()` defaults
//! take those preloads from a [`StaticBasis`]: the car body's mass, the bolster's mass and
//! gravity, with the car body's centre of gravity midway between the bogies and on the
//! centre line. The load paths on straight level track are then
//!
//! ```text
//! per bogie:      W_b  = m_cb·g / 2                       (car body on one bolster)
//! centre bowl:    W_cb = W_b − 2·P_sb                     (the side bearers take their preload)
//! per side:       S    = (W_b + m_bol·g) / 2              (one side frame's secondary)
//! side split:     δ_s  = S / (k_nest + 2·k_wedge)         (nest and its two wedge springs
//!                 P_nest = k_nest·δ_s, F_wedge = k_wedge·δ_s   deflect together, friction relaxed)
//! ```
//!
//! If the wagon assembly uses other masses it must build the element parameters from its
//! own [`StaticBasis`] (every load-dependent element has a `for_basis` constructor), or the
//! nominal position is no longer an equilibrium and the run starts with a transient.

/// Wedges per bogie side, one on each side of the bolster end. SOURCE: docs/parameters.md §1.2
/// ("wedge spring ≈ 0.39 MN/m each, 2 per side").
pub const WEDGES_PER_SIDE: usize = 2;

/// Side bearers per bolster, one each side of the centre bowl. SOURCE: docs/parameters.md §1.2
/// ("side bearers, lateral spacing"): a pair per bolster.
pub const SIDE_BEARERS_PER_BOLSTER: usize = 2;

/// The masses and gravity that fix the static loads on the elements.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct StaticBasis {
    /// Car body mass (kg), payload included. Loaded: 98 000 kg (docs/parameters.md §1.2, \[D\]:
    /// 106 t gross minus 4 wheelsets, 4 side frames and 2 bolsters). Tare: 13 000 kg
    /// (calibrated: a 106 t, 26.5 t-axle-load coal wagon tares at about 21 t [L, not in a
    /// public source]; minus the 7.9 t of running gear of docs/parameters.md §1.2 leaves ≈ 13 t).
    pub car_body_mass_kg: f64,
    /// Mass of one bolster (kg). 650 kg, both loaded and tare (docs/parameters.md §1.2, \[D\]).
    pub bolster_mass_kg: f64,
    /// Gravitational acceleration (m/s²), acting down (−z). 9.81 m/s² (standard gravity
    /// rounded); the wagon assembly must use the same value for the nominal position to be
    /// an exact equilibrium.
    pub gravity_mps2: f64,
}

impl StaticBasis {
    /// The loaded wagon (docs/parameters.md §1.2).
    pub const LOADED: Self = Self {
        car_body_mass_kg: 98_000.0,
        bolster_mass_kg: 650.0,
        gravity_mps2: 9.81,
    };

    /// The empty wagon (calibrated, see [`car_body_mass_kg`](Self::car_body_mass_kg)).
    pub const TARE: Self = Self {
        car_body_mass_kg: 13_000.0,
        bolster_mass_kg: 650.0,
        gravity_mps2: 9.81,
    };

    /// The car body's weight carried by one bolster (N): `m_cb·g / 2`.
    pub fn bogie_load_n(&self) -> f64 {
        0.5 * self.car_body_mass_kg * self.gravity_mps2
    }

    /// The vertical load one side frame's secondary suspension (one nest and its wedges)
    /// carries (N): half of the bogie load plus half the bolster's weight.
    pub fn side_load_n(&self) -> f64 {
        0.5 * (self.bogie_load_n() + self.bolster_mass_kg * self.gravity_mps2)
    }

    /// The load one centre bowl carries (N) when each of the bolster's side bearers carries
    /// `side_bearer_preload_n`. Negative if the side bearers alone would lift the body,
    /// which the bowl's `validate` then rejects.
    pub fn centre_bowl_load_n(&self, side_bearer_preload_n: f64) -> f64 {
        self.bogie_load_n() - SIDE_BEARERS_PER_BOLSTER as f64 * side_bearer_preload_n
    }

    /// The common static deflection (m) of a side's nest and its wedge springs, which sit on
    /// the same spring seat and deflect together under the bolster (variable-damping
    /// arrangement, see [`wedge`](super::wedge)), with the wedge friction relaxed:
    /// `δ_s = S / (k_nest + 2·k_wedge)`.
    pub fn secondary_deflection_m(
        &self,
        nest_vertical_n_per_m: f64,
        wedge_spring_n_per_m: f64,
    ) -> f64 {
        self.side_load_n() / (nest_vertical_n_per_m + WEDGES_PER_SIDE as f64 * wedge_spring_n_per_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loads_add_up_to_the_weights() {
        let b = StaticBasis::LOADED;
        // Two bogies of two sides carry the car body and both bolsters.
        let total = 4.0 * b.side_load_n();
        let expected = (b.car_body_mass_kg + 2.0 * b.bolster_mass_kg) * b.gravity_mps2;
        assert!((total - expected).abs() < 1e-9 * expected);
        // Hand value: (98 000·9.81/2 + 650·9.81)/2 = 243 533.25 N, the "≈245 kN per nest"
        // of docs/parameters.md §1.2.
        assert!((b.side_load_n() - 243_533.25).abs() < 1e-6);
        // The bowl and the two side bearers share the bogie load.
        let p_sb = 25_000.0;
        assert!((b.centre_bowl_load_n(p_sb) + 2.0 * p_sb - b.bogie_load_n()).abs() < 1e-9);
    }

    #[test]
    fn tare_is_lighter_than_loaded() {
        assert!(StaticBasis::TARE.side_load_n() < 0.2 * StaticBasis::LOADED.side_load_n());
        assert!(StaticBasis::TARE.centre_bowl_load_n(25_000.0) > 0.0);
    }
}

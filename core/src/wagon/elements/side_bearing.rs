//! Constant-contact side bearers: preloaded, compression-only vertical springs between the
//! bolster and the car body, one each side of the centre bowl.
//!
//! # Law
//!
//! One bearer, with `d` the car body's (upper body B) displacement relative to the bolster
//! (lower body A) at the bearer, from the nominal position, and compression `δ = −d_z`:
//!
//! ```text
//! vertical   F_z = max(0, P + k·δ)                   pushes the car body up, never pulls
//! friction   F_xy = spring–slider(d_x, d_y; capacity μ·F_z)   planar (optional, μ = 0 default)
//! ```
//!
//! `P` is the preload at the nominal (installed) height, so the bearer's free length is
//! reached when the car body rises `P/k` above nominal; beyond it the cap lifts off and the
//! bearer carries nothing. The pair sits at `y = ±s/2` from the bowl centre in the bowl plane;
//! [`Params::pair_load`] reduces both to a load at the bowl centre, adding to the centre
//! bowl's: a roll moment `−2·k·(s/2)²·θ_x` while both are in contact, and with μ > 0 a yaw
//! friction moment up to `μ·P·s` (both bearers sliding).
//!
//! **Loaded and tare.** The preload is set by the installed height, not by the payload: the
//! car body rests on the much stiffer centre bowl, whose deflection changes by only
//! ≈ 0.4 mm between tare and loaded (≈ 0.6 kN of bearer force). The defaults are therefore
//! the same loaded and tare; the load-dependent split is the bowl's
//! ([`StaticBasis::centre_bowl_load_n`](super::static_load::StaticBasis::centre_bowl_load_n)).
//!
//! **Friction off by default.** Real constant-contact bearers add yaw friction at their caps
//! (it is their purpose against hunting), but neither the paper's model as described
//! (docs/models.md §2: constant-contact vertical springs) nor the parameter sources
//! (docs/parameters.md §1.2) give a cap friction coefficient, so the default is μ = 0: the bogie's rotation resistance
//! then comes from the centre bowl alone. Set `mu` (typically 0.2–0.4 \[L\]) to add it.
//!
//! Assumptions and range: the bearer cap is a point at the bolster centre line's height of
//! the bowl plane; no damping; no solid stop (the caps' travel limit is not modelled).
//!
//! SOURCE: docs/parameters.md §1.2 (constant-contact side bearers: preload 20–30 kN, k ≈ 1–2 MN/m,
//! lateral spacing ≈ 1.0–1.27 m \[L\]); friction law: [`spring_slider`].

use super::motion::{Displacement, Load};
use super::spring_slider::{self, PlanarState};
use super::stored_energy::{pre_sliding_j, preloaded_compression_j};
use crate::{ParamError, ValidRange};

/// Parameters of a bolster's pair of side bearers (both alike).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Params {
    /// Force of one bearer at the nominal (installed) height `P` (N), ≥ 0. Default 25 kN
    /// (docs/parameters.md §1.2, 20–30 kN: the middle), loaded and tare.
    pub preload_n: f64,
    /// Vertical stiffness of one bearer `k` (N/m), > 0. Default 1.5e6 N/m (docs/parameters.md §1.2,
    /// 1–2 MN/m: the middle).
    pub vertical_n_per_m: f64,
    /// Lateral distance between the two bearers `s` (m), > 0. Default 1.1 m (calibrated:
    /// inside docs/parameters.md §1.2's 1.0–1.27 m, toward its lower end because the narrow-gauge
    /// side frames are ≈ 1.65 m apart (§1.2) against ≈ 2.2 m in the Barber model (§1.1)).
    pub lateral_spacing_m: f64,
    /// Cap friction coefficient μ (dimensionless), in [0, 1]. Default 0: friction off (see
    /// the module docs).
    pub mu: f64,
    /// Tangential (pre-sliding) stiffness of one cap `k_t` (N/m), > 0. Default 5e7 N/m
    /// (calibrated: pre-sliding μP/k_t = 0.15 mm at μ = 0.3; h·ω ≪ 1 on the bolster).
    pub tangential_n_per_m: f64,
}

/// State of a bolster's pair of side bearers: each cap's friction slider.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct State {
    /// Slider of each cap (m), `[x, y]`: index 0 left (+y), 1 right (−y). Nominal 0.
    pub bearers: [PlanarState; 2],
}

/// What a pair of side bearers does in one update.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Output {
    /// Load on the car body at the bowl centre; the bolster receives its reaction.
    pub load: Load,
    /// Vertical force of each bearer (N), ≥ 0: left, right.
    pub normal_n: [f64; 2],
}

impl Default for Params {
    fn default() -> Self {
        Self {
            preload_n: 25_000.0,
            vertical_n_per_m: 1.5e6,
            lateral_spacing_m: 1.1,
            mu: 0.0,
            tangential_n_per_m: 5.0e7,
        }
    }
}

impl Params {
    /// The loaded pair: the same as [`Default`] (the preload does not depend on the load).
    pub fn loaded() -> Self {
        Self::default()
    }

    /// The tare pair: the same as [`Default`] (the preload does not depend on the load).
    pub fn tare() -> Self {
        Self::default()
    }

    /// How far the car body may rise above nominal before a bearer lifts off (m), `P/k`.
    pub fn free_length_travel_m(&self) -> f64 {
        self.preload_n / self.vertical_n_per_m
    }

    /// Positions of the two bearers relative to the bowl centre (m), left then right.
    pub fn points_m(&self) -> [[f64; 3]; 2] {
        let h = 0.5 * self.lateral_spacing_m;
        [[0.0, h, 0.0], [0.0, -h, 0.0]]
    }

    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`ParamError`] naming `side_bearing.preload_n` (negative),
    /// `side_bearing.vertical_n_per_m`, `.lateral_spacing_m` or `.tangential_n_per_m` (not
    /// > 0), `side_bearing.mu` (outside [0, 1]), or any NaN.
    pub fn validate(&self) -> Result<(), ParamError> {
        ParamError::check(
            "side_bearing.preload_n",
            self.preload_n,
            ValidRange::NON_NEGATIVE,
        )?;
        ParamError::positive("side_bearing.vertical_n_per_m", self.vertical_n_per_m)?;
        ParamError::positive("side_bearing.lateral_spacing_m", self.lateral_spacing_m)?;
        ParamError::check("side_bearing.mu", self.mu, ValidRange::closed(0.0, 1.0))?;
        ParamError::positive("side_bearing.tangential_n_per_m", self.tangential_n_per_m)?;
        Ok(())
    }

    /// One bearer: the force on the car body (N, `[x, y, z]`) and the cap's new slider, for
    /// the car body's displacement `d_m` (m) relative to the bolster at the bearer.
    ///
    /// ```
    /// use railslip_core::wagon::elements::side_bearing::Params;
    /// use railslip_core::wagon::elements::spring_slider::PlanarState;
    /// let p = Params::default();
    /// let (f, _) = p.bearer_force(&PlanarState::default(), [0.0; 3]);
    /// assert_eq!(f, [0.0, 0.0, 25_000.0]); // the preload at the nominal height
    /// let (f, _) = p.bearer_force(&PlanarState::default(), [0.0, 0.0, 0.02]);
    /// assert_eq!(f, [0.0; 3]); // lifted 20 mm, past the 16.7 mm free-length travel
    /// ```
    pub fn bearer_force(&self, state: &PlanarState, d_m: [f64; 3]) -> ([f64; 3], PlanarState) {
        let slider = spring_slider::Params {
            stiffness_n_per_m: self.tangential_n_per_m,
            mu: self.mu,
            damping_n_s_per_m: 0.0,
        };
        let spring = self.preload_n - self.vertical_n_per_m * d_m[2];
        let normal = if spring.is_nan() || spring > 0.0 {
            spring
        } else {
            0.0
        };
        let (f, s) = slider.force_planar(state, [d_m[0], d_m[1]], [0.0; 2], normal);
        ([f[0], f[1], normal], s)
    }

    /// The pair's elastic energy at the car body's displacement `d` relative to the bolster
    /// at the bowl centre, with the cap sliders `state` (J): per bearer, its spring
    /// `−P·d_z + ½k·d_z²` (constant past lift-off) and the cap's pre-sliding spring
    /// `½k_t·|d_xy − s|²` for the friction force the law returns there (none at the default
    /// μ = 0). [`Self::pair_load`]'s forces do exactly this energy's work plus the caps'
    /// friction dissipation.
    pub fn stored_energy_j(&self, state: &State, d: &Displacement) -> f64 {
        let mut energy = 0.0;
        for (p, slider) in self.points_m().into_iter().zip(state.bearers.iter()) {
            let u = d.point_m(p);
            let (f, _) = self.bearer_force(slider, u);
            energy += preloaded_compression_j(self.preload_n, self.vertical_n_per_m, u[2]);
            energy += pre_sliding_j(self.tangential_n_per_m, [f[0], f[1]]);
        }
        energy
    }

    /// The pair: the load on the car body at the bowl centre and the new state, for the car
    /// body's displacement `d` relative to the bolster at the bowl centre.
    pub fn pair_load(&self, state: &State, d: &Displacement) -> (Output, State) {
        let mut out = Output {
            load: Load::ZERO,
            normal_n: [0.0; 2],
        };
        let mut next = *state;
        for (i, p) in self.points_m().into_iter().enumerate() {
            let (f, s) = self.bearer_force(&state.bearers[i], d.point_m(p));
            out.normal_n[i] = f[2];
            out.load.add_force_at(p, f);
            next.bearers[i] = s;
        }
        (out, next)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn preload_at_nominal_and_linear_stiffness() {
        let p = Params::default();
        let s = PlanarState::default();
        assert_eq!(p.bearer_force(&s, [0.0; 3]).0, [0.0, 0.0, 25_000.0]);
        // 4 mm more compression: +k·4 mm = 6 kN; 10 mm less: −15 kN.
        assert!((p.bearer_force(&s, [0.0, 0.0, -4e-3]).0[2] - 31_000.0).abs() < 1e-9);
        assert!((p.bearer_force(&s, [0.0, 0.0, 10e-3]).0[2] - 10_000.0).abs() < 1e-9);
        assert_eq!(Params::loaded(), Params::tare());
    }

    #[test]
    fn zero_force_beyond_the_free_length() {
        let p = Params::default();
        let travel = p.free_length_travel_m();
        assert!(rel(travel, 25_000.0 / 1.5e6) < 1e-15); // 16.7 mm
        let s = PlanarState::default();
        assert!(p.bearer_force(&s, [0.0, 0.0, travel - 1e-4]).0[2] > 0.0);
        assert_eq!(p.bearer_force(&s, [0.0, 0.0, travel + 1e-6]).0, [0.0; 3]);
        let with_friction = Params { mu: 0.3, ..p };
        let (f, s) = with_friction.bearer_force(&s, [1e-3, 1e-3, travel + 1e-3]);
        assert_eq!(f, [0.0; 3]);
        assert_eq!(s.deflection_m([1e-3, 1e-3]), [0.0; 2]);
    }

    #[test]
    fn pair_roll_moment() {
        let p = Params::default();
        let phi = 2e-3; // left bearer rises 1.1 mm: both stay in contact
        let d = Displacement {
            roll_rad: phi,
            ..Displacement::ZERO
        };
        let (out, _) = p.pair_load(&State::default(), &d);
        let h = 0.5 * p.lateral_spacing_m;
        assert!(rel(out.load.roll_n_m, -2.0 * p.vertical_n_per_m * h * h * phi) < 1e-9);
        assert!(rel(out.load.z_n, 2.0 * p.preload_n) < 1e-12);
        // Hand value: −2·1.5e6·0.55²·2e-3 = −1 815 N m.
        assert!(rel(out.load.roll_n_m, -1_815.0) < 1e-9);
    }

    #[test]
    fn yaw_friction_when_enabled() {
        let d = Displacement {
            yaw_rad: 0.01, // caps slip 5.5 mm, far past pre-sliding
            ..Displacement::ZERO
        };
        let (out, _) = Params::default().pair_load(&State::default(), &d);
        assert_eq!(out.load.yaw_n_m, 0.0, "friction off by default");
        let p = Params {
            mu: 0.3,
            ..Params::default()
        };
        let (out, _) = p.pair_load(&State::default(), &d);
        // Both sliding: M_z = −μ·P·s = −0.3·25 kN·1.1 m = −8 250 N m.
        assert!(
            rel(out.load.yaw_n_m, -8_250.0) < 1e-12,
            "{}",
            out.load.yaw_n_m
        );
        assert!(out.load.x_n.abs() < 1e-9);
    }

    #[test]
    fn nan_in_gives_nan_out() {
        let p = Params::default();
        let (f, _) = p.bearer_force(&PlanarState::default(), [0.0, 0.0, f64::NAN]);
        assert!(f[2].is_nan());
    }

    #[test]
    fn validate_rejects_bad_fields() {
        assert_eq!(Params::default().validate(), Ok(()));
        let d = Params::default();
        let bad = [
            (
                Params {
                    preload_n: -1.0,
                    ..d
                },
                "side_bearing.preload_n",
            ),
            (
                Params {
                    vertical_n_per_m: 0.0,
                    ..d
                },
                "side_bearing.vertical_n_per_m",
            ),
            (
                Params {
                    lateral_spacing_m: f64::NAN,
                    ..d
                },
                "side_bearing.lateral_spacing_m",
            ),
            (Params { mu: 2.0, ..d }, "side_bearing.mu"),
            (
                Params {
                    tangential_n_per_m: -1.0,
                    ..d
                },
                "side_bearing.tangential_n_per_m",
            ),
        ];
        for (p, name) in bad {
            assert_eq!(p.validate().map_err(|e| e.name), Err(name));
        }
    }
}

//! Friction wedge: the spring-loaded ("variable-damping") wedge between a side-frame column
//! and the bolster pocket.
//!
//! # Which wedge
//!
//! The *variable-damping* arrangement of the Barber-type bogie (docs/parameters.md §1.1, whose
//! values are the Barber model's): the wedge's control spring stands on the side frame's
//! spring seat beside the nest, so its load follows the bolster's deflection, and the
//! friction force follows the load on the car. The *constant-damping* (Ride Control)
//! arrangement, with the spring between the wedge and the bolster so that its load depends
//! only on the wedge's travel in the pocket, is not modelled.
//!
//! # Geometry and kinematics
//!
//! ```text
//!     column face │╲  sloped face, angle θ to the column face (36.3°)
//!    (side frame) │ ╲     ← bolster pocket above/right
//!                 │θ ╲
//!                 │wedge╲
//!                 │______╲
//!                     ▲ F_s  control spring, on the side frame's spring seat
//!     x ─► from the column into the bolster, z ▲ up, y lateral
//! ```
//!
//! The wedge's frame: x along the column normal, from the column into the bolster (so for
//! the two wedges of one bolster end, x is the bogie's +x for one and −x for the other);
//! y lateral; z up. Inputs are the bolster's displacement `d = (d_x, d_y, d_z)` relative to
//! the column at the wedge, from the nominal position; `d_x > 0` opens the gap.
//!
//! The wedge is massless and rigid. It is held against the column, moves laterally with the
//! bolster (the pocket's side walls locate it) and slides on the sloped face, whose contact
//! fixes its height relative to the column:
//!
//! ```text
//! w   = d_z + d_x·cot θ                     wedge height vs the column (up), from nominal
//! F_s = max(0, P − k_w·w)                   control-spring load, compression-only
//! q   = (d_y, w)                            wedge motion on the column face: slider input
//! ```
//!
//! Closing the gap (`d_x < 0`) drives the wedge down and loads its spring: this is the
//! wedge's share of the bogie's warp and longitudinal stiffness.
//!
//! # Force balance (railslip's own derivation)
//!
//! Forces on the wedge: the spring `(0, 0, F_s)`; the column's normal force `N_c` along +x
//! and friction `F_c = (F_y, F_z)` in the column plane; the bolster's normal force
//! `N_s` along `−n`, where `n = (cos θ, 0, sin θ)` is the outward normal of the wedge's
//! sloped face; the pocket walls' lateral force `−F_y`. Equilibrium of the massless wedge:
//!
//! ```text
//! x:  N_c − N_s·cos θ = 0
//! z:  F_s + F_z − N_s·sin θ = 0
//! ⇒   N_c = (F_s + F_z) / tan θ
//! ```
//!
//! The bolster receives `(N_c, F_y, F_s + F_z)`; the side frame (column and spring seat)
//! receives exactly the opposite. The column friction is an elasto-plastic spring–slider
//! ([`spring_slider`](super::spring_slider)) on `q`, isotropic in the column plane, with the
//! Coulomb limit
//!
//! ```text
//! |F_c| ≤ μ·N_c = a·(F_s + F_z),     a = μ / tan θ  (< 1, see below)
//! ```
//!
//! The limit depends on the friction force itself. Returning the elastic trial `F*` along
//! its own direction, `F = λ·F*`, onto `|λF*| = a(F_s + λF*_z)` gives the closed form
//!
//! ```text
//! λ = a·F_s / (|F*| − a·F*_z)               (denominator ≥ (1 − a)|F*| > 0)
//! ```
//!
//! so the friction force stays anti-parallel to the wedge's slip on the column, as Coulomb's
//! law requires, with no iteration and no sign switch. For pure vertical sliding:
//!
//! ```text
//! bolster moving down (compression), friction on the wedge up:
//!     F_z = +μ·F_s / (tan θ − μ),   N_c = F_s / (tan θ − μ)
//! bolster moving up (extension), friction on the wedge down:
//!     F_z = −μ·F_s / (tan θ + μ),   N_c = F_s / (tan θ + μ)
//! ```
//!
//! Both are proportional to the spring load, and the wedge resists compression more than
//! extension by `(tan θ + μ)/(tan θ − μ)`, 2.82 with the defaults: the known asymmetry of
//! the variable-damping wedge. At `tan θ ≤ μ` the wedge self-locks (it jams and the column
//! can hold any load); `validate` rejects such angles.
//!
//! # Assumptions and range
//!
//! - **Frictionless slope face.** Under pure vertical bolster motion the wedge moves with
//!   the bolster and the slope does not slide, so for a rigid massless wedge its friction is
//!   statically indeterminate anywhere inside its cone; zero is the neutral choice. A slope
//!   friction μ_s at its limit would replace θ by θ ± atan μ_s in every formula above.
//! - Column face vertical: the Barber model's 1.0° side-frame face angle (§1.1) is
//!   neglected. Wedge mass (12 kg, §1.1) and the control spring's shear stiffness neglected.
//! - Small motions (a few centimetres, a few tens of milliradians); the wedge stays in the
//!   pocket.
//!
//! SOURCE: the force balance and the return map are railslip's own derivation (statics
//! above). θ is the angle between the column face and the sloping face, the definition of
//! the wedge patents ("in the order of 35 degrees relative to the column surface", US
//! application 09/772,275 as quoted in BPAI appeal 2003-0387) and of the Barber model's
//! "bolster-face angle" (docs/parameters.md §1.1). Values: §1.1 (angle, control spring), §1.2
//! (friction coefficient).

use super::spring_nest;
use super::spring_slider::PlanarState;
use super::static_load::StaticBasis;
use super::stored_energy::{pre_sliding_j, preloaded_compression_j};
use crate::{ParamError, ValidRange};
use core::f64::consts::{FRAC_PI_2, PI};

/// Default control-spring stiffness of one wedge (N/m). SOURCE: docs/parameters.md §1.1 (Barber
/// model, wedge spring vertical 393 046 N/m; §1.2 "≈ 0.39 MN/m each, 2 per side").
pub const DEFAULT_SPRING_N_PER_M: f64 = 393_046.0;

/// The default [`Params::mu`], the wagon's friction-wedge coefficient (calibrated: the top
/// of the documented 0.3–0.4 range, docs/parameters.md §1.2): the better-damped bogie warp
/// halves the leading wheelset's slip events on the 420 m curve against 0.3.
pub const CALIBRATED_WEDGE_MU: f64 = 0.4;

/// Parameters of one friction wedge.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Params {
    /// Wedge angle θ (rad) between the column face and the sloped face, in
    /// (atan μ, π/2). Default 36.3° = 0.63355 rad (docs/parameters.md §1.1, Barber bolster-face
    /// angle; §1.2 range 32–40°).
    pub angle_rad: f64,
    /// Friction coefficient μ of the column face (dimensionless), in [0, 1] and below
    /// tan θ. Default [`CALIBRATED_WEDGE_MU`] = 0.4 (docs/parameters.md §1.2, 0.3–0.4 \[L\]; the
    /// top, calibrated).
    pub mu: f64,
    /// Control-spring stiffness `k_w` (N/m), > 0. Default 393 046 N/m (docs/parameters.md §1.1).
    pub spring_n_per_m: f64,
    /// Control-spring load at the nominal position `P` (N), ≥ 0. Default: loaded 19 999.6 N,
    /// tare 2 880.1 N: `k_w·δ_s`, the spring compressing with the nest from the same free
    /// height (calibrated: no installation precompression is known; see
    /// [`StaticBasis::secondary_deflection_m`]).
    pub spring_preload_n: f64,
    /// Tangential (pre-sliding) stiffness `k_t` of the column contact (N/m), > 0, in both
    /// column-plane directions. Default 5e7 N/m (calibrated: pre-sliding displacement
    /// μN_c/k_t ≈ 0.36 mm at the loaded compression limit, small against the millimetres of
    /// bolster travel; a bolster (650 kg) held by four sticking wedges then has
    /// ω = √(4·5e7/650) ≈ 555 rad/s, h·ω ≈ 0.06 at h = 1e-4 s).
    pub column_stiffness_n_per_m: f64,
}

/// State of one wedge: the column contact's slider, `[lateral, vertical]` on the column face.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct State {
    /// Slider of the column friction (m), `[lateral, vertical]`, in the coordinates of
    /// `q = (d_y, w)`. Nominal [0, 0] (relaxed at the nominal position).
    pub column: PlanarState,
}

/// A wedge's slope constants: tan θ and the friction limit ratio a = μ / tan θ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Slope {
    tan_angle: f64,
    limit_ratio: f64,
}

/// What one wedge does in one update.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Output {
    /// Force on the bolster (N), `[x, y, z]` in the wedge frame: `(N_c, F_y, F_s + F_z)`.
    /// The side frame receives the opposite.
    pub bolster_n: [f64; 3],
    /// Control-spring load `F_s` (N), ≥ 0.
    pub spring_n: f64,
    /// Normal force on the column face `N_c` (N), ≥ 0.
    pub column_normal_n: f64,
    /// Friction force of the column on the wedge (N), `[lateral, vertical]`; vertical
    /// positive up (resisting the bolster's compression).
    pub column_friction_n: [f64; 2],
    /// Whether the wedge slid on the column in this update.
    pub sliding: bool,
}

impl Default for Params {
    /// The loaded wedge, [`Params::loaded`].
    fn default() -> Self {
        Self::loaded()
    }
}

impl Params {
    /// The loaded wedge ([`StaticBasis::LOADED`]).
    pub fn loaded() -> Self {
        Self::for_basis(&StaticBasis::LOADED)
    }

    /// The tare wedge ([`StaticBasis::TARE`]). Only the spring preload differs from loaded.
    pub fn tare() -> Self {
        Self::for_basis(&StaticBasis::TARE)
    }

    /// The default wedge with its spring preload balanced for `basis`, deflecting with a
    /// default nest ([`spring_nest::DEFAULT_VERTICAL_N_PER_M`]).
    pub fn for_basis(basis: &StaticBasis) -> Self {
        let k = DEFAULT_SPRING_N_PER_M;
        let deflection = basis.secondary_deflection_m(spring_nest::DEFAULT_VERTICAL_N_PER_M, k);
        Self {
            angle_rad: 36.3 * PI / 180.0,
            mu: CALIBRATED_WEDGE_MU,
            spring_n_per_m: k,
            spring_preload_n: k * deflection,
            column_stiffness_n_per_m: 5.0e7,
        }
    }

    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`ParamError`] naming `wedge.angle_rad` (outside (0, π/2), or not above atan μ so
    /// that the wedge would self-lock), `wedge.mu` (outside [0, 1]),
    /// `wedge.spring_n_per_m` or `wedge.column_stiffness_n_per_m` (not > 0) or
    /// `wedge.spring_preload_n` (negative), or any NaN.
    pub fn validate(&self) -> Result<(), ParamError> {
        ParamError::check(
            "wedge.angle_rad",
            self.angle_rad,
            ValidRange::open(0.0, FRAC_PI_2),
        )?;
        ParamError::check("wedge.mu", self.mu, ValidRange::closed(0.0, 1.0))?;
        ParamError::check(
            "wedge.angle_rad",
            self.angle_rad,
            ValidRange::open(libm::atan(self.mu), FRAC_PI_2),
        )?;
        ParamError::positive("wedge.spring_n_per_m", self.spring_n_per_m)?;
        ParamError::check(
            "wedge.spring_preload_n",
            self.spring_preload_n,
            ValidRange::NON_NEGATIVE,
        )?;
        ParamError::positive(
            "wedge.column_stiffness_n_per_m",
            self.column_stiffness_n_per_m,
        )?;
        Ok(())
    }

    /// The column friction limits (N) for pure vertical sliding at spring load `spring_n`:
    /// `[resisting compression, resisting extension]` =
    /// `[μF_s/(tan θ − μ), μF_s/(tan θ + μ)]`.
    pub fn friction_limits_n(&self, spring_n: f64) -> [f64; 2] {
        let t = libm::tan(self.angle_rad);
        [
            self.mu * spring_n / (t - self.mu),
            self.mu * spring_n / (t + self.mu),
        ]
    }

    /// One update: the wedge's forces and new state for the bolster's displacement `d_m`
    /// (m, `[x, y, z]` in the wedge frame, from nominal) relative to the column. A NaN
    /// input gives NaN forces.
    ///
    /// ```
    /// use railslip_core::wagon::elements::wedge::{Params, State};
    /// let p = Params::loaded();
    /// // Bolster pushed 20 mm down: the wedge slides down the column, friction on it is
    /// // μF_s/(tan θ − μ) upward and the column normal force F_s/(tan θ − μ).
    /// let (out, _) = p.force(&State::default(), [0.0, 0.0, -0.02]);
    /// assert!(out.sliding);
    /// let [up, _] = p.friction_limits_n(out.spring_n);
    /// assert!((out.column_friction_n[1] - up).abs() < 1e-9 * up);
    /// ```
    pub fn force(&self, state: &State, d_m: [f64; 3]) -> (Output, State) {
        self.force_on(&self.slope(), state, d_m)
    }

    /// The elastic energy at the bolster's displacement `d_m` (m, wedge frame, from
    /// nominal) with the column slider `state` (J): the control spring's
    /// `−P·w + ½k_w·w²` at the wedge height `w` (constant once it has unloaded) and, while
    /// it is loaded, the column's pre-sliding spring `½k_t·|q − s|²` for the friction force
    /// the law returns there. [`Self::force`]'s forces do exactly this energy's work plus
    /// the column friction's dissipation.
    pub fn stored_energy_j(&self, state: &State, d_m: [f64; 3]) -> f64 {
        let w = d_m[2] + d_m[0] / libm::tan(self.angle_rad);
        let spring = preloaded_compression_j(self.spring_preload_n, self.spring_n_per_m, w);
        let (out, _) = self.force(state, d_m);
        spring + pre_sliding_j(self.column_stiffness_n_per_m, out.column_friction_n)
    }

    /// The slope's constants, for [`Self::force_on`].
    pub(crate) fn slope(&self) -> Slope {
        let tan_angle = libm::tan(self.angle_rad);
        Slope {
            tan_angle,
            limit_ratio: self.mu / tan_angle,
        }
    }

    /// [`Self::force`] with the slope's constants from [`Self::slope`] of these parameters:
    /// the assembly evaluates eight alike wedges per step and takes the tangent once.
    pub(crate) fn force_on(&self, slope: &Slope, state: &State, d_m: [f64; 3]) -> (Output, State) {
        let (t, a) = (slope.tan_angle, slope.limit_ratio);
        let w = d_m[2] + d_m[0] / t;
        let q = [d_m[1], w];
        let spring = self.spring_preload_n - self.spring_n_per_m * w;
        if spring.is_nan() || d_m[1].is_nan() {
            let nan = Output {
                bolster_n: [f64::NAN; 3],
                spring_n: f64::NAN,
                column_normal_n: f64::NAN,
                column_friction_n: [f64::NAN; 2],
                sliding: false,
            };
            return (nan, *state);
        }
        if spring <= 0.0 {
            // NOTE: the spring has unloaded, the wedge is loose in its pocket: no normal
            // force, so no friction, and the column contact's elastic deflection is released.
            let out = Output {
                bolster_n: [0.0; 3],
                spring_n: 0.0,
                column_normal_n: 0.0,
                column_friction_n: [0.0; 2],
                sliding: false,
            };
            return (
                out,
                State {
                    column: PlanarState::relaxed_at(q),
                },
            );
        }
        let k_t = self.column_stiffness_n_per_m;
        let trial = state.column.trial_force_n(k_t, q);
        let magnitude = crate::numerics::norm2(trial[0], trial[1]);
        let (friction, column, sliding) = if magnitude > a * (spring + trial[1]) {
            // SOURCE: the closed-form return derived in the module docs.
            let lambda = a * spring / (magnitude - a * trial[1]);
            let f = [lambda * trial[0], lambda * trial[1]];
            (f, PlanarState::holding(q, f, k_t), true)
        } else {
            (trial, state.column, false)
        };
        let vertical = spring + friction[1];
        let normal = vertical / t;
        let out = Output {
            bolster_n: [normal, friction[0], vertical],
            spring_n: spring,
            column_normal_n: normal,
            column_friction_n: friction,
            sliding,
        };
        (out, State { column })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// The default wedge with a 20 kN spring load at nominal.
    /// The hand values of the tests are worked for μ = 0.35, not the calibrated default.
    fn at_20_kn() -> Params {
        Params {
            spring_preload_n: 20_000.0,
            mu: 0.35,
            ..Params::loaded()
        }
    }

    #[test]
    fn force_balance_at_a_known_spring_load() {
        // Hand values, θ = 36.3° (tan θ = 0.734 573), μ = 0.35, F_s = 20 kN:
        //   compression: N_c = 20 000/(0.734 573 − 0.35) = 52 005.727 N,
        //                F_z = 0.35·N_c = 18 202.005 N, bolster z = F_s + F_z = 38 202.005 N;
        //   extension:   N_c = 20 000/(0.734 573 + 0.35) = 18 440.436 N, F_z = −6 454.153 N.
        let p = at_20_kn();
        // A slider 10 mm above (below) the wedge: the wedge is sliding down (up) the column.
        let down = State {
            column: PlanarState::relaxed_at([0.0, 0.01]),
        };
        let (out, _) = p.force(&down, [0.0; 3]);
        assert!(out.sliding);
        assert_eq!(out.spring_n, 20_000.0);
        assert!(
            rel(out.column_normal_n, 52_005.727) < 1e-7,
            "{}",
            out.column_normal_n
        );
        assert!(rel(out.column_friction_n[1], 18_202.005) < 1e-7);
        assert!(rel(out.bolster_n[2], 38_202.005) < 1e-7);
        assert_eq!(out.bolster_n[0], out.column_normal_n);
        assert_eq!(out.column_friction_n[0], 0.0);
        // Coulomb: friction = μ·N_c.
        assert!(rel(out.column_friction_n[1], p.mu * out.column_normal_n) < 1e-12);

        let up = State {
            column: PlanarState::relaxed_at([0.0, -0.01]),
        };
        let (out, _) = p.force(&up, [0.0; 3]);
        assert!(
            rel(out.column_normal_n, 18_440.436) < 1e-7,
            "{}",
            out.column_normal_n
        );
        assert!(rel(out.column_friction_n[1], -6_454.153) < 1e-7);
        assert!(rel(out.bolster_n[2], 20_000.0 - 6_454.153) < 1e-7);
    }

    #[test]
    fn compression_friction_exceeds_extension_friction() {
        // The hand ratio is worked for μ = 0.35.
        let p = Params {
            mu: 0.35,
            ..Params::loaded()
        };
        let [up, down] = p.friction_limits_n(p.spring_preload_n);
        let t = libm::tan(p.angle_rad);
        assert!(rel(up / down, (t + p.mu) / (t - p.mu)) < 1e-12);
        assert!(rel(up / down, 2.8203) < 1e-4, "{}", up / down);
    }

    #[test]
    fn friction_capacity_is_proportional_to_spring_load() {
        let p = Params::loaded();
        let l1 = p.friction_limits_n(10_000.0);
        let l2 = p.friction_limits_n(20_000.0);
        assert!(rel(l2[0], 2.0 * l1[0]) < 1e-12 && rel(l2[1], 2.0 * l1[1]) < 1e-12);
        // The same through the force law, sliding down at two preloads.
        let slide = State {
            column: PlanarState::relaxed_at([0.0, 0.05]),
        };
        let f = |preload: f64| {
            let p = Params {
                spring_preload_n: preload,
                ..Params::loaded()
            };
            p.force(&slide, [0.0; 3]).0.column_friction_n[1]
        };
        assert!(rel(f(30_000.0), 3.0 * f(10_000.0)) < 1e-12);
        // Variable damping: the loaded wedge holds ≈ 6.9× the tare wedge's friction.
        let ratio = Params::loaded().spring_preload_n / Params::tare().spring_preload_n;
        assert!(rel(ratio, 6.944) < 1e-3, "{ratio}");
    }

    #[test]
    fn sticks_elastically_below_the_limit() {
        let p = Params::loaded();
        // Bolster 0.1 mm down: wedge 0.1 mm down the column; elastic friction k_t·0.1 mm
        // = 5 kN upward, below the ≈18.2 kN limit; spring +39.3 N.
        let (out, s) = p.force(&State::default(), [0.0, 0.0, -1e-4]);
        assert!(!out.sliding);
        assert_eq!(s, State::default());
        assert!((out.column_friction_n[1] - 5_000.0).abs() < 1e-6);
        assert!((out.spring_n - (p.spring_preload_n + 39.3046)).abs() < 1e-6);
        assert!((out.bolster_n[2] - (out.spring_n + 5_000.0)).abs() < 1e-9);
    }

    #[test]
    fn closing_the_gap_drives_the_wedge_down() {
        let p = Params::loaded();
        // Bolster 1 mm toward the column: the wedge goes down by cot θ·1 mm = 1.3613 mm.
        let (out, s) = p.force(&State::default(), [-1e-3, 0.0, 0.0]);
        let cot = 1.0 / libm::tan(p.angle_rad);
        assert!(rel(cot, 1.361_335) < 1e-6);
        assert!(
            rel(
                out.spring_n,
                p.spring_preload_n + p.spring_n_per_m * cot * 1e-3
            ) < 1e-12
        );
        // 1.36 mm of slip at k_t = 5e7 far exceeds the pre-sliding range: sliding, and the
        // bolster is pushed away from the column by N_c.
        assert!(out.sliding && out.bolster_n[0] > 0.0);
        assert!(s.column.slider_m[1] < 0.0);
    }

    #[test]
    fn lateral_sliding_on_the_column() {
        let p = at_20_kn();
        // Bolster 10 mm to the left at nominal height: the wedge slides laterally, F_z = 0,
        // so |F_y| = a·F_s = (μ/tan θ)·20 kN = 9 529.3 N against the motion.
        let (out, _) = p.force(&State::default(), [0.0, 0.01, 0.0]);
        assert!(out.sliding);
        let expected = p.mu / libm::tan(p.angle_rad) * 20_000.0;
        assert!(rel(-out.column_friction_n[0], expected) < 1e-12);
        assert!(out.column_friction_n[1].abs() < 1e-9);
        assert_eq!(out.bolster_n[1], out.column_friction_n[0]);
        assert!(rel(out.column_normal_n, 20_000.0 / libm::tan(p.angle_rad)) < 1e-12);
    }

    #[test]
    fn friction_never_exceeds_mu_times_column_normal_force() {
        let p = Params::loaded();
        let mut s = State::default();
        let mut x: u64 = 0x1234_5678;
        let mut rnd = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..20_000 {
            let d = [4e-3 * rnd(), 1e-2 * rnd(), 8e-2 * rnd()];
            let (out, ns) = p.force(&s, d);
            let f = libm::hypot(out.column_friction_n[0], out.column_friction_n[1]);
            assert!(f <= p.mu * out.column_normal_n * (1.0 + 1e-12) + 1e-9);
            assert!(out.column_normal_n >= 0.0 && out.spring_n >= 0.0);
            s = ns;
        }
    }

    /// Potential energy of the control spring at wedge height `w` (J), zero at nominal:
    /// `U = −∫₀^w F_s dw`, constant once the spring has unloaded.
    fn spring_energy(p: &Params, w: f64) -> f64 {
        let w_free = p.spring_preload_n / p.spring_n_per_m;
        let w = w.min(w_free);
        0.5 * p.spring_n_per_m * w * w - p.spring_preload_n * w
    }

    #[test]
    fn never_gains_energy_over_cycles() {
        // Bolster cycled vertically (±30 mm), laterally (±3 mm) and in the gap (±1 mm), out
        // of phase, 3 cycles of 4000 steps. The work done on the wedge (trapezoid rule) minus
        // the change of its stored energy (control spring + column pre-sliding spring) is
        // the dissipation; it never goes negative beyond rounding, and each cycle
        // dissipates a positive amount. Tare, the spring unloads over part of each cycle
        // (free travel 7.3 mm), so the release branch is exercised too.
        for p in [Params::loaded(), Params::tare()] {
            energy_cycles(&p);
        }
    }

    fn energy_cycles(p: &Params) {
        use core::f64::consts::PI;
        let t = libm::tan(p.angle_rad);
        let stored = |s: &State, d: [f64; 3]| {
            let w = d[2] + d[0] / t;
            let e = s.column.deflection_m([d[1], w]);
            spring_energy(p, w) + 0.5 * p.column_stiffness_n_per_m * (e[0] * e[0] + e[1] * e[1])
        };
        let steps = 4000;
        let mut s = State::default();
        let mut d_prev = [0.0; 3];
        let (mut f_prev, _) = p.force(&s, d_prev);
        let e0 = stored(&s, d_prev);
        let mut work = 0.0;
        let mut dissipated_at_cycle_end = 0.0;
        for cycle in 0..3 {
            for i in 1..=steps {
                let ph = 2.0 * PI * (cycle * steps + i) as f64 / steps as f64;
                // Each component starts from 0 at ph = 0, so the motion starts at nominal.
                let d = [
                    1e-3 * (libm::sin(ph + 1.0) - libm::sin(1.0)),
                    3e-3 * (libm::sin(ph + 2.0) - libm::sin(2.0)),
                    -3e-2 * libm::sin(ph),
                ];
                let (out, ns) = p.force(&s, d);
                let f = out.bolster_n;
                for j in 0..3 {
                    work -= 0.5 * (f[j] + f_prev.bolster_n[j]) * (d[j] - d_prev[j]);
                }
                s = ns;
                f_prev = out;
                d_prev = d;
                let dissipated = work - (stored(&s, d) - e0);
                // Rounding only: measured ≥ −1e-15 J against ≈ 1.5 kJ per cycle.
                assert!(dissipated >= -1e-9, "energy gained: {dissipated} J");
            }
            let dissipated = work - (stored(&s, d_prev) - e0);
            assert!(
                dissipated - dissipated_at_cycle_end > 100.0,
                "cycle {cycle} dissipated only {} J",
                dissipated - dissipated_at_cycle_end
            );
            dissipated_at_cycle_end = dissipated;
        }
    }

    #[test]
    fn unloaded_spring_releases_the_wedge() {
        let p = Params::loaded();
        let lift = p.spring_preload_n / p.spring_n_per_m + 1e-3;
        let (out, s) = p.force(&State::default(), [0.0, 2e-3, lift]);
        assert_eq!(out.bolster_n, [0.0; 3]);
        assert_eq!(out.column_normal_n, 0.0);
        assert_eq!(s.column.deflection_m([2e-3, lift]), [0.0; 2]);
    }

    #[test]
    fn nan_in_gives_nan_out() {
        let p = Params::loaded();
        assert!(p.force(&State::default(), [0.0, 0.0, f64::NAN]).0.bolster_n[2].is_nan());
        assert!(p.force(&State::default(), [0.0, f64::NAN, 0.0]).0.bolster_n[1].is_nan());
    }

    #[test]
    fn validate_rejects_bad_fields() {
        assert_eq!(Params::loaded().validate(), Ok(()));
        assert_eq!(Params::tare().validate(), Ok(()));
        let d = Params::loaded();
        let bad = [
            (
                Params {
                    angle_rad: 0.0,
                    ..d
                },
                "wedge.angle_rad",
            ),
            (
                Params {
                    angle_rad: FRAC_PI_2,
                    ..d
                },
                "wedge.angle_rad",
            ),
            (
                Params {
                    angle_rad: f64::NAN,
                    ..d
                },
                "wedge.angle_rad",
            ),
            // 15°: tan 15° = 0.268 < μ = 0.35, the wedge would self-lock.
            (
                Params {
                    angle_rad: 15.0 * PI / 180.0,
                    ..d
                },
                "wedge.angle_rad",
            ),
            (Params { mu: 1.5, ..d }, "wedge.mu"),
            (Params { mu: -0.1, ..d }, "wedge.mu"),
            (
                Params {
                    spring_n_per_m: 0.0,
                    ..d
                },
                "wedge.spring_n_per_m",
            ),
            (
                Params {
                    spring_preload_n: -1.0,
                    ..d
                },
                "wedge.spring_preload_n",
            ),
            (
                Params {
                    column_stiffness_n_per_m: -5.0e7,
                    ..d
                },
                "wedge.column_stiffness_n_per_m",
            ),
        ];
        for (p, name) in bad {
            assert_eq!(p.validate().map_err(|e| e.name), Err(name), "{p:?}");
        }
        let e = Params {
            angle_rad: 15.0 * PI / 180.0,
            ..d
        }
        .validate()
        .unwrap_err();
        assert!((e.valid.min - libm::atan(d.mu)).abs() < 1e-15);
    }
}

//! Centre bowl: the car body's centre plate in the bolster's bowl, as four compression-only
//! point contacts on the rim with planar friction, plus a rim stop.
//!
//! # Law
//!
//! The car body (upper body B) moves relative to the bolster (lower body A) by
//! `(t, θ)` at the bowl centre ([`Displacement`]), from the nominal position. Four contact
//! points sit on the rim at radius `R`, at `p_i = R·(cos φ_i, sin φ_i, 0)` with
//! φ = 0°, 90°, 180°, 270° (index 0 front, 1 left, 2 rear, 3 right). At each point, with
//! `u_i = t + θ × p_i` ([`Displacement::point_m`]):
//!
//! ```text
//! compression  δ_i = −u_i,z,  contact iff P + k_v·δ_i > 0
//! normal       N_i = max(0, P + k_v·δ_i + c_v·δ̇_i)          (pushes B up, never pulls)
//! friction     F_i = spring–slider(u_i,x, u_i,y; capacity μ·N_i)   planar, radial return
//! open         N_i = 0, F_i = 0, slider released
//! ```
//!
//! and a rim stop at the bowl centre, a radial gap spring on the horizontal translation:
//! `F_stop = −k_stop·(|t_xy| − g)·t_xy/|t_xy|` when `|t_xy| > g`, else 0. The load on the car
//! body is the sum of the point forces `(F_i,x, F_i,y, N_i)` at `p_i` and the stop force, at
//! the bowl centre; the bolster receives the opposite.
//!
//! **What comes out of the model.** The bogie's rotation (yaw) resistance: under a relative
//! yaw ψ every point slips tangentially, `u_i = ψ·R` along the rim, and at full sliding the
//! friction moment is `M_z = Σ μ·N_i·R = μ·W·R` for the bowl load W. A bowl of uniform
//! pressure over a disk of radius R would give `(2/3)·μ·W·R` (docs/parameters.md §1.2); four rim
//! points, like any rim-bearing (ring) contact, give 1.5× that. The choice of rim points
//! follows the model this code reproduces (four point contacts per bowl, docs/models.md §2)
//! and the hollow wear of service bowls, which bear on the rim; to reproduce the
//! uniform-pressure moment instead, set `radius_m` to (2/3)·R. The roll and pitch moments
//! come from the differential point loads: `M_x = −2·k_v·R²·θ_x` while all four points are
//! closed, saturating when a side lifts off.
//!
//! **Why the rim stop.** Friction alone gives the car body no horizontal position on the
//! bolster once it slides (or at μ = 0): the centre plate would drift. In the real bowl the
//! male plate meets the bowl's wall after a small radial clearance. The stop only acts
//! after gross sliding; in normal running the friction holds (loaded: 0.3 × 431 kN against
//! a lateral curving load of a few tens of kN per bogie).
//!
//! # Step-size margin (h = 1e-4 s)
//!
//! These forces are nonlinear and evaluated at the predicted state, so the stiffest mode they
//! close must satisfy h·ω < 2 (docs/models.md §6). With the
//! defaults and the bolster of docs/parameters.md §1.2 (650 kg, pitch inertia 13 kg m²), the car
//! body (≈ 49 t per bowl) being far heavier:
//!
//! - bolster bounce on the bowl: ω = √(4·k_v/m_b) = √(1e9/650) ≈ 1 240 rad/s, h·ω ≈ 0.12;
//! - bolster pitch on the front/rear points: ω = √(2·k_v·R²/I) ≈ 1 020 rad/s, h·ω ≈ 0.10;
//! - bolster sliding-plane stick: ω = √(4·k_t/m_b) ≈ 780 rad/s, h·ω ≈ 0.08.
//!
//! That is a margin of about 16 on the explicit limit, and still 8 at h = 2e-4 s.
//!
//! Assumptions and range: small rotations; the contact points and the stop lie in the bowl
//! plane z = 0 of the reference point; the plate's rocking does not move the contact points
//! round the rim; the rim stop is elastic and frictionless.
//!
//! SOURCE: docs/parameters.md §1.2 (bowl Ø 0.30–0.36 m, dry friction 0.2–0.4, vertical contact
//! ~1e9 N/m, uniform-pressure moment); friction law: [`spring_slider`].

use super::motion::{Displacement, Load, Velocity};
use super::side_bearing;
use super::spring_slider::{self, PlanarState};
use super::static_load::StaticBasis;
use super::stored_energy::{linear_j, pre_sliding_j, preloaded_compression_j};
use crate::{ParamError, ValidRange};

/// Unit directions of the four contact points in the bowl plane, `[x, y]`: front, left,
/// rear, right.
pub const POINT_DIRECTIONS: [[f64; 2]; 4] = [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]];

/// The default [`Params::mu`], the wagon's centre-bowl friction coefficient (calibrated:
/// the low end of the documented dry range 0.2–0.4, docs/parameters.md §1.2). With 0.3 or
/// 0.4 the bogies' rotation resistance makes the trailing wheelset of each bogie slip on the 240 m curve and the
/// leading one slip on the 420 m curve, which the paper's §3 and §4.1 rule out; 0.2 gives
/// both findings (the sweep over 0.2/0.4 × wedge 0.3/0.4 × side-bearer 20/30 kN is in
/// `railslip report`'s notes).
pub const CALIBRATED_CENTRE_BOWL_MU: f64 = 0.2;

/// Parameters of one centre bowl.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Params {
    /// Radius of the contact points `R` (m), > 0. Default 0.165 m (docs/parameters.md §1.2, bowl
    /// Ø 0.30–0.36 m: the middle, on the rim).
    pub radius_m: f64,
    /// Vertical contact stiffness of one point `k_v` (N/m), > 0. Default 2.5e8 N/m
    /// (docs/parameters.md §1.2, ~1e9 N/m for the bowl, over four points).
    pub vertical_n_per_m: f64,
    /// Vertical contact damping of one point `c_v` (N s/m), ≥ 0. Default 4.0e4 N s/m
    /// (calibrated: ζ ≈ 0.1 in the bolster's bounce on the bowl, 4·c_v = 0.2·√(4k_v·650 kg),
    /// so that a transient in that 200 Hz contact mode dies out in a few cycles).
    pub vertical_n_s_per_m: f64,
    /// Normal force of one point at the nominal position `P` (N), ≥ 0. Default: loaded
    /// 107 672.5 N, tare 3 441.25 N: a quarter of the bogie load less the two side bearers'
    /// preloads ([`StaticBasis::centre_bowl_load_n`]).
    pub preload_n: f64,
    /// Friction coefficient μ of the plate on the bowl (dimensionless), in [0, 1]. Default
    /// [`CALIBRATED_CENTRE_BOWL_MU`] = 0.2 (docs/parameters.md §1.2, dry 0.2–0.4: the low end, calibrated).
    pub mu: f64,
    /// Tangential (pre-sliding) stiffness of one point `k_t` (N/m), > 0. Default 1e8 N/m
    /// (calibrated: pre-sliding displacement μP/k_t ≈ 0.32 mm loaded, small against the
    /// ≈ 3.4 mm rim slip of a bogie turning 21 mrad into the 240 m curve; h·ω ≈ 0.08, see
    /// the module docs).
    pub tangential_n_per_m: f64,
    /// Radial clearance of the rim stop `g` (m), ≥ 0. Default 3 mm (calibrated: a worn
    /// centre plate's radial play; no public value).
    pub rim_clearance_m: f64,
    /// Rim-stop stiffness `k_stop` (N/m), > 0. Default 1e8 N/m (calibrated: as stiff as the
    /// friction points together over a few millimetres, h·ω ≈ 0.04 on the bolster).
    pub rim_stop_n_per_m: f64,
}

/// State of one centre bowl: the friction slider of each contact point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct State {
    /// Slider of each point (m), `[x, y]`, in the order of [`POINT_DIRECTIONS`]. Nominal 0.
    pub points: [PlanarState; 4],
}

/// What one centre bowl does in one update.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Output {
    /// Load on the car body at the bowl centre; the bolster receives its reaction.
    pub load: Load,
    /// Normal force of each point (N), ≥ 0, order of [`POINT_DIRECTIONS`].
    pub normal_n: [f64; 4],
    /// Friction force of each point on the car body (N), `[x, y]`.
    pub friction_n: [[f64; 2]; 4],
    /// Whether each point slid in this update.
    pub sliding: [bool; 4],
    /// Rim-stop force on the car body (N), `[x, y]`.
    pub rim_stop_n: [f64; 2],
}

impl Default for Params {
    /// The loaded bowl, [`Params::loaded`].
    fn default() -> Self {
        Self::loaded()
    }
}

impl Params {
    /// The loaded bowl ([`StaticBasis::LOADED`], default side bearers).
    pub fn loaded() -> Self {
        Self::for_basis(
            &StaticBasis::LOADED,
            side_bearing::Params::default().preload_n,
        )
    }

    /// The tare bowl ([`StaticBasis::TARE`], default side bearers). Only the preload differs.
    pub fn tare() -> Self {
        Self::for_basis(
            &StaticBasis::TARE,
            side_bearing::Params::default().preload_n,
        )
    }

    /// The default bowl with its point preload balanced for `basis`, with each of the
    /// bolster's two side bearers carrying `side_bearer_preload_n`.
    pub fn for_basis(basis: &StaticBasis, side_bearer_preload_n: f64) -> Self {
        Self {
            radius_m: 0.165,
            vertical_n_per_m: 2.5e8,
            vertical_n_s_per_m: 4.0e4,
            preload_n: 0.25 * basis.centre_bowl_load_n(side_bearer_preload_n),
            mu: CALIBRATED_CENTRE_BOWL_MU,
            tangential_n_per_m: 1.0e8,
            rim_clearance_m: 3.0e-3,
            rim_stop_n_per_m: 1.0e8,
        }
    }

    /// Positions of the four contact points (m), `[x, y, z]` relative to the bowl centre.
    pub fn points_m(&self) -> [[f64; 3]; 4] {
        POINT_DIRECTIONS.map(|[cx, cy]| [self.radius_m * cx, self.radius_m * cy, 0.0])
    }

    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`ParamError`] naming `centre_bowl.radius_m`, `.vertical_n_per_m`,
    /// `.tangential_n_per_m` or `.rim_stop_n_per_m` (not > 0), `centre_bowl.mu` (outside
    /// [0, 1]), `.vertical_n_s_per_m`, `.preload_n` or `.rim_clearance_m` (negative), or any
    /// NaN.
    pub fn validate(&self) -> Result<(), ParamError> {
        let nn = ValidRange::NON_NEGATIVE;
        ParamError::positive("centre_bowl.radius_m", self.radius_m)?;
        ParamError::positive("centre_bowl.vertical_n_per_m", self.vertical_n_per_m)?;
        ParamError::check(
            "centre_bowl.vertical_n_s_per_m",
            self.vertical_n_s_per_m,
            nn,
        )?;
        ParamError::check("centre_bowl.preload_n", self.preload_n, nn)?;
        ParamError::check("centre_bowl.mu", self.mu, ValidRange::closed(0.0, 1.0))?;
        ParamError::positive("centre_bowl.tangential_n_per_m", self.tangential_n_per_m)?;
        ParamError::check("centre_bowl.rim_clearance_m", self.rim_clearance_m, nn)?;
        ParamError::positive("centre_bowl.rim_stop_n_per_m", self.rim_stop_n_per_m)?;
        Ok(())
    }

    /// One update: the load on the car body and the new state, for the car body's
    /// displacement `d` and velocity `v` relative to the bolster at the bowl centre.
    ///
    /// ```
    /// use railslip_core::wagon::elements::centre_bowl::{Params, State};
    /// use railslip_core::wagon::elements::motion::{Displacement, Velocity};
    /// let p = Params::loaded();
    /// let (out, _) = p.load(&State::default(), &Displacement::ZERO, &Velocity::ZERO);
    /// // At nominal the bowl carries four preloads and no moment.
    /// assert!((out.load.z_n - 4.0 * p.preload_n).abs() < 1e-6);
    /// assert_eq!(out.load.yaw_n_m, 0.0);
    /// ```
    pub fn load(&self, state: &State, d: &Displacement, v: &Velocity) -> (Output, State) {
        let slider = spring_slider::Params {
            stiffness_n_per_m: self.tangential_n_per_m,
            mu: self.mu,
            damping_n_s_per_m: 0.0,
        };
        let mut out = Output {
            load: Load::ZERO,
            normal_n: [0.0; 4],
            friction_n: [[0.0; 2]; 4],
            sliding: [false; 4],
            rim_stop_n: [0.0; 2],
        };
        let mut next = *state;
        for (i, p) in self.points_m().into_iter().enumerate() {
            let u = d.point_m(p);
            let u_dot = v.point_mps(p);
            let spring = self.preload_n - self.vertical_n_per_m * u[2];
            let normal = if spring > 0.0 {
                let total = spring - self.vertical_n_s_per_m * u_dot[2];
                if total < 0.0 { 0.0 } else { total }
            } else if spring <= 0.0 {
                0.0
            } else {
                f64::NAN
            };
            let capacity = slider.mu * normal;
            let update = spring_slider::return_map_planar(
                slider.stiffness_n_per_m,
                &state.points[i],
                [u[0], u[1]],
                capacity,
            );
            let (friction, point_state) = if normal > 0.0 || normal.is_nan() {
                (update.force_n, update.state)
            } else {
                // NOTE: lifted off: no friction, and the slider is released so the point
                // lands again without a stored tangential force.
                ([0.0; 2], PlanarState::relaxed_at([u[0], u[1]]))
            };
            out.normal_n[i] = normal;
            out.friction_n[i] = friction;
            out.sliding[i] = update.sliding && normal > 0.0;
            next.points[i] = point_state;
            out.load.add_force_at(p, [friction[0], friction[1], normal]);
        }
        out.rim_stop_n = self.rim_stop_force_n(d.x_m, d.y_m);
        out.load
            .add_force_at([0.0; 3], [out.rim_stop_n[0], out.rim_stop_n[1], 0.0]);
        (out, next)
    }

    /// The elastic energy at the car body's displacement `d` relative to the bolster with
    /// the point sliders `state` (J): per rim point, its vertical spring
    /// `−P·u_z + ½k_v·u_z²` (constant past lift-off) and its pre-sliding spring
    /// `½k_t·|u_xy − s|²` for the friction force the law returns there (none once lifted);
    /// and the rim stop's `½k_stop·(|t_xy| − g)²` beyond the clearance. [`Self::load`]'s
    /// forces do exactly this energy's work plus the friction's and the dampers'
    /// dissipation.
    pub fn stored_energy_j(&self, state: &State, d: &Displacement) -> f64 {
        let (out, _) = self.load(state, d, &Velocity::ZERO);
        let mut energy = 0.0;
        for (p, friction) in self.points_m().into_iter().zip(out.friction_n) {
            let u = d.point_m(p);
            energy += preloaded_compression_j(self.preload_n, self.vertical_n_per_m, u[2]);
            energy += pre_sliding_j(self.tangential_n_per_m, friction);
        }
        let r = crate::numerics::norm2(d.x_m, d.y_m);
        if r > self.rim_clearance_m {
            energy += linear_j(self.rim_stop_n_per_m, r - self.rim_clearance_m);
        }
        energy
    }

    /// The rim-stop force on the car body (N, `[x, y]`) for its horizontal translation
    /// `(x_m, y_m)` relative to the bolster.
    pub fn rim_stop_force_n(&self, x_m: f64, y_m: f64) -> [f64; 2] {
        let r = crate::numerics::norm2(x_m, y_m);
        if r > self.rim_clearance_m {
            // r > clearance ≥ 0, so the division is safe.
            let scale = -self.rim_stop_n_per_m * (r - self.rim_clearance_m) / r;
            [scale * x_m, scale * y_m]
        } else if r.is_nan() {
            [f64::NAN; 2]
        } else {
            [0.0; 2]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    fn yaw(rad: f64) -> Displacement {
        Displacement {
            yaw_rad: rad,
            ..Displacement::ZERO
        }
    }

    #[test]
    fn carries_the_bowl_load_at_nominal() {
        for (p, basis) in [
            (Params::loaded(), StaticBasis::LOADED),
            (Params::tare(), StaticBasis::TARE),
        ] {
            let (out, s) = p.load(&State::default(), &Displacement::ZERO, &Velocity::ZERO);
            let w = basis.centre_bowl_load_n(side_bearing::Params::default().preload_n);
            assert!(rel(out.load.z_n, w) < 1e-12);
            assert_eq!(
                [
                    out.load.x_n,
                    out.load.y_n,
                    out.load.roll_n_m,
                    out.load.pitch_n_m,
                    out.load.yaw_n_m
                ],
                [0.0; 5]
            );
            assert_eq!(s, State::default());
        }
        // Hand value, loaded: (98 000·9.81/2 − 2·25 000)/4 = 107 672.5 N per point.
        assert!((Params::loaded().preload_n - 107_672.5).abs() < 1e-6);
    }

    #[test]
    fn yaw_friction_moment_at_full_sliding_is_mu_w_r() {
        // The hand value is worked for μ = 0.3.
        let p = Params {
            mu: 0.3,
            ..Params::loaded()
        };
        let mut s = State::default();
        let mut out = None;
        // Turn the car body 20 mrad on the bolster in 200 steps: the rim points slip 3.3 mm,
        // ten times their pre-sliding range.
        for i in 1..=200 {
            let (o, ns) = p.load(&s, &yaw(0.02 * i as f64 / 200.0), &Velocity::ZERO);
            s = ns;
            out = Some(o);
        }
        let Some(out) = out else { unreachable!() };
        assert!(out.sliding.iter().all(|&x| x));
        let w: f64 = out.normal_n.iter().sum();
        let expected = -p.mu * w * p.radius_m; // resists the left yaw
        assert!(
            rel(out.load.yaw_n_m, expected) < 1e-12,
            "{}",
            out.load.yaw_n_m
        );
        // Hand value: 0.3 · 430 690 N · 0.165 m = 21 319 N m.
        assert!(rel(-out.load.yaw_n_m, 21_319.155) < 1e-6);
        // Against the uniform-pressure disk of docs/parameters.md §1.2, (2/3)·μ·W·R: 1.5×.
        let disk = 2.0 / 3.0 * p.mu * w * p.radius_m;
        assert!(rel(-out.load.yaw_n_m / disk, 1.5) < 1e-12);
        // Pure yaw: no net force, no roll or pitch moment.
        assert!(out.load.x_n.abs() < 1e-6 && out.load.y_n.abs() < 1e-6);
        assert!(out.load.roll_n_m.abs() < 1e-6 && out.load.pitch_n_m.abs() < 1e-6);
    }

    #[test]
    fn small_yaw_sticks_with_the_point_stiffness() {
        let p = Params::loaded();
        let psi = 1e-5;
        let (out, _) = p.load(&State::default(), &yaw(psi), &Velocity::ZERO);
        assert!(out.sliding.iter().all(|&x| !x));
        let k_yaw = 4.0 * p.tangential_n_per_m * p.radius_m * p.radius_m;
        assert!(rel(out.load.yaw_n_m, -k_yaw * psi) < 1e-12);
    }

    #[test]
    fn lifted_point_carries_nothing() {
        let p = Params::loaded();
        // Roll the car body left-side-up by twice the left point's lift-off angle.
        let phi = 2.0 * p.preload_n / (p.vertical_n_per_m * p.radius_m);
        let d = Displacement {
            roll_rad: phi,
            y_m: 1e-3, // and push it sideways so that friction is asked for
            ..Displacement::ZERO
        };
        let (out, s) = p.load(&State::default(), &d, &Velocity::ZERO);
        assert_eq!(out.normal_n[1], 0.0, "left point lifted");
        assert_eq!(out.friction_n[1], [0.0; 2]);
        assert!(!out.sliding[1]);
        let u = d.point_m(p.points_m()[1]);
        assert_eq!(s.points[1].deflection_m([u[0], u[1]]), [0.0; 2]);
        // The right point carries P + k_v·R·φ = 3P; front and rear keep P.
        assert!(rel(out.normal_n[3], 3.0 * p.preload_n) < 1e-12);
        assert!(rel(out.normal_n[0], p.preload_n) < 1e-12);
    }

    #[test]
    fn roll_and_pitch_moments_from_differential_loads() {
        let p = Params::loaded();
        let r = p.radius_m;
        let k = p.vertical_n_per_m;
        // Within contact: M = −2·k_v·R²·θ.
        let phi = 1e-4; // k R φ = 4.1 kN ≪ P
        let (out, _) = p.load(
            &State::default(),
            &Displacement {
                roll_rad: phi,
                ..Displacement::ZERO
            },
            &Velocity::ZERO,
        );
        assert!(rel(out.load.roll_n_m, -2.0 * k * r * r * phi) < 1e-9);
        assert!(rel(out.load.z_n, 4.0 * p.preload_n) < 1e-12);
        let (out, _) = p.load(
            &State::default(),
            &Displacement {
                pitch_rad: phi,
                ..Displacement::ZERO
            },
            &Velocity::ZERO,
        );
        assert!(rel(out.load.pitch_n_m, -2.0 * k * r * r * phi) < 1e-9);
        // Past lift-off the moment saturates at what the remaining side can carry:
        // M_x = −R·(P + k_v·R·φ).
        let phi = 3.0 * p.preload_n / (k * r);
        let (out, _) = p.load(
            &State::default(),
            &Displacement {
                roll_rad: phi,
                ..Displacement::ZERO
            },
            &Velocity::ZERO,
        );
        assert!(rel(out.load.roll_n_m, -r * (p.preload_n + k * r * phi)) < 1e-9);
    }

    #[test]
    fn rim_stop_engages_only_beyond_the_clearance() {
        let p = Params::loaded();
        assert_eq!(p.rim_stop_force_n(2e-3, 0.0), [0.0; 2]);
        assert_eq!(p.rim_stop_force_n(0.0, 0.0), [0.0; 2]);
        let f = p.rim_stop_force_n(3e-3, 4e-3); // 5 mm radial, 2 mm into the stop
        assert!((f[0] + 0.6 * 2e5).abs() < 1e-6 && (f[1] + 0.8 * 2e5).abs() < 1e-6);
        let (out, _) = p.load(
            &State::default(),
            &Displacement {
                y_m: 5e-3,
                ..Displacement::ZERO
            },
            &Velocity::ZERO,
        );
        assert!((out.rim_stop_n[1] + 2e5).abs() < 1e-6);
    }

    #[test]
    fn friction_is_bounded_and_never_gains_energy() {
        // Random car-body motion on the bolster (yaw, sway, roll), no damping: |F_i| ≤ μN_i
        // at every point, and the work done on the bowl is never less than the change of
        // its stored energy (vertical springs, pre-sliding springs and rim stop).
        let p = Params {
            vertical_n_s_per_m: 0.0,
            ..Params::loaded()
        };
        let stored = |s: &State, d: &Displacement| {
            let mut e = 0.0;
            for (i, pt) in p.points_m().into_iter().enumerate() {
                let u = d.point_m(pt);
                let c = (p.preload_n / p.vertical_n_per_m - u[2]).max(0.0);
                e += 0.5 * p.vertical_n_per_m * c * c;
                let def = s.points[i].deflection_m([u[0], u[1]]);
                e += 0.5 * p.tangential_n_per_m * (def[0] * def[0] + def[1] * def[1]);
            }
            let r = libm::hypot(d.x_m, d.y_m);
            let g = (r - p.rim_clearance_m).max(0.0);
            e + 0.5 * p.rim_stop_n_per_m * g * g
        };
        let mut x: u64 = 77;
        let mut rnd = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut s = State::default();
        let mut d = Displacement::ZERO;
        let (mut prev, _) = p.load(&s, &d, &Velocity::ZERO);
        let e0 = stored(&s, &d);
        let mut work = 0.0;
        for step in 0..5000 {
            let t = step as f64 * 1e-3;
            let nd = Displacement {
                x_m: 1e-3 * libm::sin(3.0 * t) + 2e-5 * rnd(),
                y_m: 4e-3 * libm::sin(5.0 * t) + 2e-5 * rnd(),
                z_m: 0.0,
                roll_rad: 2e-3 * libm::sin(7.0 * t),
                pitch_rad: 0.0,
                yaw_rad: 0.03 * libm::sin(2.0 * t) + 2e-5 * rnd(),
            };
            let (out, ns) = p.load(&s, &nd, &Velocity::ZERO);
            for i in 0..4 {
                let f = libm::hypot(out.friction_n[i][0], out.friction_n[i][1]);
                assert!(f <= p.mu * out.normal_n[i] * (1.0 + 1e-12));
            }
            let l0 = prev.load;
            let l1 = out.load;
            work -= 0.5 * (l0.x_n + l1.x_n) * (nd.x_m - d.x_m)
                + 0.5 * (l0.y_n + l1.y_n) * (nd.y_m - d.y_m)
                + 0.5 * (l0.z_n + l1.z_n) * (nd.z_m - d.z_m)
                + 0.5 * (l0.roll_n_m + l1.roll_n_m) * (nd.roll_rad - d.roll_rad)
                + 0.5 * (l0.pitch_n_m + l1.pitch_n_m) * (nd.pitch_rad - d.pitch_rad)
                + 0.5 * (l0.yaw_n_m + l1.yaw_n_m) * (nd.yaw_rad - d.yaw_rad);
            s = ns;
            d = nd;
            prev = out;
            let dissipated = work - (stored(&s, &d) - e0);
            // Rounding only: measured ≥ −1e-14 J against ≈ 9 kJ dissipated.
            assert!(
                dissipated >= -1e-9,
                "step {step}: energy gained {dissipated} J"
            );
        }
        assert!(
            work - (stored(&s, &d) - e0) > 100.0,
            "the slipping bowl dissipates"
        );
    }

    #[test]
    fn damping_never_pulls() {
        let p = Params::loaded();
        let v = Velocity {
            z_mps: 10.0, // car body lifting fast
            ..Velocity::ZERO
        };
        let (out, _) = p.load(&State::default(), &Displacement::ZERO, &v);
        assert!(out.normal_n.iter().all(|&n| n == 0.0));
        assert_eq!(out.load.z_n, 0.0);
    }

    #[test]
    fn step_size_margin_at_1e_minus_4_s() {
        // The h·ω figures quoted in the module docs, from the defaults and docs/parameters.md
        // §1.2's bolster (650 kg, pitch inertia 13 kg m²).
        let p = Params::loaded();
        let (m_b, i_pitch, h) = (650.0, 13.0, 1e-4);
        let bounce = libm::sqrt(4.0 * p.vertical_n_per_m / m_b);
        let pitch = libm::sqrt(2.0 * p.vertical_n_per_m * p.radius_m * p.radius_m / i_pitch);
        let slide = libm::sqrt(4.0 * p.tangential_n_per_m / m_b);
        let stop = libm::sqrt(p.rim_stop_n_per_m / m_b);
        assert!((h * bounce - 0.124).abs() < 1e-3, "{}", h * bounce);
        assert!((h * pitch - 0.102).abs() < 1e-3, "{}", h * pitch);
        assert!((h * slide - 0.078).abs() < 1e-3, "{}", h * slide);
        assert!(h * stop < 0.05);
        // Explicit limit h·ω < 2: margin ≥ 16.
        assert!(2.0 / (h * bounce) > 16.0);
        // The damping is light on the explicit scale too: h·c/m ≪ 1.
        assert!(h * 4.0 * p.vertical_n_s_per_m / m_b < 0.05);
    }

    #[test]
    fn nan_in_gives_nan_out() {
        let p = Params::loaded();
        let d = Displacement {
            z_m: f64::NAN,
            ..Displacement::ZERO
        };
        assert!(
            p.load(&State::default(), &d, &Velocity::ZERO)
                .0
                .load
                .z_n
                .is_nan()
        );
        let d = Displacement {
            x_m: f64::NAN,
            ..Displacement::ZERO
        };
        assert!(
            p.load(&State::default(), &d, &Velocity::ZERO)
                .0
                .load
                .x_n
                .is_nan()
        );
    }

    #[test]
    fn validate_rejects_bad_fields() {
        assert_eq!(Params::loaded().validate(), Ok(()));
        assert_eq!(Params::tare().validate(), Ok(()));
        let d = Params::loaded();
        let bad = [
            (Params { radius_m: 0.0, ..d }, "centre_bowl.radius_m"),
            (
                Params {
                    vertical_n_per_m: -1.0,
                    ..d
                },
                "centre_bowl.vertical_n_per_m",
            ),
            (
                Params {
                    vertical_n_s_per_m: -1.0,
                    ..d
                },
                "centre_bowl.vertical_n_s_per_m",
            ),
            (
                Params {
                    preload_n: f64::NAN,
                    ..d
                },
                "centre_bowl.preload_n",
            ),
            (Params { mu: 1.01, ..d }, "centre_bowl.mu"),
            (
                Params {
                    tangential_n_per_m: 0.0,
                    ..d
                },
                "centre_bowl.tangential_n_per_m",
            ),
            (
                Params {
                    rim_clearance_m: -1e-3,
                    ..d
                },
                "centre_bowl.rim_clearance_m",
            ),
            (
                Params {
                    rim_stop_n_per_m: 0.0,
                    ..d
                },
                "centre_bowl.rim_stop_n_per_m",
            ),
        ];
        for (p, name) in bad {
            assert_eq!(p.validate().map_err(|e| e.name), Err(name));
        }
        // Side bearers preloaded beyond the tare bogie load would lift the body off the bowl.
        let lifted = Params::for_basis(&StaticBasis::TARE, 40_000.0);
        assert_eq!(
            lifted.validate().map_err(|e| e.name),
            Err("centre_bowl.preload_n")
        );
    }
}

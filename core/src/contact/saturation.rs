//! Johnson–Vermeulen saturation of Kalker's linear creep forces (the Shen–Hedrick–Elkins
//! method): the tangential force follows the linear law at small creepage and levels off
//! at μN.
//!
//! # Law
//!
//! From the linear forces Fx, Fy, Mz of [`super::kalker`] (spin included), a friction
//! coefficient μ and the normal force N:
//!
//! ```text
//! F  = √(Fx² + Fy²)                       resultant linear tangential force
//! u  = F / (μN)                           dimensionless
//! F′ = μN (u − u²/3 + u³/27)   for u < 3  (= μN (1 − (1 − u/3)³))
//! F′ = μN                      for u ≥ 3
//! ε  = F′/F = 1 − u/3 + u²/27  for u < 3,  1/u for u ≥ 3
//! (Fx, Fy, Mz)′ = ε (Fx, Fy, Mz)
//! ```
//!
//! Source: Johnson & Vermeulen (1964) for the cubic; Shen, Hedrick & Elkins (1983) for
//! applying it to Kalker forces that include spin; docs/models.md §3.3 (\[V\], checked).
//!
//! - **Direction.** Fx and Fy are scaled by the same ε, so the force keeps the direction of
//!   the linear force vector.
//! - **Moment.** Mz is scaled by the same ε, as most codes do (docs/models.md §3.3). Mz is
//!   therefore not bounded on its own: with F = 0 but non-zero spin moment, ε = 1 and Mz is
//!   the linear one.
//! - **ε without 0/0.** ε is evaluated from u as the polynomial above, never as F′/F, so
//!   F = 0 gives ε = 1 and zero forces, and small u keeps full relative precision.
//! - **Saturated.** `u ≥ 3` is where the cubic reaches μN with zero slope: in the JV law
//!   this is full sliding. [`Saturated::saturated`] reports it; [`super::stick_slip`] uses
//!   it as the stick → slip switch.
//!
//! # Bounds, assumptions, validity
//!
//! |F′| ≤ μN (to rounding: a few ulp) and F′ is non-decreasing in u, since
//! dF′/du = μN (1 − u/3)² ≥ 0. At small u, F′/F = 1 − u/3 + u²/27 ≥ 1 − u/3: the deviation
//! from the linear law is below u/3. The law is an approximation of the exact theory
//! (compare Kalker's CONTACT), good for the resultant force; the moment is rougher.
//!
//! No contact: N ≤ 0 gives zero forces (ratio 0, not saturated). A NaN in N or in the
//! linear forces gives NaN forces so the step guard sees it.
//!
//! Units: N, N m; μ, u and ε dimensionless. Sign conventions and frame: as in
//! [`super::kalker`] (forces on the wheel).

use super::kalker::CreepForces;
use crate::{ParamError, ValidRange};

/// The saturated creep forces of one contact and how they were obtained.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Saturated {
    /// Fx′, Fy′ in N and Mz′ in N m after saturation: ε times the linear ones.
    pub forces: CreepForces,
    /// The linear Kalker forces that went in (N, N m).
    pub linear: CreepForces,
    /// ε = F′/F, dimensionless, in [0, 1]. 1 for F = 0 (the linear law, nothing to scale);
    /// 0 when there is no contact (N ≤ 0).
    pub ratio: f64,
    /// u ≥ 3: the force has reached μN, i.e. full sliding in the JV law. False without
    /// contact.
    pub saturated: bool,
}

/// Whether `linear` saturates at `mu`·`normal_n`: [`saturate`]'s `saturated`, bit for bit,
/// without forming the forces (u = |F|/(μN) ≥ 3; false without contact or friction, and
/// for NaN).
pub fn saturates(linear: CreepForces, mu: f64, normal_n: f64) -> bool {
    let limit_n = mu * normal_n;
    normal_n > 0.0 && limit_n > 0.0 && linear.tangential_n() / limit_n >= 3.0
}

/// Johnson–Vermeulen saturation of `linear` to `mu` (μ, dimensionless) times `normal_n`
/// (N, in newtons). Infallible: for the step path, with μ validated by the caller.
///
/// `normal_n ≤ 0` (no contact) and `mu·normal_n ≤ 0` (no friction) give zero forces,
/// ratio 0 and `saturated = false`. NaN in gives NaN forces out.
///
/// # Example
///
/// ```
/// use railslip_core::contact::kalker::CreepForces;
/// use railslip_core::contact::saturation::saturate;
/// // u = F/(μN) = 45 kN / (0.3 · 100 kN) = 1.5, so F′/μN = 1 − (1 − 0.5)³ = 0.875.
/// let linear = CreepForces { fx_n: -27_000.0, fy_n: -36_000.0, mz_n_m: 10.0 };
/// let s = saturate(linear, 0.3, 100_000.0);
/// assert!((s.forces.tangential_n() - 0.875 * 30_000.0).abs() < 1e-9);
/// assert!(!s.saturated);
/// ```
pub fn saturate(linear: CreepForces, mu: f64, normal_n: f64) -> Saturated {
    let limit_n = mu * normal_n;
    // NOTE: written so that NaN does *not* take this branch: a NaN normal force must reach
    // the output, where the step guard detects it.
    if normal_n <= 0.0 || limit_n <= 0.0 {
        return Saturated {
            forces: CreepForces::ZERO,
            linear,
            ratio: 0.0,
            saturated: false,
        };
    }
    let u = linear.tangential_n() / limit_n;
    // NOTE: `saturated` is tested on its own so that a NaN u reports false (and NaN forces),
    // never a spurious saturation that would switch a stick–slip state.
    let saturated = u >= 3.0;
    let ratio = if u < 3.0 {
        // ε = 1 − u/3 + u²/27 in Horner form: exactly 1 at u = 0, full relative precision
        // at small u. Exactly, u·ε = 1 − (1 − u/3)³ ≤ 1, i.e. ε ≤ 1/u; the min() only
        // stops rounding of the polynomial near u = 3 from pushing |F′| past μN.
        let poly = 1.0 + u * (-1.0 / 3.0 + u / 27.0);
        poly.min(1.0 / u)
    } else {
        1.0 / u
    };
    Saturated {
        forces: linear.scaled(ratio),
        linear,
        ratio,
        saturated,
    }
}

/// [`saturate`] with its inputs checked, for the CLI and other callers outside the step.
///
/// # Errors
///
/// [`ParamError`] named `saturation.mu` unless μ is finite and > 0, `saturation.normal_n`
/// unless N is finite and > 0, and `saturation.linear.fx_n` / `.fy_n` / `.mz_n_m` if a
/// linear force is not finite.
///
/// # Example
///
/// ```
/// use railslip_core::contact::kalker::CreepForces;
/// use railslip_core::contact::saturation::saturate_checked;
/// let linear = CreepForces { fx_n: -90_000.0, fy_n: 0.0, mz_n_m: 0.0 };
/// let s = saturate_checked(linear, 0.3, 100_000.0)?;
/// assert!(s.saturated && (s.forces.fx_n + 30_000.0).abs() < 1e-9);
/// assert!(saturate_checked(linear, 0.0, 100_000.0).is_err());
/// # Ok::<(), railslip_core::ParamError>(())
/// ```
pub fn saturate_checked(
    linear: CreepForces,
    mu: f64,
    normal_n: f64,
) -> Result<Saturated, ParamError> {
    let mu = ParamError::positive("saturation.mu", mu)?;
    let normal_n = ParamError::positive("saturation.normal_n", normal_n)?;
    ParamError::check("saturation.linear.fx_n", linear.fx_n, ValidRange::FINITE)?;
    ParamError::check("saturation.linear.fy_n", linear.fy_n, ValidRange::FINITE)?;
    ParamError::check(
        "saturation.linear.mz_n_m",
        linear.mz_n_m,
        ValidRange::FINITE,
    )?;
    Ok(saturate(linear, mu, normal_n))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::kalker::{Creepage, KalkerCoefficients, linear_forces};

    const MU: f64 = 0.3;
    const N: f64 = 100_000.0;

    /// Linear forces with resultant u·μN, at angle `angle_rad` in the x–y plane.
    fn at_u(u: f64, angle_rad: f64) -> CreepForces {
        let f = u * MU * N;
        CreepForces {
            fx_n: f * libm::cos(angle_rad),
            fy_n: f * libm::sin(angle_rad),
            mz_n_m: 0.1 * f,
        }
    }

    /// At u = 0.01 the JV force is within 0.5 % of the linear one. The bound follows from
    /// ε = 1 − u/3 + u²/27: 0 < 1 − ε < u/3 (= 0.0033 at u = 0.01) for 0 < u < 9. Checked on
    /// ε itself (whose closed form holds to 1e-15) down to u = 1e-9, and on the force
    /// magnitudes, where rounding of the two resultants adds up to 1e-15.
    #[test]
    fn small_creepage_is_linear() {
        for u in [1e-9, 1e-4, 0.01, 0.1] {
            let s = saturate(at_u(u, 0.7), MU, N);
            assert!((s.ratio - (1.0 - u / 3.0 + u * u / 27.0)).abs() < 1e-15);
            assert!(
                1.0 - s.ratio > 0.0 && 1.0 - s.ratio < u / 3.0 + 1e-15,
                "u={u}"
            );
            let dev = 1.0 - s.forces.tangential_n() / s.linear.tangential_n();
            assert!(dev < u / 3.0 + 1e-15, "u={u}: deviation {dev}");
            if u <= 0.01 {
                assert!(dev < 5e-3);
            }
            assert!(!s.saturated);
        }
    }

    /// The cubic in closed form: F′/μN = 1 − (1 − u/3)³ (1e-12), e.g. 0.875 at u = 1.5.
    #[test]
    fn cubic_closed_form() {
        for u in [0.3, 1.0, 1.5, 2.0, 2.7] {
            let s = saturate(at_u(u, -2.0), MU, N);
            let want = 1.0 - libm::pow(1.0 - u / 3.0, 3.0);
            assert!(
                (s.forces.tangential_n() / (MU * N) - want).abs() < 1e-12,
                "u={u}"
            );
        }
    }

    /// Tends to μN: at u = 2.999 the force is μN(1 − (0.001/3)³) = μN(1 − 3.7e-11), below
    /// μN and not yet saturated. At u = 3 exactly (a force along x of 3μN, so u has no
    /// rounding) it is saturated with |F′| = μN; beyond, μN within 1e-12 and saturated.
    #[test]
    fn reaches_mu_n_at_u_three() {
        let s = saturate(at_u(2.999, 0.3), MU, N);
        let short = 1.0 - s.forces.tangential_n() / (MU * N);
        assert!(short > 0.0 && (short - libm::pow(0.001 / 3.0, 3.0)).abs() < 1e-12);
        assert!(!s.saturated);
        let exact = CreepForces {
            fx_n: 3.0 * (MU * N),
            fy_n: 0.0,
            mz_n_m: 0.0,
        };
        let s = saturate(exact, MU, N);
        assert!(s.saturated && s.forces.fx_n == MU * N, "{s:?}");
        for u in [3.000_001, 4.0, 10.0, 1e6] {
            let s = saturate(at_u(u, 0.3), MU, N);
            assert!(
                (s.forces.tangential_n() / (MU * N) - 1.0).abs() < 1e-12,
                "u={u}"
            );
            assert!(s.saturated, "u={u}");
            assert!((s.ratio * u - 1.0).abs() < 1e-12);
        }
    }

    /// Non-decreasing in u over a dense sweep 0 … 6 (step 1e-4), and never above μN. Near
    /// u = 3 the exact curve is flat (slope (1 − u/3)² → 0), so there neighbouring values may
    /// differ by rounding: allowed 1e-15 μN. For u ≤ 2.9 it must rise strictly.
    #[test]
    fn monotone_and_bounded_in_u() {
        let mut prev = 0.0;
        for k in 0..=60_000 {
            let u = k as f64 * 1e-4;
            let f = saturate(at_u(u, 1.1), MU, N).forces.tangential_n();
            assert!(f >= prev - 1e-15 * MU * N, "u={u}: {f} < {prev}");
            if k > 0 && u <= 2.9 {
                assert!(f > prev, "u={u}");
            }
            assert!(f <= MU * N * (1.0 + 1e-15), "u={u}: {f}");
            prev = f;
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(20_000))]

        /// Property: for forces ±1e6 N, μ in 0.05 … 1 and N in 1 … 2e5 N, |F′| ≤ μN (to
        /// 1e-15 relative, ≈ 5 ulp: rounding of u, ε, the scaled components and the square
        /// root), the direction is kept (cross product ≤ 1e-12 |F||F′|), and ε ∈ (0, 1].
        #[test]
        fn never_above_mu_n_and_keeps_direction(
            fx_n in -1e6..1e6_f64,
            fy_n in -1e6..1e6_f64,
            mz_n_m in -1e3..1e3_f64,
            mu in 0.05..1.0_f64,
            n in 1.0..2e5_f64,
        ) {
            let linear = CreepForces { fx_n, fy_n, mz_n_m };
            let s = saturate(linear, mu, n);
            let (f, f0) = (s.forces.tangential_n(), linear.tangential_n());
            proptest::prop_assert!(f <= mu * n * (1.0 + 1e-15), "{linear:?} mu={mu} n={n}: {f}");
            let cross = linear.fx_n * s.forces.fy_n - linear.fy_n * s.forces.fx_n;
            let dot = linear.fx_n * s.forces.fx_n + linear.fy_n * s.forces.fy_n;
            proptest::prop_assert!(cross.abs() <= 1e-12 * f * f0 && (f0 == 0.0 || dot > 0.0));
            proptest::prop_assert!(s.ratio > 0.0 && s.ratio <= 1.0);
            proptest::prop_assert_eq!(s.forces.mz_n_m, s.ratio * linear.mz_n_m);
        }
    }

    /// F = 0: no 0/0, ε = 1, zero forces; a pure spin moment passes unscaled.
    #[test]
    fn zero_force_has_ratio_one() {
        let spin_only = CreepForces {
            fx_n: 0.0,
            fy_n: 0.0,
            mz_n_m: 5.0,
        };
        let s = saturate(spin_only, MU, N);
        assert_eq!(s.ratio, 1.0);
        assert_eq!(s.forces, spin_only);
        assert!(!s.saturated);
    }

    /// Mz is scaled by the same ε as Fx and Fy (module doc).
    #[test]
    fn moment_scaled_like_forces() {
        let s = saturate(at_u(2.0, 0.4), MU, N);
        let lin = at_u(2.0, 0.4);
        assert_eq!(s.forces.mz_n_m, s.ratio * lin.mz_n_m);
        assert!((s.ratio - (1.0 - 2.0 / 3.0 + 4.0 / 27.0)).abs() < 1e-15);
    }

    /// No contact (N ≤ 0) or no friction gives zero forces, ratio 0, not saturated.
    #[test]
    fn no_contact_gives_zero_force() {
        for (mu, n) in [(MU, 0.0), (MU, -10.0), (0.0, N)] {
            let s = saturate(at_u(5.0, 0.0), mu, n);
            assert_eq!(s.forces, CreepForces::ZERO);
            assert_eq!((s.ratio, s.saturated), (0.0, false));
        }
    }

    #[test]
    fn nan_propagates() {
        let s = saturate(at_u(1.0, 0.0), MU, f64::NAN);
        assert!(s.forces.fx_n.is_nan() && !s.saturated);
        let mut lin = at_u(1.0, 0.0);
        lin.fy_n = f64::NAN;
        assert!(saturate(lin, MU, N).forces.fx_n.is_nan());
    }

    #[test]
    fn checked_rejects_bad_input_naming_the_quantity() {
        let lin = at_u(1.0, 0.0);
        for mu in [0.0, -0.1, f64::NAN, f64::INFINITY] {
            assert_eq!(
                saturate_checked(lin, mu, N).unwrap_err().name,
                "saturation.mu"
            );
        }
        for n in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = saturate_checked(lin, MU, n).unwrap_err();
            assert_eq!(e.name, "saturation.normal_n");
        }
        let mut bad = lin;
        bad.fy_n = f64::INFINITY;
        let e = saturate_checked(bad, MU, N).unwrap_err();
        assert_eq!(e.name, "saturation.linear.fy_n");
        assert_eq!(saturate_checked(lin, MU, N).unwrap(), saturate(lin, MU, N));
    }

    /// Loose plausibility check against a full nonlinear CONTACT result (docs/models.md
    /// §3.2, from the C++ port's test cases): a = 7.257 mm, b = 5.155 mm, N = 90 kN,
    /// G = 82 GPa, ν = 0.28, μ = 0.3, ξx = 0.002, ξy = 0.003, φ = 0.1 rad/m →
    /// Fx = −14 350 N, Fy = −22 320 N.
    ///
    /// Kalker linear + JV is an approximation of that exact solution, not the same model,
    /// so this is not a validation: it only guards against gross errors (a wrong table
    /// branch, a wrong (ab)^{3/2} scaling or sign, or an un-saturated force would miss by
    /// far more). Tolerance 10 % on Fx, Fy and |F|; railslip comes out at −0.7 %, −4.3 %,
    /// −3.2 %. Mz is not compared: CONTACT gives −6.71 N m, while linear-theory Mz scaled
    /// by ε is dominated by the C23 ξy coupling and is off by an order of magnitude, a
    /// known weakness of scaling Mz by ε.
    #[test]
    fn contact_oracle_plausibility() {
        let (a_m, b_m) = (7.257e-3, 5.155e-3);
        let c = KalkerCoefficients::new(a_m / b_m, 0.28).unwrap();
        let creepage = Creepage {
            longitudinal: 0.002,
            lateral: 0.003,
            spin_per_m: 0.1,
        };
        let linear = linear_forces(&c, 82e9, a_m, b_m, creepage);
        let s = saturate_checked(linear, 0.3, 90e3).unwrap();
        let (fx, fy) = (-14_350.0, -22_320.0);
        let rel = |x: f64, w: f64| (x / w - 1.0).abs();
        assert!(rel(s.forces.fx_n, fx) < 0.10, "{s:?}");
        assert!(rel(s.forces.fy_n, fy) < 0.10, "{s:?}");
        assert!(
            rel(s.forces.tangential_n(), libm::hypot(fx, fy)) < 0.10,
            "{s:?}"
        );
        assert!(!s.saturated);
    }
}

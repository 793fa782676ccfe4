//! Hertz normal contact between a wheel and a rail: the contact ellipse, the peak pressure
//! and the load–approach law.
//!
//! # Law
//!
//! Two non-conforming elastic bodies pressed together by a normal load `N` touch on an
//! ellipse with semi-ellipsoidal pressure `p = p₀ √(1 − x²/a² − y²/b²)`. Before loading,
//! the gap between the surfaces is `h = A x² + B y²`, with the relative curvatures
//!
//! ```text
//! A = ½ (1/R_w,rolling + 1/R_r,rolling)        rolling direction x; the rail is straight,
//!                                              so 1/R_r,rolling = 0
//! B = ½ (1/R_w,transverse + 1/R_r,transverse)  lateral direction y
//! ```
//!
//! The sum of both surfaces' displacements under that pressure is
//! `ū = (1/(πE*)) (L − M x² − N y²)` (Johnson 1985, eq. 3.58; his `L, M, N` are integrals of
//! `p₀`, `K` and `E`, not the load), and matching it to `δ − A x² − B y²` gives, with the major
//! semi-axis `a'` along the direction of the **smaller** relative curvature `A' ≤ B'`, the
//! eccentricity `e² = 1 − (b'/a')²` and the complete elliptic integrals `K(e)`, `E(e)`
//! (Johnson 1985, §4.2):
//!
//! ```text
//! B'/A' = [(a'/b')² E − K] / (K − E)            (solved for e)
//! a'³   = 3 N (K − E) / (2π e² A' E*)           b' = a' √(1 − e²)
//! p₀    = 3 N / (2π a' b')                      δ  = 3 N K / (2π a' E*)
//! 1/E*  = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂ = 2(1 − ν²)/E   (same material)
//! ```
//!
//! Equivalently, in the classical table form of docs/models.md §3.1,
//! `a' = m [3πN(k₁ + k₂)/(4(A + B))]^{1/3}`, `b' = n […]^{1/3}` with `kᵢ = (1 − νᵢ²)/(πEᵢ)`,
//! `cos θ = |B − A|/(A + B)`, and `δ = G N^{2/3}` with
//! `G = (2K/(πm)) [(1.5(1 − ν²)/E)² (A + B)]^{1/3}`. The contact stiffness is
//! `dN/dδ = 1.5 N^{1/3}/G`, and the inverse law `N = (δ/G)^{3/2}` for `δ > 0`, 0 otherwise.
//!
//! # Conventions and units
//!
//! - Curvature = 1/radius, in 1/m, **positive when the surface is convex toward the contact**,
//!   0 for a flat direction (a conical tread's transverse radius is infinite), negative for a
//!   concave one (a hollow-worn tread, a flange root).
//! - The ellipse is reported in **Kalker's convention**: `a` is the semi-axis in the rolling
//!   direction and `b` the lateral one, whichever is larger (docs/models.md §3.2). `m ≥ 1 ≥ n`
//!   always refer to the major and minor semi-axes.
//! - Approach `δ` is the mutual approach of distant points of the two bodies, positive in
//!   compression. SI throughout: N, m, Pa.
//!
//! # Assumptions and validity
//!
//! - Linear elastic, homogeneous, isotropic half-spaces of one material (wheel and rail
//!   steel); the semi-axes must be small against every radius of curvature. Frictionless
//!   normal problem (the tangential tractions do not change the ellipse, exact for equal
//!   materials).
//! - The principal planes of wheel and rail coincide (rolling and lateral directions); a
//!   yawed wheelset's small angle between them is neglected.
//! - Non-conformal contact only: `A > 0` and `B > 0`. Near-conformal flange-root or worn-tread
//!   contact (`B → 0`, docs/parameters.md §5) has a slender ellipse whose Hertz values are only
//!   indicative; conformal or saddle contact (`B ≤ 0`) is rejected.
//!
//! # Numerics
//!
//! The eccentricity equation is solved once per geometry, in [`HertzContact::new`], by a
//! bracketed secant iteration on `ln(b'/a')` with a fixed count
//! ([`elliptic::SECANT_ITERATIONS`]): the relation is smooth and nearly linear in log–log
//! form, so the iteration reaches full f64 precision within 5 steps for every finite
//! curvature ratio (tested from `1 + 1e-15` to `1e300`). `(K − E)/e²` comes from
//! [`elliptic`] without cancellation, so equal curvatures give the circle exactly and
//! near-equal ones stay continuous. The per-load calls
//! ([`HertzContact::ellipse`], [`HertzContact::approach_m`], …) are a cube root and a few
//! multiplications.
//!
//! # Sources
//!
//! K. L. Johnson, *Contact Mechanics*, Cambridge University Press, 1985, §3.7 eq. (3.58) and
//! §4.2. The `m`, `n` and `2K/(πm)` tables and the steel constants are from
//! docs/models.md §3.1; CONTACT's `m_hertz.f90` (eve70a/CONTACT) solves the same equation by
//! bisection.

use core::f64::consts::PI;

use super::elliptic::{self, CompleteElliptic};
use crate::{ParamError, ValidRange};

/// Principal curvatures of wheel and rail at the contact point, in 1/m.
///
/// Curvature = 1/radius, positive when the surface is convex toward the contact, 0 for a flat
/// direction, negative when concave. The rail is straight in the rolling direction.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Curvatures {
    /// Wheel curvature in the rolling direction, 1/m: 1/(rolling radius), must be > 0.
    /// 1/0.425 m for the QR 18-bogie wheel (docs/parameters.md §1.2).
    pub wheel_rolling_per_m: f64,
    /// Wheel curvature across the tread at the contact point, 1/m: 0 for a conical tread,
    /// negative for a hollow-worn tread or a flange root (concave toward the rail).
    pub wheel_transverse_per_m: f64,
    /// Rail-head curvature across the rail at the contact point, 1/m: 1/0.3 m for a R300
    /// crown (UIC60; docs/parameters.md §2.1, §5), 1/0.013 m or so at the gauge corner.
    pub rail_transverse_per_m: f64,
}

impl Curvatures {
    /// Curvatures from radii, in m. A transverse radius may be `±f64::INFINITY` (flat) or
    /// negative (concave).
    ///
    /// # Errors
    ///
    /// - `hertz.wheel_rolling_radius_m` unless finite and > 0.
    /// - `hertz.|wheel_transverse_radius_m|` when the wheel's transverse radius is 0 or NaN
    ///   (its sign is free: negative is concave, `±inf` is flat).
    /// - `hertz.rail_transverse_radius_m` unless the rail's transverse radius is > 0 or
    ///   `+inf`: a rail head is never concave, so a negative value is an input mistake.
    pub fn from_radii(
        wheel_rolling_radius_m: f64,
        wheel_transverse_radius_m: f64,
        rail_transverse_radius_m: f64,
    ) -> Result<Self, ParamError> {
        let rolling = ParamError::positive("hertz.wheel_rolling_radius_m", wheel_rolling_radius_m)?;
        if wheel_transverse_radius_m.is_finite() || wheel_transverse_radius_m.is_nan() {
            ParamError::positive(
                "hertz.|wheel_transverse_radius_m|",
                libm::fabs(wheel_transverse_radius_m),
            )?;
        }
        if rail_transverse_radius_m != f64::INFINITY {
            ParamError::positive("hertz.rail_transverse_radius_m", rail_transverse_radius_m)?;
        }
        let c = Self {
            wheel_rolling_per_m: 1.0 / rolling,
            wheel_transverse_per_m: 1.0 / wheel_transverse_radius_m,
            rail_transverse_per_m: 1.0 / rail_transverse_radius_m,
        };
        c.check_finite()?;
        Ok(c)
    }

    /// `A = ½ (1/R_w,rolling)`, the relative curvature in the rolling direction, in 1/m.
    pub fn rolling_relative_per_m(&self) -> f64 {
        0.5 * self.wheel_rolling_per_m
    }

    /// `B = ½ (1/R_w,transverse + 1/R_r,transverse)`, the lateral relative curvature, in 1/m.
    pub fn lateral_relative_per_m(&self) -> f64 {
        0.5 * (self.wheel_transverse_per_m + self.rail_transverse_per_m)
    }

    fn check_finite(&self) -> Result<(), ParamError> {
        ParamError::check(
            "hertz.wheel_transverse_per_m",
            self.wheel_transverse_per_m,
            ValidRange::FINITE,
        )?;
        ParamError::check(
            "hertz.rail_transverse_per_m",
            self.rail_transverse_per_m,
            ValidRange::FINITE,
        )?;
        Ok(())
    }
}

/// Elastic constants of wheel and rail, taken to be the same steel.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Elastic {
    /// Young's modulus, Pa. Default 2.06e11 Pa, the low end of the rail-steel range
    /// 2.06–2.1e11 (docs/parameters.md §2.1) and the value of its Hertz constants (docs/models.md §3.1).
    pub young_pa: f64,
    /// Poisson's ratio, dimensionless, in [0, 0.5). Default 0.3 (docs/parameters.md §2.1).
    pub poisson: f64,
}

impl Elastic {
    /// Wheel and rail steel: E = 2.06e11 Pa, ν = 0.3 (docs/parameters.md §2.1, docs/models.md §3.1).
    pub const STEEL: Self = Self {
        young_pa: 2.06e11,
        poisson: 0.3,
    };

    /// The contact modulus `E* = E / (2(1 − ν²))`, in Pa (Johnson 1985, §4.2, equal materials).
    pub fn contact_modulus_pa(&self) -> f64 {
        self.young_pa / (2.0 * (1.0 - self.poisson * self.poisson))
    }

    /// The shear modulus `G = E / (2(1 + ν))`, in Pa: the modulus of Kalker's creep law
    /// (Kalker 1967; docs/models.md §3.2), for wheel and rail of the same steel.
    pub fn shear_modulus_pa(&self) -> f64 {
        self.young_pa / (2.0 * (1.0 + self.poisson))
    }
}

impl Default for Elastic {
    /// [`Elastic::STEEL`].
    fn default() -> Self {
        Self::STEEL
    }
}

/// The contact ellipse at one load, in Kalker's convention.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Ellipse {
    /// Semi-axis in the rolling direction, m (Kalker's `a`; may be the minor one).
    pub a_m: f64,
    /// Lateral semi-axis, m (Kalker's `b`).
    pub b_m: f64,
    /// Peak (centre) pressure `p₀ = 3N/(2πab)`, Pa, compressive positive.
    pub p0_pa: f64,
}

impl Ellipse {
    const NONE: Self = Self {
        a_m: 0.0,
        b_m: 0.0,
        p0_pa: 0.0,
    };
}

/// The Hertz solution for one contact geometry and material, precomputed so that every
/// per-load quantity is a cube root away.
///
/// # Invariants
///
/// Built only by [`HertzContact::new`]: both relative curvatures are finite and positive,
/// `0 < b'/a' ≤ 1`, and every stored coefficient is finite and positive.
///
/// # Example
///
/// ```
/// use railslip_core::contact::hertz::{Curvatures, Elastic, HertzContact};
/// // Conical tread (transverse radius ∞) of a 0.425 m wheel on a R300 rail crown.
/// let c = Curvatures::from_radii(0.425, f64::INFINITY, 0.3)?;
/// let h = HertzContact::new(c, Elastic::STEEL)?;
/// let e = h.ellipse_checked(130e3)?;
/// assert!(e.a_m > e.b_m); // longer in the rolling direction
/// assert!((h.load_n(h.approach_m(130e3)) - 130e3).abs() < 1e-6);
/// # Ok::<(), railslip_core::ParamError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct HertzContact {
    /// A, 1/m.
    rolling_relative_per_m: f64,
    /// B, 1/m.
    lateral_relative_per_m: f64,
    contact_modulus_pa: f64,
    /// b'/a' = √(1 − e²), minor over major.
    aspect: f64,
    elliptic: CompleteElliptic,
    /// Whether the major semi-axis lies in the rolling direction (A ≤ B).
    major_along_rolling: bool,
    m: f64,
    n: f64,
    /// a' = major_m_per_n13 · N^{1/3}.
    major_m_per_n13: f64,
    /// b' = minor_m_per_n13 · N^{1/3}.
    minor_m_per_n13: f64,
    /// G in δ = G N^{2/3}.
    approach_m_per_n23: f64,
}

impl HertzContact {
    /// Solves the Hertz problem for the geometry `c` and the material `m`.
    ///
    /// # Errors
    ///
    /// - `hertz.young_pa` unless finite and > 0.
    /// - `hertz.poisson` unless in [0, 0.5).
    /// - `hertz.wheel_rolling_per_m` unless finite and > 0 (the rail is straight in the
    ///   rolling direction, so A > 0 needs a convex wheel).
    /// - `hertz.wheel_transverse_per_m`, `hertz.rail_transverse_per_m` unless finite.
    /// - `hertz.lateral_relative_per_m` unless B > 0: `B ≤ 0` is conformal or saddle contact,
    ///   which has no Hertz ellipse.
    /// - `hertz.curvature_ratio` if max(A, B)/min(A, B) overflows `f64`.
    pub fn new(c: Curvatures, m: Elastic) -> Result<Self, ParamError> {
        ParamError::positive("hertz.young_pa", m.young_pa)?;
        ParamError::check(
            "hertz.poisson",
            m.poisson,
            ValidRange::closed_open(0.0, 0.5),
        )?;
        ParamError::positive("hertz.wheel_rolling_per_m", c.wheel_rolling_per_m)?;
        c.check_finite()?;
        let rolling = c.rolling_relative_per_m();
        let lateral =
            ParamError::positive("hertz.lateral_relative_per_m", c.lateral_relative_per_m())?;

        let major_along_rolling = rolling <= lateral;
        let (smaller, larger) = if major_along_rolling {
            (rolling, lateral)
        } else {
            (lateral, rolling)
        };
        // NOTE: B'/A' − 1 formed as a difference of the curvatures, not as a ratio minus one,
        // so near-equal curvatures keep their relative precision (log1p below).
        let ratio_minus_one = (larger - smaller) / smaller;
        ParamError::check(
            "hertz.curvature_ratio",
            1.0 + ratio_minus_one,
            ValidRange::closed_open(1.0, f64::INFINITY),
        )?;

        let aspect = elliptic::hertz_aspect_ratio(ratio_minus_one);
        let elliptic = elliptic::complete_from_complementary(aspect);
        let contact_modulus_pa = m.contact_modulus_pa();
        // SOURCE: Johnson (1985) eq. 3.58 → a'³ = 3N (K − E)/(2π e² A' E*), with (K − E)/e² = D.
        let major_m_per_n13 =
            libm::cbrt(3.0 * elliptic.d / (2.0 * PI * smaller * contact_modulus_pa));
        let minor_m_per_n13 = major_m_per_n13 * aspect;
        // [3πN(k₁ + k₂)/(4(A + B))]^{1/3} / N^{1/3}, with k₁ + k₂ = 1/(πE*) (docs/models.md §3.1).
        let table_scale = libm::cbrt(3.0 / (4.0 * contact_modulus_pa * (rolling + lateral)));
        // SOURCE: δ = 3NK/(2π a' E*) with a' = major_m_per_n13 · N^{1/3}.
        let approach_m_per_n23 =
            3.0 * elliptic.first_kind / (2.0 * PI * major_m_per_n13 * contact_modulus_pa);

        trace!(
            "hertz: A={} B={} b/a={} G={}",
            rolling, lateral, aspect, approach_m_per_n23
        );
        Ok(Self {
            rolling_relative_per_m: rolling,
            lateral_relative_per_m: lateral,
            contact_modulus_pa,
            aspect,
            elliptic,
            major_along_rolling,
            m: major_m_per_n13 / table_scale,
            n: minor_m_per_n13 / table_scale,
            major_m_per_n13,
            minor_m_per_n13,
            approach_m_per_n23,
        })
    }

    /// The contact ellipse and peak pressure at the normal load `load_n` (N).
    ///
    /// A load ≤ 0 (no contact) gives the zero ellipse with zero pressure; NaN propagates to
    /// every field, so a diverged state stays visible. See
    /// [`ellipse_checked`](Self::ellipse_checked) for inputs that should be positive.
    pub fn ellipse(&self, load_n: f64) -> Ellipse {
        if load_n <= 0.0 {
            return Ellipse::NONE;
        }
        let scale = libm::cbrt(load_n);
        let major = self.major_m_per_n13 * scale;
        let minor = self.minor_m_per_n13 * scale;
        let (a_m, b_m) = if self.major_along_rolling {
            (major, minor)
        } else {
            (minor, major)
        };
        Ellipse {
            a_m,
            b_m,
            // SOURCE: N = (2/3)π a b p₀ for the semi-ellipsoidal pressure (Johnson 1985, §3.7).
            p0_pa: 3.0 * load_n / (2.0 * PI * a_m * b_m),
        }
    }

    /// [`ellipse`](Self::ellipse) for a load that must be a real contact.
    ///
    /// # Errors
    ///
    /// `hertz.load_n` unless finite and > 0.
    pub fn ellipse_checked(&self, load_n: f64) -> Result<Ellipse, ParamError> {
        let load_n = ParamError::positive("hertz.load_n", load_n)?;
        Ok(self.ellipse(load_n))
    }

    /// The approach `δ = G N^{2/3}` in m at the load `load_n` (N); 0 for a load ≤ 0.
    pub fn approach_m(&self, load_n: f64) -> f64 {
        if load_n <= 0.0 {
            return 0.0;
        }
        let scale = libm::cbrt(load_n);
        self.approach_m_per_n23 * scale * scale
    }

    /// The normal load `N = (δ/G)^{3/2}` in N for the approach `approach_m` (m, compression
    /// positive). 0 for `δ ≤ 0`: the contact carries no tension.
    pub fn load_n(&self, approach_m: f64) -> f64 {
        if approach_m <= 0.0 {
            return 0.0;
        }
        let x = approach_m / self.approach_m_per_n23;
        x * libm::sqrt(x)
    }

    /// The tangent contact stiffness `dN/dδ = 1.5 N^{1/3}/G` in N/m at the load `load_n`
    /// (N); 0 for a load ≤ 0.
    pub fn stiffness_n_per_m(&self, load_n: f64) -> f64 {
        if load_n <= 0.0 {
            return 0.0;
        }
        1.5 * libm::cbrt(load_n) / self.approach_m_per_n23
    }

    /// The Hertz approach constant `G` in m/N^{2/3}, from `δ = G N^{2/3}`.
    pub fn approach_constant_m_per_n23(&self) -> f64 {
        self.approach_m_per_n23
    }

    /// The auxiliary angle θ in rad, `cos θ = |B − A|/(A + B)`; π/2 for a circle.
    pub fn theta_rad(&self) -> f64 {
        let (a, b) = (self.rolling_relative_per_m, self.lateral_relative_per_m);
        // NOTE: sin θ = 2√(AB)/(A + B); atan2 keeps full precision at small θ, where acos of
        // a cosine near 1 would lose half the digits.
        libm::atan2(2.0 * libm::sqrt(a) * libm::sqrt(b), libm::fabs(b - a))
    }

    /// The Hertz coefficient `m ≥ 1` of the major semi-axis, dimensionless (docs/models.md §3.1).
    pub fn m(&self) -> f64 {
        self.m
    }

    /// The Hertz coefficient `n ≤ 1` of the minor semi-axis, dimensionless (docs/models.md §3.1).
    pub fn n(&self) -> f64 {
        self.n
    }

    /// Kalker's `g = a/b`, rolling over lateral semi-axis, dimensionless (> 1 when the ellipse
    /// is longer in the rolling direction). Independent of the load.
    pub fn a_over_b(&self) -> f64 {
        if self.major_along_rolling {
            1.0 / self.aspect
        } else {
            self.aspect
        }
    }

    /// Whether the major semi-axis lies in the rolling direction (A ≤ B).
    pub fn major_along_rolling(&self) -> bool {
        self.major_along_rolling
    }

    /// The eccentricity `e = √(1 − (b'/a')²)` of the ellipse, dimensionless; 0 for a circle.
    pub fn eccentricity(&self) -> f64 {
        libm::sqrt((1.0 - self.aspect) * (1.0 + self.aspect))
    }

    /// `K(e)`, `E(e)` and `(K − E)/e²` at the ellipse's eccentricity.
    pub fn elliptic(&self) -> CompleteElliptic {
        self.elliptic
    }

    /// `A`, the relative curvature in the rolling direction, 1/m.
    pub fn rolling_relative_per_m(&self) -> f64 {
        self.rolling_relative_per_m
    }

    /// `B`, the lateral relative curvature, 1/m.
    pub fn lateral_relative_per_m(&self) -> f64 {
        self.lateral_relative_per_m
    }

    /// `E* = E/(2(1 − ν²))`, Pa.
    pub fn contact_modulus_pa(&self) -> f64 {
        self.contact_modulus_pa
    }
}

/// The normal load `N = (δ/G)^{3/2}` in N and the ellipse's scale `N^{1/3} = (δ/G)^{1/2}`
/// for the approach `approach_m` (m, compression positive) and the approach constant
/// `approach_m_per_n23` (G, m/N^{2/3}); `(0, 0)` unless `δ > 0` (Johnson 1985, §4.2).
///
/// The semi-axes grow as N^{1/3}: the square root taken for N gives it, so no cube root.
#[inline]
pub fn normal_load(approach_m: f64, approach_m_per_n23: f64) -> (f64, f64) {
    if approach_m > 0.0 {
        let x = approach_m / approach_m_per_n23;
        let root = libm::sqrt(x);
        (x * root, root)
    } else {
        (0.0, 0.0)
    }
}

#[cfg(test)]
#[allow(
    clippy::excessive_precision,
    reason = "reference values are quoted to the digits they were computed or published with"
)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// A geometry with `cos θ = c`: A = 1 − c (rolling), B = 1 + c (lateral), A + B = 2 /m.
    fn at_theta_deg(theta_deg: f64) -> HertzContact {
        let c = libm::cos(theta_deg.to_radians());
        let curv = Curvatures {
            wheel_rolling_per_m: 2.0 * (1.0 - c),
            wheel_transverse_per_m: 0.0,
            rail_transverse_per_m: 2.0 * (1.0 + c),
        };
        HertzContact::new(curv, Elastic::STEEL).unwrap()
    }

    fn conical_tread() -> HertzContact {
        let c = Curvatures::from_radii(0.425, f64::INFINITY, 0.3).unwrap();
        HertzContact::new(c, Elastic::STEEL).unwrap()
    }

    #[test]
    fn m_and_n_match_the_published_table() {
        // docs/models.md §3.1 (4 significant figures). Tolerance 0.3 %: against the exact
        // solution (mpmath, next test) the table is off by up to 0.27 % (m at 40°, n at 70°)
        // besides its rounding. Two entries are off by more and get their own bound, checked
        // against the exact solution: n(10°) = 0.319 vs exact 0.3110 (2.5 %) and
        // m, n(20°) = 3.778, 0.408 vs 3.816, 0.4121 (1.0 %).
        const TABLE: [(f64, f64, f64, f64); 15] = [
            (10.0, 6.612, 0.319, 0.026),
            (20.0, 3.778, 0.408, 0.011),
            (30.0, 2.731, 0.493, 0.003),
            (35.0, 2.397, 0.530, 0.003),
            (40.0, 2.130, 0.567, 0.003),
            (45.0, 1.926, 0.604, 0.003),
            (50.0, 1.754, 0.641, 0.003),
            (55.0, 1.611, 0.678, 0.003),
            (60.0, 1.486, 0.717, 0.003),
            (65.0, 1.378, 0.759, 0.003),
            (70.0, 1.284, 0.802, 0.003),
            (75.0, 1.202, 0.846, 0.003),
            (80.0, 1.128, 0.893, 0.003),
            (85.0, 1.061, 0.944, 0.003),
            (90.0, 1.000, 1.000, 1e-12),
        ];
        for (theta, m, n, tol) in TABLE {
            let h = at_theta_deg(theta);
            assert!(rel(h.m(), m) < tol, "m({theta}°) = {} vs {m}", h.m());
            assert!(rel(h.n(), n) < tol, "n({theta}°) = {} vs {n}", h.n());
            assert!((h.theta_rad().to_degrees() - theta).abs() < 1e-9);
        }
    }

    #[test]
    fn approach_factor_matches_the_published_table() {
        // 2K/(πm), docs/models.md §3.1. Tolerance 0.2 % (4 figures plus the table's own
        // error, ≤ 0.16 % at 1° against the exact solution); the 0.5° entry 0.0807 is 0.63 %
        // below the exact 0.08121 and gets 0.7 %.
        const TABLE: [(f64, f64, f64); 13] = [
            (0.5, 0.0807, 0.007),
            (1.0, 0.1213, 0.002),
            (2.0, 0.1792, 0.002),
            (4.0, 0.2628, 0.002),
            (10.0, 0.4284, 0.002),
            (20.0, 0.6043, 0.002),
            (30.0, 0.7263, 0.002),
            (40.0, 0.8178, 0.002),
            (50.0, 0.8866, 0.002),
            (60.0, 0.9376, 0.002),
            (70.0, 0.9720, 0.002),
            (80.0, 0.9930, 0.002),
            (90.0, 1.0, 1e-12),
        ];
        for (theta, factor, tol) in TABLE {
            let h = at_theta_deg(theta);
            let k = h.elliptic().first_kind;
            let got = 2.0 * k / (PI * h.m());
            assert!(
                rel(got, factor) < tol,
                "2K/(πm)({theta}°) = {got} vs {factor}"
            );
        }
    }

    #[test]
    fn matches_the_exact_solution() {
        // (B/A, m, n, 2K/(πm), θ°) from mpmath 1.3 at 40 digits: findroot on eq. 3.58 with
        // ellipk/ellipe, independent of this code's AGM and secant, for A = 1 /m and exactly
        // representable B. Tolerance 1e-13: f64 rounding through the AGM, the solve and the
        // cube roots (observed ≤ 3e-15).
        const EXACT: [(f64, f64, f64, f64, f64); 6] = [
            (
                1.25,
                1.078_686_262_196_408,
                0.929_615_454_147_041_5,
                0.997_242_296_883_342_5,
                83.620_629_791_557_2,
            ),
            (
                2.0,
                1.275_820_798_198_390_1,
                0.804_527_111_136_471_9,
                0.974_082_151_407_590_4,
                70.528_779_365_509_31,
            ),
            (
                10.0,
                2.390_482_928_355_061_7,
                0.531_283_681_593_211_9,
                0.776_093_830_366_305_9,
                35.096_801_227_584_6,
            ),
            (
                100.0,
                5.960_685_342_177_888,
                0.327_742_430_487_112_1,
                0.458_131_483_392_220_6,
                11.421_186_274_999_29,
            ),
            (
                1e4,
                33.447_367_183_998_165,
                0.137_965_618_647_540_6,
                0.130_894_059_676_950_65,
                1.145_877_395_366_972,
            ),
            (
                1e6,
                174.562_597_480_373_8,
                0.060_389_937_309_872_45,
                0.034_119_010_848_374_49,
                0.114_591_520_829_001_2,
            ),
        ];
        for (ratio, m, n, factor, theta) in EXACT {
            let c = Curvatures {
                wheel_rolling_per_m: 2.0,
                wheel_transverse_per_m: 0.0,
                rail_transverse_per_m: 2.0 * ratio,
            };
            let h = HertzContact::new(c, Elastic::STEEL).unwrap();
            let got = 2.0 * h.elliptic().first_kind / (PI * h.m());
            assert!(rel(h.m(), m) < 1e-13, "m({ratio}) = {}", h.m());
            assert!(rel(h.n(), n) < 1e-13, "n({ratio}) = {}", h.n());
            assert!(rel(got, factor) < 1e-13, "2K/(πm)({ratio}) = {got}");
            assert!(rel(h.theta_rad().to_degrees(), theta) < 1e-13);
        }
    }

    #[test]
    fn circle_matches_the_closed_form() {
        // Equal curvatures A = B = 1/(2R), R = 0.5 m: a = (3NR/(4E*))^{1/3}, δ = a²/R,
        // p₀ = 3N/(2πa²) (Johnson 1985, §4.2 for a sphere on a flat). Tolerance 1e-12.
        let r = 0.5;
        let c = Curvatures::from_radii(r, f64::INFINITY, r).unwrap();
        let h = HertzContact::new(c, Elastic::STEEL).unwrap();
        assert_eq!(h.a_over_b(), 1.0);
        assert_eq!(h.eccentricity(), 0.0);
        let e_star = Elastic::STEEL.contact_modulus_pa();
        for load in [1.0, 1e3, 1e5, 3e6] {
            let a = libm::cbrt(3.0 * load * r / (4.0 * e_star));
            let e = h.ellipse(load);
            assert!(rel(e.a_m, a) < 1e-12 && rel(e.b_m, a) < 1e-12);
            assert!(rel(h.approach_m(load), a * a / r) < 1e-12);
            assert!(rel(e.p0_pa, 3.0 * load / (2.0 * PI * a * a)) < 1e-12);
        }
        assert!(rel(h.m(), 1.0) < 1e-15 && rel(h.n(), 1.0) < 1e-15);
    }

    #[test]
    fn steel_constant_matches_physics_data() {
        // docs/models.md §3.1: a = m · 1.491e-4 (Nρ)^{1/3} m with ρ = 2/(A + B), for E = 2.06e11
        // and ν = 0.3; 1.506e-4 for ν = 0.25. Tolerance: the constants' 4-figure rounding.
        for (poisson, constant) in [(0.3, 1.491e-4), (0.25, 1.506e-4)] {
            let c = Curvatures::from_radii(0.425, f64::INFINITY, 0.3).unwrap();
            let m = Elastic {
                poisson,
                ..Elastic::STEEL
            };
            let h = HertzContact::new(c, m).unwrap();
            let load = 1e5;
            let rho = 2.0 / (c.rolling_relative_per_m() + c.lateral_relative_per_m());
            let got = h.ellipse(load).a_m / (h.m() * libm::cbrt(load * rho));
            assert!((got - constant).abs() <= 0.0005e-4, "ν = {poisson}: {got}");
        }
    }

    #[test]
    fn approach_and_load_are_inverse() {
        let h = conical_tread();
        for load in [1e-3, 1.0, 1e3, 65e3, 130e3, 1e6] {
            // Tolerance 1e-12: a cube root, a square and a square root, each ≤ 1 ulp.
            assert!(rel(h.load_n(h.approach_m(load)), load) < 1e-12);
        }
        assert_eq!(h.load_n(0.0), 0.0);
        assert_eq!(h.load_n(-1e-5), 0.0);
        assert_eq!(h.approach_m(-1.0), 0.0);
        assert_eq!(h.stiffness_n_per_m(0.0), 0.0);
        assert!(h.load_n(f64::NAN).is_nan());
    }

    #[test]
    fn stiffness_is_the_derivative_of_the_load() {
        // Central difference in δ with step 1e-4 δ: truncation ~ (1e-4)²/24 relative, rounding
        // ~ 2e-16/1e-4; tolerance 1e-8 is above both and far below any formula error.
        let h = conical_tread();
        for load in [1e3, 130e3, 1e6] {
            let d = h.approach_m(load);
            let step = 1e-4 * d;
            let numeric = (h.load_n(d + step) - h.load_n(d - step)) / (2.0 * step);
            assert!(rel(h.stiffness_n_per_m(load), numeric) < 1e-8);
        }
    }

    #[test]
    fn conical_tread_on_r300_crown() {
        // docs/models.md §3.1 cross-check [D]: wheel 0.425 m, conical tread, R300 crown gives
        // θ = 80.1° and m/n ≈ 1.26, longer in the rolling direction. Tolerances: the figures
        // given (±0.05°, ±0.005).
        let h = conical_tread();
        assert!((h.theta_rad().to_degrees() - 80.1).abs() < 0.05);
        assert!((h.m() / h.n() - 1.26).abs() < 0.005);
        assert!(h.major_along_rolling());
        let e = h.ellipse(100e3);
        assert!(e.a_m > e.b_m);
        assert!(rel(e.a_m / e.b_m, h.a_over_b()) < 1e-15);
        assert!(rel(h.a_over_b(), h.m() / h.n()) < 1e-14);
    }

    #[test]
    fn approach_constant_and_stiffness_cross_checks() {
        let h = conical_tread();
        let g = h.approach_constant_m_per_n23();
        // docs/models.md §3.1 "Check [D]": G = 4.96e-8 m/N^{2/3} from the exact formula; the
        // bound is that figure's rounding, ±0.005e-8.
        assert!((g - 4.96e-8).abs() <= 0.005e-8, "G = {g}");
        // Zhai's empirical conical-tread constant 4.57e-8 R^-0.149 = 5.19e-8 [L]; docs/parameters.md
        // §9 records agreement within 5 %, which this pins.
        let zhai = 4.57e-8 * libm::pow(0.425, -0.149);
        assert!(rel(g, zhai) < 0.05);
        // k_H ≈ 1.5e9 N/m at 130 kN, ±10 % (one significant figure given).
        assert!(rel(h.stiffness_n_per_m(130e3), 1.5e9) < 0.10);
    }

    #[test]
    fn swapping_the_curvatures_swaps_the_axes() {
        // A = 1/0.85, B = 1/0.6 versus A = 1/0.6, B = 1/0.85 (R_w 0.3 m on a 0.425 m crown).
        let h1 = conical_tread();
        let c2 = Curvatures::from_radii(0.3, f64::INFINITY, 0.425).unwrap();
        let h2 = HertzContact::new(c2, Elastic::STEEL).unwrap();
        assert!(!h2.major_along_rolling());
        let (e1, e2) = (h1.ellipse(80e3), h2.ellipse(80e3));
        // Same ratio, same A + B: the same numbers in swapped places, to rounding.
        assert!(rel(e1.a_m, e2.b_m) < 1e-15 && rel(e1.b_m, e2.a_m) < 1e-15);
        assert!(rel(e1.p0_pa, e2.p0_pa) < 1e-15);
        assert!(rel(h1.a_over_b(), 1.0 / h2.a_over_b()) < 1e-15);
        assert!(rel(h1.approach_m(80e3), h2.approach_m(80e3)) < 1e-15);
    }

    #[test]
    fn near_equal_curvatures_approach_the_circle_smoothly() {
        // Series at small e: B'/A' − 1 = (3/4)e² + O(e⁴) and a'/b' − 1 = e²/2 + O(e⁴), so
        // a'/b' − 1 = (2/3)(B'/A' − 1). For B'/A' − 1 = 1e-9 the O(e⁴) terms are 1e-9 relative;
        // f64 holds a'/b' − 1 to ~2e-16 absolute, i.e. 3e-7 relative: tolerance 1e-6.
        let eps = 1e-9;
        let c = Curvatures {
            wheel_rolling_per_m: 2.0,
            wheel_transverse_per_m: 0.0,
            rail_transverse_per_m: 2.0 * (1.0 + eps),
        };
        let h = HertzContact::new(c, Elastic::STEEL).unwrap();
        assert!(rel(h.a_over_b() - 1.0, 2.0 / 3.0 * eps) < 1e-6);
        assert!((h.m() - 1.0).abs() < 1e-9 && (1.0 - h.n()).abs() < 1e-9);
    }

    #[test]
    fn zero_load_gives_no_ellipse() {
        let h = conical_tread();
        assert_eq!(h.ellipse(0.0), Ellipse::NONE);
        assert_eq!(h.ellipse(-5.0), Ellipse::NONE);
        assert!(h.ellipse(f64::NAN).a_m.is_nan());
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(h.ellipse_checked(bad).unwrap_err().name, "hertz.load_n");
        }
    }

    #[test]
    fn bad_inputs_name_the_parameter() {
        let good = Curvatures::from_radii(0.425, f64::INFINITY, 0.3).unwrap();
        let err = |c: Curvatures, m: Elastic| HertzContact::new(c, m).unwrap_err().name;
        let radii = |w: f64, wt: f64, rt: f64| Curvatures::from_radii(w, wt, rt).unwrap_err().name;

        assert_eq!(
            radii(0.0, f64::INFINITY, 0.3),
            "hertz.wheel_rolling_radius_m"
        );
        assert_eq!(
            radii(-0.4, f64::INFINITY, 0.3),
            "hertz.wheel_rolling_radius_m"
        );
        assert_eq!(
            radii(f64::NAN, f64::INFINITY, 0.3),
            "hertz.wheel_rolling_radius_m"
        );
        assert_eq!(radii(0.425, 0.0, 0.3), "hertz.|wheel_transverse_radius_m|");
        assert_eq!(
            radii(0.425, f64::NAN, 0.3),
            "hertz.|wheel_transverse_radius_m|"
        );
        assert_eq!(
            radii(0.425, f64::INFINITY, -0.0),
            "hertz.rail_transverse_radius_m"
        );
        assert_eq!(
            radii(0.425, f64::INFINITY, -0.3),
            "hertz.rail_transverse_radius_m"
        );
        assert_eq!(
            radii(0.425, f64::INFINITY, f64::NAN),
            "hertz.rail_transverse_radius_m"
        );
        assert!(Curvatures::from_radii(0.425, f64::NEG_INFINITY, f64::INFINITY).is_ok());
        // A concave wheel flatter than the convex rail is a valid, non-conformal contact.
        assert!(Curvatures::from_radii(0.425, -0.5, 0.3).is_ok());

        let steel = Elastic::STEEL;
        let with = |young_pa, poisson| Elastic { young_pa, poisson };
        assert_eq!(err(good, with(0.0, 0.3)), "hertz.young_pa");
        assert_eq!(err(good, with(-2e11, 0.3)), "hertz.young_pa");
        assert_eq!(err(good, with(f64::NAN, 0.3)), "hertz.young_pa");
        assert_eq!(err(good, with(2e11, 0.5)), "hertz.poisson");
        assert_eq!(err(good, with(2e11, -0.1)), "hertz.poisson");
        assert_eq!(err(good, with(2e11, f64::NAN)), "hertz.poisson");

        let c = |w, wt, rt| Curvatures {
            wheel_rolling_per_m: w,
            wheel_transverse_per_m: wt,
            rail_transverse_per_m: rt,
        };
        assert_eq!(err(c(0.0, 0.0, 3.3), steel), "hertz.wheel_rolling_per_m");
        assert_eq!(
            err(c(f64::NAN, 0.0, 3.3), steel),
            "hertz.wheel_rolling_per_m"
        );
        assert_eq!(
            err(c(2.35, f64::INFINITY, 3.3), steel),
            "hertz.wheel_transverse_per_m"
        );
        assert_eq!(
            err(c(2.35, 0.0, f64::NAN), steel),
            "hertz.rail_transverse_per_m"
        );
        // Conformal (worn tread fitting the crown exactly) and saddle contact: B ≤ 0.
        assert_eq!(
            err(c(2.35, -3.3, 3.3), steel),
            "hertz.lateral_relative_per_m"
        );
        assert_eq!(
            err(c(2.35, -4.0, 3.3), steel),
            "hertz.lateral_relative_per_m"
        );
        assert_eq!(err(c(1e-300, 0.0, 1e10), steel), "hertz.curvature_ratio");
    }
}

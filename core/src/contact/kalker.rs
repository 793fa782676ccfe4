//! Kalker's linear theory of rolling contact: the creep coefficients C11, C22, C23, C33 and
//! the linear creep forces of an elliptic contact.
//!
//! # Law
//!
//! For an elliptic contact with semi-axes a (rolling direction) and b (lateral), combined
//! shear modulus G and creepages ξx, ξy (dimensionless) and φ (spin, rad/m):
//!
//! ```text
//! Fx = −G ab C11 ξx
//! Fy = −G ab C22 ξy − G (ab)^{3/2} C23 φ
//! Mz =  G (ab)^{3/2} C23 ξy − G (ab)² C33 φ
//! ```
//!
//! The Cij are dimensionless functions of g = a/b and Poisson's ratio ν.
//!
//! Source: Kalker (1967, 1990); the equations as in docs/models.md §3.2.
//!
//! # Coefficients
//!
//! - **Table, 0.1 ≤ g ≤ 10.** Kalker (1990) Table E.3, at ν = 0, 0.25, 0.5, for a/b = 0.1 …
//!   1.0 (branch a ≤ b) and b/a = 0.1 … 1.0 (branch a ≥ b). Every number and its source, and
//!   the one correction (C23 = 1.25, not 1.15, at a/b = 0.8, ν = 0.25), are in
//!   `kalker_table.rs`.
//! - **Interpolation in g.** Piecewise linear in a/b on the a/b grid for g ≤ 1, and piecewise
//!   linear in b/a on the b/a grid for g ≥ 1. Both grids end in the same circle row, so the two
//!   branches meet at g = 1. Grid points return the table value.
//! - **Interpolation in ν.** Piecewise linear between ν = 0, 0.25 and 0.5. This is the
//!   scheme of the ν = 0.3 table of docs/models.md §3.2 ("linear interpolation between 0.25 and
//!   0.5"), which it reproduces in all 20 rows. CONTACT's `linrol` instead fits a parabola
//!   in 1/C through the three ν; that gives values up to ≈ 2.5 % lower at small g (C11(0.1) at
//!   ν = 0.3: 3.535 against 3.618). Both schemes are defensible. railslip uses the linear
//!   one, so that the published ν = 0.3 numbers come out exactly.
//! - **Slender ellipses, g < 0.1 (a ≪ b).** Kalker's asymptotes (from `linrol`; C33 from the
//!   Zhai-type Python code of docs/models.md §3.3):
//!   C11 = π²/(4(1 − ν)), C22 = π²/4, C23 = π√g/(3(1 − ν))·(1 + ν(ln(16/g) − 5)),
//!   C33 = π²/(16(1 − ν) g).
//! - **Slender ellipses, g > 10 (a ≫ b).** With h = b/a = 1/g and Λ = ln(16/h²)
//!   (C11, C22, C23 from `linrol`; C33 see below):
//!   C11 = 2π/((Λ − 2ν) h)·(1 + (3 − ln 4)/(Λ − 2ν)),
//!   C22 = 2π/(h D)·(1 + (1 − ν)(3 − ln 4)/D) with D = (1 − ν)Λ + 2ν,
//!   C23 = 2π/(3 h^{3/2} E) with E = (1 − ν)Λ − 2 + 4ν,
//!   C33 = (π/4)·(1 − ν(Λ − 2)/E).
//! - **C33 for g > 10 is railslip's reading (derived, \[D\] in docs/parameters.md §0 terms), not a
//!   copied formula.** The only public sources found (the Zhai-type Python file, and a
//!   MATLAB code with the same line) write C33 = (π/4)(1 − (νΛ − 2)/E). Against Table E.3
//!   at b/a = 0.1 that is 36 %, 54 % and 87 % too high at ν = 0, 0.25, 0.5, while the other
//!   21 asymptote values (C11, C22, C23 at both hand-over points, C33 at g = 0.1, three ν
//!   each) agree with the table within 6 %. Reading the bracket as ν(Λ − 2), one lost pair
//!   of parentheses, gives −1.2 %, +5.0 % and −6.6 %, in line with the others; it gives
//!   exactly π/4 at ν = 0, which the ν = 0 column (0.795 at b/a = 0.1) approaches; and it
//!   has the same g → ∞ limit, (π/4)(1 − 2ν)/(1 − ν), as the printed form. Check against
//!   Kalker (1990) Appendix E before relying on C33 for a/b > 10.
//! - **Hand-over to the asymptotes is continuous.** At each hand-over point g₀ (0.1 and 10)
//!   the table and the asymptote differ by up to 6.6 %. railslip adds that mismatch
//!   m = C_table(g₀) − C_asym(g₀) to the asymptote, scaled to decay to zero toward the limit:
//!   C = C_asym(g) + m·g/0.1 for g < 0.1, and C = C_asym(g) + m·10/g for g > 10 (linear in
//!   g, resp. in 1/g = b/a). So C is continuous at 0.1 and 10 and tends to Kalker's
//!   asymptote as the ellipse gets slender. CONTACT instead switches with a jump at
//!   g = 0.101 (and 1/0.101).
//!
//! # Assumptions and validity
//!
//! Linear theory: no slip anywhere in the patch, i.e. vanishing creepage; use
//! [`super::saturation`] to bound the force by μN. Elastically similar bodies (quasi-identity,
//! both steel), Hertzian elliptic patch, steady rolling. The table covers 0.1 ≤ a/b ≤ 10;
//! outside it the blended asymptotes hold (wheel–rail patches lie well inside). Accepted
//! input: any finite a/b > 0 and 0 ≤ ν < 0.5. For absurd ratios (a/b below ≈ 1e-300 or
//! above ≈ 1e100) single coefficients overflow to infinity.
//!
//! # Units and sign conventions
//!
//! SI: G in Pa, a and b in m, forces in N, moment in N m, spin creepage in rad/m (1/m).
//! Contact frame: x in the rolling direction, y lateral in the tangent plane, z along the
//! contact normal (right-handed). A creepage is the relative velocity of the wheel over the
//! rail at the contact, divided by the rolling speed V (spin: the relative angular velocity
//! about z over V). Forces and moment act **on the wheel**, from the rail, in the same frame,
//! so Fx and the C22 part of Fy oppose the wheel's slip. The sign of the C23 spin–lateral
//! coupling is Kalker's, as in docs/models.md §3.2; the creepage module must orient z the
//! same way.

use core::f64::consts::{LN_2, PI};

use libm::{floor, log, sqrt};

use super::kalker_table::{A_GE_B, A_LE_B, POISSON_NODES, ROWS};
use crate::{ParamError, ValidRange};

/// Smallest tabulated a/b, dimensionless (Kalker 1990 Table E.3). Below it the asymptotes
/// for a ≪ b are used.
pub const TABULATED_A_OVER_B_MIN: f64 = 0.1;

/// Largest tabulated a/b, dimensionless (b/a = 0.1 in Table E.3). Above it the asymptotes
/// for a ≫ b are used.
pub const TABULATED_A_OVER_B_MAX: f64 = 10.0;

/// Kalker's linear creep coefficients for one ellipse and one material.
///
/// All four are dimensionless and positive. Build with [`KalkerCoefficients::new`]; the
/// fields are public so that tables built by the host can be stored and read back.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct KalkerCoefficients {
    /// C11, longitudinal force per longitudinal creepage, dimensionless (Table E.3).
    pub c11: f64,
    /// C22, lateral force per lateral creepage, dimensionless (Table E.3).
    pub c22: f64,
    /// C23, lateral force per spin and spin moment per lateral creepage, dimensionless
    /// (Table E.3).
    pub c23: f64,
    /// C33, spin moment per spin, dimensionless (Table E.3 via docs/models.md §3.2).
    pub c33: f64,
}

impl KalkerCoefficients {
    /// The coefficients for ellipse ratio `a_over_b` = a/b (a in the rolling direction) and
    /// Poisson's ratio `poisson`, both dimensionless, from Kalker's Table E.3 and its
    /// slender-ellipse asymptotes as described in the module doc.
    ///
    /// # Errors
    ///
    /// [`ParamError`] named `kalker.a_over_b` unless a/b is finite and > 0, and named
    /// `kalker.poisson` unless ν is in `[0, 0.5)`.
    ///
    /// # Example
    ///
    /// ```
    /// use railslip_core::contact::kalker::KalkerCoefficients;
    /// // A circle at ν = 0.25: the last row of Kalker's Table E.3.
    /// let c = KalkerCoefficients::new(1.0, 0.25)?;
    /// assert_eq!((c.c11, c.c22, c.c23, c.c33), (4.12, 3.67, 1.47, 1.19));
    /// # Ok::<(), railslip_core::ParamError>(())
    /// ```
    pub fn new(a_over_b: f64, poisson: f64) -> Result<Self, ParamError> {
        let g = ParamError::positive("kalker.a_over_b", a_over_b)?;
        let nu = ParamError::check("kalker.poisson", poisson, ValidRange::closed_open(0.0, 0.5))?;
        Ok(coefficients(g, nu))
    }

    /// `(1 − t)·self + t·other`, field by field. Exact at `t = 0` and `t = 1`, and the
    /// exact mean at `t = 0.5`, which keeps grid points and midpoints bit-faithful.
    fn lerp(self, other: Self, t: f64) -> Self {
        let s = 1.0 - t;
        Self {
            c11: s * self.c11 + t * other.c11,
            c22: s * self.c22 + t * other.c22,
            c23: s * self.c23 + t * other.c23,
            c33: s * self.c33 + t * other.c33,
        }
    }

    /// `self + weight·(table − asym)`: the asymptote `self` plus the table-minus-asymptote
    /// mismatch at the hand-over point, scaled by `weight` (1 at the hand-over, → 0 at the
    /// slender limit).
    fn plus_mismatch(self, table: Self, asym: Self, weight: f64) -> Self {
        Self {
            c11: self.c11 + weight * (table.c11 - asym.c11),
            c22: self.c22 + weight * (table.c22 - asym.c22),
            c23: self.c23 + weight * (table.c23 - asym.c23),
            c33: self.c33 + weight * (table.c33 - asym.c33),
        }
    }
}

/// The creepages at one contact, in the contact frame of the module doc.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Creepage {
    /// ξx, longitudinal creepage, dimensionless: relative x-velocity of the wheel over the
    /// rail at the contact divided by the rolling speed.
    pub longitudinal: f64,
    /// ξy, lateral creepage, dimensionless: relative y-velocity over the rolling speed.
    pub lateral: f64,
    /// φ, spin creepage in rad/m (1/m): relative angular velocity about the contact normal
    /// over the rolling speed.
    pub spin_per_m: f64,
}

/// Tangential creep forces and spin moment on the wheel at one contact (module-doc frame).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct CreepForces {
    /// Fx, longitudinal creep force on the wheel, N.
    pub fx_n: f64,
    /// Fy, lateral creep force on the wheel, N.
    pub fy_n: f64,
    /// Mz, spin moment on the wheel about the contact normal, N m.
    pub mz_n_m: f64,
}

impl CreepForces {
    /// No force and no moment.
    pub const ZERO: Self = Self {
        fx_n: 0.0,
        fy_n: 0.0,
        mz_n_m: 0.0,
    };

    /// The resultant tangential force |F| = √(Fx² + Fy²), N (the moment is not included).
    pub fn tangential_n(&self) -> f64 {
        crate::numerics::norm2(self.fx_n, self.fy_n)
    }

    /// All three components multiplied by `factor` (dimensionless).
    pub(crate) fn scaled(self, factor: f64) -> Self {
        Self {
            fx_n: factor * self.fx_n,
            fy_n: factor * self.fy_n,
            mz_n_m: factor * self.mz_n_m,
        }
    }
}

/// Kalker's linear creep forces (module doc, docs/models.md §3.2).
///
/// `shear_modulus_pa` is the combined shear modulus G in Pa; `a_m` and `b_m` are the
/// semi-axes in the rolling direction and laterally, in m. `c` must be the coefficients for
/// g = a/b. No validation happens here: the inputs come from validated parameters and from
/// the Hertz law, and this is on the step path. NaN in gives NaN out, for the step guard.
///
/// # Example
///
/// ```
/// use railslip_core::contact::kalker::{linear_forces, Creepage, KalkerCoefficients};
/// let (a_m, b_m, g_pa) = (0.006, 0.006, 8.0e10);
/// let c = KalkerCoefficients::new(a_m / b_m, 0.25)?;
/// let creepage = Creepage { longitudinal: 1e-4, lateral: 0.0, spin_per_m: 0.0 };
/// let f = linear_forces(&c, g_pa, a_m, b_m, creepage);
/// assert!((f.fx_n - (-g_pa * a_m * b_m * 4.12 * 1e-4)).abs() < 1e-9);
/// assert_eq!((f.fy_n, f.mz_n_m), (0.0, 0.0));
/// # Ok::<(), railslip_core::ParamError>(())
/// ```
pub fn linear_forces(
    c: &KalkerCoefficients,
    shear_modulus_pa: f64,
    a_m: f64,
    b_m: f64,
    creepage: Creepage,
) -> CreepForces {
    let ab = a_m * b_m;
    let g_ab = shear_modulus_pa * ab;
    // NOTE: (ab)^{3/2} as ab·√ab and (ab)² as ab·ab, so no pow() and no libm difference
    // between targets.
    let g_ab_3_2 = g_ab * sqrt(ab);
    let g_ab_2 = g_ab * ab;
    CreepForces {
        fx_n: -g_ab * c.c11 * creepage.longitudinal,
        fy_n: -g_ab * c.c22 * creepage.lateral - g_ab_3_2 * c.c23 * creepage.spin_per_m,
        mz_n_m: g_ab_3_2 * c.c23 * creepage.lateral - g_ab_2 * c.c33 * creepage.spin_per_m,
    }
}

/// The coefficients at a validated g = a/b > 0 and 0 ≤ ν ≤ 0.5 (ν = 0.5 only from tests).
fn coefficients(g: f64, nu: f64) -> KalkerCoefficients {
    if g < TABULATED_A_OVER_B_MIN {
        let g0 = TABULATED_A_OVER_B_MIN;
        slender_across(g, nu).plus_mismatch(table(&A_LE_B, g0, nu), slender_across(g0, nu), g / g0)
    } else if g <= 1.0 {
        table(&A_LE_B, g, nu)
    } else if g <= TABULATED_A_OVER_B_MAX {
        table(&A_GE_B, 1.0 / g, nu)
    } else {
        let g0 = TABULATED_A_OVER_B_MAX;
        slender_along(g, nu).plus_mismatch(
            table(&A_GE_B, 1.0 / g0, nu),
            slender_along(g0, nu),
            g0 / g,
        )
    }
}

/// Bilinear lookup in one branch at `ratio` ∈ [0.1, 1] (a/b or b/a) and ν ∈ [0, 0.5].
fn table(branch: &[[KalkerCoefficients; ROWS]; 3], ratio: f64, nu: f64) -> KalkerCoefficients {
    // Row i is at ratio (i + 1)/10, so 10·ratio − 1 is the fractional row index. Clamping
    // the lower row to ROWS − 2 makes ratio = 1.0 the end of the last interval (t = 1).
    let x = 10.0 * ratio - 1.0;
    let i = (floor(x).max(0.0) as usize).min(ROWS - 2);
    let t = x - i as f64;
    // ν = 0.25 falls in the upper interval with weight 0, so it returns its node exactly.
    let j = if nu < POISSON_NODES[1] { 0 } else { 1 };
    let s = (nu - POISSON_NODES[j]) / (POISSON_NODES[j + 1] - POISSON_NODES[j]);
    let lo = branch[j][i].lerp(branch[j][i + 1], t);
    let hi = branch[j + 1][i].lerp(branch[j + 1][i + 1], t);
    lo.lerp(hi, s)
}

/// Kalker's asymptotes for a ≪ b (g = a/b → 0).
///
/// SOURCE: eve70a/CONTACT `usetab_table.f90` `linrol` (C11, C22, C23); C33 from the
/// Zhai-type Python code cited in docs/models.md §3.2.
fn slender_across(g: f64, nu: f64) -> KalkerCoefficients {
    // ln(16/g) as 4 ln 2 − ln g: no overflow of 16/g for tiny g.
    let ln_16_over_g = 4.0 * LN_2 - log(g);
    KalkerCoefficients {
        c11: PI * PI / (4.0 * (1.0 - nu)),
        c22: PI * PI / 4.0,
        c23: PI * sqrt(g) / (3.0 * (1.0 - nu)) * (1.0 + nu * (ln_16_over_g - 5.0)),
        c33: PI * PI / (16.0 * (1.0 - nu) * g),
    }
}

/// Kalker's asymptotes for a ≫ b (g = a/b → ∞), written in g rather than h = b/a = 1/g.
///
/// SOURCE: eve70a/CONTACT `usetab_table.f90` `linrol` (C11, C22, C23); C33 is railslip's
/// reading of the Zhai-type code's formula, see the module doc.
fn slender_along(g: f64, nu: f64) -> KalkerCoefficients {
    // Λ = ln(16/h²) = 4 ln 2 + 2 ln g.
    let lambda = 4.0 * LN_2 + 2.0 * log(g);
    let three_minus_ln4 = 3.0 - 2.0 * LN_2;
    let lx = lambda - 2.0 * nu;
    let d = (1.0 - nu) * lambda + 2.0 * nu;
    let e = (1.0 - nu) * lambda - 2.0 + 4.0 * nu;
    KalkerCoefficients {
        c11: 2.0 * PI * g / lx * (1.0 + three_minus_ln4 / lx),
        c22: 2.0 * PI * g / d * (1.0 + (1.0 - nu) * three_minus_ln4 / d),
        // 1/h^{3/2} = g·√g.
        c23: 2.0 * PI * g * sqrt(g) / (3.0 * e),
        c33: PI / 4.0 * (1.0 - nu * (lambda - 2.0) / e),
    }
}

#[cfg(test)]
// 3.14 in the transcribed table is Kalker's C22, not an approximation of π.
#[allow(clippy::approx_constant)]
mod tests {
    use super::*;

    /// Table E.3 transcribed again, independently of `kalker_table.rs`, in CONTACT's
    /// row-major layout: per row, (C11, C22, C23) each at ν = 0, 0.25, 0.5, then C33 at the
    /// same three ν (docs/models.md §3.2). C23 at a/b = 0.8, ν = 0.25 is the corrected 1.25.
    #[rustfmt::skip]
    const A_LE_B_ROWS: [[f64; 12]; 10] = [
        [2.51, 3.31, 4.85, 2.51, 2.52, 2.53, 0.334, 0.473, 0.731, 6.42, 8.28, 11.7],
        [2.59, 3.37, 4.81, 2.59, 2.63, 2.66, 0.483, 0.603, 0.809, 3.46, 4.27, 5.66],
        [2.68, 3.44, 4.80, 2.68, 2.75, 2.81, 0.607, 0.715, 0.889, 2.49, 2.96, 3.72],
        [2.78, 3.53, 4.82, 2.78, 2.88, 2.98, 0.720, 0.823, 0.977, 2.02, 2.32, 2.77],
        [2.88, 3.62, 4.83, 2.88, 3.01, 3.14, 0.827, 0.929, 1.07, 1.74, 1.93, 2.22],
        [2.98, 3.72, 4.91, 2.98, 3.14, 3.31, 0.930, 1.03, 1.18, 1.56, 1.68, 1.86],
        [3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29, 1.43, 1.50, 1.60],
        [3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40, 1.34, 1.37, 1.42],
        [3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51, 1.27, 1.27, 1.27],
        [3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.19, 1.16],
    ];

    /// As [`A_LE_B_ROWS`], rows at b/a = 0.1 … 1.0.
    #[rustfmt::skip]
    const A_GE_B_ROWS: [[f64; 12]; 10] = [
        [10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0, 0.795, 0.526, 0.228],
        [6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89, 0.828, 0.601, 0.341],
        [5.57, 6.34, 7.34, 5.57, 6.40, 7.51, 3.79, 4.32, 5.01, 0.868, 0.674, 0.446],
        [4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.70, 0.912, 0.747, 0.549],
        [4.37, 5.10, 6.11, 4.37, 4.90, 5.56, 2.35, 2.62, 2.96, 0.958, 0.819, 0.650],
        [4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50, 1.01, 0.892, 0.751],
        [3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18, 1.05, 0.965, 0.852],
        [3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94, 1.10, 1.04, 0.954],
        [3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77, 1.16, 1.11, 1.06],
        [3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.19, 1.16],
    ];

    const NUS: [f64; 3] = [0.0, 0.25, 0.5];

    fn as_array(c: KalkerCoefficients) -> [f64; 4] {
        [c.c11, c.c22, c.c23, c.c33]
    }

    fn expected(row: &[f64; 12], k: usize) -> [f64; 4] {
        [row[k], row[3 + k], row[6 + k], row[9 + k]]
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// Every table value at every grid point and tabulated ν, both branches, to 1e-12.
    /// ν = 0.5 is outside the public range `[0, 0.5)`, so it goes through the private
    /// `coefficients`; ν = 0 and 0.25 also go through `KalkerCoefficients::new`.
    #[test]
    fn grid_points_return_table_values() {
        for (i, (le, ge)) in A_LE_B_ROWS.iter().zip(A_GE_B_ROWS.iter()).enumerate() {
            let ratio = (i + 1) as f64 / 10.0;
            for (k, &nu) in NUS.iter().enumerate() {
                for (g, want) in [(ratio, expected(le, k)), (1.0 / ratio, expected(ge, k))] {
                    let got = as_array(coefficients(g, nu));
                    for (c, (x, w)) in got.iter().zip(want).enumerate() {
                        assert!((x - w).abs() < 1e-12, "g={g} nu={nu} C[{c}]: {x} vs {w}");
                    }
                    if nu < 0.5 {
                        let public = as_array(KalkerCoefficients::new(g, nu).unwrap());
                        assert_eq!(public, got);
                    }
                }
            }
        }
    }

    /// docs/models.md §3.2, table at ν = 0.3 \[V\] (a/b rows, then b/a rows; C11, C22, C23,
    /// C33), checked to its printed digits: |computed − printed| ≤ half a unit in the last
    /// printed digit.
    #[test]
    fn nu_0_3_table_of_physics_data() {
        #[rustfmt::skip]
        let rows: [(f64, [&str; 4], [&str; 4]); 10] = [
            (0.1, ["3.618", "2.522", "0.5246", "8.964"], ["11.94", "13.44", "15.28", "0.4664"]),
            (0.2, ["3.658", "2.636", "0.6442", "4.548"], ["7.988", "8.470", "6.882", "0.549"]),
            (0.3, ["3.712", "2.762", "0.7498", "3.112"], ["6.540", "6.622", "4.458", "0.6284"]),
            (0.4, ["3.788", "2.900", "0.8538", "2.410"], ["5.770", "5.646", "3.332", "0.7074"]),
            (0.5, ["3.862", "3.036", "0.9572", "1.988"], ["5.302", "5.032", "2.688", "0.7852"]),
            (0.6, ["3.958", "3.174", "1.060", "1.716"], ["4.984", "4.608", "2.284", "0.8638"]),
            (0.7, ["4.042", "3.320", "1.170", "1.520"], ["4.748", "4.302", "1.996", "0.9424"]),
            (0.8, ["4.138", "3.458", "1.280", "1.380"], ["4.572", "4.070", "1.788", "1.0228"]),
            (0.9, ["4.232", "3.596", "1.390", "1.270"], ["4.436", "3.880", "1.626", "1.100"]),
            (1.0, ["4.336", "3.732", "1.502", "1.184"], ["4.336", "3.732", "1.502", "1.184"]),
        ];
        let printed = |s: &str| -> (f64, f64) {
            let decimals = s.split('.').nth(1).map_or(0, str::len) as i32;
            (s.parse().unwrap(), 0.5 * 10f64.powi(-decimals) + 1e-12)
        };
        let mut checked = 0;
        for (ratio, le, ge) in rows {
            for (g, want) in [(ratio, le), (1.0 / ratio, ge)] {
                let got = as_array(KalkerCoefficients::new(g, 0.3).unwrap());
                for (c, (x, s)) in got.iter().zip(want).enumerate() {
                    let (w, tol) = printed(s);
                    assert!((x - w).abs() <= tol, "g={g} C[{c}]: {x} vs printed {s}");
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 80);
    }

    /// Piecewise linear in each grid variable: a midpoint is the mean of its two neighbours
    /// (to 1e-12), in a/b, in b/a and in ν.
    #[test]
    fn midpoints_are_means_of_neighbours() {
        let mean = |p: KalkerCoefficients, q: KalkerCoefficients| as_array(p.lerp(q, 0.5));
        for i in 1..ROWS {
            let (lo, hi) = (i as f64 / 10.0, (i + 1) as f64 / 10.0);
            let mid = 0.5 * (lo + hi);
            for nu in [0.0, 0.1, 0.25, 0.3, 0.45] {
                let c = |g| coefficients(g, nu);
                let want_a = mean(c(lo), c(hi));
                let want_b = mean(c(1.0 / lo), c(1.0 / hi));
                for (x, w) in as_array(c(mid)).iter().zip(want_a) {
                    assert!((x - w).abs() < 1e-12, "a/b={mid} nu={nu}");
                }
                for (x, w) in as_array(c(1.0 / mid)).iter().zip(want_b) {
                    assert!((x - w).abs() < 1e-12, "b/a={mid} nu={nu}");
                }
            }
        }
        for g in [0.1, 0.37, 1.0, 2.5, 10.0] {
            for (nu_lo, nu_hi) in [(0.0, 0.25), (0.25, 0.5)] {
                let want = mean(coefficients(g, nu_lo), coefficients(g, nu_hi));
                let got = as_array(coefficients(g, 0.5 * (nu_lo + nu_hi)));
                for (x, w) in got.iter().zip(want) {
                    assert!((x - w).abs() < 1e-12, "g={g} nu mid of {nu_lo},{nu_hi}");
                }
            }
        }
    }

    /// Thin ellipse across the rolling direction: at g = 1e-4, C11 → π²/(4(1 − ν)) and
    /// C22 → π²/4 within 1 %.
    #[test]
    fn thin_ellipse_limits() {
        for nu in [0.0, 0.25, 0.3, 0.49] {
            let c = KalkerCoefficients::new(1e-4, nu).unwrap();
            assert!(rel(c.c11, PI * PI / (4.0 * (1.0 - nu))) < 0.01, "{c:?}");
            assert!(rel(c.c22, PI * PI / 4.0) < 0.01, "{c:?}");
        }
    }

    /// Far outside the table the blend has decayed: within 1e-3 (g = 1e-4) and 1e-2 (g = 1e3)
    /// relative of the bare asymptote, since the mismatch weight is g/0.1 resp. 10/g and the
    /// mismatch is at most 6.6 % of the coefficient.
    #[test]
    fn blend_decays_to_the_asymptote() {
        for nu in [0.0, 0.25, 0.45] {
            let (c, a) = (coefficients(1e-4, nu), slender_across(1e-4, nu));
            for (x, w) in as_array(c).iter().zip(as_array(a)) {
                assert!(rel(*x, w) < 1e-3, "small g, nu={nu}: {x} vs {w}");
            }
            let (c, a) = (coefficients(1e3, nu), slender_along(1e3, nu));
            for (x, w) in as_array(c).iter().zip(as_array(a)) {
                assert!(rel(*x, w) < 1e-2, "large g, nu={nu}: {x} vs {w}");
            }
        }
    }

    /// The asymptotes agree with the table at both hand-over points within 7 % (the module
    /// doc quotes the worst case, 6.6 %), which is what justifies the blend. This includes
    /// railslip's reading of C33 for a ≫ b; the printed Zhai-code form would fail here.
    #[test]
    fn asymptotes_match_table_at_hand_over() {
        for nu in NUS {
            let pairs = [
                (table(&A_LE_B, 0.1, nu), slender_across(0.1, nu)),
                (table(&A_GE_B, 0.1, nu), slender_along(10.0, nu)),
            ];
            for (t, a) in pairs {
                for (x, w) in as_array(a).iter().zip(as_array(t)) {
                    assert!(rel(*x, w) < 0.07, "nu={nu}: asymptote {x} vs table {w}");
                }
            }
        }
    }

    /// Continuity at the hand-over points: values just inside and just outside g = 0.1 and
    /// g = 10 (relative offset 1e-12) agree with the value at the point within 1e-9.
    #[test]
    fn continuous_at_hand_over_points() {
        for nu in [0.0, 0.25, 0.3, 0.49] {
            for g0 in [TABULATED_A_OVER_B_MIN, TABULATED_A_OVER_B_MAX] {
                let at = as_array(coefficients(g0, nu));
                for g in [g0 * (1.0 - 1e-12), g0 * (1.0 + 1e-12)] {
                    for (x, w) in as_array(coefficients(g, nu)).iter().zip(at) {
                        assert!(rel(*x, w) < 1e-9, "g={g} nu={nu}: {x} vs {w}");
                    }
                }
            }
        }
    }

    /// The circle is the last row of both branches: g = 1 from the a/b side and from the b/a
    /// side give the same bits, and the values either side of 1 agree within 1e-12.
    #[test]
    fn branches_meet_at_circle() {
        for nu in [0.0, 0.1, 0.25, 0.3, 0.5] {
            let a_side = table(&A_LE_B, 1.0, nu);
            let b_side = table(&A_GE_B, 1.0, nu);
            assert_eq!(a_side, b_side);
            assert_eq!(coefficients(1.0, nu), a_side);
            let below = as_array(coefficients(1.0 - 1e-13, nu));
            let above = as_array(coefficients(1.0 + 1e-13, nu));
            for (x, w) in below.iter().zip(above) {
                assert!((x - w).abs() < 1e-12);
            }
        }
    }

    /// ν = 0 decouples the longitudinal and lateral problems, so C11 = C22 there: a check
    /// of the transcription in `kalker_table.rs`.
    #[test]
    fn nu_zero_has_c11_equal_c22() {
        for c in A_LE_B[0].iter().chain(A_GE_B[0].iter()) {
            assert_eq!(c.c11, c.c22);
        }
        for g in [1e-3, 0.05, 0.33, 3.0, 50.0] {
            let c = coefficients(g, 0.0);
            assert!(rel(c.c11, c.c22) < 1e-12, "g={g}: {c:?}");
        }
    }

    /// Table sanity: every column is monotone in g (increasing, except C33 which decreases),
    /// with the one documented exception of C11 at ν = 0.5 for a/b ≤ 0.3. Also pins the
    /// C23 correction.
    #[test]
    fn table_columns_are_monotone() {
        for nu in 0..3 {
            // Increasing g: a/b = 0.1 … 1.0, then b/a = 0.9 … 0.1.
            let sweep: Vec<KalkerCoefficients> = A_LE_B[nu]
                .iter()
                .chain(A_GE_B[nu].iter().rev().skip(1))
                .copied()
                .collect();
            assert_eq!(sweep.len(), 2 * ROWS - 1);
            for k in 1..sweep.len() {
                let (p, q) = (as_array(sweep[k - 1]), as_array(sweep[k]));
                for c in 0..3 {
                    let dip = nu == 2 && c == 0 && k <= 2;
                    assert!(q[c] > p[c] || dip, "nu node {nu} C[{c}] step {k}");
                }
                assert!(q[3] < p[3], "nu node {nu} C33 step {k}");
            }
        }
        assert_eq!(A_LE_B[1][7].c23, 1.25);
        // The dip is real: the slender limit π²/(4(1 − ν)) = 4.93 at ν = 0.5 is above it.
        assert!(slender_across(1e-9, 0.5).c11 > A_LE_B[2][0].c11);
    }

    /// Every coefficient is finite and positive over 1e-6 ≤ g ≤ 1e6 and 0 ≤ ν < 0.5, so
    /// the blend never flips a sign; C11 and C22 grow with g beyond the table.
    #[test]
    fn coefficients_positive_everywhere() {
        for e in -60..=60 {
            let g = libm::pow(10.0, e as f64 / 10.0);
            for nu in [0.0, 0.1, 0.25, 0.3, 0.4, 0.499] {
                let c = KalkerCoefficients::new(g, nu).unwrap();
                for x in as_array(c) {
                    assert!(x.is_finite() && x > 0.0, "g={g} nu={nu}: {c:?}");
                }
                if g > 10.0 {
                    let c2 = KalkerCoefficients::new(g * 1.2, nu).unwrap();
                    assert!(c2.c11 > c.c11 && c2.c22 > c.c22 && c2.c23 > c.c23);
                }
            }
        }
    }

    #[test]
    fn rejects_bad_input_naming_the_quantity() {
        for g in [0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let e = KalkerCoefficients::new(g, 0.3).unwrap_err();
            assert_eq!(e.name, "kalker.a_over_b");
            assert!(e.to_string().contains("a_over_b"));
        }
        for nu in [-0.01, 0.5, 0.6, f64::NAN, f64::INFINITY] {
            let e = KalkerCoefficients::new(1.0, nu).unwrap_err();
            assert_eq!(e.name, "kalker.poisson");
            assert!(e.to_string().contains("poisson"));
        }
        assert!(KalkerCoefficients::new(1.0, 0.0).is_ok());
        assert!(KalkerCoefficients::new(1e-300, 0.499).is_ok());
    }

    /// The linear law in closed form, term by term, with its scalings in ab (1e-12 rel).
    #[test]
    fn linear_forces_closed_form() {
        let c = KalkerCoefficients::new(7.257 / 5.155, 0.28).unwrap();
        let (g_pa, a_m, b_m) = (82e9, 7.257e-3, 5.155e-3);
        let ab = a_m * b_m;
        let unit = |x, y, p| Creepage {
            longitudinal: x,
            lateral: y,
            spin_per_m: p,
        };
        let f = linear_forces(&c, g_pa, a_m, b_m, unit(1.0, 0.0, 0.0));
        assert!(rel(f.fx_n, -g_pa * ab * c.c11) < 1e-12);
        assert_eq!((f.fy_n, f.mz_n_m), (0.0, 0.0));
        let f = linear_forces(&c, g_pa, a_m, b_m, unit(0.0, 1.0, 0.0));
        assert!(rel(f.fy_n, -g_pa * ab * c.c22) < 1e-12);
        assert!(rel(f.mz_n_m, g_pa * libm::pow(ab, 1.5) * c.c23) < 1e-12);
        assert_eq!(f.fx_n, 0.0);
        let f = linear_forces(&c, g_pa, a_m, b_m, unit(0.0, 0.0, 1.0));
        assert!(rel(f.fy_n, -g_pa * libm::pow(ab, 1.5) * c.c23) < 1e-12);
        assert!(rel(f.mz_n_m, -g_pa * ab * ab * c.c33) < 1e-12);
        // Superposition: the law is linear in the creepages.
        let (x, y, p) = (2e-3, -3e-3, 0.1);
        let sum = linear_forces(&c, g_pa, a_m, b_m, unit(x, y, p));
        let parts = [unit(x, 0.0, 0.0), unit(0.0, y, 0.0), unit(0.0, 0.0, p)]
            .map(|k| linear_forces(&c, g_pa, a_m, b_m, k));
        let fy: f64 = parts.iter().map(|f| f.fy_n).sum();
        let mz: f64 = parts.iter().map(|f| f.mz_n_m).sum();
        assert!(rel(sum.fx_n, parts[0].fx_n) < 1e-12);
        assert!(rel(sum.fy_n, fy) < 1e-12 && rel(sum.mz_n_m, mz) < 1e-12);
    }

    /// Forces oppose the creepage (on the wheel): positive ξx gives Fx < 0, positive ξy gives
    /// Fy < 0; scaling the ellipse by k scales Fx by k² (ab) at fixed g.
    #[test]
    fn forces_oppose_creepage_and_scale_with_area() {
        let c = KalkerCoefficients::new(1.3, 0.3).unwrap();
        let cr = Creepage {
            longitudinal: 1e-3,
            lateral: 1e-3,
            spin_per_m: 0.0,
        };
        let f = linear_forces(&c, 8e10, 0.0065, 0.005, cr);
        assert!(f.fx_n < 0.0 && f.fy_n < 0.0);
        let f2 = linear_forces(&c, 8e10, 0.013, 0.01, cr);
        assert!(rel(f2.fx_n, 4.0 * f.fx_n) < 1e-12);
        assert!(rel(f.tangential_n(), libm::hypot(f.fx_n, f.fy_n)) < 1e-15);
    }

    #[test]
    fn nan_propagates() {
        let c = KalkerCoefficients::new(1.0, 0.3).unwrap();
        let cr = Creepage {
            longitudinal: f64::NAN,
            lateral: 0.0,
            spin_per_m: 0.0,
        };
        assert!(linear_forces(&c, 8e10, 0.006, 0.006, cr).fx_n.is_nan());
    }
}

//! Kalker's tabulated linear creep coefficients, as data only.
//!
//! Kalker (1990), *Three-Dimensional Elastic Bodies in Rolling Contact*, Appendix E,
//! Table E.3: C11, C22, C23 and C33 of the linear theory of rolling for an elliptic contact
//! with semi-axes a (rolling direction) and b (lateral), at Poisson's ratio ν = 0, 0.25 and
//! 0.5. All values are dimensionless. The interpolation and the slender-ellipse asymptotes
//! that use these numbers live in [`super::kalker`].
//!
//! # Provenance of every number
//!
//! - C11, C22, C23 at ν = 0, 0.25, 0.5, both branches: eve70a/CONTACT `src/usetab_table.f90`,
//!   subroutine `linrol`, array `cij` (checked identical at commits `a6799cea` and `424e4e60`;
//!   the ν = 0.25 columns also match docs/models.md §3.2, and all three ν match the C++ port
//!   wenquantongxin/OpenRailVehicleDynamics `kalker_coefficient_table.cc`).
//! - C33 at ν = 0.25: docs/models.md §3.2, table at ν = 0.25 (checked there through its
//!   ν = 0.3 table, which it reproduces in all 20 rows).
//! - C33 at ν = 0 and ν = 0.5: docs/models.md §3.2, the lists under that table (marked
//!   \[L\]: literature values not checked at their source).
//!
//! # Corrections and checks
//!
//! - **C23, a/b = 0.8, ν = 0.25 is 1.25, not 1.15.** `linrol` has 1.15. That breaks the
//!   column's otherwise even steps of ≈ 0.11 (1.03, 1.14, *1.15*, 1.36, 1.47), and the
//!   ν = 0.3 table of docs/models.md §3.2 (1.280 = 0.8·C(0.25) + 0.2·C(0.5) with C(0.5) = 1.40)
//!   implies 1.25. The C++ port above also has 1.25.
//! - The ν = 0 and ν = 0.5 columns were checked for monotonicity in the ratio (a test does
//!   it again). All are monotone except C11 at ν = 0.5 for a/b ≤ 0.3 (4.85, 4.81, 4.80, then
//!   rising). That dip is **not** a typo: the a/b → 0 limit is π²/(4(1 − ν)) = 4.93 at
//!   ν = 0.5, above all three values, so the column must fall and then rise. It is kept.
//! - At ν = 0 the longitudinal and lateral problems decouple, so C11 = C22 in every row of
//!   both branches; the ν = 0 columns satisfy this (a transcription check, also tested).
//! - The row at ratio 1.0 is the circle and is the same in both branches.

// 3.14 is Kalker's C22 (a/b = 0.5 at ν = 0.5, a/b = 0.6 at ν = 0.25), not an approximation
// of π; the lint would flag published data.
#![allow(clippy::approx_constant)]

use super::kalker::KalkerCoefficients;

/// The tabulated Poisson's ratios, dimensionless: the three columns of Table E.3.
pub(super) const POISSON_NODES: [f64; 3] = [0.0, 0.25, 0.5];

/// Rows per branch. Row `i` is at ratio `(i + 1) / 10`, i.e. 0.1, 0.2, …, 1.0.
pub(super) const ROWS: usize = 10;

/// One table row, in Table E.3's column order.
const fn row(c11: f64, c22: f64, c23: f64, c33: f64) -> KalkerCoefficients {
    KalkerCoefficients { c11, c22, c23, c33 }
}

/// Branch a ≤ b, indexed `[ν node][row]`; row `i` is at a/b = (i + 1)/10.
pub(super) const A_LE_B: [[KalkerCoefficients; ROWS]; 3] = [
    // ν = 0
    [
        row(2.51, 2.51, 0.334, 6.42), // a/b = 0.1
        row(2.59, 2.59, 0.483, 3.46),
        row(2.68, 2.68, 0.607, 2.49),
        row(2.78, 2.78, 0.720, 2.02),
        row(2.88, 2.88, 0.827, 1.74), // a/b = 0.5
        row(2.98, 2.98, 0.930, 1.56),
        row(3.09, 3.09, 1.03, 1.43),
        row(3.19, 3.19, 1.13, 1.34),
        row(3.29, 3.29, 1.23, 1.27),
        row(3.40, 3.40, 1.33, 1.21), // a/b = 1.0
    ],
    // ν = 0.25
    [
        row(3.31, 2.52, 0.473, 8.28), // a/b = 0.1
        row(3.37, 2.63, 0.603, 4.27),
        row(3.44, 2.75, 0.715, 2.96),
        row(3.53, 2.88, 0.823, 2.32),
        row(3.62, 3.01, 0.929, 1.93), // a/b = 0.5
        row(3.72, 3.14, 1.03, 1.68),
        row(3.81, 3.28, 1.14, 1.50),
        // NOTE: C23 corrected from linrol's 1.15; see the module doc.
        row(3.91, 3.41, 1.25, 1.37),
        row(4.01, 3.54, 1.36, 1.27),
        row(4.12, 3.67, 1.47, 1.19), // a/b = 1.0
    ],
    // ν = 0.5
    [
        row(4.85, 2.53, 0.731, 11.7), // a/b = 0.1
        row(4.81, 2.66, 0.809, 5.66),
        row(4.80, 2.81, 0.889, 3.72),
        row(4.82, 2.98, 0.977, 2.77),
        row(4.83, 3.14, 1.07, 2.22), // a/b = 0.5
        row(4.91, 3.31, 1.18, 1.86),
        row(4.97, 3.48, 1.29, 1.60),
        row(5.05, 3.65, 1.40, 1.42),
        row(5.12, 3.82, 1.51, 1.27),
        row(5.20, 3.98, 1.63, 1.16), // a/b = 1.0
    ],
];

/// Branch a ≥ b, indexed `[ν node][row]`; row `i` is at b/a = (i + 1)/10.
pub(super) const A_GE_B: [[KalkerCoefficients; ROWS]; 3] = [
    // ν = 0
    [
        row(10.7, 10.7, 12.2, 0.795), // b/a = 0.1
        row(6.96, 6.96, 5.72, 0.828),
        row(5.57, 5.57, 3.79, 0.868),
        row(4.84, 4.84, 2.88, 0.912),
        row(4.37, 4.37, 2.35, 0.958), // b/a = 0.5
        row(4.06, 4.06, 2.01, 1.01),
        row(3.82, 3.82, 1.76, 1.05),
        row(3.65, 3.65, 1.58, 1.10),
        row(3.51, 3.51, 1.44, 1.16),
        row(3.40, 3.40, 1.33, 1.21), // b/a = 1.0
    ],
    // ν = 0.25
    [
        row(11.7, 12.8, 14.6, 0.526), // b/a = 0.1
        row(7.78, 8.14, 6.63, 0.601),
        row(6.34, 6.40, 4.32, 0.674),
        row(5.57, 5.48, 3.24, 0.747),
        row(5.10, 4.90, 2.62, 0.819), // b/a = 0.5
        row(4.78, 4.50, 2.23, 0.892),
        row(4.54, 4.21, 1.95, 0.965),
        row(4.36, 3.99, 1.75, 1.04),
        row(4.22, 3.81, 1.59, 1.11),
        row(4.12, 3.67, 1.47, 1.19), // b/a = 1.0
    ],
    // ν = 0.5
    [
        row(12.9, 16.0, 18.0, 0.228), // b/a = 0.1
        row(8.82, 9.79, 7.89, 0.341),
        row(7.34, 7.51, 5.01, 0.446),
        row(6.57, 6.31, 3.70, 0.549),
        row(6.11, 5.56, 2.96, 0.650), // b/a = 0.5
        row(5.80, 5.04, 2.50, 0.751),
        row(5.58, 4.67, 2.18, 0.852),
        row(5.42, 4.39, 1.94, 0.954),
        row(5.30, 4.16, 1.77, 1.06),
        row(5.20, 3.98, 1.63, 1.16), // b/a = 1.0
    ],
];

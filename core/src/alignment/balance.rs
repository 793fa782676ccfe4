//! Curve balance: equilibrium cant, cant deficiency and unbalanced lateral acceleration.
//!
//! # Law
//!
//! A vehicle at speed V on a curve of radius R (curvature κ = 1/R) with the track plane
//! inclined by `φ = asin(h/b_c)` feels, in that plane and toward the outer rail, the
//! unbalanced (uncompensated) lateral acceleration
//!
//! ```text
//! a_u = V² κ cos φ − g sin φ                       (docs/models.md §7, canted-plane form)
//! ```
//!
//! It vanishes at the equilibrium inclination `tan φ_eq = V² κ / g`, i.e. at the equilibrium
//! cant `h_eq = b_c sin φ_eq` and, for the given cant, at the equilibrium speed
//! `V_eq = √(g tan φ / κ)`. The cant deficiency is `h_eq − h` (positive when running faster
//! than the equilibrium speed).
//!
//! These are the exact canted-plane forms, consistent with each other (`a_u(V_eq) = 0`,
//! `h_eq(V_eq) = h`). The usual small-angle forms `h_eq = b_c V²κ/g`, `a_u = V²κ − g h/b_c`
//! differ by `O(φ²)`: on the paper's curve by 0.3 mm of cant and 0.0015 m/s², which is what
//! separates the two in the docs/models.md §7 table (computed with the small-angle forms).
//!
//! # Units and signs
//!
//! SI: m, m/s, m/s². Only |κ| and V² enter, so the curve's hand and the direction of travel do
//! not matter; a positive cant raises the outer rail.

use super::cant::cant_angle_rad;

/// Gravitational acceleration used for curve balance and for the gravity terms of the curve,
/// m/s².
///
/// 9.81 is the value the docs/models.md §7 balance table was computed with: with the
/// small-angle forms it reproduces every entry of the table to its last digit, while standard
/// gravity 9.80665 gives 43.1 km/h for the equilibrium speed at b_c = 1.065 m (table: 43.2)
/// and 9.80 gives 0.206 m/s² for the unbalanced acceleration (table: 0.205); a test pins this.
/// Local gravity in Central Queensland (≈ 23.4° S, international gravity formula) is ≈ 9.788
/// m/s²: 0.2 % less, well inside every other uncertainty of the model.
pub const GRAVITY_MPS2: f64 = 9.81;

/// The balance of a curve at one speed. See the module docs for the formulas.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct CurveBalance {
    /// Cant at which the given speed would be balanced, `b_c sin(atan(V²κ/g))`, m.
    pub equilibrium_cant_m: f64,
    /// Equilibrium cant minus the actual cant, m; positive = running above the balance speed
    /// (cant deficiency), negative = cant excess.
    pub cant_deficiency_m: f64,
    /// `V²κ cos φ − g sin φ` in the canted track plane, m/s², positive toward the outer rail.
    pub unbalanced_lateral_accel_mps2: f64,
    /// Speed at which the actual cant is balanced, `√(g tan φ / κ)`, m/s. `+∞` on tangent
    /// track (κ = 0), NaN for a negative (adverse) cant.
    pub equilibrium_speed_mps: f64,
}

impl CurveBalance {
    /// The balance at speed `speed_mps` (m/s, sign ignored) on a curve of curvature
    /// `curvature_per_m` (1/m, sign ignored) with the cant `cant_m` (m) over the base
    /// `cant_base_m` (m), with g = [`GRAVITY_MPS2`].
    ///
    /// # Example
    ///
    /// ```
    /// use railslip_core::alignment::CurveBalance;
    /// // The paper's curve at 50 km/h, cant measured over 1.135 m.
    /// let b = CurveBalance::new(50.0 / 3.6, 1.0 / 240.0, 0.065, 1.135);
    /// assert!((b.equilibrium_cant_m - 0.0927).abs() < 5e-4);
    /// assert!(b.unbalanced_lateral_accel_mps2 > 0.0);
    /// ```
    pub fn new(speed_mps: f64, curvature_per_m: f64, cant_m: f64, cant_base_m: f64) -> Self {
        let kappa = libm::fabs(curvature_per_m);
        let centripetal = speed_mps * speed_mps * kappa;
        let phi = cant_angle_rad(cant_m, cant_base_m);
        let (sin_phi, cos_phi) = (libm::sin(phi), libm::cos(phi));
        // tan φ_eq = V²κ/g  ⇒  sin φ_eq = x/√(1 + x²).
        let x = centripetal / GRAVITY_MPS2;
        let equilibrium_cant_m = cant_base_m * x / libm::sqrt(1.0 + x * x);
        let equilibrium_speed_mps = if kappa == 0.0 {
            f64::INFINITY
        } else {
            libm::sqrt(GRAVITY_MPS2 * sin_phi / (cos_phi * kappa))
        };
        Self {
            equilibrium_cant_m,
            cant_deficiency_m: equilibrium_cant_m - cant_m,
            unbalanced_lateral_accel_mps2: centripetal * cos_phi - GRAVITY_MPS2 * sin_phi,
            equilibrium_speed_mps,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const V_MPS: f64 = 50.0 / 3.6;
    const KAPPA: f64 = 1.0 / 240.0;
    const CANT_M: f64 = 0.065;

    /// docs/models.md §7 at 50 km/h: (b_c, h_eq mm, deficiency mm, a_u m/s², V_eq km/h).
    const TABLE: [(f64, f64, f64, f64, f64); 2] = [
        (1.065, 87.0, 22.0, 0.205, 43.2),
        (1.135, 93.0, 28.0, 0.242, 41.8),
    ];

    #[test]
    fn paper_curve_matches_the_physics_data_table() {
        for (base, h_eq, deficiency, accel, v_eq) in TABLE {
            let b = CurveBalance::new(V_MPS, KAPPA, CANT_M, base);
            // Cants to the table's rounding (±0.5 mm): the exact form is 0.3 mm below the
            // table's small-angle one, still inside. Speed ±0.05 km/h, likewise.
            assert!((b.equilibrium_cant_m * 1e3 - h_eq).abs() <= 0.5, "{b:?}");
            assert!(
                (b.cant_deficiency_m * 1e3 - deficiency).abs() <= 0.5,
                "{b:?}"
            );
            assert!(
                (b.equilibrium_speed_mps * 3.6 - v_eq).abs() <= 0.05,
                "{b:?}"
            );
            // The acceleration: rounding ±0.0005 plus the table's cos φ = 1, which adds
            // V²κ(1 − cos φ) ≤ 0.0015 m/s²: bound 0.002.
            assert!(
                (b.unbalanced_lateral_accel_mps2 - accel).abs() <= 0.002,
                "{b:?}"
            );
            // With that term put back, the exact value must round to the table entry: this
            // fails if the code dropped cos φ or used another g.
            let phi = libm::asin(CANT_M / base);
            let small_angle =
                b.unbalanced_lateral_accel_mps2 + V_MPS * V_MPS * KAPPA * (1.0 - libm::cos(phi));
            assert!((small_angle - accel).abs() <= 0.0005, "{small_angle}");
        }
    }

    #[test]
    fn table_was_computed_with_g_9_81_and_small_angles() {
        // Provenance of GRAVITY_MPS2: the small-angle forms with g = 9.81 reproduce every entry
        // to its last digit (the rounding half-interval), and standard gravity does not.
        let entries = |g: f64, base: f64| {
            let h_eq = base * V_MPS * V_MPS * KAPPA / g;
            let a_u = V_MPS * V_MPS * KAPPA - g * CANT_M / base;
            let v_eq = libm::sqrt(g * (CANT_M / base) / KAPPA) * 3.6;
            (h_eq * 1e3, (h_eq - CANT_M) * 1e3, a_u, v_eq)
        };
        for (base, h_eq, deficiency, accel, v_eq) in TABLE {
            let (h, d, a, v) = entries(GRAVITY_MPS2, base);
            assert!((h - h_eq).abs() <= 0.5 && (d - deficiency).abs() <= 0.5);
            assert!((a - accel).abs() <= 0.0005 && (v - v_eq).abs() <= 0.05);
        }
        let (_, _, _, v) = entries(9.806_65, 1.065);
        assert!((v - 43.2).abs() > 0.05, "standard gravity rounds to {v:.2}");
    }

    #[test]
    fn equilibrium_speed_balances_exactly() {
        // At V_eq the unbalanced acceleration vanishes and h_eq = h: tolerances are rounding
        // of terms of size 0.6 m/s² and 65 mm.
        let b = CurveBalance::new(V_MPS, KAPPA, CANT_M, 1.135);
        let at_eq = CurveBalance::new(b.equilibrium_speed_mps, KAPPA, CANT_M, 1.135);
        assert!(at_eq.unbalanced_lateral_accel_mps2.abs() < 1e-15);
        assert!(at_eq.cant_deficiency_m.abs() < 1e-16);
        // Sign and speed conventions: reversed travel and a right-hand curve change nothing.
        assert_eq!(CurveBalance::new(-V_MPS, -KAPPA, CANT_M, 1.135), b);
    }

    #[test]
    fn tangent_track_limits() {
        let b = CurveBalance::new(V_MPS, 0.0, 0.0, 1.135);
        assert_eq!(b.equilibrium_cant_m, 0.0);
        assert_eq!(b.unbalanced_lateral_accel_mps2, 0.0);
        assert_eq!(b.equilibrium_speed_mps, f64::INFINITY);
        // A standing wagon on the canted arc slides inward at g sin φ.
        let b = CurveBalance::new(0.0, KAPPA, CANT_M, 1.135);
        let expected = -GRAVITY_MPS2 * CANT_M / 1.135;
        assert!((b.unbalanced_lateral_accel_mps2 - expected).abs() < 1e-15);
    }
}

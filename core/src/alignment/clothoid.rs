//! Plan coordinates of a clothoid (Euler spiral) by its Fresnel series.
//!
//! A clothoid whose curvature grows linearly from 0, `κ(s) = s/(R L)`, has the heading
//! `ψ(s) = s²/(2RL)`, and its local coordinates from the tangent point (x along the tangent,
//! y toward the curve's inside) are the Fresnel integrals
//!
//! ```text
//! x(s) = ∫₀ˢ cos(t²/(2RL)) dt = s Σₖ (−1)ᵏ ψ²ᵏ   / ((2k)!   (4k + 1))
//! y(s) = ∫₀ˢ sin(t²/(2RL)) dt = s Σₖ (−1)ᵏ ψ²ᵏ⁺¹ / ((2k+1)! (4k + 3))
//! ```
//!
//! (termwise integration of the cosine and sine series; A&S 1964 §7.3, with
//! `x = √(πRL) C(s/√(πRL))`). The leading terms are `x ≈ s − s⁵/(40R²L²)`,
//! `y ≈ s³/(6RL) − s⁷/(336R³L³)` (docs/models.md §7).
//!
//! [`FRESNEL_TERMS`] terms are summed, always all of them: for `ψ ≤ π/2` (the largest
//! transition deflection [`super::Alignment`] accepts) the first omitted term is below 2e-21
//! relative, and the terms never exceed 1.3 in size, so the sum is accurate to rounding.
//! Railway transitions have `ψ ≲ 0.2`, where the last 7 terms underflow the sum's precision.

/// Number of Fresnel-series terms summed (k = 0 … 11). See the module docs for the bound.
pub(super) const FRESNEL_TERMS: usize = 12;

/// Local (x, y) in m of the point at arc length `s_m` (m) from a clothoid's tangent point,
/// for the clothoid constant `rl_m2 = R·L` (m²) > 0. `y` is toward the curve's inside.
pub(super) fn local_xy(s_m: f64, rl_m2: f64) -> (f64, f64) {
    let psi = s_m * s_m / (2.0 * rl_m2);
    let minus_psi2 = -psi * psi;
    // Running terms (−1)ᵏψ²ᵏ/(2k)! and (−1)ᵏψ²ᵏ⁺¹/(2k+1)!, each from the previous one, so no
    // factorial or power is ever formed.
    let (mut tx, mut ty) = (1.0, psi);
    let (mut sum_x, mut sum_y) = (1.0, psi / 3.0);
    for k in 1..FRESNEL_TERMS {
        let two_k = 2.0 * k as f64;
        tx *= minus_psi2 / ((two_k - 1.0) * two_k);
        ty *= minus_psi2 / (two_k * (two_k + 1.0));
        sum_x += tx / (2.0 * two_k + 1.0);
        sum_y += ty / (2.0 * two_k + 3.0);
    }
    (s_m * sum_x, s_m * sum_y)
}

#[cfg(test)]
#[allow(
    clippy::excessive_precision,
    reason = "reference values are quoted to the digits they were computed or published with"
)]
mod tests {
    use super::*;

    #[test]
    fn matches_fresnel_integrals_at_a_quarter_turn() {
        // R = 1, L = π: ψ(L) = π/2, √(πRL) = π, so (x, y) = π (C(1), S(1)) with
        // C(1) = 0.779893400376822829, S(1) = 0.438259147390354766 (A&S Table 7.7; mpmath).
        // This is the largest angle accepted and the hardest case for the series: tolerance 4 ulp.
        let (x, y) = local_xy(core::f64::consts::PI, core::f64::consts::PI);
        let pi = core::f64::consts::PI;
        assert!((x - pi * 0.779_893_400_376_822_829).abs() < 4.0 * f64::EPSILON * x);
        assert!((y - pi * 0.438_259_147_390_354_766).abs() < 4.0 * f64::EPSILON * y);
    }

    #[test]
    fn end_of_the_paper_transition() {
        // R = 240 m, L = 50 m, s = L: ψ = 0.1041667 rad. Reference: mpmath fresnelc/fresnels at
        // 30 digits, x = 49.94577377502146565 m, y = 1.7347660033533364855 m; tolerance 1e-13 m
        // (a few ulp of 50 m).
        let (x, y) = local_xy(50.0, 240.0 * 50.0);
        assert!((x - 49.945_773_775_021_465_65).abs() < 1e-13);
        assert!((y - 1.734_766_003_353_336_485_5).abs() < 1e-13);
        // docs/models.md §7 gives y = 1.736 m: that is the cubic term s³/(6RL) = 1.73611 m. The
        // next term, −s⁷/(336R³L³) = −1.3457 mm, brings it to within the third term
        // (s ψ⁵/1320 = 4.6e-7 m) of the exact value.
        let cubic = 50.0_f64.powi(3) / (6.0 * 240.0 * 50.0);
        assert!((cubic - 1.736).abs() < 0.0005);
        let two_terms = cubic - 50.0_f64.powi(7) / (336.0 * 240.0_f64.powi(3) * 50.0_f64.powi(3));
        assert!((y - two_terms).abs() < 5e-7 && (y - two_terms).abs() > 4e-7);
    }

    #[test]
    fn small_angles_follow_the_two_term_series() {
        // At s = 5 m on R·L = 12 000 m², ψ = 1.04e-3 rad: x = s(1 − ψ²/10), y = (sψ/3)(1 − 3ψ²/42)
        // up to O(ψ⁴) ≈ 1e-12 relative terms divided by ≥ 216: tolerance 1e-14 relative.
        let (s, rl) = (5.0, 12_000.0);
        let psi = s * s / (2.0 * rl);
        let (x, y) = local_xy(s, rl);
        assert!((x / (s * (1.0 - psi * psi / 10.0)) - 1.0).abs() < 1e-14);
        assert!((y / (s * psi / 3.0 * (1.0 - 3.0 * psi * psi / 42.0)) - 1.0).abs() < 1e-14);
        assert_eq!(local_xy(0.0, rl), (0.0, 0.0));
    }
}

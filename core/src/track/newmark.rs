//! The track's time integrator: modified Newmark-β (average acceleration), with the beam
//! implicit and the supports and contacts explicit, and its exact stability condition.
//!
//! # Scheme
//!
//! Average acceleration, β = ¼, γ = ½ (docs/models.md §6). With M the modal mass
//! (diagonal), K_b the beam stiffness (2 × 2 blocks per mode), C_b = α·K_b the rail's own
//! damping, K_s, C_s the support stiffness and damping (Φᵀ·k·Φ, dense but never formed) and
//! F the contact forces:
//!
//! ```text
//! 1. predict   ũ = uₙ + h vₙ + h²/4 aₙ,   ṽ = vₙ + h/2 aₙ
//! 2. forces    r = F(ũ, ṽ) − K_s ũ − C_s ṽ − K_b (ũ + α ṽ)     (supports, contacts at ũ, ṽ)
//! 3. solve     (M + (h α/2 + h²/4) K_b) aₙ₊₁ = r               (per mode, 2 × 2, inverse precomputed)
//! 4. correct   uₙ₊₁ = ũ + h²/4 aₙ₊₁,   vₙ₊₁ = ṽ + h/2 aₙ₊₁
//! ```
//!
//! This is the "modified Newmark-β" as railslip reads it (docs/models.md §6 could not read
//! Sun & Dhanasekar's formulation; **this is an assumption**): the beam, whose matrices are
//! block-diagonal, is treated implicitly; everything that couples modes — the supports and
//! the wheel–rail forces — is moved to the right-hand side and evaluated at the predicted
//! state. So a step never solves a dense system and costs O(n_m) per field, O(n_m) for the
//! supports (ΦᵀΦ in closed form, [`super::aliasing`]) and O(n_contacts·n_m) for the
//! contacts.
//!
//! # Stability (exact, checked at construction)
//!
//! Since ũₙ₊₁ = uₙ₊₁ − h²/4 aₙ₊₁ and ṽₙ₊₁ = vₙ₊₁ − h/2 aₙ₊₁, steps 2–3 say
//!
//! ```text
//! M* aₙ₊₁ = F − K uₙ₊₁ − C vₙ₊₁,   M* = M − h²/4 K_s − h/2 C_s,   K = K_b + K_s,  C = C_b + C_s
//! ```
//!
//! i.e. the scheme **is** the trapezoidal rule on M* ü + C u̇ + K u = F. For it,
//! E* = ½ vᵀM*v + ½ uᵀKu obeys E*ₙ₊₁ − E*ₙ = −(h/4)(vₙ + vₙ₊₁)ᵀC(vₙ + vₙ₊₁) ≤ 0 with no
//! load: exact conservation without damping, monotone decay with it. E* is a norm, and the
//! scheme stable, **iff M* is positive definite**. The rail's own damping C_b is implicit and
//! does not enter M*.
//!
//! The supports' matrices share one structure: with sleepers at xⱼ = j·s, j = 1 … N − 1, in a
//! window of N bays, ΦᵀΦ (Φⱼₙ = sin(nπj/N)) has the eigenvalues (N/2)·c_k, where c_k counts
//! the modes n ≤ n_m that alias onto the same sleeper pattern (n ≡ ±k mod 2N). The
//! mass-normalised support matrices therefore have the eigenvalues
//! (c_k/s)·λ(m⁻¹ᐟ² K_loc m⁻¹ᐟ²), with m the mass per metre of the fields the sleeper acts
//! on. M* > 0 holds iff
//!
//! ```text
//! ρ_e = (c_max/s)·λ_max(m⁻¹ᐟ² (h²/4 K_loc + h/2 C_loc) m⁻¹ᐟ²) < 1
//! ```
//!
//! for the vertical (w; m = ρA) and the lateral–roll (v, θx; m = diag(ρA, ρI_p)) support
//! with c_max = max_k c_k ≈ ⌈n_m/N⌉ (the modes per bay). Without damping this is
//! h·ω_e < 2 with ω_e² = c_max·k/(ρA·s), the highest frequency the supports alone would give
//! the modes. [`explicit_ratio`] computes ρ_e, and the track constructor rejects ρ_e ≥ 1.
//!
//! For the defaults (h = 1e-4 s, 128 modes, 32 bays, c_max = 4) the vertical support gives
//! h·ω_e = 0.24 and ρ_e = 0.18, and the lateral–roll support ρ_e = 0.27 (the torsional
//! inertia ρI_p is small); both are dominated by the damping term h·c/2. ρ_e grows with the
//! modes per bay: 256 modes on 16 bays (c_max = 16) give 1.08 at 1e-4 s, rejected, and 0.53
//! at 5e-5 s.
//!
//! # Accuracy
//!
//! Second order. The explicit part changes the effective mass to M*, a relative change of
//! order ρ_e in the highest support-dominated modes and of (hω)² in the low ones, the same
//! order as the period error of average acceleration itself. The true energy
//! ½vᵀMv + ½uᵀKu differs from E* by ½vᵀ(h²/4 K_s + h/2 C_s)v, at most ρ_e times the kinetic
//! energy.

use super::params::TrackParams;
use crate::numerics::newmark::{BETA, GAMMA};

/// The inverse of the symmetric 2 × 2 effective matrix S = diag(m₁, m₂) + (γhα + βh²)K of
/// one bending mode with stiffness-proportional damping C = α·K (`stiffness_damping_s` = α),
/// as `[s11, s12, s22]` (units: the inverse of kg, kg m and kg m²).
pub fn effective_inverse(
    mass: [f64; 2],
    stiffness: [f64; 3],
    time_step_s: f64,
    stiffness_damping_s: f64,
) -> [f64; 3] {
    let bh2 = GAMMA * time_step_s * stiffness_damping_s + BETA * time_step_s * time_step_s;
    let a = mass[0] + bh2 * stiffness[0];
    let b = bh2 * stiffness[1];
    let d = mass[1] + bh2 * stiffness[2];
    let det = a * d - b * b;
    [d / det, -b / det, a / det]
}

/// c_max: the largest number of modes n = 1 … `modes` that share one sleeper pattern
/// sin(nπj/N), j = 1 … N − 1, for a window of `bays` = N bays (n ≡ ±k mod 2N for one
/// k ∈ 1 … N − 1; modes n ≡ 0 or N mod 2N vanish at every sleeper). See the module doc.
pub fn alias_count(modes: usize, bays: usize) -> usize {
    if bays < 2 {
        return 0;
    }
    let period = 2 * bays;
    let mut best = 0;
    for k in 1..bays {
        // Modes n ≤ modes with n ≡ k or n ≡ 2N − k (mod 2N).
        let count = |r: usize| {
            if r <= modes {
                (modes - r) / period + 1
            } else {
                0
            }
        };
        best = best.max(count(k) + count(period - k));
    }
    best
}

/// ρ_e of the module doc for one rail seat: `aliases` = c_max, `spacing_m` = s,
/// `time_step_s` = h, the local support stiffness and damping matrices `[a11, a12, a22]` on
/// coordinates whose masses per metre are `mass_per_m` (kg/m or kg m²/m). Use `a12 = a22 = 0`
/// and `mass_per_m[1] = 1` for a scalar support. Dimensionless; stable iff < 1.
pub fn explicit_ratio(
    aliases: usize,
    spacing_m: f64,
    time_step_s: f64,
    stiffness: [f64; 3],
    damping: [f64; 3],
    mass_per_m: [f64; 2],
) -> f64 {
    let (h2, h1) = (0.25 * time_step_s * time_step_s, 0.5 * time_step_s);
    let a = [
        h2 * stiffness[0] + h1 * damping[0],
        h2 * stiffness[1] + h1 * damping[1],
        h2 * stiffness[2] + h1 * damping[2],
    ];
    // m^{-1/2} A m^{-1/2} for diagonal m, then the larger eigenvalue of a symmetric 2 × 2.
    let p = a[0] / mass_per_m[0];
    let q = a[1] / libm::sqrt(mass_per_m[0] * mass_per_m[1]);
    let r = a[2] / mass_per_m[1];
    let half_tr = 0.5 * (p + r);
    let lambda = half_tr + libm::sqrt(0.25 * (p - r) * (p - r) + q * q);
    aliases as f64 / spacing_m * lambda
}

/// ρ_e of a whole track configuration: the larger of the vertical and the lateral–roll
/// ratios for `modes` per field over `bays` sleeper bays with `params` (spacing, rail
/// masses, support equivalents) at time step `time_step_s` = h. Dimensionless; the track
/// constructor requires < 1.
pub fn support_ratio(params: &TrackParams, time_step_s: f64, modes: usize, bays: usize) -> f64 {
    let support = params.support.equivalent();
    let rail = &params.rail;
    let (s, h) = (params.sleeper_spacing_m, time_step_s);
    let aliases = alias_count(modes, bays);
    let rho_a = rail.mass_per_length_kg_per_m();
    let rho_ip = rail.density_kg_m3 * rail.polar_moment_m4;
    let vertical = explicit_ratio(
        aliases,
        s,
        h,
        [support.vertical_stiffness_n_per_m, 0.0, 0.0],
        [support.vertical_damping_n_s_per_m, 0.0, 0.0],
        [rho_a, 1.0],
    );
    let lateral = explicit_ratio(
        aliases,
        s,
        h,
        support.lateral_roll_stiffness(rail.foot_offset_m),
        support.lateral_roll_damping(rail.foot_offset_m),
        [rho_a, rho_ip],
    );
    vertical.max(lateral)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force: c_max from the sleeper patterns themselves.
    fn alias_brute(modes: usize, bays: usize) -> usize {
        let mut best = 0;
        for k in 1..bays {
            let mut c = 0;
            for n in 1..=modes {
                let r = n % (2 * bays);
                if r == k || r == 2 * bays - k {
                    c += 1;
                }
            }
            best = best.max(c);
        }
        best
    }

    #[test]
    fn alias_count_matches_brute_force() {
        for (m, n) in [
            (16, 16),
            (32, 16),
            (64, 32),
            (256, 16),
            (100, 7),
            (17, 16),
            (5, 2),
        ] {
            assert_eq!(alias_count(m, n), alias_brute(m, n), "{m} modes, {n} bays");
        }
        assert_eq!(alias_count(64, 32), 2);
        assert_eq!(alias_count(256, 16), 16);
    }

    #[test]
    fn alias_count_gives_the_largest_eigenvalue_of_phi_t_phi() {
        // Power iteration on ΦΦᵀ (N−1 × N−1) for 40 modes on 12 bays.
        let (modes, bays) = (40usize, 12usize);
        let phi = |j: usize, n: usize| {
            libm::sin(n as f64 * core::f64::consts::PI * j as f64 / bays as f64)
        };
        let mut x = vec![1.0; bays - 1];
        let mut lambda = 0.0;
        for _ in 0..500 {
            let mut y = vec![0.0; bays - 1];
            for (i, yi) in y.iter_mut().enumerate() {
                for (j, xj) in x.iter().enumerate() {
                    let g: f64 = (1..=modes).map(|n| phi(i + 1, n) * phi(j + 1, n)).sum();
                    *yi += g * xj;
                }
            }
            let norm = y.iter().map(|v| v * v).sum::<f64>().sqrt();
            lambda = norm / x.iter().map(|v| v * v).sum::<f64>().sqrt();
            x = y.iter().map(|v| v / norm).collect();
        }
        let exact = bays as f64 / 2.0 * alias_count(modes, bays) as f64;
        assert!((lambda / exact - 1.0).abs() < 1e-9, "{lambda} vs {exact}");
    }

    #[test]
    fn effective_inverse_inverts() {
        let (m, k, h) = ([2.0, 0.5], [3.0e6, -1.0e5, 4.0e5], 1e-3);
        let s = effective_inverse(m, k, h, 0.0);
        let a = m[0] + BETA * h * h * k[0];
        let b = BETA * h * h * k[1];
        let d = m[1] + BETA * h * h * k[2];
        assert!((a * s[0] + b * s[1] - 1.0).abs() < 1e-12);
        assert!((a * s[1] + b * s[2]).abs() < 1e-12);
        assert!((b * s[1] + d * s[2] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn scalar_ratio_is_h_omega_over_2_squared_without_damping() {
        let (k, rho_a, s, h) = (6e7, 60.64, 0.685, 1e-4);
        let r = explicit_ratio(2, s, h, [k, 0.0, 0.0], [0.0; 3], [rho_a, 1.0]);
        let omega = libm::sqrt(2.0 * k / (rho_a * s));
        assert!((r - (h * omega / 2.0) * (h * omega / 2.0)).abs() < 1e-15);
    }

    /// The amplification of one scalar mode (m = 1, implicit k_b, explicit k_e, c_e): the
    /// spectral radius is ≤ 1 below ρ_e = 1 and > 1 above.
    #[test]
    fn scalar_scheme_is_stable_exactly_below_ratio_one() {
        let step = |u: f64, v: f64, a: f64, kb: f64, ke: f64, ce: f64, h: f64| {
            let ut = u + h * v + BETA * h * h * a;
            let vt = v + GAMMA * h * a;
            let an = (-kb * ut - ke * ut - ce * vt) / (1.0 + BETA * h * h * kb);
            (ut + BETA * h * h * an, vt + GAMMA * h * an, an)
        };
        let h = 1.0;
        for &(ke, ce) in &[(3.0, 0.2), (1.0, 1.0), (0.0, 1.9), (3.9, 0.0)] {
            for &kb in &[0.0, 10.0, 1e4] {
                let ratio = explicit_ratio(1, 1.0, h, [ke, 0.0, 0.0], [ce, 0.0, 0.0], [1.0, 1.0]);
                let (mut u, mut v, mut a) = (1.0, 0.0, -(kb + ke));
                let mut peak: f64 = 0.0;
                for i in 0..4000 {
                    (u, v, a) = step(u, v, a, kb, ke, ce, h);
                    if i > 3000 {
                        peak = peak.max(u.abs());
                    }
                }
                assert!(
                    ratio < 1.0 && peak < 10.0,
                    "ke={ke} ce={ce} kb={kb}: {peak}"
                );
            }
        }
        // Just above the limit the same mode grows.
        let (ke, ce) = (4.2, 0.0);
        let ratio = explicit_ratio(1, 1.0, h, [ke, 0.0, 0.0], [ce, 0.0, 0.0], [1.0, 1.0]);
        assert!(ratio > 1.0);
        let (mut u, mut v, mut a) = (1.0, 0.0, -ke);
        for _ in 0..400 {
            (u, v, a) = step(u, v, a, 0.0, ke, ce, h);
        }
        assert!(u.abs() > 1e3, "{u}");
    }
}

//! The elastic energy the connection elements store, J: the potentials whose negative
//! gradients are their conservative forces.
//!
//! Each element's `stored_energy_j` adds these up for its own law; the assembly sums them
//! over the wagon (`assembly::energy`) and the simulation's energy balance
//! (`sim::energy`) uses the total. They are diagnostics, never on the step path.
//!
//! Every potential is zero at the nominal position with relaxed sliders, so a nominal
//! wagon stores nothing; the static equilibrium stores the preloads' work.
//!
//! SOURCE: the potentials of the laws in each element's module: `½k·d²` for a linear
//! spring, `−P·u + ½k·u²` for a preloaded compression-only spring (constant past
//! lift-off), `½k_t·|x − s|²` for a spring–slider's pre-sliding spring (Simo & Hughes,
//! *Computational Inelasticity*, ch. 1: the elastic part of the free energy), evaluated
//! from the friction force the element's own law returns at that displacement.

/// A linear spring `F = −k·d`: `½k·d²` (J) at deflection `d` (m or rad) and stiffness
/// `k` (N/m or N m/rad).
pub fn linear_j(stiffness: f64, deflection: f64) -> f64 {
    0.5 * stiffness * deflection * deflection
}

/// A preloaded compression-only spring that pushes upper body B with
/// `F = max(0, P − k·u)` along `u` (B's displacement away from A, m, from nominal):
/// `U = −∫₀ᵘ F du'` (J), i.e. `−P·u + ½k·u²` while in contact and `−P²/(2k)` once the
/// spring has reached its free length `u = P/k`.
pub fn preloaded_compression_j(preload_n: f64, stiffness_n_per_m: f64, extension_m: f64) -> f64 {
    let free_m = preload_n / stiffness_n_per_m;
    let u = if extension_m < free_m {
        extension_m
    } else {
        free_m
    };
    u * (0.5 * stiffness_n_per_m * u - preload_n)
}

/// The pre-sliding spring of a planar spring–slider that holds the friction force
/// `force_n` (N, after the return map), `½k_t·|e|² = |F|²/(2k_t)` (J) for tangential
/// stiffness `k_t` (N/m).
///
/// From the force rather than from the state's deflection `x − s`: where the state was
/// advanced at another displacement (the simulation's predicted one) the deflection may lie
/// outside the Coulomb limit, and at μ = 0 the slider holds nothing whatever its state.
/// The returned force is what the spring can hold, so the energy is too.
pub fn pre_sliding_j(stiffness_n_per_m: f64, force_n: [f64; 2]) -> f64 {
    let [a, b] = force_n;
    (a * a + b * b) / (2.0 * stiffness_n_per_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The potentials' derivatives are minus the forces they stand for (central differences,
    /// step 1 µm, on either side of the free length).
    #[test]
    fn derivatives_are_the_forces() {
        let (p, k) = (2.0e4, 4.0e6); // free at 5 mm
        let force = |u: f64| (p - k * u).max(0.0);
        let h = 1e-6;
        for u in [-0.02, -1e-3, 0.0, 2e-3, 4.9e-3, 5.1e-3, 0.02] {
            let du = (preloaded_compression_j(p, k, u + h) - preloaded_compression_j(p, k, u - h))
                / (2.0 * h);
            assert!((du + force(u)).abs() < 1e-3, "u {u}: {du} vs {}", -force(u));
        }
        // Continuous at the free length, and constant beyond it.
        let free = p / k;
        assert!((preloaded_compression_j(p, k, free) + p * p / (2.0 * k)).abs() < 1e-9);
        assert_eq!(
            preloaded_compression_j(p, k, 0.1),
            preloaded_compression_j(p, k, 0.2)
        );
        assert_eq!(linear_j(3.0, 2.0), 6.0);
        assert_eq!(pre_sliding_j(2.0, [6.0, 8.0]), 25.0);
    }
}

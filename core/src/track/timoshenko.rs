//! Per-mode modal mass and stiffness of a Timoshenko rail with St Venant torsion.
//!
//! # Law
//!
//! Energies per rail (ρ density, E, G moduli, κ shear coefficients, section constants of
//! [`RailSection`]):
//!
//! ```text
//! T = ½∫ [ρA(v̇² + ẇ²) + ρI_v θ̇y² + ρI_l θ̇z² + ρI_p θ̇x²] dx
//! U = ½∫ [EI_v θy'² + κ_v GA (w' + θy)² + EI_l θz'² + κ_l GA (v' − θz)² + GJ θx'²] dx
//! ```
//!
//! With w = Σ aₙ sin kₙξ, θy = Σ bₙ cos kₙξ (and likewise v, θz; θx = Σ tₙ sin kₙξ) and the
//! orthogonality ∫₀ᴸ sin² = ∫₀ᴸ cos² = L/2 (n ≥ 1), both energies are sums over n of small
//! blocks: the modal matrices are **diagonal in the mode index**. Per mode n, k = kₙ = nπ/L:
//!
//! ```text
//! vertical (aₙ, bₙ):  M = L/2·diag(ρA, ρI_v)   K = L/2·[κ_vGA k²   κ_vGA k ;  κ_vGA k   EI_v k² + κ_vGA]
//! lateral  (aₙ, bₙ):  M = L/2·diag(ρA, ρI_l)   K = L/2·[κ_lGA k²  −κ_lGA k ; −κ_lGA k   EI_l k² + κ_lGA]
//! torsion  (tₙ):      M = L/2·ρI_p             K = L/2·GJ k²
//! ```
//!
//! Shear deformation is the κGA term, rotary inertia the ρI term; dropping both gives
//! Euler–Bernoulli. The opposite signs of the coupling terms follow from the sign
//! conventions (module doc of [`crate::track`]): for a right-handed x-forward, y-right,
//! z-down frame, θy = −w' and θz = +v' in the Euler–Bernoulli limit.
//!
//! The two frequencies of a vertical block solve
//! ρ²I/(κG)·ω⁴ − [ρA + ρI k²(1 + E/(κG))]·ω² + EI k⁴ = 0, the Timoshenko dispersion relation
//! of docs/models.md §4. At k = π/s (s the sleeper spacing) its lower root is the
//! pinned-pinned frequency, [`pinned_pinned_closed_form_hz`] — the reference the modal
//! model is tested against (the modal model itself never uses that formula).
//!
//! Source: Timoshenko beam theory as in docs/models.md §4; the Fourier-series rail of
//! docs/models.md §4 ("each Timoshenko field gets its own modal coordinates").
//!
//! Units: modal masses in kg (displacement coordinates, m) and kg m² (rotation
//! coordinates, rad); stiffnesses in N/m, N/rad and N m/rad accordingly.

use core::f64::consts::PI;

use super::rail::RailSection;

/// Which bending plane of the rail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Plane {
    /// Vertical bending: w (sine) and θy (cosine), I_vertical, κ_vertical.
    Vertical,
    /// Lateral bending: v (sine) and θz (cosine), I_lateral, κ_lateral.
    Lateral,
}

/// The 2 × 2 modal block of one bending mode: displacement coordinate (m) and rotation
/// coordinate (rad) of the same mode number.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct BendingMode {
    /// Modal mass of the displacement coordinate, kg: ρA·L/2.
    pub mass_kg: f64,
    /// Modal rotary inertia of the rotation coordinate, kg m²: ρI·L/2.
    pub inertia_kg_m2: f64,
    /// Displacement–displacement stiffness, N/m: κGA k²·L/2.
    pub stiffness_dd_n_per_m: f64,
    /// Displacement–rotation stiffness, N/rad: ±κGA k·L/2 (+ vertical, − lateral).
    pub stiffness_dr_n_per_rad: f64,
    /// Rotation–rotation stiffness, N m/rad: (EI k² + κGA)·L/2.
    pub stiffness_rr_n_m_per_rad: f64,
}

impl BendingMode {
    /// The block of mode number `n` (1-based) in `plane`, for a window of `window_m`.
    pub fn new(rail: &RailSection, plane: Plane, n: usize, window_m: f64) -> Self {
        let k = super::modes::wavenumber_rad_per_m(n, window_m);
        let half = 0.5 * window_m;
        let (i, kappa, sign) = match plane {
            Plane::Vertical => (rail.i_vertical_m4, rail.shear_coefficient_vertical, 1.0),
            Plane::Lateral => (rail.i_lateral_m4, rail.shear_coefficient_lateral, -1.0),
        };
        let kga = kappa * rail.shear_modulus_pa() * rail.area_m2;
        Self {
            mass_kg: half * rail.density_kg_m3 * rail.area_m2,
            inertia_kg_m2: half * rail.density_kg_m3 * i,
            stiffness_dd_n_per_m: half * kga * k * k,
            stiffness_dr_n_per_rad: half * sign * kga * k,
            stiffness_rr_n_m_per_rad: half * (rail.young_pa * i * k * k + kga),
        }
    }

    /// The block's two natural frequencies (lower, upper), Hz, with no support: the bending
    /// and the shear branch of the Timoshenko beam at this wavenumber.
    pub fn frequencies_hz(&self) -> (f64, f64) {
        // det(K − ω²M) = 0: m·I·ω⁴ − (m·K_rr + I·K_dd)·ω² + (K_dd·K_rr − K_dr²) = 0.
        let a = self.mass_kg * self.inertia_kg_m2;
        let b = self.mass_kg * self.stiffness_rr_n_m_per_rad
            + self.inertia_kg_m2 * self.stiffness_dd_n_per_m;
        let c = self.stiffness_dd_n_per_m * self.stiffness_rr_n_m_per_rad
            - self.stiffness_dr_n_per_rad * self.stiffness_dr_n_per_rad;
        let (lo, hi) = quadratic_roots(a, b, c);
        (libm::sqrt(lo) / (2.0 * PI), libm::sqrt(hi) / (2.0 * PI))
    }
}

/// The modal block of one torsion mode (coordinate in rad).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TorsionMode {
    /// Modal torsional inertia, kg m²: ρI_p·L/2.
    pub inertia_kg_m2: f64,
    /// Modal torsional stiffness, N m/rad: GJ k²·L/2.
    pub stiffness_n_m_per_rad: f64,
}

impl TorsionMode {
    /// The block of torsion mode number `n` (1-based) for a window of `window_m`.
    pub fn new(rail: &RailSection, n: usize, window_m: f64) -> Self {
        let k = super::modes::wavenumber_rad_per_m(n, window_m);
        let half = 0.5 * window_m;
        Self {
            inertia_kg_m2: half * rail.density_kg_m3 * rail.polar_moment_m4,
            stiffness_n_m_per_rad: half
                * rail.shear_modulus_pa()
                * rail.torsion_constant_m4
                * k
                * k,
        }
    }
}

/// Closed-form Timoshenko pinned-pinned frequency, Hz: the lower root of the dispersion
/// relation of docs/models.md §4 at k = π/`spacing_m`. The **reference** for tests; the
/// modal model finds its own pinned-pinned mode by eigen-analysis.
///
/// # Example
///
/// ```
/// use railslip_core::track::rail::RailSection;
/// use railslip_core::track::timoshenko::{pinned_pinned_closed_form_hz, Plane};
/// let f = pinned_pinned_closed_form_hz(&RailSection::AS60, Plane::Vertical, 0.685);
/// assert!((f - 844.0).abs() < 2.0); // docs/models.md §4 table
/// ```
pub fn pinned_pinned_closed_form_hz(rail: &RailSection, plane: Plane, spacing_m: f64) -> f64 {
    let (i, kappa) = match plane {
        Plane::Vertical => (rail.i_vertical_m4, rail.shear_coefficient_vertical),
        Plane::Lateral => (rail.i_lateral_m4, rail.shear_coefficient_lateral),
    };
    let (e, g, rho, area) = (
        rail.young_pa,
        rail.shear_modulus_pa(),
        rail.density_kg_m3,
        rail.area_m2,
    );
    let k = PI / spacing_m;
    let a = rho * rho * i / (kappa * g);
    let b = rho * area + rho * i * k * k * (1.0 + e / (kappa * g));
    let c = e * i * k * k * k * k;
    let (lo, _) = quadratic_roots(a, b, c);
    libm::sqrt(lo) / (2.0 * PI)
}

/// Closed-form Euler–Bernoulli pinned-pinned frequency (π/s)²·√(EI/ρA)/(2π), Hz.
pub fn pinned_pinned_euler_bernoulli_hz(rail: &RailSection, plane: Plane, spacing_m: f64) -> f64 {
    let i = match plane {
        Plane::Vertical => rail.i_vertical_m4,
        Plane::Lateral => rail.i_lateral_m4,
    };
    let k = PI / spacing_m;
    k * k * libm::sqrt(rail.young_pa * i / rail.mass_per_length_kg_per_m()) / (2.0 * PI)
}

/// The two roots x of a·x² − b·x + c = 0 (a, b, c > 0, real roots), smaller first. The
/// smaller is computed as 2c/(b + √disc) to avoid cancellation.
fn quadratic_roots(a: f64, b: f64, c: f64) -> (f64, f64) {
    let disc = libm::sqrt((b * b - 4.0 * a * c).max(0.0));
    let hi = (b + disc) / (2.0 * a);
    let lo = 2.0 * c / (b + disc);
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_reproduces_the_physics_data_table() {
        // docs/models.md §4: AS60 at 0.685 m: vertical EB/Timoshenko 1059/844 Hz, lateral
        // 433/416 Hz; at 0.6 m 1380/1046 and 565/537. The table is rounded to 1 Hz.
        let r = RailSection::AS60;
        let cases = [
            (Plane::Vertical, 0.685, 1059.0, 844.0),
            (Plane::Lateral, 0.685, 433.0, 416.0),
            (Plane::Vertical, 0.600, 1380.0, 1046.0),
            (Plane::Lateral, 0.600, 565.0, 537.0),
            (Plane::Vertical, 0.700, 1014.0, 815.0),
        ];
        for (plane, s, eb, ti) in cases {
            let f_eb = pinned_pinned_euler_bernoulli_hz(&r, plane, s);
            let f_ti = pinned_pinned_closed_form_hz(&r, plane, s);
            assert!((f_eb - eb).abs() < 1.5, "{plane:?} {s}: EB {f_eb}");
            assert!((f_ti - ti).abs() < 1.5, "{plane:?} {s}: Timoshenko {f_ti}");
        }
    }

    #[test]
    fn modal_block_at_one_bay_wavenumber_is_the_pinned_pinned_mode() {
        // Mode n = bays over a window of `bays` spacings has k = π/s exactly.
        let r = RailSection::AS60;
        let (bays, s) = (32usize, 0.685);
        for plane in [Plane::Vertical, Plane::Lateral] {
            let (lo, hi) = BendingMode::new(&r, plane, bays, bays as f64 * s).frequencies_hz();
            let reference = pinned_pinned_closed_form_hz(&r, plane, s);
            assert!(
                (lo / reference - 1.0).abs() < 1e-12,
                "{plane:?}: {lo} vs {reference}"
            );
            assert!(hi > 4.0 * lo, "shear branch {hi} Hz above bending {lo} Hz");
        }
    }

    #[test]
    fn blocks_are_positive_definite_and_signed_by_plane() {
        let r = RailSection::AS60;
        for n in [1usize, 7, 64, 256] {
            for plane in [Plane::Vertical, Plane::Lateral] {
                let b = BendingMode::new(&r, plane, n, 21.92);
                let det = b.stiffness_dd_n_per_m * b.stiffness_rr_n_m_per_rad
                    - b.stiffness_dr_n_per_rad * b.stiffness_dr_n_per_rad;
                assert!(det > 0.0 && b.stiffness_dd_n_per_m > 0.0);
                let positive = b.stiffness_dr_n_per_rad > 0.0;
                assert_eq!(positive, plane == Plane::Vertical);
            }
        }
        let t = TorsionMode::new(&r, 3, 10.0);
        assert!(t.inertia_kg_m2 > 0.0 && t.stiffness_n_m_per_rad > 0.0);
    }
}

//! Equivalent conicity by harmonic linearisation (EN 15302 style).
//!
//! For a wheelset oscillating laterally as y(θ) = y0·sin θ, the first Fourier
//! coefficient of the rolling-radius difference defines the equivalent conicity:
//!
//! λ_eq = 1/(2π·y0) · ∫₀^{2π} Δr(y0·sin θ)·sin θ dθ,
//!
//! with Δr = r_left − r_right at the rigid contact. A pure cone of half-angle slope λ with
//! Δr = 2λy gives λ_eq = λ exactly. The integral is evaluated with the midpoint rule on
//! [`NODES`] equally spaced θ; on a periodic integrand that rule is exact for trigonometric
//! polynomials of degree < [`NODES`], and Δr is recomputed at each node by the rigid
//! contact solve, not read from the table.
//!
//! SOURCE: EN 15302:2021 defines equivalent conicity through the harmonic linearisation
//! of Δr(y) at a stated amplitude; 3 mm is the amplitude railslip reports (as in UIC 519
//! practice). This is the "harmonic" variant, not EN 15302's regression method.

use railslip_core::{ParamError, ValidRange};

use super::ProfileError;
use super::placement::Placement;
use super::rigid;

/// Default amplitude y0: 3 mm.
pub const DEFAULT_AMPLITUDE_M: f64 = 3.0e-3;
/// Quadrature nodes in θ: 32.
pub const NODES: usize = 32;

/// Checks an amplitude: (0, 10 mm].
///
/// # Errors
///
/// [`ParamError`] outside that range.
pub fn validated_amplitude(amplitude_m: f64) -> Result<f64, ParamError> {
    ParamError::check(
        "table.conicity_amplitude_m",
        amplitude_m,
        ValidRange {
            min: 0.0,
            max: 0.01,
            min_inclusive: false,
            max_inclusive: true,
        },
    )
}

/// The rolling-radius difference at the rigid contact for shift `shift_m`, m, with the
/// left and right wheel–rail placements (see [`rigid::solve`]).
///
/// # Errors
///
/// As [`rigid::solve`] and [`rigid::contacts`].
pub fn rolling_radius_difference(
    left: &Placement,
    right: &Placement,
    shift_m: f64,
) -> Result<f64, ProfileError> {
    let pose = rigid::solve(left, right, shift_m)?;
    let radius = |c: Vec<rigid::Located>| {
        c.iter()
            .find(|l| l.point.gap_m == 0.0)
            .map_or(f64::NAN, |l| l.point.rolling_radius_m)
    };
    let r_left = radius(rigid::contacts(left, shift_m, pose.roll_rad, "left")?);
    let r_right = radius(rigid::contacts(right, -shift_m, -pose.roll_rad, "right")?);
    Ok(r_left - r_right)
}

/// The equivalent conicity at amplitude `amplitude_m` (dimensionless).
///
/// # Errors
///
/// As [`rolling_radius_difference`].
pub fn equivalent_conicity(
    left: &Placement,
    right: &Placement,
    amplitude_m: f64,
) -> Result<f64, ProfileError> {
    let mut sum = 0.0;
    for j in 0..NODES {
        let theta = 2.0 * std::f64::consts::PI * (j as f64 + 0.5) / NODES as f64;
        let s = theta.sin();
        sum += rolling_radius_difference(left, right, amplitude_m * s)? * s;
    }
    // (1/(2π y0))·Σ Δr_j sin θ_j · (2π/N)
    Ok(sum / (NODES as f64 * amplitude_m))
}

//! Cant (superelevation) and the inclination of the track plane it gives.
//!
//! The outer rail is raised by the cant `h` over the inner one; measured over the cant base
//! `b_c` (the distance between the two rails' reference points), the track plane is inclined
//! by `φ = asin(h / b_c)` (docs/models.md §7; ORVD `TRACK_GEOMETRY_AND_FRAMES.en.md` §3.4 uses
//! the same definition). On a transition the cant ramps linearly with the curvature,
//! `h(s) = h_arc · κ(s)/κ_arc`, so the ramp rate is `dh/ds = h_arc / L_t` (1.3 mm/m on the
//! paper's curve) and the roll rate at speed V is `dφ/dt = V (dh/ds) / (b_c cos φ)`.

/// The inclination `φ = asin(h / b_c)` of the track plane, rad, for the cant `cant_m` (m) over
/// the base `cant_base_m` (m). Positive for a raised outer rail; the sign in a fixed frame is
/// applied by [`super::TrackPoint::roll_rad`]. NaN if `|h| > b_c`.
pub fn cant_angle_rad(cant_m: f64, cant_base_m: f64) -> f64 {
    libm::asin(cant_m / cant_base_m)
}

/// The rate of change of `φ = asin(h / b_c)` along the track, rad/m, for the cant `cant_m`
/// (m) changing at `cant_rate_per_m` (m/m): `(dh/ds) / (b_c cos φ) = (dh/ds)/√(b_c² − h²)`.
pub fn cant_angle_rate_rad_per_m(cant_m: f64, cant_rate_per_m: f64, cant_base_m: f64) -> f64 {
    cant_rate_per_m / libm::sqrt((cant_base_m - cant_m) * (cant_base_m + cant_m))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_cant_angle() {
        // 65 mm over 1.135 m: asin(0.057268722…) = 0.057300072858991995 rad (mpmath, 30
        // digits, at the f64 quotient); the small-angle h/b_c is 0.05 % lower. Tolerance 1 ulp.
        let phi = cant_angle_rad(0.065, 1.135);
        assert!((phi - 0.057_300_072_858_991_995).abs() <= f64::EPSILON * phi);
        assert_eq!(cant_angle_rad(0.0, 1.135), 0.0);
        assert!(cant_angle_rad(1.2, 1.135).is_nan());
    }

    #[test]
    fn angle_rate_is_the_derivative_of_the_angle() {
        // Central difference with step 1e-6 m in h: truncation ~1e-12 relative; tolerance 1e-8.
        let (h, b, step) = (0.04, 1.135, 1e-6);
        let numeric = (cant_angle_rad(h + step, b) - cant_angle_rad(h - step, b)) / (2.0 * step);
        assert!((cant_angle_rate_rad_per_m(h, 1.0, b) / numeric - 1.0).abs() < 1e-8);
    }
}

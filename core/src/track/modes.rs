//! Fourier mode shapes of the window, evaluated by recurrence.
//!
//! # Law
//!
//! Over a window of length L (window coordinate ξ ∈ [0, L], ξ = x − x₀ with x₀ the ground
//! position of the window's rear end), mode n = 1 … n_m has wavenumber kₙ = nπ/L and shapes
//!
//! ```text
//! displacement fields (v, w) and torsion θx:  sin(kₙ ξ)   (zero at both ends)
//! bending rotations (θy, θz):                 cos(kₙ ξ)   (the slope of a sine)
//! ```
//!
//! so every field is a Fourier series of n_m terms and the beam is simply supported at the
//! window ends (torsion is fork-supported: θx = 0 there).
//!
//! # Evaluation cost
//!
//! [`Harmonics`] yields (sin nθ, cos nθ) for n = 1, 2, … with θ = πξ/L from **one** call to
//! `libm::sincos` and then the rotation recurrence
//!
//! ```text
//! cos (n+1)θ = cos nθ · cos θ − sin nθ · sin θ
//! sin (n+1)θ = sin nθ · cos θ + cos nθ · sin θ
//! ```
//!
//! four multiplications per mode, so evaluating a field at a point is O(n_m). The rounding
//! error grows linearly with n (each step is an exact rotation up to one ulp), about
//! n·2e-16: < 1e-13 for n ≤ 256. The sequence of operations is fixed, so the values are the
//! same bits on every target.
//!
//! [`PointShapes`] fills all n_m values at a point into arrays with four interleaved
//! rotation chains (n, n + 4, n + 8, … each rotated by 4θ), so the four chains run in
//! parallel instead of one long dependency chain; still one `sincos` per point. The step
//! evaluates them once per contact and uses them both to read the rail's motion and to
//! apply the contact force.
//!
//! # Series sums
//!
//! [`series_sum`] evaluates Σ qₙφₙ in a fixed order: four partial sums over n ≡ 0, 1, 2, 3
//! (mod 4), added as (s₀ + s₂) + (s₁ + s₃), then the remainder. The order is part of the
//! determinism contract (the same on every target); the four independent sums let the
//! compiler use SIMD.

use core::f64::consts::PI;

/// Which Fourier series a field uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Series {
    /// sin(nπξ/L): zero at both window ends.
    Sine,
    /// cos(nπξ/L), n ≥ 1 (no constant term).
    Cosine,
}

/// An endless iterator of (sin nθ, cos nθ) for n = 1, 2, 3, … (see the module doc).
///
/// # Example
///
/// ```
/// use railslip_core::track::modes::Harmonics;
/// // θ = π·ξ/L at a quarter of the window.
/// let h = Harmonics::at(2.5, 10.0);
/// let (s3, c3) = h.skip(2).next().unwrap();
/// let theta = core::f64::consts::PI / 4.0;
/// assert!((s3 - (3.0 * theta).sin()).abs() < 1e-15);
/// assert!((c3 - (3.0 * theta).cos()).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonics {
    sin_step: f64,
    cos_step: f64,
    sin_n: f64,
    cos_n: f64,
}

impl Harmonics {
    /// The harmonics of θ = π·`xi_m`/`window_m` (window coordinate and window length, m).
    /// One `libm::sincos`.
    pub fn at(xi_m: f64, window_m: f64) -> Self {
        Self::of_angle(PI * xi_m / window_m)
    }

    /// The harmonics of the angle `theta_rad` itself.
    pub fn of_angle(theta_rad: f64) -> Self {
        let (sin_step, cos_step) = libm::sincos(theta_rad);
        Self {
            sin_step,
            cos_step,
            sin_n: 0.0,
            cos_n: 1.0,
        }
    }
}

impl Iterator for Harmonics {
    type Item = (f64, f64);

    fn next(&mut self) -> Option<(f64, f64)> {
        let sin_next = self.sin_n * self.cos_step + self.cos_n * self.sin_step;
        let cos_next = self.cos_n * self.cos_step - self.sin_n * self.sin_step;
        self.sin_n = sin_next;
        self.cos_n = cos_next;
        Some((sin_next, cos_next))
    }
}

/// Wavenumber kₙ = nπ/L of mode `n` (1-based) over a window of `window_m`, in rad/m.
pub fn wavenumber_rad_per_m(n: usize, window_m: f64) -> f64 {
    // NOTE: usize → f64 is exact for every realistic mode count (< 2^53).
    n as f64 * PI / window_m
}

/// Fills `sin\[i\] = sin((i+1)θ)` and `cos\[i\] = cos((i+1)θ)` for θ = πξ/L (one `sincos`),
/// with four interleaved rotation chains (module doc).
pub fn fill<const MODES: usize>(
    xi_m: f64,
    window_m: f64,
    sin: &mut [f64; MODES],
    cos: &mut [f64; MODES],
) {
    let mut first = Harmonics::at(xi_m, window_m);
    // Harmonics 1 … 4 by the plain recurrence; the 4th is also the chains' step 4θ.
    let mut head = [(0.0, 0.0); 4];
    for h in head.iter_mut() {
        *h = first.next().unwrap_or((0.0, 1.0));
    }
    let (s4, c4) = head[3];
    let mut chain_sin = head.map(|(s, _)| s);
    let mut chain_cos = head.map(|(_, c)| c);
    // NOTE: whole groups of four first, branch-free, so the four chains run in SIMD lanes.
    let (sin_groups, sin_rest) = sin.as_chunks_mut::<4>();
    let (cos_groups, cos_rest) = cos.as_chunks_mut::<4>();
    for (s_out, c_out) in sin_groups.iter_mut().zip(cos_groups.iter_mut()) {
        *s_out = chain_sin;
        *c_out = chain_cos;
        for k in 0..4 {
            let (cs, cc) = (chain_sin[k], chain_cos[k]);
            chain_sin[k] = cs * c4 + cc * s4;
            chain_cos[k] = cc * c4 - cs * s4;
        }
    }
    for (k, (s_out, c_out)) in sin_rest.iter_mut().zip(cos_rest.iter_mut()).enumerate() {
        *s_out = chain_sin[k];
        *c_out = chain_cos[k];
    }
}

/// The sine and cosine mode shapes of all `MODES` modes at one point of the window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointShapes<const MODES: usize> {
    /// Window coordinate ξ of the point, m.
    pub xi_m: f64,
    /// sin(nπξ/L) at index n − 1.
    pub sin: [f64; MODES],
    /// cos(nπξ/L) at index n − 1.
    pub cos: [f64; MODES],
}

impl<const MODES: usize> PointShapes<MODES> {
    /// The shapes at window coordinate `xi_m` of a window `window_m` long (one `sincos`,
    /// O(MODES)).
    #[inline]
    pub fn at(xi_m: f64, window_m: f64) -> Self {
        let mut p = Self {
            xi_m,
            sin: [0.0; MODES],
            cos: [0.0; MODES],
        };
        fill(xi_m, window_m, &mut p.sin, &mut p.cos);
        p
    }

    /// The shapes of one series.
    pub fn of(&self, series: Series) -> &[f64; MODES] {
        match series {
            Series::Sine => &self.sin,
            Series::Cosine => &self.cos,
        }
    }
}

/// Σₙ `coefficients`\[n\]·`shapes`\[n\]: a field's value from its modal coefficients and the
/// mode shapes at a point, in the fixed four-lane order of the module doc.
#[inline]
pub fn series_sum<const MODES: usize>(coefficients: &[f64; MODES], shapes: &[f64; MODES]) -> f64 {
    let [sum] = series_sums([coefficients], shapes);
    sum
}

/// [`series_sum`] of `F` fields at one point, bit for bit: one pass over `shapes`.
#[inline]
pub fn series_sums<const MODES: usize, const F: usize>(
    coefficients: [&[f64; MODES]; F],
    shapes: &[f64; MODES],
) -> [f64; F] {
    let lanes = lane_sums(coefficients, shapes);
    let rest = MODES - MODES % 4;
    let mut sums = [0.0; F];
    for ((sum, l), c) in sums.iter_mut().zip(lanes.iter()).zip(coefficients.iter()) {
        // NOTE: lanes 0 and 2, 1 and 3 first: the pairs (0, 1) and (2, 3) then sit in one
        // SIMD register each for the whole loop; pairing (0, 1) would shuffle every step.
        *sum = (l[0] + l[2]) + (l[1] + l[3]);
        for (x, y) in c[rest..].iter().zip(&shapes[rest..]) {
            *sum += x * y;
        }
    }
    sums
}

/// The four lane sums (n ≡ 0, 1, 2, 3 mod 4, whole groups of four only) of `F` series at one
/// point.
///
/// NOTE: inlined into a loop over many points with the same coefficients, LLVM hoisted the
/// coefficients as scalars and every sum went scalar (seen on x86_64, when the sleepers'
/// support forces were sums over the sleepers). No step-path caller loops so any more;
/// check the lanes stay SIMD (`mulpd`) before adding one.
#[inline]
fn lane_sums<const MODES: usize, const F: usize>(
    coefficients: [&[f64; MODES]; F],
    shapes: &[f64; MODES],
) -> [[f64; 4]; F] {
    let mut lanes = [[0.0; 4]; F];
    let (b, _) = shapes.as_chunks::<4>();
    for (lanes_f, c) in lanes.iter_mut().zip(coefficients.iter()) {
        let (a, _) = c.as_chunks::<4>();
        for (ca, cb) in a.iter().zip(b.iter()) {
            for ((lane, x), y) in lanes_f.iter_mut().zip(ca).zip(cb) {
                *lane += x * y;
            }
        }
    }
    lanes
}

/// `generalised`\[n\] += `amount`·`shapes`\[n\]: the generalised forces of a point force (or of
/// a support force) of `amount` acting where the modes have `shapes`.
#[inline]
pub fn scatter<const MODES: usize>(
    generalised: &mut [f64; MODES],
    shapes: &[f64; MODES],
    amount: f64,
) {
    for (g, p) in generalised.iter_mut().zip(shapes.iter()) {
        *g += amount * p;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recurrence_matches_direct_evaluation_to_1e_13_up_to_n_256() {
        for &xi in &[0.0, 0.137, 3.3, 7.77, 10.96] {
            let l = 10.96;
            let theta = PI * xi / l;
            for (i, (s, c)) in Harmonics::at(xi, l).take(256).enumerate() {
                let n = (i + 1) as f64;
                assert!(
                    (s - libm::sin(n * theta)).abs() < 1e-13,
                    "sin n={n} xi={xi}"
                );
                assert!(
                    (c - libm::cos(n * theta)).abs() < 1e-13,
                    "cos n={n} xi={xi}"
                );
            }
        }
    }

    #[test]
    fn sine_modes_vanish_at_the_window_ends() {
        let l = 21.92;
        for (s, _) in Harmonics::at(0.0, l).take(64) {
            assert_eq!(s, 0.0);
        }
        for (s, _) in Harmonics::at(l, l).take(64) {
            assert!(s.abs() < 1e-13);
        }
    }

    #[test]
    fn interleaved_fill_matches_direct_evaluation_to_1e_13() {
        for &xi in &[0.0, 0.4, 5.1, 10.96] {
            let p = PointShapes::<256>::at(xi, 10.96);
            let theta = PI * xi / 10.96;
            for i in 0..256 {
                let n = (i + 1) as f64;
                assert!((p.sin[i] - libm::sin(n * theta)).abs() < 1e-13, "n={n}");
                assert!((p.cos[i] - libm::cos(n * theta)).abs() < 1e-13, "n={n}");
            }
        }
        // Sizes that are not multiples of four.
        let p = PointShapes::<7>::at(1.5, 4.0);
        for (i, (sn, cn)) in Harmonics::at(1.5, 4.0).take(7).enumerate() {
            assert!((p.sin[i] - sn).abs() < 1e-15 && (p.cos[i] - cn).abs() < 1e-15);
        }
        assert!((wavenumber_rad_per_m(2, 4.0) - PI / 2.0).abs() < 1e-15);
    }

    #[test]
    fn series_sum_is_the_dot_product_in_a_fixed_order() {
        let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
        let b = [1.0, 0.5, 0.25, 0.125, 2.0, 3.0, 4.0];
        let expected = ((1.0 * 1.0 + 5.0 * 2.0) + (2.0 * 0.5 + 6.0 * 3.0))
            + ((3.0 * 0.25 + 7.0 * 4.0) + 4.0 * 0.125);
        // Lanes: n ≡ 0: 1·1 + 5·2; n ≡ 1: 2·0.5 + 6·3; n ≡ 2: 3·0.25; n ≡ 3: 4·0.125;
        // added as (s₀ + s₂) + (s₁ + s₃); remainder: 7·4.
        let lanes = ((1.0 + 10.0) + 0.75) + ((1.0 + 18.0) + 0.5);
        assert_eq!(series_sum(&a, &b), lanes + 28.0);
        assert!((series_sum(&a, &b) - expected).abs() < 1e-12);
        let mut g = [0.0; 7];
        scatter(&mut g, &b, 2.0);
        assert_eq!(g[4], 4.0);
    }
}

//! Eigenvalues and eigenvectors of a one-step map, and their continuous-time reading.
//!
//! # Method
//!
//! 1. **Balance** J by a diagonal similarity D⁻¹·J·D of powers of two (Parlett–Reinsch, as
//!    LAPACK's `gebal` without permutations): the step map mixes metres, radians, newtons
//!    and their rates, so its rows and columns differ by many orders of magnitude, which
//!    costs the QR iteration accuracy. Powers of two change no digit.
//! 2. **Real Schur form** B = Q·T·Qᵀ (nalgebra `Schur`): T quasi-upper-triangular, one 1×1
//!    block per real eigenvalue μ and one 2×2 block per complex pair.
//! 3. **Eigenvectors** of the selected eigenvalues by back substitution on T − μI in
//!    complex arithmetic (LAPACK `trevc`'s method): below μ's block the vector is zero, on
//!    it the block's own eigenvector, above it each 1×1 or 2×2 block solves for its rows.
//!    x = D·Q·y in the original coordinates.
//! 4. **Continuous reading**: λ = ln(μ)/h (principal logarithm), frequency Im λ/2π (Hz),
//!    damping ratio ζ = −Re λ/|λ| (dimensionless; 1 for a real decay, negative for a
//!    growing mode).
//!
//! For the average-acceleration Newmark scheme an undamped mode of ω maps to |μ| = 1 at
//! the discrete frequency ω̄ = (2/h)·atan(ω·h/2): at 50 Hz and h = 5e-5 s that is 0.0008 %
//! below ω, far inside the resolution asked of these modes, so no correction is applied.

use nalgebra::{Complex, DMatrix, DVector};

/// Relative sizes below which a subdiagonal entry of the QR iteration counts as zero,
/// dimensionless, tried in turn until one converges. nalgebra's default, machine epsilon,
/// stalls on these maps (their eigenvalues crowd round 1, some are repeated, and nalgebra
/// has no exceptional shifts); 1e-12 deflates most, and moves an eigenvalue μ by about
/// 1e-12·|T|, 2e-8/s on λ = ln(μ)/h at h = 5e-5 s; the looser ones (2e-4/s at 1e-8) are
/// for maps with many repeated eigenvalues (four identical wheelsets in the air).
const DEFLATION: [f64; 3] = [1e-12, 1e-10, 1e-8];

/// QR iterations allowed per row before the decomposition is declared failed.
const MAX_SWEEPS_PER_ROW: usize = 100;

/// One eigenpair of the step map with its continuous reading.
#[derive(Debug, Clone)]
pub struct Eigenpair {
    /// The step map's eigenvalue μ, dimensionless.
    pub multiplier: Complex<f64>,
    /// λ = ln(μ)/h, 1/s.
    pub lambda: Complex<f64>,
    /// The eigenvector in the map's coordinates (unit Euclidean norm there).
    pub vector: DVector<Complex<f64>>,
}

impl Eigenpair {
    /// Im λ / 2π, Hz.
    pub fn frequency_hz(&self) -> f64 {
        self.lambda.im / (2.0 * std::f64::consts::PI)
    }

    /// −Re λ / |λ|, dimensionless.
    pub fn damping_ratio(&self) -> f64 {
        let m = self.lambda.norm();
        if m > 0.0 { -self.lambda.re / m } else { 0.0 }
    }
}

/// Why no eigenpairs came out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum EigenError {
    /// The QR iteration of the Schur decomposition did not converge.
    #[error("the Schur decomposition of the {dimension}×{dimension} step map did not converge")]
    NoConvergence {
        /// The matrix's dimension.
        dimension: usize,
    },
}

/// The eigenpairs of `map` (a one-step map of step `step_s`, s) whose λ = ln(μ)/h has
/// `keep(λ)`, in ascending frequency. Conjugates are the caller's to exclude through
/// `keep` (Im λ > 0, say).
///
/// # Errors
///
/// [`EigenError::NoConvergence`] when the Schur iteration fails.
pub fn eigenpairs(
    map: &DMatrix<f64>,
    step_s: f64,
    keep: impl Fn(Complex<f64>) -> bool,
) -> Result<Vec<Eigenpair>, EigenError> {
    let n = map.nrows();
    let (balanced, scale) = balance(map);
    let schur = DEFLATION
        .iter()
        .find_map(|&eps| {
            nalgebra::linalg::Schur::try_new(balanced.clone(), eps, MAX_SWEEPS_PER_ROW * n)
        })
        .ok_or(EigenError::NoConvergence { dimension: n })?;
    let (q, t) = schur.unpack();
    let mut out = Vec::new();
    let mut k = 0;
    while k < n {
        let pair = k + 1 < n && t[(k + 1, k)] != 0.0;
        let values = if pair {
            block_eigenvalues(&t, k).to_vec()
        } else {
            vec![Complex::new(t[(k, k)], 0.0)]
        };
        for mu in values {
            let lambda = mu.ln() / step_s;
            if !keep(lambda) {
                continue;
            }
            let y = triangular_eigenvector(&t, k, pair, mu);
            // NOTE: Q·y as two real products, not a complex copy of Q per eigenvector.
            let (yr, yi) = (y.map(|c| c.re), y.map(|c| c.im));
            let (xr, xi) = (&q * yr, &q * yi);
            let mut x = DVector::from_fn(n, |r, _| Complex::new(xr[r], xi[r]) * scale[r]);
            let norm = x.norm();
            if norm > 0.0 {
                x.unscale_mut(norm);
            }
            out.push(Eigenpair {
                multiplier: mu,
                lambda,
                vector: x,
            });
        }
        k += if pair { 2 } else { 1 };
    }
    out.sort_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im));
    Ok(out)
}

/// The complex pair of the 2×2 block of T at (k, k), as nalgebra computes it.
fn block_eigenvalues(t: &DMatrix<f64>, k: usize) -> [Complex<f64>; 2] {
    let (a, b, c, d) = (t[(k, k)], t[(k, k + 1)], t[(k + 1, k)], t[(k + 1, k + 1)]);
    let half = 0.5 * (a - d);
    let disc = b * c + half * half;
    let mean = 0.5 * (a + d);
    if disc >= 0.0 {
        // NOTE: a standardised block has complex eigenvalues; kept for robustness.
        let r = disc.sqrt();
        [Complex::new(mean + r, 0.0), Complex::new(mean - r, 0.0)]
    } else {
        let r = (-disc).sqrt();
        [Complex::new(mean, r), Complex::new(mean, -r)]
    }
}

/// The eigenvector y of quasi-triangular T for μ from the block at k (module docs, 3).
fn triangular_eigenvector(
    t: &DMatrix<f64>,
    k: usize,
    pair: bool,
    mu: Complex<f64>,
) -> DVector<Complex<f64>> {
    let n = t.nrows();
    let tiny = f64::EPSILON * t.norm().max(f64::MIN_POSITIVE);
    let mut y = DVector::from_element(n, Complex::new(0.0, 0.0));
    if pair {
        // (a − μ)·y₁ + b·y₂ = 0 on the block.
        let (a, b) = (t[(k, k)], t[(k, k + 1)]);
        y[k] = Complex::new(b, 0.0);
        y[k + 1] = mu - a;
    } else {
        y[k] = Complex::new(1.0, 0.0);
    }
    let end = if pair { k + 2 } else { k + 1 };
    let mut i = k;
    while i > 0 {
        let row = i - 1;
        // Is `row` the lower row of a 2×2 block?
        let two = row > 0 && t[(row, row - 1)] != 0.0;
        let rhs = |r: usize, y: &DVector<Complex<f64>>| {
            let mut s = Complex::new(0.0, 0.0);
            for (j, yj) in y.iter().enumerate().take(end).skip(row + 1) {
                s += yj * t[(r, j)];
            }
            -s
        };
        if two {
            let (r0, r1) = (row - 1, row);
            let b0 = rhs(r0, &y);
            let b1 = rhs(r1, &y);
            let a00 = Complex::new(t[(r0, r0)], 0.0) - mu;
            let a01 = Complex::new(t[(r0, r1)], 0.0);
            let a10 = Complex::new(t[(r1, r0)], 0.0);
            let a11 = Complex::new(t[(r1, r1)], 0.0) - mu;
            let mut det = a00 * a11 - a01 * a10;
            if det.norm() < tiny {
                det = Complex::new(tiny, 0.0);
            }
            y[r0] = (b0 * a11 - a01 * b1) / det;
            y[r1] = (a00 * b1 - a10 * b0) / det;
            i = r0;
        } else {
            let b0 = rhs(row, &y);
            let mut d = Complex::new(t[(row, row)], 0.0) - mu;
            if d.norm() < tiny {
                d = Complex::new(tiny, 0.0);
            }
            y[row] = b0 / d;
            i = row;
        }
        // NOTE: keep the growing vector representable; only its direction matters.
        let m = y.iter().fold(0.0_f64, |m, v| m.max(v.norm()));
        if m > 1e100 {
            y.unscale_mut(m);
        }
    }
    y
}

/// Parlett–Reinsch balancing by powers of two: returns D⁻¹·A·D and the diagonal of D.
pub fn balance(a: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let n = a.nrows();
    let mut b = a.clone();
    let mut d = vec![1.0; n];
    const RADIX: f64 = 2.0;
    for _sweep in 0..100 {
        let mut converged = true;
        for (i, di) in d.iter_mut().enumerate() {
            let mut c = 0.0;
            let mut r = 0.0;
            for j in 0..n {
                if j != i {
                    c += b[(j, i)].abs();
                    r += b[(i, j)].abs();
                }
            }
            if c == 0.0 || r == 0.0 || !(c.is_finite() && r.is_finite()) {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let (mut c2, mut r2) = (c, r);
            while c2 < r2 / RADIX {
                f *= RADIX;
                c2 *= RADIX;
                r2 /= RADIX;
            }
            while c2 >= r2 * RADIX {
                f /= RADIX;
                c2 /= RADIX;
                r2 *= RADIX;
            }
            if c2 + r2 < 0.95 * s {
                converged = false;
                *di *= f;
                // Column i times f, row i divided by f: D⁻¹·B·D with D_ii = f.
                for j in 0..n {
                    b[(j, i)] *= f;
                    b[(i, j)] /= f;
                }
            }
        }
        if converged {
            break;
        }
    }
    (b, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The one-step map of an average-acceleration Newmark oscillator m q̈ + c q̇ + k q = 0
    /// in the predicted coordinates (q̃, ṽ), formed exactly.
    fn newmark_oscillator(omega: f64, zeta: f64, h: f64) -> DMatrix<f64> {
        // a = −(2ζω ṽ + ω² q̃); q = q̃ + h²/4 a; v = ṽ + h/2 a; next q̃ = q + h v + h²/4 a,
        // next ṽ = v + h/2 a.
        let (k, c) = (omega * omega, 2.0 * zeta * omega);
        let a = [-k, -c];
        let col = |j: usize| {
            let (qt, vt) = if j == 0 { (1.0, 0.0) } else { (0.0, 1.0) };
            let acc = a[0] * qt + a[1] * vt;
            let q = qt + 0.25 * h * h * acc;
            let v = vt + 0.5 * h * acc;
            [q + h * v + 0.25 * h * h * acc, v + 0.5 * h * acc]
        };
        let (c0, c1) = (col(0), col(1));
        DMatrix::from_row_slice(2, 2, &[c0[0], c1[0], c0[1], c1[1]])
    }

    /// A Newmark oscillator of 20 Hz with 5 % damping, its forces at the predicted state as
    /// in railslip's step, comes back at 20 Hz and 5 %: within 5e-4 of the frequency and
    /// 2e-3 of ζ, the size of the explicit damping's own error (about ζ·ω·h/2 = 1.6e-4 at
    /// h = 5e-5 s), while a wrong logarithm or a conjugate mix-up would be off by far more.
    #[test]
    fn newmark_oscillator_is_read_back() {
        let (f, zeta, h) = (20.0, 0.05, 5e-5);
        let omega = 2.0 * std::f64::consts::PI * f;
        let j = newmark_oscillator(omega, zeta, h);
        let e = eigenpairs(&j, h, |l| l.im > 0.0).unwrap();
        assert_eq!(e.len(), 1);
        let damped = f * (1.0 - zeta * zeta).sqrt();
        assert!(
            (e[0].frequency_hz() / damped - 1.0).abs() < 5e-4,
            "{}",
            e[0].frequency_hz()
        );
        assert!(
            (e[0].damping_ratio() - zeta).abs() < 2e-3,
            "{}",
            e[0].damping_ratio()
        );
    }

    /// Eigenvectors of a block-diagonal system with rows of wildly different scales satisfy
    /// J·x = μ·x to round-off, through the balancing and the back substitution.
    #[test]
    fn eigenvectors_satisfy_the_eigen_equation() {
        let h = 5e-5;
        let a = newmark_oscillator(2.0 * std::f64::consts::PI * 30.0, 0.02, h);
        let b = newmark_oscillator(2.0 * std::f64::consts::PI * 300.0, 0.1, h);
        let mut j = DMatrix::zeros(5, 5);
        j.view_mut((0, 0), (2, 2)).copy_from(&a);
        j.view_mut((2, 2), (2, 2)).copy_from(&b);
        j[(4, 4)] = 0.5;
        // Couple and rescale so that the Schur form is not block-diagonal already.
        j[(0, 3)] = 1e-3;
        j[(4, 1)] = 2e3;
        let s = DMatrix::from_diagonal(&DVector::from_vec(vec![1e-6, 1.0, 1e4, 1.0, 1e3]));
        let si = s.map(|v| if v != 0.0 { 1.0 / v } else { 0.0 });
        let j = &s * j * &si;
        let e = eigenpairs(&j, h, |_| true).unwrap();
        assert_eq!(e.len(), 5);
        let jc = j.map(|v| Complex::new(v, 0.0));
        for p in &e {
            let r = &jc * &p.vector - &p.vector * p.multiplier;
            assert!(r.norm() < 1e-9, "residual {} at {}", r.norm(), p.multiplier);
        }
    }
}

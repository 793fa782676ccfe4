//! Newton's method with a fixed iteration count on a residual the caller gives, with a
//! finite-difference tangent factored by [`super::lu`], a step limit, and a [`Held`] set
//! of unknowns kept at their start value.
//!
//! The physics stays with the caller: the residual closure, the tolerance, the step
//! limit's units. The count is fixed so the cost is the same every run; once the residual
//! is below the tolerance the factored tangent is reused, so the remaining iterations cost
//! one residual evaluation each.

/// Which unknowns [`solve`] holds at their start value: their residual is the force that
/// holds them, and the solve balances every other one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Held<const N: usize>(pub [bool; N]);

impl<const N: usize> Held<N> {
    /// Nothing held: the full equilibrium.
    pub const NONE: Self = Self([false; N]);

    /// `r` with the held components set to zero.
    pub fn free(&self, r: [f64; N]) -> [f64; N] {
        self.keep(r, false)
    }

    /// `r` with only the held components kept: the forces that hold them.
    pub fn holding(&self, r: [f64; N]) -> [f64; N] {
        self.keep(r, true)
    }

    fn keep(&self, mut r: [f64; N], held: bool) -> [f64; N] {
        for (x, &h) in r.iter_mut().zip(self.0.iter()) {
            if h != held {
                *x = 0.0;
            }
        }
        r
    }
}

/// Owned storage for the dense factorisation: the N × N tangent and its pivots (48 KB at
/// N = 78): embedded callers place it (static, heap) rather than on a small stack.
#[derive(Debug, Clone)]
pub struct Workspace<const N: usize> {
    matrix: [[f64; N]; N],
    pivots: [usize; N],
}

impl<const N: usize> Workspace<N> {
    /// A zeroed workspace.
    pub const fn new() -> Self {
        Self {
            matrix: [[0.0; N]; N],
            pivots: [0; N],
        }
    }
}

impl<const N: usize> Default for Workspace<N> {
    fn default() -> Self {
        Self::new()
    }
}

/// The settings of one solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Iterations, always all taken.
    pub iterations: usize,
    /// The largest component of one step, in the unknowns' units; a longer step is scaled
    /// down to it.
    pub max_step: f64,
    /// The central-difference step of the tangent, in the unknowns' units.
    pub jacobian_step: f64,
    /// The residual's largest component accepted at the end, in the residual's units.
    pub tolerance: f64,
}

/// Why [`solve`] failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Error {
    /// The regularised tangent is singular at this unknown (a NaN residual).
    Singular {
        /// The column whose pivot vanished.
        index: usize,
    },
    /// The residual after the last iteration exceeds the tolerance (or is NaN).
    NotConverged {
        /// Its largest component.
        residual: f64,
        /// Where.
        index: usize,
    },
}

/// Solves `residual(x) = 0` from `x0` with `held` unknowns kept at their start: Newton with
/// the tangent `−∂R/∂x` by central differences, regularised on its diagonal by
/// `1e-9·max |K_jj|` (directions that nothing holds have no stiffness), refactored while
/// the residual is above the tolerance. Returns the solution and its largest residual
/// component.
///
/// # Errors
///
/// [`Error::Singular`] if the regularised tangent is singular, [`Error::NotConverged`] if
/// the final residual exceeds `settings.tolerance`.
pub fn solve<const N: usize, F>(
    ws: &mut Workspace<N>,
    x0: [f64; N],
    held: &Held<N>,
    residual: F,
    settings: &Settings,
) -> Result<([f64; N], f64), Error>
where
    F: FnMut(&[f64; N]) -> [f64; N],
{
    let tolerance = settings.tolerance;
    // NOTE: a held unknown's residual is the force that holds it: it is not the solve's to
    // balance, so it is taken out before every use.
    let mut residual = free_part(held, residual);
    let mut x = x0;
    let mut factored = false;
    for _ in 0..settings.iterations {
        let r = residual(&x);
        let (size, _) = largest(&r);
        if !factored || size.is_nan() || size > tolerance {
            tangent(ws, &x, held, &mut residual, settings.jacobian_step)?;
            factored = true;
        }
        let mut dx = super::lu::solve(&ws.matrix, &ws.pivots, r);
        let (size, _) = largest(&dx);
        if size > settings.max_step {
            let scale = settings.max_step / size;
            for v in dx.iter_mut() {
                *v *= scale;
            }
        }
        for k in 0..N {
            x[k] += dx[k];
        }
    }
    let (worst, at) = largest(&residual(&x));
    if worst.is_nan() || worst > tolerance {
        return Err(Error::NotConverged {
            residual: worst,
            index: at,
        });
    }
    Ok((x, worst))
}

/// The regularised, factored tangent `−∂R/∂x` at `x` into `ws`.
fn tangent<const N: usize, F>(
    ws: &mut Workspace<N>,
    x: &[f64; N],
    held: &Held<N>,
    residual: &mut F,
    step: f64,
) -> Result<(), Error>
where
    F: FnMut(&[f64; N]) -> [f64; N],
{
    for j in 0..N {
        if held.0[j] {
            // NOTE: the held unknown's row is zero (its residual is taken out) and so is
            // its column: set to the identity, it keeps the unknown where it is.
            for (i, row) in ws.matrix.iter_mut().enumerate() {
                row[j] = if i == j { 1.0 } else { 0.0 };
            }
            continue;
        }
        let mut plus = *x;
        plus[j] += step;
        let mut minus = *x;
        minus[j] -= step;
        let (rp, rm) = (residual(&plus), residual(&minus));
        for i in 0..N {
            ws.matrix[i][j] = -(rp[i] - rm[i]) / (2.0 * step);
        }
    }
    let mut max_diag: f64 = 0.0;
    for (i, row) in ws.matrix.iter().enumerate() {
        max_diag = libm::fmax(max_diag, libm::fabs(row[i]));
    }
    // NOTE: directions that nothing holds have no stiffness; a relative 1e-9 on the
    // diagonal keeps the factorisation regular and slows the loaded directions by ~1e-7
    // per iteration.
    let eps = 1e-9 * max_diag;
    for (i, row) in ws.matrix.iter_mut().enumerate() {
        row[i] += eps;
    }
    super::lu::factor(&mut ws.matrix, &mut ws.pivots).map_err(|index| Error::Singular { index })
}

/// `residual` with the held components taken out.
fn free_part<'a, const N: usize, F>(
    held: &'a Held<N>,
    mut residual: F,
) -> impl FnMut(&[f64; N]) -> [f64; N] + 'a
where
    F: FnMut(&[f64; N]) -> [f64; N] + 'a,
{
    move |x| held.free(residual(x))
}

/// The largest magnitude in `x` and its index; a NaN counts as the largest.
pub fn largest<const N: usize>(x: &[f64; N]) -> (f64, usize) {
    let (mut worst, mut at) = (0.0, 0);
    for (k, v) in x.iter().enumerate() {
        if v.is_nan() {
            return (f64::NAN, k);
        }
        if libm::fabs(*v) > worst {
            worst = libm::fabs(*v);
            at = k;
        }
    }
    (worst, at)
}

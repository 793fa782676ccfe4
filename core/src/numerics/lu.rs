//! Dense LU factorisation with partial pivoting (Doolittle) and its solve, in place on
//! fixed-size arrays: no allocation, and the same operations in the same order on every
//! target.
//!
//! Hand-written, not nalgebra's `LU`: nalgebra pivots and eliminates in another order (it
//! scales by the pivot's reciprocal rather than dividing), and on 20 random 78 × 78 systems
//! (diagonally loaded, half with a zero leading entry) its solution differed from this one
//! in the last bits of 64 to 78 of the 78 components in every case. Newton's fixed point,
//! the static start and so every state hash would move.

/// In-place LU factorisation of `a` with partial pivoting (Doolittle, the row swaps
/// recorded in `pivots`).
///
/// # Errors
///
/// The column whose pivot is zero or NaN (a singular matrix, or a NaN in it).
pub fn factor<const N: usize>(a: &mut [[f64; N]; N], pivots: &mut [usize; N]) -> Result<(), usize> {
    for k in 0..N {
        let mut best = k;
        let mut best_abs = libm::fabs(a[k][k]);
        for (i, row) in a.iter().enumerate().skip(k + 1) {
            let v = libm::fabs(row[k]);
            if v > best_abs {
                best = i;
                best_abs = v;
            }
        }
        // NOTE: a NaN pivot (a NaN in the matrix) is singular too.
        if best_abs.is_nan() || best_abs <= 0.0 {
            return Err(k);
        }
        pivots[k] = best;
        a.swap(k, best);
        let pivot_row = a[k];
        for row in a.iter_mut().skip(k + 1) {
            let factor = row[k] / pivot_row[k];
            row[k] = factor;
            for c in (k + 1)..N {
                row[c] -= factor * pivot_row[c];
            }
        }
    }
    Ok(())
}

/// Solves `A x = b` with the factors of [`factor`].
pub fn solve<const N: usize>(lu: &[[f64; N]; N], pivots: &[usize; N], mut b: [f64; N]) -> [f64; N] {
    for (k, &p) in pivots.iter().enumerate() {
        b.swap(k, p);
    }
    for i in 0..N {
        let mut s = b[i];
        for j in 0..i {
            s -= lu[i][j] * b[j];
        }
        b[i] = s;
    }
    for i in (0..N).rev() {
        let mut s = b[i];
        for j in (i + 1)..N {
            s -= lu[i][j] * b[j];
        }
        b[i] = s / lu[i][i];
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_system_that_needs_row_swaps() {
        const N: usize = 78;
        let mut a = [[0.0; N]; N];
        for (i, row) in a.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                let gap = i.abs_diff(j);
                *x = 1.0 / (1.0 + gap as f64) + if i == j { 3.0 } else { 0.0 };
            }
        }
        // A zero leading entry needs a row swap.
        a[0][0] = 0.0;
        let x_true: [f64; N] = core::array::from_fn(|i| libm::sin(i as f64));
        let mut b = [0.0; N];
        for i in 0..N {
            b[i] = (0..N).map(|j| a[i][j] * x_true[j]).sum();
        }
        let mut piv = [0; N];
        factor(&mut a, &mut piv).unwrap();
        let x = solve(&a, &piv, b);
        for i in 0..N {
            assert!(
                libm::fabs(x[i] - x_true[i]) < 1e-12,
                "{i}: {} vs {}",
                x[i],
                x_true[i]
            );
        }
    }

    #[test]
    fn a_zero_column_is_singular() {
        let mut a = [[1.0, 0.0], [2.0, 0.0]];
        assert_eq!(factor(&mut a, &mut [0; 2]), Err(1));
    }
}

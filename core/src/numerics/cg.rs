//! Jacobi-preconditioned conjugate gradients for a symmetric positive definite K·x = f,
//! matrix-free: the caller gives K as a closure that applies it.

/// A fixed-size vector the solve works on, seen as one flat slice.
pub trait Vector: Copy {
    /// The coordinates, in a fixed order.
    fn as_slice(&self) -> &[f64];
    /// See [`Vector::as_slice`].
    fn as_mut_slice(&mut self) -> &mut [f64];
}

/// When the solve stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Iterations at most.
    pub max_iterations: usize,
    /// The residual ‖f − K·x‖ relative to ‖f‖ at which it stops (dimensionless).
    pub tolerance: f64,
}

/// The solution of K·x = `f` from x = 0, with `apply(p, out)` writing K·p into `out` and
/// `diagonal` the diagonal of K (the Jacobi preconditioner). Stops at the tolerance, after
/// `max_iterations`, or on a NaN residual; `zero` is the zero vector of `V`.
pub fn solve<V: Vector>(
    mut apply: impl FnMut(&V, &mut V),
    f: &V,
    diagonal: &V,
    zero: V,
    settings: &Settings,
) -> V {
    let mut x = zero;
    let mut r = *f;
    let mut z = hadamard_div(&r, diagonal);
    let mut p = z;
    let mut rz = dot(&r, &z);
    let f_norm = libm::sqrt(dot(f, f));
    let mut kp = zero;
    for _ in 0..settings.max_iterations {
        // NOTE: stops on a NaN too, rather than iterating on garbage.
        let residual = libm::sqrt(dot(&r, &r));
        if residual <= settings.tolerance * f_norm || residual.is_nan() {
            break;
        }
        apply(&p, &mut kp);
        let alpha = rz / dot(&p, &kp);
        axpy(&mut x, alpha, &p);
        axpy(&mut r, -alpha, &kp);
        z = hadamard_div(&r, diagonal);
        let rz_next = dot(&r, &z);
        let beta = rz_next / rz;
        rz = rz_next;
        for (pi, zi) in p.as_mut_slice().iter_mut().zip(z.as_slice()) {
            *pi = zi + beta * *pi;
        }
    }
    x
}

fn dot<V: Vector>(a: &V, b: &V) -> f64 {
    a.as_slice()
        .iter()
        .zip(b.as_slice())
        .map(|(x, y)| x * y)
        .sum()
}

fn axpy<V: Vector>(y: &mut V, alpha: f64, x: &V) {
    for (yi, xi) in y.as_mut_slice().iter_mut().zip(x.as_slice()) {
        *yi += alpha * xi;
    }
}

fn hadamard_div<V: Vector>(a: &V, d: &V) -> V {
    let mut out = *a;
    for (o, di) in out.as_mut_slice().iter_mut().zip(d.as_slice()) {
        *o /= di;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    impl Vector for [f64; 3] {
        fn as_slice(&self) -> &[f64] {
            self
        }
        fn as_mut_slice(&mut self) -> &mut [f64] {
            self
        }
    }

    #[test]
    fn solves_a_small_spd_system() {
        let k = [[4.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 2.0]];
        let x_true = [1.0, -2.0, 0.5];
        let apply = |p: &[f64; 3], out: &mut [f64; 3]| {
            for i in 0..3 {
                out[i] = (0..3).map(|j| k[i][j] * p[j]).sum();
            }
        };
        let mut f = [0.0; 3];
        apply(&x_true, &mut f);
        let settings = Settings {
            max_iterations: 10,
            tolerance: 1e-14,
        };
        let x = solve(apply, &f, &[4.0, 3.0, 2.0], [0.0; 3], &settings);
        for i in 0..3 {
            assert!((x[i] - x_true[i]).abs() < 1e-12, "{x:?}");
        }
    }
}

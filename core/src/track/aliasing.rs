//! The sine modes sampled at the sleepers: which modes alias onto the same sleeper pattern,
//! and the supports' matrix ΦᵀΦ in closed form.
//!
//! # Law
//!
//! A window of N bays has its sleepers at θⱼ = πj/N, j = 1 … N − 1 (θ = πξ/L), and
//! Φⱼₙ = sin(nθⱼ). With r = n mod 2N, sin(nθⱼ) = sin(rθⱼ) = σₙ·sin(pₙθⱼ), where
//!
//! ```text
//! 0 < r < N:       pₙ = r,        σₙ = +1
//! N < r < 2N:      pₙ = 2N − r,   σₙ = −1
//! r = 0 or r = N:  σₙ = 0         (a node at every sleeper: the pinned-pinned modes)
//! ```
//!
//! so column n of Φ is σₙ times the column of its *pattern* pₙ ∈ 1 … N − 1, and those N − 1
//! columns are orthogonal with squared norm N/2 (the discrete sine transform):
//!
//! ```text
//! (ΦᵀΦ)ₙₘ = (N/2)·σₙσₘ·[pₙ = pₘ],     (ΦᵀΦ x)ₙ = (N/2)·σₙ·X(pₙ),   X(p) = Σ_{pₘ = p} σₘ xₘ
//! ```
//!
//! the same structure as the alias count c_k of [`super::newmark`]. A support that is the
//! same at every sleeper acts as Φᵀ·k·Φ, so its generalised forces need one fold of the
//! modes onto their patterns and one unfold: O(n_m) instead of O(n_supports·n_m).
//!
//! # Rounding
//!
//! The identity is exact. The per-sleeper products (`ModalTrack::apply_stiffness`) use the
//! sampled shapes, whose recurrence carries errors of about n·2e-16, and so differ from
//! this form by rounding only (tested to 1e-12 of the largest force). X(p) adds the aliases
//! in mode order, a fixed order, the same on every target.

/// The sleeper pattern of mode `n` (1-based) in a window of `bays` bays: `(p, σ)` with p
/// the pattern's mode number (1 … bays − 1) and σ = ±1, or `None` for a mode with a node at
/// every sleeper (σ = 0).
pub const fn pattern(n: usize, bays: usize) -> Option<(usize, f64)> {
    let r = n % (2 * bays);
    if r == 0 || r == bays {
        None
    } else if r < bays {
        Some((r, 1.0))
    } else {
        Some((2 * bays - r, -1.0))
    }
}

/// `out[f][n] −= (ΦᵀΦ·x[f])[n]` for `F` fields at once, with Φ the sine modes at the
/// sleepers of a window of `bays` bays (module doc): the generalised forces of sleepers
/// that push back with `−(Φ·x[f])ⱼ` each. O(F·MODES).
///
/// The modes come in blocks of N − 1 between the pinned-pinned modes kN: block k (modes
/// kN + 1 … kN + N − 1) maps onto the patterns 1 … N − 1 in order with σ = +1 for even k,
/// and in reverse with σ = −1 for odd k. Fold and unfold run block by block over
/// contiguous slices (no per-mode `n mod 2N`, so they vectorise); each pattern still adds
/// its aliases in mode order, so the sums are those of the per-mode definition, bit for
/// bit.
#[inline]
pub fn subtract_sleeper_gram<const MODES: usize, const F: usize>(
    bays: usize,
    x: [&[f64; MODES]; F],
    out: [&mut [f64; MODES]; F],
) {
    // Modes 1 … N − 1 are their own patterns (σ = +1); only the higher ones alias.
    let own = bays.saturating_sub(1).min(MODES);
    let half_bays = bays as f64 / 2.0;
    for (x, out) in x.iter().zip(out) {
        let mut folded = [0.0; MODES];
        folded[..own].copy_from_slice(&x[..own]);
        for (k, start) in (bays..MODES).step_by(bays.max(1)).enumerate() {
            // Block k + 1: modes start + 1 … start + N − 1, at indices start … start + N − 2.
            let block = &x[start..(start + own).min(MODES)];
            let len = block.len();
            if k % 2 == 0 {
                // Odd block: patterns N − 1 down to N − len, σ = −1.
                for (f, xi) in folded[own - len..own].iter_mut().rev().zip(block) {
                    *f -= xi;
                }
            } else {
                for (f, xi) in folded[..len].iter_mut().zip(block) {
                    *f += xi;
                }
            }
        }
        // NOTE: (N/2)·X(p) once per pattern; the unfold subtracts it σ-signed (σ = −1
        // adds, which is the same bits as subtracting −(N/2)·X(p)).
        let mut scaled = [0.0; MODES];
        for (s, f) in scaled[..own].iter_mut().zip(&folded[..own]) {
            *s = half_bays * f;
        }
        for (o, s) in out[..own].iter_mut().zip(&scaled[..own]) {
            *o -= s;
        }
        for (k, start) in (bays..MODES).step_by(bays.max(1)).enumerate() {
            let block = &mut out[start..(start + own).min(MODES)];
            let len = block.len();
            if k % 2 == 0 {
                for (o, s) in block.iter_mut().zip(scaled[own - len..own].iter().rev()) {
                    *o += s;
                }
            } else {
                for (o, s) in block.iter_mut().zip(&scaled[..len]) {
                    *o -= s;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn patterns_repeat_every_two_windows_and_mirror_about_each() {
        // N = 30 (the paper's window), 32 modes: 31 and 32 alias onto 29 and 28.
        assert_eq!(pattern(1, 30), Some((1, 1.0)));
        assert_eq!(pattern(29, 30), Some((29, 1.0)));
        assert_eq!(pattern(30, 30), None);
        assert_eq!(pattern(31, 30), Some((29, -1.0)));
        assert_eq!(pattern(32, 30), Some((28, -1.0)));
        assert_eq!(pattern(60, 30), None);
        assert_eq!(pattern(61, 30), Some((1, 1.0)));
        for n in 1..200 {
            if let Some((p, s)) = pattern(n, 7) {
                for j in 1..7 {
                    let theta = PI * j as f64 / 7.0;
                    let (a, b) = (libm::sin(n as f64 * theta), s * libm::sin(p as f64 * theta));
                    assert!((a - b).abs() < 1e-12, "n {n} j {j}");
                }
            } else {
                assert!(libm::sin(n as f64 * PI / 7.0).abs() < 1e-12, "n {n}");
            }
        }
    }

    #[test]
    fn gram_matches_the_per_sleeper_products() {
        // 5 bays, 23 modes: several periods of 2N, the pinned-pinned modes 5, 10, 15, 20.
        const M: usize = 23;
        let bays = 5;
        let x: [[f64; M]; 2] = [
            core::array::from_fn(|n| libm::cos(0.7 * n as f64) / (n + 1) as f64),
            core::array::from_fn(|n| libm::sin(1.3 * n as f64 + 0.2)),
        ];
        let mut expected = [[1.0; M]; 2];
        for (xf, ef) in x.iter().zip(expected.iter_mut()) {
            for j in 1..bays {
                let phi: [f64; M] =
                    core::array::from_fn(|n| libm::sin((n + 1) as f64 * PI * j as f64 / 5.0));
                let at_sleeper: f64 = xf.iter().zip(&phi).map(|(a, b)| a * b).sum();
                for (e, p) in ef.iter_mut().zip(&phi) {
                    *e -= at_sleeper * p;
                }
            }
        }
        let mut got = [[1.0; M]; 2];
        let [g0, g1] = &mut got;
        subtract_sleeper_gram(bays, [&x[0], &x[1]], [g0, g1]);
        for (e, g) in expected.iter().flatten().zip(got.iter().flatten()) {
            assert!((e - g).abs() < 1e-13, "{e} vs {g}");
        }
        // A pinned-pinned mode feels no sleeper.
        assert_eq!(got[0][4], 1.0);
    }
}

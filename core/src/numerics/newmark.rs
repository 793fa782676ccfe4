//! Newmark's average-acceleration constants, shared by the wagon's and the track's
//! integrator (docs/models.md §6).
//!
//! With β = ¼ and γ = ½ the predictor and corrector of one step h are
//!
//! ```text
//! predict   ũ = uₙ + h vₙ + h²(½ − β) aₙ,   ṽ = vₙ + h(1 − γ) aₙ
//! correct   uₙ₊₁ = ũ + βh² aₙ₊₁,           vₙ₊₁ = ṽ + γh aₙ₊₁
//! ```
//!
//! the trapezoidal rule: second order, no numerical damping, unconditionally stable for
//! the implicit part. The callers keep their own loops: the wagon's over a flat array, the
//! track's per mode.

/// Newmark β, dimensionless: ¼, average acceleration.
pub const BETA: f64 = 0.25;

/// Newmark γ, dimensionless: ½, average acceleration (no numerical damping).
pub const GAMMA: f64 = 0.5;

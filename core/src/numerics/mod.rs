//! The numerical methods the laws and the simulation share, apart from any physics: the
//! Newmark average-acceleration constants, a fixed-count Newton method with its dense LU
//! solve, matrix-free conjugate gradients, and small helpers.
//!
//! - [`newmark`]: β and γ of average acceleration, for the wagon's and the track's step;
//! - [`newton`]: a fixed-count Newton method on a caller's residual closure, with a held
//!   set of unknowns (the wagon's static equilibrium, `crate::wagon::statics`);
//! - [`lu`]: dense LU with partial pivoting on fixed-size arrays, Newton's linear solve;
//! - [`cg`]: Jacobi-preconditioned conjugate gradients, matrix-free through a closure (the
//!   rails' static deflection, `crate::sim`);
//! - [`norm2`]: √(x² + y²) on the step path.
//!
//! Everything is generic over sizes and pure: the physics is the caller's, passed in as
//! closures. Each method does the same operations in the same order on every target, so
//! results are bit-identical across them.

pub mod cg;
pub mod lu;
pub mod newmark;
pub mod newton;

/// `√(x² + y²)` as `sqrt(x·x + y·y)`, not `hypot`: the values on the step path (forces,
/// creepages, displacements) are far from overflow and underflow, and libm's scaled
/// `hypot` costs several times as much there (4.5 % of a whole step when the creep forces
/// used it).
#[inline(always)]
pub fn norm2(x: f64, y: f64) -> f64 {
    libm::sqrt(x * x + y * y)
}

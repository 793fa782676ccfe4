//! Analyses of the 78-DOF wagon that need dense linear algebra: the static wheel loads and
//! the linearised modes about the static equilibrium.
//!
//! Core keeps the wagon allocation-free and matrix-free ([`railslip_core::wagon`]); here the
//! element forces are differentiated numerically into dense nalgebra matrices
//! ([`linear`]) and solved with std ([`modes`]).
//!
//! - [`statics`]: wheel loads, total weight and imbalance from core's static equilibrium;
//! - [`linear`]: the linearised wagon on rigid rails: M (diagonal), K and C by central
//!   differences of `element_forces`, plus the linearised contacts;
//! - [`modes`]: undamped modes, modal damping ratios, and the named modes identified by
//!   modal participation.

pub mod linear;
pub mod modes;
pub mod statics;

pub use self::linear::{LinearWagon, WedgeLinearisation, linearise};
pub use self::modes::{MODE_NAMES, ModeSet, WagonMode, wagon_modes};
pub use self::statics::{StaticsSummary, wagon_statics};

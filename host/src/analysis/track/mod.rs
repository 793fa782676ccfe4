//! Analyses of the modal track that need dense linear algebra: natural frequencies and the
//! pinned-pinned modes, point receptance, static deflection.
//!
//! Core keeps the step matrix-free and allocation-free; here its structure (per-mode beam
//! blocks, mode shapes at the sleepers, support constants) is copied into nalgebra matrices
//! ([`model`]) and solved with std. One rail at a time: in a one-layer track the rails are
//! identical and uncoupled.
//!
//! - [`eigen`]: undamped modes, and the pinned-pinned modes identified from their shapes;
//! - [`receptance`](mod@receptance): H(ω) at a point by the Woodbury identity, and the static deflection;
//! - [`sizes`]: the (modes, bays) pairs the host instantiates.

pub mod eigen;
pub mod model;
pub mod receptance;
pub mod sizes;

pub use self::eigen::{Modes, PinnedPinned, natural_modes, pinned_pinned, torsion_pinned_pinned};
pub use self::model::{Coefficient, Direction, TrackModel};
pub use self::receptance::{Position, receptance, static_deflection, static_solution};
pub use self::sizes::{
    DEFAULT_BAYS, DEFAULT_MODES, SUPPORTED_BAYS, SUPPORTED_MODES, TrackModelError, build_model,
};

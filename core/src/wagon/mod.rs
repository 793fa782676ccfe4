//! The three-piece-bogie wagon: bodies, degrees of freedom, the elements that connect them,
//! the loads on them and their static equilibrium.
//!
//! - [`dof`]: the 78-DOF map (car body 6, two bolsters 6 each, four side frames 6 each, four
//!   wheelsets 3 translations each, eight wheels 3 rotations each), the one map from DOF
//!   name to index, with the id newtypes;
//! - [`assembly`]: every connection element placed between its bodies and turned into
//!   generalised forces on the 78 DOFs ([`element_forces`]), with the friction state
//!   ([`ElementState`]) and the flexible axles;
//! - [`frames`]: each body's local track frame on the alignment, and the offsets between
//!   connected frames that make the car body turn against the bogies on a curve;
//! - [`body_loads`](mod@body_loads): gravity and the centrifugal load in each canted frame, the wheels'
//!   gyroscopic moments, and the diagonal mass matrix;
//! - [`statics`]: the static equilibrium on straight level track and the static wheel loads;
//! - [`elements`]: the connection elements themselves, each a small pure force law with its
//!   own parameters, state and tests.
//!
//! - `params`: the wagon's inputs as plain `Copy` data with provenance-documented defaults
//!   ([`WagonParams`], loaded and tare), each element's own parameters beside its law in
//!   [`elements`].
//!
//! Everything here is a *law* in the
//! sense of the style guide: plain `Copy` inputs in, forces and a new element state out. The
//! simulation (`sim/`) owns the state between steps and calls the laws in a fixed order:
//! frames → element forces (+ body loads, gyroscopic loads, contact forces) → solve.
//!
//! # Example
//!
//! ```
//! use railslip_core::wagon::WagonParams;
//! use railslip_core::wagon::{ElementState, element_forces, statics};
//! use railslip_core::wagon::body_loads::body_loads;
//! use railslip_core::wagon::frames::{BodyFrames, FrameOffsets};
//! let p = WagonParams::loaded();
//! let eq = statics::static_equilibrium(&p)?;
//! // At the equilibrium the elements hold every body above the wheelsets against gravity.
//! let (f, _) = element_forces(&p, &eq.q, &[0.0; 78], &FrameOffsets::ZERO, &eq.state);
//! let g = body_loads(&p, &BodyFrames::straight(&p.geometry, 0.0));
//! assert!((f[2] + g[2]).abs() < 1e-6 * p.total_weight_n()); // car body, z
//! # Ok::<(), railslip_core::wagon::statics::StaticsError>(())
//! ```

pub mod assembly;
pub mod body_loads;
pub mod dof;
pub mod elements;
pub mod frames;
mod joint;
mod params;
pub mod statics;

pub use self::assembly::{ElementState, Generalized, element_forces};
pub use self::body_loads::{body_loads, gyroscopic_loads, mass_diagonal};
pub use self::dof::WAGON_DOF;
pub use self::elements::centre_bowl::CALIBRATED_CENTRE_BOWL_MU;
pub use self::elements::wedge::CALIBRATED_WEDGE_MU;
pub use self::frames::{BodyFrames, FrameOffsets, WagonFrames, wagon_frames};
pub use self::params::{BodyParams, GeometryParams, WagonParams, WheelsetParams};
pub use self::statics::{StaticEquilibrium, StaticsError, static_equilibrium, static_wheel_loads};

//! Model inputs: plain `Copy` data in SI units, each set with documented defaults and a
//! `validate()` that names the first bad field.
//!
//! These are the values a scenario file fills in and `Simulation::new` checks once; the laws
//! and the assembly take them by reference and rely on that check. Every default carries its
//! provenance: a `docs/parameters.md` or `docs/models.md` section, or "calibrated: why" where no public number
//! exists.
//!
//! - [`WagonParams`]: the 26.5 t-axle-load narrow-gauge coal wagon with three-piece bogies:
//!   masses, inertias, geometry, the connection elements' parameters and the flexible axle,
//!   loaded and tare.

mod wagon;

pub use self::wagon::{
    BodyParams, CALIBRATED_CENTRE_BOWL_MU, CALIBRATED_WEDGE_MU, GeometryParams, WagonParams,
    WheelsetParams,
};

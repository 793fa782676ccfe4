//! Connection elements of the three-piece bogie: the force laws between the bodies.
//!
//! | element | between | law |
//! |---|---|---|
//! | [`spring_slider`] | (building block) | tangential spring in series with a Coulomb slider, 1-D and planar |
//! | [`primary`] | wheelset → side frame | linear bearing adapter, 5 directions, stiffness + damping |
//! | [`spring_nest`] | side frame → bolster | compression-only coil nest, vertical + shear |
//! | [`wedge`] | side frame → bolster | spring-loaded (variable-damping) friction wedge |
//! | [`centre_bowl`] | bolster → car body | four compression-only rim points with planar friction, rim stop |
//! | [`side_bearing`] | bolster → car body | constant-contact side bearers: preloaded compression-only springs |
//!
//! [`motion`] holds the small-rotation relative kinematics and the load type shared by the
//! rigid elements; [`static_load`] holds the static loads that the load-dependent defaults
//! (preloads) are balanced for, loaded and tare; [`stored_energy`] holds the potentials
//! behind each element's `stored_energy_j`, the elastic energy of the energy balance.
//!
//! # Conventions (all elements)
//!
//! - **Frame.** Each element works in its own right-handed frame: x longitudinal (forward),
//!   y lateral (to the left), z vertical (up), unless its module says otherwise (the wedge
//!   measures x along the column normal). The assembly rotates element frames into body
//!   frames; within the small-angle model of the wagon these frames are the local track
//!   frame.
//! - **Which body.** Every element joins a *lower* body A (closer to the rails) and an
//!   *upper* body B. Inputs are the displacement and velocity of B *relative to* A at the
//!   element's reference point, measured from the **nominal position**: the static
//!   equilibrium on straight level track. Outputs are the load the element applies **to B**;
//!   A receives exactly the opposite load at the same point, so every element is reciprocal
//!   by construction and can neither create nor destroy momentum.
//! - **Preloads.** Compression-only elements carry their static load as a preload at the
//!   nominal position, `F = max(0, P + k·δ)` with δ the compression from nominal. This is
//!   the same law as compression-only about the free length (free-length compression
//!   `P/k`), written so that the nominal position is an exact equilibrium when the preloads
//!   match the weights ([`static_load::StaticBasis`]) and a run can start at t = 0 without a
//!   start-up transient.
//! - **Friction.** Every friction contact is a deterministic elasto-plastic spring–slider
//!   ([`spring_slider`]) whose slider position is a plain `Copy` state owned by the caller.
//!   No law switches on the sign of a velocity, which chatters at a fixed step.
//! - **Purity.** Laws take `&self`, the old state and the kinematics, and return the load
//!   and the new state. No allocation, no panics, `libm` for every transcendental function.
//!   A NaN that reaches a force comes out as a NaN force, never clamped to a finite one. An
//!   element out of contact returns zero whatever its tangential inputs, so NaN detection
//!   belongs to the step guard, which checks the state itself.
//! - **Parameters.** Each element has a `Params` plain `Copy` struct with `Default` (every
//!   field documented with unit, sign, default and provenance) and `validate()`, which
//!   rejects a bad field with a [`ParamError`](crate::ParamError) that names it, e.g.
//!   `wedge.angle_rad`. Laws assume validated parameters; with unvalidated ones they still
//!   do not panic, but their results are meaningless.
//!
//! Provenance tags in the field docs refer to `docs/parameters.md` sections (§1.1 Barber-truck
//! model values, §1.2 suggested narrow-gauge defaults, §8 checks); "calibrated: …" says why
//! railslip chose a value where no public number exists.

pub mod centre_bowl;
pub mod motion;
pub mod primary;
pub mod side_bearing;
pub mod spring_nest;
pub mod spring_slider;
pub mod static_load;
pub mod stored_energy;
pub mod wedge;

//! # railslip-core
//!
//! The deterministic, `no_std`, allocation-free heart of railslip: a wagon–track model that
//! shows when a freight wheel stick-slips on a curved rail, and at which frequency.
//!
//! ## Modules, and what each owns
//!
//! - [`alignment`]: the track's plan and cant against distance (tangent → clothoid → arc →
//!   clothoid → tangent), the curve balance at a speed, and the curve's parameters.
//! - [`contact`]: the wheel–rail contact laws. Hertz normal contact ([`contact::hertz`]),
//!   Kalker's linear creep coefficients ([`contact::kalker`]), Johnson–Vermeulen saturation
//!   ([`contact::saturation`]), the stick–slip state machine ([`contact::stick_slip`]), the
//!   fixed-size contact-geometry table the host builds from profiles ([`contact::table`]),
//!   the per-node Hertz and Kalker constants kept beside it ([`contact::node_laws`]), and one
//!   wheel's contact on its rail from creepages to forces ([`contact::wheel`], reporting
//!   [`contact::output`]).
//! - [`track`]: two Timoshenko rails on discrete sleeper supports, as a moving window of
//!   Fourier modes, with the track's parameters.
//! - [`wagon`]: the three-piece-bogie wagon, 78 DOF: its bodies, frames and connection
//!   elements ([`wagon::elements`]: bearing adapters, spring nests, friction wedges, centre
//!   bowls and side bearings, with friction as elasto-plastic spring–sliders, each with its
//!   own parameters), the loads on them, the static equilibrium, and the wagon's parameter
//!   set with provenance-documented defaults ([`wagon::WagonParams`], loaded and tare).
//! - [`sim`]: the coupled simulation, which owns the state and advances wagon, rails and
//!   contacts by one fixed step h in a fixed order; its parameters, outputs, energy, state
//!   hash, stability checks, static start and snapshots.
//! - [`numerics`]: the methods apart from any physics: Newmark's constants, a fixed-count
//!   Newton method with dense LU, matrix-free conjugate gradients, and `√(x² + y²)`.
//! - `side`, re-exported as [`Side`]: left or right, the one side concept of wheels, side
//!   frames and rails.
//! - `error`, re-exported as [`ParamError`], [`ValidRange`], [`Short`]: the typed parameter
//!   error every module returns, the valid range it names and a short number format.
//! - `fmt`: the logging macros, through `defmt` or `log` as the features say, or nothing.
//!
//! Laws are pure functions of their inputs: no state, no I/O, no clock. Parameters are plain
//! `Copy` data in SI units and are validated once, with a typed [`ParamError`] naming the
//! quantity and the bad value.
//!
//! ## Contracts
//!
//! - **Units.** SI everywhere; every dimensional name carries its unit suffix (`_m`, `_n`,
//!   `_pa`, `_rad`, …). Dimensionless values say so in their docs.
//! - **Determinism.** Every transcendental function comes from `libm`, never from the
//!   platform. There are no hash maps, no parallel reductions and no address-dependent data,
//!   so the same inputs give the same bits on x86_64, aarch64 and thumbv7em.
//! - **No panics on validated input.** Fallible constructors return typed errors; code on
//!   the step path relies on what they checked.
#![cfg_attr(not(test), no_std)]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    deny(
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::panic,
        clippy::todo,
        clippy::unimplemented
    )
)]

// NOTE: must come first so that the logging macros are visible to the modules below.
#[macro_use]
mod fmt;

pub mod alignment;
pub mod contact;
mod error;
pub mod numerics;
mod side;
pub mod sim;
pub mod track;
pub mod wagon;

pub use error::{ParamError, Short, ValidRange};
pub use side::Side;

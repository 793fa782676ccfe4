//! # railslip-core
//!
//! The deterministic, `no_std`, allocation-free heart of railslip: a wagon–track model that
//! shows when a freight wheel stick-slips on a curved rail, and at which frequency.
//!
//! ## Layers, top down
//!
//! - [`alignment`]: the track's plan and cant against distance (tangent → clothoid → arc →
//!   clothoid → tangent), and the curve balance at a speed.
//! - [`contact`]: the wheel–rail contact laws. Hertz normal contact ([`contact::hertz`]),
//!   Kalker's linear creep coefficients ([`contact::kalker`]), Johnson–Vermeulen saturation
//!   ([`contact::saturation`]), the stick–slip state machine ([`contact::stick_slip`]) and
//!   the fixed-size contact-geometry table the host builds from profiles
//!   ([`contact::table`]).
//! - [`track`]: two Timoshenko rails on discrete sleeper supports, as a moving window of
//!   Fourier modes.
//! - [`wagon`]: the three-piece-bogie wagon, 78 DOF: its bodies, frames and connection
//!   elements ([`wagon::elements`]: bearing adapters, spring nests, friction wedges, centre
//!   bowls and side bearings, with friction as elasto-plastic spring–sliders).
//! - [`params`]: the wagon's inputs as plain `Copy` data with provenance-documented
//!   defaults ([`params::WagonParams`], loaded and tare); the track's and the simulation's
//!   live beside their models ([`track`], [`sim`]).
//! - [`sim`]: the coupled simulation, which owns the state and advances wagon, rails and
//!   contacts by one fixed step h; its outputs, energy, state hash and snapshots.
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
pub mod params;
pub mod sim;
pub mod track;
pub mod wagon;

pub use error::{ParamError, Short, ValidRange};

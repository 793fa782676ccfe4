#![doc = include_str!("../README.md")]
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

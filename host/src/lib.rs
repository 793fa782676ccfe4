//! # railslip (host library)
//!
//! Everything the `railslip` CLI does is a public function here, so that tests call the
//! same code the user runs. All I/O, parsing, clocks and threads live in this crate; the
//! physics lives in [`railslip_core`].
//!
//! Data flows one way: a scenario ([`scenario`]) gives the parameters and the contact
//! table ([`contact_table`]); [`plant`] builds the simulation at its mode count; [`run`],
//! [`sweep`], [`converge`], [`report`] and [`modes`] drive it and analyse what it outputs
//! ([`analysis`], [`track_analysis`], [`wagon_analysis`]); [`plots`] and the files are the
//! sinks. [`hil`] serves the plant on CAN in real time ([`realtime`], [`wakeup`],
//! [`budget`]); [`fmu`] packages it for FMI importers. [`cli`] holds the argument structure
//! and the command handlers, [`error`] the error type (file, line and key), [`limits`] the
//! resource limits on input, and [`atomic_write`], [`snapshot_file`], [`parallel`] and
//! [`show`] the shared plumbing.

pub mod analysis;
pub mod atomic_write;
pub mod budget;
pub mod cli;
pub mod contact_table;
pub mod converge;
pub mod error;
pub mod fmu;
pub mod hil;
pub mod limits;
pub mod modes;
pub mod parallel;
pub mod plant;
pub mod plots;
pub mod realtime;
pub mod report;
pub mod run;
pub mod scenario;
pub mod show;
pub mod snapshot_file;
pub mod sweep;
pub mod track_analysis;
pub mod wagon_analysis;
pub mod wakeup;

pub use error::HostError;

#![doc = include_str!("../README.md")]
//!
//! ## Modules, by what they own
//!
//! Inputs:
//! - [`scenario`]: scenario files and the built-in paper cases, parsed into core's
//!   parameters, with file, line and key in every error; the default resolution and the
//!   convergence study's recorded verdicts.
//! - [`contact_table`]: wheel and rail profiles, and the contact-geometry table built from
//!   them for core (and its on-disk cache).
//! - [`limits`]: the resource limits on what input may ask for, and reading input files
//!   within them.
//!
//! The plant:
//! - [`plant`]: the seam to core: any [`Simulation`](railslip_core::sim::Simulation) size
//!   behind one object-safe trait.
//!
//! Drivers (each steps the plant for one command):
//! - [`run`]: one run over the curve: per-step wheel statistics, the decimated time series
//!   and the summary.
//! - [`sweep`]: parametric sweeps, resumable, shardable and merged.
//! - [`converge`]: the convergence study over modes and time steps.
//! - [`report`]: every paper scenario run, the paper's findings as checks on their
//!   summaries, and the Markdown report.
//! - [`modes`]: the coupled model linearised about a running state, and its modes.
//!
//! Analysis:
//! - [`analysis`]: spectra, stick–slip counting, per-wheel statistics, and the dense
//!   linear algebra of the track and the wagon.
//!
//! The bus and real time:
//! - [`hil`]: the plant on a CAN bus, in real time or in lockstep.
//! - [`rig`]: the test-rig side of the bus: a minimal rig peer for rehearsal.
//! - [`realtime`]: the real-time settings of the plant's thread (priority, CPU, mlock).
//! - [`budget`]: the per-step time budget of `railslip budget`.
//! - [`wakeup`]: the machine's own wake-up latency at the step period.
//!
//! Sinks:
//! - [`plots`]: the figures of `railslip run` (SVG and PNG).
//! - [`fmu`]: the plant packaged as an FMI 3.0 co-simulation FMU.
//! - [`io`]: file-system transactions (a file or a directory written whole or not at all)
//!   and the snapshot, frame-log and candump file formats.
//!
//! The command line and shared plumbing:
//! - [`cli`]: the argument structure and one handler per command.
//! - [`error`]: [`HostError`], what a command fails with, and its exit code.
//! - [`parallel`]: the worker pool of sweeps and the report.
//! - [`panic_guard`]: third-party calls that can panic on hostile input, made refusals.
//! - [`show`]: how numbers and input appear in messages (one short line).
//! - [`tools`]: design tools that generated shipped files (the constructed profiles).

pub mod analysis;
pub mod budget;
pub mod cli;
pub mod contact_table;
pub mod converge;
pub mod error;
pub mod fmu;
pub mod hil;
pub mod io;
pub mod limits;
pub mod modes;
pub mod panic_guard;
pub mod parallel;
pub mod plant;
pub mod plots;
pub mod realtime;
pub mod report;
pub mod rig;
pub mod run;
pub mod scenario;
pub mod show;
pub mod sweep;
pub mod tools;
pub mod wakeup;

pub use error::HostError;

//! # railslip (host library)
//!
//! Everything the `railslip` CLI does is a public function here, so that tests call the
//! same code the user runs. All I/O, parsing, clocks and threads live in this crate; the
//! physics lives in [`railslip_core`].
//!
//! - [`cli`]: the argument structure and the command handlers;
//! - [`contact_table`]: wheel and rail profiles, and the contact-geometry tables built from
//!   them for core;
//! - [`error`]: the host error type, which carries file, line and key;
//! - [`realtime`]: SCHED_FIFO, CPU affinity and locked memory for `hil` and `budget`.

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

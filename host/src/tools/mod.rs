//! Design tools: code that made the files railslip ships, kept so they can be regenerated
//! and checked, and never called by a command.
//!
//! - [`profile_design`]: the generator of the constructed wheel and rail profiles in
//!   `host/profiles/`.

pub mod profile_design;

//! The check itself, the same on every architecture: decode the embedded contact table,
//! build the paper model at its production size, step it and print the state hash at
//! each checkpoint.
//!
//! The configuration is `SimParams::paper_240m()` with the shipped `new` wheel on the
//! `default` rail, at [`MODES`] = 32 modes over 30 bays: the production size
//! itself (`PaperSim`). No smaller size is possible without changing the model: a window must hold the
//! wagon's 11.7 m of wheelsets plus the jump and margins (29 bays or more at 0.685 m), and
//! the modes must resolve every bay (`MODES` ≥ bays). It fits the board: the simulation is
//! about 117 KiB of the AN386's 4 MiB of data RAM (the `info` line prints the exact size).
//! What is reduced is the run: [`CHECKPOINTS`] ends at 3 000 steps (0.3 s, 4.2 m, past
//! the first window jump at about 2 000), because f64 is soft-float on a Cortex-M4F and
//! qemu emulates it instruction by instruction (about 6 ms a step).
//!
//! The table cannot be built here (the builder is host code). `contact_table.postcard` is
//! the host-built table as postcard bytes; the test `tests/tests/firmware_table.rs` checks
//! it equals what the host builds now, and rewrites it under `RAILSLIP_BLESS=1`.

use core::fmt::Arguments;

use railslip_core::contact::table::ContactTable;
use railslip_core::sim::{SimParams, Simulation};

/// Modes per rail field of the checked simulation (as `PaperSim`).
pub const MODES: usize = 32;

/// Sleepers in its window (as `PaperSim`: 30 bays).
pub const SUPPORTS: usize = 29;

/// The checked simulation.
type Checked = Simulation<MODES, SUPPORTS>;

/// Step counts at which the hash is printed; the last is the run's length.
pub const CHECKPOINTS: [u64; 6] = [0, 1, 10, 100, 1000, 3000];

/// The host-built contact table (new wheel, default rail), postcard bytes.
static TABLE: &[u8] = include_bytes!("../contact_table.postcard");

/// Runs the check, printing through `print`: `info …` lines (which may differ between
/// architectures, such as sizes) and `config …`/`step N hash …` lines (which must not).
/// `Err` after printing an `error:` line.
pub fn run(print: &mut impl FnMut(Arguments<'_>)) -> Result<(), ()> {
    let table: ContactTable = postcard::from_bytes(TABLE).map_err(|e| {
        print(format_args!(
            "error: the embedded contact table does not decode: {e}"
        ));
    })?;
    print(format_args!(
        "info Simulation<{MODES}, {SUPPORTS}>: {} bytes; ContactTable: {} bytes",
        core::mem::size_of::<Checked>(),
        core::mem::size_of::<ContactTable>()
    ));
    let mut sim = Checked::new(SimParams::paper_240m(), &table).map_err(|e| {
        print(format_args!("error: Simulation::new: {e}"));
    })?;
    print(format_args!("config {:#018x}", sim.config_hash()));
    for target in CHECKPOINTS {
        while sim.state().step < target {
            sim.step().map_err(|e| print(format_args!("error: {e}")))?;
        }
        print(format_args!(
            "step {target} hash {:#018x}",
            sim.state_hash()
        ));
    }
    print(format_args!(
        "info window jumps: {}",
        sim.track().state().jumps
    ));
    Ok(())
}

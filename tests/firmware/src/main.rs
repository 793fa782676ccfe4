//! railslip's cross-architecture determinism check (issue 7). It runs the paper model for a
//! fixed number of steps and prints the state hash at checkpoints ([`check`]).
//!
//! Built for `thumbv7em-none-eabihf` it is bare-metal firmware for the Arm MPS2 AN386
//! board (Cortex-M4F; [`cortex_m`]) that qemu-system-arm runs, printing over semihosting:
//! `no_std`, `no_main`, no allocator. Built for the host it prints the same lines through
//! std: the reference. `scripts/firmware-hash` runs both and compares the `step` lines.
#![cfg_attr(target_os = "none", no_std, no_main)]

mod check;
#[cfg(target_os = "none")]
mod cortex_m;

/// The host build: the reference lines on stdout, exit status 1 on failure.
#[cfg(not(target_os = "none"))]
fn main() -> std::process::ExitCode {
    let mut print = |line: core::fmt::Arguments<'_>| println!("{line}");
    match check::run(&mut print) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(()) => std::process::ExitCode::FAILURE,
    }
}

//! Bounded stack: `step()` runs on a thread whose whole stack is
//! [`STEP_STACK_BYTES`] = 64 KiB, for every valid mode count from 32 to 512 over the
//! production 30-bay window, with the simulation itself boxed on the heap. The sizes of
//! `Simulation<M, 29>` are printed (`cargo test -p railslip-tests --test stack --
//! --nocapture`) and checked to grow by exactly what the track and its reset copy need per
//! mode, over a fixed wagon, table and output part. (16 modes cannot resolve 30 bays: `new()` refuses
//! it with `TooFewModes`, so it has a size but no run.)
//!
//! 64 KiB is the bound for a debug build (opt-level 1, the test profile); a release step
//! needs less. Construction (`new()`, the static equilibrium) is not bounded here: it runs
//! once, before the real-time loop, on the caller's ordinary stack.

use railslip_core::contact::table::ContactTable;
use railslip_core::sim::{SimParams, Simulation};

/// The stack the stepping thread gets, bytes.
const STEP_STACK_BYTES: usize = 64 * 1024;

/// The stack construction gets, bytes: unbounded work done once, before any real-time loop.
const CONSTRUCTION_STACK_BYTES: usize = 32 * 1024 * 1024;

fn table() -> ContactTable {
    railslip_tests::contact_table("new")
}

/// The paper case at M modes, with h = 1e-4 s·√(32/M): `new()` checks the explicit
/// contact coupling against the rail's modal mass per mode, ρA·L_w/M, so h·ω grows as √M
/// and above 32 modes the production step is refused. The step's work, and so its stack,
/// does not depend on h.
fn params(modes: usize) -> SimParams {
    let mut p = SimParams::paper_240m();
    p.step_s *= (32.0 / modes as f64).sqrt();
    p
}

/// Builds `Simulation<M, 29>` on a roomy thread, then steps it on a 64 KiB one until past
/// the first window jump (whose projection is the step's largest stack user), 2 000 steps
/// at least.
fn steps_on_a_small_stack<const M: usize>(table: &ContactTable) -> usize {
    let size = size_of::<Simulation<M, 29>>();
    println!("size_of::<Simulation<{M}, 29>>() = {size} bytes");
    let table = table.clone();
    // NOTE: `new()` builds the struct (342 KiB at 256 modes) and the equilibrium's work on
    // the stack before the box takes it: a roomy thread of its own, not the test's 2 MiB.
    let mut sim = std::thread::Builder::new()
        .stack_size(CONSTRUCTION_STACK_BYTES)
        .spawn(move || Box::new(Simulation::<M, 29>::new(params(M), &table).expect("sim")))
        .expect("spawn")
        .join()
        .expect("construction thread");
    let jumps = std::thread::Builder::new()
        .name(format!("step-{M}"))
        .stack_size(STEP_STACK_BYTES)
        .spawn(move || {
            // NOTE: bounded: the first jump comes after 2.7 m, 5 600 steps at 256 modes and
            // 7 900 at 512.
            for _ in 0..20_000 {
                sim.step().expect("step");
                if sim.track().state().jumps > 0 && sim.state().step >= 2_000 {
                    break;
                }
            }
            sim.track().state().jumps
        })
        .expect("spawn")
        .join()
        .expect("stepping thread");
    assert!(jumps >= 1, "{M} modes: the run crossed a window jump");
    size
}

#[test]
fn step_runs_in_64_kib_of_stack_from_32_to_512_modes() {
    let t = table();
    println!(
        "size_of::<Simulation<16, 29>>() = {} bytes (not a valid configuration)",
        size_of::<Simulation<16, 29>>()
    );
    let sizes = [
        (32, steps_on_a_small_stack::<32>(&t)),
        (64, steps_on_a_small_stack::<64>(&t)),
        (128, steps_on_a_small_stack::<128>(&t)),
        (256, steps_on_a_small_stack::<256>(&t)),
        (512, steps_on_a_small_stack::<512>(&t)),
    ];
    // Per mode: the track's 8·(SUPPORTS + 65) bytes (core/src/track/modal_track/mod.rs)
    // and the reset copy of its state (q, q̇, q̈: 3 × 10 f64), 992 bytes; all else (wagon,
    // contact table, output) is fixed.
    let per_mode = 8 * (29 + 65) + 3 * 10 * 8;
    let fixed = sizes[0].1 - per_mode * sizes[0].0;
    println!("size = {fixed} + {per_mode}·MODES bytes");
    for (m, size) in sizes {
        assert_eq!(size, fixed + per_mode * m, "{m} modes");
    }
}

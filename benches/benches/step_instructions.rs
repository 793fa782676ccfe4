//! Instruction count of 1 000 steps of the paper model (240 m case) under callgrind,
//! through gungraun, at the two resolutions `benches/step.rs` times: the 32-mode plant of
//! the Cortex-M firmware (`PaperSim`, h = 1e-4 s) and the converged default of the built-in
//! scenarios (`Simulation<256, 29>`, h = 2.5e-5 s, `railslip::scenario::spec::SCENARIO_MODES`
//! and `SCENARIO_STEP_S`). Unlike wall time, the count repeats exactly for the same binary
//! and input on a loaded or virtual machine, so a regression of a fraction of a percent
//! shows.
//!
//! The set-up (contact table, static equilibrium) is gungraun's `setup`, outside the count.
//! The steps start at the static equilibrium on the lead-in tangent, as every run does.
//!
//! The job `instructions` of `scripts/test` (callgrind runs the step about 50× slower, and
//! it needs valgrind and `gungraun-runner` 0.20.0, which `scripts/setup instructions`
//! installs): `scripts/bench-instructions` runs it and compares both counts with
//! `benches/baselines/step_instructions.json`; `scripts/bench-instructions --bless`
//! records new ones.

use std::hint::black_box;

use gungraun::prelude::*;
use railslip::contact_table::{Profile, TableOptions, build};
use railslip::scenario::spec::{SCENARIO_MODES, SCENARIO_STEP_S};
use railslip_core::sim::{PaperSim, SimParams, Simulation};

/// Steps counted.
const STEPS: usize = 1_000;

/// The built-in scenarios' default plant: [`SCENARIO_MODES`] modes per rail field.
type DefaultSim = Simulation<256, 29>;

fn table() -> railslip_core::contact::table::ContactTable {
    let w = Profile::wheel("new").expect("wheel");
    let r = Profile::rail("default").expect("rail");
    build(&w, &r, &TableOptions::default())
        .expect("table")
        .to_core()
        .expect("core table")
}

fn paper_sim() -> Box<PaperSim> {
    Box::new(PaperSim::new(SimParams::paper_240m(), &table()).expect("sim"))
}

fn default_sim() -> Box<DefaultSim> {
    // NOTE: const generics need a literal; this keeps it the default's.
    assert_eq!(SCENARIO_MODES, 256, "DefaultSim must follow SCENARIO_MODES");
    let params = SimParams {
        step_s: SCENARIO_STEP_S,
        ..SimParams::paper_240m()
    };
    Box::new(DefaultSim::new(params, &table()).expect("sim"))
}

#[library_benchmark]
#[bench::paper_240m(args = (), setup = paper_sim)]
fn thousand_steps(mut sim: Box<PaperSim>) -> u64 {
    for _ in 0..STEPS {
        black_box(sim.step().expect("step"));
    }
    sim.output().step
}

#[library_benchmark]
#[bench::default_256(args = (), setup = default_sim)]
fn thousand_steps_default(mut sim: Box<DefaultSim>) -> u64 {
    for _ in 0..STEPS {
        black_box(sim.step().expect("step"));
    }
    sim.output().step
}

library_benchmark_group!(
    name = step,
    benchmarks = [thousand_steps, thousand_steps_default]
);

main!(library_benchmark_groups = step);

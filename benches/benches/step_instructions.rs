//! Instruction count of 1 000 steps of the paper model (`PaperSim`, 240 m case) under
//! callgrind, through gungraun. Unlike wall time, the count repeats exactly for the same
//! binary and input on a loaded or virtual machine, so a regression of a fraction of a
//! percent shows.
//!
//! The set-up (contact table, static equilibrium) is gungraun's `setup`, outside the count.
//! The steps start at the static equilibrium on the lead-in tangent, as every run does.
//!
//! Manual, not part of `scripts/test` (callgrind runs the step about 50× slower, and it
//! needs valgrind and `gungraun-runner` 0.20.0): `scripts/bench-instructions` runs it and
//! compares the count with `benches/baselines/step_instructions.json`;
//! `scripts/bench-instructions --bless` records a new one.

use std::hint::black_box;

use gungraun::prelude::*;
use railslip::contact_table::{Profile, TableOptions, build};
use railslip_core::sim::{PaperSim, SimParams};

/// Steps counted.
const STEPS: usize = 1_000;

fn paper_sim() -> Box<PaperSim> {
    let w = Profile::wheel("new").expect("wheel");
    let r = Profile::rail("default").expect("rail");
    let table = build(&w, &r, &TableOptions::default())
        .expect("table")
        .to_core()
        .expect("core table");
    Box::new(PaperSim::new(SimParams::paper_240m(), &table).expect("sim"))
}

#[library_benchmark]
#[bench::paper_240m(args = (), setup = paper_sim)]
fn thousand_steps(mut sim: Box<PaperSim>) -> u64 {
    for _ in 0..STEPS {
        black_box(sim.step().expect("step"));
    }
    sim.output().step
}

library_benchmark_group!(name = step, benchmarks = thousand_steps);

main!(library_benchmark_groups = step);

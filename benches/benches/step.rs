//! Full-model step time on the paper's 240 m case, at two resolutions in one run: the
//! converged default of the built-in scenarios (256 modes per rail field, h = 2.5e-5 s,
//! `railslip::scenario::spec::SCENARIO_MODES`/`SCENARIO_STEP_S`) and the 32-mode plant of
//! the Cortex-M firmware (`PaperSim`, h = 1e-4 s). Both: 78 wagon DOF over a 30-bay
//! window, 8 contacts.
//!
//! Prints ns per step (best and median of several batches, the two sizes' batches
//! interleaved so the machine's noise falls on both alike) and the real-time factor,
//! simulated seconds per wall second, of each; and their ratio, which is what this machine
//! can measure stably. The design target is 20× real time on one core.
//!
//! Roofline: each plant's floating-point operations per step (`railslip_benches::flops`,
//! counted from the code) over its median time, against one core's peak at the clock
//! /proc/cpuinfo reports (8 flops per cycle for this SSE2, FMA-free build on a Zen 3
//! core; see `flops::PEAK_FLOPS_PER_CYCLE`).
//!
//! `cargo bench -p railslip-benches --bench step`

use std::hint::black_box;
use std::time::Instant;

use railslip::contact_table::{Profile, TableOptions, build};
use railslip::scenario::spec::{SCENARIO_MODES, SCENARIO_STEP_S};
use railslip_benches::flops;
use railslip_core::contact::table::ContactTable;
use railslip_core::sim::{PaperSim, SimParams, Simulation};

const BATCH_STEPS: usize = 10_000;
const BATCHES: usize = 8;

/// A plant stepped in batches: its ns per step of each batch.
trait Stepper {
    fn batch(&mut self) -> f64;
    fn step_s(&self) -> f64;
    fn modes(&self) -> usize;
}

impl<const M: usize> Stepper for Simulation<M, 29> {
    fn batch(&mut self) -> f64 {
        let t0 = Instant::now();
        for _ in 0..BATCH_STEPS {
            black_box(self.step().expect("step"));
        }
        t0.elapsed().as_nanos() as f64 / BATCH_STEPS as f64
    }
    fn step_s(&self) -> f64 {
        self.params().step_s
    }
    fn modes(&self) -> usize {
        M
    }
}

/// Bays of the window (29 sleepers).
const BAYS: usize = 30;

/// The core clock /proc/cpuinfo reports, Hz (the first core's), if any.
fn clock_hz() -> Option<f64> {
    let info = std::fs::read_to_string("/proc/cpuinfo").ok()?;
    let line = info.lines().find(|l| l.starts_with("cpu MHz"))?;
    let mhz: f64 = line.split(':').nth(1)?.trim().parse().ok()?;
    Some(mhz * 1e6)
}

/// A plant at `modes` and `step_s`, warmed up onto the curve, where the contacts work
/// hardest.
fn on_the_curve<const M: usize>(table: &ContactTable, step_s: f64) -> Box<Simulation<M, 29>> {
    let params = SimParams {
        step_s,
        ..SimParams::paper_240m()
    };
    let mut sim = Box::new(Simulation::<M, 29>::new(params, table).expect("sim"));
    while sim.output().distance_m < 60.0 {
        sim.step().expect("step");
    }
    sim
}

fn main() {
    // NOTE: const generics need a literal; this keeps the literal below the default's.
    assert_eq!(
        SCENARIO_MODES, 256,
        "the default plant below must follow SCENARIO_MODES"
    );
    let wheel = Profile::wheel("new").expect("wheel");
    let rail = Profile::rail("default").expect("rail");
    let table = build(&wheel, &rail, &TableOptions::default())
        .expect("table")
        .to_core()
        .expect("core table");
    let paper_step_s = SimParams::paper_240m().step_s;
    let mut plants: [(&str, Box<dyn Stepper>); 2] = [
        (
            "default, 256 modes",
            on_the_curve::<256>(&table, SCENARIO_STEP_S),
        ),
        ("firmware, 32 modes (PaperSim)", {
            let sim: Box<PaperSim> = on_the_curve::<32>(&table, paper_step_s);
            sim
        }),
    ];
    let mut times_ns = [Vec::with_capacity(BATCHES), Vec::with_capacity(BATCHES)];
    for _ in 0..BATCHES {
        for (k, (_, p)) in plants.iter_mut().enumerate() {
            times_ns[k].push(p.batch());
        }
    }
    let clock = clock_hz();
    let mut realtime = [0.0; 2];
    for (k, (name, p)) in plants.iter().enumerate() {
        let t = &mut times_ns[k];
        t.sort_by(f64::total_cmp);
        let (best, median) = (t[0], t[BATCHES / 2]);
        realtime[k] = p.step_s() * 1e9 / median;
        println!("{name}, h = {} s:", p.step_s());
        println!("  best   {best:10.0} ns/step");
        println!("  median {median:10.0} ns/step");
        println!(
            "  real-time factor {:.2}× (simulated s per wall s, median batch){}",
            realtime[k],
            if realtime[k] >= 20.0 {
                "; design target 20×: met"
            } else {
                "; design target 20×: missed"
            }
        );
        let ops = flops::per_step(p.modes(), BAYS);
        let achieved = ops as f64 / (median * 1e-9);
        print!(
            "  flops/step {ops} ({} modal, exact; the rest estimated), {:.2} GFLOP/s",
            flops::modal_per_step(p.modes(), BAYS),
            achieved * 1e-9
        );
        match clock {
            Some(hz) => {
                let peak = hz * flops::PEAK_FLOPS_PER_CYCLE as f64;
                println!(
                    " = {:.1} % of one core's peak ({:.1} GFLOP/s at {:.2} GHz)",
                    100.0 * achieved / peak,
                    peak * 1e-9,
                    hz * 1e-9
                );
            }
            None => println!(" (no clock in /proc/cpuinfo: no peak)"),
        }
    }
    println!(
        "the default costs {:.2}× the 32-mode plant per simulated second",
        realtime[1] / realtime[0]
    );
}

//! `step()` against the number of modes, and the issue-7 targets, in one run:
//!
//! 1. criterion: one `step()` of `Simulation<M, 29>` for M = 32 (the full paper model,
//!    `PaperSim`), 64, 128 and 256 modes per rail field, over the production 30-bay
//!    window, on the paper's 240 m curve (at h = 1e-4 s·√(32/M), the largest step
//!    `new()` accepts at M modes; the work per step does not depend on h);
//! 2. then each size timed step by step (`railslip::budget::measure`: warm-up, then every
//!    step on its own into a preallocated histogram), which gives the medians for the
//!    scaling exponent and the paper model's p99.99 / median and real-time factor.
//!
//! The targets (issue 7, on one core of the 2-core machine): the paper model at h = 1e-4 s
//! at least 20× faster than real time; its p99.99 at most 3× its median; step cost growing
//! at most as n_m^1.15 (least-squares slope of log median against log n_m). Each line says
//! whether it is met, and by how much it is missed. n_m = 16 is not measured: 16 modes
//! cannot resolve 30 bays (`new()` refuses it), and no shorter window holds the wagon.
//!
//! `cargo bench -p railslip-benches --bench step_modes`

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion};
use railslip::budget::{StepTimes, measure};
use railslip::contact_table::{Profile, TableOptions, build};
use railslip::plant::Plant;
use railslip_core::contact::table::ContactTable;
use railslip_core::sim::{SimParams, Simulation};

/// Modes per rail field measured; 32 is the paper model.
const MODES: [usize; 4] = [32, 64, 128, 256];

/// Steps timed one by one per size (p99.99 needs well over 10⁴).
const TIMED_STEPS: u64 = 100_000;

/// Station the runs start timing from, m: inside the curve's entry transition, where the
/// contacts work hardest (the leading wheelset is 16 m into it).
const CURVE_M: f64 = 60.0;

const RT_TARGET: f64 = 20.0;
const TAIL_TARGET: f64 = 3.0;
const EXPONENT_TARGET: f64 = 1.15;

fn table() -> ContactTable {
    let w = Profile::wheel("new").expect("wheel");
    let r = Profile::rail("default").expect("rail");
    build(&w, &r, &TableOptions::default())
        .expect("table")
        .to_core()
        .expect("core table")
}

/// The paper case at M modes, with h = 1e-4 s·√(32/M): `new()` checks the explicit
/// contact coupling against the rail's modal mass per mode, ρA·L_w/M, so h·ω grows as √M
/// and above 32 modes the production step is refused. The work of a step does not depend
/// on h, so the scaling is of the same step.
fn params(modes: usize) -> SimParams {
    let mut p = SimParams::paper_240m();
    p.step_s *= (32.0 / modes as f64).sqrt();
    p
}

/// `Simulation<M, 29>` on the paper's curve, stepped to [`CURVE_M`].
fn on_the_curve<const M: usize>(t: &ContactTable) -> Box<dyn Plant> {
    let mut sim = Box::new(Simulation::<M, 29>::new(params(M), t).expect("sim"));
    while sim.output().distance_m < CURVE_M {
        sim.step().expect("step");
    }
    sim
}

fn plant(modes: usize, t: &ContactTable) -> Box<dyn Plant> {
    match modes {
        32 => on_the_curve::<32>(t),
        64 => on_the_curve::<64>(t),
        128 => on_the_curve::<128>(t),
        256 => on_the_curve::<256>(t),
        _ => unreachable!("MODES lists the sizes"),
    }
}

fn criterion_steps(c: &mut Criterion, t: &ContactTable) {
    let mut g = c.benchmark_group("step_modes");
    for m in MODES {
        let mut p = plant(m, t);
        g.bench_with_input(BenchmarkId::from_parameter(m), &m, |b, _| {
            b.iter(|| black_box(p.step().expect("step").step));
        });
    }
    g.finish();
}

/// Least-squares slope of ln y against ln x.
fn log_slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (lx, ly): (Vec<f64>, Vec<f64>) = points.iter().map(|(x, y)| (x.ln(), y.ln())).unzip();
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let sxy: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = lx.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

fn verdict(what: &str, value: f64, target: f64, at_least: bool) {
    let met = if at_least {
        value >= target
    } else {
        value <= target
    };
    let by = if at_least {
        target / value
    } else {
        value / target
    };
    let sense = if at_least { "≥" } else { "≤" };
    if met {
        println!("  {what}: {value:.3} ({sense} {target}: met)");
    } else {
        println!("  {what}: {value:.3} ({sense} {target}: MISSED by a factor {by:.2})");
    }
}

fn targets(t: &ContactTable) {
    let mut medians = Vec::new();
    let mut paper: Option<StepTimes> = None;
    println!("\nstep by step ({TIMED_STEPS} steps per size, after a warm-up):");
    println!("  modes  median_ns  p99_ns  p9999_ns  max_ns  p9999/median");
    for m in MODES {
        let mut p = plant(m, t);
        let s = measure(p.as_mut(), TIMED_STEPS).expect("step");
        println!(
            "  {m:5} {:10} {:7} {:9} {:7} {:13.2}",
            s.median_ns,
            s.p99_ns,
            s.p9999_ns,
            s.max_ns,
            s.p9999_ns as f64 / s.median_ns as f64
        );
        medians.push((m as f64, s.median_ns as f64));
        if m == 32 {
            paper = Some(s);
        }
    }
    let paper = paper.expect("32 modes is measured");
    let h = SimParams::paper_240m().step_s;
    println!("targets (paper model = 32 modes, h = {h} s):");
    verdict(
        "real-time factor (h / median)",
        h * 1e9 / paper.median_ns as f64,
        RT_TARGET,
        true,
    );
    verdict(
        "p99.99 / median",
        paper.p9999_ns as f64 / paper.median_ns as f64,
        TAIL_TARGET,
        false,
    );
    verdict(
        "scaling exponent of the median in n_m (32…256)",
        log_slope(&medians),
        EXPONENT_TARGET,
        false,
    );
}

fn main() {
    let t = table();
    let mut c = Criterion::default()
        .sample_size(20)
        .measurement_time(std::time::Duration::from_secs(3))
        .configure_from_args();
    criterion_steps(&mut c, &t);
    c.final_summary();
    targets(&t);
}

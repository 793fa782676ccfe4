//! Track step time against the mode count n_m, two rails and 8 moving contacts.
//!
//! `cargo bench -p railslip-benches --bench track` prints ns/step for n_m = 16, 32, 64,
//! 128, 256 and the scaling exponent log(t₂/t₁)/log(n₂/n₁) between consecutive sizes, all
//! measured in the same run, and says whether each exponent is ≤ 1.15.
//!
//! # What is timed
//!
//! One coupled-style step: `predict`; for each of the 8 contacts `point_shapes` (one
//! `sincos`), `rail_point_at` (the predicted rail motion the contact law would read) and
//! `add_load_at`; `solve` (supports, per-mode solve, correct); `shift_window_if_due`. The
//! contacts (4 per rail: two bogies, 1.7 m wheelbase) move at 50 km/h, so the window jumps
//! every 4 bays as in a run; the jumps (O(n_m²), once per ≈ 4000 steps) are included in the
//! average and also timed alone.
//!
//! # Noise
//!
//! The sizes are sampled round-robin in batches of about 10 ms and each size reports its
//! fastest batch, so a burst of other work on a shared machine does not bend one size's
//! time and not the others'.
//!
//! # Which window
//!
//! The gated series keeps the window fixed at 16 bays (15 sleepers per rail) for every
//! n_m: n_m = 16 needs n_m ≥ bays, and the step cost is O(n_m) per field plus
//! O(n_contacts·n_m) plus O(n_supports·n_m). With n_supports fixed every term is linear in
//! n_m. The step is 5e-5 s: at 256 modes on 16 bays (16 modes alias onto each sleeper
//! pattern) the default 1e-4 s violates the explicit-support stability condition
//! (ρ_e = 1.08), which the constructor rejects; the cost of a step does not depend on h.
//!
//! A second, informational series grows the window with n_m (2 modes per bay, as a
//! convergence study would): there the support term is O(n_m²) and the exponent tends to 2.
//! It is printed, not gated.

use railslip_core::Side;
use std::hint::black_box;
use std::time::Instant;

use railslip_core::track::{ModalTrack, RailLoad, TrackParams};

/// Contact offsets behind the leading contact, m: two bogies of a short wagon.
const OFFSETS_M: [f64; 4] = [0.0, 1.7, 4.2, 5.9];

/// Vehicle speed, m/s (50 km/h, the paper's).
const SPEED_MPS: f64 = 50.0 / 3.6;

/// The time step, s.
const STEP_S: f64 = 5e-5;

struct Timing {
    modes: usize,
    bays: usize,
    ns_per_step: f64,
    jump_us: f64,
}

/// One track size under test: the track, its contacts' leading position, and its samples.
struct Case<const MODES: usize, const SUPPORTS: usize> {
    track: Box<ModalTrack<MODES, SUPPORTS>>,
    lead_m: f64,
    batch: usize,
    samples_ns: Vec<f64>,
}

/// What the round-robin driver needs from a case, whatever its sizes.
trait Measure {
    /// Runs one batch and records ns/step.
    fn sample(&mut self);
    /// The minimum over the samples (the least disturbed batch) and the jump time.
    fn finish(&mut self) -> Timing;
}

impl<const MODES: usize, const SUPPORTS: usize> Case<MODES, SUPPORTS> {
    fn new() -> Self {
        let track = Box::new(
            ModalTrack::<MODES, SUPPORTS>::new(TrackParams::default(), STEP_S).expect("valid size"),
        );
        // The leading contact starts just behind the set point, so the run includes jumps.
        let lead_m = track.window_length_m() - track.params().window.lead_margin_m - 2.0;
        let mut case = Self {
            track,
            lead_m,
            batch: 0,
            samples_ns: Vec::new(),
        };
        for _ in 0..200 {
            case.step();
        }
        // Batches of about 10 ms.
        let probe = Instant::now();
        let mut n = 0;
        while probe.elapsed().as_secs_f64() < 0.01 {
            case.step();
            n += 1;
        }
        case.batch = n.max(50);
        case
    }

    fn step(&mut self) {
        let load = RailLoad {
            lateral_n: 10e3,
            vertical_n: 100e3,
            ..RailLoad::default()
        };
        let track = &mut self.track;
        track.predict();
        for rail in Side::BOTH {
            for off in OFFSETS_M {
                if let Ok(shapes) = track.point_shapes(self.lead_m - off) {
                    black_box(track.rail_point_at(rail, &shapes));
                    track.add_load_at(rail, &shapes, &load);
                }
            }
        }
        track.solve();
        self.lead_m += SPEED_MPS * track.time_step_s();
        track.shift_window_if_due(self.lead_m);
    }
}

impl<const MODES: usize, const SUPPORTS: usize> Measure for Case<MODES, SUPPORTS> {
    fn sample(&mut self) {
        let t = Instant::now();
        for _ in 0..self.batch {
            self.step();
        }
        self.samples_ns
            .push(t.elapsed().as_secs_f64() * 1e9 / self.batch as f64);
    }

    fn finish(&mut self) -> Timing {
        let reps = 20;
        let t = Instant::now();
        for _ in 0..reps {
            self.track.jump();
        }
        let jump_us = t.elapsed().as_secs_f64() * 1e6 / reps as f64;
        black_box(self.track.state());
        Timing {
            modes: MODES,
            bays: SUPPORTS + 1,
            ns_per_step: self
                .samples_ns
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min),
            jump_us,
        }
    }
}

/// Round-robin over the cases, so that a burst of load on the machine hits every size
/// alike; each size's time is its least disturbed batch.
fn measure(cases: &mut [Box<dyn Measure>], rounds: usize) -> Vec<Timing> {
    for _ in 0..rounds {
        for c in cases.iter_mut() {
            c.sample();
        }
    }
    cases.iter_mut().map(|c| c.finish()).collect()
}

fn report(title: &str, timings: &[Timing], gated: bool) {
    println!("\n{title}");
    println!(
        "{:>6} {:>6} {:>12} {:>10} {:>10}",
        "n_m", "bays", "ns/step", "jump us", "exponent"
    );
    let mut all_ok = true;
    for (i, t) in timings.iter().enumerate() {
        let exponent = (i > 0).then(|| {
            let p = &timings[i - 1];
            (t.ns_per_step / p.ns_per_step).ln() / (t.modes as f64 / p.modes as f64).ln()
        });
        let verdict = match exponent {
            Some(e) if gated => {
                let ok = e <= 1.15;
                all_ok &= ok;
                format!(
                    "{e:10.3}  {}",
                    if ok { "<= 1.15 ok" } else { "> 1.15 TOO STEEP" }
                )
            }
            Some(e) => format!("{e:10.3}  (informational)"),
            None => format!("{:>10}", "-"),
        };
        println!(
            "{:>6} {:>6} {:>12.0} {:>10.1} {verdict}",
            t.modes, t.bays, t.ns_per_step, t.jump_us
        );
    }
    if gated {
        println!(
            "scaling: {}",
            if all_ok {
                "every exponent <= 1.15 (linear in n_m)"
            } else {
                "some exponent > 1.15"
            }
        );
    }
}

fn main() {
    // `cargo test --benches` runs this without `--bench`; keep that quick.
    let quick = !std::env::args().any(|a| a == "--bench");
    let rounds = if quick { 2 } else { 40 };
    println!(
        "railslip track step: two rails, 8 moving contacts, h = {} s, fastest of {rounds} \
         round-robin batches of ~10 ms{}",
        STEP_S,
        if quick {
            " (quick mode: pass --bench for stable numbers)"
        } else {
            ""
        }
    );
    let mut fixed: Vec<Box<dyn Measure>> = vec![
        Box::new(Case::<16, 15>::new()),
        Box::new(Case::<32, 15>::new()),
        Box::new(Case::<64, 15>::new()),
        Box::new(Case::<128, 15>::new()),
        Box::new(Case::<256, 15>::new()),
    ];
    let fixed = measure(&mut fixed, rounds);
    report(
        "fixed window, 16 bays (15 sleepers per rail):",
        &fixed,
        true,
    );
    let mut growing: Vec<Box<dyn Measure>> = vec![
        Box::new(Case::<16, 7>::new()),
        Box::new(Case::<32, 15>::new()),
        Box::new(Case::<64, 31>::new()),
        Box::new(Case::<128, 63>::new()),
        Box::new(Case::<256, 127>::new()),
    ];
    let growing = measure(&mut growing, rounds.div_ceil(4));
    report(
        "window growing with n_m, 2 modes per bay (support term O(n_supports*n_m)):",
        &growing,
        false,
    );
}

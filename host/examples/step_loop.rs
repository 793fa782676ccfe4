//! A minimal step loop on the core: the contact table from the shipped profiles (host),
//! then `railslip_core`'s simulation stepped at its fixed h, reading each step's output.
//!
//! `cargo run --release -p railslip --example step_loop`

use railslip::contact_table::{Profile, TableOptions, build};
use railslip_core::sim::{PaperSim, SimParams};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // The table depends only on the profiles; the core never reads a file.
    let wheel = Profile::wheel("new")?;
    let rail = Profile::rail("default")?;
    let table = build(&wheel, &rail, &TableOptions::default())?
        .to_core()
        .map_err(|e| format!("{e:?}"))?;

    // The paper's 240 m case on the 32-mode plant (h = 1e-4 s), from its static equilibrium.
    // Boxed: the simulation is a few hundred kB of fixed-size state.
    let params = SimParams::paper_240m();
    let mut sim = Box::new(PaperSim::new(params, &table)?);
    let steps = (1.0 / params.step_s).round() as u64;
    for _ in 0..steps {
        let out = sim.step()?;
        if out.step % 2_000 == 0 {
            let w = &out.wheels[0];
            println!(
                "t {:5.2} s  x {:6.2} m  leading left wheel: N {:7.1} kN  creep force factor {:.3}",
                out.time_s,
                out.distance_m,
                w.normal_n / 1e3,
                w.creep_force_factor
            );
        }
    }
    println!("state hash after {steps} steps: {:016x}", sim.state_hash());
    Ok(())
}

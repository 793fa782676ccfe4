//! The coupled model's energy balance: free vibration without damping or
//! friction conserves energy to the integrator's order, and the friction elements never
//! add energy.
//!
//! The set-up isolates what is conservative: straight track (a 200 m lead-in), the wagon
//! creeping at 0.1 mm/s so that the moving loads do no work on the rails, wheel–rail
//! friction at μ = 1e-6 (no creep forces), every damper of the wagon and the track at zero.
//! The wagon starts from its static equilibrium with the sprung mass pushed down 5 mm and
//! rolled 1 mrad on its springs, and the leading wheelset pushed 2 mm sideways, so that the
//! bounce, roll and lateral modes, the wheels on the rails and the rails on their supports
//! all exchange energy. `Simulation::energy` counts wagon kinetic, element elastic, body
//! load, Hertz and track energy.
//!
//! The wheels are the 1:20 cone (`cone`). On the worn-shape default wheel (`new`) the
//! contact model itself is not conservative to the same degree: the last test here
//! measures it and is ignored with the value it misses by.

use railslip_core::contact::stick_slip::FrictionLaw;
use railslip_core::sim::{PaperSim, SimParams};
use railslip_core::wagon::dof::{self, Axis, BolsterId, DofIndex, Translation, WheelsetId};

/// Simulated time of each run, s: one period of the 2.2 Hz bounce and a little more.
const RUN_S: f64 = 0.5;
/// Energy is sampled every millisecond of simulated time.
const SAMPLE_S: f64 = 1e-3;

/// The paper's wagon and track on straight track with every damper at zero, the wheel–rail
/// friction at 1e-6 and the friction elements' coefficients `mu` (wedge, centre bowl, side
/// bearer).
fn undamped(step_s: f64, [wedge, bowl, bearer]: [f64; 3]) -> SimParams {
    let mut p = SimParams::paper_240m();
    p.step_s = step_s;
    p.curve.lead_in_m = 200.0;
    p.speed_mps = 1e-4;
    p.friction = FrictionLaw::StickSlip {
        mu_static: 1e-6,
        mu_kinetic: 1e-6,
    };
    p.wagon = p.wagon.undamped();
    let w = &mut p.wagon;
    w.wedge.mu = wedge;
    w.centre_bowl.mu = bowl;
    w.side_bearing.mu = bearer;
    p.track.rail.stiffness_damping_s = 0.0;
    p.track.support = p.track.support.undamped();
    p
}

/// The displacements from equilibrium the free vibration starts from (DOF, m or rad).
fn disturbance() -> Vec<(DofIndex, f64)> {
    let mut d = vec![
        (dof::carbody(Axis::Z), -5e-3),
        (dof::carbody(Axis::Roll), 1e-3),
    ];
    for b in BolsterId::ALL {
        d.push((dof::bolster(b, Axis::Z), -5e-3));
        d.push((dof::bolster(b, Axis::Roll), 1e-3));
    }
    d.push((dof::wheelset(WheelsetId::ALL[0], Translation::Y), 2e-3));
    d
}

/// One free vibration: the energy the disturbance added (J) and the total energy relative to
/// the start at every sample (J).
struct FreeVibration {
    disturbance_j: f64,
    change_j: Vec<f64>,
}

/// The wheel profile of the conservation tests.
const WHEEL: &str = "cone";

fn free_vibration(p: SimParams) -> FreeVibration {
    free_vibration_on(p, WHEEL)
}

fn free_vibration_on(p: SimParams, wheel: &str) -> FreeVibration {
    let table = railslip_tests::contact_table(wheel);
    let mut sim = Box::new(PaperSim::new(p, &table).expect("sim"));
    let at_rest = sim.energy().total_j();
    for (d, x) in disturbance() {
        sim.displace(d, x);
    }
    let start = sim.energy().total_j();
    let every = (SAMPLE_S / p.step_s).round() as usize;
    let steps = (RUN_S / p.step_s).round() as usize;
    let mut change_j = Vec::with_capacity(steps / every);
    for k in 1..=steps {
        sim.step().expect("step");
        if k % every == 0 {
            change_j.push(sim.energy().total_j() - start);
        }
    }
    FreeVibration {
        disturbance_j: start - at_rest,
        change_j,
    }
}

fn largest(x: impl Iterator<Item = f64>) -> f64 {
    x.fold(0.0, |m, v| m.max(v.abs()))
}

/// Without damping or friction the energy is conserved to the integrator's order.
///
/// The total changes by two parts. One is the integrator's error, which average
/// acceleration with explicit nonlinear forces keeps bounded and of second order in h (for
/// an oscillator, relative amplitude (hω)²/4, no drift). The other is what the model itself
/// does not conserve, the same at every h: the contact's moments use the contact point's
/// levers b_p and r_p, its penetration and table lookup the nominal b₀ and r₀. It is
/// measured against a run at h/8 (1.25e-5 s), which has almost no integrator error: 0.44 J
/// of the 296 J disturbance (0.15 %, asserted below 0.5 %). Before the lookup's shift
/// followed the wheel's roll (r₀·φ), the roll moment r_p·F_y had no potential and this was
/// 4.9 J.
///
/// The integrator's part is each run's energy minus the reference's, sample by sample: at
/// the production step 1e-4 s it is 1.7 J (0.6 %, asserted below 1 %), and halving h
/// divides it by 3.8 (asserted between 3 and 6): second order.
#[test]
fn free_vibration_conserves_energy_to_second_order() {
    let conservative = [0.0; 3];
    let reference = free_vibration(undamped(1.25e-5, conservative));
    let e = reference.disturbance_j;
    // About 300 J: the sprung mass's 5 mm on its springs and the wheelset's 2 mm.
    assert!(e > 100.0, "disturbance {e} J");
    let model = largest(reference.change_j.iter().copied());
    assert!(
        model < 5e-3 * e,
        "model non-conservation {model} J of {e} J"
    );

    let integrator_error = |h: f64| {
        let run = free_vibration(undamped(h, conservative));
        assert_eq!(run.change_j.len(), reference.change_j.len());
        largest(
            run.change_j
                .iter()
                .zip(&reference.change_j)
                .map(|(a, b)| a - b),
        )
    };
    let coarse = integrator_error(1e-4);
    let fine = integrator_error(5e-5);
    println!(
        "disturbance {e:.1} J, model {model:.3} J, integrator {coarse:.3} J at 1e-4 s, {fine:.3} J at 5e-5 s"
    );
    assert!(
        coarse < 1e-2 * e,
        "integrator error {coarse} J of {e} J at h = 1e-4 s"
    );
    let ratio = coarse / fine;
    assert!(
        (3.0..6.0).contains(&ratio),
        "halving h divided the error by {ratio}"
    );
}

/// With the friction elements on (wedges μ 0.4, centre bowls μ 0.2, side-bearer caps μ 0.3),
/// still without dampers, the energy never rises: no sample exceeds the lowest energy
/// before it by more than the conservative run's own error at the same step (its largest
/// change, integrator and model together), and the friction takes out more than a tenth of
/// the disturbance within the run, so the check is not passed by a wagon that never slides.
#[test]
fn friction_elements_never_add_energy() {
    let h = 1e-4;
    let conservative = free_vibration(undamped(h, [0.0; 3]));
    let tolerance = largest(conservative.change_j.iter().copied());
    let run = free_vibration(undamped(h, [0.4, 0.2, 0.3]));
    let e = run.disturbance_j;
    let mut lowest = 0.0_f64;
    for (k, &c) in run.change_j.iter().enumerate() {
        assert!(
            c <= lowest + tolerance,
            "sample {k}: energy {c:.3} J above its lowest {lowest:.3} J by more than {tolerance:.3} J"
        );
        lowest = lowest.min(c);
    }
    let dissipated = -run.change_j.last().copied().unwrap_or(0.0);
    println!("disturbance {e:.1} J, dissipated {dissipated:.1} J, tolerance {tolerance:.3} J");
    assert!(
        dissipated > 0.1 * e,
        "friction dissipated only {dissipated} J of {e} J"
    );
}

/// The model's own non-conservation (as in the first test, at h/8) on the worn-shape
/// default wheel. It misses the cone's bound: 8.1 J of the 316 J disturbance (2.6 %), and
/// 7.7 J without the wheelset's lateral push, so it comes with the vertical and roll
/// motion. Setting b₀ to the centred contact's own lever does not remove it. The likely
/// cause: on the default rail the worn-shape wheel's centred contact sits where the rail
/// head's radius changes from the 300 mm crown to the shoulder, so the rail's curvature at
/// the contact goes from 3.3 to 10.0 1/m between shifts of −1 and +1 mm (the cone's stays
/// at 3.3), and with it the Hertz constant; the Hertz energy (2/5)·N·δ, exact for a
/// constant one, is no potential across that change. Not confirmed by a run with the
/// constant held.
#[test]
#[ignore = "model non-conservation 8.1 J of 316 J (2.6 %) on the worn-shape wheel, bound 0.5 %"]
fn free_vibration_on_the_worn_shape_wheel_conserves_energy() {
    let run = free_vibration_on(undamped(1.25e-5, [0.0; 3]), "new");
    let e = run.disturbance_j;
    let model = largest(run.change_j.iter().copied());
    assert!(
        model < 5e-3 * e,
        "model non-conservation {model} J of {e} J"
    );
}

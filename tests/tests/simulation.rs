//! The coupled simulation: static equilibrium, rest on straight
//! track, the paper's 240 m curve run end to end, determinism, and configuration errors.

use railslip_core::Side;
use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::contact::table::ContactTable;
use railslip_core::sim::{ConfigError, PaperSim, SimParams};
use railslip_core::wagon::dof::{self, WheelsetId};

fn table(wheel: &str) -> ContactTable {
    railslip_tests::contact_table(wheel)
}

/// The static wheel loads of the coupled model (full contact model, deflected rails) sum
/// to the wagon's weight within 0.1 % and are equal to 1e-6 relative on straight level
/// track.
#[test]
fn static_wheel_loads_balance_the_weight() {
    let p = SimParams::paper_240m();
    let sim = Box::new(PaperSim::new(p, &table("new")).expect("sim"));
    let loads = *sim.static_wheel_loads_n();
    let total: f64 = loads.iter().sum();
    let weight = p.wagon.total_weight_n();
    assert!((total / weight - 1.0).abs() < 1e-3, "{total} vs {weight}");
    let mean = total / 8.0;
    for l in loads {
        assert!((l / mean - 1.0).abs() < 1e-6, "{loads:?}");
    }
}

/// On the straight lead-in the wagon rolls at equilibrium: over 30 m (2.2 s) no wheel
/// slips, the creep force factors stay at their static value (the spin creep of the
/// coned tread, about 0.04) within 0.01, and the wheel loads vary only by the sleeper
/// passing: the track's stiffness under a wheel changes by about 6 % between a sleeper and
/// mid-span (0.816 vs 0.865 mm static deflection, tests/track.rs), and the dynamic
/// amplification near the wheel-on-track resonance adds to that, so ±10 %.
#[test]
fn straight_track_stays_at_rest() {
    let p = SimParams::paper_240m();
    let mut sim = Box::new(PaperSim::new(p, &table("new")).expect("sim"));
    let start = *sim.output();
    let loads = *sim.static_wheel_loads_n();
    while sim.output().distance_m < 40.0 {
        let o = *sim.step().expect("step");
        for (i, w) in o.wheels.iter().enumerate() {
            assert_eq!(w.adhesion, Adhesion::Stick, "wheel {i} at {}", o.distance_m);
            let d = w.creep_force_factor - start.wheels[i].creep_force_factor;
            assert!(d.abs() < 0.01, "wheel {i}: creep factor moved by {d}");
            assert!(
                (w.normal_n / loads[i] - 1.0).abs() < 0.10,
                "wheel {i}: {}",
                w.normal_n
            );
        }
    }
}

/// Through the paper's 240 m (left-hand) curve the run stays bounded, and over the body
/// of the arc (8 m in from each end, averaged):
///
/// - the quasi-static load moves to the high (right, outer) rail, as the cant deficiency
///   of 22–28 mm at 50 km/h predicts (alignment tests): the leading wheelset's high-rail
///   wheel carries the larger mean vertical force, by more than 5 %;
/// - the leading wheelset of each bogie runs with a positive angle of attack (its front
///   turned towards the outer rail; yaw relative to the track < 0 on a left-hand curve)
///   of at least the radial-steering deficit l/R = 0.838/240 = 3.5 mrad;
/// - the high-rail wheel of the leading wheelset carries the larger lateral force |Y|.
#[test]
fn paper_curve_loads_the_high_rail_and_attacks_it() {
    let p = SimParams::paper_240m();
    let mut sim = Box::new(PaperSim::new(p, &table("new")).expect("sim"));
    let arc_from = p.curve.lead_in_m + p.curve.transition_m + 8.0;
    let arc_to = p.curve.lead_in_m + p.curve.transition_m + p.curve.arc_m - 8.0;
    let yaw_dofs = |w: usize| {
        let ws = WheelsetId::ALL[w];
        [
            dof::wheel_yaw(ws.wheel(Side::Left)).get(),
            dof::wheel_yaw(ws.wheel(Side::Right)).get(),
        ]
    };
    let (mut q_low, mut q_high, mut y_low, mut y_high, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let mut yaw = [0.0; 2];
    let end = p.curve.total_length_m() - 20.0;
    while sim.output().distance_m < end {
        let o = *sim.step().expect("step");
        // The car body's station is the output distance; the arc test uses it too, so all
        // four wheelsets are inside the arc over the averaging range.
        if o.distance_m > arc_from && o.distance_m < arc_to {
            q_low += o.wheels[0].vertical_n;
            q_high += o.wheels[1].vertical_n;
            y_low += o.wheels[0].lateral_n.abs();
            y_high += o.wheels[1].lateral_n.abs();
            for (k, w) in [0, 2].into_iter().enumerate() {
                let [l, r] = yaw_dofs(w);
                yaw[k] += 0.5 * (sim.state().q[l] + sim.state().q[r]);
            }
            n += 1.0;
        }
    }
    assert!(n > 1000.0);
    assert!(
        q_high > 1.05 * q_low,
        "Q high {} low {}",
        q_high / n,
        q_low / n
    );
    for (k, y) in yaw.iter().enumerate() {
        let angle_of_attack_rad = -y / n;
        assert!(
            angle_of_attack_rad > 0.838 / 240.0,
            "bogie {k}: angle of attack {angle_of_attack_rad} rad"
        );
    }
    assert!(y_high > y_low, "|Y| high {} low {}", y_high / n, y_low / n);
}

/// Two runs of the same scenario give the same state hash, step for step.
#[test]
fn same_inputs_same_hash() {
    let t = table("new");
    let p = SimParams::paper_240m();
    let mut a = Box::new(PaperSim::new(p, &t).expect("sim"));
    let mut b = Box::new(PaperSim::new(p, &t).expect("sim"));
    assert_eq!(a.state_hash(), b.state_hash());
    for _ in 0..2000 {
        a.step().expect("step");
        b.step().expect("step");
    }
    assert_eq!(a.state_hash(), b.state_hash());
    b.step().expect("step");
    assert_ne!(a.state_hash(), b.state_hash());
}

/// Bad configurations are rejected by `new()` with a typed error naming the quantity.
#[test]
fn bad_configurations_are_rejected() {
    let t = table("new");
    let mut p = SimParams::paper_240m();
    p.step_s = 1e-3;
    let e = PaperSim::new(p, &t)
        .map(|_| ())
        .expect_err("step too large");
    assert!(e.to_string().contains("sim.step_s"), "{e}");
    let mut p = SimParams::paper_240m();
    p.speed_mps = -1.0;
    let e = PaperSim::new(p, &t)
        .map(|_| ())
        .expect_err("negative speed");
    assert!(
        matches!(e, ConfigError::Param(_)) && e.to_string().contains("speed"),
        "{e}"
    );
    let mut p = SimParams::paper_240m();
    p.wagon.car_body.mass_kg = -1.0;
    let e = PaperSim::new(p, &t).map(|_| ()).expect_err("negative mass");
    assert!(e.to_string().contains("mass"), "{e}");
}

/// The leading wheelset's creep force factor on each rail over the body of the 240 m
/// arc, at step `h`, sampled at 1 kHz.
fn leading_creep_force_factor(h: f64) -> [Vec<f64>; 2] {
    let mut p = SimParams::paper_240m();
    p.step_s = h;
    let mut sim = Box::new(PaperSim::new(p, &table("new")).expect("sim"));
    let arc_from = p.curve.lead_in_m + p.curve.transition_m + 8.0;
    let arc_to = p.curve.lead_in_m + p.curve.transition_m + p.curve.arc_m - 8.0;
    let every = (1e-3 / h).round() as u64;
    let mut c = [Vec::new(), Vec::new()];
    while sim.output().distance_m < arc_to {
        let o = *sim.step().expect("step");
        if o.distance_m > arc_from && o.step.is_multiple_of(every) {
            c[0].push(o.wheels[0].creep_force_factor);
            c[1].push(o.wheels[1].creep_force_factor);
        }
    }
    c
}

/// Halving h (1e-4 → 5e-5 s) changes the leading wheelset's mean creep force factor over
/// the curve by less than 2 % on each rail, at the firmware's 32 modes (found about
/// 0.1–0.4 %). The frequencies' convergence, with modes and step, is held at the
/// scenarios' default by `tests/tests/convergence.rs`; at 32 modes the leading wheelset
/// has no dominant frequency above the spectrum's threshold.
#[test]
fn halving_the_step_keeps_the_mean_creep_force() {
    let coarse = leading_creep_force_factor(1e-4);
    let fine = leading_creep_force_factor(5e-5);
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    for (c, f) in coarse.iter().zip(fine.iter()) {
        let (mc, mf) = (mean(c), mean(f));
        assert!((mc / mf - 1.0).abs() < 0.02, "mean: h {mc}, h/2 {mf}");
    }
}

/// The lateral displacements of the four wheelsets, m.
fn wheelset_lateral(sim: &PaperSim) -> [f64; 4] {
    WheelsetId::ALL.map(|w| sim.state().q[dof::wheelset(w, dof::Translation::Y).get()])
}

/// On straight track, every wheelset offset laterally by ±2 mm (flangeway clearance is
/// 6.5 mm) returns: after 3 s (42 m) each is within 0.4 mm (a fifth of the offset) of its
/// equilibrium, and the runs from +2 mm and −2 mm are mirror images of each
/// other to 1 µm throughout, as a mirror-symmetric wagon on mirror-symmetric profiles
/// and track must be.
#[test]
fn lateral_offset_on_tangent_decays_symmetrically() {
    let mut p = SimParams::paper_240m();
    // A 200 m lead-in keeps the whole run on tangent, away from the curve's transition.
    p.curve.lead_in_m = 200.0;
    let t = table("new");
    let mut plus = Box::new(PaperSim::new(p, &t).expect("sim"));
    let mut minus = Box::new(PaperSim::new(p, &t).expect("sim"));
    let rest = wheelset_lateral(&plus);
    for w in WheelsetId::ALL {
        let d = dof::wheelset(w, dof::Translation::Y);
        plus.displace(d, 2e-3);
        minus.displace(d, -2e-3);
    }
    for _ in 0..30_000 {
        plus.step().expect("step");
        minus.step().expect("step");
        let (a, b) = (wheelset_lateral(&plus), wheelset_lateral(&minus));
        for w in 0..4 {
            let mirror = (a[w] - rest[w]) + (b[w] - rest[w]);
            assert!(mirror.abs() < 1e-6, "wheelset {w}: {} vs {}", a[w], b[w]);
        }
    }
    for (w, y) in wheelset_lateral(&plus).iter().enumerate() {
        assert!((y - rest[w]).abs() < 0.4e-3, "wheelset {w} still at {y} m");
    }
}

/// `reset()` returns to the state at construction, bit for bit: the hash after a reset
/// equals the hash of a new simulation, and the run after it repeats the first.
#[test]
fn reset_returns_to_the_start_exactly() {
    let p = SimParams::paper_240m();
    let t = table("new");
    let mut sim = Box::new(PaperSim::new(p, &t).expect("sim"));
    let start = sim.state_hash();
    for _ in 0..500 {
        sim.step().expect("step");
    }
    let after_500 = sim.state_hash();
    sim.reset();
    assert_eq!(sim.state_hash(), start);
    for _ in 0..500 {
        sim.step().expect("step");
    }
    assert_eq!(sim.state_hash(), after_500);
}

/// A runaway penetration ends the run with a typed error in the step that caused it, the
/// simulation stays faulted with the same error, and `reset()` clears it.
#[test]
fn divergence_is_a_typed_error_in_its_step() {
    use railslip_core::sim::Divergence;
    let p = SimParams::paper_240m();
    let mut sim = Box::new(PaperSim::new(p, &table("new")).expect("sim"));
    sim.step().expect("step");
    // 10 mm into the rail: far past any elastic penetration (MAX_PENETRATION_M = 3 mm).
    sim.displace(
        dof::wheelset(WheelsetId::ALL[2], dof::Translation::Z),
        -10e-3,
    );
    let e = sim.step().map(|_| ()).expect_err("must diverge");
    assert_eq!(e.step, 2);
    assert!(
        matches!(e.divergence, Divergence::Penetration { penetration_m, .. } if penetration_m > 3e-3),
        "{e}"
    );
    assert!(e.to_string().contains("wheelset 3"), "{e}");
    assert_eq!(sim.step().map(|_| ()).expect_err("still faulted"), e);
    sim.reset();
    assert!(sim.fault().is_none());
    sim.step().expect("runs again after reset");
}

//! `railslip modes`: the linearisation of the coupled step (host/src/modes/) recovers what
//! is known in closed form, its reduction to the predicted coordinates is exact, its finite
//! differences are converged, and bad input is refused.
//!
//! The physics tests run the 32-mode plant (the map has dimension 852 there, against 2 772
//! at the scenarios' 128), which keeps each eigenproblem to seconds.

use railslip::modes::{self, ContactRegime, Perturbation, linearise};
use railslip::scenario::Scenario;
use railslip_core::sim::Simulation;
use railslip_core::wagon::dof::{self, Translation, WheelsetId};
use railslip_tests::railslip_rejects;

type Sim32 = Simulation<32, 29>;

fn scenario_32(name: &str) -> Scenario {
    Scenario::resolve(name)
        .unwrap()
        .with("modes", "32")
        .unwrap()
}

/// With every wheel lifted clear of its rail, the spin difference of a wheelset's wheels
/// is a two-inertia torsion oscillator: J·Δ̈ = −2k_t·Δ − 2c_t·Δ̇, so ω₀ = √(2k_t/J) and
/// ζ = c_t/(J·ω₀) (75.6 Hz, 1 % by the parameters' construction). The linearised step must
/// give four such modes (one per wheelset), each almost all axle torsion, at the damped
/// frequency within 0.05 % and ζ within 0.001. This fails if the Jacobian's columns,
/// the reduction to the predicted state, the Schur form or the eigenvectors are wrong.
#[test]
fn lifted_wheelsets_ring_at_the_closed_form_axle_torsion_frequency() {
    let scenario = scenario_32("paper-240m");
    let mut sim: Sim32 = scenario.simulation::<32>().unwrap();
    for w in WheelsetId::ALL {
        sim.displace(dof::wheelset(w, Translation::Z), 0.002);
    }
    let lin = linearise(&sim, &Perturbation::DEFAULT).unwrap();
    let found = modes::modes_of(&sim, &lin, (60.0, 90.0), "lifted").unwrap();
    let ws = &sim.params().wagon.wheelset;
    let (k, c, j) = (
        ws.axle_torsion_n_m_per_rad,
        ws.axle_torsion_n_m_s_per_rad,
        ws.wheel_spin_inertia_kg_m2,
    );
    let omega0 = (2.0 * k / j).sqrt();
    let zeta = c / (j * omega0);
    let f_d = omega0 * (1.0 - zeta * zeta).sqrt() / (2.0 * std::f64::consts::PI);
    let torsion: Vec<_> = found
        .iter()
        .filter(|m| {
            m.groups
                .iter()
                .filter(|g| g.group.ends_with("axle torsion"))
                .map(|g| g.share)
                .sum::<f64>()
                > 0.99
        })
        .collect();
    assert_eq!(torsion.len(), 4, "torsion modes: {torsion:?} of {found:?}");
    for m in torsion {
        assert!(
            (m.frequency_hz / f_d - 1.0).abs() < 5e-4,
            "{} Hz against {f_d} Hz",
            m.frequency_hz
        );
        assert!(
            (m.damping_ratio - zeta).abs() < 1e-3,
            "ζ {} against {zeta}",
            m.damping_ratio
        );
    }
}

/// The reduction to the predicted coordinates rests on the step reading (q, v, a) only
/// through q̃ = q + h v + h²/4 a and ṽ = v + h/2 a. A change of the state along the null
/// direction of that map (δa = 1, δv = −h/2, δq = +h²/4 on wagon and track coordinates)
/// must leave the step's result unchanged to round-off; if the step read the acceleration
/// anywhere else, the dropped eigenvalues would not be zero.
#[test]
fn the_step_reads_the_state_only_through_the_predictors() {
    let scenario = scenario_32("paper-240m");
    let mut sim: Sim32 = scenario.simulation::<32>().unwrap();
    for _ in 0..2000 {
        sim.step().unwrap();
    }
    let l = Sim32::state_vector_layout();
    let h = sim.params().step_s;
    let mut x = vec![0.0; l.len()];
    sim.state_vector(&mut x).unwrap();
    let mut moved = x.clone();
    for (q, v, a, k) in [
        (&l.wagon_q, &l.wagon_v, &l.wagon_a, 43),
        (&l.wagon_q, &l.wagon_v, &l.wagon_a, 55),
        (&l.track_q, &l.track_v, &l.track_a, 3),
        (&l.track_q, &l.track_v, &l.track_a, 40),
    ] {
        let by = 0.5;
        moved[a.start + k] += by;
        moved[v.start + k] -= 0.5 * h * by;
        moved[q.start + k] += 0.25 * h * h * by;
    }
    let (mut a, mut b) = (sim.clone(), sim.clone());
    b.set_state_vector(&moved).unwrap();
    a.step().unwrap();
    b.step().unwrap();
    let (mut xa, mut xb) = (vec![0.0; l.len()], vec![0.0; l.len()]);
    a.state_vector(&mut xa).unwrap();
    b.state_vector(&mut xb).unwrap();
    // NOTE: round-off of the moved predictor terms, relative to the largest value of the
    // same part of the state (a near-zero coordinate carries its part's absolute error).
    for part in [
        &l.wagon_q,
        &l.wagon_v,
        &l.wagon_a,
        &l.track_q,
        &l.track_v,
        &l.track_a,
        &l.lateral_prev,
    ] {
        let big = xa[part.clone()].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        for i in part.clone() {
            let (p, r) = (xa[i], xb[i]);
            assert!(
                (p - r).abs() <= 1e-6 * p.abs() + 1e-9 * big,
                "coordinate {i}: {p} against {r} (part max {big})"
            );
        }
    }
}

/// Halving every finite-difference step changes no eigenvalue in 10–60 Hz by more than
/// 0.1 % of |λ|, at a station on the 240 m arc with the contacts held in linear creep.
#[test]
fn finite_differences_are_converged_on_the_arc() {
    let scenario = scenario_32("paper-240m");
    let mut sim: Sim32 = scenario.simulation::<32>().unwrap();
    modes::run_to(&mut sim, 150.0, "paper-240m").unwrap();
    modes::hold(&mut sim, ContactRegime::Linear);
    modes::dodge_window_jump(&mut sim, ContactRegime::Linear, "paper-240m").unwrap();
    let band = (10.0, 60.0);
    let coarse = linearise(&sim, &Perturbation::DEFAULT).unwrap();
    let fine = linearise(&sim, &Perturbation::DEFAULT.scaled(0.5)).unwrap();
    assert_eq!(coarse.adhesion_changes, 0);
    let a = modes::modes_of(&sim, &coarse, band, "coarse").unwrap();
    let b = modes::modes_of(&sim, &fine, band, "fine").unwrap();
    assert!(!a.is_empty());
    for m in &a {
        let la = (m.lambda_re_per_s, m.lambda_im_rad_s);
        let nearest = b
            .iter()
            .map(|n| (n.lambda_re_per_s - la.0).hypot(n.lambda_im_rad_s - la.1))
            .fold(f64::INFINITY, f64::min);
        let size = la.0.hypot(la.1);
        assert!(
            nearest / size < 1e-3,
            "{} Hz: λ moved by {nearest} of {size}",
            m.frequency_hz
        );
    }
}

#[test]
fn modes_refuses_bad_input_with_exit_2() {
    for (args, needle) in [
        (
            vec!["modes", "paper-240m", "--at-m", "1e9"],
            "--at-m 1e9 is outside",
        ),
        (vec!["modes", "paper-240m", "--at-m", "nan"], "--at-m NaN"),
        (vec!["modes", "paper-240m", "--at-m", "0"], "outside"),
        (
            vec!["modes", "no-such-case", "--at-m", "150"],
            "no-such-case",
        ),
        (
            vec!["modes", "paper-240m", "--at-m", "150", "--to-hz", "-1"],
            "--to-hz",
        ),
    ] {
        let err = railslip_rejects(&args);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: `{needle}` not in {err}");
    }
}

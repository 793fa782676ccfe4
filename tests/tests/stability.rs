//! The step's stability check (`core/src/sim/stability.rs`): every explicit term against
//! the step, with the refusal naming the term and the largest stable step or the lowest
//! speed, and the check's prediction held against the integrator itself.

use railslip_core::sim::{ConfigError, ExplicitTerm, PaperSim, RATIO_LIMIT, SimParams};

fn table() -> railslip_core::contact::table::ContactTable {
    railslip_tests::contact_table("new")
}

/// The step's alternation: the mean |x_k − 2x_{k+1} + x_{k+2}| of a series against its
/// mean |x|, the signature of an explicit term beyond its limit (a period-2h oscillation).
fn nyquist_share(x: &[f64]) -> f64 {
    let second: f64 = x.windows(3).map(|w| (w[0] - 2.0 * w[1] + w[2]).abs()).sum();
    let size: f64 = x.iter().map(|v| v.abs()).sum();
    second / size.max(f64::MIN_POSITIVE)
}

/// The paper's 50 km/h case passes at the default step, with the creep term the largest
/// and below the limit; its ratio scales as 1/V (creep damping G·a·b·C/V), so the lowest
/// speed the refusal names is where the ratio reaches the limit.
#[test]
fn creep_ratio_scales_with_inverse_speed_and_sets_the_lowest_speed() {
    let p = SimParams::paper_240m();
    let sim = Box::new(PaperSim::new(p, &table()).expect("the paper case runs"));
    let [elements, creep] = sim.explicit_ratios();
    assert_eq!(creep.term, ExplicitTerm::Creep);
    assert!(elements.ratio < creep.ratio, "{elements:?} {creep:?}");
    assert!(creep.ratio < RATIO_LIMIT, "{creep:?}");
    // Damping-dominated: the stiffness part (Hertz on the wheelset) is a few per cent.
    assert!(creep.stiffness_part < 0.1 * creep.ratio, "{creep:?}");
    let lowest_mps =
        p.speed_mps * (creep.ratio - creep.stiffness_part) / (RATIO_LIMIT - creep.stiffness_part);
    // Just below: refused, naming the speed and the lowest one within 1 %.
    let slow = SimParams {
        speed_mps: 0.97 * lowest_mps,
        ..p
    };
    match PaperSim::new(slow, &table()).map(|_| ()) {
        Err(ConfigError::SpeedTooLow {
            lowest_mps: named, ..
        }) => assert!(
            (named / lowest_mps - 1.0).abs() < 0.01,
            "{named} vs {lowest_mps}"
        ),
        other => panic!("expected SpeedTooLow, got {other:?}"),
    }
    // Just above: accepted.
    let fast = SimParams {
        speed_mps: 1.03 * lowest_mps,
        ..p
    };
    assert!(PaperSim::new(fast, &table()).is_ok());
}

/// The check against the integrator: at the lowest accepted speed the longitudinal creep
/// force on the straight lead-in is smooth (no period-2h component), while the creep
/// ratio, were the check not there, passes 1 below it — so the criterion, not luck, keeps
/// the accepted range stable. Here the smooth side is run; the other side is the
/// refusal above.
#[test]
fn lowest_accepted_speed_runs_smoothly() {
    let p = SimParams::paper_240m();
    let sim = Box::new(PaperSim::new(p, &table()).expect("sim"));
    let [_, creep] = sim.explicit_ratios();
    let lowest_mps =
        p.speed_mps * (creep.ratio - creep.stiffness_part) / (RATIO_LIMIT - creep.stiffness_part);
    let q = SimParams {
        speed_mps: 1.03 * lowest_mps,
        ..p
    };
    let mut sim = Box::new(PaperSim::new(q, &table()).expect("sim"));
    let mut fx = Vec::new();
    for _ in 0..3000 {
        let o = sim.step().expect("step");
        fx.push(o.wheels[0].fx_n);
    }
    let share = nyquist_share(&fx[1000..]);
    assert!(share < 0.05, "period-2h share of fx: {share}");
}

/// An element damper far beyond what the step holds is refused as an element term, on the
/// DOF it acts on, with a largest stable step that the check then accepts.
#[test]
fn huge_element_damping_is_refused_naming_the_term_and_a_step_that_works() {
    let mut p = SimParams::paper_240m();
    p.wagon.primary.vertical_n_s_per_m = 1e7;
    match PaperSim::new(p, &table()).map(|_| ()) {
        Err(ConfigError::StepTooLarge {
            term,
            dof,
            largest_step_s,
            ..
        }) => {
            assert_eq!(term, ExplicitTerm::Elements);
            let name = dof.expect("a wagon DOF").name();
            assert!(
                name.contains("_z") || name.contains("pitch") || name.contains("roll"),
                "{name}"
            );
            assert!(largest_step_s < p.step_s);
            let q = SimParams {
                step_s: 0.95 * largest_step_s,
                ..p
            };
            match PaperSim::new(q, &table()).map(|_| ()) {
                Ok(()) | Err(ConfigError::SpeedTooLow { .. }) => {}
                other => panic!("at the named step: {other:?}"),
            }
        }
        other => panic!("expected StepTooLarge, got {other:?}"),
    }
}

/// A speed inside the accepted range but far below the step's limit is refused before
/// the first step, never accepted to diverge.
#[test]
fn extreme_low_speed_is_refused_not_diverged() {
    let p = SimParams {
        speed_mps: 1e-300,
        ..SimParams::paper_240m()
    };
    match PaperSim::new(p, &table()).map(|_| ()) {
        Err(ConfigError::SpeedTooLow { .. }) | Err(ConfigError::Param(_)) => {}
        other => panic!("expected a refusal, got {other:?}"),
    }
}

/// The Hertz contact on the rail's modal mass: a step above its limit is refused as that
/// term, and the largest stable step it names is accepted. The limit is taken at the
/// stiffest point of the table (on the worn-shape wheel, a flange point), so a run whose
/// wheel climbs onto its flange stays inside it: at 256 modes and 5e-5 s, which the
/// tread's constant at the centre accepted, the paper's 240 m case rang on the leading
/// high wheel's flange (peak 211 kN against 137 kN at half the step).
#[test]
fn hertz_on_the_rail_is_refused_above_its_limit_at_the_stiffest_point() {
    let base = SimParams::paper_240m();
    let p = SimParams {
        step_s: 1.5e-4,
        ..base
    };
    match PaperSim::new(p, &table()).map(|_| ()) {
        Err(ConfigError::StepTooLarge {
            term,
            largest_step_s,
            ..
        }) => {
            assert_eq!(term, ExplicitTerm::HertzOnRail);
            // 32 modes: the limit sits between the firmware's 1e-4 s and 1.5e-4 s.
            assert!((1e-4..1.5e-4).contains(&largest_step_s), "{largest_step_s}");
            let q = SimParams {
                step_s: 0.99 * largest_step_s,
                ..base
            };
            assert!(PaperSim::new(q, &table()).is_ok());
        }
        other => panic!("expected StepTooLarge, got {other:?}"),
    }
}

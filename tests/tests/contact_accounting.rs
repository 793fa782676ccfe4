//! The contact accounting of `docs/contact-accounting.md`, held against the laws it rests
//! on, on the leading wheelset in two-point contact on the 240 m arc:
//! - the wheel's tangential force is the vector sum of its points' forces, each resolved
//!   from its own contact plane into the track frame;
//! - Coulomb's bounds: under the `wheel` rule the resultant never exceeds μs·ΣN and equals
//!   μk·ΣN while the wheel slides; under the `point` rule each point's force obeys the same
//!   bounds against its own N_p;
//! - the creep forces dissipate: each point's frictional power is ≥ 0;
//! - with one contact point the two rules are the same law.

use railslip_core::contact::equivalent::SaturationRule;
use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::{FLANGE, PaperSim, SimParams, StepOutput, TREAD};

const MU_S: f64 = 0.3;
const MU_K: f64 = 0.22;

/// Rounding allowance for force identities, relative: far above the few ulp the sums and
/// square roots lose, far below any modelling difference.
const REL: f64 = 1e-9;

/// `steps` outputs of the paper case under `rule`, from where the car body passes station
/// `from_m` (it starts on the lead-in, where the statics hold).
fn run(rule: SaturationRule, from_m: f64, steps: usize) -> Vec<StepOutput> {
    let table = railslip_tests::contact_table("new");
    let p = SimParams {
        saturation: rule,
        ..SimParams::paper_240m()
    };
    let mut sim = Box::new(PaperSim::new(p, &table).expect("runs"));
    while sim.output().distance_m < from_m {
        sim.step().expect("no divergence");
    }
    (0..steps)
        .map(|_| *sim.step().expect("no divergence"))
        .collect()
}

/// The car body 30 m into the 240 m case's arc (lead-in 50 m, transition 50 m): every
/// wheelset on the arc.
const ON_ARC_M: f64 = 130.0;

/// The straight lead-in, from the start.
const ON_TANGENT_M: f64 = 0.0;

/// The magnitude of a wheel's points' tangential forces resolved into the track frame.
fn resolved_n(o: &StepOutput, i: usize) -> f64 {
    let sigma = if i.is_multiple_of(2) { 1.0 } else { -1.0 };
    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
    for p in o.wheels[i].points.iter().filter(|p| p.present) {
        let (s, c) = p.contact_angle_rad.sin_cos();
        x += p.fx_n;
        y += p.fy_n * c;
        z += p.fy_n * sigma * s;
    }
    (x * x + y * y + z * z).sqrt()
}

#[test]
fn the_wheel_rule_bounds_the_resolved_resultant_by_coulomb() {
    let out = run(SaturationRule::Wheel, ON_ARC_M, 5_000);
    let mut two_point = 0;
    let mut sliding = 0;
    for o in &out {
        for (i, w) in o.wheels.iter().enumerate() {
            let r = resolved_n(o, i);
            assert!(
                (w.tangential_n - r).abs() <= REL * r.max(1.0),
                "wheel {i}: reported {} against resolved {r}",
                w.tangential_n
            );
            let n = w.normal_n;
            assert!(w.tangential_n <= MU_S * n * (1.0 + REL), "wheel {i}");
            if w.adhesion == Adhesion::Slip {
                sliding += 1;
                assert!(
                    (w.tangential_n - MU_K * n).abs() <= REL * n,
                    "wheel {i}: sliding at {} against μk N {}",
                    w.tangential_n,
                    MU_K * n
                );
            }
            if w.points[FLANGE].normal_n > 0.0 && w.points[TREAD].normal_n > 0.0 {
                two_point += 1;
                // One state per wheel: both points report it.
                assert_eq!(w.points[TREAD].adhesion, w.adhesion);
                assert_eq!(w.points[FLANGE].adhesion, w.adhesion);
            }
            for p in &w.points {
                assert!(p.frictional_power_w >= -REL * (1.0 + p.frictional_power_w.abs()));
            }
        }
    }
    // The checks above ran where they matter: two-point contact and sliding occurred.
    assert!(two_point > 1_000, "{two_point} two-point wheel-steps");
    assert!(sliding > 0, "no wheel slid");
}

#[test]
fn the_point_rule_bounds_each_point_by_its_own_load() {
    let out = run(SaturationRule::Point, ON_ARC_M, 5_000);
    let mut flange_steps = 0;
    for o in &out {
        for (i, w) in o.wheels.iter().enumerate() {
            let r = resolved_n(o, i);
            assert!((w.tangential_n - r).abs() <= REL * r.max(1.0), "wheel {i}");
            let mut any_slip = false;
            for p in w.points.iter().filter(|p| p.normal_n > 0.0) {
                let f = p.fx_n.hypot(p.fy_n);
                assert!(f <= MU_S * p.normal_n * (1.0 + REL), "wheel {i}");
                if p.adhesion == Adhesion::Slip {
                    any_slip = true;
                    assert!(
                        (f - MU_K * p.normal_n).abs() <= REL * p.normal_n,
                        "wheel {i}"
                    );
                }
            }
            assert_eq!(w.adhesion == Adhesion::Slip, any_slip, "wheel {i}");
            if w.points[FLANGE].normal_n > 0.0 {
                flange_steps += 1;
            }
        }
    }
    assert!(flange_steps > 1_000, "{flange_steps} flange wheel-steps");
}

/// On the straight lead-in every wheel runs on its tread alone, where the equivalent
/// contact is the tread point: the two rules agree to rounding.
#[test]
fn with_one_point_the_two_rules_agree() {
    let (a, b) = (
        run(SaturationRule::Wheel, ON_TANGENT_M, 2_000),
        run(SaturationRule::Point, ON_TANGENT_M, 2_000),
    );
    for (x, y) in a.iter().zip(&b) {
        for (u, v) in x.wheels.iter().zip(&y.wheels) {
            assert_eq!(u.points[FLANGE].normal_n, 0.0);
            assert!((u.tangential_n - v.tangential_n).abs() <= 1e-6 * u.normal_n);
            assert!((u.normal_n - v.normal_n).abs() <= 1e-6 * u.normal_n);
        }
    }
}

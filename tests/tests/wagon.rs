//! End-to-end tests of the wagon: `railslip wagon statics|modes` (the JSON keys the issue
//! fixes, the numbers against the issue's targets) and the core wagon API seen from
//! outside (frames on the paper's curve, body loads, parameter validation).

use railslip_core::alignment::{Alignment, CurveParams};
use railslip_core::wagon::WagonParams;
use railslip_core::wagon::body_loads::body_loads;
use railslip_core::wagon::dof::{self, Axis, BolsterId};
use railslip_core::wagon::frames::{FrameOffsets, wagon_frames};
use railslip_core::wagon::{ElementState, WAGON_DOF, element_forces};
use railslip_tests::{railslip_json, railslip_rejects};

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v.get(key)
        .and_then(|x| x.as_f64())
        .unwrap_or_else(|| panic!("missing numeric key {key} in {v}"))
}

fn loads(v: &serde_json::Value) -> Vec<f64> {
    v["wheel_loads_n"]
        .as_array()
        .unwrap_or_else(|| panic!("no wheel_loads_n in {v}"))
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// Statics, loaded and tare: the wheel loads sum to the weight within 0.1 % (the issue's
/// tolerance; the solve gives 1e-9) and are symmetric left/right and front/rear on straight
/// level track within 1e-6 of the mean wheel load.
#[test]
fn statics_sum_to_the_weight_and_are_symmetric() {
    for (args, mass_kg) in [
        (vec!["wagon", "statics"], 105_900.0),
        (vec!["wagon", "statics", "--tare"], 20_900.0),
    ] {
        let v = railslip_json(&args);
        let n = loads(&v);
        assert_eq!(n.len(), 8, "{v}");
        let weight = num(&v, "total_weight_n");
        assert!((weight / (mass_kg * 9.81) - 1.0).abs() < 1e-12, "{v}");
        let sum: f64 = n.iter().sum();
        assert!(
            (sum / weight - 1.0).abs() < 1e-3,
            "sum {sum} vs weight {weight}"
        );
        assert!(
            (sum / weight - 1.0).abs() < 1e-9,
            "sum {sum} vs weight {weight}"
        );
        let mean = sum / 8.0;
        for w in 0..4 {
            assert!(
                (n[2 * w] - n[2 * w + 1]).abs() < 1e-6 * mean,
                "left/right {w}: {n:?}"
            );
            let mirror = 3 - w;
            assert!(
                (n[2 * w] - n[2 * mirror]).abs() < 1e-6 * mean,
                "front/rear {w}: {n:?}"
            );
        }
        assert!(num(&v, "max_imbalance") < 1e-6, "{v}");
    }
    // The loaded wagon is the 26.5 t × 4 axles = 106 t wagon within 0.5 %.
    let v = railslip_json(&["wagon", "statics"]);
    assert!((num(&v, "total_weight_n") / (106_000.0 * 9.81) - 1.0).abs() < 5e-3);
}

fn mode<'a>(v: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    v["modes"]
        .as_array()
        .unwrap_or_else(|| panic!("no modes in {v}"))
        .iter()
        .find(|m| m["name"] == name)
        .unwrap_or_else(|| panic!("mode {name} missing in {v}"))
}

/// Modes, loaded: wheelset torsion at 75.6 Hz within 1 %, car-body bounce within 1.5–4 Hz,
/// and every named mode present in a plausible band with a damping ratio in [0, 0.2].
#[test]
fn loaded_modes_hit_the_issue_targets() {
    let v = railslip_json(&["wagon", "modes"]);
    let f = |name: &str| num(mode(&v, name), "frequency_hz");
    assert!((f("wheelset_torsion") / 75.6 - 1.0).abs() < 0.01, "{v}");
    assert!((1.5..=4.0).contains(&f("carbody_bounce")), "{v}");
    // Plausible bands for a loaded three-piece-bogie wagon standing on rigid rails, wedges
    // sliding (railslip's own: body modes 0.5–4 Hz, the lozenge a few to tens of Hz).
    let bands = [
        ("carbody_pitch", 1.5, 5.0),
        ("carbody_roll", 0.5, 5.0),
        ("carbody_yaw", 0.5, 5.0),
        ("carbody_lateral", 0.3, 3.0),
        ("bogie_warp", 2.0, 40.0),
    ];
    for (name, lo, hi) in bands {
        assert!((lo..=hi).contains(&f(name)), "{name}: {} Hz", f(name));
    }
    for m in v["modes"].as_array().expect("modes") {
        let zeta = num(m, "damping_ratio");
        assert!((0.0..0.2).contains(&zeta), "{m}");
        assert!(num(m, "frequency_hz") > 0.0, "{m}");
    }
    // 78 DOFs: 5 rigid-body modes (longitudinal, four common wheel spins) and 73 elastic.
    assert_eq!(v["modes"].as_array().map(Vec::len), Some(73));
    assert_eq!(v["rigid_modes"], 5);
}

/// Tare: the same names, the axle unchanged, the lighter body bouncing higher.
#[test]
fn tare_modes_are_present_and_stiffer() {
    let tare = railslip_json(&["wagon", "modes", "--tare"]);
    let loaded = railslip_json(&["wagon", "modes"]);
    for name in [
        "carbody_bounce",
        "carbody_pitch",
        "carbody_roll",
        "carbody_yaw",
        "bogie_warp",
        "wheelset_torsion",
    ] {
        let _ = mode(&tare, name);
    }
    let f = |v: &serde_json::Value, name: &str| num(mode(v, name), "frequency_hz");
    assert!((f(&tare, "wheelset_torsion") / 75.6 - 1.0).abs() < 0.01);
    assert!(f(&tare, "carbody_bounce") > f(&loaded, "carbody_bounce"));
    assert!((3.0..8.0).contains(&f(&tare, "carbody_bounce")), "{tare}");
}

/// Stuck wedges lock the secondary suspension: the bounce rises well above the sliding
/// value.
#[test]
fn stuck_wedges_stiffen_the_bounce() {
    let slide = railslip_json(&["wagon", "modes"]);
    let stick = railslip_json(&["wagon", "modes", "--wedges", "stick"]);
    assert_eq!(stick["wedges"], "stick");
    let f = |v: &serde_json::Value| num(mode(v, "carbody_bounce"), "frequency_hz");
    assert!(
        f(&stick) > 2.0 * f(&slide),
        "{} vs {}",
        f(&stick),
        f(&slide)
    );
}

#[test]
fn bad_input_exits_2() {
    railslip_rejects(&["wagon", "statics", "--bogus"]);
    railslip_rejects(&["wagon", "modes", "--wedges", "glue"]);
    railslip_rejects(&["wagon", "dance"]);
    railslip_rejects(&["wagon"]);
}

/// On the paper's 240 m arc the car body is turned ∓a/R against the front/rear bolster.
#[test]
fn arc_frames_turn_the_car_body_against_the_bogies() {
    let p = WagonParams::loaded();
    let track = Alignment::new(CurveParams::paper_240m()).expect("paper curve");
    let f = wagon_frames(&track, &p.geometry, 150.0, 50.0 / 3.6);
    let a_over_r = p.geometry.bogie_half_distance_m / 240.0;
    assert!((a_over_r - 0.0208).abs() < 1e-4);
    let front = f.offsets.car_body_on_bolster[BolsterId::FRONT.index()];
    let rear = f.offsets.car_body_on_bolster[BolsterId::REAR.index()];
    assert!((front.heading_rad + a_over_r).abs() < 1e-9, "{front:?}");
    assert!((rear.heading_rad - a_over_r).abs() < 1e-9, "{rear:?}");
    // The element kinematics see it: with every body at zero in its own frame, the bowls
    // are offset by the versine and turned by the relative yaw, so their points slip.
    let zero = [0.0; WAGON_DOF];
    let (_, s) = element_forces(&p, &zero, &zero, &f.offsets, &ElementState::default());
    assert_ne!(s.centre_bowls, ElementState::default().centre_bowls);
}

/// Body loads on the arc: lateral load per unit mass = −(V²/R cos φ − g sin|φ|), toward the
/// outer rail of the left-hand curve, on every body.
#[test]
fn arc_body_loads_are_the_unbalanced_acceleration() {
    let p = WagonParams::loaded();
    let track = Alignment::new(CurveParams::paper_240m()).expect("paper curve");
    let v = 50.0 / 3.6;
    let f = wagon_frames(&track, &p.geometry, 150.0, v);
    let q = body_loads(&p, &f.bodies);
    let phi = f.bodies.car_body.roll_rad.abs();
    let a_u = v * v / 240.0 * phi.cos() - 9.81 * phi.sin();
    let per_mass = q[dof::carbody(Axis::Y).get()] / p.car_body.mass_kg;
    assert!((per_mass + a_u).abs() < 1e-12, "{per_mass} vs {a_u}");
    let b = track.balance(v);
    assert!((b.unbalanced_lateral_accel_mps2 - a_u).abs() < 1e-12);
}

/// Straight track, no external loads: the element forces conserve momentum.
#[test]
fn element_forces_conserve_momentum() {
    let p = WagonParams::loaded();
    let q: [f64; WAGON_DOF] = std::array::from_fn(|i| 2e-3 * (0.7 * i as f64).sin());
    let v: [f64; WAGON_DOF] = std::array::from_fn(|i| 0.1 * (1.3 * i as f64).cos());
    let (f, _) = element_forces(&p, &q, &v, &FrameOffsets::ZERO, &ElementState::default());
    let scale = f.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    for axis in 0..3 {
        let mut sum = 0.0;
        for d in dof::DofIndex::all() {
            let i = d.get();
            let translation = match i {
                0..=41 => i % 6 < 3 && i % 3 == axis,
                42..=53 => (i - 42) % 3 == axis,
                _ => false,
            };
            if translation {
                sum += f[i];
            }
        }
        assert!(sum.abs() < 1e-9 * scale, "axis {axis}: {sum}");
    }
}

#[test]
fn bad_params_are_rejected_by_name() {
    let mut p = WagonParams::loaded();
    p.car_body.mass_kg = -98_000.0;
    assert_eq!(
        p.validate().map_err(|e| e.name),
        Err("wagon.car_body.mass_kg")
    );
    let mut p = WagonParams::loaded();
    p.wheelset.axle_torsion_n_m_per_rad = 0.0;
    assert_eq!(
        p.validate().map_err(|e| e.name),
        Err("wagon.wheelset.axle_torsion_n_m_per_rad")
    );
    let mut p = WagonParams::tare();
    p.spring_nest.vertical_n_per_m = f64::NAN;
    assert_eq!(
        p.validate().map_err(|e| e.name),
        Err("spring_nest.vertical_n_per_m")
    );
}

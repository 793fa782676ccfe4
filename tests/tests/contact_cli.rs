//! End-to-end tests of `railslip contact hertz|kalker|creep`: the JSON keys the issue fixes,
//! the numbers against closed forms and published tables, and clean rejection of bad input.

use railslip_tests::{railslip_json, railslip_rejects};

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v.get(key)
        .and_then(|x| x.as_f64())
        .unwrap_or_else(|| panic!("missing numeric key {key} in {v}"))
}

/// Equal relative curvatures make a circle: a = b = (3NR/(4E*))^{1/3}, δ = a²/R and
/// p0 = 3N/(2πa²) (Johnson 1985, §4.2). Wheel R = 0.5 m, conical tread, rail crown 0.5 m
/// gives A = B = 1 /m, i.e. an equivalent sphere of R = 0.5 m.
#[test]
fn hertz_circle_matches_closed_form() {
    let v = railslip_json(&[
        "contact",
        "hertz",
        "--load",
        "100000",
        "--wheel-radius",
        "0.5",
        "--wheel-profile-radius",
        "inf",
        "--rail-profile-radius",
        "0.5",
        "--young",
        "2.1e11",
        "--poisson",
        "0.3",
    ]);
    let e_star = 2.1e11 / (2.0 * (1.0 - 0.09));
    let r: f64 = 0.5;
    let n: f64 = 1.0e5;
    let a = (3.0 * n * r / (4.0 * e_star)).cbrt();
    let rel = |x: f64, y: f64| ((x - y) / y).abs();
    assert!(rel(num(&v, "a_m"), a) < 1e-9, "{v}");
    assert!(rel(num(&v, "b_m"), a) < 1e-9, "{v}");
    assert!(rel(num(&v, "approach_m"), a * a / r) < 1e-9, "{v}");
    assert!(
        rel(
            num(&v, "p0_pa"),
            3.0 * n / (2.0 * std::f64::consts::PI * a * a)
        ) < 1e-9,
        "{v}"
    );
    // dN/dδ = 1.5 N/δ for N ∝ δ^{3/2}.
    assert!(
        rel(num(&v, "stiffness_n_per_m"), 1.5 * n / (a * a / r)) < 1e-9,
        "{v}"
    );
}

/// Wheel R = 0.425 m, conical tread, rail crown R300: θ ≈ 80°, so the ellipse is longer
/// in the rolling direction with m/n ≈ 1.26 (docs/models.md §3.1, table m/n at 80°).
#[test]
fn hertz_tread_contact_is_long_in_rolling_direction() {
    let v = railslip_json(&[
        "contact",
        "hertz",
        "--load",
        "130000",
        "--wheel-radius",
        "0.425",
        "--wheel-profile-radius",
        "inf",
        "--rail-profile-radius",
        "0.3",
    ]);
    let ratio = num(&v, "a_m") / num(&v, "b_m");
    assert!((ratio - 1.26).abs() < 0.02, "a/b = {ratio}");
    // Linearised stiffness about 1.5e9 N/m at 130 kN (docs/models.md §3.1), ±10 %.
    let k = num(&v, "stiffness_n_per_m");
    assert!((k / 1.5e9 - 1.0).abs() < 0.10, "k = {k}");
}

/// Kalker 1990 Table E.3 at ν = 0.25, a/b = 0.5: 3.62, 3.01, 0.929, 1.93 (C33 via
/// docs/models.md §3.2); the CLI must print the table value at a grid point.
#[test]
fn kalker_grid_point_matches_table() {
    let v = railslip_json(&[
        "contact",
        "kalker",
        "--a-over-b",
        "0.5",
        "--poisson",
        "0.25",
    ]);
    for (key, want) in [("c11", 3.62), ("c22", 3.01), ("c23", 0.929), ("c33", 1.93)] {
        assert!((num(&v, key) - want).abs() < 1e-9, "{key}: {v}");
    }
}

/// At a tiny creepage the saturated force equals the linear one within 0.5 % (the JV
/// cubic deviates by u/3), and its value is −G ab C11 ξx.
#[test]
fn creep_small_creepage_is_linear() {
    let v = railslip_json(&[
        "contact",
        "creep",
        "--load",
        "100000",
        "--a",
        "0.006",
        "--b",
        "0.006",
        "--creepage-x",
        "1e-6",
        "--creepage-y",
        "0",
        "--spin",
        "0",
        "--mu",
        "0.3",
        "--shear-modulus",
        "8e10",
        "--poisson",
        "0.25",
    ]);
    let linear = -8e10 * 0.006 * 0.006 * 4.12 * 1e-6; // C11(1, 0.25) = 4.12
    assert!((num(&v, "linear_fx_n") / linear - 1.0).abs() < 1e-9, "{v}");
    assert!((num(&v, "fx_n") / linear - 1.0).abs() < 5e-3, "{v}");
    assert_eq!(v["saturated"], serde_json::Value::Bool(false));
}

/// A large creepage saturates the force at μN, in the direction of the linear force.
#[test]
fn creep_large_creepage_saturates_at_mu_n() {
    let v = railslip_json(&[
        "contact",
        "creep",
        "--load",
        "100000",
        "--a",
        "0.006",
        "--b",
        "0.005",
        "--creepage-x",
        "0.01",
        "--creepage-y",
        "-0.01",
        "--spin",
        "0.2",
        "--mu",
        "0.3",
    ]);
    let f = num(&v, "fx_n").hypot(num(&v, "fy_n"));
    assert!((f / 30_000.0 - 1.0).abs() < 1e-12, "|F| = {f}");
    let dir_sat = num(&v, "fy_n").atan2(num(&v, "fx_n"));
    let dir_lin = num(&v, "linear_fy_n").atan2(num(&v, "linear_fx_n"));
    assert!((dir_sat - dir_lin).abs() < 1e-12);
    assert_eq!(v["saturated"], serde_json::Value::Bool(true));
}

const HERTZ_OK: [&str; 10] = [
    "--load",
    "100000",
    "--wheel-radius",
    "0.425",
    "--wheel-profile-radius",
    "inf",
    "--rail-profile-radius",
    "0.3",
    "--poisson",
    "0.3",
];

fn hertz_with(key: &str, value: &str) -> Vec<String> {
    let mut args: Vec<String> = vec!["contact".into(), "hertz".into()];
    let mut it = HERTZ_OK.iter();
    while let (Some(k), Some(v)) = (it.next(), it.next()) {
        args.push((*k).into());
        args.push(if *k == key { value.into() } else { (*v).into() });
    }
    args
}

#[test]
fn hertz_rejects_bad_input_naming_the_quantity() {
    for (key, value, names) in [
        ("--load", "-5", "load_n"),
        ("--load", "0", "load_n"),
        ("--wheel-radius", "0", "radius"),
        ("--wheel-radius", "NaN", "radius"),
        ("--rail-profile-radius", "0", "radius"),
        ("--poisson", "0.5", "poisson"),
        ("--poisson", "-0.1", "poisson"),
    ] {
        let args = hertz_with(key, value);
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let err = railslip_rejects(&refs);
        assert!(
            err.contains(names),
            "{key} {value}: error should name {names}: {err}"
        );
    }
}

#[test]
fn kalker_rejects_bad_input() {
    for (g, nu, names) in [
        ("0", "0.3", "a_over_b"),
        ("-1", "0.3", "a_over_b"),
        ("NaN", "0.3", "a_over_b"),
        ("1", "0.5", "poisson"),
        ("1", "-0.01", "poisson"),
    ] {
        let err = railslip_rejects(&["contact", "kalker", "--a-over-b", g, "--poisson", nu]);
        assert!(err.contains(names), "{g} {nu}: {err}");
    }
}

#[test]
fn creep_rejects_bad_input() {
    let base = [
        "contact",
        "creep",
        "--load",
        "1e5",
        "--a",
        "0.006",
        "--b",
        "0.005",
        "--creepage-x",
        "0.001",
        "--creepage-y",
        "0",
        "--spin",
        "0",
        "--mu",
        "0.3",
    ];
    for (key, value, names) in [
        ("--load", "-1", "normal_n"),
        ("--a", "0", "a_m"),
        ("--b", "-0.001", "b_m"),
        ("--mu", "0", "mu"),
        ("--creepage-x", "inf", "creepage_x"),
    ] {
        let args: Vec<&str> = base
            .iter()
            .enumerate()
            .map(|(i, a)| {
                if i > 0 && base[i - 1] == key {
                    value
                } else {
                    a
                }
            })
            .collect();
        let err = railslip_rejects(&args);
        assert!(err.contains(names), "{key} {value}: {err}");
    }
}

#[test]
fn unknown_option_is_rejected() {
    let err = railslip_rejects(&["contact", "kalker", "--a-over-b", "1", "--bogus", "2"]);
    assert!(err.contains("--bogus"), "{err}");
}

//! Alignment tests across the segments: closed forms, independent quadrature, joins, symmetry,
//! rates, balance and validation.
#![allow(
    clippy::excessive_precision,
    reason = "reference values are quoted to the digits they were computed with"
)]

use super::*;
use core::f64::consts::PI;

const R: f64 = 240.0;
const LT: f64 = 50.0;
const V_MPS: f64 = 50.0 / 3.6;

fn paper() -> Alignment {
    Alignment::new(CurveParams::paper_240m()).unwrap()
}

#[test]
fn paper_curve_matches_independent_quadrature() {
    // (s, x, y, ψ) from mpmath 1.3 at 30 digits: x = ∫cos ψ ds, y = ∫sin ψ ds by adaptive
    // quadrature over the piecewise heading, sharing no code with the Fresnel series or the
    // arc formula. Tolerance 1e-12 m (f64 rounding on 300 m of track is ~3e-14 m) and 1e-14 rad.
    const REFERENCE: [(f64, f64, f64, f64); 8] = [
        (25.0, 25.0, 0.0, 0.0),
        (
            75.0,
            74.998_304_632_222_822_33,
            0.217_003_376_832_691_976,
            0.026_041_666_666_666_667,
        ),
        (
            100.0,
            99.945_773_775_021_465_65,
            1.734_766_003_353_336_486,
            0.104_166_666_666_666_667,
        ),
        (
            150.0,
            148.776_203_978_840_341_5,
            12.057_552_088_395_645_74,
            0.3125,
        ),
        (
            200.0,
            194.415_715_971_217_115_1,
            32.256_704_831_648_678_92,
            0.520_833_333_333_333_333,
        ),
        (
            225.0,
            215.535_232_144_769_449_6,
            45.622_551_479_594_879_31,
            0.598_958_333_333_333_333,
        ),
        (
            250.0,
            235.934_903_335_662_288_1,
            60.073_009_612_623_969_18,
            0.625,
        ),
        (
            275.0,
            256.208_981_323_292_735_6,
            74.700_441_436_135_523_05,
            0.625,
        ),
    ];
    let track = paper();
    for (s, x, y, psi) in REFERENCE {
        let p = track.at(s);
        assert!((p.x_m - x).abs() < 1e-12, "x({s}) = {}", p.x_m);
        assert!((p.y_m - y).abs() < 1e-12, "y({s}) = {}", p.y_m);
        assert!(
            (p.heading_rad - psi).abs() < 1e-14,
            "ψ({s}) = {}",
            p.heading_rad
        );
    }
}

#[test]
fn entry_transition_follows_the_clothoid_closed_forms() {
    // κ = σ/(RL), ψ = σ²/(2RL), h = 65 mm σ/L, dh/ds = 1.3 mm/m (docs/models.md §7); tolerances
    // are a few ulp of each quantity. y against the cubic σ³/(6RL): the exact offset is smaller
    // by the factor (1 − ψ²/14 + …), so the bound is ψ²/14 relative plus rounding.
    let track = paper();
    for sigma in [1.0, 10.0, 25.0, 40.0, 49.999] {
        let p = track.at(50.0 + sigma);
        assert_eq!(p.segment, Segment::EntryTransition);
        let psi = sigma * sigma / (2.0 * R * LT);
        assert!((p.curvature_per_m - sigma / (R * LT)).abs() < 1e-18);
        assert!((p.heading_rad - psi).abs() < 1e-16);
        assert!((p.cant_m - 0.065 * sigma / LT).abs() < 1e-16);
        assert!((p.cant_rate_per_m - 1.3e-3).abs() < 1e-18);
        assert!((p.curvature_rate_per_m2 - 1.0 / (R * LT)).abs() < 1e-20);
        let cubic = sigma.powi(3) / (6.0 * R * LT);
        let shortfall = 1.0 - p.y_m / cubic;
        assert!(
            shortfall >= 0.0 && shortfall <= psi * psi / 14.0 + 1e-12,
            "{sigma}: {shortfall}"
        );
    }
    // End of the transition: ψ = 0.104 rad (docs/models.md §7, ±0.0005 rounding), exactly L/(2R).
    let end = track.at(100.0);
    assert!((end.heading_rad - 0.104).abs() < 0.0005);
    assert!((end.heading_rad - LT / (2.0 * R)).abs() < 1e-16);
}

#[test]
fn joins_are_continuous() {
    // Both neighbouring segments' formulas evaluated at each join: positions to 1e-12 m,
    // heading and roll to 1e-15 rad, curvature to 1e-18 /m (1/R = 4e-3), cant to 1e-17 m.
    let track = paper();
    let [s1, s2, s3, s4, _] = track.segment_ends_m();
    let joins = [
        (s1, Segment::LeadIn, Segment::EntryTransition),
        (s2, Segment::EntryTransition, Segment::Arc),
        (s3, Segment::Arc, Segment::ExitTransition),
        (s4, Segment::ExitTransition, Segment::LeadOut),
    ];
    for (s, before, after) in joins {
        let (a, b) = (track.plan(before, s), track.plan(after, s));
        assert!(
            (a.x_m - b.x_m).abs() < 1e-12 && (a.y_m - b.y_m).abs() < 1e-12,
            "{s}: {a:?} {b:?}"
        );
        assert!((a.heading_rad - b.heading_rad).abs() < 1e-15, "{s}");
        assert!((a.curvature_per_m - b.curvature_per_m).abs() < 1e-18, "{s}");
        let (ha, hb) = (track.cant(before, s).0, track.cant(after, s).0);
        assert!((ha - hb).abs() < 1e-17, "{s}");
    }
}

#[test]
fn exit_transition_mirrors_the_entry() {
    // The curve is symmetric about the normal to the mean heading Ψ/2 through the arc's middle:
    // s ↔ total − s gives the same curvature and cant, heading Ψ − ψ, and the mirrored point.
    // Tolerances: 1e-11 m (rounding over 300 m), 1e-15 rad, 1e-18 /m, 1e-17 m.
    let track = paper();
    let total = track.total_length_m();
    assert_eq!(total, 300.0);
    let turn = (2.0 * LT / 2.0 + 100.0) / R;
    let mid = track.at(total / 2.0);
    assert!((mid.heading_rad - turn / 2.0).abs() < 1e-15);
    let (nx, ny) = (libm::cos(turn / 2.0), libm::sin(turn / 2.0));
    for d in [0.0, 10.0, 50.5, 62.5, 99.0, 120.0, 149.0] {
        let (p, q) = (track.at(d), track.at(total - d));
        assert!((p.curvature_per_m - q.curvature_per_m).abs() < 1e-18, "{d}");
        assert!((p.cant_m - q.cant_m).abs() < 1e-17, "{d}");
        assert!((p.cant_rate_per_m + q.cant_rate_per_m).abs() < 1e-18, "{d}");
        assert!(
            (p.heading_rad - (turn - q.heading_rad)).abs() < 1e-15,
            "{d}"
        );
        let along = (p.x_m - mid.x_m) * nx + (p.y_m - mid.y_m) * ny;
        let (mx, my) = (p.x_m - 2.0 * along * nx, p.y_m - 2.0 * along * ny);
        assert!(
            (mx - q.x_m).abs() < 1e-11 && (my - q.y_m).abs() < 1e-11,
            "{d}"
        );
    }
}

#[test]
fn segments_curvature_and_cant_along_the_paper_curve() {
    let track = paper();
    let cases = [
        (-5.0, Segment::LeadIn, 0.0, 0.0),
        (10.0, Segment::LeadIn, 0.0, 0.0),
        (50.0, Segment::EntryTransition, 0.0, 0.0),
        (100.0, Segment::Arc, 1.0 / R, 0.065),
        (175.0, Segment::Arc, 1.0 / R, 0.065),
        (225.0, Segment::ExitTransition, 25.0 / (R * LT), 0.0325),
        (250.0, Segment::LeadOut, 0.0, 0.0),
        (310.0, Segment::LeadOut, 0.0, 0.0),
    ];
    for (s, segment, kappa, cant) in cases {
        let p = track.at(s);
        assert_eq!(p.segment, segment, "{s}");
        assert!((p.curvature_per_m - kappa).abs() < 1e-18, "{s}");
        assert!((p.cant_m - cant).abs() < 1e-17, "{s}");
    }
    assert_eq!(track.at(225.0).cant_rate_per_m, -1.3e-3);
    // Roll: 65 mm over 1.135 m on a left-hand curve lowers the left rail: negative.
    let arc = track.at(175.0);
    assert!((arc.roll_rad + libm::asin(0.065 / 1.135)).abs() < 1e-16);
    // Beyond both ends the tangents continue straight.
    let before = track.at(-5.0);
    assert_eq!(
        (before.x_m, before.y_m, before.heading_rad),
        (-5.0, 0.0, 0.0)
    );
    let (end, past) = (track.at(300.0), track.at(310.0));
    assert!((past.x_m - end.x_m - 10.0 * libm::cos(0.625)).abs() < 1e-12);
    assert!((past.y_m - end.y_m - 10.0 * libm::sin(0.625)).abs() < 1e-12);
    let lost = track.at(f64::NAN);
    assert!(lost.x_m.is_nan() && lost.y_m.is_nan());
}

#[test]
fn rates_at_fifty_km_h() {
    let track = paper();
    let s = 75.0;
    // Cant rate V dh/ds = 13.889 × 1.3e-3 m/s, to rounding.
    assert!((track.cant_rate_mps(s, V_MPS) - V_MPS * 1.3e-3).abs() < 1e-17);
    // docs/models.md §7: roll rate ≈ 0.016 rad/s at 50 km/h (b_c = 1.135 m), ±0.0005 for its two
    // figures; negative (left rail going down) on a left-hand entry. It must be the time
    // derivative of roll_rad: central difference over ±1 mm, tolerance 1e-9 relative.
    let rate = track.roll_rate_rad_per_s(s, V_MPS);
    assert!((rate + 0.016).abs() < 0.0005, "{rate}");
    let ds = 1e-3;
    let numeric = (track.at(s + ds).roll_rad - track.at(s - ds).roll_rad) / (2.0 * ds) * V_MPS;
    assert!((rate / numeric - 1.0).abs() < 1e-9);
    // Plan-view jerk V³ dκ/ds = 0.223 m/s³ (docs/models.md §7, ±0.0005).
    let jerk = V_MPS.powi(3) * track.at(s).curvature_rate_per_m2;
    assert!((jerk - 0.223).abs() < 0.0005, "{jerk}");
    assert_eq!(track.roll_rate_rad_per_s(175.0, V_MPS), 0.0);
}

#[test]
fn right_hand_curve_is_the_mirror_image() {
    // y, heading, curvature and roll change sign; x, cant and its rate do not. Rounding only.
    let left = paper();
    let right = Alignment::new(CurveParams {
        direction: CurveDirection::Right,
        ..CurveParams::paper_240m()
    })
    .unwrap();
    for s in [20.0, 60.0, 100.0, 180.0, 230.0, 280.0] {
        let (l, r) = (left.at(s), right.at(s));
        assert!(
            (l.x_m - r.x_m).abs() < 1e-12 && (l.y_m + r.y_m).abs() < 1e-12,
            "{s}"
        );
        assert!((l.heading_rad + r.heading_rad).abs() < 1e-15);
        assert!((l.curvature_per_m + r.curvature_per_m).abs() < 1e-18);
        assert!((l.roll_rad + r.roll_rad).abs() < 1e-16);
        assert_eq!((l.cant_m, l.cant_rate_per_m), (r.cant_m, r.cant_rate_per_m));
    }
}

#[test]
fn balance_on_the_arc_and_along_the_curve() {
    // docs/models.md §7 table values for both cant bases (full check in balance.rs): ±0.5 mm.
    for (base, h_eq) in [(CANT_BASE_GAUGE_M, 0.087), (DEFAULT_CANT_BASE_M, 0.093)] {
        let track = Alignment::new(CurveParams {
            cant_base_m: base,
            ..CurveParams::paper_240m()
        })
        .unwrap();
        let b = track.balance(V_MPS);
        assert!((b.equilibrium_cant_m - h_eq).abs() <= 0.0005, "{b:?}");
        assert_eq!(track.balance_at(175.0, V_MPS), b);
    }
    // On the tangent nothing is unbalanced. Halfway up the ramp the curvature is halved, so
    // with x = V²/(gR) the equilibrium cant b x/√(1 + x²) becomes b (x/2)/√(1 + x²/4):
    // tolerance 1e-15 relative (rounding), which a small-angle form (ratio exactly ½) fails.
    let track = paper();
    assert_eq!(
        track.balance_at(10.0, V_MPS).unbalanced_lateral_accel_mps2,
        0.0
    );
    let (half, full) = (track.balance_at(75.0, V_MPS), track.balance(V_MPS));
    let x = V_MPS * V_MPS / (GRAVITY_MPS2 * R);
    let expected = 0.5 * libm::sqrt(1.0 + x * x) / libm::sqrt(1.0 + x * x / 4.0);
    assert!((half.equilibrium_cant_m / full.equilibrium_cant_m / expected - 1.0).abs() < 1e-15);
}

#[test]
fn zero_length_parts_give_finite_geometry() {
    // No transitions (curvature and cant step at the arc) and no arc: nothing divides by zero.
    for (transition_m, arc_m) in [(0.0, 100.0), (50.0, 0.0), (0.0, 0.0)] {
        let track = Alignment::new(CurveParams {
            transition_m,
            arc_m,
            ..CurveParams::paper_240m()
        })
        .unwrap();
        let total = track.total_length_m();
        for i in 0..=40 {
            let p = track.at(total * f64::from(i) / 40.0);
            let fields = [
                p.x_m,
                p.y_m,
                p.heading_rad,
                p.curvature_per_m,
                p.cant_m,
                p.roll_rad,
            ];
            assert!(fields.iter().all(|v| v.is_finite()), "{p:?}");
        }
        let turn = (transition_m + arc_m) / R;
        assert!((track.at(total).heading_rad - turn).abs() < 1e-15);
    }
}

#[test]
fn quarter_turn_transitions_are_accepted() {
    // transition_m = πR turns each clothoid by π/2, the largest accepted; one millimetre more
    // is rejected.
    let p = CurveParams {
        transition_m: PI * R,
        ..CurveParams::paper_240m()
    };
    let track = Alignment::new(p).unwrap();
    assert!((track.at(50.0 + PI * R).heading_rad - PI / 2.0).abs() < 1e-15);
    let too_long = CurveParams {
        transition_m: PI * R + 1e-3,
        ..p
    };
    assert_eq!(
        Alignment::new(too_long).unwrap_err().name,
        "alignment.transition_m"
    );
}

#[test]
fn bad_parameters_name_the_field() {
    let base = CurveParams::paper_240m();
    let name = |p: CurveParams| Alignment::new(p).unwrap_err().name;
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    for radius_m in [0.0, -240.0, nan, inf] {
        assert_eq!(name(CurveParams { radius_m, ..base }), "alignment.radius_m");
    }
    for lead_in_m in [-1.0, nan, inf] {
        assert_eq!(
            name(CurveParams { lead_in_m, ..base }),
            "alignment.lead_in_m"
        );
    }
    for transition_m in [-1.0, nan] {
        assert_eq!(
            name(CurveParams {
                transition_m,
                ..base
            }),
            "alignment.transition_m"
        );
    }
    for arc_m in [-0.1, nan] {
        assert_eq!(name(CurveParams { arc_m, ..base }), "alignment.arc_m");
    }
    assert_eq!(
        name(CurveParams {
            lead_out_m: -1.0,
            ..base
        }),
        "alignment.lead_out_m"
    );
    for cant_base_m in [0.0, -1.0, nan] {
        assert_eq!(
            name(CurveParams {
                cant_base_m,
                ..base
            }),
            "alignment.cant_base_m"
        );
    }
    for cant_m in [-0.01, 1.135, 2.0, nan] {
        assert_eq!(name(CurveParams { cant_m, ..base }), "alignment.cant_m");
    }
    let huge = CurveParams {
        lead_in_m: f64::MAX,
        lead_out_m: f64::MAX,
        ..base
    };
    assert_eq!(name(huge), "alignment.total_length_m");
    assert!(Alignment::new(base).is_ok());
    assert_eq!(CurveParams::default(), base);
}

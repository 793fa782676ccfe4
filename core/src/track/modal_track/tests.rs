//! Unit tests of [`ModalTrack`]: construction errors, the matrix-free products, the step's
//! statics and energy behaviour, the interface, and the window jump.

use crate::Side;
use proptest::prelude::*;

use super::*;
use crate::track::support::SupportLayer;
use crate::track::{
    FIELDS, PointLoad, RAILS, RailContactPoint, RailSection, TrackParams, WindowParams,
};

type Small = ModalTrack<32, 15>;

fn params() -> TrackParams {
    TrackParams::default()
}

/// The time step of the tests, s: 1e-4 (docs/models.md §6: about 1e-4 s for the implicit
/// scheme).
const H: f64 = 1e-4;

/// Entries for [`modal_from`]: enough for any mode count the tests use (up to 64).
const ENTRIES: usize = RAILS * FIELDS * 64;

/// Any modal vector's raw entries, in (−1, 1).
fn unit_entries() -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(-1.0..1.0_f64, ENTRIES)
}

/// A modal vector from entries in (−1, 1), scaled by 1e-3/n so the series stay smooth.
fn modal_from<const M: usize>(u: &[f64]) -> ModalVector<M> {
    let mut v = ModalVector::ZERO;
    let mut u = u.iter().cycle();
    for rail in v.values.iter_mut() {
        for field in rail.iter_mut() {
            for (n, x) in field.iter_mut().enumerate() {
                *x = 1e-3 * u.next().copied().unwrap_or(0.0) / (n + 1) as f64;
            }
        }
    }
    v
}

/// A fixed smooth modal vector for tests that need some state but assert for any:
/// entries 1e-3·sin(k·(i + 1))/n, distinct for each `k`.
fn smooth<const M: usize>(k: f64) -> ModalVector<M> {
    let u: Vec<f64> = (0..ENTRIES)
        .map(|i| libm::sin(k * (i + 1) as f64))
        .collect();
    modal_from(&u)
}

// ----- construction ------------------------------------------------------------------

#[test]
fn defaults_build_and_report_their_geometry() {
    let t = Small::new(params(), H).unwrap();
    assert_eq!(Small::BAYS, 16);
    assert!((t.window_length_m() - 16.0 * 0.685).abs() < 1e-12);
    assert!((t.jump_length_m() - 4.0 * 0.685).abs() < 1e-12);
    assert_eq!(t.alias_count(), 2);
    assert!(t.explicit_ratio() > 0.0 && t.explicit_ratio() < 0.2);
    assert_eq!(t.sleeper_window_position_m(0), Some(0.685));
    assert_eq!(t.sleeper_window_position_m(15), None);
    // The pinned-pinned mode n = bays vanishes at every sleeper.
    for row in t.sleeper_shapes() {
        assert!(row[15].abs() < 1e-13);
    }
}

#[test]
fn too_few_modes_for_the_window_is_rejected() {
    let e = ModalTrack::<16, 31>::new(params(), H).unwrap_err();
    assert_eq!(
        e,
        TrackError::TooFewModes {
            modes: 16,
            bays: 32
        }
    );
    // Exactly one mode per bay is enough.
    ModalTrack::<16, 15>::new(params(), H).unwrap();
}

#[test]
fn a_window_without_sleepers_is_rejected() {
    let e = ModalTrack::<8, 0>::new(params(), H).unwrap_err();
    assert_eq!(e, TrackError::TooFewBays { bays: 1 });
}

#[test]
fn non_positive_physical_parameters_are_rejected_with_their_name() {
    let cases: [(TrackParams, &str); 5] = [
        (
            TrackParams {
                sleeper_spacing_m: 0.0,
                ..params()
            },
            "track.sleeper_spacing_m",
        ),
        (
            TrackParams {
                support: SupportLayer {
                    pad_vertical_stiffness_n_per_m: -1.5e8,
                    ..SupportLayer::DEFAULT
                },
                ..params()
            },
            "track.support.pad_vertical_stiffness_n_per_m",
        ),
        (
            TrackParams {
                support: SupportLayer {
                    fastener_lateral_stiffness_n_per_m: 0.0,
                    ..SupportLayer::DEFAULT
                },
                ..params()
            },
            "track.support.fastener_lateral_stiffness_n_per_m",
        ),
        (
            TrackParams {
                rail: RailSection {
                    density_kg_m3: 0.0,
                    ..RailSection::AS60
                },
                ..params()
            },
            "track.rail.density_kg_m3",
        ),
        (
            TrackParams {
                rail: RailSection {
                    area_m2: -7.7e-3,
                    ..RailSection::AS60
                },
                ..params()
            },
            "track.rail.area_m2",
        ),
    ];
    for (p, name) in cases {
        match Small::new(p, H) {
            Err(TrackError::Param(e)) => assert_eq!(e.name, name),
            other => panic!("{name}: expected a parameter error, got {other:?}"),
        }
    }
    match Small::new(params(), f64::NAN) {
        Err(TrackError::Param(e)) => assert_eq!(e.name, "track.time_step_s"),
        other => panic!("expected a parameter error for the step, got {other:?}"),
    }
}

#[test]
fn jump_rules_that_lose_the_contact_are_rejected() {
    let with = |window: WindowParams| TrackParams { window, ..params() };
    let e = Small::new(
        with(WindowParams {
            jump_bays: 0,
            ..WindowParams::DEFAULT
        }),
        H,
    )
    .unwrap_err();
    assert_eq!(
        e,
        TrackError::JumpBays {
            jump_bays: 0,
            bays: 16
        }
    );
    let e = Small::new(
        with(WindowParams {
            jump_bays: 16,
            ..WindowParams::DEFAULT
        }),
        H,
    )
    .unwrap_err();
    assert_eq!(
        e,
        TrackError::JumpBays {
            jump_bays: 16,
            bays: 16
        }
    );
    let e = Small::new(
        with(WindowParams {
            lead_margin_m: 9.0,
            ..WindowParams::DEFAULT
        }),
        H,
    )
    .unwrap_err();
    assert!(
        matches!(e, TrackError::LeadMargin { max_m, .. } if (max_m - 12.0 * 0.685).abs() < 1e-12)
    );
}

#[test]
fn a_step_too_large_for_the_explicit_supports_is_rejected() {
    // 128 modes on 16 bays: 8 modes alias onto each sleeper pattern; at 4e-4 s the explicit
    // support terms are unstable (ρ_e > 1), at the default 1e-4 s they are not.
    match ModalTrack::<128, 15>::new(params(), 4e-4) {
        Err(TrackError::StepTooLarge { ratio, .. }) => assert!(ratio >= 1.0, "{ratio}"),
        other => panic!(
            "expected StepTooLarge, got {:?}",
            other.map(|t| t.explicit_ratio())
        ),
    }
    let t = ModalTrack::<128, 15>::new(params(), H).unwrap();
    assert!(t.explicit_ratio() < 1.0);
}

#[test]
fn just_below_the_stability_limit_free_vibration_stays_bounded() {
    // Pick the step that puts ρ_e at 0.97 for 128 modes on 16 bays, undamped rail, and
    // check E* stays constant: the exact criterion of newmark.rs, on the full track.
    let base = TrackParams {
        rail: RailSection::AS60.undamped(),
        support: SupportLayer::DEFAULT.undamped(),
        ..params()
    };
    let ratio_at = |h: f64| crate::track::newmark::support_ratio(&base, h, 128, 16);
    // Undamped, ρ_e ∝ h²: scale to 0.97.
    let h = 1e-4 * libm::sqrt(0.97 / ratio_at(1e-4));
    let mut t = ModalTrack::<128, 15>::new(base, h).unwrap();
    assert!((t.explicit_ratio() - 0.97).abs() < 1e-9);
    free_vibration(&mut t);
    t.solve();
    let e0 = t.energy().newmark_j;
    for _ in 0..3000 {
        t.solve();
    }
    let e = t.energy();
    assert!(
        (e.newmark_j / e0 - 1.0).abs() < 1e-9,
        "{} vs {e0}",
        e.newmark_j
    );
    assert!(e.kinetic_j + e.strain_j < 50.0 * e0, "bounded");
}

// ----- matrix-free products --------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn stiffness_and_damping_products_are_symmetric(ux in unit_entries(), uy in unit_entries()) {
        let t = Small::new(params(), H).unwrap();
        let (x, y) = (modal_from::<32>(&ux), modal_from::<32>(&uy));
        let (mut kx, mut ky) = (ModalVector::ZERO, ModalVector::ZERO);
        // NOTE: yᵀKx and xᵀKy may cancel far below their terms, so the rounding bound is
        // relative to ‖y‖·‖Kx‖ (Cauchy–Schwarz bounds every term's sum), not to the result.
        let scale = |u: &ModalVector<32>, v: &ModalVector<32>| {
            libm::sqrt(u.dot(u)) * libm::sqrt(v.dot(v))
        };
        t.apply_stiffness(&x, &mut kx);
        t.apply_stiffness(&y, &mut ky);
        let (a, b) = (y.dot(&kx), x.dot(&ky));
        let tol = 1e-12 * scale(&y, &kx).max(scale(&x, &ky));
        prop_assert!((a - b).abs() <= tol, "{a} {b}");
        t.apply_damping(&x, &mut kx);
        t.apply_damping(&y, &mut ky);
        let (a, b) = (y.dot(&kx), x.dot(&ky));
        let tol = 1e-12 * scale(&y, &kx).max(scale(&x, &ky));
        prop_assert!((a - b).abs() <= tol, "{a} {b}");
        // Positive definite on a random vector.
        t.apply_stiffness(&x, &mut kx);
        prop_assert!(x.dot(&kx) > 0.0);
    }

    #[test]
    fn support_product_equals_the_sum_over_sleepers_of_local_springs(u in unit_entries()) {
        // xᵀK_s x = Σⱼ k_v w(xⱼ)² + k_l (v − e θx)(xⱼ)² + k_r θx(xⱼ)², evaluated with libm::sin.
        let t = Small::new(params(), H).unwrap();
        let x = modal_from::<32>(&u);
        let mut kx = ModalVector::ZERO;
        t.apply_support_stiffness(&x, &mut kx);
        let s = t.support_equivalent();
        let e = t.params().rail.foot_offset_m;
        let l = t.window_length_m();
        let mut direct = 0.0;
        for j in 1..16 {
            let xi = j as f64 * 0.685;
            for r in 0..2 {
                let eval = |f: usize| -> f64 {
                    (0..32)
                        .map(|n| {
                            x.values[r][f][n]
                                * libm::sin((n + 1) as f64 * core::f64::consts::PI * xi / l)
                        })
                        .sum()
                };
                let (w, v, th) = (eval(VERT), eval(LAT), eval(TORS));
                direct += s.vertical_stiffness_n_per_m * w * w
                    + s.lateral_stiffness_n_per_m * (v - e * th) * (v - e * th)
                    + s.roll_stiffness_n_m_per_rad * th * th;
            }
        }
        let via = x.dot(&kx);
        prop_assert!((via / direct - 1.0).abs() < 1e-11, "{via} {direct}");
    }
}

/// The step's support forces (ΦᵀΦ in closed form, `aliasing.rs`) against the plain
/// per-sleeper products of `matrices.rs`.
fn step_support_forces_match_the_products<const M: usize, const S: usize>(q: &[f64], v: &[f64]) {
    let mut t = ModalTrack::<M, S>::new(params(), H).unwrap();
    t.state_mut().displacement = modal_from::<M>(q);
    t.state_mut().velocity = modal_from::<M>(v);
    t.support_forces();
    let (mut kq, mut cv) = (ModalVector::ZERO, ModalVector::ZERO);
    t.apply_support_stiffness(&t.state().displacement, &mut kq);
    t.apply_support_damping(&t.state().velocity, &mut cv);
    let mut expected = ModalVector::<M>::ZERO;
    for (e, (k, c)) in expected.values.iter_mut().flatten().flatten().zip(
        kq.values
            .iter()
            .flatten()
            .flatten()
            .zip(cv.values.iter().flatten().flatten()),
    ) {
        *e = -(k + c);
    }
    let scale = expected
        .values
        .iter()
        .flatten()
        .flatten()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    let got = t.load().values.iter().flatten().flatten();
    for (i, (g, e)) in got
        .zip(expected.values.iter().flatten().flatten())
        .enumerate()
    {
        assert!(
            (g - e).abs() <= 1e-12 * scale,
            "{M} modes, {S} sleepers, {i}: {g} vs {e}"
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn step_support_forces_are_the_support_matrix_products(
        q in unit_entries(),
        v in unit_entries(),
    ) {
        // Modes that alias once (32 on 16 bays, 21 on 17), none (30 on 30: only the
        // pinned-pinned mode 30), and over two whole periods 2N (40 on 10 bays).
        step_support_forces_match_the_products::<32, 15>(&q, &v);
        step_support_forces_match_the_products::<21, 16>(&q, &v);
        step_support_forces_match_the_products::<30, 29>(&q, &v);
        step_support_forces_match_the_products::<40, 9>(&q, &v);
    }
}

// ----- statics ------------------------------------------------------------------------

/// Settles the track under `loads` (damped), returning the number of steps taken.
fn settle<const M: usize, const S: usize>(
    t: &mut ModalTrack<M, S>,
    loads: &[PointLoad],
    steps: usize,
) {
    for _ in 0..steps {
        t.step(loads).unwrap();
    }
}

/// Heavy rail damping (ζ ≈ 0.3 at 850 Hz) so that statics settle in a few thousand steps;
/// the equilibrium does not depend on damping.
fn settling() -> TrackParams {
    TrackParams {
        rail: RailSection {
            stiffness_damping_s: 1e-4,
            ..RailSection::AS60
        },
        ..params()
    }
}

#[test]
fn a_constant_load_settles_to_the_static_equilibrium() {
    let mut t = Small::new(settling(), H).unwrap();
    let x = 5.5;
    let loads = [PointLoad {
        rail: Side::Left,
        x_m: x,
        load: RailLoad::vertical(100e3),
    }];
    settle(&mut t, &loads, 3000);
    // Residual of K q = F, relative to F.
    let mut kq = ModalVector::ZERO;
    let f = {
        let mut probe = t.clone();
        probe.add_load(Side::Left, x, &loads[0].load).unwrap();
        *probe.load()
    };
    t.apply_stiffness(&t.state().displacement, &mut kq);
    let mut res = 0.0;
    for (a, b) in kq
        .values
        .iter()
        .flatten()
        .flatten()
        .zip(f.values.iter().flatten().flatten())
    {
        res += (a - b) * (a - b);
    }
    let rel = libm::sqrt(res / f.dot(&f));
    assert!(rel < 1e-6, "relative residual {rel}");
    let p = t.rail_point(Side::Left, x).unwrap();
    assert!(
        p.vertical_m > 0.7e-3 && p.vertical_m < 1.0e-3,
        "{}",
        p.vertical_m
    );
    assert!(p.vertical_mps.abs() < 1e-6);
    // The right rail is untouched.
    let q = t.rail_point(Side::Right, x).unwrap();
    assert_eq!(q, RailPoint::default());
}

#[test]
fn a_lateral_head_force_twists_the_rail_towards_the_force() {
    let mut t = Small::new(settling(), H).unwrap();
    let x = 5.5;
    let loads = [PointLoad {
        rail: Side::Right,
        x_m: x,
        load: RailLoad::lateral(20e3),
    }];
    settle(&mut t, &loads, 4000);
    let p = t.rail_point(Side::Right, x).unwrap();
    assert!(p.lateral_m > 0.0, "{p:?}");
    assert!(
        p.torsion_rad > 0.0,
        "a +y force above the shear centre gives +θx: {p:?}"
    );
    let e = t.params().rail.head_offset_m;
    assert!((p.head_lateral_m - (p.lateral_m + e * p.torsion_rad)).abs() < 1e-18);
    assert!(p.head_lateral_m > p.lateral_m);
    assert_eq!(p.vertical_m, 0.0);
}

#[test]
fn deflection_at_midspan_exceeds_that_above_a_sleeper() {
    let mut mid = Small::new(settling(), H).unwrap();
    let mut sl = Small::new(settling(), H).unwrap();
    let load = RailLoad::vertical(100e3);
    let (xm, xs) = (7.5 * 0.685, 8.0 * 0.685);
    settle(
        &mut mid,
        &[PointLoad {
            rail: Side::Left,
            x_m: xm,
            load,
        }],
        3000,
    );
    settle(
        &mut sl,
        &[PointLoad {
            rail: Side::Left,
            x_m: xs,
            load,
        }],
        3000,
    );
    let wm = mid.rail_point(Side::Left, xm).unwrap().vertical_m;
    let ws = sl.rail_point(Side::Left, xs).unwrap().vertical_m;
    assert!(wm > ws * 1.01, "midspan {wm} sleeper {ws}");
}

// ----- energy ------------------------------------------------------------------------

/// A free-vibration start: a smooth initial displacement in every field, at rest.
fn free_vibration<const M: usize, const S: usize>(t: &mut ModalTrack<M, S>) {
    let x = smooth::<M>(11.0);
    t.state_mut().displacement = x;
    t.settle_acceleration();
}

#[test]
fn without_damping_the_newmark_invariant_is_conserved_to_rounding() {
    let p = TrackParams {
        support: SupportLayer::DEFAULT.undamped(),
        rail: RailSection::AS60.undamped(),
        ..params()
    };
    let mut t = Small::new(p, H).unwrap();
    free_vibration(&mut t);
    // E* holds from the first step on (the first acceleration came from M, not M*).
    t.solve();
    let e0 = t.energy();
    let mut max_star: f64 = 0.0;
    let mut max_true: f64 = 0.0;
    for _ in 0..20_000 {
        t.solve();
        let e = t.energy();
        max_star = max_star.max((e.newmark_j / e0.newmark_j - 1.0).abs());
        let true_e = e.kinetic_j + e.strain_j;
        max_true = max_true.max((true_e / e0.newmark_j - 1.0).abs());
    }
    // SOURCE: newmark.rs: E* is exactly invariant; 20 000 steps of rounding stay below 1e-10
    // (found 2e-12).
    assert!(max_star < 1e-10, "E* drift {max_star}");
    // The true energy differs from E* by at most ρ_e times the kinetic energy.
    assert!(
        max_true <= t.explicit_ratio(),
        "true-energy deviation {max_true}"
    );
}

#[test]
fn with_damping_energy_decays_monotonically() {
    let mut t = Small::new(params(), H).unwrap();
    free_vibration(&mut t);
    t.solve();
    let e0 = t.energy().newmark_j;
    let mut prev = e0;
    for i in 0..5000 {
        t.solve();
        let e = t.energy().newmark_j;
        assert!(
            e <= prev + 1e-12 * e0,
            "step {i}: E* rose from {prev} to {e}"
        );
        prev = e;
    }
    // 0.5 s of the default damping removes almost everything (found 2e-9 of E*₀); the
    // slowest are the pinned-pinned modes (nodes at every sleeper), which decay only through
    // the rail's own damping, ζ ≈ 0.5 % at 416 Hz: e^(−2ζωt) ≈ 2e-6 after 0.5 s.
    assert!(prev < 1e-4 * e0, "{prev} of {e0}");
}

// ----- interface -------------------------------------------------------------------------

#[test]
fn positions_outside_the_window_are_reported_and_change_nothing() {
    let mut t = Small::new(params(), H).unwrap();
    let before = *t.state();
    let bad = [
        PointLoad {
            rail: Side::Left,
            x_m: 3.0,
            load: RailLoad::vertical(1e5),
        },
        PointLoad {
            rail: Side::Left,
            x_m: -0.1,
            load: RailLoad::vertical(1e5),
        },
    ];
    assert!(matches!(
        t.step(&bad),
        Err(TrackError::OutsideWindow { .. })
    ));
    assert_eq!(*t.state(), before);
    assert!(t.rail_point(Side::Left, 11.0).is_err());
    assert!(t.rail_point(Side::Left, f64::NAN).is_err());
    assert!(
        t.add_load(Side::Left, 20.0, &RailLoad::vertical(1.0))
            .is_err()
    );
    assert_eq!(*t.load(), ModalVector::ZERO);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn the_rail_point_is_the_series_at_that_point(
        q in unit_entries(),
        v in unit_entries(),
        at in 0.0..1.0_f64,
    ) {
        let mut t = Small::new(params(), H).unwrap();
        let x = modal_from::<32>(&q);
        t.state_mut().displacement = x;
        t.state_mut().velocity = modal_from::<32>(&v);
        let xi = at * t.window_length_m();
        let p = t.rail_point(Side::Right, xi).unwrap();
        let l = t.window_length_m();
        let series = |f: usize, cosine: bool| -> f64 {
            (0..32)
                .map(|n| {
                    let arg = (n + 1) as f64 * core::f64::consts::PI * xi / l;
                    x.values[1][f][n]
                        * if cosine {
                            libm::cos(arg)
                        } else {
                            libm::sin(arg)
                        }
                })
                .sum()
        };
        prop_assert!((p.lateral_m - series(LAT, false)).abs() < 1e-15);
        prop_assert!((p.vertical_m - series(VERT, false)).abs() < 1e-15);
        prop_assert!((p.pitch_rad - series(PITCH, true)).abs() < 1e-15);
        prop_assert!((p.yaw_rad - series(YAW, true)).abs() < 1e-15);
        prop_assert!((p.torsion_rad - series(TORS, false)).abs() < 1e-15);
    }
}

#[test]
fn identical_runs_give_identical_bits() {
    let run = || {
        let mut t = Small::new(params(), H).unwrap();
        for i in 0..500 {
            let x = 4.0 + 13.9 * 1e-4 * i as f64;
            let l = [PointLoad {
                rail: Side::Left,
                x_m: x,
                load: RailLoad {
                    lateral_n: 1e4,
                    vertical_n: 1e5,
                    ..RailLoad::default()
                },
            }];
            t.step(&l).unwrap();
        }
        *t.state()
    };
    assert_eq!(run(), run());
}

// ----- moving window -----------------------------------------------------------------

#[test]
fn a_jump_preserves_the_rail_deflection_at_the_contact() {
    let mut t = ModalTrack::<64, 15>::new(params(), H).unwrap();
    let speed = 13.9; // m/s, 50 km/h
    let h = t.time_step_s();
    let mut x = 4.0;
    let load = RailLoad {
        lateral_n: 20e3,
        vertical_n: 100e3,
        ..RailLoad::default()
    };
    let mut jumped = false;
    for i in 0..6000 {
        // Ramp the load over 20 ms so the start is not an impact.
        let ramp = (i as f64 / 200.0).min(1.0);
        let l = RailLoad {
            lateral_n: ramp * load.lateral_n,
            vertical_n: ramp * load.vertical_n,
            ..load
        };
        t.step(&[PointLoad {
            rail: Side::Left,
            x_m: x,
            load: l,
        }])
        .unwrap();
        x += speed * h;
        let before = t.rail_point(Side::Left, x).unwrap();
        if t.shift_window_if_due(x) {
            let after = t.rail_point(Side::Left, x).unwrap();
            let dw = (after.vertical_m - before.vertical_m).abs() / before.vertical_m;
            let dv = (after.head_lateral_m - before.head_lateral_m).abs() / before.head_lateral_m;
            assert!(dw < 0.01, "vertical deflection changed by {dw}");
            assert!(dv < 0.01, "head lateral displacement changed by {dv}");
            jumped = true;
        }
    }
    assert!(jumped);
    assert!(t.state().jumps >= 1);
    assert!((t.window_start_m() - t.state().jumps as f64 * t.jump_length_m()).abs() < 1e-9);
}

#[test]
fn shared_shapes_give_the_same_motion_and_loads() {
    let mut a = Small::new(params(), H).unwrap();
    let mut b = Small::new(params(), H).unwrap();
    a.state_mut().displacement = smooth::<32>(5.0);
    b.state_mut().displacement = smooth::<32>(5.0);
    let (x, load) = (
        6.1,
        RailLoad {
            lateral_n: 3e3,
            vertical_n: 7e4,
            torsion_n_m: 50.0,
            pitch_n_m: 10.0,
            yaw_n_m: -5.0,
        },
    );
    let shapes = a.point_shapes(x).unwrap();
    assert_eq!(
        a.rail_point_at(Side::Left, &shapes),
        b.rail_point(Side::Left, x).unwrap()
    );
    // The contact's subset is the same values, bit for bit.
    assert_eq!(
        a.rail_contact_at(Side::Left, &shapes),
        RailContactPoint::from(&a.rail_point_at(Side::Left, &shapes))
    );
    a.add_load_at(Side::Left, &shapes, &load);
    b.add_load(Side::Left, x, &load).unwrap();
    assert_eq!(a.load(), b.load());
}

#[test]
fn the_struct_size_is_as_documented() {
    // 8·(SUPPORTS + 65)·MODES bytes plus a few hundred bytes of parameters.
    let documented = 8 * (31 + 65) * 128;
    let actual = core::mem::size_of::<crate::track::DefaultTrack>();
    assert!(
        actual >= documented && actual < documented + 1024,
        "{actual} vs {documented}"
    );
}

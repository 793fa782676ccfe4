//! The modal track against closed forms, its own convergence, the host analysis against
//! core's time stepping, and the `railslip track` CLI end to end.
//!
//! Every check states its tolerance and why it is defensible.

use railslip::analysis::track::{
    self as ta, Coefficient, Direction, Position, TrackModel, build_model,
};
use railslip_core::Side;
use railslip_core::track::timoshenko::{Plane, pinned_pinned_closed_form_hz};
use railslip_core::track::{
    Field, ModalTrack, ModalVector, PointLoad, RailLoad, RailSection, TrackParams,
};
use railslip_tests::{railslip_json, railslip_rejects};

const SPACING_M: f64 = 0.685;

/// The time step of the time-stepping checks, s.
const STEP_S: f64 = 1e-4;

fn model(modes: usize, bays: usize) -> TrackModel {
    build_model(modes, bays, TrackParams::default()).expect("supported size")
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// Closed-form Euler–Bernoulli beam on a continuous Winkler foundation: w₀ = Pβ/(2k_f),
/// β = (k_f/(4EI))^¼, k_f = k_support/s.
fn winkler_euler_bernoulli_m(load_n: f64) -> f64 {
    let r = RailSection::AS60;
    let k = TrackParams::default()
        .support
        .equivalent()
        .vertical_stiffness_n_per_m;
    let kf = k / SPACING_M;
    let ei = r.young_pa * r.i_vertical_m4;
    let beta = (kf / (4.0 * ei)).powf(0.25);
    load_n * beta / (2.0 * kf)
}

/// The same continuous foundation under a Timoshenko beam of the same section:
/// w₀ = (P/π)∫₀^∞ dk / (EI k⁴/(1 + EI k²/(κGA)) + k_f), by the midpoint rule on k = t/(1 − t).
fn winkler_timoshenko_m(load_n: f64) -> f64 {
    let r = RailSection::AS60;
    let k = TrackParams::default()
        .support
        .equivalent()
        .vertical_stiffness_n_per_m;
    let kf = k / SPACING_M;
    let ei = r.young_pa * r.i_vertical_m4;
    let kga = r.shear_coefficient_vertical * r.shear_modulus_pa() * r.area_m2;
    let n = 400_000;
    let mut sum = 0.0;
    for j in 0..n {
        let t = (j as f64 + 0.5) / n as f64;
        let wk = t / (1.0 - t);
        let dk = 1.0 / ((1.0 - t) * (1.0 - t));
        sum += dk / (ei * wk.powi(4) / (1.0 + ei * wk * wk / kga) + kf);
    }
    load_n / std::f64::consts::PI * sum / n as f64
}

fn deflection(m: &TrackModel, at: Position) -> f64 {
    ta::static_deflection(m, Direction::Vertical, at.window_coordinate_m(m), 100e3).unwrap()
}

/// Evenly spaced frequencies, Hz.
fn grid(from: f64, to: f64, points: usize) -> Vec<f64> {
    (0..points)
        .map(|i| from + (to - from) * i as f64 / (points - 1) as f64)
        .collect()
}

fn magnitudes(m: &TrackModel, dir: Direction, at: Position, f: &[f64]) -> Vec<f64> {
    ta::receptance(m, dir, at.window_coordinate_m(m), f)
        .iter()
        .map(|z| z.norm())
        .collect()
}

/// Indices of interior local maxima.
fn local_maxima(v: &[f64]) -> Vec<usize> {
    (1..v.len() - 1)
        .filter(|&i| v[i] > v[i - 1] && v[i] > v[i + 1])
        .collect()
}

// ----- pinned-pinned frequencies ------------------------------------------------------

/// The modal model's pinned-pinned modes (eigen-analysis, identified from their shapes)
/// against the closed-form Timoshenko value for the same section and spacing. Tolerance 3 %
/// (the issue's); the modal model reproduces the dispersion relation exactly at k = π/s, so
/// the agreement is to rounding.
#[test]
fn pinned_pinned_frequencies_match_the_closed_form_timoshenko_values() {
    for (modes, bays) in [(64, 32), (128, 32), (32, 16), (256, 64)] {
        let m = model(modes, bays);
        for (dir, plane) in [
            (Direction::Vertical, Plane::Vertical),
            (Direction::Lateral, Plane::Lateral),
        ] {
            let modes_ = ta::natural_modes(&m, dir);
            let pp = ta::pinned_pinned(&m, dir, &modes_).expect("a pinned-pinned mode");
            let closed = pinned_pinned_closed_form_hz(&m.rail, plane, SPACING_M);
            assert!(
                rel(pp.frequency_hz, closed) < 0.03,
                "{modes}/{bays} {dir:?}: model {} Hz, closed form {closed} Hz",
                pp.frequency_hz
            );
            assert!(
                pp.node_ratio < 1e-6,
                "{dir:?}: node ratio {}",
                pp.node_ratio
            );
        }
    }
    // docs/models.md §4 table: 844 / 416 Hz for AS 60 at 0.685 m (rounded to 1 Hz).
    let m = model(128, 32);
    let v = ta::pinned_pinned(
        &m,
        Direction::Vertical,
        &ta::natural_modes(&m, Direction::Vertical),
    );
    let l = ta::pinned_pinned(
        &m,
        Direction::Lateral,
        &ta::natural_modes(&m, Direction::Lateral),
    );
    assert!((v.unwrap().frequency_hz - 844.0).abs() < 1.0);
    assert!((l.unwrap().frequency_hz - 416.0).abs() < 1.0);
}

#[test]
fn pinned_pinned_follows_the_sleeper_spacing() {
    // docs/models.md §4: 1046 Hz vertical, 537 Hz lateral at 0.600 m; 815 Hz at 0.700 m.
    for (spacing, v_hz, l_hz) in [(0.600, 1046.0, 537.0), (0.700, 815.0, 399.0)] {
        let p = TrackParams {
            sleeper_spacing_m: spacing,
            ..TrackParams::default()
        };
        let m = build_model(64, 32, p).unwrap();
        let v = ta::pinned_pinned(
            &m,
            Direction::Vertical,
            &ta::natural_modes(&m, Direction::Vertical),
        )
        .unwrap();
        let l = ta::pinned_pinned(
            &m,
            Direction::Lateral,
            &ta::natural_modes(&m, Direction::Lateral),
        )
        .unwrap();
        assert!(
            rel(v.frequency_hz, v_hz) < 0.03,
            "{spacing}: {}",
            v.frequency_hz
        );
        assert!(
            rel(l.frequency_hz, l_hz) < 0.03,
            "{spacing}: {}",
            l.frequency_hz
        );
    }
}

// ----- static deflection --------------------------------------------------------------

/// Static deflection under 100 kN against a beam on the equivalent continuous foundation
/// (k_f = k/s), within 10 %:
/// - the converged model (256 modes) against the Timoshenko beam on Winkler foundation,
///   the like-for-like reference (same shear flexibility); the discrete supports put the
///   mid-span value above and the sleeper value below it (found: +3.7 %, −2.8 %);
/// - the default model (128 modes) against the Euler–Bernoulli closed form
///   w₀ = Pβ/(2k_f) of the issue (found: +9.9 % mid-span, +3.7 % above a sleeper; shear
///   alone adds +6.9 % to the continuous reference).
#[test]
fn static_deflection_matches_a_beam_on_a_continuous_foundation() {
    let tim = winkler_timoshenko_m(100e3);
    let eb = winkler_euler_bernoulli_m(100e3);
    assert!(
        rel(tim, eb * 1.069) < 0.005,
        "shear adds about 7 %: {tim} vs {eb}"
    );
    let fine = model(256, 32);
    for at in [Position::Midspan, Position::Sleeper] {
        let w = deflection(&fine, at);
        assert!(
            rel(w, tim) < 0.10,
            "{at:?}: {w} m vs Timoshenko–Winkler {tim} m"
        );
    }
    let default = model(128, 32);
    for at in [Position::Midspan, Position::Sleeper] {
        let w = deflection(&default, at);
        assert!(
            rel(w, eb) < 0.10,
            "{at:?}: {w} m vs Euler–Bernoulli–Winkler {eb} m"
        );
    }
}

#[test]
fn deflection_is_larger_at_midspan_than_above_a_sleeper() {
    for (modes, bays) in [(64, 32), (128, 32), (256, 32)] {
        let m = model(modes, bays);
        let (mid, sl) = (
            deflection(&m, Position::Midspan),
            deflection(&m, Position::Sleeper),
        );
        // At least 2 %: the bay is 0.94/β long, so the rail sags visibly between sleepers.
        assert!(mid > 1.02 * sl, "{modes}: midspan {mid} sleeper {sl}");
    }
}

// ----- receptance ------------------------------------------------------------------------

/// The full-track resonance: the global maximum of the vertical receptance (20–2000 Hz)
/// lies in 50–300 Hz and within 25 % of the one-layer estimate √(k_f/ρA)/2π = 191 Hz. A
/// one-layer model has no sleeper mass, so the resonance is the rail mass on the support
/// rather than the 50–150 Hz of a track with sleepers on ballast (docs/models.md §4); the
/// heavy support damping (ζ ≈ 0.3) pulls the receptance peak below the undamped value.
#[test]
fn receptance_shows_the_full_track_resonance() {
    let m = model(128, 32);
    let f = grid(20.0, 2000.0, 397);
    let estimate = {
        let kf = m.support.vertical_stiffness_n_per_m / SPACING_M;
        (kf / m.rail.mass_per_length_kg_per_m()).sqrt() / (2.0 * std::f64::consts::PI)
    };
    for at in [Position::Midspan, Position::Sleeper] {
        let h = magnitudes(&m, Direction::Vertical, at, &f);
        let (i, _) = h
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap();
        assert!(
            (50.0..=300.0).contains(&f[i]),
            "{at:?}: peak at {} Hz",
            f[i]
        );
        assert!(
            rel(f[i], estimate) < 0.25,
            "{at:?}: {} Hz vs {estimate} Hz",
            f[i]
        );
        // Static receptance in docs/models.md §4's 0.5–1.5e-8 m/N.
        assert!((0.5e-8..=1.5e-8).contains(&h[0]), "{}", h[0]);
    }
}

/// The pinned-pinned peak: at mid-span, a local maximum within 3 % of the closed-form
/// frequency that stands at least 1.5× above the receptance 10 % below and above it; above
/// a sleeper, **no** local maximum within ±10 % (there is an anti-resonance instead), and
/// the mid-span receptance at its peak is at least 5× (vertical; found 7.6×) or 2.5×
/// (lateral at the head, where torsion adds to both points; found 3.3×) the sleeper's.
#[test]
fn receptance_shows_the_pinned_pinned_peak_at_midspan_only() {
    let m = model(128, 32);
    for (dir, plane, ratio) in [
        (Direction::Vertical, Plane::Vertical, 5.0),
        (Direction::Lateral, Plane::Lateral, 2.5),
    ] {
        let fpp = pinned_pinned_closed_form_hz(&m.rail, plane, SPACING_M);
        let f = grid(0.9 * fpp, 1.1 * fpp, 401);
        let mid = magnitudes(&m, dir, Position::Midspan, &f);
        let sl = magnitudes(&m, dir, Position::Sleeper, &f);
        let peaks: Vec<usize> = local_maxima(&mid)
            .into_iter()
            .filter(|&i| rel(f[i], fpp) < 0.03)
            .collect();
        assert_eq!(
            peaks.len(),
            1,
            "{dir:?}: mid-span peaks {:?}",
            peaks.iter().map(|&i| f[i]).collect::<Vec<_>>()
        );
        let p = peaks[0];
        assert!(
            mid[p] > 1.5 * mid[0] && mid[p] > 1.5 * mid[f.len() - 1],
            "{dir:?}: weak peak"
        );
        assert!(
            local_maxima(&sl).is_empty(),
            "{dir:?}: a peak above the sleeper"
        );
        assert!(mid[p] > ratio * sl[p], "{dir:?}: {} vs {}", mid[p], sl[p]);
        // Vertically, the sleeper curve has its minimum (an anti-resonance) inside the
        // band; laterally it just falls through it.
        if dir == Direction::Vertical {
            let (imin, _) = sl
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(b.1))
                .unwrap();
            assert!(imin > 0 && imin < f.len() - 1, "no anti-resonance");
        }
    }
}

#[test]
fn receptance_at_zero_frequency_is_the_static_flexibility() {
    let m = model(64, 32);
    for dir in [Direction::Vertical, Direction::Lateral] {
        for at in [Position::Midspan, Position::Sleeper] {
            let xi = at.window_coordinate_m(&m);
            let h0 = ta::receptance(&m, dir, xi, &[0.0])[0];
            let w = ta::static_deflection(&m, dir, xi, 1.0).unwrap();
            assert!(
                rel(h0.re, w) < 1e-9 && h0.im.abs() < 1e-9 * w,
                "{dir:?} {at:?}: {h0} vs {w}"
            );
        }
    }
}

/// The Woodbury receptance against a dense complex solve of the whole group (relative
/// 1e-8: both are direct solves of the same equations in double precision).
#[test]
fn woodbury_receptance_equals_a_dense_solve() {
    use nalgebra::{Complex, DMatrix, DVector};
    let m = model(32, 16);
    for dir in [Direction::Vertical, Direction::Lateral] {
        let kk = m.stiffness(dir);
        let cc = m.damping(dir);
        let mm = m.mass(dir);
        let xi = Position::Midspan.window_coordinate_m(&m);
        let b = m.point_vector(dir, xi);
        for f in [10.0, 180.0, 416.0, 844.0, 1500.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            let a = DMatrix::from_fn(kk.nrows(), kk.ncols(), |i, j| {
                let diag = if i == j { w * w * mm[i] } else { 0.0 };
                Complex::new(kk[(i, j)] - diag, w * cc[(i, j)])
            });
            let bc = DVector::from_fn(b.len(), |i, _| Complex::new(b[i], 0.0));
            let x = a.lu().solve(&bc).unwrap();
            let dense = bc.dot(&x);
            let wood = ta::receptance(&m, dir, xi, &[f])[0];
            assert!(
                (dense - wood).norm() < 1e-8 * dense.norm(),
                "{dir:?} {f}: {dense} vs {wood}"
            );
        }
    }
}

// ----- convergence -----------------------------------------------------------------------

/// Doubling n_m from 128 to 256 (32 bays):
/// - static deflection changes by less than 1 % at both points (found 0.54 % mid-span,
///   0.17 % sleeper; the Timoshenko shear kink under a point load converges as 1/n_m);
/// - vertical receptance magnitude by less than 2 % at 50–600 Hz and less than 6 % at
///   0.8–1.5 kHz (found ≤ 1.8 % and ≤ 4.9 %: the shortest resolved half-wavelength, s/4,
///   is a quarter of the pinned-pinned one);
/// - lateral (head) receptance by less than 3 % at 50–400 Hz (found ≤ 2.8 %); above, the
///   lightly damped torsional pinned-pinned band near 600 Hz makes it sensitive to n_m
///   (up to 20 %), which the test does not hide: it is not checked there.
#[test]
fn results_converge_when_the_mode_count_doubles() {
    let (a, b) = (model(128, 32), model(256, 32));
    for at in [Position::Midspan, Position::Sleeper] {
        let (wa, wb) = (deflection(&a, at), deflection(&b, at));
        assert!(rel(wa, wb) < 0.01, "{at:?}: {wa} vs {wb}");
        let bands: [(Direction, &[f64], f64); 3] = [
            (
                Direction::Vertical,
                &[50.0, 100.0, 200.0, 400.0, 600.0],
                0.02,
            ),
            (Direction::Vertical, &[800.0, 1000.0, 1500.0], 0.06),
            (Direction::Lateral, &[50.0, 100.0, 200.0, 400.0], 0.03),
        ];
        for (dir, f, tol) in bands {
            let (ha, hb) = (magnitudes(&a, dir, at, f), magnitudes(&b, dir, at, f));
            for i in 0..f.len() {
                assert!(
                    rel(ha[i], hb[i]) < tol,
                    "{at:?} {dir:?} {} Hz: {} vs {}",
                    f[i],
                    ha[i],
                    hb[i]
                );
            }
        }
    }
}

/// Growing the window from 16 to 32 to 64 bays at 4 modes per bay changes the static
/// deflection by less than 0.1 % (the rigid window ends are ≥ 8 bays = 5.5 m ≈ 7.6/β
/// away), and the receptance (32 → 64 bays) by less than 1 % at 50–600 Hz and less than
/// 5 % up to 2 kHz (found ≤ 0.9 % and ≤ 4.0 %: reflections of the damped rail waves from
/// the window ends, largest near the pinned-pinned band edge).
#[test]
fn results_converge_when_the_window_grows() {
    let sizes = [(64, 16), (128, 32), (256, 64)];
    let models: Vec<TrackModel> = sizes.iter().map(|&(m, b)| model(m, b)).collect();
    for at in [Position::Midspan, Position::Sleeper] {
        let w: Vec<f64> = models.iter().map(|m| deflection(m, at)).collect();
        assert!(
            rel(w[0], w[2]) < 0.001 && rel(w[1], w[2]) < 0.001,
            "{at:?}: {w:?}"
        );
        for dir in [Direction::Vertical, Direction::Lateral] {
            for (f, tol) in [
                (&[50.0, 100.0, 200.0, 400.0, 600.0][..], 0.01),
                (&[800.0, 1000.0, 1200.0, 1500.0, 2000.0][..], 0.05),
            ] {
                let h1 = magnitudes(&models[1], dir, at, f);
                let h2 = magnitudes(&models[2], dir, at, f);
                for i in 0..f.len() {
                    assert!(
                        rel(h1[i], h2[i]) < tol,
                        "{at:?} {dir:?} {} Hz: {} vs {}",
                        f[i],
                        h1[i],
                        h2[i]
                    );
                }
            }
        }
    }
}

// ----- host analysis against core's matrix-free products and time stepping -------------

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(32))]

    /// The host's dense matrices equal core's matrix-free products on any modal vector
    /// (relative 1e-12: the same sums in a different order).
    #[test]
    fn host_matrices_equal_core_matrix_free_products(
        // Rails × fields × modes.
        entries in proptest::collection::vec(-0.5..0.5_f64, 2 * 5 * 32),
    ) {
        let track = Box::new(ModalTrack::<32, 15>::new(TrackParams::default(), STEP_S).unwrap());
        let m = TrackModel::from_track(&track);
        let mut x = ModalVector::<32>::ZERO;
        for (v, e) in x.values.iter_mut().flatten().flatten().zip(&entries) {
            *v = *e;
        }
        let groups = [
            (Direction::Vertical, vec![Field::Vertical, Field::Pitch]),
            (
                Direction::Lateral,
                vec![Field::Lateral, Field::Yaw, Field::Torsion],
            ),
        ];
        let (mut kx, mut cx, mut mx) = (ModalVector::ZERO, ModalVector::ZERO, ModalVector::ZERO);
        track.apply_stiffness(&x, &mut kx);
        track.apply_damping(&x, &mut cx);
        track.apply_mass(&x, &mut mx);
        for (dir, fields) in groups {
            let pack = |v: &ModalVector<32>| {
                nalgebra::DVector::from_iterator(
                    32 * fields.len(),
                    fields
                        .iter()
                        .flat_map(|&f| v.field(Side::Left, f).iter().copied()),
                )
            };
            let xv = pack(&x);
            for (dense, core) in [
                (m.stiffness(dir) * &xv, pack(&kx)),
                (m.damping(dir) * &xv, pack(&cx)),
                (m.mass(dir).component_mul(&xv), pack(&mx)),
            ] {
                let err = (&dense - &core).norm() / core.norm();
                proptest::prop_assert!(err < 1e-12, "{dir:?}: {err}");
            }
        }
        // The support part alone, via U Z Uᵀ.
        let ks = m.support_matrix(Direction::Vertical, Coefficient::Stiffness);
        proptest::prop_assert!(ks.norm() > 0.0);
    }
}

/// Core's time stepping, settled under a constant load with heavy rail damping, reaches the
/// host's static solution: relative 1e-4 (the residual motion after 0.6 s is below that).
#[test]
fn time_stepping_settles_to_the_host_static_solution() {
    let params = TrackParams {
        rail: RailSection {
            stiffness_damping_s: 1e-4,
            ..RailSection::AS60
        },
        ..TrackParams::default()
    };
    let mut track = Box::new(ModalTrack::<64, 31>::new(params, STEP_S).unwrap());
    let m = TrackModel::from_track(&track);
    for at in [Position::Midspan, Position::Sleeper] {
        track.reset();
        let xi = at.window_coordinate_m(&m);
        let load = [PointLoad {
            rail: Side::Right,
            x_m: xi,
            load: RailLoad {
                lateral_n: 30e3,
                vertical_n: 100e3,
                ..RailLoad::default()
            },
        }];
        for _ in 0..6000 {
            track.step(&load).unwrap();
        }
        let p = track.rail_point(Side::Right, xi).unwrap();
        let w = ta::static_deflection(&m, Direction::Vertical, xi, 100e3).unwrap();
        let v = ta::static_deflection(&m, Direction::Lateral, xi, 30e3).unwrap();
        assert!(
            rel(p.vertical_m, w) < 1e-4,
            "{at:?}: stepped {} static {w}",
            p.vertical_m
        );
        assert!(
            rel(p.head_lateral_m, v) < 1e-4,
            "{at:?}: stepped {} static {v}",
            p.head_lateral_m
        );
    }
}

// ----- moving window ---------------------------------------------------------------------

/// A constant 100 kN (plus 20 kN lateral) load moving at 50 km/h through a 16-bay window
/// that jumps by 4 bays, against the same load on a 32-bay window that never jumps (same
/// modes per bay, same sleepers on the ground). The contact-point deflection differs by
/// less than 1 % of the static deflection at every step, before and after the jumps, and
/// each jump itself changes it by less than 1 %.
#[test]
fn a_window_jump_under_a_moving_load_keeps_the_contact_deflection() {
    let mut small = Box::new(ModalTrack::<64, 15>::new(TrackParams::default(), STEP_S).unwrap());
    let mut large = Box::new(ModalTrack::<128, 31>::new(TrackParams::default(), STEP_S).unwrap());
    let h = STEP_S;
    let speed = 50.0 / 3.6;
    let static_w = 0.85e-3;
    let static_v = 1.5e-3;
    let mut x = 3.0;
    let mut worst_w: f64 = 0.0;
    let mut worst_v: f64 = 0.0;
    let mut jumps = 0;
    for i in 0..7000 {
        // Ramp the load in over 20 ms; both tracks see the same history.
        let ramp = (i as f64 / 200.0).min(1.0);
        let load = [PointLoad {
            rail: Side::Left,
            x_m: x,
            load: RailLoad {
                lateral_n: ramp * 20e3,
                vertical_n: ramp * 100e3,
                ..RailLoad::default()
            },
        }];
        small.step(&load).unwrap();
        large.step(&load).unwrap();
        x += speed * h;
        let before = small.rail_point(Side::Left, x).unwrap();
        if small.shift_window_if_due(x) {
            jumps += 1;
            let after = small.rail_point(Side::Left, x).unwrap();
            assert!(rel(after.vertical_m, before.vertical_m) < 0.01);
            assert!(rel(after.head_lateral_m, before.head_lateral_m) < 0.01);
        }
        let (ps, pl) = (
            small.rail_point(Side::Left, x).unwrap(),
            large.rail_point(Side::Left, x).unwrap(),
        );
        worst_w = worst_w.max((ps.vertical_m - pl.vertical_m).abs() / static_w);
        worst_v = worst_v.max((ps.head_lateral_m - pl.head_lateral_m).abs() / static_v);
    }
    assert!(jumps >= 2, "{jumps} jumps");
    assert!(worst_w < 0.01, "vertical: {worst_w}");
    assert!(worst_v < 0.01, "lateral: {worst_v}");
}

// ----- CLI end to end ---------------------------------------------------------------------

#[test]
fn cli_modes_reports_the_pinned_pinned_frequencies_and_the_parameters() {
    let j = railslip_json(&["track", "modes"]);
    let closed_v = pinned_pinned_closed_form_hz(&RailSection::AS60, Plane::Vertical, SPACING_M);
    let closed_l = pinned_pinned_closed_form_hz(&RailSection::AS60, Plane::Lateral, SPACING_M);
    let v = j["pinned_pinned_vertical_hz"].as_f64().unwrap();
    let l = j["pinned_pinned_lateral_hz"].as_f64().unwrap();
    assert!(
        rel(v, closed_v) < 0.03 && rel(l, closed_l) < 0.03,
        "{v} {l}"
    );
    for key in [
        "young_pa",
        "shear_modulus_pa",
        "density_kg_m3",
        "area_m2",
        "i_vertical_m4",
        "i_lateral_m4",
        "torsion_constant_m4",
        "shear_coefficient_vertical",
        "shear_coefficient_lateral",
    ] {
        assert!(j["rail"][key].as_f64().is_some(), "rail.{key}");
    }
    for key in [
        "vertical_stiffness_n_per_m",
        "vertical_damping_ns_per_m",
        "lateral_stiffness_n_per_m",
        "lateral_damping_ns_per_m",
        "roll_stiffness_nm_per_rad",
        "roll_damping_nms_per_rad",
    ] {
        assert!(j["support"][key].as_f64().unwrap() > 0.0, "support.{key}");
    }
    assert_eq!(j["sleeper_spacing_m"].as_f64(), Some(SPACING_M));
    assert_eq!(j["modes"].as_u64(), Some(128));
    assert!(rel(j["window_m"].as_f64().unwrap(), 32.0 * SPACING_M) < 1e-12);
    assert_eq!(j["rail"]["area_m2"].as_f64(), Some(7.725e-3));

    let j = railslip_json(&["track", "modes", "--modes", "32", "--window-bays", "16"]);
    assert_eq!(j["modes"].as_u64(), Some(32));
    assert!(rel(j["window_m"].as_f64().unwrap(), 16.0 * SPACING_M) < 1e-12);
    assert!(rel(j["pinned_pinned_vertical_hz"].as_f64().unwrap(), closed_v) < 0.03);
}

#[test]
fn cli_deflection_matches_winkler_and_is_larger_at_midspan() {
    let mid = railslip_json(&["track", "deflection", "--load", "100000"]);
    let sl = railslip_json(&["track", "deflection", "--load", "100000", "--at", "sleeper"]);
    let (wm, ws) = (
        mid["deflection_m"].as_f64().unwrap(),
        sl["deflection_m"].as_f64().unwrap(),
    );
    let eb = winkler_euler_bernoulli_m(100e3);
    assert!(
        rel(wm, eb) < 0.10 && rel(ws, eb) < 0.10,
        "{wm} {ws} vs {eb}"
    );
    assert!(wm > ws);
    // Linear in the load.
    let half = railslip_json(&["track", "deflection", "--load", "50000"]);
    assert!(rel(half["deflection_m"].as_f64().unwrap(), 0.5 * wm) < 1e-9);
}

#[test]
fn cli_receptance_prints_the_three_arrays() {
    let j = railslip_json(&[
        "track",
        "receptance",
        "--at",
        "midspan",
        "--direction",
        "vertical",
        "--from",
        "20",
        "--to",
        "2000",
        "--points",
        "100",
    ]);
    let f = j["frequency_hz"].as_array().unwrap();
    let m = j["magnitude_m_per_n"].as_array().unwrap();
    let p = j["phase_rad"].as_array().unwrap();
    assert_eq!((f.len(), m.len(), p.len()), (100, 100, 100));
    assert_eq!(f[0].as_f64(), Some(20.0));
    assert_eq!(f[99].as_f64(), Some(2000.0));
    // Stiffness-like (phase near 0) at 20 Hz, mass-like (towards −π) high up.
    assert!(p[0].as_f64().unwrap().abs() < 0.2);
    assert!(p[99].as_f64().unwrap() < -1.5);
    // The full-track resonance: the largest magnitude lies in 50–300 Hz.
    let (imax, _) = m
        .iter()
        .map(|v| v.as_f64().unwrap())
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert!((50.0..=300.0).contains(&f[imax].as_f64().unwrap()));
    let lat = railslip_json(&[
        "track",
        "receptance",
        "--at",
        "sleeper",
        "--direction",
        "lateral",
        "--from",
        "10",
        "--to",
        "1000",
        "--points",
        "2",
    ]);
    assert_eq!(lat["magnitude_m_per_n"].as_array().unwrap().len(), 2);
}

#[test]
fn cli_rejects_bad_values_with_exit_code_2() {
    let cases: [&[&str]; 10] = [
        &["track", "deflection", "--load", "-1"],
        &["track", "deflection", "--load", "0"],
        &["track", "deflection", "--load", "1e5", "--at", "nowhere"],
        &[
            "track",
            "receptance",
            "--at",
            "midspan",
            "--direction",
            "vertical",
            "--from",
            "500",
            "--to",
            "100",
        ],
        &[
            "track",
            "receptance",
            "--at",
            "midspan",
            "--direction",
            "vertical",
            "--from",
            "100",
            "--to",
            "100",
        ],
        &[
            "track",
            "receptance",
            "--at",
            "midspan",
            "--direction",
            "vertical",
            "--from",
            "10",
            "--to",
            "100",
            "--points",
            "1",
        ],
        &[
            "track",
            "receptance",
            "--at",
            "midspan",
            "--direction",
            "vertical",
            "--from",
            "-5",
            "--to",
            "100",
        ],
        &[
            "track",
            "receptance",
            "--at",
            "top",
            "--direction",
            "vertical",
            "--from",
            "10",
            "--to",
            "100",
        ],
        &["track", "modes", "--modes", "100"],
        &["track", "modes", "--modes", "32", "--window-bays", "64"],
    ];
    for args in cases {
        let err = railslip_rejects(args);
        assert!(!err.trim().is_empty(), "{args:?}: no message");
    }
    let err = railslip_rejects(&["track", "deflection", "--load", "-1"]);
    assert!(err.contains("track.deflection.load_n = -1"), "{err}");
    let err = railslip_rejects(&["track", "modes", "--modes", "100"]);
    assert!(err.contains("[16, 32, 64, 128, 256, 512]"), "{err}");
}

use proptest::prelude::*;

use super::*;
use crate::alignment::{Alignment, CurveParams};
use crate::wagon::dof::{Axis, DofIndex, Translation};
use crate::wagon::frames::wagon_frames;

/// Any state of amplitude `amp` (m, rad): every DOF in [−amp/2, amp/2).
fn state(amp: f64) -> impl Strategy<Value = [f64; WAGON_DOF]> {
    proptest::collection::vec(-0.5..0.5_f64, WAGON_DOF).prop_map(move |u| {
        let mut x = [0.0; WAGON_DOF];
        for (x, u) in x.iter_mut().zip(u) {
            *x = amp * u;
        }
        x
    })
}

/// The loaded wagon with every viscous term off: the elements are then conservative while
/// the friction contacts stick.
fn undamped() -> WagonParams {
    WagonParams::loaded().undamped()
}

/// Nominal CoG of every body in the car body's frame on straight track (m), and whether
/// each DOF is a translation: for the angular-momentum balance.
fn cog_of(p: &WagonParams, d: usize) -> [f64; 3] {
    let g = &p.geometry;
    match d {
        0..=5 => [0.0, 0.0, p.car_body.cog_height_m],
        6..=17 => {
            let b = BolsterId::ALL[(d - 6) / 6];
            [
                b.sign() * g.bogie_half_distance_m,
                0.0,
                p.bolster.cog_height_m,
            ]
        }
        18..=41 => {
            let s = SideframeId::ALL[(d - 18) / 6];
            [
                s.bogie().sign() * g.bogie_half_distance_m,
                s.side().sign() * g.journal_half_spacing_m,
                p.sideframe.cog_height_m,
            ]
        }
        _ => {
            let w = if d < 54 {
                WheelsetId::ALL[(d - 42) / 3]
            } else {
                WheelId::ALL[(d - 54) / 3].wheelset()
            };
            [
                w.bogie().sign() * g.bogie_half_distance_m + w.sign_in_bogie() * g.half_wheelbase_m,
                0.0,
                p.wheelset.wheel_radius_m,
            ]
        }
    }
}

/// `(is_translation, axis 0..3)` of DOF `d`.
fn kind(d: usize) -> (bool, usize) {
    match d {
        0..=41 => ((d % 6) < 3, d % 3),
        42..=53 => (true, (d - 42) % 3),
        _ => (false, (d - 54) % 3),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn element_forces_conserve_linear_and_angular_momentum(
        // Up to ±5 mm / ±5 mrad: wedges and bowl points slide, some contacts open.
        motions in proptest::collection::vec((state(1e-2), state(0.2)), 1..40),
    ) {
        // Without external loads and with coincident frames, the element forces on all
        // translations sum to zero per axis, and their moments about the car body's origin
        // (body moments plus CoG × force) sum to zero: every element is reciprocal and acts at
        // one point of both bodies.
        let p = WagonParams::loaded();
        let mut s = ElementState::default();
        for (step, (q, v)) in motions.iter().enumerate() {
            let (f, next) = element_forces(&p, q, v, &FrameOffsets::ZERO, &s);
            s = next;
            let scale = f.iter().fold(0.0, |m: f64, x| m.max(libm::fabs(*x)));
            let mut force = [0.0; 3];
            let mut moment = [0.0; 3];
            for (d, fd) in f.iter().enumerate() {
                let (translation, axis) = kind(d);
                if translation {
                    force[axis] += fd;
                    let mut unit = [0.0; 3];
                    unit[axis] = *fd;
                    let m = crate::wagon::joint::cross(cog_of(&p, d), unit);
                    for k in 0..3 {
                        moment[k] += m[k];
                    }
                } else {
                    moment[axis] += fd;
                }
            }
            for k in 0..3 {
                prop_assert!(
                    libm::fabs(force[k]) <= 1e-9 * scale,
                    "step {step}: F{k} = {}",
                    force[k]
                );
                prop_assert!(
                    libm::fabs(moment[k]) <= 1e-9 * scale * 10.0,
                    "step {step}: M{k} = {}",
                    moment[k]
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]

    #[test]
    fn conservative_elements_store_the_work_done_on_them(
        // ±5 µm / µrad: the bowl points' relative motion (levers up to 5 m) stays well inside
        // their 0.32 mm pre-sliding range, and every contact stays closed.
        a in state(1e-5),
        b in state(1e-5),
    ) {
        // Virtual work: along any closed path the work of the element forces is zero while
        // every element is conservative (damping off, friction sticking, contacts closed):
        // power = −dE/dt with E a function of q alone. The forces are linear in q there, so the
        // trapezoid rule on the polygon is exact: Σ ½(F_k + F_{k+1})·Δq telescopes to
        // −[½qᵀKq] around the loop.
        let p = undamped();
        let zero = [0.0; WAGON_DOF];
        let n = 400;
        let path = |k: usize| -> [f64; WAGON_DOF] {
            let t = 2.0 * core::f64::consts::PI * k as f64 / n as f64;
            let (s, c) = (libm::sin(t), libm::cos(t));
            core::array::from_fn(|i| a[i] * s + b[i] * (1.0 - c))
        };
        let mut state_ = ElementState::default();
        let mut q_prev = path(0);
        let (mut f_prev, s0) = element_forces(&p, &q_prev, &zero, &FrameOffsets::ZERO, &state_);
        state_ = s0;
        let mut work = 0.0;
        let mut scale = 0.0;
        for k in 1..=n {
            let q = path(k);
            let (f, s) = element_forces(&p, &q, &zero, &FrameOffsets::ZERO, &state_);
            // Sticking throughout: the wedge and bowl sliders never move (the side bearers'
            // caps are frictionless by default and follow freely).
            prop_assert_eq!(s.wedges, ElementState::default().wedges, "step {}", k);
            prop_assert_eq!(
                s.centre_bowls,
                ElementState::default().centre_bowls,
                "step {}",
                k
            );
            state_ = s;
            for i in 0..WAGON_DOF {
                let dw = 0.5 * (f[i] + f_prev[i]) * (q[i] - q_prev[i]);
                work += dw;
                scale += libm::fabs(dw);
            }
            f_prev = f;
            q_prev = q;
        }
        prop_assert!(
            libm::fabs(work) < 1e-9 * scale,
            "loop work {work} J of {scale} J"
        );
        prop_assert!(scale > 1.0, "the path loads the elements: {scale} J");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn damping_only_dissipates(q in state(1e-4), v in state(0.5)) {
        let p = WagonParams::loaded();
        let (f_v, _) = element_forces(&p, &q, &v, &FrameOffsets::ZERO, &ElementState::default());
        let (f_0, _) = element_forces(
            &p,
            &q,
            &[0.0; WAGON_DOF],
            &FrameOffsets::ZERO,
            &ElementState::default(),
        );
        let power: f64 = (0..WAGON_DOF).map(|i| (f_v[i] - f_0[i]) * v[i]).sum();
        prop_assert!(power < 0.0, "{power} W");
    }
}

#[test]
fn axle_torsion_is_the_spin_difference_spring() {
    let p = WagonParams::loaded();
    let mut q = [0.0; WAGON_DOF];
    let left = WheelsetId::ALL[2].wheel(Side::Left);
    let right = left.mate();
    q[dof::wheel_spin(left).get()] = 1e-4;
    let (f, _) = element_forces(
        &p,
        &q,
        &[0.0; WAGON_DOF],
        &FrameOffsets::ZERO,
        &ElementState::default(),
    );
    let k = p.wheelset.axle_torsion_n_m_per_rad;
    assert!(libm::fabs(f[dof::wheel_spin(left).get()] + k * 1e-4) < 1e-9);
    assert!(libm::fabs(f[dof::wheel_spin(right).get()] - k * 1e-4) < 1e-9);
    // The adapters leave spin free, so no other wheel DOF feels it.
    let other = dof::wheel_spin(WheelId::ALL[0]).get();
    assert_eq!(f[other], 0.0);
}

#[test]
fn nominal_loads_are_the_preloads() {
    // At nominal the secondary and the bowls carry their preloads, the adapters nothing.
    let p = WagonParams::loaded();
    let zero = [0.0; WAGON_DOF];
    let (f, _) = element_forces(
        &p,
        &zero,
        &zero,
        &FrameOffsets::ZERO,
        &ElementState::default(),
    );
    let g = p.gravity_mps2;
    let close = |a: f64, b: f64| libm::fabs(a - b) < 1e-6;
    assert!(close(
        f[dof::carbody(Axis::Z).get()],
        p.car_body.mass_kg * g
    ));
    for b in BolsterId::ALL {
        assert!(close(
            f[dof::bolster(b, Axis::Z).get()],
            p.bolster.mass_kg * g
        ));
        for a in [Axis::X, Axis::Y, Axis::Roll, Axis::Pitch, Axis::Yaw] {
            assert!(libm::fabs(f[dof::bolster(b, a).get()]) < 1e-6, "{a:?}");
        }
    }
    let side = p.static_basis().side_load_n();
    for s in SideframeId::ALL {
        assert!(close(f[dof::sideframe(s, Axis::Z).get()], -side));
    }
    for w in WheelsetId::ALL {
        assert_eq!(f[dof::wheelset(w, Translation::Z).get()], 0.0);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn mirrored_state_gives_mirrored_forces(q in state(2e-3), v in state(0.1)) {
        // Reflection y → −y on straight track: lateral, roll and yaw flip, left and right swap.
        let p = WagonParams::loaded();
        let mirror = |x: &[f64; WAGON_DOF]| -> [f64; WAGON_DOF] {
            let mut m = [0.0; WAGON_DOF];
            for d in DofIndex::all() {
                let i = d.get();
                let (target, sign) = mirror_dof(i);
                m[target] = sign * x[i];
            }
            m
        };
        let (f, _) = element_forces(&p, &q, &v, &FrameOffsets::ZERO, &ElementState::default());
        let (fm, _) = element_forces(
            &p,
            &mirror(&q),
            &mirror(&v),
            &FrameOffsets::ZERO,
            &ElementState::default(),
        );
        let f_mirrored = mirror(&f);
        let scale = f.iter().fold(0.0, |m: f64, x| m.max(libm::fabs(*x)));
        for i in 0..WAGON_DOF {
            prop_assert!(
                libm::fabs(fm[i] - f_mirrored[i]) < 1e-9 * scale,
                "{}: {} vs {}",
                dof::DOF_NAMES[i],
                fm[i],
                f_mirrored[i]
            );
        }
    }
}

/// Where DOF `i` goes under y → −y, and its sign: y, roll and yaw flip; the left and right
/// side frames and wheels swap.
fn mirror_dof(i: usize) -> (usize, f64) {
    match i {
        0..=17 => (i, rigid_sign(i % 6)),
        18..=41 => {
            let s = (i - 18) / 6;
            ((18 + 6 * (s ^ 1)) + (i - 18) % 6, rigid_sign((i - 18) % 6))
        }
        42..=53 => (i, if (i - 42) % 3 == 1 { -1.0 } else { 1.0 }),
        _ => {
            let w = (i - 54) / 3;
            let k = (i - 54) % 3;
            (54 + 3 * (w ^ 1) + k, if k == 1 { 1.0 } else { -1.0 })
        }
    }
}

fn rigid_sign(axis: usize) -> f64 {
    match axis {
        1 | 3 | 5 => -1.0,
        _ => 1.0,
    }
}

#[test]
fn car_body_centred_on_the_chord_sits_on_its_bowls_on_the_arc() {
    // On the arc the car body's own frame is a versine outside the chord between the
    // bolsters: shifted inward by R(1 − cos(a/R)) (in its canted frame) it sits centred on
    // both bowls laterally and vertically, and turned ∓a/R.
    let p = WagonParams::loaded();
    let track = Alignment::new(CurveParams::paper_240m()).unwrap();
    let f = wagon_frames(&track, &p.geometry, 150.0, 50.0 / 3.6);
    let (a, r) = (p.geometry.bogie_half_distance_m, 240.0);
    let e = r * (1.0 - libm::cos(a / r));
    let phi = f.bodies.car_body.roll_rad;
    let mut q = [0.0; WAGON_DOF];
    q[dof::carbody(Axis::Y).get()] = e * libm::cos(phi);
    q[dof::carbody(Axis::Z).get()] = -e * libm::sin(phi);
    for b in BolsterId::ALL {
        let j = bowl_joint(&p, b);
        let frame = &f.offsets.car_body_on_bolster[b.index()];
        let (d, _) = j.relative(frame, &q, &[0.0; WAGON_DOF]);
        // Along x: the chord shortening, and the bowl height h times the relative pitch of
        // the canted frames (their normals lean inward from different stations):
        // 0.36 + 0.74 mm at the front bowl, the opposite at the rear.
        let chord = b.sign() * (a - r * libm::sin(a / r));
        let lean = p.geometry.centre_bowl_height_m * frame.rotation_rad[1];
        assert!(libm::fabs(d.x_m - chord - lean) < 2e-5, "{b:?}: {d:?}");
        assert!(libm::fabs(d.y_m) < 2e-5, "{b:?}: {d:?}");
        assert!(libm::fabs(d.z_m) < 2e-5, "{b:?}: {d:?}");
        assert!(libm::fabs(d.yaw_rad + b.sign() * a / r * libm::cos(phi)) < 1e-12);
    }
}

// ----- stored energy (energy.rs) ---------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]

    /// The energy is the forces' potential: at rest (no damping force) with every friction
    /// contact sticking, −∂E/∂q by central differences equals the element forces on all 78
    /// DOFs, on straight track and on the paper's arc (frames offset and turned), with the
    /// sliders off their relaxed positions. Tolerance 1e-9 of the largest force (≈ 5e5 N):
    /// the differences' rounding is ~1e-16 × 100 J / 2e-7 m ≈ 5e-8 N, and the weakest
    /// spring's share at these amplitudes, an adapter's roll (55 kN m/rad × 0.1 mrad =
    /// 5.5 N m), is still four orders above it: a 10 % error there fails.
    #[test]
    fn minus_the_gradient_is_the_element_force(
        // 0.1 mm and 0.1 mrad: inside every slider's pre-sliding range (≥ 0.2 mm).
        q_straight in state(1e-4),
        q_arc in state(1e-4),
        // Sliders off their relaxed positions by up to 30 µm.
        offsets_straight in state(6e-5),
        offsets_arc in state(6e-5),
    ) {
        let p = WagonParams::loaded();
        let alignment = Alignment::new(CurveParams::paper_240m()).expect("alignment");
        let arc = wagon_frames(&alignment, &p.geometry, 150.0, 13.9);
        // On the arc the car body sits on its bowls shifted a versine inward
        // (`car_body_centred_on_the_chord_sits_on_its_bowls_on_the_arc`).
        let mut on_arc = [0.0; WAGON_DOF];
        let (a, r) = (p.geometry.bogie_half_distance_m, 240.0);
        let e = r * (1.0 - libm::cos(a / r));
        let phi = arc.bodies.car_body.roll_rad;
        on_arc[dof::carbody(Axis::Y).get()] = e * libm::cos(phi);
        on_arc[dof::carbody(Axis::Z).get()] = -e * libm::sin(phi);
        let zero = [0.0; WAGON_DOF];
        let cases = [
            ("straight", FrameOffsets::ZERO, zero, q_straight, offsets_straight),
            ("arc", arc.offsets, on_arc, q_arc, offsets_arc),
        ];
        for (track, frames, base, mut q, offsets) in cases {
            for (x, b) in q.iter_mut().zip(base) {
                *x += b;
            }
            // The bowl points' sliders relative to where the points are (the arc's frames
            // move them by a millimetre).
            let mut state = ElementState::default();
            for (k, w) in state.wedges.iter_mut().enumerate() {
                w.column.slider_m = [offsets[2 * k], offsets[2 * k + 1]];
            }
            for b in BolsterId::ALL {
                let (d, _) =
                    bowl_joint(&p, b).relative(&frames.car_body_on_bolster[b.index()], &q, &zero);
                let points = p.centre_bowl.points_m();
                for (i, slider) in state.centre_bowls[b.index()].points.iter_mut().enumerate() {
                    let u = d.point_m(points[i]);
                    let k = 16 + 8 * b.index() + 2 * i;
                    slider.slider_m = [u[0] + offsets[k], u[1] + offsets[k + 1]];
                }
            }
            let (f, after) = element_forces(&p, &q, &zero, &frames, &state);
            // (The side bearers' caps, frictionless by default, follow any motion.)
            // NOTE: the property holds while every contact sticks; a draw near a wedge's
            // pre-sliding limit (the arc's frames take up part of it) is not a case of it.
            prop_assume!(
                (after.wedges, after.centre_bowls) == (state.wedges, state.centre_bowls),
                "{}: a contact slid",
                track
            );
            let scale = f.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            let h = 1e-7;
            for k in 0..WAGON_DOF {
                let (mut plus, mut minus) = (q, q);
                plus[k] += h;
                minus[k] -= h;
                let de = element_energy_j(&p, &plus, &frames, &state)
                    - element_energy_j(&p, &minus, &frames, &state);
                let gradient_force = -de / (2.0 * h);
                prop_assert!(
                    (gradient_force - f[k]).abs() < 1e-9 * scale,
                    "{track}, DOF {k}: −∂E/∂q = {gradient_force} vs force {}",
                    f[k]
                );
            }
        }
    }
}

/// Nothing is stored at nominal with relaxed sliders, and a sliding contact stores at
/// most its Coulomb limit: pushing the car body 5 mm sideways on its bowls stores in
/// the bowl points no more than (μN)²/(2k_t) each.
#[test]
fn nominal_stores_nothing_and_sliding_stores_the_limit() {
    let p = WagonParams::loaded();
    let zero = [0.0; WAGON_DOF];
    let none = ElementState::default();
    assert_eq!(element_energy_j(&p, &zero, &FrameOffsets::ZERO, &none), 0.0);
    let mut q = zero;
    q[1] = 5e-3; // car body lateral
    let stored = element_energy_j(&p, &q, &FrameOffsets::ZERO, &none);
    let b = &p.centre_bowl;
    let limit_per_point = (b.mu * b.preload_n).powi(2) / (2.0 * b.tangential_n_per_m);
    let rim = 0.5 * b.rim_stop_n_per_m * (5e-3 - b.rim_clearance_m).powi(2);
    // Two bowls of four points, plus the rim stops; the bowls' springs are unloaded by
    // the lateral shift alone (no vertical motion).
    let expected = 2.0 * (4.0 * limit_per_point + rim);
    assert!(
        (stored - expected).abs() < 1e-9 * expected,
        "{stored} J vs {expected} J"
    );
}

//! External loads on the bodies in their own track frames: gravity and the centrifugal
//! (inertial) load of the curve, the wheels' gyroscopic moments, and the mass matrix.
//!
//! # Law
//!
//! A body of mass `m` in a track frame at curvature `κ` (1/m, positive left) and track roll
//! `φ` (rad, positive lifting the left rail), running at speed `V`, feels gravity `−m g` on
//! the global vertical and the d'Alembert load `−m V² κ` on the horizontal inward normal.
//! Resolved into the canted frame (y in the track plane, z normal to it):
//!
//! ```text
//! F_y = −m (V² κ cos φ + g sin φ)        F_z = −m (g cos φ − V² κ sin φ)
//! ```
//!
//! On a left-hand curve (κ > 0, φ < 0) this is `−m (V²/R cos|φ| − g sin|φ|)` toward the outer
//! (right) rail and `−m (g cos φ + V²/R sin|φ|)` down: docs/models.md §7's canted-plane
//! formulas, signed. Both act at the body's CoG (its DOF reference point), so they load only
//! translations.
//!
//! **Wheel gyroscopic moments.** Each wheel spins at the nominal `Ω = V/r0` about its axle
//! (+y), with angular momentum `H = J_w Ω ŷ`. When the spin axis turns at `ω` (roll rate
//! `ω_x`, yaw rate `ω_z`), the wheel needs the moment `ω × H`; moved to the load side,
//!
//! ```text
//! Q_roll = +J_w Ω ω_z          Q_yaw = −J_w Ω ω_x
//! ```
//!
//! [`body_loads`] includes the part driven by the track frame itself, `ω_z = V κ cos φ` (the
//! frame's yaw rate about the canted normal) and `ω_x = φ̇_track`: on a left curve the steady
//! roll moment lifts the inner wheel, adding to the outer wheel's load. [`gyroscopic_loads`]
//! gives the part driven by the wheels' own roll and yaw rates, linear in the velocities; it
//! does no work (`Q·v = 0`), so it only couples the wheelset's roll and yaw.
//!
//! # Not included (the simulation's or neglected)
//!
//! - Contact (normal, creep, flange) forces and the track yaw rate in the creepages: the
//!   simulation's contact stage.
//! - The frames' Coriolis and Euler terms (`2Ω×v`, `Ω̇×r` with Ω ≤ V/R = 0.058 rad/s), the
//!   bodies' own `ω × Iω` at frame rates, and the curvature and cant changing under a body
//!   along its length: all below 1 % of the centrifugal load on the paper's curve.
//! - The spin-speed difference of the wheels on a curve (`Ω(1 ± b0 κ)`): a 0.2 % change of
//!   the gyroscopic moment.
//!
//! SOURCE: docs/models.md §7 (canted-plane resolution, the paper's curve terms); the
//! gyroscopic moment of a spinning rigid wheel, Euler's equations (e.g. Iwnicki (ed.),
//! *Handbook of Railway Vehicle Dynamics*, wheelset equations of motion \[L\]).

use super::assembly::Generalized;
use super::dof::{self, Axis, BolsterId, SideframeId, Translation, WAGON_DOF, WheelId, WheelsetId};
use super::frames::{BodyFrames, TrackState};
use crate::Side;
use crate::wagon::WagonParams;

/// The diagonal of the wagon's mass matrix (kg on translations, kg m² on rotations), in DOF
/// order. The wheels' roll and yaw carry half the wheelset's inertia each, so that the
/// wheelset's rigid (mean) roll and yaw have the whole ([`dof`] module docs); the spin DOF
/// carries the wheel's `J_w`.
///
/// ```
/// use railslip_core::wagon::WagonParams;
/// use railslip_core::wagon::body_loads::mass_diagonal;
/// let m = mass_diagonal(&WagonParams::loaded());
/// let translations_x: f64 = [0, 6, 12, 18, 24, 30, 36, 42, 45, 48, 51].iter().map(|&i| m[i]).sum();
/// assert_eq!(translations_x, 105_900.0);
/// ```
pub fn mass_diagonal(p: &WagonParams) -> [f64; WAGON_DOF] {
    let mut m = [0.0; WAGON_DOF];
    let mut rigid = |dofs: [dof::DofIndex; 6], b: &crate::wagon::BodyParams| {
        let values = [
            b.mass_kg,
            b.mass_kg,
            b.mass_kg,
            b.roll_inertia_kg_m2,
            b.pitch_inertia_kg_m2,
            b.yaw_inertia_kg_m2,
        ];
        for (d, v) in dofs.iter().zip(values) {
            m[d.get()] = v;
        }
    };
    rigid(dof::Body::CarBody.dofs(), &p.car_body);
    for b in BolsterId::ALL {
        rigid(dof::Body::Bolster(b).dofs(), &p.bolster);
    }
    for s in SideframeId::ALL {
        rigid(dof::Body::Sideframe(s).dofs(), &p.sideframe);
    }
    let w = &p.wheelset;
    for ws in WheelsetId::ALL {
        for t in [Translation::X, Translation::Y, Translation::Z] {
            m[dof::wheelset(ws, t).get()] = w.mass_kg;
        }
    }
    for i in WheelId::ALL {
        m[dof::wheel_roll(i).get()] = 0.5 * w.roll_inertia_kg_m2;
        m[dof::wheel_spin(i).get()] = w.wheel_spin_inertia_kg_m2;
        m[dof::wheel_yaw(i).get()] = 0.5 * w.yaw_inertia_kg_m2;
    }
    m
}

/// Gravity and centrifugal acceleration in the canted frame of `t` at `speed_mps`:
/// `[a_y, a_z]` (m/s²), per unit mass (see the module docs).
pub fn track_plane_acceleration_mps2(
    t: &TrackState,
    speed_mps: f64,
    gravity_mps2: f64,
) -> [f64; 2] {
    plane_acceleration(t, libm::sincos(t.roll_rad), speed_mps, gravity_mps2)
}

/// [`track_plane_acceleration_mps2`] with the roll's sine and cosine already taken.
fn plane_acceleration(
    t: &TrackState,
    (s, c): (f64, f64),
    speed_mps: f64,
    gravity_mps2: f64,
) -> [f64; 2] {
    let centripetal = speed_mps * speed_mps * t.curvature_per_m;
    [
        -(centripetal * c + gravity_mps2 * s),
        -(gravity_mps2 * c - centripetal * s),
    ]
}

/// Gravity and the centrifugal load on every body, and the wheels' gyroscopic moments from
/// the track frame's turning, as generalised forces (N, N m) in each body's own frame.
///
/// ```
/// use railslip_core::wagon::WagonParams;
/// use railslip_core::wagon::body_loads::body_loads;
/// use railslip_core::wagon::frames::BodyFrames;
/// let p = WagonParams::loaded();
/// let q = body_loads(&p, &BodyFrames::straight(&p.geometry, 0.0));
/// let vertical: f64 = [2, 8, 14, 20, 26, 32, 38, 44, 47, 50, 53].iter().map(|&i| q[i]).sum();
/// assert!((vertical + p.total_weight_n()).abs() < 1e-6);
/// ```
pub fn body_loads(p: &WagonParams, frames: &BodyFrames) -> Generalized {
    let mut q = [0.0; WAGON_DOF];
    let v = frames.speed_mps;
    let g = p.gravity_mps2;
    // NOTE: one sincos per track state (seven), shared by the bodies on it: the side frames
    // ride on their bogie's, the wheels on their wheelset's.
    let roll = |t: &TrackState| libm::sincos(t.roll_rad);
    let (car_body, bogies, wheelsets) = (
        roll(&frames.car_body),
        frames.bogies.each_ref().map(roll),
        frames.wheelsets.each_ref().map(roll),
    );
    let mut translate =
        |y: dof::DofIndex, z: dof::DofIndex, mass: f64, t: &TrackState, sin_cos: (f64, f64)| {
            let [ay, az] = plane_acceleration(t, sin_cos, v, g);
            q[y.get()] += mass * ay;
            q[z.get()] += mass * az;
        };
    translate(
        dof::carbody(Axis::Y),
        dof::carbody(Axis::Z),
        p.car_body.mass_kg,
        &frames.car_body,
        car_body,
    );
    for b in BolsterId::ALL {
        let t = &frames.bogies[b.index()];
        let sin_cos = bogies[b.index()];
        translate(
            dof::bolster(b, Axis::Y),
            dof::bolster(b, Axis::Z),
            p.bolster.mass_kg,
            t,
            sin_cos,
        );
        for side in Side::BOTH {
            let s = b.sideframe(side);
            translate(
                dof::sideframe(s, Axis::Y),
                dof::sideframe(s, Axis::Z),
                p.sideframe.mass_kg,
                t,
                sin_cos,
            );
        }
    }
    for w in WheelsetId::ALL {
        translate(
            dof::wheelset(w, Translation::Y),
            dof::wheelset(w, Translation::Z),
            p.wheelset.mass_kg,
            &frames.wheelsets[w.index()],
            wheelsets[w.index()],
        );
    }
    let h = spin_momentum_n_m_s(p, v);
    for i in WheelId::ALL {
        let w = i.wheelset().index();
        let t = &frames.wheelsets[w];
        let frame_yaw_rate = v * t.curvature_per_m * wheelsets[w].1;
        q[dof::wheel_roll(i).get()] += h * frame_yaw_rate;
        q[dof::wheel_yaw(i).get()] -= h * t.roll_rate_rad_s;
    }
    q
}

/// The wheels' gyroscopic moments from their own roll and yaw rates (N m), in DOF order:
/// `Q_roll = J_w Ω ψ̇`, `Q_yaw = −J_w Ω φ̇` per wheel with `Ω = V/r0`, zero on every other
/// DOF. Linear in `v`, and `Q·v = 0`.
pub fn gyroscopic_loads(p: &WagonParams, frames: &BodyFrames, v: &[f64; WAGON_DOF]) -> Generalized {
    let mut q = [0.0; WAGON_DOF];
    let h = spin_momentum_n_m_s(p, frames.speed_mps);
    for i in WheelId::ALL {
        let (roll, yaw) = (dof::wheel_roll(i).get(), dof::wheel_yaw(i).get());
        q[roll] = h * v[yaw];
        q[yaw] = -h * v[roll];
    }
    q
}

/// One wheel's spin angular momentum at speed `speed_mps` (N m s), `J_w V / r0`.
fn spin_momentum_n_m_s(p: &WagonParams, speed_mps: f64) -> f64 {
    p.wheelset.wheel_spin_inertia_kg_m2 * speed_mps / p.wheelset.wheel_radius_m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::alignment::{Alignment, CurveParams};
    use crate::wagon::frames::wagon_frames;

    const V_MPS: f64 = 50.0 / 3.6;

    #[test]
    fn arc_lateral_acceleration_is_the_unbalanced_acceleration() {
        let p = WagonParams::loaded();
        let track = Alignment::new(CurveParams::paper_240m()).unwrap();
        let f = wagon_frames(&track, &p.geometry, 150.0, V_MPS);
        let q = body_loads(&p, &f.bodies);
        let phi = libm::fabs(f.bodies.car_body.roll_rad);
        let r = 240.0;
        let a_u = V_MPS * V_MPS / r * libm::cos(phi) - 9.81 * libm::sin(phi);
        // docs/models.md §7 at b_c = 1.135 m: 0.242 m/s² (small-angle forms).
        assert!(libm::fabs(a_u - 0.242) < 2e-3, "{a_u}");
        // Toward the outer (right, −y) rail on this left-hand curve, per unit mass, for
        // every body (all stations are on the arc).
        let checks = [
            (dof::carbody(Axis::Y), p.car_body.mass_kg),
            (dof::bolster(BolsterId::REAR, Axis::Y), p.bolster.mass_kg),
            (
                dof::sideframe(SideframeId::ALL[1], Axis::Y),
                p.sideframe.mass_kg,
            ),
            (
                dof::wheelset(WheelsetId::ALL[2], Translation::Y),
                p.wheelset.mass_kg,
            ),
        ];
        for (d, m) in checks {
            assert!(libm::fabs(q[d.get()] / m + a_u) < 1e-12, "{}", d.name());
        }
        // The same as the alignment's own balance.
        let b = track.balance(V_MPS);
        assert!(libm::fabs(b.unbalanced_lateral_accel_mps2 - a_u) < 1e-12);
        // Vertical: −(g cos φ + V²/R sin φ).
        let az = -(9.81 * libm::cos(phi) + V_MPS * V_MPS / r * libm::sin(phi));
        assert!(libm::fabs(q[dof::carbody(Axis::Z).get()] / p.car_body.mass_kg - az) < 1e-12);
        // Loads act at the CoGs: no moments on the rigid bodies.
        assert_eq!(q[dof::carbody(Axis::Roll).get()], 0.0);
    }

    #[test]
    fn gyroscopic_roll_moment_loads_the_outer_wheel_on_a_curve() {
        let p = WagonParams::loaded();
        let track = Alignment::new(CurveParams::paper_240m()).unwrap();
        let f = wagon_frames(&track, &p.geometry, 150.0, V_MPS);
        let q = body_loads(&p, &f.bodies);
        let i = WheelId::ALL[0];
        // J_w (V/r0) (V/R) cos φ = 45 · 32.68 · 0.0579 = 85 N m, rolling the left (inner)
        // side up.
        let expected =
            45.0 * V_MPS / 0.425 * V_MPS / 240.0 * libm::cos(f.bodies.wheelsets[0].roll_rad);
        assert!(libm::fabs(q[dof::wheel_roll(i).get()] - expected) < 1e-9);
        assert!(expected > 80.0 && expected < 90.0);
    }

    #[test]
    fn gyroscopic_loads_do_no_work() {
        let p = WagonParams::loaded();
        let frames = BodyFrames::straight(&p.geometry, V_MPS);
        let mut v = [0.0; WAGON_DOF];
        for (k, x) in v.iter_mut().enumerate() {
            *x = libm::sin(k as f64 * 1.7) * 0.3;
        }
        let q = gyroscopic_loads(&p, &frames, &v);
        let power: f64 = q.iter().zip(v.iter()).map(|(a, b)| a * b).sum();
        assert!(libm::fabs(power) < 1e-12);
        let i = WheelId::ALL[5];
        let h = 45.0 * V_MPS / 0.425;
        assert!(libm::fabs(q[dof::wheel_roll(i).get()] - h * v[dof::wheel_yaw(i).get()]) < 1e-12);
    }

    #[test]
    fn masses_sum_to_the_wagon() {
        let p = WagonParams::tare();
        let m = mass_diagonal(&p);
        let z: f64 = VERTICAL.iter().map(|&i| m[i]).sum();
        assert_eq!(z, p.total_mass_kg());
        assert!(m.iter().all(|&x| x > 0.0));
    }

    /// The vertical translation DOFs of all 11 translating bodies.
    const VERTICAL: [usize; 11] = [2, 8, 14, 20, 26, 32, 38, 44, 47, 50, 53];
}

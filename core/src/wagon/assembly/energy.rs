//! The elastic energy stored in every connection element of the wagon: the potential whose
//! work the conservative part of [`element_forces`](super::element_forces) does.
//!
//! The same elements at the same places as the forces (the [module table](super)), each
//! evaluated by its own `stored_energy_j` on the relative displacement its joint measures.
//! Because the generalised forces are the exact transpose of those joint maps, with
//! damping and friction off `−∂E/∂q` equals the element forces (tested below), and with
//! friction on the forces do the work of `E` plus the sliders' dissipation.
//!
//! A diagnostic for the energy balance (`sim::energy`): not on the step path.

use super::{ElementState, bowl_joint, primary_joint, secondary_joint};
use crate::params::WagonParams;
use crate::wagon::dof::{self, BolsterId, Side, SideframeId, WAGON_DOF, WheelsetId};
use crate::wagon::elements::stored_energy::linear_j;
use crate::wagon::frames::FrameOffsets;

/// The elastic energy of all connection elements (J) at displacements `q` (DOF order,
/// from nominal), with the frames offset by `frames` and the friction sliders at `state`:
/// adapters, spring nests, wedges, centre bowls, side bearers and flexible axles. Zero at
/// nominal with relaxed sliders.
pub fn element_energy_j(
    p: &WagonParams,
    q: &[f64; WAGON_DOF],
    frames: &FrameOffsets,
    state: &ElementState,
) -> f64 {
    primaries_j(p, q, frames)
        + secondaries_j(p, q, state)
        + bowls_j(p, q, frames, state)
        + axles_j(p, q)
}

/// The eight bearing adapters.
fn primaries_j(p: &WagonParams, q: &[f64; WAGON_DOF], frames: &FrameOffsets) -> f64 {
    let zero = [0.0; WAGON_DOF];
    let mut e = 0.0;
    for w in WheelsetId::ALL {
        let frame = &frames.bogie_on_wheelset[w.index()];
        for side in Side::BOTH {
            let (d, _) = primary_joint(p, w, side).relative(frame, q, &zero);
            e += p.primary.stored_energy_j(&d);
        }
    }
    e
}

/// The four spring nests and the eight wedges, placed and flipped as in the forces.
fn secondaries_j(p: &WagonParams, q: &[f64; WAGON_DOF], state: &ElementState) -> f64 {
    let g = &p.geometry;
    let zero = [0.0; WAGON_DOF];
    let mut e = 0.0;
    for s in SideframeId::ALL {
        let (d, _) = secondary_joint(p, s, 0.0, g.nest_height_m).relative_same_frame(q, &zero);
        e += p.spring_nest.stored_energy_j([d.x_m, d.y_m, d.z_m]);
        for (j, (x, flip)) in [
            (g.wedge_half_spacing_m, -1.0),
            (-g.wedge_half_spacing_m, 1.0),
        ]
        .into_iter()
        .enumerate()
        {
            let k = 2 * s.index() + j;
            let d = secondary_joint(p, s, x, g.wedge_height_m).translation_same_frame(q);
            e += p
                .wedge
                .stored_energy_j(&state.wedges[k], [flip * d[0], flip * d[1], d[2]]);
        }
    }
    e
}

/// The two centre bowls and the two side-bearer pairs.
fn bowls_j(
    p: &WagonParams,
    q: &[f64; WAGON_DOF],
    frames: &FrameOffsets,
    state: &ElementState,
) -> f64 {
    let zero = [0.0; WAGON_DOF];
    let mut e = 0.0;
    for b in BolsterId::ALL {
        let frame = &frames.car_body_on_bolster[b.index()];
        let (d, _) = bowl_joint(p, b).relative(frame, q, &zero);
        e += p
            .centre_bowl
            .stored_energy_j(&state.centre_bowls[b.index()], &d);
        e += p
            .side_bearing
            .stored_energy_j(&state.side_bearers[b.index()], &d);
    }
    e
}

/// The four flexible axles: `½k·Δ²` on the spin, roll and yaw differences.
fn axles_j(p: &WagonParams, q: &[f64; WAGON_DOF]) -> f64 {
    let w = &p.wheelset;
    let laws = [
        (dof::WheelRotation::Roll, w.axle_roll_bending_n_m_per_rad),
        (dof::WheelRotation::Spin, w.axle_torsion_n_m_per_rad),
        (dof::WheelRotation::Yaw, w.axle_yaw_bending_n_m_per_rad),
    ];
    let mut e = 0.0;
    for ws in WheelsetId::ALL {
        let (left, right) = (ws.wheel(Side::Left), ws.wheel(Side::Right));
        for (r, k) in laws {
            let difference = q[dof::wheel(left, r).get()] - q[dof::wheel(right, r).get()];
            e += linear_j(k, difference);
        }
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::alignment::{Alignment, CurveParams};
    use crate::wagon::assembly::element_forces;
    use crate::wagon::frames::wagon_frames;

    /// A deterministic pseudo-random displacement of amplitude `amp` (m, rad) on every DOF.
    fn displacement(seed: u64, amp: f64) -> [f64; WAGON_DOF] {
        let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        core::array::from_fn(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            amp * ((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
        })
    }

    /// The energy is the forces' potential: at rest (no damping force) with every friction
    /// contact sticking, −∂E/∂q by central differences equals the element forces on all 78
    /// DOFs, on straight track and on the paper's arc (frames offset and turned), with the
    /// sliders off their relaxed positions. Tolerance 1e-9 of the largest force (≈ 5e5 N):
    /// the differences' rounding is ~1e-16 × 100 J / 2e-7 m ≈ 5e-8 N, and the weakest
    /// spring's share at these amplitudes, an adapter's roll (55 kN m/rad × 0.1 mrad =
    /// 5.5 N m), is still four orders above it: a 10 % error there fails.
    #[test]
    fn minus_the_gradient_is_the_element_force() {
        let p = WagonParams::loaded();
        let alignment = Alignment::new(CurveParams::paper_240m()).expect("alignment");
        let arc = wagon_frames(&alignment, &p.geometry, 150.0, 13.9);
        // On the arc the car body sits on its bowls shifted a versine inward
        // (`car_body_centred_on_the_chord_sits_on_its_bowls_on_the_arc`).
        let mut on_arc = [0.0; WAGON_DOF];
        let (a, r) = (p.geometry.bogie_half_distance_m, 240.0);
        let e = r * (1.0 - libm::cos(a / r));
        let phi = arc.bodies.car_body.roll_rad;
        on_arc[dof::carbody(dof::Axis::Y).get()] = e * libm::cos(phi);
        on_arc[dof::carbody(dof::Axis::Z).get()] = -e * libm::sin(phi);
        let zero = [0.0; WAGON_DOF];
        for (seed, frames, base) in [(1, FrameOffsets::ZERO, zero), (2, arc.offsets, on_arc)] {
            // 0.1 mm and 0.1 mrad: inside every slider's pre-sliding range (≥ 0.2 mm).
            let mut q = displacement(seed, 1e-4);
            for (x, b) in q.iter_mut().zip(base) {
                *x += b;
            }
            // Sliders off their relaxed positions by up to 30 µm; the bowl points' relative
            // to where the points are (the arc's frames move them by a millimetre).
            let offsets = displacement(seed + 10, 6e-5);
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
            assert_eq!(
                (after.wedges, after.centre_bowls),
                (state.wedges, state.centre_bowls),
                "seed {seed}: a contact slid; the test needs sticking"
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
                assert!(
                    (gradient_force - f[k]).abs() < 1e-9 * scale,
                    "seed {seed}, DOF {k}: −∂E/∂q = {gradient_force} vs force {}",
                    f[k]
                );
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
}

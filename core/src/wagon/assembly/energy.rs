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

use super::{ElementState, bowl_joint, primary_joint, secondary_joint, wedge_columns};
use crate::Side;
use crate::wagon::WagonParams;
use crate::wagon::dof::{self, BolsterId, SideframeId, WAGON_DOF, WheelsetId};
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
        for (j, (x, flip)) in wedge_columns(p).into_iter().enumerate() {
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

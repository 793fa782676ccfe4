//! The assembly: every connection element of the wagon, placed between its two bodies, and
//! its load turned into generalised forces on the 78 DOFs.
//!
//! # Elements and where they sit
//!
//! | element | count | lower body A → upper body B | reference point (from the bogie / car body centre) |
//! |---|---|---|---|
//! | bearing adapter ([`primary`](super::elements::primary)) | 8 | wheel → side frame | journal: `(±l, ±y_j, r0)` |
//! | spring nest ([`spring_nest`](super::elements::spring_nest)) | 4 | side frame → bolster | `(0, ±y_n, h_n)` |
//! | friction wedge ([`wedge`]) | 8 | side frame → bolster | `(±x_w, ±y_n, h_w)`, front and rear column |
//! | centre bowl ([`centre_bowl`]) | 2 | bolster → car body | bowl centre `(0, 0, h_bowl)`; car body `(±a, 0, h_bowl)` |
//! | side bearer pair ([`side_bearing`]) | 2 | bolster → car body | bowl centre (the pair reduces its loads there) |
//! | flexible axle | 4 | left wheel ↔ right wheel | spin, roll and yaw differences |
//!
//! The adapter on one side of a wheelset joins the side frame to *that side's wheel*
//! ([`Body::Wheel`]): the wheelset's translations with the wheel's own roll and yaw, so the
//! adapter's roll and yaw stiffness act on the wheel and the axle's bending carries the
//! difference. The adapter leaves pitch (spin) free. Each wedge works in its own frame, x
//! from its column into the bolster: the rear column's frame is the bogie's, the front
//! column's is turned 180° about z.
//!
//! # Kinematics
//!
//! Linearised (`wagon/joint.rs`): a point of a body at lever `r` from its CoG moves
//! by `t + θ × r`; on a curve the frames of the car body and bolsters, and of the bogies and
//! wheelsets, are offset and turned against each other ([`FrameOffsets`]). The element laws
//! are nonlinear (compression-only contacts, friction), the kinematics are not. The
//! generalised forces are the exact transpose of the kinematic map, so they do the element
//! loads' virtual work, conserve momentum with coincident frames, and conservative
//! elements store exactly the work done on them.
//!
//! **Flexible axle.** With `Δ = θ_left − θ_right` per rotation (spin, roll, yaw) and its
//! rate, the torque `−(k Δ + c Δ̇)` on the left wheel and its opposite on the right.
//!
//! # Friction state
//!
//! [`ElementState`] holds every friction slider (wedges, bowl points, side-bearer caps). The
//! simulation keeps it between steps; this function never stores it. Evaluating twice from
//! the same state gives the same bits.

use super::dof::{self, Body, BolsterId, SideframeId, WAGON_DOF, WheelId, WheelsetId};
use super::elements::{centre_bowl, side_bearing, wedge};
use super::frames::FrameOffsets;
use super::joint::Joint;
use crate::Side;
use crate::wagon::WagonParams;

/// Generalised forces (N on translations, N m on rotations), one per DOF in
/// [`dof`] order.
pub type Generalized = [f64; WAGON_DOF];

/// Wedges of the wagon: two per side frame, index `2s + j` with `j` 0 for the front column
/// and 1 for the rear column.
pub const WEDGES: usize = 8;

/// The state of every friction element: the simulation stores, snapshots and hashes it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ElementState {
    /// Each wedge's column slider, index `2s + j` (side frame s, column j: 0 front, 1 rear).
    pub wedges: [wedge::State; WEDGES],
    /// Each centre bowl's four point sliders, front bolster first.
    pub centre_bowls: [centre_bowl::State; 2],
    /// Each bolster's side-bearer caps, front bolster first.
    pub side_bearers: [side_bearing::State; 2],
}

/// The bearing adapter on `side` of wheelset `w`.
fn primary_joint(p: &WagonParams, w: WheelsetId, side: Side) -> Joint {
    let g = &p.geometry;
    let y = side.sign() * g.journal_half_spacing_m;
    let r0 = p.wheelset.wheel_radius_m;
    let x = w.sign_in_bogie() * g.half_wheelbase_m;
    Joint::new(
        Body::Wheel(w.wheel(side)),
        Body::Sideframe(w.bogie().sideframe(side)),
        [0.0, y, 0.0],
        [x, 0.0, r0 - p.sideframe.cog_height_m],
        [x, y, r0],
    )
}

/// A secondary element of side frame `s` at `(x, ±y_n, z)` from the bogie centre.
fn secondary_joint(p: &WagonParams, s: SideframeId, x_m: f64, z_m: f64) -> Joint {
    let g = &p.geometry;
    let sign = s.side().sign();
    let y = sign * g.nest_half_spacing_m;
    Joint::new(
        Body::Sideframe(s),
        Body::Bolster(s.bogie()),
        [
            x_m,
            y - sign * g.journal_half_spacing_m,
            z_m - p.sideframe.cog_height_m,
        ],
        [x_m, y, z_m - p.bolster.cog_height_m],
        [x_m, y, z_m],
    )
}

/// The two wedge columns of a side frame, j = 0 front and 1 rear: each one's x from the
/// bogie centre (m) and the sign that turns the bogie frame's x and y into the wedge's.
/// Column 0 is ahead of the bolster end: its wedge frame's x (column → bolster) points
/// backwards, a 180° turn about z that flips x and y.
fn wedge_columns(p: &WagonParams) -> [(f64, f64); 2] {
    let x = p.geometry.wedge_half_spacing_m;
    [(x, -1.0), (-x, 1.0)]
}

/// The centre bowl (and side bearers) of bolster `b`.
fn bowl_joint(p: &WagonParams, b: BolsterId) -> Joint {
    let g = &p.geometry;
    let h = g.centre_bowl_height_m;
    let x = b.sign() * g.bogie_half_distance_m;
    Joint::new(
        Body::Bolster(b),
        Body::CarBody,
        [0.0, 0.0, h - p.bolster.cog_height_m],
        [x, 0.0, h - p.car_body.cog_height_m],
        [x, 0.0, h],
    )
}

/// The generalised forces of all connection elements at positions `q` and velocities `v`
/// (DOF order, from nominal), with the frames offset by `frames`, from the friction state
/// `state`; and the friction state after this evaluation.
///
/// Pure: no allocation, no panics; a NaN in `q`, `v` or the state comes out as NaN forces.
///
/// ```
/// use railslip_core::wagon::WagonParams;
/// use railslip_core::wagon::assembly::{ElementState, element_forces};
/// use railslip_core::wagon::frames::FrameOffsets;
/// let p = WagonParams::loaded();
/// let zero = [0.0; 78];
/// let (f, s) = element_forces(&p, &zero, &zero, &FrameOffsets::ZERO, &ElementState::default());
/// // At nominal the bowls and side bearers carry the car body's weight.
/// assert!((f[2] - p.car_body.mass_kg * p.gravity_mps2).abs() < 1e-6);
/// assert_eq!(s, ElementState::default());
/// ```
pub fn element_forces(
    p: &WagonParams,
    q: &[f64; WAGON_DOF],
    v: &[f64; WAGON_DOF],
    frames: &FrameOffsets,
    state: &ElementState,
) -> (Generalized, ElementState) {
    let mut out = [0.0; WAGON_DOF];
    let mut next = *state;
    primaries(p, q, v, frames, &mut out);
    secondaries(p, q, v, state, &mut next, &mut out);
    bowls(p, q, v, frames, state, &mut next, &mut out);
    axles(p, q, v, &mut out);
    (out, next)
}

/// The eight bearing adapters.
fn primaries(
    p: &WagonParams,
    q: &[f64; WAGON_DOF],
    v: &[f64; WAGON_DOF],
    frames: &FrameOffsets,
    out: &mut Generalized,
) {
    for w in WheelsetId::ALL {
        let frame = &frames.bogie_on_wheelset[w.index()];
        for side in Side::BOTH {
            let j = primary_joint(p, w, side);
            let (d, dv) = j.relative(frame, q, v);
            j.apply(frame, &p.primary.load(&d, &dv), out);
        }
    }
}

/// The four spring nests and eight wedges (side frame and bolster share the bogie's frame).
fn secondaries(
    p: &WagonParams,
    q: &[f64; WAGON_DOF],
    v: &[f64; WAGON_DOF],
    state: &ElementState,
    next: &mut ElementState,
    out: &mut Generalized,
) {
    let g = &p.geometry;
    let slope = p.wedge.slope();
    for s in SideframeId::ALL {
        let nest = secondary_joint(p, s, 0.0, g.nest_height_m);
        let (d, dv) = nest.relative_same_frame(q, v);
        let f = p
            .spring_nest
            .force([d.x_m, d.y_m, d.z_m], [dv.x_mps, dv.y_mps, dv.z_mps]);
        nest.apply_force_same_frame(f, out);

        for (j, (x, flip)) in wedge_columns(p).into_iter().enumerate() {
            let k = 2 * s.index() + j;
            let joint = secondary_joint(p, s, x, g.wedge_height_m);
            let d = joint.translation_same_frame(q);
            let (o, st) =
                p.wedge
                    .force_on(&slope, &state.wedges[k], [flip * d[0], flip * d[1], d[2]]);
            next.wedges[k] = st;
            let f = o.bolster_n;
            joint.apply_force_same_frame([flip * f[0], flip * f[1], f[2]], out);
        }
    }
}

/// The two centre bowls and the two side-bearer pairs.
fn bowls(
    p: &WagonParams,
    q: &[f64; WAGON_DOF],
    v: &[f64; WAGON_DOF],
    frames: &FrameOffsets,
    state: &ElementState,
    next: &mut ElementState,
    out: &mut Generalized,
) {
    for b in BolsterId::ALL {
        let frame = &frames.car_body_on_bolster[b.index()];
        let j = bowl_joint(p, b);
        let (d, dv) = j.relative(frame, q, v);
        let (bowl, bowl_state) = p.centre_bowl.load(&state.centre_bowls[b.index()], &d, &dv);
        let (bearers, bearer_state) = p.side_bearing.pair_load(&state.side_bearers[b.index()], &d);
        next.centre_bowls[b.index()] = bowl_state;
        next.side_bearers[b.index()] = bearer_state;
        j.apply(frame, &bowl.load.plus(&bearers.load), out);
    }
}

/// The four flexible axles: torsion on the spin difference, bending on the roll and yaw
/// differences of the two wheels.
fn axles(p: &WagonParams, q: &[f64; WAGON_DOF], v: &[f64; WAGON_DOF], out: &mut Generalized) {
    let w = &p.wheelset;
    let laws = [
        (
            dof::WheelRotation::Roll,
            w.axle_roll_bending_n_m_per_rad,
            w.axle_roll_bending_n_m_s_per_rad,
        ),
        (
            dof::WheelRotation::Spin,
            w.axle_torsion_n_m_per_rad,
            w.axle_torsion_n_m_s_per_rad,
        ),
        (
            dof::WheelRotation::Yaw,
            w.axle_yaw_bending_n_m_per_rad,
            w.axle_yaw_bending_n_m_s_per_rad,
        ),
    ];
    for ws in WheelsetId::ALL {
        let (left, right): (WheelId, WheelId) = (ws.wheel(Side::Left), ws.wheel(Side::Right));
        for (r, k, c) in laws {
            let (l, rr) = (dof::wheel(left, r).get(), dof::wheel(right, r).get());
            let torque = -(k * (q[l] - q[rr]) + c * (v[l] - v[rr]));
            out[l] += torque;
            out[rr] -= torque;
        }
    }
}

/// The lever from wheel `i`'s wheelset centre to its nominal contact point (m),
/// `(0, ±b0, −r0)`: where the simulation applies the contact forces to the wheel body
/// ([`Body::Wheel`]).
pub fn contact_lever_m(p: &WagonParams, i: WheelId) -> [f64; 3] {
    [
        0.0,
        i.side().sign() * p.wheelset.contact_half_spacing_m,
        -p.wheelset.wheel_radius_m,
    ]
}

/// Adds the force `force_n` (N, `[x, y, z]`, wheelset frame) acting on wheel `i` at the
/// lever `lever_m` (m) from its wheelset centre to the generalised forces `out`: the force
/// on the wheelset's translations and its moment on the wheel's roll, spin and yaw.
pub fn add_wheel_force(i: WheelId, lever_m: [f64; 3], force_n: [f64; 3], out: &mut Generalized) {
    let d = Body::Wheel(i).dofs();
    let m = super::joint::cross(lever_m, force_n);
    for k in 0..3 {
        out[d[k].get()] += force_n[k];
        out[d[k + 3].get()] += m[k];
    }
}

mod energy;

pub use self::energy::element_energy_j;

#[cfg(test)]
mod tests;

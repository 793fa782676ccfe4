//! Linearised kinematics of a connection between two bodies whose DOFs live in different
//! track frames, and the consistent transfer of the element's load back to both bodies.
//!
//! # Law
//!
//! A connection joins the lower body A to the upper body B at one reference point. Its
//! lever arms `l_A`, `l_B` run from each body's CoG (its DOF reference point) to that point,
//! in the body's own frame; `p_B` is the point from B's frame origin. B's frame is seen from
//! A's through a [`RelativeFrame`] (offset `e`, exact rotation `R`, small rotation `Δθ`,
//! with the linearised rotation `M = I + [Δθ×]`). With each body's translation `t` and
//! rotation `θ` (from its DOFs), the displacement of B relative to A at the point, in A's
//! frame, from nominal:
//!
//! ```text
//! d_t = e + (R − I) p_B + M (t_B + θ_B × l_B) − (t_A + θ_A × l_A)
//! d_θ = Δθ + M θ_B − θ_A
//! ```
//!
//! The nominal point is rotated exactly because its lever is long (5 m to a bowl): on the
//! 240 m arc the second-order term `−a Δψ²/2 = −1.1 mm` cancels the `−Δψ × t_B = +1.1 mm`
//! of the car body's own versine shift, so the car body sits centred on its bowls where it
//! geometrically should; linearising one and not the other would push the bowls 1.1 mm
//! apart. Everything that moves is first order (`M`), as the architecture prescribes.
//!
//! and likewise for velocities (without the constant terms: the frames' rates are
//! neglected, see [`frames`](super::frames)). A load `(F, M₀)` on B at the point, in A's
//! frame, is moved to the CoGs by the transpose of the same linear map:
//!
//! ```text
//! on B:  force Mᵀ F,   moment l_B × (Mᵀ F) + Mᵀ M₀        (Mᵀ x = x − Δθ × x)
//! on A:  force −F,     moment −(l_A × F) − M₀
//! ```
//!
//! so the generalised forces do exactly the virtual work of the element load on the
//! relative motion (`δW = F·δd_t + M₀·δd_θ`), for any frame offset, and with coincident
//! frames (`Δθ = 0`) the two bodies receive equal and opposite forces: momentum is
//! conserved by construction.

use super::dof::{Body, WAGON_DOF};
use super::elements::motion::{Displacement, Load, Velocity};
use super::frames::RelativeFrame;

/// Cross product `a × b`.
#[inline(always)]
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

// NOTE: nalgebra's `Matrix3 * Vector3` gives the same bits (1 000 000 random products, no
// difference), but core does not depend on nalgebra for three dot products.
#[inline(always)]
fn mat_vec(m: &[[f64; 3]; 3], x: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * x[0] + m[0][1] * x[1] + m[0][2] * x[2],
        m[1][0] * x[0] + m[1][1] * x[1] + m[1][2] * x[2],
        m[2][0] * x[0] + m[2][1] * x[1] + m[2][2] * x[2],
    ]
}

#[inline(always)]
fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline(always)]
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// One connection's geometry (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Joint {
    /// The lower body's six DOF indices (x, y, z, roll, pitch, yaw).
    dofs_a: [usize; 6],
    /// The upper body's six DOF indices.
    dofs_b: [usize; 6],
    /// From A's CoG to the point, in A's frame (m).
    lever_a_m: [f64; 3],
    /// From B's CoG to the point, in B's frame (m).
    lever_b_m: [f64; 3],
    /// The point from B's frame origin, in B's frame (m).
    point_b_m: [f64; 3],
}

/// The motion `t + θ × l` of the point at lever `l` of the body with DOFs `d`, and the
/// body's rotation.
#[inline(always)]
fn point(x: &[f64; WAGON_DOF], d: &[usize; 6], l: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let t = [x[d[0]], x[d[1]], x[d[2]]];
    let th = [x[d[3]], x[d[4]], x[d[5]]];
    (add(t, cross(th, l)), th)
}

impl Joint {
    /// The joint between lower body `a` and upper body `b` at the point with levers
    /// `lever_a_m`, `lever_b_m` from their CoGs and `point_b_m` from B's frame origin.
    pub fn new(
        a: Body,
        b: Body,
        lever_a_m: [f64; 3],
        lever_b_m: [f64; 3],
        point_b_m: [f64; 3],
    ) -> Self {
        Self {
            dofs_a: a.dofs().map(|d| d.get()),
            dofs_b: b.dofs().map(|d| d.get()),
            lever_a_m,
            lever_b_m,
            point_b_m,
        }
    }

    /// B's displacement and velocity relative to A at the point, in A's frame, from the
    /// positions `q` and velocities `v` of all DOFs.
    // NOTE: this and the other kinematic maps are always inlined: in the assembly's
    // unrolled loops over the elements every DOF index is then a constant, so the 24
    // indexed reads and writes of a joint need no index loads and no bounds checks, which
    // were a quarter of the element forces' instructions.
    #[inline(always)]
    pub fn relative(
        &self,
        frame: &RelativeFrame,
        q: &[f64; WAGON_DOF],
        v: &[f64; WAGON_DOF],
    ) -> (Displacement, Velocity) {
        let dth = frame.rotation_rad;
        let rotate = |x: [f64; 3]| add(x, cross(dth, x));
        let (ua, tha) = point(q, &self.dofs_a, self.lever_a_m);
        let (ub, thb) = point(q, &self.dofs_b, self.lever_b_m);
        let constant = add(
            frame.offset_m,
            sub(
                mat_vec(&frame.rotation_matrix, self.point_b_m),
                self.point_b_m,
            ),
        );
        let dt = add(constant, sub(rotate(ub), ua));
        let dr = add(dth, sub(rotate(thb), tha));
        let (va, wa) = point(v, &self.dofs_a, self.lever_a_m);
        let (vb, wb) = point(v, &self.dofs_b, self.lever_b_m);
        let vt = sub(rotate(vb), va);
        let vr = sub(rotate(wb), wa);
        (displacement(dt, dr), velocity(vt, vr))
    }

    /// As [`relative`](Self::relative) for two bodies in the same frame (the bogie's
    /// secondary suspension), without the frame terms.
    #[inline(always)]
    pub fn relative_same_frame(
        &self,
        q: &[f64; WAGON_DOF],
        v: &[f64; WAGON_DOF],
    ) -> (Displacement, Velocity) {
        let (ua, tha) = point(q, &self.dofs_a, self.lever_a_m);
        let (ub, thb) = point(q, &self.dofs_b, self.lever_b_m);
        let (va, wa) = point(v, &self.dofs_a, self.lever_a_m);
        let (vb, wb) = point(v, &self.dofs_b, self.lever_b_m);
        (
            displacement(sub(ub, ua), sub(thb, tha)),
            velocity(sub(vb, va), sub(wb, wa)),
        )
    }

    /// B's translation relative to A at the point, same frame, positions only (m).
    #[inline(always)]
    pub fn translation_same_frame(&self, q: &[f64; WAGON_DOF]) -> [f64; 3] {
        let (ua, _) = point(q, &self.dofs_a, self.lever_a_m);
        let (ub, _) = point(q, &self.dofs_b, self.lever_b_m);
        sub(ub, ua)
    }

    /// Adds the generalised forces of `load` (on B at the point, in A's frame) on both
    /// bodies to `out`.
    #[inline(always)]
    pub fn apply(&self, frame: &RelativeFrame, load: &Load, out: &mut [f64; WAGON_DOF]) {
        let dth = frame.rotation_rad;
        let transpose = |x: [f64; 3]| sub(x, cross(dth, x));
        let f = [load.x_n, load.y_n, load.z_n];
        let m = [load.roll_n_m, load.pitch_n_m, load.yaw_n_m];
        self.add_forces(transpose(f), transpose(m), f, m, out);
    }

    /// As [`apply`](Self::apply) for a pure force `f` (N) in the same frame.
    #[inline(always)]
    pub fn apply_force_same_frame(&self, f: [f64; 3], out: &mut [f64; WAGON_DOF]) {
        self.add_forces(f, [0.0; 3], f, [0.0; 3], out);
    }

    /// Force `fb` and moment `mb` on B, and the reaction of `f`, `m` on A, at the point.
    #[inline(always)]
    fn add_forces(
        &self,
        fb: [f64; 3],
        mb: [f64; 3],
        f: [f64; 3],
        m: [f64; 3],
        out: &mut [f64; WAGON_DOF],
    ) {
        let mb = add(cross(self.lever_b_m, fb), mb);
        let ma = add(cross(self.lever_a_m, f), m);
        let (da, db) = (&self.dofs_a, &self.dofs_b);
        for k in 0..3 {
            out[db[k]] += fb[k];
            out[db[k + 3]] += mb[k];
            out[da[k]] -= f[k];
            out[da[k + 3]] -= ma[k];
        }
    }
}

#[inline(always)]
fn displacement(t: [f64; 3], r: [f64; 3]) -> Displacement {
    Displacement {
        x_m: t[0],
        y_m: t[1],
        z_m: t[2],
        roll_rad: r[0],
        pitch_rad: r[1],
        yaw_rad: r[2],
    }
}

#[inline(always)]
fn velocity(t: [f64; 3], r: [f64; 3]) -> Velocity {
    Velocity {
        x_mps: t[0],
        y_mps: t[1],
        z_mps: t[2],
        roll_rad_s: r[0],
        pitch_rad_s: r[1],
        yaw_rad_s: r[2],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wagon::dof::{BolsterId, WheelId};

    fn sample_state(seed: f64) -> [f64; WAGON_DOF] {
        let mut x = [0.0; WAGON_DOF];
        for (k, v) in x.iter_mut().enumerate() {
            *v = 1e-3 * libm::sin(seed + 0.37 * k as f64);
        }
        x
    }

    fn joint() -> Joint {
        joint_from(Body::Bolster(BolsterId::FRONT))
    }

    fn joint_from(a: Body) -> Joint {
        Joint::new(
            a,
            Body::CarBody,
            [0.0, 0.1, 0.07],
            [5.0, 0.1, -1.28],
            [5.0, 0.1, 0.62],
        )
    }

    fn frame() -> RelativeFrame {
        RelativeFrame {
            offset_m: [3e-4, 0.05, -3e-3],
            rotation_rad: [5e-3, -1.2e-3, -0.0208],
            heading_rad: -0.0208,
            rotation_matrix: [
                [1.0, 0.0208, -1.2e-3],
                [-0.0208, 1.0, -5e-3],
                [1.2e-3, 5e-3, 1.0],
            ],
        }
    }

    #[test]
    fn load_transfer_is_the_transpose_of_the_kinematics() {
        // δW = F·δd_t + M·δd_θ must equal Q·δq for any δq: the generalised forces are the
        // virtual work of the element load, with the frame offset in the map.
        let j = joint();
        let fr = frame();
        let load = Load {
            x_n: 1.2e3,
            y_n: -3.4e4,
            z_n: 4.3e5,
            roll_n_m: 2.0e3,
            pitch_n_m: -7.0e2,
            yaw_n_m: 1.1e4,
        };
        let mut q_gen = [0.0; WAGON_DOF];
        j.apply(&fr, &load, &mut q_gen);
        let q0 = sample_state(0.3);
        let dq = sample_state(1.9);
        let (d0, _) = j.relative(&fr, &q0, &[0.0; WAGON_DOF]);
        let mut q1 = q0;
        for k in 0..WAGON_DOF {
            q1[k] += dq[k];
        }
        let (d1, _) = j.relative(&fr, &q1, &[0.0; WAGON_DOF]);
        let w_load = load.x_n * (d1.x_m - d0.x_m)
            + load.y_n * (d1.y_m - d0.y_m)
            + load.z_n * (d1.z_m - d0.z_m)
            + load.roll_n_m * (d1.roll_rad - d0.roll_rad)
            + load.pitch_n_m * (d1.pitch_rad - d0.pitch_rad)
            + load.yaw_n_m * (d1.yaw_rad - d0.yaw_rad);
        let w_gen: f64 = q_gen.iter().zip(dq.iter()).map(|(a, b)| a * b).sum();
        assert!(
            libm::fabs(w_load - w_gen) < 1e-10 * libm::fabs(w_load),
            "{w_load} {w_gen}"
        );
        // The velocity map is the same linear map.
        let (_, vel) = j.relative(&fr, &q0, &dq);
        assert!(libm::fabs(vel.z_mps - (d1.z_m - d0.z_m)) < 1e-15);
        assert!(libm::fabs(vel.yaw_rad_s - (d1.yaw_rad - d0.yaw_rad)) < 1e-15);
    }

    #[test]
    fn coincident_frames_conserve_momentum() {
        let j = joint_from(Body::Wheel(WheelId::ALL[3]));
        let load = Load {
            x_n: 1.0,
            y_n: 2.0,
            z_n: 3.0,
            roll_n_m: 4.0,
            pitch_n_m: 5.0,
            yaw_n_m: 6.0,
        };
        let mut out = [0.0; WAGON_DOF];
        j.apply(&RelativeFrame::ZERO, &load, &mut out);
        let (da, db) = (j.dofs_a, j.dofs_b);
        for k in 0..3 {
            assert_eq!(out[da[k]] + out[db[k]], 0.0);
        }
        // The same-frame fast paths agree with the general ones at a zero offset.
        let q = sample_state(0.9);
        let v = sample_state(2.1);
        assert_eq!(
            j.relative(&RelativeFrame::ZERO, &q, &v),
            j.relative_same_frame(&q, &v)
        );
        let f = [1.0, -2.0, 3.0];
        let (mut o1, mut o2) = ([0.0; WAGON_DOF], [0.0; WAGON_DOF]);
        j.apply(
            &RelativeFrame::ZERO,
            &Load {
                x_n: 1.0,
                y_n: -2.0,
                z_n: 3.0,
                ..Load::ZERO
            },
            &mut o1,
        );
        j.apply_force_same_frame(f, &mut o2);
        assert_eq!(o1, o2);
    }

    #[test]
    fn frame_offset_alone_displaces_the_point() {
        let j = joint();
        let fr = frame();
        let zero = [0.0; WAGON_DOF];
        let (d, v) = j.relative(&fr, &zero, &zero);
        let expect = add(
            fr.offset_m,
            sub(mat_vec(&fr.rotation_matrix, j.point_b_m), j.point_b_m),
        );
        assert_eq!([d.x_m, d.y_m, d.z_m], expect);
        assert_eq!([d.roll_rad, d.pitch_rad, d.yaw_rad], fr.rotation_rad);
        assert_eq!(v, Velocity::ZERO);
    }
}

//! The step's stages, in the order a coupled step calls them (module doc of
//! [`crate::track`]): predict → (contacts) → support forces → per-mode solve and correct →
//! window jump.

use super::{BendingSolve, LAT, ModalTrack, TORS, TorsionSolve, VERT};
use crate::numerics::newmark::{BETA, GAMMA};
use crate::track::aliasing;
use crate::track::error::TrackError;
use crate::track::moving_window::jump_due;
use crate::track::state::PointLoad;

impl<const MODES: usize, const SUPPORTS: usize> ModalTrack<MODES, SUPPORTS> {
    /// Stage 1, predict: q̃ = q + h q̇ + h²/4 q̈, q̃̇ = q̇ + h/2 q̈ (in place). O(MODES)
    /// per field. After this, [`Self::rail_point`] reports the predicted state.
    pub fn predict(&mut self) {
        let h = self.time_step_s;
        let (hq, hv) = (BETA * h * h, GAMMA * h);
        let st = &mut self.state;
        // NOTE: one flat loop over every rail, field and mode (the same operations on each
        // value): the nested per-rail, per-field loops cost a quarter more instructions at
        // 128 modes.
        let q = st.displacement.values.as_flattened_mut().as_flattened_mut();
        let v = st.velocity.values.as_flattened_mut().as_flattened_mut();
        let a = st.acceleration.values.as_flattened().as_flattened();
        for ((q, v), a) in q.iter_mut().zip(v.iter_mut()).zip(a.iter()) {
            *q += h * *v + hq * *a;
            *v += hv * *a;
        }
        self.predicted = true;
    }

    /// Stage 2, support forces: subtracts Φᵀ(k·Φq̃ + c·Φq̃̇) from this step's generalised
    /// forces, per sleeper and rail (vertical on w; lateral on the foot v − e_foot·θx; roll
    /// on θx). Every sleeper has the same support, so this is ΦᵀΦ applied to the modes'
    /// combined spring and damper loads, in closed form ([`aliasing`]): O(MODES). Called
    /// by [`Self::solve`].
    pub(super) fn support_forces(&mut self) {
        let sup = self.support;
        let e = self.params.rail.foot_offset_m;
        let st = &self.state;
        for ((q, v), f) in st
            .displacement
            .values
            .iter()
            .zip(st.velocity.values.iter())
            .zip(self.load.values.iter_mut())
        {
            // NOTE: k·Φq̃ + c·Φq̃̇ = Φ(k·q̃ + c·q̃̇): the spring and damper act on the same
            // sleeper motion, so the modes are combined first and Φ is applied once per
            // support direction.
            let mut vertical = [0.0; MODES];
            let mut lateral = [0.0; MODES];
            let mut moment = [0.0; MODES];
            for n in 0..MODES {
                vertical[n] = sup.vertical_stiffness_n_per_m * q[VERT][n]
                    + sup.vertical_damping_n_s_per_m * v[VERT][n];
                lateral[n] = sup.lateral_stiffness_n_per_m * (q[LAT][n] - e * q[TORS][n])
                    + sup.lateral_damping_n_s_per_m * (v[LAT][n] - e * v[TORS][n]);
                let roll = sup.roll_stiffness_n_m_per_rad * q[TORS][n]
                    + sup.roll_damping_n_m_s_per_rad * v[TORS][n];
                // Roll moment on θx, plus the foot force's moment −e·F_y (U = ½k(v − eθ)²).
                moment[n] = roll - e * lateral[n];
            }
            let [f_lat, f_vert, _, _, f_tors] = f;
            aliasing::subtract_sleeper_gram(
                Self::BAYS,
                [&vertical, &lateral, &moment],
                [f_vert, f_lat, f_tors],
            );
        }
    }

    /// Stages 2–4: support forces at the predicted state, the per-mode implicit solve
    /// (M + (hα/2 + h²/4)·K_beam)·q̈ = Q − K_beam·(q̃ + α·q̃̇), and the correction q = q̃ + h²/4 q̈,
    /// q̇ = q̃̇ + h/2 q̈. Clears the accumulated load as it reads it (no separate pass). Runs
    /// [`Self::predict`] first if it has not run this step. O(MODES) per field.
    pub fn solve(&mut self) {
        if !self.predicted {
            self.predict();
        }
        self.support_forces();
        let h = self.time_step_s;
        let (hq, hv) = (BETA * h * h, GAMMA * h);
        let alpha = self.params.rail.stiffness_damping_s;
        let st = &mut self.state;
        for (((q, v), a), f) in st
            .displacement
            .values
            .iter_mut()
            .zip(st.velocity.values.iter_mut())
            .zip(st.acceleration.values.iter_mut())
            .zip(self.load.values.iter_mut())
        {
            let [ql, qv, qp, qy, qt] = q;
            let [vl, vv, vp, vy, vt] = v;
            let [al, av, ap, ay, at] = a;
            let [fl, fv, fp, fy, ft] = f;
            let c = Newmark { hq, hv, alpha };
            c.bending(&self.vertical, [qv, qp], [vv, vp], [av, ap], [fv, fp]);
            c.bending(&self.lateral, [ql, qy], [vl, vy], [al, ay], [fl, fy]);
            c.torsion(&self.torsion, qt, vt, at, ft);
        }
        self.predicted = false;
    }

    /// One whole step with the given contact loads: [`Self::predict`], [`Self::add_load`]
    /// for each, [`Self::solve`]. For the track alone; a coupled simulation calls the stages
    /// itself, evaluating the contact forces from [`Self::rail_point`] after `predict`.
    ///
    /// # Errors
    ///
    /// [`TrackError::OutsideWindow`] for the first load outside the window, checked before
    /// anything changes.
    pub fn step(&mut self, loads: &[PointLoad]) -> Result<(), TrackError> {
        for l in loads {
            self.window_coordinate_m(l.x_m)?;
        }
        self.predict();
        for l in loads {
            self.add_load(l.rail, l.x_m, &l.load)?;
        }
        self.solve();
        Ok(())
    }

    /// Stage 5, between steps: jumps the window forward by `jump_bays` bays if the leading
    /// contact, at ground position `lead_x_m`, has passed the set point L − lead margin.
    /// Projects q, q̇ and q̈ with the precomputed projection (O(MODES²) per field, only
    /// when jumping). Returns whether it jumped.
    pub fn shift_window_if_due(&mut self, lead_x_m: f64) -> bool {
        let xi = lead_x_m - self.state.window_start_m;
        if !jump_due(xi, self.window_m, self.params.window.lead_margin_m) {
            return false;
        }
        self.jump();
        true
    }

    /// Jumps the window forward by one jump length now, whatever the vehicle's position.
    pub fn jump(&mut self) {
        let st = &mut self.state;
        for vector in [&mut st.displacement, &mut st.velocity, &mut st.acceleration] {
            self.projection.apply_to(vector);
        }
        st.window_start_m += self.jump_m;
        st.jumps = st.jumps.saturating_add(1);
    }
}

/// The per-mode implicit solve and correction of stages 3–4, for one group of one rail.
struct Newmark {
    /// βh², s².
    hq: f64,
    /// γh, s.
    hv: f64,
    /// The rail's stiffness-proportional damping α, s.
    alpha: f64,
}

impl Newmark {
    /// Bending group (displacement, rotation) of every mode: r = Q − K_b(q̃ + αq̃̇),
    /// q̈ = S⁻¹r, q = q̃ + βh²q̈, q̇ = q̃̇ + γhq̈. Clears the load Q as it reads it.
    // NOTE: clearing in this loop costs one store per value; a separate clear of the load
    // was a memset, a `rep stos` on x86_64 for 128 modes, which callgrind counts per byte
    // (10 k instructions a step).
    fn bending<const MODES: usize>(
        &self,
        b: &BendingSolve<MODES>,
        [q1, q2]: [&mut [f64; MODES]; 2],
        [v1, v2]: [&mut [f64; MODES]; 2],
        [a1, a2]: [&mut [f64; MODES]; 2],
        [f1, f2]: [&mut [f64; MODES]; 2],
    ) {
        let [s11, s12, s22] = &b.inverse;
        for n in 0..MODES {
            // K_b·(q̃ + α·q̃̇): beam stiffness and the rail's own damping together.
            let x1 = q1[n] + self.alpha * v1[n];
            let x2 = q2[n] + self.alpha * v2[n];
            let r1 = f1[n] - (b.stiffness_dd_n_per_m[n] * x1 + b.stiffness_dr_n_per_rad[n] * x2);
            let r2 =
                f2[n] - (b.stiffness_dr_n_per_rad[n] * x1 + b.stiffness_rr_n_m_per_rad[n] * x2);
            f1[n] = 0.0;
            f2[n] = 0.0;
            let acc1 = s11[n] * r1 + s12[n] * r2;
            let acc2 = s12[n] * r1 + s22[n] * r2;
            a1[n] = acc1;
            a2[n] = acc2;
            q1[n] += self.hq * acc1;
            q2[n] += self.hq * acc2;
            v1[n] += self.hv * acc1;
            v2[n] += self.hv * acc2;
        }
    }

    /// Torsion of every mode, as [`Self::bending`] with 1 × 1 blocks (and the load cleared).
    fn torsion<const MODES: usize>(
        &self,
        t: &TorsionSolve<MODES>,
        q: &mut [f64; MODES],
        v: &mut [f64; MODES],
        a: &mut [f64; MODES],
        f: &mut [f64; MODES],
    ) {
        for n in 0..MODES {
            let x = q[n] + self.alpha * v[n];
            let acc = (f[n] - t.stiffness_n_m_per_rad[n] * x) * t.inverse[n];
            f[n] = 0.0;
            a[n] = acc;
            q[n] += self.hq * acc;
            v[n] += self.hv * acc;
        }
    }
}

//! One step, as named stages in a fixed order (see the [module docs](super) for the why).

use super::Simulation;
use super::error::{Divergence, StepError};
use super::output::{StepOutput, WHEELS};
use crate::Side;
use crate::contact::kalker::CreepForces;
use crate::contact::stick_slip::StickSlipState;
use crate::contact::wheel::{
    self, ContactConditions, RailMotion, TableLookup, WheelForces, WheelInput, WheelMotion,
};
use crate::numerics::newmark::{BETA, GAMMA};

use crate::track::modes::PointShapes;
use crate::wagon::assembly::element_forces;
use crate::wagon::body_loads::{body_loads, gyroscopic_loads};
use crate::wagon::dof::{self, Translation, WAGON_DOF, WheelId, WheelsetId};
use crate::wagon::frames::{WagonFrames, wagon_frames};

/// A penetration beyond this is no longer contact but divergence, m. At 3 mm the Hertz
/// force of a tread contact exceeds 10 MN, two orders above any wheel load.
pub const MAX_PENETRATION_M: f64 = 3e-3;

/// The wagon's predicted displacements and velocities.
pub(super) struct Predicted {
    pub(super) q: [f64; WAGON_DOF],
    pub(super) v: [f64; WAGON_DOF],
}

impl<const MODES: usize, const SUPPORTS: usize> Simulation<MODES, SUPPORTS> {
    /// Advances the simulation by one step h.
    ///
    /// Paused, it changes nothing and returns the last output.
    ///
    /// # Errors
    ///
    /// [`StepError`] when the state diverged in this step (NaN, infinity, a penetration
    /// beyond [`MAX_PENETRATION_M`], a contact outside the track window). The simulation
    /// then stays faulted, returning the same error, until [`Simulation::reset`].
    pub fn step(&mut self) -> Result<&StepOutput, StepError> {
        if let Some(fault) = self.fault {
            return Err(fault);
        }
        if self.state.paused {
            return Ok(&self.output);
        }
        let step = self.state.step + 1;
        let speed = self.state.speed_mps;
        let s_next = self.state.distance_m + speed * self.params.step_s;
        let predicted = self.predict();
        let frames = wagon_frames(&self.alignment, &self.params.wagon.geometry, s_next, speed);
        let mut forces = [0.0; WAGON_DOF];
        let mut contacts = [WheelForces::default(); WHEELS];
        if let Err(divergence) =
            self.contact_forces(&predicted, &frames, &mut forces, &mut contacts)
        {
            return Err(self.fail(step, divergence));
        }
        self.element_forces(&predicted, &frames, &mut forces);
        self.solve(&predicted, &forces);
        self.state.distance_m = s_next;
        self.state.step = step;
        let jumped = self
            .track
            .shift_window_if_due(frames.bodies.wheelsets[0].s_m);
        if let Err(divergence) = self.guard(&contacts) {
            return Err(self.fail(step, divergence));
        }
        self.record_contacts(&contacts);
        self.write_output(jumped);
        Ok(&self.output)
    }

    /// Stage 1: Newmark predictors, ũ = u + h v + h²(½ − β) a, ṽ = v + h(1 − γ) a, for the
    /// wagon (returned) and the track (in place).
    fn predict(&mut self) -> Predicted {
        let h = self.params.step_s;
        let (hq, hv) = ((0.5 - BETA) * h * h, (1.0 - GAMMA) * h);
        let s = &self.state;
        let mut p = Predicted {
            q: [0.0; WAGON_DOF],
            v: [0.0; WAGON_DOF],
        };
        for k in 0..WAGON_DOF {
            p.q[k] = s.q[k] + h * s.v[k] + hq * s.a[k];
            p.v[k] = s.v[k] + hv * s.a[k];
        }
        self.track.predict();
        p
    }

    /// Stage 2: every wheel's contact at the predicted state, into `out`; adds the wheel
    /// forces to `forces` and the reactions to the rails.
    // NOTE: `out` is the caller's, not a returned array: returning it copied all eight
    // contacts once more.
    fn contact_forces(
        &mut self,
        p: &Predicted,
        frames: &WagonFrames,
        forces: &mut [f64; WAGON_DOF],
        out: &mut [WheelForces; WHEELS],
    ) -> Result<(), Divergence> {
        for w in WheelsetId::ALL {
            let track_state = &frames.bodies.wheelsets[w.index()];
            let x_m = track_state.s_m;
            // NOTE: the window check first and the shapes built in place: through
            // `point_shapes`'s `Result` they were copied once more (2 KiB at 128 modes).
            let xi_m =
                self.track
                    .window_coordinate_m(x_m)
                    .map_err(|_| Divergence::OutsideWindow {
                        wheel: w.wheel(Side::Left),
                    })?;
            let shapes = PointShapes::at(xi_m, self.track.window_length_m());
            let cond = self.running_conditions(track_state.curvature_per_m);
            // NOTE: one flexibility per wheelset: both rails have the same modes.
            let flexibility = self.track.point_flexibility_per_kg(&shapes);
            for side in Side::BOTH {
                let i = w.wheel(side).index();
                let (mut friction, mut lateral_prev) =
                    (self.state.friction[i], self.state.lateral_prev_n[i]);
                out[i] = self.wheel_contact(
                    p,
                    w,
                    side,
                    &shapes,
                    (&cond, flexibility),
                    (&mut friction, &mut lateral_prev),
                );
                (self.state.friction[i], self.state.lateral_prev_n[i]) = (friction, lateral_prev);
                add_wheel_forces(w.wheel(side), &out[i], forces);
                self.track.add_load_at(side, &shapes, &out[i].rail_load);
            }
        }
        Ok(())
    }

    /// This step's contact conditions at a wheelset on track curvature `curvature_per_m`
    /// (1/m): the speed in force (a command may have changed it) and the constants.
    #[inline(always)]
    pub(super) fn running_conditions(&self, curvature_per_m: f64) -> ContactConditions {
        ContactConditions {
            speed_mps: self.state.speed_mps,
            inverse_speed_s_per_m: 1.0 / self.state.speed_mps,
            nominal_spin_rad_s: self.state.speed_mps / self.conditions.nominal_radius_m,
            curvature_per_m,
            ..self.conditions
        }
    }

    /// One wheel's contact: the rail's motion under it, the table lookup at its shift and
    /// the contact law. Shared by the step and the static equilibrium (`equilibrium.rs`),
    /// so both see the same contact model; `friction` and `lateral_prev` are the wheel's
    /// contact state, advanced.
    // NOTE: inlined so the step pays nothing for sharing it with the statics.
    #[inline(always)]
    pub(super) fn wheel_contact(
        &self,
        p: &Predicted,
        w: WheelsetId,
        side: Side,
        shapes: &PointShapes<MODES>,
        (cond, flexibility): (&ContactConditions, [f64; 2]),
        (friction, lateral_prev): (&mut [StickSlipState; 2], &mut [f64; 2]),
    ) -> WheelForces {
        let i = w.wheel(side);
        let stat = &self.statics[i.index()];
        let rail_motion =
            RailMotion::from_track(&self.track.rail_contact_at(side, shapes), flexibility);
        let motion = wheel_motion(p, w, i, side);
        let shift_m = wheel::shift_m(&motion, &rail_motion, stat, cond);
        let lookup = TableLookup::at(&self.table, &self.laws, side, shift_m);
        let input = WheelInput {
            lookup: &lookup,
            wheel: &motion,
            rail: &rail_motion,
            cond,
            stat,
            law: &self.state.law,
            rule: self.params.saturation,
        };
        wheel::evaluate(&input, friction, lateral_prev)
    }

    /// Stage 3: connection elements, gravity, centrifugal and gyroscopic loads.
    fn element_forces(
        &mut self,
        p: &Predicted,
        frames: &WagonFrames,
        forces: &mut [f64; WAGON_DOF],
    ) {
        let wagon = &self.params.wagon;
        let (elements, state) =
            element_forces(wagon, &p.q, &p.v, &frames.offsets, &self.state.elements);
        self.state.elements = state;
        let body = body_loads(wagon, &frames.bodies);
        let gyro = gyroscopic_loads(wagon, &frames.bodies, &p.v);
        for k in 0..WAGON_DOF {
            forces[k] += elements[k] + body[k] + gyro[k];
        }
    }

    /// Stage 4: the wagon's accelerations (diagonal mass) and the correctors; the track's
    /// supports, per-mode solve and correctors.
    fn solve(&mut self, p: &Predicted, forces: &[f64; WAGON_DOF]) {
        let h = self.params.step_s;
        let (hq, hv) = (BETA * h * h, GAMMA * h);
        let s = &mut self.state;
        for (k, (f, inv_m)) in forces.iter().zip(self.inverse_mass.iter()).enumerate() {
            let a = f * inv_m;
            s.a[k] = a;
            s.q[k] = p.q[k] + hq * a;
            s.v[k] = p.v[k] + hv * a;
        }
        self.track.solve();
    }

    /// Stage 6: the divergence guard.
    fn guard(&self, contacts: &[WheelForces; WHEELS]) -> Result<(), Divergence> {
        for (k, (q, v)) in self.state.q.iter().zip(self.state.v.iter()).enumerate() {
            if !(q.is_finite() && v.is_finite()) {
                return Err(Divergence::WagonState { dof: k as u8 });
            }
        }
        for (i, c) in contacts.iter().enumerate() {
            let wheel = WheelId::ALL[i];
            if !c.output.normal_n.is_finite() {
                return Err(Divergence::NormalForce { wheel });
            }
            if c.penetration_m > MAX_PENETRATION_M {
                return Err(Divergence::Penetration {
                    wheel,
                    penetration_m: c.penetration_m,
                });
            }
        }
        // NOTE: one sum over every modal displacement: a NaN or infinity anywhere makes it
        // non-finite. Four lanes, so it vectorises instead of waiting on each add.
        let mut lanes = [0.0; 4];
        for field in self.track.state().displacement.values.iter().flatten() {
            let (chunks, rest) = field.as_chunks::<4>();
            for c in chunks {
                for (lane, x) in lanes.iter_mut().zip(c) {
                    *lane += x;
                }
            }
            for x in rest {
                lanes[0] += x;
            }
        }
        if !((lanes[0] + lanes[2]) + (lanes[1] + lanes[3])).is_finite() {
            return Err(Divergence::TrackState);
        }
        Ok(())
    }

    fn fail(&mut self, step: u64, divergence: Divergence) -> StepError {
        let e = StepError { step, divergence };
        warn!("railslip: step {} diverged", step);
        self.fault = Some(e);
        e
    }

    /// Copies the contacts' outputs, with the creep force factor and saturation value (the
    /// step's and the static equilibrium's).
    pub(super) fn record_contacts(&mut self, contacts: &[WheelForces; WHEELS]) {
        let mu_s = self.state.law.mu_static();
        for (i, c) in contacts.iter().enumerate() {
            let mut o = c.output;
            let w = self.static_load_n[i];
            o.creep_force_factor = o.tangential_n / w;
            for p in &mut o.points {
                let f = CreepForces {
                    fx_n: p.fx_n,
                    fy_n: p.fy_n,
                    mz_n_m: p.mz_n_m,
                };
                p.creep_force_factor = f.tangential_n() / w;
                p.saturation_value = mu_s * p.normal_n / w;
            }
            o.saturation_value = mu_s * o.normal_n / w;
            self.output.wheels[i] = o;
        }
    }

    /// Stage 7: time, distance and counters (the wheels are already recorded).
    pub(super) fn write_output(&mut self, window_jumped: bool) {
        let o = &mut self.output;
        o.step = self.state.step;
        o.time_s = self.state.step as f64 * self.params.step_s;
        o.distance_m = self.state.distance_m;
        o.speed_mps = self.state.speed_mps;
        o.window_jumped = window_jumped;
    }
}

/// The predicted motion of wheel `i` (of wheelset `w`).
fn wheel_motion(p: &Predicted, w: WheelsetId, i: WheelId, side: Side) -> WheelMotion {
    let t = |tr| dof::wheelset(w, tr).get();
    WheelMotion {
        side,
        vx_mps: p.v[t(Translation::X)],
        y_m: p.q[t(Translation::Y)],
        vy_mps: p.v[t(Translation::Y)],
        z_m: p.q[t(Translation::Z)],
        vz_mps: p.v[t(Translation::Z)],
        roll_rad: p.q[dof::wheel_roll(i).get()],
        roll_rad_s: p.v[dof::wheel_roll(i).get()],
        spin_rad_s: p.v[dof::wheel_spin(i).get()],
        yaw_rad: p.q[dof::wheel_yaw(i).get()],
        yaw_rad_s: p.v[dof::wheel_yaw(i).get()],
    }
}

/// Adds a wheel's contact force to its wheelset's translations and its moment to the
/// wheel's rotations.
pub(super) fn add_wheel_forces(i: WheelId, f: &WheelForces, forces: &mut [f64; WAGON_DOF]) {
    let w = i.wheelset();
    for (tr, k) in [
        (Translation::X, 0),
        (Translation::Y, 1),
        (Translation::Z, 2),
    ] {
        forces[dof::wheelset(w, tr).get()] += f.force_n[k];
    }
    forces[dof::wheel_roll(i).get()] += f.moment_n_m[0];
    forces[dof::wheel_spin(i).get()] += f.moment_n_m[1];
    forces[dof::wheel_yaw(i).get()] += f.moment_n_m[2];
}

//! The start of a run: the track window placed around the wagon, and the static
//! equilibrium of wagon and track at the running speed on the straight lead-in.
//!
//! 1. The wagon's 78 displacements that balance the connection elements, gravity and the
//!    full contact model (Hertz normal force, and the creep forces of the rolling wheels:
//!    the spin creep of coned treads is not zero at rest), on undeformed rails: Newton
//!    with a fixed count ([`crate::wagon::statics::solve_static`]). Where that has no
//!    solution near the centred pose (rolling radii that differ there, as with a different
//!    profile on each rail), the same solve with the wheelsets' guidance held
//!    ([`Held::wheelset_guidance`]): the run then starts with it released
//!    ([`StaticStart::Released`]).
//! 2. The rails' static deflection under the resulting contact loads, K·x = F: conjugate
//!    gradients with a Jacobi preconditioner, matrix-free through
//!    [`ModalTrack::apply_stiffness`].
//! 3. The contacts' rail reference is moved to that deflection
//!    ([`anchor_to_deflected_rails`]), so the same contact forces hold on the deflected
//!    rails: wagon and track are in equilibrium together, and the run starts without a
//!    transient.

use super::Simulation;
use super::error::ConfigError;
use super::output::WHEELS;
use super::params::SimParams;
use super::step::{Predicted, add_wheel_forces};
use crate::ParamError;
use crate::Side;
use crate::ValidRange;
use crate::contact::stick_slip::StickSlipState;
use crate::contact::table::CENTRE;
use crate::contact::wheel::{ContactConditions, RailMotion, StaticContact, WheelForces};
use crate::numerics::cg;
use crate::numerics::newton::largest;
use crate::track::{ModalTrack, ModalVector, RailLoad};
use crate::wagon::assembly::{ElementState, element_forces};
use crate::wagon::body_loads::{body_loads, gyroscopic_loads};
use crate::wagon::dof::{self, DofIndex, Translation, WAGON_DOF, WheelsetId};
use crate::wagon::frames::{WagonFrames, wagon_frames};
use crate::wagon::statics::{Held, StaticsWorkspace, solve_static};

/// Conjugate-gradient iterations at most (it stops earlier at [`CG_TOLERANCE`]).
const CG_MAX_ITERATIONS: usize = 4000;

/// Relative residual at which conjugate gradients stop.
const CG_TOLERANCE: f64 = 1e-13;

/// Builds the track with its window placed so that the leading wheelset starts just behind
/// the jump point and the trailing one keeps at least the lead margin from the rear end.
///
/// # Errors
///
/// [`ConfigError::Track`] for bad track parameters, [`ConfigError::WindowTooShort`] when
/// the wagon's wheelsets and the margins do not fit in the window.
pub(super) fn place_track<const MODES: usize, const SUPPORTS: usize>(
    params: &SimParams,
) -> Result<ModalTrack<MODES, SUPPORTS>, ConfigError> {
    let g = &params.wagon.geometry;
    let reach_m = g.bogie_half_distance_m + g.half_wheelbase_m;
    let (lead_m, trail_m) = (params.start_m + reach_m, params.start_m - reach_m);
    let mut track = params.track;
    let bays = (SUPPORTS + 1) as f64;
    let window_m = bays * track.sleeper_spacing_m;
    let jump_m = track.window.jump_bays as f64 * track.sleeper_spacing_m;
    let margin_m = track.window.lead_margin_m;
    // NOTE: the lead sits a jump behind the set point, so the first jump is a full jump
    // away and the trailing wheelset is as far from the rear end as it will ever be close.
    let lead_in_window_m = window_m - margin_m - jump_m;
    let required_m = 2.0 * reach_m + margin_m + jump_m + margin_m;
    if lead_in_window_m - 2.0 * reach_m < margin_m {
        return Err(ConfigError::WindowTooShort {
            window_m,
            required_m,
        });
    }
    track.window.start_m = lead_m - lead_in_window_m;
    debug_assert!(trail_m - track.window.start_m >= margin_m);
    Ok(ModalTrack::new(track, params.step_s)?)
}

/// Finds the static equilibrium and stores it as the simulation's state (see the module
/// docs).
///
/// # Errors
///
/// [`ConfigError::Statics`] when the statics do not converge, [`ConfigError::Param`] when
/// a wheel ends unloaded.
pub(super) fn settle<const MODES: usize, const SUPPORTS: usize>(
    sim: &mut Simulation<MODES, SUPPORTS>,
) -> Result<(), ConfigError> {
    sim.statics = reference_contacts(sim);
    let mut ws = StaticsWorkspace::new();
    let weight_n = sim.params.wagon.total_weight_n();
    let solve = |ws: &mut StaticsWorkspace, held: &Held| {
        solve_static(ws, [0.0; WAGON_DOF], held, |q| residual(sim, q).0, weight_n)
    };
    // NOTE: a profile pair whose rolling radii differ at the centred pose (a different
    // profile on each rail) has no rolling equilibrium near it: the wheelsets would steer
    // towards a flange, and Newton's step in the wagon's unheld lateral direction is
    // unbounded. Such a start holds the wheelsets' guidance and releases it at the first
    // step, so the lead-in settles the wheelsets as a released wagon's would.
    let (q, start) = match solve(&mut ws, &Held::NONE) {
        Ok((q, _)) => (q, None),
        Err(free_error) => {
            let held = Held::wheelset_guidance();
            let (q, _) = solve(&mut ws, &held).map_err(|_| ConfigError::Statics(free_error))?;
            (q, Some(held))
        }
    };
    let (r, loads) = residual(sim, &q);
    sim.start = match start {
        None => StaticStart::Free,
        Some(held) => {
            let (held_force_n, at) = largest(&held.holding(r));
            StaticStart::Released {
                held_force_n,
                at: DofIndex::new(at).unwrap_or(dof::carbody(dof::Axis::X)),
            }
        }
    };
    let xs = sim_contact_x(sim);
    solve_track_statics(&mut sim.track, xs, &loads);
    anchor_to_deflected_rails(sim, &q);
    let mut lateral_prev = [[0.0; 2]; WHEELS];
    let (_, _, contacts) = evaluate_contacts(sim, &q, &mut scratch_friction(), &mut lateral_prev);
    for (i, c) in contacts.iter().enumerate() {
        let vertical_n = c.force_n[2];
        ParamError::check("sim.static_wheel_load_n", vertical_n, ValidRange::POSITIVE)?;
        sim.static_load_n[i] = vertical_n;
    }
    sim.state.q = q;
    sim.state.v = [0.0; WAGON_DOF];
    sim.state.a = [0.0; WAGON_DOF];
    sim.state.elements = ElementState::default();
    sim.state.friction = [[StickSlipState::default(); 2]; WHEELS];
    sim.state.lateral_prev_n = lateral_prev;
    sim.record_contacts(&contacts);
    Ok(())
}

/// Makes the rails' static deflection under the wheels the contacts' reference: the
/// wagon's displacements are measured from static equilibrium, and that equilibrium sits on
/// the deflected rails. The contact forces at `q` are then those found on rigid rails, so
/// the rails' deflection is exactly the one those forces cause: wagon and track are in
/// equilibrium together without iterating. Only the rail's motion *relative to this
/// reference* (sleeper passing, dynamics) reaches the contacts.
fn anchor_to_deflected_rails<const MODES: usize, const SUPPORTS: usize>(
    sim: &mut Simulation<MODES, SUPPORTS>,
    q: &[f64; WAGON_DOF],
) {
    let xs = sim_contact_x(sim);
    for w in WheelsetId::ALL {
        let Ok(shapes) = sim.track.point_shapes(xs[w.index()]) else {
            continue;
        };
        for side in Side::BOTH {
            let i = w.wheel(side);
            let rail_motion =
                RailMotion::from_track(&sim.track.rail_contact_at(side, &shapes), [0.0; 2]);
            let y = q[dof::wheelset(w, Translation::Y).get()];
            let geometry = sim.table.at_clamped(side, y);
            let offset_m = geometry.rigid().map_or(0.0, |p| side.sign() * p.rail_y_m);
            let s = &mut sim.statics[i.index()];
            s.wheel_roll_rad = q[dof::wheel_roll(i).get()];
            s.rail_lateral_m = rail_motion.head_lateral_m;
            s.rail_vertical_m = rail_motion.vertical_m + rail_motion.torsion_rad * offset_m;
        }
    }
}

/// The reference approach of every wheel: the one that carries a mean static wheel load
/// on the centred tread with the rail undeformed. Where the wheel then settles is the
/// equilibrium's business.
fn reference_contacts<const MODES: usize, const SUPPORTS: usize>(
    sim: &Simulation<MODES, SUPPORTS>,
) -> [StaticContact; WHEELS] {
    let mean_load_n = sim.params.wagon.total_weight_n() / WHEELS as f64;
    let mut out = [StaticContact::default(); WHEELS];
    for (i, s) in out.iter_mut().enumerate() {
        let side = if i % 2 == 0 { Side::Left } else { Side::Right };
        let law = sim.laws.at(side, CENTRE, 0.0)[0];
        let node = sim.table.nodes(side)[CENTRE];
        let (angle, wheel_y) = node
            .tread
            .map_or((0.0, 0.0), |p| (p.contact_angle_rad, p.wheel_y_m));
        let cos_g = libm::cos(angle);
        let normal_n = mean_load_n / cos_g;
        let penetration_m = law.approach_m_per_n23 * libm::cbrt(normal_n * normal_n);
        *s = StaticContact {
            approach_m: penetration_m / cos_g,
            rail_vertical_m: 0.0,
            rail_lateral_m: 0.0,
            wheel_y_m: wheel_y,
            wheel_roll_rad: 0.0,
        };
    }
    out
}

/// How the run starts: from the full static equilibrium, or with the wheelsets' guidance
/// released (`settle`, in this module).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum StaticStart {
    /// Every DOF in equilibrium: the run starts without a transient.
    Free,
    /// The full equilibrium was not found; the wagon is in equilibrium with the wheelsets'
    /// longitudinal and lateral translations and the wheels' yaw held at the centred pose,
    /// and those are released at the first step.
    Released {
        /// The largest holding force (N) or moment (N m): what the lead-in has to settle.
        held_force_n: f64,
        /// The DOF it acts on.
        at: DofIndex,
    },
}

fn scratch_friction() -> [[StickSlipState; 2]; WHEELS] {
    [[StickSlipState::default(); 2]; WHEELS]
}

/// The bodies' frames at the start station: where the equilibrium is found.
fn start_frames<const MODES: usize, const SUPPORTS: usize>(
    sim: &Simulation<MODES, SUPPORTS>,
) -> WagonFrames {
    wagon_frames(
        &sim.alignment,
        &sim.params.wagon.geometry,
        sim.state.distance_m,
        sim.state.speed_mps,
    )
}

/// Ground positions of the wheelsets at the start.
fn sim_contact_x<const MODES: usize, const SUPPORTS: usize>(
    sim: &Simulation<MODES, SUPPORTS>,
) -> [f64; 4] {
    start_frames(sim).bodies.wheelsets.map(|w| w.s_m)
}

type RailLoads = [(Side, RailLoad); WHEELS];

/// The static residual R(q) of the wagon (elements + gravity + centrifugal + contacts,
/// velocities zero, rolling at the running speed) and each wheel's rail load.
fn residual<const MODES: usize, const SUPPORTS: usize>(
    sim: &Simulation<MODES, SUPPORTS>,
    q: &[f64; WAGON_DOF],
) -> ([f64; WAGON_DOF], RailLoads) {
    let (mut r, loads, _) =
        evaluate_contacts(sim, q, &mut scratch_friction(), &mut [[0.0; 2]; WHEELS]);
    let zero = [0.0; WAGON_DOF];
    let frames = start_frames(sim);
    let wagon = &sim.params.wagon;
    let (e, _) = element_forces(wagon, q, &zero, &frames.offsets, &ElementState::default());
    let b = body_loads(wagon, &frames.bodies);
    let gy = gyroscopic_loads(wagon, &frames.bodies, &zero);
    for k in 0..WAGON_DOF {
        r[k] += e[k] + b[k] + gy[k];
    }
    // NOTE: a rolling wheelset's common spin torque (the spin moment's projection on the
    // axle, about 1 N m on a coned tread) is balanced in service by a steady spin-rate
    // perturbation of order 1e-5 rad/s, not by any displacement: the common spin has no
    // static stiffness, and a residual there would make Newton's step unbounded. It is
    // dropped here; the first step settles it, at a cost far below the output's noise.
    for w in WheelsetId::ALL {
        let (l, rr) = (
            dof::wheel_spin(w.wheel(Side::Left)).get(),
            dof::wheel_spin(w.wheel(Side::Right)).get(),
        );
        let common = 0.5 * (r[l] + r[rr]);
        r[l] -= common;
        r[rr] -= common;
    }
    (r, loads)
}

/// All contacts at displacement `q`, zero velocity, the rails at their current state.
fn evaluate_contacts<const MODES: usize, const SUPPORTS: usize>(
    sim: &Simulation<MODES, SUPPORTS>,
    q: &[f64; WAGON_DOF],
    friction: &mut [[StickSlipState; 2]; WHEELS],
    lateral_prev: &mut [[f64; 2]; WHEELS],
) -> ([f64; WAGON_DOF], RailLoads, [WheelForces; WHEELS]) {
    let mut forces = [0.0; WAGON_DOF];
    let mut loads = [(Side::Left, RailLoad::vertical(0.0)); WHEELS];
    let mut out = [WheelForces::default(); WHEELS];
    let at_rest = Predicted {
        q: *q,
        v: [0.0; WAGON_DOF],
    };
    let frames = start_frames(sim);
    for w in WheelsetId::ALL {
        let track_state = &frames.bodies.wheelsets[w.index()];
        let Ok(shapes) = sim.track.point_shapes(track_state.s_m) else {
            continue;
        };
        // NOTE: no roll shift: the equilibrium's wheel rolls become its reference
        // (`anchor_to_deflected_rails`), so a zero shift here is the step's at equilibrium.
        let cond = ContactConditions {
            roll_shift_radius_m: 0.0,
            ..sim.running_conditions(track_state.curvature_per_m)
        };
        for side in Side::BOTH {
            let i = w.wheel(side).index();
            // NOTE: rigid-rail flexibility: the statics has no step to be implicit over.
            let f = sim.wheel_contact(
                &at_rest,
                w,
                side,
                &shapes,
                (&cond, [0.0; 2]),
                (&mut friction[i], &mut lateral_prev[i]),
            );
            add_wheel_forces(w.wheel(side), &f, &mut forces);
            loads[i] = (side, f.rail_load);
            out[i] = f;
        }
    }
    (forces, loads, out)
}

/// Sets the track's state to the static deflection under `loads` at the wheelsets'
/// positions `xs`: K·x = F by Jacobi-preconditioned conjugate gradients.
fn solve_track_statics<const MODES: usize, const SUPPORTS: usize>(
    track: &mut ModalTrack<MODES, SUPPORTS>,
    xs: [f64; 4],
    loads: &RailLoads,
) {
    // NOTE: the generalised loads come from the track's own scatter, on a copy whose
    // pending load is empty: no step has run yet, and every step clears it.
    let mut probe = track.clone();
    for (i, (rail, load)) in loads.iter().enumerate() {
        if let Ok(shapes) = probe.point_shapes(xs[i / 2]) {
            probe.add_load_at(*rail, &shapes, load);
        }
    }
    let f = *probe.load();
    let diag = stiffness_diagonal(track);
    let settings = cg::Settings {
        max_iterations: CG_MAX_ITERATIONS,
        tolerance: CG_TOLERANCE,
    };
    let x = cg::solve(
        |p, kp| track.apply_stiffness(p, kp),
        &f,
        &diag,
        ModalVector::ZERO,
        &settings,
    );
    let st = track.state_mut();
    st.displacement = x;
    st.velocity = ModalVector::ZERO;
    st.acceleration = ModalVector::ZERO;
}

/// The diagonal of K, by unit vectors (construction only: O(10·MODES · SUPPORTS·MODES)).
fn stiffness_diagonal<const MODES: usize, const SUPPORTS: usize>(
    track: &ModalTrack<MODES, SUPPORTS>,
) -> ModalVector<MODES> {
    let mut diag = ModalVector::<MODES>::ZERO;
    let mut e = ModalVector::<MODES>::ZERO;
    let mut ke = ModalVector::<MODES>::ZERO;
    for r in 0..e.values.len() {
        for fi in 0..e.values[r].len() {
            for n in 0..MODES {
                e.values[r][fi][n] = 1.0;
                track.apply_stiffness(&e, &mut ke);
                diag.values[r][fi][n] = ke.values[r][fi][n];
                e.values[r][fi][n] = 0.0;
            }
        }
    }
    diag
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::table::{
        ContactGeometry, ContactPoint, ContactTable, LEN, ShiftGrid, WheelsetPose,
    };

    /// A 1:20 cone on a R300 crown, no flange: the synthetic table of the table module.
    fn cone_table() -> ContactTable {
        let grid = ShiftGrid::DEFAULT;
        let point = |shift_m: f64| ContactPoint {
            rolling_radius_m: 0.425 + 0.05 * shift_m,
            contact_angle_rad: 0.05,
            wheel_curvature_per_m: 0.0,
            rail_curvature_per_m: 1.0 / 0.3,
            wheel_y_m: 0.070 - shift_m,
            rail_y_m: 0.0,
            gap_m: 0.0,
        };
        let left = core::array::from_fn(|i| ContactGeometry {
            tread: Some(point(grid.shift_m(i))),
            flange: None,
        });
        let right = core::array::from_fn(|i| ContactGeometry {
            tread: Some(point(-grid.shift_m(i))),
            flange: None,
        });
        let pose = [WheelsetPose {
            roll_rad: 0.0,
            rise_m: 0.0,
        }; LEN];
        ContactTable::new(grid, left, right, pose).unwrap()
    }

    /// On the straight lead-in the static equilibrium is a fixed point of the step: 400
    /// steps (0.04 s, before any sleeper-passing modulation builds up beyond ±2 %) leave
    /// the lateral creep force of the leading wheel within 2 % of its static value and the
    /// wheelset's lateral displacement below a micrometre.
    #[test]
    fn equilibrium_is_a_fixed_point_on_tangent() {
        let t = cone_table();
        let p = SimParams::paper_240m();
        let mut sim = crate::sim::PaperSim::new(p, &t).unwrap();
        let fy0 = sim.output.wheels[0].fy_n;
        for _ in 0..400 {
            sim.step().unwrap();
            let fy = sim.output.wheels[0].fy_n;
            assert!((fy / fy0 - 1.0).abs() < 0.02, "fy {fy} vs static {fy0}");
            assert!(sim.state.q[43].abs() < 1e-6);
        }
    }
}

//! One wheel on its rail: contact geometry → penetration → Hertz normal force → creepages
//! → Kalker linear forces → stick–slip law → forces on the wheel and on the rail.
//!
//! A pure function of the predicted wheel and rail kinematics (and the contact point's
//! friction state, which it advances).
//!
//! ## Frames
//!
//! The wagon's frame: x forward, y left, z up (track plane). The track's frame is x
//! forward, y right, z down (`crate::track`), so a rail's lateral and vertical motion and
//! its rotations about y and z change sign at this interface; torsion about x does not.
//! `σ` is +1 for the left wheel and −1 for the right.
//!
//! ## Penetration
//!
//! The table gives, at the wheel's shift `s` relative to its own (deflected) rail head, the
//! rigid wheelset pose (rise z₀, roll φ₀) at which the wheel just touches. The vertical
//! approach of wheel i is
//!
//! Δᵢ = Δ_ref + [z₀(s) + σ·b₀·φ₀(s)] − [z_w + σ·b₀·φᵢ] + (w_c − w_c,static)
//!
//! with w_c the rail's upward displacement at the contact point (centre deflection plus
//! torsion × the contact's offset on the head) and
//! s = y_w + r₀·(φᵢ − φᵢ,static) − (u_head − u_head,static): the table's shift is the
//! wheel's lateral position at the contact level, r₀ below the axle, which the wheel's roll
//! moves. The static rail values and rolls are the reference the equilibrium sits on
//! (`crate::sim`'s static equilibrium). Each present point p adds its own gap:
//! δv,p = Δᵢ − gap_p, normal penetration δn,p = δv,p·cos γ_p, and N_p = (δn,p/G_p)^{3/2}
//! (Hertz). Evaluating each wheel at its own rail's relative shift, with the rigid pose of
//! that shift, is exact when both rails move alike and first-order otherwise.
//!
//! ## Creepages (Garg & Dukkipati 1984; docs/models.md §7), with rail velocities
//!
//! - ξx = [V + ẋ_w − σ·b_p·(ψ̇ᵢ + V·κ) − Ωᵢ·r_p] / V, Ωᵢ = V/r₀ + β̇ᵢ;
//! - ξy = [(ẏ_w + r_p·φ̇ᵢ − u̇_head − V·ψᵢ)·cos γ + σ·sin γ·(ż_w + σ·b_p·φ̇ᵢ − ẇ_c)] / V,
//!   the slip velocity projected on the contact plane's lateral tangent;
//! - φ = [(ψ̇ᵢ + V·κ − ω_z,rail)·cos γ − σ·Ωᵢ·sin γ] / V.
//!
//! The paper's point is kept: the rail's lateral velocity and rotation rate (spin) enter
//! the creepages.
//!
//! ## Forces
//!
//! On the wheel: N along n = (0, −σ sin γ, cos γ), Fx along x, Fy along the lateral
//! tangent t = (0, cos γ, σ sin γ), and the spin moment Mz about n. Moments about the
//! wheelset centre use the contact point r = (0, σ·b_p, −r_p). The rail gets the opposite
//! force at the same point; the vertical force's lateral offset on the head twists it. The
//! spin moment's reaction on the rail is neglected (it is tiny against the rail's torsional
//! stiffness).
//!
//! ## Friction of a two-point wheel
//!
//! Each point's normal force and linear Kalker forces come first; friction is then applied
//! per point or to the wheel as one equivalent contact, as the scenario's
//! [`SaturationRule`] says (`crate::contact::equivalent`). The wheel's reported tangential
//! force is the points' forces resolved into the track frame and summed.

use super::equivalent::{self, PointLinear, SaturationRule};
use super::hertz;
use super::kalker::{self, CreepForces, Creepage};
use super::node_laws::{ContactLaws, PointLaw};
use super::output::{PointOutput, WheelOutput};
use super::stick_slip::{Adhesion, FrictionLaw, StickSlipState, TangentialForce};
use super::table::{ContactGeometry, ContactPoint, ContactTable, FLANGE, TREAD, WheelsetPose};
use crate::Side;
use crate::numerics::norm2;
use crate::track::{RailContactPoint, RailLoad};

/// The rail under one wheel, in the wagon's frame (y left, z up).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailMotion {
    /// Lateral displacement of the head's contact point, m (+left).
    pub head_lateral_m: f64,
    /// Its rate, m/s.
    pub head_lateral_mps: f64,
    /// Vertical displacement of the shear centre, m (+up).
    pub vertical_m: f64,
    /// Its rate, m/s.
    pub vertical_mps: f64,
    /// Torsion about x, rad.
    pub torsion_rad: f64,
    /// Its rate, rad/s.
    pub torsion_rad_s: f64,
    /// Rotation rate about the vertical (z up), rad/s.
    pub yaw_rad_s: f64,
    /// The step's lateral and vertical acceleration of the rail at the contact per newton
    /// there, `[lateral, vertical]`, 1/kg (`ModalTrack::point_flexibility_per_kg`); zero
    /// for rigid rails.
    pub flexibility_per_kg: [f64; 2],
}

impl RailMotion {
    /// Converts the track's rail point (y right, z down) to the wagon's frame, with the
    /// point's flexibility (a sign-free quantity).
    pub fn from_track(p: &RailContactPoint, flexibility_per_kg: [f64; 2]) -> Self {
        Self {
            head_lateral_m: -p.head_lateral_m,
            head_lateral_mps: -p.head_lateral_mps,
            vertical_m: -p.vertical_m,
            vertical_mps: -p.vertical_mps,
            torsion_rad: p.torsion_rad,
            torsion_rad_s: p.torsion_rad_s,
            yaw_rad_s: -p.yaw_rad_s,
            flexibility_per_kg,
        }
    }
}

/// The wheel's and wheelset's predicted motion, and the constants of this wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelMotion {
    /// Which wheel of the wheelset.
    pub side: Side,
    /// Wheelset longitudinal velocity relative to the moving frame, m/s.
    pub vx_mps: f64,
    /// Wheelset lateral displacement, m (+left), and its rate, m/s.
    pub y_m: f64,
    /// See `y_m`.
    pub vy_mps: f64,
    /// Wheelset vertical displacement from static equilibrium, m (+up), and its rate.
    pub z_m: f64,
    /// See `z_m`.
    pub vz_mps: f64,
    /// Wheel roll, rad (+ lifts the left side), and its rate, rad/s.
    pub roll_rad: f64,
    /// See `roll_rad`.
    pub roll_rad_s: f64,
    /// Wheel spin-perturbation rate β̇, rad/s.
    pub spin_rad_s: f64,
    /// Wheel yaw relative to the local track frame, rad, and its rate, rad/s.
    pub yaw_rad: f64,
    /// See `yaw_rad`.
    pub yaw_rad_s: f64,
}

/// Running conditions and constants shared by the wheels in one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactConditions {
    /// Running speed V, m/s (> 0).
    pub speed_mps: f64,
    /// 1/V, s/m: the creepages' divisor, taken once per wheelset rather than three times
    /// per contact point.
    pub inverse_speed_s_per_m: f64,
    /// The wheels' nominal spin V/r₀, rad/s.
    pub nominal_spin_rad_s: f64,
    /// Track curvature at the wheelset, 1/m (+ = curving left).
    pub curvature_per_m: f64,
    /// Nominal rolling radius r₀, m.
    pub nominal_radius_m: f64,
    /// Half the lateral distance between the nominal contact points b₀, m.
    pub half_contact_spacing_m: f64,
    /// Shear modulus for Kalker's law, Pa.
    pub shear_modulus_pa: f64,
    /// γ·h of the integrator, s: how a force this step changes the rail's velocity.
    pub gamma_h_s: f64,
    /// How far below the axle a wheel's roll turns its contact point, m: the roll away from
    /// the static roll moves the point sideways by this times the roll
    /// ([`shift_m`]). r₀ in the step; 0 in the statics, whose equilibrium roll
    /// is the reference.
    pub roll_shift_radius_m: f64,
}

/// This wheel's static reference: the values at which the start is in equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StaticContact {
    /// Vertical approach that carries the static wheel load, m.
    pub approach_m: f64,
    /// Upward rail displacement at the contact under the static loads, m.
    pub rail_vertical_m: f64,
    /// Lateral (+left) displacement of the rail head under the static loads, m.
    pub rail_lateral_m: f64,
    /// Contact position on the wheel profile at zero shift, m (for the lateral arm).
    pub wheel_y_m: f64,
    /// The wheel's roll at the static equilibrium, rad: the reference of the roll's
    /// sideways move of the contact ([`shift_m`]).
    pub wheel_roll_rad: f64,
}

/// What one wheel's contact produces.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelForces {
    /// Force on the wheelset, [x, y, z], N (wagon frame).
    pub force_n: [f64; 3],
    /// Moment on the wheel about the wheelset centre, [roll, spin, yaw], N m.
    pub moment_n_m: [f64; 3],
    /// The opposite load on the rail (track frame).
    pub rail_load: RailLoad,
    /// Largest normal penetration of its points, m (for the divergence guard).
    pub penetration_m: f64,
    /// Elastic energy of its Hertz contacts, `Σ (2/5)·N_p·δn,p` (J): the potential of
    /// `N = (δn/G)^{3/2}` (for the energy balance, `sim::energy`).
    pub hertz_energy_j: f64,
    /// The output quantities (creep force factor and saturation value filled by the caller).
    pub output: WheelOutput,
}

/// The wheel's lateral shift relative to its rail head's static position, m (+left): the
/// contact table's index.
///
/// The table's shift is the wheel's lateral position at the contact level, r₀ below the
/// axle, so the wheel's roll away from its static roll, φᵢ − φᵢ,static, moves it by
/// r₀·(φᵢ − φᵢ,static) (as the creepages' r·φ̇). With it, the roll moment of the lateral
/// force, r·F_y, is the Hertz energy's gradient, as the vertical one is (`sim::energy`).
pub fn shift_m(
    wheel: &WheelMotion,
    rail: &RailMotion,
    stat: &StaticContact,
    cond: &ContactConditions,
) -> f64 {
    let roll_m = cond.roll_shift_radius_m * (wheel.roll_rad - stat.wheel_roll_rad);
    wheel.y_m + roll_m - (rail.head_lateral_m - stat.rail_lateral_m)
}

/// What the contact table and the precomputed laws give at one wheel's shift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableLookup {
    /// The wheel's shift relative to its rail head, m (+left): [`shift_m`].
    pub shift_m: f64,
    /// The contact points there.
    pub geometry: ContactGeometry,
    /// The rigid wheelset pose there.
    pub pose: WheelsetPose,
    /// The Hertz and Kalker constants of the tread and flange points there.
    pub laws: [PointLaw; 2],
}

impl TableLookup {
    /// Looks up `side` at `shift_m` in the table and the laws kept parallel to it.
    pub fn at(table: &ContactTable, laws: &ContactLaws, side: Side, shift_m: f64) -> Self {
        // NOTE: one `locate` for the three node-parallel lookups.
        let (i, t) = table.locate(shift_m);
        Self {
            shift_m,
            geometry: table.at_node(side, i, t),
            pose: table.pose_at_node(i, t),
            laws: laws.at(side, i, t),
        }
    }
}

/// One wheel's inputs to [`evaluate`]: its looked-up geometry (`lookup`, from [`shift_m`]
/// of the same `wheel`, `rail` and `stat`), the motions, the step's conditions and the
/// friction law with its saturation rule.
#[derive(Debug, Clone, Copy)]
pub struct WheelInput<'a> {
    /// The table and the laws at the wheel's shift.
    pub lookup: &'a TableLookup,
    /// The wheel's and wheelset's predicted motion.
    pub wheel: &'a WheelMotion,
    /// The rail under the wheel.
    pub rail: &'a RailMotion,
    /// The step's running conditions.
    pub cond: &'a ContactConditions,
    /// The wheel's static reference.
    pub stat: &'a StaticContact,
    /// The friction law in force.
    pub law: &'a FrictionLaw,
    /// Whether friction meets each point or the wheel as one contact.
    pub rule: SaturationRule,
}

/// Evaluates one wheel (`input`). `friction` holds the tread and flange points' states
/// (under [`SaturationRule::Wheel`] the tread slot holds the wheel's) and is advanced, as
/// is `lateral_prev_n`, the points' last linear lateral forces. See the module docs for the
/// equations.
pub fn evaluate(
    input: &WheelInput<'_>,
    friction: &mut [StickSlipState; 2],
    lateral_prev_n: &mut [f64; 2],
) -> WheelForces {
    let WheelInput {
        lookup,
        wheel,
        rail,
        cond,
        stat,
        law,
        rule,
    } = *input;
    let sigma = wheel.side.sign();
    let TableLookup {
        shift_m,
        geometry,
        pose,
        laws,
    } = lookup;
    let b0 = cond.half_contact_spacing_m;
    let rigid_height_m = pose.rise_m + sigma * b0 * pose.roll_rad;
    let wheel_height_m = wheel.z_m + sigma * b0 * wheel.roll_rad;

    // Stage 1: each point's normal force, creepages and linear creep forces.
    let mut kin: [Option<PointKinematics>; 2] = [None, None];
    for (slot, point) in [(TREAD, geometry.tread), (FLANGE, geometry.flange)] {
        let Some(p) = point else {
            lateral_prev_n[slot] = 0.0;
            continue;
        };
        // Offset of the contact on the head from the rail centreline, wagon frame.
        let head_offset_m = sigma * p.rail_y_m;
        let rail_up_m = rail.vertical_m + rail.torsion_rad * head_offset_m;
        let rail_up_mps = rail.vertical_mps + rail.torsion_rad_s * head_offset_m;
        let approach_m = stat.approach_m + rigid_height_m - wheel_height_m
            + (rail_up_m - stat.rail_vertical_m)
            - p.gap_m;
        let at = PointInput {
            point: &p,
            law: &laws[slot],
            approach_m,
            rail_up_mps,
            sigma,
            head_offset_m,
        };
        kin[slot] = Some(point_kinematics(input, &at, &mut lateral_prev_n[slot]));
    }

    // Stage 2: friction, per point or for the wheel as one contact.
    let mut tangential: [Option<TangentialForce>; 2] = [None, None];
    match rule {
        SaturationRule::Point => {
            for slot in [TREAD, FLANGE] {
                tangential[slot] = kin[slot].map(|k| {
                    friction[slot].update(
                        law,
                        k.linear.linear,
                        k.linear.normal_n,
                        k.linear.slip_velocity_mps,
                    )
                });
                if kin[slot].is_none() {
                    // NOTE: a point that is not there carries nothing and releases its state.
                    friction[slot].update(law, CreepForces::ZERO, 0.0, 0.0);
                }
            }
        }
        SaturationRule::Wheel => {
            let linear = kin.map(|k| k.map(|k| k.linear));
            let t = equivalent::update_wheel(law, &mut friction[TREAD], &linear);
            // NOTE: the flange slot's state is unused under this rule; it stays released.
            friction[FLANGE] = StickSlipState::default();
            for slot in [TREAD, FLANGE] {
                tangential[slot] = kin[slot].map(|k| TangentialForce {
                    forces: k.linear.linear.scaled(t.scale),
                    ..t
                });
            }
        }
    }

    // Stage 3: forces on the wheelset and the rail, and the outputs.
    let mut out = WheelForces::default();
    out.output.contact_shift_m = *shift_m;
    out.output.yaw_rad = wheel.yaw_rad;
    let mut any_slip = false;
    let mut resultant = [0.0; 3];
    for slot in [TREAD, FLANGE] {
        let (Some(k), Some(t)) = (kin[slot], tangential[slot]) else {
            continue;
        };
        // NOTE: the point's own state decides under the `point` rule: a point without load
        // has been released to Stick by its update.
        let adhesion = if k.linear.normal_n > 0.0 {
            t.adhesion
        } else {
            Adhesion::Stick
        };
        any_slip |= matches!(adhesion, Adhesion::Slip);
        let f = t.forces;
        let c = k.creepage;
        out.output.points[slot] = PointOutput {
            present: true,
            normal_n: k.linear.normal_n,
            fx_n: f.fx_n,
            fy_n: f.fy_n,
            mz_n_m: f.mz_n_m,
            creepage: c,
            adhesion,
            slip_velocity_mps: k.linear.slip_velocity_mps,
            // SOURCE: Tγ = −(Fx ξx + Fy ξy + Mz φ), the energy dissipated per metre rolled
            // (Pearce & Sherratt 1991); times V, per second.
            frictional_power_w: -cond.speed_mps
                * (f.fx_n * c.longitudinal + f.fy_n * c.lateral + f.mz_n_m * c.spin_per_m),
            contact_angle_rad: k.contact_angle_rad,
            wheel_y_m: k.wheel_y_m,
            // NOTE: filled by the caller, which knows the static wheel load.
            creep_force_factor: 0.0,
            saturation_value: 0.0,
        };
        for (r, x) in resultant
            .iter_mut()
            .zip(equivalent::in_track_frame(&f, k.linear.tangent_zy))
        {
            *r += x;
        }
        out.penetration_m = out.penetration_m.max(k.penetration_m);
        // SOURCE: ∫₀^δ (δ'/G)^{3/2} dδ' = (2/5)·N·δ. Zero for an open point (N = 0).
        out.hertz_energy_j += 0.4 * k.linear.normal_n * k.penetration_m;
        accumulate(&mut out, &k, f, sigma);
    }
    out.output.fx_n = resultant[0];
    out.output.fy_n = resultant[1];
    out.output.tangential_n = equivalent::magnitude_n(resultant);
    out.output.adhesion = match rule {
        SaturationRule::Point if any_slip => Adhesion::Slip,
        SaturationRule::Point => Adhesion::Stick,
        SaturationRule::Wheel => friction[TREAD].adhesion,
    };
    out
}

/// One point's kinematics and linear forces, before friction.
#[derive(Debug, Clone, Copy, PartialEq)]
struct PointKinematics {
    /// What the friction rules need: linear forces, normal force, slip velocity, tangent.
    linear: PointLinear,
    creepage: Creepage,
    penetration_m: f64,
    /// sin γ and cos γ of the contact angle.
    sin_cos_angle: [f64; 2],
    contact_angle_rad: f64,
    rolling_radius_m: f64,
    lateral_arm_m: f64,
    head_offset_m: f64,
    wheel_y_m: f64,
}

/// One present point of a wheel: what [`point_kinematics`] needs beyond the wheel's
/// [`WheelInput`].
struct PointInput<'a> {
    point: &'a ContactPoint,
    law: &'a PointLaw,
    /// The point's vertical approach δv,p, m.
    approach_m: f64,
    /// The rail's upward velocity at the point (centre and torsion), m/s.
    rail_up_mps: f64,
    /// σ: +1 for the left wheel, −1 for the right.
    sigma: f64,
    /// The point's offset on the head from the rail centreline, wagon frame, m.
    head_offset_m: f64,
}

fn point_kinematics(
    input: &WheelInput<'_>,
    at: &PointInput<'_>,
    lateral_prev_n: &mut f64,
) -> PointKinematics {
    let WheelInput {
        wheel,
        rail,
        cond,
        stat,
        ..
    } = *input;
    let PointInput {
        point: p,
        law: law_p,
        approach_m,
        rail_up_mps,
        sigma,
        head_offset_m,
    } = *at;
    let gamma = p.contact_angle_rad;
    let (sin_g, cos_g) = libm::sincos(gamma);
    let penetration_m = approach_m * cos_g;
    let (normal_n, n13) = hertz::normal_load(penetration_m, law_p.approach_m_per_n23);
    let (v, inv_v) = (cond.speed_mps, cond.inverse_speed_s_per_m);
    let r_p = p.rolling_radius_m;
    let b_p = cond.half_contact_spacing_m + (p.wheel_y_m - stat.wheel_y_m);
    let omega = cond.nominal_spin_rad_s + wheel.spin_rad_s;
    let yaw_rate = wheel.yaw_rad_s + v * cond.curvature_per_m;
    let lateral_slip_mps =
        (wheel.vy_mps + r_p * wheel.roll_rad_s - rail.head_lateral_mps - v * wheel.yaw_rad) * cos_g
            + sigma * sin_g * (wheel.vz_mps + sigma * b_p * wheel.roll_rad_s - rail_up_mps);
    let mut creepage = Creepage {
        longitudinal: (v + wheel.vx_mps - sigma * b_p * yaw_rate - omega * r_p) * inv_v,
        lateral: lateral_slip_mps * inv_v,
        spin_per_m: ((yaw_rate - rail.yaw_rad_s) * cos_g - sigma * omega * sin_g) * inv_v,
    };
    let (linear, slip_velocity_mps) = if normal_n > 0.0 {
        let (a_m, b_m) = (law_p.a_m_per_n13 * n13, law_p.b_m_per_n13 * n13);
        creepage.lateral = implicit_lateral_creepage(
            law_p,
            cond,
            rail,
            [a_m, b_m],
            creepage,
            [sin_g, cos_g],
            *lateral_prev_n,
        );
        let linear =
            kalker::linear_forces(&law_p.kalker, cond.shear_modulus_pa, a_m, b_m, creepage);
        *lateral_prev_n = linear.fy_n;
        (linear, v * norm2(creepage.longitudinal, creepage.lateral))
    } else {
        *lateral_prev_n = 0.0;
        (CreepForces::ZERO, 0.0)
    };
    PointKinematics {
        linear: PointLinear {
            linear,
            normal_n,
            slip_velocity_mps,
            tangent_zy: [sigma * sin_g, cos_g],
        },
        creepage,
        penetration_m,
        sin_cos_angle: [sin_g, cos_g],
        contact_angle_rad: gamma,
        rolling_radius_m: r_p,
        lateral_arm_m: b_p,
        head_offset_m,
        wheel_y_m: p.wheel_y_m,
    }
}

/// The lateral creepage at the end of the step rather than at the predicted state, for the
/// rail's share of the slip velocity.
///
/// The lateral creep force acts on the rail head, whose effective mass at a point is tens
/// of kilograms (the modes' share, and the head's swing by torsion): explicit creep damping
/// c = G·a·b·C22/V on it would need h below ~1e-5 s. Linearising the creep law, the rail's
/// velocity answers this step's *change* of force by Δu̇ = γh·f·(F − F_prev) (f from
/// `ModalTrack::point_flexibility_per_kg`, projected on the contact plane's lateral
/// tangent; F_prev, last step's linear lateral force, stands for the rail's other forces,
/// which balance it), so with d = (c/V)·γh·f the force solves
///
/// F = (F̃ + d·F_prev) / (1 + d):
///
/// the implicit (backward) treatment of that one coupling, exact in equilibrium (F̃ =
/// F_prev gives F = F_prev). The creepage returned is the one that produces F. With rigid
/// rails (f = 0) it is the predicted creepage unchanged.
fn implicit_lateral_creepage(
    law_p: &PointLaw,
    cond: &ContactConditions,
    rail: &RailMotion,
    [a_m, b_m]: [f64; 2],
    creepage: Creepage,
    [sin_g, cos_g]: [f64; 2],
    lateral_prev_n: f64,
) -> f64 {
    let [f_lat, f_vert] = rail.flexibility_per_kg;
    let flexibility = cos_g * cos_g * f_lat + sin_g * sin_g * f_vert;
    // G·ab and G·ab·√ab, formed as `kalker::linear_forces` forms them: a square root, not
    // a general power (which cost more than the rest of this function).
    let ab = a_m * b_m;
    let g_ab = cond.shear_modulus_pa * ab;
    let c_y = g_ab * law_p.kalker.c22;
    let d = c_y * cond.inverse_speed_s_per_m * cond.gamma_h_s * flexibility;
    let spin_part = g_ab * libm::sqrt(ab) * law_p.kalker.c23 * creepage.spin_per_m;
    // F̃ = −c_y·ξ̃y − S;  F = (F̃ + d·F_prev)/(1 + d) = −c_y·ξy − S.
    let predicted_n = -c_y * creepage.lateral - spin_part;
    let force_n = (predicted_n + d * lateral_prev_n) / (1.0 + d);
    -(force_n + spin_part) / c_y
}

/// Adds one point's forces `forces` (its own contact frame) to the wheel's totals, and
/// the reaction to the rail load.
fn accumulate(out: &mut WheelForces, k: &PointKinematics, forces: CreepForces, sigma: f64) {
    let [sin_g, cos_g] = k.sin_cos_angle;
    let normal_n = k.linear.normal_n;
    let fx = forces.fx_n;
    let fy = forces.fy_n * cos_g - normal_n * sigma * sin_g;
    let fz = forces.fy_n * sigma * sin_g + normal_n * cos_g;
    let mz = forces.mz_n_m;
    let (b, rr) = (sigma * k.lateral_arm_m, k.rolling_radius_m);
    out.force_n[0] += fx;
    out.force_n[1] += fy;
    out.force_n[2] += fz;
    // r × F with r = (0, σ b_p, −r_p), plus the spin moment along n = (0, −σ sin γ, cos γ).
    out.moment_n_m[0] += b * fz + rr * fy;
    out.moment_n_m[1] += -rr * fx - sigma * sin_g * mz;
    out.moment_n_m[2] += -b * fx + cos_g * mz;
    // Track frame: lateral +right, vertical +down; torsion about x keeps its sign.
    out.rail_load.lateral_n += fy;
    out.rail_load.vertical_n += fz;
    out.rail_load.torsion_n_m += -k.head_offset_m * fz;
    out.output.lateral_n += fy;
    out.output.vertical_n += fz;
    out.output.normal_n += normal_n;
}

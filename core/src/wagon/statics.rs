//! Static equilibrium of the wagon under gravity on rigid, level, straight track, and the
//! static wheel loads.
//!
//! # Problem
//!
//! Find the displacement `q` (78 DOFs, from nominal) at which the connection elements
//! ([`element_forces`]), gravity ([`body_loads`] on straight level track at rest) and one
//! vertical linear contact spring per wheel balance:
//!
//! ```text
//! R(q) = F_elements(q) + F_contacts(q) + F_gravity = 0
//! contact i:  N_i = −k_c · u_z,i,   u_z,i = z_w + roll_i · (±b0)   (contact point's drop)
//! ```
//!
//! The contact stiffness `k_c` is the Hertz tangent stiffness `dN/dδ = 1.5 N^{1/3}/G` at
//! the mean static wheel load `W/8` ([`static_contact`]: wheel radius `r0`, conical tread,
//! rail crown [`RAIL_CROWN_RADIUS_M`]). The wheel loads are the springs' forces `N_i`.
//!
//! The primary adapters carry no preload, so the nominal position is not an equilibrium:
//! the wagon sinks by `W_s/k_primary` on its adapters and by the contact compression.
//! Friction contacts are evaluated from their relaxed state: the equilibrium reached by
//! lowering the wagon onto its springs with every friction contact sticking from its
//! relaxed position. When the preloads are balanced for the masses
//! ([`WagonParams::with_balanced_preloads`]), the secondary suspension and the bowls stay at
//! their nominal relative position and carry no friction load.
//!
//! # Numerics
//!
//! [`solve_static`], Newton's method with a fixed count ([`NEWTON_ITERATIONS`]) on any
//! residual the caller gives (the simulation uses it with its full contact model), by
//! [`crate::numerics::newton`]: the tangent `K = −∂R/∂q` by central differences of `R`
//! (step [`JACOBIAN_STEP`]), factored by Gauss elimination with partial pivoting
//! ([`crate::numerics::lu`]) in owned storage ([`StaticsWorkspace`], 48 KB).
//! The rigid-body directions that nothing holds on rigid frictionless rails (longitudinal,
//! lateral and yaw of the whole wagon, the wheelsets' common spin) make `K` singular; a
//! diagonal regularisation `ε = 1e-9·max K_jj` keeps the factorisation regular. The
//! residual has no component in those directions, so the step there is zero, and in every
//! loaded direction the regularisation only slows convergence by `ε/λ ≈ 1e-7` per step.
//! The result is checked: a residual above [`RESIDUAL_TOLERANCE`] × weight is a
//! [`StaticsError::NotConverged`]. A [`Held`] set of DOFs stays at its start value: their
//! residual is the force that holds them, and the solve balances the others.
//!
//! SOURCE: Hertz stiffness, docs/models.md §3.1 via [`crate::contact::hertz`]; rail crown
//! R300, docs/parameters.md §2.1/§5.

use super::assembly::{ElementState, contact_lever_m, element_forces};
use super::body_loads::body_loads;
use super::dof::{self, WAGON_DOF, WheelId};
use super::frames::{BodyFrames, FrameOffsets};
use crate::Side;
use crate::contact::hertz::{Curvatures, Elastic, HertzContact};
use crate::numerics::newton;
use crate::wagon::WagonParams;
use crate::{ParamError, Short, ValidRange};
use core::fmt;

/// Transverse radius of the rail crown under a tread contact (m). SOURCE: docs/parameters.md
/// §2.1/§5 (R300 crown of UIC60/AS60-type heads).
pub const RAIL_CROWN_RADIUS_M: f64 = 0.3;

/// Newton iterations of [`solve_static`]. The wagon's own statics (linear contacts) converge
/// in two; a start with open Hertz contacts falls onto them in [`MAX_STEP`]s and then
/// converges quadratically from the overloaded side (the Hertz law is convex), within
/// about ten.
pub const NEWTON_ITERATIONS: usize = 12;

/// Largest Newton step (m or rad, max norm): a step beyond it is scaled down.
pub const MAX_STEP: f64 = 0.01;

/// Central-difference step of the tangent (m or rad). Small against every element's linear
/// range (the friction contacts' pre-sliding ranges are ≥ 0.15 mm) and large against
/// rounding of the ≈ 1e6 N element forces (1e-10 N / 1e-6 m = 1e-4 N/m error on stiffnesses
/// of 1e5–1e9 N/m).
pub const JACOBIAN_STEP: f64 = 1e-6;

/// Largest accepted residual (N, N m) as a fraction of the wagon's weight: 0.01 N for the
/// loaded wagon, a millionth of a wheel load.
pub const RESIDUAL_TOLERANCE: f64 = 1e-8;

/// Why the static equilibrium could not be found.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum StaticsError {
    /// A parameter failed validation (of the wagon, or of the Hertz contact it implies).
    Param(ParamError),
    /// The tangent had a zero pivot at `dof` even after regularisation.
    Singular {
        /// The column whose pivot vanished.
        dof: dof::DofIndex,
    },
    /// The residual after the fixed iterations is too large.
    NotConverged {
        /// The largest residual component (N or N m).
        residual_n: f64,
        /// Where it is.
        dof: dof::DofIndex,
    },
    /// A wheel's contact spring ended in tension: the wagon would lift that wheel.
    WheelUnloaded {
        /// The wheel.
        wheel: WheelId,
        /// Its (negative) load (N).
        load_n: f64,
    },
}

impl fmt::Display for StaticsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Param(e) => write!(f, "{e}"),
            Self::Singular { dof } => {
                write!(f, "static tangent is singular at {}", dof.name())
            }
            Self::NotConverged { residual_n, dof } => write!(
                f,
                "static equilibrium not reached: residual {} N at {}",
                Short(*residual_n),
                dof.name()
            ),
            Self::WheelUnloaded { wheel, load_n } => write!(
                f,
                "wheel {} ({}) would lift: static load {} N",
                wheel.index(),
                WHEEL_NAMES[wheel.index()],
                Short(*load_n)
            ),
        }
    }
}

impl core::error::Error for StaticsError {}

impl From<ParamError> for StaticsError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}

/// Output names of the wheels, in index order.
pub const WHEEL_NAMES: [&str; 8] = ["1L", "1R", "2L", "2R", "3L", "3R", "4L", "4R"];

/// The static equilibrium.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct StaticEquilibrium {
    /// The displacements from nominal (m, rad), DOF order: where a run starts.
    pub q: [f64; WAGON_DOF],
    /// The friction state at equilibrium.
    pub state: ElementState,
    /// Each wheel's vertical load (N), ≥ 0, wheel order 1L, 1R, 2L, …
    pub wheel_loads_n: [f64; 8],
    /// The linear contact stiffness used (N/m), the Hertz tangent at `W/8`.
    pub contact_stiffness_n_per_m: f64,
    /// The largest residual component at equilibrium (N or N m).
    pub residual_n: f64,
}

/// Owned storage for the dense factorisation of [`solve_static`]: the 78 × 78 tangent and
/// its pivots. 48 KB: embedded callers place it (static, heap) rather than on a small stack.
pub type StaticsWorkspace = newton::Workspace<WAGON_DOF>;

/// Which DOFs [`solve_static`] holds at their start value: their residual is the force
/// that holds them, and the solve balances every other DOF.
pub type Held = newton::Held<WAGON_DOF>;

impl newton::Held<WAGON_DOF> {
    /// The wheelsets' guidance: each wheelset's longitudinal and lateral translation and
    /// each wheel's yaw. These are the directions a rolling wheelset finds by its creep
    /// forces; the rest of the wagon hangs on them through its suspension.
    pub fn wheelset_guidance() -> Self {
        let mut held = [false; WAGON_DOF];
        for w in dof::WheelsetId::ALL {
            held[dof::wheelset(w, dof::Translation::X).get()] = true;
            held[dof::wheelset(w, dof::Translation::Y).get()] = true;
            for side in Side::BOTH {
                held[dof::wheel(w.wheel(side), dof::WheelRotation::Yaw).get()] = true;
            }
        }
        Self(held)
    }
}

/// The Hertz contact of a tread on the rail crown for the statics: wheel radius `r0` of `p`,
/// conical tread (flat across), crown [`RAIL_CROWN_RADIUS_M`], wheel and rail steel.
///
/// # Errors
///
/// [`ParamError`] from [`Curvatures::from_radii`] or [`HertzContact::new`] (a non-positive
/// wheel radius).
pub fn static_contact(p: &WagonParams) -> Result<HertzContact, ParamError> {
    let c = Curvatures::from_radii(
        p.wheelset.wheel_radius_m,
        f64::INFINITY,
        RAIL_CROWN_RADIUS_M,
    )?;
    HertzContact::new(c, Elastic::STEEL)
}

/// The generalised forces of the eight linear contact springs at `q`, and each wheel's load.
fn contact_forces(p: &WagonParams, k_c: f64, q: &[f64; WAGON_DOF]) -> ([f64; WAGON_DOF], [f64; 8]) {
    let mut out = [0.0; WAGON_DOF];
    let mut loads = [0.0; 8];
    for i in WheelId::ALL {
        let lever = contact_lever_m(p, i);
        let z = q[dof::wheelset(i.wheelset(), dof::Translation::Z).get()];
        let roll = q[dof::wheel_roll(i).get()];
        // Vertical motion of the contact point: z + (θ × r)_z = z + roll·r_y − spin·r_x.
        let drop_m = z + roll * lever[1];
        let n = -k_c * drop_m;
        loads[i.index()] = n;
        super::assembly::add_wheel_force(i, lever, [0.0, 0.0, n], &mut out);
    }
    (out, loads)
}

/// `R(q)`: elements, contacts and gravity, and the wheel loads.
fn residual(
    p: &WagonParams,
    k_c: f64,
    gravity: &[f64; WAGON_DOF],
    q: &[f64; WAGON_DOF],
) -> ([f64; WAGON_DOF], [f64; 8]) {
    let zero = [0.0; WAGON_DOF];
    let (mut r, _) = element_forces(p, q, &zero, &FrameOffsets::ZERO, &ElementState::default());
    let (c, loads) = contact_forces(p, k_c, q);
    for k in 0..WAGON_DOF {
        r[k] += c[k] + gravity[k];
    }
    (r, loads)
}

/// Solves `residual(q) = 0` for the wagon's 78 DOFs from `q0` by Newton's method with a
/// fixed count ([`NEWTON_ITERATIONS`]): the tangent `−∂R/∂q` by central differences (step
/// [`JACOBIAN_STEP`], 156 residual evaluations), regularised on its diagonal by
/// `1e-9·max K_jj` for the rigid-body directions, factored in `ws`; each step is capped at
/// [`MAX_STEP`] (so a start with open contacts, whose tangent is soft, falls by at most
/// that onto them instead of jumping). Once the residual is below
/// [`RESIDUAL_TOLERANCE`]` × weight_n` the tangent is kept and only the cheap step is
/// taken, so the remaining iterations cost one residual evaluation each.
///
/// `residual` returns the generalised forces (N, N m) of everything acting on the wagon at
/// `q`: element, contact and external loads. It is the caller's: the statics of
/// [`static_equilibrium_in`] use linear contact springs, the simulation its full contacts.
///
/// Returns the solution and its largest residual component.
///
/// # Errors
///
/// [`StaticsError::Singular`] if the regularised tangent is singular (a NaN residual), and
/// [`StaticsError::NotConverged`] if the residual after the last iteration exceeds the
/// tolerance.
pub fn solve_static<F>(
    ws: &mut StaticsWorkspace,
    q0: [f64; WAGON_DOF],
    held: &Held,
    residual: F,
    weight_n: f64,
) -> Result<([f64; WAGON_DOF], f64), StaticsError>
where
    F: FnMut(&[f64; WAGON_DOF]) -> [f64; WAGON_DOF],
{
    let settings = newton::Settings {
        iterations: NEWTON_ITERATIONS,
        max_step: MAX_STEP,
        jacobian_step: JACOBIAN_STEP,
        tolerance: RESIDUAL_TOLERANCE * weight_n,
    };
    let dof_at = |k: usize| dof::DofIndex::new(k).unwrap_or(dof::carbody(dof::Axis::X));
    newton::solve(ws, q0, held, residual, &settings).map_err(|e| match e {
        newton::Error::Singular { index } => StaticsError::Singular { dof: dof_at(index) },
        newton::Error::NotConverged { residual, index } => StaticsError::NotConverged {
            residual_n: residual,
            dof: dof_at(index),
        },
    })
}

/// The static equilibrium of `p` (see the module docs), with the factorisation in `ws`.
///
/// # Errors
///
/// [`StaticsError::Param`] if `p` fails [`WagonParams::validate`]; the other variants if the
/// equilibrium cannot be found (a wheel would lift, the residual stays large).
pub fn static_equilibrium_in(
    p: &WagonParams,
    ws: &mut StaticsWorkspace,
) -> Result<StaticEquilibrium, StaticsError> {
    p.validate()?;
    let hertz = static_contact(p)?;
    let weight = p.total_weight_n();
    let k_c = ParamError::check(
        "statics.contact_stiffness_n_per_m",
        hertz.stiffness_n_per_m(weight / 8.0),
        ValidRange::POSITIVE,
    )?;
    let gravity = body_loads(p, &BodyFrames::straight(&p.geometry, 0.0));
    let (q, worst) = solve_static(
        ws,
        [0.0; WAGON_DOF],
        &Held::NONE,
        |q| residual(p, k_c, &gravity, q).0,
        weight,
    )?;
    let (_, loads) = residual(p, k_c, &gravity, &q);
    for i in WheelId::ALL {
        let load_n = loads[i.index()];
        if load_n.is_nan() || load_n <= 0.0 {
            return Err(StaticsError::WheelUnloaded {
                wheel: i,
                load_n: loads[i.index()],
            });
        }
    }
    debug!("statics: residual {} N, k_c {} N/m", worst, k_c);
    Ok(StaticEquilibrium {
        q,
        state: ElementState::default(),
        wheel_loads_n: loads,
        contact_stiffness_n_per_m: k_c,
        residual_n: worst,
    })
}

/// The static equilibrium of `p`, with a 48 KB workspace on the stack (see
/// [`static_equilibrium_in`] to place it elsewhere).
///
/// # Errors
///
/// As [`static_equilibrium_in`].
pub fn static_equilibrium(p: &WagonParams) -> Result<StaticEquilibrium, StaticsError> {
    let mut ws = StaticsWorkspace::new();
    static_equilibrium_in(p, &mut ws)
}

/// The static wheel loads (N), wheel order 1L, 1R, 2L, … (see the module docs).
///
/// ```
/// use railslip_core::wagon::WagonParams;
/// use railslip_core::wagon::statics::static_wheel_loads;
/// let p = WagonParams::loaded();
/// let loads = static_wheel_loads(&p)?;
/// let total: f64 = loads.iter().sum();
/// assert!((total / p.total_weight_n() - 1.0).abs() < 1e-9);
/// # Ok::<(), railslip_core::wagon::statics::StaticsError>(())
/// ```
///
/// # Errors
///
/// As [`static_equilibrium_in`].
pub fn static_wheel_loads(p: &WagonParams) -> Result<[f64; 8], StaticsError> {
    Ok(static_equilibrium(p)?.wheel_loads_n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        libm::fabs(a - b) / libm::fabs(b)
    }

    #[test]
    fn wheel_loads_sum_to_the_weight_and_are_symmetric() {
        for p in [WagonParams::loaded(), WagonParams::tare()] {
            let s = static_equilibrium(&p).unwrap();
            let total: f64 = s.wheel_loads_n.iter().sum();
            // Issue: within 0.1 %; the solve gives rounding.
            assert!(rel(total, p.total_weight_n()) < 1e-9, "{total}");
            let mean = total / 8.0;
            for w in 0..4 {
                let (l, r) = (s.wheel_loads_n[2 * w], s.wheel_loads_n[2 * w + 1]);
                assert!(libm::fabs(l - r) < 1e-9 * mean, "left/right {w}: {l} {r}");
                let mirror = 3 - w;
                assert!(
                    libm::fabs(l - s.wheel_loads_n[2 * mirror]) < 1e-9 * mean,
                    "front/rear {w}"
                );
            }
            assert!(s.residual_n <= RESIDUAL_TOLERANCE * p.total_weight_n());
        }
    }

    #[test]
    fn wagon_sinks_by_the_primary_and_contact_deflections() {
        let p = WagonParams::loaded();
        let s = static_equilibrium(&p).unwrap();
        let w = p.total_weight_n();
        let y_j = p.geometry.journal_half_spacing_m;
        for i in WheelId::ALL {
            let ws = i.wheelset();
            let z = s.q[dof::wheelset(ws, dof::Translation::Z).get()];
            let roll = s.q[dof::wheel_roll(i).get()];
            let sign = i.side().sign();
            // The contact point drops by the mean wheel load over the contact stiffness.
            let contact = w / 8.0 / s.contact_stiffness_n_per_m;
            let drop = -(z + roll * sign * p.wheelset.contact_half_spacing_m);
            assert!(rel(drop, contact) < 1e-9, "{drop} vs {contact}");
            // The side frame sits on the journal by the primary deflection: everything above
            // the adapters on 8 of them. Hand value 101 100 kg · 9.81 / 8 / 175.1 MN/m = 0.708 mm.
            let journal = z + roll * sign * y_j;
            let sf = ws.bogie().sideframe(i.side());
            let sf_z = s.q[dof::sideframe(sf, dof::Axis::Z).get()];
            let sf_pitch = s.q[dof::sideframe(sf, dof::Axis::Pitch).get()];
            let l = p.geometry.half_wheelbase_m * ws.sign_in_bogie();
            // Side-frame point above the journal: lever (±l, 0, r0 − h_sf) from its CoG.
            let sf_point = sf_z - sf_pitch * l;
            let above = w - 4.0 * p.wheelset.mass_kg * p.gravity_mps2;
            let primary = above / (8.0 * p.primary.vertical_n_per_m);
            assert!(
                rel(journal - sf_point, primary) < 1e-6,
                "{} vs {primary}",
                journal - sf_point
            );
            assert!(libm::fabs(primary - 0.000_708) < 1e-6, "{primary}");
        }
        // The sprung parts move with the side frames: the secondary stays at nominal.
        let cb_z = s.q[dof::carbody(dof::Axis::Z).get()];
        let sf_z = s.q[dof::sideframe(dof::SideframeId::ALL[0], dof::Axis::Z).get()];
        assert!(rel(cb_z, sf_z) < 1e-9);
        // The journals outboard of the contacts bend the axle: each wheel tilts its top
        // outward by ≈ M/(2k) with M ≈ 130 kN × (y_j − b0) per wheel.
        let roll_l = s.q[dof::wheel_roll(WheelId::ALL[0]).get()];
        assert!(roll_l < 0.0 && roll_l > -5e-3, "{roll_l}");
    }

    #[test]
    fn contact_stiffness_is_the_hertz_tangent() {
        let p = WagonParams::loaded();
        let h = static_contact(&p).unwrap();
        let w = p.total_weight_n() / 8.0;
        let k = h.stiffness_n_per_m(w);
        // δ = G N^{2/3}, k = 1.5 N/δ.
        assert!(rel(k, 1.5 * w / h.approach_m(w)) < 1e-12);
        // Plausible steel wheel–rail contact: 1–3 GN/m at ≈ 130 kN.
        assert!((1.0e9..3.0e9).contains(&k), "{k}");
    }

    #[test]
    fn unbalanced_preloads_still_find_the_equilibrium() {
        // A heavier car body with the old preloads: the nominal is not an equilibrium of
        // the secondary any more, the sticking wedges and the nests take up the difference.
        let mut p = WagonParams::loaded();
        p.car_body.mass_kg = 100_000.0;
        let s = static_equilibrium(&p).unwrap();
        let total: f64 = s.wheel_loads_n.iter().sum();
        assert!(rel(total, p.total_weight_n()) < 1e-9);
    }

    #[test]
    fn solve_static_lands_on_open_hertz_contacts() {
        // The simulation's use: a nonlinear residual whose contacts carry nothing at the
        // start (Hertz: zero load and zero stiffness at zero approach). The capped steps
        // drop the wagon onto the rails and Newton converges from the overloaded side.
        let p = WagonParams::loaded();
        let hertz = static_contact(&p).unwrap();
        let gravity = body_loads(&p, &BodyFrames::straight(&p.geometry, 0.0));
        let hertz_residual = |q: &[f64; WAGON_DOF]| {
            let zero = [0.0; WAGON_DOF];
            let (mut r, _) =
                element_forces(&p, q, &zero, &FrameOffsets::ZERO, &ElementState::default());
            for i in WheelId::ALL {
                let lever = contact_lever_m(&p, i);
                let z = q[dof::wheelset(i.wheelset(), dof::Translation::Z).get()];
                let drop_m = z + q[dof::wheel_roll(i).get()] * lever[1];
                let n = hertz.load_n(-drop_m);
                super::super::assembly::add_wheel_force(i, lever, [0.0, 0.0, n], &mut r);
            }
            for k in 0..WAGON_DOF {
                r[k] += gravity[k];
            }
            r
        };
        let mut ws = StaticsWorkspace::new();
        let (q, worst) = solve_static(
            &mut ws,
            [0.0; WAGON_DOF],
            &Held::NONE,
            hertz_residual,
            p.total_weight_n(),
        )
        .unwrap();
        assert!(worst <= RESIDUAL_TOLERANCE * p.total_weight_n());
        // Same wheel loads as the linear springs (statically determinate by symmetry), and
        // the Hertz approach at W/8.
        let lever = contact_lever_m(&p, WheelId::ALL[0]);
        let drop_m = q[dof::wheelset(dof::WheelsetId::ALL[0], dof::Translation::Z).get()]
            + q[dof::wheel_roll(WheelId::ALL[0]).get()] * lever[1];
        let approach = hertz.approach_m(p.total_weight_n() / 8.0);
        assert!(rel(-drop_m, approach) < 1e-6, "{drop_m} vs {approach}");
    }

    #[test]
    fn held_dofs_stay_put_and_carry_what_nothing_else_balances() {
        // A lateral force on wheelset 1 with linear vertical contact springs: nothing on
        // the wagon resists it (no lateral contact stiffness), so the free solve fails, and
        // holding the wheelsets' guidance balances everything else. The held DOFs stay at
        // their start, and their holding forces carry the applied force: the wagon's
        // lateral balance, ΣF_y = 0.
        let p = WagonParams::loaded();
        let k_c = static_contact(&p)
            .unwrap()
            .stiffness_n_per_m(p.total_weight_n() / 8.0);
        let gravity = body_loads(&p, &BodyFrames::straight(&p.geometry, 0.0));
        let push_n = 5_000.0;
        let lateral = dof::wheelset(dof::WheelsetId::ALL[0], dof::Translation::Y).get();
        let pushed = |q: &[f64; WAGON_DOF]| {
            let mut r = residual(&p, k_c, &gravity, q).0;
            r[lateral] += push_n;
            r
        };
        let weight = p.total_weight_n();
        let mut ws = StaticsWorkspace::new();
        let free = solve_static(&mut ws, [0.0; WAGON_DOF], &Held::NONE, pushed, weight);
        assert!(
            matches!(free, Err(StaticsError::NotConverged { .. })),
            "{free:?}"
        );
        let held = Held::wheelset_guidance();
        let (q, worst) = solve_static(&mut ws, [0.0; WAGON_DOF], &held, pushed, weight).unwrap();
        assert!(worst <= RESIDUAL_TOLERANCE * weight);
        let r = pushed(&q);
        let mut holding_y = 0.0;
        for k in 0..WAGON_DOF {
            if held.0[k] {
                assert_eq!(q[k], 0.0, "{}", dof::DofIndex::new(k).unwrap().name());
            } else {
                assert!(libm::fabs(r[k]) <= RESIDUAL_TOLERANCE * weight);
            }
        }
        for w in dof::WheelsetId::ALL {
            holding_y += r[dof::wheelset(w, dof::Translation::Y).get()];
        }
        // The held residual is the force the hold must supply: it sums to the push.
        assert!(rel(holding_y, push_n) < 1e-6, "{holding_y} vs {push_n}");
    }

    #[test]
    fn bad_params_are_rejected() {
        let mut p = WagonParams::loaded();
        p.bolster.mass_kg = -650.0;
        let e = static_equilibrium(&p).unwrap_err();
        assert!(matches!(e, StaticsError::Param(pe) if pe.name == "wagon.bolster.mass_kg"));
    }
}

//! The Jacobian of one step of the coupled simulation, by central finite differences of
//! [`Simulation::step`] from cloned simulations.
//!
//! # Coordinates: the predicted state
//!
//! A step reads the wagon's and the track's (q, v, a) only through the Newmark predictors
//! q̃ = q + h·v + h²/4·a and ṽ = v + h/2·a (`core/src/sim/step.rs`, stage 1; the
//! track's `predict`): every force of the step is evaluated there, and the new
//! (q, v, a) follow from (q̃, ṽ) and the new accelerations. So the step map Φ of the full
//! state x = (q, v, a, …) factors as Φ = G∘P with P the (linear) predictor, and
//! DΦ = DG·P has the same nonzero eigenvalues as P·DG, the map of the predicted state
//! z = P·x from one step to the next. The other n eigenvalues of DΦ (one per
//! acceleration state) are exactly zero: the acceleration carries no memory of its own
//! beyond what the predictor has folded into z. railslip therefore differentiates in z,
//! which drops those spurious eigenvalues exactly instead of filtering |μ| ≈ 0 afterwards,
//! and shrinks the eigenproblem by a third.
//!
//! z = (wagon q̃, wagon ṽ, track q̃, track ṽ, last linear lateral creep force of each
//! contact point, friction sliders). Column j of the Jacobian perturbs the full state
//! along a direction e with P·e = ε·e_j (a unit q̃: δq = ε; a unit ṽ: δv = ε,
//! δq = −h·ε; δa = 0), steps both signs and projects the results with P.
//!
//! # What is held
//!
//! The caller puts the base simulation in its contact regime first
//! ([`Simulation::hold_contacts_in_stick`]); each perturbed step starts from a clone of
//! the base, so it sees the same adhesion of every point, and any point whose adhesion
//! after a perturbed step differs from the base step's is counted in
//! [`Linearisation::adhesion_changes`] (a non-zero count means a perturbation crossed a
//! threshold and the differences there are not derivatives). The wagon's friction
//! elements (wedges, centre bowls, side bearers) are differentiated in whatever regime
//! each is in (sticking: a spring; sliding: a constant force), with their sliders in z.

use nalgebra::DMatrix;
use railslip_core::sim::state_vector::StateVectorLayout;
use railslip_core::sim::{Simulation, StepError};

/// The finite-difference steps per kind of coordinate. Each is far below the state's own
/// scale (wagon displacements are millimetres, velocities centimetres per second, creep
/// forces kilonewtons) and far above round-off relative to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Perturbation {
    /// Displacements of the wagon, the track's modal coordinates and the sliders, m or rad.
    pub displacement: f64,
    /// Velocities, m/s or rad/s.
    pub velocity: f64,
    /// The last linear lateral creep forces, N.
    pub force_n: f64,
}

impl Perturbation {
    /// 0.1 µm, 10 µm/s, 10 mN: the default, checked by halving (tests/modes.rs).
    pub const DEFAULT: Self = Self {
        displacement: 1e-7,
        velocity: 1e-5,
        force_n: 1e-2,
    };

    /// Every step times `k`.
    pub fn scaled(self, k: f64) -> Self {
        Self {
            displacement: self.displacement * k,
            velocity: self.velocity * k,
            force_n: self.force_n * k,
        }
    }
}

/// What a coordinate of z is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coordinate {
    /// Wagon DOF k, predicted displacement.
    WagonQ(usize),
    /// Wagon DOF k, predicted velocity.
    WagonV(usize),
    /// Track modal coordinate k (flat `ModalVector` order), predicted displacement.
    TrackQ(usize),
    /// Track modal coordinate k, predicted velocity.
    TrackV(usize),
    /// Contact point k's last linear lateral creep force.
    LateralPrev(usize),
    /// Slider coordinate k.
    Slider(usize),
}

/// The ranges of z, in the order of the module docs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ReducedLayout {
    /// Wagon q̃.
    pub wagon_q: std::ops::Range<usize>,
    /// Wagon ṽ.
    pub wagon_v: std::ops::Range<usize>,
    /// Track q̃.
    pub track_q: std::ops::Range<usize>,
    /// Track ṽ.
    pub track_v: std::ops::Range<usize>,
    /// Last linear lateral creep forces.
    pub lateral_prev: std::ops::Range<usize>,
    /// Sliders.
    pub sliders: std::ops::Range<usize>,
}

impl ReducedLayout {
    /// The layout for a full state of layout `full`.
    pub fn of(full: &StateVectorLayout) -> Self {
        let w = full.wagon_q.len();
        let t = full.track_q.len();
        let (l, s) = (full.lateral_prev.len(), full.sliders.len());
        let t0 = 2 * w;
        let l0 = t0 + 2 * t;
        Self {
            wagon_q: 0..w,
            wagon_v: w..2 * w,
            track_q: t0..t0 + t,
            track_v: t0 + t..l0,
            lateral_prev: l0..l0 + l,
            sliders: l0 + l..l0 + l + s,
        }
    }

    /// Length of z.
    pub fn len(&self) -> usize {
        self.sliders.end
    }

    /// Never: z holds at least the wagon.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// What coordinate `j` is.
    pub fn coordinate(&self, j: usize) -> Coordinate {
        let at = |r: &std::ops::Range<usize>| j - r.start;
        if self.wagon_q.contains(&j) {
            Coordinate::WagonQ(at(&self.wagon_q))
        } else if self.wagon_v.contains(&j) {
            Coordinate::WagonV(at(&self.wagon_v))
        } else if self.track_q.contains(&j) {
            Coordinate::TrackQ(at(&self.track_q))
        } else if self.track_v.contains(&j) {
            Coordinate::TrackV(at(&self.track_v))
        } else if self.lateral_prev.contains(&j) {
            Coordinate::LateralPrev(at(&self.lateral_prev))
        } else {
            Coordinate::Slider(at(&self.sliders))
        }
    }
}

/// The Jacobian of the step map in the predicted coordinates, and how it was formed.
#[derive(Debug, Clone)]
pub struct Linearisation {
    /// ∂z_{n+1}/∂z_n, dimension [`ReducedLayout::len`] (mixed units: the coordinates'
    /// own).
    pub jacobian: DMatrix<f64>,
    /// The coordinates of z.
    pub layout: ReducedLayout,
    /// The time step h, s.
    pub step_s: f64,
    /// Perturbed steps after which some contact point's adhesion differed from the base
    /// step's (0 when the contact regime held throughout).
    pub adhesion_changes: usize,
}

/// The predictor P applied to a full state `x` (layout `full`), into z (layout `z`).
pub fn predicted(x: &[f64], full: &StateVectorLayout, z: &ReducedLayout, h: f64) -> Vec<f64> {
    let mut out = vec![0.0; z.len()];
    let (hq, hv) = (0.25 * h * h, 0.5 * h);
    for (q, v, a, zq, zv) in [
        (
            &full.wagon_q,
            &full.wagon_v,
            &full.wagon_a,
            &z.wagon_q,
            &z.wagon_v,
        ),
        (
            &full.track_q,
            &full.track_v,
            &full.track_a,
            &z.track_q,
            &z.track_v,
        ),
    ] {
        for k in 0..q.len() {
            let (qk, vk, ak) = (x[q.start + k], x[v.start + k], x[a.start + k]);
            out[zq.start + k] = qk + h * vk + hq * ak;
            out[zv.start + k] = vk + hv * ak;
        }
    }
    out[z.lateral_prev.clone()].copy_from_slice(&x[full.lateral_prev.clone()]);
    out[z.sliders.clone()].copy_from_slice(&x[full.sliders.clone()]);
    out
}

/// Adds to the full state `x` the direction whose prediction is `by` along z coordinate
/// `j` (module docs).
fn perturb(x: &mut [f64], full: &StateVectorLayout, c: Coordinate, by: f64, h: f64) {
    match c {
        Coordinate::WagonQ(k) => x[full.wagon_q.start + k] += by,
        Coordinate::WagonV(k) => {
            x[full.wagon_v.start + k] += by;
            x[full.wagon_q.start + k] -= h * by;
        }
        Coordinate::TrackQ(k) => x[full.track_q.start + k] += by,
        Coordinate::TrackV(k) => {
            x[full.track_v.start + k] += by;
            x[full.track_q.start + k] -= h * by;
        }
        Coordinate::LateralPrev(k) => x[full.lateral_prev.start + k] += by,
        Coordinate::Slider(k) => x[full.sliders.start + k] += by,
    }
}

/// The finite-difference step of coordinate kind `c`.
fn step_of(c: Coordinate, p: &Perturbation) -> f64 {
    match c {
        Coordinate::WagonQ(_) | Coordinate::TrackQ(_) | Coordinate::Slider(_) => p.displacement,
        Coordinate::WagonV(_) | Coordinate::TrackV(_) => p.velocity,
        Coordinate::LateralPrev(_) => p.force_n,
    }
}

/// The Jacobian of one step of `base` (module docs), by central differences with steps
/// `p`. `base` is not stepped.
///
/// # Errors
///
/// The [`StepError`] of a perturbed step that diverged.
pub fn linearise<const M: usize, const S: usize>(
    base: &Simulation<M, S>,
    p: &Perturbation,
) -> Result<Linearisation, StepError> {
    let full = Simulation::<M, S>::state_vector_layout();
    let layout = ReducedLayout::of(&full);
    let h = base.params().step_s;
    let n = layout.len();
    let mut x0 = vec![0.0; full.len()];
    // NOTE: the layout is the simulation's own, so the lengths agree.
    let _ = base.state_vector(&mut x0);
    let mut reference = base.clone();
    reference.step()?;
    let adhesion = reference.state().friction.map(|w| w.map(|s| s.adhesion));
    let mut jacobian = DMatrix::zeros(n, n);
    let mut adhesion_changes = 0;
    let mut x = x0.clone();
    let mut out = vec![0.0; full.len()];
    for j in 0..n {
        let c = layout.coordinate(j);
        let eps = step_of(c, p);
        let mut column = [Vec::new(), Vec::new()];
        for (slot, sign) in column.iter_mut().zip([1.0, -1.0]) {
            x.copy_from_slice(&x0);
            perturb(&mut x, &full, c, sign * eps, h);
            let mut sim = base.clone();
            let _ = sim.set_state_vector(&x);
            sim.step()?;
            if sim.state().friction.map(|w| w.map(|s| s.adhesion)) != adhesion {
                adhesion_changes += 1;
            }
            let _ = sim.state_vector(&mut out);
            *slot = predicted(&out, &full, &layout, h);
        }
        for (i, (a, b)) in column[0].iter().zip(column[1].iter()).enumerate() {
            jacobian[(i, j)] = (a - b) / (2.0 * eps);
        }
    }
    Ok(Linearisation {
        jacobian,
        layout,
        step_s: h,
        adhesion_changes,
    })
}

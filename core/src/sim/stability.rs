//! The step's stability check: every force the step treats explicitly, against the step.
//!
//! # Criterion
//!
//! The wagon's forces — its connection elements (springs, dampers, the friction elements'
//! pre-sliding stiffness), the Hertz contacts and the creep forces — are evaluated at the
//! Newmark predicted state and the wagon's diagonal mass M is solved explicitly. Linearised
//! about the start state, with K = −∂F/∂q and C = −∂F/∂q̇, average-acceleration Newmark with
//! the forces at the predicted state is the trapezoidal rule on
//!
//! ```text
//! M* q̈ + C q̇ + K q = 0,   M* = M − (h²/4)·K − (h/2)·C
//! ```
//!
//! (the same reading as the track's, `crate::track::newmark`), stable iff M* stays positive
//! definite: ρ = λ_max(M^{-1/2} (h²/4·K + h/2·C) M^{-1/2}) < 1. For one damper alone this
//! is h·c/m < 2, for one spring h·ω < 2.
//!
//! # Bound used
//!
//! K and C are found column by column by central differences of the step's own force
//! functions at the start state (once in `new()`), with the rails held. The terms are
//! bounded separately, so a refusal names the one that fails and the DOF it acts on:
//!
//! - the elements' ρ is bounded above by the largest Gershgorin row sum of the
//!   symmetrised, mass-scaled matrix over all 78 DOFs (it is far below the limit, so the
//!   bound's pessimism costs nothing);
//! - a wheelset's contact forces depend only on its own nine DOFs (translations, and each
//!   wheel's roll, spin and yaw), so the contacts' matrix is block-diagonal and each block's
//!   largest eigenvalue of its symmetric part is found by power iteration. The creep
//!   coupling is nearly symmetric (C23's spin–lateral term aside); the symmetric part is
//!   what the energy argument of the criterion sees.
//!
//! Both must stay below [`RATIO_LIMIT`] = ½, which leaves half the range for the
//! load-dependent Hertz stiffening and the creep coefficients' change with the contact
//! ellipse along the run. The terms:
//!
//! - [`ExplicitTerm::Elements`]: the connection elements' stiffness and damping;
//! - [`ExplicitTerm::Creep`]: the wheel–rail contact forces' dependence on the wagon's
//!   motion: Hertz stiffness, and the creep damping G·a·b·C_ij/V on the wheelsets'
//!   translations and the wheels' spin and yaw, which grows as 1/V, so it sets the lowest
//!   speed a step can run;
//! - [`ExplicitTerm::HertzOnRail`]: the Hertz stiffness against the rail's effective mass at
//!   a point (the track side; `Simulation::check_stability`).
//!
//! Since ρ of the creep term scales as h/V (its damping part dominates), the refusal also
//! gives the lowest speed at the given step.

use super::Simulation;
use super::step::{Predicted, add_wheel_forces};
use crate::Side;
use crate::wagon::assembly::element_forces;
use crate::wagon::dof::{self, DofIndex, Translation, WAGON_DOF, WheelsetId};
use crate::wagon::frames::{WagonFrames, wagon_frames};

/// The largest ρ accepted (dimensionless; ρ < 1 is the exact bound, module doc).
pub const RATIO_LIMIT: f64 = 0.5;

/// An explicitly treated force of the step, as the stability check names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum ExplicitTerm {
    /// The wagon's connection elements: springs, dampers, pre-sliding friction springs.
    Elements,
    /// The wheel–rail forces on the wagon: Hertz stiffness and creep damping.
    Creep,
    /// A wheel's Hertz stiffness against the rail's effective mass at the contact.
    HertzOnRail,
}

impl ExplicitTerm {
    /// A short name for messages.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Elements => "connection elements' stiffness and damping",
            Self::Creep => "wheel–rail creep damping and contact stiffness on the wagon",
            Self::HertzOnRail => "Hertz contact stiffness on the rail's modal mass",
        }
    }
}

/// The stability ratio of one explicit term.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TermRatio {
    /// The term.
    pub term: ExplicitTerm,
    /// ρ, dimensionless (upper bound, module doc).
    pub ratio: f64,
    /// ρ's stiffness part (h²/4·K) alone, dimensionless.
    pub stiffness_part: f64,
    /// The DOF of the largest row sum (`None` for the rail side).
    pub dof: Option<DofIndex>,
}

impl TermRatio {
    /// The largest step at which this term's ρ reaches `limit`, s, for a term measured at
    /// step `step_s`: ρ(h) = (h/h₀)²·ρ_K + (h/h₀)·ρ_C, solved for ρ(h) = limit.
    pub fn largest_step_s(&self, step_s: f64, limit: f64) -> f64 {
        let (k, c) = (
            self.stiffness_part,
            (self.ratio - self.stiffness_part).max(0.0),
        );
        // k·x² + c·x − limit = 0 for x = h/h₀, in the form without cancellation.
        let x = if k > 0.0 || c > 0.0 {
            2.0 * limit / (c + libm::sqrt(c * c + 4.0 * k * limit))
        } else {
            f64::INFINITY
        };
        x * step_s
    }
}

/// What a derivative is taken with respect to.
#[derive(Clone, Copy)]
enum Wrt {
    Displacement,
    Velocity,
}

/// Relative displacement step of the central differences, m or rad.
const DQ: f64 = 1e-9;

/// Creepage step of the central differences (the velocity step is this times the speed,
/// but at least [`DV_MIN_MPS`]). 1e-6 is deep inside Kalker's linear range of any real
/// contact (full slip needs about 1e-2 on the paper's wheels), so the derivative is the
/// linear creep damping.
const DV_PER_SPEED: f64 = 1e-6;

/// The smallest velocity step, m/s. The derivative is then the secant over ±1 µm/s: a
/// contact whose friction limit μ·N is reached within that (a near-frictionless contact,
/// or a crawl of millimetres per second) counts with the damping it can actually exert,
/// since an oscillation of the explicit damping is bounded by μ·N and one below 1 µm/s
/// moves nothing.
const DV_MIN_MPS: f64 = 1e-6;

/// The DOFs a wheelset's contacts act on: its three translations and its wheels' roll,
/// spin and yaw.
const CONTACT_DOFS: usize = 9;

/// Power iterations for a wheelset block's largest eigenvalue (fixed: the cost per
/// configuration is fixed; the Rayleigh quotient of a symmetric matrix converges fast).
const POWER_ITERATIONS: usize = 200;

impl<const MODES: usize, const SUPPORTS: usize> Simulation<MODES, SUPPORTS> {
    /// ρ of the wagon-side terms ([`ExplicitTerm::Elements`], [`ExplicitTerm::Creep`]) at
    /// the current state and step (module doc). Fixed cost: 156 + 144 force evaluations.
    pub fn explicit_ratios(&self) -> [TermRatio; 2] {
        let frames = wagon_frames(
            &self.alignment,
            &self.params.wagon.geometry,
            self.state.distance_m,
            self.state.speed_mps,
        );
        [self.elements_ratio(&frames), self.creep_ratio(&frames)]
    }

    /// The elements' ρ, bounded by the largest Gershgorin row sum over all 78 DOFs.
    fn elements_ratio(&self, frames: &WagonFrames) -> TermRatio {
        let h = self.params.step_s;
        let mut rows = [0.0; WAGON_DOF];
        let mut stiff = [0.0; WAGON_DOF];
        for j in 0..WAGON_DOF {
            let k_col = self.derivative(frames, j, Wrt::Displacement, 0.25 * h * h);
            let c_col = self.derivative(frames, j, Wrt::Velocity, 0.5 * h);
            // NOTE: |A_ij + A_ji|/2 ≤ (|A_ij| + |A_ji|)/2: half of each entry to row i and
            // half to row j bounds the symmetric part's row sums.
            for i in 0..WAGON_DOF {
                let s = libm::sqrt(self.inverse_mass[i] * self.inverse_mass[j]);
                let (k, c) = (k_col[0][i].abs() * s, c_col[0][i].abs() * s);
                rows[i] += 0.5 * (k + c);
                rows[j] += 0.5 * (k + c);
                stiff[i] += 0.5 * k;
                stiff[j] += 0.5 * k;
            }
        }
        let (mut best, mut at) = (0.0, 0);
        for (i, r) in rows.iter().enumerate() {
            if *r > best {
                (best, at) = (*r, i);
            }
        }
        TermRatio {
            term: ExplicitTerm::Elements,
            ratio: best,
            stiffness_part: stiff[at],
            dof: DofIndex::new(at),
        }
    }

    /// The contacts' ρ: the contact forces of a wheelset depend only on its own nine
    /// DOFs, so the mass-scaled matrix is block-diagonal and each 9 × 9 block's largest
    /// eigenvalue (of its symmetric part) is found exactly, by shifted power iteration.
    fn creep_ratio(&self, frames: &WagonFrames) -> TermRatio {
        let h = self.params.step_s;
        let mut worst = TermRatio {
            term: ExplicitTerm::Creep,
            ratio: 0.0,
            stiffness_part: 0.0,
            dof: None,
        };
        for w in WheelsetId::ALL {
            let dofs = contact_dofs(w);
            let mut k = [[0.0; CONTACT_DOFS]; CONTACT_DOFS];
            let mut c = [[0.0; CONTACT_DOFS]; CONTACT_DOFS];
            for (b, &j) in dofs.iter().enumerate() {
                let k_col = self.derivative(frames, j, Wrt::Displacement, 0.25 * h * h);
                let c_col = self.derivative(frames, j, Wrt::Velocity, 0.5 * h);
                for (a, &i) in dofs.iter().enumerate() {
                    let s = libm::sqrt(self.inverse_mass[i] * self.inverse_mass[j]);
                    k[a][b] = k_col[1][i] * s;
                    c[a][b] = c_col[1][i] * s;
                }
            }
            let mut both = [[0.0; CONTACT_DOFS]; CONTACT_DOFS];
            for a in 0..CONTACT_DOFS {
                for b in 0..CONTACT_DOFS {
                    both[a][b] = k[a][b] + c[a][b];
                }
            }
            let (ratio, vector) = largest_symmetric_eigen(&both);
            if ratio > worst.ratio {
                let stiffness_part = rayleigh(&k, &vector).max(0.0);
                let mut at = 0;
                for a in 1..CONTACT_DOFS {
                    if vector[a].abs() > vector[at].abs() {
                        at = a;
                    }
                }
                worst = TermRatio {
                    term: ExplicitTerm::Creep,
                    ratio,
                    stiffness_part,
                    dof: DofIndex::new(dofs[at]),
                };
            }
        }
        worst
    }

    /// −∂F/∂x_j·`scale` of both force groups ([`Self::explicit_forces`]), by central
    /// differences in the displacement or velocity of DOF `j`.
    fn derivative(
        &self,
        frames: &WagonFrames,
        j: usize,
        wrt: Wrt,
        scale: f64,
    ) -> [[f64; WAGON_DOF]; 2] {
        let (mut plus, mut minus) = (
            Predicted {
                q: self.state.q,
                v: self.state.v,
            },
            Predicted {
                q: self.state.q,
                v: self.state.v,
            },
        );
        let step = match wrt {
            Wrt::Displacement => {
                plus.q[j] += DQ;
                minus.q[j] -= DQ;
                DQ
            }
            Wrt::Velocity => {
                let dv = (DV_PER_SPEED * self.state.speed_mps).max(DV_MIN_MPS);
                plus.v[j] += dv;
                minus.v[j] -= dv;
                dv
            }
        };
        let fp = self.explicit_forces(&plus, frames);
        let fm = self.explicit_forces(&minus, frames);
        let mut out = [[0.0; WAGON_DOF]; 2];
        for t in 0..2 {
            for i in 0..WAGON_DOF {
                out[t][i] = -(fp[t][i] - fm[t][i]) / (2.0 * step) * scale;
            }
        }
        out
    }

    /// The explicitly treated forces at `p`: the connection elements' (`[0]`) and the
    /// wheel–rail contacts' (`[1]`), by the step's own functions, with the rails held at
    /// their current state. Changes nothing.
    fn explicit_forces(&self, p: &Predicted, frames: &WagonFrames) -> [[f64; WAGON_DOF]; 2] {
        let (elements, _) = element_forces(
            &self.params.wagon,
            &p.q,
            &p.v,
            &frames.offsets,
            &self.state.elements,
        );
        let mut contacts = [0.0; WAGON_DOF];
        for w in WheelsetId::ALL {
            let track_state = &frames.bodies.wheelsets[w.index()];
            let Ok(shapes) = self.track.point_shapes(track_state.s_m) else {
                continue;
            };
            let cond = self.running_conditions(track_state.curvature_per_m);
            let flexibility = self.track.point_flexibility_per_kg(&shapes);
            for side in Side::BOTH {
                let i = w.wheel(side);
                let mut friction = self.state.friction[i.index()];
                let mut lateral_prev = self.state.lateral_prev_n[i.index()];
                let f = self.wheel_contact(
                    p,
                    w,
                    side,
                    &shapes,
                    (&cond, flexibility),
                    (&mut friction, &mut lateral_prev),
                );
                add_wheel_forces(i, &f, &mut contacts);
            }
        }
        [elements, contacts]
    }
}

/// The wheelset's translations and its wheels' rotations, as DOF indices.
fn contact_dofs(w: WheelsetId) -> [usize; CONTACT_DOFS] {
    let (l, r) = (w.wheel(Side::Left), w.wheel(Side::Right));
    [
        dof::wheelset(w, Translation::X).get(),
        dof::wheelset(w, Translation::Y).get(),
        dof::wheelset(w, Translation::Z).get(),
        dof::wheel_roll(l).get(),
        dof::wheel_spin(l).get(),
        dof::wheel_yaw(l).get(),
        dof::wheel_roll(r).get(),
        dof::wheel_spin(r).get(),
        dof::wheel_yaw(r).get(),
    ]
}

/// xᵀ·sym(A)·x for a unit x.
fn rayleigh(a: &[[f64; CONTACT_DOFS]; CONTACT_DOFS], x: &[f64; CONTACT_DOFS]) -> f64 {
    let mut r = 0.0;
    for i in 0..CONTACT_DOFS {
        for j in 0..CONTACT_DOFS {
            r += x[i] * 0.5 * (a[i][j] + a[j][i]) * x[j];
        }
    }
    r
}

/// The largest eigenvalue of the symmetric part of `a`, and its unit eigenvector: power
/// iteration on sym(A) + σ·I, σ the Gershgorin bound of |λ|, so every shifted eigenvalue is
/// ≥ 0 and the dominant one is the largest; a fixed number of iterations, then the
/// Rayleigh quotient.
fn largest_symmetric_eigen(a: &[[f64; CONTACT_DOFS]; CONTACT_DOFS]) -> (f64, [f64; CONTACT_DOFS]) {
    let mut sym = [[0.0; CONTACT_DOFS]; CONTACT_DOFS];
    let mut sigma = 0.0_f64;
    for i in 0..CONTACT_DOFS {
        let mut row = 0.0;
        for j in 0..CONTACT_DOFS {
            sym[i][j] = 0.5 * (a[i][j] + a[j][i]);
            row += sym[i][j].abs();
        }
        sigma = sigma.max(row);
    }
    if sigma == 0.0 {
        return (0.0, [0.0; CONTACT_DOFS]);
    }
    // NOTE: an uneven start vector, so it is not orthogonal to the dominant one by symmetry.
    let mut x = [0.0; CONTACT_DOFS];
    for (i, xi) in x.iter_mut().enumerate() {
        *xi = 1.0 + 0.1 * i as f64;
    }
    for _ in 0..POWER_ITERATIONS {
        let mut y = [0.0; CONTACT_DOFS];
        for i in 0..CONTACT_DOFS {
            y[i] = sigma * x[i];
            for j in 0..CONTACT_DOFS {
                y[i] += sym[i][j] * x[j];
            }
        }
        let norm = libm::sqrt(y.iter().map(|v| v * v).sum::<f64>());
        if norm.is_nan() || norm <= 0.0 {
            break;
        }
        for (xi, yi) in x.iter_mut().zip(y.iter()) {
            *xi = yi / norm;
        }
    }
    (rayleigh(&sym, &x), x)
}

//! The simulation's continuous state as one flat vector, and a way to hold every wheel–rail
//! contact in stick: what a linearisation about a running state needs (the host's
//! `railslip modes` differentiates [`Simulation::step`] with them).
//!
//! # Layout
//!
//! [`StateVectorLayout`] gives the ranges, in this order:
//!
//! | part | length | unit |
//! |---|---|---|
//! | wagon displacements q (DOF order of `crate::wagon::dof`) | 78 | m, rad |
//! | wagon velocities v | 78 | m/s, rad/s |
//! | wagon accelerations a (the Newmark predictor's aₙ) | 78 | m/s², rad/s² |
//! | track modal displacements (`ModalVector` flat order: rail, field, mode) | 10·MODES | m, rad |
//! | track modal velocities | 10·MODES | m/s, rad/s |
//! | track modal accelerations | 10·MODES | m/s², rad/s² |
//! | each contact point's last linear lateral creep force (wheel 1L tread, 1L flange, 1R …) | 16 | N |
//! | the wagon's friction sliders (wedge columns, centre-bowl points, side-bearer caps, each `[u, v]`) | 40 | m |
//!
//! Not in the vector: the discrete state (each contact point's adhesion, the friction
//! law, the pause flag), the station and step counter, and the track window's position.
//! Writing a vector changes only the continuous state, so a write followed by a step is a
//! step from that state at the same station.

use super::Simulation;
use crate::contact::stick_slip::{Adhesion, FrictionLaw};
use crate::track::ModalVector;
use crate::wagon::assembly::WEDGES;
use crate::wagon::dof::WAGON_DOF;

/// Contact points whose last linear lateral force is state: 8 wheels × (tread, flange).
const CONTACT_POINTS: usize = 16;

/// Friction sliders of the wagon, each with two coordinates: 8 wedge columns, 2 centre
/// bowls × 4 points, 2 bolsters × 2 side-bearer caps.
const SLIDERS: usize = WEDGES + 2 * 4 + 2 * 2;

/// Where each part of the state sits in the flat vector (ranges of indices).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StateVectorLayout {
    /// Wagon displacements, m or rad.
    pub wagon_q: core::ops::Range<usize>,
    /// Wagon velocities, m/s or rad/s.
    pub wagon_v: core::ops::Range<usize>,
    /// Wagon accelerations, m/s² or rad/s².
    pub wagon_a: core::ops::Range<usize>,
    /// Track modal displacements, m or rad.
    pub track_q: core::ops::Range<usize>,
    /// Track modal velocities, m/s or rad/s.
    pub track_v: core::ops::Range<usize>,
    /// Track modal accelerations, m/s² or rad/s².
    pub track_a: core::ops::Range<usize>,
    /// Each contact point's last linear lateral creep force, N (the reference of the
    /// implicit rail coupling of `crate::contact::wheel`).
    pub lateral_prev: core::ops::Range<usize>,
    /// The friction elements' slider positions, m.
    pub sliders: core::ops::Range<usize>,
}

impl StateVectorLayout {
    /// The layout of a simulation with `modes` modes per rail field.
    pub const fn new(modes: usize) -> Self {
        let track = ModalVector::<1>::LEN * modes;
        let w = WAGON_DOF;
        let t0 = 3 * w;
        let l0 = t0 + 3 * track;
        let s0 = l0 + CONTACT_POINTS;
        Self {
            wagon_q: 0..w,
            wagon_v: w..2 * w,
            wagon_a: 2 * w..3 * w,
            track_q: t0..t0 + track,
            track_v: t0 + track..t0 + 2 * track,
            track_a: t0 + 2 * track..t0 + 3 * track,
            lateral_prev: l0..s0,
            sliders: s0..s0 + 2 * SLIDERS,
        }
    }

    /// Length of the whole vector.
    pub const fn len(&self) -> usize {
        self.sliders.end
    }

    /// Always false: the vector holds at least the wagon.
    pub const fn is_empty(&self) -> bool {
        false
    }
}

/// How [`Simulation::hold_contacts_in_stick`] treats the creep law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StickHold {
    /// Every point sticks with the law in force: Kalker's linear forces saturated by
    /// Johnson–Vermeulen at μs (the tangent of that curve near saturation is small).
    Saturated,
    /// Every point sticks with Kalker's linear forces unsaturated: the friction law is
    /// replaced by μs = μk = `mu` (dimensionless), chosen so large that the
    /// Johnson–Vermeulen factor differs from 1 by |F_lin|/(3 μ N), and no point reaches
    /// saturation.
    Linear {
        /// The friction coefficient that stands for "unbounded", dimensionless.
        mu: f64,
    },
}

impl<const MODES: usize, const SUPPORTS: usize> Simulation<MODES, SUPPORTS> {
    /// The layout of [`Self::state_vector`].
    pub const fn state_vector_layout() -> StateVectorLayout {
        StateVectorLayout::new(MODES)
    }

    /// Writes the continuous state into `out` (layout in the module docs).
    ///
    /// ```
    /// use railslip_core::sim::PaperSim;
    ///
    /// // 32 modes: 3 × 78 wagon values, 3 × 320 track values, 16 forces, 40 sliders.
    /// let layout = PaperSim::state_vector_layout();
    /// assert_eq!(layout.len(), 3 * 78 + 3 * 320 + 16 + 40);
    /// assert_eq!(layout.track_q, 234..554);
    /// ```
    ///
    /// # Errors
    ///
    /// The expected length, when `out` has another.
    pub fn state_vector(&self, out: &mut [f64]) -> Result<(), usize> {
        let l = Self::state_vector_layout();
        if out.len() != l.len() {
            return Err(l.len());
        }
        let s = &self.state;
        out[l.wagon_q].copy_from_slice(&s.q);
        out[l.wagon_v].copy_from_slice(&s.v);
        out[l.wagon_a].copy_from_slice(&s.a);
        let t = self.track.state();
        for (range, v) in [
            (l.track_q, &t.displacement),
            (l.track_v, &t.velocity),
            (l.track_a, &t.acceleration),
        ] {
            for (o, x) in out[range]
                .iter_mut()
                .zip(v.values.iter().flatten().flatten())
            {
                *o = *x;
            }
        }
        for (o, x) in out[l.lateral_prev]
            .iter_mut()
            .zip(s.lateral_prev_n.iter().flatten())
        {
            *o = *x;
        }
        for (o, x) in out[l.sliders].iter_mut().zip(sliders(&s.elements)) {
            *o = x;
        }
        Ok(())
    }

    /// Sets the continuous state from `x` (layout in the module docs); the discrete state,
    /// station, counters and window stay. A fault is not cleared.
    ///
    /// # Errors
    ///
    /// The expected length, when `x` has another; nothing is changed then.
    pub fn set_state_vector(&mut self, x: &[f64]) -> Result<(), usize> {
        let l = Self::state_vector_layout();
        if x.len() != l.len() {
            return Err(l.len());
        }
        let s = &mut self.state;
        s.q.copy_from_slice(&x[l.wagon_q]);
        s.v.copy_from_slice(&x[l.wagon_v]);
        s.a.copy_from_slice(&x[l.wagon_a]);
        let t = self.track.state_mut();
        for (range, v) in [
            (l.track_q, &mut t.displacement),
            (l.track_v, &mut t.velocity),
            (l.track_a, &mut t.acceleration),
        ] {
            for (o, xi) in v.values.iter_mut().flatten().flatten().zip(x[range].iter()) {
                *o = *xi;
            }
        }
        for (o, xi) in s
            .lateral_prev_n
            .iter_mut()
            .flatten()
            .zip(x[l.lateral_prev].iter())
        {
            *o = *xi;
        }
        let e = &mut s.elements;
        let slots = e
            .wedges
            .iter_mut()
            .map(|w| &mut w.column)
            .chain(e.centre_bowls.iter_mut().flat_map(|b| b.points.iter_mut()))
            .chain(e.side_bearers.iter_mut().flat_map(|b| b.bearers.iter_mut()));
        for (slot, pair) in slots.zip(x[l.sliders].chunks_exact(2)) {
            slot.slider_m = [pair[0], pair[1]];
        }
        Ok(())
    }

    /// Puts every wheel–rail contact point in stick and, with [`StickHold::Linear`],
    /// replaces the friction law so that none can saturate: the contact regime in which one
    /// step is a smooth function of the state, so finite differences of [`Self::step`]
    /// give its Jacobian. The run's own friction law is lost; this is for linearisation
    /// copies, not for a run that continues.
    pub fn hold_contacts_in_stick(&mut self, hold: StickHold) {
        for point in self.state.friction.iter_mut().flatten() {
            point.adhesion = Adhesion::Stick;
        }
        if let StickHold::Linear { mu } = hold {
            self.state.law = FrictionLaw::StickSlip {
                mu_static: mu,
                mu_kinetic: mu,
            };
        }
    }
}

/// The sliders' coordinates in layout order.
fn sliders(e: &crate::wagon::assembly::ElementState) -> impl Iterator<Item = f64> + '_ {
    e.wedges
        .iter()
        .map(|w| &w.column)
        .chain(e.centre_bowls.iter().flat_map(|b| b.points.iter()))
        .chain(e.side_bearers.iter().flat_map(|b| b.bearers.iter()))
        .flat_map(|p| p.slider_m)
}

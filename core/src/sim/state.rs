//! Everything that evolves: what `state_hash()` hashes and a snapshot writes.
//!
//! The track's modal state lives inside the [`ModalTrack`](crate::track::ModalTrack); this
//! struct holds the wagon's side and the run's counters. The hashing of all three parts
//! (this state, the track's, the fault) is here, in one fixed order.

use super::error::{Divergence, StepError};
use super::hash::StateHasher;
use crate::contact::stick_slip::{Adhesion, FrictionLaw, StickSlipState};
use crate::track::TrackState;
use crate::wagon::assembly::ElementState;
use crate::wagon::dof::WAGON_DOF;

/// The wagon's dynamic state and the run's counters.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct State {
    /// Wagon displacements from static equilibrium, DOF order (m, rad).
    #[cfg_attr(feature = "serde", serde(with = "serde_dofs"))]
    pub q: [f64; WAGON_DOF],
    /// Their velocities (m/s, rad/s).
    #[cfg_attr(feature = "serde", serde(with = "serde_dofs"))]
    pub v: [f64; WAGON_DOF],
    /// Their accelerations (m/s², rad/s²): the Newmark predictor's aₙ.
    #[cfg_attr(feature = "serde", serde(with = "serde_dofs"))]
    pub a: [f64; WAGON_DOF],
    /// Every wagon friction element's slider.
    pub elements: ElementState,
    /// Each wheel's tread and flange point stick–slip state.
    pub friction: [[StickSlipState; 2]; 8],
    /// Each point's linear lateral creep force of the last step, N: the reference of the
    /// implicit rail coupling (`crate::contact::wheel`).
    pub lateral_prev_n: [[f64; 2]; 8],
    /// The friction law in force (commands change it).
    pub law: FrictionLaw,
    /// Running speed in force, m/s.
    pub speed_mps: f64,
    /// Station of the car body's centre, m.
    pub distance_m: f64,
    /// Steps taken.
    pub step: u64,
    /// Whether `step()` is paused.
    pub paused: bool,
}

impl State {
    /// Feeds every variable, in a fixed order, to `h`.
    pub fn hash_into(&self, h: &mut StateHasher) {
        h.write_f64s(&self.q);
        h.write_f64s(&self.v);
        h.write_f64s(&self.a);
        hash_elements(&self.elements, h);
        for wheel in &self.friction {
            for s in wheel {
                h.write_bytes(&[match s.adhesion {
                    Adhesion::Stick => 0,
                    Adhesion::Slip => 1,
                }]);
            }
        }
        for wheel in &self.lateral_prev_n {
            h.write_f64s(wheel);
        }
        match self.law {
            FrictionLaw::StickSlip {
                mu_static,
                mu_kinetic,
            } => {
                h.write_bytes(&[0]);
                h.write_f64s(&[mu_static, mu_kinetic]);
            }
            FrictionLaw::FallingFriction {
                mu_static,
                mu_kinetic,
                decay_s_per_m,
            } => {
                h.write_bytes(&[1]);
                h.write_f64s(&[mu_static, mu_kinetic, decay_s_per_m]);
            }
        }
        h.write_f64(self.speed_mps);
        h.write_f64(self.distance_m);
        h.write_u64(self.step);
        h.write_bytes(&[u8::from(self.paused)]);
    }
}

/// Feeds the track's modal state (q, q̇, q̈ in storage order), window start and jump count.
pub(super) fn hash_track<const MODES: usize>(t: &TrackState<MODES>, h: &mut StateHasher) {
    for v in [&t.displacement, &t.velocity, &t.acceleration] {
        for field in v.values.iter().flatten() {
            h.write_f64s(field);
        }
    }
    h.write_f64(t.window_start_m);
    h.write_u64(u64::from(t.jumps));
}

/// Feeds the fault: a 0 byte for none; else 1, the step, a tag per divergence kind and its
/// fields. The tags are fixed here, not taken from the enum's layout, so reordering the
/// enum does not change hashes.
pub(super) fn hash_fault(fault: Option<&StepError>, h: &mut StateHasher) {
    let Some(e) = fault else {
        h.write_bytes(&[0]);
        return;
    };
    h.write_bytes(&[1]);
    h.write_u64(e.step);
    match e.divergence {
        Divergence::WagonState { dof } => h.write_bytes(&[0, dof]),
        Divergence::NormalForce { wheel } => h.write_bytes(&[1, wheel.index() as u8]),
        Divergence::Penetration {
            wheel,
            penetration_m,
        } => {
            h.write_bytes(&[2, wheel.index() as u8]);
            h.write_f64(penetration_m);
        }
        Divergence::TrackState => h.write_bytes(&[3]),
        Divergence::OutsideWindow { wheel } => h.write_bytes(&[4, wheel.index() as u8]),
    }
}

/// The friction sliders' positions, in a fixed order.
fn hash_elements(e: &ElementState, h: &mut StateHasher) {
    // NOTE: field by field, so the order is explicit and survives a reordering of structs.
    for w in &e.wedges {
        h.write_f64s(&w.column.slider_m);
    }
    for b in &e.centre_bowls {
        for p in &b.points {
            h.write_f64s(&p.slider_m);
        }
    }
    for s in &e.side_bearers {
        for c in &s.bearers {
            h.write_f64s(&c.slider_m);
        }
    }
}

#[cfg(feature = "serde")]
mod serde_dofs {
    //! serde supports arrays up to 32; the 78 DOFs go as a sequence.
    use serde::de::{Error, SeqAccess, Visitor};
    use serde::ser::SerializeTuple;
    use serde::{Deserializer, Serializer};

    use crate::wagon::dof::WAGON_DOF;

    pub fn serialize<S: Serializer>(v: &[f64; WAGON_DOF], s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(WAGON_DOF)?;
        for x in v {
            t.serialize_element(x)?;
        }
        t.end()
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; WAGON_DOF], D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = [f64; WAGON_DOF];
            fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(f, "{WAGON_DOF} numbers")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
                let mut out = [0.0; WAGON_DOF];
                for (i, slot) in out.iter_mut().enumerate() {
                    *slot = seq
                        .next_element()?
                        .ok_or_else(|| A::Error::invalid_length(i, &self))?;
                }
                Ok(out)
            }
        }
        d.deserialize_tuple(WAGON_DOF, V)
    }
}

//! The mechanical energy of the coupled wagon–track system, J: the energy balance that
//! checks the integrator and the friction elements.
//!
//! # What is counted
//!
//! | part | formula | source |
//! |---|---|---|
//! | wagon kinetic | `½Σ m_k v_k²` over the 78 DOFs (diagonal mass) | `wagon::body_loads::mass_diagonal` |
//! | wagon elastic | every connection element's stored energy | `wagon::assembly::element_energy_j` |
//! | body loads | `−Σ Q_k q_k`, gravity and the curve's centrifugal load | `wagon::body_loads::body_loads` |
//! | contact | `Σ (2/5)·N·δ` over the Hertz points | Hertz, `N = (δ/G)^{3/2}` |
//! | track | the rails' kinetic and strain energy, supports included | `track::ModalTrack::energy` |
//!
//! All at the state after the last step (not the predicted one), with the wheels' contacts
//! re-evaluated there. Potentials are from the nominal position and undeflected rails, so
//! the total is negative at the static equilibrium (the wagon has sunk under gravity); only
//! its changes matter.
//!
//! # When it is conserved
//!
//! The body-load potential is exact while the loads do not change along the alignment
//! (straight track, or the body of an arc); on a transition the alignment does work on the
//! wagon. The wheels' spin about the axle is counted by its perturbation `β̇` only: the
//! nominal spin `V/r₀` is the running speed's, and the longitudinal creep forces that
//! drive the wheels are work done by whatever keeps the speed constant. With damping and
//! friction off and the wagon at rest on straight track, the parts above exchange energy
//! and their sum changes only by the integrator's error, which is of second order in h
//! (tests/tests/energy.rs); friction elements can only take energy out.
//!
//! Not conservative by construction, and so not balanced here: the moving load's work on
//! the rails at speed V (a wheel's force times `V·∂w/∂x` at the contact), the creep forces,
//! and the small non-potential part of the contact's moments: they use the contact
//! point's own levers `b_p` and `r_p`, the penetration and the lookup the nominal `b₀` and
//! `r₀` (0.15 % of a free vibration's energy in the test, the same at every h).

use super::Simulation;
use super::step::Predicted;
use crate::Side;
use crate::wagon::assembly::element_energy_j;
use crate::wagon::body_loads::{body_loads, mass_diagonal};
use crate::wagon::dof::{WAGON_DOF, WheelsetId};
use crate::wagon::frames::{WagonFrames, wagon_frames};

/// The coupled system's mechanical energy at one instant, J, by part: wagon kinetic (½Σmv²
/// over the 78 DOFs), the elements' elastic energy, the body loads' potential (gravity and
/// centrifugal, −Σ Q·q, exact while they do not change along the alignment), the wheels'
/// Hertz energy (Σ (2/5)·N·δ) and the rails' kinetic and strain energy. Potentials are
/// from the nominal position and undeflected rails, so only changes matter.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Energy {
    /// Kinetic energy of the wagon's 78 DOFs, J.
    pub wagon_kinetic_j: f64,
    /// Elastic energy stored in the wagon's connection elements (springs, pre-sliding
    /// springs of the friction contacts, flexible axles), J; zero at nominal.
    pub wagon_elastic_j: f64,
    /// Potential of the body loads (gravity, centrifugal), `−Σ Q·q`, J; zero at nominal.
    pub body_load_j: f64,
    /// Elastic energy of the wheel–rail Hertz contacts, J.
    pub contact_j: f64,
    /// Kinetic energy of the rails, J.
    pub track_kinetic_j: f64,
    /// Strain energy of the rails and their supports, J; zero undeflected.
    pub track_strain_j: f64,
}

impl Energy {
    /// The sum of the parts, J.
    pub fn total_j(&self) -> f64 {
        self.wagon_kinetic_j
            + self.wagon_elastic_j
            + self.body_load_j
            + self.contact_j
            + self.track_kinetic_j
            + self.track_strain_j
    }
}

impl<const MODES: usize, const SUPPORTS: usize> Simulation<MODES, SUPPORTS> {
    /// The mechanical energy now, by part ([`Energy`], whose docs say what it counts; it
    /// is conserved in free vibration without damping or friction on straight track, to
    /// second order in h, tests/tests/energy.rs). A diagnostic, O(SUPPORTS·MODES) and a contact
    /// evaluation per wheel: not for every step of a real-time run. Changes nothing. After
    /// a [fault](Self::fault) that left a wheel outside the track window, `contact_j` is NaN.
    pub fn energy(&self) -> Energy {
        let wagon = &self.params.wagon;
        let s = &self.state;
        let frames = wagon_frames(&self.alignment, &wagon.geometry, s.distance_m, s.speed_mps);
        let mass = mass_diagonal(wagon);
        let body = body_loads(wagon, &frames.bodies);
        let (mut kinetic, mut body_load) = (0.0, 0.0);
        for k in 0..WAGON_DOF {
            kinetic += 0.5 * mass[k] * s.v[k] * s.v[k];
            body_load -= body[k] * s.q[k];
        }
        let track = self.track.energy();
        Energy {
            wagon_kinetic_j: kinetic,
            wagon_elastic_j: element_energy_j(wagon, &s.q, &frames.offsets, &s.elements),
            body_load_j: body_load,
            contact_j: self.contact_energy_j(&frames),
            track_kinetic_j: track.kinetic_j,
            track_strain_j: track.strain_j,
        }
    }

    /// The Hertz energy of all wheels at the current state, the contacts evaluated as the
    /// step evaluates them but on copies of their friction state.
    fn contact_energy_j(&self, frames: &WagonFrames) -> f64 {
        let current = Predicted {
            q: self.state.q,
            v: self.state.v,
        };
        let mut energy = 0.0;
        for w in WheelsetId::ALL {
            let station = &frames.bodies.wheelsets[w.index()];
            let Ok(shapes) = self.track.point_shapes(station.s_m) else {
                return f64::NAN;
            };
            let cond = self.running_conditions(station.curvature_per_m);
            let flexibility = self.track.point_flexibility_per_kg(&shapes);
            for side in Side::BOTH {
                let i = w.wheel(side).index();
                let (mut friction, mut lateral_prev) =
                    (self.state.friction[i], self.state.lateral_prev_n[i]);
                let f = self.wheel_contact(
                    &current,
                    w,
                    side,
                    &shapes,
                    (&cond, flexibility),
                    (&mut friction, &mut lateral_prev),
                );
                energy += f.hertz_energy_j;
            }
        }
        energy
    }
}

//! Matrix-free products with the track's modal mass, stiffness and damping, and its
//! energies. Not on the step path: for the host's analyses (which assemble dense matrices
//! and check them against these), for setting initial conditions and for tests.

use super::{LAT, ModalTrack, PITCH, TORS, VERT, YAW};
use crate::numerics::newmark::{BETA, GAMMA};
use crate::track::modal_track::TrackEnergy;
use crate::track::modes::{scatter, series_sum};
use crate::track::state::{ModalVector, RAILS};

impl<const MODES: usize, const SUPPORTS: usize> ModalTrack<MODES, SUPPORTS> {
    /// out = M·x (modal mass, diagonal). O(MODES) per field.
    pub fn apply_mass(&self, x: &ModalVector<MODES>, out: &mut ModalVector<MODES>) {
        for (xr, or) in x.values.iter().zip(out.values.iter_mut()) {
            for n in 0..MODES {
                let (v, l, t) = (&self.vertical, &self.lateral, &self.torsion);
                or[VERT][n] = v.mass_kg[n] * xr[VERT][n];
                or[PITCH][n] = v.inertia_kg_m2[n] * xr[PITCH][n];
                or[LAT][n] = l.mass_kg[n] * xr[LAT][n];
                or[YAW][n] = l.inertia_kg_m2[n] * xr[YAW][n];
                or[TORS][n] = t.inertia_kg_m2[n] * xr[TORS][n];
            }
        }
    }

    /// out = K_beam·x (the rails' own stiffness, 2 × 2 blocks per mode). O(MODES) per field.
    pub fn apply_beam_stiffness(&self, x: &ModalVector<MODES>, out: &mut ModalVector<MODES>) {
        for (xr, or) in x.values.iter().zip(out.values.iter_mut()) {
            for n in 0..MODES {
                for (b, d, rot) in [
                    (self.vertical.block(n), VERT, PITCH),
                    (self.lateral.block(n), LAT, YAW),
                ] {
                    let (x1, x2) = (xr[d][n], xr[rot][n]);
                    or[d][n] = b.stiffness_dd_n_per_m * x1 + b.stiffness_dr_n_per_rad * x2;
                    or[rot][n] = b.stiffness_dr_n_per_rad * x1 + b.stiffness_rr_n_m_per_rad * x2;
                }
                or[TORS][n] = self.torsion.stiffness_n_m_per_rad[n] * xr[TORS][n];
            }
        }
    }

    /// out = K_support·x = Φᵀ k Φ x (matrix-free, O(SUPPORTS·MODES)).
    pub fn apply_support_stiffness(&self, x: &ModalVector<MODES>, out: &mut ModalVector<MODES>) {
        let s = self.support;
        self.apply_support(
            x,
            out,
            [
                s.vertical_stiffness_n_per_m,
                s.lateral_stiffness_n_per_m,
                s.roll_stiffness_n_m_per_rad,
            ],
        );
    }

    /// out = C_support·x = Φᵀ c Φ x (matrix-free, O(SUPPORTS·MODES)).
    pub fn apply_support_damping(&self, x: &ModalVector<MODES>, out: &mut ModalVector<MODES>) {
        let s = self.support;
        self.apply_support(
            x,
            out,
            [
                s.vertical_damping_n_s_per_m,
                s.lateral_damping_n_s_per_m,
                s.roll_damping_n_m_s_per_rad,
            ],
        );
    }

    /// out = (α·K_beam + C_support)·x: the whole damping matrix (rail and supports).
    pub fn apply_damping(&self, x: &ModalVector<MODES>, out: &mut ModalVector<MODES>) {
        let mut support = ModalVector::ZERO;
        self.apply_beam_stiffness(x, out);
        let alpha = self.params.rail.stiffness_damping_s;
        for o in out.values.iter_mut().flatten().flatten() {
            *o *= alpha;
        }
        self.apply_support_damping(x, &mut support);
        add_into(out, &support);
    }

    /// out = (K_beam + K_support)·x.
    pub fn apply_stiffness(&self, x: &ModalVector<MODES>, out: &mut ModalVector<MODES>) {
        let mut support = ModalVector::ZERO;
        self.apply_beam_stiffness(x, out);
        self.apply_support_stiffness(x, &mut support);
        add_into(out, &support);
    }

    /// out = Φᵀ·D·Φ·x with the per-seat coefficients `[vertical, lateral, roll]`.
    fn apply_support(&self, x: &ModalVector<MODES>, out: &mut ModalVector<MODES>, k: [f64; 3]) {
        *out = ModalVector::ZERO;
        let e = self.params.rail.foot_offset_m;
        for phi in self.shapes.iter() {
            for (xr, or) in x.values.iter().zip(out.values.iter_mut()) {
                let w = series_sum(&xr[VERT], phi);
                let y = series_sum(&xr[LAT], phi);
                let t = series_sum(&xr[TORS], phi);
                let fz = k[0] * w;
                let fy = k[1] * (y - e * t);
                let mx = k[2] * t - e * fy;
                scatter(&mut or[VERT], phi, fz);
                scatter(&mut or[LAT], phi, fy);
                scatter(&mut or[TORS], phi, mx);
            }
        }
    }

    /// Sets q̈ from the equations of motion at the current state and accumulated load,
    /// M q̈ = Q − K q − C q̇, so that stepping can start from a state set by hand.
    pub fn settle_acceleration(&mut self) {
        let mut kq = ModalVector::ZERO;
        let mut cv = ModalVector::ZERO;
        self.apply_stiffness(&self.state.displacement, &mut kq);
        self.apply_damping(&self.state.velocity, &mut cv);
        for r in 0..RAILS {
            for n in 0..MODES {
                let masses = [
                    (LAT, self.lateral.mass_kg[n]),
                    (VERT, self.vertical.mass_kg[n]),
                    (PITCH, self.vertical.inertia_kg_m2[n]),
                    (YAW, self.lateral.inertia_kg_m2[n]),
                    (TORS, self.torsion.inertia_kg_m2[n]),
                ];
                for (fi, m) in masses {
                    self.state.acceleration.values[r][fi][n] =
                        (self.load.values[r][fi][n] - kq.values[r][fi][n] - cv.values[r][fi][n])
                            / m;
                }
            }
        }
    }

    /// Kinetic, strain and Newmark-invariant energy of the current state, J
    /// ([`TrackEnergy`]). O(SUPPORTS·MODES); not for the step path.
    pub fn energy(&self) -> TrackEnergy {
        let st = &self.state;
        let mut tmp = ModalVector::ZERO;
        self.apply_mass(&st.velocity, &mut tmp);
        let kinetic_j = 0.5 * st.velocity.dot(&tmp);
        self.apply_stiffness(&st.displacement, &mut tmp);
        let strain_j = 0.5 * st.displacement.dot(&tmp);
        self.apply_support_stiffness(&st.velocity, &mut tmp);
        let vkv = st.velocity.dot(&tmp);
        self.apply_support_damping(&st.velocity, &mut tmp);
        let vcv = st.velocity.dot(&tmp);
        let h = self.time_step_s;
        let correction = 0.5 * (BETA * h * h * vkv + GAMMA * h * vcv);
        TrackEnergy {
            kinetic_j,
            strain_j,
            newmark_j: kinetic_j - correction + strain_j,
        }
    }
}

fn add_into<const MODES: usize>(out: &mut ModalVector<MODES>, other: &ModalVector<MODES>) {
    for (or, xr) in out.values.iter_mut().zip(other.values.iter()) {
        for (of, xf) in or.iter_mut().zip(xr.iter()) {
            for (o, x) in of.iter_mut().zip(xf.iter()) {
                *o += x;
            }
        }
    }
}

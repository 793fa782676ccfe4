//! [`TrackModel`]: the modal track's matrices, copied out of a core [`ModalTrack`] into
//! dynamically sized nalgebra matrices, one bending plane of one rail at a time.
//!
//! # Coordinates
//!
//! The rails are identical and, in a one-layer track, uncoupled, so one rail suffices.
//! Vertical and lateral are uncoupled too (the supports couple lateral bending only with
//! torsion), giving two groups:
//!
//! - [`Direction::Vertical`]: `[w₁ … w_M, θy₁ … θy_M]`, 2M coordinates;
//! - [`Direction::Lateral`]: `[v₁ … v_M, θz₁ … θz_M, θx₁ … θx_M]`, 3M coordinates.
//!
//! The support is written as U·Z·Uᵀ with one column of U per local support coordinate and
//! Z diagonal: vertical w(xⱼ) with k_v; lateral foot v(xⱼ) − e_foot·θx(xⱼ) with k_l; roll
//! θx(xⱼ) with k_r. That is exactly Φᵀ·k·Φ of core, as the tests check against core's
//! matrix-free products.

use nalgebra::{DMatrix, DVector};
use railslip_core::track::modes::Harmonics;
use railslip_core::track::{
    BendingMode, ModalTrack, Plane, RailSection, SupportEquivalent, TorsionMode,
};

/// Which group of one rail's coordinates an analysis uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Vertical bending (w, θy); load and response: vertical, at the shear centre.
    Vertical,
    /// Lateral bending and torsion (v, θz, θx); load and response: lateral, at the rail
    /// head (v + e_head·θx).
    Lateral,
}

impl Direction {
    /// Coordinates per mode in this group.
    pub fn per_mode(self) -> usize {
        match self {
            Direction::Vertical => 2,
            Direction::Lateral => 3,
        }
    }
}

/// Stiffness or damping of the supports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coefficient {
    /// k: N/m, N m/rad.
    Stiffness,
    /// c: N s/m, N m s/rad.
    Damping,
}

/// One rail's modal matrices, sized at run time.
#[derive(Debug, Clone)]
pub struct TrackModel {
    /// Modes per field, n_m.
    pub modes: usize,
    /// Sleeper bays in the window.
    pub bays: usize,
    /// Window length, m.
    pub window_m: f64,
    /// Sleeper spacing, m.
    pub spacing_m: f64,
    /// The rail section.
    pub rail: RailSection,
    /// The one-layer support per rail seat.
    pub support: SupportEquivalent,
    /// Vertical bending blocks, mode 1 first.
    pub vertical: Vec<BendingMode>,
    /// Lateral bending blocks.
    pub lateral: Vec<BendingMode>,
    /// Torsion blocks.
    pub torsion: Vec<TorsionMode>,
    /// Φ, the sine modes at the sleepers: (sleepers × modes).
    pub shapes: DMatrix<f64>,
}

impl TrackModel {
    /// Copies the structure out of a core track.
    pub fn from_track<const MODES: usize, const SUPPORTS: usize>(
        track: &ModalTrack<MODES, SUPPORTS>,
    ) -> Self {
        let get = |plane| {
            (0..MODES)
                .filter_map(|i| track.bending_mode(plane, i))
                .collect::<Vec<_>>()
        };
        let shapes = track.sleeper_shapes();
        Self {
            modes: MODES,
            bays: SUPPORTS + 1,
            window_m: track.window_length_m(),
            spacing_m: track.params().sleeper_spacing_m,
            rail: track.params().rail,
            support: *track.support_equivalent(),
            vertical: get(Plane::Vertical),
            lateral: get(Plane::Lateral),
            torsion: (0..MODES).filter_map(|i| track.torsion_mode(i)).collect(),
            shapes: DMatrix::from_fn(SUPPORTS, MODES, |j, n| shapes[j][n]),
        }
    }

    /// Number of sleepers in the window.
    pub fn sleepers(&self) -> usize {
        self.shapes.nrows()
    }

    /// Coordinates in `dir`'s group.
    pub fn dof(&self, dir: Direction) -> usize {
        dir.per_mode() * self.modes
    }

    /// The diagonal modal mass of the group (kg, kg m²).
    pub fn mass(&self, dir: Direction) -> DVector<f64> {
        let m = self.modes;
        let mut out = DVector::zeros(self.dof(dir));
        let blocks = self.blocks(dir);
        for n in 0..m {
            out[n] = blocks[n].mass_kg;
            out[m + n] = blocks[n].inertia_kg_m2;
            if dir == Direction::Lateral {
                out[2 * m + n] = self.torsion[n].inertia_kg_m2;
            }
        }
        out
    }

    /// The beam stiffness of the group: 2 × 2 blocks per mode (plus torsion).
    pub fn beam_stiffness(&self, dir: Direction) -> DMatrix<f64> {
        let m = self.modes;
        let mut k = DMatrix::zeros(self.dof(dir), self.dof(dir));
        let blocks = self.blocks(dir);
        for n in 0..m {
            let b = &blocks[n];
            k[(n, n)] = b.stiffness_dd_n_per_m;
            k[(n, m + n)] = b.stiffness_dr_n_per_rad;
            k[(m + n, n)] = b.stiffness_dr_n_per_rad;
            k[(m + n, m + n)] = b.stiffness_rr_n_m_per_rad;
            if dir == Direction::Lateral {
                k[(2 * m + n, 2 * m + n)] = self.torsion[n].stiffness_n_m_per_rad;
            }
        }
        k
    }

    /// U: one column per local support coordinate (module doc), (dof × locals).
    pub fn support_basis(&self, dir: Direction) -> DMatrix<f64> {
        let (m, s) = (self.modes, self.sleepers());
        let e = self.rail.foot_offset_m;
        match dir {
            Direction::Vertical => {
                let mut u = DMatrix::zeros(self.dof(dir), s);
                for j in 0..s {
                    for n in 0..m {
                        u[(n, j)] = self.shapes[(j, n)];
                    }
                }
                u
            }
            Direction::Lateral => {
                let mut u = DMatrix::zeros(self.dof(dir), 2 * s);
                for j in 0..s {
                    for n in 0..m {
                        let p = self.shapes[(j, n)];
                        u[(n, 2 * j)] = p;
                        u[(2 * m + n, 2 * j)] = -e * p;
                        u[(2 * m + n, 2 * j + 1)] = p;
                    }
                }
                u
            }
        }
    }

    /// The diagonal Z of the local support coordinates (k or c per column of U).
    pub fn support_local(&self, dir: Direction, which: Coefficient) -> DVector<f64> {
        let sup = &self.support;
        let (kv, kl, kr) = match which {
            Coefficient::Stiffness => (
                sup.vertical_stiffness_n_per_m,
                sup.lateral_stiffness_n_per_m,
                sup.roll_stiffness_n_m_per_rad,
            ),
            Coefficient::Damping => (
                sup.vertical_damping_n_s_per_m,
                sup.lateral_damping_n_s_per_m,
                sup.roll_damping_n_m_s_per_rad,
            ),
        };
        let s = self.sleepers();
        match dir {
            Direction::Vertical => DVector::from_element(s, kv),
            Direction::Lateral => DVector::from_fn(2 * s, |i, _| if i % 2 == 0 { kl } else { kr }),
        }
    }

    /// The support matrix U·Z·Uᵀ of the group.
    pub fn support_matrix(&self, dir: Direction, which: Coefficient) -> DMatrix<f64> {
        let u = self.support_basis(dir);
        let z = self.support_local(dir, which);
        let uz = DMatrix::from_fn(u.nrows(), u.ncols(), |i, j| u[(i, j)] * z[j]);
        uz * u.transpose()
    }

    /// Total damping α·K_beam + C_support of the group (α the rail's stiffness-proportional
    /// damping).
    pub fn damping(&self, dir: Direction) -> DMatrix<f64> {
        self.beam_stiffness(dir) * self.rail.stiffness_damping_s
            + self.support_matrix(dir, Coefficient::Damping)
    }

    /// Total stiffness K_beam + K_support of the group.
    pub fn stiffness(&self, dir: Direction) -> DMatrix<f64> {
        self.beam_stiffness(dir) + self.support_matrix(dir, Coefficient::Stiffness)
    }

    /// The load/response vector of a unit point force at window coordinate `xi_m`: vertical
    /// force on w, or lateral force on the head (v and e_head·θx). By reciprocity the same
    /// vector reads the response (w, or v + e_head·θx) at that point.
    pub fn point_vector(&self, dir: Direction, xi_m: f64) -> DVector<f64> {
        let m = self.modes;
        let mut b = DVector::zeros(self.dof(dir));
        for (n, (s, _)) in Harmonics::at(xi_m, self.window_m).take(m).enumerate() {
            b[n] = s;
            if dir == Direction::Lateral {
                b[2 * m + n] = self.rail.head_offset_m * s;
            }
        }
        b
    }

    /// A response pattern evaluated at window coordinates: the displacement (w, or head
    /// lateral v + e_head·θx) of modal vector `x` at each of `xi_m`.
    pub fn displacement_at(&self, dir: Direction, x: &DVector<f64>, xi_m: &[f64]) -> Vec<f64> {
        xi_m.iter()
            .map(|&xi| self.point_vector(dir, xi).dot(x))
            .collect()
    }

    fn blocks(&self, dir: Direction) -> &[BendingMode] {
        match dir {
            Direction::Vertical => &self.vertical,
            Direction::Lateral => &self.lateral,
        }
    }
}

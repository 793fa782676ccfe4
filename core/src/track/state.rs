//! The track's coordinates: which rail, which field, the modal vectors, and what the vehicle
//! reads from and writes to the rail at a contact.
//!
//! Frame (the same for both rails): x forward along the track, y to the right, z down;
//! right-handed. Rotations are right-handed about those axes. Displacements are of the
//! rail's shear centre.

use super::modes::Series;
use crate::Side;
use crate::numerics::cg;

/// Number of rails.
pub const RAILS: usize = 2;

/// Number of fields per rail: v, w, θy, θz, θx.
pub const FIELDS: usize = 5;

/// One of the five fields of a rail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Field {
    /// v, lateral displacement (+y), m. Sine series.
    Lateral,
    /// w, vertical displacement (+z, down), m. Sine series.
    Vertical,
    /// θy, cross-section rotation about the lateral axis (vertical bending), rad. Cosine
    /// series. θy = −w' without shear.
    Pitch,
    /// θz, cross-section rotation about the vertical axis (lateral bending), rad. Cosine
    /// series. θz = +v' without shear.
    Yaw,
    /// θx, torsion about the rail axis, rad. Sine series (fork support at the window ends).
    Torsion,
}

impl Field {
    /// All fields in storage order.
    pub const ALL: [Field; FIELDS] = [
        Field::Lateral,
        Field::Vertical,
        Field::Pitch,
        Field::Yaw,
        Field::Torsion,
    ];

    /// Storage index, 0 … 4 in the order of [`Field::ALL`].
    pub const fn index(self) -> usize {
        match self {
            Field::Lateral => 0,
            Field::Vertical => 1,
            Field::Pitch => 2,
            Field::Yaw => 3,
            Field::Torsion => 4,
        }
    }

    /// The Fourier series the field is expanded in.
    pub const fn series(self) -> Series {
        match self {
            Field::Pitch | Field::Yaw => Series::Cosine,
            Field::Lateral | Field::Vertical | Field::Torsion => Series::Sine,
        }
    }
}

/// One number per modal coordinate of the track: 2 rails × 5 fields × `MODES`.
///
/// Used for displacements (m or rad per coordinate), velocities, accelerations and
/// generalised forces (N or N m), as the context says.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalVector<const MODES: usize> {
    /// `values\[rail][field][n − 1\]` for mode n.
    pub values: [[[f64; MODES]; FIELDS]; RAILS],
}

impl<const MODES: usize> cg::Vector for ModalVector<MODES> {
    fn as_slice(&self) -> &[f64] {
        self.values.as_flattened().as_flattened()
    }
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self.values.as_flattened_mut().as_flattened_mut()
    }
}

impl<const MODES: usize> ModalVector<MODES> {
    /// All zeros.
    pub const ZERO: Self = Self {
        values: [[[0.0; MODES]; FIELDS]; RAILS],
    };

    /// Number of coordinates, 10·`MODES`.
    pub const LEN: usize = RAILS * FIELDS * MODES;

    /// The coefficients of one field of one rail.
    pub fn field(&self, rail: Side, field: Field) -> &[f64; MODES] {
        &self.values[rail.index()][field.index()]
    }

    /// The coefficients of one field of one rail, mutable.
    pub fn field_mut(&mut self, rail: Side, field: Field) -> &mut [f64; MODES] {
        &mut self.values[rail.index()][field.index()]
    }

    /// The flat index (0 … 10·MODES − 1) of mode `mode_index` (0-based) of `field` on
    /// `rail`: rail-major, then field, then mode.
    pub const fn flat_index(rail: Side, field: Field, mode_index: usize) -> usize {
        (rail.index() * FIELDS + field.index()) * MODES + mode_index
    }

    /// The value at a flat index (see [`Self::flat_index`]); `None` past the end.
    pub fn get_flat(&self, index: usize) -> Option<f64> {
        let (r, rest) = (index / (FIELDS * MODES), index % (FIELDS * MODES));
        self.values
            .get(r)
            .and_then(|rail| rail.get(rest / MODES))
            .and_then(|f| f.get(rest % MODES))
            .copied()
    }

    /// Sets the value at a flat index; returns `false` (and changes nothing) past the end.
    pub fn set_flat(&mut self, index: usize, value: f64) -> bool {
        let (r, rest) = (index / (FIELDS * MODES), index % (FIELDS * MODES));
        match self
            .values
            .get_mut(r)
            .and_then(|rail| rail.get_mut(rest / MODES))
            .and_then(|f| f.get_mut(rest % MODES))
        {
            Some(slot) => {
                *slot = value;
                true
            }
            None => false,
        }
    }

    /// Σ self·other over every coordinate (fixed order).
    pub fn dot(&self, other: &Self) -> f64 {
        let mut sum = 0.0;
        for (ra, rb) in self.values.iter().zip(other.values.iter()) {
            for (fa, fb) in ra.iter().zip(rb.iter()) {
                for (a, b) in fa.iter().zip(fb.iter()) {
                    sum += a * b;
                }
            }
        }
        sum
    }
}

impl<const MODES: usize> Default for ModalVector<MODES> {
    fn default() -> Self {
        Self::ZERO
    }
}

/// Everything that evolves: the modal displacements, velocities and accelerations, and the
/// window's position. This is what a snapshot must store and a state hash must cover.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TrackState<const MODES: usize> {
    /// Modal displacements q (m for v, w; rad for θy, θz, θx).
    pub displacement: ModalVector<MODES>,
    /// Modal velocities q̇ (m/s, rad/s).
    pub velocity: ModalVector<MODES>,
    /// Modal accelerations q̈ (m/s², rad/s²), the Newmark predictor's aₙ.
    pub acceleration: ModalVector<MODES>,
    /// Ground position x₀ of the window's rear end, m.
    pub window_start_m: f64,
    /// How many times the window has jumped, dimensionless.
    pub jumps: u32,
}

impl<const MODES: usize> TrackState<MODES> {
    /// The track at rest, undeformed, with the window starting at `window_start_m`.
    pub const fn at_rest(window_start_m: f64) -> Self {
        Self {
            displacement: ModalVector::ZERO,
            velocity: ModalVector::ZERO,
            acceleration: ModalVector::ZERO,
            window_start_m,
            jumps: 0,
        }
    }
}

/// The rail's motion at one point of one rail, in all five fields, plus the rail head.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RailPoint {
    /// v, lateral displacement of the shear centre (+y), m.
    pub lateral_m: f64,
    /// w, vertical displacement (+z, down), m.
    pub vertical_m: f64,
    /// θy, rotation about the lateral axis, rad.
    pub pitch_rad: f64,
    /// θz, rotation about the vertical axis, rad.
    pub yaw_rad: f64,
    /// θx, torsion, rad.
    pub torsion_rad: f64,
    /// Lateral displacement of the rail head's contact point, v + e_head·θx, m.
    pub head_lateral_m: f64,
    /// v̇, m/s.
    pub lateral_mps: f64,
    /// ẇ, m/s.
    pub vertical_mps: f64,
    /// θ̇y, rad/s.
    pub pitch_rad_s: f64,
    /// θ̇z, rad/s.
    pub yaw_rad_s: f64,
    /// θ̇x, rad/s.
    pub torsion_rad_s: f64,
    /// v̇ + e_head·θ̇x, m/s.
    pub head_lateral_mps: f64,
}

/// The part of a [`RailPoint`] that a wheel–rail contact reads (track frame): the head's
/// lateral and the shear centre's vertical motion, torsion, and the yaw rate. The
/// bending rotations θy, θz and θ̇y are left out, so [`ModalTrack::rail_contact_at`]
/// evaluates seven series instead of ten.
///
/// [`ModalTrack::rail_contact_at`]: super::ModalTrack::rail_contact_at
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailContactPoint {
    /// v + e_head·θx, m.
    pub head_lateral_m: f64,
    /// v̇ + e_head·θ̇x, m/s.
    pub head_lateral_mps: f64,
    /// w, m (+z, down).
    pub vertical_m: f64,
    /// ẇ, m/s.
    pub vertical_mps: f64,
    /// θx, rad.
    pub torsion_rad: f64,
    /// θ̇x, rad/s.
    pub torsion_rad_s: f64,
    /// θ̇z, rad/s.
    pub yaw_rad_s: f64,
}

impl From<&RailPoint> for RailContactPoint {
    fn from(p: &RailPoint) -> Self {
        Self {
            head_lateral_m: p.head_lateral_m,
            head_lateral_mps: p.head_lateral_mps,
            vertical_m: p.vertical_m,
            vertical_mps: p.vertical_mps,
            torsion_rad: p.torsion_rad,
            torsion_rad_s: p.torsion_rad_s,
            yaw_rad_s: p.yaw_rad_s,
        }
    }
}

/// A force and moments applied to a rail at one point, by the wheel on the rail, in the
/// track frame. The lateral force acts at the rail head, `head_offset_m` above the shear
/// centre, so it also twists the rail by `lateral_n`·e_head; `torsion_n_m` is any further
/// moment about the rail axis (e.g. a vertical force acting at a lateral offset y_c from the
/// shear centre gives y_c·F_z).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RailLoad {
    /// Lateral force on the head (+y), N.
    pub lateral_n: f64,
    /// Vertical force (+z, down: a wheel load is positive), N.
    pub vertical_n: f64,
    /// Extra moment about the rail axis (+x), N m.
    pub torsion_n_m: f64,
    /// Moment about the lateral axis (+y), N m, on θy.
    pub pitch_n_m: f64,
    /// Moment about the vertical axis (+z), N m, on θz.
    pub yaw_n_m: f64,
}

impl RailLoad {
    /// A purely vertical load of `vertical_n` (N, down positive).
    pub const fn vertical(vertical_n: f64) -> Self {
        Self {
            lateral_n: 0.0,
            vertical_n,
            torsion_n_m: 0.0,
            pitch_n_m: 0.0,
            yaw_n_m: 0.0,
        }
    }

    /// A purely lateral load of `lateral_n` on the head (N, +y).
    pub const fn lateral(lateral_n: f64) -> Self {
        Self {
            lateral_n,
            vertical_n: 0.0,
            torsion_n_m: 0.0,
            pitch_n_m: 0.0,
            yaw_n_m: 0.0,
        }
    }
}

/// A [`RailLoad`] at ground position `x_m` on `rail`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PointLoad {
    /// Which rail.
    pub rail: Side,
    /// Ground position along the track, m.
    pub x_m: f64,
    /// The force and moments.
    pub load: RailLoad,
}

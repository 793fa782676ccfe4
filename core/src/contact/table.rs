//! The contact-geometry table: rolling radius, contact angle, transverse curvatures and
//! contact positions of each wheel against the wheelset's lateral shift, in fixed arrays.
//!
//! The host builds the table from a wheel and a rail profile (`railslip contact table`,
//! `host/src/contact_table/`); core only looks values up. A table holds, for each wheel and
//! for each of [`LEN`] shifts on a [`ShiftGrid`] centred on zero, a [`ContactGeometry`]: up
//! to two contact points, the *tread* point and the *flange* point, at least one of which is
//! present. It also holds the rigid wheelset's roll and rise at each shift
//! ([`WheelsetPose`]).
//!
//! ## Frames and signs
//!
//! - Track frame: x forward, y to the left, z up, in the (canted) track plane.
//! - **Shift** `shift_m`: the lateral displacement of the wheelset relative to the track,
//!   positive to the left, measured at the nominal contact level, i.e. at the point on the
//!   wheelset's plane of symmetry one nominal rolling radius below the axle. The wheelset's
//!   roll turns about that point. (Measured at the axle centre instead, the shift is
//!   `shift_m - r0·sin(roll_rad)`; that parametrisation is not one-to-one once a steep
//!   flange climbs, which is why the table does not use it.) A wheelset shifted left
//!   brings the *left* wheel's flange towards the left rail.
//! - **Rigid contact.** Each node is the rigid wheelset with both wheels touching: the
//!   smallest vertical gap between wheel and rail is zero on each side. Yaw is zero.
//! - **Contact angle** `contact_angle_rad`: the angle of the common tangent plane to the
//!   track's y axis, positive when the plane rises towards the wheel's field side (away
//!   from the track centre). On a coned tread both wheels have a small positive angle; on
//!   the flange it approaches the flange angle (about 70°). The same sign convention holds
//!   for both wheels, so a mirror-symmetric wheelset on a mirror-symmetric track gives
//!   `left(+y) == right(-y)` for every field.
//! - **Curvatures** `wheel_curvature_per_m`, `rail_curvature_per_m`: the transverse
//!   (profile) curvature at the contact point, 1/m, positive where the surface is convex
//!   (bulges out of its own body). A conical tread gives 0, a rail crown of radius 0.3 m
//!   gives 3.33 1/m, a hollow-worn tread or a flange root gives a negative value.
//! - **Positions** `wheel_y_m`: the contact's lateral coordinate on the wheel profile,
//!   measured from the wheel's flange back (inner face), positive towards the field side.
//!   `rail_y_m`: the contact's lateral coordinate on the rail profile, in the rail's own
//!   (inclined) frame, measured from the rail's centreline, positive towards the field
//!   side. Both are mirror-invariant: the same numbers mean the same place on the left and
//!   on the right wheel.
//! - **Gap** `gap_m`: the vertical gap of that point in the node's rigid configuration. The
//!   point that carries the rigid contact has gap 0; the other has gap ≥ 0. If the wheel
//!   approaches the rail by Δ (vertically, from the node's rigid configuration), the
//!   penetration at a point is `Δ - gap_m`; so the flange point's penetration is
//!   `δ_flange = δ_tread - (flange.gap_m - tread.gap_m)`. The gap is vertical; the normal
//!   gap is about `gap_m·cos(contact_angle_rad)`.
//!
//! ## Which point is which (the flange-contact criterion)
//!
//! Contact points are the local minima of the vertical wheel–rail gap in the node's rigid
//! configuration. A point whose contact angle is at least [`FLANGE_ANGLE_RAD`] (30°) is a
//! *flange* point, any other a *tread* point. Each slot holds the point of its class with
//! the smallest gap, and is **present** when that gap is at most
//! [`FLANGE_GAP_TOLERANCE_M`]: a point farther away than that cannot be reached by any
//! elastic penetration. So a node has one point on a tread, two in two-point contact
//! (tread and flange both within the tolerance), and only the flange point once the flange
//! has lifted the tread clear. At least one slot is present: the rigid contact, gap 0. The
//! rule has no state, so it is the same for both wheels and in both directions of shift,
//! and a slot holds the same physical point from node to node except where the contact
//! jumps.
//!
//! ## Interpolation
//!
//! [`ContactTable::at`] interpolates every field linearly in the shift. Where a slot is
//! present at only one of the two neighbouring nodes, the result keeps that node's geometry
//! and interpolates its gap towards [`FLANGE_GAP_TOLERANCE_M`] at the other node, so a point
//! fades in and out continuously instead of switching.
//!
//! ## Size
//!
//! `size_of::<ContactTable>()` is 43 800 bytes on 64-bit and 32-bit targets alike (two
//! wheels × 161 nodes × 128 bytes, i.e. two optional points of seven `f64`, plus 161 poses
//! of 16 bytes and the grid): small enough for a `static` in flash on a Cortex-M4. serde's
//! array support stops at 32 elements, so the table's serde impls are written by hand
//! (`table_serde.rs`, behind the `serde` feature): a tuple of the grid, the nodes and the
//! poses, validated by [`ContactTable::new`] when read. The small types derive serde and
//! defmt behind the crate's features.
//!
//! # Example
//!
//! A pure 1:20 cone on a rail crown of radius 0.3 m, with no flange contact in range:
//!
//! ```
//! use railslip_core::Side;
//! use railslip_core::contact::table::{
//!     ContactGeometry, ContactPoint, ContactTable, LEN, ShiftGrid, WheelsetPose,
//! };
//!
//! let grid = ShiftGrid::DEFAULT;
//! let point = |shift_m: f64| ContactPoint {
//!     rolling_radius_m: 0.425 + 0.05 * shift_m,
//!     contact_angle_rad: 0.05,
//!     wheel_curvature_per_m: 0.0,
//!     rail_curvature_per_m: 1.0 / 0.3,
//!     wheel_y_m: 0.070 - shift_m,
//!     rail_y_m: 0.0,
//!     gap_m: 0.0,
//! };
//! let left = core::array::from_fn(|i| ContactGeometry { tread: Some(point(grid.shift_m(i))), flange: None });
//! let right = core::array::from_fn(|i| ContactGeometry { tread: Some(point(-grid.shift_m(i))), flange: None });
//! let pose = [WheelsetPose { roll_rad: 0.0, rise_m: 0.0 }; LEN];
//! let table = ContactTable::new(grid, left, right, pose)?;
//!
//! let g = table.at(Side::Left, 0.003)?;
//! assert!((g.tread.map(|p| p.rolling_radius_m) == Some(0.425 + 0.05 * 0.003)));
//! assert!(table.covers(-0.015, 0.015));
//! assert!(table.at(Side::Left, 0.05).is_err());
//! # Ok::<(), railslip_core::contact::table::TableError>(())
//! ```

use crate::Side;
use core::fmt;

use crate::Short;

/// The number of shift nodes per wheel. The grid is symmetric: node `(LEN - 1) / 2` is
/// zero shift.
pub const LEN: usize = 161;

/// The index of the zero-shift node.
pub const CENTRE: usize = (LEN - 1) / 2;

/// The largest vertical gap, in metres, at which a contact point is kept: 0.5 mm.
///
/// SOURCE: railslip's choice. The gap must exceed every elastic penetration the simulation
/// can reach, or core would miss a second point that the wheel actually presses into. The
/// Hertz approach of a 130 kN wheel load on a coned tread and an R300 crown is about
/// 0.1 mm; three times that load, as in a dynamic peak, gives 0.1 × 3^(2/3) ≈ 0.2 mm. Half
/// a millimetre leaves a margin of 2.5. On a 70° flange the gap closes at about 2.7 mm per
/// mm of shift, so the flange point appears less than 0.2 mm of shift before it touches.
pub const FLANGE_GAP_TOLERANCE_M: f64 = 0.5e-3;

/// The contact angle from which a contact point is a flange point: 30°.
///
/// SOURCE: railslip's choice. Above every tread contact (a 1:20 cone gives 3°, the shipped
/// hollow-worn tread at most about 15° on the rail's gauge shoulder) and well below every
/// flank (65–75°); contacts in between lie on the flange root. Nadal's derailment limit,
/// where the flange angle matters, starts near 60°.
pub const FLANGE_ANGLE_RAD: f64 = core::f64::consts::FRAC_PI_6;

/// The largest grid step [`ContactTable::new`] accepts: 1 mm, i.e. a range of ±80 mm.
pub const MAX_STEP_M: f64 = 1.0e-3;

/// The tread point's slot in the per-point arrays of a wheel (its outputs, laws and friction
/// states).
pub const TREAD: usize = 0;
/// The flange (second) point's slot in the per-point arrays of a wheel.
pub const FLANGE: usize = 1;

/// The shift grid: [`LEN`] nodes, `step_m` apart, centred on zero shift.
///
/// Node `i` is at `(i - CENTRE)·step_m`, so the grid is exactly symmetric and node
/// [`CENTRE`] is exactly zero.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ShiftGrid {
    /// Distance between nodes, m. Default 0.25 mm, which with [`LEN`] = 161 spans ±20 mm.
    pub step_m: f64,
}

impl ShiftGrid {
    /// ±20 mm at 0.25 mm: railslip's default, and the grid `railslip contact table` builds.
    /// ±20 mm covers the flangeway clearance of 1067 mm-gauge wheelsets (about 5–10 mm per
    /// side) and the first ten millimetres of flange climbing.
    pub const DEFAULT: Self = Self { step_m: 0.25e-3 };

    /// The shift of node `index`, m. Indices past the end continue the grid.
    pub fn shift_m(&self, index: usize) -> f64 {
        (index as f64 - CENTRE as f64) * self.step_m
    }

    /// The largest shift on the grid, m (the smallest is its negative).
    pub fn max_shift_m(&self) -> f64 {
        CENTRE as f64 * self.step_m
    }
}

/// The geometry of one contact point. See the [module docs](self) for frames and signs.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ContactPoint {
    /// Rolling radius: distance from the axle's axis to the contact point, m.
    pub rolling_radius_m: f64,
    /// Contact angle, rad, positive when the tangent plane rises towards the field side.
    pub contact_angle_rad: f64,
    /// Wheel transverse curvature at the contact, 1/m, positive convex (0 on a cone).
    pub wheel_curvature_per_m: f64,
    /// Rail transverse curvature at the contact, 1/m, positive convex.
    pub rail_curvature_per_m: f64,
    /// Lateral position on the wheel profile, from the flange back towards the field
    /// side, m.
    pub wheel_y_m: f64,
    /// Lateral position on the rail profile, from the rail centreline towards the field
    /// side, in the rail's inclined frame, m.
    pub rail_y_m: f64,
    /// Vertical gap of this point in the node's rigid configuration, m (≥ 0; 0 on the
    /// point that carries the rigid contact).
    pub gap_m: f64,
}

impl ContactPoint {
    /// Linear interpolation `a + t·(b - a)` of every field.
    fn lerp(a: &Self, b: &Self, t: f64) -> Self {
        let l = |x: f64, y: f64| x + t * (y - x);
        Self {
            rolling_radius_m: l(a.rolling_radius_m, b.rolling_radius_m),
            contact_angle_rad: l(a.contact_angle_rad, b.contact_angle_rad),
            wheel_curvature_per_m: l(a.wheel_curvature_per_m, b.wheel_curvature_per_m),
            rail_curvature_per_m: l(a.rail_curvature_per_m, b.rail_curvature_per_m),
            wheel_y_m: l(a.wheel_y_m, b.wheel_y_m),
            rail_y_m: l(a.rail_y_m, b.rail_y_m),
            gap_m: l(a.gap_m, b.gap_m),
        }
    }

    /// The fields with their names as validation messages spell them.
    fn fields(&self, slot: Slot) -> [(&'static str, f64); 7] {
        let names = match slot {
            Slot::Tread => TREAD_FIELDS,
            Slot::Flange => FLANGE_FIELDS,
        };
        let values = [
            self.rolling_radius_m,
            self.contact_angle_rad,
            self.wheel_curvature_per_m,
            self.rail_curvature_per_m,
            self.wheel_y_m,
            self.rail_y_m,
            self.gap_m,
        ];
        core::array::from_fn(|i| (names[i], values[i]))
    }
}

/// Which of a node's two points a validation message is about.
#[derive(Clone, Copy)]
enum Slot {
    Tread,
    Flange,
}

const TREAD_FIELDS: [&str; 7] = [
    "tread.rolling_radius_m",
    "tread.contact_angle_rad",
    "tread.wheel_curvature_per_m",
    "tread.rail_curvature_per_m",
    "tread.wheel_y_m",
    "tread.rail_y_m",
    "tread.gap_m",
];

const FLANGE_FIELDS: [&str; 7] = [
    "flange.rolling_radius_m",
    "flange.contact_angle_rad",
    "flange.wheel_curvature_per_m",
    "flange.rail_curvature_per_m",
    "flange.wheel_y_m",
    "flange.rail_y_m",
    "flange.gap_m",
];

/// The contact geometry of one wheel at one shift: up to two points, at least one present.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ContactGeometry {
    /// The tread point (contact angle below [`FLANGE_ANGLE_RAD`]); present when its gap
    /// is at most [`FLANGE_GAP_TOLERANCE_M`].
    pub tread: Option<ContactPoint>,
    /// The flange point (contact angle at least [`FLANGE_ANGLE_RAD`]); present when its
    /// gap is at most [`FLANGE_GAP_TOLERANCE_M`].
    pub flange: Option<ContactPoint>,
}

impl ContactGeometry {
    /// The point that carries the rigid contact: the present point with the smaller gap
    /// (the tread point on a tie).
    pub fn rigid(&self) -> Option<&ContactPoint> {
        match (&self.tread, &self.flange) {
            (Some(t), Some(f)) => Some(if f.gap_m < t.gap_m { f } else { t }),
            (Some(t), None) => Some(t),
            (None, f) => f.as_ref(),
        }
    }
}

/// The rigid wheelset's pose at a shift.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct WheelsetPose {
    /// Roll of the wheelset about the track's x axis, rad, positive when the left wheel
    /// rises. It turns about the nominal-contact-level point that defines the shift.
    pub roll_rad: f64,
    /// Vertical displacement of the axle centre relative to its height at zero shift, m,
    /// positive up.
    pub rise_m: f64,
}

/// A contact table that failed validation, or a lookup outside it.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum TableError {
    /// The grid step is not finite or outside `(0, MAX_STEP_M]`.
    BadGrid {
        /// The rejected step, m.
        step_m: f64,
    },
    /// A field of a node is NaN or infinite.
    NonFinite {
        /// The wheel.
        side: Side,
        /// The node's shift, m.
        shift_m: f64,
        /// The field, e.g. `tread.rolling_radius_m`.
        field: &'static str,
        /// The value.
        value: f64,
    },
    /// A rolling radius is zero or negative.
    NonPositiveRadius {
        /// The wheel.
        side: Side,
        /// The node's shift, m.
        shift_m: f64,
        /// `tread.rolling_radius_m` or `flange.rolling_radius_m`.
        field: &'static str,
        /// The radius, m.
        value: f64,
    },
    /// A contact angle with magnitude π/2 or more or in the other slot's class (see
    /// [`FLANGE_ANGLE_RAD`]), a negative gap, or a gap above [`FLANGE_GAP_TOLERANCE_M`].
    OutOfRange {
        /// The wheel.
        side: Side,
        /// The node's shift, m.
        shift_m: f64,
        /// The field.
        field: &'static str,
        /// The value.
        value: f64,
    },
    /// A node without any contact point.
    NoContact {
        /// The wheel.
        side: Side,
        /// The node's shift, m.
        shift_m: f64,
    },
    /// A wheelset pose field is NaN or infinite.
    NonFinitePose {
        /// The node's shift, m.
        shift_m: f64,
        /// `roll_rad` or `rise_m`.
        field: &'static str,
    },
    /// A lookup shift outside the grid, or not finite.
    ShiftOutOfRange {
        /// The requested shift, m.
        shift_m: f64,
        /// The grid's largest shift, m; the range is `[-max_m, max_m]`.
        max_m: f64,
    },
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::BadGrid { step_m } => write!(
                f,
                "contact table grid step_m = {} is outside (0, {}]",
                Short(step_m),
                Short(MAX_STEP_M)
            ),
            Self::NonFinite {
                side,
                shift_m,
                field,
                value,
            } => write!(
                f,
                "contact table, {side} wheel at shift {} m: {field} = {} is not finite",
                Short(shift_m),
                Short(value)
            ),
            Self::NonPositiveRadius {
                side,
                shift_m,
                field,
                value,
            } => write!(
                f,
                "contact table, {side} wheel at shift {} m: {field} = {} is not positive",
                Short(shift_m),
                Short(value)
            ),
            Self::OutOfRange {
                side,
                shift_m,
                field,
                value,
            } => write!(
                f,
                "contact table, {side} wheel at shift {} m: {field} = {} is out of range",
                Short(shift_m),
                Short(value)
            ),
            Self::NoContact { side, shift_m } => write!(
                f,
                "contact table, {side} wheel at shift {} m: no contact point",
                Short(shift_m)
            ),
            Self::NonFinitePose { shift_m, field } => write!(
                f,
                "contact table, wheelset pose at shift {} m: {field} is not finite",
                Short(shift_m)
            ),
            Self::ShiftOutOfRange { shift_m, max_m } => write!(
                f,
                "contact table lookup at shift {} m is outside [-{m}, {m}]",
                Short(shift_m),
                m = Short(max_m)
            ),
        }
    }
}

impl core::error::Error for TableError {}

/// The contact-geometry table core consumes: per wheel, [`LEN`] nodes of
/// [`ContactGeometry`] on a [`ShiftGrid`], plus the rigid wheelset pose.
///
/// # Invariants
///
/// Established by [`ContactTable::new`] and relied on by every lookup: the grid step is
/// finite and in `(0, MAX_STEP_M]`; every node has at least one point; every field is
/// finite; rolling radii are positive; tread contact angles lie in
/// `(-π/2, FLANGE_ANGLE_RAD)` and flange contact angles in `[FLANGE_ANGLE_RAD, π/2)`;
/// gaps lie in `[0, FLANGE_GAP_TOLERANCE_M]`.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactTable {
    grid: ShiftGrid,
    left: [ContactGeometry; LEN],
    right: [ContactGeometry; LEN],
    pose: [WheelsetPose; LEN],
}

impl ContactTable {
    /// Validates and assembles a table. `left[i]`, `right[i]` and `pose[i]` belong to the
    /// shift `grid.shift_m(i)`.
    ///
    /// # Errors
    ///
    /// [`TableError::BadGrid`] for a bad step; [`TableError::NoContact`],
    /// [`TableError::NonFinite`], [`TableError::NonPositiveRadius`],
    /// [`TableError::OutOfRange`] or [`TableError::NonFinitePose`] for the first bad node,
    /// left wheel first.
    pub fn new(
        grid: ShiftGrid,
        left: [ContactGeometry; LEN],
        right: [ContactGeometry; LEN],
        pose: [WheelsetPose; LEN],
    ) -> Result<Self, TableError> {
        if !(grid.step_m.is_finite() && grid.step_m > 0.0 && grid.step_m <= MAX_STEP_M) {
            return Err(TableError::BadGrid {
                step_m: grid.step_m,
            });
        }
        for (side, nodes) in [(Side::Left, &left), (Side::Right, &right)] {
            for (i, node) in nodes.iter().enumerate() {
                let shift_m = grid.shift_m(i);
                if node.tread.is_none() && node.flange.is_none() {
                    return Err(TableError::NoContact { side, shift_m });
                }
                for (slot, point) in [(Slot::Tread, &node.tread), (Slot::Flange, &node.flange)] {
                    if let Some(point) = point {
                        check_point(side, shift_m, slot, point)?;
                    }
                }
            }
        }
        for (i, p) in pose.iter().enumerate() {
            for (field, value) in [("roll_rad", p.roll_rad), ("rise_m", p.rise_m)] {
                if !value.is_finite() {
                    return Err(TableError::NonFinitePose {
                        shift_m: grid.shift_m(i),
                        field,
                    });
                }
            }
        }
        Ok(Self {
            grid,
            left,
            right,
            pose,
        })
    }

    /// The shift grid.
    pub fn grid(&self) -> ShiftGrid {
        self.grid
    }

    /// The nodes of one wheel, in grid order.
    pub fn nodes(&self, side: Side) -> &[ContactGeometry; LEN] {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// The rigid wheelset poses, in grid order.
    pub fn poses(&self) -> &[WheelsetPose; LEN] {
        &self.pose
    }

    /// Whether every shift in `[min_m, max_m]` lies on the grid. False for an empty or
    /// non-finite interval.
    pub fn covers(&self, min_m: f64, max_m: f64) -> bool {
        let limit = self.grid.max_shift_m();
        min_m.is_finite()
            && max_m.is_finite()
            && min_m <= max_m
            && min_m >= -limit
            && max_m <= limit
    }

    /// The geometry of `side` at `shift_m`, interpolated linearly between nodes.
    ///
    /// # Errors
    ///
    /// [`TableError::ShiftOutOfRange`] when `shift_m` is not finite or off the grid.
    pub fn at(&self, side: Side, shift_m: f64) -> Result<ContactGeometry, TableError> {
        self.check_shift(shift_m)?;
        Ok(self.at_clamped(side, shift_m))
    }

    /// Like [`at`](Self::at), but clamps the shift to the grid instead of failing: the
    /// hot-path lookup. A NaN shift gives NaN fields, so the step's divergence guard sees
    /// it; it never panics.
    pub fn at_clamped(&self, side: Side, shift_m: f64) -> ContactGeometry {
        let (i, t) = self.locate(shift_m);
        self.at_node(side, i, t)
    }

    /// The geometry of `side` at node interval `i` and fraction `t`, as returned by
    /// [`locate`](Self::locate): [`at_clamped`](Self::at_clamped) for a caller that reads
    /// several node-parallel tables at one shift and locates it once. An `i` past the last
    /// interval is clamped to it.
    pub fn at_node(&self, side: Side, i: usize, t: f64) -> ContactGeometry {
        let i = i.min(LEN - 2);
        let nodes = self.nodes(side);
        let (a, b) = (&nodes[i], &nodes[i + 1]);
        ContactGeometry {
            tread: blend(&a.tread, &b.tread, t),
            flange: blend(&a.flange, &b.flange, t),
        }
    }

    /// The rigid wheelset pose at `shift_m`, interpolated linearly.
    ///
    /// # Errors
    ///
    /// [`TableError::ShiftOutOfRange`] when `shift_m` is not finite or off the grid.
    pub fn pose(&self, shift_m: f64) -> Result<WheelsetPose, TableError> {
        self.check_shift(shift_m)?;
        Ok(self.pose_clamped(shift_m))
    }

    /// Like [`pose`](Self::pose), clamping the shift to the grid; NaN gives NaN.
    pub fn pose_clamped(&self, shift_m: f64) -> WheelsetPose {
        let (i, t) = self.locate(shift_m);
        self.pose_at_node(i, t)
    }

    /// The rigid wheelset pose at node interval `i` and fraction `t` from
    /// [`locate`](Self::locate) (see [`at_node`](Self::at_node)).
    pub fn pose_at_node(&self, i: usize, t: f64) -> WheelsetPose {
        let i = i.min(LEN - 2);
        let (a, b) = (&self.pose[i], &self.pose[i + 1]);
        WheelsetPose {
            roll_rad: a.roll_rad + t * (b.roll_rad - a.roll_rad),
            rise_m: a.rise_m + t * (b.rise_m - a.rise_m),
        }
    }

    fn check_shift(&self, shift_m: f64) -> Result<(), TableError> {
        let max_m = self.grid.max_shift_m();
        if shift_m.is_finite() && shift_m.abs() <= max_m {
            Ok(())
        } else {
            Err(TableError::ShiftOutOfRange { shift_m, max_m })
        }
    }

    /// The interval `[i, i + 1]` holding `shift_m` (clamped to the grid) and the fraction
    /// `t` in it: the same interpolation the lookups use, for data kept parallel to the
    /// table's nodes (the simulation's precomputed Hertz and Kalker constants). A NaN shift
    /// gives `i = 0` and a NaN `t`.
    pub fn locate(&self, shift_m: f64) -> (usize, f64) {
        let max_m = self.grid.max_shift_m();
        let s = shift_m.clamp(-max_m, max_m);
        let x = s / self.grid.step_m + CENTRE as f64;
        // NOTE: `as usize` saturates (NaN → 0), so no index can leave the array.
        let i = (libm::floor(x) as usize).min(LEN - 2);
        (i, x - i as f64)
    }
}

/// One slot between two nodes at fraction `t`.
fn blend(a: &Option<ContactPoint>, b: &Option<ContactPoint>, t: f64) -> Option<ContactPoint> {
    match (a, b) {
        (Some(pa), Some(pb)) => Some(ContactPoint::lerp(pa, pb, t)),
        // NOTE: the node without the point has its gap above the tolerance, so the gap is
        // faded towards the tolerance there, with the known node's geometry. At the node
        // without it (t = 1 or t = 0 exactly) there is none.
        (Some(pa), None) => (t < 1.0).then_some(ContactPoint {
            gap_m: pa.gap_m + t * (FLANGE_GAP_TOLERANCE_M - pa.gap_m),
            ..*pa
        }),
        (None, Some(pb)) => (t > 0.0).then_some(ContactPoint {
            gap_m: FLANGE_GAP_TOLERANCE_M + t * (pb.gap_m - FLANGE_GAP_TOLERANCE_M),
            ..*pb
        }),
        (None, None) => None,
    }
}

fn check_point(side: Side, shift_m: f64, slot: Slot, p: &ContactPoint) -> Result<(), TableError> {
    let fields = p.fields(slot);
    for (field, value) in fields {
        if !value.is_finite() {
            return Err(TableError::NonFinite {
                side,
                shift_m,
                field,
                value,
            });
        }
    }
    let [radius, angle, _, _, _, _, gap] = fields;
    let angle_ok = match slot {
        Slot::Tread => angle.1 > -core::f64::consts::FRAC_PI_2 && angle.1 < FLANGE_ANGLE_RAD,
        Slot::Flange => angle.1 >= FLANGE_ANGLE_RAD && angle.1 < core::f64::consts::FRAC_PI_2,
    };
    if radius.1 <= 0.0 {
        return Err(TableError::NonPositiveRadius {
            side,
            shift_m,
            field: radius.0,
            value: radius.1,
        });
    }
    for (bad, (field, value)) in [
        (!angle_ok, angle),
        (!(0.0..=FLANGE_GAP_TOLERANCE_M).contains(&gap.1), gap),
    ] {
        if bad {
            return Err(TableError::OutOfRange {
                side,
                shift_m,
                field,
                value,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cone_point(shift_m: f64) -> ContactPoint {
        ContactPoint {
            rolling_radius_m: 0.425 + 0.05 * shift_m,
            contact_angle_rad: 0.05,
            wheel_curvature_per_m: 0.0,
            rail_curvature_per_m: 1.0 / 0.3,
            wheel_y_m: 0.070 - shift_m,
            rail_y_m: 0.0,
            gap_m: 0.0,
        }
    }

    fn flange_point(gap_m: f64) -> ContactPoint {
        ContactPoint {
            rolling_radius_m: 0.445,
            contact_angle_rad: 1.2,
            wheel_curvature_per_m: -50.0,
            rail_curvature_per_m: 75.0,
            wheel_y_m: 0.030,
            rail_y_m: -0.030,
            gap_m,
        }
    }

    fn cone_table() -> ContactTable {
        let grid = ShiftGrid::DEFAULT;
        let left = core::array::from_fn(|i| ContactGeometry {
            tread: Some(cone_point(grid.shift_m(i))),
            flange: (grid.shift_m(i) >= 0.01).then(|| flange_point(0.0)),
        });
        let right = core::array::from_fn(|i| ContactGeometry {
            tread: Some(cone_point(-grid.shift_m(i))),
            flange: (grid.shift_m(i) <= -0.01).then(|| flange_point(0.0)),
        });
        let pose = core::array::from_fn(|i| WheelsetPose {
            roll_rad: 0.1 * grid.shift_m(i),
            rise_m: 0.0,
        });
        ContactTable::new(grid, left, right, pose).unwrap()
    }

    #[test]
    fn grid_is_symmetric_and_spans_20_mm() {
        let g = ShiftGrid::DEFAULT;
        assert_eq!(g.shift_m(CENTRE), 0.0);
        for i in 0..LEN {
            assert_eq!(g.shift_m(i), -g.shift_m(LEN - 1 - i));
        }
        assert!((g.max_shift_m() - 0.020).abs() < 1e-15);
        assert!((g.shift_m(0) + 0.020).abs() < 1e-15);
    }

    #[test]
    fn size_is_as_documented() {
        assert_eq!(core::mem::size_of::<ContactTable>(), 43_800);
    }

    #[test]
    fn interpolates_linearly_between_nodes() {
        let t = cone_table();
        // Halfway between the nodes at 2.75 and 3.0 mm: a linear field is exact.
        let g = t.at(Side::Left, 0.002_875).unwrap().tread.unwrap();
        assert!((g.rolling_radius_m - (0.425 + 0.05 * 0.002_875)).abs() < 1e-15);
        let g = t.at(Side::Right, 0.002_875).unwrap().tread.unwrap();
        assert!((g.rolling_radius_m - (0.425 - 0.05 * 0.002_875)).abs() < 1e-15);
        let p = t.pose(-0.001).unwrap();
        assert!((p.roll_rad + 1e-4).abs() < 1e-15);
    }

    #[test]
    fn at_rejects_off_grid_and_non_finite_shifts() {
        let t = cone_table();
        assert!(t.at(Side::Left, 0.020).is_ok());
        assert!(t.at(Side::Left, -0.020).is_ok());
        for s in [0.0201, -0.03, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                t.at(Side::Left, s),
                Err(TableError::ShiftOutOfRange { .. })
            ));
        }
        assert!(t.pose(f64::NAN).is_err());
    }

    #[test]
    fn clamped_lookup_clamps_and_passes_nan_through() {
        let t = cone_table();
        let end = t.at_clamped(Side::Left, 0.020);
        assert_eq!(t.at_clamped(Side::Left, 1.0), end);
        assert_eq!(t.at_clamped(Side::Left, f64::INFINITY), end);
        let start = t.at_clamped(Side::Left, -0.020);
        assert_eq!(t.at_clamped(Side::Left, -1.0), start);
        let nan = t.at_clamped(Side::Left, f64::NAN);
        assert!(nan.tread.unwrap().rolling_radius_m.is_nan());
        assert!(t.pose_clamped(f64::NAN).roll_rad.is_nan());
    }

    #[test]
    fn flange_point_fades_in_between_nodes() {
        let t = cone_table();
        // Nodes at 9.75 mm (no flange) and 10.0 mm (flange, gap 0).
        assert!(t.at(Side::Left, 0.009_75).unwrap().flange.is_none());
        let f = t.at(Side::Left, 0.009_875).unwrap().flange.unwrap();
        assert!((f.gap_m - 0.5 * FLANGE_GAP_TOLERANCE_M).abs() < 1e-12);
        assert_eq!(f.contact_angle_rad, 1.2);
        assert_eq!(t.at(Side::Left, 0.01).unwrap().flange.unwrap().gap_m, 0.0);
        assert!(t.at(Side::Right, 0.01).unwrap().flange.is_none());
        assert!(t.at(Side::Right, -0.01).unwrap().flange.is_some());
    }

    #[test]
    fn rigid_point_is_the_one_with_the_smaller_gap() {
        let g = ContactGeometry {
            tread: Some(ContactPoint {
                gap_m: 0.2e-3,
                ..cone_point(0.0)
            }),
            flange: Some(flange_point(0.0)),
        };
        assert_eq!(g.rigid().unwrap().contact_angle_rad, 1.2);
        let g = ContactGeometry {
            tread: None,
            flange: Some(flange_point(0.0)),
        };
        assert_eq!(g.rigid().unwrap().contact_angle_rad, 1.2);
    }

    #[test]
    fn tread_point_fades_out_like_the_flange_point() {
        let grid = ShiftGrid::DEFAULT;
        let left: [ContactGeometry; LEN] = core::array::from_fn(|i| ContactGeometry {
            tread: (grid.shift_m(i) < 0.01).then(|| cone_point(grid.shift_m(i))),
            flange: Some(flange_point(0.0)),
        });
        let pose = [WheelsetPose {
            roll_rad: 0.0,
            rise_m: 0.0,
        }; LEN];
        let t = ContactTable::new(grid, left, left, pose).unwrap();
        let g = t.at(Side::Left, 0.009_875).unwrap();
        let tread = g.tread.unwrap();
        assert!((tread.gap_m - 0.5 * FLANGE_GAP_TOLERANCE_M).abs() < 1e-12);
        assert!(t.at(Side::Left, 0.01).unwrap().tread.is_none());
    }

    #[test]
    fn covers_checks_the_interval() {
        let t = cone_table();
        assert!(t.covers(-0.015, 0.015));
        assert!(t.covers(-0.020, 0.020));
        assert!(!t.covers(-0.021, 0.0));
        assert!(!t.covers(0.01, -0.01));
        assert!(!t.covers(f64::NAN, 0.0));
    }

    #[test]
    fn new_rejects_bad_tables() {
        let good = cone_table();
        let (l, r, p) = (
            *good.nodes(Side::Left),
            *good.nodes(Side::Right),
            *good.poses(),
        );

        for step_m in [0.0, -1e-4, f64::NAN, 2e-3] {
            assert!(matches!(
                ContactTable::new(ShiftGrid { step_m }, l, r, p),
                Err(TableError::BadGrid { .. })
            ));
        }

        let mut bad = l;
        bad[3].tread.as_mut().unwrap().rail_curvature_per_m = f64::NAN;
        let e = ContactTable::new(ShiftGrid::DEFAULT, bad, r, p).unwrap_err();
        assert!(matches!(
            e,
            TableError::NonFinite {
                side: Side::Left,
                field: "tread.rail_curvature_per_m",
                ..
            }
        ));
        assert_eq!(
            e.to_string(),
            "contact table, left wheel at shift -0.01925 m: tread.rail_curvature_per_m = NaN is not finite"
        );

        let mut bad = r;
        bad[0].tread.as_mut().unwrap().rolling_radius_m = 0.0;
        assert!(matches!(
            ContactTable::new(ShiftGrid::DEFAULT, l, bad, p),
            Err(TableError::NonPositiveRadius {
                side: Side::Right,
                ..
            })
        ));

        let mut bad = r;
        bad[0].flange = Some(flange_point(1e-3));
        assert!(matches!(
            ContactTable::new(ShiftGrid::DEFAULT, l, bad, p),
            Err(TableError::OutOfRange {
                field: "flange.gap_m",
                ..
            })
        ));

        let mut bad = l;
        bad[7].tread.as_mut().unwrap().contact_angle_rad = 2.0;
        assert!(matches!(
            ContactTable::new(ShiftGrid::DEFAULT, bad, r, p),
            Err(TableError::OutOfRange {
                field: "tread.contact_angle_rad",
                ..
            })
        ));

        let mut bad = l;
        bad[9] = ContactGeometry {
            tread: None,
            flange: None,
        };
        assert!(matches!(
            ContactTable::new(ShiftGrid::DEFAULT, bad, r, p),
            Err(TableError::NoContact { .. })
        ));

        let mut bad = l;
        bad[10].flange = Some(ContactPoint {
            contact_angle_rad: 0.1,
            ..flange_point(0.0)
        });
        assert!(matches!(
            ContactTable::new(ShiftGrid::DEFAULT, bad, r, p),
            Err(TableError::OutOfRange {
                field: "flange.contact_angle_rad",
                ..
            })
        ));

        let mut bad = p;
        bad[5].rise_m = f64::INFINITY;
        assert!(matches!(
            ContactTable::new(ShiftGrid::DEFAULT, l, r, bad),
            Err(TableError::NonFinitePose {
                field: "rise_m",
                ..
            })
        ));
    }
}

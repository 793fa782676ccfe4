//! The 78 degrees of freedom of the wagon: the one map from a DOF's name to its index.
//!
//! # Layout (fixed: the simulation, its snapshots and the host depend on it)
//!
//! | bodies | indices | per body |
//! |---|---|---|
//! | car body | `0..6` | x, y, z, roll, pitch, yaw |
//! | bolster `b` (0 front, 1 rear) | `6 + 6b ..` | x, y, z, roll, pitch, yaw |
//! | side frame `s` (0 front-left, 1 front-right, 2 rear-left, 3 rear-right) | `18 + 6s ..` | x, y, z, roll, pitch, yaw |
//! | wheelset `w` (0‥3, front to back) | `42 + 3w ..` | x, y, z |
//! | wheel `i = 2w + side` (side 0 left, 1 right) | `54 + 3i ..` | roll, spin perturbation, yaw |
//!
//! Every DOF is a small displacement (m) or rotation (rad) of the body's centre of gravity
//! from its nominal position, in the body's **own** local track frame (the track-following
//! frame at the body's own station along the alignment): x forward, y left, z up (normal to
//! the canted track plane), rotations right-handed about those axes. Roll positive lifts the
//! left side, pitch positive lowers the front, yaw positive turns to the left.
//!
//! # Wheels and wheelsets
//!
//! The two wheels of a wheelset share the wheelset's three translations. Each wheel has its
//! own roll, spin perturbation (rotation about the axle, y, on top of the nominal rolling
//! `V t / r0`, positive in the rolling sense when running forward) and yaw, all about the
//! wheelset's centre. A point of wheel `i` at `r` from the wheelset centre therefore moves
//! by `t_w + θ_i × r` with `t_w` the wheelset's translation and `θ_i = (roll, spin, yaw)`
//! of the wheel ([`Body::Wheel`]). The mean of the two wheels' roll (yaw) is the wheelset's
//! rigid roll (yaw); their difference bends the axle, and the spin difference twists it
//! (see `assembly`).
//!
//! The numbering of wheels follows the output convention of the issue: 1L, 1R, 2L, 2R, …
//! (wheelset number w + 1, then the side).

use crate::Side;

/// Number of wagon degrees of freedom: car body 6 + 2 bolsters × 6 + 4 side frames × 6 +
/// 4 wheelsets × 3 + 8 wheels × 3 (docs/parameters.md §0, "DOF bookkeeping").
pub const WAGON_DOF: usize = 78;

/// First index of the bolsters' DOFs.
const BOLSTER_BASE: usize = 6;
/// First index of the side frames' DOFs.
const SIDEFRAME_BASE: usize = 18;
/// First index of the wheelsets' translations.
const WHEELSET_BASE: usize = 42;
/// First index of the wheels' rotations.
const WHEEL_BASE: usize = 54;

/// The index of one DOF in the wagon's state vectors, in `0..WAGON_DOF`.
///
/// # Invariants
///
/// Only the constructors of this module build it, so the index is always in range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct DofIndex(u8);

impl DofIndex {
    /// The index as a `usize`, for indexing `[f64; WAGON_DOF]`.
    pub const fn get(self) -> usize {
        self.0 as usize
    }

    /// The DOF at `index`, or `None` when `index ≥ WAGON_DOF`.
    pub const fn new(index: usize) -> Option<Self> {
        if index < WAGON_DOF {
            Some(Self(index as u8))
        } else {
            None
        }
    }

    /// The DOF's name, e.g. `carbody_z`, `bolster_front_yaw`, `sideframe_rl_pitch`,
    /// `wheelset_3_y`, `wheel_2r_spin`.
    pub const fn name(self) -> &'static str {
        DOF_NAMES[self.0 as usize]
    }

    /// All DOFs in index order.
    pub fn all() -> impl Iterator<Item = Self> {
        (0..WAGON_DOF as u8).map(Self)
    }
}

/// The six rigid-body axes of a car body, bolster or side frame, in DOF order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Axis {
    /// Longitudinal translation (m), forward.
    X,
    /// Lateral translation (m), left.
    Y,
    /// Vertical translation (m), up.
    Z,
    /// Rotation about x (rad), positive lifts the left side.
    Roll,
    /// Rotation about y (rad), positive lowers the front.
    Pitch,
    /// Rotation about z (rad), positive turns left.
    Yaw,
}

impl Axis {
    /// The six axes in DOF order.
    pub const ALL: [Self; 6] = [
        Self::X,
        Self::Y,
        Self::Z,
        Self::Roll,
        Self::Pitch,
        Self::Yaw,
    ];

    /// Offset of the axis within a body's six DOFs.
    pub const fn offset(self) -> usize {
        match self {
            Self::X => 0,
            Self::Y => 1,
            Self::Z => 2,
            Self::Roll => 3,
            Self::Pitch => 4,
            Self::Yaw => 5,
        }
    }
}

/// The three translations of a wheelset, in DOF order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Translation {
    /// Longitudinal (m), forward.
    X,
    /// Lateral (m), left.
    Y,
    /// Vertical (m), up.
    Z,
}

/// The three rotations of a wheel, in DOF order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum WheelRotation {
    /// About x (rad), positive lifts the left side.
    Roll,
    /// About the axle y (rad), the spin perturbation; positive in the forward rolling sense.
    Spin,
    /// About z (rad), positive turns left.
    Yaw,
}

/// A bolster, and with it a bogie: 0 front, 1 rear.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct BolsterId(u8);

impl BolsterId {
    /// The front bogie's bolster.
    pub const FRONT: Self = Self(0);
    /// The rear bogie's bolster.
    pub const REAR: Self = Self(1);
    /// Both, front first.
    pub const ALL: [Self; 2] = [Self::FRONT, Self::REAR];

    /// 0 front, 1 rear.
    pub const fn index(self) -> usize {
        self.0 as usize
    }

    /// The bolster with index `i`, or `None` unless `i < 2`.
    pub const fn new(i: usize) -> Option<Self> {
        if i < 2 { Some(Self(i as u8)) } else { None }
    }

    /// +1 for the front bogie, −1 for the rear: the sign of its x from the car body centre.
    pub const fn sign(self) -> f64 {
        if self.0 == 0 { 1.0 } else { -1.0 }
    }

    /// The bogie's side frame on `side`.
    pub const fn sideframe(self, side: Side) -> SideframeId {
        SideframeId(2 * self.0 + side.index() as u8)
    }

    /// The bogie's wheelsets, leading (front) first.
    pub const fn wheelsets(self) -> [WheelsetId; 2] {
        [WheelsetId(2 * self.0), WheelsetId(2 * self.0 + 1)]
    }
}

/// A side frame: 0 front-left, 1 front-right, 2 rear-left, 3 rear-right.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SideframeId(u8);

impl SideframeId {
    /// All four in index order.
    pub const ALL: [Self; 4] = [Self(0), Self(1), Self(2), Self(3)];

    /// 0‥3.
    pub const fn index(self) -> usize {
        self.0 as usize
    }

    /// The side frame with index `i`, or `None` unless `i < 4`.
    pub const fn new(i: usize) -> Option<Self> {
        if i < 4 { Some(Self(i as u8)) } else { None }
    }

    /// The bogie it belongs to.
    pub const fn bogie(self) -> BolsterId {
        BolsterId(self.0 / 2)
    }

    /// Its side.
    pub const fn side(self) -> Side {
        if self.0.is_multiple_of(2) {
            Side::Left
        } else {
            Side::Right
        }
    }
}

/// A wheelset: 0‥3 from front to back (0 and 1 in the front bogie).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct WheelsetId(u8);

impl WheelsetId {
    /// All four, front to back.
    pub const ALL: [Self; 4] = [Self(0), Self(1), Self(2), Self(3)];

    /// 0‥3.
    pub const fn index(self) -> usize {
        self.0 as usize
    }

    /// The wheelset with index `i`, or `None` unless `i < 4`.
    pub const fn new(i: usize) -> Option<Self> {
        if i < 4 { Some(Self(i as u8)) } else { None }
    }

    /// The bogie it runs in.
    pub const fn bogie(self) -> BolsterId {
        BolsterId(self.0 / 2)
    }

    /// +1 for the leading (front) wheelset of its bogie, −1 for the trailing one: the sign
    /// of its x from the bogie centre.
    pub const fn sign_in_bogie(self) -> f64 {
        if self.0.is_multiple_of(2) { 1.0 } else { -1.0 }
    }

    /// Its wheel on `side`.
    pub const fn wheel(self, side: Side) -> WheelId {
        WheelId(2 * self.0 + side.index() as u8)
    }
}

/// A wheel: `i = 2w + side` (side 0 left, 1 right), i.e. 1L, 1R, 2L, 2R, … in output order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct WheelId(u8);

impl WheelId {
    /// All eight in index order.
    pub const ALL: [Self; 8] = [
        Self(0),
        Self(1),
        Self(2),
        Self(3),
        Self(4),
        Self(5),
        Self(6),
        Self(7),
    ];

    /// 0‥7.
    pub const fn index(self) -> usize {
        self.0 as usize
    }

    /// The wheel with index `i`, or `None` unless `i < 8`.
    pub const fn new(i: usize) -> Option<Self> {
        if i < 8 { Some(Self(i as u8)) } else { None }
    }

    /// The wheelset it belongs to.
    pub const fn wheelset(self) -> WheelsetId {
        WheelsetId(self.0 / 2)
    }

    /// Its side.
    pub const fn side(self) -> Side {
        if self.0.is_multiple_of(2) {
            Side::Left
        } else {
            Side::Right
        }
    }

    /// The other wheel of the same wheelset.
    pub const fn mate(self) -> Self {
        Self(self.0 ^ 1)
    }
}

/// The car body's DOF on `axis`.
pub const fn carbody(axis: Axis) -> DofIndex {
    DofIndex(axis.offset() as u8)
}

/// Bolster `b`'s DOF on `axis`.
pub const fn bolster(b: BolsterId, axis: Axis) -> DofIndex {
    DofIndex((BOLSTER_BASE + 6 * b.index() + axis.offset()) as u8)
}

/// Side frame `s`'s DOF on `axis`.
pub const fn sideframe(s: SideframeId, axis: Axis) -> DofIndex {
    DofIndex((SIDEFRAME_BASE + 6 * s.index() + axis.offset()) as u8)
}

/// Wheelset `w`'s translation `t`.
pub const fn wheelset(w: WheelsetId, t: Translation) -> DofIndex {
    let k = match t {
        Translation::X => 0,
        Translation::Y => 1,
        Translation::Z => 2,
    };
    DofIndex((WHEELSET_BASE + 3 * w.index() + k) as u8)
}

/// Wheel `i`'s rotation `r`.
pub const fn wheel(i: WheelId, r: WheelRotation) -> DofIndex {
    let k = match r {
        WheelRotation::Roll => 0,
        WheelRotation::Spin => 1,
        WheelRotation::Yaw => 2,
    };
    DofIndex((WHEEL_BASE + 3 * i.index() + k) as u8)
}

/// Wheel `i`'s roll.
pub const fn wheel_roll(i: WheelId) -> DofIndex {
    wheel(i, WheelRotation::Roll)
}

/// Wheel `i`'s spin perturbation.
pub const fn wheel_spin(i: WheelId) -> DofIndex {
    wheel(i, WheelRotation::Spin)
}

/// Wheel `i`'s yaw.
pub const fn wheel_yaw(i: WheelId) -> DofIndex {
    wheel(i, WheelRotation::Yaw)
}

/// A rigid body whose motion is six DOFs `(x, y, z, roll, pitch, yaw)` about its centre of
/// gravity. A [`Body::Wheel`] is its wheelset's translations with the wheel's own rotations
/// (its spin is the pitch), so that every connection element sees a six-DOF body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Body {
    /// The car body.
    CarBody,
    /// A bolster.
    Bolster(BolsterId),
    /// A side frame.
    Sideframe(SideframeId),
    /// A wheel: its wheelset's translations and its own roll, spin and yaw.
    Wheel(WheelId),
}

impl Body {
    /// The body's six DOFs in the order x, y, z, roll, pitch (spin for a wheel), yaw.
    pub const fn dofs(self) -> [DofIndex; 6] {
        match self {
            Self::CarBody => six(0),
            Self::Bolster(b) => six(BOLSTER_BASE + 6 * b.index()),
            Self::Sideframe(s) => six(SIDEFRAME_BASE + 6 * s.index()),
            Self::Wheel(i) => {
                let t = WHEELSET_BASE + 3 * i.wheelset().index();
                let r = WHEEL_BASE + 3 * i.index();
                [
                    DofIndex(t as u8),
                    DofIndex((t + 1) as u8),
                    DofIndex((t + 2) as u8),
                    DofIndex(r as u8),
                    DofIndex((r + 1) as u8),
                    DofIndex((r + 2) as u8),
                ]
            }
        }
    }
}

/// Six consecutive DOFs from `base`.
const fn six(base: usize) -> [DofIndex; 6] {
    [
        DofIndex(base as u8),
        DofIndex((base + 1) as u8),
        DofIndex((base + 2) as u8),
        DofIndex((base + 3) as u8),
        DofIndex((base + 4) as u8),
        DofIndex((base + 5) as u8),
    ]
}

/// The name of every DOF, in index order (see [`DofIndex::name`]).
pub const DOF_NAMES: [&str; WAGON_DOF] = [
    "carbody_x",
    "carbody_y",
    "carbody_z",
    "carbody_roll",
    "carbody_pitch",
    "carbody_yaw",
    "bolster_front_x",
    "bolster_front_y",
    "bolster_front_z",
    "bolster_front_roll",
    "bolster_front_pitch",
    "bolster_front_yaw",
    "bolster_rear_x",
    "bolster_rear_y",
    "bolster_rear_z",
    "bolster_rear_roll",
    "bolster_rear_pitch",
    "bolster_rear_yaw",
    "sideframe_fl_x",
    "sideframe_fl_y",
    "sideframe_fl_z",
    "sideframe_fl_roll",
    "sideframe_fl_pitch",
    "sideframe_fl_yaw",
    "sideframe_fr_x",
    "sideframe_fr_y",
    "sideframe_fr_z",
    "sideframe_fr_roll",
    "sideframe_fr_pitch",
    "sideframe_fr_yaw",
    "sideframe_rl_x",
    "sideframe_rl_y",
    "sideframe_rl_z",
    "sideframe_rl_roll",
    "sideframe_rl_pitch",
    "sideframe_rl_yaw",
    "sideframe_rr_x",
    "sideframe_rr_y",
    "sideframe_rr_z",
    "sideframe_rr_roll",
    "sideframe_rr_pitch",
    "sideframe_rr_yaw",
    "wheelset_1_x",
    "wheelset_1_y",
    "wheelset_1_z",
    "wheelset_2_x",
    "wheelset_2_y",
    "wheelset_2_z",
    "wheelset_3_x",
    "wheelset_3_y",
    "wheelset_3_z",
    "wheelset_4_x",
    "wheelset_4_y",
    "wheelset_4_z",
    "wheel_1l_roll",
    "wheel_1l_spin",
    "wheel_1l_yaw",
    "wheel_1r_roll",
    "wheel_1r_spin",
    "wheel_1r_yaw",
    "wheel_2l_roll",
    "wheel_2l_spin",
    "wheel_2l_yaw",
    "wheel_2r_roll",
    "wheel_2r_spin",
    "wheel_2r_yaw",
    "wheel_3l_roll",
    "wheel_3l_spin",
    "wheel_3l_yaw",
    "wheel_3r_roll",
    "wheel_3r_spin",
    "wheel_3r_yaw",
    "wheel_4l_roll",
    "wheel_4l_spin",
    "wheel_4l_yaw",
    "wheel_4r_roll",
    "wheel_4r_spin",
    "wheel_4r_yaw",
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Every named constructor, over every body and axis.
    fn every_index() -> Vec<DofIndex> {
        let mut v = Vec::new();
        for a in Axis::ALL {
            v.push(carbody(a));
        }
        for b in BolsterId::ALL {
            for a in Axis::ALL {
                v.push(bolster(b, a));
            }
        }
        for s in SideframeId::ALL {
            for a in Axis::ALL {
                v.push(sideframe(s, a));
            }
        }
        for w in WheelsetId::ALL {
            for t in [Translation::X, Translation::Y, Translation::Z] {
                v.push(wheelset(w, t));
            }
        }
        for i in WheelId::ALL {
            for r in [WheelRotation::Roll, WheelRotation::Spin, WheelRotation::Yaw] {
                v.push(wheel(i, r));
            }
        }
        v
    }

    #[test]
    fn seventy_eight_unique_indices_in_layout_order() {
        let v = every_index();
        assert_eq!(v.len(), WAGON_DOF);
        // Constructed in layout order, so the indices are exactly 0..78.
        for (k, d) in v.iter().enumerate() {
            assert_eq!(d.get(), k, "{}", d.name());
        }
        let mut names: Vec<&str> = DOF_NAMES.to_vec();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), WAGON_DOF, "DOF names are unique");
        assert_eq!(DofIndex::all().count(), WAGON_DOF);
        assert!(DofIndex::new(WAGON_DOF).is_none());
    }

    #[test]
    fn fixed_layout_spot_checks() {
        assert_eq!(carbody(Axis::Yaw).get(), 5);
        assert_eq!(bolster(BolsterId::REAR, Axis::X).get(), 12);
        assert_eq!(sideframe(SideframeId::ALL[3], Axis::Yaw).get(), 41);
        assert_eq!(wheelset(WheelsetId::ALL[1], Translation::Y).get(), 46);
        assert_eq!(wheel_spin(WheelId::ALL[0]).get(), 55);
        assert_eq!(wheel_yaw(WheelId::ALL[7]).get(), 77);
        assert_eq!(wheel_roll(WheelId::ALL[3]).name(), "wheel_2r_roll");
        assert_eq!(
            sideframe(SideframeId::ALL[2], Axis::Z).name(),
            "sideframe_rl_z"
        );
    }

    #[test]
    fn ids_know_their_relatives() {
        let w = WheelsetId::ALL[3];
        assert_eq!(w.bogie(), BolsterId::REAR);
        assert_eq!(w.sign_in_bogie(), -1.0);
        let i = w.wheel(Side::Right);
        assert_eq!(i.index(), 7);
        assert_eq!(i.mate().index(), 6);
        assert_eq!(i.wheelset(), w);
        assert_eq!(i.side(), Side::Right);
        assert_eq!(BolsterId::FRONT.sideframe(Side::Right).index(), 1);
        assert_eq!(SideframeId::ALL[2].bogie(), BolsterId::REAR);
        assert_eq!(SideframeId::ALL[2].side(), Side::Left);
        // A wheel body: wheelset translations, then the wheel's own rotations.
        let dofs = Body::Wheel(i).dofs().map(DofIndex::get);
        assert_eq!(dofs, [51, 52, 53, 75, 76, 77]);
        assert_eq!(
            Body::Sideframe(SideframeId::ALL[1])
                .dofs()
                .map(DofIndex::get),
            [24, 25, 26, 27, 28, 29]
        );
    }
}

//! Left and right: the one side concept of the wheels, the side frames and the rails.
//!
//! Left is the +y side of the wagon's frame (x forward, y left, z up) in the direction of
//! travel; the track's frame has y to the right, so there the left rail is at y < 0. The
//! wheel on a side runs on that side's rail, and every per-side array (wheels, side
//! frames, rails, the contact table's two sides) is indexed by [`Side::index`].

use core::fmt;

/// Which side: left or right in the direction of travel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Side {
    /// The +y side of the wagon's frame (the track frame's y < 0).
    Left,
    /// The −y side of the wagon's frame (the track frame's y > 0).
    Right,
}

impl Side {
    /// Both sides, left first (the index order of every per-side array).
    pub const BOTH: [Self; 2] = [Self::Left, Self::Right];

    /// +1 for left, −1 for right: the sign σ of the side's y coordinate in the wagon's frame.
    pub const fn sign(self) -> f64 {
        match self {
            Self::Left => 1.0,
            Self::Right => -1.0,
        }
    }

    /// Storage index: 0 for left, 1 for right.
    pub const fn index(self) -> usize {
        match self {
            Self::Left => 0,
            Self::Right => 1,
        }
    }

    /// `"left"` or `"right"`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Left => "left",
            Self::Right => "right",
        }
    }
}

impl fmt::Display for Side {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

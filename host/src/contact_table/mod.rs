//! Wheel and rail profiles, and the contact-geometry tables built from them for core.
//!
//! The pipeline, in the order [`build`] runs it:
//!
//! 1. [`profile`]: read a profile file strictly, interpolate it with a monotone cubic and
//!    sample it every 0.1 mm;
//! 2. [`placement`]: place the wheel on the wheelset and the inclined rail on the track
//!    (gauge, back-to-back), and form the vertical-gap function;
//! 3. [`rigid`]: solve the rigid wheelset's roll and height with both wheels touching, and
//!    find the contact points (local minima of the gap);
//! 4. [`build`](mod@build): do so at every shift of core's grid, assign tread and flange
//!    points, and convert to core's [`ContactTable`](railslip_core::contact::table::ContactTable);
//! 5. [`conicity`]: the equivalent conicity by harmonic linearisation.
//!
//! [`construct`] generates the shipped profiles in `host/profiles/`; [`measured`] reads
//! measured-profile files (MiniProf, CONTACT); [`curving`] states the rolling-radius
//! difference a rigid bogie needs and where a table reaches it.
//!
//! Each rail may have its own profile ([`build_per_rail`]): the two wheel–rail placements
//! are built separately, and the rigid pose couples them. With one profile for both rails
//! ([`build`]) the table is mirror-symmetric to the bit.
//!
//! # Profile file format
//!
//! Besides the measured formats of [`measured`], recognised by their content: plain text,
//! one point per line, two whitespace-separated numbers, the lateral
//! coordinate y and the vertical coordinate z, both in **millimetres**. `#` starts a
//! comment that runs to the end of the line; blank lines are ignored. The reader is
//! strict: a line with one column or three, a token that is not a number, NaN or an
//! infinity, a y that does not strictly increase, or fewer than
//! [`profile::MIN_POINTS`] points is an error naming the file and the 1-based line.
//!
//! - **Wheel files:** y is measured from the **flange back** (the inner face of the rim)
//!   and increases towards the field side (the outer face); the flange is at small y.
//!   z is the **radius offset** from the nominal rolling radius r0: the wheel's radius at
//!   y is r0 + z, so the flange has z > 0 and a coned tread falls towards the field side.
//!   The shipped wheels put the tape circle (z = 0) at y = 70 mm. The vertical flange
//!   back face cannot be represented (y must increase) and is never a contact; a file
//!   starts on the back of the flange tip.
//! - **Rail files:** y is measured from the **rail centreline** and increases towards the
//!   field side (the gauge side is y < 0); z is the height, positive up, conventionally 0
//!   at the top. The rail is given **upright**; its inclination in the sleeper (default
//!   1:20, `--rail-inclination`) is applied by turning it about the file's origin, head
//!   towards the track centre. The file must reach at least 14 mm below the top on the
//!   gauge side, where the gauge is measured.
//!
//! # Geometry
//!
//! Track frame: x forward, y left, z up. The wheelset's shift is positive to the left and
//! is measured at the nominal contact level (one r0 below the axle, in the wheelset's plane
//! of symmetry), which is also the point the roll turns about; see
//! [`railslip_core::contact::table`] for why. A wheelset shifted left brings the left
//! flange to the left rail.
//!
//! The rails are placed so that their gauge faces, 14 mm below the top of the inclined
//! rail, are `--gauge` apart (default 1065 mm, the paper's). The wheels' flange backs are
//! `back-to-back` apart, by default gauge − 76 mm (991 mm on 1067 mm gauge, 989 mm on
//! 1065 mm), i.e. 38 mm from each flange back to its rail's gauge face.
//!
//! Both profiles are sampled on a uniform 0.1 mm grid in their own frames (monotone
//! cubic, Fritsch–Carlson), transformed to the track frame, and folded onto a common
//! 0.1 mm grid as the rail's upper and the wheel's lower envelope, which handles an
//! inclined rail's overhanging gauge face. The **gap function** g(y) is the wheel's height
//! minus the rail's. For a shift, the rigid wheelset's roll is found by a fixed 52-step
//! bisection such that both wheels' smallest gaps are equal, and its height so that they
//! are zero. Contact points are the **local minima** of g with a prominence of at least
//! 1 µm, refined by a least-squares parabola over ±0.5 mm.
//!
//! # Tread and flange points (the flange-contact criterion)
//!
//! Every local minimum of the gap is a candidate contact point. Those with a contact angle
//! of at least 30° ([`FLANGE_ANGLE_RAD`](railslip_core::contact::table::FLANGE_ANGLE_RAD))
//! are flange points, the others tread points. Each wheel keeps, per class, the candidate
//! with the smallest gap, if that gap is at most 0.5 mm
//! ([`FLANGE_GAP_TOLERANCE_M`](railslip_core::contact::table::FLANGE_GAP_TOLERANCE_M)).
//! The wheel is in **flange contact** when it has a flange point. The tolerance is larger
//! than any elastic penetration the simulation reaches (≈ 0.1–0.2 mm), so core never
//! misses a second point the wheel actually presses into; on a 70° flank the gap closes at
//! about 2.7 mm per mm of shift, so the tolerance advances the onset by less than one grid
//! step (0.25 mm). Each point carries its gap; the point with gap 0 is the rigid contact,
//! and a tread lifted more than 0.5 mm by the flange is dropped.
//!
//! # Curvatures, angles, radii
//!
//! Curvatures are fitted by least squares over ±1 mm of the sampled profile, in the local
//! tangent frame (positive convex, 0 on a cone). The rolling radius is r0 plus the wheel
//! profile's z at the contact. The contact angle is the slope of the wheel's tangent in the
//! track frame, including the roll, positive when rising towards the field side.

use std::fmt;

pub mod build;
pub mod cache;
pub mod conicity;
pub mod construct;
pub mod curving;
pub mod measured;
pub mod placement;
pub mod profile;
pub mod rigid;

pub use self::build::{BuiltTable, TableOptions, build, build_per_rail};
pub use self::placement::Wheelset;
pub use self::profile::Profile;

/// A profile file that could not be read or is malformed.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileError {
    /// The file, or the built-in profile's name.
    pub path: String,
    /// The 1-based line, where the problem is on one line.
    pub line: Option<usize>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{}: {}", self.path, line, self.message),
            None => write!(f, "{}: {}", self.path, self.message),
        }
    }
}

impl std::error::Error for ProfileError {}

#[cfg(test)]
mod tests;

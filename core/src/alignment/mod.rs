//! Track alignment: curvature, heading, cant and plan position against distance, and the
//! curve balance at a speed.
//!
//! # What it models
//!
//! One curve between two tangents, as in the paper (§3, "the paper curve": R = 240 m, 50 m
//! transitions, 100 m arc, 65 mm cant, 50 km/h):
//!
//! ```text
//! tangent ─► clothoid (κ: 0 → 1/R, cant: 0 → h) ─► arc (κ = 1/R, cant h) ─► clothoid ─► tangent
//! ```
//!
//! - **Transition** (clothoid): curvature linear in the distance σ into it,
//!   `κ = σ/(R L_t)`, so the heading is `ψ = σ²/(2R L_t)` and the offset from the tangent
//!   `y ≈ σ³/(6R L_t)` (docs/models.md §7), computed exactly by the Fresnel series
//!   (`clothoid.rs`).
//! - **Cant** ramps linearly with the curvature over the transition, `h = h_arc σ/L_t`
//!   (1.3 mm/m on the paper's curve), and the track plane rolls by `φ = asin(h/b_c)`
//!   (`cant.rs`; docs/models.md §7, as in ORVD).
//! - **Arc**: the exact circle. **Exit**: the entry transition mirrored.
//! - **Balance** (`balance.rs`): equilibrium cant, cant deficiency, unbalanced lateral
//!   acceleration `V²κ cos φ − g sin φ` in the canted plane and equilibrium speed, with
//!   g = [`GRAVITY_MPS2`].
//!
//! # Conventions
//!
//! - SI units: m, rad, 1/m, m/s, m/s².
//! - `s` is the distance along the track centre line from the start of the lead-in.
//! - Plan frame: origin at `s = 0`, x along the initial tangent, y to its left, z up. Heading
//!   and curvature are positive turning left (counter-clockwise).
//! - Cant `h ≥ 0` is the outer rail's height over the inner rail; roll is the right-handed
//!   rotation of the track plane about the forward tangent (positive lifts the left rail), so
//!   a left-hand curve has negative roll. See [`TrackPoint`].
//!
//! # Assumptions and validity
//!
//! - Planar alignment, no vertical curves or gradient; the cant rotates the track plane about
//!   the centre line (its height is not tracked).
//! - Symmetric curve (equal transitions); the cant ramp coincides with the clothoid.
//! - Transition deflection `L_t/(2R) ≤ π/2`, the range of the fixed-length Fresnel series.
//! - Points before the start and after the end continue along the tangents.
//!
//! # Sources
//!
//! The paper, §3; docs/parameters.md §1.2 (cant base) and docs/models.md §7 (clothoid, cant ramp, balance
//! table); Abramowitz & Stegun (1964) §7.3 for the Fresnel series.

mod balance;
mod cant;
mod clothoid;
mod layout;
mod params;

pub use self::balance::{CurveBalance, GRAVITY_MPS2};
pub use self::cant::{cant_angle_rad, cant_angle_rate_rad_per_m};
pub use self::layout::{Alignment, Segment, TrackPoint};
pub use self::params::{CANT_BASE_GAUGE_M, CurveDirection, CurveParams, DEFAULT_CANT_BASE_M};

#[cfg(test)]
mod tests;

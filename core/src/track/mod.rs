//! Track: two Timoshenko rails on discrete sleeper supports, as a moving modal window.
//!
//! # Model
//!
//! - **Rails** ([`rail`], [`timoshenko`]): each rail is a Timoshenko beam (shear deformation
//!   and rotary inertia) in vertical and in lateral bending, plus St Venant torsion about the
//!   shear centre. Five fields per rail: lateral v, vertical w, the bending rotations θy
//!   (about the lateral axis) and θz (about the vertical axis), and torsion θx.
//! - **Modes** ([`modes`]): each field is a Fourier series of `MODES` = n_m terms over the
//!   window length L_w: sine terms for v, w and θx, cosine terms for θy and θz, so the rails
//!   are simply (and fork-) supported at the window ends. 10·n_m DOF for two rails. The
//!   modal mass and stiffness are 2 × 2 blocks per mode (diagonal in the mode index).
//! - **Supports** ([`support`]): at every sleeper (0.685 m default), one layer — pad,
//!   sleeper and ballast in series — per rail, vertical on w, lateral on the rail foot
//!   (v − e_foot·θx) and roll on θx. Forces Φᵀ·k·(Φ·q) + Φᵀ·c·(Φ·q̇), with Φ the sine
//!   modes at the sleepers. The step applies ΦᵀΦ in closed form ([`aliasing`]: each mode
//!   folds onto one of the sleeper patterns), O(n_m); the analysis products use Φ itself,
//!   O(n_supports·n_m).
//! - **Head offset**: a lateral force on the rail head acts `head_offset_m` above the shear
//!   centre, so it twists the rail, and the head moves laterally by v + e_head·θx.
//! - **Moving window** ([`moving_window`], [`projection`]): the window is fixed to the
//!   ground and jumps forward by whole bays when the leading contact nears its front end;
//!   a constant projection, precomputed at construction, carries the modal state over, so
//!   the supports stay at the same window positions and no matrix changes while stepping.
//! - **Rail damping** ([`rail`]): stiffness-proportional, C = α·K_beam (loss factor 0.02 at
//!   the pinned-pinned frequency by default). The pinned-pinned modes have nodes at every
//!   sleeper, so only this damping acts on them.
//! - **Integration** ([`newmark`]): modified Newmark-β, average acceleration: the beam
//!   blocks implicit (factored at construction), supports and contact forces explicit at
//!   the predicted state. Exactly stable iff a ratio ρ_e < 1, checked at construction.
//!
//! # Frame and signs
//!
//! Track frame, the same for both rails: x forward along the track, y to the right, z down;
//! right-handed; rotations right-handed about the axes. Displacements are of the shear
//! centre; a downward wheel load is a positive `vertical_n` and deflects the rail to a
//! positive w. Positions are ground coordinates x (m) along the track; the window covers
//! [x₀, x₀ + L_w].
//!
//! # Cost per step
//!
//! | stage | cost |
//! |---|---|
//! | predict, solve, correct | O(n_m) per field (2 × 2 block per mode) |
//! | each contact: [`ModalTrack::point_shapes`], then [`ModalTrack::rail_contact_at`] and [`ModalTrack::add_load_at`] | O(n_m), one `sincos` |
//! | supports | O(n_m) ([`aliasing`]) |
//! | window jump (rare) | O(n_m²) per field |
//!
//! Never O(n_m²) per step: the step is linear in n_m, whatever the window's length.
//!
//! # Using it
//!
//! A coupled step calls the stages in this order (the reasons: contact forces need the
//! predicted rail state; the jump must see the corrected state and no pending load):
//!
//! 1. [`ModalTrack::predict`];
//! 2. at each contact, [`ModalTrack::point_shapes`] (once), [`ModalTrack::rail_contact_at`] →
//!    contact forces → [`ModalTrack::add_load_at`];
//! 3. [`ModalTrack::solve`] (supports, per-mode solve, correct);
//! 4. [`ModalTrack::shift_window_if_due`] with the leading contact's position.
//!
//! [`ModalTrack::step`] does 1–3 for given loads (track-alone runs). The host builds dense
//! matrices for eigen, receptance and static analyses from the structure accessors
//! ([`ModalTrack::bending_mode`], [`ModalTrack::sleeper_shapes`], …) and checks them against
//! the matrix-free products ([`ModalTrack::apply_stiffness`], …).

pub mod aliasing;
mod error;
mod modal_track;
pub mod modes;
pub mod moving_window;
pub mod newmark;
mod params;
pub mod projection;
pub mod rail;
mod state;
#[cfg(feature = "serde")]
mod state_serde;
pub mod support;
pub mod timoshenko;

pub use self::error::TrackError;
pub use self::modal_track::{ModalTrack, TrackEnergy};
pub use self::moving_window::WindowParams;
pub use self::params::{SLEEPER_SPACING_RANGE_M, TIME_STEP_RANGE_S, TrackParams};
pub use self::rail::RailSection;
pub use self::state::{
    FIELDS, Field, ModalVector, PointLoad, RAILS, RailContactPoint, RailLoad, RailPoint, TrackState,
};
pub use self::support::{SupportEquivalent, SupportLayer};
pub use self::timoshenko::{BendingMode, Plane, TorsionMode};

/// The default configuration: 128 modes per field over a window of 32 bays (21.92 m at the
/// default spacing), four modes per bay — the `railslip track` commands' default too. At
/// two modes per bay the mid-span deflection under a point load is 2.6 % low and the
/// sleeper-passing variation of the deflection 35 % low; at four they are 0.5 % and 6 %
/// (against 256 modes). About 96 KiB: place it in a `static` or a `Box`.
pub type DefaultTrack = ModalTrack<128, 31>;

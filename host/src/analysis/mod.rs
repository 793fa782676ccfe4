//! Analysis: what railslip's outputs and models say, computed after or beside the step and
//! never inside it.
//!
//! - [`spectrum`](self::spectrum()) and its helpers: spectra and dominant frequencies of the
//!   creep force factor, and the corrugation wavelength they imply;
//! - [`adhesion_count`]: stick and slip along the curve, counted per contact point, and the
//!   verdict (stick, stick-slip, sliding) over the arc body;
//! - [`wheel_stats`]: each wheel's findings accumulated at the full step rate of a run, and
//!   its summary;
//! - [`track`]: the modal track in dense linear algebra (natural and pinned-pinned modes,
//!   receptance, static deflection);
//! - [`wagon`]: the 78-DOF wagon in dense linear algebra (static wheel loads, linearised
//!   modes).

pub mod adhesion_count;
mod spectrum;
pub mod track;
pub mod wagon;
pub mod wheel_stats;

pub use self::spectrum::{
    DOMINANCE_THRESHOLD, Spectrum, amplitude_at, dominant_frequency_hz, spectrum, wavelength_m,
};

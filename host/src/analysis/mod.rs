//! Analysis of simulation outputs: spectra and dominant frequencies of the creep force
//! factor, and the corrugation wavelength they imply.

mod spectrum;

pub use self::spectrum::{
    DOMINANCE_THRESHOLD, Spectrum, amplitude_at, dominant_frequency_hz, spectrum, wavelength_m,
};

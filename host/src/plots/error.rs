//! What can go wrong drawing the figures: series that do not fit together, or a file
//! that cannot be drawn or written.

use crate::io::WriteError;

/// A figure could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// A column of the run's series does not have one sample per distance sample.
    #[error("figure input: {series} has {len} samples, distance_m has {expected}")]
    SeriesLength {
        /// The column, e.g. `creep_force_factor[3]`.
        series: String,
        /// Its length.
        len: usize,
        /// The length of `distance_m`.
        expected: usize,
    },
    /// `distance_m` does not increase strictly, or a sample of any column is NaN or
    /// infinite.
    #[error("figure input: {series}[{index}] = {value} is not {expected}")]
    Sample {
        /// The column, e.g. `distance_m` or `saturation_value[0]`.
        series: String,
        /// The sample's index.
        index: usize,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// Too few samples to draw a line or take a spectrum.
    #[error("figure input: {len} samples, at least {min} are needed")]
    TooFewSamples {
        /// The number of samples given.
        len: usize,
        /// The minimum.
        min: usize,
    },
    /// A scalar input is NaN, infinite or out of its range.
    #[error("figure input: {name} = {value} is not {expected}")]
    Value {
        /// The field, e.g. `sample_hz`.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must be, e.g. `a finite number > 0`.
        expected: &'static str,
    },
    /// A curve-body range is not finite and increasing, or (the leading wheelset's) holds
    /// fewer than [`super::MIN_SAMPLES`] distance samples.
    #[error(
        "figure input: curve_body_m[{wheelset}] = {from_m}..{to_m} m is not an increasing \
         range{}, with distance samples {first_m}..{last_m} m",
        if *wheelset == 0 { " holding enough samples" } else { "" }
    )]
    CurveBody {
        /// The wheelset, 0-based (0 leads).
        wheelset: usize,
        /// Start of the range, m.
        from_m: f64,
        /// End of the range, m.
        to_m: f64,
        /// First distance sample, m.
        first_m: f64,
        /// Last distance sample, m.
        last_m: f64,
    },
    /// The shipped font could not be loaded (a corrupt build).
    #[error("the figures' font (plots/font/DejaVuSans-subset.ttf) is not a valid font")]
    Font,
    /// plotters failed to draw a figure.
    #[error("cannot draw {path}: {message}")]
    Draw {
        /// The figure's file.
        path: String,
        /// plotters' message.
        message: String,
    },
    /// A figure's file or directory could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
}

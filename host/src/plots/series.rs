//! The figures' input: the decimated time series of one run, by column, and the few facts
//! about the case the figures annotate (curve hand, curve body, sleeper-passing frequency).

use std::ops::Range;

use railslip_core::alignment::CurveDirection;
use railslip_core::sim::WHEELS;

use super::error::PlotError;

/// Number of wheelsets of the wagon (wheelset 1 leads).
pub const WHEELSETS: usize = WHEELS / 2;

/// Fewest samples a figure is drawn from: the spectrum needs 4, a line 2; 16 keeps a
/// spectrum of the curve body from being a handful of bins.
pub const MIN_SAMPLES: usize = 16;

/// A rail of the curve: the outer (high, canted up) or the inner (low) one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rail {
    /// The outer rail.
    High,
    /// The inner rail.
    Low,
}

impl Rail {
    /// Both, high first (the paper's panel order).
    pub const BOTH: [Self; 2] = [Self::High, Self::Low];

    /// `"high rail"` or `"low rail"`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::High => "high rail",
            Self::Low => "low rail",
        }
    }
}

/// One run's series, as `railslip run` records them (decimated to its output rate).
///
/// Wheels are indexed as in [`railslip_core::sim::StepOutput::wheels`]: 1L, 1R, 2L, 2R, …,
/// wheelset 1 leading; every column has one sample per `distance_m` sample.
#[derive(Debug, Clone, Copy)]
pub struct RunSeries<'a> {
    /// The scenario's name, shown in every title.
    pub scenario: &'a str,
    /// Distance of the car body's centre along the track at each sample, m, strictly
    /// increasing (the x axis of the distance figures).
    pub distance_m: &'a [f64],
    /// Sampling rate of the columns, Hz (the run's `--output-hz`); the spectrum needs it.
    pub sample_hz: f64,
    /// Running speed, m/s (> 0): turns a frequency into a corrugation wavelength.
    pub speed_mps: f64,
    /// Creep force factor |F_t| / static wheel load of each wheel, dimensionless.
    pub creep_force_factor: [&'a [f64]; WHEELS],
    /// Saturation value μs·N / static wheel load of each wheel, dimensionless.
    pub saturation_value: [&'a [f64]; WHEELS],
    /// Each wheel's tread and flange points' own creep force factors |F_p| / static wheel
    /// load, dimensionless; an empty slice leaves a point out of the figures.
    pub point_creep_force_factor: [[&'a [f64]; 2]; WHEELS],
    /// The curve's hand, which decides the high rail: right for a left-hand curve.
    pub direction: CurveDirection,
    /// For each wheelset (0 leads), the range of `distance_m` (m, car-body distance) over
    /// which that wheelset runs on the circular arc. The caller accounts for the wheelsets'
    /// offsets from the car body's centre; the figures shade it, zoom into wheelset 0's
    /// and take the spectrum over wheelset 0's. Each is clipped to the samples (a short
    /// run may end before the trailing wheelsets leave the arc); wheelset 0's must keep at
    /// least [`MIN_SAMPLES`] of them.
    pub curve_body_m: [(f64, f64); WHEELSETS],
    /// Sleeper-passing frequency V / sleeper spacing, Hz (> 0), marked on the spectra.
    pub sleeper_passing_hz: f64,
    /// The band (Hz) in which the dominant frequency is sought, the same as the run's
    /// summary uses, so that the spectrum marks the peak the summary reports.
    pub dominant_band_hz: (f64, f64),
}

impl RunSeries<'_> {
    /// Index (0‥7) of the wheel of `wheelset` (0‥3, 0 leads) on `rail`.
    pub fn wheel_index(&self, wheelset: usize, rail: Rail) -> usize {
        // NOTE: a left-hand curve turns toward +y, so the right rail is the outer, high one
        // (alignment::CurveDirection); wheel 2w is left, 2w + 1 right.
        let right = match (self.direction, rail) {
            (CurveDirection::Left, Rail::High) | (CurveDirection::Right, Rail::Low) => 1,
            (CurveDirection::Left, Rail::Low) | (CurveDirection::Right, Rail::High) => 0,
        };
        2 * wheelset + right
    }

    /// `curve_body_m[wheelset]` clipped to the sampled distances, or `None` if they do
    /// not overlap.
    pub fn curve_body_clipped_m(&self, wheelset: usize) -> Option<(f64, f64)> {
        let (from_m, to_m) = self.curve_body_m[wheelset];
        let first_m = self.distance_m.first().copied()?;
        let last_m = self.distance_m.last().copied()?;
        let (from_m, to_m) = (from_m.max(first_m), to_m.min(last_m));
        (from_m < to_m).then_some((from_m, to_m))
    }

    /// The indices of the samples whose distance lies in `[from_m, to_m]`.
    pub fn index_range(&self, from_m: f64, to_m: f64) -> Range<usize> {
        let start = self.distance_m.partition_point(|&d| d < from_m);
        let end = self.distance_m.partition_point(|&d| d <= to_m);
        start..end.max(start)
    }

    /// Checks that the columns fit together and every number is usable.
    ///
    /// # Errors
    ///
    /// [`PlotError`] naming the first column or field that is wrong.
    pub fn validate(&self) -> Result<(), PlotError> {
        let n = self.distance_m.len();
        if n < MIN_SAMPLES {
            return Err(PlotError::TooFewSamples {
                len: n,
                min: MIN_SAMPLES,
            });
        }
        self.validate_scalars()?;
        check_increasing(self.distance_m)?;
        for w in 0..WHEELS {
            check_column(
                &format!("creep_force_factor[{w}]"),
                self.creep_force_factor[w],
                n,
            )?;
            check_column(
                &format!("saturation_value[{w}]"),
                self.saturation_value[w],
                n,
            )?;
            for (k, name) in ["tread", "flange"].iter().enumerate() {
                let column = self.point_creep_force_factor[w][k];
                if !column.is_empty() {
                    check_column(&format!("{name}_creep_force_factor[{w}]"), column, n)?;
                }
            }
        }
        for (w, &(from_m, to_m)) in self.curve_body_m.iter().enumerate() {
            self.check_curve_body(w, from_m, to_m)?;
        }
        Ok(())
    }

    fn validate_scalars(&self) -> Result<(), PlotError> {
        positive("sample_hz", self.sample_hz)?;
        positive("speed_mps", self.speed_mps)?;
        positive("sleeper_passing_hz", self.sleeper_passing_hz)?;
        let (low_hz, high_hz) = self.dominant_band_hz;
        if !(low_hz.is_finite() && low_hz >= 0.0) {
            return Err(PlotError::Value {
                name: "dominant_band_hz.0",
                value: low_hz,
                expected: "a finite number ≥ 0",
            });
        }
        if !(high_hz.is_finite() && high_hz > low_hz) {
            return Err(PlotError::Value {
                name: "dominant_band_hz.1",
                value: high_hz,
                expected: "finite and above dominant_band_hz.0",
            });
        }
        Ok(())
    }

    fn check_curve_body(&self, wheelset: usize, from_m: f64, to_m: f64) -> Result<(), PlotError> {
        let first_m = self.distance_m[0];
        let last_m = self.distance_m[self.distance_m.len() - 1];
        let ordered = from_m.is_finite() && to_m.is_finite() && from_m < to_m;
        // NOTE: the zoom and the spectrum of the leading wheelset's curve body need samples
        // in it, not just an ordered range: require MIN_SAMPLES of them.
        let enough = wheelset != 0 || self.index_range(from_m, to_m).len() >= MIN_SAMPLES;
        if !(ordered && enough) {
            return Err(PlotError::CurveBody {
                wheelset,
                from_m,
                to_m,
                first_m,
                last_m,
            });
        }
        Ok(())
    }
}

fn positive(name: &'static str, value: f64) -> Result<(), PlotError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(PlotError::Value {
            name,
            value,
            expected: "a finite number > 0",
        })
    }
}

fn check_increasing(distance_m: &[f64]) -> Result<(), PlotError> {
    let mut previous = f64::NEG_INFINITY;
    for (index, &value) in distance_m.iter().enumerate() {
        if !(value.is_finite() && value > previous) {
            return Err(PlotError::Sample {
                series: "distance_m".into(),
                index,
                value,
                expected: "finite and above the sample before it",
            });
        }
        previous = value;
    }
    Ok(())
}

fn check_column(series: &str, column: &[f64], expected: usize) -> Result<(), PlotError> {
    if column.len() != expected {
        return Err(PlotError::SeriesLength {
            series: series.into(),
            len: column.len(),
            expected,
        });
    }
    match column.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(PlotError::Sample {
            series: series.into(),
            index,
            value: column[index],
            expected: "finite",
        }),
        None => Ok(()),
    }
}

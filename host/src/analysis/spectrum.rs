//! The amplitude spectrum of a sampled signal, and its dominant frequency.
//!
//! Method: remove the least-squares straight line (a curve's creep force factor drifts
//! through the transitions), apply a Hann window, zero-pad to at least four times the
//! length (a power of two) and take the FFT (rustfft). The single-sided amplitude is
//! 2|X_k| / Σw, so a sinusoid of amplitude A shows a peak of A whatever the window. The
//! dominant frequency is the highest peak in a band, refined by fitting a parabola to the
//! log-amplitude of the peak bin and its neighbours (exact for a Gaussian-like peak;
//! within a few per cent of a bin for the Hann window).

use std::f64::consts::PI;

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

/// A peak below this amplitude is not an oscillation (creep force factor units,
/// dimensionless): 0.5 % of the static wheel load. Calibrated: the sleeper-passing
/// ripple of a wheel rolling freely on tangent is below it, the stick–slip of the paper's
/// Figure 3 (swings of 0.05–0.1) far above it.
pub const DOMINANCE_THRESHOLD: f64 = 0.005;

/// A single-sided amplitude spectrum.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Bin frequencies, Hz, from 0 to the Nyquist frequency.
    pub frequency_hz: Vec<f64>,
    /// Amplitude at each bin, in the signal's unit.
    pub amplitude: Vec<f64>,
}

/// The amplitude spectrum of `samples` taken at `sample_hz` (see the module docs).
/// Fewer than 4 samples give an empty spectrum.
pub fn spectrum(samples: &[f64], sample_hz: f64) -> Spectrum {
    let n = samples.len();
    if n < 4 || sample_hz.is_nan() || sample_hz <= 0.0 {
        return Spectrum {
            frequency_hz: Vec::new(),
            amplitude: Vec::new(),
        };
    }
    let detrended = detrend(samples);
    let window: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / (n - 1) as f64).cos())
        .collect();
    let window_sum: f64 = window.iter().sum();
    let len = (4 * n).next_power_of_two();
    let mut buffer: Vec<Complex<f64>> = detrended
        .iter()
        .zip(window.iter())
        .map(|(x, w)| Complex::new(x * w, 0.0))
        .chain(std::iter::repeat(Complex::new(0.0, 0.0)))
        .take(len)
        .collect();
    FftPlanner::new().plan_fft_forward(len).process(&mut buffer);
    let bins = len / 2 + 1;
    Spectrum {
        frequency_hz: (0..bins)
            .map(|k| k as f64 * sample_hz / len as f64)
            .collect(),
        amplitude: buffer[..bins]
            .iter()
            .map(|c| 2.0 * c.norm() / window_sum)
            .collect(),
    }
}

/// The dominant frequency of `samples` (Hz) in `[min_hz, max_hz]`, or `None` when the
/// highest peak there is below `threshold` (amplitude, the signal's unit) or the band is
/// empty.
pub fn dominant_frequency_hz(
    samples: &[f64],
    sample_hz: f64,
    min_hz: f64,
    max_hz: f64,
    threshold: f64,
) -> Option<f64> {
    let s = spectrum(samples, sample_hz);
    let mut best: Option<usize> = None;
    for (k, (&f, &a)) in s.frequency_hz.iter().zip(s.amplitude.iter()).enumerate() {
        if f < min_hz || f > max_hz || k == 0 || k + 1 >= s.amplitude.len() {
            continue;
        }
        if best.is_none_or(|b| a > s.amplitude[b]) {
            best = Some(k);
        }
    }
    let k = best?;
    if s.amplitude[k] < threshold {
        return None;
    }
    let (l, c, r) = (
        s.amplitude[k - 1].max(f64::MIN_POSITIVE).ln(),
        s.amplitude[k].ln(),
        s.amplitude[k + 1].max(f64::MIN_POSITIVE).ln(),
    );
    let denominator = l - 2.0 * c + r;
    let shift = if denominator < 0.0 {
        (0.5 * (l - r) / denominator).clamp(-0.5, 0.5)
    } else {
        0.0
    };
    let bin_hz = s.frequency_hz[1];
    Some((k as f64 + shift) * bin_hz)
}

/// The amplitude of `samples` (taken at `sample_hz`) at exactly `frequency_hz`, in the
/// signal's unit: one DFT term of the detrended, Hann-windowed series, scaled as
/// [`spectrum`] scales its bins (2|X|/Σw), so a sinusoid of amplitude A at that frequency
/// gives A. 0 for fewer than 4 samples or a frequency outside (0, Nyquist).
pub fn amplitude_at(samples: &[f64], sample_hz: f64, frequency_hz: f64) -> f64 {
    let n = samples.len();
    if n < 4 || !(frequency_hz > 0.0 && frequency_hz < 0.5 * sample_hz) {
        return 0.0;
    }
    let detrended = detrend(samples);
    let (mut re, mut im, mut window_sum) = (0.0, 0.0, 0.0);
    let step = 2.0 * PI * frequency_hz / sample_hz;
    for (i, x) in detrended.iter().enumerate() {
        let w = 0.5 - 0.5 * (2.0 * PI * i as f64 / (n - 1) as f64).cos();
        let (s, c) = (step * i as f64).sin_cos();
        re += w * x * c;
        im -= w * x * s;
        window_sum += w;
    }
    2.0 * (re * re + im * im).sqrt() / window_sum
}

/// Corrugation wavelength λ = V / f, m, for speed `speed_mps` and frequency `frequency_hz`.
pub fn wavelength_m(speed_mps: f64, frequency_hz: f64) -> f64 {
    speed_mps / frequency_hz
}

/// `samples` minus their least-squares straight line.
fn detrend(samples: &[f64]) -> Vec<f64> {
    let n = samples.len() as f64;
    let mean_i = (n - 1.0) / 2.0;
    let mean_x = samples.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, x) in samples.iter().enumerate() {
        let di = i as f64 - mean_i;
        sxy += di * (x - mean_x);
        sxx += di * di;
    }
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    samples
        .iter()
        .enumerate()
        .map(|(i, x)| x - mean_x - slope * (i as f64 - mean_i))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sampled(hz: f64, seconds: f64, f: impl Fn(f64) -> f64) -> Vec<f64> {
        (0..(hz * seconds) as usize)
            .map(|i| f(i as f64 / hz))
            .collect()
    }

    /// A sinusoid on a drifting baseline: the amplitude comes back within 1 % and the
    /// frequency within 0.05 Hz (a fifth of the 0.25 Hz bin of 1 s zero-padded 4×).
    #[test]
    fn recovers_a_sinusoid_on_a_trend() {
        let x = sampled(1000.0, 4.0, |t| {
            0.2 + 0.03 * t + 0.05 * (2.0 * PI * 23.5 * t).sin()
        });
        let f = dominant_frequency_hz(&x, 1000.0, 5.0, 200.0, DOMINANCE_THRESHOLD).unwrap();
        assert!((f - 23.5).abs() < 0.05, "{f}");
        let s = spectrum(&x, 1000.0);
        let peak = s.amplitude.iter().copied().fold(0.0, f64::max);
        assert!((peak / 0.05 - 1.0).abs() < 0.01, "{peak}");
    }

    /// Two tones on a trend: each amplitude comes back within 1 % at its own frequency,
    /// and a frequency between them reads (almost) nothing.
    #[test]
    fn amplitude_at_a_frequency() {
        let x = sampled(2000.0, 5.0, |t| {
            0.3 - 0.01 * t
                + 0.04 * (2.0 * PI * 20.28 * t).sin()
                + 0.01 * (2.0 * PI * 40.56 * t).cos()
        });
        let a1 = amplitude_at(&x, 2000.0, 20.28);
        let a2 = amplitude_at(&x, 2000.0, 40.56);
        assert!((a1 / 0.04 - 1.0).abs() < 0.01, "{a1}");
        assert!((a2 / 0.01 - 1.0).abs() < 0.01, "{a2}");
        assert!(amplitude_at(&x, 2000.0, 30.0) < 1e-4);
        assert_eq!(amplitude_at(&x, 2000.0, 1500.0), 0.0);
    }

    /// The higher of two tones wins, and a band excluding it finds the other.
    #[test]
    fn picks_the_highest_peak_in_the_band() {
        let x = sampled(2000.0, 3.0, |t| {
            0.03 * (2.0 * PI * 23.0 * t).sin() + 0.05 * (2.0 * PI * 47.0 * t).sin()
        });
        let f = dominant_frequency_hz(&x, 2000.0, 5.0, 200.0, DOMINANCE_THRESHOLD).unwrap();
        assert!((f - 47.0).abs() < 0.1, "{f}");
        let f = dominant_frequency_hz(&x, 2000.0, 5.0, 35.0, DOMINANCE_THRESHOLD).unwrap();
        assert!((f - 23.0).abs() < 0.1, "{f}");
    }

    /// A straight line, or a ripple below the threshold, has no dominant frequency.
    #[test]
    fn no_oscillation_gives_none() {
        let x = sampled(1000.0, 2.0, |t| 0.1 + 0.02 * t);
        assert_eq!(
            dominant_frequency_hz(&x, 1000.0, 5.0, 200.0, DOMINANCE_THRESHOLD),
            None
        );
        let x = sampled(1000.0, 2.0, |t| 0.001 * (2.0 * PI * 20.0 * t).sin());
        assert_eq!(
            dominant_frequency_hz(&x, 1000.0, 5.0, 200.0, DOMINANCE_THRESHOLD),
            None
        );
        assert!(spectrum(&[1.0, 2.0], 1000.0).amplitude.is_empty());
    }

    #[test]
    fn wavelength_is_speed_over_frequency() {
        // The paper's check (docs/parameters.md §8): 23.5 Hz at 50 km/h is 0.591 m.
        assert!((wavelength_m(50.0 / 3.6, 23.5) - 0.591).abs() < 5e-4);
    }
}

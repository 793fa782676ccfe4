//! Per-wheel findings over the curve, accumulated step by step at the full step rate (so
//! no slip episode is missed by decimation): slip events, slip distance, peak creep force
//! factor, the margin to saturation, flange contact, and where the slipping happened.

use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::WheelOutput;
use serde::Serialize;

use crate::analysis::{DOMINANCE_THRESHOLD, amplitude_at, dominant_frequency_hz, wavelength_m};

/// Band searched for the dominant oscillation, Hz: above the car-body modes and the
/// transitions' slow drift, below the rails' pinned-pinned resonances.
pub const DOMINANT_BAND_HZ: (f64, f64) = (5.0, 200.0);

/// A wheel's accumulated findings.
#[derive(Debug, Clone, Default)]
pub struct WheelStats {
    slip_events: u32,
    slip_distance_m: f64,
    max_creep_force_factor: f64,
    min_saturation_margin: f64,
    max_flange_normal_n: f64,
    first_slip_m: Option<f64>,
    last_slip_m: Option<f64>,
    was_slipping: bool,
    seen: bool,
    /// Distance run on the curve, m.
    curve_m: f64,
    /// Block means of the creep force factor while the wheel is on the arc.
    arc_cff: Vec<f64>,
    block_sum: f64,
    block_n: u32,
}

/// One wheel's row of the summary.
#[derive(Debug, Clone, Serialize, serde::Deserialize, PartialEq)]
pub struct WheelSummary {
    /// 1–4 from the front.
    pub wheelset: u8,
    /// `high` or `low`.
    pub side: String,
    /// Whether the tread point slipped at least once on the curve.
    pub stick_slip: bool,
    /// Stick→slip transitions on the curve.
    pub slip_events: u32,
    /// Distance run while slipping on the curve, m.
    pub slip_distance_m: f64,
    /// Stick→slip transitions per metre run on the curve, 1/m.
    #[serde(default)]
    pub onsets_per_m: f64,
    /// Amplitude of the creep force factor on the arc at 1, 2 and 3 times the sleeper
    /// passing frequency (dimensionless, single-sided: a sinusoid of amplitude A gives A).
    #[serde(default)]
    pub sleeper_harmonics: [f64; 3],
    /// Dominant frequency of the creep force factor on the arc, Hz (null: no oscillation
    /// above the threshold).
    pub dominant_hz: Option<f64>,
    /// speed / dominant_hz, m.
    pub wavelength_m: Option<f64>,
    /// Peak creep force factor on the curve.
    pub max_creep_force_factor: f64,
    /// Oscillation of the creep force factor on the arc: RMS about its least-squares line
    /// (the amplitude measure of the μk study).
    pub creep_force_oscillation: f64,
    /// Minimum of (saturation value − creep force factor) on the curve; ≤ 0 where it
    /// saturates.
    pub min_saturation_margin: f64,
    /// Peak flange normal force on the curve, N (0: no flange contact).
    pub max_flange_normal_n: f64,
    /// Station of the wheel at its first slip on the curve, m from the curve's start.
    pub first_slip_m: Option<f64>,
    /// Station at its last slip, m from the curve's start.
    pub last_slip_m: Option<f64>,
}

impl WheelStats {
    /// Takes one step's output of this wheel at station `s_m` (m from the curve start),
    /// running `ds_m` per step. `on_curve`/`on_arc` say where the wheel is.
    pub fn observe(&mut self, w: &WheelOutput, s_m: f64, ds_m: f64, on_curve: bool) {
        if !on_curve {
            self.was_slipping = matches!(w.adhesion, Adhesion::Slip);
            return;
        }
        self.curve_m += ds_m;
        let slipping = matches!(w.adhesion, Adhesion::Slip);
        if slipping {
            if !self.was_slipping {
                self.slip_events += 1;
            }
            self.slip_distance_m += ds_m;
            self.first_slip_m.get_or_insert(s_m);
            self.last_slip_m = Some(s_m);
        }
        self.was_slipping = slipping;
        let margin = w.saturation_value - w.creep_force_factor;
        if !self.seen || margin < self.min_saturation_margin {
            self.min_saturation_margin = margin;
        }
        self.seen = true;
        self.max_creep_force_factor = self.max_creep_force_factor.max(w.creep_force_factor);
        self.max_flange_normal_n = self.max_flange_normal_n.max(w.flange_normal_n);
    }

    /// Adds one step's creep force factor to the arc series (block means of `block`
    /// steps: a boxcar filter against aliasing).
    pub fn sample_arc(&mut self, cff: f64, block: u32) {
        self.block_sum += cff;
        self.block_n += 1;
        if self.block_n == block {
            self.arc_cff.push(self.block_sum / f64::from(block));
            self.block_sum = 0.0;
            self.block_n = 0;
        }
    }

    /// The creep force factor on the arc, sampled at the analysis rate.
    pub fn arc_series(&self) -> &[f64] {
        &self.arc_cff
    }

    /// The summary row; `sample_hz` is the arc series' rate, `speed_mps` the speed,
    /// `sleeper_hz` the sleeper passing frequency.
    pub fn summary(
        &self,
        wheelset: u8,
        side: &str,
        sample_hz: f64,
        speed_mps: f64,
        sleeper_hz: f64,
    ) -> WheelSummary {
        let (lo, hi) = DOMINANT_BAND_HZ;
        let dominant = dominant_frequency_hz(&self.arc_cff, sample_hz, lo, hi, DOMINANCE_THRESHOLD);
        WheelSummary {
            wheelset,
            side: side.to_string(),
            stick_slip: self.slip_events > 0,
            slip_events: self.slip_events,
            slip_distance_m: self.slip_distance_m,
            onsets_per_m: if self.curve_m > 0.0 {
                f64::from(self.slip_events) / self.curve_m
            } else {
                0.0
            },
            sleeper_harmonics: [1.0, 2.0, 3.0]
                .map(|k| amplitude_at(&self.arc_cff, sample_hz, k * sleeper_hz)),
            dominant_hz: dominant,
            wavelength_m: dominant.map(|f| wavelength_m(speed_mps, f)),
            max_creep_force_factor: self.max_creep_force_factor,
            creep_force_oscillation: detrended_rms(&self.arc_cff),
            min_saturation_margin: self.min_saturation_margin,
            max_flange_normal_n: self.max_flange_normal_n,
            first_slip_m: self.first_slip_m,
            last_slip_m: self.last_slip_m,
        }
    }
}

/// RMS of `x` about its least-squares straight line (0 for fewer than 3 samples).
pub fn detrended_rms(x: &[f64]) -> f64 {
    let n = x.len();
    if n < 3 {
        return 0.0;
    }
    let nf = n as f64;
    let mean_t = (nf - 1.0) / 2.0;
    let mean_x = x.iter().sum::<f64>() / nf;
    let (mut sxt, mut stt) = (0.0, 0.0);
    for (k, &v) in x.iter().enumerate() {
        let dt = k as f64 - mean_t;
        sxt += dt * (v - mean_x);
        stt += dt * dt;
    }
    let slope = sxt / stt;
    let ss: f64 = x
        .iter()
        .enumerate()
        .map(|(k, &v)| {
            let r = v - mean_x - slope * (k as f64 - mean_t);
            r * r
        })
        .sum();
    (ss / nf).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wheel(slip: bool, cff: f64, sat: f64) -> WheelOutput {
        WheelOutput {
            adhesion: if slip {
                Adhesion::Slip
            } else {
                Adhesion::Stick
            },
            creep_force_factor: cff,
            saturation_value: sat,
            ..WheelOutput::default()
        }
    }

    #[test]
    fn counts_episodes_distance_and_margin_on_the_curve_only() {
        let mut s = WheelStats::default();
        // Off the curve: slipping does not count.
        s.observe(&wheel(true, 0.5, 0.3), -1.0, 0.1, false);
        let pattern = [false, true, true, false, true, false];
        for (k, &slip) in pattern.iter().enumerate() {
            s.observe(
                &wheel(slip, 0.2 + 0.01 * k as f64, 0.3),
                k as f64,
                0.1,
                true,
            );
        }
        let r = s.summary(1, "high", 1000.0, 13.9, 20.0);
        assert_eq!(r.slip_events, 2);
        assert!((r.slip_distance_m - 0.3).abs() < 1e-12);
        assert_eq!((r.first_slip_m, r.last_slip_m), (Some(1.0), Some(4.0)));
        assert!((r.max_creep_force_factor - 0.25).abs() < 1e-12);
        assert!((r.min_saturation_margin - 0.05).abs() < 1e-12);
        assert!(r.stick_slip);
    }

    #[test]
    fn a_slip_that_began_before_the_curve_is_not_a_new_event() {
        let mut s = WheelStats::default();
        s.observe(&wheel(true, 0.3, 0.3), -0.1, 0.1, false);
        s.observe(&wheel(true, 0.3, 0.3), 0.0, 0.1, true);
        assert_eq!(s.summary(1, "low", 1000.0, 13.9, 20.0).slip_events, 0);
    }

    #[test]
    fn the_oscillation_of_a_sine_on_a_ramp_is_its_rms() {
        let x: Vec<f64> = (0..20_000)
            .map(|k| {
                let t = f64::from(k) / 2000.0;
                0.1 + 0.01 * t + 0.05 * (2.0 * std::f64::consts::PI * 23.5 * t).sin()
            })
            .collect();
        // A / √2 for a sinusoid; the ramp is removed.
        assert!((detrended_rms(&x) - 0.05 / 2f64.sqrt()).abs() < 2e-4);
    }

    #[test]
    fn the_arc_series_finds_a_known_oscillation() {
        let mut s = WheelStats::default();
        let step_hz = 10_000.0;
        for k in 0..40_000 {
            let t = f64::from(k) / step_hz;
            s.sample_arc(
                0.2 + 0.05 * (2.0 * std::f64::consts::PI * 23.5 * t).sin(),
                5,
            );
        }
        let r = s.summary(1, "high", 2000.0, 13.9, 20.0);
        let f = r.dominant_hz.unwrap();
        assert!((f - 23.5).abs() < 0.2, "{f}");
        assert!((r.wavelength_m.unwrap() - 13.9 / f).abs() < 1e-12);
    }
}

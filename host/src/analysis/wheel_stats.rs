//! Per-wheel findings over the curve, accumulated step by step at the full step rate (so
//! no slip episode is missed by decimation): the wheel's and each contact point's adhesion
//! accounting and verdict (`adhesion_count`), peak creep force factor, the margin to
//! saturation, flange contact, and the creep force factor's spectrum on the arc.

use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::{FLANGE, TREAD, WheelOutput};
use serde::Serialize;

use super::adhesion_count::{AdhesionCount, Place, Verdict};
use crate::analysis::{DOMINANCE_THRESHOLD, amplitude_at, dominant_frequency_hz, wavelength_m};

/// Band searched for the dominant oscillation, Hz: above the car-body modes and the
/// transitions' slow drift, below the rails' pinned-pinned resonances.
pub const DOMINANT_BAND_HZ: (f64, f64) = (5.0, 200.0);

/// One contact point's accumulated findings.
#[derive(Debug, Clone, Default)]
struct PointStats {
    adhesion: AdhesionCount,
    /// Whether the point carried load anywhere on the curve.
    loaded: bool,
    max_normal_n: f64,
    /// Sums over the arc body: normal force (N·m), frictional power (W·m), distance (m).
    body_normal_n_m: f64,
    body_power_w_m: f64,
    body_m: f64,
    max_power_w: f64,
    max_slip_velocity_mps: f64,
    /// Minimum over the curve of (μs·N_p − |F_p|) / static load, while loaded.
    min_margin: Option<f64>,
}

impl PointStats {
    fn observe(&mut self, w: &WheelOutput, slot: usize, s_m: f64, ds_m: f64, place: Place) {
        let p = &w.points[slot];
        let slipping = matches!(p.adhesion, Adhesion::Slip);
        self.adhesion.observe(slipping, s_m, ds_m, place);
        if place == Place::Off {
            return;
        }
        if place == Place::ArcBody {
            self.body_m += ds_m;
            self.body_normal_n_m += p.normal_n * ds_m;
            self.body_power_w_m += p.frictional_power_w * ds_m;
        }
        if p.normal_n > 0.0 {
            self.loaded = true;
            self.max_normal_n = self.max_normal_n.max(p.normal_n);
            self.max_power_w = self.max_power_w.max(p.frictional_power_w);
            self.max_slip_velocity_mps = self.max_slip_velocity_mps.max(p.slip_velocity_mps);
            let margin = p.saturation_value - p.creep_force_factor;
            self.min_margin = Some(self.min_margin.map_or(margin, |m: f64| m.min(margin)));
        }
    }

    fn summary(&self, kind: &str, sleeper_spacing_m: f64) -> PointSummary {
        let a = &self.adhesion;
        let mean = |x: f64| {
            if self.body_m > 0.0 {
                x / self.body_m
            } else {
                0.0
            }
        };
        PointSummary {
            kind: kind.to_string(),
            verdict: a.verdict(),
            arc_slip_fraction: a.slip_fraction(),
            arc_cycles: a.cycles(),
            cycles_per_bay: a.cycles_per_bay(sleeper_spacing_m),
            transient_onsets: a.transients(),
            slip_events: a.onsets(),
            slip_distance_m: a.slip_distance_m(),
            max_normal_n: self.max_normal_n,
            mean_arc_normal_n: mean(self.body_normal_n_m),
            min_saturation_margin: self.min_margin.unwrap_or(0.0),
            mean_arc_frictional_power_w: mean(self.body_power_w_m),
            max_frictional_power_w: self.max_power_w,
            max_slip_velocity_mps: self.max_slip_velocity_mps,
        }
    }
}

/// A wheel's accumulated findings.
#[derive(Debug, Clone, Default)]
pub struct WheelStats {
    adhesion: AdhesionCount,
    points: [PointStats; 2],
    max_creep_force_factor: f64,
    min_saturation_margin: f64,
    max_flange_normal_n: f64,
    seen: bool,
    /// Sums over the arc body: yaw (rad·m) and distance (m).
    body_yaw_rad_m: f64,
    body_m: f64,
    /// Block means of the creep force factor while the wheel is on the arc.
    arc_cff: Vec<f64>,
    block_sum: f64,
    block_n: u32,
}

/// One contact point's row in a wheel's summary (`docs/contact-accounting.md`).
#[derive(Debug, Clone, Serialize, serde::Deserialize, PartialEq)]
pub struct PointSummary {
    /// `tread` or `flange`.
    pub kind: String,
    /// `stick`, `stick_slip` or `sliding` over the arc body.
    pub verdict: Verdict,
    /// Fraction of the arc body run slipping.
    pub arc_slip_fraction: f64,
    /// Completed stick → slip → stick cycles in the arc body.
    pub arc_cycles: u32,
    /// Completed cycles per sleeper bay in the arc body.
    pub cycles_per_bay: f64,
    /// Onsets on the curve outside the arc body (transition–arc junctions).
    pub transient_onsets: u32,
    /// Stick → slip onsets on the whole curve.
    pub slip_events: u32,
    /// Distance slipping on the curve, m.
    pub slip_distance_m: f64,
    /// Peak normal force on the curve, N.
    pub max_normal_n: f64,
    /// Mean normal force over the arc body, N.
    pub mean_arc_normal_n: f64,
    /// Minimum of (μs·N_p − |F_p|) / static wheel load on the curve while loaded: the
    /// point's own margin to saturation.
    pub min_saturation_margin: f64,
    /// Mean frictional power over the arc body, W.
    pub mean_arc_frictional_power_w: f64,
    /// Peak frictional power on the curve, W.
    pub max_frictional_power_w: f64,
    /// Peak slip velocity on the curve, m/s.
    pub max_slip_velocity_mps: f64,
}

/// One wheel's row of the summary.
#[derive(Debug, Clone, Serialize, serde::Deserialize, PartialEq)]
pub struct WheelSummary {
    /// 1–4 from the front.
    pub wheelset: u8,
    /// `high` or `low`.
    pub side: String,
    /// `stick`, `stick_slip` or `sliding` over the arc body, from the wheel's adhesion.
    pub verdict: Verdict,
    /// Whether the verdict is `stick_slip`.
    pub stick_slip: bool,
    /// Stick → slip onsets of the wheel on the curve.
    pub slip_events: u32,
    /// Distance run while slipping on the curve, m.
    pub slip_distance_m: f64,
    /// Stick → slip onsets per metre run on the curve, 1/m.
    #[serde(default)]
    pub onsets_per_m: f64,
    /// Fraction of the arc body run slipping.
    pub arc_slip_fraction: f64,
    /// Completed stick → slip → stick cycles in the arc body.
    pub arc_cycles: u32,
    /// Completed cycles per sleeper bay in the arc body.
    pub cycles_per_bay: f64,
    /// Onsets on the curve outside the arc body (transition–arc junctions).
    pub transient_onsets: u32,
    /// Amplitude of the creep force factor on the arc at 1, 2 and 3 times the sleeper
    /// passing frequency (dimensionless, single-sided: a sinusoid of amplitude A gives A).
    #[serde(default)]
    pub sleeper_harmonics: [f64; 3],
    /// Amplitude at 2× over that at 1× the sleeper passing frequency: above 1 a doubled
    /// frequency, below 1 a harmonic of the same cycle (null when the first is zero).
    pub harmonic_2_to_1: Option<f64>,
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
    /// Mean yaw of the wheel relative to the track over the arc body, mrad, positive with
    /// its front towards the high rail: the angle of attack (0 when off the arc body).
    #[serde(default)]
    pub angle_of_attack_mrad: f64,
    /// Station of the wheel at its first slip on the curve, m from the curve's start.
    pub first_slip_m: Option<f64>,
    /// Station at its last slip, m from the curve's start.
    pub last_slip_m: Option<f64>,
    /// The contact points that carried load on the curve, tread first.
    pub points: Vec<PointSummary>,
}

impl WheelStats {
    /// Takes one step's output of this wheel at station `s_m` (m from the curve start),
    /// running `ds_m` per step, at `place`.
    pub fn observe(&mut self, w: &WheelOutput, s_m: f64, ds_m: f64, place: Place) {
        let slipping = matches!(w.adhesion, Adhesion::Slip);
        self.adhesion.observe(slipping, s_m, ds_m, place);
        for slot in [TREAD, FLANGE] {
            self.points[slot].observe(w, slot, s_m, ds_m, place);
        }
        if place == Place::Off {
            return;
        }
        if place == Place::ArcBody {
            self.body_m += ds_m;
            self.body_yaw_rad_m += w.yaw_rad * ds_m;
        }
        let margin = w.saturation_value - w.creep_force_factor;
        if !self.seen || margin < self.min_saturation_margin {
            self.min_saturation_margin = margin;
        }
        self.seen = true;
        self.max_creep_force_factor = self.max_creep_force_factor.max(w.creep_force_factor);
        self.max_flange_normal_n = self.max_flange_normal_n.max(w.points[FLANGE].normal_n);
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
    /// `sleeper_spacing_m` the sleeper spacing, `left_is_high` whether the curve's high
    /// rail is the left one (the sign of the angle of attack).
    pub fn summary(
        &self,
        wheelset: u8,
        side: &str,
        sample_hz: f64,
        speed_mps: f64,
        sleeper_spacing_m: f64,
        left_is_high: bool,
    ) -> WheelSummary {
        let (lo, hi) = DOMINANT_BAND_HZ;
        let dominant = dominant_frequency_hz(&self.arc_cff, sample_hz, lo, hi, DOMINANCE_THRESHOLD);
        let sleeper_hz = speed_mps / sleeper_spacing_m;
        let harmonics =
            [1.0, 2.0, 3.0].map(|k| amplitude_at(&self.arc_cff, sample_hz, k * sleeper_hz));
        let a = &self.adhesion;
        let (first_slip_m, last_slip_m) = a.slip_span_m();
        let verdict = a.verdict();
        WheelSummary {
            wheelset,
            side: side.to_string(),
            verdict,
            stick_slip: verdict == Verdict::StickSlip,
            slip_events: a.onsets(),
            slip_distance_m: a.slip_distance_m(),
            onsets_per_m: a.onsets_per_m(),
            arc_slip_fraction: a.slip_fraction(),
            arc_cycles: a.cycles(),
            cycles_per_bay: a.cycles_per_bay(sleeper_spacing_m),
            transient_onsets: a.transients(),
            sleeper_harmonics: harmonics,
            harmonic_2_to_1: (harmonics[0] > 0.0).then(|| harmonics[1] / harmonics[0]),
            dominant_hz: dominant,
            wavelength_m: dominant.map(|f| wavelength_m(speed_mps, f)),
            max_creep_force_factor: self.max_creep_force_factor,
            creep_force_oscillation: detrended_rms(&self.arc_cff),
            min_saturation_margin: self.min_saturation_margin,
            max_flange_normal_n: self.max_flange_normal_n,
            // NOTE: yaw is + turning left, so a front towards a high left rail is + yaw.
            angle_of_attack_mrad: if self.body_m > 0.0 {
                let toward_high = if left_is_high { 1.0 } else { -1.0 };
                1e3 * toward_high * self.body_yaw_rad_m / self.body_m
            } else {
                0.0
            },
            first_slip_m,
            last_slip_m,
            points: [(TREAD, "tread"), (FLANGE, "flange")]
                .iter()
                .filter(|(slot, _)| self.points[*slot].loaded)
                .map(|&(slot, kind)| self.points[slot].summary(kind, sleeper_spacing_m))
                .collect(),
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

    /// The angle of attack is the arc body's mean yaw, in mrad, signed towards the high
    /// rail: only arc-body steps count, and the sign follows which rail is high.
    #[test]
    fn angle_of_attack_is_the_arc_body_mean_towards_the_high_rail() {
        let mut s = WheelStats::default();
        let mut w = wheel(false, 0.1, 0.3);
        for (yaw, place) in [
            (0.050, Place::Junction),
            (0.004, Place::ArcBody),
            (0.006, Place::ArcBody),
        ] {
            w.yaw_rad = yaw;
            s.observe(&w, 0.0, 0.5, place);
        }
        let left_high = s.summary(1, "high", 1000.0, 13.9, 0.695, true);
        assert!((left_high.angle_of_attack_mrad - 5.0).abs() < 1e-12);
        let right_high = s.summary(1, "high", 1000.0, 13.9, 0.695, false);
        assert!((right_high.angle_of_attack_mrad + 5.0).abs() < 1e-12);
        assert_eq!(
            WheelStats::default()
                .summary(1, "high", 1000.0, 13.9, 0.695, true)
                .angle_of_attack_mrad,
            0.0
        );
    }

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
        s.observe(&wheel(true, 0.5, 0.3), -1.0, 0.1, Place::Off);
        let pattern = [false, true, true, false, true, false];
        for (k, &slip) in pattern.iter().enumerate() {
            s.observe(
                &wheel(slip, 0.2 + 0.01 * k as f64, 0.3),
                k as f64,
                0.1,
                Place::ArcBody,
            );
        }
        let r = s.summary(1, "high", 1000.0, 13.9, 0.695, true);
        assert_eq!(r.slip_events, 2);
        assert!((r.slip_distance_m - 0.3).abs() < 1e-12);
        assert_eq!((r.first_slip_m, r.last_slip_m), (Some(1.0), Some(4.0)));
        assert!((r.max_creep_force_factor - 0.25).abs() < 1e-12);
        assert!((r.min_saturation_margin - 0.05).abs() < 1e-12);
        // Two completed cycles, slipping half the arc: fewer than five cycles, so sliding.
        assert_eq!((r.arc_cycles, r.verdict), (2, Verdict::Sliding));
        assert!(!r.stick_slip);
    }

    #[test]
    fn a_slip_that_began_before_the_curve_is_not_a_new_event() {
        let mut s = WheelStats::default();
        s.observe(&wheel(true, 0.3, 0.3), -0.1, 0.1, Place::Off);
        s.observe(&wheel(true, 0.3, 0.3), 0.0, 0.1, Place::Junction);
        assert_eq!(
            s.summary(1, "low", 1000.0, 13.9, 0.695, true).slip_events,
            0
        );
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
        let r = s.summary(1, "high", 2000.0, 13.9, 0.695, true);
        let f = r.dominant_hz.unwrap();
        assert!((f - 23.5).abs() < 0.2, "{f}");
        assert!((r.wavelength_m.unwrap() - 13.9 / f).abs() < 1e-12);
    }
}

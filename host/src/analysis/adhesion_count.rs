//! The accounting of one adhesion history (a wheel's or one contact point's) over a curve,
//! and its verdict: `stick`, `stick_slip` or `sliding`.
//!
//! The criteria are those of `docs/contact-accounting.md`, fixed before any finding was
//! judged with them:
//! - the **arc body** is the circular arc without its first and last
//!   [`JUNCTION_MARGIN_M`]; an onset on the curve outside it is a **transient**;
//! - f, the **slip fraction**, is the distance slipping inside the arc body over its
//!   length; C counts the **completed cycles**, stick → slip onsets inside the arc body
//!   followed by a return to stick inside it;
//! - `sliding` when f ≥ [`SLIDING_FRACTION`], or f ≥ [`MOSTLY_FRACTION`] with
//!   C < [`MIN_CYCLES`]; `stick_slip` when C ≥ [`MIN_CYCLES`] (and f below
//!   [`SLIDING_FRACTION`]); `stick` otherwise.

use serde::{Deserialize, Serialize};

/// Length at each end of the arc that belongs to the junction with the transitions, m:
/// more than a third of the 1:20 cone's kinematic wavelength (13 m at the paper's r₀ and
/// b₀), over which the wheelset settles after the curvature jump; 7 sleeper bays at
/// 0.685 m.
pub const JUNCTION_MARGIN_M: f64 = 5.0;

/// Completed cycles in the arc body that make stick–slip *repeated*.
pub const MIN_CYCLES: u32 = 5;

/// Slip fraction at and above which a wheel slides whatever its cycles.
pub const SLIDING_FRACTION: f64 = 0.9;

/// Slip fraction at and above which a wheel without repeated cycles slides.
pub const MOSTLY_FRACTION: f64 = 0.5;

/// How a wheel or a point meets friction over the arc.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Adhering over the arc body: few or no slips, and slipping for less than half of it.
    Stick,
    /// Repeated stick → slip → stick cycles over the arc body.
    StickSlip,
    /// Slipping over most of the arc body.
    Sliding,
}

impl Verdict {
    /// The verdict of slip fraction `fraction` and `cycles` completed cycles.
    pub fn of(fraction: f64, cycles: u32) -> Self {
        if fraction >= SLIDING_FRACTION || (fraction >= MOSTLY_FRACTION && cycles < MIN_CYCLES) {
            Self::Sliding
        } else if cycles >= MIN_CYCLES {
            Self::StickSlip
        } else {
            Self::Stick
        }
    }

    /// The name used in `summary.json` and the report.
    pub fn name(self) -> &'static str {
        match self {
            Self::Stick => "stick",
            Self::StickSlip => "stick_slip",
            Self::Sliding => "sliding",
        }
    }
}

/// Where a wheel is, for the accounting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Place {
    /// Off the curve: nothing is counted.
    Off,
    /// On a transition or within a junction margin of the arc.
    Junction,
    /// In the arc body.
    ArcBody,
}

/// One adhesion history's counts over the curve.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AdhesionCount {
    was_slipping: bool,
    /// Stick → slip onsets on the curve (transitions and arc).
    onsets: u32,
    /// Distance slipping on the curve, m.
    slip_distance_m: f64,
    /// Station of the first and last slip on the curve, m from its start.
    first_slip_m: Option<f64>,
    last_slip_m: Option<f64>,
    /// Distance run on the curve and in the arc body, m.
    curve_m: f64,
    body_m: f64,
    /// Distance slipping in the arc body, m.
    body_slip_m: f64,
    /// Completed cycles in the arc body, and whether an onset in it awaits its re-stick.
    cycles: u32,
    open_cycle: bool,
    /// Onsets on the curve outside the arc body.
    transients: u32,
}

impl AdhesionCount {
    /// Takes one step: `slipping` now, at station `s_m` (m from the curve start), having
    /// run `ds_m` (m) in the step, at `place`.
    pub fn observe(&mut self, slipping: bool, s_m: f64, ds_m: f64, place: Place) {
        let onset = slipping && !self.was_slipping;
        let restick = !slipping && self.was_slipping;
        self.was_slipping = slipping;
        if place == Place::Off {
            self.open_cycle = false;
            return;
        }
        self.curve_m += ds_m;
        if onset {
            self.onsets += 1;
        }
        if slipping {
            self.slip_distance_m += ds_m;
            self.first_slip_m.get_or_insert(s_m);
            self.last_slip_m = Some(s_m);
        }
        match place {
            Place::ArcBody => {
                self.body_m += ds_m;
                if slipping {
                    self.body_slip_m += ds_m;
                }
                if onset {
                    self.open_cycle = true;
                } else if restick && self.open_cycle {
                    self.cycles += 1;
                    self.open_cycle = false;
                }
            }
            Place::Junction => {
                // NOTE: a cycle that began in the body but ends outside it is not counted.
                self.open_cycle = false;
                if onset {
                    self.transients += 1;
                }
            }
            Place::Off => {}
        }
    }

    /// Stick → slip onsets on the curve.
    pub fn onsets(&self) -> u32 {
        self.onsets
    }

    /// Onsets per metre run on the curve, 1/m.
    pub fn onsets_per_m(&self) -> f64 {
        if self.curve_m > 0.0 {
            f64::from(self.onsets) / self.curve_m
        } else {
            0.0
        }
    }

    /// Distance slipping on the curve, m.
    pub fn slip_distance_m(&self) -> f64 {
        self.slip_distance_m
    }

    /// Stations of the first and last slip on the curve, m from its start.
    pub fn slip_span_m(&self) -> (Option<f64>, Option<f64>) {
        (self.first_slip_m, self.last_slip_m)
    }

    /// The slip fraction f of the arc body (0 when the wheel never ran in it).
    pub fn slip_fraction(&self) -> f64 {
        if self.body_m > 0.0 {
            self.body_slip_m / self.body_m
        } else {
            0.0
        }
    }

    /// Completed cycles C in the arc body.
    pub fn cycles(&self) -> u32 {
        self.cycles
    }

    /// Completed cycles per sleeper bay of `spacing_m` (m) in the arc body.
    pub fn cycles_per_bay(&self, spacing_m: f64) -> f64 {
        if self.body_m > 0.0 {
            f64::from(self.cycles) * spacing_m / self.body_m
        } else {
            0.0
        }
    }

    /// Onsets on the curve outside the arc body.
    pub fn transients(&self) -> u32 {
        self.transients
    }

    /// The verdict over the arc body.
    pub fn verdict(&self) -> Verdict {
        Verdict::of(self.slip_fraction(), self.cycles)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Feeds `pattern` (true = slipping), one metre per step, all at `place`.
    fn run(pattern: &[bool], place: Place) -> AdhesionCount {
        let mut c = AdhesionCount::default();
        for (k, &s) in pattern.iter().enumerate() {
            c.observe(s, k as f64, 1.0, place);
        }
        c
    }

    #[test]
    fn the_verdict_table_of_the_accounting_document() {
        assert_eq!(Verdict::of(0.95, 40), Verdict::Sliding);
        assert_eq!(Verdict::of(0.6, 2), Verdict::Sliding);
        assert_eq!(Verdict::of(0.6, 5), Verdict::StickSlip);
        assert_eq!(Verdict::of(0.2, 5), Verdict::StickSlip);
        assert_eq!(Verdict::of(0.2, 4), Verdict::Stick);
        assert_eq!(Verdict::of(0.0, 0), Verdict::Stick);
    }

    #[test]
    fn a_slide_over_the_whole_arc_is_sliding_with_no_cycle() {
        let c = run(&[true; 100], Place::ArcBody);
        assert_eq!((c.cycles(), c.slip_fraction()), (0, 1.0));
        assert_eq!(c.verdict(), Verdict::Sliding);
    }

    #[test]
    fn alternating_stick_and_slip_counts_every_completed_cycle() {
        // 10 cycles of 2 m stick and 2 m slip, then stick: f = 20/44.
        let mut p = Vec::new();
        for _ in 0..10 {
            p.extend([false, false, true, true]);
        }
        p.extend([false; 4]);
        let c = run(&p, Place::ArcBody);
        assert_eq!(c.cycles(), 10);
        assert!((c.slip_fraction() - 20.0 / 44.0).abs() < 1e-12);
        assert_eq!(c.verdict(), Verdict::StickSlip);
        assert!((c.cycles_per_bay(0.5) - 10.0 * 0.5 / 44.0).abs() < 1e-12);
    }

    #[test]
    fn a_slip_at_the_junction_is_a_transient_not_a_cycle() {
        let mut c = AdhesionCount::default();
        c.observe(false, 0.0, 1.0, Place::Junction);
        c.observe(true, 1.0, 1.0, Place::Junction);
        c.observe(false, 2.0, 1.0, Place::Junction);
        for k in 3..50 {
            c.observe(false, k as f64, 1.0, Place::ArcBody);
        }
        assert_eq!((c.transients(), c.cycles(), c.onsets()), (1, 0, 1));
        assert_eq!(c.verdict(), Verdict::Stick);
    }

    #[test]
    fn a_cycle_cut_by_the_end_of_the_body_is_not_completed() {
        let mut c = AdhesionCount::default();
        c.observe(false, 0.0, 1.0, Place::ArcBody);
        c.observe(true, 1.0, 1.0, Place::ArcBody);
        c.observe(true, 2.0, 1.0, Place::Junction);
        c.observe(false, 3.0, 1.0, Place::Junction);
        assert_eq!(c.cycles(), 0);
    }

    #[test]
    fn a_slip_begun_before_the_curve_is_no_onset() {
        let mut c = AdhesionCount::default();
        c.observe(true, -1.0, 1.0, Place::Off);
        c.observe(true, 0.0, 1.0, Place::Junction);
        assert_eq!((c.onsets(), c.transients()), (0, 0));
        assert_eq!(c.slip_distance_m(), 1.0);
    }
}

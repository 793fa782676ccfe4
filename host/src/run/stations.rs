//! Where each wheel is on the alignment, and which rail is high: the geometry the summary
//! needs to say "over the curve" per wheel.

use railslip_core::alignment::CurveDirection;
use railslip_core::sim::SimParams;

use crate::analysis::adhesion_count::{JUNCTION_MARGIN_M, Place};

/// The stretches of the alignment, stations in m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveStations {
    /// Start of the entry transition.
    pub curve_start_m: f64,
    /// Start of the circular arc (the curve body).
    pub arc_start_m: f64,
    /// End of the circular arc.
    pub arc_end_m: f64,
    /// End of the exit transition.
    pub curve_end_m: f64,
    /// End of the alignment.
    pub total_m: f64,
}

impl CurveStations {
    /// The stations of `p`'s curve.
    pub fn of(p: &SimParams) -> Self {
        let c = &p.curve;
        let curve_start_m = c.lead_in_m;
        let arc_start_m = curve_start_m + c.transition_m;
        let arc_end_m = arc_start_m + c.arc_m;
        let curve_end_m = arc_end_m + c.transition_m;
        Self {
            curve_start_m,
            arc_start_m,
            arc_end_m,
            curve_end_m,
            total_m: curve_end_m + c.lead_out_m,
        }
    }

    /// Whether station `s_m` is on the curve (transitions or arc).
    pub fn on_curve(&self, s_m: f64) -> bool {
        (self.curve_start_m..=self.curve_end_m).contains(&s_m)
    }

    /// Where station `s_m` is for the adhesion accounting: off the curve, in a junction
    /// (a transition, or within [`JUNCTION_MARGIN_M`] of an arc end) or in the arc body.
    pub fn place(&self, s_m: f64) -> Place {
        let body = (self.arc_start_m + JUNCTION_MARGIN_M)..=(self.arc_end_m - JUNCTION_MARGIN_M);
        if body.contains(&s_m) {
            Place::ArcBody
        } else if self.on_curve(s_m) {
            Place::Junction
        } else {
            Place::Off
        }
    }

    /// Whether station `s_m` is on the arc.
    pub fn on_arc(&self, s_m: f64) -> bool {
        (self.arc_start_m..=self.arc_end_m).contains(&s_m)
    }
}

/// Each wheelset's station offset from the car body's centre, m, wheelset 1 (leading)
/// first: ±(bogie half distance ± half wheelbase).
pub fn wheelset_offsets_m(p: &SimParams) -> [f64; 4] {
    let g = &p.wagon.geometry;
    let (b, a) = (g.bogie_half_distance_m, g.half_wheelbase_m);
    [b + a, b - a, -(b - a), -(b + a)]
}

/// The car body station at which a full run stops: the trailing wheelset 10 m past the
/// end of the exit transition, or as far as the alignment allows with 3 m to spare for the
/// track window ahead of the leading wheelset.
pub fn end_station_m(p: &SimParams) -> f64 {
    let s = CurveStations::of(p);
    let off = wheelset_offsets_m(p);
    let wanted = s.curve_end_m - off[3] + 10.0;
    wanted.min(s.total_m - off[0] - 3.0).max(p.start_m)
}

/// Whether wheel side 0 (left) runs on the high rail: true on a right-hand curve.
pub fn left_is_high(p: &SimParams) -> bool {
    matches!(p.curve.direction, CurveDirection::Right)
}

/// "high" or "low" for wheel index `i` (order 1L, 1R, 2L, …).
pub fn rail_of(p: &SimParams, i: usize) -> &'static str {
    let left = i.is_multiple_of(2);
    if left == left_is_high(p) {
        "high"
    } else {
        "low"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_stations_and_sides() {
        let p = SimParams::paper_240m();
        let s = CurveStations::of(&p);
        assert_eq!(
            (
                s.curve_start_m,
                s.arc_start_m,
                s.arc_end_m,
                s.curve_end_m,
                s.total_m
            ),
            (50.0, 100.0, 200.0, 250.0, 300.0)
        );
        // Left-hand curve: the right rail (odd wheel indices) is high.
        assert_eq!(rail_of(&p, 0), "low");
        assert_eq!(rail_of(&p, 1), "high");
        let off = wheelset_offsets_m(&p);
        assert!(off[0] > off[1] && off[1] > off[2] && off[2] > off[3]);
        let end = end_station_m(&p);
        assert!(
            end + off[3] >= s.curve_end_m,
            "trailing wheelset leaves the curve"
        );
        assert!(end + off[0] <= s.total_m - 3.0);
    }
}

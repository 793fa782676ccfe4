//! The decimated time series a run keeps for `timeseries.csv` and the figures: the state
//! at every `every`-th step (instantaneous values, as the CSV documents).

use std::io::Write;

use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::{PointOutput, StepOutput, WHEELS, WheelOutput};

/// The quantities kept per wheel, with their CSV column suffixes: the wheel's (track
/// frame, `docs/contact-accounting.md`), then the tread point's (`tread_`) and the flange
/// point's (`flange_`), each in its own contact plane.
pub const WHEEL_COLUMNS: [&str; COLUMNS] = [
    "normal_n",
    "fx_n",
    "fy_n",
    "creep_force_factor",
    "saturation_value",
    "slip",
    "tread_normal_n",
    "tread_fx_n",
    "tread_fy_n",
    "tread_creep_force_factor",
    "tread_saturation_value",
    "tread_slip",
    "tread_slip_velocity_mps",
    "tread_frictional_power_w",
    "flange_normal_n",
    "flange_fx_n",
    "flange_fy_n",
    "flange_creep_force_factor",
    "flange_saturation_value",
    "flange_slip",
    "flange_slip_velocity_mps",
    "flange_frictional_power_w",
];

/// Columns per wheel.
pub const COLUMNS: usize = 6 + 2 * POINT_COLUMNS;

/// Columns per contact point.
const POINT_COLUMNS: usize = 8;

// NOTE: the indices follow `wheel_values` and `WHEEL_COLUMNS`; readers go through the
// named accessors of `TimeSeries`, so only this file knows them.
/// Index of the wheel's creep force factor in [`WHEEL_COLUMNS`].
const CREEP_FORCE_FACTOR: usize = 3;
/// Index of the wheel's saturation value.
const SATURATION_VALUE: usize = 4;
/// Index of each point's creep force factor (tread, flange).
const POINT_CREEP_FORCE_FACTOR: [usize; 2] = [6 + 3, 6 + POINT_COLUMNS + 3];

fn flag(a: Adhesion) -> f64 {
    f64::from(u8::from(matches!(a, Adhesion::Slip)))
}

fn wheel_values(w: &WheelOutput) -> [f64; COLUMNS] {
    let point = |p: &PointOutput| {
        [
            p.normal_n,
            p.fx_n,
            p.fy_n,
            p.creep_force_factor,
            p.saturation_value,
            flag(p.adhesion),
            p.slip_velocity_mps,
            p.frictional_power_w,
        ]
    };
    let mut v = [0.0; COLUMNS];
    v[..6].copy_from_slice(&[
        w.normal_n,
        w.fx_n,
        w.fy_n,
        w.creep_force_factor,
        w.saturation_value,
        flag(w.adhesion),
    ]);
    v[6..6 + POINT_COLUMNS].copy_from_slice(&point(&w.points[0]));
    v[6 + POINT_COLUMNS..].copy_from_slice(&point(&w.points[1]));
    v
}

/// Decimated samples of a run.
#[derive(Debug, Clone, Default)]
pub struct TimeSeries {
    /// Sample rate, Hz.
    pub sample_hz: f64,
    /// Car body station, m.
    pub distance_m: Vec<f64>,
    /// Time, s.
    pub time_s: Vec<f64>,
    /// Per wheel (order 1L, 1R, …) and per [`WHEEL_COLUMNS`] entry.
    pub wheels: [[Vec<f64>; COLUMNS]; WHEELS],
}

impl TimeSeries {
    /// An empty record at `sample_hz`, with room for `capacity` samples.
    pub fn new(sample_hz: f64, capacity: usize) -> Self {
        let mut r = Self {
            sample_hz,
            ..Self::default()
        };
        r.distance_m.reserve(capacity);
        r.time_s.reserve(capacity);
        for w in &mut r.wheels {
            for c in w {
                c.reserve(capacity);
            }
        }
        r
    }

    /// Appends one step's output.
    pub fn push(&mut self, out: &StepOutput) {
        self.distance_m.push(out.distance_m);
        self.time_s.push(out.time_s);
        for (cols, w) in self.wheels.iter_mut().zip(out.wheels.iter()) {
            for (c, v) in cols.iter_mut().zip(wheel_values(w)) {
                c.push(v);
            }
        }
    }

    /// Wheel `wheel`'s creep force factor (order 1L, 1R, …).
    pub fn creep_force_factor(&self, wheel: usize) -> &[f64] {
        &self.wheels[wheel][CREEP_FORCE_FACTOR]
    }

    /// Wheel `wheel`'s saturation value.
    pub fn saturation_value(&self, wheel: usize) -> &[f64] {
        &self.wheels[wheel][SATURATION_VALUE]
    }

    /// Wheel `wheel`'s creep force factor at each contact point: tread, flange.
    pub fn point_creep_force_factor(&self, wheel: usize) -> [&[f64]; 2] {
        POINT_CREEP_FORCE_FACTOR.map(|c| self.wheels[wheel][c].as_slice())
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time_s.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.time_s.is_empty()
    }

    /// Writes the CSV: `distance_m,time_s`, then `w{ws}{l|r}_{quantity}` per wheel.
    ///
    /// # Errors
    ///
    /// The writer's I/O error.
    pub fn write_csv(&self, mut out: impl Write) -> std::io::Result<()> {
        let mut header = String::from("distance_m,time_s");
        for i in 0..WHEELS {
            for c in WHEEL_COLUMNS {
                header.push_str(&format!(",{}_{c}", wheel_label(i)));
            }
        }
        writeln!(out, "{header}")?;
        let mut line = String::new();
        for k in 0..self.len() {
            line.clear();
            line.push_str(&format!("{},{}", self.distance_m[k], self.time_s[k]));
            for w in &self.wheels {
                for (name, c) in WHEEL_COLUMNS.iter().zip(w) {
                    if name.ends_with("slip") {
                        line.push_str(&format!(",{}", c[k] as u8));
                    } else {
                        line.push_str(&format!(",{}", c[k]));
                    }
                }
            }
            writeln!(out, "{line}")?;
        }
        Ok(())
    }
}

/// `w1l`, `w1r`, `w2l`, … for wheel index `i`.
pub fn wheel_label(i: usize) -> String {
    format!(
        "w{}{}",
        i / 2 + 1,
        if i.is_multiple_of(2) { 'l' } else { 'r' }
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_accessors_read_the_columns_they_are_named_for() {
        assert_eq!(WHEEL_COLUMNS[CREEP_FORCE_FACTOR], "creep_force_factor");
        assert_eq!(WHEEL_COLUMNS[SATURATION_VALUE], "saturation_value");
        assert_eq!(
            POINT_CREEP_FORCE_FACTOR.map(|c| WHEEL_COLUMNS[c]),
            ["tread_creep_force_factor", "flange_creep_force_factor"]
        );
    }
}

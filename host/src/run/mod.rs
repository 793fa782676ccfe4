//! One run of a scenario: step the plant over the curve, accumulate each wheel's findings
//! at the full step rate, keep a decimated record, and summarise.
//!
//! Data flow: [`Scenario`] → [`Plant`] → per-step [`WheelStats`] and [`Record`] →
//! [`Summary`]. `railslip run`, `sweep` and `report` all go through [`simulate`].

pub mod record;
pub mod stations;
pub mod summary;
pub mod wheel_stats;

use std::time::Instant;

use railslip_core::sim::WHEELS;

pub use self::record::Record;
use self::stations::{CurveStations, end_station_m, left_is_high, rail_of, wheelset_offsets_m};
pub use self::summary::Summary;
use self::wheel_stats::WheelStats;
use crate::HostError;
use crate::plant::Plant;
use crate::scenario::Scenario;

/// Rate of the series the dominant frequencies are taken from, Hz (block means of the
/// step-rate signal, so a 2 kHz series carries 0–1 kHz without aliasing the rails'
/// pinned-pinned ripple into the stick–slip band).
pub const ANALYSIS_HZ: f64 = 2000.0;

/// How to run.
#[derive(Default)]
pub struct RunOptions {
    /// Run exactly this many steps instead of over the whole curve.
    pub steps: Option<u64>,
    /// Keep a record at this rate, Hz (`None`: no record).
    pub output_hz: Option<f64>,
    /// Continue this plant (restored from a snapshot) instead of building a new one.
    pub plant: Option<Box<dyn Plant>>,
}

/// What a run produced.
pub struct RunResult {
    /// The summary.
    pub summary: Summary,
    /// The decimated record (empty without `output_hz`).
    pub record: Record,
    /// The plant after the last step (for snapshots).
    pub plant: Box<dyn Plant>,
    /// Per wheel, the arc series of the creep force factor at `summary.analysis_hz`.
    pub arc_series: Vec<Vec<f64>>,
}

/// Steps `scenario` and summarises; `progress` gets the fraction done (0–1) now and then.
///
/// # Errors
///
/// Building the plant ([`Scenario::build`]), or [`HostError::Simulation`] when a step
/// faults (divergence), naming the step and station.
pub fn simulate(
    scenario: &Scenario,
    options: RunOptions,
    progress: &mut dyn FnMut(f64),
) -> Result<RunResult, HostError> {
    let mut plant = match options.plant {
        Some(p) => p,
        None => scenario.build()?,
    };
    let p = *plant.params();
    let h = p.step_s;
    let stations = CurveStations::of(&p);
    let offsets = wheelset_offsets_m(&p);
    let start_m = plant.output().distance_m;
    let end_m = end_station_m(&p);
    let total_steps = options.steps.unwrap_or_else(|| {
        let speed = plant.output().speed_mps;
        ((end_m - start_m).max(0.0) / (speed * h)).ceil() as u64
    });
    let block = ((1.0 / (h * ANALYSIS_HZ)).round() as u32).max(1);
    let analysis_hz = 1.0 / (f64::from(block) * h);
    let every = options
        .output_hz
        .map(|hz| ((1.0 / (h * hz)).round() as u64).max(1));
    let mut record = Record::new(
        every.map_or(0.0, |e| 1.0 / (e as f64 * h)),
        every.map_or(0, |e| (total_steps / e) as usize + 1),
    );
    let mut stats: [WheelStats; WHEELS] = Default::default();
    let wall = Instant::now();
    let report_every = (total_steps / 200).max(1);
    for k in 0..total_steps {
        let before_m = plant.output().distance_m;
        let out = plant.step().map_err(|e| HostError::Simulation {
            scenario: scenario.name.clone(),
            message: format!("{e} (step {}, car body at {before_m:.2} m)", k + 1),
        })?;
        let ds = out.speed_mps * h;
        for (i, (s, w)) in stats.iter_mut().zip(out.wheels.iter()).enumerate() {
            let station = out.distance_m + offsets[i / 2];
            s.observe(
                w,
                station - stations.curve_start_m,
                ds,
                stations.on_curve(station),
            );
            if stations.on_arc(station) {
                s.sample_arc(w.creep_force_factor, block);
            }
        }
        if every.is_some_and(|e| (k + 1) % e == 0) {
            record.push(out);
        }
        if k % report_every == 0 {
            progress(k as f64 / total_steps as f64);
        }
    }
    progress(1.0);
    let wall_s = wall.elapsed().as_secs_f64();
    let out = *plant.output();
    let sim_s = total_steps as f64 * h;
    let mut wheels = Vec::with_capacity(WHEELS);
    let mut arc_series = Vec::with_capacity(WHEELS);
    // High rail first: the left wheel (even index) is high on a right-hand curve.
    let high_first = usize::from(!left_is_high(&p));
    for ws in 0..4 {
        for i in [2 * ws + high_first, 2 * ws + 1 - high_first] {
            let row = stats[i].summary(
                (ws + 1) as u8,
                rail_of(&p, i),
                analysis_hz,
                out.speed_mps,
                out.speed_mps / p.track.sleeper_spacing_m,
            );
            wheels.push(row);
        }
    }
    for s in &stats {
        arc_series.push(s.arc_series().to_vec());
    }
    let summary = Summary {
        scenario: scenario.name.clone(),
        speed_m_s: out.speed_mps,
        sleeper_passing_hz: out.speed_mps / p.track.sleeper_spacing_m,
        sim_s,
        wall_s,
        realtime_factor: if wall_s > 0.0 { sim_s / wall_s } else { 0.0 },
        steps: out.step,
        state_hash: format!("{:016x}", plant.state_hash()),
        analysis_hz,
        wheels,
    };
    Ok(RunResult {
        summary,
        record,
        plant,
        arc_series,
    })
}

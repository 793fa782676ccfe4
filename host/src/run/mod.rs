//! One run of a scenario: step the plant over the curve, accumulate each wheel's findings
//! at the full step rate, keep a decimated record, and summarise.
//!
//! Data flow: [`Scenario`] → [`Plant`] → per-step [`WheelStats`] and [`TimeSeries`] →
//! [`Summary`]. `railslip run`, `sweep` and `report` all go through [`simulate`].

pub mod stations;
pub mod summary;
pub mod time_series;

use std::time::Instant;

use railslip_core::sim::WHEELS;

use self::stations::{CurveStations, end_station_m, left_is_high, rail_of, wheelset_offsets_m};
pub use self::summary::{ResolutionSummary, StartSummary, Summary};
pub use self::time_series::TimeSeries;
use crate::analysis::wheel_stats::WheelStats;
use crate::plant::Plant;
use crate::scenario::{Scenario, ScenarioError};
use crate::show::num;
use crate::{HostError, limits};

/// Rate of the series the dominant frequencies are taken from, Hz (block means of the
/// step-rate signal, so a 2 kHz series carries 0–1 kHz without aliasing the rails'
/// pinned-pinned ripple into the stick–slip band).
pub const ANALYSIS_HZ: f64 = 2000.0;

/// Samples of the record reserved up front at most; a longer record grows as it fills
/// (its total is bounded by [`limits::MEMORY_MIB`] before the run).
const RESERVED_SAMPLES: u64 = 1 << 20;

/// Bytes one record sample keeps: distance, time and the [`time_series::COLUMNS`] quantities per
/// wheel, as f64.
pub const RECORD_SAMPLE_BYTES: u64 = 8 * (2 + time_series::COLUMNS as u64 * WHEELS as u64);

/// Bytes one arc-series sample keeps, all wheels, with the spectrum's complex work buffer.
const ARC_SAMPLE_BYTES: u64 = WHEELS as u64 * (8 + 16);

/// What a run will do, worked out and checked against [`limits`] before its first step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunPlan {
    /// Steps to run.
    pub total_steps: u64,
    /// Steps per analysis block (the arc series' rate is 1 / (block h)).
    pub block: u32,
    /// Steps per record sample (`None`: no record).
    pub every: Option<u64>,
    /// Record samples the run will keep.
    pub record_samples: u64,
}

impl RunPlan {
    /// The plan for `scenario` from car-body station and speed `start` (m, m/s): `steps`
    /// steps or (`None`) up to [`end_station_m`]; a record at `output_hz`; with `figures`,
    /// also the samples the figures need on the leading wheelset's arc.
    ///
    /// # Errors
    ///
    /// The scenario's or the flag's error when the run needs more steps than
    /// [`limits::STEPS`], more memory than [`limits::MEMORY_MIB`], or (with `figures`) gives
    /// the figures fewer than [`crate::plots::MIN_SAMPLES`] samples on the arc: `arc_m`
    /// when no output rate could, `--output-hz` otherwise.
    pub fn new(
        scenario: &Scenario,
        start: (f64, f64),
        steps: Option<u64>,
        output_hz: Option<f64>,
        figures: bool,
    ) -> Result<Self, HostError> {
        let p = &scenario.params;
        let h = p.step_s;
        let (start_m, speed_mps) = start;
        let needed_steps = match steps {
            Some(n) => {
                limits::STEPS
                    .check(n as f64, &format!("--steps {n}"), "")
                    .map_err(HostError::Usage)?;
                n as f64
            }
            None => {
                let end_m = end_station_m(p);
                let needed = ((end_m - start_m).max(0.0) / (speed_mps * h)).ceil();
                let what = format!(
                    "the run from {} m to {} m at {} km/h in steps of {} s",
                    num(start_m),
                    num(end_m),
                    num(speed_mps * 3.6),
                    num(h)
                );
                limits::STEPS
                    .check(needed, &what, "")
                    .map_err(|m| ScenarioError::whole(&scenario.origin, m))?;
                needed
            }
        };
        // NOTE: checked above: a whole number of at most the steps limit, so it fits.
        let total_steps = needed_steps as u64;
        let block = ((1.0 / (h * ANALYSIS_HZ)).round() as u32).max(1);
        let every = output_hz.map(|hz| ((1.0 / (h * hz)).round() as u64).max(1));
        let record_samples = every.map_or(0, |e| total_steps / e + 1);
        let stations = CurveStations::of(p);
        let arc_steps = (stations.arc_end_m - stations.arc_start_m) / (speed_mps * h);
        let arc_samples = arc_steps.min(needed_steps) / f64::from(block);
        let bytes = record_samples as f64 * RECORD_SAMPLE_BYTES as f64
            + arc_samples * ARC_SAMPLE_BYTES as f64;
        let what = match output_hz {
            Some(hz) => format!(
                "the record of {} steps at --output-hz {} ({} samples) with the arc series",
                num(needed_steps),
                num(hz),
                num(record_samples as f64)
            ),
            None => format!("the arc series of {} steps", num(needed_steps)),
        };
        let instead = if output_hz.is_some() {
            "lower --output-hz"
        } else {
            ""
        };
        limits::MEMORY_MIB
            .check((bytes / limits::MIB).ceil(), &what, instead)
            .map_err(HostError::Usage)?;
        let plan = Self {
            total_steps,
            block,
            every,
            record_samples,
        };
        if figures && let Some(hz) = output_hz {
            plan.check_figure_samples(scenario, speed_mps, hz)?;
        }
        Ok(plan)
    }

    /// The figures zoom into and take the spectrum of the leading wheelset's arc, so they
    /// need [`crate::plots::MIN_SAMPLES`] record samples on it.
    fn check_figure_samples(
        &self,
        scenario: &Scenario,
        speed_mps: f64,
        output_hz: f64,
    ) -> Result<(), HostError> {
        let p = &scenario.params;
        let h = p.step_s;
        let arc_m = p.curve.arc_m;
        // NOTE: one more than the minimum: the samples' phase against the arc's ends may
        // lose one.
        let needed = (crate::plots::MIN_SAMPLES + 1) as f64;
        let spacing_m = |every: u64| speed_mps * h * every as f64;
        let every = self.every.unwrap_or(1);
        if arc_m / spacing_m(every) >= needed {
            return Ok(());
        }
        let arc_s = arc_m / speed_mps;
        let coarsest = (arc_m / (spacing_m(1) * needed)).floor();
        if coarsest < 1.0 {
            return Err(scenario
                .error_at(
                    "arc_m",
                    format!(
                        "{} m is too short for the figures: they need {} samples on the arc and even one per step gives {}; lengthen the arc, or run --steps N (no figures)",
                        num(arc_m),
                        num(needed),
                        num((arc_m / spacing_m(1)).floor())
                    ),
                )
                .into());
        }
        Err(HostError::Usage(format!(
            "--output-hz {}: the figures need {} samples on the arc ({} s at {} km/h), so at least {} Hz",
            num(output_hz),
            num(needed),
            num(arc_s),
            num(speed_mps * 3.6),
            num(1.0 / (h * coarsest))
        )))
    }
}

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
    pub series: TimeSeries,
    /// The plant after the last step (for snapshots).
    pub plant: Box<dyn Plant>,
    /// Per wheel, the arc series of the creep force factor at `summary.analysis_hz`.
    pub arc_series: Vec<Vec<f64>>,
    /// The stations of the curve the run covered.
    pub stations: CurveStations,
    /// Each wheelset's station offset from the car body's centre, m
    /// ([`wheelset_offsets_m`]).
    pub wheelset_offsets_m: [f64; 4],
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
    let start = *plant.output();
    let plan = RunPlan::new(
        scenario,
        (start.distance_m, start.speed_mps),
        options.steps,
        options.output_hz,
        false,
    )?;
    let (total_steps, block, every) = (plan.total_steps, plan.block, plan.every);
    let analysis_hz = 1.0 / (f64::from(block) * h);
    let mut series = TimeSeries::new(
        every.map_or(0.0, |e| 1.0 / (e as f64 * h)),
        usize::try_from(plan.record_samples.min(RESERVED_SAMPLES)).unwrap_or(0),
    );
    let mut stats: [WheelStats; WHEELS] = Default::default();
    let wall = Instant::now();
    let report_every = (total_steps / 200).max(1);
    for k in 0..total_steps {
        let before_m = plant.output().distance_m;
        let out = plant.step().map_err(|source| HostError::Simulation {
            scenario: scenario.name.clone(),
            context: format!(" (step {}, car body at {before_m:.2} m)", k + 1),
            source,
        })?;
        let ds = out.speed_mps * h;
        for (i, (s, w)) in stats.iter_mut().zip(out.wheels.iter()).enumerate() {
            let station = out.distance_m + offsets[i / 2];
            s.observe(
                w,
                station - stations.curve_start_m,
                ds,
                stations.place(station),
            );
            if stations.on_arc(station) {
                s.sample_arc(w.creep_force_factor, block);
            }
        }
        if every.is_some_and(|e| (k + 1) % e == 0) {
            series.push(out);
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
                p.track.sleeper_spacing_m,
                left_is_high(&p),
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
        start: StartSummary::of(plant.static_start()),
        resolution: ResolutionSummary::of(
            scenario.spec.modes,
            scenario.spec.step_s,
            scenario.spec.window_bays,
        ),
        wheels,
    };
    Ok(RunResult {
        summary,
        series,
        plant,
        arc_series,
        stations,
        wheelset_offsets_m: offsets,
    })
}

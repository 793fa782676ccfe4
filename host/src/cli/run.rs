//! `railslip run SCENARIO|FILE --out DIR`: one run, its summary, time series and figures.
//!
//! Everything is written into a staging directory next to `DIR` ([`Staging`]) and moved into
//! place at the end, so a run that fails (bad input, divergence, a full disk) leaves no
//! partial output directory behind.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use clap::Args;

use super::output::{Report, emit};
use crate::HostError;
use crate::analysis::wheel_stats::DOMINANT_BAND_HZ;
use crate::io::snapshot_file;
use crate::io::staging::Staging;
use crate::plant::Plant;
use crate::plots::{self, RunSeries};
use crate::run::{RunOptions, RunPlan, RunResult, Summary, simulate};
use crate::scenario::Scenario;
use crate::show::num;

/// Arguments of `railslip run`.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// A built-in scenario (`railslip scenarios` lists them) or a scenario TOML file.
    pub scenario: Option<String>,
    /// Output directory (created; files in an existing one are replaced).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Rate of timeseries.csv, Hz (decimated from the step rate).
    #[arg(
        long,
        default_value_t = 2000.0,
        value_name = "HZ",
        allow_hyphen_values = true
    )]
    pub output_hz: f64,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Run exactly N steps instead of over the whole curve (no figures).
    #[arg(long, value_name = "N")]
    pub steps: Option<u64>,
    /// After the run, save the state (with the scenario embedded) to FILE.
    #[arg(long, value_name = "FILE")]
    pub snapshot: Option<PathBuf>,
    /// Continue from a snapshot FILE written by `--snapshot` (it carries its scenario).
    #[arg(long, value_name = "FILE", conflicts_with = "scenario")]
    pub resume: Option<PathBuf>,
}

impl Report for Summary {
    fn human(&self) -> String {
        let mut out = format!(
            "{}: {:.2} s simulated in {:.2} s ({:.1}x real time), {} steps, state hash {}\n\
             speed {:.2} m/s, sleeper passing {:.2} Hz\n{}\n{}\n\n\
             wheelset side  verdict     cycles slip_frac dominant_Hz wavelength_m max_cff min_margin flange_kN\n",
            self.scenario,
            self.sim_s,
            self.wall_s,
            self.realtime_factor,
            self.steps,
            self.state_hash,
            self.speed_m_s,
            self.sleeper_passing_hz,
            self.start.line(),
            self.resolution.line(),
        );
        let opt =
            |x: Option<f64>, p: usize| x.map_or_else(|| "-".to_string(), |v| format!("{v:.p$}"));
        for w in &self.wheels {
            out.push_str(&format!(
                "{:8} {:5} {:11} {:6} {:9.2} {:>11} {:>12} {:7.3} {:10.3} {:9.1}\n",
                w.wheelset,
                w.side,
                w.verdict.name(),
                w.arc_cycles,
                w.arc_slip_fraction,
                opt(w.dominant_hz, 2),
                opt(w.wavelength_m, 3),
                w.max_creep_force_factor,
                w.min_saturation_margin,
                w.max_flange_normal_n * 1e-3,
            ));
        }
        out.push_str(
            "\nverdict and cycles over the arc body (the arc without 5 m at each end; \
             docs/contact-accounting.md)\n",
        );
        out
    }
}

/// Runs `railslip run`.
///
/// # Errors
///
/// A bad scenario or value, an unwritable output directory, a simulation fault.
pub fn run(args: &RunArgs, json: bool) -> Result<(), HostError> {
    if !(args.output_hz.is_finite() && args.output_hz > 0.0) {
        return Err(HostError::Usage(format!(
            "--output-hz {}: must be a positive number of Hz",
            num(args.output_hz)
        )));
    }
    let (scenario, plant) = match (&args.resume, &args.scenario) {
        (Some(file), _) => {
            let (s, p) = snapshot_file::resume(file)?;
            (s, Some(p))
        }
        (None, Some(name)) => (Scenario::resolve(name)?, None),
        (None, None) => {
            return Err(HostError::Usage(
                "give a scenario (or --resume FILE)".into(),
            ));
        }
    };
    let (start_m, speed_mps) = plant
        .as_ref()
        .map_or((scenario.params.start_m, scenario.params.speed_mps), |p| {
            (p.output().distance_m, p.output().speed_mps)
        });
    let figures = args.steps.is_none() && plant.is_none();
    RunPlan::new(
        &scenario,
        (start_m, speed_mps),
        args.steps,
        Some(args.output_hz),
        figures,
    )?;
    if let Some(file) = &args.snapshot {
        check_snapshot_path(file)?;
    }
    let staging = Staging::create(&args.out)?;
    let result = run_into(&scenario, plant, args, staging.path());
    match result {
        Ok(summary) => {
            staging.commit()?;
            emit(&summary, json)
        }
        Err(e) => {
            staging.discard();
            Err(e)
        }
    }
}

fn run_into(
    scenario: &Scenario,
    plant: Option<Box<dyn Plant>>,
    args: &RunArgs,
    dir: &Path,
) -> Result<Summary, HostError> {
    let bar = progress_bar(args.quiet, &scenario.name);
    let resumed = plant.is_some();
    let options = RunOptions {
        steps: args.steps,
        output_hz: Some(args.output_hz),
        plant,
    };
    let result = simulate(scenario, options, &mut |f| {
        if let Some(b) = &bar {
            b.set_position((f * 1000.0) as u64);
        }
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let result = result?;
    // NOTE: a resumed or fixed-step run covers part of the curve at most; figures need all.
    write_outputs(scenario, &result, dir, args.steps.is_none() && !resumed)?;
    // NOTE: after the outputs, so that a run whose outputs fail leaves no snapshot.
    if let Some(file) = &args.snapshot {
        snapshot_file::save(file, &scenario.to_toml(), result.plant.as_ref())?;
    }
    Ok(result.summary)
}

/// Writes summary.json, timeseries.csv and (for full runs) the figures into `dir`.
///
/// # Errors
///
/// [`HostError::Write`] or a plotting error.
pub fn write_outputs(
    scenario: &Scenario,
    result: &RunResult,
    dir: &Path,
    figures: bool,
) -> Result<(), HostError> {
    let summary_path = dir.join("summary.json");
    let json = serde_json::to_string_pretty(&result.summary)
        .map_err(|e| HostError::write(&summary_path, std::io::Error::other(e)))?;
    write_file(&summary_path, json.as_bytes())?;
    let csv_path = dir.join("timeseries.csv");
    let mut csv = Vec::new();
    result
        .series
        .write_csv(&mut csv)
        .map_err(|source| HostError::write(&csv_path, source))?;
    write_file(&csv_path, &csv)?;
    if figures {
        let r = &result.series;
        let (stations, offsets) = (&result.stations, &result.wheelset_offsets_m);
        let series = RunSeries {
            scenario: &scenario.name,
            distance_m: &r.distance_m,
            sample_hz: r.sample_hz,
            speed_mps: result.summary.speed_m_s,
            creep_force_factor: core::array::from_fn(|i| r.creep_force_factor(i)),
            saturation_value: core::array::from_fn(|i| r.saturation_value(i)),
            point_creep_force_factor: core::array::from_fn(|i| r.point_creep_force_factor(i)),
            direction: scenario.params.curve.direction,
            curve_body_m: core::array::from_fn(|w| {
                (
                    stations.arc_start_m - offsets[w],
                    stations.arc_end_m - offsets[w],
                )
            }),
            sleeper_passing_hz: result.summary.sleeper_passing_hz,
            dominant_band_hz: DOMINANT_BAND_HZ,
        };
        plots::write_figures(dir, &series)?;
    }
    Ok(())
}

/// `--snapshot FILE` is written after the run: refuse up front a path that cannot take a
/// file (a directory, or in a directory that does not exist).
fn check_snapshot_path(file: &Path) -> Result<(), HostError> {
    let bad = |why: &str| {
        HostError::Usage(format!(
            "--snapshot {}: {why}",
            crate::show::excerpt(&file.display().to_string())
        ))
    };
    if file.is_dir() {
        return Err(bad("is a directory; give a file name"));
    }
    match file.parent() {
        Some(d) if !d.as_os_str().is_empty() && !d.is_dir() => {
            Err(bad("its directory does not exist"))
        }
        _ => Ok(()),
    }
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<(), HostError> {
    std::fs::write(path, bytes).map_err(|source| HostError::write(path, source))
}

fn progress_bar(quiet: bool, name: &str) -> Option<indicatif::ProgressBar> {
    if quiet || !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(1000);
    let style = indicatif::ProgressStyle::with_template(
        "{msg} [{bar:40}] {percent:>3}% {elapsed_precise} eta {eta}",
    )
    .map(|s| s.progress_chars("=> "));
    if let Ok(s) = style {
        bar.set_style(s);
    }
    bar.set_message(name.to_string());
    Some(bar)
}

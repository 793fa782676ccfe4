//! `railslip converge`: the convergence study of a scenario over modes × time steps ×
//! track windows ([`crate::converge`]).

use std::path::PathBuf;

use clap::Args;

use super::output::{Report, emit};
use crate::HostError;
use crate::converge::{Study, figure::convergence_figure, study};
use crate::io::staging::Staging;
use crate::plots::write_figure;
use crate::scenario::Scenario;

/// Arguments of `railslip converge`.
#[derive(Debug, Clone, Args)]
pub struct ConvergeArgs {
    /// A built-in scenario name or a TOML file.
    pub scenario: String,
    /// Modes per rail field, comma-separated (each one the plant is built with).
    #[arg(long, value_delimiter = ',', default_value = "128,256,512")]
    pub modes: Vec<usize>,
    /// Time steps, s, comma-separated.
    #[arg(
        long = "step-s",
        value_delimiter = ',',
        default_value = "5e-5,2.5e-5,1.25e-5"
    )]
    pub steps_s: Vec<f64>,
    /// Track windows, sleeper bays, comma-separated (30 or 60; 60 runs only with at least
    /// 64 modes).
    #[arg(long = "window-bays", value_delimiter = ',', default_value = "30")]
    pub window_bays: Vec<usize>,
    /// Write convergence.txt, convergence.json and convergence.svg|png here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "J")]
    pub jobs: Option<usize>,
}

impl Report for Study {
    fn human(&self) -> String {
        self.table()
    }
}

/// Runs `railslip converge`.
///
/// # Errors
///
/// A bad scenario, a step outside (0, 1e-2] or a mode count of 0 (before any run), a
/// write failure.
pub fn run(args: &ConvergeArgs, json: bool) -> Result<(), HostError> {
    let usage = |m: String| HostError::Usage(format!("converge: {m}"));
    if let Some(h) = args.steps_s.iter().find(|h| !(**h > 0.0 && **h <= 1e-2)) {
        return Err(usage(format!("--step-s {h} is outside (0, 1e-2] s")));
    }
    if args.modes.contains(&0) {
        return Err(usage("--modes must be positive".into()));
    }
    if let Some(b) = args
        .window_bays
        .iter()
        .find(|b| !crate::plant::WINDOW_BAY_COUNTS.contains(b))
    {
        return Err(usage(format!(
            "--window-bays {b} is not a built window; use {:?}",
            crate::plant::WINDOW_BAY_COUNTS
        )));
    }
    let jobs = match args.jobs {
        Some(0) => return Err(usage("--jobs must be at least 1".into())),
        Some(j) => j,
        None => std::thread::available_parallelism().map_or(1, std::num::NonZero::get),
    };
    let scenario = Scenario::resolve(&args.scenario)?;
    let study = study(
        &scenario,
        &args.modes,
        &args.steps_s,
        &args.window_bays,
        jobs,
    )?;
    if let Some(out) = &args.out {
        let staging = Staging::create(out)?;
        let written = write_study(&study, staging.path());
        match written {
            Ok(()) => staging.commit()?,
            Err(e) => {
                staging.discard();
                return Err(e);
            }
        }
    }
    emit(&study, json)
}

fn write_study(study: &Study, dir: &std::path::Path) -> Result<(), HostError> {
    let write = |name: &str, bytes: &[u8]| {
        let path = dir.join(name);
        std::fs::write(&path, bytes).map_err(|e| HostError::write(&path, e))
    };
    write("convergence.txt", study.table().as_bytes())?;
    let json = serde_json::to_string_pretty(study)
        .map_err(|e| HostError::write(&dir.join("convergence.json"), std::io::Error::other(e)))?;
    write("convergence.json", json.as_bytes())?;
    write_figure(dir, &convergence_figure(study))?;
    Ok(())
}

//! `railslip report --out FILE.md`: the paper's findings against railslip's.

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use super::output::{Report, emit};
use crate::HostError;
use crate::report;
use crate::report::findings::{self, Finding, Results};

/// Arguments of `railslip report`.
#[derive(Debug, Clone, Args)]
pub struct ReportArgs {
    /// The Markdown file to write.
    #[arg(long, value_name = "FILE.md")]
    pub out: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "J")]
    pub jobs: Option<usize>,
}

/// What `report` prints.
#[derive(Debug, Serialize)]
pub struct ReportSummary {
    /// The file written.
    pub out: PathBuf,
    /// Scenarios run.
    pub scenarios: usize,
    /// Findings checked.
    pub findings: Vec<Finding>,
    /// Total wall time of the runs, s.
    pub wall_s: f64,
}

impl Report for ReportSummary {
    fn human(&self) -> String {
        let mut s = format!(
            "{} scenarios in {:.1} s -> {}\n",
            self.scenarios,
            self.wall_s,
            self.out.display()
        );
        for f in &self.findings {
            s.push_str(&format!(
                "  {:>2} {:14} {}: {}\n",
                f.id,
                f.outcome.name(),
                f.scenarios,
                f.railslip
            ));
        }
        s
    }
}

/// Runs `railslip report`.
///
/// # Errors
///
/// An unwritable file or a faulting scenario.
pub fn run(args: &ReportArgs, json: bool) -> Result<(), HostError> {
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, std::num::NonZero::get));
    let scenarios = report::runs::scenarios()?;
    let t = std::time::Instant::now();
    let summaries = report::runs::run_all(&scenarios, jobs)?;
    let wall_s = t.elapsed().as_secs_f64();
    let findings = findings::evaluate(&Results(&summaries));
    let md = report::markdown(&summaries, &findings);
    std::fs::write(&args.out, md).map_err(|source| HostError::write(&args.out, source))?;
    emit(
        &ReportSummary {
            out: args.out.clone(),
            scenarios: summaries.len(),
            findings,
            wall_s,
        },
        json,
    )
}

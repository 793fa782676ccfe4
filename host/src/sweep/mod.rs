//! Parametric sweeps: the Cartesian product of parameter values over a base scenario, run
//! in parallel on all cores, one `cases.csv` row per case, resumable and shardable (for
//! Slurm job arrays: `scripts/slurm-sweep.sbatch`), and merged afterwards.
//!
//! Determinism: each case is an independent, bit-exact run; its row depends only on its
//! scenario, never on which worker, shard or machine ran it.

pub mod manifest;
pub mod merge;
pub mod plan;
pub mod table;

use std::path::Path;
use std::sync::Mutex;

pub use self::manifest::{CaseEntry, Manifest};
pub use self::plan::{Case, Param};
use crate::HostError;
use crate::run::{RunOptions, Summary, simulate};
use crate::scenario::Scenario;

/// How to run a sweep.
#[derive(Debug, Clone)]
pub struct SweepOptions {
    /// Shard index and count (`(0, 1)`: everything).
    pub shard: (usize, usize),
    /// Worker threads.
    pub jobs: usize,
}

/// What a sweep did.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SweepReport {
    /// Cases in the product.
    pub total_cases: usize,
    /// Cases of this shard.
    pub shard_cases: usize,
    /// Cases run now.
    pub ran: usize,
    /// Cases skipped because `cases.csv` already had them.
    pub skipped: usize,
    /// Sum of the cases' wall times, s.
    pub case_wall_s: f64,
    /// Mean real-time factor of the cases run.
    pub mean_realtime_factor: f64,
}

/// Runs the shard's cases that `out/cases.csv` does not have yet, in parallel, appending
/// each row as it finishes (so an interrupted sweep resumes), then rewrites the table
/// sorted and the manifest.
///
/// # Errors
///
/// A bad parameter (before anything runs), a directory of another sweep, a write failure,
/// or a case whose simulation faults (the rows done so far are kept).
pub fn run(
    base: &Scenario,
    params: &[Param],
    out: &Path,
    options: &SweepOptions,
) -> Result<SweepReport, HostError> {
    let all = plan::cases(base, params)?;
    let total_cases = all.len();
    let (index, count) = options.shard;
    let mine = plan::shard(all, index, count);
    std::fs::create_dir_all(out).map_err(|source| HostError::write(out, source))?;
    let csv = out.join("cases.csv");
    let header = table::header(params);
    let done = table::read(&csv, Some(&header))?.map_or_else(Vec::new, |(_, rows)| rows);
    let manifest_path = out.join("manifest.json");
    let mut manifest = Manifest::read(&manifest_path)?.unwrap_or_else(|| Manifest {
        version: env!("CARGO_PKG_VERSION").to_string(),
        base: base.name.clone(),
        base_toml: base.to_toml(),
        params: params.to_vec(),
        total_cases,
        shard: (count > 1).then_some((index, count)),
        cases: Vec::new(),
    });
    if manifest.params != params || manifest.base_toml != base.to_toml() {
        return Err(HostError::Usage(format!(
            "{}: holds another sweep (other base or parameters)",
            out.display()
        )));
    }
    let todo: Vec<&Case> = mine
        .iter()
        .filter(|c| !done.iter().any(|(id, _)| *id == c.id))
        .collect();
    let skipped = mine.len() - todo.len();
    let state = Mutex::new((done, std::mem::take(&mut manifest.cases)));
    let result = crate::parallel::try_map(&todo, options.jobs, |case| {
        run_case(case, &csv, &header, &state)
    });
    let (mut rows, cases) = state.into_inner().unwrap_or_else(|p| p.into_inner());
    manifest.cases = cases;
    recover_entries(&mut manifest, &rows, params.len());
    table::write(&csv, &header, &mut rows)?;
    manifest.write(&manifest_path)?;
    let summaries = result?;
    let case_wall_s: f64 = summaries.iter().map(|s| s.wall_s).sum();
    let mean_rtf = if summaries.is_empty() {
        0.0
    } else {
        summaries.iter().map(|s| s.realtime_factor).sum::<f64>() / summaries.len() as f64
    };
    Ok(SweepReport {
        total_cases,
        shard_cases: mine.len(),
        ran: summaries.len(),
        skipped,
        case_wall_s,
        mean_realtime_factor: mean_rtf,
    })
}

/// Adds a manifest entry for every row that lacks one (cases finished before an
/// interruption: their hash is in the row, their wall time is lost).
fn recover_entries(manifest: &mut Manifest, rows: &[(usize, String)], n_params: usize) {
    for (id, line) in rows {
        if manifest.cases.iter().any(|c| c.case == *id) {
            continue;
        }
        let cells: Vec<&str> = line.split(',').collect();
        let values = manifest
            .params
            .iter()
            .zip(cells.iter().skip(1))
            .map(|(p, v)| (p.key.clone(), (*v).to_string()))
            .collect();
        manifest.cases.push(CaseEntry {
            case: *id,
            values,
            state_hash: cells
                .get(3 + n_params)
                .map_or_else(String::new, |h| (*h).to_string()),
            wall_s: None,
            realtime_factor: None,
        });
    }
}

type Shared = Mutex<(Vec<(usize, String)>, Vec<CaseEntry>)>;

fn run_case(case: &Case, csv: &Path, header: &str, state: &Shared) -> Result<Summary, HostError> {
    let result = simulate(&case.scenario, RunOptions::default(), &mut |_| {})?;
    let s = result.summary;
    let line = table::row(case.id, &case.values, &s);
    let mut guard = state.lock().unwrap_or_else(|p| p.into_inner());
    guard.0.push((case.id, line));
    guard.1.push(CaseEntry {
        case: case.id,
        values: case.values.clone(),
        state_hash: s.state_hash.clone(),
        wall_s: Some(s.wall_s),
        realtime_factor: Some(s.realtime_factor),
    });
    // Checkpoint: the table on disk always holds every finished case.
    table::write(csv, header, &mut guard.0)?;
    Ok(s)
}

//! `railslip sweep`: a parametric study over a base scenario, and `sweep merge` of shards.

use std::path::PathBuf;

use clap::{Args, Subcommand};

use super::output::{Report, emit};
use crate::HostError;
use crate::scenario::Scenario;
use crate::sweep::merge::{MergeReport, merge};
use crate::sweep::{self, Param, SweepOptions, SweepReport};

/// Arguments of `railslip sweep`.
#[derive(Debug, Clone, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct SweepArgs {
    /// `merge DIR… --out DIR` combines shard directories.
    #[command(subcommand)]
    pub merge: Option<SweepCommand>,
    /// Base scenario: a built-in name or a TOML file.
    #[arg(long, value_name = "SCENARIO")]
    pub base: Option<String>,
    /// A swept parameter, `KEY=V1,V2,…` (a scenario key or `model.<path>`); repeat for a
    /// Cartesian product.
    #[arg(long = "param", value_name = "KEY=V1,V2,…")]
    pub params: Vec<String>,
    /// Output directory: cases.csv and manifest.json.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run only shard I of N (default: $SLURM_ARRAY_TASK_ID − $SLURM_ARRAY_TASK_MIN).
    #[arg(long, value_name = "I")]
    pub shard_index: Option<usize>,
    /// Number of shards N (default: $SLURM_ARRAY_TASK_COUNT, else 1).
    #[arg(long, value_name = "N")]
    pub shard_count: Option<usize>,
    /// Worker threads (default: $SLURM_CPUS_PER_TASK, else all cores).
    #[arg(long, value_name = "J")]
    pub jobs: Option<usize>,
}

/// `railslip sweep` subcommands.
#[derive(Debug, Clone, Subcommand)]
pub enum SweepCommand {
    /// Combine the shard directories of one sweep.
    Merge {
        /// Shard directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Where to write the merged cases.csv and manifest.json.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
    },
}

impl Report for SweepReport {
    fn human(&self) -> String {
        format!(
            "{} cases in the sweep, {} in this shard: ran {}, skipped {} already done\n\
             case wall time {:.1} s in total, mean real-time factor {:.1}\n",
            self.total_cases,
            self.shard_cases,
            self.ran,
            self.skipped,
            self.case_wall_s,
            self.mean_realtime_factor
        )
    }
}

impl Report for MergeReport {
    fn human(&self) -> String {
        let missing = if self.missing.is_empty() {
            "none missing".to_string()
        } else {
            format!("MISSING cases {:?}", self.missing)
        };
        format!(
            "merged {} shards: {} cases, {missing} -> {}\n",
            self.shards,
            self.cases,
            self.cases_csv.display()
        )
    }
}

/// Runs `railslip sweep`.
///
/// # Errors
///
/// Missing or bad arguments, a bad parameter, a write failure, a faulting case.
pub fn run(args: &SweepArgs, json: bool) -> Result<(), HostError> {
    if let Some(SweepCommand::Merge { dirs, out }) = &args.merge {
        return emit(&merge(dirs, out)?, json);
    }
    let usage = |m: &str| HostError::Usage(format!("sweep: {m}"));
    let base = args
        .base
        .as_deref()
        .ok_or_else(|| usage("--base SCENARIO is required"))?;
    let out = args
        .out
        .as_ref()
        .ok_or_else(|| usage("--out DIR is required"))?;
    if args.params.is_empty() {
        return Err(usage("give at least one --param KEY=V1,V2,…"));
    }
    let params = args
        .params
        .iter()
        .map(|p| Param::parse(p))
        .collect::<Result<Vec<_>, _>>()?;
    let shard = shard(args)?;
    let jobs = match args.jobs {
        Some(0) => return Err(usage("--jobs must be at least 1")),
        Some(j) if j > MAX_JOBS => {
            return Err(usage(&format!(
                "--jobs {j}: at most {MAX_JOBS} worker threads"
            )));
        }
        Some(j) => j,
        // NOTE: without cgroups a Slurm task sees every core; its allocation is this.
        None => std::env::var("SLURM_CPUS_PER_TASK")
            .ok()
            .and_then(|v| v.trim().parse().ok())
            .filter(|&j: &usize| j > 0)
            .unwrap_or_else(|| {
                std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
            }),
    };
    let base = Scenario::resolve(base)?;
    let report = sweep::run(&base, &params, out, &SweepOptions { shard, jobs })?;
    emit(&report, json)
}

/// The most worker threads `--jobs` may ask for (each holds a simulation).
const MAX_JOBS: usize = 1024;

/// The shard from the flags, else from Slurm's array variables, else (0, 1).
fn shard(args: &SweepArgs) -> Result<(usize, usize), HostError> {
    let env = |k: &str| -> Result<Option<usize>, HostError> {
        match std::env::var(k) {
            Ok(v) => v
                .trim()
                .parse()
                .map(Some)
                .map_err(|_| HostError::Usage(format!("${k} = `{v}` is not a number"))),
            Err(_) => Ok(None),
        }
    };
    let count = match args.shard_count {
        Some(c) => c,
        None => env("SLURM_ARRAY_TASK_COUNT")?.unwrap_or(1),
    };
    let index = match args.shard_index {
        Some(i) => i,
        None => match env("SLURM_ARRAY_TASK_ID")? {
            Some(id) => id.saturating_sub(env("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0)),
            None => 0,
        },
    };
    if count == 0 || index >= count {
        return Err(HostError::Usage(format!(
            "shard {index} of {count}: need 0 <= index < count"
        )));
    }
    Ok((index, count))
}

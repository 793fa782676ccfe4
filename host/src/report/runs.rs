//! The runs behind the report: every built-in paper scenario, plus `paper-240m` at 45 and
//! 55 km/h for the frequency-or-wavelength question, in parallel on all cores.

use crate::HostError;
use crate::run::{RunOptions, Summary, simulate};
use crate::scenario::{Scenario, builtin};

/// Names of the extra speed cases.
pub const SPEED_CASES: [(&str, &str); 2] = [("paper-240m-45kmh", "45"), ("paper-240m-55kmh", "55")];

/// Every scenario the report runs, in report order.
///
/// # Errors
///
/// A built-in that does not resolve (a bug).
pub fn scenarios() -> Result<Vec<Scenario>, HostError> {
    let mut v = Vec::new();
    for b in builtin::all() {
        v.push(Scenario::resolve(&b.name)?);
    }
    let base = Scenario::resolve("paper-240m")?;
    for (name, kmh) in SPEED_CASES {
        let mut s = base.with("speed_kmh", kmh)?;
        s.name = name.to_string();
        v.push(s);
    }
    Ok(v)
}

/// Runs `scenarios` on `jobs` threads; summaries in the same order.
///
/// # Errors
///
/// The first scenario that fails to build or faults.
pub fn run_all(scenarios: &[Scenario], jobs: usize) -> Result<Vec<Summary>, HostError> {
    crate::parallel::try_map(scenarios, jobs, |s| {
        simulate(s, RunOptions::default(), &mut |_| {}).map(|r| r.summary)
    })
}

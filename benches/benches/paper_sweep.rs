//! Every built-in paper scenario through the sweep machinery (`railslip sweep --base
//! paper-240m --param scenario=…`, in process) on all cores: total wall time and mean
//! real-time factor of the cases. One run, no statistics: each case is ~18 s simulated.

use std::time::Instant;

use railslip::scenario::{Scenario, builtin};
use railslip::sweep::{self, Param, SweepOptions};

fn main() {
    let names: Vec<String> = builtin::all().into_iter().map(|b| b.name).collect();
    let base = Scenario::resolve("paper-240m").expect("built-in");
    let param = Param::parse(&format!("scenario={}", names.join(","))).expect("param");
    let out = std::env::temp_dir().join(format!("railslip-paper-sweep-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let jobs = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
    let t = Instant::now();
    let r = sweep::run(
        &base,
        &[param],
        &out,
        &SweepOptions {
            shard: (0, 1),
            jobs,
        },
    )
    .expect("sweep runs");
    let wall = t.elapsed().as_secs_f64();
    let _ = std::fs::remove_dir_all(&out);
    println!(
        "paper_sweep: {} scenarios on {jobs} cores in {wall:.1} s wall ({:.1} s of case time); \
         mean real-time factor per case {:.1}x",
        r.ran, r.case_wall_s, r.mean_realtime_factor
    );
}

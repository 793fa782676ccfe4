//! Helpers shared by railslip's integration tests.

use std::path::PathBuf;
use std::process::{Command, Output};

/// The `railslip` binary of this build. `scripts/test` builds it before running the tests;
/// `RAILSLIP_BIN` overrides the location.
pub fn railslip_bin() -> PathBuf {
    if let Some(p) = std::env::var_os("RAILSLIP_BIN") {
        return PathBuf::from(p);
    }
    // target/<profile>/deps/<test-exe> → target/<profile>/railslip
    let exe = std::env::current_exe().expect("current_exe");
    let dir = exe.parent().and_then(|d| d.parent()).expect("target dir");
    let bin = dir.join(format!("railslip{}", std::env::consts::EXE_SUFFIX));
    assert!(
        bin.exists(),
        "{} not found: build it first with `cargo build -p railslip` (scripts/test does)",
        bin.display()
    );
    bin
}

/// Runs `railslip` with `args`.
pub fn railslip(args: &[&str]) -> Output {
    Command::new(railslip_bin())
        .args(args)
        .output()
        .expect("spawn railslip")
}

/// Runs `railslip … --json`, asserts success and parses the single JSON object on stdout.
pub fn railslip_json(args: &[&str]) -> serde_json::Value {
    let mut all: Vec<&str> = args.to_vec();
    all.push("--json");
    let out = railslip(&all);
    assert!(
        out.status.success(),
        "railslip {:?} failed: {}",
        all,
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "railslip {:?}: stdout is not one JSON object ({e}): {}",
            all,
            String::from_utf8_lossy(&out.stdout)
        )
    })
}

/// Runs `railslip` with `args`, asserts it fails with exit code 2, and returns stderr.
pub fn railslip_rejects(args: &[&str]) -> String {
    let out = railslip(args);
    assert_eq!(
        out.status.code(),
        Some(2),
        "railslip {:?} should fail with exit code 2; stdout: {} stderr: {}",
        args,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.stdout.is_empty(),
        "railslip {:?} printed to stdout on error",
        args
    );
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The contact-geometry table of the shipped `wheel` profile (`new` or `worn`) on the
/// default rail, as `railslip run` builds it.
pub fn contact_table(wheel: &str) -> railslip_core::contact::table::ContactTable {
    use railslip::contact_table::{Profile, TableOptions, build};
    let w = Profile::wheel(wheel).expect("wheel profile");
    let r = Profile::rail("default").expect("rail profile");
    build(&w, &r, &TableOptions::default())
        .expect("table")
        .to_core()
        .expect("core table")
}

/// Whether this process may have what `--rt-priority 80 --mlock` asks for: SCHED_FIFO at
/// 80 (CAP_SYS_NICE, or an RLIMIT_RTPRIO of at least 80) and all memory locked
/// (CAP_IPC_LOCK, or an unlimited RLIMIT_MEMLOCK). Tests of the real-time settings expect
/// them granted where this holds (CI runs as root) and refused where it does not.
pub fn realtime_permitted() -> bool {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let cap_eff = status
        .lines()
        .find_map(|l| l.strip_prefix("CapEff:"))
        .and_then(|h| u64::from_str_radix(h.trim(), 16).ok())
        .unwrap_or(0);
    let has = |bit: u32| cap_eff & (1 << bit) != 0;
    const CAP_IPC_LOCK: u32 = 14;
    const CAP_SYS_NICE: u32 = 23;
    let limits = std::fs::read_to_string("/proc/self/limits").unwrap_or_default();
    // `Max realtime priority     0     0`, `Max locked memory  8388608  8388608  bytes`:
    // the soft limit is the first value.
    let soft = |name: &str| {
        limits
            .lines()
            .find_map(|l| l.strip_prefix(name))
            .and_then(|rest| rest.split_whitespace().next().map(str::to_owned))
    };
    let rtprio = soft("Max realtime priority").and_then(|v| v.parse::<u64>().ok());
    let memlock = soft("Max locked memory");
    (has(CAP_SYS_NICE) || rtprio.is_some_and(|p| p >= 80))
        && (has(CAP_IPC_LOCK) || memlock.as_deref() == Some("unlimited"))
}

/// The highest-numbered online CPU (`/sys/devices/system/cpu/online`, e.g. `0-1` → 1): the
/// one a rig would isolate, and the one the real-time tests pin to.
pub fn last_online_cpu() -> usize {
    let list = std::fs::read_to_string("/sys/devices/system/cpu/online").expect("online CPUs");
    list.trim()
        .split(',')
        .filter_map(|part| part.rsplit('-').next()?.trim().parse().ok())
        .max()
        .expect("an online CPU")
}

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

//! The fuzz targets (`fuzz/src/lib.rs`) on the stable toolchain, without a fuzzer: every
//! committed corpus file (`fuzz/corpus/<target>/`, minimised AFL++ queues, crashes found and
//! fixed included) through its target's entry function, and proptest's bytes through each
//! target. A target that panics on any of them fails here, so CI catches a regression of the
//! readers that face outside input without running AFL++.

use std::path::{Path, PathBuf};

use proptest::prelude::*;
use railslip_fuzz::{TARGETS, Target};

fn corpus_dir(target: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../fuzz/corpus")
        .join(target)
}

fn target(name: &str) -> Target {
    TARGETS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .unwrap_or_else(|| panic!("no target {name}"))
}

/// Runs every file of `name`'s corpus through it; a panic names the file.
fn replay(name: &str) {
    let dir = corpus_dir(name);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    assert!(!files.is_empty(), "{}: empty corpus", dir.display());
    let run = target(name);
    for f in &files {
        let bytes = std::fs::read(f).unwrap();
        if std::panic::catch_unwind(|| run(&bytes)).is_err() {
            panic!("{name}: {} panics", f.display());
        }
    }
}

#[test]
fn every_target_has_a_corpus() {
    for (name, _) in TARGETS {
        assert!(corpus_dir(name).is_dir(), "no corpus for {name}");
    }
}

#[test]
fn can_frame_corpus() {
    replay("can_frame");
}

#[test]
fn candump_log_corpus() {
    replay("candump_log");
}

#[test]
fn scenario_toml_corpus() {
    replay("scenario_toml");
}

#[test]
fn profile_corpus() {
    replay("profile");
}

#[test]
fn snapshot_corpus() {
    replay("snapshot");
}

#[test]
fn sweep_params_corpus() {
    replay("sweep_params");
}

/// Bytes for a target: arbitrary, or a corpus file with a few bytes changed, cut or
/// inserted (so that generated inputs start past the first checks, as the fuzzer's do).
fn input(name: &'static str) -> impl Strategy<Value = Vec<u8>> {
    let seeds: Vec<Vec<u8>> = std::fs::read_dir(corpus_dir(name))
        .map(|d| {
            d.filter_map(|e| std::fs::read(e.ok()?.path()).ok())
                .collect()
        })
        .unwrap_or_default();
    let mutated = (
        prop::sample::select(if seeds.is_empty() {
            vec![vec![]]
        } else {
            seeds
        }),
        proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0_u8..3), 0..6),
    )
        .prop_map(|(mut b, edits)| {
            for (at, x, kind) in edits {
                let i = at.index(b.len() + 1);
                match kind {
                    0 if i < b.len() => b[i] ^= x.max(1),
                    1 => b.insert(i, x),
                    _ => b.truncate(i),
                }
            }
            b
        });
    prop_oneof![
        1 => proptest::collection::vec(any::<u8>(), 0..256),
        3 => mutated,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn can_frame_any_bytes(b in input("can_frame")) {
        railslip_fuzz::can_frame(&b);
    }

    #[test]
    fn candump_log_any_bytes(b in input("candump_log")) {
        railslip_fuzz::candump_log(&b);
    }

    #[test]
    fn profile_any_bytes(b in input("profile")) {
        railslip_fuzz::profile(&b);
    }

    #[test]
    fn sweep_params_any_bytes(b in input("sweep_params")) {
        railslip_fuzz::sweep_params(&b);
    }

    #[test]
    fn snapshot_any_bytes(b in input("snapshot")) {
        railslip_fuzz::snapshot(&b);
    }
}

proptest! {
    // NOTE: an accepted scenario builds a simulation (the contact table once, then
    // `Simulation::new` per case).
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn scenario_toml_any_bytes(b in input("scenario_toml")) {
        railslip_fuzz::scenario_toml(&b);
    }
}

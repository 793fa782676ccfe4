//! Bit-exact determinism: the same scenario gives the same state hash at every
//! checkpoint run twice in one process, in two threads at once, and in two processes; the
//! CLI's snapshot and resume, each in its own process, add up to the uninterrupted run;
//! and the built-in paper scenarios reproduce the golden hashes checked in at
//! `tests/golden/state_hashes.json`.
//!
//! # Regenerating the golden hashes
//!
//! A change that alters results on purpose (a model change, a recalibrated parameter)
//! changes the hashes. Regenerate them with one command and say why in the commit message:
//!
//! ```sh
//! RAILSLIP_BLESS=1 cargo test -p railslip-tests --test determinism golden
//! ```
//!
//! The cross-architecture check (thumbv7em under qemu against this host) is
//! `scripts/firmware-hash`.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::Command;

use railslip::scenario::{Scenario, builtin};
use railslip_tests::{railslip_json, railslip_rejects};
use serde_json::{Value, json};

/// Step counts at which the determinism tests compare hashes.
const CHECKPOINTS: [u64; 4] = [0, 1, 500, 3000];

/// Step counts of the golden hashes: the start, the first steps, past the first window
/// jump (2.7 m, 7 800 steps), and 160 000 steps of the scenarios' 2.5e-5 s, 4 s: 56 m at
/// 50 km/h, which takes the leading bogie 20 m into the entry transition, where curvature
/// and cant (and so the radius and cant cases) differ.
const GOLDEN_STEPS: [u64; 4] = [0, 10, 10_000, 160_000];

/// The child-process mode of this test binary (see [`two_processes_agree`]).
const CHILD_ENV: &str = "RAILSLIP_DETERMINISM_CHILD";

fn golden_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("golden/state_hashes.json")
}

/// The state hashes of `scenario` at each of `steps` (ascending).
fn hashes(scenario: &str, steps: &[u64]) -> Vec<u64> {
    let s = Scenario::resolve(scenario).expect("scenario");
    let mut plant = s.build().expect("build");
    let mut done = 0;
    steps
        .iter()
        .map(|&target| {
            while done < target {
                plant.step().unwrap_or_else(|e| panic!("{scenario}: {e}"));
                done += 1;
            }
            plant.state_hash()
        })
        .collect()
}

fn hex(h: u64) -> String {
    format!("{h:#018x}")
}

#[test]
fn twice_in_one_process() {
    let a = hashes("paper-240m", &CHECKPOINTS);
    let b = hashes("paper-240m", &CHECKPOINTS);
    assert_eq!(a, b);
    // The checkpoints are distinct states, so equal lists compare something.
    let mut distinct = a.clone();
    distinct.dedup();
    assert_eq!(distinct.len(), CHECKPOINTS.len(), "{a:x?}");
}

#[test]
fn in_two_threads_at_once() {
    let run = || std::thread::spawn(|| hashes("paper-240m", &CHECKPOINTS));
    let (a, b) = (run(), run());
    let (a, b) = (a.join().expect("thread a"), b.join().expect("thread b"));
    assert_eq!(a, b);
    assert_eq!(
        a,
        hashes("paper-240m", &CHECKPOINTS),
        "and as in this thread"
    );
}

/// Runs this test binary twice more as child processes (the ignored test
/// [`child_prints_hashes`]), each in its own address space with its own allocations, and
/// compares their printed hashes with each other and with this process's.
#[test]
fn two_processes_agree() {
    let exe = std::env::current_exe().expect("test binary");
    let child = || {
        let out = Command::new(&exe)
            .args(["child_prints_hashes", "--exact", "--ignored", "--nocapture"])
            .env(CHILD_ENV, "1")
            .output()
            .expect("spawn the test binary");
        assert!(
            out.status.success(),
            "child failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stdout)
            .lines()
            .filter_map(|l| l.strip_prefix("state_hash "))
            .map(str::to_owned)
            .collect::<Vec<_>>()
    };
    let (a, b) = (child(), child());
    assert_eq!(a.len(), CHECKPOINTS.len(), "{a:?}");
    assert_eq!(a, b);
    let here: Vec<String> = hashes("paper-240m", &CHECKPOINTS)
        .into_iter()
        .zip(CHECKPOINTS)
        .map(|(h, n)| format!("{n} {}", hex(h)))
        .collect();
    assert_eq!(a, here);
}

/// Not a test of its own: the child process of [`two_processes_agree`], which prints one
/// `state_hash STEP HASH` line per checkpoint.
#[test]
#[ignore = "run by two_processes_agree as a child process"]
fn child_prints_hashes() {
    assert!(
        std::env::var_os(CHILD_ENV).is_some(),
        "run by two_processes_agree, not alone"
    );
    for (h, n) in hashes("paper-240m", &CHECKPOINTS)
        .into_iter()
        .zip(CHECKPOINTS)
    {
        println!("state_hash {n} {}", hex(h));
    }
}

/// The CLI, in three processes: `run --steps K --snapshot FILE`, then `run --resume FILE
/// --steps M`, gives the `state_hash` of `run --steps K+M`; a damaged file is refused.
#[test]
fn cli_snapshot_then_resume_equals_the_uninterrupted_run() {
    let dir = std::env::temp_dir().join(format!("railslip-determinism-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = |name: &str| dir.join(name).display().to_string();
    let hash = |v: &Value| v["state_hash"].as_str().expect("state_hash").to_owned();
    let run = |args: &[&str]| {
        let mut all = vec!["run"];
        all.extend_from_slice(args);
        all.push("--quiet");
        railslip_json(&all)
    };
    let first = run(&[
        "paper-240m",
        "--steps",
        "1500",
        "--snapshot",
        &p("k.snap"),
        "--out",
        &p("k"),
    ]);
    let resumed = run(&["--resume", &p("k.snap"), "--steps", "700", "--out", &p("m")]);
    let straight = run(&["paper-240m", "--steps", "2200", "--out", &p("km")]);
    assert_ne!(hash(&first), hash(&straight));
    assert_eq!(hash(&resumed), hash(&straight));
    let mut bytes = std::fs::read(p("k.snap")).expect("snapshot file");
    let last = bytes.len() - 30;
    bytes[last] ^= 0x01;
    std::fs::write(p("bad.snap"), &bytes).expect("write");
    let e = railslip_rejects(&[
        "run",
        "--resume",
        &p("bad.snap"),
        "--steps",
        "1",
        "--out",
        &p("x"),
    ]);
    assert!(e.contains("bad.snap") && e.contains("corrupt"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

/// Every built-in scenario's hashes at [`GOLDEN_STEPS`], computed on two threads.
fn all_golden() -> BTreeMap<String, Vec<String>> {
    let names: Vec<String> = builtin::all().into_iter().map(|b| b.name).collect();
    let half = names.len().div_ceil(2);
    let work = |part: Vec<String>| {
        std::thread::spawn(move || {
            part.into_iter()
                .map(|n| {
                    let h = hashes(&n, &GOLDEN_STEPS).into_iter().map(hex).collect();
                    (n, h)
                })
                .collect::<Vec<_>>()
        })
    };
    let (a, b) = (work(names[..half].to_vec()), work(names[half..].to_vec()));
    let mut out = BTreeMap::new();
    for t in [a, b] {
        out.extend(t.join().expect("golden thread"));
    }
    out
}

fn golden_file(hashes: &BTreeMap<String, Vec<String>>) -> Value {
    json!({
        "about": "state_hash (FNV-1a-64 of every state variable) of each built-in scenario \
                  after the given step counts; checked by tests/tests/determinism.rs",
        "regenerate": "RAILSLIP_BLESS=1 cargo test -p railslip-tests --test determinism golden \
                       (and say why in the commit message)",
        "steps": GOLDEN_STEPS,
        "hashes": hashes,
    })
}

/// The built-in scenarios reproduce the checked-in golden hashes, and every built-in has
/// an entry. With `RAILSLIP_BLESS=1` it rewrites the file instead.
#[test]
fn golden_hashes_of_the_builtin_scenarios() {
    let now = all_golden();
    if std::env::var_os("RAILSLIP_BLESS").is_some() {
        let text = serde_json::to_string_pretty(&golden_file(&now)).expect("json");
        std::fs::write(golden_path(), text + "\n").expect("write the golden file");
        return;
    }
    let text = std::fs::read_to_string(golden_path()).expect("read the golden file");
    let file: Value = serde_json::from_str(&text).expect("golden file is JSON");
    assert_eq!(
        file["steps"],
        json!(GOLDEN_STEPS),
        "the golden step counts changed: regenerate"
    );
    let last: BTreeMap<_, _> = now.values().map(|h| (h[3].clone(), ())).collect();
    assert_eq!(
        last.len(),
        now.len(),
        "two built-ins end in the same state: the golden run is too short to tell them apart"
    );
    let mut differ = Vec::new();
    for (name, got) in &now {
        let want = &file["hashes"][name];
        if *want != json!(got) {
            differ.push(format!("{name}: golden {want}, now {got:?}"));
        }
    }
    let stored = file["hashes"].as_object().map_or(0, serde_json::Map::len);
    assert!(
        differ.is_empty() && stored == now.len(),
        "state hashes differ from {} ({} stored, {} built-ins):\n{}\nIf the change is on \
         purpose: RAILSLIP_BLESS=1 cargo test -p railslip-tests --test determinism golden",
        golden_path().display(),
        stored,
        now.len(),
        differ.join("\n")
    );
}

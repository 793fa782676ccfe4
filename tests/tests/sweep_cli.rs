//! `railslip sweep` end to end: the Cartesian product, shards and their merge equal to the
//! unsharded sweep row for row, resumption after an interruption, Slurm's array variables,
//! and bad parameters refused before anything runs.

use std::path::{Path, PathBuf};
use std::process::Command;

use railslip_tests::{railslip_bin, railslip_json, railslip_rejects};

/// A short curve: 20 m lead-in, 10 m transitions, 12 m arc, 20 m lead-out.
const SHORT: &str = "name = \"short\"\nlead_in_m = 20.0\ntransition_m = 10.0\narc_m = 12.0\n\
                     lead_out_m = 20.0\n";

fn scratch(name: &str) -> (PathBuf, String) {
    let d = std::env::temp_dir().join(format!("railslip-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let f = d.join("short.toml");
    std::fs::write(&f, SHORT).unwrap();
    (d, f.to_str().unwrap().to_string())
}

fn sweep(base: &str, out: &Path, extra: &[&str]) -> serde_json::Value {
    let mut args = vec![
        "sweep",
        "--base",
        base,
        "--param",
        "speed_kmh=45,55",
        "--param",
        "mu_s=0.25,0.35",
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "2",
    ];
    args.extend_from_slice(extra);
    railslip_json(&args)
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap()
}

#[test]
fn shards_merge_to_the_unsharded_sweep_and_an_interrupted_sweep_resumes() {
    let (dir, base) = scratch("shards");
    let all = dir.join("all");
    let r = sweep(&base, &all, &[]);
    assert_eq!(
        (r["total_cases"].as_u64(), r["ran"].as_u64()),
        (Some(4), Some(4))
    );
    let csv = read(&all.join("cases.csv"));
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 5);
    assert!(lines[0].starts_with("case,speed_kmh,mu_s,steps,sim_s,state_hash,"));
    // The last parameter varies fastest; rows sorted by case.
    assert!(lines[1].starts_with("0,45,0.25,"));
    assert!(lines[2].starts_with("1,45,0.35,"));
    assert!(lines[4].starts_with("3,55,0.35,"));
    // Faster running, fewer steps over the same curve.
    let steps = |l: &str| l.split(',').nth(3).unwrap().parse::<u64>().unwrap();
    assert!(steps(lines[1]) > steps(lines[3]));
    // The manifest's hashes are the table's.
    let m: serde_json::Value = serde_json::from_str(&read(&all.join("manifest.json"))).unwrap();
    for (k, c) in m["cases"].as_array().unwrap().iter().enumerate() {
        assert_eq!(c["case"], k);
        let hash = lines[k + 1].split(',').nth(5).unwrap();
        assert_eq!(c["state_hash"], hash);
    }

    // Two shards, one from the flags and one from Slurm's variables, then a merge.
    let s0 = dir.join("shard-0");
    let r0 = sweep(&base, &s0, &["--shard-index", "0", "--shard-count", "2"]);
    assert_eq!(r0["shard_cases"], 2);
    let s1 = dir.join("shard-1");
    let out = Command::new(railslip_bin())
        .args([
            "sweep",
            "--base",
            &base,
            "--param",
            "speed_kmh=45,55",
            "--param",
            "mu_s=0.25,0.35",
        ])
        .args(["--out", s1.to_str().unwrap(), "--jobs", "2", "--json"])
        .env("SLURM_ARRAY_TASK_ID", "2")
        .env("SLURM_ARRAY_TASK_MIN", "1")
        .env("SLURM_ARRAY_TASK_COUNT", "2")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let shard1 = read(&s1.join("cases.csv"));
    assert!(
        shard1
            .lines()
            .skip(1)
            .all(|l| l.starts_with('1') || l.starts_with('3')),
        "{shard1}"
    );
    let merged = dir.join("merged");
    let mr = railslip_json(&[
        "sweep",
        "merge",
        s0.to_str().unwrap(),
        s1.to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert_eq!(mr["cases"], 4);
    assert_eq!(mr["missing"].as_array().unwrap().len(), 0);
    assert_eq!(
        read(&merged.join("cases.csv")),
        csv,
        "merged shards = the unsharded sweep"
    );

    // Interrupted: case 2's row is lost. A rerun runs only that case.
    let kept: Vec<&str> = lines
        .iter()
        .copied()
        .filter(|l| !l.starts_with("2,"))
        .collect();
    std::fs::write(all.join("cases.csv"), kept.join("\n") + "\n").unwrap();
    let again = sweep(&base, &all, &[]);
    assert_eq!(
        (again["ran"].as_u64(), again["skipped"].as_u64()),
        (Some(1), Some(3))
    );
    assert_eq!(
        read(&all.join("cases.csv")),
        csv,
        "the rerun case is bit-identical"
    );
}

#[test]
fn bad_sweeps_are_refused_before_anything_runs() {
    let (dir, base) = scratch("bad");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    // Each bad sweep (base, its other arguments) and what its error must name.
    let cases: [(&str, &[&str], &str); 5] = [
        (&base, &["--param", "raduis_m=200"], "radius_m"),
        (&base, &["--param", "radius_m=-1"], "out of range"),
        (&base, &["--param", "speed_kmh"], "KEY=V1"),
        (
            &base,
            &[
                "--param",
                "mu_s=0.3",
                "--shard-index",
                "2",
                "--shard-count",
                "2",
            ],
            "shard",
        ),
        ("paper-999m", &["--param", "mu_s=0.3"], "unknown scenario"),
    ];
    for (base, rest, expected) in cases {
        let mut args = vec!["sweep", "--base", base, "--out", o];
        args.extend_from_slice(rest);
        let e = railslip_rejects(&args);
        assert!(e.contains(expected), "{args:?}: {e}");
    }
    assert!(!out.exists(), "nothing was written");
    // Another sweep's directory is not mixed into.
    let a = dir.join("a");
    railslip_json(&[
        "sweep",
        "--base",
        &base,
        "--param",
        "mu_s=0.3",
        "--out",
        a.to_str().unwrap(),
    ]);
    let e = railslip_rejects(&[
        "sweep",
        "--base",
        &base,
        "--param",
        "mu_k=0.2",
        "--out",
        a.to_str().unwrap(),
    ]);
    assert!(e.contains("another sweep"), "{e}");
}

//! The shipped example scenarios (`examples/scenarios/`) are accepted and step: each runs
//! 20 steps through `railslip run` and exits 0 with its summary written.

use std::path::PathBuf;

#[test]
fn every_example_scenario_runs() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("examples/scenarios")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 3, "{files:?}");
    for f in files {
        let out = std::env::temp_dir().join(format!(
            "railslip-example-{}-{}",
            std::process::id(),
            f.file_stem().unwrap().to_string_lossy()
        ));
        let _ = std::fs::remove_dir_all(&out);
        let run = railslip_tests::railslip(&[
            "run",
            f.to_str().unwrap(),
            "--steps",
            "20",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(
            run.status.success(),
            "{}: {}",
            f.display(),
            String::from_utf8_lossy(&run.stderr)
        );
        assert!(out.join("summary.json").is_file(), "{}", f.display());
        let _ = std::fs::remove_dir_all(&out);
    }
}

//! `railslip sweep merge DIR… --out DIR`: the shards of one sweep into one table.

use std::path::{Path, PathBuf};

use super::manifest::Manifest;
use super::table;
use crate::HostError;

/// What a merge found.
#[derive(Debug, Clone, serde::Serialize)]
pub struct MergeReport {
    /// Shard directories read.
    pub shards: usize,
    /// Distinct cases merged.
    pub cases: usize,
    /// Cases of the product that no shard had.
    pub missing: Vec<usize>,
    /// The merged table.
    pub cases_csv: PathBuf,
}

/// Merges the shard directories `dirs` into `out`.
///
/// # Errors
///
/// A directory without `cases.csv` or `manifest.json`, shards of different sweeps, two
/// shards with different rows for one case, or a write failure.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<MergeReport, HostError> {
    let mut first: Option<Manifest> = None;
    let mut header = String::new();
    let mut rows: Vec<(usize, String)> = Vec::new();
    let mut entries = Vec::new();
    for dir in dirs {
        let m = Manifest::read(&dir.join("manifest.json"))?.ok_or_else(|| {
            HostError::Usage(format!(
                "{}: no manifest.json (not a sweep directory)",
                dir.display()
            ))
        })?;
        let (head, shard_rows) = table::read(&dir.join("cases.csv"), None)?
            .ok_or_else(|| HostError::Usage(format!("{}: no cases.csv", dir.display())))?;
        if let Some(f) = &first {
            if f.params != m.params || f.base_toml != m.base_toml || head != header {
                return Err(HostError::Usage(format!(
                    "{}: a shard of another sweep (other base, parameters or columns)",
                    dir.display()
                )));
            }
        } else {
            header = head;
            first = Some(m.clone());
        }
        for (id, line) in shard_rows {
            match rows.iter().find(|(i, _)| *i == id) {
                Some((_, l)) if *l != line => {
                    return Err(HostError::Usage(format!(
                        "case {id} differs between shards ({}): not the same sweep",
                        dir.display()
                    )));
                }
                Some(_) => {}
                None => rows.push((id, line)),
            }
        }
        for e in m.cases {
            if !entries.iter().any(|x: &super::CaseEntry| x.case == e.case) {
                entries.push(e);
            }
        }
    }
    let mut manifest =
        first.ok_or_else(|| HostError::Usage("sweep merge: no directories given".into()))?;
    std::fs::create_dir_all(out).map_err(|source| HostError::write(out, source))?;
    let csv = out.join("cases.csv");
    table::write(&csv, &header, &mut rows)?;
    manifest.shard = None;
    manifest.cases = entries;
    manifest.write(&out.join("manifest.json"))?;
    let missing = (0..manifest.total_cases)
        .filter(|id| !rows.iter().any(|(i, _)| i == id))
        .collect();
    Ok(MergeReport {
        shards: dirs.len(),
        cases: rows.len(),
        missing,
        cases_csv: csv,
    })
}

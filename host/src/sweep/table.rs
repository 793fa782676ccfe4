//! `cases.csv`: one row per case, sorted by case number. It holds only what the physics
//! determines (no wall times), so the same cases give the same file on any machine and
//! under any sharding; wall times go to the manifest.

use std::path::Path;

use super::plan::Param;
use crate::HostError;
use crate::io::atomic_write::write_atomically;
use crate::run::Summary;

/// Per-wheel columns, after the wheel's `ws{n}_{high|low}_` prefix.
const WHEEL_FIELDS: [&str; 10] = [
    "verdict",
    "arc_cycles",
    "arc_slip_fraction",
    "slip_events",
    "slip_distance_m",
    "dominant_hz",
    "wavelength_m",
    "max_creep_force_factor",
    "min_saturation_margin",
    "max_flange_normal_n",
];

/// The header for a sweep over `params`.
pub fn header(params: &[Param]) -> String {
    let mut h = vec!["case".to_string()];
    h.extend(params.iter().map(|p| p.key.clone()));
    h.extend(["steps", "sim_s", "state_hash"].map(String::from));
    for ws in 1..=4 {
        for side in ["high", "low"] {
            for f in WHEEL_FIELDS {
                h.push(format!("ws{ws}_{side}_{f}"));
            }
        }
    }
    h.join(",")
}

/// The row of case `id` with `values` and its `summary`.
pub fn row(id: usize, values: &[(String, String)], summary: &Summary) -> String {
    let mut r = vec![id.to_string()];
    r.extend(values.iter().map(|(_, v)| v.clone()));
    r.push(summary.steps.to_string());
    r.push(summary.sim_s.to_string());
    r.push(summary.state_hash.clone());
    let opt = |x: Option<f64>| x.map_or_else(String::new, |v| v.to_string());
    for w in &summary.wheels {
        r.push(w.verdict.name().to_string());
        r.push(w.arc_cycles.to_string());
        r.push(w.arc_slip_fraction.to_string());
        r.push(w.slip_events.to_string());
        r.push(w.slip_distance_m.to_string());
        r.push(opt(w.dominant_hz));
        r.push(opt(w.wavelength_m));
        r.push(w.max_creep_force_factor.to_string());
        r.push(w.min_saturation_margin.to_string());
        r.push(w.max_flange_normal_n.to_string());
    }
    r.join(",")
}

/// A table read back: its header line and its (case id, line) rows.
pub type Table = (String, Vec<(usize, String)>);

/// The rows of an existing `cases.csv` as (case id, line), if the file exists.
///
/// # Errors
///
/// [`HostError::Usage`] if it has another header (another sweep's directory) or a row
/// without a case number; [`HostError::Write`] if it cannot be read.
pub fn read(path: &Path, expected_header: Option<&str>) -> Result<Option<Table>, HostError> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(source) => return Err(HostError::write(path, source)),
    };
    let mut lines = text.lines();
    let head = lines.next().unwrap_or("").to_string();
    if expected_header.is_some_and(|h| head != h) {
        return Err(HostError::Usage(format!(
            "{}: its columns are not this sweep's (another sweep's directory?)",
            path.display()
        )));
    }
    let mut rows = Vec::new();
    for (n, line) in lines.enumerate() {
        if line.is_empty() {
            continue;
        }
        let id = line
            .split(',')
            .next()
            .and_then(|c| c.parse::<usize>().ok())
            .ok_or_else(|| {
                HostError::Usage(format!("{}:{}: no case number", path.display(), n + 2))
            })?;
        rows.push((id, line.to_string()));
    }
    Ok(Some((head, rows)))
}

/// Writes `header` and `rows` sorted by case number (through a temporary file and a
/// rename, so the file is never half written).
///
/// # Errors
///
/// [`HostError::Write`].
pub fn write(path: &Path, header: &str, rows: &mut [(usize, String)]) -> Result<(), HostError> {
    rows.sort_by_key(|(id, _)| *id);
    let mut text = String::with_capacity(64 * rows.len() + header.len());
    text.push_str(header);
    text.push('\n');
    for (_, line) in rows.iter() {
        text.push_str(line);
        text.push('\n');
    }
    Ok(write_atomically(path, text.as_bytes())?)
}

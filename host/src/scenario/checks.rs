//! Checks of derived values before anything is built, and which key an error names.
//!
//! A bound often comes from another key: the transition's limit π·R from `radius_m`, μk's
//! from `mu_s`, the window's room from the sleeper spacing and the jump. When the user did
//! not write the key whose value is out of range, the error names the key they did write
//! that set its bound, with its line ([`blame`]), so the message always points at a line
//! of the file.

use railslip_core::track::TrackError;

use super::{Scenario, ScenarioError, spec};
use crate::show::num;

/// An error about `key` (a scenario key, a `model.<path>` or [`spec::TRACK_WINDOW`]), at
/// the key the user wrote: `key` itself when written, else the first written key that sets
/// its bound ([`spec::bound_by`]), else `key` without a line (the whole scenario for the
/// track window).
pub fn blame(s: &Scenario, key: &str, message: String) -> ScenarioError {
    if s.wrote(key) {
        return s.error_at(key, message);
    }
    let window = key == spec::TRACK_WINDOW;
    match spec::bound_by(key).iter().find(|d| s.wrote(d)) {
        Some(dep) if window => s.error_at(dep, message),
        Some(dep) => s.error_at(dep, format!("puts `{key}` out of range: {message}")),
        None if window => ScenarioError::whole(&s.origin, message),
        None => s.error_at(key, message),
    }
}

/// How the core's names of parameters (`ParamError::name`) begin where the `[model]` path
/// begins otherwise: the core names `SimParams`' own fields `sim.…` and the curve's
/// `alignment.…`; the rest (`track.…`, `wedge.…`) are the path or its end.
const CORE_PREFIXES: [(&str, &str); 2] = [("sim.", ""), ("alignment.", "curve.")];

/// The scenario key for core parameter `name`: the scenario key that sets it
/// ([`spec::KEYS`]), the written `[model]` path it is the end of (`wedge.mu` →
/// `model.wagon.wedge.mu`), or `model.<path>`.
pub fn key_for(s: &Scenario, name: &str) -> String {
    if let Some(k) = spec::by_core_name(name) {
        return k.name.to_string();
    }
    let path = CORE_PREFIXES
        .iter()
        .find_map(|(core, model)| Some(format!("{model}{}", name.strip_prefix(core)?)))
        .unwrap_or_else(|| name.to_string());
    let suffix = format!(".{path}");
    s.written
        .iter()
        .find(|w| {
            w.strip_prefix("model.")
                .is_some_and(|p| p == path || p.ends_with(&suffix))
        })
        .cloned()
        .unwrap_or_else(|| format!("model.{path}"))
}

/// Checks that need no plant: the track's own ranges (before the window is laid out with
/// them), the jump rule, and the wagon's start on the alignment.
pub fn before_build(s: &Scenario) -> Option<ScenarioError> {
    let p = &s.params;
    if let Err(e) = p.track.validate() {
        return Some(blame(s, &key_for(s, e.name), e.to_string()));
    }
    let (modes, bays) = (s.spec.modes, s.spec.window_bays);
    if !crate::plant::is_built(modes, bays) {
        return Some(s.error_at(
            "window_bays",
            format!(
                "a window of {bays} bays needs at least one mode per bay: modes = {modes} is \
                 fewer"
            ),
        ));
    }
    let jump = p.track.window.jump_bays;
    if !(1..bays).contains(&jump) {
        let e = TrackError::JumpBays {
            jump_bays: jump,
            bays,
        };
        return Some(blame(s, "model.track.window.jump_bays", e.to_string()));
    }
    let g = &p.wagon.geometry;
    let reach_m = g.bogie_half_distance_m + g.half_wheelbase_m;
    let trail_m = p.start_m - reach_m;
    if trail_m.is_nan() || trail_m < 0.0 {
        return Some(blame(
            s,
            "model.start_m",
            format!(
                "{} m puts the trailing wheelset {} m before the start of the track (station 0); \
                 the car body starts at least {} m in",
                num(p.start_m),
                num(-trail_m),
                num(reach_m)
            ),
        ));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refused(text: &str) -> String {
        Scenario::parse(text, "t.toml").unwrap_err().to_string()
    }

    #[test]
    fn a_derived_bound_names_the_key_that_was_written_with_its_line() {
        let e = refused("name = \"x\"\nradius_m = 1\n");
        assert!(e.starts_with("t.toml:2: key `radius_m`"), "{e}");
        assert!(e.contains("transition_m") && e.contains("3.142"), "{e}");
        let e = refused("mu_s = 0.1\n");
        assert!(e.starts_with("t.toml:1: key `mu_s`"), "{e}");
    }

    #[test]
    fn every_key_that_sets_a_bound_is_a_key_or_a_model_leaf() {
        let leaves = super::super::model::leaves(&railslip_core::sim::SimParams::paper_240m());
        let deps = spec::KEYS
            .iter()
            .flat_map(|k| k.bound_by)
            .chain(spec::TRACK_WINDOW_BOUND_BY);
        for dep in deps {
            let leaf = dep
                .strip_prefix("model.")
                .is_some_and(|p| leaves.iter().any(|(l, _)| l == p));
            assert!(spec::key(dep).is_some() || leaf, "{dep}");
        }
    }

    #[test]
    fn track_and_window_keys_are_named_as_written() {
        let e = refused("[model]\ntrack.sleeper_spacing_m = 0\n");
        assert!(
            e.starts_with("t.toml:2: key `model.track.sleeper_spacing_m`"),
            "{e}"
        );
        let e = refused("[model]\ntrack.window.jump_bays = 9223372036854775807\n");
        assert!(
            e.starts_with("t.toml:2: key `model.track.window.jump_bays`"),
            "{e}"
        );
        assert!(e.len() < 160, "{e}");
        let e = refused("[model]\nstart_m = -1e300\n");
        assert!(e.starts_with("t.toml:2: key `model.start_m`"), "{e}");
        assert!(e.contains("-1e300 m"), "{e}");
    }
}

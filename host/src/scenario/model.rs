//! `[model]` overrides: any parameter of [`SimParams`] by its dotted path, e.g.
//! `wagon.wedge.mu = 0.4` or `track.support.pad_vertical_stiffness_n_per_m = 2e8`.
//!
//! The paths are the serde field names of the core parameter structs, which carry their
//! units (`_kg`, `_n_per_m`, `_rad`). Paths the scenario's own keys set (the curve, friction,
//! speed and step) are refused here, with the key to use instead, so that each quantity has
//! one name.

use railslip_core::sim::SimParams;
use serde_json::{Map, Value};

/// Paths owned by a scenario key (or by the simulation), and what to use instead.
const OWNED: [(&str, &str); 12] = [
    ("curve.lead_in_m", "the top-level key `lead_in_m`"),
    ("curve.transition_m", "the top-level key `transition_m`"),
    ("curve.arc_m", "the top-level key `arc_m`"),
    ("curve.radius_m", "the top-level key `radius_m`"),
    ("curve.cant_m", "the top-level key `cant_mm`"),
    ("curve.lead_out_m", "the top-level key `lead_out_m`"),
    ("curve.direction", "the top-level key `direction`"),
    ("friction", "the top-level keys `mu_s` and `mu_k`"),
    ("speed_mps", "the top-level key `speed_kmh`"),
    ("step_s", "the top-level key `step_s`"),
    ("track.time_step_s", "the top-level key `step_s`"),
    (
        "track.window.start_m",
        "nothing: the simulation places the window",
    ),
];

/// One override: a dotted path and its new value.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// Dotted path below `model`, e.g. `wagon.wedge.mu`.
    pub path: String,
    /// The new value (a JSON number, string or bool).
    pub value: Value,
    /// 1-based line in the scenario source, when parsed from one.
    pub line: Option<usize>,
}

/// Why an override was refused.
#[derive(Debug, Clone, PartialEq)]
pub struct OverrideError {
    /// The path as written.
    pub path: String,
    /// What was wrong.
    pub message: String,
}

/// `params` as a tree of serde values.
pub fn tree(params: &SimParams) -> Value {
    serde_json::to_value(params).unwrap_or(Value::Null)
}

/// Applies `overrides` in order to `params`.
///
/// # Errors
///
/// The first override whose path is unknown (with the nearest valid one), owned by a
/// scenario key, not a leaf, or of the wrong type.
pub fn apply(params: &SimParams, overrides: &[Override]) -> Result<SimParams, OverrideError> {
    let mut t = tree(params);
    for o in overrides {
        set(&mut t, o)?;
    }
    serde_json::from_value(t).map_err(|e| OverrideError {
        path: String::new(),
        message: format!("the overrides do not form valid parameters: {e}"),
    })
}

fn set(tree: &mut Value, o: &Override) -> Result<(), OverrideError> {
    let err = |message: String| OverrideError {
        path: o.path.clone(),
        message,
    };
    if let Some((_, instead)) = OWNED.iter().find(|(p, _)| *p == o.path) {
        return Err(err(format!("not set in [model]; use {instead}")));
    }
    let mut node = tree;
    let mut walked = String::new();
    for part in o.path.split('.') {
        let Value::Object(map) = node else {
            return Err(err(format!("`{walked}` is a value, not a table")));
        };
        let hint = super::error::did_you_mean(part, map.keys().map(String::as_str));
        let at = if walked.is_empty() { "model" } else { &walked };
        let unknown = format!(
            "unknown key `{}` in `{at}`{hint}",
            crate::show::excerpt(part)
        );
        if !walked.is_empty() {
            walked.push('.');
        }
        walked.push_str(part);
        if let Some((_, instead)) = OWNED.iter().find(|(p, _)| *p == walked) {
            return Err(err(format!("not set in [model]; use {instead}")));
        }
        node = map.get_mut(part).ok_or_else(|| err(unknown))?;
    }
    match (&*node, &o.value) {
        (Value::Object(_), _) => Err(err("is a table; set one of its keys".into())),
        (Value::Number(old), Value::Number(new)) => {
            if old.is_u64() && !new.is_u64() {
                Err(err(format!("expected a non-negative integer, got {new}")))
            } else {
                *node = o.value.clone();
                Ok(())
            }
        }
        (Value::String(_), Value::String(_)) | (Value::Bool(_), Value::Bool(_)) => {
            *node = o.value.clone();
            Ok(())
        }
        (old, new) => Err(err(format!(
            "expected {}, got {}",
            type_name(old),
            type_name(new)
        ))),
    }
}

fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Bool(_) => "a boolean",
        Value::Object(_) => "a table",
        Value::Array(_) => "an array",
        Value::Null => "nothing",
    }
}

/// Every overridable leaf path with its default value, in tree order.
pub fn leaves(params: &SimParams) -> Vec<(String, Value)> {
    let mut out = Vec::new();
    if let Value::Object(map) = tree(params) {
        collect(&map, "", &mut out);
    }
    out.retain(|(p, _)| {
        !OWNED
            .iter()
            .any(|(o, _)| p == o || (p.starts_with(o) && p[o.len()..].starts_with('.')))
    });
    out
}

fn collect(map: &Map<String, Value>, prefix: &str, out: &mut Vec<(String, Value)>) {
    for (k, v) in map {
        let path = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            Value::Object(m) => collect(m, &path, out),
            _ => out.push((path, v.clone())),
        }
    }
}

/// The leaves of `params` that differ from `base`, as overrides (for writing a scenario).
pub fn diff(base: &SimParams, params: &SimParams) -> Vec<Override> {
    let before = leaves(base);
    leaves(params)
        .into_iter()
        .zip(before)
        .filter(|((_, a), (_, b))| a != b)
        .map(|((path, value), _)| Override {
            path,
            value,
            line: None,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn o(path: &str, value: Value) -> Override {
        Override {
            path: path.into(),
            value,
            line: None,
        }
    }

    #[test]
    fn a_leaf_override_changes_exactly_that_parameter() {
        let base = SimParams::paper_240m();
        let p = apply(&base, &[o("wagon.wedge.mu", 0.35.into())]).unwrap();
        assert_eq!(p.wagon.wedge.mu, 0.35);
        let mut expect = base;
        expect.wagon.wedge.mu = 0.35;
        assert_eq!(p, expect);
        let d = diff(&base, &p);
        assert_eq!(d.len(), 1);
        assert_eq!(d[0].path, "wagon.wedge.mu");
    }

    #[test]
    fn unknown_paths_name_the_nearest_key() {
        let base = SimParams::paper_240m();
        let e = apply(&base, &[o("wagon.wedge.muu", 0.4.into())]).unwrap_err();
        assert!(e.message.contains("did you mean `mu`"), "{}", e.message);
        let e = apply(&base, &[o("wagon.wegde.mu", 0.4.into())]).unwrap_err();
        assert!(e.message.contains("`wedge`"), "{}", e.message);
    }

    #[test]
    fn owned_paths_and_wrong_types_are_refused() {
        let base = SimParams::paper_240m();
        let e = apply(&base, &[o("curve.radius_m", 300.0.into())]).unwrap_err();
        assert!(e.message.contains("radius_m"), "{}", e.message);
        let e = apply(&base, &[o("friction.StickSlip.mu_static", 0.2.into())]).unwrap_err();
        assert!(e.message.contains("mu_s"), "{}", e.message);
        let e = apply(&base, &[o("wagon.wedge.mu", "high".into())]).unwrap_err();
        assert!(e.message.contains("expected a number"), "{}", e.message);
        let e = apply(&base, &[o("wagon.wedge", 1.0.into())]).unwrap_err();
        assert!(e.message.contains("is a table"), "{}", e.message);
        let e = apply(&base, &[o("track.window.jump_bays", 2.5.into())]).unwrap_err();
        assert!(e.message.contains("integer"), "{}", e.message);
    }

    #[test]
    fn the_leaf_list_covers_the_model_but_not_the_owned_paths() {
        let l = leaves(&SimParams::paper_240m());
        let has = |p: &str| l.iter().any(|(x, _)| x == p);
        assert!(has("wagon.car_body.mass_kg"));
        assert!(has("track.support.pad_vertical_stiffness_n_per_m"));
        assert!(has("curve.cant_base_m"));
        assert!(has("elastic.young_pa"));
        assert!(!has("curve.radius_m"));
        assert!(!has("speed_mps"));
        assert!(!has("track.time_step_s"));
        assert!(l.len() > 80, "{}", l.len());
    }
}

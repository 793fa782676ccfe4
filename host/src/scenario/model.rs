//! `[model]` overrides: any parameter of [`SimParams`] by its dotted path, e.g.
//! `wagon.wedge.mu = 0.4` or `track.support.pad_vertical_stiffness_n_per_m = 2e8`.
//!
//! The paths are the serde field names of the core parameter structs, which carry their
//! units (`_kg`, `_n_per_m`, `_rad`). Paths the scenario's own keys set (the curve, friction,
//! speed and step: [`spec::KEYS`]) are refused here, with the key to use instead, so that
//! each quantity has one name.
//!
//! NOTE: the overrides are applied to a serde tree of [`SimParams`], not by typed setters.
//! Setters would need a hand-kept path table of every leaf (over 80, in nested structs and
//! the externally tagged friction enum) that the serde field names already are, and the
//! refusals read the tree: the near keys of an unknown one are its siblings, an integer
//! leaf refuses a fraction because its value is an integer, and a bad enum variant is
//! refused with serde's message; `leaves` and `diff` print the tree's values as they are.
//! The same errors from setters would need the tree's shape and serde's messages anyway.

use railslip_core::sim::SimParams;

use super::spec;
use serde::Deserialize;
use serde_json::{Map, Value};

/// Paths the simulation sets itself, which neither `[model]` nor a scenario key sets, and
/// what to use instead.
const SIMULATION_SETS: [(&str, &str); 1] = [(
    "track.window.start_m",
    "nothing: the simulation places the window",
)];

/// One override: a dotted path and its new value.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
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
///
/// # Errors
///
/// Parameters that have no tree (a non-finite number, which JSON cannot hold): they are
/// refused rather than read back as something else.
pub fn tree(params: &SimParams) -> Result<Value, OverrideError> {
    serde_json::to_value(params).map_err(|e| OverrideError {
        path: String::new(),
        message: format!("the parameters have no tree of values: {e}"),
    })
}

/// Applies `overrides` in order to `params`.
///
/// # Errors
///
/// The first override whose path is unknown (with the nearest valid one), owned by a
/// scenario key, not a leaf, or of the wrong type.
pub fn apply(params: &SimParams, overrides: &[Override]) -> Result<SimParams, OverrideError> {
    // NOTE: the tree is built and read back only for what it is for, changing leaves.
    if overrides.is_empty() {
        return Ok(*params);
    }
    Tree::of(params)?.apply(overrides)
}

/// The tree of one set of parameters, which overrides are applied to and read back from
/// over and over (a sweep's cases): built once, and left as it was after each use.
#[derive(Debug, Clone)]
pub struct Tree(Value);

impl Tree {
    /// The tree of `params`.
    ///
    /// # Errors
    ///
    /// As [`tree`].
    pub fn of(params: &SimParams) -> Result<Self, OverrideError> {
        tree(params).map(Self)
    }

    /// The tree's parameters with `overrides` applied in order.
    ///
    /// # Errors
    ///
    /// As [`apply`].
    pub fn apply(&mut self, overrides: &[Override]) -> Result<SimParams, OverrideError> {
        let mut replaced = Vec::with_capacity(overrides.len());
        let mut result = Ok(());
        for o in overrides {
            match set(&mut self.0, o) {
                Ok(old) => replaced.push((o, old)),
                Err(e) => {
                    result = Err(e);
                    break;
                }
            }
        }
        // NOTE: read from the borrowed tree, which neither copies nor consumes it.
        let params = result.and_then(|()| {
            SimParams::deserialize(&self.0).map_err(|e| OverrideError {
                path: String::new(),
                message: format!("the overrides do not form valid parameters: {e}"),
            })
        });
        for (o, old) in replaced.into_iter().rev() {
            if let Ok(leaf) = walk(&mut self.0, &o.path) {
                *leaf = old;
            }
        }
        params
    }
}

/// What sets `path` (or a table above it) instead of `[model]`, if a scenario key or the
/// simulation does: "the top-level key `cant_mm`".
fn owner(path: &str) -> Option<String> {
    let keys: Vec<String> = spec::setting(path)
        .map(|k| format!("`{}`", k.name))
        .collect();
    match keys.as_slice() {
        [] => SIMULATION_SETS
            .iter()
            .find(|(t, _)| spec::covers(t, path))
            .map(|(_, instead)| (*instead).to_string()),
        [one] => Some(format!("the top-level key {one}")),
        [first @ .., last] => Some(format!(
            "the top-level keys {} and {last}",
            first.join(", ")
        )),
    }
}

/// Sets the leaf `o` names to its value; the leaf's value before.
fn set(tree: &mut Value, o: &Override) -> Result<Value, OverrideError> {
    let err = |message: String| OverrideError {
        path: o.path.clone(),
        message,
    };
    if let Some(instead) = owner(&o.path) {
        return Err(err(format!("not set in [model]; use {instead}")));
    }
    let node = walk(tree, &o.path).map_err(err)?;
    match (&*node, &o.value) {
        (Value::Object(_), _) => Err(err("is a table; set one of its keys".into())),
        (Value::Number(old), Value::Number(new)) if old.is_u64() && !new.is_u64() => {
            Err(err(format!("expected a non-negative integer, got {new}")))
        }
        (Value::Number(_), Value::Number(_))
        | (Value::String(_), Value::String(_))
        | (Value::Bool(_), Value::Bool(_)) => Ok(std::mem::replace(node, o.value.clone())),
        (old, new) => Err(err(format!(
            "expected {}, got {}",
            type_name(old),
            type_name(new)
        ))),
    }
}

/// The node at dotted `path`, or why there is none.
fn walk<'a>(tree: &'a mut Value, path: &str) -> Result<&'a mut Value, String> {
    // NOTE: the walk does no more than look keys up; what an unknown key is near is
    // worked out only for the error (`unknown`), not at every part of every path.
    let mut node = tree;
    let mut walked = 0;
    for part in path.split('.') {
        let at = &path[..walked.max(1) - 1];
        let Value::Object(map) = node else {
            return Err(format!("`{at}` is a value, not a table"));
        };
        if !map.contains_key(part) {
            return Err(unknown(map, part, at));
        }
        node = map
            .get_mut(part)
            .ok_or_else(|| format!("no key `{}`", crate::show::excerpt(part)))?;
        walked += part.len() + 1;
    }
    Ok(node)
}

/// The refusal of key `part`, not in table `map` at path `at` (empty at the top).
fn unknown(map: &Map<String, Value>, part: &str, at: &str) -> String {
    let hint = super::error::did_you_mean(part, map.keys().map(String::as_str));
    let at = if at.is_empty() { "model" } else { at };
    format!(
        "unknown key `{}` in `{at}`{hint}",
        crate::show::excerpt(part)
    )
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
    if let Ok(Value::Object(map)) = tree(params) {
        collect(&map, "", &mut out);
    }
    out.retain(|(p, _)| owner(p).is_none());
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
    fn every_path_a_key_sets_is_in_the_model_and_refused_naming_the_key() {
        let base = SimParams::paper_240m();
        let t = tree(&base).unwrap();
        for k in &spec::KEYS {
            for path in k.sets {
                let node = path.split('.').try_fold(&t, |n, part| n.get(part));
                assert!(node.is_some(), "{} sets {path}, not in the model", k.name);
                let e = apply(&base, &[o(path, 1.0.into())]).unwrap_err();
                assert!(
                    e.message.contains(&format!("`{}`", k.name)),
                    "{}",
                    e.message
                );
            }
        }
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

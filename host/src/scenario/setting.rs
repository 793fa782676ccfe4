//! A key set to a value given as text (`--param KEY=VALUE`): checked once, then applied to
//! as many scenarios as need it (a sweep's cases) without being checked again.
//!
//! A sweep of n cases sets the same few values over and over. What depends on a value
//! alone (is the key known, is the value of its type and in range) is worked out once per
//! value ([`Scenario::setting`]); what depends on the case (the checks between keys, the
//! core's own checks) once per case ([`Scenario::with_settings`]); and the parameters the
//! `[model]` overrides give, which are read back through a tree of serde values, once per
//! combination of the values they depend on ([`Memo`]).

use std::collections::HashMap;
use std::collections::hash_map::Entry;

use railslip_core::contact::equivalent::SaturationRule;
use railslip_core::sim::SimParams;

use super::model::{self, Override, OverrideError, Tree};
use super::spec::{self, KEYS, Key, Load, Spec, Value};
use super::{Scenario, ScenarioError, error};
use crate::show::{excerpt, excerpt_to};

/// Characters of an origin that names several settings (`--param A=1 --param B=2`): about
/// as long as one setting's, whose key and value are cut to 40 characters each.
pub const ORIGIN_CHARS: usize = 100;

/// A checked key and value.
#[derive(Debug, Clone)]
pub struct Setting {
    /// The key as written: a scenario key or `model.<path>`.
    pub key: String,
    /// `--param KEY=VALUE`, quoted cut: what an error about this setting names as its
    /// origin.
    pub origin: String,
    what: What,
}

#[derive(Debug, Clone)]
enum What {
    Key(&'static Key, Value),
    // NOTE: a path is checked where it is applied (`model::Tree::apply`), against the
    // tree kept there, once per combination of overrides (`Memo`), not once per case.
    Model(Override),
}

impl Scenario {
    /// `key` set to `value` (text, as on a command line), checked: a scenario key
    /// (`speed_kmh`) or a `[model]` path (`model.wagon.wedge.mu`). Numbers are read as
    /// numbers, anything else as a string.
    ///
    /// # Errors
    ///
    /// An unknown scenario key (with the nearest), or a value of the wrong type or out of
    /// range; the error's origin is `--param KEY=VALUE`.
    pub fn setting(key: &str, value: &str) -> Result<Setting, ScenarioError> {
        let origin = format!("--param {}={}", excerpt(key), excerpt(value));
        let number = value.trim().parse::<f64>().ok();
        let what = if let Some(path) = key.strip_prefix("model.") {
            let t = value.trim();
            let v = if let Ok(i) = t.parse::<i64>() {
                serde_json::Value::from(i)
            } else if let Some(n) = number.and_then(serde_json::Number::from_f64) {
                serde_json::Value::Number(n)
            } else {
                serde_json::Value::String(value.to_string())
            };
            What::Model(Override {
                path: path.to_string(),
                value: v,
                line: None,
            })
        } else {
            let Some(k) = spec::key(key) else {
                let hint = error::did_you_mean(key, KEYS.iter().map(|k| k.name));
                return Err(ScenarioError::at(
                    &origin,
                    None,
                    key,
                    format!("unknown key{hint}; model parameters are `model.<path>`"),
                ));
            };
            let v = number.map_or_else(|| Value::Text(value.to_string()), Value::Number);
            spec::check(k, &v).map_err(|m| ScenarioError::at(&origin, None, key, m))?;
            What::Key(k, v)
        };
        Ok(Setting {
            key: key.to_string(),
            origin,
            what,
        })
    }

    /// This scenario with `settings` applied in order, then checked as a whole (the checks
    /// between keys, the core's checks); `memo` holds the `[model]` parameters of the
    /// combinations met before.
    ///
    /// # Errors
    ///
    /// An override that does not apply, or a check that fails. The error's origin is the
    /// `--param KEY=VALUE` of the setting at the error's key, else every setting's (cut to
    /// [`ORIGIN_CHARS`]). No settings: this scenario as it is (it was checked).
    pub fn with_settings(
        &self,
        settings: &[&Setting],
        memo: &mut Memo,
    ) -> Result<Self, ScenarioError> {
        if settings.is_empty() {
            return Ok(self.clone());
        }
        // NOTE: up to eight settings of up to a hundred characters each: cut, as every
        // quoted input is, so that a refusal stays one short line.
        let joined: Vec<&str> = settings.iter().map(|s| s.origin.as_str()).collect();
        let origin = excerpt_to(&joined.join(" "), ORIGIN_CHARS);
        // NOTE: an error at one of the settings' keys names that setting whole.
        let at_setting = |mut e: ScenarioError| {
            let own = settings.iter().find(|s| e.key.as_ref() == Some(&s.key));
            e.origin = own.map_or_else(|| origin.clone(), |s| s.origin.clone());
            e
        };
        let mut spec = self.spec.clone();
        let mut overrides = self.overrides.clone();
        for s in settings {
            match &s.what {
                What::Key(k, v) => spec.set(k, v),
                What::Model(o) => {
                    overrides.retain(|x| x.path != o.path);
                    overrides.push(o.clone());
                }
            }
        }
        let params = memo.params(&spec, &overrides);
        let mut s = Self::assemble(&self.name, &self.description, spec, overrides, params)
            .map_err(at_setting)?;
        s.origin.clone_from(&origin);
        s.written.clone_from(&self.written);
        s.written.extend(settings.iter().map(|s| s.key.clone()));
        match s.cross_check() {
            Some(e) => Err(at_setting(e)),
            None => Ok(s),
        }
    }
}

/// The parameters `[model]` overrides give, by what they depend on: the wagon set, the
/// saturation rule and the overrides themselves ([`Spec::model_base`]).
#[derive(Debug, Default)]
pub struct Memo {
    done: HashMap<(Load, bool, Vec<Override>), SimParams>,
    /// The tree of [`Spec::model_base`] per wagon set and saturation rule, built once.
    trees: HashMap<(Load, bool), Tree>,
    /// Whether to remember at all: a single scenario has nothing to share.
    keep: bool,
}

impl Memo {
    /// A memo that remembers every combination (for the cases of one sweep).
    pub fn new() -> Self {
        Self {
            done: HashMap::new(),
            trees: HashMap::new(),
            keep: true,
        }
    }

    /// A memo that remembers nothing (for one scenario).
    pub fn none() -> Self {
        Self::default()
    }

    /// The parameters of `spec` with `overrides` applied: [`Spec::sim_params`] overridden.
    ///
    /// # Errors
    ///
    /// The first override that does not apply (`model::apply`); a refusal is not
    /// remembered.
    pub fn params(
        &mut self,
        spec: &Spec,
        overrides: &[Override],
    ) -> Result<SimParams, OverrideError> {
        if overrides.is_empty() {
            return Ok(spec.sim_params());
        }
        if !self.keep {
            let mut p = model::apply(&spec.model_base(), overrides)?;
            spec.set_owned(&mut p);
            return Ok(p);
        }
        let base = (spec.load, spec.saturation == SaturationRule::Point);
        let key = (base.0, base.1, overrides.to_vec());
        let mut p = match self.done.get(&key) {
            Some(p) => *p,
            None => {
                let tree = match self.trees.entry(base) {
                    Entry::Occupied(t) => t.into_mut(),
                    Entry::Vacant(v) => v.insert(Tree::of(&spec.model_base())?),
                };
                let p = tree.apply(overrides)?;
                self.done.insert(key, p);
                p
            }
        };
        spec.set_owned(&mut p);
        Ok(p)
    }
}

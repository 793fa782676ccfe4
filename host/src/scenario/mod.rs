//! Scenarios: what to run, as a small TOML file or a built-in paper case.
//!
//! # Format
//!
//! ```toml
//! name = "my-case"                 # optional; defaults to the file stem
//! description = "R 300 m at 60 km/h"
//! speed_kmh = 60.0                  # the scenario keys: see `railslip scenarios --keys`
//! radius_m = 300.0
//! mu_s = 0.3
//! mu_k = 0.22
//! wheel_profile = "new"
//!
//! [model]                           # any model parameter by its dotted path
//! wagon.wedge.mu = 0.4
//! track.support.pad_vertical_stiffness_n_per_m = 2.0e8
//! ```
//!
//! Keys not given take the values of `paper-240m`. Unknown keys are errors naming the line
//! and the nearest valid key; values are range-checked ([`spec::KEYS`]) before anything
//! runs. A scenario written by [`Scenario::to_toml`] reads back to the same parameters, bit
//! for bit.

pub mod builtin;
pub mod checks;
pub mod error;
pub mod friction_table;
pub mod model;
pub mod resolution;
pub mod setting;
pub mod spec;

use std::path::Path;

use railslip_core::contact::table::ContactTable;
use railslip_core::sim::{ConfigError, SimParams, Simulation};
use railslip_core::track::TrackError;
use toml_edit::{Item, TableLike};

pub use self::error::ScenarioError;
use self::model::Override;
pub use self::setting::{Memo, Setting};
use self::spec::{KEYS, Spec, Value};
use crate::contact_table::{self, Profile, TableOptions};
use crate::plant::{self, Plant};
use crate::show::{excerpt, num};

/// A scenario, resolved and checked.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Its name (built-in name or file stem, unless the file sets `name`).
    pub name: String,
    /// One line on what it is.
    pub description: String,
    /// Where it came from: `builtin:NAME` or the file path.
    pub origin: String,
    /// The scenario keys.
    pub spec: Spec,
    /// The `[model]` overrides, in file order.
    pub overrides: Vec<Override>,
    /// The simulation parameters: `spec` with the overrides applied.
    pub params: SimParams,
    /// The 1-based line of each top-level key in the source (none for built-ins).
    lines: Vec<(String, usize)>,
    /// The keys the source wrote (top-level, and `model.<path>` per override), which an
    /// error about a derived value names ([`checks::blame`]).
    written: Vec<String>,
}

impl Scenario {
    /// A built-in scenario by name, or a scenario file by path.
    ///
    /// # Errors
    ///
    /// An unknown name (with the nearest built-in), an unreadable file, or any error of
    /// [`Scenario::parse`].
    pub fn resolve(name_or_file: &str) -> Result<Self, ScenarioError> {
        if let Some(b) = builtin::find(name_or_file) {
            let s = Self::from_spec(&b.name, &b.note, b.spec, Vec::new())?;
            return match s.cross_check() {
                Some(e) => Err(e),
                None => Ok(s),
            };
        }
        let path = Path::new(name_or_file);
        let looks_like_file = name_or_file.ends_with(".toml") || name_or_file.contains('/');
        if !looks_like_file || !path.exists() {
            let names: Vec<String> = builtin::all().into_iter().map(|b| b.name).collect();
            let hint = error::did_you_mean(name_or_file, names.iter().map(String::as_str));
            let what = if looks_like_file {
                format!("no such scenario file `{name_or_file}`")
            } else {
                format!(
                    "unknown scenario `{}`{hint}; `railslip scenarios` lists them",
                    excerpt(name_or_file)
                )
            };
            // NOTE: a name is input text of any length (`--param scenario=…`): quoted cut.
            let origin = if looks_like_file {
                name_or_file.to_string()
            } else {
                excerpt(name_or_file)
            };
            return Err(ScenarioError::whole(&origin, what));
        }
        let text = crate::limits::read_input_text(path).map_err(|e| {
            ScenarioError::whole(name_or_file, format!("cannot read the file: {e}"))
        })?;
        Self::parse(&text, name_or_file)
    }

    /// Parses scenario TOML; `origin` names it in errors (a path or `builtin:NAME`).
    ///
    /// # Errors
    ///
    /// Malformed TOML, an unknown key (with the nearest valid one), a value of the wrong
    /// type or out of range, or μk > μs; each with the line and key.
    pub fn parse(text: &str, origin: &str) -> Result<Self, ScenarioError> {
        let parsed =
            crate::panic_guard::catch(|| toml_edit::Document::parse(text)).ok_or_else(|| {
                ScenarioError::whole(
                    origin,
                    "not TOML that the parser can read (toml_edit gave up on it); check the \
                     file's syntax"
                        .to_string(),
                )
            })?;
        let doc = parsed.map_err(|e| {
            let at = e.span().map_or(0, |s| s.start);
            let line = error::line_of(text, at);
            let column = at - text[..at.min(text.len())].rfind('\n').map_or(0, |n| n + 1) + 1;
            let what = e.message().trim().replace('\n', "; ");
            ScenarioError {
                origin: origin.to_string(),
                line: Some(line),
                key: None,
                message: format!("malformed TOML at line {line}, column {column}: {what}"),
            }
        })?;
        let root = doc.as_table();
        let mut spec = Spec::paper_240m();
        let mut name = Path::new(origin)
            .file_stem()
            .map_or_else(|| origin.to_string(), |s| s.to_string_lossy().into_owned());
        let mut description = String::new();
        let mut overrides = Vec::new();
        let mut lines = Vec::new();
        let mut written = Vec::new();
        for (k, item) in root.iter() {
            let line = root
                .key(k)
                .and_then(toml_edit::Key::span)
                .map(|s| error::line_of(text, s.start));
            if let Some(l) = line {
                lines.push((k.to_string(), l));
            }
            if !matches!(k, "name" | "description" | "model") {
                written.push(k.to_string());
            }
            match k {
                "name" | "description" => {
                    let s = item
                        .as_str()
                        .ok_or_else(|| ScenarioError::at(origin, line, k, "expected a string"))?;
                    if k == "name" {
                        name = s.to_string();
                    } else {
                        description = s.to_string();
                    }
                }
                "model" => {
                    let t = item.as_table_like().ok_or_else(|| {
                        ScenarioError::at(origin, line, k, "expected a table of overrides")
                    })?;
                    collect_overrides(t, "", text, origin, &mut overrides)?;
                }
                _ => {
                    let Some(key) = spec::key(k) else {
                        let all =
                            KEYS.iter()
                                .map(|k| k.name)
                                .chain(["name", "description", "model"]);
                        let hint = error::did_you_mean(k, all);
                        return Err(ScenarioError::at(
                            origin,
                            line,
                            k,
                            format!("unknown key{hint}; `railslip scenarios --keys` lists them"),
                        ));
                    };
                    let value = value_of(item)
                        .ok_or_else(|| ScenarioError::at(origin, line, k, "expected a value"))?;
                    spec::check(key, &value).map_err(|m| ScenarioError::at(origin, line, k, m))?;
                    spec.set(key, &value);
                }
            }
        }
        let mut s = Self::from_spec(&name, &description, spec, overrides).map_err(|mut e| {
            e.origin = origin.to_string();
            e
        })?;
        s.origin = origin.to_string();
        s.lines = lines;
        s.written = written;
        s.written
            .extend(s.overrides.iter().map(|o| format!("model.{}", o.path)));
        if let Some(e) = s.cross_check() {
            return Err(e);
        }
        Ok(s)
    }

    fn from_spec(
        name: &str,
        description: &str,
        spec: Spec,
        overrides: Vec<Override>,
    ) -> Result<Self, ScenarioError> {
        let params = Memo::none().params(&spec, &overrides);
        Self::assemble(name, description, spec, overrides, params)
    }

    /// A scenario of `spec`, `overrides` and the parameters they gave (or the override
    /// that did not apply), before the checks.
    fn assemble(
        name: &str,
        description: &str,
        spec: Spec,
        overrides: Vec<Override>,
        params: Result<SimParams, model::OverrideError>,
    ) -> Result<Self, ScenarioError> {
        let origin = format!("builtin:{name}");
        let params = params.map_err(|e| {
            let line = overrides
                .iter()
                .find(|o| o.path == e.path)
                .and_then(|o| o.line);
            ScenarioError::at(&origin, line, &format!("model.{}", e.path), e.message)
        })?;
        let s = Self {
            name: name.to_string(),
            description: description.to_string(),
            origin,
            spec,
            overrides,
            params,
            lines: Vec::new(),
            written: Vec::new(),
        };
        Ok(s)
    }

    /// This scenario with `key` set to `value` (text, as on a command line): a scenario key
    /// (`speed_kmh`) or a `[model]` path (`model.wagon.wedge.mu`). Numbers are read as
    /// numbers, anything else as a string. [`Scenario::setting`] and
    /// [`Scenario::with_settings`] do the same for many keys and many scenarios.
    ///
    /// # Errors
    ///
    /// An unknown key (with the nearest), a wrong type or an out-of-range value; the
    /// error's origin is `--param KEY=VALUE`.
    pub fn with(&self, key: &str, value: &str) -> Result<Self, ScenarioError> {
        let setting = Self::setting(key, value)?;
        self.with_settings(&[&setting], &mut Memo::none())
    }

    /// Checks between keys and the core's own parameter checks.
    fn cross_check(&self) -> Option<ScenarioError> {
        if self.spec.mu_k > self.spec.mu_s {
            return Some(checks::blame(
                self,
                "mu_k",
                format!(
                    "mu_k {} is above mu_s {}: kinetic friction cannot exceed static",
                    num(self.spec.mu_k),
                    num(self.spec.mu_s)
                ),
            ));
        }
        let g = &self.params.wagon.geometry;
        let wagon_m = 2.0 * (g.bogie_half_distance_m + g.half_wheelbase_m);
        let front_m = self.params.start_m + 0.5 * wagon_m;
        if front_m > self.spec.lead_in_m {
            return Some(checks::blame(
                self,
                "lead_in_m",
                format!(
                    "{} m is too short: the run starts from the static equilibrium on tangent, \
                     so the lead-in must hold the wagon's wheelsets from its start ({} m)",
                    num(self.spec.lead_in_m),
                    num(front_m)
                ),
            ));
        }
        if let Err(e) = self.params.validate() {
            let key = checks::key_for(self, e.name);
            return Some(checks::blame(self, &key, e.to_string()));
        }
        checks::before_build(self)
    }

    /// Whether the source wrote `key` (a top-level key or `model.<path>`).
    pub fn wrote(&self, key: &str) -> bool {
        self.written.iter().any(|k| k == key)
    }

    /// An error at scenario key `key` (its line if the source had it).
    pub fn error_at(&self, key: &str, message: impl Into<String>) -> ScenarioError {
        let line = self
            .lines
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, l)| *l)
            .or_else(|| {
                let path = key.strip_prefix("model.")?;
                self.overrides.iter().find(|o| o.path == path)?.line
            });
        ScenarioError::at(&self.origin, line, key, message)
    }

    /// The scenario as TOML that [`Scenario::parse`] reads back to the same parameters.
    pub fn to_toml(&self) -> String {
        let mut out = String::new();
        out.push_str(&format!("# railslip scenario ({})\n", self.origin));
        out.push_str(&format!("name = {}\n", spec::toml_string(&self.name)));
        out.push_str(&format!(
            "description = {}\n\n",
            spec::toml_string(&self.description)
        ));
        for k in &KEYS {
            let value = self.spec.toml_value(k);
            if value.is_empty() {
                continue;
            }
            out.push_str(&format!("{} = {}  # {}\n", k.name, value, k.doc));
        }
        out.push_str(
            "\n# Any model parameter by its dotted path; `railslip scenarios --keys` lists them.\n[model]\n",
        );
        for o in &self.overrides {
            out.push_str(&format!("{} = {}\n", o.path, json_to_toml(&o.value)));
        }
        out
    }

    /// Builds the contact table from the profiles and the simulation from the parameters.
    ///
    /// # Errors
    ///
    /// A profile that cannot be read or gives no table, or a [`ConfigError`] from core
    /// (a step above the stability limit names `step_s`).
    pub fn build(&self) -> Result<Box<dyn Plant>, ScenarioError> {
        self.build_on(&self.contact_table()?)
    }

    /// The contact table of the scenario's wheel and rail profiles: the part of
    /// [`Scenario::build`] that depends only on the profiles (about 1.5 s to build for the
    /// shipped ones, read from the cache when built before: `contact_table::cache`).
    ///
    /// # Errors
    ///
    /// A profile that cannot be read or gives no table.
    pub fn contact_table(&self) -> Result<ContactTable, ScenarioError> {
        let wheel = Profile::wheel(&self.spec.wheel_profile)
            .map_err(|e| self.error_at("wheel_profile", e.to_string()))?;
        let [(left_key, left_spec), (right_key, right_spec)] = self.spec.rail_profiles();
        let left = Profile::rail(left_spec).map_err(|e| self.error_at(left_key, e.to_string()))?;
        let right = if right_spec == left_spec {
            left.clone()
        } else {
            Profile::rail(right_spec).map_err(|e| self.error_at(right_key, e.to_string()))?
        };
        let options = TableOptions::default();
        let key = contact_table::cache::key(&wheel, &[&left, &right], &options);
        contact_table::cache::cached(&key, || {
            contact_table::build_per_rail(&wheel, &left, &right, &options)
                .map_err(|e| self.error_at("wheel_profile", e.to_string()))?
                .to_core()
                .map_err(|e| self.error_at("wheel_profile", format!("{e:?}")))
        })
    }

    /// The simulation itself at a size known at compile time (`M` modes per field, the
    /// window of [`plant::WINDOW_BAYS`]), for analyses that need more than the [`Plant`]
    /// trait (the linearisation of `railslip modes`). `M` must be the scenario's `modes`,
    /// and the scenario's window the default one.
    ///
    /// # Errors
    ///
    /// As [`Scenario::build`]; `modes` when `M` is not the scenario's mode count,
    /// `window_bays` for another window.
    pub fn simulation<const M: usize>(
        &self,
    ) -> Result<Simulation<M, { plant::WINDOW_BAYS - 1 }>, ScenarioError> {
        if self.spec.modes != M {
            return Err(self.error_at("modes", format!("not {M}")));
        }
        if self.spec.window_bays != plant::WINDOW_BAYS {
            return Err(self.error_at("window_bays", format!("only {} here", plant::WINDOW_BAYS)));
        }
        let table = self.contact_table()?;
        Simulation::new(self.params, &table).map_err(|e| self.config_error(&e))
    }

    /// Builds the simulation from the parameters on a contact table of the scenario's
    /// profiles ([`Scenario::contact_table`]), so that scenarios differing only in other
    /// keys can share one table.
    ///
    /// # Errors
    ///
    /// A [`ConfigError`] from core, named by the key it concerns.
    pub fn build_on(&self, table: &ContactTable) -> Result<Box<dyn Plant>, ScenarioError> {
        let built = plant::build(self.spec.modes, self.spec.window_bays, self.params, table)
            .ok_or_else(|| self.error_at("modes", "not a built size"))?;
        built.map_err(|e| self.config_error(&e))
    }

    fn config_error(&self, e: &ConfigError) -> ScenarioError {
        match e {
            ConfigError::StepTooLarge { .. } => self.error_at("step_s", e.to_string()),
            ConfigError::SpeedTooLow { .. } => self.error_at("speed_kmh", e.to_string()),
            ConfigError::Track(TrackError::StepTooLarge { .. }) => {
                self.error_at("step_s", e.to_string())
            }
            ConfigError::Param(p) | ConfigError::Track(TrackError::Param(p)) => {
                checks::blame(self, &checks::key_for(self, p.name), e.to_string())
            }
            ConfigError::Track(TrackError::JumpBays { .. }) => {
                checks::blame(self, "model.track.window.jump_bays", e.to_string())
            }
            ConfigError::Track(TrackError::LeadMargin { .. }) => {
                checks::blame(self, "model.track.window.lead_margin_m", e.to_string())
            }
            ConfigError::WindowTooShort {
                window_m,
                required_m,
            } => checks::blame(
                self,
                spec::TRACK_WINDOW,
                format!(
                    "the track window of {} m is shorter than the {} m the wagon's contacts \
                     and margins need",
                    num(*window_m),
                    num(*required_m)
                ),
            ),
            _ => ScenarioError::whole(&self.origin, e.to_string()),
        }
    }
}

fn value_of(item: &Item) -> Option<Value> {
    let v = item.as_value()?;
    if let Some(x) = v.as_float() {
        return Some(Value::Number(x));
    }
    if let Some(i) = v.as_integer() {
        return Some(Value::Number(i as f64));
    }
    v.as_str().map(|s| Value::Text(s.to_string()))
}

fn collect_overrides(
    table: &dyn TableLike,
    prefix: &str,
    text: &str,
    origin: &str,
    out: &mut Vec<Override>,
) -> Result<(), ScenarioError> {
    for (k, item) in table.iter() {
        let path = if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        };
        let line = table
            .key(k)
            .and_then(toml_edit::Key::span)
            .map(|s| error::line_of(text, s.start));
        if let Some(t) = item.as_table_like() {
            collect_overrides(t, &path, text, origin, out)?;
            continue;
        }
        let v = item.as_value().ok_or_else(|| {
            ScenarioError::at(origin, line, &format!("model.{path}"), "expected a value")
        })?;
        let value = if let Some(x) = v.as_float() {
            serde_json::Number::from_f64(x).map(serde_json::Value::Number)
        } else if let Some(i) = v.as_integer() {
            Some(serde_json::Value::from(i))
        } else if let Some(b) = v.as_bool() {
            Some(serde_json::Value::Bool(b))
        } else {
            v.as_str().map(|s| serde_json::Value::String(s.to_string()))
        };
        let value = value.ok_or_else(|| {
            ScenarioError::at(
                origin,
                line,
                &format!("model.{path}"),
                "expected a finite number, a string or a boolean",
            )
        })?;
        out.push(Override { path, value, line });
    }
    Ok(())
}

fn json_to_toml(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::Number(n) if n.is_f64() => spec::format_float(n.as_f64().unwrap_or(0.0)),
        serde_json::Value::String(s) => spec::toml_string(s),
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests;

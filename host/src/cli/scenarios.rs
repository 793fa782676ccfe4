//! `railslip scenarios`: the built-in scenarios, one as TOML, or every key a scenario can set.

use clap::Args;
use serde::Serialize;

use super::output::{Report, emit};
use crate::HostError;
use crate::scenario::{Scenario, builtin, model, spec};

/// Arguments of `railslip scenarios`.
#[derive(Debug, Clone, Args)]
pub struct ScenariosArgs {
    /// Print this scenario (built-in name or file) as TOML, to copy and edit.
    #[arg(long, value_name = "NAME")]
    pub show: Option<String>,
    /// List every key: the scenario keys and every `[model]` path with its default.
    #[arg(long, conflicts_with = "show")]
    pub keys: bool,
}

/// The list of built-ins.
#[derive(Debug, Serialize)]
pub struct ScenarioList {
    /// Name and paper case of each.
    pub scenarios: Vec<ScenarioEntry>,
}

/// One built-in.
#[derive(Debug, Serialize)]
pub struct ScenarioEntry {
    /// Its name.
    pub name: String,
    /// The paper case.
    pub note: String,
}

impl Report for ScenarioList {
    fn human(&self) -> String {
        let w = self
            .scenarios
            .iter()
            .map(|s| s.name.len())
            .max()
            .unwrap_or(0);
        let mut out =
            String::from("built-in scenarios (railslip run NAME; --show NAME for TOML):\n");
        for s in &self.scenarios {
            out.push_str(&format!("  {:w$}  {}\n", s.name, s.note));
        }
        out
    }
}

/// Every settable key.
#[derive(Debug, Serialize)]
pub struct KeyList {
    /// Scenario keys, from the key table (`spec::KEYS`).
    pub keys: Vec<KeyEntry>,
    /// `[model]` paths and their defaults (from paper-240m).
    pub model: Vec<(String, serde_json::Value)>,
}

/// One scenario key.
#[derive(Debug, Serialize)]
pub struct KeyEntry {
    /// The key.
    pub name: &'static str,
    /// The unit of its value, empty for none.
    pub unit: &'static str,
    /// What it is, with its range.
    pub doc: &'static str,
    /// The `[model]` paths it sets (which `[model]` refuses).
    pub sets: &'static [&'static str],
}

impl Report for KeyList {
    fn human(&self) -> String {
        let mut out = String::from("scenario keys:\n");
        for k in &self.keys {
            out.push_str(&format!("  {:17} {}", k.name, k.doc));
            if !k.sets.is_empty() {
                out.push_str(&format!(" [sets {}]", k.sets.join(", ")));
            }
            out.push('\n');
        }
        out.push_str("\n[model] paths (default of paper-240m):\n");
        for (k, v) in &self.model {
            out.push_str(&format!("  {k} = {v}\n"));
        }
        out
    }
}

/// Runs `railslip scenarios`.
///
/// # Errors
///
/// An unknown scenario for `--show`.
pub fn run(args: &ScenariosArgs, json: bool) -> Result<(), HostError> {
    if let Some(name) = &args.show {
        let s = Scenario::resolve(name)?;
        let text = s.to_toml();
        if json {
            return emit(&ShownScenario { toml: text }, true);
        }
        print!("{text}");
        return Ok(());
    }
    if args.keys {
        let params = Scenario::resolve("paper-240m")?.params;
        let list = KeyList {
            keys: spec::KEYS
                .iter()
                .map(|k| KeyEntry {
                    name: k.name,
                    unit: k.unit,
                    doc: k.doc,
                    sets: k.sets,
                })
                .collect(),
            model: model::leaves(&params),
        };
        return emit(&list, json);
    }
    let list = ScenarioList {
        scenarios: builtin::all()
            .into_iter()
            .map(|b| ScenarioEntry {
                name: b.name,
                note: b.note,
            })
            .collect(),
    };
    emit(&list, json)
}

/// `--show` with `--json`.
#[derive(Debug, Serialize)]
struct ShownScenario {
    toml: String,
}

impl Report for ShownScenario {
    fn human(&self) -> String {
        self.toml.clone()
    }
}

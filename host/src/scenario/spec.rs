//! The scenario's own keys: the quantities a study varies, in the units engineers quote
//! (`speed_kmh`, `cant_mm`), each with its valid range. Everything else in the model is
//! reached through `[model]` overrides (`model.rs`).

use railslip_core::alignment::{CurveDirection, CurveParams};
use railslip_core::contact::equivalent::SaturationRule;
use railslip_core::contact::stick_slip::FrictionLaw;
use railslip_core::sim::{STEP_RANGE_S, SimParams};
use railslip_core::wagon::WagonParams;

use crate::plant::{MODE_COUNTS, WINDOW_BAY_COUNTS, WINDOW_BAYS};
use crate::show::Short;

/// Which wagon parameter set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Load {
    /// The loaded coal wagon (26.5 t axle load).
    Loaded,
    /// The empty wagon.
    Tare,
}

/// The values of the scenario's own keys.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    /// Running speed, km/h.
    pub speed_kmh: f64,
    /// Arc radius, m.
    pub radius_m: f64,
    /// Cant on the arc, mm (over the 1135 mm cant base of 1065 mm gauge).
    pub cant_mm: f64,
    /// Tangent before the entry transition, m.
    pub lead_in_m: f64,
    /// Each transition's length, m.
    pub transition_m: f64,
    /// Arc length, m.
    pub arc_m: f64,
    /// Tangent after the exit transition, m.
    pub lead_out_m: f64,
    /// Which way the curve turns.
    pub direction: CurveDirection,
    /// Static friction coefficient μs.
    pub mu_s: f64,
    /// Kinetic friction coefficient μk.
    pub mu_k: f64,
    /// What a two-point wheel's friction limit applies to.
    pub saturation: SaturationRule,
    /// Wheel profile: a built-in name (`new`, `cone`, `worn`, `measured-worn`) or a
    /// profile file.
    pub wheel_profile: String,
    /// Rail profile of both rails: a built-in name (`default`, `measured-high`,
    /// `measured-low`) or a profile file.
    pub rail_profile: String,
    /// Profile of the high (outer) rail instead of `rail_profile`; `None`: `rail_profile`.
    /// Which track side is high follows `direction` (a left-hand curve's high rail is the
    /// right rail).
    pub rail_profile_high: Option<String>,
    /// Profile of the low (inner) rail instead of `rail_profile`; `None`: `rail_profile`.
    pub rail_profile_low: Option<String>,
    /// Time step h, s.
    pub step_s: f64,
    /// Fourier modes per rail field.
    pub modes: usize,
    /// Sleeper bays in the track window (one of [`WINDOW_BAY_COUNTS`]).
    pub window_bays: usize,
    /// Wagon parameter set.
    pub load: Load,
}

/// Modes per rail field of every built-in scenario: with [`SCENARIO_STEP_S`], the smallest
/// resolution `railslip converge` marks converged on paper-240m and paper-420m (README,
/// "Resolution and convergence"). The rail's lateral head displacement and torsion under a
/// point load converge only as 1/modes (the shear and St Venant terms), which the
/// flange-loaded leading bogie feels: at 128 modes its angle of attack and wheelset 2's
/// peak creep force factor still move by 2.5 % when the modes double.
pub const SCENARIO_MODES: usize = 256;

/// Time step of every built-in scenario, s: within the Hertz contact's explicit limit at
/// [`SCENARIO_MODES`] (4.57e-5 s), at a whole number of steps per 2 kHz analysis sample.
pub const SCENARIO_STEP_S: f64 = 2.5e-5;

impl Spec {
    /// The paper's 240 m case (§3).
    pub fn paper_240m() -> Self {
        let c = CurveParams::paper_240m();
        Self {
            speed_kmh: 50.0,
            radius_m: c.radius_m,
            cant_mm: 65.0,
            lead_in_m: c.lead_in_m,
            transition_m: c.transition_m,
            arc_m: c.arc_m,
            lead_out_m: c.lead_out_m,
            direction: c.direction,
            mu_s: 0.3,
            mu_k: 0.22,
            saturation: SaturationRule::Wheel,
            wheel_profile: "new".into(),
            rail_profile: "default".into(),
            rail_profile_high: None,
            rail_profile_low: None,
            step_s: SCENARIO_STEP_S,
            modes: SCENARIO_MODES,
            window_bays: WINDOW_BAYS,
            load: Load::Loaded,
        }
    }

    /// The rail profiles (left, right) with the keys that name them, for the curve's
    /// direction: the high rail is the right rail of a left-hand curve and the left rail of
    /// a right-hand one.
    pub fn rail_profiles(&self) -> [(&'static str, &str); 2] {
        let high = match &self.rail_profile_high {
            Some(p) => ("rail_profile_high", p.as_str()),
            None => ("rail_profile", self.rail_profile.as_str()),
        };
        let low = match &self.rail_profile_low {
            Some(p) => ("rail_profile_low", p.as_str()),
            None => ("rail_profile", self.rail_profile.as_str()),
        };
        match self.direction {
            CurveDirection::Left => [low, high],
            CurveDirection::Right => [high, low],
        }
    }

    /// The simulation parameters these keys give, before `[model]` overrides.
    pub fn sim_params(&self) -> SimParams {
        let mut p = self.model_base();
        self.set_owned(&mut p);
        p
    }

    /// The parameters that `[model]` overrides apply to: the wagon set of `load`, its start
    /// and the saturation rule, with everything the keys own ([`Spec::set_owned`]) still
    /// at paper-240m.
    ///
    /// NOTE: `[model]` cannot reach what the keys own (the refusal list of `model.rs`), so
    /// overriding this and then setting the owned leaves gives the same parameters as
    /// overriding [`Spec::sim_params`]. A sweep relies on it: the overridden part depends
    /// only on `load`, `saturation` and the overrides, and is built once per combination of
    /// them rather than once per case.
    pub fn model_base(&self) -> SimParams {
        let mut p = SimParams::paper_240m();
        p.wagon = match self.load {
            Load::Loaded => WagonParams::loaded(),
            Load::Tare => WagonParams::tare(),
        };
        let g = &p.wagon.geometry;
        p.start_m = g.bogie_half_distance_m + g.half_wheelbase_m + 5.0;
        p.saturation = self.saturation;
        p
    }

    /// Sets the parameters the keys own (the curve, friction, speed and step), which
    /// `[model]` overrides cannot reach.
    pub fn set_owned(&self, p: &mut SimParams) {
        p.curve = CurveParams {
            lead_in_m: self.lead_in_m,
            transition_m: self.transition_m,
            arc_m: self.arc_m,
            radius_m: self.radius_m,
            cant_m: self.cant_mm * 1e-3,
            lead_out_m: self.lead_out_m,
            direction: self.direction,
            ..p.curve
        };
        p.friction = FrictionLaw::StickSlip {
            mu_static: self.mu_s,
            mu_kinetic: self.mu_k,
        };
        p.speed_mps = self.speed_kmh / 3.6;
        p.step_s = self.step_s;
    }
}

/// A key's value type and range.
#[derive(Debug, Clone, Copy)]
pub enum Kind {
    /// A number in (min, max] or [min, max] (`min_open` says which).
    Number {
        /// Lower bound.
        min: f64,
        /// Whether the lower bound is excluded.
        min_open: bool,
        /// Upper bound (inclusive).
        max: f64,
    },
    /// One of [`MODE_COUNTS`].
    Modes,
    /// One of [`WINDOW_BAY_COUNTS`].
    WindowBays,
    /// A string from a fixed set, or any string when empty.
    Text(&'static [&'static str]),
}

/// One scenario key: name, type, unit, meaning, the model parameters it sets and the keys
/// that set its bound.
///
/// This table is the one list of the scenario keys: parsing looks keys up in it,
/// `railslip scenarios --keys` lists it, `[model]` refuses the paths it sets (`model.rs`),
/// an error the core reports about one of those parameters names the key
/// (`checks::key_for`), and an error about a value out of a bound other keys set names the
/// key that was written (`checks::blame`).
#[derive(Debug, Clone, Copy)]
pub struct Key {
    /// The key as written in TOML.
    pub name: &'static str,
    /// Its type and range.
    pub kind: Kind,
    /// The unit of its value as written (`km/h`, `mm`), empty for none.
    pub unit: &'static str,
    /// One line of documentation, with the unit.
    pub doc: &'static str,
    /// The `[model]` paths (serde paths of [`SimParams`]) whose value the key sets, a
    /// table for all its leaves: `[model]` refuses them, so each quantity has one name.
    pub sets: &'static [&'static str],
    /// The names the core gives those parameters in its errors (`ParamError::name`).
    pub core: &'static [&'static str],
    /// The keys (scenario keys, or `[model]` paths as `model.<path>`) whose values set this
    /// key's bound, in the order an error names them: the transition's limit π·R comes
    /// from `radius_m`, μk's from `mu_s`. Empty when the bound is the key's own range.
    pub bound_by: &'static [&'static str],
    /// Sets the key's field of a [`Spec`] to a value ([`check`]ed before).
    pub set: fn(&mut Spec, &Value),
    /// The key's value in a [`Spec`] as TOML source text; empty when unset.
    pub show: fn(&Spec) -> String,
}

/// The field of a key: how a [`Spec`] is set from its value, and shown as TOML.
type Field = (fn(&mut Spec, &Value), fn(&Spec) -> String);

const fn num(
    name: &'static str,
    (min, min_open, max): (f64, bool, f64),
    unit: &'static str,
    doc: &'static str,
    (set, show): Field,
) -> Key {
    Key {
        name,
        kind: Kind::Number { min, min_open, max },
        unit,
        doc,
        sets: &[],
        core: &[],
        bound_by: &[],
        set,
        show,
    }
}

const fn text(name: &'static str, kind: Kind, doc: &'static str, (set, show): Field) -> Key {
    Key {
        name,
        kind,
        unit: "",
        doc,
        sets: &[],
        core: &[],
        bound_by: &[],
        set,
        show,
    }
}

impl Key {
    /// This key, setting the `[model]` paths `sets`, which the core calls `core`.
    const fn setting(self, sets: &'static [&'static str], core: &'static [&'static str]) -> Self {
        Self { sets, core, ..self }
    }

    /// This key, with its bound set by the keys `bound_by`.
    const fn bounded_by(self, bound_by: &'static [&'static str]) -> Self {
        Self { bound_by, ..self }
    }
}

/// The room in the track window the wagon needs: not a key, but a bound that the keys of
/// [`TRACK_WINDOW_BOUND_BY`] set, which an error names when the wagon does not fit
/// (`checks::blame`).
pub const TRACK_WINDOW: &str = "track window";

/// What sets the room in the [`TRACK_WINDOW`]: the window's jump, spacing and margin, and the
/// wagon's reach.
pub const TRACK_WINDOW_BOUND_BY: &[&str] = &[
    "model.track.window.jump_bays",
    "model.track.sleeper_spacing_m",
    "model.track.window.lead_margin_m",
    "load",
    "model.wagon.geometry.bogie_half_distance_m",
    "model.wagon.geometry.half_wheelbase_m",
];

/// A number's value ([`check`]ed to be one).
fn number(v: &Value) -> f64 {
    match v {
        Value::Number(x) => *x,
        Value::Text(_) => f64::NAN,
    }
}

/// A string's value ([`check`]ed to be one).
fn string(v: &Value) -> String {
    match v {
        Value::Text(s) => s.clone(),
        Value::Number(x) => x.to_string(),
    }
}

/// Every scenario key, in the order `to_toml` writes them.
pub const KEYS: [Key; 19] = [
    num(
        "speed_kmh",
        (3.6e-5, false, 180.0),
        "km/h",
        "running speed, km/h, in [3.6e-5, 180] (and above the lowest speed the step holds)",
        (
            |s, v| s.speed_kmh = number(v),
            |s| format_float(s.speed_kmh),
        ),
    )
    .setting(&["speed_mps"], &["sim.speed_mps"]),
    num(
        "radius_m",
        (0.0, true, 1e5),
        "m",
        "arc radius, m, > 0",
        (|s, v| s.radius_m = number(v), |s| format_float(s.radius_m)),
    )
    .setting(&["curve.radius_m"], &["alignment.radius_m"]),
    num(
        "cant_mm",
        (0.0, false, 200.0),
        "mm",
        "cant on the arc, mm, in [0, 200]",
        (|s, v| s.cant_mm = number(v), |s| format_float(s.cant_mm)),
    )
    .setting(&["curve.cant_m"], &["alignment.cant_m"])
    .bounded_by(&["model.curve.cant_base_m"]),
    num(
        "lead_in_m",
        (0.0, false, 1e4),
        "m",
        "tangent before the curve, m, >= 0",
        (
            |s, v| s.lead_in_m = number(v),
            |s| format_float(s.lead_in_m),
        ),
    )
    .setting(&["curve.lead_in_m"], &["alignment.lead_in_m"])
    .bounded_by(&[
        "model.start_m",
        "load",
        "model.wagon.geometry.bogie_half_distance_m",
        "model.wagon.geometry.half_wheelbase_m",
    ]),
    num(
        "transition_m",
        (0.0, false, 1e4),
        "m",
        "each clothoid transition, m, >= 0",
        (
            |s, v| s.transition_m = number(v),
            |s| format_float(s.transition_m),
        ),
    )
    .setting(&["curve.transition_m"], &["alignment.transition_m"])
    .bounded_by(&["radius_m"]),
    num(
        "arc_m",
        (0.0, false, 1e4),
        "m",
        "circular arc length, m, >= 0",
        (|s, v| s.arc_m = number(v), |s| format_float(s.arc_m)),
    )
    .setting(&["curve.arc_m"], &["alignment.arc_m"]),
    num(
        "lead_out_m",
        (0.0, false, 1e4),
        "m",
        "tangent after the curve, m, >= 0",
        (
            |s, v| s.lead_out_m = number(v),
            |s| format_float(s.lead_out_m),
        ),
    )
    .setting(&["curve.lead_out_m"], &["alignment.lead_out_m"]),
    text(
        "direction",
        Kind::Text(&["left", "right"]),
        "which way the curve turns (left: the right rail is high)",
        (
            |s, v| {
                s.direction = if string(v) == "right" {
                    CurveDirection::Right
                } else {
                    CurveDirection::Left
                }
            },
            |s| {
                toml_string(match s.direction {
                    CurveDirection::Left => "left",
                    CurveDirection::Right => "right",
                })
            },
        ),
    )
    .setting(&["curve.direction"], &[]),
    // NOTE: mu_s and mu_k together make the friction law, so `[model]` refuses all of it.
    num(
        "mu_s",
        (0.0, true, 2.0),
        "",
        "static friction coefficient, in (0, 2]",
        (|s, v| s.mu_s = number(v), |s| format_float(s.mu_s)),
    )
    .setting(&["friction"], &["friction.mu_static"]),
    num(
        "mu_k",
        (0.0, true, 2.0),
        "",
        "kinetic friction coefficient, in (0, mu_s]",
        (|s, v| s.mu_k = number(v), |s| format_float(s.mu_k)),
    )
    .setting(&["friction"], &["friction.mu_kinetic"])
    .bounded_by(&["mu_s"]),
    text(
        "saturation",
        Kind::Text(&["wheel", "point"]),
        "what a two-point wheel saturates: wheel (its resultant against mu_s times its \
         total normal force, the paper's) or point (each contact point on its own)",
        (
            |s, v| {
                s.saturation = if string(v) == "point" {
                    SaturationRule::Point
                } else {
                    SaturationRule::Wheel
                }
            },
            |s| {
                toml_string(match s.saturation {
                    SaturationRule::Point => "point",
                    SaturationRule::Wheel => "wheel",
                })
            },
        ),
    ),
    text(
        "wheel_profile",
        Kind::Text(&[]),
        "wheel profile: new (worn shape), cone (1:20), worn, measured-worn or a profile file",
        (
            |s, v| s.wheel_profile = string(v),
            |s| toml_string(&s.wheel_profile),
        ),
    ),
    text(
        "rail_profile",
        Kind::Text(&[]),
        "profile of both rails: default, measured-high, measured-low or a profile file",
        (
            |s, v| s.rail_profile = string(v),
            |s| toml_string(&s.rail_profile),
        ),
    ),
    // NOTE: shown empty when unset, and to_toml leaves such keys out, so a scenario that
    // does not name them prints as before.
    text(
        "rail_profile_high",
        Kind::Text(&[]),
        "profile of the high (outer) rail instead of rail_profile (default: rail_profile)",
        (
            |s, v| s.rail_profile_high = Some(string(v)),
            |s| {
                s.rail_profile_high
                    .as_deref()
                    .map(toml_string)
                    .unwrap_or_default()
            },
        ),
    ),
    text(
        "rail_profile_low",
        Kind::Text(&[]),
        "profile of the low (inner) rail instead of rail_profile (default: rail_profile)",
        (
            |s, v| s.rail_profile_low = Some(string(v)),
            |s| {
                s.rail_profile_low
                    .as_deref()
                    .map(toml_string)
                    .unwrap_or_default()
            },
        ),
    ),
    // NOTE: the track is stepped by the simulation's step (`Simulation::new`).
    num(
        "step_s",
        (STEP_RANGE_S.min, false, STEP_RANGE_S.max),
        "s",
        "time step h, s, in [1e-6, 5e-4] (and within the explicit stability limit)",
        (|s, v| s.step_s = number(v), |s| format_float(s.step_s)),
    )
    .setting(&["step_s"], &["sim.step_s"]),
    text(
        "modes",
        Kind::Modes,
        "Fourier modes per rail field: 32, 64, 128, 256 or 512 (more modes need a smaller step_s)",
        (|s, v| s.modes = number(v) as usize, |s| s.modes.to_string()),
    ),
    text(
        "window_bays",
        Kind::WindowBays,
        "sleeper bays in the track window: 30 or 60 (60 needs modes >= 64)",
        (
            |s, v| s.window_bays = number(v) as usize,
            |s| s.window_bays.to_string(),
        ),
    ),
    text(
        "load",
        Kind::Text(&["loaded", "tare"]),
        "wagon parameter set: loaded or tare",
        (
            |s, v| {
                s.load = if string(v) == "tare" {
                    Load::Tare
                } else {
                    Load::Loaded
                }
            },
            |s| {
                toml_string(match s.load {
                    Load::Loaded => "loaded",
                    Load::Tare => "tare",
                })
            },
        ),
    ),
];

/// Whether `table` is `path` or a table above it, in dotted paths.
pub fn covers(table: &str, path: &str) -> bool {
    path.strip_prefix(table)
        .is_some_and(|rest| rest.is_empty() || rest.starts_with('.'))
}

/// The keys that set `path` or a table above it, in table order.
pub fn setting(path: &str) -> impl Iterator<Item = &'static Key> + '_ {
    KEYS.iter()
        .filter(move |k| k.sets.iter().any(|t| covers(t, path)))
}

/// The key whose value the core calls `name` in its errors.
pub fn by_core_name(name: &str) -> Option<&'static Key> {
    KEYS.iter().find(|k| k.core.contains(&name))
}

/// The key named `name`.
pub fn key(name: &str) -> Option<&'static Key> {
    KEYS.iter().find(|k| k.name == name)
}

/// The keys that set the bound of `name`: a key's [`Key::bound_by`], the
/// [`TRACK_WINDOW_BOUND_BY`] of the [`TRACK_WINDOW`], none for anything else.
pub fn bound_by(name: &str) -> &'static [&'static str] {
    if name == TRACK_WINDOW {
        return TRACK_WINDOW_BOUND_BY;
    }
    key(name).map_or(&[], |k| k.bound_by)
}

/// A parsed key value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number (TOML integer or float).
    Number(f64),
    /// A string.
    Text(String),
}

/// Checks `value` against `key`'s type and range; the message says what is valid.
pub fn check(key: &Key, value: &Value) -> Result<(), String> {
    match (key.kind, value) {
        (Kind::Number { min, min_open, max }, Value::Number(x)) => {
            let above = if min_open { *x > min } else { *x >= min };
            if x.is_finite() && above && *x <= max {
                Ok(())
            } else {
                Err(format!("{} is out of range: {}", Short(*x), key.doc))
            }
        }
        (Kind::Modes, Value::Number(x)) => {
            if MODE_COUNTS.iter().any(|&m| m as f64 == *x) {
                Ok(())
            } else {
                Err(format!("{} is not a built size: {}", Short(*x), key.doc))
            }
        }
        (Kind::WindowBays, Value::Number(x)) => {
            if WINDOW_BAY_COUNTS.iter().any(|&b| b as f64 == *x) {
                Ok(())
            } else {
                Err(format!("{} is not a built window: {}", Short(*x), key.doc))
            }
        }
        (Kind::Text(allowed), Value::Text(s)) => {
            if allowed.is_empty() {
                if s.is_empty() {
                    Err(format!("empty: {}", key.doc))
                } else {
                    Ok(())
                }
            } else if allowed.contains(&s.as_str()) {
                Ok(())
            } else {
                Err(format!(
                    "`{}` is not one of {}",
                    crate::show::excerpt(s),
                    allowed.join(", ")
                ))
            }
        }
        (Kind::Text(_), Value::Number(_)) => Err(format!("expected a string: {}", key.doc)),
        (_, Value::Text(_)) => Err(format!("expected a number: {}", key.doc)),
    }
}

impl Spec {
    /// Sets `key` to `value` (already [`check`]ed).
    pub fn set(&mut self, key: &Key, value: &Value) {
        (key.set)(self, value);
    }

    /// The value of `key` as TOML source text; empty when unset.
    pub fn toml_value(&self, key: &Key) -> String {
        (key.show)(self)
    }
}

/// A float as TOML that reads back to the same bits (Rust's shortest round-trip form).
pub fn format_float(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains(['.', 'e', 'E', 'i', 'N']) {
        s
    } else {
        format!("{s}.0")
    }
}

/// A TOML basic string.
pub fn toml_string(s: &str) -> String {
    // NOTE: JSON string escapes are a subset of TOML basic-string escapes.
    serde_json::to_string(s).unwrap_or_else(|_| "\"\"".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_round_trip_through_their_text() {
        for x in [50.0, 1e-4, 0.1 + 0.2, 13.888_888_888_888_89, 1e-20, 240.0] {
            let text = format_float(x);
            let back: f64 = text.parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{text}");
            assert!(
                text.contains(['.', 'e']),
                "{text} must read as a TOML float"
            );
        }
    }

    #[test]
    fn ranges_reject_the_documented_bad_values() {
        let bad = [
            ("radius_m", Value::Number(0.0)),
            ("radius_m", Value::Number(-5.0)),
            ("speed_kmh", Value::Number(0.0)),
            ("step_s", Value::Number(1e-3)),
            ("modes", Value::Number(33.0)),
            ("direction", Value::Text("up".into())),
            ("mu_s", Value::Text("high".into())),
        ];
        for (name, v) in bad {
            assert!(check(key(name).unwrap(), &v).is_err(), "{name} {v:?}");
        }
        assert!(check(key("radius_m").unwrap(), &Value::Number(240.0)).is_ok());
        assert!(check(key("modes").unwrap(), &Value::Number(64.0)).is_ok());
    }

    #[test]
    fn the_paper_spec_gives_the_paper_params_at_the_scenario_step() {
        let p = Spec::paper_240m().sim_params();
        let paper = SimParams {
            step_s: SCENARIO_STEP_S,
            ..SimParams::paper_240m()
        };
        assert_eq!(p, paper);
    }
}

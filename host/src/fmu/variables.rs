//! The FMU's variables: one table that the model description is written from and that the
//! FMU binary (`fmu/`, `railslip-fmu`) answers `fmi3Get…`/`fmi3Set…` from, so the two can
//! never disagree on a value reference.
//!
//! Names follow the DBC (`can/railslip.dbc`): a wheel's outputs are the signals of its
//! `CONTACT_Wn` message, `CONTACT_W1.normal_force_n` … (wheels in the order 1L, 1R, 2L, 2R,
//! …, wheelset 1 leading), the friction inputs are `CMD_FRICTION.mu_s` and `.mu_k`. The
//! names are FMI's "structured" convention (message, dot, signal).

use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::{StepOutput, WHEELS};

use crate::run::time_series::wheel_label;
use crate::scenario::Scenario;

/// Lowest friction coefficient a parameter or input may set, dimensionless: the DBC's lower
/// bound of `CMD_FRICTION.mu_s`/`mu_k`.
pub const MU_MIN: f64 = 0.01;

/// Highest friction coefficient the `mu_s`/`mu_k` parameters may set, dimensionless: the
/// scenario keys' upper bound (`railslip scenarios --keys`).
pub const MU_PARAMETER_MAX: f64 = 2.0;

/// Highest friction coefficient the `CMD_FRICTION` inputs carry, dimensionless: the DBC's
/// upper bound of the signals.
pub const MU_INPUT_MAX: f64 = 1.0;

/// Speed range of the `speed_kmh` parameter, km/h: `CMD_SPEED.speed_kmh` of the DBC, which
/// is core's command range (0, 50] m/s.
pub const SPEED_RANGE_KMH: (f64, f64) = (0.01, 180.0);

/// First value reference of the wheel outputs; wheel `w` (0-based, 1L = 0) quantity `k`
/// ([`WHEEL_SIGNALS`] index) is `WHEEL_VR_BASE + WHEEL_VR_STRIDE·w + k`.
pub const WHEEL_VR_BASE: u32 = 100;

/// Value references per wheel (room for more signals without renumbering).
pub const WHEEL_VR_STRIDE: u32 = 10;

/// The per-wheel signals: DBC name, unit (`None`: dimensionless), meaning.
pub const WHEEL_SIGNALS: [(&str, Option<&str>, &str); 6] = [
    (
        "normal_force_n",
        Some("N"),
        "total normal force of the tread and flange points on the wheel",
    ),
    (
        "fx_n",
        Some("N"),
        "longitudinal creep force on the wheel, track frame of the wheelset, +forward",
    ),
    (
        "fy_n",
        Some("N"),
        "lateral creep force on the wheel in the contact plane, +left",
    ),
    (
        "creep_force_factor",
        None,
        "tangential force over static wheel load (dimensionless)",
    ),
    (
        "saturation_value",
        None,
        "mu_s times normal force over static wheel load (dimensionless)",
    ),
    (
        "slip",
        None,
        "true while the tread point slides (stick-slip law)",
    ),
];

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    /// `fmi3Float64`.
    Float64,
    /// `fmi3UInt32`.
    UInt32,
    /// `fmi3UInt64`.
    UInt64,
    /// `fmi3Boolean`.
    Boolean,
}

impl Type {
    /// The element name in the model description.
    pub const fn xml(self) -> &'static str {
        match self {
            Self::Float64 => "Float64",
            Self::UInt32 => "UInt32",
            Self::UInt64 => "UInt64",
            Self::Boolean => "Boolean",
        }
    }
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// The independent variable, time.
    Independent,
    /// Set by the importer before or during the run.
    Parameter,
    /// Fixed by the FMU from its configuration.
    CalculatedParameter,
    /// Set by the importer at every communication point.
    Input,
    /// Computed by the FMU.
    Output,
}

/// What a variable stands for: the FMU binary matches on this.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Simulated time, s (= steps × h).
    Time,
    /// The `mu_s` parameter.
    MuS,
    /// The `mu_k` parameter.
    MuK,
    /// The `speed_kmh` parameter.
    SpeedKmh,
    /// The `CMD_FRICTION.mu_s` input.
    CmdMuS,
    /// The `CMD_FRICTION.mu_k` input.
    CmdMuK,
    /// The internal step h, s.
    StepS,
    /// Modes per rail field.
    Modes,
    /// Car body station along the alignment, m.
    DistanceM,
    /// Steps taken since the start.
    Step,
    /// Upper 32 bits of the state hash.
    StateHashHi,
    /// Lower 32 bits of the state hash.
    StateHashLo,
    /// Whether the simulation faulted (diverged).
    Fault,
    /// Wheel `wheel` (0-based, 1L = 0), signal `signal` ([`WHEEL_SIGNALS`] index).
    Wheel {
        /// Wheel index, 0..8.
        wheel: usize,
        /// Signal index, 0..6.
        signal: usize,
    },
}

/// A start value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// No start value (`initial="calculated"`, or the independent variable).
    None,
    /// A Float64 start.
    Float(f64),
}

/// One variable of the model description.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Value reference.
    pub vr: u32,
    /// Name (FMI structured convention).
    pub name: String,
    /// FMI type.
    pub ty: Type,
    /// Causality.
    pub causality: Causality,
    /// FMI variability: `continuous`, `discrete`, `fixed` or `tunable`.
    pub variability: &'static str,
    /// Unit (one of [`UNITS`]), `None` when dimensionless or not a Float64.
    pub unit: Option<&'static str>,
    /// Lower and upper bound, for Float64 parameters and inputs.
    pub range: Option<(f64, f64)>,
    /// Start value.
    pub start: Start,
    /// What it means, with its sign convention.
    pub description: String,
    /// What it stands for.
    pub quantity: Quantity,
}

/// The units the model description defines: name and SI base-unit exponents
/// (kg, m, s) with the factor to SI.
pub const UNITS: [(&str, [i32; 3], f64); 4] = [
    ("s", [0, 0, 1], 1.0),
    ("m", [0, 1, 0], 1.0),
    ("N", [1, 1, -2], 1.0),
    // 1 km/h = 1/3.6 m/s.
    ("km/h", [0, 1, -1], 1.0 / 3.6),
];

/// The values the FMU starts from: the scenario's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Starts {
    /// Static friction coefficient, dimensionless.
    pub mu_s: f64,
    /// Kinetic friction coefficient, dimensionless.
    pub mu_k: f64,
    /// Running speed, km/h.
    pub speed_kmh: f64,
}

impl Starts {
    /// The start values of a scenario: its own keys, so a start value the importer writes
    /// back is the value the scenario ran with, bit for bit.
    pub fn of(scenario: &Scenario) -> Self {
        Self {
            mu_s: scenario.spec.mu_s,
            mu_k: scenario.spec.mu_k,
            speed_kmh: scenario.spec.speed_kmh,
        }
    }
}

/// Every variable, in value-reference order.
pub fn variables(starts: Starts) -> Vec<Variable> {
    let mut v = Vec::with_capacity(13 + WHEELS * WHEEL_SIGNALS.len());
    let mut push = |vr: u32,
                    name: &str,
                    ty: Type,
                    causality: Causality,
                    variability: &'static str,
                    unit: Option<&'static str>,
                    range: Option<(f64, f64)>,
                    start: Start,
                    description: &str,
                    quantity: Quantity| {
        v.push(Variable {
            vr,
            name: name.to_string(),
            ty,
            causality,
            variability,
            unit,
            range,
            start,
            description: description.to_string(),
            quantity,
        });
    };
    use Causality as C;
    use Quantity as Q;
    use Type as T;
    let mu_range = Some((MU_MIN, MU_PARAMETER_MAX));
    let input_range = Some((MU_MIN, MU_INPUT_MAX));
    let clamp_input = |mu: f64| mu.clamp(MU_MIN, MU_INPUT_MAX);
    push(
        0,
        "time",
        T::Float64,
        C::Independent,
        "continuous",
        Some("s"),
        None,
        Start::None,
        "simulated time, steps taken times the internal step h",
        Q::Time,
    );
    push(
        1,
        "mu_s",
        T::Float64,
        C::Parameter,
        "tunable",
        None,
        mu_range,
        Start::Float(starts.mu_s),
        "static friction coefficient (dimensionless), from the next step on; at least mu_k",
        Q::MuS,
    );
    push(
        2,
        "mu_k",
        T::Float64,
        C::Parameter,
        "tunable",
        None,
        mu_range,
        Start::Float(starts.mu_k),
        "kinetic friction coefficient (dimensionless), from the next step on; at most mu_s",
        Q::MuK,
    );
    push(
        3,
        "speed_kmh",
        T::Float64,
        C::Parameter,
        "tunable",
        Some("km/h"),
        Some(SPEED_RANGE_KMH),
        Start::Float(starts.speed_kmh),
        "running speed from the next step on (CMD_SPEED); below the lowest speed the step \
         holds the run diverges and the FMU faults",
        Q::SpeedKmh,
    );
    push(
        4,
        "CMD_FRICTION.mu_s",
        T::Float64,
        C::Input,
        "discrete",
        None,
        input_range,
        Start::Float(clamp_input(starts.mu_s)),
        "friction setpoint, static coefficient (dimensionless): a change of either input \
         acts from the next step on, as a CMD_FRICTION frame does",
        Q::CmdMuS,
    );
    push(
        5,
        "CMD_FRICTION.mu_k",
        T::Float64,
        C::Input,
        "discrete",
        None,
        input_range,
        Start::Float(clamp_input(starts.mu_k)),
        "friction setpoint, kinetic coefficient (dimensionless), at most CMD_FRICTION.mu_s",
        Q::CmdMuK,
    );
    push(
        6,
        "step_s",
        T::Float64,
        C::CalculatedParameter,
        "fixed",
        Some("s"),
        None,
        Start::None,
        "internal step h: every communication step is a whole number of these",
        Q::StepS,
    );
    push(
        7,
        "modes",
        T::UInt32,
        C::CalculatedParameter,
        "fixed",
        None,
        None,
        Start::None,
        "Fourier modes per rail field of the modal track",
        Q::Modes,
    );
    push(
        8,
        "distance_m",
        T::Float64,
        C::Output,
        "continuous",
        Some("m"),
        None,
        Start::None,
        "station of the car body's centre along the alignment",
        Q::DistanceM,
    );
    push(
        9,
        "step",
        T::UInt64,
        C::Output,
        "discrete",
        None,
        None,
        Start::None,
        "internal steps taken since the start",
        Q::Step,
    );
    push(
        10,
        "state_hash_hi",
        T::UInt32,
        C::Output,
        "discrete",
        None,
        None,
        Start::None,
        "upper 32 bits of the FNV-1a-64 state hash (railslip run's state_hash)",
        Q::StateHashHi,
    );
    push(
        11,
        "state_hash_lo",
        T::UInt32,
        C::Output,
        "discrete",
        None,
        None,
        Start::None,
        "lower 32 bits of the FNV-1a-64 state hash",
        Q::StateHashLo,
    );
    push(
        12,
        "fault",
        T::Boolean,
        C::Output,
        "discrete",
        None,
        None,
        Start::None,
        "true once a step diverged: doStep is then refused until fmi3Reset",
        Q::Fault,
    );
    for wheel in 0..WHEELS {
        let label = wheel_label(wheel);
        let side = if wheel.is_multiple_of(2) {
            "left"
        } else {
            "right"
        };
        for (signal, (name, unit, meaning)) in WHEEL_SIGNALS.iter().enumerate() {
            let is_slip = signal == 5;
            push(
                WHEEL_VR_BASE + WHEEL_VR_STRIDE * wheel as u32 + signal as u32,
                &format!("CONTACT_W{}.{name}", wheel + 1),
                if is_slip { T::Boolean } else { T::Float64 },
                C::Output,
                if is_slip { "discrete" } else { "continuous" },
                *unit,
                None,
                Start::None,
                &format!(
                    "wheel {} (wheelset {}, {side}): {meaning}",
                    &label[1..].to_uppercase(),
                    wheel / 2 + 1
                ),
                Q::Wheel { wheel, signal },
            );
        }
    }
    v
}

/// The Float64 value of a wheel signal in `out` (slip as 0 or 1).
pub fn wheel_value(out: &StepOutput, wheel: usize, signal: usize) -> f64 {
    let w = &out.wheels[wheel];
    match signal {
        0 => w.normal_n,
        1 => w.fx_n,
        2 => w.fy_n,
        3 => w.creep_force_factor,
        4 => w.saturation_value,
        _ => f64::from(u8::from(matches!(w.adhesion, Adhesion::Slip))),
    }
}

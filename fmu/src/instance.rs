//! One FMU instance in safe Rust: the FMI 3.0 co-simulation state machine over a
//! [`Plant`], the variable table of `railslip::fmu::variables`, and the friction and speed
//! commands. Every refusal is a [`Status`] with a line logged through [`Logger`].
//!
//! Modes (FMI 3.0 §5.2, co-simulation without event mode):
//!
//! ```text
//! Instantiated ─enterInitializationMode→ Initialization ─exitInitializationMode→ Step
//!      ▲                                                                     │   │
//!      └────────────────────────────── reset ◄── Terminated ◄─terminate─────┘   │
//!                                        ▲                                     doStep
//!                                        └─terminate── Faulted ◄─diverged step─┘
//! ```
//!
//! `reset` returns from every mode to Instantiated with the start values.

use std::path::Path;

use railslip::fmu::variables::{
    Causality, MU_INPUT_MAX, MU_MIN, MU_PARAMETER_MAX, Quantity, SPEED_RANGE_KMH, Starts, Type,
    Variable, variables, wheel_value,
};
use railslip::fmu::{SCENARIO_RESOURCE, instantiation_token};
use railslip::plant::Plant;
use railslip::scenario::Scenario;
use railslip_core::sim::Command;

use crate::logger::Logger;

/// Stack of the thread that builds the plant, bytes: `Simulation::new` (the static
/// equilibrium, the stability check) is unbounded work done once, and the importer's
/// thread may have a small stack. The thread is also where a panic of the build stops, so
/// that it never unwinds into the importer's C code.
const BUILD_STACK_BYTES: usize = 64 << 20;

/// How far a communication step may be from a whole number n ≥ 1 of internal steps,
/// relative to h: |H − n·h| ≤ 1e-6·h. Far above the rounding of an importer's H = t₁ − t₀
/// (about 1e-16·t, so 2e-10·h at t = 100 s and h = 5e-5 s), far below any step an
/// importer means (1.5·h is off by 0.5·h).
pub const STEP_TOLERANCE: f64 = 1e-6;

/// How far `currentCommunicationPoint` may be from the FMU's own time (steps × h),
/// relative to h: a point further off means the importer skipped or repeated a step.
pub const TIME_TOLERANCE: f64 = 1e-3;

/// FMI 3.0 status codes (`fmi3Status`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(i32)]
pub enum Status {
    /// `fmi3OK`.
    Ok = 0,
    /// `fmi3Error`: the call failed; the instance is unchanged.
    Error = 3,
    /// `fmi3Fatal`: the instance cannot be used any more (an internal error).
    Fatal = 4,
}

/// Where an instance is in the FMI state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// After instantiation or reset.
    Instantiated,
    /// Between enter- and exitInitializationMode.
    Initialization,
    /// Stepping.
    Step,
    /// A step diverged: doStep is refused until reset.
    Faulted,
    /// After terminate.
    Terminated,
}

/// The friction and speed values the importer set, and the ones last turned into commands.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Setpoints {
    mu_s: f64,
    mu_k: f64,
    speed_kmh: f64,
    cmd_mu_s: f64,
    cmd_mu_k: f64,
}

impl Setpoints {
    fn of(starts: Starts) -> Self {
        let input = |mu: f64| mu.clamp(MU_MIN, MU_INPUT_MAX);
        Self {
            mu_s: starts.mu_s,
            mu_k: starts.mu_k,
            speed_kmh: starts.speed_kmh,
            cmd_mu_s: input(starts.mu_s),
            cmd_mu_k: input(starts.mu_k),
        }
    }
}

/// One FMU instance.
pub struct Instance {
    /// The importer's log callback.
    pub logger: Logger,
    mode: Mode,
    plant: Box<dyn Plant>,
    vars: Vec<Variable>,
    /// Index into `vars` by value reference.
    by_vr: Vec<Option<usize>>,
    starts: Setpoints,
    set: Setpoints,
    applied: Setpoints,
    fault: Option<String>,
    /// Set after an internal error (a panic caught at the boundary): every call is refused.
    pub poisoned: bool,
}

impl Instance {
    /// Reads the scenario under `resources`, checks the token and builds the plant.
    ///
    /// # Errors
    ///
    /// The reason, already logged: no or unreadable scenario, another FMU's token, a
    /// scenario the simulation refuses.
    pub fn instantiate(logger: Logger, token: &str, resources: &Path) -> Result<Self, ()> {
        let fail = |what: String| {
            logger.error(&format!("fmi3InstantiateCoSimulation: {what}"));
        };
        let file = resources.join(SCENARIO_RESOURCE);
        let text = std::fs::read_to_string(&file)
            .map_err(|e| fail(format!("cannot read {}: {e}", file.display())))?;
        let expected = instantiation_token(&text);
        if token != expected {
            fail(format!(
                "instantiation token {token:?} is not this FMU's ({expected:?}): the model \
                 description and resources/{SCENARIO_RESOURCE} do not belong together"
            ));
            return Err(());
        }
        let origin = file.display().to_string();
        let scenario =
            Scenario::parse(&text, &origin).map_err(|e| fail(format!("the scenario: {e}")))?;
        let starts = Starts::of(&scenario);
        let built = std::thread::Builder::new()
            .name("railslip-fmu-build".into())
            .stack_size(BUILD_STACK_BYTES)
            .spawn(move || scenario.build().map_err(|e| e.to_string()))
            .map_err(|e| fail(format!("cannot start the build thread: {e}")))?
            .join()
            .map_err(|_| fail("building the plant panicked (a bug)".into()))?;
        let plant = built.map_err(|e| fail(format!("the simulation refused the scenario: {e}")))?;
        let vars = variables(starts);
        let top = vars.iter().map(|v| v.vr as usize).max().unwrap_or(0);
        let mut by_vr = vec![None; top + 1];
        for (i, v) in vars.iter().enumerate() {
            by_vr[v.vr as usize] = Some(i);
        }
        logger.event(&format!(
            "railslip plant of {}: {} modes per rail field, h = {} s",
            origin,
            plant.modes(),
            plant.params().step_s
        ));
        let sp = Setpoints::of(starts);
        Ok(Self {
            logger,
            mode: Mode::Instantiated,
            plant,
            vars,
            by_vr,
            starts: sp,
            set: sp,
            applied: sp,
            fault: None,
            poisoned: false,
        })
    }

    fn refuse(&self, what: &str) -> Status {
        self.logger.error(what);
        Status::Error
    }

    fn out_of_order(&self, call: &str) -> Status {
        self.refuse(&format!(
            "{call} called in {:?} mode: not allowed there (FMI 3.0 co-simulation state machine)",
            self.mode
        ))
    }

    /// `fmi3EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Status {
        if self.mode != Mode::Instantiated {
            return self.out_of_order("fmi3EnterInitializationMode");
        }
        self.mode = Mode::Initialization;
        Status::Ok
    }

    /// `fmi3ExitInitializationMode`: the parameters set so far must make valid commands.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if self.mode != Mode::Initialization {
            return self.out_of_order("fmi3ExitInitializationMode");
        }
        if let Err(why) = self.commands() {
            return self.refuse(&format!("fmi3ExitInitializationMode: {why}"));
        }
        self.mode = Mode::Step;
        Status::Ok
    }

    /// `fmi3Terminate`.
    pub fn terminate(&mut self) -> Status {
        match self.mode {
            Mode::Initialization | Mode::Step | Mode::Faulted => {
                self.mode = Mode::Terminated;
                Status::Ok
            }
            _ => self.out_of_order("fmi3Terminate"),
        }
    }

    /// `fmi3Reset`: back to the start state and the start values, fault cleared.
    pub fn reset(&mut self) -> Status {
        self.plant.reset();
        self.set = self.starts;
        self.applied = self.starts;
        self.fault = None;
        self.mode = Mode::Instantiated;
        Status::Ok
    }

    /// The commands the set values call for, not yet applied: friction from the inputs
    /// when they changed (a `CMD_FRICTION` frame), else from the parameters when those
    /// changed; speed when `speed_kmh` changed.
    fn commands(&self) -> Result<Vec<Command>, String> {
        let (s, a) = (&self.set, &self.applied);
        let mut out = Vec::new();
        let friction = if (s.cmd_mu_s, s.cmd_mu_k) != (a.cmd_mu_s, a.cmd_mu_k) {
            Some((
                "CMD_FRICTION.mu_s",
                s.cmd_mu_s,
                "CMD_FRICTION.mu_k",
                s.cmd_mu_k,
            ))
        } else if (s.mu_s, s.mu_k) != (a.mu_s, a.mu_k) {
            Some(("mu_s", s.mu_s, "mu_k", s.mu_k))
        } else {
            None
        };
        if let Some((ns, mu_s, nk, mu_k)) = friction {
            if mu_k > mu_s {
                return Err(format!(
                    "{nk} = {mu_k} is above {ns} = {mu_s}: kinetic friction cannot exceed static"
                ));
            }
            out.push(Command::friction(mu_s, mu_k).map_err(|e| format!("{ns}, {nk}: {e}"))?);
        }
        if s.speed_kmh != a.speed_kmh {
            out.push(
                Command::speed(s.speed_kmh / 3.6)
                    .map_err(|e| format!("speed_kmh = {}: {e}", s.speed_kmh))?,
            );
        }
        Ok(out)
    }

    /// `fmi3DoStep`: `step_size_s` must be a whole number of internal steps.
    pub fn do_step(&mut self, point_s: f64, step_size_s: f64) -> (Status, f64) {
        let now_s = self.plant.output().time_s;
        match self.mode {
            Mode::Step => {}
            Mode::Faulted => {
                let why = self.fault.as_deref().unwrap_or("");
                let s = self.refuse(&format!(
                    "fmi3DoStep after a fault (the simulation stopped: {why}); fmi3Reset \
                     starts again"
                ));
                return (s, now_s);
            }
            _ => return (self.out_of_order("fmi3DoStep"), now_s),
        }
        let h = self.plant.params().step_s;
        let n = (step_size_s / h).round();
        if !(step_size_s.is_finite()
            && n >= 1.0
            && (step_size_s - n * h).abs() <= STEP_TOLERANCE * h)
        {
            let s = self.refuse(&format!(
                "fmi3DoStep: communication step {step_size_s} s is not a whole number of \
                 internal steps h = {h} s (it is {} h; tolerance {STEP_TOLERANCE} h)",
                step_size_s / h
            ));
            return (s, now_s);
        }
        if !(point_s.is_finite() && (point_s - now_s).abs() <= TIME_TOLERANCE * h) {
            let s = self.refuse(&format!(
                "fmi3DoStep: communication point {point_s} s is not the FMU's time {now_s} s \
                 ({} steps of {h} s)",
                self.plant.output().step
            ));
            return (s, now_s);
        }
        let commands = match self.commands() {
            Ok(c) => c,
            Err(why) => return (self.refuse(&format!("fmi3DoStep: {why}")), now_s),
        };
        for c in commands {
            self.logger.event(&format!(
                "step {}: applying {:?}",
                self.plant.output().step,
                c.kind()
            ));
            self.plant.apply(c);
        }
        self.applied = self.set;
        // NOTE: n is a whole number ≥ 1 and below 2^53 here (H is finite and h ≥ 1e-6 s).
        for _ in 0..n as u64 {
            if let Err(e) = self.plant.step() {
                // NOTE: the error's text names its step.
                let why = e.to_string();
                self.logger
                    .error(&format!("fmi3DoStep: the simulation diverged: {why}"));
                self.fault = Some(why);
                self.mode = Mode::Faulted;
                return (Status::Error, self.plant.output().time_s);
            }
        }
        (Status::Ok, self.plant.output().time_s)
    }

    fn variable(&self, vr: u32, ty: Type, call: &str) -> Result<&Variable, Status> {
        let v = self
            .by_vr
            .get(vr as usize)
            .copied()
            .flatten()
            .map(|i| &self.vars[i]);
        match v {
            Some(v) if v.ty == ty => Ok(v),
            Some(v) => Err(self.refuse(&format!(
                "{call}: value reference {vr} is {} ({}), not a {} variable",
                v.name,
                v.ty.xml(),
                ty.xml()
            ))),
            None => Err(self.refuse(&format!("{call}: no variable has value reference {vr}"))),
        }
    }

    fn value(&self, q: Quantity) -> f64 {
        let out = self.plant.output();
        let s = &self.set;
        match q {
            Quantity::Time => out.time_s,
            Quantity::MuS => s.mu_s,
            Quantity::MuK => s.mu_k,
            Quantity::SpeedKmh => s.speed_kmh,
            Quantity::CmdMuS => s.cmd_mu_s,
            Quantity::CmdMuK => s.cmd_mu_k,
            Quantity::StepS => self.plant.params().step_s,
            Quantity::DistanceM => out.distance_m,
            Quantity::Wheel { wheel, signal } => wheel_value(out, wheel, signal),
            Quantity::Fault => f64::from(u8::from(self.fault.is_some())),
            // Integers go through their own getters; see `integer`.
            _ => f64::NAN,
        }
    }

    fn integer(&self, q: Quantity) -> u64 {
        let hash = self.plant.state_hash();
        match q {
            Quantity::Modes => self.plant.modes() as u64,
            Quantity::Step => self.plant.output().step,
            Quantity::StateHashHi => hash >> 32,
            Quantity::StateHashLo => hash & 0xffff_ffff,
            _ => 0,
        }
    }

    /// `fmi3GetFloat64`.
    pub fn get_f64(&self, vrs: &[u32], values: &mut [f64]) -> Status {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            match self.variable(*vr, Type::Float64, "fmi3GetFloat64") {
                Ok(v) => *out = self.value(v.quantity),
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    /// `fmi3GetUInt32`.
    pub fn get_u32(&self, vrs: &[u32], values: &mut [u32]) -> Status {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            match self.variable(*vr, Type::UInt32, "fmi3GetUInt32") {
                // NOTE: every UInt32 quantity (modes, a hash half) fits 32 bits.
                Ok(v) => *out = u32::try_from(self.integer(v.quantity)).unwrap_or(u32::MAX),
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    /// `fmi3GetUInt64`.
    pub fn get_u64(&self, vrs: &[u32], values: &mut [u64]) -> Status {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            match self.variable(*vr, Type::UInt64, "fmi3GetUInt64") {
                Ok(v) => *out = self.integer(v.quantity),
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    /// `fmi3GetBoolean`.
    pub fn get_bool(&self, vrs: &[u32], values: &mut [bool]) -> Status {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            match self.variable(*vr, Type::Boolean, "fmi3GetBoolean") {
                Ok(v) => *out = self.value(v.quantity) != 0.0,
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    /// `fmi3SetFloat64`: parameters and inputs, each checked against its range; a refused
    /// value leaves every value of the call unset.
    pub fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        const CALL: &str = "fmi3SetFloat64";
        if !matches!(
            self.mode,
            Mode::Instantiated | Mode::Initialization | Mode::Step
        ) {
            return self.out_of_order(CALL);
        }
        let mut next = self.set;
        for (vr, x) in vrs.iter().zip(values) {
            let v = match self.variable(*vr, Type::Float64, CALL) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if !matches!(v.causality, Causality::Parameter | Causality::Input) {
                return self.refuse(&format!(
                    "{CALL}: {} is not a parameter or an input and cannot be set",
                    v.name
                ));
            }
            let (min, max) = match v.quantity {
                Quantity::SpeedKmh => SPEED_RANGE_KMH,
                Quantity::CmdMuS | Quantity::CmdMuK => (MU_MIN, MU_INPUT_MAX),
                _ => (MU_MIN, MU_PARAMETER_MAX),
            };
            if !(x.is_finite() && (min..=max).contains(x)) {
                return self.refuse(&format!(
                    "{CALL}: {} = {x} is outside {min}..={max}{}; not set",
                    v.name,
                    v.unit.map_or(String::new(), |u| format!(" {u}"))
                ));
            }
            match v.quantity {
                Quantity::MuS => next.mu_s = *x,
                Quantity::MuK => next.mu_k = *x,
                Quantity::SpeedKmh => next.speed_kmh = *x,
                Quantity::CmdMuS => next.cmd_mu_s = *x,
                Quantity::CmdMuK => next.cmd_mu_k = *x,
                _ => {}
            }
        }
        self.set = next;
        Status::Ok
    }

    /// A getter or setter of a type this FMU has no variable of that the call may reach
    /// (no Float32 or Int* variables at all; no UInt32, UInt64 or Boolean one is settable).
    pub fn no_variable(&self, call: &str, vrs: &[u32]) -> Status {
        match vrs.first() {
            None => Status::Ok,
            Some(vr) => self.refuse(&format!(
                "{call}: value reference {vr} is not a variable this call can reach (the \
                 settable variables are Float64: mu_s, mu_k, speed_kmh and the CMD_FRICTION \
                 inputs)"
            )),
        }
    }

    /// Refuses a function this FMU does not provide (model exchange, scheduled execution,
    /// FMU state, derivatives, clocks), as its model description says.
    pub fn unsupported(&self, call: &str) -> Status {
        self.refuse(&format!(
            "{call} is not supported: railslip's FMU is co-simulation only, without event \
             mode, FMU state or derivatives"
        ))
    }
}

//! `railslip budget [SCENARIO|FILE] --step-hz H [--steps N] [--wakeups N]
//! [--rt-priority N] [--cpu K] [--mlock]`: the step-time distribution on this machine
//! ([`crate::budget`]) beside the machine's own wake-up latency at the step period
//! ([`crate::wakeup`]), under the same real-time settings ([`crate::realtime`]), and
//! whether H steps a second fit with a margin of two.

use clap::Args;
use serde::Serialize;

use super::output::{Report, emit};
use crate::HostError;
use crate::budget::{self, REQUIRED_MARGIN, StepTimes, Verdict, WARMUP_STEPS};
use crate::realtime::{self, Granted, RealtimeArgs};
use crate::scenario::Scenario;
use crate::wakeup::{self, WakeupLatency};

/// Most steps one measurement times (about a minute of the full model).
const MAX_STEPS: u64 = 10_000_000;

/// Longest wake-up measurement by default, s of step periods: `--wakeups` defaults to the
/// steps timed, but no more than this many periods.
const DEFAULT_WAKEUP_S: f64 = 10.0;

/// Arguments of `railslip budget`.
#[derive(Debug, Clone, Args)]
pub struct BudgetArgs {
    /// A built-in scenario (`railslip scenarios` lists them) or a scenario TOML file.
    #[arg(default_value = "paper-240m")]
    pub scenario: String,
    /// The step rate to check, Hz: the budget per step is 1/H.
    #[arg(long, value_name = "H", allow_hyphen_values = true)]
    pub step_hz: f64,
    /// Steps to time, after a warm-up of 2 000.
    #[arg(long, default_value_t = 100_000, value_name = "N")]
    pub steps: u64,
    /// Wake-ups to measure at the step period (default: as many as steps, at most 10 s).
    #[arg(long, value_name = "N")]
    pub wakeups: Option<u64>,
    /// SCHED_FIFO, CPU and memory locking for the timed thread.
    #[command(flatten)]
    pub realtime: RealtimeArgs,
}

/// The report of `railslip budget`.
#[derive(Debug, Clone, Serialize)]
pub struct BudgetReport {
    /// The scenario's name.
    pub scenario: String,
    /// Modes per rail field of its plant.
    pub modes: usize,
    /// Steps timed.
    pub steps: u64,
    /// Untimed warm-up steps before them.
    pub warmup_steps: u64,
    /// The step rate checked, Hz.
    pub step_hz: f64,
    /// Median step time, ns.
    pub median_ns: u64,
    /// 99th percentile, ns.
    pub p99_ns: u64,
    /// 99.99th percentile, ns.
    pub p9999_ns: u64,
    /// Longest step, ns.
    pub max_ns: u64,
    /// Mean step time, ns.
    pub mean_ns: f64,
    /// Budget per step, ns: 1e9 / `step_hz`.
    pub budget_ns: f64,
    /// `budget_ns` / `p9999_ns`.
    pub margin: f64,
    /// The margin the verdict asks for: 2.
    pub required_margin: f64,
    /// `margin` ≥ `required_margin`.
    pub fits: bool,
    /// Simulated time over wall time at the median step: h / `median_ns`.
    pub realtime_factor: f64,
    /// Wake-ups measured at the step period, on the same CPU and settings.
    pub wakeups: u64,
    /// Median wake-up latency (wake − deadline), ns.
    pub wakeup_median_ns: u64,
    /// 99th percentile of the wake-up latency, ns.
    pub wakeup_p99_ns: u64,
    /// 99.99th percentile of the wake-up latency, ns.
    pub wakeup_p9999_ns: u64,
    /// Largest wake-up latency, ns.
    pub wakeup_max_ns: u64,
    /// Deadlines the wake-up loop skipped because it woke after them.
    pub wakeup_missed: u64,
    /// `budget_ns` / (`p9999_ns` + `wakeup_p9999_ns`).
    pub margin_with_wakeup: f64,
    /// The real-time settings in force while timing; null where not in force.
    pub granted: Granted,
}

impl Report for BudgetReport {
    fn human(&self) -> String {
        let us = |ns: f64| format!("{:10.3} µs", ns * 1e-3);
        let row = |name: &str, step: u64, wake: u64| {
            format!("{name:<14}{}   {}\n", us(step as f64), us(wake as f64))
        };
        format!(
            "step budget of {} ({} modes) at {} Hz\n\
             settings      {}\n\
             {:<14}{:>13}   {:>13}\n\
             timed         {:>10}      {:>10}      (steps after {} warm-up; wake-ups)\n\
             {}{}{}{}\
             budget        {}   (1 / {} Hz)\n\
             margin        {:10.2}   (budget / p99.99 step)\n\
             margin+wake   {:10.2}   (budget / (p99.99 step + p99.99 wake-up))\n\
             fits          {:>10}   (margin ≥ {})\n\
             real time     {:9.1}x   (h / median)\n",
            self.scenario,
            self.modes,
            self.step_hz,
            self.granted.describe(),
            "",
            "step",
            "wake-up",
            self.steps,
            self.wakeups,
            self.warmup_steps,
            row("median", self.median_ns, self.wakeup_median_ns),
            row("p99", self.p99_ns, self.wakeup_p99_ns),
            row("p99.99", self.p9999_ns, self.wakeup_p9999_ns),
            row("max", self.max_ns, self.wakeup_max_ns),
            us(self.budget_ns),
            self.step_hz,
            self.margin,
            self.margin_with_wakeup,
            if self.fits { "yes" } else { "no" },
            self.required_margin,
            self.realtime_factor,
        )
    }
}

/// Measures and prints. See [`budget`].
///
/// # Errors
///
/// [`HostError::Usage`] for a step rate that is not a positive finite number or a step
/// count outside 1 … 10 000 000; the scenario's own errors; [`HostError::Simulation`]
/// when a step diverges.
pub fn budget(args: &BudgetArgs) -> Result<BudgetReport, HostError> {
    check(args)?;
    let scenario = Scenario::resolve(&args.scenario)?;
    // NOTE: before the plant is built, so that its memory is locked and its thread already
    // on its CPU; a refusal leaves nothing done.
    let granted = realtime::apply(&args.realtime.request())?;
    let mut plant = scenario.build()?;
    let times =
        budget::measure(plant.as_mut(), args.steps).map_err(|source| HostError::Simulation {
            scenario: scenario.name.clone(),
            context: String::new(),
            source,
        })?;
    let period_ns = (1e9 / args.step_hz).round() as u64;
    let wake = wakeup::measure(period_ns, wakeups(args));
    let step_s = plant.params().step_s;
    Ok(report(
        &scenario,
        plant.modes(),
        args.step_hz,
        step_s,
        &times,
        &wake,
        granted,
    ))
}

/// `--wakeups`, or as many as steps timed, at most [`DEFAULT_WAKEUP_S`] of periods.
fn wakeups(args: &BudgetArgs) -> u64 {
    args.wakeups.unwrap_or_else(|| {
        let cap = (DEFAULT_WAKEUP_S * args.step_hz).max(1.0);
        args.steps.min(cap as u64).max(1)
    })
}

pub(super) fn run(args: &BudgetArgs, json: bool) -> Result<(), HostError> {
    emit(&budget(args)?, json)
}

fn check(args: &BudgetArgs) -> Result<(), HostError> {
    if !(args.step_hz.is_finite() && args.step_hz > 0.0) {
        return Err(HostError::Usage(format!(
            "--step-hz {} is not a positive step rate in Hz",
            crate::show::num(args.step_hz)
        )));
    }
    if !(1..=MAX_STEPS).contains(&args.steps) {
        return Err(HostError::Usage(format!(
            "--steps {} is outside 1..={MAX_STEPS}",
            args.steps
        )));
    }
    if let Some(n) = args.wakeups
        && !(1..=MAX_STEPS).contains(&n)
    {
        return Err(HostError::Usage(format!(
            "--wakeups {n} is outside 1..={MAX_STEPS}"
        )));
    }
    Ok(())
}

fn report(
    scenario: &Scenario,
    modes: usize,
    step_hz: f64,
    step_s: f64,
    t: &StepTimes,
    w: &WakeupLatency,
    granted: Granted,
) -> BudgetReport {
    let v = Verdict::new(t, step_hz);
    BudgetReport {
        scenario: scenario.name.clone(),
        modes,
        steps: t.steps,
        warmup_steps: WARMUP_STEPS,
        step_hz,
        median_ns: t.median_ns,
        p99_ns: t.p99_ns,
        p9999_ns: t.p9999_ns,
        max_ns: t.max_ns,
        mean_ns: t.mean_ns,
        budget_ns: v.budget_ns,
        margin: v.margin,
        required_margin: REQUIRED_MARGIN,
        fits: v.fits,
        realtime_factor: step_s * 1e9 / t.median_ns.max(1) as f64,
        wakeups: w.wakeups,
        wakeup_median_ns: w.median_ns,
        wakeup_p99_ns: w.p99_ns,
        wakeup_p9999_ns: w.p9999_ns,
        wakeup_max_ns: w.max_ns,
        wakeup_missed: w.missed,
        margin_with_wakeup: budget::margin_with_wakeup(v.budget_ns, t.p9999_ns, w.p9999_ns),
        granted,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(step_hz: f64, steps: u64, wakeups: Option<u64>) -> BudgetArgs {
        BudgetArgs {
            scenario: "paper-240m".into(),
            step_hz,
            steps,
            wakeups,
            realtime: RealtimeArgs::default(),
        }
    }

    #[test]
    fn wake_ups_default_to_the_steps_up_to_ten_seconds_of_periods() {
        assert_eq!(wakeups(&args(10_000.0, 3_000, None)), 3_000);
        assert_eq!(
            wakeups(&args(10_000.0, 1_000_000, None)),
            100_000,
            "10 s at 10 kHz"
        );
        assert_eq!(wakeups(&args(10.0, 300, None)), 100, "10 s at 10 Hz");
        assert_eq!(wakeups(&args(0.01, 300, None)), 1, "at least one");
        assert_eq!(wakeups(&args(10.0, 300, Some(7))), 7, "--wakeups wins");
    }
}

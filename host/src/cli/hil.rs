//! `railslip hil` (the plant on a CAN bus) and `railslip rig` (a minimal rig peer).

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use clap::Args;
use railslip_can::Format;
use railslip_can::transport::{LocalBus, SocketCan};

use super::output::{Report, emit};
use crate::HostError;
use crate::hil::{self, DEFAULT_FD_DATA_BITRATE, HilConfig, HilError, HilReport};
use crate::io::WriteError;
use crate::io::frame_log::Recorder;
use crate::plant::Plant;
use crate::realtime::{self, RealtimeArgs};
use crate::rig::{self, FrictionAt, RigConfig, RigError, RigReport};
use crate::scenario::Scenario;

/// The interface name in the report of a run with `--no-bus`.
pub const NO_BUS: &str = "no-bus";

/// Arguments of `railslip hil`.
#[derive(Debug, Clone, Args)]
pub struct HilArgs {
    /// CAN interface (`vcan0`, `can0`).
    #[arg(long, required_unless_present = "no_bus", conflicts_with = "no_bus")]
    pub iface: Option<String>,
    /// Run without a CAN bus: frames are counted and discarded, no command arrives. For
    /// timing the real-time loop (a soak) where there is no CAN interface.
    #[arg(long, conflicts_with = "lockstep")]
    pub no_bus: bool,
    /// Built-in scenario or scenario file.
    #[arg(long, default_value = "paper-240m")]
    pub scenario: String,
    /// Simulation steps per second, H; the step is 1/H s (overrides the scenario's).
    #[arg(long, default_value_t = 10_000)]
    pub step_hz: u64,
    /// Modes per rail field (overrides the scenario's). The default, 32, is the real-time
    /// plant of the firmware; 128 (the scenarios' resolution, README "Resolution and
    /// convergence") needs --step-hz 20000 or more.
    #[arg(long, default_value_t = HIL_MODES)]
    pub modes: usize,
    /// Contact-frame publish rate, P (H must be a multiple of it).
    #[arg(long, default_value_t = 100)]
    pub publish_hz: u64,
    /// Stop after N simulation steps.
    #[arg(long)]
    pub steps: Option<u64>,
    /// Stop after S seconds (wall clock; simulated in lockstep).
    #[arg(long, allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Advance one publish period per SYNC frame instead of pacing to the clock.
    #[arg(long)]
    pub lockstep: bool,
    /// Nominal bit rate of the bus, bit/s (for the bus-load check).
    #[arg(long, default_value_t = 500_000.0, allow_hyphen_values = true)]
    pub bitrate: f64,
    /// Send CAN FD frames with bit-rate switching.
    #[arg(long)]
    pub fd: bool,
    /// CAN FD data-phase bit rate, bit/s.
    #[arg(long, default_value_t = DEFAULT_FD_DATA_BITRATE, allow_hyphen_values = true)]
    pub data_bitrate: f64,
    /// Run even when the frames need more than 70 % of the bus.
    #[arg(long)]
    pub force_bus_load: bool,
    /// Also publish each wheel's tread and flange point (POINT_Wn_TREAD/_FLANGE, 16 frames
    /// per tick); the bus-load check counts them.
    #[arg(long)]
    pub points: bool,
    /// Write every frame sent as a JSON line.
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// SCHED_FIFO, CPU and memory locking for the loop's thread.
    #[command(flatten)]
    pub realtime: RealtimeArgs,
}

impl HilArgs {
    fn config(&self) -> HilConfig {
        HilConfig {
            iface: self.iface.clone().unwrap_or_else(|| NO_BUS.to_owned()),
            scenario: self.scenario.clone(),
            step_hz: self.step_hz,
            publish_hz: self.publish_hz,
            steps: self.steps,
            duration_s: self.duration,
            lockstep: self.lockstep,
            bitrate: self.bitrate,
            fd_data_bitrate: self.fd.then_some(self.data_bitrate),
            force_bus_load: self.force_bus_load,
            points: self.points,
            record: self.record.clone(),
        }
    }
}

impl Report for HilReport {
    fn human(&self) -> String {
        let ns = |v: Option<u64>| v.map_or("-".to_string(), |x| format!("{x} ns"));
        let l = &self.command_latency;
        let latency = match (l.steps_min, l.steps_max, l.us_min, l.us_mean, l.us_max) {
            (Some(s0), Some(s1), Some(u0), Some(um), Some(u1)) => format!(
                "{} friction commands, {s0}–{s1} steps, {u0:.0}/{um:.0}/{u1:.0} µs min/mean/max",
                l.commands
            ),
            _ => "no friction command".to_owned(),
        };
        format!(
            "railslip hil ({}, {} on {}): {} steps at {} Hz, {} publish ticks at {} Hz\n\
             settings {}\n\
             frames sent {}, overruns {}, late frames {}, bad frames {}, commands applied {}, syncs {}\n\
             tx retries {}, dropped {}, clipped {}, bus load {:.1} %\n\
             step jitter p50 {}, p99 {}, p99.99 {}, max {}\n\
             command latency: {latency}\n\
             simulated {:.4} s in {:.3} s wall{}{}\nstate hash {}\n",
            self.mode,
            self.scenario,
            self.iface,
            self.steps,
            self.step_hz,
            self.publish_ticks,
            self.publish_hz,
            self.granted.describe(),
            self.frames_sent,
            self.overruns,
            self.late_frames,
            self.bad_frames,
            self.commands_applied,
            self.syncs,
            self.tx_retries,
            self.frames_dropped,
            self.clipped_frames,
            100.0 * self.bus_load_fraction,
            ns(self.jitter_p50_ns),
            ns(self.jitter_p99_ns),
            ns(self.jitter_p9999_ns),
            ns(self.jitter_max_ns),
            self.sim_s,
            self.wall_s,
            if self.interrupted {
                " (interrupted)"
            } else {
                ""
            },
            self.fault
                .as_ref()
                .map_or(String::new(), |f| format!("\nFAULT: {f}")),
            self.state_hash,
        )
    }
}

/// Modes per rail field of the HIL plant unless `--modes` says otherwise: the 32-mode
/// plant runs the paper case at 10 kHz well inside real time.
pub const HIL_MODES: usize = 32;

/// The scenario's plant with step 1/H and `modes` modes per field.
fn build_plant(scenario: &str, step_hz: u64, modes: usize) -> Result<Box<dyn Plant>, HostError> {
    let mut s = Scenario::resolve(scenario)?.with("modes", &modes.to_string())?;
    s.params.step_s = 1.0 / step_hz as f64;
    Ok(s.build()?)
}

/// SIGINT and SIGTERM set the returned flag; the loops check it between steps.
fn stop_flag() -> Result<Arc<AtomicBool>, HostError> {
    let stop = Arc::new(AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register(sig, Arc::clone(&stop))
            .map_err(|source| HostError::Write(WriteError::named("<signal handler>", source)))?;
    }
    Ok(stop)
}

/// Runs `railslip hil` on SocketCAN (or, with `--no-bus`, on a bus of its own that no one
/// else is on): checks the configuration, applies the real-time settings, opens the
/// interface, builds the plant, runs, prints the statistics.
///
/// # Errors
///
/// A bad configuration or scenario, a real-time setting refused, a missing or down
/// interface, a bus failure; a simulation fault after the statistics are printed.
pub fn hil(args: &HilArgs, json: bool) -> Result<(), HostError> {
    let config = args.config();
    config.check()?;
    // NOTE: before anything is opened or written, and before the plant is built so that
    // its memory is locked and allocated from the loop's CPU.
    realtime::apply(&args.realtime.request())?;
    let stop = stop_flag()?;
    let report = match &args.iface {
        // NOTE: the interface first, so that a missing one fails before the plant is built.
        Some(iface) => {
            let bus = SocketCan::open(iface).map_err(HilError::from)?;
            let plant = build_plant(&args.scenario, args.step_hz, args.modes)?;
            hil::run(&config, plant, bus, &stop)?
        }
        None => {
            let bus = LocalBus::new().end();
            let plant = build_plant(&args.scenario, args.step_hz, args.modes)?;
            hil::run(&config, plant, bus, &stop)?
        }
    };
    emit(&report, json)?;
    match report.fault {
        Some(f) => Err(HilError::Fault(f).into()),
        None => Ok(()),
    }
}

/// Arguments of `railslip rig`.
#[derive(Debug, Clone, Args)]
pub struct RigArgs {
    /// CAN interface.
    #[arg(long)]
    pub iface: String,
    /// SYNC frames to send.
    #[arg(long)]
    pub syncs: u64,
    /// `MU_S,MU_K@K`: send CMD_FRICTION after the answer to SYNC K (acts from period K+1).
    #[arg(long, value_parser = parse_friction)]
    pub set_friction: Option<FrictionAt>,
    /// Write the answer frames as JSON lines.
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// Longest wait for the plant's first STATUS, s.
    #[arg(long, default_value_t = 120.0, allow_hyphen_values = true)]
    pub wait_s: f64,
    /// Longest wait for one period's answer, s.
    #[arg(long, default_value_t = 30.0, allow_hyphen_values = true)]
    pub answer_timeout_s: f64,
    /// Send CAN FD frames.
    #[arg(long)]
    pub fd: bool,
    /// Expect the sixteen point frames in every answer (the plant runs with --points).
    #[arg(long)]
    pub points: bool,
}

fn parse_friction(text: &str) -> Result<FrictionAt, String> {
    let bad = || format!("`{text}` is not MU_S,MU_K@SYNC_K (e.g. 0.2,0.15@100)");
    let (mus, k) = text.split_once('@').ok_or_else(bad)?;
    let (s, kin) = mus.split_once(',').ok_or_else(bad)?;
    let mu_s: f64 = s.trim().parse().map_err(|_| bad())?;
    let mu_k: f64 = kin.trim().parse().map_err(|_| bad())?;
    let after_sync: u64 = k.trim().parse().map_err(|_| bad())?;
    railslip_core::sim::Command::friction(mu_s, mu_k).map_err(|e| e.to_string())?;
    let ok = |v: f64| (0.01..=1.0).contains(&v);
    if !ok(mu_s) || !ok(mu_k) {
        return Err(format!("`{text}`: CMD_FRICTION carries 0.01 ≤ μ ≤ 1"));
    }
    Ok(FrictionAt {
        mu_s,
        mu_k,
        after_sync,
    })
}

impl Report for RigReport {
    fn human(&self) -> String {
        format!(
            "railslip rig: {} syncs answered, {} frames ({} contact, {} point), {} missing, {} duplicated, \
             {} counter errors\nplant: step {}, bad frames {}, overruns {}{}\n\
             heartbeats {}, foreign frames {}, decode errors {}, commands sent {}\n",
            self.syncs,
            self.frames_received,
            self.contact_frames,
            self.point_frames,
            self.missing_frames,
            self.duplicate_frames,
            self.counter_errors,
            self.last_step,
            self.plant_bad_frames,
            self.plant_overruns,
            if self.plant_fault { ", FAULT" } else { "" },
            self.heartbeats,
            self.foreign_frames,
            self.decode_errors,
            self.commands_sent,
        )
    }
}

/// Runs `railslip rig`.
///
/// # Errors
///
/// A missing or down interface, a plant that does not answer, a fault, or (after the
/// report is printed) missing or out-of-order frames.
pub fn rig(args: &RigArgs, json: bool) -> Result<(), HostError> {
    let config = RigConfig {
        iface: args.iface.clone(),
        syncs: args.syncs,
        set_friction: args.set_friction,
        wait_s: args.wait_s,
        answer_timeout_s: args.answer_timeout_s,
        format: if args.fd {
            Format::Fd { brs: true }
        } else {
            Format::Classic
        },
        points: args.points,
    };
    let bus = SocketCan::open(&args.iface).map_err(RigError::from)?;
    let recorder = args
        .record
        .as_deref()
        .map(Recorder::create)
        .transpose()
        .map_err(RigError::from)?;
    let stop = stop_flag()?;
    let report = rig::run(&config, bus, recorder, &stop)?;
    emit(&report, json)?;
    if report.complete() {
        Ok(())
    } else {
        Err(RigError::Protocol(format!(
            "{} contact frames missing, {} duplicated, {} counter errors",
            report.missing_frames, report.duplicate_frames, report.counter_errors
        ))
        .into())
    }
}

//! The HIL plant: the simulation on a CAN bus, streaming contact forces (per wheel, and
//! with `points` per contact point) and taking commands.
//!
//! - [`run`]: the plant over any [`Transport`], in one of two modes:
//!   - real time ([`realtime`]): steps paced to absolute deadlines at H Hz, contact frames
//!     at P Hz (every H/P steps), overruns and wake-up jitter counted;
//!   - lockstep ([`lockstep`]): each `SYNC` from the rig advances one publish period, and
//!     the plant answers with that period's frames, so the stream is reproducible.
//! - [`session`]: what both modes share: commands in between steps, bad frames counted,
//!   publishing with retry of a full transmit queue.
//! - [`crate::io::frame_log::Recorder`] logs the frames (`--record`).
//! - [`pacing`]: the monotonic clock, absolute-deadline sleep and the jitter histogram.
//! - [`command_latency`]: from a `CMD_FRICTION` taken in to the first contact frame that
//!   reflects it.
//!
//! The rehearsal peer on the other side of the bus is [`crate::rig`]; the codec, the DBC and
//! the transports are in [`railslip_can`]. The wall clock lives only here and in the rig
//! (the core never reads one).

pub mod command_latency;
mod error;
pub mod lockstep;
pub mod pacing;
pub mod realtime;
pub mod session;

use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

use railslip_can::Format;
use railslip_can::Transport;
use railslip_can::busload::{self, BusConfig, BusLoad, LOAD_LIMIT};
use serde::Serialize;

pub use self::command_latency::CommandLatency;
pub use self::error::HilError;
use self::session::Session;
use crate::io::frame_log::Recorder;
use crate::plant::Plant;
use crate::realtime::{self as rt, Granted};

/// Default CAN FD data-phase bit rate, bit/s (a common 500 k / 2 M configuration).
pub const DEFAULT_FD_DATA_BITRATE: f64 = 2_000_000.0;

/// How the plant runs. See the module docs.
#[derive(Debug, Clone)]
pub struct HilConfig {
    /// Interface name, for messages.
    pub iface: String,
    /// Scenario name, for the report.
    pub scenario: String,
    /// Steps per second, H (the simulation's step is 1/H).
    pub step_hz: u64,
    /// Contact-frame publish rate, P; H must be a multiple of it.
    pub publish_hz: u64,
    /// `--steps N`: simulation steps to run.
    pub steps: Option<u64>,
    /// `--duration S`: seconds (wall clock in real time, simulated in lockstep).
    pub duration_s: Option<f64>,
    /// Lockstep instead of real time.
    pub lockstep: bool,
    /// Nominal bit rate for the bus-load check, bit/s.
    pub bitrate: f64,
    /// Send CAN FD frames (bit-rate switching) with this data bit rate, bit/s.
    pub fd_data_bitrate: Option<f64>,
    /// Run even above [`LOAD_LIMIT`].
    pub force_bus_load: bool,
    /// `--points`: also publish the sixteen `POINT_Wn_*` frames every tick. Off by default,
    /// since they triple the frames per tick (and the bus load) of a configuration.
    pub points: bool,
    /// `--record FILE.jsonl`.
    pub record: Option<PathBuf>,
}

/// When a run ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Limit {
    /// After this many simulation steps.
    Steps(u64),
    /// After this many loop ticks (real-time `--duration`: wall-clock steps).
    Ticks(u64),
    /// On SIGINT only.
    Unbounded,
}

impl Limit {
    /// Whether the run is over after `ticks` loop ticks and `steps` simulation steps.
    pub fn reached(self, ticks: u64, steps: u64) -> bool {
        match self {
            Self::Steps(n) => steps >= n,
            Self::Ticks(n) => ticks >= n,
            Self::Unbounded => false,
        }
    }
}

impl HilConfig {
    /// The frame format on the bus.
    pub fn format(&self) -> Format {
        match self.fd_data_bitrate {
            Some(_) => Format::Fd { brs: true },
            None => Format::Classic,
        }
    }

    /// Steps per publish tick, H/P.
    ///
    /// # Errors
    ///
    /// [`HilError::Config`] unless 0 < P ≤ H and P divides H.
    pub fn decimation(&self) -> Result<u64, HilError> {
        let (h, p) = (self.step_hz, self.publish_hz);
        if h == 0 || p == 0 || p > h || !h.is_multiple_of(p) {
            return Err(HilError::Config(format!(
                "--step-hz {h} must be a positive multiple of --publish-hz {p}"
            )));
        }
        Ok(h / p)
    }

    /// The bus load of this configuration.
    pub fn bus_load(&self) -> BusLoad {
        busload::load(&BusConfig {
            bitrate: self.bitrate,
            fd_data_bitrate: self.fd_data_bitrate,
            publish_hz: self.publish_hz as f64,
            lockstep: self.lockstep,
            points: self.points,
        })
    }

    /// When the run ends.
    ///
    /// # Errors
    ///
    /// [`HilError::Config`] for both `--steps` and `--duration`, a negative duration, or in
    /// lockstep a step count that is not a whole number of publish periods.
    pub fn limit(&self) -> Result<Limit, HilError> {
        let d = self.decimation()?;
        let steps = match (self.steps, self.duration_s) {
            (Some(_), Some(_)) => {
                return Err(HilError::Config(
                    "give --steps or --duration, not both".into(),
                ));
            }
            (Some(n), None) => Some(n),
            (None, Some(s)) if s.is_finite() && s > 0.0 => {
                let n = (s * self.step_hz as f64).round() as u64;
                if !self.lockstep {
                    return Ok(Limit::Ticks(n));
                }
                Some(n)
            }
            (None, Some(s)) => {
                return Err(HilError::Config(format!(
                    "--duration {} must be positive",
                    crate::show::num(s)
                )));
            }
            (None, None) => None,
        };
        match steps {
            Some(n) if self.lockstep && !n.is_multiple_of(d) => Err(HilError::Config(format!(
                "lockstep runs whole publish periods: {n} steps is not a multiple of H/P = {d}"
            ))),
            Some(n) => Ok(Limit::Steps(n)),
            None => Ok(Limit::Unbounded),
        }
    }

    /// Checks rates, limit and bus load before anything opens.
    ///
    /// # Errors
    ///
    /// [`HilError::Config`], or [`HilError::BusLoad`] above [`LOAD_LIMIT`] without
    /// `force_bus_load`.
    pub fn check(&self) -> Result<(), HilError> {
        self.limit()?;
        let rates = [
            ("--bitrate", Some(self.bitrate)),
            ("--data-bitrate", self.fd_data_bitrate),
        ];
        for (name, rate) in rates {
            if let Some(v) = rate
                && !(v.is_finite() && v > 0.0)
            {
                return Err(HilError::Config(format!(
                    "{name} {} must be positive",
                    crate::show::num(v)
                )));
            }
        }
        let load = self.bus_load().load_fraction;
        if load > LOAD_LIMIT && !self.force_bus_load {
            return Err(HilError::BusLoad {
                load,
                limit: LOAD_LIMIT,
                bitrate: self.bitrate,
                publish_hz: self.publish_hz as f64,
            });
        }
        Ok(())
    }
}

/// What `railslip hil` prints on exit.
#[derive(Debug, Clone, Serialize)]
pub struct HilReport {
    /// `real-time` or `lockstep`.
    pub mode: &'static str,
    /// The interface.
    pub iface: String,
    /// The scenario.
    pub scenario: String,
    /// Steps per second, Hz.
    pub step_hz: u64,
    /// Publish rate, Hz.
    pub publish_hz: u64,
    /// Simulation steps that advanced the state.
    pub steps: u64,
    /// Publish ticks.
    pub publish_ticks: u64,
    /// Frames sent.
    pub frames_sent: u64,
    /// Steps that ended after their next deadline (real time).
    pub overruns: u64,
    /// Contact and point frames sent after the end of their step's period (real time).
    pub late_frames: u64,
    /// Frames rejected.
    pub bad_frames: u64,
    /// Commands and control actions carried out.
    pub commands_applied: u64,
    /// `SYNC` frames taken.
    pub syncs: u64,
    /// Full-queue answers retried.
    pub tx_retries: u64,
    /// Frames dropped after the last retry.
    pub frames_dropped: u64,
    /// Contact and point frames with a saturated value.
    pub clipped_frames: u64,
    /// Median wake-up lateness, ns (real time only).
    pub jitter_p50_ns: Option<u64>,
    /// 99th percentile of the lateness, ns.
    pub jitter_p99_ns: Option<u64>,
    /// 99.99th percentile of the lateness, ns.
    pub jitter_p9999_ns: Option<u64>,
    /// Largest lateness, ns.
    pub jitter_max_ns: Option<u64>,
    /// Simulated time, s.
    pub sim_s: f64,
    /// Wall time of the loop, s.
    pub wall_s: f64,
    /// Bus load of the configuration at worst-case stuffing.
    pub bus_load_fraction: f64,
    /// JSON lines written by `--record`.
    pub recorded_frames: Option<u64>,
    /// From a `CMD_FRICTION` taken in to the first contact frame reflecting it.
    pub command_latency: CommandLatency,
    /// The real-time settings in force for the loop's thread; null where not in force.
    pub granted: Granted,
    /// Ended by SIGINT.
    pub interrupted: bool,
    /// The simulation's fault, if it diverged.
    pub fault: Option<String>,
    /// FNV-1a hash of the final state, hex.
    pub state_hash: String,
}

/// Runs the plant on `bus` until the configured limit, `stop` (SIGINT), or a fault.
///
/// # Errors
///
/// A bad configuration, a recorder that cannot be created, or a bus failure. A simulation
/// fault is not an error here: it is in the report (`fault`), after `STATUS` with `fault`
/// set went out.
pub fn run<T: Transport>(
    config: &HilConfig,
    plant: Box<dyn Plant>,
    bus: T,
    stop: &AtomicBool,
) -> Result<HilReport, HilError> {
    config.check()?;
    let decimation = config.decimation()?;
    let limit = config.limit()?;
    let mut session = Session::new(plant, bus, &config.iface, config.format());
    session.publish_points(config.points);
    if let Some(path) = &config.record {
        session.record_to(Recorder::create(path)?);
    }
    let granted = rt::in_force();
    let t0 = pacing::now_ns();
    let outcome = if config.lockstep {
        lockstep::run(&mut session, decimation, limit, stop).map(|()| None)
    } else {
        realtime::run(&mut session, config.step_hz, decimation, limit, stop).map(Some)
    };
    let (jitter, fault) = match outcome {
        Ok(j) => (j, None),
        Err(HilError::Fault(m)) => (None, Some(m)),
        Err(e) => return Err(e),
    };
    if fault.is_none() {
        session.stop();
        session.send_status(true)?;
    }
    let wall_s = (pacing::now_ns() - t0) as f64 / 1e9;
    let session::Finished {
        counters: c,
        recorded,
        plant,
        command_latency,
    } = session.finish()?;
    let q = |p: f64| jitter.as_ref().and_then(|j| j.quantile_ns(p));
    Ok(HilReport {
        mode: if config.lockstep {
            "lockstep"
        } else {
            "real-time"
        },
        iface: config.iface.clone(),
        scenario: config.scenario.clone(),
        step_hz: config.step_hz,
        publish_hz: config.publish_hz,
        steps: c.steps,
        publish_ticks: c.publish_ticks,
        frames_sent: c.frames_sent,
        overruns: c.overruns,
        late_frames: c.late_frames,
        bad_frames: c.bad_frames,
        commands_applied: c.commands_applied,
        syncs: c.syncs,
        tx_retries: c.tx_retries,
        frames_dropped: c.frames_dropped,
        clipped_frames: c.clipped_frames,
        jitter_p50_ns: q(0.5),
        jitter_p99_ns: q(0.99),
        jitter_p9999_ns: q(0.9999),
        jitter_max_ns: jitter.as_ref().and_then(pacing::Jitter::max_ns),
        sim_s: plant.output().time_s,
        wall_s,
        bus_load_fraction: config.bus_load().load_fraction,
        recorded_frames: recorded,
        command_latency,
        granted,
        interrupted: stop.load(std::sync::atomic::Ordering::Relaxed),
        fault,
        state_hash: format!("{:016x}", plant.state_hash()),
    })
}

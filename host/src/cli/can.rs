//! `railslip dbc`, `railslip busload` and `railslip decode`: the protocol's description,
//! its cost on the bus, and reading captures of it.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;
use railslip_can::busload::{self, BusConfig, LOAD_LIMIT};
use serde::Serialize;

use super::output::{Report, emit};
use crate::HostError;
use crate::hil::DEFAULT_FD_DATA_BITRATE;
use crate::io::WriteError;
use crate::io::candump::CanLogError;
use crate::io::candump::{self, DecodeReport};

/// Prints the DBC (`can/railslip.dbc`).
pub fn dbc() -> Result<(), HostError> {
    let mut out = std::io::stdout().lock();
    out.write_all(railslip_can::dbc::text().as_bytes())
        .map_err(|source| HostError::Write(WriteError::named("<stdout>", source)))
}

/// Arguments of `railslip busload`.
#[derive(Debug, Clone, Args)]
pub struct BusloadArgs {
    /// Nominal (arbitration) bit rate, bit/s.
    #[arg(long, default_value_t = 500_000.0, allow_hyphen_values = true)]
    pub bitrate: f64,
    /// Contact frames published per second (all eight wheels), Hz.
    #[arg(long, allow_hyphen_values = true)]
    pub publish_hz: f64,
    /// CAN FD with bit-rate switching.
    #[arg(long)]
    pub fd: bool,
    /// CAN FD data-phase bit rate, bit/s.
    #[arg(long, default_value_t = DEFAULT_FD_DATA_BITRATE, allow_hyphen_values = true)]
    pub data_bitrate: f64,
    /// Count a lockstep rig's SYNC and the STATUS answering it every period.
    #[arg(long)]
    pub lockstep: bool,
    /// Count the sixteen point frames per period (`railslip hil --points`).
    #[arg(long)]
    pub points: bool,
}

/// `railslip busload`.
#[derive(Debug, Clone, Serialize)]
pub struct BusloadReport {
    /// Fraction of the bus the frames occupy at worst-case bit stuffing.
    pub load_fraction: f64,
    /// The limit `railslip hil` enforces.
    pub limit: f64,
    /// Whether the load is within it.
    pub fits: bool,
    /// Frames per second.
    pub frames_per_s: f64,
    /// Worst-case time of one contact frame, s.
    pub contact_frame_s: f64,
    /// Nominal bit rate, bit/s.
    pub bitrate: f64,
    /// CAN FD data bit rate, bit/s (null for classic).
    pub data_bitrate: Option<f64>,
    /// Publish rate, Hz.
    pub publish_hz: f64,
}

impl Report for BusloadReport {
    fn human(&self) -> String {
        format!(
            "bus load {:.1} % ({} the {:.0} % limit) at {} bit/s{}, {} Hz publish\n\
             {:.0} frames/s, {:.1} µs per contact frame at worst-case stuffing\n",
            100.0 * self.load_fraction,
            if self.fits { "within" } else { "ABOVE" },
            100.0 * self.limit,
            self.bitrate,
            self.data_bitrate
                .map_or(String::new(), |d| format!(" (FD, data {d} bit/s)")),
            self.publish_hz,
            self.frames_per_s,
            1e6 * self.contact_frame_s
        )
    }
}

/// Runs `railslip busload`.
///
/// # Errors
///
/// [`HostError::Usage`] for a non-positive rate.
pub fn busload(args: &BusloadArgs) -> Result<BusloadReport, HostError> {
    for (name, v) in [
        ("--bitrate", args.bitrate),
        ("--publish-hz", args.publish_hz),
        ("--data-bitrate", args.data_bitrate),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(HostError::Usage(format!(
                "{name} {} must be positive",
                crate::show::num(v)
            )));
        }
    }
    let data_bitrate = args.fd.then_some(args.data_bitrate);
    let l = busload::load(&BusConfig {
        bitrate: args.bitrate,
        fd_data_bitrate: data_bitrate,
        publish_hz: args.publish_hz,
        lockstep: args.lockstep,
        points: args.points,
    });
    Ok(BusloadReport {
        load_fraction: l.load_fraction,
        limit: LOAD_LIMIT,
        fits: l.load_fraction <= LOAD_LIMIT,
        frames_per_s: l.frames_per_s,
        contact_frame_s: l.contact_frame_s,
        bitrate: args.bitrate,
        data_bitrate,
        publish_hz: args.publish_hz,
    })
}

/// Arguments of `railslip decode`.
#[derive(Debug, Clone, Args)]
pub struct DecodeArgs {
    /// A `candump -L` log.
    pub log: PathBuf,
    /// Write the JSON lines here (default: stdout, and no report).
    #[arg(long)]
    pub jsonl: Option<PathBuf>,
}

impl Report for DecodeReport {
    fn human(&self) -> String {
        format!(
            "{}: {} records, {} railslip frames decoded, {} others skipped\n",
            self.log, self.records, self.decoded, self.skipped
        )
    }
}

/// Runs `railslip decode`: JSON lines to `--jsonl` (then the report on stdout) or to stdout.
///
/// # Errors
///
/// An unreadable log or a malformed line (with its number), or an output that cannot be
/// written.
pub fn decode(args: &DecodeArgs, json: bool) -> Result<(), HostError> {
    let frames = candump::read(&args.log)?;
    let report = |decoded, skipped| DecodeReport {
        log: args.log.display().to_string(),
        records: frames.len(),
        decoded,
        skipped,
    };
    match &args.jsonl {
        Some(path) => {
            let name = path.display().to_string();
            let file = std::fs::File::create(path).map_err(|source| CanLogError::Write {
                path: name.clone(),
                source,
            })?;
            let mut out = std::io::BufWriter::new(file);
            let (decoded, skipped) = candump::write_jsonl(&frames, &mut out, &name)?;
            out.flush()
                .map_err(|source| CanLogError::Write { path: name, source })?;
            emit(&report(decoded, skipped), json)
        }
        None => {
            let mut out = std::io::stdout().lock();
            candump::write_jsonl(&frames, &mut out, "<stdout>")?;
            Ok(())
        }
    }
}

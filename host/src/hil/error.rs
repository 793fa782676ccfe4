//! Errors of the HIL plant, the rig peer and the log decoder. Each names the interface,
//! file or setting, and the number that was wrong.

use railslip_can::transport::OpenError;

/// Why `railslip hil`, `railslip rig` or `railslip decode` failed.
#[derive(Debug, thiserror::Error)]
pub enum HilError {
    /// The interface is missing, down, not CAN, or the kernel has no SocketCAN.
    #[error("{0}")]
    Open(#[from] OpenError),
    /// The configured frames need more of the bus than the limit allows.
    #[error(
        "bus load {load:.3} at {bitrate} bit/s and {publish_hz} Hz is above the limit {limit}: lower --publish-hz, raise --bitrate, use --fd, or pass --force-bus-load"
    )]
    BusLoad {
        /// The computed load fraction.
        load: f64,
        /// The limit.
        limit: f64,
        /// The nominal bit rate, bit/s.
        bitrate: f64,
        /// The publish rate, Hz.
        publish_hz: f64,
    },
    /// Step rate, publish rate, step count or duration that do not fit together.
    #[error("{0}")]
    Config(String),
    /// The bus failed while running.
    #[error("CAN interface {iface}: {message}")]
    Bus {
        /// The interface.
        iface: String,
        /// What failed.
        message: String,
    },
    /// The simulation diverged; the plant sent `STATUS` with `fault` set.
    #[error("the simulation faulted: {0}")]
    Fault(String),
    /// The peer did not answer in time.
    #[error("timed out after {seconds} s waiting for {what}")]
    Timeout {
        /// What was awaited.
        what: String,
        /// The timeout, s.
        seconds: f64,
    },
    /// The peer's frames broke the protocol (missing frames, counters out of order).
    #[error("{0}")]
    Protocol(String),
    /// A candump log line that cannot be read.
    #[error("{path}:{line}: {message}")]
    Log {
        /// The log file.
        path: String,
        /// 1-based line number.
        line: usize,
        /// What is wrong with it.
        message: String,
    },
    /// A candump log could not be read (missing, a directory, no permission).
    #[error("cannot read candump log {path}: {source}")]
    LogRead {
        /// The log file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    File {
        /// The file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
}

impl HilError {
    /// 2 for a bad configuration or input (interface, rates, bus load, log syntax), 1 for
    /// failures while running.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Open(_)
            | Self::BusLoad { .. }
            | Self::Config(_)
            | Self::Log { .. }
            | Self::LogRead { .. } => 2,
            Self::Bus { .. }
            | Self::Fault(_)
            | Self::Timeout { .. }
            | Self::Protocol(_)
            | Self::File { .. } => 1,
        }
    }
}

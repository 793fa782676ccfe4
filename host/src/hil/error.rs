//! Errors of the HIL plant. Each names the interface, file or setting, and the number that
//! was wrong.

use railslip_can::transport::OpenError;

use crate::io::frame_log::FrameLogError;

/// Why `railslip hil` failed.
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
    /// The frame log (`--record`) could not be written.
    #[error(transparent)]
    FrameLog(#[from] FrameLogError),
}

impl HilError {
    /// 2 for a bad configuration (interface, rates, bus load), 1 for failures while
    /// running.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Open(_) | Self::BusLoad { .. } | Self::Config(_) => 2,
            Self::Bus { .. } | Self::Fault(_) | Self::FrameLog(_) => 1,
        }
    }
}

//! Errors of the rig peer. Each names the interface or the file, and what was awaited or
//! wrong.

use railslip_can::transport::OpenError;

use crate::io::frame_log::FrameLogError;

/// Why `railslip rig` failed.
#[derive(Debug, thiserror::Error)]
pub enum RigError {
    /// The interface is missing, down, not CAN, or the kernel has no SocketCAN.
    #[error("{0}")]
    Open(#[from] OpenError),
    /// The bus failed while running.
    #[error("CAN interface {iface}: {message}")]
    Bus {
        /// The interface.
        iface: String,
        /// What failed.
        message: String,
    },
    /// The plant reported a fault (`STATUS` with `fault` set).
    #[error("the simulation faulted: {0}")]
    Fault(String),
    /// The plant did not answer in time.
    #[error("timed out after {seconds} s waiting for {what}")]
    Timeout {
        /// What was awaited.
        what: String,
        /// The timeout, s.
        seconds: f64,
    },
    /// The plant's frames broke the protocol (missing frames, counters out of order).
    #[error("{0}")]
    Protocol(String),
    /// The frame log (`--record`) could not be written.
    #[error(transparent)]
    FrameLog(#[from] FrameLogError),
}

impl RigError {
    /// 2 for an interface that cannot be opened (bad input), 1 for failures while running.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Open(_) => 2,
            Self::Bus { .. }
            | Self::Fault(_)
            | Self::Timeout { .. }
            | Self::Protocol(_)
            | Self::FrameLog(_) => 1,
        }
    }
}

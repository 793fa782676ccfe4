//! Linux SocketCAN (`std`): a raw CAN socket in FD mode, so it sends and receives classic
//! and CAN FD frames, non-blocking.
//!
//! Opening checks the interface first, through `/sys/class/net/IFACE`, so that each way of
//! failing has its own error: no such interface, not a CAN interface, down, or a kernel
//! without SocketCAN at all (`EAFNOSUPPORT`, as on the build machines; see
//! `scripts/vcan-vm`). A full transmit queue (`ENOBUFS`, or `EAGAIN` on the non-blocking
//! socket) is [`SendError::QueueFull`], which the HIL loop retries.

use std::io;
use std::os::fd::AsFd;
use std::path::Path;

use socketcan::id::FdFlags;
use socketcan::{
    CanAnyFrame, CanDataFrame, CanFdFrame, CanFdSocket, CanRemoteFrame, EmbeddedFrame, ExtendedId,
    Id, Socket, StandardId as ScStandardId,
};

use super::{SendError, Transport};
use crate::frame::{Format, Frame, FrameId, StandardId};

/// `ARPHRD_CAN` (linux/if_arp.h): the link type of CAN interfaces.
const ARPHRD_CAN: u32 = 280;
/// `IFF_UP` (linux/if.h).
const IFF_UP: u32 = 0x1;

/// Why an interface could not be opened.
#[derive(Debug)]
pub enum OpenError {
    /// No interface of that name.
    NoSuchInterface {
        /// The interface name.
        iface: String,
    },
    /// The interface exists but is not CAN.
    NotCan {
        /// The interface name.
        iface: String,
        /// Its ARPHRD link type.
        link_type: u32,
    },
    /// The interface is down.
    Down {
        /// The interface name.
        iface: String,
    },
    /// The kernel has no SocketCAN.
    NoKernelSupport,
    /// Any other failure to open the socket.
    Io {
        /// The interface name.
        iface: String,
        /// The error.
        source: io::Error,
    },
}

impl std::fmt::Display for OpenError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoSuchInterface { iface } => write!(
                f,
                "CAN interface {iface} does not exist (create a virtual one with `ip link add dev {iface} type vcan`, or run under scripts/vcan-vm)"
            ),
            Self::NotCan { iface, link_type } => {
                write!(f, "{iface} is not a CAN interface (link type {link_type}, CAN is 280)")
            }
            Self::Down { iface } => write!(
                f,
                "CAN interface {iface} is down (bring it up with `ip link set {iface} up`; a real controller also needs `type can bitrate B`)"
            ),
            Self::NoKernelSupport => f.write_str(
                "this kernel has no SocketCAN support (CONFIG_CAN): run under scripts/vcan-vm, which boots a kernel that has it",
            ),
            Self::Io { iface, source } => write!(f, "cannot open CAN interface {iface}: {source}"),
        }
    }
}

impl std::error::Error for OpenError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// A non-blocking SocketCAN socket on one interface.
#[derive(Debug)]
pub struct SocketCan {
    socket: CanFdSocket,
    iface: String,
}

impl SocketCan {
    /// Opens `iface` (e.g. `vcan0`, `can0`) for classic and FD frames, non-blocking.
    ///
    /// # Errors
    ///
    /// [`OpenError`] saying which of the checks failed.
    pub fn open(iface: &str) -> Result<Self, OpenError> {
        check_interface(iface)?;
        let socket = CanFdSocket::open(iface).map_err(|source| match source.raw_os_error() {
            // EAFNOSUPPORT: the kernel has no PF_CAN.
            Some(97) => OpenError::NoKernelSupport,
            _ => OpenError::Io {
                iface: iface.to_owned(),
                source,
            },
        })?;
        socket
            .set_nonblocking(true)
            .map_err(|source| OpenError::Io {
                iface: iface.to_owned(),
                source,
            })?;
        Ok(Self {
            socket,
            iface: iface.to_owned(),
        })
    }

    /// The interface name.
    pub fn iface(&self) -> &str {
        &self.iface
    }
}

fn check_interface(iface: &str) -> Result<(), OpenError> {
    let dir = Path::new("/sys/class/net").join(iface);
    if iface.is_empty() || iface.contains('/') || !dir.exists() {
        return Err(OpenError::NoSuchInterface {
            iface: iface.to_owned(),
        });
    }
    let read = |file: &str| -> Option<u32> {
        let text = std::fs::read_to_string(dir.join(file)).ok()?;
        let t = text.trim();
        match t.strip_prefix("0x") {
            Some(hex) => u32::from_str_radix(hex, 16).ok(),
            None => t.parse().ok(),
        }
    };
    if let Some(link_type) = read("type")
        && link_type != ARPHRD_CAN
    {
        return Err(OpenError::NotCan {
            iface: iface.to_owned(),
            link_type,
        });
    }
    if let Some(flags) = read("flags")
        && flags & IFF_UP == 0
    {
        return Err(OpenError::Down {
            iface: iface.to_owned(),
        });
    }
    Ok(())
}

fn to_socketcan_id(id: FrameId) -> Option<Id> {
    match id {
        FrameId::Standard(s) => ScStandardId::new(s.get()).map(Id::Standard),
        FrameId::Extended(e) => ExtendedId::new(e).map(Id::Extended),
    }
}

fn to_socketcan(frame: &Frame) -> Option<CanAnyFrame> {
    let id = to_socketcan_id(frame.id())?;
    Some(match frame.format() {
        Format::Classic => CanAnyFrame::Normal(CanDataFrame::new(id, frame.data())?),
        Format::Remote => CanAnyFrame::Remote(CanRemoteFrame::new_remote(id, frame.len())?),
        Format::Fd { brs } => {
            let flags = if brs { FdFlags::BRS } else { FdFlags::empty() };
            CanAnyFrame::Fd(CanFdFrame::with_flags(id, frame.data(), flags)?)
        }
    })
}

fn from_socketcan_id(id: Id) -> FrameId {
    match id {
        Id::Standard(s) => match StandardId::new(s.as_raw()) {
            Some(s) => FrameId::Standard(s),
            None => FrameId::Extended(u32::from(s.as_raw())),
        },
        Id::Extended(e) => FrameId::Extended(e.as_raw()),
    }
}

/// Our frame for a received one; `None` for error frames (not requested, so not expected).
fn from_socketcan(frame: &CanAnyFrame) -> Option<Frame> {
    let id = from_socketcan_id(frame.id());
    match frame {
        CanAnyFrame::Normal(f) => Frame::new(id, Format::Classic, f.data()).ok(),
        CanAnyFrame::Remote(f) => Frame::remote(id, f.dlc() as u8).ok(),
        CanAnyFrame::Fd(f) => Frame::new(id, Format::Fd { brs: f.is_brs() }, f.data()).ok(),
        CanAnyFrame::Error(_) => None,
    }
}

fn queue_full(e: &io::Error) -> bool {
    // ENOBUFS (105): the interface's transmit queue is full.
    e.kind() == io::ErrorKind::WouldBlock || e.raw_os_error() == Some(105)
}

impl Transport for SocketCan {
    type Error = io::Error;

    fn send(&mut self, frame: &Frame) -> Result<(), SendError<io::Error>> {
        let f = to_socketcan(frame).ok_or_else(|| {
            SendError::Other(io::Error::new(
                io::ErrorKind::InvalidInput,
                "frame not representable",
            ))
        })?;
        self.socket.write_frame(&f).map_err(|e| {
            if queue_full(&e) {
                SendError::QueueFull
            } else {
                SendError::Other(e)
            }
        })
    }

    fn receive(&mut self) -> Result<Option<Frame>, io::Error> {
        loop {
            match self.socket.read_frame() {
                Ok(f) => match from_socketcan(&f) {
                    Some(frame) => return Ok(Some(frame)),
                    None => continue,
                },
                Err(e) if e.kind() == io::ErrorKind::WouldBlock => return Ok(None),
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            }
        }
    }

    fn receive_within(&mut self, timeout_us: u32) -> Result<Option<Frame>, io::Error> {
        if let Some(f) = self.receive()? {
            return Ok(Some(f));
        }
        let timeout_ms = timeout_us.div_ceil(1000).min(i32::MAX as u32) as i32;
        let mut fds = [nix::poll::PollFd::new(
            self.socket.as_fd(),
            nix::poll::PollFlags::POLLIN,
        )];
        let timeout =
            nix::poll::PollTimeout::try_from(timeout_ms).unwrap_or(nix::poll::PollTimeout::MAX);
        match nix::poll::poll(&mut fds, timeout) {
            Ok(0) => Ok(None),
            Ok(_) => self.receive(),
            Err(nix::errno::Errno::EINTR) => Ok(None),
            Err(e) => Err(io::Error::from(e)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::encode_sync;

    #[test]
    fn frames_convert_both_ways() {
        let frames = [
            encode_sync(7, Format::Classic),
            encode_sync(7, Format::Fd { brs: true }),
            Frame::remote(FrameId::Extended(0x1234_5678), 3).expect("remote"),
        ];
        for f in frames {
            let sc = to_socketcan(&f).expect("to socketcan");
            assert_eq!(from_socketcan(&sc), Some(f));
        }
    }

    #[test]
    fn missing_and_non_can_interfaces_are_named() {
        assert!(matches!(
            SocketCan::open("railslip-none0"),
            Err(OpenError::NoSuchInterface { .. })
        ));
        assert!(matches!(
            SocketCan::open("lo"),
            Err(OpenError::NotCan { link_type: 772, .. })
        ));
    }
}

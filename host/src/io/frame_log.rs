//! The JSON-lines form of railslip frames, shared by `hil --record`, `rig --record` and
//! `decode`: one object per frame,
//!
//! ```json
//! {"t_s":0.0125,"id":385,"name":"CONTACT_W1","signals":{"normal_force_n":130400.0,…},"data":"…"}
//! ```
//!
//! `t_s` is seconds since the first frame of the file (send time for `hil`, receive time for
//! `rig`, capture time for `decode`); `id` is the 11-bit identifier; `signals` are the
//! physical values exactly as a DBC decoder reads them from the frame's bytes (raw times
//! factor, plus offset; in DBC signal order; whole-number signals as integers); `data` is
//! the payload in hex, so byte-for-byte comparisons need no decoding.
//!
//! [`Recorder`] writes on its own thread: the real-time loop only hands it a frame and a
//! time through a bounded channel (preallocated; a full channel blocks, it never drops).

use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

use railslip_can::{Decoded, Frame, decode_signals};
use serde::Serialize;
use serde::ser::SerializeMap;

/// The frame log's file could not be created or written.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {source}")]
pub struct FrameLogError {
    /// The log file.
    pub path: String,
    /// The error.
    #[source]
    pub source: std::io::Error,
}

/// The signals of a decoded frame, serialised as a JSON object in signal order.
struct Signals(Decoded);

impl Serialize for Signals {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.message.signals.len()))?;
        for ((signal, value), (_, raw)) in self.0.values().zip(self.0.raw_values()) {
            if signal.is_integer() {
                map.serialize_entry(signal.name, &raw)?;
            } else {
                map.serialize_entry(signal.name, &value)?;
            }
        }
        map.end()
    }
}

#[derive(Serialize)]
struct Line<'a> {
    t_s: f64,
    id: u32,
    name: &'a str,
    signals: Signals,
    data: String,
}

/// The payload as lower-case hex.
pub fn hex(data: &[u8]) -> String {
    let mut s = String::with_capacity(2 * data.len());
    for b in data {
        let _ = write!(s, "{b:02x}");
    }
    s
}

/// The JSON line of `frame` at `t_s`, or `None` if it is not a railslip frame (unknown
/// identifier, wrong length, remote).
pub fn line(t_s: f64, frame: &Frame) -> Option<String> {
    let decoded = decode_signals(frame).ok()?;
    let l = Line {
        t_s,
        id: frame.id().raw(),
        name: decoded.message.name,
        signals: Signals(decoded),
        data: hex(frame.data()),
    };
    serde_json::to_string(&l).ok()
}

/// Frames in flight between the loop and the writer thread.
const CHANNEL_FRAMES: usize = 1 << 16;

/// A JSON-lines recorder on its own thread.
#[derive(Debug)]
pub struct Recorder {
    tx: Option<SyncSender<(u64, Frame)>>,
    writer: Option<JoinHandle<Result<u64, std::io::Error>>>,
    path: String,
    first_ns: Option<u64>,
}

impl Recorder {
    /// Creates (truncates) `path` and starts the writer.
    ///
    /// # Errors
    ///
    /// A [`FrameLogError`] when the file cannot be created.
    pub fn create(path: &Path) -> Result<Self, FrameLogError> {
        let file = File::create(path).map_err(|source| FrameLogError {
            path: path.display().to_string(),
            source,
        })?;
        let (tx, rx) = sync_channel(CHANNEL_FRAMES);
        let writer = std::thread::Builder::new()
            .name("railslip-record".into())
            .spawn(move || {
                // Off the plant's CPU and out of SCHED_FIFO, which it would inherit.
                crate::realtime::leave_plant_cpu();
                write_all(&rx, BufWriter::new(file))
            })
            .map_err(|source| FrameLogError {
                path: path.display().to_string(),
                source,
            })?;
        Ok(Self {
            tx: Some(tx),
            writer: Some(writer),
            path: path.display().to_string(),
            first_ns: None,
        })
    }

    /// Records `frame`, sent or received at `at_ns` (CLOCK_MONOTONIC).
    pub fn push(&mut self, at_ns: u64, frame: Frame) {
        let first = *self.first_ns.get_or_insert(at_ns);
        if let Some(tx) = &self.tx {
            // NOTE: fails only if the writer thread died (disk error); `finish` reports it.
            let _ = tx.send((at_ns.saturating_sub(first), frame));
        }
    }

    /// Flushes and closes the file; returns the lines written.
    ///
    /// # Errors
    ///
    /// A [`FrameLogError`] for a write error on the writer thread.
    pub fn finish(mut self) -> Result<u64, FrameLogError> {
        self.tx.take();
        let result = self.writer.take().map(JoinHandle::join);
        let err = |source| FrameLogError {
            path: self.path.clone(),
            source,
        };
        match result {
            Some(Ok(Ok(n))) => Ok(n),
            Some(Ok(Err(e))) => Err(err(e)),
            Some(Err(_)) => Err(err(std::io::Error::other("recorder thread panicked"))),
            None => Ok(0),
        }
    }
}

fn write_all(rx: &Receiver<(u64, Frame)>, mut out: BufWriter<File>) -> Result<u64, std::io::Error> {
    let mut n = 0;
    for (t_ns, frame) in rx {
        if let Some(l) = line(t_ns as f64 / 1e9, &frame) {
            writeln!(out, "{l}")?;
            n += 1;
        }
    }
    out.flush()?;
    Ok(n)
}

#[cfg(test)]
mod tests {
    use railslip_can::Format;
    use railslip_can::frame::{LastError, SimState, Status, encode_friction};

    use super::*;

    #[test]
    fn lines_carry_physical_values_in_signal_order() {
        let f = encode_friction(0.3, 0.22, Format::Classic);
        let l = line(0.5, &f).expect("line");
        assert_eq!(
            l,
            r#"{"t_s":0.5,"id":257,"name":"CMD_FRICTION","signals":{"mu_s":0.3,"mu_k":0.22},"data":"b80b9808"}"#
        );
        let s = Status {
            step: 42,
            overruns: 0,
            bad_frames: 1,
            last_error: LastError::UnknownId,
            fault: false,
            state: SimState::Running,
            heartbeat: true,
        };
        let l = line(0.0, &s.encode(Format::Classic)).expect("line");
        assert!(l.contains(r#""signals":{"step":42,"overruns":0,"bad_frames":1,"last_error":1,"fault":0,"sim_state":1,"heartbeat":1,"clipped":0}"#), "{l}");
    }
}

//! Snapshots: the evolving state of a [`Simulation`] as bytes in a caller's buffer, and
//! back. A run snapshotted after step k and restored continues bit for bit as the
//! uninterrupted run (tests/tests/determinism.rs).
//!
//! # Layout
//!
//! | bytes | field |
//! |---|---|
//! | 0..4 | [`MAGIC`] `b"RSNP"` |
//! | 4..6 | format version, u16 LE ([`FORMAT_VERSION`]) |
//! | 6..14 | configuration hash, u64 LE ([`Simulation::config_hash`]) |
//! | 14..18 | payload length n, u32 LE |
//! | 18..22 | CRC-32 (IEEE, [`Crc32`]) of bytes 0..18 and the payload, u32 LE |
//! | 22..22+n | payload: postcard of ([`State`], [`TrackState`], fault, [`StepOutput`]) |
//!
//! postcard writes every `f64` as its IEEE bits, little-endian, so a snapshot is exact and
//! the same on every architecture; integers are varints, so the length depends a little on
//! the state ([`Simulation::snapshot_len`]).
//!
//! # What is stored, and what is not
//!
//! Stored: the wagon's [`State`] (with the friction law, speed, pause and step counter that
//! commands change), the track's [`TrackState`], the fault, and the last output, so that
//! `output()` reads the same after a restore. Not stored: everything `new()` derives from
//! the configuration (matrices, static equilibrium, the reset state); the configuration
//! hash guarantees the restoring simulation derived the same. Between steps the track holds
//! no pending load, so none is stored; restore clears any that a faulted step left.
//!
//! # Restore is all or nothing
//!
//! [`Simulation::restore`] checks the header (length, magic, version, CRC), then the
//! configuration, decodes the whole payload into a temporary on the stack (about
//! 240·`MODES` + 3 KiB bytes), checks it, and only then writes it into the simulation. Any
//! failure returns a [`SnapshotError`] with the simulation unchanged.
//!
//! # Example
//!
//! ```no_run
//! # fn demo(sim: &mut railslip_core::sim::PaperSim) -> Result<(), railslip_core::sim::SnapshotError> {
//! let mut buf = [0u8; 16 * 1024];
//! let n = sim.snapshot(&mut buf)?;
//! let hash = sim.state_hash();
//! for _ in 0..100 {
//!     let _ = sim.step();
//! }
//! sim.restore(&buf[..n])?;
//! assert_eq!(sim.state_hash(), hash);
//! # Ok(()) }
//! ```

mod config_hash;
mod crc32;
mod error;
mod header;

pub use self::crc32::Crc32;
pub use self::error::SnapshotError;
pub use self::header::{CRC_OFFSET, FORMAT_VERSION, HEADER_LEN, Header, MAGIC, checksum};

use postcard::ser_flavors::Size;

use super::Simulation;
use super::error::StepError;
use super::output::StepOutput;
use super::state::State;
use crate::track::TrackState;

/// The payload as written: borrowed from the simulation.
type PayloadRef<'a, const MODES: usize> = (
    &'a State,
    &'a TrackState<MODES>,
    &'a Option<StepError>,
    &'a StepOutput,
);

/// The payload as read: owned, in the same order.
type Payload<const MODES: usize> = (State, TrackState<MODES>, Option<StepError>, StepOutput);

impl<const MODES: usize, const SUPPORTS: usize> Simulation<MODES, SUPPORTS> {
    /// Bytes [`Self::snapshot`] writes for the current state (header included).
    pub fn snapshot_len(&self) -> usize {
        // NOTE: the Size flavor and these Serialize impls have no error path; were there
        // one, a length of just the header makes `snapshot` report `BufferTooSmall`.
        HEADER_LEN + postcard::serialize_with_flavor(&self.payload(), Size::default()).unwrap_or(0)
    }

    /// Writes the state into `buf` (layout in the [module docs](self)) and returns the
    /// bytes written. Allocates nothing; the simulation is unchanged.
    ///
    /// # Errors
    ///
    /// [`SnapshotError::BufferTooSmall`] when `buf` is shorter than
    /// [`Self::snapshot_len`].
    pub fn snapshot(&self, buf: &mut [u8]) -> Result<usize, SnapshotError> {
        let needed = self.snapshot_len();
        let too_small = SnapshotError::BufferTooSmall {
            needed,
            available: buf.len(),
        };
        let (head, body) = buf.split_at_mut_checked(HEADER_LEN).ok_or(too_small)?;
        let head: &mut [u8; HEADER_LEN] = head.try_into().map_err(|_| too_small)?;
        let payload = postcard::to_slice(&self.payload(), body).map_err(|_| too_small)?;
        Header::write(head, self.config_hash(), payload);
        Ok(HEADER_LEN + payload.len())
    }

    /// Replaces the state with the one in `bytes`, written by [`Self::snapshot`] of a
    /// simulation of the same configuration. All or nothing (module docs).
    ///
    /// # Errors
    ///
    /// [`SnapshotError::Length`] (truncated or trailing bytes),
    /// [`SnapshotError::NotASnapshot`], [`SnapshotError::Version`],
    /// [`SnapshotError::Crc`] (a changed byte), [`SnapshotError::Config`] (another
    /// configuration), [`SnapshotError::Malformed`] or [`SnapshotError::Invalid`]; the
    /// simulation is then unchanged.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), SnapshotError> {
        let header = Header::read(bytes)?;
        let simulation = self.config_hash();
        if header.config_hash != simulation {
            return Err(SnapshotError::Config {
                snapshot: header.config_hash,
                simulation,
            });
        }
        let (payload, rest) = postcard::take_from_bytes::<Payload<MODES>>(&bytes[HEADER_LEN..])
            .map_err(|_| SnapshotError::Malformed)?;
        if !rest.is_empty() {
            return Err(SnapshotError::Malformed);
        }
        let (state, track, fault, output) = payload;
        check(&state)?;
        self.state = state;
        // NOTE: clears a load and predictor a faulted step may have left pending, as reset.
        self.track.reset();
        *self.track.state_mut() = track;
        self.fault = fault;
        self.output = output;
        Ok(())
    }

    fn payload(&self) -> PayloadRef<'_, MODES> {
        (&self.state, self.track.state(), &self.fault, &self.output)
    }
}

/// What `step()` relies on and only `new()` and `apply()` otherwise establish: a valid
/// friction law, and a step counter that can still count.
fn check(state: &State) -> Result<(), SnapshotError> {
    if state.law.validated().is_err() {
        return Err(SnapshotError::Invalid {
            what: "friction law",
        });
    }
    if state.step == u64::MAX {
        return Err(SnapshotError::Invalid {
            what: "step counter",
        });
    }
    Ok(())
}

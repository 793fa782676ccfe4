//! What both loops share: the plant, the bus, the counters, and the three things the plant
//! does with the bus: take a frame in (command, control, sync, or a bad frame), publish a
//! tick's contact frames (and, when on, its point frames), and send `STATUS`.
//!
//! Commands enter only here, between steps, so a step stays a pure function of the state
//! and the commands applied before it. A bad frame is counted, reported in `STATUS` and
//! changes nothing else.

use railslip_can::frame::{Control, Inbound, LastError, SimState, Status};
use railslip_can::{
    FRAMES_PER_TICK, Format, Frame, POINT_FRAMES_PER_TICK, SendError, Transport, decode, encode,
    encode_points,
};
use railslip_core::sim::CommandKind;

use super::HilError;
use super::command_latency::CommandLatency;
use super::pacing::{now_ns, sleep_until};
use crate::io::frame_log::Recorder;
use crate::plant::Plant;

/// Send attempts per frame while the transmit queue reports full.
pub const SEND_ATTEMPTS: u32 = 8;
/// First back-off after a full queue, ns; it doubles up to [`BACKOFF_MAX_NS`].
pub const BACKOFF_START_NS: u64 = 20_000;
/// Longest back-off, ns. Eight attempts wait at most ~3 ms in all.
pub const BACKOFF_MAX_NS: u64 = 1_000_000;

/// The counters a run reports.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counters {
    /// Simulation steps that advanced the state.
    pub steps: u64,
    /// Publish ticks (each sends the eight contact frames).
    pub publish_ticks: u64,
    /// Frames the bus accepted.
    pub frames_sent: u64,
    /// Frames given up after [`SEND_ATTEMPTS`] full-queue answers.
    pub frames_dropped: u64,
    /// Full-queue answers (`ENOBUFS`): each was retried after a back-off, or ended in a
    /// drop after the last attempt.
    pub tx_retries: u64,
    /// Contact and point frames in which a value saturated.
    pub clipped_frames: u64,
    /// Frames rejected: unknown id, wrong length, out of range, remote.
    pub bad_frames: u64,
    /// Commands and control actions carried out.
    pub commands_applied: u64,
    /// `SYNC` frames received.
    pub syncs: u64,
    /// Real-time steps that ended after their next deadline.
    pub overruns: u64,
    /// Contact and point frames sent after the end of their step's period (real time).
    pub late_frames: u64,
}

/// What is left of a session when it ends.
pub struct Finished {
    /// The final counters.
    pub counters: Counters,
    /// JSON lines the recorder wrote, if there was one.
    pub recorded: Option<u64>,
    /// The plant, in its final state.
    pub plant: Box<dyn Plant>,
    /// Latency of the `CMD_FRICTION` commands taken in.
    pub command_latency: CommandLatency,
}

/// The plant on a bus.
pub struct Session<T: Transport> {
    plant: Box<dyn Plant>,
    bus: T,
    iface: String,
    format: Format,
    points: bool,
    counters: Counters,
    last_error: LastError,
    state: SimState,
    snapshot: Vec<u8>,
    snapshot_len: Option<usize>,
    recorder: Option<Recorder>,
    frames: railslip_can::heapless::Vec<Frame, { FRAMES_PER_TICK + POINT_FRAMES_PER_TICK }>,
    last_status_ns: u64,
    command_latency: CommandLatency,
}

impl<T: Transport> Session<T> {
    /// A session of `plant` on `bus` (named `iface` in errors), sending `format` frames.
    pub fn new(plant: Box<dyn Plant>, bus: T, iface: &str, format: Format) -> Self {
        // NOTE: the snapshot buffer is allocated here, not when a rig asks for one.
        let snapshot = vec![0; 2 * plant.snapshot_len() + 1024];
        Self {
            plant,
            bus,
            iface: iface.to_owned(),
            format,
            points: false,
            counters: Counters::default(),
            last_error: LastError::None,
            state: SimState::Ready,
            snapshot,
            snapshot_len: None,
            recorder: None,
            frames: railslip_can::heapless::Vec::new(),
            last_status_ns: 0,
            command_latency: CommandLatency::default(),
        }
    }

    /// Publishes the sixteen point frames after the contact frames of every tick from now
    /// on (`railslip hil --points`).
    pub fn publish_points(&mut self, on: bool) {
        self.points = on;
    }

    /// Records every frame sent from now on.
    pub fn record_to(&mut self, recorder: Recorder) {
        self.recorder = Some(recorder);
    }

    /// The counters so far.
    pub fn counters(&self) -> &Counters {
        &self.counters
    }

    /// Counts one overrun.
    pub fn count_overrun(&mut self) {
        self.counters.overruns += 1;
    }

    /// Counts `n` frames sent after their step's period ended.
    pub fn count_late_frames(&mut self, n: u64) {
        self.counters.late_frames += n;
    }

    /// The command latency so far.
    pub fn command_latency(&self) -> &CommandLatency {
        &self.command_latency
    }

    /// The plant.
    pub fn plant(&self) -> &dyn Plant {
        self.plant.as_ref()
    }

    /// When the last `STATUS` went out, ns (CLOCK_MONOTONIC).
    pub fn last_status_ns(&self) -> u64 {
        self.last_status_ns
    }

    /// The bus (tests look into an in-memory one).
    pub fn bus_mut(&mut self) -> &mut T {
        &mut self.bus
    }

    /// The next received frame, waiting at most `timeout_us` µs.
    ///
    /// # Errors
    ///
    /// [`HilError::Bus`] when the bus fails.
    pub fn receive_within(&mut self, timeout_us: u32) -> Result<Option<Frame>, HilError> {
        self.bus
            .receive_within(timeout_us)
            .map_err(|e| self.bus_error(&e))
    }

    /// Ends the session: stops the recorder.
    ///
    /// # Errors
    ///
    /// The recorder's write error.
    pub fn finish(mut self) -> Result<Finished, HilError> {
        let recorded = self.recorder.take().map(Recorder::finish).transpose()?;
        Ok(Finished {
            counters: self.counters,
            recorded,
            plant: self.plant,
            command_latency: self.command_latency,
        })
    }

    /// Takes in one received frame. Returns the sequence number if it was a `SYNC`.
    pub fn take(&mut self, frame: &Frame) -> Option<u8> {
        match decode(frame) {
            Ok(Inbound::Sync { sequence }) => {
                self.counters.syncs += 1;
                Some(sequence)
            }
            Ok(Inbound::Command(c)) => {
                self.plant.apply(c);
                self.counters.commands_applied += 1;
                if matches!(c.kind(), CommandKind::Friction { .. }) {
                    self.command_latency.taken(now_ns(), self.counters.steps);
                }
                None
            }
            Ok(Inbound::Control(c)) => {
                self.control(c);
                None
            }
            Err(e) => {
                log_bad(&e);
                self.counters.bad_frames += 1;
                self.last_error = LastError::of(&e);
                None
            }
        }
    }

    /// Takes in every frame waiting on the bus (real-time mode: between two steps).
    /// `SYNC` frames mean nothing there and are ignored.
    ///
    /// # Errors
    ///
    /// [`HilError::Bus`] when the bus fails.
    pub fn drain(&mut self) -> Result<(), HilError> {
        while let Some(frame) = self.bus.receive().map_err(|e| self.bus_error(&e))? {
            self.take(&frame);
        }
        Ok(())
    }

    fn control(&mut self, c: Control) {
        match c {
            Control::Reset => self.plant.reset(),
            Control::Snapshot => {
                let mut taken = self.plant.snapshot(&mut self.snapshot);
                if taken.is_err() {
                    // The state outgrew the buffer (postcard varints): grow it, between
                    // steps, and take the snapshot again.
                    self.snapshot.resize(2 * self.plant.snapshot_len(), 0);
                    taken = self.plant.snapshot(&mut self.snapshot);
                }
                self.snapshot_len = taken.ok();
            }
            Control::Restore => {
                let Some(n) = self.snapshot_len else {
                    // Nothing kept yet: the action has no effect, as documented.
                    return;
                };
                // NOTE: the bytes came from this plant, so restore cannot reject them.
                let _ = self.plant.restore(&self.snapshot[..n]);
            }
            Control::Run | Control::Pause => {}
        }
        self.counters.commands_applied += 1;
    }

    /// One simulation step. A paused plant does not advance; that is observed from the
    /// step counter, which also follows resets and restores.
    ///
    /// # Errors
    ///
    /// [`HilError::Fault`] when the simulation diverged; `STATUS` with `fault` set has
    /// then been sent.
    pub fn step(&mut self, lockstep_answer: bool) -> Result<(), HilError> {
        let before = self.plant.output().step;
        match self.plant.step() {
            Ok(out) => {
                let advanced = out.step != before;
                self.counters.steps += u64::from(advanced);
                self.state = if advanced {
                    SimState::Running
                } else {
                    SimState::Paused
                };
                Ok(())
            }
            Err(e) => {
                self.state = SimState::Faulted;
                let message = e.to_string();
                self.send_status(!lockstep_answer)?;
                Err(HilError::Fault(message))
            }
        }
    }

    /// Sends the eight contact frames of the last step, then its sixteen point frames if
    /// they are on, all with the tick's counter.
    ///
    /// # Errors
    ///
    /// [`HilError::Bus`] when the bus fails other than by a full queue.
    pub fn publish(&mut self) -> Result<(), HilError> {
        self.frames.clear();
        let counter = (self.counters.publish_ticks % 16) as u8;
        // NOTE: `frames` is sized for a tick, so encode cannot run out of room.
        let out = self.plant.output();
        if let Ok(done) = encode(out, counter, self.format, &mut self.frames) {
            self.counters.clipped_frames += done.clipped as u64;
        }
        if self.points
            && let Ok(done) = encode_points(out, counter, self.format, &mut self.frames)
        {
            self.counters.clipped_frames += done.clipped as u64;
        }
        self.counters.publish_ticks += 1;
        for i in 0..self.frames.len() {
            let frame = self.frames[i];
            self.send(&frame)?;
            if i == 0 {
                self.command_latency
                    .contact_sent(now_ns(), self.counters.steps);
            }
        }
        Ok(())
    }

    /// Sends `STATUS`: `heartbeat` on the plant's own timer, else as a `SYNC` answer.
    ///
    /// # Errors
    ///
    /// As [`Session::publish`].
    pub fn send_status(&mut self, heartbeat: bool) -> Result<(), HilError> {
        let status = self.status(heartbeat);
        self.last_status_ns = now_ns();
        self.send(&status.encode(self.format))
    }

    /// Marks the run as ended (the final `STATUS` reports `stopped`).
    pub fn stop(&mut self) {
        if self.state != SimState::Faulted {
            self.state = SimState::Stopped;
        }
    }

    fn status(&self, heartbeat: bool) -> Status {
        Status {
            step: self.plant.output().step,
            overruns: self.counters.overruns,
            bad_frames: self.counters.bad_frames,
            last_error: self.last_error,
            fault: self.state == SimState::Faulted,
            state: self.state,
            heartbeat,
        }
    }

    /// Sends one frame, retrying a full queue with doubling back-off; after
    /// [`SEND_ATTEMPTS`] the frame is dropped and counted, never fatal.
    fn send(&mut self, frame: &Frame) -> Result<(), HilError> {
        let mut backoff = BACKOFF_START_NS;
        for attempt in 1..=SEND_ATTEMPTS {
            match self.bus.send(frame) {
                Ok(()) => {
                    self.counters.frames_sent += 1;
                    if let Some(r) = &mut self.recorder {
                        r.push(now_ns(), *frame);
                    }
                    return Ok(());
                }
                Err(SendError::QueueFull) => {
                    self.counters.tx_retries += 1;
                    if attempt < SEND_ATTEMPTS {
                        sleep_until(now_ns() + backoff);
                        backoff = (2 * backoff).min(BACKOFF_MAX_NS);
                    }
                }
                Err(SendError::Other(e)) => return Err(self.bus_error(&e)),
            }
        }
        self.counters.frames_dropped += 1;
        Ok(())
    }

    fn bus_error(&self, e: &impl std::fmt::Display) -> HilError {
        HilError::Bus {
            iface: self.iface.clone(),
            message: e.to_string(),
        }
    }
}

fn log_bad(e: &railslip_can::DecodeError) {
    // NOTE: stderr, one line per bad frame: a rig engineer wants to see them, and a flood
    // of them is itself the fault to find.
    eprintln!("railslip hil: bad frame: {e}");
}

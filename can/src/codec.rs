//! The codec entry points the plant uses every publish tick, and the generic decoder
//! a recorder or a log reader uses for any railslip frame. All of it is `no_std` and
//! allocation-free: frames go into a caller's [`heapless::Vec`].

use railslip_core::sim::StepOutput;
use railslip_core::wagon::dof::WheelId;

use crate::error::DecodeError;
use crate::frame::{
    CONTACT, Format, Frame, FrameId, Inbound, Message, POINT, Point, Signal, decode_inbound,
    encode_contact, encode_point, message_by_id,
};

/// Frames one publish tick produces: the eight contact frames, plus room for a `STATUS`.
pub const FRAMES_PER_TICK: usize = CONTACT.len() + 1;

/// Frames [`encode_points`] adds to a tick: two points of eight wheels.
pub const POINT_FRAMES_PER_TICK: usize = POINT.len();

/// What [`encode`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Encoded {
    /// Frames appended.
    pub frames: usize,
    /// Frames in which at least one value saturated (their `clipped` flag is set).
    pub clipped: usize,
}

/// The frames did not fit: the `Vec` had room for `capacity` more, `needed` were needed.
/// Nothing was appended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct CapacityError {
    /// Free slots in the `Vec`.
    pub capacity: usize,
    /// Slots needed.
    pub needed: usize,
}

impl core::fmt::Display for CapacityError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "frame buffer has room for {} frames, {} needed",
            self.capacity, self.needed
        )
    }
}

impl core::error::Error for CapacityError {}

/// Appends the eight `CONTACT_Wn` frames of `out` to `frames`, with publish counter
/// `counter` (mod 16).
///
/// # Errors
///
/// [`CapacityError`] when fewer than eight slots are free; nothing is appended then.
///
/// # Example
///
/// ```
/// use railslip_can::{encode, Format, FRAMES_PER_TICK};
/// use railslip_core::sim::StepOutput;
///
/// let mut frames = heapless::Vec::<_, FRAMES_PER_TICK>::new();
/// let done = encode(&StepOutput::default(), 0, Format::Classic, &mut frames).unwrap();
/// assert_eq!(done.frames, 8);
/// assert_eq!(frames[0].id().raw(), 0x181);
/// ```
pub fn encode<const N: usize>(
    out: &StepOutput,
    counter: u8,
    format: Format,
    frames: &mut heapless::Vec<Frame, N>,
) -> Result<Encoded, CapacityError> {
    let contacts = WheelId::ALL
        .into_iter()
        .map(|wheel| encode_contact(wheel, out.wheel(wheel), counter, format));
    append(frames, CONTACT.len(), contacts)
}

/// Appends the sixteen `POINT_Wn_TREAD` / `POINT_Wn_FLANGE` frames of `out` to `frames`, in
/// identifier order (wheel 1 tread, wheel 1 flange, wheel 2 tread, …), with publish counter
/// `counter` (mod 16): the same counter as the tick's [`encode`] frames.
///
/// # Errors
///
/// [`CapacityError`] when fewer than sixteen slots are free; nothing is appended then.
///
/// # Example
///
/// ```
/// use railslip_can::{encode, encode_points, Format, FRAMES_PER_TICK, POINT_FRAMES_PER_TICK};
/// use railslip_core::sim::StepOutput;
///
/// let mut frames = heapless::Vec::<_, { FRAMES_PER_TICK + POINT_FRAMES_PER_TICK }>::new();
/// encode(&StepOutput::default(), 0, Format::Classic, &mut frames).unwrap();
/// let done = encode_points(&StepOutput::default(), 0, Format::Classic, &mut frames).unwrap();
/// assert_eq!(done.frames, 16);
/// assert_eq!(frames[8].id().raw(), 0x190);
/// ```
pub fn encode_points<const N: usize>(
    out: &StepOutput,
    counter: u8,
    format: Format,
    frames: &mut heapless::Vec<Frame, N>,
) -> Result<Encoded, CapacityError> {
    let points = WheelId::ALL.into_iter().flat_map(|wheel| {
        Point::ALL.into_iter().map(move |point| {
            let p = &out.wheel(wheel).points[point.index()];
            encode_point(wheel, point, p, counter, format)
        })
    });
    append(frames, POINT.len(), points)
}

/// Appends the `needed` frames `encoded` yields (each with whether a value saturated), or
/// nothing when fewer than `needed` slots are free. The frames are encoded only once the
/// room is known.
fn append<const N: usize>(
    frames: &mut heapless::Vec<Frame, N>,
    needed: usize,
    encoded: impl Iterator<Item = (Frame, bool)>,
) -> Result<Encoded, CapacityError> {
    let free = N - frames.len();
    if free < needed {
        return Err(CapacityError {
            capacity: free,
            needed,
        });
    }
    let mut done = Encoded::default();
    for (frame, clipped) in encoded {
        // NOTE: cannot fail, the free slots were checked above.
        let _ = frames.push(frame);
        done.frames += 1;
        done.clipped += usize::from(clipped);
    }
    Ok(done)
}

/// Decodes a frame sent to the plant. See [`decode_inbound`].
///
/// # Errors
///
/// As [`decode_inbound`].
pub fn decode(frame: &Frame) -> Result<Inbound, DecodeError> {
    decode_inbound(frame)
}

/// A railslip frame's physical signal values, in the message's signal order, exactly as a
/// DBC decoder reads them (raw · factor + offset).
#[derive(Debug, Clone, Copy)]
pub struct Decoded {
    /// The message.
    pub message: &'static Message,
    payload: u64,
}

impl Decoded {
    /// Each signal with its physical value.
    pub fn values(&self) -> impl Iterator<Item = (&'static Signal, f64)> + '_ {
        self.message
            .signals
            .iter()
            .map(|s| (s, s.get(self.payload)))
    }

    /// The raw value of each signal.
    pub fn raw_values(&self) -> impl Iterator<Item = (&'static Signal, i64)> + '_ {
        self.message
            .signals
            .iter()
            .map(|s| (s, s.read(self.payload)))
    }
}

/// Looks a frame up in the message table and decodes all its signals, whichever node sent
/// it. Values are not range-checked (a recorder shows what was on the bus).
///
/// # Errors
///
/// [`DecodeError`] for an identifier outside the table, a remote frame or a wrong length.
pub fn decode_signals(frame: &Frame) -> Result<Decoded, DecodeError> {
    let FrameId::Standard(id) = frame.id() else {
        return Err(DecodeError::UnknownId {
            id: frame.id().raw(),
            extended: true,
        });
    };
    let message = message_by_id(id.get()).ok_or(DecodeError::UnknownId {
        id: u32::from(id.get()),
        extended: false,
    })?;
    let payload = crate::frame::command_payload(frame, message)?;
    Ok(Decoded { message, payload })
}

#[cfg(test)]
mod tests {
    use railslip_core::contact::stick_slip::Adhesion;

    use super::*;

    #[test]
    fn encode_fills_eight_frames_in_wheel_order() {
        let mut out = StepOutput::default();
        for (i, w) in out.wheels.iter_mut().enumerate() {
            w.normal_n = 100_000.0 + 1_000.0 * i as f64;
            w.adhesion = if i == 3 {
                Adhesion::Slip
            } else {
                Adhesion::Stick
            };
        }
        let mut frames = heapless::Vec::<Frame, FRAMES_PER_TICK>::new();
        let done = encode(&out, 3, Format::Classic, &mut frames).expect("encode");
        assert_eq!(
            done,
            Encoded {
                frames: 8,
                clipped: 0
            }
        );
        for (i, f) in frames.iter().enumerate() {
            let d = decode_signals(f).expect("decode");
            assert_eq!(d.message.name, CONTACT[i].name);
            let v: heapless::Vec<f64, 8> = d.values().map(|(_, v)| v).collect();
            assert_eq!(v[0], out.wheels[i].normal_n);
            assert_eq!(v[5], if i == 3 { 1.0 } else { 0.0 });
            assert_eq!(v[7], 3.0);
        }
    }

    #[test]
    fn encode_refuses_a_short_buffer_and_appends_nothing() {
        let mut frames = heapless::Vec::<Frame, 7>::new();
        let err = encode(&StepOutput::default(), 0, Format::Classic, &mut frames);
        assert_eq!(
            err,
            Err(CapacityError {
                capacity: 7,
                needed: 8
            })
        );
        assert!(frames.is_empty());
    }

    #[test]
    fn encode_points_fills_sixteen_frames_in_id_order() {
        let mut out = StepOutput::default();
        for (i, w) in out.wheels.iter_mut().enumerate() {
            for (p, pt) in w.points.iter_mut().enumerate() {
                pt.normal_n = 1_000.0 * (2 * i + p) as f64;
                pt.adhesion = if p == 1 {
                    Adhesion::Slip
                } else {
                    Adhesion::Stick
                };
            }
        }
        out.wheels[4].points[1].frictional_power_w = 1e6;
        let mut frames = heapless::Vec::<Frame, POINT_FRAMES_PER_TICK>::new();
        let done = encode_points(&out, 11, Format::Classic, &mut frames).expect("encode");
        assert_eq!(
            done,
            Encoded {
                frames: 16,
                clipped: 1
            }
        );
        for (k, f) in frames.iter().enumerate() {
            let d = decode_signals(f).expect("decode");
            assert_eq!(d.message.name, POINT[k].name);
            assert_eq!(f.id().raw(), 0x190 + k as u32);
            let v: heapless::Vec<f64, 8> = d.values().map(|(_, v)| v).collect();
            assert_eq!(v[0], 1_000.0 * k as f64);
            assert_eq!(v[5], (k % 2) as f64);
            assert_eq!(v[7], 11.0);
        }
        let mut short = heapless::Vec::<Frame, 15>::new();
        assert_eq!(
            encode_points(&out, 0, Format::Classic, &mut short),
            Err(CapacityError {
                capacity: 15,
                needed: 16
            })
        );
        assert!(short.is_empty());
    }

    #[test]
    fn encode_counts_clipped_frames() {
        let mut out = StepOutput::default();
        out.wheels[1].fx_n = 1e7;
        out.wheels[6].saturation_value = f64::NAN;
        let mut frames = heapless::Vec::<Frame, 8>::new();
        let done = encode(&out, 0, Format::Classic, &mut frames).expect("encode");
        assert_eq!(done.clipped, 2);
    }
}

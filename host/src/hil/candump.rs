//! Reading `candump -L` logs, and `railslip decode`: the frames of a capture in the
//! JSON-lines form of `--record` ([`super::record`]).
//!
//! Grammar (can-utils `lib.h`, `parse_canframe`): a record is `(<sec>.<usec>) <iface>
//! <frame>`, where `<frame>` is `<id>#<hex>` (classic; 3 hex digits for an 11-bit id, 8 for a
//! 29-bit one; `.` separators allowed; an optional `_<dlc>` suffix), `<id>#R[<len>]`
//! (remote) or `<id>##<flags><hex>` (CAN FD, flags nibble BRS = 1, ESI = 2). Error frames
//! (`CAN_ERR_FLAG` in the id) are not railslip frames and are skipped with the others.

use std::fs;
use std::io::Write;
use std::path::Path;

use railslip_can::{Format, Frame, FrameId, StandardId};
use serde::Serialize;

use super::HilError;
use super::record::line;

/// One record of a log.
#[derive(Debug, Clone, PartialEq)]
pub struct LogFrame {
    /// Capture time, µs since the epoch.
    pub time_us: u64,
    /// Interface name.
    pub iface: String,
    /// The frame.
    pub frame: Frame,
}

/// `CAN_ERR_FLAG` (linux/can.h): the id marks an error frame.
const CAN_ERR_FLAG: u32 = 0x2000_0000;

/// Parses one line; `Ok(None)` for a blank line or an error frame.
///
/// # Errors
///
/// What is malformed, as a message for [`HilError::Log`].
pub fn parse_line(text: &str) -> Result<Option<LogFrame>, String> {
    let text = text.trim();
    if text.is_empty() {
        return Ok(None);
    }
    let mut parts = text.split_whitespace();
    let (Some(ts), Some(iface), Some(frame), None) =
        (parts.next(), parts.next(), parts.next(), parts.next())
    else {
        return Err("expected `(<sec>.<usec>) <iface> <id>#<data>`".into());
    };
    let time_us = timestamp(ts)?;
    let Some(frame) = frame_of(frame)? else {
        return Ok(None);
    };
    Ok(Some(LogFrame {
        time_us,
        iface: iface.to_owned(),
        frame,
    }))
}

fn timestamp(ts: &str) -> Result<u64, String> {
    let inner = ts
        .strip_prefix('(')
        .and_then(|t| t.strip_suffix(')'))
        .ok_or_else(|| format!("timestamp `{ts}` is not `(<sec>.<usec>)`"))?;
    let (sec, frac) = inner
        .split_once('.')
        .ok_or_else(|| format!("timestamp `{ts}` has no fraction"))?;
    let bad = || format!("timestamp `{ts}` is not a number");
    let sec: u64 = sec.parse().map_err(|_| bad())?;
    if frac.is_empty() || frac.len() > 9 || !frac.bytes().all(|b| b.is_ascii_digit()) {
        return Err(bad());
    }
    // Any number of fractional digits, scaled to µs (candump writes exactly 6).
    let padded = format!("{frac:0<9}");
    let ns: u64 = padded.parse().map_err(|_| bad())?;
    Ok(sec * 1_000_000 + ns / 1000)
}

fn frame_of(text: &str) -> Result<Option<Frame>, String> {
    let (id_text, rest) = text
        .split_once('#')
        .ok_or_else(|| format!("frame `{text}` has no `#`"))?;
    let raw = u32::from_str_radix(id_text, 16)
        .map_err(|_| format!("identifier `{id_text}` is not hex"))?;
    let id = match id_text.len() {
        3 => FrameId::Standard(
            StandardId::new(raw as u16)
                .ok_or_else(|| format!("identifier `{id_text}` is above 7FF"))?,
        ),
        8 if raw & CAN_ERR_FLAG != 0 => return Ok(None),
        8 => FrameId::Extended(raw & 0x1FFF_FFFF),
        _ => return Err(format!("identifier `{id_text}` has neither 3 nor 8 digits")),
    };
    let built = if let Some(fd) = rest.strip_prefix('#') {
        let mut chars = fd.chars();
        let flags = chars
            .next()
            .and_then(|c| c.to_digit(16))
            .ok_or_else(|| format!("CAN FD frame `{text}` has no flags nibble"))?;
        Frame::new(
            id,
            Format::Fd {
                brs: flags & 1 == 1,
            },
            &bytes(chars.as_str())?,
        )
    } else if let Some(r) = rest.strip_prefix('R').or_else(|| rest.strip_prefix('r')) {
        let dlc = if r.is_empty() {
            0
        } else {
            r.parse().map_err(|_| format!("remote length `{r}`"))?
        };
        Frame::remote(id, dlc)
    } else {
        // A `_<dlc>` suffix (len8_dlc 9–15) changes nothing in the data.
        let data = rest.split('_').next().unwrap_or("");
        Frame::new(id, Format::Classic, &bytes(data)?)
    };
    built.map(Some).map_err(|e| e.to_string())
}

fn bytes(hex: &str) -> Result<Vec<u8>, String> {
    let digits: String = hex.chars().filter(|&c| c != '.').collect();
    if !digits.len().is_multiple_of(2) {
        return Err(format!("data `{hex}` has an odd number of hex digits"));
    }
    (0..digits.len())
        .step_by(2)
        .map(|i| {
            u8::from_str_radix(&digits[i..i + 2], 16)
                .map_err(|_| format!("data `{hex}` is not hex"))
        })
        .collect()
}

/// Reads every record of a log.
///
/// # Errors
///
/// [`HilError::File`] if it cannot be read, [`HilError::Log`] naming the first bad line.
pub fn read(path: &Path) -> Result<Vec<LogFrame>, HilError> {
    let text = fs::read_to_string(path).map_err(|source| HilError::File {
        path: path.display().to_string(),
        source,
    })?;
    let mut out = Vec::new();
    for (i, l) in text.lines().enumerate() {
        let parsed = parse_line(l).map_err(|message| HilError::Log {
            path: path.display().to_string(),
            line: i + 1,
            message,
        })?;
        out.extend(parsed);
    }
    Ok(out)
}

/// What `railslip decode` did.
#[derive(Debug, Clone, Serialize)]
pub struct DecodeReport {
    /// The log.
    pub log: String,
    /// Records read.
    pub records: usize,
    /// railslip frames written as JSON lines.
    pub decoded: usize,
    /// Other frames (not railslip identifiers, wrong length, remote), skipped.
    pub skipped: usize,
}

/// Writes the railslip frames of `frames` to `out` as JSON lines, `t_s` counted from the
/// first railslip frame.
///
/// # Errors
///
/// [`HilError::File`] when `out` fails.
pub fn write_jsonl(
    frames: &[LogFrame],
    out: &mut dyn Write,
    out_name: &str,
) -> Result<(usize, usize), HilError> {
    let mut first = None;
    let (mut decoded, mut skipped) = (0, 0);
    for f in frames {
        if railslip_can::decode_signals(&f.frame).is_err() {
            skipped += 1;
            continue;
        }
        let t0 = *first.get_or_insert(f.time_us);
        let t_s = f.time_us.saturating_sub(t0) as f64 / 1e6;
        if let Some(l) = line(t_s, &f.frame) {
            writeln!(out, "{l}").map_err(|source| HilError::File {
                path: out_name.to_owned(),
                source,
            })?;
            decoded += 1;
        }
    }
    Ok((decoded, skipped))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_every_frame_form() {
        let c = parse_line("(1700000000.123456) vcan0 181#0011223344556677")
            .unwrap()
            .unwrap();
        assert_eq!(c.time_us, 1_700_000_000_123_456);
        assert_eq!(c.iface, "vcan0");
        assert_eq!(c.frame.id().raw(), 0x181);
        assert_eq!(
            c.frame.data(),
            &[0, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77]
        );
        let fd = parse_line("(1.000001) vcan0 700##1.00.11.22.33.44.55.66.77")
            .unwrap()
            .unwrap();
        assert_eq!(fd.frame.format(), Format::Fd { brs: true });
        assert_eq!(fd.frame.len(), 8);
        let r = parse_line("(1.000001) can0 100#R1").unwrap().unwrap();
        assert_eq!(r.frame.format(), Format::Remote);
        let e = parse_line("(1.000001) can0 12345678#").unwrap().unwrap();
        assert_eq!(e.frame.id(), FrameId::Extended(0x1234_5678));
        assert_eq!(
            parse_line("(1.000001) can0 20000004#0000000000000000").unwrap(),
            None
        );
        assert_eq!(parse_line("   ").unwrap(), None);
    }

    #[test]
    fn malformed_lines_say_what_is_wrong() {
        for (l, what) in [
            ("1.0 vcan0 181#00", "timestamp"),
            ("(1.0) vcan0 181-00", "no `#`"),
            ("(1.0) vcan0 18#00", "neither 3 nor 8"),
            ("(1.0) vcan0 181#001", "odd number"),
            ("(1.0) vcan0 181#00112233445566778899", "classic frame"),
            ("(1.0) vcan0", "expected"),
        ] {
            let e = parse_line(l).unwrap_err();
            assert!(e.contains(what), "{l}: {e}");
        }
    }
}

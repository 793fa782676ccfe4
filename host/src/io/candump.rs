//! Reading `candump -L` logs, and `railslip decode`: the frames of a capture in the
//! JSON-lines form of `--record` ([`super::frame_log`]).
//!
//! Grammar (can-utils `lib.h`, `parse_canframe`): a record is
//!
//! ```text
//! (<sec>.<usec>) <iface> <frame>
//! ```
//!
//! where `<frame>` is `<id>#<hex>` (classic; 3 hex digits for an 11-bit id, 8 for a 29-bit
//! one; `.` separators allowed; an optional `_<dlc>` suffix), `<id>#R[<len>]` (remote) or
//! `<id>##<flags><hex>` (CAN FD, flags nibble BRS = 1, ESI = 2). Error frames
//! (`CAN_ERR_FLAG` in the id) are not railslip frames and are skipped with the others.

use std::io::Write;
use std::path::Path;

use railslip_can::{Format, Frame, FrameId, StandardId};
use serde::Serialize;

use super::frame_log::line;
use crate::show::excerpt;

/// Why a candump log could not be read, decoded or written out.
#[derive(Debug, thiserror::Error)]
pub enum CanLogError {
    /// A line that cannot be read.
    #[error("{path}:{line}: {message}")]
    Syntax {
        /// The log file.
        path: String,
        /// 1-based line number.
        line: usize,
        /// What is wrong with it.
        message: String,
    },
    /// The log could not be read (missing, a directory, no permission).
    #[error("cannot read candump log {path}: {source}")]
    Read {
        /// The log file.
        path: String,
        /// The error.
        #[source]
        source: std::io::Error,
    },
    /// The JSON lines could not be written.
    #[error("{path}: {source}")]
    Write {
        /// The output file or stream.
        path: String,
        /// The error.
        #[source]
        source: std::io::Error,
    },
}

impl CanLogError {
    /// 2 for a log that cannot be read or decoded (bad input), 1 for an output that fails.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Syntax { .. } | Self::Read { .. } => 2,
            Self::Write { .. } => 1,
        }
    }
}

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
/// What is malformed, as a message for [`CanLogError::Syntax`].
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
        .ok_or_else(|| format!("timestamp `{}` is not `(<sec>.<usec>)`", excerpt(ts)))?;
    let (sec, frac) = inner
        .split_once('.')
        .ok_or_else(|| format!("timestamp `{}` has no fraction", excerpt(ts)))?;
    let bad = || format!("timestamp `{}` is not a number", excerpt(ts));
    if sec.is_empty() || !sec.bytes().all(|b| b.is_ascii_digit()) {
        return Err(bad());
    }
    let sec: u64 = sec.parse().map_err(|_| bad())?;
    if frac.is_empty() || frac.len() > 9 || !frac.bytes().all(|b| b.is_ascii_digit()) {
        return Err(bad());
    }
    // Any number of fractional digits, scaled to µs (candump writes exactly 6).
    let padded = format!("{frac:0<9}");
    let ns: u64 = padded.parse().map_err(|_| bad())?;
    sec.checked_mul(1_000_000)
        .and_then(|us| us.checked_add(ns / 1000))
        .ok_or_else(|| {
            format!(
                "timestamp `{}` is beyond the range of µs in 64 bits",
                excerpt(ts)
            )
        })
}

fn frame_of(text: &str) -> Result<Option<Frame>, String> {
    let (id_text, rest) = text
        .split_once('#')
        .ok_or_else(|| format!("frame `{}` has no `#`", excerpt(text)))?;
    let raw = Some(id_text)
        .filter(|t| t.bytes().all(|b| b.is_ascii_hexdigit()))
        .and_then(|t| u32::from_str_radix(t, 16).ok())
        .ok_or_else(|| format!("identifier `{}` is not hex", excerpt(id_text)))?;
    let id = match id_text.len() {
        3 => FrameId::Standard(
            StandardId::new(raw as u16)
                .ok_or_else(|| format!("identifier `{}` is above 7FF", excerpt(id_text)))?,
        ),
        8 if raw & CAN_ERR_FLAG != 0 => return Ok(None),
        8 => FrameId::Extended(raw & 0x1FFF_FFFF),
        _ => {
            return Err(format!(
                "identifier `{}` has neither 3 nor 8 digits",
                excerpt(id_text)
            ));
        }
    };
    let built = if let Some(fd) = rest.strip_prefix('#') {
        let mut chars = fd.chars();
        let flags = chars
            .next()
            .and_then(|c| c.to_digit(16))
            .ok_or_else(|| format!("CAN FD frame `{}` has no flags nibble", excerpt(text)))?;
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
            r.parse()
                .map_err(|_| format!("remote length `{}`", excerpt(r)))?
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
    // NOTE: by bytes, not by string index: the text may hold any UTF-8 (a `€` in the data
    // field must be refused as "not hex", not slice inside a character).
    let digits: Vec<u8> = hex.bytes().filter(|&b| b != b'.').collect();
    if !digits.len().is_multiple_of(2) {
        return Err(format!(
            "data `{}` has an odd number of hex digits",
            excerpt(hex)
        ));
    }
    digits
        .chunks_exact(2)
        .map(|pair| match (hex_digit(pair[0]), hex_digit(pair[1])) {
            (Some(hi), Some(lo)) => Ok(hi << 4 | lo),
            _ => Err(format!("data `{}` is not hex", excerpt(hex))),
        })
        .collect()
}

fn hex_digit(b: u8) -> Option<u8> {
    char::from(b)
        .to_digit(16)
        .and_then(|d| u8::try_from(d).ok())
}

/// Reads every record of a log.
///
/// # Errors
///
/// [`CanLogError::Read`] if it cannot be read (missing, a directory), [`CanLogError::Syntax`]
/// naming the first bad line (malformed, or not UTF-8 text).
pub fn read(path: &Path) -> Result<Vec<LogFrame>, CanLogError> {
    let name = path.display().to_string();
    let bytes = crate::limits::read_input(path).map_err(|source| CanLogError::Read {
        path: name.clone(),
        source,
    })?;
    parse(&bytes, &name)
}

/// Every record of a log's bytes; `name` names it in errors.
///
/// # Errors
///
/// [`CanLogError::Syntax`] naming the first bad line (malformed, or not UTF-8 text).
pub fn parse(bytes: &[u8], name: &str) -> Result<Vec<LogFrame>, CanLogError> {
    let text = std::str::from_utf8(bytes).map_err(|e| CanLogError::Syntax {
        path: name.to_owned(),
        line: bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1,
        message: "not UTF-8 text (a candump -L log is ASCII)".into(),
    })?;
    let mut out = Vec::new();
    for (i, l) in text.lines().enumerate() {
        let parsed = parse_line(l).map_err(|message| CanLogError::Syntax {
            path: name.to_owned(),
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
/// [`CanLogError::Write`] when `out` fails.
pub fn write_jsonl(
    frames: &[LogFrame],
    out: &mut dyn Write,
    out_name: &str,
) -> Result<(usize, usize), CanLogError> {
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
            writeln!(out, "{l}").map_err(|source| CanLogError::Write {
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

    #[test]
    fn multibyte_text_in_a_field_is_refused_not_sliced() {
        for l in [
            "(1.000000) can0 181#1€",
            "(1.000000) can0 181#€1",
            "(1.000000) can0 1€1#00",
            "(1.000000) can0 181##€00",
            "(1.00000€) can0 181#00",
            "(1.000000) can0 181#R€",
        ] {
            assert!(parse_line(l).is_err(), "{l}");
        }
        let e = parse_line(&format!("(1.0) vcan0 181#{}", "z".repeat(10_000))).unwrap_err();
        assert!(e.len() < 100, "{e}");
    }

    #[test]
    fn a_timestamp_beyond_64_bits_of_microseconds_is_refused() {
        let e = parse_line("(18446744073710.000000) can0 181#00").unwrap_err();
        assert!(e.contains("range"), "{e}");
        assert!(parse_line("(+1.0) can0 181#00").is_err());
        assert!(parse_line("(1.0) can0 +81#00").is_err());
    }
}

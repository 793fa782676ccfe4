//! Readers for measured-profile files: MiniProf wheel (`.whl`) and rail (`.ban`) exports,
//! and CONTACT's spline profile files (`.prw`, wheels only).
//!
//! [`Profile::read`](super::Profile::read) recognises these by their content (not their
//! name) and hands them here; everything else goes to the strict two-column reader. Each
//! reader turns the file into railslip's conventions ([module docs](super)) and then into
//! a [`Profile`] through the same strict checks as a railslip file, so the result is
//! always strictly monotone, finite, within [`MAX_EXTENT_M`](super::profile::MAX_EXTENT_M)
//! and at least [`MIN_POINTS`](super::profile::MIN_POINTS) long.
//!
//! # Formats
//!
//! - **MiniProf wheel** (first line starts with `MINIPROF` or `#MINIWHEELPROF`): a header
//!   up to the first blank line, then one point per line, lateral y then vertical z in mm;
//!   further columns (a flag) are ignored. y is measured from the flange back towards the
//!   field side and z is the radius offset from the tape circle (positive up the flange):
//!   railslip's own wheel convention, so the points are taken as they are.
//! - **MiniProf rail** (a `ColumnDef=` line in the header): a header up to the first blank
//!   line, then rows `X Y [A C …]`, mm; columns after the first two (surface angle,
//!   curvature) and trailing notes are ignored. X increases **towards the gauge side** (the
//!   worn gauge corner of the high rail and the gauge-face extension of the low rail in the
//!   CONTACT testbank lie at +X), Y is the height. railslip's rail y increases towards the
//!   field side, so y = −X, z = Y.
//! - **CONTACT spline** (`point.begin` … `point.end`): the points between those lines, two
//!   columns, with `units.len.f = 1000.` (mm) the only unit accepted. For a wheel (`.prw`)
//!   y is from the flange back and z the radius offset, as in MiniProf (the testbank's
//!   `worn_high_mileage.prw` has its tape circle, z = 0, at y = 70 mm, like the MiniProf
//!   wheels). Rail spline files (`.prr`) use another lateral convention and are refused.
//!
//! # The envelope
//!
//! A measured profile is a trace of the surface: it runs down vertical faces (the flange
//! back, the rail's side faces), doubles back under an overhanging gauge corner, and has
//! measurement jitter where the surface is steep. railslip's profiles are functions of y,
//! and the contact search only sees the rail from above and the wheel from below. So the
//! reader keeps the **envelope seen from the other body**: from the highest point (the
//! flange crest of a wheel, the top of a rail) it walks outwards both ways and keeps a
//! point only if it lies strictly farther out in y than every point kept before it on that
//! side. That drops the overhang under a worn gauge corner (never touched from above),
//! repeated y on vertical faces and jitter that steps backwards. It moves no point but the
//! two ends, which get a lateral run of at least [`END_FACE_RUN_MM`] and a batter of at
//! least 1:[`END_FACE_STEEPEST`] (see `open_end_faces`), so that a vertical end face
//! stays a face for the 0.1 mm sampling and the rail's inclination.

use super::ProfileError;
use super::profile::{Body, Profile};

/// Which kind of measured file a text is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// MiniProf wheel export (`.whl`).
    MiniProfWheel,
    /// MiniProf rail export (`.ban`).
    MiniProfRail,
    /// CONTACT spline profile (`.prw`).
    ContactSpline,
}

impl Format {
    /// The format of `text`, or `None` for railslip's own two-column format.
    pub fn detect(text: &str) -> Option<Self> {
        let first = text.lines().map(str::trim).find(|l| !l.is_empty())?;
        if first.starts_with("MINIPROF") || first.starts_with("#MINIWHEELPROF") {
            return Some(Self::MiniProfWheel);
        }
        let mut lines = text.lines().map(str::trim);
        if lines.clone().any(|l| l.starts_with("ColumnDef=")) {
            return Some(Self::MiniProfRail);
        }
        if lines.any(|l| l == "point.begin") {
            return Some(Self::ContactSpline);
        }
        None
    }

    fn name(self) -> &'static str {
        match self {
            Self::MiniProfWheel => "MiniProf wheel file",
            Self::MiniProfRail => "MiniProf rail file",
            Self::ContactSpline => "CONTACT spline profile",
        }
    }
}

/// Reads a measured profile of `format` for `body`.
///
/// # Errors
///
/// [`ProfileError`] naming the line for a data row whose first two columns are not finite
/// numbers; without a line for a file of the wrong body (a wheel file given as a rail or
/// the reverse), a unit other than mm, or too few points left by the envelope.
pub fn read(text: &str, source: &str, format: Format, body: Body) -> Result<Profile, ProfileError> {
    let err = |line: Option<usize>, message: String| ProfileError {
        path: source.to_owned(),
        line,
        message,
    };
    let wrong_body = |expected: &str| {
        err(
            None,
            format!("this is a {}, which describes a {expected}", format.name()),
        )
    };
    let rows = match (format, body) {
        (Format::MiniProfWheel, Body::Wheel) => after_header(text, source)?,
        (Format::MiniProfRail, Body::Rail) => after_header(text, source)?
            .into_iter()
            .map(|(line, x, y)| (line, -x, y))
            .collect(),
        (Format::ContactSpline, Body::Wheel) => spline(text, source)?,
        (Format::MiniProfWheel, Body::Rail) => return Err(wrong_body("wheel")),
        (Format::MiniProfRail, Body::Wheel) => return Err(wrong_body("rail")),
        (Format::ContactSpline, Body::Rail) => {
            return Err(err(
                None,
                "CONTACT rail spline files (.prr) are not read: their lateral convention \
                 differs; write the rail in railslip's two-column format"
                    .to_owned(),
            ));
        }
    };
    let points: Vec<(f64, f64)> = rows.iter().map(|&(_, y, z)| (y, z)).collect();
    let kept = open_end_faces(envelope(&points));
    Profile::from_points_mm(&kept, source)
}

/// The data rows after the header (everything up to the first blank line): the first two
/// whitespace-separated tokens of each non-blank row, as (line, first, second).
fn after_header(text: &str, source: &str) -> Result<Vec<(usize, f64, f64)>, ProfileError> {
    let mut in_data = false;
    let mut rows = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if !in_data {
            in_data = line.is_empty();
            continue;
        }
        if line.is_empty() {
            continue;
        }
        rows.push(row(line, i + 1, source)?);
    }
    Ok(rows)
}

/// The points between `point.begin` and `point.end` of a CONTACT spline file.
fn spline(text: &str, source: &str) -> Result<Vec<(usize, f64, f64)>, ProfileError> {
    let mut rows = Vec::new();
    let mut inside = false;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if let Some(v) = line.strip_prefix("units.len.f")
            && v.trim_start_matches([' ', '=']).trim().parse::<f64>() != Ok(1000.0)
        {
            return Err(ProfileError {
                path: source.to_owned(),
                line: Some(i + 1),
                message: format!(
                    "'{}': only millimetre coordinates (units.len.f = 1000.) are read",
                    crate::show::excerpt(line)
                ),
            });
        }
        match line {
            "point.begin" => inside = true,
            "point.end" => inside = false,
            "" => {}
            _ if inside => rows.push(row(line, i + 1, source)?),
            _ => {}
        }
    }
    Ok(rows)
}

/// The first two tokens of a data row as numbers (mm).
fn row(line: &str, number: usize, source: &str) -> Result<(usize, f64, f64), ProfileError> {
    let mut tokens = line.split_whitespace();
    let mut next = |name: &str| {
        let token = tokens.next().unwrap_or("");
        match token.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(ProfileError {
                path: source.to_owned(),
                line: Some(number),
                message: format!(
                    "{name} = '{}' is not a finite number (a data row starts with lateral and \
                     vertical coordinates in mm)",
                    crate::show::excerpt(token)
                ),
            }),
        }
    };
    let a = next("lateral coordinate")?;
    let b = next("vertical coordinate")?;
    Ok((number, a, b))
}

/// The smallest lateral run of a profile's first and last segment, mm: two sampling steps
/// of the contact search ([`SAMPLE_STEP_M`](super::profile::SAMPLE_STEP_M) = 0.1 mm).
pub const END_FACE_RUN_MM: f64 = 0.2;

/// The steepest an end segment may be, drop over lateral run: 10, i.e. a 1:10 batter.
pub const END_FACE_STEEPEST: f64 = 10.0;

/// Moves each end point of an envelope outwards, if needed, until its segment has a lateral
/// run of at least [`END_FACE_RUN_MM`] and of at least its drop over
/// [`END_FACE_STEEPEST`]. A measured trace often ends in a face that is vertical to within
/// a few µm: the CONTACT testbank's low rail ends in a point its author added 0.001 mm
/// outside the gauge corner and 22 mm below it, "to extend the gauge face". Sampled every
/// 0.1 mm such a face would vanish, and with it the depth at which the gauge is measured;
/// and a vertical face, once the rail is inclined in its sleeper (1:20), overhangs, so that
/// the rail seen from above would end at the gauge corner. A 1:10 batter keeps the face a
/// face for any inclination railslip accepts (up to 1:10). Only the two end points move.
fn open_end_faces(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    let n = pts.len();
    if n >= 3 {
        let run = |a: (f64, f64), b: (f64, f64)| {
            END_FACE_RUN_MM.max((a.1 - b.1).abs() / END_FACE_STEEPEST)
        };
        pts[0].0 = pts[0].0.min(pts[1].0 - run(pts[0], pts[1]));
        pts[n - 1].0 = pts[n - 1].0.max(pts[n - 2].0 + run(pts[n - 1], pts[n - 2]));
    }
    pts
}

/// The resolution of the profile text format ([`to_text`](super::profile::to_text) writes
/// six decimals), mm.
const RESOLUTION_MM: f64 = 1e-6;

/// The envelope seen from the other body (see the [module docs](self)): from the highest
/// point outwards, keeping only points strictly farther out in y than all kept before them.
/// The result is strictly increasing in y. Empty input gives empty output.
pub fn envelope(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut pts = points.to_vec();
    if let (Some(first), Some(last)) = (pts.first(), pts.last())
        && first.0 > last.0
    {
        pts.reverse();
    }
    let Some(crest) = pts
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.1.total_cmp(&b.1.1).then(b.0.cmp(&a.0)))
        .map(|(i, _)| i)
    else {
        return Vec::new();
    };
    // NOTE: "farther out" means by more than the profile format's resolution (1e-6 mm), so
    // that the points survive being written and read back as a profile.
    let mut before: Vec<(f64, f64)> = Vec::new();
    for &p in pts[..crest].iter().rev() {
        if p.0 < before.last().map_or(pts[crest].0, |q| q.0) - RESOLUTION_MM {
            before.push(p);
        }
    }
    let mut out: Vec<(f64, f64)> = before.into_iter().rev().collect();
    out.push(pts[crest]);
    for &p in &pts[crest + 1..] {
        if out.last().is_none_or(|q| p.0 > q.0 + RESOLUTION_MM) {
            out.push(p);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detects_the_formats_by_content() {
        assert_eq!(
            Format::detect("MINIPROF 101\nx\n\n1 2\n"),
            Some(Format::MiniProfWheel)
        );
        assert_eq!(
            Format::detect("#MINIWHEELPROF\n"),
            Some(Format::MiniProfWheel)
        );
        assert_eq!(
            Format::detect("Filename=a\nColumnDef=X,Y\n\n1 2\n"),
            Some(Format::MiniProfRail)
        );
        assert_eq!(
            Format::detect("header.begin\npoint.begin\n1 2\npoint.end\n"),
            Some(Format::ContactSpline)
        );
        assert_eq!(Format::detect("# railslip\n1 2\n"), None);
        assert_eq!(Format::detect(""), None);
    }

    #[test]
    fn envelope_drops_overhangs_repeats_and_backsteps() {
        // A rail from the field side (y > 0) over the top to an overhanging gauge corner.
        let pts = [
            (10.0, -5.0),
            (5.0, -1.0),
            (0.0, 0.0),
            (-5.0, -1.0),
            (-10.0, -5.0),
            (-9.0, -8.0), // under the corner: hidden from above
            (-9.5, -12.0),
            (-10.0, -14.0), // same y as the corner: a vertical face
            (-10.5, -20.0),
        ];
        let e = envelope(&pts);
        assert_eq!(
            e,
            vec![
                (-10.5, -20.0),
                (-10.0, -5.0),
                (-5.0, -1.0),
                (0.0, 0.0),
                (5.0, -1.0),
                (10.0, -5.0)
            ]
        );
        assert!(envelope(&[]).is_empty());
    }

    #[test]
    fn bad_rows_name_the_line_and_never_panic() {
        let text = "MINIPROF\nheader\n\n1.0 2.0\n2.0 abc\n";
        let e = read(text, "w.whl", Format::MiniProfWheel, Body::Wheel).unwrap_err();
        assert_eq!(e.line, Some(5));
        assert!(e.message.contains("'abc' is not a finite number"), "{e}");
        let e = read(
            "MINIPROF\n\n1.0\n",
            "w.whl",
            Format::MiniProfWheel,
            Body::Wheel,
        )
        .unwrap_err();
        assert_eq!(e.line, Some(3));
        let e = read(
            "MINIPROF\n\n1 2\n",
            "w.whl",
            Format::MiniProfWheel,
            Body::Rail,
        )
        .unwrap_err();
        assert!(e.message.contains("describes a wheel"), "{e}");
        let e = read(
            "units.len.f = 1.\npoint.begin\n1 2\npoint.end\n",
            "w.prw",
            Format::ContactSpline,
            Body::Wheel,
        )
        .unwrap_err();
        assert_eq!(e.line, Some(1));
        let e = read(
            "MINIPROF\n\n1 2\n3 4\n",
            "w.whl",
            Format::MiniProfWheel,
            Body::Wheel,
        )
        .unwrap_err();
        assert!(e.message.contains("a profile needs at least"), "{e}");
        // Arbitrary bytes: an error or a profile, never a panic.
        for text in [
            "MINIPROF\n\n\u{0}\n",
            "ColumnDef=\n\nNaN NaN\n",
            "point.begin\n",
        ] {
            let _ = read(text, "x", Format::MiniProfWheel, Body::Wheel);
            let _ = read(text, "x", Format::MiniProfRail, Body::Rail);
            let _ = read(text, "x", Format::ContactSpline, Body::Wheel);
        }
    }
}

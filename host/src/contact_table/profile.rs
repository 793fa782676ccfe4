//! Profile files: the strict reader, the shipped profiles, and the monotone-cubic
//! interpolant the contact search samples.
//!
//! The file format and the coordinate conventions are in the [module docs](super).

use std::path::Path;

use super::ProfileError;

/// The fewest points a profile may have. A wheel or a rail head needs at least this many to
/// describe a tread, a crown or a flange; fewer is almost certainly a truncated file.
pub const MIN_POINTS: usize = 10;

/// The largest extent of a profile in either coordinate, m. A wheel tread with its flange
/// is about 0.14 m wide and a rail head 0.07 m; the contact search samples a profile every
/// [`SAMPLE_STEP_M`], so this bound (10 000 samples) also bounds its memory and time. A
/// profile written in metres instead of millimetres, or scaled by mistake, is refused here.
pub const MAX_EXTENT_M: f64 = 1.0;

/// The shipped new wheel: 1:20 cone, R18 flange root, 70° flange, 28 mm flange height.
pub const CONE_WHEEL: &str = include_str!("../../profiles/wheel-cone.txt");
/// The shipped new worn-shape wheel (ANZR-1 kind): finite tread radii, R16 root, 70° flank.
pub const NEW_WHEEL: &str = include_str!("../../profiles/wheel-new.txt");
/// A measured hollow-worn heavy-haul wheel (CONTACT testbank, `worn_high_mileage.prw`).
pub const MEASURED_WORN_WHEEL: &str = include_str!("../../profiles/measured/worn_high_mileage.prw");
/// An averaged measured high (outer) rail of a curve (CONTACT testbank, `avg_HR.BAN`).
pub const MEASURED_HIGH_RAIL: &str = include_str!("../../profiles/measured/avg_HR.BAN");
/// An averaged measured low (inner) rail of a curve (CONTACT testbank, `avg_low2.ban`).
pub const MEASURED_LOW_RAIL: &str = include_str!("../../profiles/measured/avg_low2.ban");

/// The built-in wheel names, for help texts and errors.
pub const WHEEL_NAMES: &str = "new, cone, worn, measured-worn";
/// The built-in rail names.
pub const RAIL_NAMES: &str = "default, measured-high, measured-low";
/// The shipped worn wheel: hollow tread R300 with a false flange, worn flange.
pub const WORN_WHEEL: &str = include_str!("../../profiles/wheel-worn.txt");
/// The shipped rail: AS60-like head (R300 crown, R80 shoulders, R13 corners, 70 mm).
pub const DEFAULT_RAIL: &str = include_str!("../../profiles/rail-as60-like.txt");

/// Which body a profile describes; it decides the meaning of the vertical column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Body {
    /// z is the radius offset from the nominal rolling radius, positive = larger radius.
    Wheel,
    /// z is the height of the rail surface, positive up.
    Rail,
}

/// A profile as read: strictly increasing lateral coordinates, in metres.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Where it came from: the file path, or `built-in new` and the like.
    pub source: String,
    /// Lateral coordinates, m, strictly increasing.
    pub y_m: Vec<f64>,
    /// Vertical coordinates, m.
    pub z_m: Vec<f64>,
}

impl Profile {
    /// Parses profile text. `source` names it in errors.
    ///
    /// # Errors
    ///
    /// [`ProfileError`] with the 1-based line for a line that is not two finite numbers or
    /// whose lateral coordinate does not increase; without a line for too few points.
    pub fn parse(text: &str, source: &str) -> Result<Self, ProfileError> {
        let err = |line: Option<usize>, message: String| ProfileError {
            path: source.to_owned(),
            line,
            message,
        };
        let mut y_m = Vec::new();
        let mut z_m = Vec::new();
        let mut prev: Option<(usize, f64)> = None;
        for (i, raw) in text.lines().enumerate() {
            let line = i + 1;
            let content = raw.split('#').next().unwrap_or("").trim();
            if content.is_empty() {
                continue;
            }
            let cols: Vec<&str> = content.split_whitespace().collect();
            if cols.len() != 2 {
                return Err(err(
                    Some(line),
                    format!(
                        "expected 2 whitespace-separated columns (lateral y, vertical z, in mm), found {}",
                        cols.len()
                    ),
                ));
            }
            let mut v = [0.0; 2];
            for (k, (col, name)) in cols.iter().zip(["y", "z"]).enumerate() {
                let x: f64 = col.parse().map_err(|_| {
                    err(
                        Some(line),
                        format!("{name} = '{}' is not a number", crate::show::excerpt(col)),
                    )
                })?;
                if !x.is_finite() {
                    return Err(err(
                        Some(line),
                        format!(
                            "{name} = {} is not a finite number",
                            crate::show::excerpt(col)
                        ),
                    ));
                }
                v[k] = x;
            }
            let [y_mm, z_mm] = v;
            if let Some((prev_line, prev_y)) = prev
                && y_mm <= prev_y
            {
                return Err(err(
                    Some(line),
                    format!(
                        "lateral coordinate y = {} mm does not increase \
                         (line {prev_line} has y = {} mm); profiles must be strictly monotone in y",
                        crate::show::num(y_mm),
                        crate::show::num(prev_y)
                    ),
                ));
            }
            prev = Some((line, y_mm));
            y_m.push(y_mm * 1e-3);
            z_m.push(z_mm * 1e-3);
        }
        if y_m.len() < MIN_POINTS {
            return Err(err(
                None,
                format!(
                    "{} point{}, a profile needs at least {MIN_POINTS}",
                    y_m.len(),
                    if y_m.len() == 1 { "" } else { "s" }
                ),
            ));
        }
        let span = |v: &[f64]| {
            let (lo, hi) = v
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
                    (lo.min(x), hi.max(x))
                });
            hi - lo
        };
        for (name, extent_m) in [("lateral (y)", span(&y_m)), ("vertical (z)", span(&z_m))] {
            if extent_m > MAX_EXTENT_M {
                return Err(err(
                    None,
                    format!(
                        "its {name} coordinates span {} mm; a wheel or rail profile spans at \
                         most {} mm (coordinates are in mm)",
                        crate::show::num(extent_m * 1e3),
                        crate::show::num(MAX_EXTENT_M * 1e3)
                    ),
                ));
            }
        }
        Ok(Self {
            source: source.to_owned(),
            y_m,
            z_m,
        })
    }

    /// Parses a profile of `body` in any format railslip reads: a measured file
    /// (MiniProf `.whl`/`.ban`, CONTACT `.prw`, recognised by their content and read by
    /// [`measured`](super::measured)) or railslip's own two-column format.
    ///
    /// # Errors
    ///
    /// As [`parse`](Self::parse) or [`measured::read`](super::measured::read).
    pub fn parse_any(text: &str, source: &str, body: Body) -> Result<Self, ProfileError> {
        match super::measured::Format::detect(text) {
            Some(format) => super::measured::read(text, source, format, body),
            None => Self::parse(text, source),
        }
    }

    /// Reads and parses a profile file of `body`, in any format [`parse_any`](Self::parse_any)
    /// reads.
    ///
    /// # Errors
    ///
    /// [`ProfileError`] when the file cannot be read, or as [`parse_any`](Self::parse_any).
    pub fn read(path: &Path, body: Body) -> Result<Self, ProfileError> {
        let source = path.display().to_string();
        let text = crate::limits::read_input_text(path).map_err(|e| ProfileError {
            path: source.clone(),
            line: None,
            message: format!("cannot read: {e}"),
        })?;
        Self::parse_any(&text, &source, body)
    }

    /// A wheel profile: a built-in name ([`WHEEL_NAMES`]) or a file path.
    ///
    /// # Errors
    ///
    /// As [`read`](Self::read).
    pub fn wheel(spec: &str) -> Result<Self, ProfileError> {
        let built_in = |text: &str, name: &str| {
            Self::parse_any(
                text,
                &format!("built-in wheel '{spec}' ({name})"),
                Body::Wheel,
            )
        };
        match spec {
            "new" => built_in(NEW_WHEEL, "host/profiles/wheel-new.txt"),
            "cone" => built_in(CONE_WHEEL, "host/profiles/wheel-cone.txt"),
            "worn" => built_in(WORN_WHEEL, "host/profiles/wheel-worn.txt"),
            "measured-worn" => built_in(
                MEASURED_WORN_WHEEL,
                "host/profiles/measured/worn_high_mileage.prw",
            ),
            path => Self::read(Path::new(path), Body::Wheel),
        }
    }

    /// A rail profile: a built-in name ([`RAIL_NAMES`]) or a file path.
    ///
    /// # Errors
    ///
    /// As [`read`](Self::read).
    pub fn rail(spec: &str) -> Result<Self, ProfileError> {
        let built_in = |text: &str, name: &str| {
            Self::parse_any(
                text,
                &format!("built-in rail '{spec}' ({name})"),
                Body::Rail,
            )
        };
        match spec {
            "default" => built_in(DEFAULT_RAIL, "host/profiles/rail-as60-like.txt"),
            "measured-high" => built_in(MEASURED_HIGH_RAIL, "host/profiles/measured/avg_HR.BAN"),
            "measured-low" => built_in(MEASURED_LOW_RAIL, "host/profiles/measured/avg_low2.ban"),
            path => Self::read(Path::new(path), Body::Rail),
        }
    }

    /// A profile built in memory (tests, generators). Checks as [`parse`](Self::parse) does.
    ///
    /// # Errors
    ///
    /// [`ProfileError`] for non-finite or non-increasing points, or too few.
    pub fn from_points_mm(points: &[(f64, f64)], source: &str) -> Result<Self, ProfileError> {
        Self::parse(&to_text(points, &[]), source)
    }
}

/// Writes points (mm) in the profile format, with `header` lines as `#` comments.
pub fn to_text(points: &[(f64, f64)], header: &[String]) -> String {
    let mut s = String::new();
    for h in header {
        if h.is_empty() {
            s.push_str("#\n");
        } else {
            s.push_str("# ");
            s.push_str(h);
            s.push('\n');
        }
    }
    for (y, z) in points {
        s.push_str(&format!("{y:.6} {z:.6}\n"));
    }
    s
}

/// Monotone piecewise-cubic Hermite interpolation (Fritsch–Carlson, as scipy's
/// `PchipInterpolator`): C¹, exact on straight lines, and never overshoots the data, so a
/// measured profile with noise or kinks does not grow spurious bumps between its points.
#[derive(Debug, Clone)]
pub struct Pchip {
    y: Vec<f64>,
    z: Vec<f64>,
    d: Vec<f64>,
}

impl Pchip {
    /// The interpolant of a profile (at least 2 points, strictly increasing y).
    pub fn new(profile: &Profile) -> Self {
        let (y, z) = (profile.y_m.clone(), profile.z_m.clone());
        let n = y.len();
        let h: Vec<f64> = (0..n - 1).map(|k| y[k + 1] - y[k]).collect();
        let s: Vec<f64> = (0..n - 1).map(|k| (z[k + 1] - z[k]) / h[k]).collect();
        let mut d = vec![0.0; n];
        if n == 2 {
            d = vec![s[0]; 2];
        } else {
            for k in 1..n - 1 {
                if s[k - 1] * s[k] > 0.0 {
                    // SOURCE: Fritsch & Butland (1984), weighted harmonic mean of the slopes.
                    let w1 = 2.0 * h[k] + h[k - 1];
                    let w2 = h[k] + 2.0 * h[k - 1];
                    d[k] = (w1 + w2) / (w1 / s[k - 1] + w2 / s[k]);
                }
            }
            d[0] = end_slope(h[0], h[1], s[0], s[1]);
            d[n - 1] = end_slope(h[n - 2], h[n - 3], s[n - 2], s[n - 3]);
        }
        Self { y, z, d }
    }

    /// The profile's lateral range, m.
    pub fn range(&self) -> (f64, f64) {
        (self.y[0], self.y[self.y.len() - 1])
    }

    /// Value and slope at `y` (clamped to the range).
    pub fn eval(&self, y: f64) -> (f64, f64) {
        let (lo, hi) = self.range();
        let y = y.clamp(lo, hi);
        let k = match self.y.partition_point(|&v| v <= y) {
            0 => 0,
            p => (p - 1).min(self.y.len() - 2),
        };
        let h = self.y[k + 1] - self.y[k];
        let t = (y - self.y[k]) / h;
        let (z0, z1, d0, d1) = (self.z[k], self.z[k + 1], self.d[k] * h, self.d[k + 1] * h);
        let t2 = t * t;
        let t3 = t2 * t;
        let z = (2.0 * t3 - 3.0 * t2 + 1.0) * z0
            + (t3 - 2.0 * t2 + t) * d0
            + (-2.0 * t3 + 3.0 * t2) * z1
            + (t3 - t2) * d1;
        let dz = ((6.0 * t2 - 6.0 * t) * z0
            + (3.0 * t2 - 4.0 * t + 1.0) * d0
            + (-6.0 * t2 + 6.0 * t) * z1
            + (3.0 * t2 - 2.0 * t) * d1)
            / h;
        (z, dz)
    }
}

/// SOURCE: scipy `PchipInterpolator._edge_case`: the non-centred three-point formula,
/// limited so that the end slope keeps the data's shape.
fn end_slope(h0: f64, h1: f64, s0: f64, s1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
    if d * s0 <= 0.0 {
        0.0
    } else if s0 * s1 <= 0.0 && d.abs() > 3.0 * s0.abs() {
        3.0 * s0
    } else {
        d
    }
}

/// The sampling step of profiles for the contact search: 0.1 mm.
///
/// SOURCE: railslip's choice. Fine enough that the gap function's minimum, refined by a
/// parabola through the samples, locates the contact to a few µm; coarse enough that a
/// table of 161 shifts builds in well under a second.
pub const SAMPLE_STEP_M: f64 = 1.0e-4;

/// A profile sampled on a uniform lateral grid of [`SAMPLE_STEP_M`] in its own frame.
#[derive(Debug, Clone)]
pub struct Sampled {
    /// The interpolant the samples come from.
    pub pchip: Pchip,
    /// Sample lateral coordinates, m.
    pub y_m: Vec<f64>,
    /// Sample vertical coordinates, m.
    pub z_m: Vec<f64>,
}

impl Sampled {
    /// Samples `profile` at every multiple of [`SAMPLE_STEP_M`] inside its range.
    pub fn new(profile: &Profile) -> Self {
        let pchip = Pchip::new(profile);
        let (lo, hi) = pchip.range();
        let first = (lo / SAMPLE_STEP_M).ceil() as i64;
        let last = (hi / SAMPLE_STEP_M).floor() as i64;
        let y_m: Vec<f64> = (first..=last).map(|k| k as f64 * SAMPLE_STEP_M).collect();
        let z_m = y_m.iter().map(|&y| pchip.eval(y).0).collect();
        Self { pchip, y_m, z_m }
    }

    /// The tangent angle (rad, from the +y axis towards +z) and the signed curvature (1/m,
    /// positive where the profile bends down, i.e. convex for a body lying below the curve
    /// in its own z) at lateral position `y`.
    ///
    /// The curvature is fitted by least squares: the samples within [`STENCIL_HALF_M`] of
    /// the point (at least two on each side) are put into the local tangent–normal frame
    /// and a parabola `n = c0 + c1·t + c2·t²` is fitted; κ = −2·c2 / (1 + c1²)^{3/2}. The
    /// local frame keeps the fit well-conditioned on a steep flange; a straight (conical)
    /// profile gives 0 to rounding.
    pub fn tangent_and_curvature(&self, y: f64) -> (f64, f64) {
        let (z, dz) = self.pchip.eval(y);
        let norm = (1.0 + dz * dz).sqrt();
        let (ty, tz) = (1.0 / norm, dz / norm);
        let n = self.y_m.len();
        let centre = self.y_m.partition_point(|&v| v < y).min(n - 1);
        let near = |k: usize| {
            let (dy, dzz) = (self.y_m[k] - y, self.z_m[k] - z);
            (dy * dy + dzz * dzz).sqrt() <= STENCIL_HALF_M
        };
        let mut lo = centre;
        while lo > 0 && (near(lo - 1) || centre - lo < 2) {
            lo -= 1;
        }
        let mut hi = centre;
        while hi + 1 < n && (near(hi + 1) || hi - centre < 2) {
            hi += 1;
        }
        // Normal equations of the least-squares parabola, in the local frame.
        let mut a = [[0.0f64; 3]; 3];
        let mut b = [0.0f64; 3];
        for k in lo..=hi {
            let (dy, dzz) = (self.y_m[k] - y, self.z_m[k] - z);
            let t = dy * ty + dzz * tz;
            let nn = -dy * tz + dzz * ty;
            let basis = [1.0, t, t * t];
            for r in 0..3 {
                for c in 0..3 {
                    a[r][c] += basis[r] * basis[c];
                }
                b[r] += basis[r] * nn;
            }
        }
        let base = tz.atan2(ty);
        match solve3(a, b) {
            Some([_, c1, c2]) => (base + c1.atan(), -2.0 * c2 / (1.0 + c1 * c1).powf(1.5)),
            None => (base, 0.0),
        }
    }
}

/// The half-length of the curvature-fit stencil along the profile: 1 mm.
///
/// SOURCE: railslip's choice. Short against the radii that matter (13 mm gauge corner: the
/// stencil spans ±4.4°), long enough to average the interpolant's piecewise second
/// derivative over several input points.
pub const STENCIL_HALF_M: f64 = 1.0e-3;

/// Solves a 3×3 system by Gaussian elimination with partial pivoting; `None` if singular.
fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> Option<[f64; 3]> {
    for col in 0..3 {
        let pivot = (col..3).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let pivot_row = a[col];
        for row in col + 1..3 {
            let f = a[row][col] / pivot_row[col];
            for (x, p) in a[row].iter_mut().zip(pivot_row).skip(col) {
                *x -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; 3];
    for row in (0..3).rev() {
        let s: f64 = (row + 1..3).map(|c| a[row][c] * x[c]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Profile, ProfileError> {
        Profile::parse(text, "test.prf")
    }

    fn line_profile(n: usize) -> String {
        (0..n)
            .map(|i| format!("{} {}\n", i, -0.05 * i as f64))
            .collect()
    }

    #[test]
    fn reads_comments_blank_lines_and_converts_to_metres() {
        let text = format!("# header\n\n  {}# trailing comment\n", line_profile(12));
        let p = parse(&text).unwrap();
        assert_eq!(p.y_m.len(), 12);
        assert_eq!(p.y_m[3], 3e-3);
        assert!((p.z_m[2] + 0.1e-3).abs() < 1e-18);
    }

    #[test]
    fn rejects_one_or_three_columns_with_the_line() {
        let e = parse(&format!("# c\n{}5\n", line_profile(12))).unwrap_err();
        assert_eq!(e.line, Some(14));
        assert!(e.to_string().starts_with("test.prf:14: expected 2"), "{e}");
        assert!(e.message.contains("found 1"), "{e}");
        let e = parse(&format!("{}20 1 2\n", line_profile(12))).unwrap_err();
        assert_eq!(e.line, Some(13));
        assert!(e.message.contains("found 3"), "{e}");
    }

    #[test]
    fn rejects_non_numbers_nan_and_infinity() {
        let e = parse(&format!("{}20 abc\n", line_profile(12))).unwrap_err();
        assert_eq!(e.to_string(), "test.prf:13: z = 'abc' is not a number");
        let e = parse(&format!("{}NaN 1\n", line_profile(12))).unwrap_err();
        assert_eq!(e.to_string(), "test.prf:13: y = NaN is not a finite number");
        let e = parse(&format!("{}20 inf\n", line_profile(12))).unwrap_err();
        assert_eq!(e.line, Some(13));
        let e = parse(&format!("{}20,1\n", line_profile(12))).unwrap_err();
        assert!(e.message.contains("found 1"), "{e}");
    }

    #[test]
    fn rejects_non_monotone_and_repeated_y() {
        let e = parse(&format!("{}11 0\n", line_profile(12))).unwrap_err();
        assert_eq!(e.line, Some(13));
        assert!(e.message.contains("y = 11 mm does not increase"), "{e}");
        assert!(e.message.contains("line 12 has y = 11 mm"), "{e}");
        let e = parse("0 0\n2 0\n1 0\n").unwrap_err();
        assert_eq!(e.line, Some(3));
    }

    #[test]
    fn rejects_too_few_points() {
        let e = parse(&line_profile(MIN_POINTS - 1)).unwrap_err();
        assert_eq!(e.line, None);
        assert_eq!(
            e.to_string(),
            "test.prf: 9 points, a profile needs at least 10"
        );
        assert!(parse(&line_profile(MIN_POINTS)).is_ok());
        assert!(parse("# nothing\n").is_err());
    }

    #[test]
    fn unreadable_file_names_the_path() {
        let e =
            Profile::read(Path::new("/nonexistent/railslip/wheel.prf"), Body::Wheel).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("/nonexistent/railslip/wheel.prf: cannot read:"),
            "{e}"
        );
    }

    #[test]
    fn shipped_profiles_parse() {
        for (spec, wheel) in [
            ("new", true),
            ("cone", true),
            ("worn", true),
            ("measured-worn", true),
            ("default", false),
            ("measured-high", false),
            ("measured-low", false),
        ] {
            let p = if wheel {
                Profile::wheel(spec)
            } else {
                Profile::rail(spec)
            }
            .unwrap();
            assert!(p.y_m.len() > 100, "{spec}");
        }
    }

    #[test]
    fn pchip_is_exact_on_a_line_and_does_not_overshoot_a_step() {
        let p = parse(&line_profile(12)).unwrap();
        let f = Pchip::new(&p);
        let (z, dz) = f.eval(4.37e-3);
        assert!((z + 0.05 * 4.37e-3).abs() < 1e-15);
        assert!((dz + 0.05).abs() < 1e-12);
        let text: String = (0..12)
            .map(|i| format!("{i} {}\n", if i < 6 { 0 } else { 1 }))
            .collect();
        let f = Pchip::new(&parse(&text).unwrap());
        for k in 0..=110 {
            let z = f.eval(k as f64 * 1e-4).0;
            assert!((-1e-15..=1e-3 + 1e-15).contains(&z), "overshoot {z}");
        }
    }

    #[test]
    fn curvature_fit_recovers_circles_and_lines() {
        // A convex circle of radius 13 mm, sampled every 2° (as a gauge corner), and
        // measured at a steep point (60° slope) and at the crest.
        let r = 13.0;
        let pts: Vec<(f64, f64)> = (-80..=80)
            .step_by(2)
            .map(|deg| {
                let a = (deg as f64).to_radians();
                (r * a.sin(), r * a.cos())
            })
            .collect();
        let s = Sampled::new(&Profile::from_points_mm(&pts, "circle").unwrap());
        for deg in [0.0f64, 30.0, 60.0] {
            let y = r * deg.to_radians().sin() * 1e-3;
            let (angle, k) = s.tangent_and_curvature(y);
            // 2 %: the points are 0.45 mm apart on a 13 mm radius.
            assert!((k - 1.0 / 13e-3).abs() < 0.02 / 13e-3, "{deg}°: κ = {k}");
            assert!((angle + deg.to_radians()).abs() < 2e-3, "{deg}°: {angle}");
        }
        let s = Sampled::new(&parse(&line_profile(40)).unwrap());
        let (angle, k) = s.tangent_and_curvature(20.3e-3);
        assert!(k.abs() < 1e-9, "{k}");
        assert!((angle + 0.05f64.atan()).abs() < 1e-12);
    }
}

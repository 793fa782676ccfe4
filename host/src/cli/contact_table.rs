//! `railslip contact table`: the contact-geometry table of a wheel/rail profile pair.
//!
//! Builds the table on core's shift grid (±20 mm at 0.25 mm, 161 shifts), checks that core
//! accepts it, and reports the equivalent conicity, the flange-contact onsets and the
//! table. `--csv FILE` also writes the table as CSV, one row per shift.
//!
//! JSON keys (one object): `wheel`, `rail` (sources), `gauge_m`, `back_to_back_m`,
//! `wheel_radius_m`, `rail_inclination`, `equivalent_conicity`, `conicity_amplitude_m`,
//! `flangeway_clearance_m` (the smaller side), `flangeway_clearance_per_side_m` (`left`,
//! `right`), `flange_contact_onset_m` (`left`, `right`: the first shift at
//! which the flange carries the rigid contact; null if none), `flange_point_onset_m`
//! (the first shift with a flange point within the 0.5 mm gap tolerance),
//! and the arrays `shift_m`, `wheelset_roll_rad`, `wheelset_rise_m`,
//! `rolling_radius_difference_m`, and per wheel (`left`, `right`): `rolling_radius_m`,
//! `contact_angle_rad`, `wheel_contact_y_m`, `rail_contact_y_m`, `wheel_curvature_per_m`,
//! `rail_curvature_per_m`, `tread_gap_m`, `flange_contact` (bool), and the flange point's
//! `flange_rolling_radius_m`, `flange_contact_angle_rad`, `flange_wheel_contact_y_m`,
//! `flange_rail_contact_y_m`, `flange_wheel_curvature_per_m`,
//! `flange_rail_curvature_per_m`, `flange_gap_m` (null where there is none). The plain
//! per-wheel arrays are the tread point: `tread_contact` says whether it is present, and
//! its values are null where it is not (the flange alone carries the wheel). See
//! [`crate::contact_table`] for the conventions.

use railslip_core::Side;
use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use railslip_core::contact::table::{ContactGeometry, ContactPoint};
use serde::Serialize;

use super::output::{Report, emit};
use crate::HostError;
use crate::contact_table::conicity::DEFAULT_AMPLITUDE_M;
use crate::contact_table::curving::{self, PAPER_RADIUS_M, Reach, RigidBogie};
use crate::contact_table::placement::{DEFAULT_GAUGE_M, DEFAULT_WHEEL_RADIUS_M};
use crate::contact_table::{BuiltTable, Profile, TableOptions, Wheelset, build_per_rail};

/// Arguments of `railslip contact table`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
// NOTE: the field docs are the `--help` text, which clap prints verbatim, so their unit
// brackets ([N], [m]) stay unescaped; rustdoc would read them as links.
#[allow(rustdoc::broken_intra_doc_links)]
pub struct TableArgs {
    /// Wheel profile: `new` (worn shape), `cone` (1:20), `worn` (hollow) or `measured-worn`
    /// (CONTACT testbank) for the shipped ones, or a profile file (two columns, y from the
    /// flange back and radius offset z, in mm; or a MiniProf `.whl` or CONTACT `.prw`
    /// file). Write `./new` for a file of that name.
    #[arg(long, value_name = "FILE|new|cone|worn|measured-worn")]
    pub wheel: String,
    /// Rail profile of both rails: `default` for the shipped AS60-like head,
    /// `measured-high` or `measured-low` (CONTACT testbank), or a profile file (two
    /// columns, y from the rail centreline and height z, in mm, upright; or a MiniProf
    /// `.ban` file).
    #[arg(
        long,
        value_name = "FILE|default|measured-high|measured-low",
        default_value = "default"
    )]
    pub rail: String,
    /// Profile of the left rail (+y side), instead of `--rail`.
    #[arg(long = "rail-left", value_name = "FILE|NAME")]
    pub rail_left: Option<String>,
    /// Profile of the right rail (−y side), instead of `--rail`. In a left-hand curve (the
    /// scenarios' default direction) the right rail is the high rail.
    #[arg(long = "rail-right", value_name = "FILE|NAME")]
    pub rail_right: Option<String>,
    /// Track gauge between the gauge faces 14 mm below the rail top [m].
    #[arg(long = "gauge", value_name = "M", default_value_t = DEFAULT_GAUGE_M)]
    pub gauge_m: f64,
    /// Wheelset back-to-back (flange-back) spacing [m]. Default: gauge − 0.076 m.
    #[arg(long = "back-to-back", value_name = "M")]
    pub back_to_back_m: Option<f64>,
    /// Nominal rolling radius, the radius at the wheel profile's z = 0 [m].
    #[arg(long = "wheel-radius", value_name = "M", default_value_t = DEFAULT_WHEEL_RADIUS_M)]
    pub wheel_radius_m: f64,
    /// Rail inclination towards the track centre, as `1:N` or as a tangent (0 = upright).
    #[arg(
        long = "rail-inclination",
        value_name = "1:N|TAN",
        default_value = "1:20",
        value_parser = parse_inclination
    )]
    pub rail_inclination: f64,
    /// Curve radius at which the rigid-bogie rolling-radius requirement is stated [m].
    #[arg(long = "curve-radius", value_name = "M", default_value_t = PAPER_RADIUS_M)]
    pub curve_radius_m: f64,
    /// Which rail is the outer (high) one for the requirement: `left` or `right` (a
    /// left-hand curve's high rail is the right one).
    #[arg(long = "outer", value_name = "left|right", default_value = "right", value_parser = ["left", "right"])]
    pub outer: String,
    /// Amplitude of the equivalent-conicity linearisation [m].
    #[arg(long = "amplitude", value_name = "M", default_value_t = DEFAULT_AMPLITUDE_M)]
    pub conicity_amplitude_m: f64,
    /// Also write the table to this CSV file, one row per shift.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

/// `1:N` → 1/N, or a plain number.
fn parse_inclination(s: &str) -> Result<f64, String> {
    match s.split_once(':') {
        Some((one, n)) => {
            let one: f64 = one
                .trim()
                .parse()
                .map_err(|_| format!("'{s}' is not 1:N"))?;
            let n: f64 = n.trim().parse().map_err(|_| format!("'{s}' is not 1:N"))?;
            if one != 1.0 || !(n.is_finite() && n >= 10.0) {
                return Err(format!("'{s}': expected 1:N with N ≥ 10 (e.g. 1:20, 1:40)"));
            }
            Ok(1.0 / n)
        }
        None => s
            .trim()
            .parse()
            .map_err(|_| format!("'{s}' is not a number or 1:N")),
    }
}

pub(super) fn run(args: TableArgs, json: bool) -> Result<(), HostError> {
    let wheel = Profile::wheel(&args.wheel)?;
    let left_spec = args.rail_left.as_deref().unwrap_or(&args.rail);
    let right_spec = args.rail_right.as_deref().unwrap_or(&args.rail);
    let left_rail = Profile::rail(left_spec)?;
    let right_rail = if right_spec == left_spec {
        left_rail.clone()
    } else {
        Profile::rail(right_spec)?
    };
    let options = TableOptions {
        wheelset: Wheelset {
            gauge_m: args.gauge_m,
            back_to_back_m: args.back_to_back_m,
            wheel_radius_m: args.wheel_radius_m,
            rail_inclination: args.rail_inclination,
        },
        conicity_amplitude_m: args.conicity_amplitude_m,
    };
    let table = build_per_rail(&wheel, &left_rail, &right_rail, &options)?;
    // NOTE: the table must be one core accepts; checking here keeps a bad table from ever
    // reaching a scenario.
    table
        .to_core()
        .map_err(|e| HostError::Usage(format!("the built table fails core's validation: {e}")))?;
    let rail_spec = if left_spec == right_spec {
        left_spec.to_owned()
    } else {
        format!("left {left_spec}, right {right_spec}")
    };
    if !(args.curve_radius_m.is_finite() && args.curve_radius_m > 0.0) {
        return Err(HostError::Usage(format!(
            "--curve-radius {} must be a positive number of metres",
            args.curve_radius_m
        )));
    }
    let outer = if args.outer == "left" {
        Side::Left
    } else {
        Side::Right
    };
    let bogie = RigidBogie::for_table(&table, outer, args.curve_radius_m)
        .map_err(|e| HostError::Usage(format!("the rigid-bogie requirement: {e}")))?;
    let required = bogie.required_m();
    let rigid_bogie = RigidBogieReport {
        radius_m: bogie.radius_m,
        outer_rail: outer.name(),
        a_over_b: bogie.a_over_b,
        c22_over_c11: bogie.c22_over_c11,
        required_rolling_radius_difference_m: required,
        reach: match curving::reach(&table, outer, required) {
            Reach::Reached { shift_m } => ReachReport::reached(shift_m, None),
            Reach::FlangeFirst {
                shift_m,
                tread_dr_m,
            } => ReachReport::failed("flange_first", shift_m, tread_dr_m),
            Reach::Jump {
                shift_m,
                tread_dr_m,
            } => ReachReport::failed("jump", shift_m, tread_dr_m),
            Reach::NotInRange => ReachReport {
                verdict: "not_in_range",
                shift_m: None,
                tread_rolling_radius_difference_m: None,
            },
        },
    };
    let mut report = TableReport::new(&args.wheel, &rail_spec, &table);
    report.rigid_bogie = rigid_bogie;
    if let Some(path) = &args.csv {
        std::fs::write(path, csv(&table)).map_err(|source| HostError::write(path, source))?;
    }
    emit(&report, json)
}

/// The rigid-bogie requirement and where the table meets it ([`curving`]).
#[derive(Debug, Serialize)]
struct RigidBogieReport {
    radius_m: f64,
    outer_rail: &'static str,
    a_over_b: f64,
    c22_over_c11: f64,
    required_rolling_radius_difference_m: f64,
    reach: ReachReport,
}

/// `verdict`: `reached`, `flange_first`, `jump` or `not_in_range`; `shift_m`: where.
#[derive(Debug, Serialize)]
struct ReachReport {
    verdict: &'static str,
    shift_m: Option<f64>,
    /// |Δr| just before a flange contact or a jump, m.
    tread_rolling_radius_difference_m: Option<f64>,
}

impl ReachReport {
    fn reached(shift_m: f64, tread: Option<f64>) -> Self {
        Self {
            verdict: "reached",
            shift_m: Some(shift_m),
            tread_rolling_radius_difference_m: tread,
        }
    }

    fn failed(verdict: &'static str, shift_m: f64, tread_dr_m: f64) -> Self {
        Self {
            verdict,
            shift_m: Some(shift_m),
            tread_rolling_radius_difference_m: Some(tread_dr_m),
        }
    }
}

/// The flange-contact onsets, m.
#[derive(Debug, Serialize)]
struct Onset {
    left: Option<f64>,
    right: Option<f64>,
}

/// One wheel's arrays.
#[derive(Debug, Serialize)]
struct WheelArrays {
    tread_contact: Vec<bool>,
    rolling_radius_m: Vec<Option<f64>>,
    contact_angle_rad: Vec<Option<f64>>,
    wheel_contact_y_m: Vec<Option<f64>>,
    rail_contact_y_m: Vec<Option<f64>>,
    wheel_curvature_per_m: Vec<Option<f64>>,
    rail_curvature_per_m: Vec<Option<f64>>,
    tread_gap_m: Vec<Option<f64>>,
    flange_contact: Vec<bool>,
    flange_rolling_radius_m: Vec<Option<f64>>,
    flange_contact_angle_rad: Vec<Option<f64>>,
    flange_wheel_contact_y_m: Vec<Option<f64>>,
    flange_rail_contact_y_m: Vec<Option<f64>>,
    flange_wheel_curvature_per_m: Vec<Option<f64>>,
    flange_rail_curvature_per_m: Vec<Option<f64>>,
    flange_gap_m: Vec<Option<f64>>,
}

impl WheelArrays {
    fn new(nodes: &[ContactGeometry]) -> Self {
        let t =
            |f: fn(&ContactPoint) -> f64| nodes.iter().map(|n| n.tread.as_ref().map(f)).collect();
        let fl =
            |f: fn(&ContactPoint) -> f64| nodes.iter().map(|n| n.flange.as_ref().map(f)).collect();
        Self {
            tread_contact: nodes.iter().map(|n| n.tread.is_some()).collect(),
            rolling_radius_m: t(|p| p.rolling_radius_m),
            contact_angle_rad: t(|p| p.contact_angle_rad),
            wheel_contact_y_m: t(|p| p.wheel_y_m),
            rail_contact_y_m: t(|p| p.rail_y_m),
            wheel_curvature_per_m: t(|p| p.wheel_curvature_per_m),
            rail_curvature_per_m: t(|p| p.rail_curvature_per_m),
            tread_gap_m: t(|p| p.gap_m),
            flange_contact: nodes.iter().map(|n| n.flange.is_some()).collect(),
            flange_rolling_radius_m: fl(|p| p.rolling_radius_m),
            flange_contact_angle_rad: fl(|p| p.contact_angle_rad),
            flange_wheel_contact_y_m: fl(|p| p.wheel_y_m),
            flange_rail_contact_y_m: fl(|p| p.rail_y_m),
            flange_wheel_curvature_per_m: fl(|p| p.wheel_curvature_per_m),
            flange_rail_curvature_per_m: fl(|p| p.rail_curvature_per_m),
            flange_gap_m: fl(|p| p.gap_m),
        }
    }
}

/// The report of `railslip contact table`.
#[derive(Debug, Serialize)]
struct TableReport {
    wheel: String,
    rail: String,
    gauge_m: f64,
    back_to_back_m: f64,
    wheel_radius_m: f64,
    rail_inclination: f64,
    equivalent_conicity: f64,
    conicity_amplitude_m: f64,
    flangeway_clearance_m: Option<f64>,
    flangeway_clearance_per_side_m: Onset,
    flange_contact_onset_m: Onset,
    flange_point_onset_m: Onset,
    shift_m: Vec<f64>,
    wheelset_roll_rad: Vec<f64>,
    wheelset_rise_m: Vec<f64>,
    rolling_radius_difference_m: Vec<f64>,
    left: WheelArrays,
    right: WheelArrays,
    rigid_bogie: RigidBogieReport,
    #[serde(skip)]
    sources: (String, String, String),
}

impl TableReport {
    fn new(wheel: &str, rail: &str, t: &BuiltTable) -> Self {
        Self {
            wheel: wheel.to_owned(),
            rail: rail.to_owned(),
            gauge_m: t.wheelset.gauge_m,
            back_to_back_m: t.wheelset.back_to_back_m.unwrap_or(f64::NAN),
            wheel_radius_m: t.wheelset.wheel_radius_m,
            rail_inclination: t.wheelset.rail_inclination,
            equivalent_conicity: t.equivalent_conicity,
            conicity_amplitude_m: t.conicity_amplitude_m,
            flangeway_clearance_m: t.flangeway_clearance_m,
            flangeway_clearance_per_side_m: Onset {
                left: t.flangeway_clearance_per_side_m[0],
                right: t.flangeway_clearance_per_side_m[1],
            },
            flange_contact_onset_m: Onset {
                left: t.flange_contact_onset_m(Side::Left),
                right: t.flange_contact_onset_m(Side::Right),
            },
            flange_point_onset_m: Onset {
                left: t.flange_point_onset_m(Side::Left),
                right: t.flange_point_onset_m(Side::Right),
            },
            shift_m: t.shift_m.clone(),
            wheelset_roll_rad: t.pose.iter().map(|p| p.roll_rad).collect(),
            wheelset_rise_m: t.pose.iter().map(|p| p.rise_m).collect(),
            rolling_radius_difference_m: t.rolling_radius_difference_m.clone(),
            left: WheelArrays::new(&t.left),
            right: WheelArrays::new(&t.right),
            rigid_bogie: RigidBogieReport {
                radius_m: f64::NAN,
                outer_rail: "right",
                a_over_b: f64::NAN,
                c22_over_c11: f64::NAN,
                required_rolling_radius_difference_m: f64::NAN,
                reach: ReachReport {
                    verdict: "not_in_range",
                    shift_m: None,
                    tread_rolling_radius_difference_m: None,
                },
            },
            sources: (
                t.wheel_source.clone(),
                t.rail_source.clone(),
                t.right_rail_source.clone(),
            ),
        }
    }
}

fn mm(v: Option<f64>) -> String {
    v.map_or_else(|| "none".to_owned(), |v| format!("{:+.2} mm", v * 1e3))
}

impl Report for TableReport {
    fn human(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "contact-geometry table");
        let _ = writeln!(s, "wheel profile            {}", self.sources.0);
        if self.sources.1 == self.sources.2 {
            let _ = writeln!(s, "rail profile             {}", self.sources.1);
        } else {
            let _ = writeln!(s, "left rail profile        {}", self.sources.1);
            let _ = writeln!(s, "right rail profile       {}", self.sources.2);
        }
        let _ = writeln!(
            s,
            "gauge                    {:.1} mm (back-to-back {:.1} mm)",
            self.gauge_m * 1e3,
            self.back_to_back_m * 1e3
        );
        let incl = if self.rail_inclination > 0.0 {
            format!("1:{:.0}", 1.0 / self.rail_inclination)
        } else {
            "upright".to_owned()
        };
        let _ = writeln!(
            s,
            "nominal rolling radius   {:.1} mm",
            self.wheel_radius_m * 1e3
        );
        let _ = writeln!(s, "rail inclination         {incl}");
        let _ = writeln!(
            s,
            "equivalent conicity      {:.4} (at {:.1} mm amplitude)",
            self.equivalent_conicity,
            self.conicity_amplitude_m * 1e3
        );
        let _ = writeln!(
            s,
            "flangeway clearance      left {}, right {} (wheelset centred)",
            mm(self.flangeway_clearance_per_side_m.left).trim_start_matches('+'),
            mm(self.flangeway_clearance_per_side_m.right).trim_start_matches('+')
        );
        let _ = writeln!(
            s,
            "flange contact from      left wheel {}, right wheel {} (rigid contact on the flange)",
            mm(self.flange_contact_onset_m.left),
            mm(self.flange_contact_onset_m.right)
        );
        let _ = writeln!(
            s,
            "flange point from        left wheel {}, right wheel {} (flange within 0.5 mm)",
            mm(self.flange_point_onset_m.left),
            mm(self.flange_point_onset_m.right)
        );
        let b = &self.rigid_bogie;
        let _ = writeln!(
            s,
            "rigid bogie, R {:.0} m     |dr| >= {:.2} mm (2 r0 (b0 + C22/C11 l^2/b0)/R, C22/C11 = {:.3} at a/b = {:.2}, {} rail outer)",
            b.radius_m,
            b.required_rolling_radius_difference_m * 1e3,
            b.c22_over_c11,
            b.a_over_b,
            b.outer_rail
        );
        let at = |v: Option<f64>| mm(v).trim_start_matches('+').to_owned();
        let _ = writeln!(
            s,
            "                         {}",
            match b.reach.verdict {
                "reached" => format!("reached on the tread at shift {}", mm(b.reach.shift_m)),
                "flange_first" => format!(
                    "NOT reached: flange contact at shift {} first, the tread gives |dr| = {}",
                    mm(b.reach.shift_m),
                    at(b.reach.tread_rolling_radius_difference_m)
                ),
                "jump" => format!(
                    "NOT reached: the contact jumps at shift {} first, |dr| = {} before",
                    mm(b.reach.shift_m),
                    at(b.reach.tread_rolling_radius_difference_m)
                ),
                _ => "NOT reached within the table".to_owned(),
            }
        );
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "shift_mm   dr_mm  roll_mrad |  left: r_mm  angle_deg points |  right: r_mm  angle_deg points"
        );
        for i in (0..self.shift_m.len()).step_by(8) {
            // The rigid contact (gap 0) of a wheel, and which points are in the table.
            let row = |w: &WheelArrays| {
                let tread =
                    w.tread_gap_m[i].map(|g| (g, w.rolling_radius_m[i], w.contact_angle_rad[i]));
                let flange = w.flange_gap_m[i].map(|g| {
                    (
                        g,
                        w.flange_rolling_radius_m[i],
                        w.flange_contact_angle_rad[i],
                    )
                });
                let rigid = match (tread, flange) {
                    (Some(t), Some(f)) => Some(if f.0 < t.0 { f } else { t }),
                    (t, f) => t.or(f),
                };
                let (r, a) = rigid.map_or((f64::NAN, f64::NAN), |(_, r, a)| {
                    (r.unwrap_or(f64::NAN), a.unwrap_or(f64::NAN))
                });
                let points = match (w.tread_contact[i], w.flange_contact[i]) {
                    (true, true) => "tread+flange",
                    (true, false) => "tread",
                    (false, true) => "flange",
                    (false, false) => "-",
                };
                format!("{:>12.3} {:>10.3} {:<6}", r * 1e3, a.to_degrees(), points)
            };
            let _ = writeln!(
                s,
                "{:>8.2} {:>7.3} {:>10.4} |{} |{}",
                self.shift_m[i] * 1e3,
                self.rolling_radius_difference_m[i] * 1e3,
                self.wheelset_roll_rad[i] * 1e3,
                row(&self.left),
                row(&self.right)
            );
        }
        let _ = writeln!(
            s,
            "(r and angle of the rigid contact; points: the contact points within 0.5 mm)"
        );
        let _ = writeln!(
            s,
            "(every 2 mm of {} shifts at {:.2} mm; the full table: --json or --csv FILE)",
            self.shift_m.len(),
            (self.shift_m[1] - self.shift_m[0]) * 1e3
        );
        s
    }
}

/// The table as CSV: a header, then one row per shift. A point's columns are empty where
/// the point is absent (`…_tread_contact` / `…_flange_contact` false).
pub fn csv(t: &BuiltTable) -> String {
    const POINT: [&str; 6] = [
        "rolling_radius_m",
        "contact_angle_rad",
        "wheel_contact_y_m",
        "rail_contact_y_m",
        "wheel_curvature_per_m",
        "rail_curvature_per_m",
    ];
    let mut header = vec![
        "shift_m".to_owned(),
        "wheelset_roll_rad".to_owned(),
        "wheelset_rise_m".to_owned(),
        "rolling_radius_difference_m".to_owned(),
    ];
    for side in Side::BOTH {
        header.push(format!("{side}_tread_contact"));
        for f in POINT {
            header.push(format!("{side}_{f}"));
        }
        header.push(format!("{side}_tread_gap_m"));
        header.push(format!("{side}_flange_contact"));
        for f in POINT {
            header.push(format!("{side}_flange_{f}"));
        }
        header.push(format!("{side}_flange_gap_m"));
    }
    let fields = |p: &ContactPoint| {
        [
            p.rolling_radius_m,
            p.contact_angle_rad,
            p.wheel_y_m,
            p.rail_y_m,
            p.wheel_curvature_per_m,
            p.rail_curvature_per_m,
            p.gap_m,
        ]
    };
    let mut out = header.join(",");
    out.push('\n');
    for i in 0..t.shift_m.len() {
        let mut row = vec![
            t.shift_m[i].to_string(),
            t.pose[i].roll_rad.to_string(),
            t.pose[i].rise_m.to_string(),
            t.rolling_radius_difference_m[i].to_string(),
        ];
        for side in Side::BOTH {
            let n = &t.nodes(side)[i];
            for point in [&n.tread, &n.flange] {
                row.push(point.is_some().to_string());
                match point {
                    Some(p) => row.extend(fields(p).iter().map(f64::to_string)),
                    None => row.extend(std::iter::repeat_n(String::new(), 7)),
                }
            }
        }
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact_table::placement::DEFAULT_RAIL_INCLINATION;

    #[test]
    fn inclination_accepts_ratio_and_tangent() {
        assert_eq!(parse_inclination("1:20"), Ok(0.05));
        assert_eq!(parse_inclination("1:40"), Ok(0.025));
        assert_eq!(parse_inclination("0"), Ok(0.0));
        assert_eq!(parse_inclination("0.05"), Ok(0.05));
        assert!(parse_inclination("1:0").is_err());
        assert!(parse_inclination("2:20").is_err());
        assert!(parse_inclination("abc").is_err());
    }

    #[test]
    fn default_rail_inclination_is_the_documented_one() {
        assert_eq!(parse_inclination("1:20"), Ok(DEFAULT_RAIL_INCLINATION));
    }
}

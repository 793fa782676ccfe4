//! `railslip report --out FILE.md`: every built-in paper scenario run, and the paper's
//! findings set against railslip's, marked reproduced, partial or not with their criteria
//! and mechanisms, the frequencies and wavelengths, and the calibrated parameters.
//!
//! - [`findings`]: the paper's findings as checks on the summaries of its scenarios;
//! - [`runs`]: the report's scenario runs.

pub mod findings;
pub mod runs;

use std::fmt::Write as _;

use railslip_core::wagon::{CALIBRATED_CENTRE_BOWL_MU, CALIBRATED_WEDGE_MU};

use self::findings::{Finding, Outcome};
use crate::run::Summary;

/// The calibrated parameters and why (the values live in core's `WagonParams`).
pub fn calibrated() -> Vec<(String, String)> {
    vec![
        (
            "wagon.wheelset.axle_roll_bending_n_m_per_rad, axle_yaw_bending_n_m_per_rad = 2.642e7 N m/rad".into(),
            "2EI/b0 for a Ø 0.165 m axle: the wheel-roll DOF turns a wheel about the wheelset \
             centre, so each half axle is a cantilever whose tip both tilts and deflects. The \
             earlier EI/(2b0) = 6.6e6 counted the tilt alone; with it, flange forces bent the \
             wheels by ~6 mrad and drove a speed-independent 28 Hz wheel-bounce limit cycle on \
             every curve (normal force swinging ±70 %)."
                .into(),
        ),
        (
            format!("wagon.centre_bowl.mu = {CALIBRATED_CENTRE_BOWL_MU}"),
            "low end of the documented dry range 0.2–0.4, chosen on the 1:20 cone wheel at \
             32 modes, where 0.4 made the trailing wheelset slip on the 240 m curve. Checked \
             at the default (docs/bogie-parameters.md): with the wedge at 0.4 the trailing \
             wheels stick on the 240 m curve at 0.2 and 0.3, and wheelset 4's low wheel \
             slides at 0.4; no wheel slips on the 420 m curve at any of them."
                .into(),
        ),
        (
            format!("wagon.wedge.mu = {CALIBRATED_WEDGE_MU}"),
            "top of the documented 0.3–0.4 range, chosen on the 1:20 cone wheel at 32 modes \
             for fewer micro-slips of the leading wheelset on the 420 m curve (4 against 19 \
             events). Checked at the default: 0.3 keeps the trailing wheels sticking at \
             centre-bowl μ 0.2 but not at 0.3 or 0.4."
                .into(),
        ),
    ]
}

/// The report as Markdown.
pub fn markdown(summaries: &[Summary], findings: &[Finding]) -> String {
    let mut md = String::new();
    let count = |o: Outcome| findings.iter().filter(|f| f.outcome == o).count();
    let _ = writeln!(md, "# railslip against the paper\n");
    let _ = writeln!(
        md,
        "railslip {} ran {} scenarios. Of the paper's {} findings checked here it reproduces \
         {}, {} in part and {} not. Each finding's criterion is stated beside it and was fixed \
         before the run; a wheel stick-slips only with repeated stick → slip → stick cycles \
         over the arc (docs/contact-accounting.md). Nothing was tuned beyond the calibrated \
         parameters listed at the end.\n",
        env!("CARGO_PKG_VERSION"),
        summaries.len(),
        findings.len(),
        count(Outcome::Reproduced),
        count(Outcome::Partial),
        count(Outcome::Not),
    );
    let _ = writeln!(md, "## Findings\n");
    let _ = writeln!(
        md,
        "| # | scenario | paper | criterion | railslip | outcome |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|");
    for f in findings {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            f.id,
            f.scenarios,
            f.paper,
            f.criterion,
            f.railslip,
            match f.outcome {
                Outcome::Reproduced => "reproduced".to_string(),
                o => format!("**{}**", o.name()),
            }
        );
    }
    let _ = writeln!(md, "\n## Mechanisms\n");
    let _ = writeln!(
        md,
        "The verdict of each wheel concerned, per contact point: its slip fraction f over \
         the arc body, its completed cycles and its mean normal force.\n"
    );
    for f in findings {
        let _ = writeln!(md, "- **{}.** {}", f.id, f.mechanism);
    }
    let _ = writeln!(md, "\n## Frequencies and wavelengths (leading wheelset)\n");
    let _ = writeln!(
        md,
        "| scenario | speed (m/s) | sleeper passing (Hz) | high rail (Hz) | λ high (m) | low rail (Hz) | λ low (m) |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|");
    let opt = |x: Option<f64>, p: usize| x.map_or_else(|| "–".to_string(), |v| format!("{v:.p$}"));
    for s in summaries {
        let w = |side: &str| s.wheels.iter().find(|w| w.wheelset == 1 && w.side == side);
        let (h, l) = (w("high"), w("low"));
        let _ = writeln!(
            md,
            "| {} | {:.2} | {:.2} | {} | {} | {} | {} |",
            s.scenario,
            s.speed_m_s,
            s.sleeper_passing_hz,
            opt(h.and_then(|w| w.dominant_hz), 2),
            opt(h.and_then(|w| w.wavelength_m), 3),
            opt(l.and_then(|w| w.dominant_hz), 2),
            opt(l.and_then(|w| w.wavelength_m), 3),
        );
    }
    let _ = writeln!(md, "\n## Calibrated parameters\n");
    for (what, why) in calibrated() {
        let _ = writeln!(md, "- `{what}`: {why}");
    }
    let _ = writeln!(
        md,
        "\nEvery other value is from docs/parameters.md, with its provenance in core's \
         parameter docs. The paper's own wagon table (its Appendix) could not be read, so \
         parameter-for-parameter agreement with the paper's model is not claimed.\n"
    );
    md
}

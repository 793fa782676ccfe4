//! The default resolution against its refinements — twice the modes, half the step, twice
//! the window at twice the modes — on the paper's 240 m and 420 m cases: every per-wheel quantity `run` reports within the
//! study's tolerances (`host/src/converge`), and no wheel's slip onsets per metre moved by
//! more than 5 % by halving the step. The default (256 modes, 2.5e-5 s, 30 bays) is the
//! smallest resolution the study marks converged on both cases.

use std::sync::OnceLock;

use railslip::converge::{Point, Resolution, assess};
use railslip::run::{RunOptions, simulate};
use railslip::scenario::Scenario;

/// The run of `base` at `r`.
fn point(base: &Scenario, r: Resolution) -> Point {
    let s = base
        .with("modes", &r.modes.to_string())
        .and_then(|s| s.with("window_bays", &r.window_bays.to_string()))
        .and_then(|s| s.with("step_s", &format!("{:e}", r.step_s)))
        .expect("resolution");
    // NOTE: a resolution the stability check refuses is a point the study skips, as
    // `railslip converge` lists it.
    let outcome = simulate(&s, RunOptions::default(), &mut |_| {})
        .map(|r| r.summary)
        .map_err(|e| e.to_string());
    Point {
        resolution: r,
        outcome,
        track: None,
    }
}

/// The built-in default of `name`.
fn default_of(name: &str) -> Resolution {
    let base = Scenario::resolve(name).expect("built-in");
    Resolution {
        modes: base.spec.modes,
        step_s: base.spec.step_s,
        window_bays: base.spec.window_bays,
    }
}

/// The default of `name` and its refinements, run: twice the modes, half the step, and
/// twice the window at twice the modes (the same modes per bay). A refinement in modes
/// that the stability check refuses at the default step is run at half the step, as
/// `railslip::converge::assess` takes it. Run once per case and shared by its tests.
fn study_runs(name: &'static str) -> &'static [Point] {
    static CASES: [(&str, OnceLock<Vec<Point>>); 2] = [
        ("paper-240m", OnceLock::new()),
        ("paper-420m", OnceLock::new()),
    ];
    let (_, cell) = CASES
        .iter()
        .find(|(n, _)| *n == name)
        .expect("a case of this test");
    cell.get_or_init(|| {
        let default = default_of(name);
        let more_modes = Resolution {
            modes: 2 * default.modes,
            ..default
        };
        let half_step = Resolution {
            step_s: 0.5 * default.step_s,
            ..default
        };
        let longer = Resolution {
            window_bays: 2 * default.window_bays,
            ..more_modes
        };
        let mut points = runs(name, &[default, more_modes, half_step, longer]);
        let refused: Vec<Resolution> = points
            .iter()
            .filter(|p| p.outcome.is_err() && p.resolution.modes > default.modes)
            .map(|p| Resolution {
                step_s: 0.5 * p.resolution.step_s,
                ..p.resolution
            })
            .collect();
        points.extend(runs(name, &refused));
        points
    })
}

/// `name` run at each of `resolutions`, in parallel.
fn runs(name: &str, resolutions: &[Resolution]) -> Vec<Point> {
    let base = Scenario::resolve(name).expect("built-in");
    std::thread::scope(|scope| {
        let handles: Vec<_> = resolutions
            .iter()
            .map(|r| {
                // NOTE: an ordinary thread: `plant::build` gives each construction a
                // thread with the stack it needs.
                scope.spawn(|| point(&base, *r))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("run thread"))
            .collect()
    })
}

/// Halving the step changes no wheel's stick → slip onsets per metre by more than 5 % (or
/// one onset per 200 m, for the wheels that barely slip).
fn onsets_converge_under_step_halving(name: &'static str) {
    let default = default_of(name);
    let points = study_runs(name);
    let at = |step_s: f64| {
        points
            .iter()
            .find(|p| p.resolution == Resolution { step_s, ..default })
            .and_then(|p| p.outcome.as_ref().ok())
            .expect("the default and its half step ran")
    };
    let (coarse, fine) = (at(default.step_s), at(0.5 * default.step_s));
    for (a, b) in coarse.wheels.iter().zip(fine.wheels.iter()) {
        let d = (a.onsets_per_m - b.onsets_per_m).abs();
        assert!(
            d <= 0.05 * a.onsets_per_m.max(b.onsets_per_m) || d <= 0.005,
            "{name}: wheelset {} {}: onsets per metre {} at h, {} at h/2",
            a.wheelset,
            a.side,
            a.onsets_per_m,
            b.onsets_per_m
        );
    }
}

fn default_is_converged(name: &'static str) {
    let default = default_of(name);
    let points = study_runs(name).to_vec();
    let i = points
        .iter()
        .position(|p| p.resolution == default)
        .expect("the default ran");
    let study = assess(name.into(), points);
    assert!(
        study.converged[i],
        "{name}: the default {} is not converged:\n{}",
        default.label(),
        study.table()
    );
}

/// Every value of 104 agrees with 512 @ 2.5e-5, with 256 @ 1.25e-5 and with the 60-bay
/// window at 512 modes.
#[test]
fn paper_240m_default_is_converged() {
    default_is_converged("paper-240m");
}

/// Every value of 104 agrees with 512 @ 2.5e-5, with 256 @ 1.25e-5 and with the 60-bay
/// window at 512 modes.
#[test]
fn paper_420m_default_is_converged() {
    default_is_converged("paper-420m");
}

#[test]
fn paper_420m_onsets_converge_under_step_halving() {
    onsets_converge_under_step_halving("paper-420m");
}

#[test]
fn paper_240m_onsets_converge_under_step_halving() {
    onsets_converge_under_step_halving("paper-240m");
}

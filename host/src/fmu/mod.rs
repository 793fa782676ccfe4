//! `railslip fmu`: the plant as an FMI 3.0 co-simulation FMU.
//!
//! An FMU is a ZIP archive of
//!
//! - `modelDescription.xml` ([`description`]), written from the variable table
//!   ([`variables`]);
//! - `binaries/x86_64-linux/railslip.so`, the FMU binary: the workspace member `fmu/`
//!   (`railslip-fmu`, a cdylib), which implements the FMI C functions over the same
//!   [`Plant`](crate::plant::Plant) that `railslip run` steps, and reads the same variable
//!   table;
//! - `resources/scenario.toml`, the scenario the FMU runs ([`Scenario::to_toml`], which
//!   reads back to the same parameters bit for bit), with the mode count chosen here.
//!
//! The binary is not rebuilt per scenario: one `librailslip_fmu.so` serves every FMU and
//! reads its configuration from the resources at instantiation. `railslip fmu` takes it from
//! beside its own executable (cargo puts both in `target/<profile>/`, so
//! `cargo build -p railslip -p railslip-fmu` is all it needs), or from `--lib`.

pub mod archive;
pub mod description;
pub mod variables;

use std::path::{Path, PathBuf};

use railslip_core::sim::StateHasher;

use self::archive::Entry;
use self::description::{Header, MODEL_IDENTIFIER};
use self::variables::Starts;
use crate::HostError;
use crate::io::atomic_write::write_atomically;
use crate::run::RunPlan;
use crate::scenario::Scenario;

/// File name of the FMU binary as cargo builds it.
pub const LIBRARY_FILE: &str = "librailslip_fmu.so";

/// Platform directory of the binary inside the FMU (FMI 3.0 platform tuple).
pub const PLATFORM: &str = "x86_64-linux";

/// The scenario's file name under `resources/`.
pub const SCENARIO_RESOURCE: &str = "scenario.toml";

/// The instantiation token of an FMU of `scenario_toml`: the binary recomputes it from the
/// resource it reads, so a model description and a scenario that do not belong together
/// (or another version's binary) are refused at instantiation.
pub fn instantiation_token(scenario_toml: &str) -> String {
    let mut h = StateHasher::new();
    h.write_bytes(scenario_toml.as_bytes());
    format!(
        "{{railslip-{}-{:016x}}}",
        env!("CARGO_PKG_VERSION"),
        h.finish()
    )
}

/// What `railslip fmu` wrote.
#[derive(Debug, Clone, serde::Serialize)]
pub struct FmuReport {
    /// The FMU file.
    pub fmu: String,
    /// Scenario name.
    pub scenario: String,
    /// Modes per rail field.
    pub modes: usize,
    /// Internal step h, s.
    pub step_s: f64,
    /// The default experiment's stop time, s (the scenario's whole run).
    pub stop_time_s: f64,
    /// Variables in the model description.
    pub variables: usize,
    /// Size of the FMU, bytes.
    pub bytes: usize,
}

/// The FMU binary: `explicit`, or [`LIBRARY_FILE`] beside the running executable.
///
/// # Errors
///
/// [`HostError::Usage`] saying how to build it when there is none.
pub fn find_library(explicit: Option<&Path>) -> Result<PathBuf, HostError> {
    if let Some(p) = explicit {
        return if p.is_file() {
            Ok(p.to_path_buf())
        } else {
            Err(HostError::Usage(format!(
                "--lib {}: no such file",
                crate::show::excerpt(&p.display().to_string())
            )))
        };
    }
    let beside = std::env::current_exe()
        .ok()
        .and_then(|exe| exe.parent().map(|d| d.join(LIBRARY_FILE)));
    match beside {
        Some(p) if p.is_file() => Ok(p),
        _ => Err(HostError::Usage(format!(
            "the FMU binary {LIBRARY_FILE} is not beside this railslip executable: build it \
             with `cargo build -p railslip-fmu` (with --release for a release railslip), or \
             give --lib PATH"
        ))),
    }
}

/// Writes the FMU of `scenario` (already carrying its mode count) with the binary at
/// `library` to `out`.
///
/// # Errors
///
/// A scenario with profile files (not packaged yet), a scenario the simulation refuses
/// (checked here by building it, so the FMU never fails at instantiation for its own
/// configuration), an unreadable binary, an unwritable `out`.
pub fn write_fmu(scenario: &Scenario, library: &Path, out: &Path) -> Result<FmuReport, HostError> {
    let builtin_wheel = matches!(scenario.spec.wheel_profile.as_str(), "new" | "worn");
    if !builtin_wheel || scenario.spec.rail_profile != "default" {
        let key = if builtin_wheel {
            "rail_profile"
        } else {
            "wheel_profile"
        };
        return Err(scenario
            .error_at(
                key,
                "an FMU carries only the built-in profiles (wheel new or worn, rail default); \
                 a profile file is not packaged",
            )
            .into());
    }
    let plant = scenario.build()?;
    let p = scenario.params;
    let plan = RunPlan::new(scenario, (p.start_m, p.speed_mps), None, None, false)?;
    let toml = scenario.to_toml();
    let header = Header {
        model_name: format!("railslip {}", scenario.name),
        description: format!(
            "railslip wagon-track plant, scenario {} ({} modes per rail field, h = {} s): \
             contact forces out, friction and speed in",
            scenario.name,
            plant.modes(),
            p.step_s
        ),
        instantiation_token: instantiation_token(&toml),
        step_s: p.step_s,
        stop_time_s: plan.total_steps as f64 * p.step_s,
    };
    let vars = variables::variables(Starts::of(scenario));
    let xml = description::model_description(&header, &vars);
    let so = std::fs::read(library).map_err(|e| {
        HostError::Usage(format!(
            "cannot read the FMU binary {}: {e}",
            crate::show::excerpt(&library.display().to_string())
        ))
    })?;
    let entries = [
        Entry {
            name: "modelDescription.xml".into(),
            bytes: xml.into_bytes(),
            executable: false,
        },
        Entry {
            name: format!("binaries/{PLATFORM}/{MODEL_IDENTIFIER}.so"),
            bytes: so,
            executable: true,
        },
        Entry {
            name: format!("resources/{SCENARIO_RESOURCE}"),
            bytes: toml.into_bytes(),
            executable: false,
        },
    ];
    let bytes = archive::zip(&entries).map_err(|e| HostError::write(out, e))?;
    write_atomically(out, &bytes)?;
    Ok(FmuReport {
        fmu: out.display().to_string(),
        scenario: scenario.name.clone(),
        modes: plant.modes(),
        step_s: p.step_s,
        stop_time_s: header.stop_time_s,
        variables: vars.len(),
        bytes: bytes.len(),
    })
}

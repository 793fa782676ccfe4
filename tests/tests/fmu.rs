//! The FMU of `railslip fmu` loaded as an importer loads it: unzipped (the `zip` crate),
//! its binary opened with `dlopen` (`libloading`) and driven through the FMI 3.0 C
//! functions by value references read from its `modelDescription.xml`.
//!
//! rust-fmi's `fmi` importer is not used: its `fmi-sys` runs bindgen at build time, which
//! needs libclang on every machine that builds the tests, for what a dozen `dlsym`s do here.
//! fmpy, the independent importer, runs the same checks in `tests/fmi/` (job `fmi`).
//!
//! Needs the CLI and the FMU binary: `cargo build -p railslip -p railslip-fmu` (scripts/test
//! does).
// The test drives a C ABI: raw function pointers and an instance pointer.
#![allow(unsafe_code)]

use std::collections::BTreeMap;
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use railslip::scenario::Scenario;
use railslip_core::contact::table::ContactTable;
use railslip_core::sim::{Command, SimParams, Simulation};
use railslip_tests::railslip_json;

/// Internal step of the built-in scenarios, s.
const H: f64 = railslip::scenario::spec::SCENARIO_STEP_S;

/// fmi3OK and fmi3Error.
const OK: i32 = 0;
const ERROR: i32 = 3;

/// A curve no wagon takes at 180 km/h (R 20 m, no cant): the wheels climb the rails and a
/// step stops with a penetration past the physical bound within 2 s.
const DERAIL_TOML: &str = "name = \"derail\"\nlead_in_m = 17.0\ntransition_m = 2.0\n\
                           radius_m = 20.0\ncant_mm = 0.0\narc_m = 30.0\nspeed_kmh = 50.0\n";

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("railslip-fmu-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

type LogFn = unsafe extern "C" fn(*mut c_void, i32, *const c_char, *const c_char);

/// The messages an instance logged: (status, category, message).
type Logs = Mutex<Vec<(i32, String, String)>>;

unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: i32,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the `Logs` this test passed at instantiation, alive while the instance
    // is; the strings are the FMU's NUL-terminated ones, valid during the call.
    let (logs, category, message) = unsafe {
        (
            &*env.cast::<Logs>(),
            CStr::from_ptr(category).to_string_lossy().into_owned(),
            CStr::from_ptr(message).to_string_lossy().into_owned(),
        )
    };
    logs.lock().expect("logs").push((status, category, message));
}

/// An unzipped FMU and one instance of it.
struct Fmu {
    lib: libloading::Library,
    instance: *mut c_void,
    logs: Box<Logs>,
    /// Value reference by variable name, from the model description.
    vr: BTreeMap<String, u32>,
    description: String,
}

impl Fmu {
    /// Builds the FMU of `scenario` with `extra` CLI arguments, unzips and instantiates it.
    fn build(dir: &Path, scenario: &str, extra: &[&str]) -> Self {
        let file = dir.join("model.fmu");
        let file_s = file.to_str().expect("utf-8 path");
        let mut args = vec!["fmu", "--scenario", scenario, "--out", file_s];
        args.extend_from_slice(extra);
        railslip_json(&args);
        let unzipped = dir.join("unzipped");
        let archive = std::fs::File::open(&file).expect("open the FMU");
        zip::ZipArchive::new(archive)
            .expect("the FMU is a ZIP archive")
            .extract(&unzipped)
            .expect("unzip");
        Self::open(&unzipped, None)
    }

    /// Instantiates the unzipped FMU at `dir` (with `token`, default the description's).
    fn open(dir: &Path, token: Option<&str>) -> Self {
        let description =
            std::fs::read_to_string(dir.join("modelDescription.xml")).expect("description");
        let vr = value_references(&description);
        let attr = |name: &str| {
            let at = description.find(&format!(" {name}=\"")).expect(name) + name.len() + 3;
            description[at..at + description[at..].find('"').expect("quote")].to_string()
        };
        let identifier = attr("modelIdentifier");
        let token = CString::new(token.map_or_else(|| attr("instantiationToken"), str::to_string))
            .expect("token");
        let so = dir.join(format!("binaries/x86_64-linux/{identifier}.so"));
        // SAFETY: the FMU binary has no initialisers with preconditions.
        let lib = unsafe { libloading::Library::new(&so) }.expect("dlopen the FMU binary");
        let resources =
            CString::new(format!("{}/", dir.join("resources").display())).expect("path");
        let name = CString::new("rust-test").expect("name");
        let logs: Box<Logs> = Box::new(Mutex::new(Vec::new()));
        type Instantiate = unsafe extern "C" fn(
            *const c_char,
            *const c_char,
            *const c_char,
            bool,
            bool,
            bool,
            bool,
            *const u32,
            usize,
            *mut c_void,
            Option<LogFn>,
            *const c_void,
        ) -> *mut c_void;
        // SAFETY: FMI 3.0's signature of fmi3InstantiateCoSimulation; the strings and the
        // log environment outlive the call (and `logs` the instance).
        let instance = unsafe {
            let f = lib
                .get::<Instantiate>(b"fmi3InstantiateCoSimulation")
                .expect("symbol");
            f(
                name.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                std::ptr::from_ref::<Logs>(&logs).cast_mut().cast(),
                Some(log_message),
                std::ptr::null(),
            )
        };
        Self {
            lib,
            instance,
            logs,
            vr,
            description,
        }
    }

    fn logs(&self) -> Vec<(i32, String, String)> {
        self.logs.lock().expect("logs").clone()
    }

    fn last_log(&self) -> String {
        self.logs().last().map(|l| l.2.clone()).unwrap_or_default()
    }

    /// Calls `fmi3<name>(instance)`.
    fn call0(&self, name: &str) -> i32 {
        // SAFETY: FMI 3.0 functions of the form fmi3Status f(fmi3Instance).
        unsafe {
            let f = self
                .lib
                .get::<unsafe extern "C" fn(*mut c_void) -> i32>(name.as_bytes())
                .expect("symbol");
            f(self.instance)
        }
    }

    fn init(&self) {
        type Enter = unsafe extern "C" fn(*mut c_void, bool, f64, f64, bool, f64) -> i32;
        // SAFETY: FMI 3.0's fmi3EnterInitializationMode.
        let s = unsafe {
            let f = self
                .lib
                .get::<Enter>(b"fmi3EnterInitializationMode")
                .expect("symbol");
            f(self.instance, false, 0.0, 0.0, false, 0.0)
        };
        assert_eq!(s, OK, "{:?}", self.logs());
        assert_eq!(
            self.call0("fmi3ExitInitializationMode"),
            OK,
            "{:?}",
            self.logs()
        );
    }

    fn do_step(&self, t: f64, step: f64) -> i32 {
        type DoStep = unsafe extern "C" fn(
            *mut c_void,
            f64,
            f64,
            bool,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut f64,
        ) -> i32;
        let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
        // SAFETY: FMI 3.0's fmi3DoStep, with pointers to locals.
        unsafe {
            let f = self.lib.get::<DoStep>(b"fmi3DoStep").expect("symbol");
            f(
                self.instance,
                t,
                step,
                false,
                &mut a,
                &mut b,
                &mut c,
                &mut last,
            )
        }
    }

    fn vrs(&self, names: &[&str]) -> Vec<u32> {
        names
            .iter()
            .map(|n| *self.vr.get(*n).unwrap_or_else(|| panic!("no variable {n}")))
            .collect()
    }

    /// `fmi3Get<T>` of `names`.
    fn get<T: Copy + Default>(&self, func: &str, names: &[&str]) -> (i32, Vec<T>) {
        let vrs = self.vrs(names);
        let mut values = vec![T::default(); vrs.len()];
        type Get<T> = unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut T, usize) -> i32;
        // SAFETY: FMI 3.0's getter signature, with arrays of the lengths passed.
        let s = unsafe {
            let f = self.lib.get::<Get<T>>(func.as_bytes()).expect("symbol");
            f(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
                values.len(),
            )
        };
        (s, values)
    }

    fn f64s(&self, names: &[&str]) -> Vec<f64> {
        let (s, v) = self.get::<f64>("fmi3GetFloat64", names);
        assert_eq!(s, OK, "{:?}", self.logs());
        v
    }

    fn state_hash(&self) -> u64 {
        let (s, v) = self.get::<u32>("fmi3GetUInt32", &["state_hash_hi", "state_hash_lo"]);
        assert_eq!(s, OK, "{:?}", self.logs());
        (u64::from(v[0]) << 32) | u64::from(v[1])
    }

    fn set_f64(&self, names: &[&str], values: &[f64]) -> i32 {
        let vrs = self.vrs(names);
        type Set = unsafe extern "C" fn(*mut c_void, *const u32, usize, *const f64, usize) -> i32;
        // SAFETY: FMI 3.0's fmi3SetFloat64, with arrays of the lengths passed.
        unsafe {
            let f = self.lib.get::<Set>(b"fmi3SetFloat64").expect("symbol");
            f(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        if !self.instance.is_null() {
            // SAFETY: FMI 3.0's fmi3FreeInstance, once, on the instance made in `open`.
            unsafe {
                let f = self
                    .lib
                    .get::<unsafe extern "C" fn(*mut c_void)>(b"fmi3FreeInstance")
                    .expect("symbol");
                f(self.instance);
            }
        }
    }
}

/// `name` → `valueReference` of every variable element of a model description.
fn value_references(xml: &str) -> BTreeMap<String, u32> {
    let mut out = BTreeMap::new();
    for chunk in xml.split(" name=\"").skip(1) {
        let Some((name, rest)) = chunk.split_once('"') else {
            continue;
        };
        if let Some(vr) = rest.strip_prefix(" valueReference=\"") {
            let vr = vr.split('"').next().expect("value reference");
            out.insert(name.to_string(), vr.parse().expect("a number"));
        }
    }
    out
}

/// The per-wheel outputs by FMI name and `timeseries.csv` column.
fn wheel_columns() -> Vec<(String, String)> {
    let signals = [
        ("normal_force_n", "normal_n"),
        ("fx_n", "fx_n"),
        ("fy_n", "fy_n"),
        ("creep_force_factor", "creep_force_factor"),
        ("saturation_value", "saturation_value"),
    ];
    let mut out = Vec::new();
    for w in 0..8 {
        let label = format!("w{}{}", w / 2 + 1, if w % 2 == 0 { 'l' } else { 'r' });
        for (fmi, csv) in signals {
            out.push((
                format!("CONTACT_W{}.{fmi}", w + 1),
                format!("{label}_{csv}"),
            ));
        }
    }
    out
}

/// The FMU's state hash and end outputs after N steps equal `railslip run --steps N`'s,
/// value for value, at the scenario's own 256 modes.
#[test]
fn after_n_steps_the_outputs_and_state_hash_equal_railslip_run() {
    const N: u64 = 4000;
    let dir = tmp("cli");
    let fmu = Fmu::build(&dir, "paper-240m", &[]);
    assert!(!fmu.instance.is_null(), "{:?}", fmu.logs());
    assert!(
        fmu.description
            .contains(&format!(r#"fixedInternalStepSize="{H:e}""#)),
        "the scenario's step is the FMU's internal step"
    );
    fmu.init();
    for k in 0..N / 20 {
        assert_eq!(
            fmu.do_step(k as f64 * 20.0 * H, 20.0 * H),
            OK,
            "{:?}",
            fmu.logs()
        );
    }
    let out = dir.join("run");
    let summary = railslip_json(&[
        "run",
        "paper-240m",
        "--steps",
        &N.to_string(),
        "--out",
        out.to_str().expect("utf-8"),
        "--quiet",
    ]);
    assert_eq!(
        format!("{:016x}", fmu.state_hash()),
        summary["state_hash"].as_str().expect("hash")
    );
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let last: Vec<f64> = csv
        .lines()
        .last()
        .expect("a row")
        .split(',')
        .map(|x| x.parse().expect("a number"))
        .collect();
    let column = |name: &str| last[header.iter().position(|h| *h == name).expect(name)];
    let (s, step) = fmu.get::<u64>("fmi3GetUInt64", &["step"]);
    assert_eq!((s, step[0]), (OK, N));
    assert_eq!(
        fmu.f64s(&["time", "distance_m"]),
        [column("time_s"), column("distance_m")]
    );
    for (fmi, csv) in wheel_columns() {
        assert_eq!(
            fmu.f64s(&[&fmi])[0].to_bits(),
            column(&csv).to_bits(),
            "{fmi}"
        );
    }
    let slips: Vec<String> = (1..=8).map(|w| format!("CONTACT_W{w}.slip")).collect();
    let slips: Vec<&str> = slips.iter().map(String::as_str).collect();
    let (s, slip) = fmu.get::<bool>("fmi3GetBoolean", &slips);
    assert_eq!(s, OK);
    for (w, on) in slip.iter().enumerate() {
        let label = format!("w{}{}_slip", w / 2 + 1, if w % 2 == 0 { 'l' } else { 'r' });
        assert_eq!(f64::from(u8::from(*on)), column(&label), "{label}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Friction set mid-run (the parameters, then the CMD_FRICTION inputs) acts from the next
/// step on, exactly as `Command::friction` applied between the same steps of the plant
/// `railslip run` builds: every output and the state hash equal, bit for bit.
#[test]
fn friction_set_mid_run_acts_from_the_next_step_as_cmd_friction_does() {
    let dir = tmp("friction");
    let fmu = Fmu::build(&dir, "paper-240m", &["--modes", "32"]);
    let mut plant = Scenario::resolve("paper-240m")
        .and_then(|s| s.with("modes", "32"))
        .expect("scenario")
        .build()
        .expect("plant");
    fmu.init();
    let compare = |plant: &dyn railslip::plant::Plant, when: &str| {
        assert_eq!(fmu.state_hash(), plant.state_hash(), "{when}");
        let out = plant.output();
        for w in 0..8 {
            let name = format!("CONTACT_W{}.saturation_value", w + 1);
            assert_eq!(
                fmu.f64s(&[&name])[0],
                out.wheels[w].saturation_value,
                "{when} {name}"
            );
        }
    };
    let k = 1000;
    assert_eq!(fmu.do_step(0.0, f64::from(k) * H), OK);
    for _ in 0..k {
        plant.step().expect("step");
    }
    compare(plant.as_ref(), "before");
    let sat_before = fmu.f64s(&["CONTACT_W1.saturation_value"])[0];
    assert_eq!(fmu.set_f64(&["mu_s", "mu_k"], &[0.2, 0.15]), OK);
    assert_eq!(
        fmu.f64s(&["CONTACT_W1.saturation_value"])[0],
        sat_before,
        "set, not stepped"
    );
    assert_eq!(fmu.do_step(f64::from(k) * H, H), OK);
    plant.apply(Command::friction(0.2, 0.15).expect("command"));
    plant.step().expect("step");
    compare(plant.as_ref(), "after the parameters");
    // The inputs, as a controller FMU would drive them.
    assert_eq!(
        fmu.set_f64(&["CMD_FRICTION.mu_s", "CMD_FRICTION.mu_k"], &[0.25, 0.2]),
        OK
    );
    assert_eq!(fmu.do_step(f64::from(k + 1) * H, 2.0 * H), OK);
    plant.apply(Command::friction(0.25, 0.2).expect("command"));
    plant.step().expect("step");
    plant.step().expect("step");
    compare(plant.as_ref(), "after the inputs");
    assert!(fmu.logs().is_empty(), "{:?}", fmu.logs());
    let _ = std::fs::remove_dir_all(&dir);
}

/// The FMU of the firmware's configuration (the paper model, 32 modes, h = 1e-4 s) gives
/// the firmware check's state hashes at its checkpoints: the same `Simulation<32, 29>` on
/// `SimParams::paper_240m()` and the firmware's embedded contact table
/// (`tests/firmware/`), which `scripts/firmware-hash` runs on a Cortex-M4F under qemu and
/// requires equal to the host's.
#[test]
fn the_fmu_of_the_firmware_configuration_gives_the_firmware_hashes() {
    const CHECKPOINTS: [u64; 6] = [0, 1, 10, 100, 1000, 3000];
    let dir = tmp("firmware");
    let toml = dir.join("firmware.toml");
    std::fs::write(&toml, "name = \"firmware\"\nstep_s = 1e-4\nmodes = 32\n").expect("write");
    let fmu = Fmu::build(&dir, toml.to_str().expect("utf-8"), &[]);
    let table: ContactTable = postcard::from_bytes(
        &std::fs::read(
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("firmware/contact_table.postcard"),
        )
        .expect("firmware table"),
    )
    .expect("decode");
    let mut sim = Box::new(
        Simulation::<32, 29>::new(SimParams::paper_240m(), &table).expect("firmware config"),
    );
    fmu.init();
    let mut done = 0;
    for target in CHECKPOINTS {
        if target > done {
            assert_eq!(
                fmu.do_step(done as f64 * 1e-4, (target - done) as f64 * 1e-4),
                OK
            );
        }
        while sim.state().step < target {
            sim.step().expect("step");
        }
        done = target;
        assert_eq!(fmu.state_hash(), sim.state_hash(), "step {target}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Bad calls get fmi3Error and a logged reason, and leave the instance usable: a call out
/// of order, a parameter out of range, μk above μs, a value reference of another type, a
/// communication step of 1.5 h, doStep after a fault; and a wrong token is refused at
/// instantiation.
#[test]
fn bad_calls_get_an_error_status_and_a_log_line() {
    let dir = tmp("bad");
    let fmu = Fmu::build(&dir, "paper-240m", &["--modes", "32"]);
    let errors = |n: usize| {
        let logs = fmu.logs();
        assert_eq!(logs.len(), n, "{logs:?}");
        assert!(
            logs.iter().all(|l| l.0 == ERROR && l.1 == "logStatusError"),
            "{logs:?}"
        );
    };
    assert_eq!(fmu.do_step(0.0, H), ERROR);
    assert!(
        fmu.last_log()
            .contains("fmi3DoStep called in Instantiated mode"),
        "{}",
        fmu.last_log()
    );
    assert_eq!(fmu.set_f64(&["mu_s"], &[5.0]), ERROR);
    assert!(
        fmu.last_log()
            .contains("mu_s = 5 is outside 0.01..=2; not set"),
        "{}",
        fmu.last_log()
    );
    assert_eq!(fmu.set_f64(&["speed_kmh"], &[f64::NAN]), ERROR);
    assert_eq!(fmu.set_f64(&["distance_m"], &[1.0]), ERROR);
    assert!(
        fmu.last_log().contains("is not a parameter or an input"),
        "{}",
        fmu.last_log()
    );
    let (s, _) = fmu.get::<f64>("fmi3GetFloat64", &["state_hash_hi"]);
    assert_eq!(s, ERROR);
    assert!(
        fmu.last_log().contains("not a Float64 variable"),
        "{}",
        fmu.last_log()
    );
    errors(5);
    fmu.init();
    assert_eq!(fmu.do_step(0.0, 1.5 * H), ERROR);
    assert!(
        fmu.last_log()
            .contains("not a whole number of internal steps"),
        "{}",
        fmu.last_log()
    );
    assert_eq!(fmu.set_f64(&["mu_k"], &[0.5]), OK);
    assert_eq!(fmu.do_step(0.0, H), ERROR);
    assert!(
        fmu.last_log().contains("mu_k = 0.5 is above mu_s = 0.3"),
        "{}",
        fmu.last_log()
    );
    errors(7);
    // Still usable: put μk back and step.
    assert_eq!(fmu.set_f64(&["mu_k"], &[0.22]), OK);
    assert_eq!(fmu.do_step(0.0, 2.0 * H), OK);
    let (_, step) = fmu.get::<u64>("fmi3GetUInt64", &["step"]);
    assert_eq!(step, [2]);

    // A wrong token: no instance, and the reason.
    let wrong = Fmu::open(&dir.join("unzipped"), Some("{not-this-fmu}"));
    assert!(wrong.instance.is_null());
    assert!(
        wrong.last_log().contains("instantiation token"),
        "{:?}",
        wrong.logs()
    );

    // doStep after a fault.
    let ddir = tmp("derail");
    let toml = ddir.join("derail.toml");
    std::fs::write(&toml, DERAIL_TOML).expect("write");
    let derail = Fmu::build(&ddir, toml.to_str().expect("utf-8"), &["--modes", "32"]);
    assert_eq!(derail.set_f64(&["speed_kmh"], &[180.0]), OK);
    derail.init();
    let mut status = OK;
    let mut t = 0.0;
    for k in 0..400 {
        t = f64::from(k) * 100.0 * H;
        status = derail.do_step(t, 100.0 * H);
        if status != OK {
            break;
        }
    }
    assert_eq!(status, ERROR, "the derailment must fault the plant");
    assert!(
        derail.last_log().contains("the simulation diverged"),
        "{:?}",
        derail.logs()
    );
    let (s, fault) = derail.get::<bool>("fmi3GetBoolean", &["fault"]);
    assert_eq!((s, fault[0]), (OK, true));
    let now = derail.f64s(&["time"])[0];
    assert!(now >= t, "{now} {t}");
    assert_eq!(derail.do_step(now, 100.0 * H), ERROR);
    assert!(
        derail.last_log().contains("fmi3DoStep after a fault"),
        "{:?}",
        derail.logs()
    );
    assert_eq!(derail.call0("fmi3Reset"), OK);
    let (_, fault) = derail.get::<bool>("fmi3GetBoolean", &["fault"]);
    assert!(!fault[0]);
    for d in [dir, ddir] {
        let _ = std::fs::remove_dir_all(d);
    }
}

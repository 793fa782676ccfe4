//! # railslip-fmu: the FMU binary
//!
//! The FMI 3.0 C functions over the railslip plant, built as a cdylib that `railslip fmu`
//! packages as `binaries/x86_64-linux/railslip.so` with the model description and the
//! scenario (`railslip::fmu`). Co-simulation only, without event mode: `fmi3DoStep` advances
//! whole internal steps of h, exactly the steps `railslip run` takes, so the state hash
//! after N steps is the CLI's.
//!
//! Layers: this file is the C boundary (raw pointers to slices, `catch_unwind`, status
//! codes); [`instance`] is the state machine in safe Rust; [`logger`] the importer's log
//! callback.
//!
//! ## Why the C ABI is written here by hand
//!
//! rust-fmi's `fmi-export` (0.3) is the maintained Rust exporter, and does export FMI 3.0
//! co-simulation, but it does not fit this FMU:
//!
//! - its `FmuModel` derive has no unit attribute and writes no `UnitDefinitions`, and the
//!   model description must carry the units (N, m, s, km/h);
//! - the model description is extracted by `cargo fmi bundle` (a separate cargo subcommand)
//!   from a Rust-ABI `model_metadata` symbol of the built library, and the start values are
//!   Rust expressions fixed at compile time, while one railslip binary serves every scenario
//!   and takes its start values (μs, μk, speed) from the scenario chosen at `railslip fmu`;
//! - its exported functions do not catch panics, and a panic must never cross the FFI
//!   boundary here.
//!
//! ## The boundary's rules
//!
//! - Every exported function runs its body under `catch_unwind`. A panic (a bug) is logged
//!   as `fmi3Fatal` and poisons the instance: every later call but `fmi3FreeInstance` is
//!   refused with `fmi3Fatal`.
//! - Every failure is a status with a logged reason ([`logger`]): bad parameter, diverged
//!   step, call out of order, a communication step that is not a whole number of h, a call
//!   this FMU does not provide.
//! - Pointers from the importer are checked for null where a length says there is data.
// The C boundary is unsafe by nature (FMI passes raw pointers and callbacks); every unsafe
// block below says why it holds, and everything behind it is safe Rust.
#![allow(unsafe_code)]

mod instance;
mod logger;

use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use crate::instance::{Instance, Status};
use crate::logger::{LogMessage, Logger};

/// `fmi3Instance`.
type Fmi3Instance = *mut c_void;

/// `fmi3ValueReference`.
type Vr = u32;

/// The FMI version this binary implements, `fmi3GetVersion`.
static VERSION: &CStr = c"3.0";

/// A slice from an importer's pointer and length; `None` for a null pointer with a
/// non-zero length.
///
/// # Safety
///
/// A non-null `p` points to `n` valid `T` that outlive the call (FMI's contract).
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the caller's contract above.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// As [`slice`], mutable.
///
/// # Safety
///
/// As [`slice`], and nothing else refers to the `n` values during the call.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the caller's contract above.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A C string, or `None` for null or non-UTF-8.
///
/// # Safety
///
/// A non-null `p` is NUL-terminated and outlives the call.
unsafe fn text<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller's contract above.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// The panic payload as text.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".into())
}

/// Runs `f` on the instance behind `instance` under `catch_unwind`.
fn call(instance: Fmi3Instance, name: &str, f: impl FnOnce(&mut Instance) -> Status) -> i32 {
    if instance.is_null() {
        return Status::Error as i32;
    }
    let raw = instance.cast::<Instance>();
    // SAFETY: a non-null fmi3Instance is what fmi3InstantiateCoSimulation returned
    // (Box::into_raw) and lives until fmi3FreeInstance; FMI forbids concurrent calls on one
    // instance, so this is the only reference for the duration of the call.
    let inst = unsafe { &mut *raw };
    if inst.poisoned {
        inst.logger.fatal(&format!(
            "{name}: refused after an internal error; only fmi3FreeInstance is allowed"
        ));
        return Status::Fatal as i32;
    }
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(s) => s as i32,
        Err(payload) => {
            // SAFETY: as above; the closure holding the other reference has been dropped.
            let inst = unsafe { &mut *raw };
            inst.poisoned = true;
            inst.logger.fatal(&format!(
                "{name}: internal error (a bug; please report it): {}",
                panic_text(payload.as_ref())
            ));
            Status::Fatal as i32
        }
    }
}

/// [`call`] for a function given a value-reference array and a value array of one element
/// per reference (every variable here is a scalar).
fn call_values<T>(
    instance: Fmi3Instance,
    name: &str,
    vrs: *const Vr,
    n_vrs: usize,
    n_values: usize,
    values: *mut T,
    f: impl FnOnce(&mut Instance, &[Vr], &mut [T]) -> Status,
) -> i32 {
    call(instance, name, |inst| {
        if n_values != n_vrs {
            inst.logger.error(&format!(
                "{name}: nValues = {n_values} but nValueReferences = {n_vrs} (every variable \
                 of this FMU is a scalar)"
            ));
            return Status::Error;
        }
        // SAFETY: FMI's contract: vrs and values point to n_vrs and n_values elements.
        let (Some(vrs), Some(values)) = (unsafe { slice(vrs, n_vrs) }, unsafe {
            slice_mut(values, n_values)
        }) else {
            inst.logger
                .error(&format!("{name}: a null array with a non-zero length"));
            return Status::Error;
        };
        f(inst, vrs, values)
    })
}

/// `fmi3GetVersion`.
#[unsafe(no_mangle)]
extern "C" fn fmi3GetVersion() -> *const c_char {
    VERSION.as_ptr()
}

/// `fmi3SetDebugLogging`: categories are accepted as a whole (errors are always logged).
#[unsafe(no_mangle)]
extern "C" fn fmi3SetDebugLogging(
    instance: Fmi3Instance,
    logging_on: bool,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> i32 {
    call(instance, "fmi3SetDebugLogging", |inst| {
        inst.logger.debug = logging_on;
        Status::Ok
    })
}

/// `fmi3InstantiateCoSimulation`. Null on failure, after logging the reason.
#[unsafe(no_mangle)]
extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    logging_on: bool,
    event_mode_used: bool,
    _early_return_allowed: bool,
    _required_intermediate_variables: *const Vr,
    _n_required_intermediate_variables: usize,
    instance_environment: *mut c_void,
    log_message: Option<LogMessage>,
    _intermediate_update: *const c_void,
) -> Fmi3Instance {
    let made = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: FMI passes NUL-terminated strings (or null) valid during the call.
        let name = unsafe { text(instance_name) }
            .unwrap_or("railslip")
            .to_string();
        let logger = Logger::new(log_message, instance_environment, logging_on, name);
        if event_mode_used {
            logger.error(
                "fmi3InstantiateCoSimulation: event mode requested, but this FMU has none \
                 (hasEventMode=\"false\")",
            );
            return None;
        }
        // SAFETY: as above.
        let (Some(token), Some(resources)) = (unsafe { text(instantiation_token) }, unsafe {
            text(resource_path)
        }) else {
            logger.error(
                "fmi3InstantiateCoSimulation: no instantiation token or no resource path (the \
                 FMU's scenario is under resources/)",
            );
            return None;
        };
        let resources = PathBuf::from(resources);
        Instance::instantiate(logger, token, &resources).ok()
    }));
    match made {
        Ok(Some(inst)) => Box::into_raw(Box::new(inst)).cast(),
        Ok(None) => std::ptr::null_mut(),
        Err(payload) => {
            if let Some(cb) = log_message {
                let msg = format!(
                    "fmi3InstantiateCoSimulation: internal error (a bug): {}",
                    panic_text(payload.as_ref())
                )
                .replace('\0', " ");
                if let Ok(msg) = std::ffi::CString::new(msg) {
                    // SAFETY: the importer's callback and environment, for this use.
                    unsafe {
                        cb(
                            instance_environment,
                            4,
                            c"logStatusError".as_ptr(),
                            msg.as_ptr(),
                        )
                    };
                }
            }
            std::ptr::null_mut()
        }
    }
}

/// `fmi3InstantiateModelExchange`: not provided (co-simulation only).
#[unsafe(no_mangle)]
extern "C" fn fmi3InstantiateModelExchange(
    _instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    instance_environment: *mut c_void,
    log_message: Option<LogMessage>,
) -> Fmi3Instance {
    refuse_instantiation(
        log_message,
        instance_environment,
        "fmi3InstantiateModelExchange",
    )
}

/// `fmi3InstantiateScheduledExecution`: not provided (co-simulation only).
#[unsafe(no_mangle)]
extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    instance_environment: *mut c_void,
    log_message: Option<LogMessage>,
    _clock_update: *const c_void,
    _lock_preemption: *const c_void,
    _unlock_preemption: *const c_void,
) -> Fmi3Instance {
    refuse_instantiation(
        log_message,
        instance_environment,
        "fmi3InstantiateScheduledExecution",
    )
}

fn refuse_instantiation(log: Option<LogMessage>, env: *mut c_void, name: &str) -> Fmi3Instance {
    let logger = Logger::new(log, env, false, "railslip".into());
    logger.error(&format!(
        "{name}: not supported; railslip's FMU is co-simulation only"
    ));
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`.
#[unsafe(no_mangle)]
extern "C" fn fmi3FreeInstance(instance: Fmi3Instance) {
    if instance.is_null() {
        return;
    }
    // SAFETY: the pointer came from Box::into_raw in fmi3InstantiateCoSimulation and FMI
    // frees an instance once; after this call the importer no longer uses it.
    let boxed = unsafe { Box::from_raw(instance.cast::<Instance>()) };
    // NOTE: dropping frees memory only; a panic there would be a bug in std, caught so it
    // cannot unwind into C.
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

/// `fmi3EnterInitializationMode`: the FMU's time starts at 0 (time = steps × h).
#[unsafe(no_mangle)]
extern "C" fn fmi3EnterInitializationMode(
    instance: Fmi3Instance,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: bool,
    _stop_time: f64,
) -> i32 {
    call(instance, "fmi3EnterInitializationMode", |inst| {
        if start_time != 0.0 {
            inst.logger.error(&format!(
                "fmi3EnterInitializationMode: startTime = {start_time} s; the plant starts at \
                 0 s (its time is steps × h from the static equilibrium)"
            ));
            return Status::Error;
        }
        inst.enter_initialization_mode()
    })
}

/// `fmi3ExitInitializationMode`.
#[unsafe(no_mangle)]
extern "C" fn fmi3ExitInitializationMode(instance: Fmi3Instance) -> i32 {
    call(
        instance,
        "fmi3ExitInitializationMode",
        Instance::exit_initialization_mode,
    )
}

/// `fmi3Terminate`.
#[unsafe(no_mangle)]
extern "C" fn fmi3Terminate(instance: Fmi3Instance) -> i32 {
    call(instance, "fmi3Terminate", Instance::terminate)
}

/// `fmi3Reset`.
#[unsafe(no_mangle)]
extern "C" fn fmi3Reset(instance: Fmi3Instance) -> i32 {
    call(instance, "fmi3Reset", Instance::reset)
}

/// `fmi3DoStep`: whole internal steps only; never returns early.
#[unsafe(no_mangle)]
extern "C" fn fmi3DoStep(
    instance: Fmi3Instance,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: bool,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> i32 {
    call(instance, "fmi3DoStep", |inst| {
        let (status, t) = inst.do_step(current_communication_point, communication_step_size);
        // SAFETY: FMI passes pointers to the importer's variables (or null, checked).
        unsafe {
            for (p, v) in [
                (event_handling_needed, false),
                (terminate_simulation, false),
                (early_return, false),
            ] {
                if !p.is_null() {
                    *p = v;
                }
            }
            if !last_successful_time.is_null() {
                *last_successful_time = t;
            }
        }
        status
    })
}

/// `fmi3GetFloat64`.
#[unsafe(no_mangle)]
extern "C" fn fmi3GetFloat64(
    instance: Fmi3Instance,
    vrs: *const Vr,
    n_vrs: usize,
    values: *mut f64,
    n_values: usize,
) -> i32 {
    call_values(
        instance,
        "fmi3GetFloat64",
        vrs,
        n_vrs,
        n_values,
        values,
        |i, r, v| i.get_f64(r, v),
    )
}

/// `fmi3SetFloat64`: parameters and inputs.
#[unsafe(no_mangle)]
extern "C" fn fmi3SetFloat64(
    instance: Fmi3Instance,
    vrs: *const Vr,
    n_vrs: usize,
    values: *const f64,
    n_values: usize,
) -> i32 {
    call(instance, "fmi3SetFloat64", |inst| {
        if n_values != n_vrs {
            inst.logger.error(&format!(
                "fmi3SetFloat64: nValues = {n_values} but nValueReferences = {n_vrs} (every \
                 variable of this FMU is a scalar)"
            ));
            return Status::Error;
        }
        // SAFETY: FMI's contract: vrs and values point to n_vrs and n_values elements.
        let (Some(r), Some(v)) = (unsafe { slice(vrs, n_vrs) }, unsafe {
            slice(values, n_values)
        }) else {
            inst.logger
                .error("fmi3SetFloat64: a null array with a non-zero length");
            return Status::Error;
        };
        inst.set_f64(r, v)
    })
}

/// `fmi3GetUInt32`.
#[unsafe(no_mangle)]
extern "C" fn fmi3GetUInt32(
    instance: Fmi3Instance,
    vrs: *const Vr,
    n_vrs: usize,
    values: *mut u32,
    n_values: usize,
) -> i32 {
    call_values(
        instance,
        "fmi3GetUInt32",
        vrs,
        n_vrs,
        n_values,
        values,
        |i, r, v| i.get_u32(r, v),
    )
}

/// `fmi3GetUInt64`.
#[unsafe(no_mangle)]
extern "C" fn fmi3GetUInt64(
    instance: Fmi3Instance,
    vrs: *const Vr,
    n_vrs: usize,
    values: *mut u64,
    n_values: usize,
) -> i32 {
    call_values(
        instance,
        "fmi3GetUInt64",
        vrs,
        n_vrs,
        n_values,
        values,
        |i, r, v| i.get_u64(r, v),
    )
}

/// `fmi3GetBoolean`.
#[unsafe(no_mangle)]
extern "C" fn fmi3GetBoolean(
    instance: Fmi3Instance,
    vrs: *const Vr,
    n_vrs: usize,
    values: *mut bool,
    n_values: usize,
) -> i32 {
    call_values(
        instance,
        "fmi3GetBoolean",
        vrs,
        n_vrs,
        n_values,
        values,
        |i, r, v| i.get_bool(r, v),
    )
}

/// Getters and setters of types with no variable this call may reach: value arrays of
/// one element per reference, refused for any reference.
macro_rules! no_variable {
    ($($name:ident: $t:ty),* $(,)?) => {$(
        #[doc = concat!("`", stringify!($name), "`: refused for any value reference.")]
        #[unsafe(no_mangle)]
        extern "C" fn $name(
            instance: Fmi3Instance,
            vrs: *const Vr,
            n_vrs: usize,
            _values: $t,
            _n_values: usize,
        ) -> i32 {
            call(instance, stringify!($name), |inst| {
                // SAFETY: FMI's contract: vrs points to n_vrs references.
                match unsafe { slice(vrs, n_vrs) } {
                    Some(r) => inst.no_variable(stringify!($name), r),
                    None => inst.no_variable(stringify!($name), &[0]),
                }
            })
        }
    )*};
}

no_variable!(
    fmi3GetFloat32: *mut f32,
    fmi3SetFloat32: *const f32,
    fmi3GetInt8: *mut i8,
    fmi3SetInt8: *const i8,
    fmi3GetUInt8: *mut u8,
    fmi3SetUInt8: *const u8,
    fmi3GetInt16: *mut i16,
    fmi3SetInt16: *const i16,
    fmi3GetUInt16: *mut u16,
    fmi3SetUInt16: *const u16,
    fmi3GetInt32: *mut i32,
    fmi3SetInt32: *const i32,
    fmi3SetUInt32: *const u32,
    fmi3GetInt64: *mut i64,
    fmi3SetInt64: *const i64,
    fmi3SetUInt64: *const u64,
    fmi3SetBoolean: *const bool,
    fmi3GetString: *mut *const c_char,
    fmi3SetString: *const *const c_char,
);

/// `fmi3GetBinary`: no Binary variables.
#[unsafe(no_mangle)]
extern "C" fn fmi3GetBinary(
    instance: Fmi3Instance,
    vrs: *const Vr,
    n_vrs: usize,
    _value_sizes: *mut usize,
    _values: *mut *const u8,
    _n_values: usize,
) -> i32 {
    call(instance, "fmi3GetBinary", |inst| {
        // SAFETY: FMI's contract: vrs points to n_vrs references.
        let r = unsafe { slice(vrs, n_vrs) }.unwrap_or(&[0]);
        inst.no_variable("fmi3GetBinary", r)
    })
}

/// `fmi3SetBinary`: no Binary variables.
#[unsafe(no_mangle)]
extern "C" fn fmi3SetBinary(
    instance: Fmi3Instance,
    vrs: *const Vr,
    n_vrs: usize,
    _value_sizes: *const usize,
    _values: *const *const u8,
    _n_values: usize,
) -> i32 {
    call(instance, "fmi3SetBinary", |inst| {
        // SAFETY: FMI's contract: vrs points to n_vrs references.
        let r = unsafe { slice(vrs, n_vrs) }.unwrap_or(&[0]);
        inst.no_variable("fmi3SetBinary", r)
    })
}

/// Functions this FMU does not provide (its model description says so): each logs and
/// returns `fmi3Error`. The parameter lists are FMI 3.0's, so any importer's call is
/// well-formed.
macro_rules! unsupported {
    ($($name:ident($($arg:ty),*);)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: not provided; `fmi3Error`.")]
        #[unsafe(no_mangle)]
        // NOTE: the signatures are FMI 3.0's C functions, some of eight parameters.
        #[allow(clippy::too_many_arguments)]
        extern "C" fn $name(instance: Fmi3Instance, $(_: $arg),*) -> i32 {
            call(instance, stringify!($name), |inst| inst.unsupported(stringify!($name)))
        }
    )*};
}

unsupported! {
    fmi3EnterEventMode();
    fmi3GetClock(*const Vr, usize, *mut bool);
    fmi3SetClock(*const Vr, usize, *const bool);
    fmi3GetNumberOfVariableDependencies(Vr, *mut usize);
    fmi3GetVariableDependencies(Vr, *mut usize, *mut Vr, *mut usize, *mut i32, usize);
    fmi3GetFMUState(*mut *mut c_void);
    fmi3SetFMUState(*mut c_void);
    fmi3FreeFMUState(*mut *mut c_void);
    fmi3SerializedFMUStateSize(*mut c_void, *mut usize);
    fmi3SerializeFMUState(*mut c_void, *mut u8, usize);
    fmi3DeserializeFMUState(*const u8, usize, *mut *mut c_void);
    fmi3GetDirectionalDerivative(*const Vr, usize, *const Vr, usize, *const f64, usize, *mut f64, usize);
    fmi3GetAdjointDerivative(*const Vr, usize, *const Vr, usize, *const f64, usize, *mut f64, usize);
    fmi3EnterConfigurationMode();
    fmi3ExitConfigurationMode();
    fmi3GetIntervalDecimal(*const Vr, usize, *mut f64, *mut i32);
    fmi3GetIntervalFraction(*const Vr, usize, *mut u64, *mut u64, *mut i32);
    fmi3GetShiftDecimal(*const Vr, usize, *mut f64);
    fmi3GetShiftFraction(*const Vr, usize, *mut u64, *mut u64);
    fmi3SetIntervalDecimal(*const Vr, usize, *const f64);
    fmi3SetIntervalFraction(*const Vr, usize, *const u64, *const u64);
    fmi3SetShiftDecimal(*const Vr, usize, *const f64);
    fmi3SetShiftFraction(*const Vr, usize, *const u64, *const u64);
    fmi3EvaluateDiscreteStates();
    fmi3UpdateDiscreteStates(*mut bool, *mut bool, *mut bool, *mut bool, *mut bool, *mut f64);
    fmi3EnterContinuousTimeMode();
    fmi3CompletedIntegratorStep(bool, *mut bool, *mut bool);
    fmi3SetTime(f64);
    fmi3SetContinuousStates(*const f64, usize);
    fmi3GetContinuousStateDerivatives(*mut f64, usize);
    fmi3GetEventIndicators(*mut f64, usize);
    fmi3GetContinuousStates(*mut f64, usize);
    fmi3GetNominalsOfContinuousStates(*mut f64, usize);
    fmi3GetNumberOfEventIndicators(*mut usize);
    fmi3GetNumberOfContinuousStates(*mut usize);
    fmi3EnterStepMode();
    fmi3GetOutputDerivatives(*const Vr, usize, *const i32, *mut f64, usize);
    fmi3ActivateModelPartition(Vr, f64);
}

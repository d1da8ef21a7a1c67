//! # turb-fmu: an FMI 2.0 co-simulation FMU of the wind environment
//!
//! The `fmi2` functions of a co-simulation slave over [`turb_capi::TurbWind`]; `cargo xtask
//! fmu` packs this library with [`model::model_description`] into `turb-wind.fmu`.
//!
//! - Parameters ([`model::VARIABLES`]) are the C ABI's JSON keys (`w20_ft_s` or `severity`,
//!   `span_ft`, `model`, `spec`, `method`, `wind_from_deg`, `airspeed_floor_ft_s`, `seed`,
//!   `dt_s`), set before `fmi2ExitInitializationMode`.
//! - Inputs: the flight state (`height_ft`, `airspeed_ft_s`, `phi_rad`, `theta_rad`,
//!   `psi_rad`) and the mean wind at 20 ft (`mean_wind_ft_s`, start 0; its profile and
//!   direction are the parameters'). Outputs: the body-axis wind `u v w` (ft/s) and `p q r`
//!   (rad/s).
//! - Timing: `fmi2ExitInitializationMode` computes the first sample from the inputs then
//!   set; each `fmi2DoStep` (its step must equal `dt_s` to 1e-9 relative: the filter step
//!   is the communication step, no sub-stepping) advances the environment one step with
//!   the inputs set at the step's start (held over the step). The outputs after `n` steps
//!   are therefore `turb wind`'s sample `n` of a trajectory whose state `n` is the input of
//!   the step that ends there (state 0 is the initial input).
//! - `fmi2Reset` returns to the instantiated state with the start values;
//!   `fmi2GetFMUstate` / `fmi2SetFMUstate` copy the whole instance (cheap: the filter
//!   states and the generator's random-number state); no serialization.
//! - Errors return `fmi2Error` with a message through the importer's logger; no panic
//!   crosses the boundary (`fmi2Fatal` if one is caught).

#![warn(missing_docs)]
#![allow(clippy::not_unsafe_ptr_arg_deref)]

pub mod model;

use model::{Causality, Kind, VARIABLES};
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use turb_capi::{TurbFlightState, TurbWind};

/// `fmi2Status`.
pub type Fmi2Status = c_int;
/// `fmi2OK`.
pub const FMI2_OK: Fmi2Status = 0;
/// `fmi2Error`.
pub const FMI2_ERROR: Fmi2Status = 3;
/// `fmi2Fatal`.
pub const FMI2_FATAL: Fmi2Status = 4;
/// `fmi2CoSimulation`.
const FMI2_COSIMULATION: c_int = 1;

/// The importer's logger: `(environment, instance, status, category, format, ...)`.
type Logger = Option<
    unsafe extern "C" fn(*mut c_void, *const c_char, Fmi2Status, *const c_char, *const c_char, ...),
>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct Fmi2CallbackFunctions {
    logger: Logger,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    component_environment: *mut c_void,
}

/// Where an instance is in the FMI state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
}

/// One FMU instance (`fmi2Component`).
#[derive(Clone)]
struct Instance {
    name: CString,
    logger: Logger,
    environment: *mut c_void,
    phase: Phase,
    reals: Vec<f64>,
    integers: Vec<i32>,
    strings: Vec<CString>,
    wind: Option<TurbWind>,
    time_s: f64,
}

impl Instance {
    fn new(name: CString, logger: Logger, environment: *mut c_void) -> Self {
        let mut i = Instance {
            name,
            logger,
            environment,
            phase: Phase::Instantiated,
            reals: Vec::new(),
            integers: Vec::new(),
            strings: Vec::new(),
            wind: None,
            time_s: 0.0,
        };
        i.set_start_values();
        i
    }

    /// Every variable at its start value (indexed like [`VARIABLES`]).
    fn set_start_values(&mut self) {
        self.reals =
            VARIABLES.iter().map(|v| if let Kind::Real(x) = v.kind { x } else { 0.0 }).collect();
        self.integers =
            VARIABLES.iter().map(|v| if let Kind::Integer(x) = v.kind { x } else { 0 }).collect();
        self.strings = VARIABLES
            .iter()
            .map(|v| {
                CString::new(if let Kind::Str(s) = v.kind { s } else { "" }).unwrap_or_default()
            })
            .collect();
        self.phase = Phase::Instantiated;
        self.wind = None;
        self.time_s = 0.0;
    }

    fn log(&self, status: Fmi2Status, message: &str) {
        if let Some(logger) = self.logger {
            // The message is the format (its '%' doubled, no arguments): an importer that
            // formats it prints it, and one that cannot format (FMPy's Python loggers) reads
            // it as it is.
            let text =
                CString::new(message.replace('\0', " ").replace('%', "%%")).unwrap_or_default();
            let category: &CStr = if status >= FMI2_ERROR { c"logStatusError" } else { c"logAll" };
            // SAFETY: the importer's logger, called with a format that takes no arguments.
            unsafe {
                logger(
                    self.environment,
                    self.name.as_ptr(),
                    status,
                    category.as_ptr(),
                    text.as_ptr(),
                )
            };
        }
    }

    fn error(&self, message: &str) -> Fmi2Status {
        self.log(FMI2_ERROR, message);
        FMI2_ERROR
    }

    fn real(&self, name: &str) -> f64 {
        VARIABLES.iter().position(|v| v.name == name).map_or(f64::NAN, |i| self.reals[i])
    }

    fn string(&self, name: &str) -> String {
        VARIABLES
            .iter()
            .position(|v| v.name == name)
            .map_or_else(String::new, |i| self.strings[i].to_string_lossy().into_owned())
    }

    /// The C ABI's JSON configuration of the parameters.
    fn configuration(&self) -> String {
        let mut keys = serde_json::Map::new();
        for name in ["model", "spec", "method"] {
            keys.insert(name.into(), self.string(name).into());
        }
        let severity = self.string("severity");
        if severity.is_empty() {
            keys.insert("w20_ft_s".into(), self.real("w20_ft_s").into());
        } else {
            keys.insert("severity".into(), severity.into());
        }
        for name in ["span_ft", "wind_from_deg", "airspeed_floor_ft_s", "dt_s"] {
            keys.insert(name.into(), self.real(name).into());
        }
        let seed = VARIABLES.iter().position(|v| v.name == "seed").map_or(0, |i| self.integers[i]);
        keys.insert("seed".into(), seed.into());
        serde_json::Value::Object(keys).to_string()
    }

    fn state(&self) -> TurbFlightState {
        TurbFlightState {
            height_ft: self.real("height_ft"),
            airspeed_ft_s: self.real("airspeed_ft_s"),
            phi_rad: self.real("phi_rad"),
            theta_rad: self.real("theta_rad"),
            psi_rad: self.real("psi_rad"),
        }
    }

    /// One environment step with the current inputs, written to the outputs.
    fn advance(&mut self) -> Result<(), String> {
        let state = self.state();
        let mean = self.real("mean_wind_ft_s");
        let wind = self.wind.as_mut().ok_or("not initialized")?;
        wind.set_mean_wind(mean).map_err(|e| format!("at t = {} s: {e}", self.time_s))?;
        let out = wind.step_state(&state).map_err(|e| format!("at t = {} s: {e}", self.time_s))?;
        for (name, value) in
            ["u_ft_s", "v_ft_s", "w_ft_s", "p_rad_s", "q_rad_s", "r_rad_s"].iter().zip(out)
        {
            if let Some(i) = VARIABLES.iter().position(|v| v.name == *name) {
                self.reals[i] = value;
            }
        }
        Ok(())
    }

    fn exit_initialization(&mut self) -> Fmi2Status {
        let seed = VARIABLES.iter().position(|v| v.name == "seed").map_or(0, |i| self.integers[i]);
        if seed < 0 {
            return self.error(&format!("seed must be >= 0, got {seed}"));
        }
        match TurbWind::from_json(&self.configuration()) {
            Ok(w) => self.wind = Some(w),
            Err(e) => return self.error(&e),
        }
        if let Err(e) = self.advance() {
            return self.error(&e);
        }
        self.phase = Phase::Stepping;
        FMI2_OK
    }

    fn do_step(&mut self, t: f64, h: f64) -> Fmi2Status {
        if self.phase != Phase::Stepping {
            return self.error("fmi2DoStep before fmi2ExitInitializationMode");
        }
        let dt = self.real("dt_s");
        let close = (h - dt).abs() <= 1e-9 * dt;
        if !close {
            return self.error(&format!(
                "communicationStepSize {h} s is not dt_s = {dt} s (the filter step is the communication step)"
            ));
        }
        self.time_s = t + h;
        match self.advance() {
            Ok(()) => FMI2_OK,
            Err(e) => self.error(&e),
        }
    }

    /// Whether variable `index` may be set now (inputs always before termination,
    /// parameters only before initialization ends).
    fn settable(&self, index: usize) -> bool {
        match VARIABLES[index].causality {
            Causality::Input => self.phase != Phase::Terminated,
            Causality::Parameter => {
                matches!(self.phase, Phase::Instantiated | Phase::Initialization)
            }
            Causality::Output => false,
        }
    }
}

/// Runs `f` on the instance `c`, catching a panic (`fmi2Fatal`).
fn with(c: *mut c_void, f: impl FnOnce(&mut Instance) -> Fmi2Status) -> Fmi2Status {
    if c.is_null() {
        return FMI2_ERROR;
    }
    // SAFETY: a component from fmi2Instantiate (the FMI contract: one thread at a time).
    let instance = unsafe { &mut *c.cast::<Instance>() };
    catch_unwind(AssertUnwindSafe(|| f(instance))).unwrap_or(FMI2_FATAL)
}

/// The `n` value references at `vr` (an empty slice for n = 0), or `None` if null.
fn refs<'a>(vr: *const u32, n: usize) -> Option<&'a [u32]> {
    if n == 0 {
        return Some(&[]);
    }
    // SAFETY: the importer passes arrays of n elements (FMI contract); null is refused.
    (!vr.is_null() && vr.is_aligned()).then(|| unsafe { std::slice::from_raw_parts(vr, n) })
}

/// For each reference, the variable index if it has the kind `want`.
fn indices(i: &Instance, vr: &[u32], want: fn(&Kind) -> bool) -> Result<Vec<usize>, Fmi2Status> {
    vr.iter()
        .map(|&r| match model::variable(r) {
            Some((k, v)) if want(&v.kind) => Ok(k),
            _ => Err(i.error(&format!("no variable of this type has value reference {r}"))),
        })
        .collect()
}

/// `fmi2GetTypesPlatform`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: a co-simulation instance (null for another type or GUID).
#[unsafe(no_mangle)]
pub extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    _resource_location: *const c_char,
    functions: *const Fmi2CallbackFunctions,
    _visible: c_int,
    _logging_on: c_int,
) -> *mut c_void {
    catch_unwind(|| {
        let text = |p: *const c_char| {
            // SAFETY: NUL-terminated strings from the importer, null refused.
            (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_owned())
        };
        let name = text(instance_name).unwrap_or_default();
        // SAFETY: null or the importer's callback struct.
        let callbacks = (!functions.is_null()).then(|| unsafe { &*functions });
        let logger = callbacks.and_then(|f| f.logger);
        let env = callbacks.map_or(std::ptr::null_mut(), |f| f.component_environment);
        let instance = Instance::new(name, logger, env);
        let guid = text(guid);
        if fmu_type != FMI2_COSIMULATION || guid.as_deref() != Some(model::GUID_C) {
            instance.log(FMI2_ERROR, "fmi2Instantiate: a co-simulation FMU of another GUID");
            return std::ptr::null_mut();
        }
        Box::into_raw(Box::new(instance)).cast::<c_void>()
    })
    .unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    if !c.is_null() {
        // SAFETY: a component from fmi2Instantiate, freed once.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c.cast::<Instance>()) }));
    }
}

/// `fmi2SetDebugLogging` (every message is logged; categories are not filtered).
#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetDebugLogging(
    c: *mut c_void,
    _on: c_int,
    _n: usize,
    _categories: *const *const c_char,
) -> Fmi2Status {
    with(c, |_| FMI2_OK)
}

/// `fmi2SetupExperiment` (the start time is the time of the first sample).
#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetupExperiment(
    c: *mut c_void,
    _tol_defined: c_int,
    _tol: f64,
    start: f64,
    _stop_defined: c_int,
    _stop: f64,
) -> Fmi2Status {
    with(c, |i| {
        i.time_s = start;
        FMI2_OK
    })
}

/// `fmi2EnterInitializationMode`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> Fmi2Status {
    with(c, |i| {
        i.phase = Phase::Initialization;
        FMI2_OK
    })
}

/// `fmi2ExitInitializationMode`: builds the environment from the parameters and computes
/// the first sample from the inputs.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> Fmi2Status {
    with(c, Instance::exit_initialization)
}

/// `fmi2Terminate`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2Terminate(c: *mut c_void) -> Fmi2Status {
    with(c, |i| {
        i.phase = Phase::Terminated;
        FMI2_OK
    })
}

/// `fmi2Reset`: the instantiated state, every variable at its start value.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2Reset(c: *mut c_void) -> Fmi2Status {
    with(c, |i| {
        i.set_start_values();
        FMI2_OK
    })
}

/// Reads the `n` variables at `vr` of the kind `want` into `value` with `read`.
fn get<T>(
    c: *mut c_void,
    (vr, n, value): (*const u32, usize, *mut T),
    want: fn(&Kind) -> bool,
    read: fn(&Instance, usize) -> T,
) -> Fmi2Status {
    with(c, |i| {
        let Some(vr) = refs(vr, n) else { return i.error("null value references") };
        let idx = match indices(i, vr, want) {
            Ok(x) => x,
            Err(s) => return s,
        };
        if n > 0 && (value.is_null() || !value.is_aligned()) {
            return i.error("null or misaligned values");
        }
        for (k, &j) in idx.iter().enumerate() {
            // SAFETY: an array of n values (FMI contract), checked non-null and aligned.
            unsafe { *value.add(k) = read(i, j) };
        }
        FMI2_OK
    })
}

/// Writes the `n` values at `value` to the variables at `vr` of the kind `want` with
/// `write`, each if it may be set now.
fn set<T: Copy>(
    c: *mut c_void,
    (vr, n, value): (*const u32, usize, *const T),
    want: fn(&Kind) -> bool,
    write: fn(&mut Instance, usize, T) -> Result<(), String>,
) -> Fmi2Status {
    with(c, |i| {
        let Some(vr) = refs(vr, n) else { return i.error("null value references") };
        let idx = match indices(i, vr, want) {
            Ok(x) => x,
            Err(s) => return s,
        };
        if n > 0 && (value.is_null() || !value.is_aligned()) {
            return i.error("null or misaligned values");
        }
        for (k, &j) in idx.iter().enumerate() {
            if !i.settable(j) {
                return i.error(&format!("{} cannot be set now", VARIABLES[j].name));
            }
            // SAFETY: an array of n values (FMI contract), checked non-null and aligned.
            let v = unsafe { *value.add(k) };
            if let Err(e) = write(i, j, v) {
                return i.error(&e);
            }
        }
        FMI2_OK
    })
}

fn is_real(k: &Kind) -> bool {
    matches!(k, Kind::Real(_))
}
fn is_integer(k: &Kind) -> bool {
    matches!(k, Kind::Integer(_))
}
fn is_string(k: &Kind) -> bool {
    matches!(k, Kind::Str(_))
}

/// `fmi2GetReal`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetReal(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    value: *mut f64,
) -> Fmi2Status {
    get(c, (vr, n, value), is_real, |i, j| i.reals[j])
}

/// `fmi2SetReal`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetReal(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    value: *const f64,
) -> Fmi2Status {
    set(c, (vr, n, value), is_real, |i, j, v| {
        i.reals[j] = v;
        Ok(())
    })
}

/// `fmi2GetInteger`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetInteger(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    value: *mut c_int,
) -> Fmi2Status {
    get(c, (vr, n, value), is_integer, |i, j| i.integers[j])
}

/// `fmi2SetInteger`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetInteger(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    value: *const c_int,
) -> Fmi2Status {
    set(c, (vr, n, value), is_integer, |i, j, v| {
        i.integers[j] = v;
        Ok(())
    })
}

/// `fmi2GetString` (pointers valid until the instance's next call).
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetString(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    value: *mut *const c_char,
) -> Fmi2Status {
    get(c, (vr, n, value), is_string, |i, j| i.strings[j].as_ptr())
}

/// `fmi2SetString`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetString(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    value: *const *const c_char,
) -> Fmi2Status {
    set(c, (vr, n, value), is_string, |i, j, p| {
        if p.is_null() {
            return Err(format!("{}: null string", VARIABLES[j].name));
        }
        // SAFETY: a NUL-terminated string from the importer.
        i.strings[j] = unsafe { CStr::from_ptr(p) }.to_owned();
        Ok(())
    })
}

/// `fmi2GetBoolean`: the FMU has no Boolean variables.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetBoolean(
    c: *mut c_void,
    _vr: *const u32,
    n: usize,
    _value: *mut c_int,
) -> Fmi2Status {
    with(c, |i| if n == 0 { FMI2_OK } else { i.error("the FMU has no Boolean variables") })
}

/// `fmi2SetBoolean`: the FMU has no Boolean variables.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetBoolean(
    c: *mut c_void,
    _vr: *const u32,
    n: usize,
    _value: *const c_int,
) -> Fmi2Status {
    with(c, |i| if n == 0 { FMI2_OK } else { i.error("the FMU has no Boolean variables") })
}

/// `fmi2DoStep` (module docs: the step must be `dt_s`).
#[unsafe(no_mangle)]
pub extern "C" fn fmi2DoStep(c: *mut c_void, t: f64, h: f64, _no_prior: c_int) -> Fmi2Status {
    with(c, |i| i.do_step(t, h))
}

/// `fmi2CancelStep`: steps are synchronous.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2CancelStep(c: *mut c_void) -> Fmi2Status {
    with(c, |i| i.error("fmi2CancelStep: steps are synchronous"))
}

/// `fmi2GetFMUstate`: a copy of the instance.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetFMUstate(c: *mut c_void, state: *mut *mut c_void) -> Fmi2Status {
    with(c, |i| {
        if state.is_null() {
            return i.error("fmi2GetFMUstate: null state");
        }
        // SAFETY: checked non-null; a previous copy there is freed.
        unsafe {
            let old = *state;
            if !old.is_null() {
                drop(Box::from_raw(old.cast::<Instance>()));
            }
            *state = Box::into_raw(Box::new(i.clone())).cast::<c_void>();
        }
        FMI2_OK
    })
}

/// `fmi2SetFMUstate`: the instance as the copy was.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetFMUstate(c: *mut c_void, state: *mut c_void) -> Fmi2Status {
    with(c, |i| {
        if state.is_null() {
            return i.error("fmi2SetFMUstate: null state");
        }
        // SAFETY: a copy from fmi2GetFMUstate.
        *i = unsafe { &*state.cast::<Instance>() }.clone();
        FMI2_OK
    })
}

/// `fmi2FreeFMUstate`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2FreeFMUstate(c: *mut c_void, state: *mut *mut c_void) -> Fmi2Status {
    with(c, |_| {
        if !state.is_null() {
            // SAFETY: a copy from fmi2GetFMUstate, freed once.
            unsafe {
                if !(*state).is_null() {
                    drop(Box::from_raw((*state).cast::<Instance>()));
                }
                *state = std::ptr::null_mut();
            }
        }
        FMI2_OK
    })
}

/// Refuses a function the FMU does not provide (its capability flags say so).
fn unsupported(c: *mut c_void, what: &str) -> Fmi2Status {
    with(c, |i| i.error(&format!("{what} is not supported")))
}

/// `fmi2SerializedFMUstateSize`: not supported.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2SerializedFMUstateSize(
    c: *mut c_void,
    _s: *mut c_void,
    _size: *mut usize,
) -> Fmi2Status {
    unsupported(c, "fmi2SerializedFMUstateSize")
}

/// `fmi2SerializeFMUstate`: not supported.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2SerializeFMUstate(
    c: *mut c_void,
    _s: *mut c_void,
    _b: *mut c_char,
    _size: usize,
) -> Fmi2Status {
    unsupported(c, "fmi2SerializeFMUstate")
}

/// `fmi2DeSerializeFMUstate`: not supported.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2DeSerializeFMUstate(
    c: *mut c_void,
    _b: *const c_char,
    _size: usize,
    _s: *mut *mut c_void,
) -> Fmi2Status {
    unsupported(c, "fmi2DeSerializeFMUstate")
}

/// `fmi2GetDirectionalDerivative`: not supported.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: *mut c_void,
    _u: *const u32,
    _nu: usize,
    _z: *const u32,
    _nz: usize,
    _dv: *const f64,
    _dz: *mut f64,
) -> Fmi2Status {
    unsupported(c, "fmi2GetDirectionalDerivative")
}

/// `fmi2SetRealInputDerivatives`: not supported.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetRealInputDerivatives(
    c: *mut c_void,
    _vr: *const u32,
    _n: usize,
    _order: *const c_int,
    _v: *const f64,
) -> Fmi2Status {
    unsupported(c, "fmi2SetRealInputDerivatives")
}

/// `fmi2GetRealOutputDerivatives`: not supported.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetRealOutputDerivatives(
    c: *mut c_void,
    _vr: *const u32,
    _n: usize,
    _order: *const c_int,
    _v: *mut f64,
) -> Fmi2Status {
    unsupported(c, "fmi2GetRealOutputDerivatives")
}

/// `fmi2GetStatus`: not supported (steps are synchronous).
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetStatus(c: *mut c_void, _kind: c_int, _value: *mut c_int) -> Fmi2Status {
    unsupported(c, "fmi2GetStatus")
}

/// `fmi2GetRealStatus`: not supported.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetRealStatus(c: *mut c_void, _kind: c_int, _value: *mut f64) -> Fmi2Status {
    unsupported(c, "fmi2GetRealStatus")
}

/// `fmi2GetIntegerStatus`: not supported.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetIntegerStatus(
    c: *mut c_void,
    _kind: c_int,
    _value: *mut c_int,
) -> Fmi2Status {
    unsupported(c, "fmi2GetIntegerStatus")
}

/// `fmi2GetBooleanStatus`: not supported.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetBooleanStatus(
    c: *mut c_void,
    _kind: c_int,
    _value: *mut c_int,
) -> Fmi2Status {
    unsupported(c, "fmi2GetBooleanStatus")
}

/// `fmi2GetStringStatus`: not supported.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetStringStatus(
    c: *mut c_void,
    _kind: c_int,
    _value: *mut *const c_char,
) -> Fmi2Status {
    unsupported(c, "fmi2GetStringStatus")
}

//! # turb-capi: the wind environment through a C ABI
//!
//! For simulators written in C and C++ (JSBSim, FlightGear, Gazebo with PX4, ArduPilot
//! SITL): an opaque handle [`TurbWind`] made from a configuration, stepped once per time
//! step with the flight state, giving the body-axis wind `u v w` (ft/s) and the rotational
//! gusts `p q r` (rad/s) of [`turb_wind::WindEnvironment::step`]. The header is
//! `include/turb_capi.h` (cbindgen; `tests/header.rs` checks it is current), the example
//! `examples/c/wind.c`.
//!
//! - Create: [`turb_wind_new_json`] (a JSON object with the keys of a scenario's `wind`
//!   source, no trajectory, plus `dt_s`) or [`turb_wind_new`] (the C struct
//!   [`TurbWindSettings`]). The noise is the `wind` stream of the seed, so a handle gives
//!   what `turb wind` gives for the same options, seed and flight states.
//! - Step: [`turb_wind_step`]; the first step after creation or a reset starts the
//!   turbulence in the stationary law of that step's state.
//! - [`turb_wind_reset`] with a seed starts over; [`turb_wind_free`] frees.
//! - Errors: every function returns a status ([`TURB_OK`] or an error code) and never
//!   unwinds into C: a panic is caught and returned as [`TURB_ERR_PANIC`]. Null and
//!   misaligned pointers and short buffers are errors. [`turb_last_error`] gives the message
//!   of the last error on the calling thread.
//! - The correlated field at n body-axis points ([`field`]): [`turb_field_new_json`],
//!   [`turb_field_fill`] (frames of `u v w` per point), [`turb_field_reset`],
//!   [`turb_field_free`].
//! - Threads: a handle is not shared; use one per thread (a handle may move between threads
//!   between calls). The messages are per thread.

#![warn(missing_docs)]
// Every entry point checks its pointers before dereferencing them (null, alignment); the
// lint cannot see that and would ask for `unsafe fn`, which C callers cannot honour anyway.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

pub mod config;
pub mod field;

pub use config::{TURB_DRYDEN, TURB_VON_KARMAN, TurbWindSettings};

use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use turb_wind::{FlightState, ValidWindConfig, WIND_STREAM, WindEnvironment, WindOptions};

/// Success.
pub const TURB_OK: i32 = 0;
/// A pointer argument is null.
pub const TURB_ERR_NULL: i32 = 1;
/// A pointer argument is not aligned for its type.
pub const TURB_ERR_ALIGN: i32 = 2;
/// A buffer is shorter than the function writes.
pub const TURB_ERR_LENGTH: i32 = 3;
/// The configuration is invalid (the message names the key or parameter).
pub const TURB_ERR_CONFIG: i32 = 4;
/// A flight state is invalid (the message names the quantity and the step).
pub const TURB_ERR_STATE: i32 = 5;
/// An internal error (a caught panic); the handle should be freed.
pub const TURB_ERR_PANIC: i32 = 6;
/// The JSON text is not valid UTF-8.
pub const TURB_ERR_UTF8: i32 = 7;

/// Values [`turb_wind_step`] writes: `u v w` (ft/s) and `p q r` (rad/s), body axes.
pub const TURB_WIND_OUTPUTS: usize = 6;

/// The flight state of one step.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurbFlightState {
    /// Height above ground, ft (> 0).
    pub height_ft: f64,
    /// True airspeed relative to the air mass, ft/s (>= 0; the turbulence takes at least the
    /// configuration's floor, 1 ft/s by default).
    pub airspeed_ft_s: f64,
    /// Roll angle, rad (3-2-1 Euler angles, body from north-east-down).
    pub phi_rad: f64,
    /// Pitch angle, rad.
    pub theta_rad: f64,
    /// Heading, rad.
    pub psi_rad: f64,
}

/// A wind environment (opaque to C).
#[derive(Debug, Clone)]
pub struct TurbWind {
    options: WindOptions,
    dt_s: f64,
    config: ValidWindConfig,
    environment: Option<WindEnvironment>,
    /// The mean wind at 20 ft set through [`turb_wind_set_mean_wind`], ft/s.
    mean_wind_ft_s: Option<f64>,
}

/// An error of an entry point: its code and message.
struct Failure(i32, String);

impl TurbWind {
    /// A handle from the JSON configuration of [`turb_wind_new_json`], for Rust front ends
    /// over this ABI (the FMU); the error is the message.
    pub fn from_json(text: &str) -> Result<Self, String> {
        config::from_json(text).and_then(|o| Self::new(o).map_err(|Failure(_, m)| m))
    }

    /// [`turb_wind_step`] from Rust: `u v w` (ft/s) and `p q r` (rad/s), body axes.
    pub fn step_state(&mut self, s: &TurbFlightState) -> Result<[f64; TURB_WIND_OUTPUTS], String> {
        self.step(s).map_err(|Failure(_, m)| m)
    }

    fn new((options, dt_s): (WindOptions, f64)) -> Result<Self, Failure> {
        let config = options
            .config(dt_s, WIND_STREAM)
            .and_then(|c| c.check())
            .map_err(|e| Failure(TURB_ERR_CONFIG, e.to_string()))?;
        Ok(Self { options, dt_s, config, environment: None, mean_wind_ft_s: None })
    }

    fn step(&mut self, s: &TurbFlightState) -> Result<[f64; TURB_WIND_OUTPUTS], Failure> {
        let state = FlightState {
            height_ft: s.height_ft,
            airspeed_ft_s: s.airspeed_ft_s,
            phi_rad: s.phi_rad,
            theta_rad: s.theta_rad,
            psi_rad: s.psi_rad,
        };
        let env = match &mut self.environment {
            Some(env) => env,
            None => {
                let mut env = self
                    .config
                    .environment(0, &state)
                    .map_err(|e| Failure(TURB_ERR_STATE, e.to_string()))?;
                if let Some(w) = self.mean_wind_ft_s {
                    env.set_mean_wind_20ft_ft_s(w)
                        .map_err(|e| Failure(TURB_ERR_CONFIG, e.to_string()))?;
                }
                self.environment.insert(env)
            }
        };
        let w = env.step(&state).map_err(|e| Failure(TURB_ERR_STATE, e.to_string()))?;
        let [u, v, ww] = w.body_ft_s;
        let [p, q, r] = w.rates_rad_s;
        Ok([u, v, ww, p, q, r])
    }

    /// [`turb_wind_set_mean_wind`] from Rust.
    pub fn set_mean_wind(&mut self, w20_ft_s: f64) -> Result<(), String> {
        if !(w20_ft_s.is_finite() && w20_ft_s >= 0.0) {
            return Err(format!("mean wind at 20 ft must be finite and >= 0 ft/s, got {w20_ft_s}"));
        }
        if let Some(env) = &mut self.environment {
            env.set_mean_wind_20ft_ft_s(w20_ft_s).map_err(|e| e.to_string())?;
        }
        self.mean_wind_ft_s = Some(w20_ft_s);
        Ok(())
    }

    fn reset(&mut self, seed: u64) -> Result<(), Failure> {
        let mut options = self.options.clone();
        options.noise.seed = seed;
        *self = Self::new((options, self.dt_s))?;
        Ok(())
    }
}

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

fn set_last_error(message: &str) {
    let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
    LAST_ERROR.with(|e| *e.borrow_mut() = text);
}

/// Runs `f`, catching a panic; an error's message becomes the thread's last error.
fn guard(f: impl FnOnce() -> Result<(), Failure>) -> i32 {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(())) => TURB_OK,
        Ok(Err(Failure(code, message))) => {
            set_last_error(&message);
            code
        }
        Err(panic) => {
            let why = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            set_last_error(&format!("internal error (a panic, caught): {why}"));
            TURB_ERR_PANIC
        }
    }
}

/// `ptr` as a reference, or the error naming `what` if it is null or misaligned.
fn checked<'a, T>(ptr: *const T, what: &str) -> Result<&'a T, Failure> {
    if ptr.is_null() {
        return Err(Failure(TURB_ERR_NULL, format!("{what} is null")));
    }
    if !ptr.cast::<u8>().addr().is_multiple_of(std::mem::align_of::<T>()) {
        return Err(Failure(TURB_ERR_ALIGN, format!("{what} is not aligned")));
    }
    // SAFETY: non-null and aligned; the caller passes a pointer to a live T.
    Ok(unsafe { &*ptr })
}

/// Writes a new handle to `*out` (null on error).
fn create(out: *mut *mut TurbWind, make: impl FnOnce() -> Result<TurbWind, Failure>) -> i32 {
    guard(|| {
        checked(out.cast_const(), "out")?;
        // SAFETY: `out` was checked non-null and aligned.
        unsafe { *out = std::ptr::null_mut() };
        let handle = Box::into_raw(Box::new(make()?));
        // SAFETY: as above.
        unsafe { *out = handle };
        Ok(())
    })
}

/// Creates an environment from a JSON object (UTF-8, NUL-terminated): the keys of a
/// scenario's `wind` source (`model`, `spec`, `method`, `w20_ft_s` or `severity`,
/// `exceedance`, `span_ft`, `mean_wind_ft_s`, `wind_from_deg`, `shear`, `flight_phase`,
/// `shear_exponent`, `airspeed_floor_ft_s`, `discrete_gusts` as `{axis, amplitude_ft_s,
/// length_ft, start_s}`, `signs`, `seed`) and `dt_s`, every length and speed in ft. Writes
/// the handle to `*out` (null on error). Returns [`TURB_OK`], or [`TURB_ERR_NULL`],
/// [`TURB_ERR_ALIGN`], [`TURB_ERR_UTF8`], [`TURB_ERR_CONFIG`] (the message names the key).
#[unsafe(no_mangle)]
pub extern "C" fn turb_wind_new_json(json: *const c_char, out: *mut *mut TurbWind) -> i32 {
    create(out, || {
        checked(json, "json")?;
        // SAFETY: a non-null pointer to a NUL-terminated string (the documented contract).
        let text = unsafe { CStr::from_ptr(json) };
        let text = text.to_str().map_err(|e| Failure(TURB_ERR_UTF8, format!("json: {e}")))?;
        TurbWind::new(config::from_json(text).map_err(|e| Failure(TURB_ERR_CONFIG, e))?)
    })
}

/// Creates an environment from [`TurbWindSettings`]. Writes the handle to `*out` (null on
/// error). Returns [`TURB_OK`], or [`TURB_ERR_NULL`], [`TURB_ERR_ALIGN`], [`TURB_ERR_CONFIG`].
#[unsafe(no_mangle)]
pub extern "C" fn turb_wind_new(settings: *const TurbWindSettings, out: *mut *mut TurbWind) -> i32 {
    create(out, || {
        let s = checked(settings, "settings")?;
        TurbWind::new(s.options().map_err(|e| Failure(TURB_ERR_CONFIG, e))?)
    })
}

/// One time step: writes `u v w` (ft/s) and `p q r` (rad/s), body axes, to `out[0..6]`
/// (`len` >= [`TURB_WIND_OUTPUTS`]). The first step after creation or a reset starts the
/// turbulence at `state`. Returns [`TURB_OK`], or [`TURB_ERR_NULL`], [`TURB_ERR_ALIGN`],
/// [`TURB_ERR_LENGTH`], [`TURB_ERR_STATE`] (nothing is written on error).
#[unsafe(no_mangle)]
pub extern "C" fn turb_wind_step(
    wind: *mut TurbWind,
    state: *const TurbFlightState,
    out: *mut f64,
    len: usize,
) -> i32 {
    guard(|| {
        checked(wind.cast_const(), "wind")?;
        let state = checked(state, "state")?;
        checked(out.cast_const(), "out")?;
        if len < TURB_WIND_OUTPUTS {
            return Err(Failure(
                TURB_ERR_LENGTH,
                format!("out has {len} values; step writes {TURB_WIND_OUTPUTS}"),
            ));
        }
        // SAFETY: checked non-null and aligned; one handle per thread (documented).
        let handle = unsafe { &mut *wind };
        let values = handle.step(state)?;
        // SAFETY: `out` is non-null, aligned and holds at least `len` >= 6 values.
        unsafe { std::slice::from_raw_parts_mut(out, TURB_WIND_OUTPUTS) }.copy_from_slice(&values);
        Ok(())
    })
}

/// Starts over with `seed`: the next step starts the turbulence again, drawing that seed's
/// noise. Returns [`TURB_OK`], or [`TURB_ERR_NULL`], [`TURB_ERR_ALIGN`].
#[unsafe(no_mangle)]
pub extern "C" fn turb_wind_reset(wind: *mut TurbWind, seed: u64) -> i32 {
    guard(|| {
        checked(wind.cast_const(), "wind")?;
        // SAFETY: checked non-null and aligned.
        unsafe { &mut *wind }.reset(seed)
    })
}

/// Sets the mean wind at 20 ft, ft/s (finite, >= 0), from the next step on (the profile
/// and direction stay the configuration's; a reset returns to the configuration's mean
/// wind). Returns [`TURB_OK`], or [`TURB_ERR_NULL`], [`TURB_ERR_ALIGN`], [`TURB_ERR_CONFIG`].
#[unsafe(no_mangle)]
pub extern "C" fn turb_wind_set_mean_wind(wind: *mut TurbWind, mean_wind_ft_s: f64) -> i32 {
    guard(|| {
        checked(wind.cast_const(), "wind")?;
        // SAFETY: checked non-null and aligned.
        unsafe { &mut *wind }.set_mean_wind(mean_wind_ft_s).map_err(|e| Failure(TURB_ERR_CONFIG, e))
    })
}

/// Frees a handle from [`turb_wind_new`] or [`turb_wind_new_json`]; null is ignored.
#[unsafe(no_mangle)]
pub extern "C" fn turb_wind_free(wind: *mut TurbWind) {
    if !wind.is_null() {
        // SAFETY: a handle from Box::into_raw, freed once (the caller's contract).
        let _ = catch_unwind(AssertUnwindSafe(|| drop(unsafe { Box::from_raw(wind) })));
    }
}

/// The message of the last error on the calling thread (empty if none), valid until the
/// next call of a `turb_` function on this thread. Never null.
#[unsafe(no_mangle)]
pub extern "C" fn turb_last_error() -> *const c_char {
    LAST_ERROR.with(|e| e.borrow().as_ptr())
}

/// The correlated field at n body-axis points (opaque to C; [`field`]).
pub struct TurbField(field::FieldHandle);

/// Creates a field from a JSON object (the keys of [`field`]: a theoretical source's
/// turbulence keys in ft, `coherence`, `decay`, `block_s`, `seed`, `dt_s`) at the
/// `n_points` points `points_ft` (x, y, z per point, ft, body axes: `3 n_points` values).
/// Writes the handle to `*out` (null on error). Returns [`TURB_OK`], or [`TURB_ERR_NULL`],
/// [`TURB_ERR_ALIGN`], [`TURB_ERR_LENGTH`] (no points, or too many), [`TURB_ERR_UTF8`],
/// [`TURB_ERR_CONFIG`].
#[unsafe(no_mangle)]
pub extern "C" fn turb_field_new_json(
    json: *const c_char,
    points_ft: *const f64,
    n_points: usize,
    out: *mut *mut TurbField,
) -> i32 {
    guard(|| {
        checked(out.cast_const(), "out")?;
        // SAFETY: `out` was checked non-null and aligned.
        unsafe { *out = std::ptr::null_mut() };
        checked(json, "json")?;
        checked(points_ft, "points_ft")?;
        let values = n_points
            .checked_mul(3)
            .filter(|&v| n_points > 0 && v <= isize::MAX as usize / 8)
            .ok_or_else(|| {
                Failure(TURB_ERR_LENGTH, format!("n_points: {n_points} (need at least 1)"))
            })?;
        // SAFETY: a NUL-terminated string; `3 n_points` doubles at `points_ft` (the contract).
        let (text, flat) =
            unsafe { (CStr::from_ptr(json), std::slice::from_raw_parts(points_ft, values)) };
        let text = text.to_str().map_err(|e| Failure(TURB_ERR_UTF8, format!("json: {e}")))?;
        let points: Vec<[f64; 3]> = flat.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
        let config = |e: String| Failure(TURB_ERR_CONFIG, e);
        let valid = field::field(text, &points, None).map_err(config)?;
        let handle = field::FieldHandle::new(valid, text.to_string(), points).map_err(config)?;
        // SAFETY: as above.
        unsafe { *out = Box::into_raw(Box::new(TurbField(handle))) };
        Ok(())
    })
}

/// Values per frame of a field: `3 n_points` (`u v w` per point); 0 for null.
#[unsafe(no_mangle)]
pub extern "C" fn turb_field_channels(field: *const TurbField) -> usize {
    catch_unwind(AssertUnwindSafe(|| checked(field, "field").map_or(0, |f| f.0.channels())))
        .unwrap_or(0)
}

/// The next `frames` frames of the field: `frames x 3 n_points` values (`u v w` per point,
/// ft/s) into `out` (`len` at least that). Returns [`TURB_OK`], or [`TURB_ERR_NULL`],
/// [`TURB_ERR_ALIGN`], [`TURB_ERR_LENGTH`], [`TURB_ERR_CONFIG`].
#[unsafe(no_mangle)]
pub extern "C" fn turb_field_fill(
    field: *mut TurbField,
    out: *mut f64,
    frames: usize,
    len: usize,
) -> i32 {
    guard(|| {
        checked(field.cast_const(), "field")?;
        // SAFETY: checked non-null and aligned; one handle per thread.
        let handle = unsafe { &mut *field };
        let need = frames.checked_mul(handle.0.channels()).ok_or_else(|| {
            Failure(TURB_ERR_LENGTH, format!("frames: {frames} frames overflow a buffer"))
        })?;
        if need == 0 {
            return Ok(());
        }
        checked(out.cast_const(), "out")?;
        if len < need {
            return Err(Failure(
                TURB_ERR_LENGTH,
                format!("out has {len} values; {frames} frames need {need}"),
            ));
        }
        // SAFETY: non-null, aligned, at least `need` values (the contract).
        let buffer = unsafe { std::slice::from_raw_parts_mut(out, need) };
        handle.0.fill(buffer).map_err(|e| Failure(TURB_ERR_CONFIG, e))
    })
}

/// Starts the field over with `seed`. Returns [`TURB_OK`], or [`TURB_ERR_NULL`],
/// [`TURB_ERR_ALIGN`], [`TURB_ERR_CONFIG`].
#[unsafe(no_mangle)]
pub extern "C" fn turb_field_reset(field: *mut TurbField, seed: u64) -> i32 {
    guard(|| {
        checked(field.cast_const(), "field")?;
        // SAFETY: checked non-null and aligned.
        let handle = unsafe { &mut *field };
        handle.0 = handle.0.reseeded(seed).map_err(|e| Failure(TURB_ERR_CONFIG, e))?;
        Ok(())
    })
}

/// Frees a field handle; null is ignored.
#[unsafe(no_mangle)]
pub extern "C" fn turb_field_free(field: *mut TurbField) {
    if !field.is_null() {
        // SAFETY: a handle from Box::into_raw, freed once (the caller's contract).
        let _ = catch_unwind(AssertUnwindSafe(|| drop(unsafe { Box::from_raw(field) })));
    }
}

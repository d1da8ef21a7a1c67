//! # `turb._turb`: the compiled core of the `turb` Python package
//!
//! PyO3 bindings of the `turb` facade and `turb-study` (never the command line): MIL-F-8785C
//! / MIL-HDBK-1797 Dryden and von Karman turbulence ([`gusts`]), SciPy-compatible spectral
//! analysis ([`signal`]), correlated fields over many points ([`field`]) and LTI ([`lti`]), vehicles, CETI and ADE ([`vehicles`]) and
//! scenario studies ([`study`]). numpy arrays in and out; arrays the toolkit computes are
//! handed to numpy without a copy where the layout allows (a `Vec` becomes the array's
//! buffer); long work runs without the GIL. Errors raise `ValueError` (bad input) or
//! `OSError` (files) with the command line's one-line message ([`errors`]).
//!
//! The Python layer (`python/turb/__init__.py`) gives SciPy's signatures (array-likes,
//! `axis`, squeezing) on top of these one- and two-dimensional functions.

pub mod arrays;
pub mod ensemble;
pub mod errors;
pub mod field;
pub mod gusts;
pub mod interrupt;
pub mod limits;
pub mod lti;
pub mod signal;
pub mod study;
pub mod vehicles;
pub mod wind;

use pyo3::prelude::*;

/// The extension module `turb._turb`.
#[pymodule]
fn _turb(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("PRESETS", turb::vehicles::Preset::NAMES.to_vec())?;
    m.add("CETI_MODELS", turb::ceti::CetiKind::NAMES.to_vec())?;
    m.add_class::<gusts::Turbulence>()?;
    m.add_class::<gusts::GustConfig>()?;
    m.add_class::<gusts::GustGenerator>()?;
    m.add_class::<ensemble::GustBatch>()?;
    m.add_class::<vehicles::Vehicle>()?;
    m.add_class::<wind::WindConfig>()?;
    m.add_class::<wind::WindEnvironment>()?;
    m.add_function(wrap_pyfunction!(field::field, m)?)?;
    m.add_function(wrap_pyfunction!(field::modal_field, m)?)?;
    m.add_function(wrap_pyfunction!(signal::welch, m)?)?;
    m.add_function(wrap_pyfunction!(signal::csd, m)?)?;
    m.add_function(wrap_pyfunction!(signal::coherence, m)?)?;
    m.add_function(wrap_pyfunction!(signal::welch_complex, m)?)?;
    m.add_function(wrap_pyfunction!(lti::c2d, m)?)?;
    m.add_function(wrap_pyfunction!(lti::lsim, m)?)?;
    m.add_function(wrap_pyfunction!(vehicles::vehicle, m)?)?;
    m.add_function(wrap_pyfunction!(vehicles::ceti, m)?)?;
    m.add_function(wrap_pyfunction!(vehicles::ade, m)?)?;
    m.add_function(wrap_pyfunction!(vehicles::iris_ade, m)?)?;
    m.add_function(wrap_pyfunction!(study::run_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(limits::set_max_memory, m)?)?;
    Ok(())
}

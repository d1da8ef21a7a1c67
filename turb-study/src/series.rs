//! The series of a study are [`Signals`] (the toolkit's one signal type): every source and
//! simulation produces them, and spectra, comparisons and figures read their channels by
//! name. This module holds what a study adds: gust signals from rows, shared channels, and
//! the table a series is written as.

pub use turb_lti_sim::Signals;
use turb_output::Table;

/// Channel names of gust series: the three linear gust velocities and the three rotary gusts.
pub const GUST_CHANNELS: [&str; 6] = turb_vehicles::GUST_SIGNALS;
/// Units of [`GUST_CHANNELS`] (feet, as the thesis and MIL-HDBK-1797).
pub const GUST_UNITS: [&str; 6] = ["ft/s", "ft/s", "ft/s", "rad/s", "rad/s", "rad/s"];

/// Gust signals ([`GUST_CHANNELS`] in [`GUST_UNITS`]) at step `dt_s` from one row per sample.
pub fn gusts(dt_s: f64, rows: &[[f64; 6]]) -> crate::Result<Signals> {
    let names = GUST_CHANNELS.map(String::from).to_vec();
    let units = GUST_UNITS.map(String::from).to_vec();
    Ok(Signals::from_frames(dt_s, names, units, rows).map_err(turb_lti_sim::LtiError::from)?)
}

/// The channel names two series share, in the order of `a`.
pub fn shared_channels(a: &Signals, b: &Signals) -> Vec<String> {
    a.names().iter().filter(|x| b.names().contains(x)).cloned().collect()
}

/// A series as the table it is written as: `time` (s), then the channels.
pub fn table(s: &Signals) -> Table {
    Table::from_signals(s)
}

//! # turb-cli: the `turb` command line and the scenario runner behind `turb run`
//!
//! The binary `turb` is a thin layer over [`commands`]. The library also exposes what
//! `cargo xtask reproduce` needs: [`scenario`] (the TOML schema of a study, its validation and
//! its runner, which writes series, spectra, models, figures and a summary) and [`plot`]
//! (PNG and SVG figures through plotters with an embedded font, so no system font is needed).

#![warn(missing_docs)]

pub mod commands;
pub mod error;
pub mod limits;
pub mod model_io;
pub mod output;
pub mod plot;
pub mod scenario;
pub mod table;

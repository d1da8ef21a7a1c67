//! # turb-cli: the `turb` command line
//!
//! The binary `turb` is a thin layer over [`commands`]: clap parsing, reading and writing
//! files, printing. Studies (`turb run`) are [`turb::study`]'s; files, limits and tables are
//! [`turb::output`]'s.

#![warn(missing_docs)]

pub mod commands;
pub mod error;
pub mod interrupt;
pub mod model_io;

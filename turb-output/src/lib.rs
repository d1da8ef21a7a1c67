//! # turb-output: outputs written whole or not at all, never over what the tool did not write
//!
//! The files of every command and study of the toolkit:
//!
//! - **Files** ([`FileTarget`], [`Staged`]): an output path is checked before any work (its
//!   extension, a parent folder that exists and may be written, a target that is absent or a
//!   regular file by `lstat`: a symbolic link, a device, a FIFO or a folder is refused, never
//!   replaced by a rename). Bytes go to a temporary file beside the target, created
//!   exclusively under a random name (the `tempfile` crate), and are renamed into place; several
//!   files of one command are staged together and renamed only when all of them are written,
//!   so a command that fails writes nothing.
//! - **Folders** ([`OutputDir`]): a study writes into a new staging folder
//!   `<out>.partial-<pid>-<random>` (through a [`Destination`], which records every name in
//!   the staging marker before its file is made) while holding the lock `<out>.lock`; on
//!   success the folder gets the marker [`MARKER`] (written last: the tool's name, a format
//!   version, a label and the list of files) and is swapped with the old output in one atomic
//!   `renameat2(RENAME_EXCHANGE)`, after which the old one's listed files are deleted. At any
//!   moment — a `SIGKILL` included — `<out>` is the old output whole or the new one whole; a
//!   later run removes what a killed one left, file by listed file, skipping symbolic links.
//! - **Limits** ([`limits`]): sample counts in checked arithmetic, a memory cap checked
//!   against an estimate before a large allocation, text files read through a bound.
//! - **Tables** ([`Table`]): named f64 columns read from CSV and encoded as CSV, NPY or JSON
//!   in the shortest round-trip form of [`number`], never with a non-finite value.
//!
//! What is refused before any work, with a message that says how to proceed: `.`, `..`, the
//! current folder or any folder above it, a folder that holds one of the run's input files, an
//! existing path that is not a folder, a non-empty folder without the marker, and a marked
//! folder that holds a file the marker does not list (something the user put there). An
//! empty existing folder is used as it is: replacing it deletes nothing.
//!
//! Paths are normalized before anything is derived from them: `-o DIR/`, `-o DIR` and
//! `-o ./DIR` name the same folder, and the staging and lock paths are its siblings.

#![warn(missing_docs)]

mod error;
mod file;
mod folder;
pub mod grid;
pub mod limits;
mod lock;
pub mod number;
pub mod output;
mod path;
pub mod table;

pub use error::{OutputError, Result};
pub use file::{FileTarget, Staged, TempFile, free_space_bytes, write_atomic};
pub use folder::{Destination, MARKER, Marker, OutputDir, PARTIAL_MARKER};
pub use grid::RecordOptions;
pub use output::{
    Output, RecordWriter, STREAM_BUFFER_BYTES, TABLE_EXTENSIONS, check_streamed, extension,
    npy_header, stdout_bytes, stdout_error,
};
pub use path::normalize;
pub use table::{Format, Table, write_file};

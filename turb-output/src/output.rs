//! Where a command's result goes: standard output or an output file checked before any work
//! (extension, folder, file type: [`FileTarget`]), tables written whole to it, and records
//! streamed to it row by row ([`RecordWriter`]) so that a long record needs no memory of its
//! length.
//!
//! Standard output is written through [`stdout_bytes`]: a closed pipe (`turb gust | head`)
//! is [`OutputError::BrokenPipe`], which a command line ends on quietly, as Unix tools do;
//! any other write error (`> /dev/full`) is an error.

use crate::error::{OutputError, Result};
use crate::file::{FileTarget, Staged, TempFile};
use crate::limits::{Limits, TYPICAL_TEXT_BYTES_PER_VALUE, human};
use crate::number::push_number;
use crate::table::{Format, Table};
use std::io::Write;
use std::path::Path;

impl Table {
    /// Writes the table to the checked `output` in its format (CSV on standard output),
    /// whole or not at all; a non-finite value is an error and nothing is written.
    pub fn write(&self, output: &Output) -> Result<()> {
        let bytes = self.encode(output.format())?;
        match output {
            Output::Stdout => stdout_bytes(&bytes),
            Output::File(target) => crate::file::write_atomic(target, &bytes),
        }
    }
}

/// Lower-case extension of a path.
pub fn extension(path: &str) -> Option<String> {
    Path::new(path).extension().map(|e| e.to_string_lossy().to_ascii_lowercase())
}

/// The extensions of table outputs.
pub const TABLE_EXTENSIONS: [&str; 3] = ["csv", "npy", "json"];

/// A command's destination.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Output {
    /// Standard output (CSV, or JSON for models).
    Stdout,
    /// A checked file.
    File(FileTarget),
}

impl Output {
    /// Checks `path` (given with `option`, e.g. `-o`) as an output with one of the
    /// extensions `allowed`; `None` is standard output.
    pub fn check(path: Option<&str>, allowed: &[&str], option: &str) -> Result<Self> {
        match path {
            None => Ok(Output::Stdout),
            Some(p) => FileTarget::check(Path::new(p), allowed)
                .map(Output::File)
                .map_err(|e| OutputError::Invalid(format!("{option} {e}"))),
        }
    }

    /// The table format: by extension, CSV on standard output.
    pub fn format(&self) -> Format {
        match self {
            Output::Stdout => Format::Csv,
            Output::File(f) => match f.extension() {
                "npy" => Format::Npy,
                "json" => Format::Json,
                _ => Format::Csv,
            },
        }
    }

    /// Refuses a file of `rows x columns` values larger than the free space of its folder
    /// (8 bytes a value for NPY, [`TYPICAL_TEXT_BYTES_PER_VALUE`] as text); nothing to check
    /// for standard output.
    pub fn check_space(&self, rows: usize, columns: usize) -> Result<()> {
        let Some(free) = self.free_space() else { return Ok(()) };
        let per_value = match self.format() {
            Format::Npy => 8,
            _ => TYPICAL_TEXT_BYTES_PER_VALUE,
        };
        let bytes = rows as f64 * columns as f64 * per_value as f64;
        if bytes > free as f64 {
            return Err(OutputError::Limit(format!(
                "-o: the file would take about {} ({rows} rows x {columns} columns), more than the {} free in its folder",
                human(bytes),
                human(free as f64)
            )));
        }
        Ok(())
    }

    /// Free bytes where the file will go (`None` for standard output or where unknown).
    pub fn free_space(&self) -> Option<u64> {
        match self {
            Output::Stdout => None,
            Output::File(f) => {
                let folder = f.path().parent().filter(|p| !p.as_os_str().is_empty());
                crate::file::free_space_bytes(folder.unwrap_or(Path::new(".")))
            }
        }
    }
}

/// Writes `bytes` to standard output and flushes: a closed pipe is
/// [`OutputError::BrokenPipe`] (a command line ends quietly on it), other failures an I/O
/// error on `<stdout>`.
pub fn stdout_bytes(bytes: &[u8]) -> Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(bytes).and_then(|()| out.flush()).map_err(stdout_error)
}

/// The error of a failed write to standard output.
pub fn stdout_error(source: std::io::Error) -> OutputError {
    if source.kind() == std::io::ErrorKind::BrokenPipe {
        OutputError::BrokenPipe
    } else {
        OutputError::Io { path: "<stdout>".into(), source }
    }
}

/// The header of a version 1.0 `.npy` file holding a C-order `rows x columns` float64
/// array (format of numpy's `lib.format`: magic, version, little-endian header length, a
/// Python dict literal padded with spaces to a multiple of 64 bytes, ending in a newline).
pub fn npy_header(rows: usize, columns: usize) -> Vec<u8> {
    let dict =
        format!("{{'descr': '<f8', 'fortran_order': False, 'shape': ({rows}, {columns}), }}");
    let unpadded = 10 + dict.len() + 1;
    let total = unpadded.div_ceil(64) * 64;
    let mut h = b"\x93NUMPY\x01\x00".to_vec();
    h.extend_from_slice(&((total - 10) as u16).to_le_bytes());
    h.extend_from_slice(dict.as_bytes());
    h.resize(total - 1, b' ');
    h.push(b'\n');
    h
}

/// Bytes a streamed record holds besides its blocks: the writer's buffer and the
/// temporary file's (1 MiB each).
pub const STREAM_BUFFER_BYTES: f64 = 2.0 * (1 << 20) as f64;

/// Refuses a streamed record whose buffers (`block_bytes` of blocks and
/// [`STREAM_BUFFER_BYTES`]) are above the cap: a streamed command holds no memory per sample,
/// but its buffers count like any other allocation.
pub fn check_streamed(limits: &Limits, what: &str, block_bytes: f64) -> Result<()> {
    let bytes = block_bytes + STREAM_BUFFER_BYTES;
    let detail = format!("{} of blocks and 2 MiB of write buffers", human(block_bytes));
    limits.check(what, bytes, &detail)
}

/// Where streamed rows go.
#[derive(Debug)]
enum Sink {
    Stdout(std::io::BufWriter<std::io::StdoutLock<'static>>),
    File(TempFile),
}

/// A table written row by row to CSV or NPY (standard output or a temporary file renamed
/// into place by [`RecordWriter::finish`]); every value is checked finite.
#[derive(Debug)]
pub struct RecordWriter {
    sink: Sink,
    format: Format,
    names: Vec<String>,
    rows: usize,
    written: usize,
    line: String,
    bytes: Vec<u8>,
}

impl RecordWriter {
    /// Starts a table of `rows` rows with the columns `names`; JSON cannot be streamed.
    pub fn new(output: &Output, names: &[&str], rows: usize) -> Result<Self> {
        let format = output.format();
        let sink = match output {
            Output::Stdout => {
                Sink::Stdout(std::io::BufWriter::with_capacity(1 << 20, std::io::stdout().lock()))
            }
            Output::File(f) => Sink::File(TempFile::create(f)?),
        };
        let mut w = RecordWriter {
            sink,
            format,
            names: names.iter().map(|n| n.to_string()).collect(),
            rows,
            written: 0,
            line: String::with_capacity(256),
            bytes: Vec::with_capacity(64),
        };
        match format {
            Format::Csv => {
                let header = names.join(",") + "\n";
                w.write(header.as_bytes())?;
            }
            Format::Npy => w.write(&npy_header(rows, names.len()))?,
            Format::Json => {
                return Err(OutputError::Invalid(
                    "JSON tables are written whole, not streamed".into(),
                ));
            }
        }
        Ok(w)
    }

    fn write(&mut self, bytes: &[u8]) -> Result<()> {
        match &mut self.sink {
            Sink::Stdout(w) => w.write_all(bytes).map_err(stdout_error),
            Sink::File(f) => {
                let r = f.writer().write_all(bytes);
                r.map_err(|e| f.error(e))
            }
        }
    }

    /// Appends one row (as many values as columns; all finite, else an error naming the
    /// column and the row).
    pub fn row(&mut self, values: &[f64]) -> Result<()> {
        debug_assert_eq!(values.len(), self.names.len());
        if let Some(c) = values.iter().position(|v| !v.is_finite()) {
            return Err(OutputError::NonFinite(format!(
                "column '{}' row {} is {}",
                self.names[c], self.written, values[c]
            )));
        }
        self.written += 1;
        match self.format {
            Format::Npy => {
                let mut bytes = std::mem::take(&mut self.bytes);
                bytes.clear();
                for v in values {
                    bytes.extend_from_slice(&v.to_le_bytes());
                }
                let r = self.write(&bytes);
                self.bytes = bytes;
                r
            }
            _ => {
                let mut line = std::mem::take(&mut self.line);
                line.clear();
                for (i, v) in values.iter().enumerate() {
                    if i > 0 {
                        line.push(',');
                    }
                    push_number(&mut line, *v);
                }
                line.push('\n');
                let r = self.write(line.as_bytes());
                self.line = line;
                r
            }
        }
    }

    /// Ends the table into `staged`: standard output is flushed now, a file is synced and
    /// handed to `staged`, to land with the command's other files.
    pub fn finish_into(self, staged: &mut Staged) -> Result<()> {
        debug_assert_eq!(self.written, self.rows, "rows announced and written");
        match self.sink {
            Sink::Stdout(mut w) => w.flush().map_err(stdout_error),
            Sink::File(f) => Ok(staged.push(f)?),
        }
    }

    /// Ends the table: flushes standard output, or syncs and renames the file into place.
    pub fn finish(self) -> Result<()> {
        debug_assert_eq!(self.written, self.rows, "rows announced and written");
        match self.sink {
            Sink::Stdout(mut w) => w.flush().map_err(stdout_error),
            Sink::File(f) => Ok(f.persist()?),
        }
    }
}

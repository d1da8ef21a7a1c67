//! Tables of named f64 columns: read from CSV, encoded as CSV, NPY or JSON, written whole or
//! not at all (a temporary file in the target directory, renamed into place), never with a
//! non-finite value.

use crate::error::{OutputError, Result};
use crate::file::{FileTarget, write_atomic};
use crate::limits::{Limits, TEXT_BYTES_PER_VALUE, quoted, read_text};
use crate::number::push_number;
use std::path::Path;

/// Table formats by extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Header row, then one row per sample (shortest round-trip decimals).
    Csv,
    /// A C-order `rows x columns` float64 array (`numpy.load`), columns in header order.
    Npy,
    /// An object of named arrays.
    Json,
}

/// Named columns of equal length.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Column names, in order.
    pub names: Vec<String>,
    /// Columns, each `rows()` long.
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    /// A series as the table it is written as: `time` (s), then the channels.
    pub fn from_signals(s: &turb_signals::Signals) -> Self {
        let mut names = vec!["time".to_string()];
        names.extend(s.names().iter().cloned());
        let mut cols = vec![s.time_s()];
        cols.extend(s.iter().map(|(_, _, c)| c.to_vec()));
        Table::new(names, cols)
    }

    /// A table from (name, column) pairs; all columns must have the same length.
    pub fn new(names: Vec<String>, columns: Vec<Vec<f64>>) -> Self {
        debug_assert_eq!(names.len(), columns.len());
        debug_assert!(columns.windows(2).all(|w| w[0].len() == w[1].len()));
        Self { names, columns }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names.iter().position(|n| n == name).map(|i| self.columns[i].as_slice())
    }

    /// Reads a CSV file with a header row; every other cell must parse as a finite number
    /// and column names must be distinct. At most a fifth of the memory cap of `limits` is
    /// read (the text and its columns: at most 5 bytes held per byte of file, a number taking
    /// at least 2 bytes of text and 8 in memory).
    pub fn read_csv(path: &str, limits: &Limits) -> Result<Self> {
        // The text and its columns: at most 5 bytes held per byte read.
        let cap = limits.max_memory_bytes / 5;
        let text = read_text(path, cap, "a fifth of the memory cap: --max-memory to change it")?;
        let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text.as_bytes());
        let fmt = |message: String| OutputError::Format { path: path.into(), message };
        let names: Vec<String> =
            rdr.headers().map_err(|e| fmt(e.to_string()))?.iter().map(str::to_string).collect();
        if names.is_empty() || names.iter().all(String::is_empty) {
            return Err(fmt("no header row".into()));
        }
        for (i, n) in names.iter().enumerate() {
            if n.is_empty() {
                return Err(fmt(format!("header: column {} has no name", i + 1)));
            }
            if names[..i].contains(n) {
                return Err(fmt(format!("header: column name '{}' appears twice", quoted(n))));
            }
        }
        let mut columns = vec![Vec::new(); names.len()];
        for (r, rec) in rdr.records().enumerate() {
            let rec = rec.map_err(|e| fmt(e.to_string()))?;
            let line = r + 2;
            for (c, cell) in rec.iter().enumerate() {
                let v: f64 = cell.parse().map_err(|_| {
                    fmt(format!(
                        "line {line}, column '{}': '{}' is not a number",
                        quoted(&names[c]),
                        quoted(cell)
                    ))
                })?;
                if !v.is_finite() {
                    return Err(fmt(format!(
                        "line {line}, column '{}': {} is not finite",
                        quoted(&names[c]),
                        quoted(cell)
                    )));
                }
                columns[c].push(v);
            }
        }
        if columns[0].is_empty() {
            return Err(fmt("no data rows".into()));
        }
        Ok(Self { names, columns })
    }

    /// Refuses a table holding a non-finite value, naming the column and the row (and the
    /// first column's value there, a time or a frequency).
    pub fn check_finite(&self) -> Result<()> {
        for (c, col) in self.columns.iter().enumerate() {
            if let Some(r) = col.iter().position(|v| !v.is_finite()) {
                let at = match (c, self.columns.first()) {
                    (0, _) | (_, None) => format!("row {r}"),
                    (_, Some(first)) => format!("row {r} ({} = {})", self.names[0], first[r]),
                };
                return Err(OutputError::NonFinite(format!(
                    "column '{}' {at} is {}",
                    self.names[c], col[r]
                )));
            }
        }
        Ok(())
    }

    /// CSV text: the header, then one row per sample; numbers in the shortest round-trip
    /// form of [`push_number`], so writing and reading back is exact.
    pub fn to_csv(&self) -> String {
        let mut s = self.names.join(",");
        s.push('\n');
        for r in 0..self.rows() {
            for (c, col) in self.columns.iter().enumerate() {
                if c > 0 {
                    s.push(',');
                }
                push_number(&mut s, col[r]);
            }
            s.push('\n');
        }
        s
    }

    /// JSON text: an object of named arrays, columns in order.
    pub fn to_json(&self) -> String {
        let mut s = String::from("{");
        for (i, (n, col)) in self.names.iter().zip(&self.columns).enumerate() {
            if i > 0 {
                s.push_str(", ");
            }
            s.push_str(&serde_json::to_string(n).expect("a string serializes"));
            s.push_str(": ");
            s.push_str(&serde_json::to_string(col).expect("finite numbers serialize"));
        }
        s.push_str("}\n");
        s
    }

    /// NPY bytes: a C-order `rows x columns` float64 array, columns in header order (the
    /// `.npy` format stores no column names).
    pub fn to_npy(&self) -> Vec<u8> {
        use npyz::WriterBuilder;
        let mut buf = Vec::new();
        {
            let mut w = npyz::WriteOptions::new()
                .default_dtype()
                .shape(&[self.rows() as u64, self.names.len() as u64])
                .writer(&mut buf)
                .begin_nd()
                .expect("writing to memory");
            for r in 0..self.rows() {
                for col in &self.columns {
                    w.push(&col[r]).expect("writing to memory");
                }
            }
            w.finish().expect("writing to memory");
        }
        buf
    }

    /// Writes the table as CSV to `path` (a file of a study's folder), whole or not at
    /// all; a non-finite value is an error naming the file.
    pub fn write_csv_file(&self, path: &Path) -> Result<()> {
        let name = path.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let bytes = self.encode(Format::Csv).map_err(|e| match e {
            OutputError::NonFinite(m) => OutputError::NonFinite(format!("{name}: {m}")),
            other => other,
        })?;
        write_file(path, &bytes)
    }

    /// The bytes of the table in `format`; a non-finite value is an error.
    pub fn encode(&self, format: Format) -> Result<Vec<u8>> {
        self.check_finite()?;
        Ok(match format {
            Format::Csv => self.to_csv().into_bytes(),
            Format::Npy => self.to_npy(),
            Format::Json => self.to_json().into_bytes(),
        })
    }

    /// Bytes held to write a table of `rows x columns` values as text: the values and their
    /// text (for [`Limits::check`]).
    pub fn text_bytes(rows: usize, columns: usize) -> f64 {
        rows as f64 * columns as f64 * (8 + TEXT_BYTES_PER_VALUE) as f64
    }
}

/// Lower-case extension of a path.
pub fn extension(path: &str) -> Option<String> {
    Path::new(path).extension().map(|e| e.to_string_lossy().to_ascii_lowercase())
}

/// Writes `bytes` to `path` whole or not at all (a file of a study's staging folder),
/// after checking the target as [`FileTarget::check`] does.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    let target = FileTarget::check(path, &[])?;
    write_atomic(&target, bytes)
}

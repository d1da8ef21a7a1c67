//! A named multichannel time series on a uniform grid: what every source and simulation of a
//! study produces, and what its spectra, comparisons and figures read.

use turb_output::Table;

/// Channel names of gust series: the three linear gust velocities and the three rotary gusts.
pub const GUST_CHANNELS: [&str; 6] = ["u", "v", "w", "p", "q", "r"];
/// Units of [`GUST_CHANNELS`] (feet, as the thesis and MIL-HDBK-1797).
pub const GUST_UNITS: [&str; 6] = ["ft/s", "ft/s", "ft/s", "rad/s", "rad/s", "rad/s"];

/// A named multichannel time series on a uniform grid, stored by channel.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Sample times, s.
    pub time: Vec<f64>,
    /// Channel names.
    pub names: Vec<String>,
    /// Channel units.
    pub units: Vec<String>,
    /// Channels, each `time.len()` long.
    pub columns: Vec<Vec<f64>>,
}

impl Series {
    /// The channel called `name`.
    pub fn channel(&self, name: &str) -> Option<&[f64]> {
        self.names.iter().position(|n| n == name).map(|i| self.columns[i].as_slice())
    }

    /// The unit of channel `name` (empty if there is no such channel).
    pub fn unit(&self, name: &str) -> &str {
        self.names.iter().position(|n| n == name).map_or("", |i| self.units[i].as_str())
    }

    /// Gust series (channels [`GUST_CHANNELS`] in [`GUST_UNITS`]) from one row per sample.
    pub fn gusts(time: Vec<f64>, rows: &[[f64; 6]]) -> Self {
        Series {
            time,
            names: GUST_CHANNELS.map(String::from).to_vec(),
            units: GUST_UNITS.map(String::from).to_vec(),
            columns: (0..6).map(|j| rows.iter().map(|r| r[j]).collect()).collect(),
        }
    }

    /// The names two series share, in the order of `self`.
    pub fn shared_channels(&self, other: &Series) -> Vec<String> {
        self.names.iter().filter(|x| other.names.contains(x)).cloned().collect()
    }

    /// The series as a table: `time`, then the channels.
    pub fn table(&self) -> Table {
        let mut names = vec!["time".to_string()];
        names.extend(self.names.iter().cloned());
        let mut cols = vec![self.time.clone()];
        cols.extend(self.columns.iter().cloned());
        Table::new(names, cols)
    }
}

//! `summary.json`: the numbers of a run, typed. Serialized through `serde_json::Value`, so
//! every object's keys are sorted and the file is a function of the scenario alone.

use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;

/// The content of `summary.json`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Summary {
    /// Scenario name.
    pub name: String,
    /// Scenario title.
    pub title: String,
    /// Time step of the records, s.
    pub dt_s: f64,
    /// Record length, s.
    pub duration_s: f64,
    /// Samples per record.
    pub samples: usize,
    /// Base seed.
    pub seed: u64,
    /// Each vehicle's states, inputs and modes, open and closed loop.
    pub vehicles: BTreeMap<String, VehicleSummary>,
    /// Each source's parameters and closed forms (one record per kind: see `sources`).
    pub sources: BTreeMap<String, Value>,
    /// RMS of each channel of each series (its unit).
    pub rms: BTreeMap<String, BTreeMap<String, f64>>,
    /// `<test>_vs_<reference>`: the RMS of each shared channel of a compared pair.
    pub compare: BTreeMap<String, BTreeMap<String, RmsComparison>>,
    /// `<test>_vs_<reference>`: the mean coherence of each shared channel over 0.1-10 rad/s.
    pub coherence: BTreeMap<String, BTreeMap<String, BandCoherence>>,
    /// Each study's numbers.
    pub studies: BTreeMap<String, Value>,
    /// Each figure's title and files.
    pub figures: BTreeMap<String, FigureFiles>,
}

impl Summary {
    /// `summary.json` as written: pretty JSON with sorted keys and a final newline.
    pub fn to_json(&self) -> String {
        let value = serde_json::to_value(self).expect("a summary serializes");
        serde_json::to_string_pretty(&value).expect("a value serializes") + "\n"
    }
}

/// A vehicle of the study.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct VehicleSummary {
    /// Model name.
    pub name: String,
    /// State names.
    pub states: Vec<String>,
    /// Control-input names.
    pub inputs: Vec<String>,
    /// Open-loop eigenvalues with their mode names.
    pub open_loop: Vec<Eigenvalue>,
    /// Closed-loop eigenvalues (the open loop's when not stabilized).
    pub closed_loop: Vec<Eigenvalue>,
    /// State-feedback gain `K` of the mirror stabilization (`u = -K x`), rows by input.
    pub feedback_gain: Option<Vec<Vec<f64>>>,
}

/// One eigenvalue, rad/s, and the mode it belongs to.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Eigenvalue {
    /// Real part, 1/s.
    pub re: f64,
    /// Imaginary part, rad/s.
    pub im: f64,
    /// Mode name (`heave subsidence`, `regressing flap`, ...).
    pub mode: String,
}

/// RMS of one channel of a compared pair.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct RmsComparison {
    /// RMS of the reference series.
    pub reference_rms: f64,
    /// RMS of the test series.
    pub test_rms: f64,
    /// `|test - reference|`.
    pub abs_diff: f64,
    /// `(test - reference) / reference`.
    pub rel_diff: f64,
}

/// Mean magnitude-squared coherence of one channel pair over the thesis's band of interest.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct BandCoherence {
    /// Mean over the Welch bins in 0.1-10 rad/s.
    pub mean_0p1_10_rad_s: f64,
}

/// A figure's title and files.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FigureFiles {
    /// Title.
    pub title: String,
    /// Raster file name.
    pub png: String,
    /// Vector file name.
    pub svg: String,
}

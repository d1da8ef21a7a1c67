//! The correlated field through the ABI: the wind at n body-axis points
//! ([`turb_field`], `docs/spatial-turbulence.md`), streamed frame by frame (the overlap-add
//! stream: memory of two blocks, and the per-frequency factors when they fit 256 MiB).
//!
//! Configuration: a JSON object with the keys of a scenario's `theoretical` source in ft
//! (`model`, `spec`, `altitude_ft` with `w20_ft_s` or `severity`, `exceedance`, or
//! `sigma_ft_s` with `length_ft`; `airspeed_ft_s`, `span_ft`), the field's `coherence`,
//! `decay`, `block_s`, and `seed`, `dt_s`. The noise is the `field` stream of the seed.

use crate::config::{named, named_opt};
use serde::Deserialize;
use turb_field::{
    CoherenceModel, FIELD_STREAM, FieldSettings, FieldStream, Point, Points, ValidField,
};
use turb_lti_sim::NoiseSource;
use turb_names::Params;
use turb_spectra::{
    Exceedance, IntensityOptions, LengthUnit, Model, Severity, Specification, TurbulenceOptions,
};

/// The JSON configuration of a field.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct FieldKeys {
    #[serde(deserialize_with = "named")]
    model: Model,
    #[serde(default, deserialize_with = "named_opt")]
    spec: Option<Specification>,
    altitude_ft: Option<f64>,
    w20_ft_s: Option<f64>,
    #[serde(default, deserialize_with = "named_opt")]
    severity: Option<Severity>,
    #[serde(default, deserialize_with = "named_opt")]
    exceedance: Option<Exceedance>,
    sigma_ft_s: Option<f64>,
    length_ft: Option<f64>,
    airspeed_ft_s: f64,
    span_ft: f64,
    #[serde(default, deserialize_with = "named_opt")]
    coherence: Option<CoherenceModel>,
    decay: Option<f64>,
    block_s: Option<f64>,
    #[serde(default)]
    seed: u64,
    dt_s: f64,
}

/// A stream longer than any simulation: the field is the overlap-add stream, never a record
/// made whole.
const OPEN_ENDED_SAMPLES: usize = u32::MAX as usize;

/// The checked field of a JSON configuration at `points` (ft, body axes), `seed` replacing
/// the configuration's when given.
pub(crate) fn field(
    text: &str,
    points: &[[f64; 3]],
    seed: Option<u64>,
) -> Result<ValidField, String> {
    let de = &mut serde_json::Deserializer::from_str(text);
    let k: FieldKeys =
        serde_path_to_error::deserialize(de).map_err(|e| crate::config::key_error(&e))?;
    let turbulence = TurbulenceOptions {
        model: k.model,
        intensity: IntensityOptions {
            spec: k.spec.unwrap_or(Specification::MilF8785C),
            w20: k.w20_ft_s,
            severity: k.severity,
            exceedance: k.exceedance,
            span: k.span_ft,
            units: LengthUnit::Feet,
        },
        altitude: k.altitude_ft,
        sigma: k.sigma_ft_s,
        length: k.length_ft,
        airspeed: k.airspeed_ft_s,
    };
    let settings = FieldSettings {
        coherence: k.coherence.unwrap_or_default(),
        decay: k.decay.unwrap_or(FieldSettings::default().decay),
        block: k.block_s,
    };
    let named: Vec<Point> =
        points.iter().enumerate().map(|(i, p)| Point::new(format!("p{i}"), *p)).collect();
    let noise = NoiseSource::new(seed.unwrap_or(k.seed), FIELD_STREAM);
    let valid = turbulence.check().map_err(|e| e.to_string())?;
    let points = Points::new(named).map_err(|e| e.to_string())?;
    ValidField::new(valid, points, (k.dt_s, OPEN_ENDED_SAMPLES), noise, &settings)
        .map_err(|e| e.to_string())
}

/// A field and its stream (the stream borrows the field, which the handle owns and frees
/// after it).
pub struct FieldHandle {
    field: *mut ValidField,
    stream: Option<FieldStream<'static>>,
    config: String,
    points: Vec<[f64; 3]>,
}

impl FieldHandle {
    /// The stream of realization 0 of `field`.
    pub(crate) fn new(
        field: ValidField,
        config: String,
        points: Vec<[f64; 3]>,
    ) -> Result<Self, String> {
        let field = Box::into_raw(Box::new(field));
        // SAFETY: the field lives until `drop`, which drops the stream first.
        let stream = unsafe { &*field }.stream(0).map_err(|e| e.to_string());
        match stream {
            Ok(s) => Ok(Self { field, stream: Some(s), config, points }),
            Err(e) => {
                // SAFETY: from Box::into_raw above, not shared.
                drop(unsafe { Box::from_raw(field) });
                Err(e)
            }
        }
    }

    /// Values per frame: `3 n`.
    pub fn channels(&self) -> usize {
        // SAFETY: the field lives as long as the handle.
        unsafe { &*self.field }.channels()
    }

    /// The next frames into `out` (a whole number of frames).
    pub(crate) fn fill(&mut self, out: &mut [f64]) -> Result<(), String> {
        let stream = self.stream.as_mut().ok_or("no stream")?;
        stream.fill(out).map_err(|e| e.to_string())
    }

    /// The same field with `seed`, from its start.
    pub(crate) fn reseeded(&self, seed: u64) -> Result<Self, String> {
        let f = field(&self.config, &self.points, Some(seed))?;
        Self::new(f, self.config.clone(), self.points.clone())
    }
}

impl Drop for FieldHandle {
    fn drop(&mut self) {
        self.stream = None;
        // SAFETY: from Box::into_raw in `new`; the stream borrowing it is gone.
        drop(unsafe { Box::from_raw(self.field) });
    }
}

//! The options of the ADE commands and functions, checked once: `turb ade` (the ADE of a
//! CETI history through a vehicle's gust matrix, or the Iris ADE) flattens [`AdeOptions`],
//! `turb hybrid` [`HybridOptions`]; Python and the scenario sources call the same checks.

use crate::hybrid::{HYBRID_STREAM, HybridModel, IrisAde};
use crate::records::{AdeRecord, FirstOrderRecord, IrisAdeDiagnostics, IrisAdeRecord};
use crate::{AdeError, AdeMapping, BtVariant, Result, Weighting, vehicle_mapping_weighted};
use turb_ceti::{
    CETI_STREAM, CetiKind, CetiOptions, FirstOrderCeti, UH60_CHANNELS, Uh60Coefficients,
    Uh60Condition, ValidCeti,
};
use turb_lti_sim::{NoiseOptions, NoiseSource};
use turb_output::RecordOptions;
use turb_vehicles::{LinearVehicle, Preset, VehicleChoice};

/// The options of an ADE record: which CETI history, mapped how, through which vehicle.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct AdeOptions {
    /// CETI model whose history is mapped: uh60 (through --vehicle's gust matrix) or
    /// iris-plus (the Iris ADE, thesis eq. 22-25: u_t of the lagged input, M_q = 0)
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "uh60"))]
    pub ceti: CetiKind,
    /// Gust matrix: the u..r columns of A with the kinematic rows (thesis variant a), without
    /// the three kinematic rows, without phi' and theta' only (the thesis's variant b), or the
    /// vehicle's physics-derived Bt
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "columns"))]
    pub bt: BtVariant,
    /// Row weighting of the least-squares fit: none (the thesis's pseudo-inverse, in the
    /// model's units) or row-norm (unit-invariant: rows divided by the controls' authority)
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "none"))]
    pub weighting: Weighting,
    /// Vehicle whose B is B_CETI and whose A / Bt give the gust matrix (preset or file) of
    /// the uh60 CETI [default: uh60]; iris-plus maps through the Iris+ longitudinal model and
    /// refuses it
    #[cfg_attr(feature = "clap", arg(long))]
    pub vehicle: Option<String>,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub history: CetiOptions,
}

/// Checked ADE options: the CETI history's model and the mapping of it.
#[derive(Debug, Clone)]
pub struct ValidAde {
    /// The CETI history mapped (its noise: the stream [`CETI_STREAM`] unless told, so the
    /// ADE maps the very history `turb ceti` writes for the same options).
    pub ceti: ValidCeti,
    /// The mapping.
    pub mapping: AdeMapped,
}

/// How the CETI history becomes gusts.
#[derive(Debug, Clone)]
pub enum AdeMapped {
    /// Through a vehicle's gust matrix: `x_t = (W Bt)^+ W B delta`.
    Vehicle {
        /// The mapping and its diagnostics.
        map: AdeMapping,
        /// The vehicle (its B is B_CETI).
        vehicle: LinearVehicle,
        /// The gust-matrix variant.
        bt: BtVariant,
    },
    /// The Iris ADE of the Iris+ longitudinal model.
    Iris {
        /// The ADE.
        ade: IrisAde,
        /// The Iris+ longitudinal model.
        vehicle: LinearVehicle,
        /// The Iris CETI its history is of.
        ceti: FirstOrderCeti,
    },
}

impl AdeOptions {
    /// The vehicle of a uh60 ADE ([`AdeOptions::vehicle`], default the preset `uh60`), its
    /// inputs checked to be the CETI channels.
    fn vehicle(&self) -> Result<LinearVehicle> {
        let spec = self.vehicle.as_deref().unwrap_or(Preset::Uh60.name());
        let vehicle = VehicleChoice::parse(spec, None)?.load()?;
        if vehicle.input_names() != UH60_CHANNELS {
            return Err(AdeError::Mismatch(format!(
                "{spec}: the vehicle's inputs ({}) are not the CETI channels lat, lon, ped, col",
                vehicle.input_names().join(", ")
            )));
        }
        Ok(vehicle)
    }
}

impl turb_names::Params for AdeOptions {
    type Valid = ValidAde;
    type Error = AdeError;

    /// The mapping (the vehicle's, or the Iris ADE, which refuses a vehicle), then the CETI
    /// history's model, grid and noise.
    fn check(&self) -> Result<ValidAde> {
        let mapping = match self.ceti {
            CetiKind::IrisPlus => {
                if let Some(v) = &self.vehicle {
                    return Err(turb_names::InvalidParameter::new(
                        "vehicle",
                        "absent with the iris-plus CETI (its ADE maps through the Iris+ longitudinal model; a vehicle applies to the uh60 CETI)",
                        turb_output::limits::quoted(v),
                    )
                    .into());
                }
                let vehicle = Preset::IrisPlusLongitudinal.build()?;
                let ade = IrisAde::new(&vehicle)?;
                AdeMapped::Iris { ade, vehicle, ceti: FirstOrderCeti::iris_plus_derived() }
            }
            CetiKind::Uh60 => {
                let vehicle = self.vehicle()?;
                let map = vehicle_mapping_weighted(&vehicle, self.bt, self.weighting, None)?;
                AdeMapped::Vehicle { map, vehicle, bt: self.bt }
            }
        };
        let ceti = self.history.check(self.ceti, CETI_STREAM)?;
        Ok(ValidAde { ceti, mapping })
    }
}

/// What `turb ade --diagnostics` writes.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(untagged))]
pub enum AdeDiagnostics {
    /// A vehicle's mapping.
    Vehicle(AdeRecord),
    /// The Iris ADE.
    Iris(IrisAdeDiagnostics),
}

impl AdeMapped {
    /// The diagnostics of the mapping.
    pub fn diagnostics(&self) -> AdeDiagnostics {
        match self {
            AdeMapped::Vehicle { map, vehicle, bt } => {
                AdeDiagnostics::Vehicle(AdeRecord::new(map, vehicle, *bt))
            }
            AdeMapped::Iris { ade, vehicle, ceti } => AdeDiagnostics::Iris(IrisAdeDiagnostics {
                record: IrisAdeRecord::new(ade),
                vehicle: vehicle.name().to_string(),
                iris_ceti: FirstOrderRecord::from(ceti),
            }),
        }
    }
}

/// The options of the thesis's Hybrid model (`turb hybrid`).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct HybridOptions {
    #[allow(missing_docs)] // flattened: documented on its own type (of the collective CETI)
    #[cfg_attr(feature = "clap", command(flatten))]
    pub condition: Uh60Condition,
    /// Scale of u_t and v_t from the Iris ADE [default: the thesis's 0.2]
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub lateral_scale: Option<f64>,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub record: RecordOptions,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub noise: NoiseOptions,
}

/// Checked Hybrid options: the model, the sample count and the noise.
#[derive(Debug, Clone)]
pub struct ValidHybrid {
    /// The model at its lateral scale.
    pub model: HybridModel,
    /// Time step, s.
    pub dt_s: f64,
    /// Samples of the record.
    pub samples: usize,
    /// The noise drawn (the stream [`HYBRID_STREAM`] unless told).
    pub noise: NoiseSource,
}

impl turb_names::Params for HybridOptions {
    type Valid = ValidHybrid;
    type Error = AdeError;

    /// The model ([`HybridModel::thesis`] at the UH-60 condition, with the lateral scale
    /// given), then the grid.
    fn check(&self) -> Result<ValidHybrid> {
        let uh60 = self.condition.model(Uh60Coefficients::default())?;
        let mut model = HybridModel::thesis(uh60)?;
        if let Some(scale) = self.lateral_scale {
            model = model.with_lateral_scale(scale)?;
        }
        let samples = self.record.samples()?;
        Ok(ValidHybrid {
            model,
            dt_s: self.record.dt,
            samples,
            noise: self.noise.source(HYBRID_STREAM),
        })
    }
}

impl ValidHybrid {
    /// Realization `realization` of the gusts `u v w p q r` ([`HybridModel::generate`]).
    pub fn generate(&self, realization: u64) -> Result<turb_lti_sim::Signals> {
        self.model.generate(self.dt_s, self.samples, (self.noise, realization))
    }
}

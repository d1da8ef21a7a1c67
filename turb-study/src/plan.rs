//! A scenario resolved into a plan (every check that needs no run), and its execution in
//! memory: vehicles, sources in dependency order, simulations, spectra and comparisons,
//! studies, figures.

use crate::checks::input_files;
use crate::convert::welch_params;
use crate::error::{Context, Result, Stop, StudyError};
use crate::figures::{self, FigureData};
use crate::memory::memory_estimate;
use crate::results::Results;
use crate::schema::{Scenario, Source};
use crate::series::Signals;
use crate::spectra::{self, PairCoherence};
use crate::summary::{AdeRecord, SourceRecord};
use crate::summary::{FigureFiles, Summary};
use crate::validate::Resolved;
use crate::vehicles::StudyVehicle;
use crate::{simulate, sources, studies, vehicles};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;
use turb_analysis::{WelchParams, WelchSizes};
use turb_output::limits::Limits;
use turb_vehicles::LinearVehicle;

/// A checked scenario, ready to run: its record length, Welch options and input files, the
/// checked configurations of its sources and its vehicles as loaded. A run converts and
/// checks nothing again, and builds each vehicle once.
#[derive(Debug, Clone)]
pub struct Plan {
    scenario: Scenario,
    base: PathBuf,
    samples: usize,
    welch: WelchParams,
    welch_sizes: WelchSizes,
    inputs: Vec<PathBuf>,
    resolved: Resolved,
    open_loop: BTreeMap<String, LinearVehicle>,
}

/// Stage timings of a run.
struct Stages {
    timings: Vec<(String, f64)>,
}

impl Stages {
    fn time<T>(&mut self, name: &str, f: impl FnOnce() -> Result<T>) -> Result<T> {
        let t0 = Instant::now();
        let out = f()?;
        self.timings.push((name.to_string(), t0.elapsed().as_secs_f64()));
        Ok(out)
    }
}

impl Plan {
    /// Checks `scenario` as [`crate::parse`] does (a scenario built in code has not been
    /// through it) and the files it names, relative to `base` (the scenario file's folder),
    /// keeping the checked configurations of its sources; loads its vehicles (presets at
    /// their levels, model files read through their bound), open loop.
    pub fn resolve(scenario: Scenario, base: &Path) -> Result<Self> {
        let name = scenario.scenario.name.clone();
        Self::resolve_with(scenario, base, &|m| {
            StudyError::Invalid(format!("scenario '{name}': {m}"))
        })
    }

    /// [`Plan::resolve`] with the scenario's check failures made errors by `invalid` (a
    /// scenario file's own form, naming the file).
    pub(crate) fn resolve_with(
        scenario: Scenario,
        base: &Path,
        invalid: &dyn Fn(String) -> StudyError,
    ) -> Result<Self> {
        let resolved = crate::validate::resolve(&scenario).map_err(invalid)?;
        let inputs = input_files(&scenario, base).map_err(invalid)?;
        let samples = crate::checks::samples(&scenario).map_err(invalid)?;
        let welch = welch_params(&scenario.analysis.welch, 1.0 / scenario.scenario.dt_s);
        let welch_sizes = welch.sizes(samples)?;
        let mut open_loop = BTreeMap::new();
        for (k, spec) in &scenario.vehicles {
            let v = vehicles::load_spec(spec, base).context(|| format!("key 'vehicles.{k}'"))?;
            open_loop.insert(k.clone(), v);
        }
        let base = base.to_path_buf();
        Ok(Plan { scenario, base, samples, welch, welch_sizes, inputs, resolved, open_loop })
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The files a run reads besides the scenario file (vehicle model files).
    pub fn inputs(&self) -> &[PathBuf] {
        &self.inputs
    }

    /// Refuses a run whose memory estimate (see [`memory_estimate`]) is above the cap.
    pub fn check_memory(&self, limits: &Limits) -> Result<()> {
        // Each vehicle as it will run: a preset at its fidelity level (a `full` UH-60 has 33
        // states, not the quasi-static 9), a file as it is.
        let states = |name: &str| self.open_loop.get(name).map_or(0, |v| v.n_states());
        let (bytes, detail) = memory_estimate(&self.scenario, &states);
        let threads = std::thread::available_parallelism().map_or(1, |t| t.get());
        let bytes = bytes + self.welch_sizes.memory_bytes(threads);
        let what = format!("scenario '{}'", self.scenario.scenario.name);
        limits.check(&what, bytes, &detail).map_err(|e| match e {
            turb_output::OutputError::Limit(m) => {
                StudyError::Limit(format!("{m}; lower scenario.duration_s or use --quick"))
            }
            other => other.into(),
        })
    }

    /// Runs the plan in memory; `progress` is told each stage as it starts.
    pub fn execute(&self, progress: &mut dyn FnMut(&str)) -> Result<Results> {
        self.execute_until(progress, Stop::NEVER)
    }

    /// [`Plan::execute`], asking `stop` between stages, items and realizations: a run asked
    /// to stop ends with [`crate::StudyError::Interrupted`], in under a second.
    pub fn execute_until(&self, progress: &mut dyn FnMut(&str), stop: Stop) -> Result<Results> {
        let s = &self.scenario;
        let mut stages = Stages { timings: Vec::new() };
        progress("vehicles");
        let vehicles = stages.time("vehicles", || self.vehicles(stop))?;
        progress("sources");
        let SourceOutputs { mut series, conditions, info: source_info, ade } =
            stages.time("sources", || self.sources(&vehicles, stop))?;
        progress("simulations");
        stages.time("simulations", || self.simulations(&vehicles, &mut series, stop))?;
        progress("spectra");
        let spectra = stages.time("spectra", || self.spectra(&series, stop))?;
        progress("studies");
        let studies = stages.time("studies", || self.studies(&vehicles, stop))?;
        progress("figures");
        let data = FigureData {
            scenario: s,
            series: &series,
            conditions: &conditions,
            psds: &spectra.psds,
            rms: &spectra.rms,
            coherences: &spectra.coherences,
            singular_values: &ade.singular_values,
        };
        let figures = stages.time("figures", || self.figures(&data))?;
        let summary = self.summary(&vehicles, source_info, &spectra, &studies);
        Ok(Results {
            summary,
            timings: stages.timings,
            series,
            conditions,
            psds: spectra.psds,
            psd_records: spectra.records,
            vehicles,
            ade_diagnostics: ade.diagnostics,
            coherences: spectra.coherences,
            studies,
            figures,
        })
    }

    /// Every study, on the vehicles' open loops.
    fn studies(
        &self,
        vehicles: &BTreeMap<String, StudyVehicle>,
        stop: Stop,
    ) -> Result<BTreeMap<String, crate::results::StudyResult>> {
        let s = &self.scenario;
        let open: BTreeMap<String, LinearVehicle> =
            vehicles.iter().map(|(k, v)| (k.clone(), v.open.clone())).collect();
        let mut out = BTreeMap::new();
        for (k, study) in &s.studies {
            stop.check()?;
            let r = studies::run_study(k, study, (s, &self.resolved), &open, stop)
                .context(|| format!("key 'studies.{k}'"))?;
            out.insert(k.clone(), r);
        }
        Ok(out)
    }

    /// Every figure, from the run's typed results.
    fn figures(&self, data: &FigureData) -> Result<BTreeMap<String, turb_plot::Figure>> {
        let mut out = BTreeMap::new();
        for (k, f) in &self.scenario.figures {
            let fig = figures::build(k, f, data).context(|| format!("key 'figures.{k}'"))?;
            out.insert(k.clone(), fig);
        }
        Ok(out)
    }

    /// `summary.json` of a run: the scenario's header, the vehicles, the sources' records,
    /// the spectra's RMS, means, errors, comparisons and coherences, the studies' records and
    /// the figures' files.
    fn summary(
        &self,
        vehicles: &BTreeMap<String, StudyVehicle>,
        source_info: BTreeMap<String, SourceRecord>,
        spectra: &SpectraOutputs,
        studies: &BTreeMap<String, crate::results::StudyResult>,
    ) -> Summary {
        let s = &self.scenario;
        Summary {
            name: s.scenario.name.clone(),
            title: s.scenario.title.clone(),
            dt_s: s.scenario.dt_s,
            duration_s: s.scenario.duration_s,
            samples: self.samples,
            seed: s.scenario.seed,
            vehicles: vehicles.iter().map(|(k, v)| (k.clone(), v.summary.clone())).collect(),
            sources: source_info,
            rms: spectra.rms.clone(),
            mean: spectra.mean.clone(),
            rms_standard_error: spectra.rms_standard_error.clone(),
            compare: spectra.compare.clone(),
            coherence: spectra.coherences.iter().map(|p| (p.key(), p.band.clone())).collect(),
            studies: studies.iter().map(|(k, r)| (k.clone(), r.summary.clone())).collect(),
            figures: s
                .figures
                .iter()
                .map(|(k, f)| {
                    let files = FigureFiles {
                        title: f.title.clone(),
                        png: format!("{k}.png"),
                        svg: format!("{k}.svg"),
                    };
                    (k.clone(), files)
                })
                .collect(),
        }
    }

    fn vehicles(&self, stop: Stop) -> Result<BTreeMap<String, StudyVehicle>> {
        let mut out = BTreeMap::new();
        for (k, spec) in &self.scenario.vehicles {
            stop.check()?;
            let open = self.open_loop[k].clone();
            let v = vehicles::prepare(spec, open).context(|| format!("key 'vehicles.{k}'"))?;
            out.insert(k.clone(), v);
        }
        Ok(out)
    }

    /// Independent sources first, then the mappings of CETI sources.
    fn sources(
        &self,
        vehicles: &BTreeMap<String, StudyVehicle>,
        stop: Stop,
    ) -> Result<SourceOutputs> {
        let s = &self.scenario;
        let (dt, n) = (s.scenario.dt_s, self.samples);
        let mut series = BTreeMap::new();
        let mut conditions = BTreeMap::new();
        let mut info = BTreeMap::new();
        for (k, src) in &s.sources {
            stop.check()?;
            let noise = s.noise_of(k);
            let resolved = &self.resolved;
            let made = match src {
                Source::Theoretical(t) => sources::theoretical(t, &resolved.gusts[k], n, stop),
                Source::Wind(w) => {
                    let cfg = &resolved.winds[k];
                    sources::wind(w, cfg, &self.base, n, stop).map(|(ser, record)| {
                        conditions.insert(format!("{k}_conditions"), ser.conditions);
                        (ser.wind, record)
                    })
                }
                Source::Ceti(c) => sources::ceti(c, &resolved.cetis[k], 0),
                Source::Hybrid(h) => {
                    let target = h.calibrate_to.as_deref().map(|t| match &s.sources[t] {
                        Source::Theoretical(th) => (t, th),
                        _ => unreachable!("validated"),
                    });
                    sources::hybrid(k, h, target, (dt, n, noise))
                }
                Source::Field(f) => {
                    let Source::Theoretical(t) = &s.sources[&f.turbulence] else {
                        unreachable!("validated")
                    };
                    sources::field(f, &resolved.fields[k], t)
                }
                Source::Ade(_) | Source::IrisAde(_) => continue,
            };
            let (ser, i) = made.context(|| format!("key 'sources.{k}'"))?;
            series.insert(k.clone(), ser);
            info.insert(k.clone(), i);
        }
        let mut ade = AdeOutputs::default();
        for (k, src) in &s.sources {
            stop.check()?;
            let (ser, i) = match src {
                Source::Ade(a) => {
                    let v = &vehicles[&a.vehicle].open;
                    let (ser, i, sv) = sources::ade(k, a, &series[&a.ceti], v)
                        .context(|| format!("key 'sources.{k}'"))?;
                    ade.diagnostics.insert(k.clone(), i.clone());
                    ade.singular_values.insert(k.clone(), sv);
                    (ser, SourceRecord::Ade(i))
                }
                Source::IrisAde(a) => {
                    let v = &vehicles[&a.vehicle].open;
                    sources::iris_ade(k, &a.ceti, &series[&a.ceti], v)
                        .context(|| format!("key 'sources.{k}'"))?
                }
                _ => continue,
            };
            series.insert(k.clone(), ser);
            info.insert(k.clone(), i);
        }
        Ok(SourceOutputs { series, conditions, info, ade })
    }

    fn simulations(
        &self,
        vehicles: &BTreeMap<String, StudyVehicle>,
        series: &mut BTreeMap<String, Signals>,
        stop: Stop,
    ) -> Result<()> {
        let s = &self.scenario;
        for (k, sim) in &s.simulations {
            stop.check()?;
            let veh = &vehicles[&sim.vehicle];
            let input = &series[&sim.source];
            let out = match &s.sources[&sim.source] {
                Source::Field(f) => simulate::per_rotor(
                    k,
                    input,
                    (&s.vehicles[&sim.vehicle], veh),
                    f.stations.is_some(),
                ),
                src => simulate::simulate(k, sim, input, matches!(src, Source::Ceti(_)), veh),
            }
            .context(|| format!("key 'simulations.{k}'"))?;
            series.insert(k.clone(), out);
        }
        Ok(())
    }

    fn spectra(&self, series: &BTreeMap<String, Signals>, stop: Stop) -> Result<SpectraOutputs> {
        let s = &self.scenario;
        let fs = 1.0 / s.scenario.dt_s;
        let welch = self.welch.check(self.samples)?;
        let mut out = SpectraOutputs::default();
        for (k, ser) in series {
            stop.check()?;
            let table = if s.sources.contains_key(k) { "sources" } else { "simulations" };
            let psds = spectra::psds(ser, &welch).context(|| format!("key '{table}.{k}'"))?;
            out.psds.insert(k.clone(), psds);
            out.rms.insert(k.clone(), spectra::rms(ser).context(|| format!("key '{table}.{k}'"))?);
            let at = || format!("key '{table}.{k}'");
            out.mean.insert(k.clone(), spectra::means(ser).context(at)?);
            out.rms_standard_error
                .insert(k.clone(), spectra::rms_standard_errors(ser).context(at)?);
            let record = crate::convert::PsdRecord::new(&s.analysis.welch, fs, format!("{k}.csv"));
            out.records.insert(k.clone(), record);
        }
        for p in &s.analysis.compare {
            let c = spectra::compare(&series[&p.reference], &series[&p.test])?;
            out.compare.insert(format!("{}_vs_{}", p.test, p.reference), c);
        }
        for (i, p) in s.analysis.coherence.iter().enumerate() {
            let (a, b) = (&series[&p.reference], &series[&p.test]);
            let c = spectra::coherence(&p.reference, &p.test, a, b, &welch)
                .context(|| format!("key 'analysis.coherence[{i}]'"))?;
            out.coherences.push(c);
        }
        Ok(out)
    }
}

/// The sources stage's results: every source series, the conditions series of wind
/// sources, each source's record, and the ADE outputs.
struct SourceOutputs {
    series: BTreeMap<String, Signals>,
    conditions: BTreeMap<String, Signals>,
    info: BTreeMap<String, SourceRecord>,
    ade: AdeOutputs,
}

/// The ADE sources' diagnostics and gust-matrix singular values.
#[derive(Default)]
struct AdeOutputs {
    diagnostics: BTreeMap<String, AdeRecord>,
    singular_values: BTreeMap<String, Vec<f64>>,
}

/// The spectra stage's results.
#[derive(Default)]
struct SpectraOutputs {
    psds: BTreeMap<String, Vec<turb_analysis::Spectrum>>,
    records: BTreeMap<String, crate::convert::PsdRecord>,
    rms: BTreeMap<String, BTreeMap<String, f64>>,
    mean: BTreeMap<String, BTreeMap<String, f64>>,
    rms_standard_error: BTreeMap<String, BTreeMap<String, f64>>,
    compare: BTreeMap<String, BTreeMap<String, crate::summary::RmsComparison>>,
    coherences: Vec<PairCoherence>,
}

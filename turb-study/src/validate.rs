//! The checks of a scenario that serde cannot make and that need no run: positive times,
//! names that exist, known options, file names that do not collide.

use crate::checks;
use crate::convert::{ceti_options, gust_config, welch_params};
use crate::schema::{self, FigureKind, Scenario};
use std::collections::BTreeMap;
use turb_ceti::{CetiKind, ValidCeti};
use turb_filters::ValidGustConfig;
use turb_spectra::TurbulenceParams;
use turb_wind::ValidWindConfig;

/// A check's failure: the key and the problem, in one line.
type Check = std::result::Result<(), String>;

fn finite_positive(key: &str, v: f64) -> Check {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(format!("key '{key}': must be finite and > 0, got {v}"))
    }
}

/// Checks what serde cannot: positive times, names that exist, known options.
pub fn validate(s: &Scenario) -> Check {
    resolve(s).map(|_| ())
}

/// The sources a check validated, as the library's checked values: what a run draws from,
/// so that a run converts and checks nothing twice.
#[derive(Debug, Clone, Default)]
pub struct Resolved {
    /// The generator configuration of each theoretical source (its noise: the source's).
    pub gusts: BTreeMap<String, ValidGustConfig>,
    /// The wind environment's configuration of each wind source.
    pub winds: BTreeMap<String, ValidWindConfig>,
    /// The model, grid and noise of each CETI source.
    pub cetis: BTreeMap<String, ValidCeti>,
    /// The checked field of each field source, at its vehicle's hubs.
    pub fields: BTreeMap<String, crate::sources::FieldModel>,
}

/// [`validate`], keeping the checked values of the sources ([`Resolved`]).
pub fn resolve(s: &Scenario) -> std::result::Result<Resolved, String> {
    header(s)?;
    names(s)?;
    let r = Refs::new(s);
    let resolved = sources(s, &r)?;
    vehicles(s)?;
    simulations(s, &r)?;
    analysis(s, &r)?;
    studies(s, &r)?;
    figures(s, &r)?;
    Ok(resolved)
}

/// The names a scenario item may refer to.
struct Refs<'a> {
    s: &'a Scenario,
    /// Sources and simulations: the series of the run.
    series: Vec<&'a str>,
    /// The conditions series of wind sources (`NAME_conditions`), for time figures.
    conditions: Vec<String>,
}

impl<'a> Refs<'a> {
    fn new(s: &'a Scenario) -> Self {
        let series = s.sources.keys().chain(s.simulations.keys()).map(String::as_str).collect();
        let conditions = s
            .sources
            .iter()
            .filter(|(_, src)| matches!(src, schema::Source::Wind(_)))
            .map(|(k, _)| format!("{k}_conditions"))
            .collect();
        Refs { s, series, conditions }
    }

    fn source(&self, key: String, n: &str) -> Check {
        if self.s.sources.contains_key(n) {
            Ok(())
        } else {
            Err(format!("key '{key}': no source named '{n}'"))
        }
    }

    fn vehicle(&self, key: String, n: &str) -> Check {
        if self.s.vehicles.contains_key(n) {
            Ok(())
        } else {
            Err(format!("key '{key}': no vehicle named '{n}'"))
        }
    }

    fn theoretical(&self, key: String, n: &str) -> Check {
        match self.s.sources.get(n) {
            Some(schema::Source::Theoretical(_)) => Ok(()),
            _ => Err(format!("key '{key}': '{n}' is not a theoretical source")),
        }
    }
}

/// The time base, sizes, figure options, file names and Welch options.
fn header(s: &Scenario) -> Check {
    finite_positive("scenario.dt_s", s.scenario.dt_s)?;
    finite_positive("scenario.duration_s", s.scenario.duration_s)?;
    let n = checks::samples(s)?;
    checks::check_study_sizes(s)?;
    checks::check_figure_options(s)?;
    checks::check_file_names(s)?;
    welch_params(&s.analysis.welch, 1.0 / s.scenario.dt_s)
        .sizes(n)
        .map_err(|e| format!("key 'analysis.welch': {e}"))?;
    if s.scenario.duration_s < 2.0 * s.scenario.dt_s {
        return Err(format!(
            "key 'scenario.duration_s': {} s is less than two steps of {} s",
            s.scenario.duration_s, s.scenario.dt_s
        ));
    }
    Ok(())
}

/// Item names: letters, digits, `_` and `-`, and no two items writing one file.
fn names(s: &Scenario) -> Check {
    let name_ok = |n: &str| {
        !n.is_empty() && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
    };
    if !name_ok(&s.scenario.name) {
        return Err(format!(
            "key 'scenario.name': '{}' must be letters, digits, _ or -",
            s.scenario.name
        ));
    }
    for (table, names) in [
        ("sources", s.sources.keys().collect::<Vec<_>>()),
        ("vehicles", s.vehicles.keys().collect()),
        ("simulations", s.simulations.keys().collect()),
        ("studies", s.studies.keys().collect()),
        ("figures", s.figures.keys().collect()),
    ] {
        for n in names {
            if !name_ok(n) {
                return Err(format!("key '{table}.{n}': a name must be letters, digits, _ or -"));
            }
        }
    }
    // Sources, simulations, studies and figures share the output folder's file names.
    for k in s.studies.keys().chain(s.figures.keys()) {
        if s.sources.contains_key(k) || s.simulations.contains_key(k) {
            return Err(format!(
                "key '{k}': a study or figure has the name of a series (their files would collide)"
            ));
        }
    }
    if let Some(k) = s.studies.keys().find(|k| s.figures.contains_key(*k)) {
        return Err(format!("key '{k}': a study and a figure have the same name"));
    }
    for k in s.simulations.keys() {
        if s.sources.contains_key(k) {
            return Err(format!("key 'simulations.{k}': a source has the same name"));
        }
    }
    Ok(())
}

/// `common_noise`: another source of the scenario that draws noise of its own, and no
/// `seed` beside it (the streams come with their seed).
fn common_noise(s: &Scenario, k: &str, src: &schema::Source) -> Check {
    let Some(other) = src.common_noise() else { return Ok(()) };
    let key = format!("key 'sources.{k}.common_noise'");
    if src.seed().is_some() {
        return Err(format!(
            "{key}: give seed or common_noise, not both (the streams of '{other}' come with its seed)"
        ));
    }
    match s.sources.get(other) {
        _ if other == k => Err(format!("{key}: a source's own noise is its default")),
        Some(o) if !o.draws_noise() => Err(format!(
            "{key}: '{other}' draws no noise of its own (it maps a CETI source's record)"
        )),
        Some(o) if o.common_noise().is_some() => {
            Err(format!("{key}: '{other}' draws another source's noise itself; name that source"))
        }
        Some(_) => Ok(()),
        None => Err(format!("{key}: no source named '{other}'")),
    }
}

fn sources(s: &Scenario, r: &Refs) -> std::result::Result<Resolved, String> {
    let mut resolved = Resolved::default();
    for (k, src) in &s.sources {
        common_noise(s, k, src)?;
        match src {
            schema::Source::Theoretical(t) => {
                TurbulenceParams::try_from(t).map_err(|e| format!("key 'sources.{k}': {e}"))?;
                let cfg = gust_config(t, t.method, s.scenario.dt_s, s.noise_of(k))
                    .map_err(|e| format!("key 'sources.{k}': {e}"))?;
                realizations(k, t, &cfg)?;
                resolved.gusts.insert(k.clone(), cfg);
            }
            schema::Source::Wind(w) => {
                let cfg = crate::sources::wind_config(w, s.scenario.dt_s, s.noise_of(k))
                    .and_then(|c| c.check())
                    .map_err(|e| format!("key 'sources.{k}': {e}"))?;
                resolved.winds.insert(k.clone(), cfg);
                if let Some(r) = w.realizations
                    && !(2..=crate::checks::MAX_REALIZATIONS).contains(&r)
                {
                    return Err(format!(
                        "key 'sources.{k}.realizations': must be between 2 and {} (a standard error needs two), got {r}",
                        crate::checks::MAX_REALIZATIONS
                    ));
                }
            }
            schema::Source::Ceti(c) => {
                if c.model == CetiKind::Uh60 && (c.sigma_ft_s.is_none() || c.u0_ft_s.is_none()) {
                    return Err(format!(
                        "key 'sources.{k}': the uh60 CETI needs sigma_ft_s and u0_ft_s"
                    ));
                }
                let grid = (s.scenario.dt_s, s.scenario.duration_s);
                let valid = ceti_options(c, grid)
                    .check_drawing(c.model, s.noise_of(k))
                    .map_err(|e| format!("key 'sources.{k}': {} CETI: {e}", c.model))?;
                resolved.cetis.insert(k.clone(), valid);
            }
            schema::Source::Field(f) => {
                let field = field_source(s, r, (k, f))?;
                resolved.fields.insert(k.clone(), field);
            }
            schema::Source::Ade(a) => {
                r.source(format!("sources.{k}.ceti"), &a.ceti)?;
                r.vehicle(format!("sources.{k}.vehicle"), &a.vehicle)?;
            }
            schema::Source::IrisAde(a) => {
                r.source(format!("sources.{k}.ceti"), &a.ceti)?;
                r.vehicle(format!("sources.{k}.vehicle"), &a.vehicle)?;
            }
            schema::Source::Hybrid(h) => {
                turb_ceti::Uh60Ceti::new(
                    turb_ceti::Uh60Coefficients::default(),
                    h.sigma_ft_s,
                    h.u0_ft_s,
                    h.length_ft,
                )
                .map_err(|e| format!("key 'sources.{k}': {e}"))?;
                match (h.lateral_scale, &h.calibrate_to) {
                    (Some(_), Some(_)) => {
                        return Err(format!(
                            "key 'sources.{k}': give at most one of lateral_scale and calibrate_to"
                        ));
                    }
                    (Some(x), None) => finite_positive(&format!("sources.{k}.lateral_scale"), x)?,
                    (None, Some(t)) => r.theoretical(format!("sources.{k}.calibrate_to"), t)?,
                    (None, None) => {}
                }
            }
        }
    }
    Ok(resolved)
}

/// `realizations`: at least 2, at most [`crate::checks::MAX_REALIZATIONS`], and a method
/// that batches (the state-space ones).
fn realizations(
    k: &str,
    t: &schema::TheoreticalSource,
    cfg: &turb_filters::ValidGustConfig,
) -> Check {
    let Some(r) = t.realizations else { return Ok(()) };
    let key = format!("key 'sources.{k}.realizations'");
    if !(2..=crate::checks::MAX_REALIZATIONS).contains(&r) {
        return Err(format!(
            "{key}: must be between 2 and {} (a standard error needs two), got {r}",
            crate::checks::MAX_REALIZATIONS
        ));
    }
    cfg.batch(0, 1).map_err(|_| {
        format!(
            "{key}: needs a state-space method (zoh, tustin, recursive, exact), not {}",
            t.method
        )
    })?;
    Ok(())
}

/// A field source: its turbulence (a theoretical source in ft), its vehicle (a preset with
/// a rotor model, whose hubs are the points) and the checked field on the scenario's grid.
fn field_source(
    s: &Scenario,
    r: &Refs,
    (k, f): (&str, &schema::FieldSource),
) -> std::result::Result<crate::sources::FieldModel, String> {
    r.theoretical(format!("sources.{k}.turbulence"), &f.turbulence)?;
    let schema::Source::Theoretical(t) = &s.sources[&f.turbulence] else { unreachable!() };
    if t.units() != Ok(turb_spectra::LengthUnit::Feet) {
        return Err(format!(
            "key 'sources.{k}.turbulence': '{}' is not given in ft (the hubs are in ft)",
            f.turbulence
        ));
    }
    r.vehicle(format!("sources.{k}.vehicle"), &f.vehicle)?;
    let spec = &s.vehicles[&f.vehicle];
    let hubs =
        crate::sources::field_hubs(spec).map_err(|e| format!("key 'sources.{k}.vehicle': {e}"))?;
    let turbulence =
        crate::convert::turbulence(t).map_err(|e| format!("key 'sources.{k}': {e}"))?;
    let grid = (s.scenario.dt_s, checks::samples(s)?);
    if f.is_modal() {
        return modal_field_source(s, (k, f), (spec, hubs), turbulence, grid);
    }
    let settings = turb_field::FieldSettings {
        coherence: f.coherence,
        decay: f.decay.unwrap_or(turb_field::FieldSettings::default().decay),
        block: f.block_s,
    };
    turb_field::Points::new(hubs)
        .and_then(|p| turb_field::ValidField::new(turbulence, p, grid, s.noise_of(k), &settings))
        .map(crate::sources::FieldModel::Veers)
        .map_err(|e| format!("key 'sources.{k}': {e}"))
}

/// A field source of the modal field: at the hubs, or at the blade stations of every rotor
/// of 3 or more blades with `stations` (the rest at their hubs).
fn modal_field_source(
    s: &Scenario,
    (k, f): (&str, &schema::FieldSource),
    (spec, hubs): (&schema::VehicleSpec, Vec<turb_field::Point>),
    turbulence: turb_spectra::ValidTurbulence,
    grid: (f64, usize),
) -> std::result::Result<crate::sources::FieldModel, String> {
    let at = |key: &str, e: String| format!("key 'sources.{k}.{key}': {e}");
    if f.coherence != turb_field::CoherenceModel::Isotropic {
        return Err(at("coherence", "must be isotropic for the modal field".into()));
    }
    if f.block_s.is_some() || f.decay.is_some() {
        let key = if f.block_s.is_some() { "block_s" } else { "decay" };
        return Err(at(key, "the modal field has no blocks and no decay".into()));
    }
    let blades = match &f.stations {
        Some(x) => {
            let gusts =
                crate::sources::rotor_gusts(spec).map_err(|e| at("vehicle", e.to_string()))?;
            let b = crate::blade_element::BladeElement::new(&gusts, x);
            Some(b.map_err(|e| at("stations", e.to_string()))?)
        }
        None => None,
    };
    // the stations the field checks (what moves through it): the hubs, and the blades
    let mut stations =
        turb_field::Station::fixed(hubs).map_err(|e| at("vehicle", e.to_string()))?;
    if let Some(b) = &blades {
        stations.extend(b.stations());
    }
    let d = turb_field::ModalSettings::default();
    let settings = turb_field::ModalSettings {
        modes: f.modes.unwrap_or(d.modes),
        sweep: f.sweep_velocity_ft_s.unwrap_or(d.sweep),
    };
    let noise = s.noise_of(k);
    let field = turb_field::ValidModalField::new(turbulence, stations, grid, noise, settings)
        .map_err(|e| format!("key 'sources.{k}': {e}"))?;
    Ok(crate::sources::FieldModel::Modal { field, blades })
}

fn vehicles(s: &Scenario) -> Check {
    for (k, v) in &s.vehicles {
        match (&v.preset, &v.file) {
            (Some(_), None) | (None, Some(_)) => {}
            _ => return Err(format!("key 'vehicles.{k}': give exactly one of preset and file")),
        }
        if v.fidelity.is_some() && v.file.is_some() {
            return Err(format!(
                "key 'vehicles.{k}.fidelity': a fidelity level applies to a preset, not to a model file"
            ));
        }
    }
    Ok(())
}

fn simulations(s: &Scenario, r: &Refs) -> Check {
    for (k, sim) in &s.simulations {
        r.vehicle(format!("simulations.{k}.vehicle"), &sim.vehicle)?;
        r.source(format!("simulations.{k}.source"), &sim.source)?;
        if let schema::Source::Field(f) = &s.sources[&sim.source] {
            if f.vehicle != sim.vehicle {
                return Err(format!(
                    "key 'simulations.{k}.vehicle': the field source '{}' is at the hubs of \
                     vehicle '{}', not '{}'",
                    sim.source, f.vehicle, sim.vehicle
                ));
            }
            if sim.bt.is_some() {
                return Err(format!(
                    "key 'simulations.{k}.bt': a field source drives the per-rotor inputs, \
                     not a gust matrix"
                ));
            }
        }
    }
    Ok(())
}

fn analysis(s: &Scenario, r: &Refs) -> Check {
    let w = &s.analysis.welch;
    if w.nperseg < 2 {
        return Err(format!("key 'analysis.welch.nperseg': {} is below 2", w.nperseg));
    }
    for (i, p) in s.analysis.compare.iter().chain(&s.analysis.coherence).enumerate() {
        for n in [&p.reference, &p.test] {
            if !r.series.contains(&n.as_str()) {
                return Err(format!("key 'analysis' pair {i}: no series named '{n}'"));
            }
        }
    }
    Ok(())
}

fn studies(s: &Scenario, r: &Refs) -> Check {
    for (k, st) in &s.studies {
        match st {
            schema::Study::VarianceVsDt(v) => {
                r.theoretical(format!("studies.{k}.source"), &v.source)?;
                listed_once(&format!("studies.{k}.methods"), &v.methods)?;
                listed_once(&format!("studies.{k}.dt_s"), &v.dt_s)?;
                for dt in &v.dt_s {
                    finite_positive(&format!("studies.{k}.dt_s"), *dt)?;
                }
                finite_positive(&format!("studies.{k}.duration_s"), v.duration_s)?;
                if v.realizations == 0 {
                    return Err(format!("key 'studies.{k}.realizations': must be >= 1"));
                }
            }
            schema::Study::MethodPsd(m) => {
                r.theoretical(format!("studies.{k}.source"), &m.source)?;
                listed_once(&format!("studies.{k}.methods"), &m.methods)?;
                finite_positive(&format!("studies.{k}.duration_s"), m.duration_s)?;
            }
            schema::Study::CetiFit(c) => {
                r.theoretical(format!("studies.{k}.source"), &c.source)?;
                r.vehicle(format!("studies.{k}.vehicle"), &c.vehicle)?;
            }
            schema::Study::IrisFrequencyResponse(f) => {
                r.vehicle(format!("studies.{k}.hover_vehicle"), &f.hover_vehicle)?;
                if !(f.omega_rad_s[0] > 0.0 && f.omega_rad_s[1] > f.omega_rad_s[0]) {
                    return Err(format!("key 'studies.{k}.omega_rad_s': need 0 < min < max"));
                }
            }
            schema::Study::CetiAdeFidelity(f) => fidelity_study(k, f, s)?,
            schema::Study::CetiAdeSensitivity(f) => sensitivity_study(k, f, s)?,
            schema::Study::CetiExtraction(e) => extraction_study(k, e, s)?,
            schema::Study::RotorField(f) => rotor_field_study(k, f, s)?,
            schema::Study::BladeElement(b) => blade_element_study(k, b, s)?,
        }
    }
    Ok(())
}

/// A list that must name at least one item, each once (its items become table columns).
fn listed_once<T: PartialEq + std::fmt::Display>(key: &str, items: &[T]) -> Check {
    if items.is_empty() {
        return Err(format!("key '{key}': empty (list at least one)"));
    }
    match items.iter().enumerate().find(|(i, x)| items[..*i].contains(x)) {
        Some((i, x)) => Err(format!("key '{key}': '{x}' appears twice (item {i})")),
        None => Ok(()),
    }
}

/// The CETI source a fidelity or sensitivity study flies.
fn ceti_source(k: &str, name: &str, s: &Scenario) -> Check {
    match s.sources.get(name) {
        Some(schema::Source::Ceti(_)) => Ok(()),
        _ => Err(format!("key 'studies.{k}.ceti': '{name}' is not a CETI source")),
    }
}

/// The realizations (>= 2: a standard error needs two) and the control law (a closed loop)
/// of a fidelity or sensitivity study.
fn flown(k: &str, realizations: usize, law: turb_vehicles::Stabilization) -> Check {
    if realizations < 2 {
        return Err(format!(
            "key 'studies.{k}.realizations': {realizations} is below 2 (a standard error needs two)"
        ));
    }
    if law == turb_vehicles::Stabilization::None {
        return Err(format!(
            "key 'studies.{k}.control_law': 'none' flies the open loop, which diverges in \
             hover; use mirror or acah"
        ));
    }
    Ok(())
}

fn extraction_study(k: &str, e: &schema::ExtractionStudy, s: &Scenario) -> Check {
    ceti_source(k, &e.ceti, s)?;
    if !matches!(s.sources.get(&e.source), Some(schema::Source::Theoretical(_))) {
        return Err(format!(
            "key 'studies.{k}.source': '{}' is not a theoretical source",
            e.source
        ));
    }
    if e.preset.parse::<turb_vehicles::Preset>().is_err() {
        return Err(format!(
            "key 'studies.{k}.preset': '{}' is not a preset ({})",
            turb_output::limits::quoted(&e.preset),
            turb_vehicles::Preset::NAMES.join(", ")
        ));
    }
    listed_once(&format!("studies.{k}.levels"), &e.levels)?;
    let [lo, hi] = e.band_rad_s;
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
        return Err(format!(
            "key 'studies.{k}.band_rad_s': need 0 < low < high, both finite, got [{lo}, {hi}]"
        ));
    }
    flown(k, e.realizations.unwrap_or(2), e.control_law)
}

fn blade_element_study(k: &str, b: &schema::BladeElementStudy, s: &Scenario) -> Check {
    match s.sources.get(&b.source) {
        Some(schema::Source::Theoretical(t)) if t.units() == Ok(turb_spectra::LengthUnit::Feet) => {
        }
        _ => {
            return Err(format!(
                "key 'studies.{k}.source': '{}' is not a theoretical source in ft",
                b.source
            ));
        }
    }
    let parts = b.preset.parse::<turb_vehicles::Preset>().ok().and_then(|p| p.parts());
    let Some(Ok(parts)) = parts else {
        return Err(format!(
            "key 'studies.{k}.preset': '{}' is not a preset with a rotor model ({})",
            turb_output::limits::quoted(&b.preset),
            turb_vehicles::Preset::NAMES.join(", ")
        ));
    };
    if b.airspeeds_ft_s.is_empty() {
        return Err(format!("key 'studies.{k}.airspeeds_ft_s': empty (list at least one)"));
    }
    let bad = b.airspeeds_ft_s.iter().enumerate().find(|(_, v)| !(v.is_finite() && **v >= 0.0));
    if let Some((i, v)) = bad {
        return Err(format!(
            "key 'studies.{k}.airspeeds_ft_s': item {i} must be finite and >= 0, got {v}"
        ));
    }
    let twice =
        b.airspeeds_ft_s.iter().enumerate().find(|(i, v)| b.airspeeds_ft_s[..*i].contains(v));
    if let Some((i, v)) = twice {
        return Err(format!("key 'studies.{k}.airspeeds_ft_s': {v} appears twice (item {i})"));
    }
    let gusts = parts.rotor_gusts(b.level).map_err(|e| format!("key 'studies.{k}.level': {e}"))?;
    crate::blade_element::BladeElement::new(&gusts, &b.stations)
        .map_err(|e| format!("key 'studies.{k}.stations': {e}"))?;
    if let Some(m) = b.modes.filter(|m| !(1..=turb_field::modes::MAX_MODES).contains(m)) {
        return Err(format!(
            "key 'studies.{k}.modes': must be between 1 and {}, got {m}",
            turb_field::modes::MAX_MODES
        ));
    }
    finite_positive(&format!("studies.{k}.sweep_velocity_ft_s"), b.sweep_velocity_ft_s)?;
    finite_positive(&format!("studies.{k}.duration_s"), b.duration_s)?;
    flown(k, b.realizations, b.control_law)
}

fn rotor_field_study(k: &str, f: &schema::RotorFieldStudy, s: &Scenario) -> Check {
    match s.sources.get(&f.source) {
        Some(schema::Source::Theoretical(t)) if t.units() == Ok(turb_spectra::LengthUnit::Feet) => {
        }
        Some(schema::Source::Theoretical(_)) => {
            return Err(format!(
                "key 'studies.{k}.source': '{}' is given in metres; the study's altitudes are \
                 in ft, so give the source in ft",
                f.source
            ));
        }
        _ => {
            return Err(format!(
                "key 'studies.{k}.source': '{}' is not a theoretical source",
                f.source
            ));
        }
    }
    let preset = f.preset.parse::<turb_vehicles::Preset>().ok().filter(|p| p.parts().is_some());
    if preset.is_none() {
        return Err(format!(
            "key 'studies.{k}.preset': '{}' is not a preset with a rotor model ({})",
            turb_output::limits::quoted(&f.preset),
            turb_vehicles::Preset::NAMES.join(", ")
        ));
    }
    if f.altitudes_ft.is_empty() {
        return Err(format!("key 'studies.{k}.altitudes_ft': empty (list at least one)"));
    }
    let bad = f.altitudes_ft.iter().enumerate().find(|(_, h)| !(h.is_finite() && **h > 0.0));
    if let Some((i, h)) = bad {
        return Err(format!(
            "key 'studies.{k}.altitudes_ft': item {i} must be finite and > 0, got {h}"
        ));
    }
    let twice = f.altitudes_ft.iter().enumerate().find(|(i, h)| f.altitudes_ft[..*i].contains(h));
    if let Some((i, h)) = twice {
        return Err(format!("key 'studies.{k}.altitudes_ft': {h} appears twice (item {i})"));
    }
    if let Some(b) = f.span_ft.filter(|b| !(b.is_finite() && *b > 0.0)) {
        return Err(format!("key 'studies.{k}.span_ft': must be finite and > 0, got {b}"));
    }
    finite_positive(&format!("studies.{k}.duration_s"), f.duration_s)?;
    flown(k, f.realizations, f.control_law)
}

fn sensitivity_study(k: &str, f: &schema::SensitivityStudy, s: &Scenario) -> Check {
    ceti_source(k, &f.ceti, s)?;
    let preset = f.preset.parse::<turb_vehicles::Preset>().ok().filter(|p| p.parts().is_some());
    if preset.is_none() {
        return Err(format!(
            "key 'studies.{k}.preset': '{}' is not a preset with hover parts ({})",
            turb_output::limits::quoted(&f.preset),
            turb_vehicles::Preset::NAMES.join(", ")
        ));
    }
    listed_once(&format!("studies.{k}.bt"), &f.bt)?;
    if f.values.is_empty() {
        return Err(format!("key 'studies.{k}.values': empty (list at least one)"));
    }
    if let Some((i, v)) = f.values.iter().enumerate().find(|(_, v)| !(v.is_finite() && **v > 0.0)) {
        return Err(format!("key 'studies.{k}.values': item {i} must be finite and > 0, got {v}"));
    }
    if let Some((i, v)) = f.values.iter().enumerate().find(|(i, v)| f.values[..*i].contains(v)) {
        return Err(format!("key 'studies.{k}.values': {v} appears twice (item {i})"));
    }
    flown(k, f.realizations, f.control_law)
}

fn fidelity_study(k: &str, f: &schema::FidelityStudy, s: &Scenario) -> Check {
    ceti_source(k, &f.ceti, s)?;
    if f.preset.parse::<turb_vehicles::Preset>().is_err() {
        return Err(format!(
            "key 'studies.{k}.preset': '{}' is not a preset ({})",
            turb_output::limits::quoted(&f.preset),
            turb_vehicles::Preset::NAMES.join(", ")
        ));
    }
    let listed = |key: &str, n: usize| {
        if n == 0 { Err(format!("key 'studies.{k}.{key}': empty")) } else { Ok(()) }
    };
    listed("levels", f.levels.len())?;
    listed("bt", f.bt.len())?;
    if let Some(l) = f.levels.iter().enumerate().find(|(i, l)| f.levels[..*i].contains(l)) {
        return Err(format!("key 'studies.{k}.levels': '{}' appears twice", l.1));
    }
    if let Some(b) = f.bt.iter().enumerate().find(|(i, b)| f.bt[..*i].contains(b)) {
        return Err(format!("key 'studies.{k}.bt': '{}' appears twice", b.1));
    }
    if let Some(e) = &f.extracted_from
        && !matches!(s.sources.get(e), Some(schema::Source::Theoretical(_)))
    {
        return Err(format!(
            "key 'studies.{k}.extracted_from': '{}' is not a theoretical source",
            turb_output::limits::quoted(e)
        ));
    }
    flown(k, f.realizations, f.control_law)
}

fn figures(s: &Scenario, r: &Refs) -> Check {
    for (k, f) in &s.figures {
        if f.series.is_empty() {
            return Err(format!("key 'figures.{k}.series': empty"));
        }
        for n in &f.series {
            if r.conditions.contains(n) && f.kind != FigureKind::Time {
                return Err(format!(
                    "key 'figures.{k}.series': '{n}' (the conditions of a wind source) has time histories only: use kind 'time'"
                ));
            }
            if !(r.series.contains(&n.as_str()) || r.conditions.contains(n)) {
                return Err(format!("key 'figures.{k}.series': no series named '{n}'"));
            }
        }
        if let Some(l) = &f.labels
            && l.len() != f.series.len()
        {
            return Err(format!(
                "key 'figures.{k}.labels': {} labels for {} series",
                l.len(),
                f.series.len()
            ));
        }
        if let Some(a) = &f.analytic {
            r.theoretical(format!("figures.{k}.analytic"), a)?;
        }
        if f.kind == FigureKind::Coherence {
            for n in &f.series {
                if !s.analysis.coherence.iter().any(|p| &p.test == n) {
                    return Err(format!(
                        "key 'figures.{k}.series': '{n}' is not the test of an [[analysis.coherence]] pair"
                    ));
                }
            }
        }
        if f.kind == FigureKind::SingularValues {
            for n in &f.series {
                if !matches!(s.sources.get(n), Some(schema::Source::Ade(_))) {
                    return Err(format!("key 'figures.{k}.series': '{n}' is not an ade source"));
                }
            }
        }
    }
    Ok(())
}

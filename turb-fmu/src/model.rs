//! The FMU's variables, in `modelDescription.xml` order, and the description itself: one
//! table the binary and `cargo xtask fmu` share.

/// The FMI type of a variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// `fmi2Real`.
    Real(f64),
    /// `fmi2Integer`.
    Integer(i32),
    /// `fmi2String`.
    Str(&'static str),
}

/// What a variable is to the importer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// A flight-state input (continuous, held over a communication step).
    Input,
    /// A wind output (continuous).
    Output,
    /// A configuration parameter (fixed; set before initialization).
    Parameter,
}

/// One scalar variable: name, value reference, causality, type with start value, unit and
/// description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    /// Its name.
    pub name: &'static str,
    /// Its value reference.
    pub vr: u32,
    /// Input, output or parameter.
    pub causality: Causality,
    /// Its type and start value (outputs: 0).
    pub kind: Kind,
    /// Its unit ("" for none).
    pub unit: &'static str,
    /// What it is.
    pub description: &'static str,
}

const fn var(
    name: &'static str,
    vr: u32,
    causality: Causality,
    kind: Kind,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable { name, vr, causality, kind, unit, description }
}

use Causality::{Input, Output, Parameter};
use Kind::{Integer, Real, Str};

/// The FMU's model identifier (the binary is `binaries/linux64/turb_wind.so`).
pub const MODEL_IDENTIFIER: &str = "turb_wind";
/// The GUID `fmi2Instantiate` checks.
pub const GUID: &str = "{4c8e5d1e-29a0-4b7e-9d1a-7c3f0b2e6a31}";
/// [`GUID`] as a C string.
pub const GUID_C: &std::ffi::CStr = c"{4c8e5d1e-29a0-4b7e-9d1a-7c3f0b2e6a31}";

/// Every variable.
pub const VARIABLES: [Variable; 22] = [
    var("height_ft", 0, Input, Real(100.0), "ft", "height above ground (> 0)"),
    var("airspeed_ft_s", 1, Input, Real(0.0), "ft/s", "true airspeed relative to the air mass"),
    var("phi_rad", 2, Input, Real(0.0), "rad", "roll angle (3-2-1, body from NED)"),
    var("theta_rad", 3, Input, Real(0.0), "rad", "pitch angle"),
    var("psi_rad", 4, Input, Real(0.0), "rad", "heading"),
    var(
        "mean_wind_ft_s",
        5,
        Input,
        Real(0.0),
        "ft/s",
        "mean wind at 20 ft (its profile and direction are parameters)",
    ),
    var("u_ft_s", 10, Output, Real(0.0), "ft/s", "wind along body x"),
    var("v_ft_s", 11, Output, Real(0.0), "ft/s", "wind along body y"),
    var("w_ft_s", 12, Output, Real(0.0), "ft/s", "wind along body z"),
    var("p_rad_s", 13, Output, Real(0.0), "rad/s", "rotational gust about body x"),
    var("q_rad_s", 14, Output, Real(0.0), "rad/s", "rotational gust about body y"),
    var("r_rad_s", 15, Output, Real(0.0), "rad/s", "rotational gust about body z"),
    var("dt_s", 20, Parameter, Real(0.01), "s", "filter step: the communication step"),
    var(
        "w20_ft_s",
        21,
        Parameter,
        Real(15.0),
        "ft/s",
        "wind speed at 20 ft (ignored with a severity)",
    ),
    var("span_ft", 22, Parameter, Real(26.0), "ft", "span b (a rotorcraft: 4 R)"),
    var(
        "wind_from_deg",
        24,
        Parameter,
        Real(0.0),
        "deg",
        "where the mean wind comes from, clockwise from north",
    ),
    var(
        "airspeed_floor_ft_s",
        25,
        Parameter,
        Real(1.0),
        "ft/s",
        "smallest airspeed the turbulence takes",
    ),
    var("seed", 30, Parameter, Integer(0), "", "seed of the noise streams (>= 0)"),
    var("model", 40, Parameter, Str("dryden"), "", "dryden or von-karman"),
    var("spec", 41, Parameter, Str("mil-f-8785c"), "", "mil-f-8785c or mil-hdbk-1797"),
    var("method", 42, Parameter, Str("zoh"), "", "zoh, tustin, recursive or exact"),
    var("severity", 43, Parameter, Str(""), "", "light, moderate, severe, or empty for the W20"),
];

/// The variable of value reference `vr`, with its index.
pub fn variable(vr: u32) -> Option<(usize, &'static Variable)> {
    VARIABLES.iter().enumerate().find(|(_, v)| v.vr == vr)
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// `modelDescription.xml` (FMI 2.0, co-simulation).
pub fn model_description() -> String {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    xml.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"turb-wind\" guid=\"{GUID}\" \
         description=\"MIL-F-8785C / MIL-HDBK-1797 Dryden and von Karman wind environment: \
         body-axis wind and rotational gusts along a flight state (turb)\" \
         generationTool=\"turb cargo xtask fmu\" variableNamingConvention=\"flat\" \
         numberOfEventIndicators=\"0\">\n"
    ));
    xml.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" \
         canHandleVariableCommunicationStepSize=\"false\" canGetAndSetFMUstate=\"true\" \
         canSerializeFMUstate=\"false\" canNotUseMemoryManagementFunctions=\"true\"/>\n"
    ));
    xml.push_str("  <UnitDefinitions>\n");
    let mut units: Vec<&str> = VARIABLES.iter().map(|v| v.unit).filter(|u| !u.is_empty()).collect();
    units.sort_unstable();
    units.dedup();
    for u in units {
        xml.push_str(&format!("    <Unit name=\"{u}\"/>\n"));
    }
    xml.push_str("  </UnitDefinitions>\n");
    xml.push_str("  <DefaultExperiment startTime=\"0\" stopTime=\"60\" stepSize=\"0.01\"/>\n");
    xml.push_str("  <ModelVariables>\n");
    for v in &VARIABLES {
        let (causality, variability, initial) = match v.causality {
            Input => ("input", "continuous", ""),
            Output => ("output", "continuous", ""),
            Parameter => ("parameter", "fixed", " initial=\"exact\""),
        };
        xml.push_str(&format!(
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"{causality}\" \
             variability=\"{variability}\"{initial} description=\"{}\">\n",
            v.name,
            v.vr,
            escape(v.description)
        ));
        let unit = if v.unit.is_empty() { String::new() } else { format!(" unit=\"{}\"", v.unit) };
        let element = match (v.kind, v.causality) {
            (Real(_), Output) => format!("<Real{unit}/>"),
            (Real(x), _) => format!("<Real{unit} start=\"{x:?}\"/>"),
            (Integer(i), _) => format!("<Integer start=\"{i}\"/>"),
            (Str(s), _) => format!("<String start=\"{}\"/>", escape(s)),
        };
        xml.push_str(&format!("      {element}\n    </ScalarVariable>\n"));
    }
    xml.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let outputs: Vec<usize> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Output)
        .map(|(i, _)| i + 1)
        .collect();
    for i in &outputs {
        xml.push_str(&format!("      <Unknown index=\"{i}\"/>\n"));
    }
    xml.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for i in &outputs {
        xml.push_str(&format!("      <Unknown index=\"{i}\"/>\n"));
    }
    xml.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    xml
}

//! Model fidelity levels and the kinds of state each level keeps dynamic
//! (`docs/rotor-dynamics.md`): the builder records a kind with every state it lays out, a
//! model records the level it was built at.

/// What a built model's provenance says before its fidelity level (`Fidelity: full (..`):
/// the record a model file keeps of the level (read back when the file is loaded, as
/// [`crate::LinearVehicle::fidelity`]).
pub const FIDELITY_MARK: &str = "Fidelity: ";

/// The level a model file's provenance records after [`FIDELITY_MARK`], if any.
pub(crate) fn recorded_in(provenance: &str) -> Option<Fidelity> {
    provenance
        .split(FIDELITY_MARK)
        .nth(1)
        .and_then(|rest| rest.split([' ', '(']).next())
        .and_then(|l| l.parse().ok())
}

/// Model fidelity levels, from the 9-state quasi-static model up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Fidelity {
    /// 9 body states; rotors, inflow and actuators quasi-steady (closed form).
    #[default]
    QuasiStatic,
    /// Plus first-order tip-path-plane cyclic flapping per rotor.
    Tpp,
    /// Plus second-order flapping in multi-blade coordinates (coning, cyclic, differential).
    Flapping,
    /// Plus dynamic inflow (Pitt-Peters or uniform).
    FlappingInflow,
    /// Plus servos, motors and input delays.
    Full,
}

impl Fidelity {
    /// Whether states of `kind` stay dynamic at this level.
    pub fn keeps(self, kind: StateKind) -> bool {
        use StateKind::*;
        match kind {
            Body => true,
            Cyclic => self >= Fidelity::Tpp,
            Coning | Differential => self >= Fidelity::Flapping,
            Inflow => self >= Fidelity::FlappingInflow,
            Servo | Motor | Delay => self == Fidelity::Full,
        }
    }
}

turb_names::names!(Fidelity, "fidelity", {
    QuasiStatic => "quasi-static",
    Tpp => "tpp",
    Flapping => "flapping",
    FlappingInflow => "flapping-inflow",
    Full => "full",
});

/// What a state describes (for residualization and mode naming).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum StateKind {
    /// Rigid-body velocity, rate or attitude.
    Body,
    /// Blade coning and its rate.
    Coning,
    /// Cyclic (tip-path-plane) flapping and rates.
    Cyclic,
    /// Differential coning (even blade counts).
    Differential,
    /// Inflow.
    Inflow,
    /// Control servo.
    Servo,
    /// Rotor speed (motor).
    Motor,
    /// Pade input-delay state.
    Delay,
}

impl StateKind {
    /// The kind of a state from its name as the builder writes it (`main.beta1c_dot`,
    /// `tail.lambda0`, `servo.lat`, `rotor2.omega`, `delay.col.x1`).
    pub fn of(name: &str) -> StateKind {
        let leaf = name.rsplit('.').next().unwrap_or(name);
        if name.starts_with("servo.") {
            StateKind::Servo
        } else if name.starts_with("delay.") {
            StateKind::Delay
        } else if leaf == "omega" {
            StateKind::Motor
        } else if leaf.starts_with("beta0") {
            StateKind::Coning
        } else if leaf.starts_with("beta1") {
            StateKind::Cyclic
        } else if leaf.starts_with("betad") {
            StateKind::Differential
        } else if leaf.starts_with("lambda") {
            StateKind::Inflow
        } else {
            StateKind::Body
        }
    }
}

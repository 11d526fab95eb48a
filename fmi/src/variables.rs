//! The variable table a model declares once: every name, value reference, causality, variability, initial,
//! start, unit, range and description. The modelDescription, the documentation page, the GUID and the
//! export layer's argument checks are all derived from it.

use serde::{Deserialize, Serialize};

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    /// Independent variable (time).
    Independent,
    /// Parameter.
    Parameter,
    /// Calculated parameter.
    CalculatedParameter,
    /// Input.
    Input,
    /// Output.
    Output,
    /// Local.
    #[default]
    Local,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    /// Constant.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// Changeable at communication points.
    Tunable,
    /// Discrete.
    Discrete,
    /// Continuous (Real only).
    #[default]
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    /// The start value is used.
    Exact,
    /// The start value is a guess.
    Approx,
    /// Computed by the FMU.
    Calculated,
}

impl Initial {
    /// The `initial` a Real variable of `causality` takes by default: `exact` for parameters,
    /// `calculated` for outputs and calculated parameters, none where the standard forbids it
    /// (inputs, independent) or leaves it open (locals). FMI 2.0 §2.2.7, the table of allowed
    /// combinations.
    pub fn default_for(causality: Causality) -> Option<Initial> {
        match causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Output | Causality::CalculatedParameter => Some(Initial::Calculated),
            Causality::Input | Causality::Independent | Causality::Local => None,
        }
    }
}

/// The four value-reference spaces of FMI 2.0 (Enumerations share the Integer space and API).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BaseType {
    /// `fmi2GetReal`/`fmi2SetReal`
    Real,
    /// `fmi2GetInteger`/`fmi2SetInteger` (also Enumerations)
    Integer,
    /// `fmi2GetBoolean`/`fmi2SetBoolean`
    Boolean,
    /// `fmi2GetString`/`fmi2SetString`
    String,
}

impl BaseType {
    /// Name for messages.
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
}

/// Type-specific attributes of a variable.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    /// A Real with optional start, range, unit and display unit.
    Real {
        /// Start value (required unless `initial = calculated` or independent).
        start: Option<f64>,
        /// Lower bound.
        min: Option<f64>,
        /// Upper bound.
        max: Option<f64>,
        /// Unit, declared in the model's unit definitions.
        unit: Option<String>,
        /// Display unit, declared under that unit.
        display_unit: Option<String>,
    },
    /// An Integer.
    Integer {
        /// Start value.
        start: Option<i32>,
        /// Lower bound.
        min: Option<i32>,
        /// Upper bound.
        max: Option<i32>,
    },
    /// A Boolean.
    Boolean {
        /// Start value.
        start: Option<bool>,
    },
    /// A String.
    String {
        /// Start value.
        start: Option<String>,
    },
    /// An Enumeration of a type declared in the model's type definitions.
    Enumeration {
        /// Declared type name.
        declared_type: String,
        /// Start value (an item value).
        start: Option<i32>,
    },
}

impl Kind {
    /// The value-reference space of this kind.
    pub fn base_type(&self) -> BaseType {
        match self {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer { .. } | Kind::Enumeration { .. } => BaseType::Integer,
            Kind::Boolean { .. } => BaseType::Boolean,
            Kind::String { .. } => BaseType::String,
        }
    }
}

/// One scalar variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `vehicle.mass`.
    pub name: String,
    /// Value reference: the index into its base type's value array.
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`, or `None` where the standard forbids it (inputs, independent).
    pub initial: Option<Initial>,
    /// Type-specific attributes.
    pub kind: Kind,
    /// One-line description.
    pub description: String,
}

impl Variable {
    /// A Real variable as a model's table writes it: an infinite bound and an empty unit mean none,
    /// and `initial` follows the causality ([`Initial::default_for`]).
    pub fn real(
        name: &str,
        vr: u32,
        (causality, variability): (Causality, Variability),
        start: Option<f64>,
        (min, max): (f64, f64),
        (unit, display_unit): (&str, &str),
        description: String,
    ) -> Variable {
        let text = |s: &str| (!s.is_empty()).then(|| s.to_string());
        Variable {
            name: name.to_string(),
            vr,
            causality,
            variability,
            initial: Initial::default_for(causality),
            kind: Kind::Real {
                start,
                min: min.is_finite().then_some(min),
                max: max.is_finite().then_some(max),
                unit: text(unit),
                display_unit: text(display_unit),
            },
            description,
        }
    }

    /// Whether `fmi2Set*` may change it in the given phase (FMI 2.0 §4.2.4 conditions 1, 3 and 6).
    pub fn settable(&self, phase: SetPhase) -> bool {
        if self.variability == Variability::Constant || self.causality == Causality::Independent {
            return false;
        }
        let has_start = matches!(self.initial, Some(Initial::Exact) | Some(Initial::Approx));
        let is_input = self.causality == Causality::Input;
        match phase {
            // Condition 1, plus inputs: FMPy, OMSimulator and the Compliance Checker set them here.
            SetPhase::Instantiated => has_start || is_input,
            SetPhase::Initialization => self.initial == Some(Initial::Exact) || is_input,
            SetPhase::StepComplete => {
                is_input
                    || (self.causality == Causality::Parameter
                        && self.variability == Variability::Tunable)
            }
        }
    }
}

/// The phases in which `fmi2Set*` is allowed at all.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetPhase {
    /// After `fmi2Instantiate`.
    Instantiated,
    /// Initialization Mode.
    Initialization,
    /// Between steps.
    StepComplete,
}

/// A unit with its SI base-unit exponents and display units (modelDescription `UnitDefinitions`).
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    /// Unit name, e.g. `m/s2`.
    pub name: String,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub base: [i32; 8],
    /// Display units: (name, factor, offset) with `display = factor * value + offset`.
    pub display: Vec<(String, f64, f64)>,
}

/// An Enumeration type (modelDescription `TypeDefinitions`).
#[derive(Debug, Clone, PartialEq)]
pub struct EnumerationType {
    /// Type name.
    pub name: String,
    /// Items: (name, value, description).
    pub items: Vec<(String, i32, String)>,
}

/// The `DefaultExperiment`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    /// Start time in s.
    pub start_time: f64,
    /// Stop time in s.
    pub stop_time: f64,
    /// Communication step in s.
    pub step_size: f64,
    /// Tolerance (unused by fixed-step models, declared for importers that need it).
    pub tolerance: f64,
}

/// Everything about a model except its values: identity, units, types, defaults and the variable table.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: String,
    /// `modelIdentifier`: the binary's file name without extension.
    pub model_identifier: String,
    /// `description`.
    pub description: String,
    /// `author`.
    pub author: String,
    /// `version`.
    pub version: String,
    /// `generationTool`.
    pub generation_tool: String,
    /// Units used by the variables.
    pub units: Vec<Unit>,
    /// Enumeration types.
    pub enumerations: Vec<EnumerationType>,
    /// Model-specific log categories (name, description) in addition to the standard ones.
    pub log_categories: Vec<(String, String)>,
    /// Default experiment.
    pub default_experiment: DefaultExperiment,
    /// The variable table.
    pub variables: Vec<Variable>,
}

/// The log categories every kingpin-built FMU declares (FMI 2.0 §2.2.4 and FMI 3.0 §2.4.5
/// recommended names), described in words that hold for both standards.
pub const STANDARD_LOG_CATEGORIES: [(&str, &str); 6] = [
    ("logEvents", "Time events and state changes of the FMU"),
    (
        "logStatusWarning",
        "Messages that come with a Warning status",
    ),
    (
        "logStatusDiscard",
        "Messages that come with a Discard status",
    ),
    ("logStatusError", "Messages that come with an Error status"),
    ("logStatusFatal", "Messages that come with a Fatal status"),
    ("logAll", "Every call of the FMI API and its arguments"),
];

impl ModelInfo {
    /// All log categories: the standard ones, then the model's own.
    pub fn all_log_categories(&self) -> Vec<(String, String)> {
        STANDARD_LOG_CATEGORIES
            .iter()
            .map(|(n, d)| ((*n).to_string(), (*d).to_string()))
            .chain(self.log_categories.iter().cloned())
            .collect()
    }

    /// Variables of one base type, in value-reference order.
    pub fn variables_of(&self, base: BaseType) -> impl Iterator<Item = &Variable> {
        self.variables
            .iter()
            .filter(move |v| v.kind.base_type() == base)
    }

    /// Find a variable by name.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Check the table for the mistakes the standard forbids; returns every problem found.
    pub fn validate(&self) -> Vec<String> {
        let mut problems = Vec::new();
        let mut names = std::collections::HashSet::new();
        for base in [
            BaseType::Real,
            BaseType::Integer,
            BaseType::Boolean,
            BaseType::String,
        ] {
            for (i, v) in self.variables_of(base).enumerate() {
                if v.vr as usize != i {
                    problems.push(format!(
                        "{}: value reference {} but it is {} variable number {i}",
                        v.name,
                        v.vr,
                        base.name()
                    ));
                }
            }
        }
        for v in &self.variables {
            if !names.insert(v.name.as_str()) {
                problems.push(format!("{}: name declared twice", v.name));
            }
            let needs_start = matches!(v.initial, Some(Initial::Exact) | Some(Initial::Approx))
                || v.causality == Causality::Input;
            let has_start = match &v.kind {
                Kind::Real {
                    start,
                    min,
                    max,
                    unit,
                    display_unit,
                } => {
                    if let (Some(s), Some(lo)) = (start, min) {
                        if s < lo {
                            problems.push(format!("{}: start {s} below min {lo}", v.name));
                        }
                    }
                    if let (Some(s), Some(hi)) = (start, max) {
                        if s > hi {
                            problems.push(format!("{}: start {s} above max {hi}", v.name));
                        }
                    }
                    if let Some(u) = unit {
                        match self.units.iter().find(|d| &d.name == u) {
                            None => problems.push(format!("{}: unit {u} is not declared", v.name)),
                            Some(def) => {
                                if let Some(du) = display_unit {
                                    if !def.display.iter().any(|(n, _, _)| n == du) {
                                        problems.push(format!(
                                            "{}: display unit {du} is not declared for {u}",
                                            v.name
                                        ));
                                    }
                                }
                            }
                        }
                    }
                    start.is_some()
                }
                Kind::Integer { start, .. } => start.is_some(),
                Kind::Boolean { start } => start.is_some(),
                Kind::String { start } => start.is_some(),
                Kind::Enumeration {
                    declared_type,
                    start,
                } => {
                    match self.enumerations.iter().find(|e| &e.name == declared_type) {
                        None => problems
                            .push(format!("{}: type {declared_type} is not declared", v.name)),
                        Some(e) => {
                            if let Some(s) = start {
                                if !e.items.iter().any(|(_, val, _)| val == s) {
                                    problems.push(format!(
                                        "{}: start {s} is not an item of {declared_type}",
                                        v.name
                                    ));
                                }
                            }
                        }
                    }
                    start.is_some()
                }
            };
            if needs_start && !has_start {
                problems.push(format!("{}: needs a start value", v.name));
            }
            if !needs_start && has_start {
                problems.push(format!("{}: must not have a start value", v.name));
            }
            if v.variability == Variability::Continuous && v.kind.base_type() != BaseType::Real {
                problems.push(format!("{}: only Reals can be continuous", v.name));
            }
        }
        problems
    }
}

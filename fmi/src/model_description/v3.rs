//! The FMI 3.0 `modelDescription.xml` of a model, from the same [`ModelInfo`] as the 2.0 one, so
//! that a model declares its variables once for both standards. Element order follows
//! `fmi3ModelDescription.xsd` (CoSimulation, UnitDefinitions, TypeDefinitions, LogCategories,
//! DefaultExperiment, ModelVariables, ModelStructure).
//!
//! What differs from 2.0 (FMI 3.0 §2.4; docs/fmi.md, "FMI 3.0"):
//! - variables are typed elements (`<Float64>`, `<Int32>`, `<Boolean>`, `<String>`,
//!   `<Enumeration>`), an Enumeration is Int64-valued and its type an `<EnumerationType>`;
//! - exactly one variable is `independent` (time), which 2.0 leaves optional: the table must
//!   declare it;
//! - a value reference is unique over all variables, where 2.0 numbers each base type on its own:
//!   [`value_reference`] maps a 2.0 reference into the 3.0 space, one block per base type;
//! - `instantiationToken` takes the place of `guid` (the same string), and `<ModelStructure>` lists
//!   value references instead of indices.
#![allow(missing_docs)]

use serde::Serialize;

use super::{CategoryXml, DefaultExperimentXml, LogCategories, UnitDefinitions, XmlError};
use crate::guid::guid;
use crate::variables::{BaseType, Causality, Initial, Kind, ModelInfo, Variability, Variable};

/// Bits of a 3.0 value reference that hold the 2.0 reference; the bits above name its base type.
pub const BLOCK_BITS: u32 = 28;

/// The FMI 3.0 value reference of the 2.0 reference `vr` of base type `base`: Reals keep theirs,
/// Integers and Enumerations, Booleans and Strings move to blocks of their own, so that no two
/// variables share one. None beyond the block size.
pub fn value_reference(base: BaseType, vr: u32) -> Option<u32> {
    let block = match base {
        BaseType::Real => 0,
        BaseType::Integer => 1,
        BaseType::Boolean => 2,
        BaseType::String => 3,
    };
    (vr < 1 << BLOCK_BITS).then_some((block << BLOCK_BITS) | vr)
}

/// The base type and 2.0 reference of the 3.0 reference `vr` ([`value_reference`] undone); None for
/// a reference in no block.
pub fn split_value_reference(vr: u32) -> Option<(BaseType, u32)> {
    let low = vr & ((1 << BLOCK_BITS) - 1);
    let base = match vr >> BLOCK_BITS {
        0 => BaseType::Real,
        1 => BaseType::Integer,
        2 => BaseType::Boolean,
        3 => BaseType::String,
        _ => return None,
    };
    Some((base, low))
}

/// `<fmiModelDescription fmiVersion="3.0">`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription3 {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: String,
    #[serde(rename = "@description")]
    pub description: String,
    #[serde(rename = "@author")]
    pub author: String,
    #[serde(rename = "@version")]
    pub version: String,
    #[serde(rename = "@generationTool")]
    pub generation_tool: String,
    #[serde(rename = "@generationDateAndTime")]
    pub generation_date_and_time: String,
    #[serde(rename = "@variableNamingConvention")]
    pub variable_naming_convention: String,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation3,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions", skip_serializing_if = "Option::is_none")]
    pub type_definitions: Option<TypeDefinitions3>,
    #[serde(rename = "LogCategories")]
    pub log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: DefaultExperimentXml,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables3,
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure3,
}

/// `<CoSimulation>` of FMI 3.0: what the FMU can do (no event mode, no intermediate update, no early
/// return: a step always reaches its end or fails).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CoSimulation3 {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@canGetAndSetFMUState")]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@hasEventMode")]
    pub has_event_mode: bool,
    #[serde(rename = "@providesIntermediateUpdate")]
    pub provides_intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    pub might_return_early_from_do_step: bool,
}

/// `<TypeDefinitions>` of FMI 3.0.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TypeDefinitions3 {
    #[serde(rename = "EnumerationType")]
    pub enumeration_types: Vec<EnumerationType3>,
}

/// `<EnumerationType>`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnumerationType3 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Item")]
    pub items: Vec<Item3>,
}

/// `<Item>` of an EnumerationType (an Int64 value).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Item3 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i64,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

/// `<ModelVariables>`: the typed variable elements, in the table's order after `time`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelVariables3 {
    #[serde(rename = "$value")]
    pub variables: Vec<Variable3>,
}

/// One variable element.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Variable3 {
    Float64(Float64Var),
    Int32(IntVar),
    Boolean(BooleanVar),
    String(StringVar),
    Enumeration(EnumerationVar),
}

/// The attributes every variable element has.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Common3 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "@causality")]
    pub causality: Causality,
    #[serde(rename = "@variability")]
    pub variability: Variability,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
}

/// `<Float64>`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Float64Var {
    #[serde(flatten)]
    pub common: Common3,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    pub display_unit: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub start: Option<f64>,
}

/// `<Int32>`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IntVar {
    #[serde(flatten)]
    pub common: Common3,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
}

/// `<Boolean>`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BooleanVar {
    #[serde(flatten)]
    pub common: Common3,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub start: Option<bool>,
}

/// `<String>`: its start value is a `<Start value="…"/>` child.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StringVar {
    #[serde(flatten)]
    pub common: Common3,
    #[serde(rename = "Start", skip_serializing_if = "Option::is_none")]
    pub start: Option<StartValue>,
}

/// `<Start value="…"/>`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StartValue {
    #[serde(rename = "@value")]
    pub value: String,
}

/// `<Enumeration>` (Int64-valued).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnumerationVar {
    #[serde(flatten)]
    pub common: Common3,
    #[serde(rename = "@declaredType")]
    pub declared_type: String,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub start: Option<i64>,
}

/// `<ModelStructure>`: the outputs, then the initial unknowns.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelStructure3 {
    #[serde(rename = "Output")]
    pub outputs: Vec<Unknown3>,
    #[serde(rename = "InitialUnknown")]
    pub initial_unknowns: Vec<Unknown3>,
}

/// An `<Output>` or `<InitialUnknown>`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Unknown3 {
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    pub dependencies: Option<String>,
}

/// The 3.0 value reference of `v`, or why it has none.
fn reference_of(v: &Variable) -> Result<u32, XmlError> {
    value_reference(v.kind.base_type(), v.vr).ok_or_else(|| {
        XmlError::Write(format!(
            "{}: value reference {} is beyond FMI 3.0's blocks of 2^{BLOCK_BITS}",
            v.name, v.vr
        ))
    })
}

fn variable(v: &Variable) -> Result<Variable3, XmlError> {
    let common = Common3 {
        name: v.name.clone(),
        value_reference: reference_of(v)?,
        description: (!v.description.is_empty()).then(|| v.description.clone()),
        causality: v.causality,
        variability: v.variability,
        initial: v.initial,
    };
    Ok(match &v.kind {
        Kind::Real {
            start,
            min,
            max,
            unit,
            display_unit,
        } => Variable3::Float64(Float64Var {
            common,
            unit: unit.clone(),
            display_unit: display_unit.clone(),
            min: *min,
            max: *max,
            start: *start,
        }),
        Kind::Integer { start, min, max } => Variable3::Int32(IntVar {
            common,
            min: *min,
            max: *max,
            start: *start,
        }),
        Kind::Boolean { start } => Variable3::Boolean(BooleanVar {
            common,
            start: *start,
        }),
        Kind::String { start } => Variable3::String(StringVar {
            common,
            start: start.clone().map(|value| StartValue { value }),
        }),
        Kind::Enumeration {
            declared_type,
            start,
        } => Variable3::Enumeration(EnumerationVar {
            common,
            declared_type: declared_type.clone(),
            start: start.map(i64::from),
        }),
    })
}

/// The FMI 3.0 modelDescription of `info`, stamped with `generated_at`.
pub fn from_info3(info: &ModelInfo, generated_at: &str) -> Result<ModelDescription3, XmlError> {
    let independent = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Independent)
        .count();
    if independent != 1 {
        return Err(XmlError::Write(format!(
            "FMI 3.0 needs exactly one independent variable (time); the table has {independent}"
        )));
    }
    let variables = info
        .variables
        .iter()
        .map(variable)
        .collect::<Result<Vec<_>, _>>()?;
    // As in 2.0: outputs change only in fmi3DoStep, so at a communication point they depend on no
    // input (explicit empty dependencies); the initial unknowns are the outputs with initial
    // approx/calculated and the calculated parameters.
    let mut outputs = Vec::new();
    let mut initial_unknowns = Vec::new();
    for v in &info.variables {
        let vr = reference_of(v)?;
        if v.causality == Causality::Output {
            outputs.push(Unknown3 {
                value_reference: vr,
                dependencies: Some(String::new()),
            });
        }
        if matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) && matches!(v.initial, Some(Initial::Approx) | Some(Initial::Calculated))
        {
            initial_unknowns.push(Unknown3 {
                value_reference: vr,
                dependencies: None,
            });
        }
    }
    let two = super::from_info(info, generated_at);
    Ok(ModelDescription3 {
        fmi_version: "3.0".into(),
        model_name: info.model_name.clone(),
        instantiation_token: guid(info),
        description: info.description.clone(),
        author: info.author.clone(),
        version: info.version.clone(),
        generation_tool: info.generation_tool.clone(),
        generation_date_and_time: generated_at.to_string(),
        variable_naming_convention: "structured".into(),
        co_simulation: CoSimulation3 {
            model_identifier: info.model_identifier.clone(),
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            can_handle_variable_communication_step_size: true,
            has_event_mode: false,
            provides_intermediate_update: false,
            might_return_early_from_do_step: false,
        },
        unit_definitions: two.unit_definitions,
        type_definitions: (!info.enumerations.is_empty()).then(|| TypeDefinitions3 {
            enumeration_types: info
                .enumerations
                .iter()
                .map(|e| EnumerationType3 {
                    name: e.name.clone(),
                    items: e
                        .items
                        .iter()
                        .map(|(n, v, d)| Item3 {
                            name: n.clone(),
                            value: i64::from(*v),
                            description: (!d.is_empty()).then(|| d.clone()),
                        })
                        .collect(),
                })
                .collect(),
        }),
        log_categories: two.log_categories.unwrap_or(LogCategories {
            categories: Vec::<CategoryXml>::new(),
        }),
        default_experiment: two.default_experiment.unwrap_or_default(),
        model_variables: ModelVariables3 { variables },
        model_structure: ModelStructure3 {
            outputs,
            initial_unknowns,
        },
    })
}

impl ModelDescription3 {
    /// Write as an indented XML document.
    pub fn to_xml(&self) -> Result<String, XmlError> {
        super::xml_document(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_unique_blocks_that_map_back() {
        for base in [
            BaseType::Real,
            BaseType::Integer,
            BaseType::Boolean,
            BaseType::String,
        ] {
            for vr in [0, 1, 77, (1 << BLOCK_BITS) - 1] {
                let three = value_reference(base, vr);
                assert_eq!(three.and_then(split_value_reference), Some((base, vr)));
            }
            assert_eq!(value_reference(base, 1 << BLOCK_BITS), None);
        }
        assert_ne!(
            value_reference(BaseType::Real, 5),
            value_reference(BaseType::Integer, 5)
        );
        assert_eq!(split_value_reference(4 << BLOCK_BITS), None);
    }
}

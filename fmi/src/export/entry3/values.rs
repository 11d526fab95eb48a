//! The typed getters and setters of FMI 3.0: each call checks that every 3.0 value reference names
//! a variable of its type (Float64 a Real, Int32 an Integer, Int64 an Enumeration, Boolean, String)
//! and that `nValues` equals `nValueReferences`, then hands the 2.0 references to the shared
//! instance. The types no variable has (Float32, Int8 … UInt64 but Int64, Binary) refuse any
//! reference. (FMI 3.0 §2.2.6, "Getting and Setting Variable Values".)
#![allow(
    non_snake_case,
    clippy::missing_safety_doc,
    clippy::too_many_arguments,
    missing_docs
)]

use std::borrow::Cow;

use super::with_instance;
use crate::export::guard::{c_str, slice, slice_mut, tri};
use crate::export::instance::{Instance, Value};
use crate::export::model::Model;
use crate::export::state_machine3::Function3;
use crate::model_description::v3::split_value_reference;
use crate::types::Status;
use crate::types3::*;
use crate::variables::{BaseType, Kind};

/// The 3.0 element type a variable of the table has.
fn type_name(kind: &Kind) -> &'static str {
    match kind {
        Kind::Real { .. } => "Float64",
        Kind::Integer { .. } => "Int32",
        Kind::Enumeration { .. } => "Enumeration (Int64)",
        Kind::Boolean { .. } => "Boolean",
        Kind::String { .. } => "String",
    }
}

/// The typed getters and setters this FMU's variables use.
#[derive(Clone, Copy, PartialEq)]
enum Access {
    Float64,
    Int32,
    Int64,
    Boolean,
    String,
    /// A type no variable has (Float32, Int8 … UInt64 but Int64, Binary).
    None,
}

impl Access {
    fn fits(self, kind: &Kind) -> bool {
        matches!(
            (self, kind),
            (Access::Float64, Kind::Real { .. })
                | (Access::Int32, Kind::Integer { .. })
                | (Access::Int64, Kind::Enumeration { .. })
                | (Access::Boolean, Kind::Boolean { .. })
                | (Access::String, Kind::String { .. })
        )
    }
}

/// The 2.0 references of the 3.0 references `vrs`, after checking that each names a variable that
/// `function` may access; `nValues` must equal `nValueReferences`, as every variable is a scalar.
fn references<'a, M: Model>(
    inst: &Instance<M>,
    vrs: &'a [u32],
    n_values: usize,
    access: Access,
    function: &str,
) -> Result<Cow<'a, [u32]>, Status> {
    if n_values != vrs.len() {
        return Err(inst.error(&format!(
            "{function}: nValues is {n_values} but nValueReferences is {}; every variable of this \
             FMU is a scalar, so they must be equal",
            vrs.len()
        )));
    }
    // Float64 references are their 2.0 ones: no copy when every one is a Float64 variable.
    if access == Access::Float64
        && vrs
            .iter()
            .all(|&vr| inst.variable_at(BaseType::Real, vr).is_some())
    {
        return Ok(Cow::Borrowed(vrs));
    }
    let mut low = Vec::with_capacity(vrs.len());
    for &vr in vrs {
        let variable = split_value_reference(vr)
            .and_then(|(base, two)| inst.variable_at(base, two).map(|v| (v, two)));
        match variable {
            Some((v, two)) if access.fits(&v.kind) => low.push(two),
            Some((v, _)) => {
                return Err(inst.error(&format!(
                    "{function}: value reference {vr} is {}, a {} variable",
                    v.name,
                    type_name(&v.kind)
                )));
            }
            None => {
                return Err(inst.error(&format!(
                    "{function}: value reference {vr} is no variable of this FMU"
                )));
            }
        }
    }
    Ok(Cow::Owned(low))
}

/// A getter of a type no variable of this FMU has: refused naming what the references are.
unsafe fn get_none<M: Model>(
    c: fmi3Instance,
    function: &str,
    vr: *const fmi3ValueReference,
    n: usize,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, Function3::GetValues, function, |inst| {
            let vrs = tri!(slice(inst, vr, n, "valueReferences", function));
            tri!(references(inst, vrs, n_values, Access::None, function));
            Status::Ok
        })
    }
}

/// A setter of a type no variable of this FMU has.
unsafe fn set_none<M: Model>(
    c: fmi3Instance,
    function: &str,
    vr: *const fmi3ValueReference,
    n: usize,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, Function3::SetValues, function, |inst| {
            let vrs = tri!(slice(inst, vr, n, "valueReferences", function));
            tri!(references(inst, vrs, n_values, Access::None, function));
            Status::Ok
        })
    }
}

macro_rules! absent_types {
    ($($get:ident, $set:ident: $t:ty;)*) => {$(
        pub unsafe fn $get<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            _values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            unsafe { get_none::<M>(c, stringify!($get), vr, n, nValues) }
        }
        pub unsafe fn $set<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            _values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            unsafe { set_none::<M>(c, stringify!($set), vr, n, nValues) }
        }
    )*};
}

absent_types! {
    fmi3GetFloat32, fmi3SetFloat32: fmi3Float32;
    fmi3GetInt8, fmi3SetInt8: fmi3Int8;
    fmi3GetUInt8, fmi3SetUInt8: fmi3UInt8;
    fmi3GetInt16, fmi3SetInt16: fmi3Int16;
    fmi3GetUInt16, fmi3SetUInt16: fmi3UInt16;
    fmi3GetUInt32, fmi3SetUInt32: fmi3UInt32;
    fmi3GetUInt64, fmi3SetUInt64: fmi3UInt64;
}

pub unsafe fn fmi3GetBinary<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    unsafe { get_none::<M>(c, "fmi3GetBinary", vr, n, nValues) }
}

pub unsafe fn fmi3SetBinary<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    unsafe { set_none::<M>(c, "fmi3SetBinary", vr, n, nValues) }
}

pub unsafe fn fmi3GetFloat64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetFloat64";
    unsafe {
        with_instance::<M>(c, Function3::GetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "valueReferences", F));
            let vrs = tri!(references(inst, vrs, nValues, Access::Float64, F));
            let out = tri!(slice_mut(inst, values, n, "values", F));
            inst.get_real(&vrs, out)
        })
    }
}

pub unsafe fn fmi3GetInt32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetInt32";
    unsafe {
        with_instance::<M>(c, Function3::GetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "valueReferences", F));
            let vrs = tri!(references(inst, vrs, nValues, Access::Int32, F));
            let out = tri!(slice_mut(inst, values, n, "values", F));
            inst.get_integer(&vrs, out)
        })
    }
}

/// Int64: this FMU's Enumerations (FMI 3.0 enumerations are Int64-valued).
pub unsafe fn fmi3GetInt64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetInt64";
    unsafe {
        with_instance::<M>(c, Function3::GetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "valueReferences", F));
            let vrs = tri!(references(inst, vrs, nValues, Access::Int64, F));
            let out = tri!(slice_mut(inst, values, n, "values", F));
            let mut narrow = vec![0; n];
            let status = inst.get_integer(&vrs, &mut narrow);
            for (o, v) in out.iter_mut().zip(narrow) {
                *o = i64::from(v);
            }
            status
        })
    }
}

pub unsafe fn fmi3GetBoolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetBoolean";
    unsafe {
        with_instance::<M>(c, Function3::GetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "valueReferences", F));
            let vrs = tri!(references(inst, vrs, nValues, Access::Boolean, F));
            let out = tri!(slice_mut(inst, values, n, "values", F));
            let mut bools = vec![false; n];
            let status = inst.get_boolean(&vrs, &mut bools);
            for (o, v) in out.iter_mut().zip(bools) {
                *o = fmi3Boolean::from(v);
            }
            status
        })
    }
}

pub unsafe fn fmi3GetString<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetString";
    unsafe {
        with_instance::<M>(c, Function3::GetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "valueReferences", F));
            let vrs = tri!(references(inst, vrs, nValues, Access::String, F));
            let out = tri!(slice_mut(inst, values, n, "values", F));
            let ptrs = tri!(inst.get_string(&vrs));
            out.copy_from_slice(&ptrs);
            Status::Ok
        })
    }
}

/// Check the references, turn the C values into [`Value`]s and set them (all or none).
unsafe fn set<'v, M: Model, T: Copy>(
    c: fmi3Instance,
    function: &str,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const T,
    n_values: usize,
    access: Access,
    base: BaseType,
    convert: impl Fn(&Instance<M>, usize, T) -> Result<Value<'v>, Status>,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, Function3::SetValues, function, |inst| {
            let vrs = tri!(slice(inst, vr, n, "valueReferences", function));
            let vrs = tri!(references(inst, vrs, n_values, access, function));
            let raw = tri!(slice(inst, values, n, "values", function));
            let mut converted = Vec::with_capacity(n);
            for (i, &x) in raw.iter().enumerate() {
                converted.push(tri!(convert(inst, i, x)));
            }
            inst.set_values(base, &vrs, &converted)
        })
    }
}

pub unsafe fn fmi3SetFloat64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let real = |_: &Instance<M>, _, x| Ok(Value::Real(x));
    let (f, a, b) = ("fmi3SetFloat64", Access::Float64, BaseType::Real);
    unsafe { set::<M, f64>(c, f, vr, n, values, nValues, a, b, real) }
}

pub unsafe fn fmi3SetInt32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    let int = |_: &Instance<M>, _, x| Ok(Value::Integer(x));
    let (f, a, b) = ("fmi3SetInt32", Access::Int32, BaseType::Integer);
    unsafe { set::<M, i32>(c, f, vr, n, values, nValues, a, b, int) }
}

/// Int64: this FMU's Enumerations; a value beyond every item's range is refused here.
pub unsafe fn fmi3SetInt64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetInt64";
    let int = |inst: &Instance<M>, i: usize, x: i64| match i32::try_from(x) {
        Ok(x) => Ok(Value::Integer(x)),
        Err(_) => Err(inst.error(&format!(
            "{F}: values[{i}] = {x} is no item of the enumeration (every item is a 32-bit integer)"
        ))),
    };
    let (a, b) = (Access::Int64, BaseType::Integer);
    unsafe { set::<M, i64>(c, F, vr, n, values, nValues, a, b, int) }
}

pub unsafe fn fmi3SetBoolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    let boolean = |_: &Instance<M>, _, x: u8| Ok(Value::Boolean(x != 0));
    let (f, a, b) = ("fmi3SetBoolean", Access::Boolean, BaseType::Boolean);
    unsafe { set::<M, u8>(c, f, vr, n, values, nValues, a, b, boolean) }
}

pub unsafe fn fmi3SetString<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetString";
    let string = |inst: &Instance<M>, i: usize, p: fmi3String| {
        // SAFETY: the importer's NUL-terminated string, NULL-checked; it outlives the call, and the
        // setter copies it.
        match unsafe { c_str(p) } {
            Some(s) => Ok(Value::String(s)),
            None => Err(inst.error(&format!("{F}: values[{i}] is NULL or not UTF-8"))),
        }
    };
    let (a, b) = (Access::String, BaseType::String);
    unsafe { set::<M, fmi3String>(c, F, vr, n, values, nValues, a, b, string) }
}

//! The GUID: a hash of the interface (every variable's attributes, the units and types, the model
//! identity and version), so it changes exactly when the interface changes and is the same on every
//! build platform. Also the checksum used by serialized FMU states.

use crate::variables::{Kind, ModelInfo};

/// 64-bit FNV-1a of `bytes` starting from `seed` (not cryptographic: it only has to detect change).
pub fn fnv1a64(seed: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(seed, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// The GUID of a model, formatted `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid(info: &ModelInfo) -> String {
    let mut text = format!(
        "{}|{}|{}|{:?}|{:?}|",
        info.model_name, info.model_identifier, info.version, info.units, info.enumerations
    );
    for v in &info.variables {
        // Exact bit patterns of the floats, so that a changed default changes the GUID.
        let kind = match &v.kind {
            Kind::Real {
                start,
                min,
                max,
                unit,
                display_unit,
            } => format!(
                "R{:?}{:?}{:?}{unit:?}{display_unit:?}",
                start.map(f64::to_bits),
                min.map(f64::to_bits),
                max.map(f64::to_bits)
            ),
            other => format!("{other:?}"),
        };
        text.push_str(&format!(
            "{}#{}#{:?}#{:?}#{:?}#{kind}#{}\n",
            v.name, v.vr, v.causality, v.variability, v.initial, v.description
        ));
    }
    let a = fnv1a64(FNV_OFFSET, text.as_bytes());
    let b = fnv1a64(a ^ 0x9e37_79b9_7f4a_7c15, text.as_bytes());
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// Checksum of a serialized payload.
pub fn checksum(bytes: &[u8]) -> u64 {
    fnv1a64(FNV_OFFSET, bytes)
}

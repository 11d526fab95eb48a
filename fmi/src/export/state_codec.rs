//! The byte format of `fmi2SerializeFMUstate`: a versioned header bound to the FMU's GUID, the payload
//! length and a checksum, then the state as JSON (plain values, no pointers, so a state can be restored
//! in another process). Decoding checks every field and reports the first mismatch; garbage bytes give
//! an error, never undefined behaviour.

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::guid::checksum;

const MAGIC: &[u8; 8] = b"FMI2STAT";
/// Version of this layout; bump it when the header changes.
pub const FORMAT_VERSION: u32 = 1;

/// Encode `state` for the FMU with `guid`.
pub fn encode<S: Serialize>(guid: &str, state: &S) -> Result<Vec<u8>, String> {
    let payload = serde_json::to_vec(state)
        .map_err(|e| format!("the FMU state cannot be serialized: {e}"))?;
    let mut out = Vec::with_capacity(payload.len() + 64);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&checksum(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

/// Decode bytes made by [`encode`] for the FMU with `guid`.
pub fn decode<S: DeserializeOwned>(guid: &str, bytes: &[u8]) -> Result<S, String> {
    let mut rest = bytes;
    let mut take = |n: usize, what: &str| -> Result<&[u8], String> {
        if rest.len() < n {
            return Err(format!(
                "serialized FMU state is truncated: {} bytes, ends inside the {what}",
                bytes.len()
            ));
        }
        let (head, tail) = rest.split_at(n);
        rest = tail;
        Ok(head)
    };
    if take(8, "header")? != MAGIC {
        return Err("these bytes are not a serialized FMU state of this FMU (bad magic)".into());
    }
    let version = u32::from_le_bytes(array(take(4, "version")?));
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {version}, this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let guid_len = u32::from_le_bytes(array(take(4, "GUID length")?)) as usize;
    if guid_len > 256 {
        return Err(format!(
            "serialized FMU state declares a {guid_len}-byte GUID"
        ));
    }
    let stored_guid = take(guid_len, "GUID")?;
    if stored_guid != guid.as_bytes() {
        return Err(format!(
            "serialized FMU state belongs to FMU {}, not to this FMU {guid}",
            String::from_utf8_lossy(stored_guid)
        ));
    }
    let len = u64::from_le_bytes(array(take(8, "payload length")?));
    let sum = u64::from_le_bytes(array(take(8, "checksum")?));
    let payload_len = usize::try_from(len).map_err(|_| "payload length overflows".to_string())?;
    let payload = take(payload_len, "payload")?;
    if !rest.is_empty() {
        return Err(format!(
            "serialized FMU state has {} trailing bytes",
            rest.len()
        ));
    }
    if checksum(payload) != sum {
        return Err("serialized FMU state is corrupt (checksum mismatch)".into());
    }
    serde_json::from_slice(payload).map_err(|e| format!("serialized FMU state is invalid: {e}"))
}

fn array<const N: usize>(s: &[u8]) -> [u8; N] {
    let mut a = [0u8; N];
    a.copy_from_slice(&s[..N]);
    a
}

#[cfg(test)]
mod tests {
    use super::{decode, encode};

    #[test]
    fn round_trip_and_every_corruption_is_caught() {
        let state = (1.5f64, vec![0.1f64, 1e-300, -7.25], "x".to_string());
        let bytes = encode("{g}", &state).unwrap_or_default();
        let back: (f64, Vec<f64>, String) = decode("{g}", &bytes).unwrap_or_default();
        assert_eq!(back, state);
        assert!(decode::<(f64, Vec<f64>, String)>("{other}", &bytes).is_err());
        for i in 0..bytes.len() {
            let mut bad = bytes.clone();
            bad[i] ^= 0x5a;
            assert!(
                decode::<(f64, Vec<f64>, String)>("{g}", &bad).is_err(),
                "flip at {i}"
            );
        }
        for n in 0..bytes.len() {
            assert!(decode::<(f64, Vec<f64>, String)>("{g}", &bytes[..n]).is_err());
        }
    }
}

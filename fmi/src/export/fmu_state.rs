//! The bodies the FMU-state functions of both standards share (FMI 2.0 §2.1.8, FMI 3.0 §2.2.10),
//! after the state check; `f` names the calling function in messages.

use std::ffi::c_void;

use crate::export::guard::{slice, slice_mut, tri};
use crate::export::instance::{Instance, Snapshot};
use crate::export::model::Model;
use crate::types::Status;

/// The six FMU-state entry points of one standard, each the state check of its `with_instance`
/// (the function's state-machine entry) and then this module's body: 2.0 and 3.0 differ only in
/// the names, the C types and those entries. Expanded in `entry.rs` and `entry3/mod.rs`.
macro_rules! fmu_state_entry_points {
    (
        $instance:ty, $state:ty, $byte:ty, $status:ty;
        $get:ident: $on_get:expr,
        $set:ident: $on_set:expr,
        $free:ident: $on_free:expr,
        $size:ident: $on_size:expr,
        $serialize:ident: $on_serialize:expr,
        $deserialize:ident: $on_deserialize:expr $(,)?
    ) => {
        pub unsafe fn $get<M: Model>(c: $instance, state: *mut $state) -> $status {
            const F: &str = stringify!($get);
            unsafe { with_instance::<M>(c, $on_get, F, |inst| fmu_state::get(inst, state, F)) }
        }

        pub unsafe fn $set<M: Model>(c: $instance, state: $state) -> $status {
            const F: &str = stringify!($set);
            unsafe { with_instance::<M>(c, $on_set, F, |inst| inst.set_state(state.cast())) }
        }

        pub unsafe fn $free<M: Model>(c: $instance, state: *mut $state) -> $status {
            const F: &str = stringify!($free);
            unsafe { with_instance::<M>(c, $on_free, F, |inst| fmu_state::free(inst, state, F)) }
        }

        pub unsafe fn $size<M: Model>(c: $instance, state: $state, size: *mut usize) -> $status {
            const F: &str = stringify!($size);
            unsafe {
                with_instance::<M>(c, $on_size, F, |inst| fmu_state::size(inst, state, size, F))
            }
        }

        pub unsafe fn $serialize<M: Model>(
            c: $instance,
            state: $state,
            buffer: *mut $byte,
            size: usize,
        ) -> $status {
            const F: &str = stringify!($serialize);
            unsafe {
                with_instance::<M>(c, $on_serialize, F, |inst| {
                    fmu_state::serialize(inst, state, buffer.cast(), size, F)
                })
            }
        }

        pub unsafe fn $deserialize<M: Model>(
            c: $instance,
            buffer: *const $byte,
            size: usize,
            state: *mut $state,
        ) -> $status {
            const F: &str = stringify!($deserialize);
            unsafe {
                with_instance::<M>(c, $on_deserialize, F, |inst| {
                    fmu_state::deserialize(inst, buffer.cast(), size, state, F)
                })
            }
        }
    };
}
pub(crate) use fmu_state_entry_points;

/// The parameter's name as the standard of `inst` spells it.
fn word(inst: &Instance<impl Model>) -> &'static str {
    if inst.logger.is_fmi3() {
        "FMUState"
    } else {
        "FMUstate"
    }
}

/// `fmi2GetFMUstate` / `fmi3GetFMUState`.
pub unsafe fn get<M: Model>(inst: &mut Instance<M>, state: *mut *mut c_void, f: &str) -> Status {
    if state.is_null() {
        return inst.error(&format!("{f}: {} is NULL", word(inst)));
    }
    // SAFETY: non-NULL, the importer's pointer to its state slot.
    match inst.get_state(unsafe { *state }.cast::<Snapshot<M>>()) {
        Ok(p) => {
            // SAFETY: as above.
            unsafe { *state = p.cast::<c_void>() };
            Status::Ok
        }
        Err(s) => s,
    }
}

/// `fmi2FreeFMUstate` / `fmi3FreeFMUState`.
pub unsafe fn free<M: Model>(inst: &mut Instance<M>, state: *mut *mut c_void, f: &str) -> Status {
    if state.is_null() {
        return inst.error(&format!("{f}: {} is NULL", word(inst)));
    }
    // SAFETY: non-NULL, the importer's pointer to its state slot.
    let status = inst.free_state(unsafe { *state }.cast());
    if status == Status::Ok {
        // SAFETY: as above.
        unsafe { *state = std::ptr::null_mut() };
    }
    status
}

/// `fmi2SerializedFMUstateSize` / `fmi3SerializedFMUStateSize`.
pub unsafe fn size<M: Model>(
    inst: &mut Instance<M>,
    state: *mut c_void,
    size: *mut usize,
    f: &str,
) -> Status {
    if size.is_null() {
        return inst.error(&format!("{f}: size is NULL"));
    }
    let bytes = tri!(inst.serialize_state(state.cast()));
    // SAFETY: non-NULL, the importer's size slot.
    unsafe { *size = bytes.len() };
    Status::Ok
}

/// `fmi2SerializeFMUstate` / `fmi3SerializeFMUState`.
pub unsafe fn serialize<M: Model>(
    inst: &mut Instance<M>,
    state: *mut c_void,
    buffer: *mut u8,
    size: usize,
    f: &str,
) -> Status {
    let bytes = tri!(inst.serialize_state(state.cast()));
    if size < bytes.len() {
        return inst.error(&format!(
            "{f}: buffer of {size} bytes is smaller than the {} bytes {} gave",
            bytes.len(),
            inst.c_name("SerializedFMUstateSize")
        ));
    }
    // SAFETY: the importer promises `size` writable bytes, at least `bytes.len()`.
    let out = tri!(unsafe { slice_mut(inst, buffer, bytes.len(), "serializedState", f) });
    out.copy_from_slice(&bytes);
    Status::Ok
}

/// `fmi2DeSerializeFMUstate` / `fmi3DeserializeFMUState`.
pub unsafe fn deserialize<M: Model>(
    inst: &mut Instance<M>,
    buffer: *const u8,
    size: usize,
    state: *mut *mut c_void,
    f: &str,
) -> Status {
    if state.is_null() {
        return inst.error(&format!("{f}: {} is NULL", word(inst)));
    }
    // SAFETY: the importer promises `size` readable bytes.
    let bytes = tri!(unsafe { slice(inst, buffer, size, "serializedState", f) });
    match inst.deserialize_state(bytes) {
        Ok(p) => {
            // SAFETY: non-NULL, the importer's pointer to its state slot.
            unsafe { *state = p.cast::<c_void>() };
            Status::Ok
        }
        Err(s) => s,
    }
}

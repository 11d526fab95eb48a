//! One FMU instance: the model, its variable store, the state machine, logging and FMU states. Every
//! `fmi2*` entry point lands in a method here after the raw-pointer checks of `entry`; methods return
//! the status and log the reason of anything but `fmi2OK`.

use std::ffi::CString;
use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::export::logging::{Category, Logger, to_c_string};
use crate::export::model::{Model, StepFailure, Store};
use crate::export::state_codec;
use crate::export::state_machine::{Function, State};
use crate::export::state_machine3::{Function3, state_name};
use crate::types::Status;
use crate::variables::{BaseType, Causality, Kind, ModelInfo, SetPhase, Variable};

/// Marks a live instance, so that a stale or foreign pointer is detected in most cases.
pub const INSTANCE_MAGIC: u64 = 0x4b50_4d49_4e53_5431;

/// Everything an FMU state must capture: restoring it reproduces the rest of the run bit for bit.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
    model: M,
    store: Store,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    terminated: bool,
    fsm: State,
}

/// A value passed to a setter, before it is checked.
pub enum Value<'a> {
    /// fmi2SetReal
    Real(f64),
    /// fmi2SetInteger
    Integer(i32),
    /// fmi2SetBoolean
    Boolean(bool),
    /// fmi2SetString
    String(&'a str),
}

/// The finest relative tolerance an importer may ask for: a double carries 1e-16 relative, and over
/// the 10⁵–10⁶ steps of a run the rounding reaches about 1e-12, so an integrator asked for less
/// spends its step budget on rounding noise (a tolerance of 1e-300 ran 10⁶ steps and then failed).
pub const FINEST_TOLERANCE: f64 = 1e-12;

/// An FMU instance wrapping model `M`.
pub struct Instance<M: Model> {
    /// [`INSTANCE_MAGIC`] while alive.
    pub magic: u64,
    info: ModelInfo,
    guid: String,
    /// Logger with the copied callbacks.
    pub logger: Logger,
    resource_dir: Option<PathBuf>,
    /// Current state of the state machine.
    pub fsm: State,
    snap: Snapshot<M>,
    /// Inputs or `initial=exact` values were set in Initialization Mode since outputs were computed.
    init_stale: bool,
    owned_states: Vec<*mut Snapshot<M>>,
    returned_strings: Vec<CString>,
    real_vars: Vec<usize>,
    integer_vars: Vec<usize>,
    boolean_vars: Vec<usize>,
    string_vars: Vec<usize>,
    time_vr: Option<usize>,
}

// SAFETY: the raw pointers in `owned_states` are Boxes owned by this instance alone.
unsafe impl<M: Model> Send for Instance<M> {}

impl<M: Model> Instance<M> {
    /// A new instance (the `fmi2Instantiate` checks have already passed).
    pub fn new(
        info: ModelInfo,
        guid: String,
        logger: Logger,
        resource_dir: Option<PathBuf>,
    ) -> Self {
        let index = |b: BaseType| -> Vec<usize> {
            info.variables
                .iter()
                .enumerate()
                .filter(|(_, v)| v.kind.base_type() == b)
                .map(|(i, _)| i)
                .collect()
        };
        let real_vars = index(BaseType::Real);
        let integer_vars = index(BaseType::Integer);
        let boolean_vars = index(BaseType::Boolean);
        let string_vars = index(BaseType::String);
        let time_vr = info
            .variables_of(BaseType::Real)
            .find(|v| v.causality == Causality::Independent)
            .map(|v| v.vr as usize);
        let snap = Self::fresh(&info);
        Instance {
            magic: INSTANCE_MAGIC,
            info,
            guid,
            logger,
            resource_dir,
            fsm: State::Instantiated,
            snap,
            init_stale: true,
            owned_states: Vec::new(),
            returned_strings: Vec::new(),
            real_vars,
            integer_vars,
            boolean_vars,
            string_vars,
            time_vr,
        }
    }

    fn fresh(info: &ModelInfo) -> Snapshot<M> {
        Snapshot {
            model: M::new(),
            store: Store::from_start_values(info),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            terminated: false,
            fsm: State::Instantiated,
        }
    }

    /// Directory of the unpacked `resources/` folder, if the importer gave a usable URI.
    pub fn resource_dir(&self) -> Option<&PathBuf> {
        self.resource_dir.as_ref()
    }

    /// Log an error and return `fmi2Error`.
    pub fn error(&self, message: &str) -> Status {
        self.logger.log(Status::Error, Category::Error, message);
        Status::Error
    }

    /// Log a debug message about a call (category `logAll`).
    pub fn trace(&self, message: impl FnOnce() -> String) {
        if self.logger.enabled(Category::All) {
            self.logger.log(Status::Ok, Category::All, &message());
        }
    }

    /// The C name of `function` in this instance's standard: "DoStep" is `fmi2DoStep` or
    /// `fmi3DoStep`; the 2.0 names whose 3.0 spelling differs are mapped.
    pub fn c_name(&self, function: &str) -> String {
        if !self.logger.is_fmi3() {
            return format!("fmi2{function}");
        }
        let three = match function {
            "SetupExperiment" => "EnterInitializationMode",
            "GetFMUstate" => "GetFMUState",
            "SetFMUstate" => "SetFMUState",
            "FreeFMUstate" => "FreeFMUState",
            "DeSerializeFMUstate" => "DeserializeFMUState",
            "SerializedFMUstateSize" => "SerializedFMUStateSize",
            other => other,
        };
        format!("fmi3{three}")
    }

    /// The current state as this instance's standard names it ("state stepComplete" in 2.0,
    /// "Step Mode" in 3.0), for messages.
    pub fn state_label(&self) -> String {
        if self.logger.is_fmi3() {
            state_name(self.fsm).to_string()
        } else {
            format!("state {}", self.fsm.name())
        }
    }

    /// The §4.2.4 check: is `function` legal now? Logs "illegal call sequence" when not.
    pub fn check_state(&self, function: Function, name: &str) -> Result<(), Status> {
        if function.allowed_in(self.fsm) {
            Ok(())
        } else {
            Err(self.error(&format!(
                "illegal call sequence: {name} is not allowed in state {}",
                self.fsm.name()
            )))
        }
    }

    /// The FMI 3.0 check (§4.2, as [`Function3`] tabulates it): is `function` legal now? Logs
    /// "illegal call sequence" with the 3.0 name of the state when not.
    pub fn check_state3(&self, function: Function3, name: &str) -> Result<(), Status> {
        if function.allowed_in(self.fsm) {
            return Ok(());
        }
        let why = function
            .never_reason()
            .map_or(String::new(), |r| format!(" ({r})"));
        Err(self.error(&format!(
            "illegal call sequence: {name} is not allowed in {}{why}",
            state_name(self.fsm)
        )))
    }

    /// The variable of base type `base` and (2.0) value reference `vr`, if there is one.
    pub fn variable_at(&self, base: BaseType, vr: u32) -> Option<&Variable> {
        let table = match base {
            BaseType::Real => &self.real_vars,
            BaseType::Integer => &self.integer_vars,
            BaseType::Boolean => &self.boolean_vars,
            BaseType::String => &self.string_vars,
        };
        table.get(vr as usize).map(|&i| &self.info.variables[i])
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.error(&format!("{}: {e}", self.c_name("SetDebugLogging"))),
        }
    }

    /// `fmi2SetupExperiment` (in 3.0, `fmi3EnterInitializationMode`'s experiment).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        if let Some(tol) = tolerance {
            if !(FINEST_TOLERANCE..1.0).contains(&tol) {
                return self.error(&format!(
                    "{}: tolerance {tol:e} must be a number in [{FINEST_TOLERANCE:e}, 1): a \
                     relative tolerance finer than that is below what double precision carries \
                     through the steps of a run",
                    self.c_name("SetupExperiment")
                ));
            }
        }
        if !start.is_finite() {
            return self.error(&format!(
                "{}: startTime {start} is not finite",
                self.c_name("SetupExperiment")
            ));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return self.error(&format!(
                    "{}: stopTime {stop} is before startTime {start} or not finite",
                    self.c_name("SetupExperiment")
                ));
            }
        }
        self.snap.start_time = start;
        self.snap.time = start;
        self.snap.last_successful_time = start;
        self.snap.stop_time = stop;
        self.snap.store.tolerance = tolerance;
        self.write_time();
        Status::Ok
    }

    fn write_time(&mut self) {
        if let Some(vr) = self.time_vr {
            self.snap.store.real[vr] = self.snap.time;
        }
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Status {
        self.fsm = State::InitializationMode;
        self.init_stale = true;
        Status::Ok
    }

    fn compute_initial(&mut self) -> Status {
        let start = self.snap.start_time;
        match self.snap.model.initialize(&mut self.snap.store, start) {
            Ok(()) => {
                self.init_stale = false;
                Status::Ok
            }
            Err(e) => self.error(&format!("initialization failed: {e}")),
        }
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Status {
        let status = self.compute_initial();
        if status == Status::Ok {
            self.fsm = State::StepComplete;
        }
        status
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Status {
        self.fsm = State::Terminated;
        Status::Ok
    }

    /// `fmi2Reset`: back to the state right after instantiation (start values, default experiment).
    /// FMU states obtained before stay valid.
    pub fn reset(&mut self) -> Status {
        self.snap = Self::fresh(&self.info);
        self.fsm = State::Instantiated;
        self.init_stale = true;
        Status::Ok
    }

    fn variable(&self, base: BaseType, vr: u32) -> Result<&Variable, Status> {
        let table = match base {
            BaseType::Real => &self.real_vars,
            BaseType::Integer => &self.integer_vars,
            BaseType::Boolean => &self.boolean_vars,
            BaseType::String => &self.string_vars,
        };
        match self.variable_at(base, vr) {
            Some(v) => Ok(v),
            None => Err(self.error(&format!(
                "unknown value reference {vr} for type {} (this FMU has {} {} variables)",
                base.name(),
                table.len(),
                base.name()
            ))),
        }
    }

    fn refresh_for_get(&mut self) -> Status {
        if self.fsm == State::InitializationMode && self.init_stale {
            self.compute_initial()
        } else {
            Status::Ok
        }
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        let status = self.refresh_for_get();
        if status != Status::Ok {
            return status;
        }
        // Reads need only the bounds check (every value reference below the count is a variable).
        let values = &self.snap.store.real;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            match values.get(*vr as usize) {
                Some(v) => *slot = *v,
                None => {
                    return self
                        .variable(BaseType::Real, *vr)
                        .err()
                        .unwrap_or(Status::Error);
                }
            }
        }
        Status::Ok
    }

    /// `fmi2GetInteger` (also Enumerations).
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        let status = self.refresh_for_get();
        if status != Status::Ok {
            return status;
        }
        // Reads need only the bounds check (every value reference below the count is a variable).
        let values = &self.snap.store.integer;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            match values.get(*vr as usize) {
                Some(v) => *slot = *v,
                None => {
                    return self
                        .variable(BaseType::Integer, *vr)
                        .err()
                        .unwrap_or(Status::Error);
                }
            }
        }
        Status::Ok
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        let status = self.refresh_for_get();
        if status != Status::Ok {
            return status;
        }
        // Reads need only the bounds check (every value reference below the count is a variable).
        let values = &self.snap.store.boolean;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            match values.get(*vr as usize) {
                Some(v) => *slot = *v,
                None => {
                    return self
                        .variable(BaseType::Boolean, *vr)
                        .err()
                        .unwrap_or(Status::Error);
                }
            }
        }
        Status::Ok
    }

    /// `fmi2GetString`: the returned pointers stay valid until the next `fmi2GetString` call.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const std::ffi::c_char>, Status> {
        let status = self.refresh_for_get();
        if status != Status::Ok {
            return Err(status);
        }
        let mut strings = Vec::with_capacity(vrs.len());
        for vr in vrs {
            self.variable(BaseType::String, *vr)?;
            strings.push(to_c_string(&self.snap.store.string[*vr as usize]));
        }
        self.returned_strings = strings;
        Ok(self.returned_strings.iter().map(|s| s.as_ptr()).collect())
    }

    fn set_phase(&self) -> SetPhase {
        match self.fsm {
            State::Instantiated => SetPhase::Instantiated,
            State::InitializationMode => SetPhase::Initialization,
            _ => SetPhase::StepComplete,
        }
    }

    fn check_value(&self, v: &Variable, value: &Value<'_>) -> Result<(), String> {
        match (&v.kind, value) {
            (Kind::Real { min, max, unit, .. }, Value::Real(x)) => {
                let unit = unit.as_deref().unwrap_or("");
                if !x.is_finite() {
                    return Err(format!("{}: {x} is not a finite number", v.name));
                }
                if let Some(lo) = min {
                    if x < lo {
                        return Err(format!(
                            "{}: {x} {unit} is below its minimum {lo} {unit}",
                            v.name
                        ));
                    }
                }
                if let Some(hi) = max {
                    if x > hi {
                        return Err(format!(
                            "{}: {x} {unit} is above its maximum {hi} {unit}",
                            v.name
                        ));
                    }
                }
                Ok(())
            }
            (Kind::Integer { min, max, .. }, Value::Integer(x)) => {
                if min.is_some_and(|lo| *x < lo) || max.is_some_and(|hi| *x > hi) {
                    return Err(format!(
                        "{}: {x} is outside its range [{}, {}]",
                        v.name,
                        min.map_or("-inf".into(), |m| m.to_string()),
                        max.map_or("inf".into(), |m| m.to_string())
                    ));
                }
                Ok(())
            }
            (Kind::Enumeration { declared_type, .. }, Value::Integer(x)) => {
                let items = self
                    .info
                    .enumerations
                    .iter()
                    .find(|e| &e.name == declared_type)
                    .map(|e| e.items.clone())
                    .unwrap_or_default();
                if items.iter().any(|(_, val, _)| val == x) {
                    Ok(())
                } else {
                    let list: Vec<String> = items
                        .iter()
                        .map(|(n, val, _)| format!("{val}={n}"))
                        .collect();
                    Err(format!(
                        "{}: {x} is not an item of {declared_type} ({})",
                        v.name,
                        list.join(", ")
                    ))
                }
            }
            (Kind::Boolean { .. }, Value::Boolean(_)) | (Kind::String { .. }, Value::String(_)) => {
                Ok(())
            }
            _ => Err(format!("{}: wrong type for this variable", v.name)),
        }
    }

    /// `fmi2Set*`: checks every value first (settable now? right type? finite? in range?) and applies
    /// them only if all pass, so a rejected call changes nothing.
    pub fn set_values(&mut self, base: BaseType, vrs: &[u32], values: &[Value<'_>]) -> Status {
        let phase = self.set_phase();
        let mut touches_parameter = false;
        for (vr, value) in vrs.iter().zip(values) {
            let v = match self.variable(base, *vr) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if !v.settable(phase) {
                return self.error(&format!(
                    "{} (causality {:?}, variability {:?}) cannot be set in {}",
                    v.name,
                    v.causality,
                    v.variability,
                    self.state_label()
                ));
            }
            if let Err(e) = self.check_value(v, value) {
                return self.error(&e);
            }
            touches_parameter |= v.causality == Causality::Parameter;
        }
        let store = &mut self.snap.store;
        for (vr, value) in vrs.iter().zip(values) {
            let i = *vr as usize;
            match value {
                Value::Real(x) => store.real[i] = *x,
                Value::Integer(x) => store.integer[i] = *x,
                Value::Boolean(x) => store.boolean[i] = *x,
                Value::String(x) => store.string[i] = (*x).to_string(),
            }
        }
        if touches_parameter {
            store.parameters_changed = true;
        }
        if self.fsm == State::InitializationMode {
            self.init_stale = true;
        }
        Status::Ok
    }

    /// `fmi2DoStep`: integrate from the master's `t` to `t + h` exactly.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if !(h > 0.0 && h.is_finite()) {
            return self.error(&format!(
                "{}: communicationStepSize {h} must be a positive finite number",
                self.c_name("DoStep")
            ));
        }
        let now = self.snap.time;
        // Follow the master's clock; tolerate its rounding, reject a real mismatch.
        if !t.is_finite() || (t - now).abs() > 1e-9 * now.abs().max(1.0) {
            return self.error(&format!(
                "{}: currentCommunicationPoint {t} does not match the FMU time {now}",
                self.c_name("DoStep")
            ));
        }
        if let Some(stop) = self.snap.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return self.error(&format!(
                    "{}: step to {} goes beyond the stopTime {stop} given to {}",
                    self.c_name("DoStep"),
                    t + h,
                    self.c_name("SetupExperiment")
                ));
            }
        }
        self.trace(|| format!("{}(t = {t}, h = {h})", self.c_name("DoStep")));
        match self.snap.model.step(&mut self.snap.store, t, h) {
            Ok(()) => {
                self.snap.time = t + h;
                self.snap.last_successful_time = self.snap.time;
                self.write_time();
                Status::Ok
            }
            Err(StepFailure::Diverged { last_time, reason }) => {
                self.snap.time = last_time;
                self.snap.last_successful_time = last_time;
                self.snap.terminated = true;
                self.write_time();
                self.fsm = State::StepFailed;
                // Logged even with debug logging off: without it the user cannot learn why the run
                // stopped (FMI 2.0 §2.1.3 only says the message "should not" be shown).
                self.logger.emit(
                    Status::Discard,
                    Category::Discard,
                    &format!(
                        "{}: the model diverged at t = {last_time} s: {reason}",
                        self.c_name("DoStep")
                    ),
                );
                Status::Discard
            }
            Err(StepFailure::Error(e)) => {
                self.error(&format!("{} at t = {t}: {e}", self.c_name("DoStep")))
            }
        }
    }

    /// `fmi2GetRealStatus`.
    pub fn last_successful_time(&self) -> f64 {
        self.snap.last_successful_time
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`.
    pub fn terminated(&self) -> bool {
        self.snap.terminated
    }

    /// Whether `state` is one this instance handed out and has not freed.
    fn owns(&self, state: *mut Snapshot<M>) -> bool {
        self.owned_states.contains(&state)
    }

    /// `fmi2GetFMUstate`: a deep copy; reuses `*existing` when it is one of ours.
    // Dereferences `state` only once it is found among the live states this instance owns.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn get_state(&mut self, existing: *mut Snapshot<M>) -> Result<*mut Snapshot<M>, Status> {
        let mut snap = self.snap.clone();
        snap.fsm = self.fsm;
        if !existing.is_null() {
            if !self.owns(existing) {
                return Err(self.error(&format!(
                    "{}: *FMUstate is not NULL and not a state of this instance",
                    self.c_name("GetFMUstate")
                )));
            }
            // SAFETY: `existing` is a live Box owned by this instance.
            unsafe { *existing = snap };
            return Ok(existing);
        }
        let ptr = Box::into_raw(Box::new(snap));
        self.owned_states.push(ptr);
        Ok(ptr)
    }

    /// `fmi2SetFMUstate`.
    // Dereferences `state` only once it is found among the live states this instance owns.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&mut self, state: *mut Snapshot<M>) -> Status {
        if !self.owns(state) {
            return self.error(&format!(
                "{}: the FMUstate is not a live state of this instance",
                self.c_name("SetFMUstate")
            ));
        }
        // SAFETY: owned live Box.
        let snap = unsafe { (*state).clone() };
        self.fsm = snap.fsm;
        self.snap = snap;
        self.init_stale = true;
        Status::Ok
    }

    /// `fmi2FreeFMUstate`.
    // Dereferences `state` only once it is found among the live states this instance owns.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn free_state(&mut self, state: *mut Snapshot<M>) -> Status {
        if state.is_null() {
            return Status::Ok;
        }
        match self.owned_states.iter().position(|&p| p == state) {
            Some(i) => {
                self.owned_states.swap_remove(i);
                // SAFETY: created by Box::into_raw in this instance and removed from the list.
                drop(unsafe { Box::from_raw(state) });
                Status::Ok
            }
            None => self.error(&format!(
                "{}: the FMUstate is not a live state of this instance",
                self.c_name("FreeFMUstate")
            )),
        }
    }

    /// `fmi2SerializeFMUstate` bytes of `state`.
    // Dereferences `state` only once it is found among the live states this instance owns.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize_state(&self, state: *mut Snapshot<M>) -> Result<Vec<u8>, Status> {
        if !self.owns(state) {
            return Err(
                self.error("the FMUstate to serialize is not a live state of this instance")
            );
        }
        // SAFETY: owned live Box.
        let snap = unsafe { &*state };
        state_codec::encode(&self.guid, snap).map_err(|e| self.error(&e))
    }

    /// `fmi2DeSerializeFMUstate`: checks the bytes and that they fit this model's variable table.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<*mut Snapshot<M>, Status> {
        let snap: Snapshot<M> = state_codec::decode(&self.guid, bytes)
            .map_err(|e| self.error(&format!("{}: {e}", self.c_name("DeSerializeFMUstate"))))?;
        let s = &snap.store;
        if s.real.len() != self.real_vars.len()
            || s.integer.len() != self.integer_vars.len()
            || s.boolean.len() != self.boolean_vars.len()
            || s.string.len() != self.string_vars.len()
        {
            return Err(self.error(&format!(
                "{}: the state does not match the variable table",
                self.c_name("DeSerializeFMUstate")
            )));
        }
        let ptr = Box::into_raw(Box::new(snap));
        self.owned_states.push(ptr);
        Ok(ptr)
    }

    /// The instance's GUID.
    pub fn guid(&self) -> &str {
        &self.guid
    }
}

impl<M: Model> Drop for Instance<M> {
    fn drop(&mut self) {
        self.magic = 0;
        for ptr in self.owned_states.drain(..) {
            // SAFETY: every pointer in the list is a live Box owned by this instance.
            drop(unsafe { Box::from_raw(ptr) });
        }
    }
}

//! The 34 functions of the FMI 2.0 common and Co-Simulation API with C linkage. Each converts
//! its pointers, catches any panic (which then poisons the instance and returns fmi2Error) and
//! hands over to `Instance`.
//!
//! # Safety
//!
//! The contract of every function that takes pointers is the FMI 2.0 standard's: `c` is NULL or
//! a component returned by `fmi2Instantiate` of this library and not yet freed, used by one
//! thread at a time; a string is NULL or NUL-terminated; an array of `n` elements is NULL (for
//! n > 0, refused) or valid for n reads (or writes, for outputs); an FMU state is NULL or one
//! this library returned and the master did not free. Under that contract no function reads or
//! writes out of bounds, and a NULL where a value is needed is refused with fmi2Error.

#![allow(non_snake_case)]

use super::calls::{Call, State};
use super::fmu_state::SavedState;
use super::instance::Instance;
use super::logger::Logger;
use super::types::*;
use crate::component::Component;
use crate::interface::ValueType;
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

/// The gear-train file inside the FMU's resources folder.
pub const TRAIN_FILE: &str = "train.toml";

fn panic_text(payload: Box<dyn std::any::Any + Send>) -> String {
    payload.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| payload.downcast_ref::<String>().cloned()).unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` on the instance behind `c`; NULL is an error, a panic poisons the instance. Any
/// call that returns fmi2Error leaves the instance in the error state (FMI 2.0.4 sec. 2.1.3:
/// "the simulation cannot be continued with this FMU instance"), whatever state it was in:
/// from there Get*, fmi2Terminate, fmi2Reset, fmi2FreeInstance and fmi2SetFMUstate go on.
///
/// # Safety
/// `c` is NULL or a live component of this library, used by one thread at a time.
unsafe fn with_instance(c: Fmi2Component, f: impl FnOnce(&mut Instance) -> Fmi2Status) -> Fmi2Status {
    if c.is_null() {
        return Fmi2Status::Error;
    }
    // SAFETY: the caller's contract: a live component of this library, not shared.
    let instance = unsafe { &mut *(c as *mut Instance) };
    match catch_unwind(AssertUnwindSafe(|| f(instance))) {
        Ok(Fmi2Status::Error) => {
            instance.state = State::Error;
            Fmi2Status::Error
        }
        Ok(status) => status,
        Err(payload) => {
            instance.state = State::Error;
            instance.error(&format!("internal error (the instance is now unusable until fmi2Reset): {}", panic_text(payload)))
        }
    }
}

/// # Safety
/// `p` is NULL or a NUL-terminated string.
unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        Some(CStr::from_ptr(p).to_string_lossy().into_owned())
    }
}

/// # Safety
/// `p` is NULL or points to `n` readable elements when `n > 0`.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

/// # Safety
/// `p` is NULL or points to `n` writable elements when `n > 0`.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok().and_then(|h| u8::from_str_radix(h, 16).ok());
            if let Some(b) = hex {
                out.push(b);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The folder of a resource URI: `file:///p`, `file:/p`, `file://localhost/p`, percent-encoded;
/// on Windows `file:///C:/p` is `C:/p` and `file://server/share/p` the UNC path `//server/share/p`.
pub fn resource_folder(uri: &str) -> Result<PathBuf, String> {
    uri_path(uri, cfg!(windows)).map(PathBuf::from)
}

/// The path of a file URI, for Windows (`windows`) or for Unix (RFC 8089).
pub fn uri_path(uri: &str, windows: bool) -> Result<String, String> {
    let rest = uri
        .strip_prefix("file://localhost/")
        .map(|r| format!("/{r}"))
        .or_else(|| uri.strip_prefix("file:///").map(|r| format!("/{r}")))
        .or_else(|| uri.strip_prefix("file:/").map(|r| format!("/{r}")))
        .ok_or_else(|| format!("fmuResourceLocation '{uri}' is not a file URI (file:///...)"))?;
    let path = percent_decode(&rest);
    let drive = |p: &str| p.len() >= 3 && p.as_bytes()[0] == b'/' && p.as_bytes()[1].is_ascii_alphabetic() && p.as_bytes()[2] == b':';
    Ok(if windows && drive(&path) { path[1..].to_string() } else { path })
}

/// The component of the gear-train file in the FMU's resources.
fn load_component(resource_location: Option<String>) -> Result<Component, String> {
    let uri = resource_location.ok_or("fmuResourceLocation is NULL: the gear-train file of the FMU cannot be found")?;
    let path = resource_folder(&uri)?.join(TRAIN_FILE);
    Component::from_file(&path).map_err(|e| e.to_string())
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> Fmi2String {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> Fmi2String {
    c"2.0".as_ptr()
}

/// # Safety
/// The module's contract for `instance_name`, `fmu_guid`, `fmu_resource_location`, `functions`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let callbacks = functions.as_ref();
        let name = text(instance_name);
        let logger = Logger::new(name.as_deref().unwrap_or(""), callbacks, logging_on != FMI2_FALSE);
        let Some(_) = name else {
            logger.error("fmi2Instantiate: instanceName is NULL");
            return std::ptr::null_mut();
        };
        if fmu_type != FMI2_CO_SIMULATION {
            logger
                .error(&format!("fmi2Instantiate: fmuType {fmu_type} refused: this FMU supports Co-Simulation (fmi2CoSimulation = {FMI2_CO_SIMULATION}) only"));
            return std::ptr::null_mut();
        }
        let component = match load_component(text(fmu_resource_location)) {
            Ok(component) => component,
            Err(e) => {
                logger.error(&format!("fmi2Instantiate: {e}"));
                return std::ptr::null_mut();
            }
        };
        let instance = Instance::new(logger, component);
        match text(fmu_guid) {
            Some(g) if g == instance.guid => {}
            given => {
                instance.error(&format!(
                    "fmi2Instantiate: GUID {given:?} does not match this model's {} (modelDescription.xml and resources/{TRAIN_FILE} come from different builds)",
                    instance.guid
                ));
                return std::ptr::null_mut();
            }
        }
        instance.event("instantiated");
        Box::into_raw(Box::new(instance)) as Fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// The module's contract for `c`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if !c.is_null() {
        let _ = catch_unwind(|| drop(Box::from_raw(c as *mut Instance)));
    }
}

/// # Safety
/// The module's contract for `c`, `categories`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(c: Fmi2Component, logging_on: Fmi2Boolean, n: usize, categories: *const Fmi2String) -> Fmi2Status {
    with_instance(c, |inst| {
        let Some(list) = slice(categories, n) else { return inst.error("fmi2SetDebugLogging: categories is NULL") };
        let mut names = Vec::with_capacity(n);
        for &p in list {
            match text(p) {
                Some(s) => names.push(s),
                None => return inst.error("fmi2SetDebugLogging: a category is NULL"),
            }
        }
        inst.set_debug_logging(logging_on != FMI2_FALSE, &names)
    })
}

/// # Safety
/// The module's contract for `c`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    with_instance(c, |inst| {
        inst.setup_experiment((tolerance_defined != FMI2_FALSE).then_some(tolerance), start_time, (stop_time_defined != FMI2_FALSE).then_some(stop_time))
    })
}

/// # Safety
/// The module's contract for `c`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, |inst| inst.enter_initialization_mode())
}

/// # Safety
/// The module's contract for `c`.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, |inst| inst.exit_initialization_mode())
}

/// # Safety
/// The module's contract for `c`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, |inst| inst.terminate())
}

/// # Safety
/// The module's contract for `c`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, |inst| inst.reset())
}

/// # Safety
/// The module's contract for `c`, `vr`, `value`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, value: *mut Fmi2Real) -> Fmi2Status {
    with_instance(c, |inst| match (slice(vr, n), slice_mut(value, n)) {
        (Some(vrs), Some(values)) => inst.get("fmi2GetReal", ValueType::Real, vrs, &mut |i, v| values[i] = v),
        _ => inst.error("fmi2GetReal: vr or value is NULL"),
    })
}

/// # Safety
/// The module's contract for `c`, `vr`, `value`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, value: *mut Fmi2Integer) -> Fmi2Status {
    with_instance(c, |inst| match (slice(vr, n), slice_mut(value, n)) {
        (Some(vrs), Some(values)) => inst.get("fmi2GetInteger", ValueType::Integer, vrs, &mut |i, v| values[i] = v as Fmi2Integer),
        _ => inst.error("fmi2GetInteger: vr or value is NULL"),
    })
}

/// This model has no Boolean or String variables: every value reference is unknown.
///
/// # Safety
/// `vr` is NULL or points to n value references.
unsafe fn no_variables_of_type(inst: &Instance, call: &str, n: usize, vr: *const Fmi2ValueReference) -> Fmi2Status {
    if n == 0 {
        return Fmi2Status::Ok;
    }
    // SAFETY: n > 0 and vr, when not NULL, points to n value references.
    let first = if vr.is_null() { None } else { Some(unsafe { *vr }) };
    inst.error(&format!("{call}: unknown value reference {first:?}: this model has no variables of that type"))
}

/// # Safety
/// The module's contract for `c`, `vr` (unused: `_value`).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, _value: *mut Fmi2Boolean) -> Fmi2Status {
    with_instance(c, |inst| unsafe { no_variables_of_type(inst, "fmi2GetBoolean", n, vr) })
}

/// # Safety
/// The module's contract for `c`, `vr` (unused: `_value`).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, _value: *mut Fmi2String) -> Fmi2Status {
    with_instance(c, |inst| unsafe { no_variables_of_type(inst, "fmi2GetString", n, vr) })
}

/// # Safety
/// The module's contract for `c`, `vr`, `value`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, value: *const Fmi2Real) -> Fmi2Status {
    with_instance(c, |inst| match (slice(vr, n), slice(value, n)) {
        (Some(vrs), Some(values)) => inst.set("fmi2SetReal", ValueType::Real, vrs, &|i| values[i]),
        _ => inst.error("fmi2SetReal: vr or value is NULL"),
    })
}

/// # Safety
/// The module's contract for `c`, `vr`, `value`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, value: *const Fmi2Integer) -> Fmi2Status {
    with_instance(c, |inst| match (slice(vr, n), slice(value, n)) {
        (Some(vrs), Some(values)) => inst.set("fmi2SetInteger", ValueType::Integer, vrs, &|i| values[i] as f64),
        _ => inst.error("fmi2SetInteger: vr or value is NULL"),
    })
}

/// # Safety
/// The module's contract for `c`, `vr` (unused: `_value`).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, _value: *const Fmi2Boolean) -> Fmi2Status {
    with_instance(c, |inst| unsafe { no_variables_of_type(inst, "fmi2SetBoolean", n, vr) })
}

/// # Safety
/// The module's contract for `c`, `vr` (unused: `_value`).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, _value: *const Fmi2String) -> Fmi2Status {
    with_instance(c, |inst| unsafe { no_variables_of_type(inst, "fmi2SetString", n, vr) })
}

/// # Safety
/// `c` as `with_instance` takes it.
unsafe fn unsupported(c: Fmi2Component, call: &str) -> Fmi2Status {
    with_instance(c, |inst| inst.error(&format!("{call} is not supported by this FMU (see the capability flags of modelDescription.xml)")))
}

/// # Safety
/// The module's contract for `c`, `state`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with_instance(c, |inst| {
        if let Err(status) = inst.require(Call::FmuState, "fmi2GetFMUstate") {
            return status;
        }
        if state.is_null() {
            return inst.error("fmi2GetFMUstate: FMUstate is NULL");
        }
        let saved = inst.save();
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(saved)) as Fmi2FmuState;
        } else {
            // A state the master got from this FMU before: overwrite it in place.
            *((*state) as *mut SavedState) = saved;
        }
        Fmi2Status::Ok
    })
}

/// # Safety
/// The module's contract for `c`, `state`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    with_instance(c, |inst| {
        if let Err(status) = inst.require(Call::FmuState, "fmi2SetFMUstate") {
            return status;
        }
        if state.is_null() {
            return inst.error("fmi2SetFMUstate: FMUstate is NULL");
        }
        let saved = &*(state as *const SavedState);
        inst.restore(saved);
        Fmi2Status::Ok
    })
}

/// # Safety
/// The module's contract for `c`, `state`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with_instance(c, |inst| {
        if let Err(status) = inst.require(Call::FmuState, "fmi2FreeFMUstate") {
            return status;
        }
        if !state.is_null() && !(*state).is_null() {
            drop(Box::from_raw((*state) as *mut SavedState));
            *state = std::ptr::null_mut();
        }
        Fmi2Status::Ok
    })
}

/// # Safety
/// The module's contract for `c`, `state`, `size`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: Fmi2Component, state: Fmi2FmuState, size: *mut usize) -> Fmi2Status {
    with_instance(c, |inst| {
        if let Err(status) = inst.require(Call::FmuState, "fmi2SerializedFMUstateSize") {
            return status;
        }
        if state.is_null() || size.is_null() {
            return inst.error("fmi2SerializedFMUstateSize: FMUstate or size is NULL");
        }
        *size = inst.serialize(&*(state as *const SavedState)).len();
        Fmi2Status::Ok
    })
}

/// # Safety
/// The module's contract for `c`, `state`, `bytes`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(c: Fmi2Component, state: Fmi2FmuState, bytes: *mut Fmi2Byte, size: usize) -> Fmi2Status {
    with_instance(c, |inst| {
        if let Err(status) = inst.require(Call::FmuState, "fmi2SerializeFMUstate") {
            return status;
        }
        if state.is_null() || bytes.is_null() {
            return inst.error("fmi2SerializeFMUstate: FMUstate or serializedState is NULL");
        }
        let data = inst.serialize(&*(state as *const SavedState));
        if data.len() != size {
            return inst.error(&format!("fmi2SerializeFMUstate: size {size} given, the state takes {} bytes (fmi2SerializedFMUstateSize)", data.len()));
        }
        std::ptr::copy_nonoverlapping(data.as_ptr(), bytes as *mut u8, size);
        Fmi2Status::Ok
    })
}

/// # Safety
/// The module's contract for `c`, `bytes`, `state`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: Fmi2Component, bytes: *const Fmi2Byte, size: usize, state: *mut Fmi2FmuState) -> Fmi2Status {
    with_instance(c, |inst| {
        if let Err(status) = inst.require(Call::FmuState, "fmi2DeSerializeFMUstate") {
            return status;
        }
        if state.is_null() {
            return inst.error("fmi2DeSerializeFMUstate: FMUstate is NULL");
        }
        let Some(data) = slice(bytes as *const u8, size) else {
            return inst.error("fmi2DeSerializeFMUstate: serializedState is NULL");
        };
        match inst.deserialize(data) {
            Ok(saved) => {
                if (*state).is_null() {
                    *state = Box::into_raw(Box::new(saved)) as Fmi2FmuState;
                } else {
                    *((*state) as *mut SavedState) = saved;
                }
                Fmi2Status::Ok
            }
            Err(e) => inst.error(&format!("fmi2DeSerializeFMUstate: {e}")),
        }
    })
}

/// # Safety
/// The module's contract for `c` (unused: `_unknown`, `_known`, `_dv_known`, `_dv_unknown`).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _unknown: *const Fmi2ValueReference,
    _n_unknown: usize,
    _known: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    unsupported(c, "fmi2GetDirectionalDerivative")
}

/// # Safety
/// The module's contract for `c`, `vr`, `order`, `value`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    order: *const Fmi2Integer,
    value: *const Fmi2Real,
) -> Fmi2Status {
    with_instance(c, |inst| match (slice(vr, n), slice(order, n), slice(value, n)) {
        (Some(vrs), Some(orders), Some(values)) => inst.set_input_derivatives(vrs, orders, values),
        _ => inst.error("fmi2SetRealInputDerivatives: vr, order or value is NULL"),
    })
}

/// # Safety
/// The module's contract for `c`, `vr`, `order`, `value`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    order: *const Fmi2Integer,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance(c, |inst| match (slice(vr, n), slice(order, n), slice_mut(value, n)) {
        (Some(vrs), Some(orders), Some(values)) => inst.get_output_derivatives(vrs, orders, &mut |i, v| values[i] = v),
        _ => inst.error("fmi2GetRealOutputDerivatives: vr, order or value is NULL"),
    })
}

/// # Safety
/// The module's contract for `c`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    with_instance(c, |inst| inst.do_step(current_communication_point, communication_step_size))
}

/// # Safety
/// The module's contract for `c`.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, |inst| inst.error("fmi2CancelStep: fmi2DoStep never returns fmi2Pending here, so there is no step to cancel"))
}

/// A status this slave cannot give: fmi2Discard, as FMI 2.0.4 sec. 4.2.3 asks ("If a status is
/// required which cannot be retrieved by the slave it returns fmi2Discard"), with the reason
/// logged; the instance's state is unchanged.
fn no_such_status(inst: &Instance, call: &str, kind: c_int, what: &str) -> Fmi2Status {
    if let Err(status) = inst.require(Call::GetStatus, call) {
        return status;
    }
    let pending = if kind == FMI2_PENDING_STATUS || kind == FMI2_DO_STEP_STATUS { " (fmi2DoStep never returns fmi2Pending here)" } else { "" };
    inst.logger.discard(&format!("{call}: status kind {kind} has no {what} value{pending}"))
}

/// # Safety
/// The module's contract for `c` (unused: `_value`).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: Fmi2Component, kind: c_int, _value: *mut Fmi2Status) -> Fmi2Status {
    with_instance(c, |inst| no_such_status(inst, "fmi2GetStatus", kind, "fmi2Status"))
}

/// # Safety
/// The module's contract for `c`, `value`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Real) -> Fmi2Status {
    with_instance(c, |inst| {
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return no_such_status(inst, "fmi2GetRealStatus", kind, "real (fmi2LastSuccessfulTime is 2)");
        }
        if let Err(status) = inst.require(Call::GetStatus, "fmi2GetRealStatus") {
            return status;
        }
        if value.is_null() {
            return inst.error("fmi2GetRealStatus: value is NULL");
        }
        *value = inst.last_successful_time();
        Fmi2Status::Ok
    })
}

/// # Safety
/// The module's contract for `c` (unused: `_value`).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: Fmi2Component, kind: c_int, _value: *mut Fmi2Integer) -> Fmi2Status {
    with_instance(c, |inst| no_such_status(inst, "fmi2GetIntegerStatus", kind, "integer"))
}

/// # Safety
/// The module's contract for `c`, `value`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Boolean) -> Fmi2Status {
    with_instance(c, |inst| {
        if kind != FMI2_TERMINATED {
            return no_such_status(inst, "fmi2GetBooleanStatus", kind, "boolean (fmi2Terminated is 3)");
        }
        if let Err(status) = inst.require(Call::GetStatus, "fmi2GetBooleanStatus") {
            return status;
        }
        if value.is_null() {
            return inst.error("fmi2GetBooleanStatus: value is NULL");
        }
        *value = if inst.wants_to_terminate() { FMI2_TRUE } else { FMI2_FALSE };
        Fmi2Status::Ok
    })
}

/// # Safety
/// The module's contract for `c` (unused: `_value`).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(c: Fmi2Component, kind: c_int, _value: *mut Fmi2String) -> Fmi2Status {
    with_instance(c, |inst| no_such_status(inst, "fmi2GetStringStatus", kind, "string"))
}

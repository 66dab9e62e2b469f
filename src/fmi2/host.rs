//! A master in this process: the exported FMI functions called as a C master calls them, on an
//! FMU unpacked as far as its binary needs (`resources/train.toml`). The tests of the C ABI,
//! the bench and the memory check drive the FMU through it; the FMU itself does not use it.

use super::exports::*;
use super::types::*;
use crate::component::Component;
use crate::interface::{ValueType, Variable};
use crate::model::Model;
use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// The log messages of one instance, reached through the componentEnvironment pointer.
#[derive(Default)]
pub struct Log {
    /// Each message as a formatting master shows it, with its status.
    pub messages: Mutex<Vec<(Fmi2Status, String)>>,
    /// Each message's format as the FMU passed it.
    pub formats: Mutex<Vec<String>>,
    pub count: AtomicUsize,
}

impl Log {
    /// The last message logged with fmi2Error or fmi2Discard.
    pub fn last_refusal(&self) -> String {
        let messages = self.messages.lock().expect("not poisoned");
        messages.iter().rev().find(|(s, _)| matches!(s, Fmi2Status::Error | Fmi2Status::Discard)).map(|(_, m)| m.clone()).unwrap_or_default()
    }
}

/// The FMU's logger is variadic; this FMU calls it with the message as the format ('%'
/// doubled) and no variadic argument, which on x86-64 System V is passed exactly as to a
/// function of five fixed arguments (stable Rust cannot define variadic functions), so this
/// stand-in is x86-64 only; elsewhere the host gives no logger. It records the message as a
/// master that formats it would print it ('%%' and '##' undone), and the raw format in
/// `Log::formats`.
#[cfg(target_arch = "x86_64")]
unsafe extern "C" fn record(env: *mut c_void, _name: Fmi2String, status: Fmi2Status, _category: Fmi2String, format: *const c_char) {
    // SAFETY: the environment is the `Log` this host passed, the format a C string.
    let log = unsafe { &*(env as *const Log) };
    let format = unsafe { CStr::from_ptr(format) }.to_string_lossy().into_owned();
    log.messages.lock().expect("not poisoned").push((status, format.replace("%%", "%").replace("##", "#")));
    log.formats.lock().expect("not poisoned").push(format);
    log.count.fetch_add(1, Ordering::SeqCst);
}

#[cfg(target_arch = "x86_64")]
/// The host's logger, which records into the `Log` given as componentEnvironment.
pub fn logger() -> Fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(*mut c_void, Fmi2String, Fmi2Status, Fmi2String, *const c_char);
    // SAFETY: see `record`.
    Some(unsafe { std::mem::transmute::<Fixed, unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2String, Fmi2Status, Fmi2String, Fmi2String, ...)>(record) })
}

#[cfg(not(target_arch = "x86_64"))]
/// The host's logger, which records into the `Log` given as componentEnvironment.
pub fn logger() -> Fmi2CallbackLogger {
    None
}

/// A gear-train file unpacked as an FMU's resources, with the GUID and value references of
/// its modelDescription.xml.
pub struct Unpacked {
    pub resources: CString,
    pub guid: CString,
    pub vr: HashMap<String, u32>,
    /// The variable table, in value-reference order.
    pub variables: Vec<Variable>,
    folder: PathBuf,
}

impl Unpacked {
    /// The gear-train text `text` (named `name` in messages) in a temporary resources folder.
    pub fn new(name: &str, text: &str) -> Unpacked {
        // One folder per call: tests run on parallel threads.
        static CALLS: AtomicUsize = AtomicUsize::new(0);
        let call = CALLS.fetch_add(1, Ordering::SeqCst);
        let folder = std::env::temp_dir().join(format!("geartrain-host-{}-{name}-{call}", std::process::id()));
        std::fs::create_dir_all(folder.join("resources")).expect("a temporary folder");
        std::fs::write(folder.join("resources").join(TRAIN_FILE), text).expect("the train file");
        let component = Component::new(Model::from_toml(text, name).expect("a valid gear train")).expect("a gear train that assembles");
        Unpacked {
            resources: CString::new(format!("file://{}", folder.join("resources").display())).expect("no NUL"),
            guid: CString::new(component.guid()).expect("no NUL"),
            vr: component.variables().iter().enumerate().map(|(i, v)| (v.name.clone(), i as u32)).collect(),
            variables: component.variables().to_vec(),
            folder,
        }
    }

    pub fn preset(name: &str) -> Unpacked {
        Unpacked::new(name, crate::train::preset_text(name).expect("a preset"))
    }

    /// Every Real variable's value reference, ascending.
    pub fn reals(&self) -> Vec<u32> {
        (0..self.variables.len() as u32).filter(|&v| self.variables[v as usize].value_type == ValueType::Real).collect()
    }
}

impl Drop for Unpacked {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.folder);
    }
}

/// An instance of an unpacked FMU, freed when dropped.
pub struct Host<'a> {
    pub c: Fmi2Component,
    log: Option<&'a Log>,
    _callbacks: Box<Fmi2CallbackFunctions>,
}

impl<'a> Host<'a> {
    /// An instance whose log messages go to `log`; None: no logger at all.
    pub fn new(fmu: &Unpacked, log: Option<&'a Log>) -> Host<'a> {
        let callbacks = Box::new(Fmi2CallbackFunctions {
            logger: log.and(logger()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: log.map_or(std::ptr::null_mut(), |l| l as *const Log as *mut c_void),
        });
        let name = CString::new("host").expect("no NUL");
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, fmu.guid.as_ptr(), fmu.resources.as_ptr(), &*callbacks, 0, 0) };
        assert!(!c.is_null(), "instantiate: {:?}", log.map(|l| l.last_refusal()));
        Host { c, log, _callbacks: callbacks }
    }

    /// Setup at t = 0 and initialization.
    pub fn init(&self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(self.c), Fmi2Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(self.c), Fmi2Status::Ok, "{}", self.last_error());
        }
    }

    pub fn step(&self, t: f64, h: f64) -> Fmi2Status {
        // SAFETY: a live instance.
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    /// Steps from `from` to `to` at h; every step must return fmi2OK, as strict masters ask
    /// (advice such as a tooth force changing sign in a start transient goes to the logger).
    pub fn run(&self, from: f64, to: f64, h: f64) {
        let n = ((to - from) / h).round() as usize;
        for i in 0..n {
            let status = self.step(from + i as f64 * h, h);
            assert_eq!(status, Fmi2Status::Ok, "{}", self.last_error());
        }
    }

    pub fn get(&self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![0.0; vrs.len()];
        // SAFETY: a live instance and buffers of vrs.len() elements.
        assert_eq!(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) }, Fmi2Status::Ok, "{}", self.last_error());
        v
    }

    pub fn set(&self, vrs: &[u32], values: &[f64]) -> Fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: a live instance and buffers of vrs.len() elements.
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// The last refusal the instance logged.
    pub fn last_error(&self) -> String {
        self.log.map(Log::last_refusal).unwrap_or_default()
    }
}

impl Drop for Host<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance this host made, freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

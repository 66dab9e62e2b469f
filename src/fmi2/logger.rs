//! The master's logger: the log categories of modelDescription.xml, which of them are on, and
//! the call through the master's variadic C function.
//!
//! Categories: lifecycle events are debug messages, logged when fmi2Instantiate's loggingOn or
//! fmi2SetDebugLogging switches them on (by name, or all with no names or logAll). Advice about
//! the physics (logged with status fmi2Warning while the call returns fmi2OK: FMI 2.0.4 sec.
//! 2.1.5 lets the logger's status differ from the call's) and the messages that explain a status
//! other than fmi2OK (discard, error, fatal) are logged whatever loggingOn says, because the
//! master needs them, unless the master switches their category off by name. No category logs the single Set/Get calls: logAll gives the
//! lifecycle and the statuses, never a message per call.

use super::types::*;
use std::ffi::CString;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events,
    Advice,
    StatusDiscard,
    StatusError,
    StatusFatal,
    All,
}

/// The log categories declared in modelDescription.xml: (category, name, description).
pub const CATEGORIES: [(Category, &str, &str); 6] = [
    (Category::Events, "logEvents", "lifecycle and step events"),
    (
        Category::Advice,
        "logAdvice",
        "advice about the physics and the numbers (what real gears would not do, an unusual value, a tolerance taken within its range): logged as warnings, the call returns fmi2OK",
    ),
    (Category::StatusDiscard, "logStatusDiscard", "steps refused before they ran (fmi2Discard), with the reason"),
    (Category::StatusError, "logStatusError", "calls that returned fmi2Error, with the reason"),
    (Category::StatusFatal, "logStatusFatal", "calls that returned fmi2Fatal"),
    (Category::All, "logAll", "everything"),
];

/// The master's logger with the instance name and the categories switched on.
pub struct Logger {
    name: CString,
    callback: Fmi2CallbackLogger,
    environment: Fmi2ComponentEnvironment,
    /// Debug categories on, per CATEGORIES.
    on: [bool; CATEGORIES.len()],
    /// Status categories the master switched off by name, per CATEGORIES.
    muted: [bool; CATEGORIES.len()],
}

impl Logger {
    pub fn new(name: &str, callbacks: Option<&Fmi2CallbackFunctions>, logging_on: bool) -> Logger {
        Logger {
            name: CString::new(name.replace('\0', "")).expect("nul bytes removed"),
            callback: callbacks.and_then(|c| c.logger),
            environment: callbacks.map_or(std::ptr::null_mut(), |c| c.component_environment),
            on: [logging_on; CATEGORIES.len()],
            muted: [false; CATEGORIES.len()],
        }
    }

    /// Switches categories on or off: every category when `names` is empty or names logAll
    /// (FMI 2.0.4 sec. 2.1.5: with no categories loggingOn applies to all). A status category
    /// switched off by name (or with all of them by logAll) is muted; switched on, heard again;
    /// debug logging off for all with no names leaves the status messages on. An unknown name is
    /// returned, and nothing is switched.
    pub fn switch(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        let indices = names.iter().map(|n| CATEGORIES.iter().position(|(_, name, _)| name == n).ok_or_else(|| n.clone())).collect::<Result<Vec<_>, _>>()?;
        let all = CATEGORIES.len() - 1;
        if indices.is_empty() {
            self.on = [on; CATEGORIES.len()];
            if on {
                self.muted = [false; CATEGORIES.len()];
            }
        } else if indices.contains(&all) {
            self.on = [on; CATEGORIES.len()];
            self.muted = [!on; CATEGORIES.len()];
        }
        for i in indices {
            self.on[i] = on;
            self.muted[i] = !on;
        }
        Ok(())
    }

    /// Whether a message of this status and category reaches the master.
    fn heard(&self, status: Fmi2Status, index: usize) -> bool {
        let explains_status = matches!(status, Fmi2Status::Warning | Fmi2Status::Discard | Fmi2Status::Error | Fmi2Status::Fatal);
        if explains_status {
            !self.muted[index]
        } else {
            self.on[index] || self.on[CATEGORIES.len() - 1]
        }
    }

    /// Sends one message through the master's logger, in the master's environment. The message
    /// is the format itself with each '%' doubled (printf) and each '#' doubled (FMI 2.0.4 sec.
    /// 2.1.5: `#r12#` would name a variable), and no argument follows: a master that formats it
    /// shows the text as written, one that prints it as it comes shows it whole with '%%' and '##'.
    pub fn log(&self, status: Fmi2Status, category: Category, message: &str) {
        let Some(callback) = self.callback else { return };
        let index = CATEGORIES.iter().position(|(c, ..)| *c == category).expect("listed");
        if !self.heard(status, index) {
            return;
        }
        let category = CString::new(CATEGORIES[index].1).expect("static category names");
        let format = CString::new(message.replace('\0', " ").replace('%', "%%").replace('#', "##")).expect("nul bytes removed");
        // SAFETY: the master's logger, with a format that holds no conversion ("%%" only).
        unsafe { callback(self.environment, self.name.as_ptr(), status, category.as_ptr(), format.as_ptr()) };
    }

    pub fn error(&self, message: &str) -> Fmi2Status {
        self.log(Fmi2Status::Error, Category::StatusError, message);
        Fmi2Status::Error
    }

    pub fn discard(&self, message: &str) -> Fmi2Status {
        self.log(Fmi2Status::Discard, Category::StatusDiscard, message);
        Fmi2Status::Discard
    }
}

//! The master's logger: the log categories of modelDescription.xml, which of them are on, and
//! the call through the master's variadic C function.

use super::types::*;
use std::ffi::CString;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events,
    StatusWarning,
    StatusDiscard,
    StatusError,
    StatusFatal,
    All,
}

/// The log categories declared in modelDescription.xml: (category, name, description).
pub const CATEGORIES: [(Category, &str, &str); 6] = [
    (Category::Events, "logEvents", "lifecycle and step events"),
    (Category::StatusWarning, "logStatusWarning", "calls that returned fmi2Warning"),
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
    /// Categories on, per CATEGORIES; warnings and refusals are logged whatever the setting.
    on: [bool; CATEGORIES.len()],
}

impl Logger {
    pub fn new(name: &str, callbacks: Option<&Fmi2CallbackFunctions>, logging_on: bool) -> Logger {
        Logger {
            name: CString::new(name.replace('\0', "")).expect("nul bytes removed"),
            callback: callbacks.and_then(|c| c.logger),
            environment: callbacks.map_or(std::ptr::null_mut(), |c| c.component_environment),
            on: [logging_on; CATEGORIES.len()],
        }
    }

    /// Switches categories on or off; all of them when `names` is empty. An unknown name is
    /// returned.
    pub fn switch(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        if names.is_empty() {
            self.on = [on; CATEGORIES.len()];
            return Ok(());
        }
        for n in names {
            let i = CATEGORIES.iter().position(|(_, name, _)| name == n).ok_or_else(|| n.clone())?;
            self.on[i] = on;
        }
        Ok(())
    }

    /// Sends one message through the master's logger ("%s" format, the master's environment).
    pub fn log(&self, status: Fmi2Status, category: Category, message: &str) {
        let Some(callback) = self.callback else { return };
        let index = CATEGORIES.iter().position(|(c, ..)| *c == category).expect("listed");
        let always = matches!(status, Fmi2Status::Warning | Fmi2Status::Discard | Fmi2Status::Error | Fmi2Status::Fatal);
        if !(always || self.on[index] || self.on[CATEGORIES.len() - 1]) {
            return;
        }
        let category = CString::new(CATEGORIES[index].1).expect("static category names");
        let message = CString::new(message.replace('\0', " ")).expect("nul bytes removed");
        // SAFETY: the master's logger, called with a "%s" format and one C string argument.
        unsafe { callback(self.environment, self.name.as_ptr(), status, category.as_ptr(), c"%s".as_ptr(), message.as_ptr()) };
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

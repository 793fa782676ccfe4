//! The importer's `fmi3LogMessageCallback`. Errors are always reported (category
//! `logStatusError`), so every error status comes with its reason even when debug logging is
//! off; events (`logEvents`) only with debug logging on.

use std::ffi::{CString, c_char, c_void};

/// `fmi3LogMessageCallback`: (instanceEnvironment, status, category, message).
pub type LogMessage = unsafe extern "C" fn(
    env: *mut c_void,
    status: i32,
    category: *const c_char,
    msg: *const c_char,
);

/// Where an instance's messages go.
pub struct Logger {
    callback: Option<LogMessage>,
    env: *mut c_void,
    /// Debug logging (`loggingOn`, `fmi3SetDebugLogging`).
    pub debug: bool,
    /// The instance name, the start of every message.
    pub name: String,
}

impl Logger {
    /// A logger calling `callback` with `env`.
    pub fn new(callback: Option<LogMessage>, env: *mut c_void, debug: bool, name: String) -> Self {
        Self {
            callback,
            env,
            debug,
            name,
        }
    }

    fn send(&self, status: i32, category: &str, message: &str) {
        let Some(cb) = self.callback else { return };
        // NOTE: a NUL inside a message would cut it short in C; none of ours has one, and
        // an importer's instance name with one is replaced rather than dropped.
        let text = format!("{}: {message}", self.name).replace('\0', " ");
        let (Ok(cat), Ok(msg)) = (CString::new(category), CString::new(text)) else {
            return;
        };
        // SAFETY: the importer gave this callback and environment at instantiation for
        // exactly this use; both strings are NUL-terminated and live across the call.
        unsafe { cb(self.env, status, cat.as_ptr(), msg.as_ptr()) };
    }

    /// Reports an error (`fmi3Error`), whatever the debug setting.
    pub fn error(&self, message: &str) {
        self.send(3, "logStatusError", message);
    }

    /// Reports a fatal error (`fmi3Fatal`).
    pub fn fatal(&self, message: &str) {
        self.send(4, "logStatusError", message);
    }

    /// Reports an event, with debug logging on.
    pub fn event(&self, message: &str) {
        if self.debug {
            self.send(0, "logEvents", message);
        }
    }
}

//! Logging through the importer's callback.
//!
//! The message always travels as the argument of a `"%s"` format, never as the
//! format itself (a `%` in a file name must not become a printf directive).
//! Categories are those declared in modelDescription.xml. Errors and fatal
//! errors are always delivered: a user must learn why a call failed even with
//! debug logging off. Warnings and events go out only while debug logging is on
//! and their category is enabled (fmi2SetDebugLogging; `nCategories == 0`
//! means every category).

use std::ffi::CString;

use crate::fmi2::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};

/// The log categories every FMU of this project declares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Informative events: initialization, resets, state restores.
    Events,
    /// Non-fatal anomalies (e.g. a value clamped to an envelope).
    Warning,
    /// A call that failed; the instance needs Reset or a restored state.
    Error,
    /// The instance is unusable.
    Fatal,
}

impl Category {
    /// Every category, in the order of `<LogCategories>`.
    pub const ALL: [Category; 4] = [Category::Events, Category::Warning, Category::Error, Category::Fatal];

    /// The name declared in modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::Warning => "logStatusWarning",
            Category::Error => "logStatusError",
            Category::Fatal => "logStatusFatal",
        }
    }

    /// The description declared in modelDescription.xml.
    pub fn description(self) -> &'static str {
        match self {
            Category::Events => "Initialization, reset, FMU-state save and restore",
            Category::Warning => "Values clamped to an envelope and other recoverable anomalies",
            Category::Error => "Failed calls: the function, the variable and the fault (always logged)",
            Category::Fatal => "Internal failures that make the instance unusable (always logged)",
        }
    }

    /// The status a message of this category is logged with.
    pub fn status(self) -> fmi2Status {
        match self {
            Category::Events => fmi2Status::fmi2OK,
            Category::Warning => fmi2Status::fmi2Warning,
            Category::Error => fmi2Status::fmi2Error,
            Category::Fatal => fmi2Status::fmi2Fatal,
        }
    }

    /// Look a category up by its declared name.
    pub(crate) fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// The importer's logger plus the debug-logging switches of one instance.
#[derive(Clone)]
pub struct Logger {
    callback: Option<fmi2CallbackLogger>,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    enabled: [bool; 4],
}

// SAFETY: the environment pointer is only handed back to the importer's own
// logger; FMI forbids concurrent calls on one instance.
unsafe impl Send for Logger {}

impl Logger {
    /// A logger for `instance_name`; debug logging starts as `logging_on`, and
    /// so does every category: an importer that instantiates with logging off
    /// and then enables one category (fmi2SetDebugLogging with its name) gets
    /// that category alone, as in the standard's reference FMUs.
    pub fn new(
        callback: Option<fmi2CallbackLogger>,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            environment,
            instance_name: to_c_string(instance_name),
            logging_on,
            enabled: [logging_on; 4],
        }
    }

    /// A logger that drops everything (tests, tools).
    pub fn silent() -> Self {
        Logger::new(None, std::ptr::null_mut(), "", false)
    }

    /// fmi2SetDebugLogging: switch `categories` (all when empty) on or off.
    /// Returns the names that are not declared categories.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[String]) -> Vec<String> {
        let mut unknown = Vec::new();
        if categories.is_empty() {
            self.logging_on = logging_on;
            self.enabled = [true; 4];
            return unknown;
        }
        if logging_on {
            self.logging_on = true;
        }
        for name in categories {
            match Category::from_name(name) {
                Some(c) => self.enabled[c.index()] = logging_on,
                None => unknown.push(name.clone()),
            }
        }
        unknown
    }

    /// Would a message of `category` reach the importer?
    pub fn is_enabled(&self, category: Category) -> bool {
        match category {
            Category::Error | Category::Fatal => true,
            _ => self.logging_on && self.enabled[category.index()],
        }
    }

    /// Send `message` in `category`.
    pub fn log(&self, category: Category, message: &str) {
        if self.is_enabled(category) {
            self.send(category, message);
        }
    }

    /// Send `message` in `category` whatever the switches: the explanation
    /// of a status other than fmi2OK that a call returns (a warning the
    /// importer did not ask to see is still the reason for the status it
    /// got).
    pub fn log_for_status(&self, category: Category, message: &str) {
        self.send(category, message);
    }

    fn send(&self, category: Category, message: &str) {
        if let Some(callback) = self.callback {
            let text = to_c_string(message);
            let cat = to_c_string(category.name());
            // SAFETY: every pointer is a valid NUL-terminated string for the
            // duration of the call; the format consumes exactly one `char*`.
            unsafe {
                callback(
                    self.environment,
                    self.instance_name.as_ptr(),
                    category.status(),
                    cat.as_ptr(),
                    c"%s".as_ptr(),
                    text.as_ptr(),
                );
            }
        }
    }
}

/// A CString with interior NULs replaced (a message is never lost to them).
pub(crate) fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("NULs were replaced")
}

/// What a model may report while it runs (warnings and events).
pub trait ModelLog {
    /// A recoverable anomaly.
    fn warning(&mut self, message: &str);
    /// An informative event.
    fn event(&mut self, message: &str);
}

impl ModelLog for Logger {
    fn warning(&mut self, message: &str) {
        self.log(Category::Warning, message);
    }
    fn event(&mut self, message: &str) {
        self.log(Category::Events, message);
    }
}

/// Collects messages in memory (tests and tools that run a model directly).
#[derive(Debug, Default, Clone)]
pub struct MemoryLog {
    /// Every warning, in order.
    pub warnings: Vec<String>,
    /// Every event, in order.
    pub events: Vec<String>,
}

impl ModelLog for MemoryLog {
    fn warning(&mut self, message: &str) {
        self.warnings.push(message.to_owned());
    }
    fn event(&mut self, message: &str) {
        self.events.push(message.to_owned());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_always_pass_warnings_follow_the_switches() {
        let mut l = Logger::silent();
        assert!(l.is_enabled(Category::Error));
        assert!(l.is_enabled(Category::Fatal));
        assert!(!l.is_enabled(Category::Warning));
        assert!(l.set_debug_logging(true, &[]).is_empty());
        assert!(l.is_enabled(Category::Warning) && l.is_enabled(Category::Events));
        let unknown = l.set_debug_logging(false, &["logEvents".into(), "nonsense".into()]);
        assert_eq!(unknown, vec!["nonsense".to_string()]);
        assert!(!l.is_enabled(Category::Events));
        assert!(l.is_enabled(Category::Warning));
        l.set_debug_logging(false, &[]);
        assert!(!l.is_enabled(Category::Warning));
        assert!(l.is_enabled(Category::Error));
    }

    #[test]
    fn one_category_enabled_after_an_instantiation_with_logging_off_is_that_category_alone() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "i", false);
        assert!(l.set_debug_logging(true, &["logStatusWarning".into()]).is_empty());
        assert!(l.is_enabled(Category::Warning));
        assert!(!l.is_enabled(Category::Events), "events were not asked for");
        // instantiated with logging on, every category starts enabled
        let l = Logger::new(None, std::ptr::null_mut(), "i", true);
        assert!(l.is_enabled(Category::Warning) && l.is_enabled(Category::Events));
    }

    #[test]
    fn interior_nul_does_not_lose_the_message() {
        assert_eq!(to_c_string("a\0b").to_str().unwrap(), "a\\0b");
    }
}

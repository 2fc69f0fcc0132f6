//! Names of golden cases, checked so that they map to safe file paths.

/// Why a case name was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("bad golden name `{name}`: {why}")]
pub struct NameError {
    /// The name as given.
    pub name: String,
    /// What is wrong with it.
    pub why: &'static str,
}

/// A golden case name: `/`-separated segments of ASCII letters, digits, `_`,
/// `-` and `.`, no segment empty, `.` or `..`, and no `.png` ending (it is
/// added). So `NAME.png` and `NAME.new.png` always stay inside the golden folder.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct CaseName(String);

impl CaseName {
    /// Checks `name`.
    ///
    /// ```
    /// use gimbal::golden::CaseName;
    /// assert!(CaseName::new("euler/xyz_intrinsic").is_ok());
    /// assert!(CaseName::new("../escape").is_err());
    /// assert!(CaseName::new("shear.png").is_err());
    /// assert!(CaseName::new("").is_err());
    /// ```
    pub fn new(name: &str) -> Result<Self, NameError> {
        let refuse = |why| Err(NameError { name: name.to_string(), why });
        if name.is_empty() {
            return refuse("it is empty");
        }
        if name.to_ascii_lowercase().ends_with(".png") {
            return refuse("leave out the .png ending, it is added");
        }
        let allowed = |c: char| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.');
        for segment in name.split('/') {
            if segment.is_empty() || segment == "." || segment == ".." {
                return refuse("a path segment is empty, `.` or `..`");
            }
            if !segment.chars().all(allowed) {
                return refuse("use only ASCII letters, digits, `_`, `-`, `.` and `/`");
            }
        }
        Ok(Self(name.to_string()))
    }

    /// The name as text.
    pub fn as_str(&self) -> &str {
        &self.0
    }

    /// The golden's file path relative to the golden folder: `NAME.png`.
    pub fn file_name(&self) -> String {
        format!("{}.png", self.0)
    }

    /// Where a missing golden is written for review: `NAME.new.png`.
    pub fn new_file_name(&self) -> String {
        format!("{}.new.png", self.0)
    }
}

impl std::fmt::Display for CaseName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

//! Which cases a run touches: `GIMBAL_BLESS=shear_*,rotate_z` blesses these,
//! `gimbal golden run euler_*` renders these.

/// A list of case-name patterns: an exact name, or a prefix when the pattern
/// ends with `*` (`euler/*`). A name is selected when any pattern matches it.
///
/// ```
/// use gimbal::golden::NameFilter;
/// let filter = NameFilter::parse("euler/*, shear");
/// assert!(filter.selects("euler/xyz"));
/// assert!(filter.selects("shear"));
/// assert!(!filter.selects("shear_xy"));
/// assert!(NameFilter::parse(" , ").is_empty());
/// assert!(NameFilter::all().selects("anything"));
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct NameFilter {
    patterns: Vec<String>,
}

impl NameFilter {
    /// The filter that selects every name (one pattern, `*`).
    pub fn all() -> Self {
        Self { patterns: vec!["*".to_string()] }
    }

    /// The patterns of a comma-separated list; blanks around them and empty ones are dropped.
    pub fn parse(list: &str) -> Self {
        let patterns = list.split(',').map(str::trim).filter(|p| !p.is_empty()).map(String::from).collect();
        Self { patterns }
    }

    /// Whether no pattern was given (such a filter selects nothing).
    pub fn is_empty(&self) -> bool {
        self.patterns.is_empty()
    }

    /// The patterns, in the order given.
    pub fn patterns(&self) -> &[String] {
        &self.patterns
    }

    /// Whether any pattern matches `name`.
    pub fn selects(&self, name: &str) -> bool {
        self.patterns.iter().any(|pattern| match pattern.strip_suffix('*') {
            Some(prefix) => name.starts_with(prefix),
            None => name == pattern,
        })
    }
}

impl std::fmt::Display for NameFilter {
    /// The patterns as they are written: `euler/*,shear`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.patterns.join(","))
    }
}

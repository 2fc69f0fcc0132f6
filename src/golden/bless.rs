//! Blessing: writing goldens, and only on explicit request.
//!
//! A golden `NAME.png` is written only by [`bless`], which callers reach only
//! when the user asked: `GIMBAL_BLESS` for the test suite (see
//! [`BlessMode::from_env`]) or `gimbal golden bless`. A missing golden is
//! written as `NAME.new.png` beside where it belongs ([`write_new_golden`]),
//! for a person to review and rename; it never becomes `NAME.png` by itself.

use std::path::{Path, PathBuf};

use image::RgbaImage;

use super::filter::NameFilter;
use super::image_io::{WritePngError, write_png};
use super::name::CaseName;

/// The environment variable that asks the golden suite to bless.
pub const BLESS_VAR: &str = "GIMBAL_BLESS";

/// Which goldens a run may write.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum BlessMode {
    /// Write no golden (the default, and always when `GIMBAL_BLESS` is unset).
    #[default]
    Never,
    /// Bless every case that differs or is missing.
    All,
    /// Bless only the cases this filter selects (and that differ or are missing).
    Only(NameFilter),
}

/// Blessing was asked for where it is not allowed, or a golden could not be written.
#[derive(Debug, thiserror::Error)]
pub enum BlessError {
    /// `GIMBAL_BLESS` (or a bless command) was used while `CI` is set.
    #[error(
        "refusing to bless goldens in CI (the CI environment variable is set): \
         goldens change only on a person's machine, after review{hint}"
    )]
    InCi {
        /// What to do instead, when there is more to say (`; unset GIMBAL_BLESS`).
        hint: &'static str,
    },
    /// The golden could not be written.
    #[error(transparent)]
    Write(#[from] WritePngError),
}

impl BlessMode {
    /// Reads `GIMBAL_BLESS` and `CI` from the environment; see [`BlessMode::from_vars`].
    pub fn from_env() -> Result<Self, BlessError> {
        let bless = std::env::var(BLESS_VAR).ok();
        let ci = std::env::var("CI").ok();
        Self::from_vars(bless.as_deref(), ci.as_deref())
    }

    /// The mode for these values of `GIMBAL_BLESS` and `CI`.
    ///
    /// `GIMBAL_BLESS` unset, empty or `0`: [`BlessMode::Never`]; `1`:
    /// [`BlessMode::All`]; anything else: a comma-separated [`NameFilter`].
    /// Asking to bless while `CI` is set (to anything but empty, `0` or
    /// `false`) is an error, [`BlessError::InCi`].
    ///
    /// ```
    /// use gimbal::golden::{BlessMode, NameFilter};
    /// assert_eq!(BlessMode::from_vars(None, None).unwrap(), BlessMode::Never);
    /// assert_eq!(BlessMode::from_vars(Some("1"), None).unwrap(), BlessMode::All);
    /// assert_eq!(
    ///     BlessMode::from_vars(Some("shear_xy, euler/*"), None).unwrap(),
    ///     BlessMode::Only(NameFilter::parse("shear_xy,euler/*"))
    /// );
    /// assert!(BlessMode::from_vars(Some("1"), Some("true")).is_err());
    /// assert_eq!(BlessMode::from_vars(Some("0"), Some("true")).unwrap(), BlessMode::Never);
    /// ```
    pub fn from_vars(bless: Option<&str>, ci: Option<&str>) -> Result<Self, BlessError> {
        let mode = match bless.map(str::trim) {
            None | Some("") | Some("0") => Self::Never,
            Some("1") => Self::All,
            Some(list) => {
                let filter = NameFilter::parse(list);
                if filter.is_empty() { Self::Never } else { Self::Only(filter) }
            }
        };
        if mode != Self::Never && ci_is_set(ci) {
            return Err(BlessError::InCi { hint: "; unset GIMBAL_BLESS" });
        }
        Ok(mode)
    }

    /// Whether this run may write the golden `name`.
    ///
    /// ```
    /// use gimbal::golden::{BlessMode, NameFilter};
    /// let mode = BlessMode::Only(NameFilter::parse("euler/*,shear"));
    /// assert!(mode.selects("euler/xyz"));
    /// assert!(mode.selects("shear"));
    /// assert!(!mode.selects("shear_xy"));
    /// assert!(!BlessMode::Never.selects("shear"));
    /// ```
    pub fn selects(&self, name: &str) -> bool {
        match self {
            Self::Never => false,
            Self::All => true,
            Self::Only(filter) => filter.selects(name),
        }
    }

    /// Whether this run may write any golden at all.
    pub fn is_blessing(&self) -> bool {
        *self != Self::Never
    }
}

/// Refuses with [`BlessError::InCi`] when the `CI` environment variable says
/// this is continuous integration: goldens change only on a person's machine.
/// `gimbal golden bless` asks this before it writes anything.
pub fn refuse_bless_in_ci() -> Result<(), BlessError> {
    let in_ci = ci_is_set(std::env::var("CI").ok().as_deref());
    if in_ci { Err(BlessError::InCi { hint: "" }) } else { Ok(()) }
}

/// Whether the `CI` variable says we run in continuous integration.
fn ci_is_set(ci: Option<&str>) -> bool {
    ci.map(str::trim).is_some_and(|v| !(v.is_empty() || v == "0" || v.eq_ignore_ascii_case("false")))
}

/// Writes `image` as the golden `golden_dir/NAME.png`, atomically, and removes
/// a stale `NAME.new.png` awaiting review. Returns the golden's path.
///
/// Only call this when the user asked to bless `name`.
///
/// ```
/// use gimbal::golden::{CaseName, bless};
/// let dir = tempfile::tempdir().unwrap();
/// let name = CaseName::new("rot/ox").unwrap();
/// let path = bless(dir.path(), &name, &image::RgbaImage::new(2, 2)).unwrap();
/// assert_eq!(path, dir.path().join("rot/ox.png"));
/// assert!(path.exists());
/// ```
pub fn bless(golden_dir: &Path, name: &CaseName, image: &RgbaImage) -> Result<PathBuf, BlessError> {
    let path = golden_dir.join(name.file_name());
    write_png(&path, image)?;
    let pending = golden_dir.join(name.new_file_name());
    // A leftover review copy would now be stale; failing to remove it loses nothing.
    let _ = std::fs::remove_file(pending);
    Ok(path)
}

/// Writes `image` as `golden_dir/NAME.new.png` for review (never as `NAME.png`).
///
/// ```
/// use gimbal::golden::{CaseName, write_new_golden};
/// let dir = tempfile::tempdir().unwrap();
/// let name = CaseName::new("translate").unwrap();
/// let path = write_new_golden(dir.path(), &name, &image::RgbaImage::new(1, 1)).unwrap();
/// assert_eq!(path, dir.path().join("translate.new.png"));
/// assert!(!dir.path().join("translate.png").exists());
/// ```
pub fn write_new_golden(
    golden_dir: &Path,
    name: &CaseName,
    image: &RgbaImage,
) -> Result<PathBuf, BlessError> {
    let path = golden_dir.join(name.new_file_name());
    write_png(&path, image)?;
    Ok(path)
}

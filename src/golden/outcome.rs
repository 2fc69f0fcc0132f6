//! How one golden case ended, and the words a person reads for it.

use std::path::PathBuf;

use super::diff::DiffStats;
use super::report::CaseStatus;

/// How one case ended.
#[derive(Debug, Clone, PartialEq)]
pub enum CaseOutcome {
    /// Within tolerance of its golden.
    Passed(DiffStats),
    /// Outside the tolerance.
    Failed(DiffStats),
    /// The golden has another size than the rendered image.
    SizeMismatch {
        /// The golden's width and height.
        expected: (u32, u32),
        /// The rendered image's width and height.
        actual: (u32, u32),
    },
    /// There was no golden; the image was written as `NAME.new.png` for review.
    Missing {
        /// The `NAME.new.png` written. (When it cannot be written the case is [`CaseOutcome::Trouble`].)
        new_golden: PathBuf,
    },
    /// The golden was written (blessed) in this run.
    Blessed {
        /// The golden written.
        golden: PathBuf,
    },
    /// A golden that no image was given for: a render went missing
    /// ([`GoldenSuite::check_folder`](super::GoldenSuite::check_folder)).
    Unrendered {
        /// The golden.
        golden: PathBuf,
    },
    /// An image that has no golden, listed but not failed
    /// ([`GoldenSuite::check_folder`](super::GoldenSuite::check_folder)).
    Extra {
        /// The image.
        actual: PathBuf,
    },
    /// The case could not be checked: a bad name, an unreadable golden, a failed render or write.
    Trouble(String),
}

impl CaseOutcome {
    /// Whether the case passed.
    pub fn passed(&self) -> bool {
        matches!(self, Self::Passed(_))
    }

    /// Whether the case fails the run: everything but a pass and an extra image.
    pub fn fails(&self) -> bool {
        !matches!(self, Self::Passed(_) | Self::Extra { .. })
    }

    /// Whether blessing would settle the case: the image differs from its golden or has none yet.
    pub fn blessable(&self) -> bool {
        matches!(self, Self::Failed(_) | Self::SizeMismatch { .. } | Self::Missing { .. })
    }

    /// The report's status for the case.
    pub fn status(&self) -> CaseStatus {
        match self {
            Self::Passed(_) => CaseStatus::Passed,
            Self::Failed(_) | Self::SizeMismatch { .. } => CaseStatus::Failed,
            Self::Missing { .. } | Self::Unrendered { .. } => CaseStatus::Missing,
            Self::Blessed { .. } => CaseStatus::Blessed,
            Self::Extra { .. } => CaseStatus::Extra,
            Self::Trouble(_) => CaseStatus::Trouble,
        }
    }

    /// One line for a person.
    ///
    /// ```
    /// use gimbal::golden::CaseOutcome;
    /// let outcome = CaseOutcome::SizeMismatch { expected: (4, 3), actual: (4, 2) };
    /// assert_eq!(outcome.detail(), "size mismatch: golden is 4×3, rendered is 4×2");
    /// ```
    pub fn detail(&self) -> String {
        match self {
            Self::Passed(stats) | Self::Failed(stats) => stats.summary_line(),
            Self::SizeMismatch { expected, actual } => format!(
                "size mismatch: golden is {}×{}, rendered is {}×{}",
                expected.0, expected.1, actual.0, actual.1
            ),
            Self::Missing { new_golden } => format!("no golden; wrote {} for review", new_golden.display()),
            Self::Blessed { golden } => format!("blessed: wrote {}", golden.display()),
            Self::Unrendered { golden } => {
                format!("no image to compare with the golden {}", golden.display())
            }
            Self::Extra { actual } => format!("no golden for {}", actual.display()),
            Self::Trouble(what) => what.clone(),
        }
    }
}

//! The harness a golden test suite drives: check each rendered case against
//! its golden, bless on request, and write the report at the end.
//!
//! ```
//! use gimbal::golden::{BlessMode, CaseOutcome, GoldenSuite, Tolerance};
//! use image::{Rgba, RgbaImage};
//!
//! let goldens = tempfile::tempdir().unwrap();
//! let report = tempfile::tempdir().unwrap();
//! let image = RgbaImage::from_pixel(4, 4, Rgba([0, 128, 255, 255]));
//!
//! // No golden yet: it is written as square.new.png for review and the run fails.
//! let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::Never);
//! assert!(matches!(suite.check("square", &image, &Tolerance::exact()), CaseOutcome::Missing { .. }));
//! assert!(suite.finish().is_err());
//! assert!(goldens.path().join("square.new.png").exists());
//! assert!(!goldens.path().join("square.png").exists());
//! ```

use std::fmt::Display;
use std::path::{Path, PathBuf};

use image::RgbaImage;
use tiny_skia::Pixmap;

use super::bless::{BLESS_VAR, BlessError, BlessMode, bless, write_new_golden};
use super::diff::{DiffStats, compare};
use super::diff_image::diff_image;
use super::image_io::{ImageError, load_png, straight_rgba_from_pixmap};
use super::name::CaseName;
use super::report::{CaseStatus, Report, ReportCase};
use super::tolerance::Tolerance;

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
    /// The case could not be checked: a bad name, an unreadable golden, a failed render or write.
    Trouble(String),
}

impl CaseOutcome {
    /// Whether the case passed.
    pub fn passed(&self) -> bool {
        matches!(self, Self::Passed(_))
    }
}

/// What a run that passed checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Names of the cases, in the order checked.
    pub passed: Vec<String>,
    /// Where the report was written.
    pub report: PathBuf,
}

/// Why a run failed: every name that needs a look, and where the report is.
#[derive(Debug, Clone, PartialEq)]
pub struct SuiteFailure {
    /// `(name, what happened)` for every case that did not pass.
    pub failing: Vec<(String, String)>,
    /// Names blessed in this run (also listed in `failing`).
    pub blessed: Vec<String>,
    /// Whether this was a blessing run, which fails even when nothing changed.
    pub blessing_run: bool,
    /// Where the report was written, when it could be.
    pub report: Option<PathBuf>,
    /// Problems writing the report.
    pub report_errors: Vec<String>,
}

impl Display for SuiteFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "golden suite failed: {} case(s) need a look", self.failing.len())?;
        for (name, what) in &self.failing {
            writeln!(f, "  {name}: {what}")?;
        }
        if self.blessing_run {
            writeln!(
                f,
                "this was a blessing run ({BLESS_VAR} is set; {} golden(s) written): it fails on purpose; \
                 review the goldens, then run again without {BLESS_VAR}",
                self.blessed.len()
            )?;
        }
        for error in &self.report_errors {
            writeln!(f, "  report: {error}")?;
        }
        match &self.report {
            Some(path) => write!(f, "report: {}", path.display()),
            None => write!(f, "no report was written"),
        }
    }
}

impl std::error::Error for SuiteFailure {}

/// Where the golden test suite writes its report, relative to the crate root.
pub const DEFAULT_REPORT_DIR: &str = "target/golden-report";

/// A run of golden checks against the goldens in one folder.
///
/// Check each case with [`GoldenSuite::check`] (straight RGBA),
/// [`GoldenSuite::check_pixmap`] or [`GoldenSuite::check_rendered`], then call
/// [`GoldenSuite::finish`] once: it writes the report and fails the run when
/// anything needs a look. A typical `tests/golden.rs` uses
/// [`GoldenSuite::from_env`] so `GIMBAL_BLESS` works; this example fixes the mode:
///
/// ```
/// use gimbal::golden::{BlessMode, GoldenSuite, Tolerance};
/// # let root = tempfile::tempdir().unwrap();
/// # let root = root.path(); // a real suite: Path::new(env!("CARGO_MANIFEST_DIR"))
/// # std::fs::create_dir_all(root.join("golden")).unwrap();
/// # let blank = tiny_skia::Pixmap::new(8, 8).unwrap().encode_png().unwrap();
/// # std::fs::write(root.join("golden/translate.png"), blank).unwrap();
/// let mut suite = GoldenSuite::new(root.join("golden"), root.join("target/golden-report"), BlessMode::Never);
/// for name in ["translate"] {
///     suite.check_rendered(name, &Tolerance::exact(), |name| {
///         tiny_skia::Pixmap::new(8, 8).ok_or(format!("cannot render {name}"))
///     });
/// }
/// suite.finish_or_panic(); // panics naming every failing golden and the report
/// ```
#[derive(Debug)]
pub struct GoldenSuite {
    golden_dir: PathBuf,
    bless: BlessMode,
    report: Report,
    outcomes: Vec<(String, CaseOutcome)>,
    report_errors: Vec<String>,
}

impl GoldenSuite {
    /// A suite comparing against `golden_dir/NAME.png`, reporting into `report_dir`.
    pub fn new(golden_dir: impl Into<PathBuf>, report_dir: impl Into<PathBuf>, bless: BlessMode) -> Self {
        Self {
            golden_dir: golden_dir.into(),
            bless,
            report: Report::new(report_dir),
            outcomes: Vec::new(),
            report_errors: Vec::new(),
        }
    }

    /// A suite whose bless mode comes from `GIMBAL_BLESS`; refuses to bless in CI.
    pub fn from_env(
        golden_dir: impl Into<PathBuf>,
        report_dir: impl Into<PathBuf>,
    ) -> Result<Self, BlessError> {
        Ok(Self::new(golden_dir, report_dir, BlessMode::from_env()?))
    }

    /// The folder the goldens live in.
    pub fn golden_dir(&self) -> &Path {
        &self.golden_dir
    }

    /// The outcomes so far, in order.
    pub fn outcomes(&self) -> &[(String, CaseOutcome)] {
        &self.outcomes
    }

    /// Checks a rendered pixmap (premultiplied) against golden `name`.
    pub fn check_pixmap(&mut self, name: &str, actual: &Pixmap, tolerance: &Tolerance) -> CaseOutcome {
        self.check(name, &straight_rgba_from_pixmap(actual), tolerance)
    }

    /// Renders case `name` with `render` and checks the result; a render
    /// error becomes a [`CaseOutcome::Trouble`] rather than a panic.
    pub fn check_rendered<E: Display>(
        &mut self,
        name: &str,
        tolerance: &Tolerance,
        render: impl FnOnce(&str) -> Result<Pixmap, E>,
    ) -> CaseOutcome {
        match render(name) {
            Ok(pixmap) => self.check_pixmap(name, &pixmap, tolerance),
            Err(error) => {
                self.record(name, CaseOutcome::Trouble(format!("render failed: {error}")), None, None)
            }
        }
    }

    /// Checks straight-RGBA `actual` against golden `name`, blessing it if this run was asked to.
    pub fn check(&mut self, name: &str, actual: &RgbaImage, tolerance: &Tolerance) -> CaseOutcome {
        let case = match CaseName::new(name) {
            Ok(case) => case,
            Err(error) => return self.record(name, CaseOutcome::Trouble(error.to_string()), None, None),
        };
        if self.outcomes.iter().any(|(seen, _)| seen == name) {
            // Two cases writing one golden would hide one of them.
            let trouble = CaseOutcome::Trouble(format!("golden `{name}` is checked more than once"));
            return self.record(name, trouble, None, None);
        }
        let path = self.golden_dir.join(case.file_name());
        let wants_bless = self.bless.selects(case.as_str());
        let expected = match load_png(&path) {
            Ok(expected) => expected,
            Err(ImageError::Missing { .. }) if wants_bless => return self.bless_case(&case, actual, None),
            Err(ImageError::Missing { .. }) => return self.missing(&case, actual),
            Err(_) if wants_bless => return self.bless_case(&case, actual, None),
            Err(error) => {
                return self.record(name, CaseOutcome::Trouble(error.to_string()), None, Some(actual));
            }
        };
        let outcome = match compare(&expected, actual, tolerance) {
            Ok(stats) if stats.pass => CaseOutcome::Passed(stats),
            _ if wants_bless => return self.bless_case(&case, actual, Some(&expected)),
            Ok(stats) => CaseOutcome::Failed(stats),
            Err(mismatch) => {
                CaseOutcome::SizeMismatch { expected: mismatch.expected, actual: mismatch.actual }
            }
        };
        // Passing cases put no images in the report, so draw no diff for them.
        let diff = if outcome.passed() { None } else { diff_image(&expected, actual, tolerance).ok() };
        self.record_with_diff(name, outcome, Some(&expected), Some(actual), diff.as_ref())
    }

    /// No golden and no permission to write one: write `NAME.new.png` and fail.
    fn missing(&mut self, case: &CaseName, actual: &RgbaImage) -> CaseOutcome {
        let outcome = match write_new_golden(&self.golden_dir, case, actual) {
            Ok(path) => CaseOutcome::Missing { new_golden: path },
            Err(error) => CaseOutcome::Trouble(format!("no golden, and {error}")),
        };
        self.record(case.as_str(), outcome, None, Some(actual))
    }

    /// Writes the golden; the report keeps the previous golden for comparison.
    fn bless_case(
        &mut self,
        case: &CaseName,
        actual: &RgbaImage,
        previous: Option<&RgbaImage>,
    ) -> CaseOutcome {
        let outcome = match bless(&self.golden_dir, case, actual) {
            Ok(golden) => CaseOutcome::Blessed { golden },
            Err(error) => CaseOutcome::Trouble(format!("cannot bless: {error}")),
        };
        self.record(case.as_str(), outcome, previous, Some(actual))
    }

    fn record(
        &mut self,
        name: &str,
        outcome: CaseOutcome,
        expected: Option<&RgbaImage>,
        actual: Option<&RgbaImage>,
    ) -> CaseOutcome {
        let diff = match (expected, actual) {
            (Some(e), Some(a)) => diff_image(e, a, &Tolerance::exact()).ok(),
            _ => None,
        };
        self.record_with_diff(name, outcome, expected, actual, diff.as_ref())
    }

    fn record_with_diff(
        &mut self,
        name: &str,
        outcome: CaseOutcome,
        expected: Option<&RgbaImage>,
        actual: Option<&RgbaImage>,
        diff: Option<&RgbaImage>,
    ) -> CaseOutcome {
        let (status, detail) = describe(&outcome);
        let case = ReportCase { name, status, detail, expected, actual, diff };
        if let Err(error) = self.report.add(&case) {
            self.report_errors.push(error.to_string());
        }
        self.outcomes.push((name.to_string(), outcome.clone()));
        outcome
    }

    /// Writes `index.html`, prints its path, and fails when any case did not
    /// pass, when anything was blessed or missing, or when this was a
    /// blessing run at all.
    pub fn finish(self) -> Result<Summary, SuiteFailure> {
        let mut report_errors = self.report_errors;
        let report = match self.report.write_index("gimbal golden report") {
            Ok(path) => Some(path),
            Err(error) => {
                report_errors.push(error.to_string());
                None
            }
        };
        if let Some(path) = &report {
            eprintln!("golden report: {}", path.display());
        }
        let failing: Vec<(String, String)> = self
            .outcomes
            .iter()
            .filter(|(_, outcome)| !outcome.passed())
            .map(|(name, outcome)| (name.clone(), describe(outcome).1))
            .collect();
        let blessed: Vec<String> = self
            .outcomes
            .iter()
            .filter(|(_, outcome)| matches!(outcome, CaseOutcome::Blessed { .. }))
            .map(|(name, _)| name.clone())
            .collect();
        let blessing_run = self.bless.is_blessing();
        match report {
            Some(report) if failing.is_empty() && !blessing_run && report_errors.is_empty() => {
                Ok(Summary { passed: self.outcomes.into_iter().map(|(name, _)| name).collect(), report })
            }
            report => Err(SuiteFailure { failing, blessed, blessing_run, report, report_errors }),
        }
    }

    /// [`GoldenSuite::finish`] for a `#[test]`: the summary, or a panic whose
    /// message names every failing golden and the report.
    ///
    /// # Panics
    /// When [`GoldenSuite::finish`] fails.
    pub fn finish_or_panic(self) -> Summary {
        match self.finish() {
            Ok(summary) => summary,
            Err(failure) => panic!("{failure}"),
        }
    }
}

/// The report's status and one line for a person.
fn describe(outcome: &CaseOutcome) -> (CaseStatus, String) {
    match outcome {
        CaseOutcome::Passed(stats) => (CaseStatus::Passed, stats.summary_line()),
        CaseOutcome::Failed(stats) => (CaseStatus::Failed, stats.summary_line()),
        CaseOutcome::SizeMismatch { expected, actual } => (
            CaseStatus::Failed,
            format!(
                "size mismatch: golden is {}×{}, rendered is {}×{}",
                expected.0, expected.1, actual.0, actual.1
            ),
        ),
        CaseOutcome::Missing { new_golden } => {
            (CaseStatus::Missing, format!("no golden; wrote {} for review", new_golden.display()))
        }
        CaseOutcome::Blessed { golden } => {
            (CaseStatus::Blessed, format!("blessed: wrote {}", golden.display()))
        }
        CaseOutcome::Trouble(what) => (CaseStatus::Trouble, what.clone()),
    }
}

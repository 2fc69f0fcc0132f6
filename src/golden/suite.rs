//! The one golden runner: check each case against its golden, bless on
//! request, and write the report at the end. `cargo test --test golden`,
//! `gimbal golden run|check` and a user's own tests all drive it.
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

use super::bless::{BLESS_VAR, BlessError, BlessMode, bless, write_new_golden};
use super::diff::compare;
use super::diff_image::diff_image;
use super::image_io::{GoldenImage, ImageError, load_png};
use super::name::CaseName;
use super::outcome::CaseOutcome;
use super::report::{CaseFigures, Report, ReportCase};
use super::tolerance::Tolerance;

/// Where a golden run writes its report unless told otherwise, relative to
/// the working directory (the crate root under `cargo test`): `cargo test`,
/// `gimbal golden run` and `gimbal golden check` all use it.
pub const DEFAULT_REPORT_DIR: &str = "target/golden-report";

/// What a run that passed checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Names of the cases that passed, in the order checked (extra images of a folder check are not cases).
    pub passed: Vec<String>,
    /// Where the report was written.
    pub report: PathBuf,
}

/// Why a run failed: every name that needs a look, how to bless them, and where the report is.
#[derive(Debug, Clone, PartialEq)]
pub struct SuiteFailure {
    /// `(name, what happened)` for every case that did not pass.
    pub failing: Vec<(String, String)>,
    /// Names blessed in this run (also listed in `failing`).
    pub blessed: Vec<String>,
    /// Whether this was a blessing run, which fails even when nothing changed.
    pub blessing_run: bool,
    /// The command that blesses the failing cases blessing would settle, after a look at the report.
    pub how_to_bless: Option<String>,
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
        if let Some(command) = &self.how_to_bless {
            writeln!(f, "to bless after a look at the report: {command}")?;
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

/// How a person blesses what a run did not: the tests' environment variable, or a command.
#[derive(Debug, Clone)]
enum HowToBless {
    /// Run the same tests again with `GIMBAL_BLESS` naming the cases.
    EnvVar,
    /// This command line followed by the case names (`gimbal golden bless --to golden`).
    Command(String),
}

impl HowToBless {
    /// The report's per-case command, `{name}` standing for the case.
    fn template(&self) -> String {
        match self {
            Self::EnvVar => format!("{BLESS_VAR}={{name}} cargo test"),
            Self::Command(prefix) => format!("{prefix} {{name}}"),
        }
    }

    /// The words that bless all of `names`.
    fn for_names(&self, names: &[&str]) -> String {
        match self {
            Self::EnvVar => format!(
                "run the same tests again with {BLESS_VAR}={} set ({BLESS_VAR}=1 blesses every case that differs)",
                names.join(",")
            ),
            Self::Command(prefix) => format!("{prefix} {}", names.join(" ")),
        }
    }
}

/// A run of golden checks against the goldens in one folder.
///
/// Check each case with [`GoldenSuite::check`] (an [`RgbaImage`] or a
/// tiny-skia `Pixmap`, see [`GoldenImage`]), [`GoldenSuite::check_rendered`]
/// or [`GoldenSuite::check_folder`], then call [`GoldenSuite::finish`] once:
/// it writes the report and fails the run when anything needs a look. A
/// typical test uses [`GoldenSuite::from_env`] so `GIMBAL_BLESS` works; this
/// example fixes the mode:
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
/// suite.finish_or_panic(); // panics naming every failing golden, how to bless them, and the report
/// ```
#[derive(Debug)]
pub struct GoldenSuite {
    golden_dir: PathBuf,
    bless: BlessMode,
    how_to_bless: HowToBless,
    title: String,
    report: Report,
    outcomes: Vec<(String, CaseOutcome)>,
    report_errors: Vec<String>,
}

impl GoldenSuite {
    /// A suite comparing against `golden_dir/NAME.png`, reporting into `report_dir`.
    pub fn new(golden_dir: impl Into<PathBuf>, report_dir: impl Into<PathBuf>, bless: BlessMode) -> Self {
        let how_to_bless = HowToBless::EnvVar;
        Self {
            golden_dir: golden_dir.into(),
            bless,
            report: Report::new(report_dir).with_bless_command(how_to_bless.template()),
            how_to_bless,
            title: "gimbal golden report".to_string(),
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

    /// Names `command` (followed by case names) as the way to bless, in the
    /// report and the failure, instead of `GIMBAL_BLESS`; for command-line runs.
    ///
    /// ```
    /// use gimbal::golden::{BlessMode, GoldenSuite};
    /// let dir = tempfile::tempdir().unwrap();
    /// let mut suite = GoldenSuite::new(dir.path(), dir.path().join("report"), BlessMode::Never)
    ///     .with_bless_command("gimbal golden bless");
    /// suite.check("square", &image::RgbaImage::new(2, 2), &gimbal::golden::Tolerance::EXACT);
    /// let failure = suite.finish().unwrap_err();
    /// assert_eq!(failure.how_to_bless.as_deref(), Some("gimbal golden bless square"));
    /// ```
    pub fn with_bless_command(mut self, command: impl Into<String>) -> Self {
        self.how_to_bless = HowToBless::Command(command.into());
        self.report = self.report.with_bless_command(self.how_to_bless.template());
        self
    }

    /// The report page's title (`gimbal golden report` by default).
    pub fn with_title(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }

    /// The folder the goldens live in.
    pub fn golden_dir(&self) -> &Path {
        &self.golden_dir
    }

    /// The report folder.
    pub fn report_dir(&self) -> &Path {
        self.report.dir()
    }

    /// The outcomes so far, in order.
    pub fn outcomes(&self) -> &[(String, CaseOutcome)] {
        &self.outcomes
    }

    /// "12 cases: 10 passed, 1 FAILED, 1 MISSING", for the cases so far.
    pub fn summary_line(&self) -> String {
        self.report.summary_line()
    }

    /// Renders case `name` with `render` and checks the result; a render
    /// error becomes a [`CaseOutcome::Trouble`] rather than a panic.
    pub fn check_rendered<I: GoldenImage, E: Display>(
        &mut self,
        name: &str,
        tolerance: &Tolerance,
        render: impl FnOnce(&str) -> Result<I, E>,
    ) -> CaseOutcome {
        match render(name) {
            Ok(image) => self.check(name, &image, tolerance),
            Err(error) => self.trouble(name, format!("render failed: {error}"), None),
        }
    }

    /// Checks the PNG file `actual` against golden `name`; an unreadable file is [`CaseOutcome::Trouble`].
    pub fn check_png(&mut self, name: &str, actual: &Path, tolerance: &Tolerance) -> CaseOutcome {
        match load_png(actual) {
            Ok(image) => self.check(name, &image, tolerance),
            Err(error) => self.trouble(name, error.to_string(), None),
        }
    }

    /// Checks `actual` against golden `name`, blessing it if this run was asked to.
    pub fn check<I: GoldenImage + ?Sized>(
        &mut self,
        name: &str,
        actual: &I,
        tolerance: &Tolerance,
    ) -> CaseOutcome {
        let actual = actual.straight_rgba();
        let case = match CaseName::new(name) {
            Ok(case) => case,
            Err(error) => return self.trouble(name, error.to_string(), None),
        };
        if self.outcomes.iter().any(|(seen, _)| seen == name) {
            // Two cases writing one golden would hide one of them.
            return self.trouble(name, format!("golden `{name}` is checked more than once"), None);
        }
        let path = self.golden_dir.join(case.file_name());
        let wants_bless = self.bless.selects(case.as_str());
        let expected = match load_png(&path) {
            Ok(expected) => expected,
            Err(_) if wants_bless => return self.bless_case(&case, &actual, None),
            Err(ImageError::Missing { .. }) => return self.missing(&case, &actual),
            Err(error) => return self.trouble(name, error.to_string(), Some(&actual)),
        };
        let (outcome, figures) = match compare(&expected, &actual, tolerance) {
            Ok(stats) if stats.pass => (CaseOutcome::Passed(stats), None),
            _ if wants_bless => return self.bless_case(&case, &actual, Some(&expected)),
            Ok(stats) => {
                let figures = CaseFigures::of(&stats, tolerance);
                (CaseOutcome::Failed(stats), Some(figures))
            }
            Err(mismatch) => {
                (CaseOutcome::SizeMismatch { expected: mismatch.expected, actual: mismatch.actual }, None)
            }
        };
        // Passing cases put no images in the report, so draw no diff for them.
        let diff = if outcome.passed() { None } else { diff_image(&expected, &actual, tolerance).ok() };
        let images = Images { expected: Some(&expected), actual: Some(&actual), diff: diff.as_ref() };
        self.record(name, outcome, images, figures)
    }

    /// Records a case that could not be checked.
    fn trouble(&mut self, name: &str, what: String, actual: Option<&RgbaImage>) -> CaseOutcome {
        self.record_plain(name, CaseOutcome::Trouble(what), None, actual)
    }

    /// No golden and no permission to write one: write `NAME.new.png` and fail.
    fn missing(&mut self, case: &CaseName, actual: &RgbaImage) -> CaseOutcome {
        let outcome = match write_new_golden(&self.golden_dir, case, actual) {
            Ok(path) => CaseOutcome::Missing { new_golden: path },
            Err(error) => CaseOutcome::Trouble(format!("no golden, and {error}")),
        };
        self.record_plain(case.as_str(), outcome, None, Some(actual))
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
        self.record_plain(case.as_str(), outcome, previous, Some(actual))
    }

    /// Records `outcome` with an exact diff of whichever images there are.
    pub(super) fn record_plain(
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
        self.record(name, outcome, Images { expected, actual, diff: diff.as_ref() }, None)
    }

    fn record(
        &mut self,
        name: &str,
        outcome: CaseOutcome,
        images: Images<'_>,
        figures: Option<CaseFigures>,
    ) -> CaseOutcome {
        let case = ReportCase {
            name,
            status: outcome.status(),
            detail: outcome.detail(),
            expected: images.expected,
            actual: images.actual,
            diff: images.diff,
        };
        if let Err(error) = self.report.add_with_figures(&case, figures) {
            self.report_errors.push(error.to_string());
        }
        self.outcomes.push((name.to_string(), outcome.clone()));
        outcome
    }

    /// Writes `index.html` and fails when any case failed, when anything was
    /// blessed or missing, when this was a blessing run at all, or when the
    /// report could not be written.
    // A run finishes once, so the failure's size costs nothing worth a Box in the API.
    #[allow(clippy::result_large_err)]
    pub fn finish(self) -> Result<Summary, SuiteFailure> {
        let mut report_errors = self.report_errors;
        let report = match self.report.write_index(&self.title) {
            Ok(path) => Some(path),
            Err(error) => {
                report_errors.push(error.to_string());
                None
            }
        };
        let named = |keep: fn(&CaseOutcome) -> bool| -> Vec<&str> {
            self.outcomes.iter().filter(|(_, outcome)| keep(outcome)).map(|(name, _)| name.as_str()).collect()
        };
        let blessed: Vec<String> =
            named(|o| matches!(o, CaseOutcome::Blessed { .. })).into_iter().map(String::from).collect();
        let blessing_run = self.bless.is_blessing();
        let blessable = named(CaseOutcome::blessable);
        let how_to_bless =
            (!blessing_run && !blessable.is_empty()).then(|| self.how_to_bless.for_names(&blessable));
        let failing: Vec<(String, String)> = self
            .outcomes
            .iter()
            .filter(|(_, outcome)| outcome.fails())
            .map(|(name, outcome)| (name.clone(), outcome.detail()))
            .collect();
        match report {
            Some(report) if failing.is_empty() && !blessing_run && report_errors.is_empty() => {
                let passed = self.outcomes.into_iter().filter(|(_, o)| o.passed()).map(|(name, _)| name);
                Ok(Summary { passed: passed.collect(), report })
            }
            report => {
                Err(SuiteFailure { failing, blessed, blessing_run, how_to_bless, report, report_errors })
            }
        }
    }

    /// [`GoldenSuite::finish`] for a `#[test]`: the summary, or a panic whose
    /// message names every failing golden, how to bless them, and the report.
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

/// The images the report shows for one case.
struct Images<'a> {
    expected: Option<&'a RgbaImage>,
    actual: Option<&'a RgbaImage>,
    diff: Option<&'a RgbaImage>,
}

/// Checks one image against `golden_dir/NAME.png` exactly, for a `#[test]`
/// of your own crate: the one-line form of a [`GoldenSuite`] run with
/// [`GoldenSuite::from_env`], so `GIMBAL_BLESS=1 cargo test` blesses it. The
/// report of a failure goes to `target/golden-report/NAME/` (one folder per
/// name, so tests running in parallel do not share a page).
///
/// ```
/// # let goldens = tempfile::tempdir().unwrap();
/// # let mut pixmap = tiny_skia::Pixmap::new(3, 2).unwrap();
/// # pixmap.fill(tiny_skia::Color::BLACK);
/// # gimbal::golden::write_png(&goldens.path().join("black.png"), &gimbal::golden::straight_rgba_from_pixmap(&pixmap)).unwrap();
/// # let goldens = goldens.path(); // in a test: "tests/goldens"
/// gimbal::golden::assert_golden(goldens, "black", &pixmap);
/// ```
///
/// # Panics
/// When the image does not match (or there is no golden yet), with a message
/// that names the case, says how to bless it and where the report is; when
/// `name` is not a valid [`CaseName`]; when `GIMBAL_BLESS` is set in CI.
pub fn assert_golden<I: GoldenImage + ?Sized>(golden_dir: impl Into<PathBuf>, name: &str, actual: &I) {
    // Checked first: the name becomes a folder of the report.
    let case = CaseName::new(name).unwrap_or_else(|error| panic!("{error}"));
    let report = Path::new(DEFAULT_REPORT_DIR).join(case.as_str());
    let mut suite = GoldenSuite::from_env(golden_dir, report).unwrap_or_else(|error| panic!("{error}"));
    suite.check(name, actual, &Tolerance::EXACT);
    suite.finish_or_panic();
}

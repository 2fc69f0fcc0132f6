//! A folder of rendered PNGs checked against the suite's golden folder, by
//! name: what `gimbal golden check` runs, for images from any renderer.

use std::path::{Path, PathBuf};

use super::dirs::{DirError, DirPairing, pair_dirs};
use super::image_io::load_png;
use super::outcome::CaseOutcome;
use super::suite::GoldenSuite;
use super::tolerance::Tolerance;
use crate::output_plan::same_file;

/// The folders of a folder check cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum FolderError {
    /// A folder could not be listed.
    #[error(transparent)]
    Dir(#[from] DirError),
    /// The report (or one of its image folders) is a folder under comparison.
    #[error(
        "the report folder {} would write into {} ({what}): refusing to overwrite the images \
         under comparison; pick another report folder",
        report.display(),
        inside.display()
    )]
    ReportOverInputs {
        /// The report folder.
        report: PathBuf,
        /// The folder it would write into.
        inside: PathBuf,
        /// Which input that is: `ACTUAL_DIR` or `GOLDEN_DIR`.
        what: &'static str,
    },
}

impl GoldenSuite {
    /// Checks every PNG of `actual_dir` against the golden of the same name
    /// (see [`pair_dirs`]), records a golden without an image as
    /// [`CaseOutcome::Unrendered`] (fails) and an image without a golden as
    /// [`CaseOutcome::Extra`] (listed, does not fail), and returns the pairing.
    ///
    /// ```
    /// use gimbal::golden::{BlessMode, GoldenSuite, Tolerance, write_png};
    /// let root = tempfile::tempdir().unwrap();
    /// let (out, golden) = (root.path().join("out"), root.path().join("golden"));
    /// let image = image::RgbaImage::new(3, 2);
    /// write_png(&out.join("a.png"), &image).unwrap();
    /// write_png(&golden.join("a.png"), &image).unwrap();
    /// write_png(&golden.join("lost.png"), &image).unwrap();
    /// let mut suite = GoldenSuite::new(&golden, root.path().join("report"), BlessMode::Never);
    /// let pairing = suite.check_folder(&out, &Tolerance::EXACT).unwrap();
    /// assert_eq!(pairing.missing, ["lost"]);
    /// assert_eq!(suite.summary_line(), "2 cases: 1 passed, 1 MISSING");
    /// assert!(suite.finish().is_err());
    /// ```
    pub fn check_folder(
        &mut self,
        actual_dir: &Path,
        tolerance: &Tolerance,
    ) -> Result<DirPairing, FolderError> {
        self.refuse_report_over(actual_dir)?;
        let golden_dir = self.golden_dir().to_path_buf();
        let pairing = pair_dirs(actual_dir, &golden_dir)?;
        for pair in &pairing.compared {
            self.check_png(&pair.name, &pair.actual, tolerance);
        }
        for name in &pairing.missing {
            let golden = golden_dir.join(format!("{name}.png"));
            let image = load_png(&golden).ok();
            self.record_plain(name, CaseOutcome::Unrendered { golden }, image.as_ref(), None);
        }
        for name in &pairing.extra {
            let actual = actual_dir.join(format!("{name}.png"));
            let image = load_png(&actual).ok();
            self.record_plain(name, CaseOutcome::Extra { actual }, None, image.as_ref());
        }
        Ok(pairing)
    }

    /// The report's folders (the report and its expected/, actual/ and diff/)
    /// must not be a folder under comparison: the report's copies would overwrite it.
    fn refuse_report_over(&self, actual_dir: &Path) -> Result<(), FolderError> {
        let report = self.report_dir();
        let report_dirs = ["", "expected", "actual", "diff"].map(|sub| report.join(sub));
        for (what, input) in [("ACTUAL_DIR", actual_dir), ("GOLDEN_DIR", self.golden_dir())] {
            if let Some(inside) = report_dirs.iter().find(|dir| same_file(dir, input)) {
                let report = report.to_path_buf();
                return Err(FolderError::ReportOverInputs { report, inside: inside.clone(), what });
            }
        }
        Ok(())
    }
}

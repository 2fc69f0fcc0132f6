//! Golden-image regression: compare images, draw diff images, write a
//! browsable report, and bless goldens only when asked.
//!
//! # What is compared
//!
//! Images are compared as **straight (not premultiplied) RGBA8**, exactly as
//! a PNG stores them after decoding. Any PNG color type or bit depth is
//! converted to RGBA8 by the `image` crate first (16-bit channels are rounded
//! to 8 bits, so two 16-bit PNGs that differ only below 8-bit precision
//! compare equal). A tiny-skia [`Pixmap`](tiny_skia::Pixmap) is premultiplied;
//! [`straight_rgba_from_pixmap`] demultiplies it exactly as
//! `Pixmap::encode_png` does, so comparing a pixmap in memory gives the same
//! answer as writing it to PNG and comparing the file.
//!
//! * A pixel **differs** when any of its four channels differs by more than
//!   the per-channel threshold `T` ([`Tolerance::threshold`], default 0).
//! * A pixel whose alpha is 0 in **both** images is equal, whatever its color
//!   bytes: those bytes are invisible and encoders disagree about them.
//! * With [`Tolerance::ignore_anti_aliasing`], a differing pixel that is an
//!   anti-aliased edge in both images (pixelmatch's neighbourhood test, see
//!   [`aa`]) is ignored.
//! * An image passes when the count of differing pixels stays within
//!   [`Tolerance::limit`] (default: zero pixels).
//!
//! That is the default metric, [`Metric::Exact`]. [`Tolerance::metric`] can
//! instead be pixelmatch's perceptual distances, [`Metric::Yiq`] (pixelmatch
//! 5–7, Playwright) and [`Metric::Oklab`] (pixelmatch 8), which give exactly
//! pixelmatch's counts ([`pixelmatch`]), or NVIDIA's LDR-ꟻLIP,
//! [`Metric::Flip`], which passes on its mean or a weighted percentile
//! ([`flip`]). `docs/golden-metrics.md` says which to choose for which job.
//!
//! # Guarding your own renderer
//!
//! None of this needs gimbal's renderer. Render your images into a folder,
//! keep reviewed goldens in another, and run
//!
//! ```text
//! gimbal golden check out/ golden/ [--metric exact|yiq|oklab|flip] [--threshold T] [--aa]
//!                                  [--max-diff-pixels N | --max-diff-ratio R] [--report golden-report]
//! ```
//!
//! It pairs the PNGs by file name, exits 0 when every golden matches and none
//! is missing, 1 otherwise (2 when a folder does not exist), lists missing and
//! extra files, and writes `golden-report/index.html`. After reviewing a
//! change, `gimbal golden bless --from golden-report/actual --to golden NAME…`
//! copies the new images in. `gimbal diff A.png B.png [--json]` compares one pair.
//!
//! From Rust, [`GoldenSuite`] does the same for images rendered in a test,
//! with `GIMBAL_BLESS` to write goldens (see [`BlessMode::from_env`]).
//!
//! ```
//! use gimbal::golden::{compare, Tolerance};
//! use image::{Rgba, RgbaImage};
//!
//! let expected = RgbaImage::from_pixel(4, 4, Rgba([10, 20, 30, 255]));
//! let mut actual = expected.clone();
//! actual.put_pixel(1, 2, Rgba([10, 20, 33, 255]));
//!
//! let exact = compare(&expected, &actual, &Tolerance::exact()).unwrap();
//! assert_eq!(exact.differing_pixels, 1);
//! assert!(!exact.pass);
//!
//! let loose = Tolerance { threshold: 3, ..Tolerance::exact() };
//! assert!(compare(&expected, &actual, &loose).unwrap().pass);
//! ```

mod aa;
mod bless;
mod diff;
mod diff_image;
mod dirs;
mod filter;
mod flip;
mod folder;
mod image_io;
mod metric;
mod name;
mod outcome;
mod pixelmatch;
mod report;
mod suite;
mod tolerance;

pub use bless::{BLESS_VAR, BlessError, BlessMode, bless, refuse_bless_in_ci, write_new_golden};
pub use diff::{DiffStats, SizeMismatch, compare};
pub use diff_image::{ANTI_ALIASED, DIFFERS, diff_image};
pub use dirs::{DirError, DirPairing, PairedFile, pair_dirs};
pub use filter::NameFilter;
pub use flip::{FlipError, FlipFigures, FlipMap};
pub use folder::FolderError;
pub use image_io::{
    GoldenImage, ImageError, WritePngError, encode_png, load_png, straight_rgba_from_pixmap, write_png,
};
pub use metric::{FlipPass, FlipRule, Metric, MetricChoice, MetricError, MetricName};
pub use name::{CaseName, NameError};
pub use outcome::CaseOutcome;
pub use report::{CaseFigures, CaseStatus, Report, ReportCase, ReportError};
pub use suite::{DEFAULT_REPORT_DIR, GoldenSuite, SuiteFailure, Summary};
pub use tolerance::{Limit, Tolerance, ToleranceError};

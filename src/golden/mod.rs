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
//!   anti-aliased edge in both images (pixelmatch's neighbourhood test) is ignored.
//! * An image passes when the count of differing pixels stays within
//!   [`Tolerance::limit`] (default: zero pixels).
//!
//! That is the default metric, [`Metric::Exact`]. [`Tolerance::metric`] can
//! instead be pixelmatch's perceptual distances, [`Metric::Yiq`] (pixelmatch
//! 5–7, Playwright) and [`Metric::Oklab`] (pixelmatch 8), which give exactly
//! pixelmatch's counts, or NVIDIA's LDR-ꟻLIP, [`Metric::Flip`], which passes
//! on its mean or a weighted percentile ([`FlipMap`]).
//! `docs/golden-metrics.md` says which to choose for which job.
//!
//! # Golden tests in your own crate
//!
//! Render with your own code into a tiny-skia `Pixmap` or an
//! `image::RgbaImage` ([`GoldenImage`]) and check it from a `#[test]`
//! against a folder of reviewed goldens, as insta checks snapshots. The
//! one-liner is [`assert_golden`]; for many cases, tolerances or a report
//! folder of your own, drive the runner, [`GoldenSuite`], yourself:
//!
//! ```
//! use gimbal::golden::{BlessMode, GoldenSuite, Tolerance, straight_rgba_from_pixmap};
//! use tiny_skia::{Color, Paint, Pixmap, Rect, Transform};
//! # let scratch = tempfile::tempdir().unwrap();
//! # let goldens = scratch.path().join("tests/goldens");
//! # let report = scratch.path().join(gimbal::golden::DEFAULT_REPORT_DIR);
//!
//! /// Your renderer: here a white 4×4 pixmap with one blue pixel.
//! fn render() -> Pixmap {
//!     let mut pixmap = Pixmap::new(4, 4).unwrap();
//!     pixmap.fill(Color::WHITE);
//!     let mut blue = Paint::default();
//!     blue.set_color_rgba8(0, 0, 255, 255);
//!     pixmap.fill_rect(Rect::from_xywh(1.0, 1.0, 1.0, 1.0).unwrap(), &blue, Transform::identity(), None);
//!     pixmap
//! }
//!
//! // A test writes `GoldenSuite::from_env("tests/goldens", DEFAULT_REPORT_DIR)`, which reads
//! // GIMBAL_BLESS; this example spells out each run's mode instead.
//! let run = |bless: BlessMode| {
//!     let mut suite = GoldenSuite::new(&goldens, &report, bless);
//!     suite.check("blue_dot", &render(), &Tolerance::EXACT); // a Pixmap…
//!     suite.check("blue_dot_rgba", &straight_rgba_from_pixmap(&render()), &Tolerance::EXACT); // …or an RgbaImage
//!     suite.finish()
//! };
//!
//! // The first run has no goldens: it fails, writes NAME.new.png for review, and says how to bless.
//! let first = run(BlessMode::Never).unwrap_err().to_string();
//! assert!(first.contains("blue_dot: no golden; wrote "), "{first}");
//! assert!(
//!     first.contains("to bless after a look at the report: run the same tests again with \
//!                     GIMBAL_BLESS=blue_dot,blue_dot_rgba set (GIMBAL_BLESS=1 blesses every case that differs)"),
//!     "{first}"
//! );
//! assert!(goldens.join("blue_dot.new.png").exists() && !goldens.join("blue_dot.png").exists());
//!
//! // `GIMBAL_BLESS=1 cargo test` writes the goldens, and still fails so that nothing passes unseen.
//! let blessing = run(BlessMode::from_vars(Some("1"), None).unwrap()).unwrap_err();
//! assert_eq!(blessing.blessed, ["blue_dot", "blue_dot_rgba"]);
//! assert!(goldens.join("blue_dot.png").exists() && !goldens.join("blue_dot.new.png").exists());
//!
//! // From then on the test passes for as long as the renderer draws the same pixels.
//! assert_eq!(run(BlessMode::Never).unwrap().passed, ["blue_dot", "blue_dot_rgba"]);
//! ```
//!
//! A failing run writes `target/golden-report/index.html` ([`DEFAULT_REPORT_DIR`]):
//! expected, actual and diff of every case that needs a look, with the line
//! that blesses it. Blessing is refused when `CI` is set.
//!
//! # Golden folders from any renderer
//!
//! None of this needs Rust either. Render your images into a folder, keep
//! reviewed goldens in another, and run
//!
//! ```text
//! gimbal golden check out/ golden/ [--metric exact|yiq|oklab|flip] [--threshold T] [--aa]
//!                                  [--max-diff-pixels N | --max-diff-ratio R] [--report DIR]
//! ```
//!
//! It is [`GoldenSuite::check_folder`]: it pairs the PNGs by file name, exits
//! 0 when every golden matches and none is missing, 1 otherwise (2 when a
//! folder does not exist), lists missing and extra files, and writes
//! `target/golden-report/index.html`. After reviewing a change, `gimbal golden
//! bless --from target/golden-report/actual --to golden NAME…` copies the new
//! images in. `gimbal diff A.png B.png [--json]` compares one pair:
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
pub use suite::{DEFAULT_REPORT_DIR, GoldenSuite, SuiteFailure, Summary, assert_golden};
pub use tolerance::{Limit, Tolerance, ToleranceError};

//! `gimbal diff`: compare two PNGs, exit as `cmp` does (0 same, 1 different, 2 trouble).

use std::path::PathBuf;
use std::process::ExitCode;

use gimbal::golden::{
    DiffStats, FlipFigures, Limit, MetricChoice, MetricError, MetricName, Tolerance, compare, diff_image,
    load_png, write_png,
};
use gimbal::output_plan::OutputPlan;

/// Exit code for "different", as `cmp` and `diff` use it.
pub const DIFFERENT: u8 = 1;
/// Exit code for trouble (a missing or unreadable file, a size mismatch), as `cmp` uses it.
pub const TROUBLE: u8 = 2;

/// Arguments of `gimbal diff`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Images are compared as straight RGBA8, as the PNG stores them (16-bit PNGs are \
rounded to 8 bits first). Pixels with alpha 0 in both images are equal whatever their color bytes \
(--metric flip reads RGB and ignores alpha, as NVIDIA's reference does).\n\
Metrics and which to choose: docs/golden-metrics.md.\n\
Exit status: 0 within tolerance, 1 different, 2 trouble.\n\
With --json, `psnr` is null when the images are equal (PSNR is infinite).")]
pub struct DiffArgs {
    /// The expected (reference) image.
    #[arg(value_name = "EXPECTED.png")]
    pub expected: PathBuf,
    /// The image to check.
    #[arg(value_name = "ACTUAL.png")]
    pub actual: PathBuf,
    /// Write a diff image: differing pixels red over a faded grey copy of EXPECTED
    /// (for --metric flip: the magma-coloured FLIP error map).
    #[arg(long, value_name = "DIFF.png")]
    pub out: Option<PathBuf>,
    /// Print one JSON object: differing_pixels, ratio, max_delta, mean_delta, psnr, pass; other
    /// metrics than exact add `metric`, yiq/oklab `anti_aliased_pixels`, flip a `flip` object
    /// (mean, weighted_median, first_quartile, third_quartile, max).
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub tolerance: ToleranceArgs,
}

/// The tolerance flags shared by `gimbal diff` and `gimbal golden check`.
#[derive(Debug, Clone, clap::Args)]
pub struct ToleranceArgs {
    /// How pixels are compared: exact (per-channel bytes), yiq (pixelmatch 5–7, Playwright),
    /// oklab (pixelmatch 8) or flip (NVIDIA's LDR-FLIP). See docs/golden-metrics.md.
    #[arg(long, value_name = "METRIC", default_value = "exact")]
    pub metric: MetricName,
    /// exact: a pixel differs when a channel differs by more than T (0..=255) [default: 0].
    /// yiq, oklab: pixelmatch's threshold 0..=1 [default: 0.1]. flip: the largest mean (or
    /// --percentile) FLIP error that passes, 0..=1 [default: 0.05].
    #[arg(long, value_name = "T")]
    pub threshold: Option<f64>,
    /// flip: pass on this weighted percentile (0..=1, 0.5 = weighted median) instead of the mean.
    #[arg(long, value_name = "P")]
    pub percentile: Option<f64>,
    /// flip: pixels per degree of visual angle [default: 67, a 0.7 m wide 4K monitor at 0.7 m].
    #[arg(long, value_name = "PPD")]
    pub ppd: Option<f64>,
    /// Pass with at most N differing pixels [default: 0].
    #[arg(long, value_name = "N", conflicts_with = "max_diff_ratio")]
    pub max_diff_pixels: Option<u64>,
    /// Pass with at most this fraction (0..=1) of differing pixels.
    #[arg(long, value_name = "R", value_parser = parse_ratio)]
    pub max_diff_ratio: Option<f64>,
    /// Ignore anti-aliased pixels (pixelmatch's test): for exact, edges in both images;
    /// for yiq and oklab, in either image, as pixelmatch's `includeAA: false`.
    #[arg(long)]
    pub aa: bool,
}

impl ToleranceArgs {
    /// The library tolerance these flags ask for, or why they do not make one.
    pub fn tolerance(&self) -> Result<Tolerance, MetricError> {
        let limit = match (self.max_diff_pixels, self.max_diff_ratio) {
            (_, Some(ratio)) => Limit::MaxRatio(ratio),
            (Some(pixels), None) => Limit::MaxPixels(pixels),
            (None, None) => Limit::MaxPixels(0),
        };
        let choice = MetricChoice {
            name: self.metric,
            threshold: self.threshold,
            percentile: self.percentile,
            pixels_per_degree: self.ppd,
        };
        let (metric, threshold) = choice.resolve()?;
        Ok(Tolerance { threshold, limit, ignore_anti_aliasing: self.aa, metric })
    }
}

fn parse_ratio(text: &str) -> Result<f64, String> {
    let ratio: f64 = text.parse().map_err(|_| format!("expected a number in 0..=1, got `{text}`"))?;
    Limit::max_ratio(ratio).map(|_| ratio).map_err(|error| error.to_string())
}

/// The `--json` object: exactly these keys. `psnr` is `null` for identical images.
///
/// For `exact` the keys are unchanged from before the other metrics existed; the
/// others add `metric`, `anti_aliased_pixels` (yiq, oklab) and `flip`.
#[derive(Debug, serde::Serialize)]
struct JsonReport {
    #[serde(skip_serializing_if = "Option::is_none")]
    metric: Option<MetricName>,
    differing_pixels: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    anti_aliased_pixels: Option<u64>,
    ratio: f64,
    max_delta: u8,
    mean_delta: f64,
    psnr: Option<f64>,
    pass: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    flip: Option<FlipFigures>,
}

/// Prints `error: …` and returns the trouble exit code (main maps `Err` to 1, which means "different").
pub fn trouble(message: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {message}");
    ExitCode::from(TROUBLE)
}

/// Runs `gimbal diff`.
pub fn run(args: DiffArgs) -> anyhow::Result<ExitCode> {
    let tolerance = match args.tolerance.tolerance() {
        Ok(tolerance) => tolerance,
        Err(error) => return Ok(trouble(error)),
    };
    if let Some(out) = &args.out {
        let mut plan = OutputPlan::default();
        plan.input("the expected image", &args.expected);
        plan.input("the actual image", &args.actual);
        plan.output("--out", out);
        if let Err(error) = plan.check() {
            return Ok(trouble(error));
        }
    }
    let expected = match load_png(&args.expected) {
        Ok(image) => image,
        Err(error) => return Ok(trouble(format_args!("expected image: {error}"))),
    };
    let actual = match load_png(&args.actual) {
        Ok(image) => image,
        Err(error) => return Ok(trouble(format_args!("actual image: {error}"))),
    };
    let stats = match compare(&expected, &actual, &tolerance) {
        Ok(stats) => stats,
        Err(mismatch) => {
            return Ok(trouble(format_args!(
                "size mismatch: {} is {}×{}, {} is {}×{}",
                args.expected.display(),
                mismatch.expected.0,
                mismatch.expected.1,
                args.actual.display(),
                mismatch.actual.0,
                mismatch.actual.1
            )));
        }
    };
    if let Some(out) = &args.out {
        // The sizes match (compare succeeded), so the diff image can be drawn.
        let written = diff_image(&expected, &actual, &tolerance)
            .map_err(|e| e.to_string())
            .and_then(|image| write_png(out, &image).map_err(|e| e.to_string()));
        if let Err(error) = written {
            return Ok(trouble(format_args!("diff image: {error}")));
        }
    }
    if args.json {
        println!("{}", serde_json::to_string(&json_report(&stats, &tolerance))?);
    } else {
        print_text(&stats, &tolerance);
    }
    Ok(if stats.pass { ExitCode::SUCCESS } else { ExitCode::from(DIFFERENT) })
}

fn json_report(stats: &DiffStats, tolerance: &Tolerance) -> JsonReport {
    JsonReport {
        metric: Some(tolerance.metric.name()).filter(|name| *name != MetricName::Exact),
        differing_pixels: stats.differing_pixels,
        anti_aliased_pixels: match tolerance.metric.name() {
            MetricName::Yiq | MetricName::Oklab => Some(stats.anti_aliased_pixels),
            _ => None,
        },
        ratio: stats.ratio,
        max_delta: stats.max_delta,
        mean_delta: stats.mean_delta,
        psnr: stats.psnr,
        pass: stats.pass,
        flip: stats.flip,
    }
}

fn print_text(stats: &DiffStats, tolerance: &Tolerance) {
    let total = u64::from(stats.width) * u64::from(stats.height);
    println!("differing pixels: {} of {total} ({:.6} %)", stats.differing_pixels, stats.ratio * 100.0);
    if tolerance.ignore_anti_aliasing {
        println!("anti-aliased pixels ignored: {}", stats.anti_aliased_pixels);
    }
    if let Some(flip) = &stats.flip {
        println!("FLIP mean: {:.6}", flip.mean);
        println!("FLIP weighted median: {:.6}", flip.weighted_median);
        println!("FLIP weighted quartiles: {:.6} {:.6}", flip.first_quartile, flip.third_quartile);
        println!("FLIP max: {:.6}", flip.max);
    }
    println!("max channel delta: {}", stats.max_delta);
    println!("mean channel delta: {:.6}", stats.mean_delta);
    match stats.psnr {
        Some(psnr) => println!("PSNR: {psnr:.4} dB"),
        None => println!("PSNR: inf"),
    }
    println!("result: {} ({tolerance})", if stats.pass { "pass" } else { "FAIL" });
}

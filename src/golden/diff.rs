//! Comparing two images: the differing-pixel count and summary statistics.

use image::RgbaImage;
use rayon::prelude::*;

use super::aa::anti_aliased_in_both;
use super::flip::{FlipFigures, FlipMap};
use super::metric::{FlipPass, Metric};
use super::pixelmatch::{Distance, Pixelmatch, Verdict};
use super::tolerance::Tolerance;

/// The two images do not have the same size.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("size mismatch: expected is {}×{}, actual is {}×{}", expected.0, expected.1, actual.0, actual.1)]
pub struct SizeMismatch {
    /// Width and height of the expected image.
    pub expected: (u32, u32),
    /// Width and height of the actual image.
    pub actual: (u32, u32),
}

/// What [`compare`] found.
///
/// `differing_pixels` and `pass` follow the [`Tolerance`]; `max_delta`,
/// `mean_delta` and `psnr` describe the raw channel differences of the whole
/// image (all four channels of every pixel, pixels transparent in both
/// images counting as equal), whatever the threshold and anti-aliasing setting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiffStats {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Pixels with a channel difference above the threshold, not counting ignored anti-aliasing.
    pub differing_pixels: u64,
    /// Pixels above the threshold that were ignored as anti-aliased edges (0 unless asked for).
    pub anti_aliased_pixels: u64,
    /// `differing_pixels / (width · height)`, 0 for an empty image.
    pub ratio: f64,
    /// The largest absolute channel difference, 0..=255.
    pub max_delta: u8,
    /// The mean absolute channel difference over all channels of all pixels.
    pub mean_delta: f64,
    /// Peak signal-to-noise ratio in dB, `10 · log10(255² / MSE)` over all
    /// channels; `None` when the images are equal (PSNR is infinite).
    pub psnr: Option<f64>,
    /// Whether the images pass: `differing_pixels` within the tolerance's
    /// limit, or for FLIP its mean or percentile within the threshold.
    pub pass: bool,
    /// FLIP's figures when the metric is [`Metric::Flip`].
    pub flip: Option<FlipFigures>,
}

impl DiffStats {
    /// One line for a person, e.g. `3 differing pixels (0.0120 %), max channel
    /// delta 40, mean 0.0100, PSNR 51.20 dB` (`PSNR inf dB` when equal).
    pub fn summary_line(&self) -> String {
        let psnr = self.psnr.map_or("inf".to_string(), |p| format!("{p:.2}"));
        let mut line = format!(
            "{} differing pixels ({:.4} %), max channel delta {}, mean {:.4}, PSNR {psnr} dB",
            self.differing_pixels,
            self.ratio * 100.0,
            self.max_delta,
            self.mean_delta
        );
        if self.anti_aliased_pixels > 0 {
            line.push_str(&format!(", {} anti-aliased pixels ignored", self.anti_aliased_pixels));
        }
        if let Some(f) = &self.flip {
            line.push_str(&format!(
                ", FLIP mean {:.6}, weighted median {:.6}, quartiles {:.6}/{:.6}, max {:.6}",
                f.mean, f.weighted_median, f.first_quartile, f.third_quartile, f.max
            ));
        }
        line
    }
}

/// Compares `expected` with `actual` under `tolerance`.
///
/// Deterministic: the counts and sums are integers, so the row-parallel
/// reduction gives the same result on any number of threads.
///
/// ```
/// use gimbal::golden::{compare, Tolerance};
/// use image::{Rgba, RgbaImage};
/// let a = RgbaImage::from_pixel(3, 3, Rgba([0, 0, 0, 255]));
/// let stats = compare(&a, &a, &Tolerance::exact()).unwrap();
/// assert_eq!((stats.differing_pixels, stats.max_delta, stats.psnr), (0, 0, None));
/// assert!(compare(&a, &RgbaImage::new(3, 4), &Tolerance::exact()).is_err());
/// ```
pub fn compare(
    expected: &RgbaImage,
    actual: &RgbaImage,
    tolerance: &Tolerance,
) -> Result<DiffStats, SizeMismatch> {
    if expected.dimensions() != actual.dimensions() {
        return Err(SizeMismatch { expected: expected.dimensions(), actual: actual.dimensions() });
    }
    let (width, height) = expected.dimensions();
    let pixels = u64::from(width) * u64::from(height);
    if let Metric::Flip(rule) = tolerance.metric {
        // Validated rules have a positive ppd; a hand-built bad one fails the image.
        let map = FlipMap::evaluate(expected, actual, rule.pixels_per_degree).ok();
        let tally = tally_images(expected, actual, &Classifier::Exact(&Tolerance::EXACT));
        return Ok(flip_stats(expected, tally, map.as_ref(), rule.pass));
    }
    let classifier = match tolerance.metric {
        Metric::Yiq { threshold } => {
            Classifier::pixelmatch(expected, actual, Distance::Yiq { threshold }, tolerance)
        }
        Metric::Oklab { threshold } => {
            Classifier::pixelmatch(expected, actual, Distance::Oklab { threshold }, tolerance)
        }
        _ => Classifier::Exact(tolerance),
    };
    let tally = tally_images(expected, actual, &classifier);
    let channels = pixels * 4;
    let ratio = if pixels == 0 { 0.0 } else { tally.differing as f64 / pixels as f64 };
    let mean_delta = if channels == 0 { 0.0 } else { tally.sum_abs as f64 / channels as f64 };
    Ok(DiffStats {
        width,
        height,
        differing_pixels: tally.differing,
        anti_aliased_pixels: tally.anti_aliased,
        ratio,
        max_delta: tally.max,
        mean_delta,
        psnr: psnr(tally.sum_squared, channels),
        pass: tolerance.limit.allows(tally.differing, pixels),
        flip: None,
    })
}

/// The stats of a FLIP comparison: raw channel figures from `tally`, the
/// count of pixels whose FLIP error exceeds the pass threshold, and the pass rule.
fn flip_stats(expected: &RgbaImage, tally: Tally, map: Option<&FlipMap>, pass: FlipPass) -> DiffStats {
    let (width, height) = expected.dimensions();
    let pixels = u64::from(width) * u64::from(height);
    let channels = pixels * 4;
    let max = pass.max();
    let differing = map.map_or(pixels, |m| m.errors.iter().filter(|&&e| f64::from(e) > max).count() as u64);
    let passes = map.is_some_and(|m| match pass {
        FlipPass::Mean { max } => m.figures.mean <= max,
        FlipPass::Percentile { percentile, max } => {
            FlipFigures::weighted_percentile_of(&m.errors, percentile) <= max
        }
    });
    DiffStats {
        width,
        height,
        differing_pixels: differing,
        anti_aliased_pixels: 0,
        ratio: if pixels == 0 { 0.0 } else { differing as f64 / pixels as f64 },
        max_delta: tally.max,
        mean_delta: if channels == 0 { 0.0 } else { tally.sum_abs as f64 / channels as f64 },
        psnr: psnr(tally.sum_squared, channels),
        pass: passes,
        flip: map.map(|m| m.figures),
    }
}

/// What decides, per pixel whose bytes differ, whether it counts.
pub(crate) enum Classifier<'a> {
    /// gimbal's per-channel threshold (and AA in both images).
    Exact(&'a Tolerance),
    /// pixelmatch's verdict.
    Pixelmatch(Pixelmatch<'a>),
}

impl<'a> Classifier<'a> {
    /// A pixelmatch classifier; the images have the same size.
    pub(crate) fn pixelmatch(
        expected: &'a RgbaImage,
        actual: &'a RgbaImage,
        distance: Distance,
        tolerance: &'a Tolerance,
    ) -> Self {
        let (w, h) = (expected.width() as usize, expected.height() as usize);
        let include_aa = !tolerance.ignore_anti_aliasing;
        match Pixelmatch::new(expected.as_raw(), actual.as_raw(), w, h, distance, include_aa) {
            Some(matcher) => Self::Pixelmatch(matcher),
            None => Self::Exact(tolerance), // unreachable: same-sized RgbaImages always fit
        }
    }

    /// The class of a pixel whose bytes differ and which is not transparent in both.
    #[inline]
    pub(crate) fn class(
        &self,
        expected: &RgbaImage,
        actual: &RgbaImage,
        at: (u32, u32),
        max_channel_delta: u8,
    ) -> PixelClass {
        match self {
            Self::Exact(tolerance) => classify(expected, actual, at, max_channel_delta, tolerance),
            Self::Pixelmatch(matcher) => match matcher.verdict(at.0 as usize, at.1 as usize) {
                Verdict::Equal => PixelClass::Equal,
                Verdict::AntiAliased => PixelClass::AntiAliased,
                Verdict::Differs => PixelClass::Differs,
            },
        }
    }
}

/// PSNR in dB from the sum of squared channel differences; `None` when it is 0.
fn psnr(sum_squared: u64, channels: u64) -> Option<f64> {
    if sum_squared == 0 || channels == 0 {
        return None;
    }
    let mse = sum_squared as f64 / channels as f64;
    Some(10.0 * libm::log10(255.0 * 255.0 / mse))
}

/// How a pixel compares, as the tally and the diff image both see it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum PixelClass {
    /// Same bytes, transparent in both, or every channel within the threshold.
    Equal,
    /// Above the threshold but an anti-aliased edge in both images, and ignored.
    AntiAliased,
    /// A difference that counts.
    Differs,
}

/// Classifies a pixel whose bytes differ and which is not transparent in
/// both images; `max_channel_delta` is its largest absolute channel difference.
pub(crate) fn classify(
    expected: &RgbaImage,
    actual: &RgbaImage,
    (x, y): (u32, u32),
    max_channel_delta: u8,
    tolerance: &Tolerance,
) -> PixelClass {
    if max_channel_delta <= tolerance.threshold {
        PixelClass::Equal
    } else if tolerance.ignore_anti_aliasing && anti_aliased_in_both(expected, actual, x, y) {
        PixelClass::AntiAliased
    } else {
        PixelClass::Differs
    }
}

/// Integer sums for a run of pixels; merging is exact, so order cannot matter.
#[derive(Debug, Clone, Copy, Default)]
struct Tally {
    differing: u64,
    anti_aliased: u64,
    max: u8,
    sum_abs: u64,
    sum_squared: u64,
}

impl Tally {
    fn merge(self, other: Self) -> Self {
        Self {
            differing: self.differing + other.differing,
            anti_aliased: self.anti_aliased + other.anti_aliased,
            max: self.max.max(other.max),
            sum_abs: self.sum_abs + other.sum_abs,
            sum_squared: self.sum_squared + other.sum_squared,
        }
    }
}

/// Tallies all rows in parallel. The images have the same size.
fn tally_images(expected: &RgbaImage, actual: &RgbaImage, classifier: &Classifier<'_>) -> Tally {
    let row_bytes = expected.width() as usize * 4;
    if row_bytes == 0 || expected.height() == 0 {
        return Tally::default();
    }
    expected
        .as_raw()
        .par_chunks_exact(row_bytes)
        .zip(actual.as_raw().par_chunks_exact(row_bytes))
        .enumerate()
        .map(|(y, (expected_row, actual_row))| {
            tally_row(expected, actual, y as u32, expected_row, actual_row, classifier)
        })
        .reduce(Tally::default, Tally::merge)
}

/// Pixels per block in the row scan: equal blocks are skipped with one slice compare.
const BLOCK_PIXELS: usize = 16;

/// The hot loop over one row.
///
/// Invariants: both rows hold `width · 4` bytes of the same row `y`; no
/// allocation; an equal row costs one memcmp, an equal block of
/// `BLOCK_PIXELS` one short compare, an equal pixel one 4-byte compare.
fn tally_row(
    expected: &RgbaImage,
    actual: &RgbaImage,
    y: u32,
    expected_row: &[u8],
    actual_row: &[u8],
    classifier: &Classifier<'_>,
) -> Tally {
    let mut tally = Tally::default();
    if expected_row == actual_row {
        return tally; // whole-row fast path
    }
    let block_bytes = BLOCK_PIXELS * 4;
    let blocks = expected_row.chunks(block_bytes).zip(actual_row.chunks(block_bytes));
    for (block, (expected_block, actual_block)) in blocks.enumerate() {
        if expected_block == actual_block {
            continue; // equal block fast path
        }
        let first_x = block * BLOCK_PIXELS;
        let pixels = expected_block.chunks_exact(4).zip(actual_block.chunks_exact(4));
        for (offset, (e, a)) in pixels.enumerate() {
            if pixel_word(e) != pixel_word(a) {
                tally_pixel(&mut tally, expected, actual, ((first_x + offset) as u32, y), e, a, classifier);
            }
        }
    }
    tally
}

/// Adds one pixel whose bytes differ to the tally.
#[inline]
fn tally_pixel(
    tally: &mut Tally,
    expected: &RgbaImage,
    actual: &RgbaImage,
    at: (u32, u32),
    e: &[u8],
    a: &[u8],
    classifier: &Classifier<'_>,
) {
    if e[3] == 0 && a[3] == 0 {
        return; // transparent in both: the color bytes are invisible
    }
    let mut max_here = 0u8;
    for (&ce, &ca) in e.iter().zip(a) {
        let delta = ce.abs_diff(ca);
        max_here = max_here.max(delta);
        tally.sum_abs += u64::from(delta);
        tally.sum_squared += u64::from(delta) * u64::from(delta);
    }
    tally.max = tally.max.max(max_here);
    match classifier.class(expected, actual, at, max_here) {
        PixelClass::Equal => {}
        PixelClass::AntiAliased => tally.anti_aliased += 1,
        PixelClass::Differs => tally.differing += 1,
    }
}

/// The pixel's four bytes as one word, so an equal pixel is one compare.
#[inline]
pub(crate) fn pixel_word(pixel: &[u8]) -> u32 {
    u32::from_ne_bytes([pixel[0], pixel[1], pixel[2], pixel[3]])
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    #[test]
    fn psnr_of_a_known_error() {
        // One channel off by 255 in a 1×1 image: MSE = 255² / 4, PSNR = 10·log10(4).
        let value = psnr(255 * 255, 4).unwrap();
        assert!((value - 6.020599913279624).abs() < 1e-12, "{value}");
        assert_eq!(psnr(0, 4), None);
    }

    #[test]
    fn sums_and_max_are_exact() {
        let expected = RgbaImage::from_pixel(2, 2, Rgba([10, 10, 10, 255]));
        let mut actual = expected.clone();
        actual.put_pixel(1, 1, Rgba([13, 6, 10, 255])); // deltas 3, 4, 0, 0
        let stats = compare(&expected, &actual, &Tolerance::exact()).unwrap();
        assert_eq!(stats.max_delta, 4);
        assert_eq!(stats.mean_delta, 7.0 / 16.0);
        let mse = 25.0 / 16.0;
        assert_eq!(stats.psnr, Some(10.0 * libm::log10(255.0 * 255.0 / mse)));
        assert_eq!(stats.ratio, 0.25);
    }

    #[test]
    fn empty_images_compare_equal() {
        let empty = RgbaImage::new(0, 0);
        let stats = compare(&empty, &empty, &Tolerance::exact()).unwrap();
        assert_eq!((stats.differing_pixels, stats.ratio, stats.pass), (0, 0.0, true));
    }
}

//! The diff image: where two images differ, drawn for a person to look at.

use image::{Rgba, RgbaImage};

use super::diff::{Classifier, PixelClass, SizeMismatch, pixel_word};
use super::flip::FlipMap;
use super::metric::Metric;
use super::pixelmatch::Distance;
use super::tolerance::Tolerance;

/// Differing pixels: opaque red.
pub const DIFFERS: Rgba<u8> = Rgba([255, 0, 0, 255]);
/// Ignored anti-aliased pixels: opaque yellow (as pixelmatch draws them).
pub const ANTI_ALIASED: Rgba<u8> = Rgba([255, 255, 0, 255]);
/// How much of the expected image's brightness shows through behind the
/// marks (pixelmatch's default `alpha`); the rest is white.
const FADE: f64 = 0.1;

/// Draws the comparison of `expected` and `actual` under `tolerance`: red
/// where a pixel differs, yellow where an anti-aliased difference was
/// ignored, and elsewhere a faded grey copy of the expected image. Opaque.
/// For [`Metric::Flip`] it is FLIP's magma-coloured error map instead.
///
/// ```
/// use gimbal::golden::{diff_image, Tolerance};
/// use image::{Rgba, RgbaImage};
/// let expected = RgbaImage::from_pixel(2, 1, Rgba([0, 0, 0, 255]));
/// let mut actual = expected.clone();
/// actual.put_pixel(1, 0, Rgba([9, 0, 0, 255]));
/// let diff = diff_image(&expected, &actual, &Tolerance::exact()).unwrap();
/// assert_eq!(diff.get_pixel(1, 0).0, [255, 0, 0, 255]);
/// assert_eq!(diff.get_pixel(0, 0).0, [230, 230, 230, 255]); // black, faded to 10 %
/// ```
pub fn diff_image(
    expected: &RgbaImage,
    actual: &RgbaImage,
    tolerance: &Tolerance,
) -> Result<RgbaImage, SizeMismatch> {
    if expected.dimensions() != actual.dimensions() {
        return Err(SizeMismatch { expected: expected.dimensions(), actual: actual.dimensions() });
    }
    let classifier = match tolerance.metric {
        Metric::Exact => Classifier::Exact(tolerance),
        Metric::Yiq { threshold } => {
            Classifier::pixelmatch(expected, actual, Distance::Yiq { threshold }, tolerance)
        }
        Metric::Oklab { threshold } => {
            Classifier::pixelmatch(expected, actual, Distance::Oklab { threshold }, tolerance)
        }
        Metric::Flip(rule) => {
            return Ok(match FlipMap::evaluate(expected, actual, rule.pixels_per_degree) {
                Ok(map) => map.magma_image(),
                // Only a hand-built rule with a bad ppd gets here: show everything as differing.
                Err(_) => RgbaImage::from_pixel(expected.width(), expected.height(), DIFFERS),
            });
        }
    };
    let mut out = RgbaImage::new(expected.width(), expected.height());
    for (x, y, pixel) in out.enumerate_pixels_mut() {
        let (e, a) = (expected.get_pixel(x, y), actual.get_pixel(x, y));
        *pixel = match pixel_class(expected, actual, (x, y), e, a, &classifier) {
            PixelClass::Equal => faded_grey(e),
            PixelClass::AntiAliased => ANTI_ALIASED,
            PixelClass::Differs => DIFFERS,
        };
    }
    Ok(out)
}

/// The same classification the tally in `diff` makes, pixel by pixel.
fn pixel_class(
    expected: &RgbaImage,
    actual: &RgbaImage,
    at: (u32, u32),
    e: &Rgba<u8>,
    a: &Rgba<u8>,
    classifier: &Classifier<'_>,
) -> PixelClass {
    if pixel_word(&e.0) == pixel_word(&a.0) || (e.0[3] == 0 && a.0[3] == 0) {
        return PixelClass::Equal;
    }
    let max_delta = e.0.iter().zip(&a.0).map(|(&p, &q)| p.abs_diff(q)).max().unwrap_or(0);
    classifier.class(expected, actual, at, max_delta)
}

/// pixelmatch's `drawGrayPixel`: the pixel's luma, blended toward white so
/// only `FADE` of it (times its alpha) remains.
fn faded_grey(pixel: &Rgba<u8>) -> Rgba<u8> {
    let [r, g, b, a] = pixel.0;
    let luma = f64::from(r) * 0.29889531 + f64::from(g) * 0.58662247 + f64::from(b) * 0.11448223;
    let weight = FADE * f64::from(a) / 255.0;
    let value = (255.0 + (luma - 255.0) * weight).round().clamp(0.0, 255.0) as u8;
    Rgba([value, value, value, 255])
}

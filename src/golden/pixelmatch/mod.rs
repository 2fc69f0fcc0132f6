//! pixelmatch's perceptual comparisons, reproduced count for count.
//!
//! mapbox/pixelmatch (ISC licence, <https://github.com/mapbox/pixelmatch>)
//! compares two RGBA images pixel by pixel: a pixel differs when its colour
//! distance exceeds the threshold and, unless anti-aliasing is counted
//! (`includeAA`), it does not look like an anti-aliased edge in either image.
//! Two distances exist:
//!
//! * [`yiq`]: pixelmatch 5–7 (and Playwright's `toHaveScreenshot`), translucent
//!   pixels blended over white;
//! * [`oklab`]: pixelmatch 8, translucent pixels blended over a per-pixel
//!   dark/light background.
//!
//! Each is written from the papers pixelmatch cites and from its description,
//! mirroring its f64 arithmetic where the order of operations decides which side
//! of the threshold a pixel lands on. `tests/metrics_reference.rs` runs the
//! real pixelmatch 7.2 and 8.0 on node and checks the counts are equal.

pub mod oklab;
pub mod yiq;

mod antialiased;

use antialiased::{BrightnessDelta, Pixels, antialiased};

/// One of pixelmatch's colour distances with its threshold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Distance {
    /// pixelmatch 5–7, `threshold` in 0..=1.
    Yiq {
        /// pixelmatch's threshold.
        threshold: f64,
    },
    /// pixelmatch 8, `threshold` in 0..=1.
    Oklab {
        /// pixelmatch's threshold.
        threshold: f64,
    },
}

/// How pixelmatch sees one pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Within the threshold.
    Equal,
    /// Beyond it, but anti-aliasing in either image, and not counted.
    AntiAliased,
    /// A counted difference.
    Differs,
}

/// Two same-sized straight RGBA8 images and the distance to compare them with.
#[derive(Clone, Copy)]
pub struct Pixelmatch<'a> {
    expected: Pixels<'a>,
    actual: Pixels<'a>,
    width: usize,
    distance: Distance,
    max_yiq_delta: f64,
    /// Count anti-aliased pixels as differences (pixelmatch's `includeAA: true`).
    include_aa: bool,
}

impl<'a> Pixelmatch<'a> {
    /// Compares `expected` with `actual` (both `width · height · 4` bytes).
    /// `include_aa` is pixelmatch's `includeAA`: `false` skips anti-aliased pixels.
    ///
    /// Returns `None` when the byte counts do not match `width · height · 4`.
    pub fn new(
        expected: &'a [u8],
        actual: &'a [u8],
        width: usize,
        height: usize,
        distance: Distance,
        include_aa: bool,
    ) -> Option<Self> {
        let bytes = width.checked_mul(height)?.checked_mul(4)?;
        if expected.len() != bytes || actual.len() != bytes {
            return None;
        }
        let max_yiq_delta = match distance {
            Distance::Yiq { threshold } => yiq::max_delta(threshold),
            Distance::Oklab { .. } => 0.0,
        };
        Some(Self {
            expected: Pixels::new(expected, width, height),
            actual: Pixels::new(actual, width, height),
            width,
            distance,
            max_yiq_delta,
            include_aa,
        })
    }

    /// Whether the colours differ beyond the threshold, before the AA test.
    /// `index` is the row-major pixel number (pixelmatch 8's background depends on it).
    #[inline]
    pub fn colour_differs(&self, e: [u8; 4], a: [u8; 4], index: usize) -> bool {
        match self.distance {
            Distance::Yiq { .. } => yiq::differs(e, a, self.max_yiq_delta),
            Distance::Oklab { threshold } => oklab::differs(e, a, index, threshold),
        }
    }

    /// pixelmatch's verdict on pixel `(x, y)`.
    #[inline]
    pub fn verdict(&self, x: usize, y: usize) -> Verdict {
        let (e, a) = (self.expected.get(x, y), self.actual.get(x, y));
        if e == a || !self.colour_differs(e, a, y * self.width + x) {
            return Verdict::Equal;
        }
        if self.include_aa {
            return Verdict::Differs;
        }
        let brightness: BrightnessDelta = match self.distance {
            Distance::Yiq { .. } => yiq::brightness_delta,
            Distance::Oklab { .. } => oklab::brightness_delta,
        };
        let (ex, ac) = (self.expected, self.actual);
        if antialiased(ex, x, y, ex, ac, brightness) || antialiased(ac, x, y, ac, ex, brightness) {
            Verdict::AntiAliased
        } else {
            Verdict::Differs
        }
    }
}

/// pixelmatch's return value: the number of differing pixels of two images
/// of `width · height` RGBA8 pixels; `None` when the sizes do not match.
/// (The library counts inside [`compare`](super::compare); this is the tests' view.)
#[cfg(test)]
fn count(
    expected: &[u8],
    actual: &[u8],
    width: usize,
    height: usize,
    distance: Distance,
    include_aa: bool,
) -> Option<u64> {
    let matcher = Pixelmatch::new(expected, actual, width, height, distance, include_aa)?;
    let mut differing = 0;
    for y in 0..height {
        for x in 0..width {
            differing += u64::from(matcher.verdict(x, y) == Verdict::Differs);
        }
    }
    Some(differing)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn count_finds_the_pixel_that_turned_black() {
        let expected = [255u8; 4 * 4];
        let mut actual = expected;
        actual[4..8].copy_from_slice(&[0, 0, 0, 255]); // pixel 1 turns black
        let yiq = Distance::Yiq { threshold: 0.1 };
        assert_eq!(count(&expected, &actual, 2, 2, yiq, true), Some(1));
        assert_eq!(count(&expected, &actual, 2, 3, yiq, true), None);
    }
}

//! pixelmatch's anti-aliasing detector, after V. Vyšniauskas, "Anti-aliased
//! Pixel and Intensity Slope Detector" (2009), as mapbox/pixelmatch 7 and 8
//! (ISC licence) implement it. Unlike gimbal's `exact --aa` test
//! ([`crate::golden::aa`]), pixelmatch skips a differing pixel when it looks
//! anti-aliased in **either** image; these functions give its counts.
//!
//! A pixel looks anti-aliased when, among its (up to 8) neighbours, at most
//! two have zero brightness difference to it (a pixel on the border starts
//! the count at one), some are darker and some brighter, and the darkest or
//! the brightest (the first one met when visiting columns outside, rows
//! inside) has three or more neighbours with exactly its RGBA bytes in both images.

/// Borrowed straight RGBA8 pixels of one image.
#[derive(Clone, Copy)]
pub(crate) struct Pixels<'a> {
    bytes: &'a [u8],
    width: usize,
    height: usize,
}

impl<'a> Pixels<'a> {
    /// `bytes` holds `width · height · 4` bytes.
    pub(crate) fn new(bytes: &'a [u8], width: usize, height: usize) -> Self {
        Self { bytes, width, height }
    }

    #[inline]
    pub(crate) fn get(&self, x: usize, y: usize) -> [u8; 4] {
        let i = (y * self.width + x) * 4;
        [self.bytes[i], self.bytes[i + 1], self.bytes[i + 2], self.bytes[i + 3]]
    }

    /// The clipped 3×3 neighbourhood's column and row ranges, and whether
    /// `(x, y)` lies on the image border.
    #[inline]
    fn around(&self, x: usize, y: usize) -> (usize, usize, usize, usize, bool) {
        let (x0, y0) = (x.saturating_sub(1), y.saturating_sub(1));
        let (x2, y2) = ((x + 1).min(self.width - 1), (y + 1).min(self.height - 1));
        let border = x == x0 || x == x2 || y == y0 || y == y2;
        (x0, x2, y0, y2, border)
    }
}

/// Which pixelmatch's brightness step the detector uses.
pub(crate) type BrightnessDelta = fn([u8; 4], [u8; 4]) -> f64;

/// Whether `(x, y)` looks anti-aliased in `image`, with `a` and `b` (the two
/// compared images) both confirming the flat sibling.
pub(crate) fn antialiased(
    image: Pixels<'_>,
    x: usize,
    y: usize,
    a: Pixels<'_>,
    b: Pixels<'_>,
    brightness: BrightnessDelta,
) -> bool {
    let (x0, x2, y0, y2, border) = image.around(x, y);
    let centre = image.get(x, y);
    let mut zeroes = usize::from(border);
    let (mut min, mut max) = (0.0f64, 0.0f64);
    let (mut min_at, mut max_at) = ((0, 0), (0, 0));
    for nx in x0..=x2 {
        for ny in y0..=y2 {
            if nx == x && ny == y {
                continue;
            }
            let delta = brightness(centre, image.get(nx, ny));
            if delta == 0.0 {
                zeroes += 1;
                if zeroes > 2 {
                    return false;
                }
            } else if delta < min {
                min = delta;
                min_at = (nx, ny);
            } else if delta > max {
                max = delta;
                max_at = (nx, ny);
            }
        }
    }
    if min == 0.0 || max == 0.0 {
        return false;
    }
    let flat = |(px, py): (usize, usize)| has_many_siblings(a, px, py) && has_many_siblings(b, px, py);
    flat(min_at) || flat(max_at)
}

/// Whether `(x, y)` has three or more neighbours with exactly its RGBA bytes
/// (a border pixel starts the count at one).
fn has_many_siblings(image: Pixels<'_>, x: usize, y: usize) -> bool {
    let (x0, x2, y0, y2, border) = image.around(x, y);
    let centre = image.get(x, y);
    let mut zeroes = usize::from(border);
    for nx in x0..=x2 {
        for ny in y0..=y2 {
            if (nx != x || ny != y) && image.get(nx, ny) == centre {
                zeroes += 1;
                if zeroes > 2 {
                    return true;
                }
            }
        }
    }
    false
}

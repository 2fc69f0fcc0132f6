//! pixelmatch's anti-aliasing detector ("Anti-aliased Pixel and Intensity
//! Slope Detector", V. Vyšniauskas, 2009, as implemented by mapbox/pixelmatch).
//!
//! A pixel looks like an anti-aliased edge when, among its 8 neighbours,
//! * at most two have exactly its color (more means it sits in a flat area;
//!   a pixel on the image border starts with one such "equal" neighbour, as
//!   in pixelmatch), and
//! * there is both a darker and a brighter neighbour (by brightness, colors
//!   blended over white by their alpha), and
//! * the darkest or the brightest neighbour "has many siblings" (three or
//!   more equal neighbours of its own) in **both** images: it is a flat
//!   interior on one side of the edge, not noise.
//!
//! pixelmatch ignores a pixel when it looks anti-aliased in *either* image.
//! gimbal is stricter, as its issue asks: the pixel must look anti-aliased in
//! **both** images ([`anti_aliased_in_both`]). An edge that moved by a
//! subpixel passes; an edge that appeared where the other image is flat
//! (a missing shape) is still a difference.

use image::RgbaImage;

/// Whether pixel `(x, y)` is an anti-aliased edge in both images, judged by
/// pixelmatch's test on each image with the other as the sibling check partner.
///
/// `(x, y)` must lie inside both images, which must have the same size;
/// otherwise the answer is `false`.
pub fn anti_aliased_in_both(a: &RgbaImage, b: &RgbaImage, x: u32, y: u32) -> bool {
    if a.dimensions() != b.dimensions() || x >= a.width() || y >= a.height() {
        return false;
    }
    anti_aliased(a, b, x, y) && anti_aliased(b, a, x, y)
}

/// Borrowed RGBA8 pixels with their width, read by index: this runs for
/// every differing pixel, so it avoids per-access bounds juggling.
#[derive(Clone, Copy)]
struct View<'a> {
    bytes: &'a [u8],
    width: usize,
    height: usize,
}

impl<'a> View<'a> {
    fn new(image: &'a RgbaImage) -> Self {
        Self { bytes: image.as_raw(), width: image.width() as usize, height: image.height() as usize }
    }

    /// The pixel's bytes; `(x, y)` is inside the image.
    #[inline]
    fn pixel(&self, x: usize, y: usize) -> [u8; 4] {
        let i = (y * self.width + x) * 4;
        [self.bytes[i], self.bytes[i + 1], self.bytes[i + 2], self.bytes[i + 3]]
    }

    fn on_border(&self, x: usize, y: usize) -> bool {
        x == 0 || y == 0 || x + 1 == self.width || y + 1 == self.height
    }

    /// The inclusive neighbourhood ranges of `(x, y)`, clipped to the image.
    fn around(
        &self,
        x: usize,
        y: usize,
    ) -> (std::ops::RangeInclusive<usize>, std::ops::RangeInclusive<usize>) {
        (
            x.saturating_sub(1)..=(x + 1).min(self.width - 1),
            y.saturating_sub(1)..=(y + 1).min(self.height - 1),
        )
    }
}

/// pixelmatch's `antialiased(img, x, y, …, img2)`: is `(x, y)` an
/// anti-aliased edge pixel in `image`, with `other` confirming the siblings?
/// The caller guarantees `(x, y)` is inside both images of equal size.
fn anti_aliased(image: &RgbaImage, other: &RgbaImage, x: u32, y: u32) -> bool {
    let (image, other) = (View::new(image), View::new(other));
    let (x, y) = (x as usize, y as usize);
    let centre = image.pixel(x, y);
    let centre_luma = luma_over_white(centre);
    let mut equal = usize::from(image.on_border(x, y));
    let mut darkest: Option<(f64, usize, usize)> = None;
    let mut brightest: Option<(f64, usize, usize)> = None;
    let (xs, ys) = image.around(x, y);
    // Columns outside, rows inside: pixelmatch's visiting order, which decides ties.
    for nx in xs {
        for ny in ys.clone() {
            if (nx, ny) == (x, y) {
                continue;
            }
            let neighbour = image.pixel(nx, ny);
            // Positive when the neighbour is darker than the centre.
            let delta = if neighbour == centre { 0.0 } else { centre_luma - luma_over_white(neighbour) };
            if delta == 0.0 {
                equal += 1;
                if equal > 2 {
                    return false; // a flat area, not an edge
                }
            } else if delta < darkest.map_or(0.0, |d| d.0) {
                darkest = Some((delta, nx, ny));
            } else if delta > brightest.map_or(0.0, |b| b.0) {
                brightest = Some((delta, nx, ny));
            }
        }
    }
    // pixelmatch names these by the sign of `centre − neighbour`; what
    // matters is that both signs occur and one side is a flat interior.
    let (Some((_, x0, y0)), Some((_, x1, y1))) = (darkest, brightest) else {
        return false;
    };
    let flat_in_both = |px, py| has_many_siblings(image, px, py) && has_many_siblings(other, px, py);
    flat_in_both(x0, y0) || flat_in_both(x1, y1)
}

/// Whether `(x, y)` has three or more neighbours with exactly its RGBA bytes
/// (a border pixel starts the count at one, as in pixelmatch).
fn has_many_siblings(image: View<'_>, x: usize, y: usize) -> bool {
    let centre = image.pixel(x, y);
    let mut equal = usize::from(image.on_border(x, y));
    let (xs, ys) = image.around(x, y);
    for nx in xs {
        for ny in ys.clone() {
            if (nx, ny) != (x, y) && image.pixel(nx, ny) == centre {
                equal += 1;
                if equal > 2 {
                    return true;
                }
            }
        }
    }
    false
}

/// pixelmatch's `colorDelta(…, yOnly = true)`: the difference of YIQ luma,
/// each color first blended over white by its alpha. Exactly 0 for equal bytes.
/// (`anti_aliased` inlines it to blend the centre only once.)
#[cfg(test)]
fn brightness_delta(p: [u8; 4], q: [u8; 4]) -> f64 {
    if p == q {
        return 0.0;
    }
    luma_over_white(p) - luma_over_white(q)
}

fn luma_over_white([r, g, b, a]: [u8; 4]) -> f64 {
    let luma = |r: f64, g: f64, b: f64| r * 0.29889531 + g * 0.58662247 + b * 0.11448223;
    if a == 255 {
        // Opaque: blending is the identity (pixelmatch skips it too), and this is the common case.
        return luma(f64::from(r), f64::from(g), f64::from(b));
    }
    let alpha = f64::from(a) / 255.0;
    let blend = |c: u8| 255.0 + (f64::from(c) - 255.0) * alpha;
    luma(blend(r), blend(g), blend(b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    fn flat(width: u32, height: u32, value: u8) -> RgbaImage {
        RgbaImage::from_pixel(width, height, Rgba([value, value, value, 255]))
    }

    #[test]
    fn a_flat_image_has_no_anti_aliased_pixel() {
        let image = flat(5, 5, 200);
        for (x, y) in [(0, 0), (2, 2), (4, 4), (0, 3)] {
            assert!(!anti_aliased_in_both(&image, &image, x, y));
        }
    }

    #[test]
    fn an_isolated_dot_is_not_anti_aliasing() {
        // A single dark dot on white has only brighter neighbours: no slope.
        let mut image = flat(5, 5, 255);
        image.put_pixel(2, 2, Rgba([0, 0, 0, 255]));
        assert!(!anti_aliased(&image, &image, 2, 2));
    }

    #[test]
    fn the_sibling_check_needs_the_other_image_too() {
        // Edge in `a`; in `b` the dark side is noisy so it has no flat siblings.
        let mut a = flat(7, 5, 255);
        for y in 0..5 {
            a.put_pixel(3, y, Rgba([128, 128, 128, 255]));
            for x in 4..7 {
                a.put_pixel(x, y, Rgba([0, 0, 0, 255]));
            }
        }
        let mut b = flat(7, 5, 255);
        for y in 0..5 {
            for x in 3..7 {
                let v = (x * 37 + y * 11) as u8; // all distinct nearby
                b.put_pixel(x, y, Rgba([v, v, v, 255]));
            }
        }
        // The bright side (column 2) is flat in both, so `a` still sees an edge...
        assert!(anti_aliased(&a, &b, 3, 2));
        // ...but if the white side is noisy in `b` too, nothing confirms it.
        for y in 0..5 {
            for x in 0..3 {
                let v = (x * 53 + y * 29 + 7) as u8;
                b.put_pixel(x, y, Rgba([v, v, v, 255]));
            }
        }
        assert!(!anti_aliased(&a, &b, 3, 2));
    }

    #[test]
    fn brightness_blends_alpha_over_white() {
        // Fully transparent anything is white once blended: no brightness step.
        assert_eq!(brightness_delta([0, 0, 0, 0], [255, 255, 255, 255]), 0.0);
        // Opaque black is darker than white by the full luma (weights sum to ~1).
        let delta = brightness_delta([0, 0, 0, 255], [255, 255, 255, 255]);
        assert!((delta + 255.0).abs() < 1e-5, "{delta}");
    }

    #[test]
    fn an_edge_in_one_image_only_is_not_ignored() {
        // `a` has a soft edge at column 3; `b` is flat white there (the shape is gone).
        let mut a = flat(8, 5, 255);
        for y in 0..5 {
            a.put_pixel(3, y, Rgba([128, 128, 128, 255]));
            for x in 4..8 {
                a.put_pixel(x, y, Rgba([0, 0, 0, 255]));
            }
        }
        let mut b = a.clone();
        for y in 0..5 {
            for x in 3..8 {
                b.put_pixel(x, y, Rgba([255, 255, 255, 255]));
            }
        }
        // pixelmatch alone (either image) would call it anti-aliasing...
        assert!(anti_aliased(&a, &b, 3, 2));
        // ...gimbal asks for both, and `b` is flat there.
        assert!(!anti_aliased(&b, &a, 3, 2));
        assert!(!anti_aliased_in_both(&a, &b, 3, 2));
    }

    #[test]
    fn mismatched_sizes_or_outside_points_are_never_anti_aliased() {
        let a = flat(4, 4, 0);
        let b = flat(5, 4, 0);
        assert!(!anti_aliased_in_both(&a, &b, 1, 1));
        assert!(!anti_aliased_in_both(&a, &a, 4, 0));
    }

    #[test]
    fn an_edge_pixel_is_anti_aliased_in_both_and_the_flat_side_is_not() {
        use image::{Rgba, RgbaImage};
        // A vertical edge: white | grey | black, three pixels wide.
        let mut a = RgbaImage::from_pixel(6, 5, Rgba([255, 255, 255, 255]));
        let mut b = a.clone();
        for y in 0..5 {
            a.put_pixel(2, y, Rgba([128, 128, 128, 255]));
            b.put_pixel(2, y, Rgba([90, 90, 90, 255]));
            for x in 3..6 {
                a.put_pixel(x, y, Rgba([0, 0, 0, 255]));
                b.put_pixel(x, y, Rgba([0, 0, 0, 255]));
            }
        }
        assert!(anti_aliased_in_both(&a, &b, 2, 2));
        assert!(!anti_aliased_in_both(&a, &b, 4, 2));
    }
}

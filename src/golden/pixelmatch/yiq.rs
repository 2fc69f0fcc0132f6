//! pixelmatch 5–7's colour distance: the squared YIQ difference of
//! Y. Kotsarenko and F. Ramos, "Measuring perceived color difference using
//! YIQ NTSC transmission color space in mobile applications" (2010), as
//! mapbox/pixelmatch (ISC licence) uses it, with translucent pixels blended
//! over white (pixelmatch 5 and 6, Playwright's copy, pixelmatch 7 with
//! `checkerboard: false`).
//!
//! The arithmetic follows pixelmatch 7.2's order of f64 operations, so that
//! a pixel right at the threshold lands on the same side: the blend is
//! folded into the channel differences, `Δc = (c₁·a₁ − c₂·a₂ − 255·Δa) / 255`,
//! and the products and sums are taken left to right as JavaScript does.

/// The largest possible YIQ distance (black against white), pixelmatch's 35215.
pub const MAX_DELTA: f64 = 35215.0;

/// The squared YIQ distance that `threshold` (0..=1) allows: `35215 · t · t`,
/// multiplied in pixelmatch's order.
#[inline]
pub fn max_delta(threshold: f64) -> f64 {
    MAX_DELTA * threshold * threshold
}

/// The channel differences of two straight RGBA8 pixels after blending both
/// over white by their alpha (identity when both are opaque).
#[inline]
fn blended_differences(p: [u8; 4], q: [u8; 4]) -> [f64; 3] {
    let [r1, g1, b1, a1] = p.map(f64::from);
    let [r2, g2, b2, a2] = q.map(f64::from);
    if p[3] < 255 || q[3] < 255 {
        let da = a1 - a2;
        // Integers up to 65025 are exact in f64; only the division rounds.
        [
            (r1 * a1 - r2 * a2 - 255.0 * da) / 255.0,
            (g1 * a1 - g2 * a2 - 255.0 * da) / 255.0,
            (b1 * a1 - b2 * a2 - 255.0 * da) / 255.0,
        ]
    } else {
        [r1 - r2, g1 - g2, b1 - b2]
    }
}

/// The YIQ luma of channel differences (Rec. 601 weights as pixelmatch writes them).
#[inline]
fn luma([dr, dg, db]: [f64; 3]) -> f64 {
    dr * 0.29889531 + dg * 0.58662247 + db * 0.11448223
}

/// pixelmatch's `colorDelta`: the weighted squared YIQ difference of `p`
/// and `q`, negative when `q` is darker (the luma difference `p − q` is positive).
#[inline]
pub fn color_delta(p: [u8; 4], q: [u8; 4]) -> f64 {
    if p == q {
        return 0.0;
    }
    let d = blended_differences(p, q);
    let y = luma(d);
    let i = d[0] * 0.59597799 - d[1] * 0.27417610 - d[2] * 0.32180189;
    let q = d[0] * 0.21147017 - d[1] * 0.52261711 + d[2] * 0.31114694;
    let delta = 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q;
    if y > 0.0 { -delta } else { delta }
}

/// Whether `p` and `q` differ beyond `max_delta` (from [`max_delta`]).
#[inline]
pub fn differs(p: [u8; 4], q: [u8; 4], max_delta: f64) -> bool {
    color_delta(p, q).abs() > max_delta
}

/// pixelmatch 7's `brightnessDelta` for the anti-aliasing detector: the luma
/// difference `centre − neighbour`, blended over white; exactly 0 for equal bytes.
#[inline]
pub fn brightness_delta(centre: [u8; 4], neighbour: [u8; 4]) -> f64 {
    if centre == neighbour {
        return 0.0;
    }
    luma(blended_differences(centre, neighbour))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn threshold_scales_quadratically() {
        assert_eq!(max_delta(1.0), 35215.0);
        assert_eq!(max_delta(0.1), 35215.0 * 0.1 * 0.1);
        assert_eq!(max_delta(0.0), 0.0);
    }

    #[test]
    fn transparent_pixels_blend_to_white() {
        // Fully transparent black is white once blended: no difference to opaque white.
        assert_eq!(color_delta([0, 0, 0, 0], [255, 255, 255, 255]), 0.0);
        // Two fully transparent pixels of any colour are equal.
        assert_eq!(color_delta([9, 80, 3, 0], [200, 1, 77, 0]), 0.0);
    }

    #[test]
    fn sign_says_which_is_brighter() {
        // p brighter than q: luma difference positive, pixelmatch returns it negative.
        assert!(color_delta([200, 200, 200, 255], [100, 100, 100, 255]) < 0.0);
        assert!(color_delta([100, 100, 100, 255], [200, 200, 200, 255]) > 0.0);
        assert!(brightness_delta([200, 200, 200, 255], [100, 100, 100, 255]) > 0.0);
    }

    #[test]
    fn black_against_white_is_pure_luma() {
        let black = [0, 0, 0, 255];
        let white = [255, 255, 255, 255];
        // Black against white: pure luma, 0.5053 · 255² ≈ 32857 (35215 is the most any pair reaches).
        assert!((color_delta(white, black).abs() - 0.5053 * 255.0 * 255.0).abs() < 1.0);
        assert!(color_delta(white, black) < 0.0); // the second is darker
        assert_eq!(color_delta(black, black), 0.0);
    }
}

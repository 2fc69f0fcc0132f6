//! pixelmatch 8's colour distance: HyAB (Abasi, Amani Tehran and Fairchild,
//! "Distance metrics for very large color differences", 2019: `|ΔL| + √(Δa² + Δb²)`)
//! in Björn Ottosson's OKLab (2020, <https://bottosson.github.io/posts/oklab/>)
//! with his toe-corrected lightness `Lr`, as mapbox/pixelmatch 8.0 (ISC
//! licence) computes it. Translucent pixels are blended over one of eight
//! dark/light background colours picked per pixel by a Fibonacci hash of
//! the pixel index (pixelmatch 8's "checkerboard"), so a change of alpha alone is seen.
//!
//! To give pixelmatch's counts exactly, the arithmetic is pixelmatch 8's:
//! sRGB decoding through a 256-entry f64 table (linearly interpolated for the
//! fractional channels of blended pixels), the cube root through a
//! 4096-entry table with linear interpolation (an exact cube root below
//! 8/4096, where the curve bends too hard), and the threshold test without
//! the square root: a pixel passes when `|ΔLr| ≤ t` and `Δa² + Δb² ≤ (t − |ΔLr|)²`.

use std::sync::OnceLock;

/// Entries of the cube-root table over 0..=1.
const CBRT_STEPS: usize = 4096;
/// Below this table index the cube root is computed exactly.
const CBRT_EXACT_BELOW: usize = 8;

/// Ottosson's toe constants `k₁`, `k₂` and `k₃ = (1 + k₁) / (1 + k₂)`.
const TOE_K1: f64 = 0.206;
const TOE_K2: f64 = 0.03;

/// The tables pixelmatch 8 builds once.
struct Tables {
    /// sRGB byte → linear, with a repeated 257th entry for interpolation.
    linear: [f64; 257],
    /// `cbrt(i / 4096)` for `i` in 0..=4097.
    cbrt: Vec<f64>,
    /// The sRGB-to-LMS matrix times `linear[i]`, per matrix entry (row-major) and byte.
    lms: [[f64; 256]; 9],
}

/// The linear-sRGB to LMS matrix of OKLab (Ottosson's M₁ for linear sRGB), row-major.
const LMS: [f64; 9] = [
    0.4122214708,
    0.5363325363,
    0.0514459929,
    0.2119034982,
    0.6806995451,
    0.1073969566,
    0.0883024619,
    0.2817188376,
    0.6299787005,
];

fn tables() -> &'static Tables {
    static TABLES: OnceLock<Tables> = OnceLock::new();
    TABLES.get_or_init(|| {
        let mut linear = [0.0; 257];
        for (i, slot) in linear.iter_mut().take(256).enumerate() {
            let c = i as f64 / 255.0;
            *slot = if c <= 0.04045 { c / 12.92 } else { libm::pow((c + 0.055) / 1.055, 2.4) };
        }
        linear[256] = linear[255];
        let cbrt = (0..=CBRT_STEPS + 1).map(|i| libm::cbrt(i as f64 / CBRT_STEPS as f64)).collect();
        let mut lms = [[0.0; 256]; 9];
        for (entry, row) in lms.iter_mut().enumerate() {
            for (byte, slot) in row.iter_mut().enumerate() {
                *slot = LMS[entry] * linear[byte];
            }
        }
        Tables { linear, cbrt, lms }
    })
}

/// sRGB → linear for a fractional channel 0..=255, interpolating the table.
#[inline]
fn linear_of(tables: &Tables, x: f64) -> f64 {
    let i = x as usize; // x ≥ 0: truncation, as `x | 0`
    let lin = &tables.linear;
    lin[i] + (lin[i + 1] - lin[i]) * (x - i as f64)
}

/// The cube root of `x` in 0..≈1 as pixelmatch 8 takes it.
#[inline]
fn cbrt_of(tables: &Tables, x: f64) -> f64 {
    let t = x * CBRT_STEPS as f64;
    let i = t as usize;
    if i < CBRT_EXACT_BELOW {
        return libm::cbrt(x);
    }
    let i = i.min(CBRT_STEPS); // x is at most 1 plus rounding: stay inside the padded table
    tables.cbrt[i] + (tables.cbrt[i + 1] - tables.cbrt[i]) * (t - i as f64)
}

/// Toe-corrected OKLab lightness `Lr` from cube-rooted LMS.
#[inline]
fn lightness([l, m, s]: [f64; 3]) -> f64 {
    let k3 = (1.0 + TOE_K1) / (1.0 + TOE_K2);
    let lightness = 0.2104542553 * l + 0.7936177850 * m - 0.0040720468 * s;
    let x = k3 * lightness - TOE_K1;
    0.5 * (x + (x * x + 4.0 * TOE_K2 * k3 * lightness).sqrt())
}

/// Cube-rooted LMS of an opaque sRGB byte triple, via the per-byte tables.
#[inline]
fn lms_opaque(tables: &Tables, [r, g, b]: [u8; 3]) -> [f64; 3] {
    let t = &tables.lms;
    let (r, g, b) = (usize::from(r), usize::from(g), usize::from(b));
    [
        cbrt_of(tables, t[0][r] + t[1][g] + t[2][b]),
        cbrt_of(tables, t[3][r] + t[4][g] + t[5][b]),
        cbrt_of(tables, t[6][r] + t[7][g] + t[8][b]),
    ]
}

/// Cube-rooted LMS of fractional sRGB channels 0..=255 (a blended pixel).
#[inline]
fn lms_blended(tables: &Tables, [r, g, b]: [f64; 3]) -> [f64; 3] {
    let (r, g, b) = (linear_of(tables, r), linear_of(tables, g), linear_of(tables, b));
    [
        cbrt_of(tables, LMS[0] * r + LMS[1] * g + LMS[2] * b),
        cbrt_of(tables, LMS[3] * r + LMS[4] * g + LMS[5] * b),
        cbrt_of(tables, LMS[6] * r + LMS[7] * g + LMS[8] * b),
    ]
}

/// pixelmatch 8's background for translucent pixel number `index` (row-major):
/// each channel 48 or 207, from the top three bits of `index · 0x9e3779b1` (mod 2³²).
#[inline]
pub fn checkerboard(index: usize) -> [f64; 3] {
    let hash = (index as u32).wrapping_mul(0x9e37_79b1);
    let bit = |shift: u32| 48.0 + 159.0 * f64::from((hash >> shift) & 1);
    [bit(31), bit(30), bit(29)]
}

/// Blends straight RGBA8 `p` over `background`: `(c·a + bg·(255 − a)) / 255`.
#[inline]
fn blend(p: [u8; 4], background: [f64; 3]) -> [f64; 3] {
    let a = f64::from(p[3]);
    let channel = |c: u8, bg: f64| (f64::from(c) * a + bg * (255.0 - a)) / 255.0;
    [channel(p[0], background[0]), channel(p[1], background[1]), channel(p[2], background[2])]
}

/// Whether `p` and `q` (pixel number `index`, row-major) are further apart than
/// `threshold` in HyAB OKLab. Equal bytes never differ.
#[inline]
pub fn differs(p: [u8; 4], q: [u8; 4], index: usize, threshold: f64) -> bool {
    if p == q {
        return false;
    }
    let tables = tables();
    let (lms_p, lms_q) = if p[3] == 255 && q[3] == 255 {
        (lms_opaque(tables, [p[0], p[1], p[2]]), lms_opaque(tables, [q[0], q[1], q[2]]))
    } else {
        let background = checkerboard(index);
        (lms_blended(tables, blend(p, background)), lms_blended(tables, blend(q, background)))
    };
    let d_lightness = lightness(lms_p) - lightness(lms_q);
    let [dl, dm, ds] = [lms_p[0] - lms_q[0], lms_p[1] - lms_q[1], lms_p[2] - lms_q[2]];
    let rest = threshold - d_lightness.abs();
    if rest >= 0.0 {
        let da = 1.9779984951 * dl - 2.4285922050 * dm + 0.4505937099 * ds;
        let db = 0.0259040371 * dl + 0.7827717662 * dm - 0.8086757660 * ds;
        if da * da + db * db <= rest * rest {
            return false;
        }
    }
    true
}

/// pixelmatch 8's `brightnessDelta` for its anti-aliasing detector: Rec. 601
/// luma of `centre − neighbour` blended over white; when a translucent pair's
/// luma cancels exactly but alpha differs, half the alpha difference.
#[inline]
pub fn brightness_delta(centre: [u8; 4], neighbour: [u8; 4]) -> f64 {
    if centre == neighbour {
        return 0.0;
    }
    let [r1, g1, b1, a1] = centre.map(f64::from);
    let [r2, g2, b2, a2] = neighbour.map(f64::from);
    let luma = |dr: f64, dg: f64, db: f64| dr * 0.29889531 + dg * 0.58662247 + db * 0.11448223;
    if centre[3] < 255 || neighbour[3] < 255 {
        let da = a1 - a2;
        let d = luma(
            (r1 * a1 - r2 * a2 - 255.0 * da) / 255.0,
            (g1 * a1 - g2 * a2 - 255.0 * da) / 255.0,
            (b1 * a1 - b2 * a2 - 255.0 * da) / 255.0,
        );
        return if d == 0.0 && da != 0.0 { da / 2.0 } else { d };
    }
    luma(r1 - r2, g1 - g2, b1 - b2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lightness_spans_zero_to_one() {
        let t = tables();
        let black = lightness(lms_opaque(t, [0, 0, 0]));
        let white = lightness(lms_opaque(t, [255, 255, 255]));
        assert!(black.abs() < 1e-12, "{black}");
        assert!((white - 1.0).abs() < 1e-4, "{white}");
    }

    #[test]
    fn checkerboard_uses_both_levels() {
        let colours: std::collections::HashSet<[u64; 3]> =
            (0..64).map(|i| checkerboard(i).map(f64::to_bits)).collect();
        assert_eq!(colours.len(), 8);
        for i in 0..64 {
            assert!(checkerboard(i).iter().all(|&c| c == 48.0 || c == 207.0));
        }
    }

    #[test]
    fn alpha_alone_is_a_difference() {
        // Same colour, different alpha: visible against the dark/light background.
        assert!(differs([255, 0, 0, 255], [255, 0, 0, 40], 3, 0.05));
        // Both fully transparent: equal whatever the colour bytes.
        assert!(!differs([255, 0, 0, 0], [0, 9, 0, 0], 3, 0.0));
    }

    #[test]
    fn black_and_white_are_hyab_distance_one_apart() {
        let black = [0, 0, 0, 255];
        let white = [255, 255, 255, 255];
        assert!(differs(black, white, 0, 0.999)); // HyAB distance 1 (to table rounding)
        assert!(!differs(black, white, 0, 1.001));
        assert!(!differs([10, 20, 30, 255], [10, 20, 31, 255], 0, 0.1));
    }
}

//! Legible text colours: the WCAG 2 contrast ratio between a text colour and
//! its background, and the nearest colour of the same hue that reaches a ratio.
//!
//! WCAG's relative luminance is `0.2126 R + 0.7152 G + 0.0722 B` of the
//! linear-light channels, which is what [`LinearRgba`] holds; the ratio is
//! `(L_light + 0.05) / (L_dark + 0.05)`, from 1 (none) to 21 (black on white).
//! Body text needs 4.5 ([`LEGIBLE_CONTRAST`]).

use glam::Vec3;

use crate::color::LinearRgba;

/// WCAG 2 level AA for normal text.
pub const LEGIBLE_CONTRAST: f32 = 4.5;
/// Aimed a little above [`LEGIBLE_CONTRAST`], so rounding to 8-bit sRGB never falls below it.
const AIMED_CONTRAST: f32 = 4.6;

/// WCAG relative luminance of a linear-light colour.
pub fn relative_luminance(rgb: Vec3) -> f32 {
    rgb.clamp(Vec3::ZERO, Vec3::ONE).dot(Vec3::new(0.2126, 0.7152, 0.0722))
}

/// The WCAG contrast ratio of two linear-light colours, 1..=21.
///
/// ```
/// use gimbal::text::contrast_ratio;
/// use glam::Vec3;
/// assert!((contrast_ratio(Vec3::ZERO, Vec3::ONE) - 21.0).abs() < 1e-5);
/// assert_eq!(contrast_ratio(Vec3::splat(0.3), Vec3::splat(0.3)), 1.0);
/// ```
pub fn contrast_ratio(a: Vec3, b: Vec3) -> f32 {
    let (la, lb) = (relative_luminance(a), relative_luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// `color` if it is legible on `background`, else mixed (in linear light) towards
/// white on a dark background or towards black on a light one, just far enough
/// to reach [`LEGIBLE_CONTRAST`]. The alpha is kept.
///
/// ```
/// use gimbal::color::LinearRgba;
/// use gimbal::text::{LEGIBLE_CONTRAST, contrast_ratio, legible_on};
/// use glam::Vec3;
/// let dark_grey = Vec3::splat(0.015);
/// let purple = LinearRgba::opaque(Vec3::new(0.14, 0.05, 0.32)); // #6a3d9a-ish
/// let lighter = legible_on(purple, dark_grey);
/// assert!(contrast_ratio(lighter.rgb, dark_grey) >= LEGIBLE_CONTRAST);
/// let white = LinearRgba::opaque(Vec3::ONE);
/// assert_eq!(legible_on(white, dark_grey), white); // already legible
/// ```
pub fn legible_on(color: LinearRgba, background: Vec3) -> LinearRgba {
    if contrast_ratio(color.rgb, background) >= AIMED_CONTRAST {
        return color;
    }
    let text = relative_luminance(color.rgb);
    let behind = relative_luminance(background);
    // On a dark background the text must be lighter, its luminance at least
    // 4.6 (Lb + 0.05) − 0.05; mixing towards white by t raises it linearly.
    let lighter = AIMED_CONTRAST * (behind + 0.05) - 0.05;
    let rgb = if lighter <= 1.0 && behind < 0.18 {
        let t = ((lighter - text) / (1.0 - text)).clamp(0.0, 1.0);
        color.rgb + (Vec3::ONE - color.rgb) * t
    } else {
        // On a light one darker: at most (Lb + 0.05) / 4.6 − 0.05, by scaling towards black.
        let darker = (behind + 0.05) / AIMED_CONTRAST - 0.05;
        let t = if text > 0.0 { (darker.max(0.0) / text).clamp(0.0, 1.0) } else { 1.0 };
        color.rgb * t
    };
    LinearRgba { rgb, alpha: color.alpha }
}

//! A figure's theme and scale applied to what is drawn: line widths and dot sizes
//! times the line scale ([`Figure::line_scale`](super::figure::Figure::line_scale)), neutral greys mirrored in the dark theme (black ink near-white),
//! and the image size and background of the output.
//!
//! The scene keeps the values as written; each frame draws styled copies, so
//! changing the scale or theme (`gimbal render --scale 2 --theme dark`) never
//! compounds.

use glam::Vec3;

use super::Scene;
use super::figure::{DARK_BACKGROUND, FigureOverlay, FigureShape, Theme};
use super::overlays::{OverlayShape, SceneOverlay};
use crate::color::{LinearRgba, linear_to_srgb8, srgb8_to_linear};
use crate::overlay::LineStyle;
use crate::raster::{Background, Settings};

/// The lightest grey the dark theme draws, sRGB `#f2f2f2`: its ink, a touch softer than white.
const DARK_INK_CODE: u8 = 0xf2;

/// `color` as the theme draws it. In the dark theme a neutral grey (red, green
/// and blue equal) is mirrored in sRGB, code `c` becoming `255 − c` (at most
/// `#f2f2f2`): black ink turns near-white, a dark grey light, the grid's light
/// grey dark. Colored lines are kept.
///
/// ```
/// use gimbal::color::LinearRgba;
/// use gimbal::scene::figure::{Theme, themed_color};
/// let black = LinearRgba::opaque(glam::Vec3::ZERO);
/// let ink = themed_color(black, Theme::Dark);
/// assert_eq!(gimbal::color::linear_to_srgb8(ink.rgb.x), 0xf2);
/// assert_eq!(themed_color(black, Theme::Light), black);
/// ```
pub fn themed(color: LinearRgba, theme: Theme) -> LinearRgba {
    let LinearRgba { rgb, alpha } = color;
    if theme == Theme::Light || rgb.x != rgb.y || rgb.y != rgb.z {
        return color;
    }
    let mirrored = (255 - linear_to_srgb8(rgb.x)).min(DARK_INK_CODE);
    LinearRgba { rgb: Vec3::splat(srgb8_to_linear(mirrored)), alpha }
}

/// `style` scaled and themed.
pub(crate) fn styled(style: &LineStyle, scale: f32, theme: Theme) -> LineStyle {
    LineStyle { color: themed(style.color, theme), width: style.width * scale, hidden: style.hidden }
}

/// The scene's overlays as this figure draws them.
pub(crate) fn styled_overlays(overlays: &[SceneOverlay], scale: f32, theme: Theme) -> Vec<SceneOverlay> {
    overlays
        .iter()
        .map(|overlay| {
            let shape = match &overlay.shape {
                OverlayShape::Axes(axes) => {
                    OverlayShape::Axes(crate::overlay::Axes { width: axes.width * scale, ..*axes })
                }
                OverlayShape::Arrow { from, to, style } => {
                    OverlayShape::Arrow { from: *from, to: *to, style: styled(style, scale, theme) }
                }
                OverlayShape::Grid { grid, style } => {
                    OverlayShape::Grid { grid: *grid, style: styled(style, scale, theme) }
                }
                OverlayShape::Path { points, style } => {
                    OverlayShape::Path { points: points.clone(), style: styled(style, scale, theme) }
                }
            };
            SceneOverlay { shape, ..overlay.clone() }
        })
        .collect()
}

/// The figure's own lines as this figure draws them.
pub(crate) fn styled_figure_overlays(
    overlays: &[FigureOverlay],
    scale: f32,
    theme: Theme,
) -> Vec<FigureOverlay> {
    overlays
        .iter()
        .map(|overlay| {
            let shape = match &overlay.shape {
                FigureShape::Dot(dot) => {
                    FigureShape::Dot(crate::overlay::Dot { style: styled(&dot.style, scale, theme), ..*dot })
                }
                FigureShape::Arc { arc, style, pattern } => {
                    FigureShape::Arc { arc: *arc, style: styled(style, scale, theme), pattern: *pattern }
                }
                FigureShape::Path { points, style, pattern } => FigureShape::Path {
                    points: points.clone(),
                    style: styled(style, scale, theme),
                    pattern: *pattern,
                },
            };
            FigureOverlay { object: overlay.object, shape }
        })
        .collect()
}

/// The output settings a frame renders with: the size times the scale (rounded),
/// the dark theme's background, or none with `transparent`.
pub(super) fn output_settings(scene: &Scene) -> Settings {
    let mut settings = scene.settings;
    let figure = &scene.figure;
    let scaled = |side: u32| ((side as f32 * figure.scale).round() as u32).max(1);
    settings.width = scaled(settings.width);
    settings.height = scaled(settings.height);
    if figure.theme == Theme::Dark {
        let [r, g, b] = DARK_BACKGROUND.map(srgb8_to_linear);
        settings.background = Background::Color(LinearRgba::opaque(Vec3::new(r, g, b)));
    }
    if figure.transparent {
        settings.background = Background::Transparent;
    }
    settings
}

//! A figure's theme and scale applied to what is drawn: line widths and dot sizes
//! times the scale, the light theme's black ink turned near-white in the dark theme,
//! and the image size and background of the output.
//!
//! The scene keeps the values as written; each frame draws styled copies, so
//! changing the scale or theme (`gimbal render --scale 2 --theme dark`) never
//! compounds.

use glam::Vec3;

use super::Scene;
use super::figure::{DARK_BACKGROUND, DARK_INK, FigureOverlay, FigureShape, Theme};
use super::overlays::{OverlayShape, SceneOverlay};
use crate::color::{LinearRgba, srgb8_to_linear};
use crate::overlay::LineStyle;
use crate::raster::{Background, Settings};

/// The ground grid's light grey (`#b4b4b4`) and the darker grey the dark theme draws it in (`#4a4a4a`).
const LIGHT_GRID: u8 = 0xb4;
const DARK_GRID: u8 = 0x4a;

/// `color` as the theme draws it: in the dark theme black becomes near-white and
/// the grid's light grey a dark grey; everything else is kept.
pub(crate) fn themed(color: LinearRgba, theme: Theme) -> LinearRgba {
    if theme == Theme::Light {
        return color;
    }
    if color.rgb == Vec3::ZERO {
        LinearRgba { rgb: DARK_INK, alpha: color.alpha }
    } else if color.rgb == Vec3::splat(srgb8_to_linear(LIGHT_GRID)) {
        LinearRgba { rgb: Vec3::splat(srgb8_to_linear(DARK_GRID)), alpha: color.alpha }
    } else {
        color
    }
}

/// `style` scaled and themed.
pub(crate) fn styled(style: &LineStyle, scale: f32, theme: Theme) -> LineStyle {
    LineStyle { color: themed(style.color, theme), width: style.width * scale, hidden: style.hidden }
}

/// The scene's overlays as this figure draws them.
pub(super) fn styled_overlays(overlays: &[SceneOverlay], scale: f32, theme: Theme) -> Vec<SceneOverlay> {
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
pub(super) fn styled_figure_overlays(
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

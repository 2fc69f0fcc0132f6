//! How overlay lines look: color, width, and what happens behind the surface.

use tiny_skia::Color;

use super::error::OverlayError;
use crate::color::{LinearRgba, linear_to_srgb8};

/// What to do with the parts of a line that lie behind the rendered surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HiddenLines {
    /// Hidden parts are not drawn (needs the depth buffer).
    #[default]
    Removed,
    /// Hidden parts are drawn dashed, visible parts solid (needs the depth buffer).
    Dashed,
    /// Everything is drawn solid; the depth buffer, if given, is ignored.
    Shown,
}

crate::keywords!(HiddenLines, "hidden-line mode", {
    "removed" => HiddenLines::Removed,
    "dashed" => HiddenLines::Dashed,
    "shown" => HiddenLines::Shown,
});

/// Color, width and hidden-line treatment of overlay lines.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineStyle {
    /// Line color, linear RGB with straight alpha; components are clamped to 0..=1.
    pub color: LinearRgba,
    /// Stroke width in pixels, > 0.
    pub width: f32,
    /// What happens behind the surface.
    pub hidden: HiddenLines,
}

impl Default for LineStyle {
    /// One-pixel black lines with hidden parts removed.
    fn default() -> Self {
        Self { color: LinearRgba::opaque(glam::Vec3::ZERO), width: 1.0, hidden: HiddenLines::Removed }
    }
}

impl LineStyle {
    /// Checks the width and color.
    pub(crate) fn validate(&self) -> Result<(), OverlayError> {
        if !(self.width.is_finite() && self.width > 0.0) {
            return Err(OverlayError::BadWidth { width: self.width });
        }
        let LinearRgba { rgb, alpha } = self.color;
        if rgb.is_nan() || alpha.is_nan() {
            return Err(OverlayError::BadColor { rgb: rgb.to_array(), alpha });
        }
        Ok(())
    }

    /// The tiny-skia paint color: sRGB-encoded through gimbal's one transfer function.
    pub(crate) fn skia_color(&self) -> Color {
        let LinearRgba { rgb, alpha } = self.color;
        let alpha = (alpha.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
        Color::from_rgba8(linear_to_srgb8(rgb.x), linear_to_srgb8(rgb.y), linear_to_srgb8(rgb.z), alpha)
    }
}

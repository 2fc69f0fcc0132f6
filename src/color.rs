//! Colors: parsing `#rrggbb`, and the sRGB transfer function.
//!
//! Lighting is computed in linear RGB; PNGs store 8-bit sRGB. Conversions go
//! through [`linear_to_srgb8`] and [`srgb8_to_linear`] only, so every path
//! rounds the same way.

use glam::Vec3;

/// A color in linear RGB with straight (not premultiplied) alpha, components in 0..=1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearRgba {
    /// Linear red, green, blue.
    pub rgb: Vec3,
    /// Coverage / opacity, 0 transparent, 1 opaque.
    pub alpha: f32,
}

impl LinearRgba {
    /// Fully transparent black.
    pub const TRANSPARENT: Self = Self { rgb: Vec3::ZERO, alpha: 0.0 };

    /// An opaque color from linear RGB.
    pub const fn opaque(rgb: Vec3) -> Self {
        Self { rgb, alpha: 1.0 }
    }

    /// Parses `#rrggbb` or `#rrggbbaa` (sRGB, as designers write it) into linear RGB.
    ///
    /// ```
    /// let c = gimbal::color::LinearRgba::parse_hex("#ff000080").unwrap();
    /// assert_eq!(c.rgb.x, 1.0);
    /// assert!((c.alpha - 128.0 / 255.0).abs() < 1e-6);
    /// ```
    pub fn parse_hex(text: &str) -> Result<Self, ColorError> {
        let bad = || ColorError { text: text.to_string() };
        let digits = text.strip_prefix('#').ok_or_else(bad)?;
        if !(digits.len() == 6 || digits.len() == 8) || !digits.is_ascii() {
            return Err(bad());
        }
        let byte = |i: usize| u8::from_str_radix(&digits[i..i + 2], 16).map_err(|_| bad());
        let (r, g, b) = (byte(0)?, byte(2)?, byte(4)?);
        let a = if digits.len() == 8 { byte(6)? } else { 255 };
        Ok(Self {
            rgb: Vec3::new(srgb8_to_linear(r), srgb8_to_linear(g), srgb8_to_linear(b)),
            alpha: f32::from(a) / 255.0,
        })
    }
}

/// A color string was not `#rrggbb` or `#rrggbbaa`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("expected a color as #rrggbb or #rrggbbaa, got `{text}`")]
pub struct ColorError {
    /// The text that failed to parse.
    pub text: String,
}

/// The sRGB electro-optical transfer function, 8-bit code to linear 0..=1.
pub fn srgb8_to_linear(code: u8) -> f32 {
    srgb_to_linear(f32::from(code) / 255.0)
}

/// sRGB-encoded 0..=1 to linear 0..=1 (IEC 61966-2-1).
pub fn srgb_to_linear(encoded: f32) -> f32 {
    if encoded <= 0.04045 { encoded / 12.92 } else { libm::powf((encoded + 0.055) / 1.055, 2.4) }
}

/// Linear 0..=1 to sRGB-encoded 0..=1 (IEC 61966-2-1). Inputs are clamped.
pub fn linear_to_srgb(linear: f32) -> f32 {
    let linear = linear.clamp(0.0, 1.0);
    if linear <= 0.003_130_8 { linear * 12.92 } else { 1.055 * libm::powf(linear, 1.0 / 2.4) - 0.055 }
}

/// Linear 0..=1 to an 8-bit sRGB code, rounded to nearest. NaN maps to 0.
pub fn linear_to_srgb8(linear: f32) -> u8 {
    let linear = if linear.is_nan() { 0.0 } else { linear };
    (linear_to_srgb(linear) * 255.0 + 0.5) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_srgb_code_round_trips() {
        for code in 0..=255u8 {
            assert_eq!(linear_to_srgb8(srgb8_to_linear(code)), code);
        }
    }

    #[test]
    fn hex_rejects_garbage() {
        for text in ["", "#", "ff0000", "#ff00", "#gg0000", "#ff0000ff00", "#ééé"] {
            assert!(LinearRgba::parse_hex(text).is_err(), "{text}");
        }
    }
}

//! Textures: decoded images in linear RGB, sampled bilinearly.

use glam::Vec4;

/// What happens to texture coordinates outside 0..1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Wrap {
    /// Tile the texture (the OBJ default).
    #[default]
    Repeat,
    /// Stretch the border texels.
    Clamp,
}

/// A decoded texture: `width × height` texels, row 0 at the top (v = 1 in OBJ terms),
/// linear RGB with straight alpha.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    /// Width in texels, at least 1.
    pub width: u32,
    /// Height in texels, at least 1.
    pub height: u32,
    /// `width * height` texels, row-major from the top row.
    pub texels: Vec<Vec4>,
    /// Addressing outside 0..1.
    pub wrap: Wrap,
}

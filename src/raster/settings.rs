//! Per-frame settings of the rasterizer.

use crate::color::LinearRgba;

/// How a surface is shaded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Shading {
    /// The material color, no lighting.
    Unlit,
    /// Lambert + Blinn-Phong with the face normal.
    Flat,
    /// Lighting at the vertices, colors interpolated.
    Gouraud,
    /// Normals interpolated, lighting per sample (Blinn-Phong specular).
    #[default]
    Phong,
    /// The world-space normal as a color, `(n + 1) / 2`.
    Normals,
}

impl Shading {
    /// The shading needs the surface's world positions (to light it).
    pub(crate) fn uses_positions(self) -> bool {
        matches!(self, Shading::Flat | Shading::Gouraud | Shading::Phong)
    }

    /// The shading needs the vertex normals.
    pub(crate) fn uses_normals(self) -> bool {
        matches!(self, Shading::Gouraud | Shading::Phong | Shading::Normals)
    }
}

/// Which triangles are discarded by winding.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Cull {
    /// Discard triangles that are clockwise on screen (seen from behind).
    #[default]
    Back,
    /// Discard counter-clockwise (front-facing) triangles.
    Front,
    /// Keep both.
    None,
}

crate::keywords!(Shading, "shading", {
    "unlit" => Shading::Unlit,
    "flat" => Shading::Flat,
    "gouraud" => Shading::Gouraud,
    "phong" => Shading::Phong,
    "normals" => Shading::Normals,
});

impl Cull {
    /// Whether a triangle that faces the viewer (`front`) or not is discarded.
    pub fn discards(self, front: bool) -> bool {
        match self {
            Cull::Back => !front,
            Cull::Front => front,
            Cull::None => false,
        }
    }
}

crate::keywords!(Cull, "cull mode", { "back" => Cull::Back, "front" => Cull::Front, "none" => Cull::None });

/// Samples per pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Ssaa {
    /// One sample at the pixel centre.
    X1,
    /// A 2×2 grid.
    #[default]
    X4,
    /// A 4×4 grid.
    X16,
}

impl Ssaa {
    /// Every choice, fewest samples first.
    pub const ALL: [Ssaa; 3] = [Ssaa::X1, Ssaa::X4, Ssaa::X16];

    /// Samples per pixel: 1, 4 or 16.
    pub fn samples(self) -> u32 {
        self.per_axis() * self.per_axis()
    }

    /// The choice with `samples` samples per pixel, if there is one.
    pub fn from_samples(samples: u32) -> Option<Ssaa> {
        Self::ALL.into_iter().find(|ssaa| ssaa.samples() == samples)
    }

    /// Samples along each axis of a pixel: 1, 2 or 4.
    pub fn per_axis(self) -> u32 {
        match self {
            Ssaa::X1 => 1,
            Ssaa::X4 => 2,
            Ssaa::X16 => 4,
        }
    }
}

/// `1`, `4` or `16`, as `--ssaa` takes it.
impl std::str::FromStr for Ssaa {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        text.parse()
            .ok()
            .and_then(Ssaa::from_samples)
            .ok_or_else(|| format!("expected 1, 4 or 16 samples per pixel, got `{text}`"))
    }
}

/// What is behind the geometry.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Background {
    /// Alpha 0.
    #[default]
    Transparent,
    /// A color (linear RGB, straight alpha).
    Color(LinearRgba),
}

/// Image size, samples, background and culling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Supersampling.
    pub ssaa: Ssaa,
    /// Behind the geometry.
    pub background: Background,
    /// Face culling.
    pub cull: Cull,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            width: 960,
            height: 540,
            ssaa: Ssaa::X4,
            background: Background::Transparent,
            cull: Cull::Back,
        }
    }
}

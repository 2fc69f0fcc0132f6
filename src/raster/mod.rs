//! The z-buffer rasterizer: clip, setup, bin, raster, resolve.
//!
//! STUB API (the raster helper replaces the bodies; the types are the contract).

pub mod settings;

pub use settings::{Background, Cull, Settings, Shading, Ssaa};

use glam::{Mat4, Vec3};
use tiny_skia::Pixmap;

use crate::light::Lighting;
use crate::mesh::Mesh;

/// One mesh placed in the world, with how to shade it.
#[derive(Debug, Clone)]
pub struct DrawItem<'a> {
    /// The mesh, in object space.
    pub mesh: &'a Mesh,
    /// Object → world.
    pub model: Mat4,
    /// How its surface is shaded.
    pub shading: Shading,
    /// Replaces the mesh's material diffuse color (linear RGB) when set.
    pub color: Option<Vec3>,
}

/// Everything one frame needs.
#[derive(Debug, Clone)]
pub struct Frame<'a> {
    /// What to draw, in submission order.
    pub items: Vec<DrawItem<'a>>,
    /// World → view (camera) space.
    pub view: Mat4,
    /// View → clip space, depth 0..1.
    pub projection: Mat4,
    /// The lights.
    pub lighting: Lighting,
    /// Image size, samples, background, culling.
    pub settings: Settings,
}

/// The depth of each pixel: NDC z in 0..=1 (0 near), `f32::INFINITY` where nothing was drawn.
/// With supersampling, the nearest of the pixel's samples.
#[derive(Debug, Clone, PartialEq)]
pub struct DepthBuffer {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major from the top row.
    pub depth: Vec<f32>,
}

/// A rendered frame.
#[derive(Debug, Clone)]
pub struct Rendered {
    /// Premultiplied RGBA8, sRGB.
    pub color: Pixmap,
    /// Resolved depth.
    pub depth: DepthBuffer,
}

/// Why a frame could not be rendered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    /// Width or height is zero or beyond the supported maximum.
    #[error("image size {width}×{height} is not supported: each side must be 1..={max}")]
    BadSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The largest side accepted.
        max: u32,
    },
}

/// Renders `frame` with the z-buffer.
pub fn render(frame: &Frame) -> Result<Rendered, RenderError> {
    let _ = frame;
    todo!("raster helper")
}

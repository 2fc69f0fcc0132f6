//! Translucent surfaces: drawn after the opaque ones, back to front, each blended
//! over what is already there.
//!
//! The opaque pass is the ordinary z-buffer render, untouched. Each translucent
//! item is then rendered on its own with the opaque items (so the z-buffer hides
//! it where an opaque surface is in front), and wherever it came out nearer than
//! the opaque depth its pixel is blended over the image so far:
//!
//! `out = α · layer + (1 − α) · image`
//!
//! in linear, premultiplied RGBA (the rasterizer's own resolve space), then
//! encoded as the resolve encodes. Items are sorted far to near by the view-space
//! depth of their bounding-box centre, ties in submission order, so the result is
//! deterministic. Sorting whole items (not triangles) is exact for the flat
//! figure surfaces this is for (planes, mirror sheets, ghosts that do not
//! interpenetrate); a translucent item hides its own back faces as an opaque one would.
//! The depth buffer keeps the opaque depth: lines behind a translucent surface stay visible.

use glam::Vec4;
use tiny_skia::PremultipliedColorU8;

use super::resolve::encode_pixel;
use super::{DrawItem, Frame, RenderError, Rendered, render};
use crate::color::srgb8_to_linear;

/// One translucent item: what to draw and how opaque it is.
#[derive(Debug, Clone)]
pub struct TranslucentItem<'a> {
    /// The surface.
    pub item: DrawItem<'a>,
    /// Opacity in 0..=1 (values outside are clamped).
    pub opacity: f32,
}

/// Blends `layers` over `target`, which holds the render of `frame` (its opaque items).
///
/// ```
/// use gimbal::light::Lighting;
/// use gimbal::mesh::{Mesh, MeshData};
/// use gimbal::raster::translucent::{TranslucentItem, composite_translucent};
/// use gimbal::raster::{Background, DrawItem, Frame, Settings, Shading, Ssaa, render};
/// use gimbal::color::LinearRgba;
/// use glam::{Mat4, Vec3};
///
/// // A full-screen red quad at half opacity over a white background.
/// let quad = Mesh::new(MeshData {
///     positions: vec![Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, -1.0, 0.0), Vec3::new(1.0, 1.0, 0.0), Vec3::new(-1.0, 1.0, 0.0)],
///     normals: vec![Vec3::Z; 4],
///     indices: vec![0, 1, 2, 0, 2, 3],
///     ..MeshData::default()
/// }).unwrap();
/// let frame = Frame {
///     items: vec![],
///     view: Mat4::IDENTITY,
///     projection: glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
///     lighting: Lighting::default(),
///     settings: Settings { width: 4, height: 4, ssaa: Ssaa::X1, background: Background::Color(LinearRgba::opaque(Vec3::ONE)), ..Settings::default() },
/// };
/// let mut image = render(&frame).unwrap();
/// let red = DrawItem { mesh: &quad, model: Mat4::IDENTITY, shading: Shading::Unlit, color: Some(Vec3::X) };
/// composite_translucent(&frame, &[TranslucentItem { item: red, opacity: 0.5 }], &mut image).unwrap();
/// let pixel = image.color.pixel(1, 1).unwrap();
/// // Red stays 1; green and blue are half of white's linear 1, i.e. sRGB 188.
/// assert_eq!((pixel.red(), pixel.green(), pixel.blue(), pixel.alpha()), (255, 188, 188, 255));
/// ```
pub fn composite_translucent(
    frame: &Frame,
    layers: &[TranslucentItem],
    target: &mut Rendered,
) -> Result<(), RenderError> {
    for index in back_to_front(frame, layers) {
        let layer = &layers[index];
        let mut items = frame.items.clone();
        items.push(layer.item.clone());
        let alone = render(&Frame { items, ..frame.clone() })?;
        blend_where_nearer(target, &alone, layer.opacity.clamp(0.0, 1.0));
    }
    Ok(())
}

/// Layer indices sorted far to near (view-space z ascending: −z is forward), ties by index.
pub(crate) fn back_to_front(frame: &Frame, layers: &[TranslucentItem]) -> Vec<usize> {
    let depth = |layer: &TranslucentItem| {
        let centre = layer.item.mesh.bounds().map_or(glam::Vec3::ZERO, |b| (b.min + b.max) * 0.5);
        (frame.view * layer.item.model).transform_point3(centre).z
    };
    let mut order: Vec<usize> = (0..layers.len()).collect();
    order.sort_by(|&a, &b| depth(&layers[a]).total_cmp(&depth(&layers[b])).then(a.cmp(&b)));
    order
}

/// Blends `layer`'s pixels over `target` where the layer's depth is nearer than the target's.
fn blend_where_nearer(target: &mut Rendered, layer: &Rendered, opacity: f32) {
    let depths = target.depth.depth.iter().zip(&layer.depth.depth);
    let pixels = target.color.pixels_mut().iter_mut().zip(layer.color.pixels());
    for ((image, over), (opaque_depth, layer_depth)) in pixels.zip(depths) {
        if layer_depth < opaque_depth {
            let blended = to_linear(*over) * opacity + to_linear(*image) * (1.0 - opacity);
            *image = encode_pixel(blended);
        }
    }
}

/// A premultiplied sRGB8 pixel as premultiplied linear RGBA.
fn to_linear(pixel: PremultipliedColorU8) -> Vec4 {
    let straight = pixel.demultiply();
    let alpha = f32::from(pixel.alpha()) / 255.0;
    let channel = |code: u8| srgb8_to_linear(code) * alpha;
    Vec4::new(channel(straight.red()), channel(straight.green()), channel(straight.blue()), alpha)
}

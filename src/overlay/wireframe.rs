//! Mesh edges as anti-aliased strokes, with hidden lines removed or dashed.

use std::collections::BTreeMap;
use std::collections::btree_map::Entry;

use glam::{Mat4, Vec3, Vec4};
use tiny_skia::Pixmap;

use super::edges::{feature_edges, unique_edges};
use super::error::OverlayError;
use super::line_batch::LineBatch;
use super::pattern::LinePattern;
use super::projector::Projector;
use super::style::LineStyle;
use crate::color::{LinearRgba, linear_to_srgb8, srgb8_to_linear};
use crate::mesh::Mesh;
use crate::raster::{DepthBuffer, Frame};
use crate::transform::trig;

/// Which edges of a mesh a wireframe draws.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum EdgeSelection {
    /// Every unique edge of the triangulation once, quad diagonals included.
    #[default]
    All,
    /// Only the edges that shape the outline: boundary and non-manifold edges,
    /// creases (face normals more than `crease_angle` radians apart, measured in
    /// object space) and silhouettes (one face towards the viewer, one away).
    /// A cube gives its 12 edges, not its 18 triangle edges.
    Feature {
        /// Radians, 0..=π. `EdgeSelection::DEFAULT_CREASE_ANGLE` is 30°.
        crease_angle: f32,
    },
}

impl EdgeSelection {
    /// A crease angle that keeps the edges of boxes and prisms and drops the
    /// facets of a sphere with more than 12 segments around: 30°.
    pub const DEFAULT_CREASE_ANGLE: f32 = std::f32::consts::PI / 6.0;
}

/// How a wireframe looks.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WireframeStyle {
    /// Color, width and hidden-line treatment.
    pub line: LineStyle,
    /// Which edges.
    pub edges: EdgeSelection,
}

/// Draws `mesh`'s edges onto `pixmap` (over a shaded image, or on its own background).
///
/// `model_view_projection` takes the mesh's object space to clip space (depth
/// 0..1); the viewport is the whole pixmap. With [`HiddenLines::Removed`] or
/// [`HiddenLines::Dashed`](super::HiddenLines::Dashed), `depth` must be the
/// frame's depth buffer, the same size as the pixmap: each edge is cut into
/// pieces of about a pixel, and a piece is hidden when it lies behind the
/// buffer by more than the bias documented at [`DEPTH_BIAS`](super::DEPTH_BIAS).
/// Edges are clipped to the near and far planes before the divide.
///
/// ```
/// use gimbal::color::LinearRgba;
/// use gimbal::mesh::{Mesh, MeshData};
/// use gimbal::overlay::{HiddenLines, LineStyle, WireframeStyle, draw_wireframe};
/// use glam::{Mat4, Vec3};
///
/// // One triangle in NDC (identity matrix) on a 10×10 pixmap.
/// let mesh = Mesh::new(MeshData {
///     positions: vec![Vec3::new(-0.9, -0.9, 0.5), Vec3::new(0.9, -0.9, 0.5), Vec3::new(-0.9, 0.9, 0.5)],
///     normals: vec![Vec3::Z; 3],
///     indices: vec![0, 1, 2],
///     ..MeshData::default()
/// }).unwrap();
/// let mut pixmap = tiny_skia::Pixmap::new(10, 10).unwrap();
/// let line = LineStyle { color: LinearRgba::opaque(Vec3::ONE), width: 1.0, hidden: HiddenLines::Shown };
/// let style = WireframeStyle { line, ..WireframeStyle::default() };
/// draw_wireframe(&mut pixmap, None, &mesh, Mat4::IDENTITY, &style).unwrap();
/// // The bottom edge runs along y = 9.5, the centres of row 9; the interior stays empty.
/// assert_eq!(pixmap.pixel(5, 9).unwrap().alpha(), 255);
/// assert_eq!(pixmap.pixel(3, 6).unwrap().alpha(), 0);
/// ```
///
/// [`HiddenLines::Removed`]: super::HiddenLines::Removed
pub fn draw_wireframe(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    mesh: &Mesh,
    model_view_projection: Mat4,
    style: &WireframeStyle,
) -> Result<(), OverlayError> {
    draw_wireframe_with(pixmap, depth, mesh, model_view_projection, style, LinePattern::Solid)
}

/// [`draw_wireframe`] with the visible edges stroked in `pattern` (a dashed ghost's outline).
pub fn draw_wireframe_with(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    mesh: &Mesh,
    model_view_projection: Mat4,
    style: &WireframeStyle,
    pattern: LinePattern,
) -> Result<(), OverlayError> {
    style.line.validate()?;
    let projector = Projector::for_pixmap(model_view_projection, pixmap)?;
    let mut batch = LineBatch::new(pixmap, depth, style.line.hidden)?.with_pattern(pattern);
    let clip: Vec<Vec4> = mesh.positions().iter().map(|&p| projector.to_clip(p)).collect();
    for [a, b] in selected_edges(mesh, &clip, style)? {
        if let Some((start, end)) = projector.project_clip_segment(clip[a as usize], clip[b as usize]) {
            batch.add(start, end);
        }
    }
    batch.stroke(pixmap, &style.line);
    Ok(())
}

/// Like [`draw_wireframe`], but each edge of a mesh with vertex colors
/// ([`Mesh::colors`]) is drawn in the mean of its two ends' colors (linear light,
/// then 8-bit sRGB), with the style's width, alpha and hidden-line treatment. Edges
/// of one color are stroked as one path (so joints are not blended twice), colors
/// in order of their sRGB codes, so the result is deterministic. A mesh without
/// vertex colors is drawn exactly as [`draw_wireframe`] draws it. This is what a
/// line drawing (`gimbal render --wireframe-only`) of a scanned, vertex-colored
/// mesh wants.
///
/// ```
/// use gimbal::color::LinearRgba;
/// use gimbal::mesh::{Mesh, MeshData};
/// use gimbal::overlay::{HiddenLines, LineStyle, WireframeStyle, draw_vertex_colored_wireframe};
/// use glam::{Mat4, Vec3};
///
/// let mesh = Mesh::new(MeshData {
///     positions: vec![Vec3::new(-0.9, -0.9, 0.5), Vec3::new(0.9, -0.9, 0.5), Vec3::new(-0.9, 0.9, 0.5)],
///     normals: vec![Vec3::Z; 3],
///     colors: vec![Vec3::X, Vec3::X, Vec3::Z],
///     indices: vec![0, 1, 2],
///     ..MeshData::default()
/// }).unwrap();
/// let mut pixmap = tiny_skia::Pixmap::new(10, 10).unwrap();
/// let line = LineStyle { color: LinearRgba::opaque(Vec3::ONE), width: 1.0, hidden: HiddenLines::Shown };
/// let style = WireframeStyle { line, ..WireframeStyle::default() };
/// draw_vertex_colored_wireframe(&mut pixmap, None, &mesh, Mat4::IDENTITY, &style).unwrap();
/// // The bottom edge joins two red corners: red.
/// let bottom = pixmap.pixel(5, 9).unwrap();
/// assert_eq!((bottom.red(), bottom.green(), bottom.blue()), (255, 0, 0));
/// ```
pub fn draw_vertex_colored_wireframe(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    mesh: &Mesh,
    model_view_projection: Mat4,
    style: &WireframeStyle,
) -> Result<(), OverlayError> {
    if mesh.colors().len() != mesh.positions().len() {
        return draw_wireframe(pixmap, depth, mesh, model_view_projection, style);
    }
    style.line.validate()?;
    let projector = Projector::for_pixmap(model_view_projection, pixmap)?;
    let clip: Vec<Vec4> = mesh.positions().iter().map(|&p| projector.to_clip(p)).collect();
    let mut by_color: BTreeMap<[u8; 3], LineBatch> = BTreeMap::new();
    for [a, b] in selected_edges(mesh, &clip, style)? {
        let Some((start, end)) = projector.project_clip_segment(clip[a as usize], clip[b as usize]) else {
            continue;
        };
        let mean = (mesh.colors()[a as usize] + mesh.colors()[b as usize]) * 0.5;
        let key = mean.to_array().map(linear_to_srgb8);
        let batch = match by_color.entry(key) {
            Entry::Occupied(entry) => entry.into_mut(),
            Entry::Vacant(entry) => entry.insert(LineBatch::new(pixmap, depth, style.line.hidden)?),
        };
        batch.add(start, end);
    }
    for (key, batch) in by_color {
        let rgb = Vec3::from_array(key.map(srgb8_to_linear));
        let line = LineStyle { color: LinearRgba { rgb, alpha: style.line.color.alpha }, ..style.line };
        batch.stroke(pixmap, &line);
    }
    Ok(())
}

/// The edges `style` selects, as vertex index pairs.
fn selected_edges(mesh: &Mesh, clip: &[Vec4], style: &WireframeStyle) -> Result<Vec<[u32; 2]>, OverlayError> {
    Ok(match style.edges {
        EdgeSelection::All => unique_edges(mesh),
        EdgeSelection::Feature { crease_angle } => {
            if !(0.0..=std::f32::consts::PI).contains(&crease_angle) {
                return Err(OverlayError::BadCreaseAngle { angle: crease_angle });
            }
            feature_edges(mesh, clip, trig::cos(crease_angle))
        }
    })
}

/// Draws the wireframe of every item of `frame` (each with `projection · view · model`),
/// e.g. over `render(frame)`'s color with its depth.
///
/// ```
/// use gimbal::light::Lighting;
/// use gimbal::mesh::{Mesh, MeshData};
/// use gimbal::overlay::{LineStyle, WireframeStyle, draw_frame_wireframe};
/// use gimbal::raster::{DrawItem, Frame, Settings, Shading, render};
/// use glam::{Mat4, Vec3};
///
/// let mesh = Mesh::new(MeshData {
///     positions: vec![Vec3::new(-0.5, -0.5, -1.0), Vec3::new(0.5, -0.5, -1.0), Vec3::new(0.0, 0.5, -1.0)],
///     normals: vec![Vec3::Z; 3],
///     indices: vec![0, 1, 2],
///     ..MeshData::default()
/// }).unwrap();
/// let frame = Frame {
///     items: vec![DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading: Shading::Flat, color: None }],
///     view: Mat4::IDENTITY,
///     projection: glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, 0.0, 2.0),
///     lighting: Lighting::default(),
///     settings: Settings { width: 32, height: 32, ..Settings::default() },
/// };
/// let mut rendered = render(&frame).unwrap();
/// // Black, hidden lines removed, 2 px wide.
/// let line = LineStyle { width: 2.0, ..LineStyle::default() };
/// let style = WireframeStyle { line, ..WireframeStyle::default() };
/// draw_frame_wireframe(&mut rendered.color, Some(&rendered.depth), &frame, &style).unwrap();
/// // The bottom edge, y = −0.5, is the boundary of rows 23 (triangle) and 24 (background):
/// // the line covers both in black.
/// for row in [23, 24] {
///     let on_edge = rendered.color.pixel(16, row).unwrap();
///     assert_eq!((on_edge.red(), on_edge.alpha()), (0, 255));
/// }
/// assert!(rendered.color.pixel(16, 16).unwrap().red() > 0); // the shaded inside
/// ```
pub fn draw_frame_wireframe(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    frame: &Frame,
    style: &WireframeStyle,
) -> Result<(), OverlayError> {
    let view_projection = frame.projection * frame.view;
    for item in &frame.items {
        draw_wireframe(pixmap, depth, item.mesh, view_projection * item.model, style)?;
    }
    Ok(())
}

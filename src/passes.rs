//! The passes of one frame, chosen up front: one z-buffer pass (shaded, or depth
//! only when the colour is the background or the painter's), the painter's fill
//! when asked, then the wireframe overlays. (The rasterizer's own stages, vertex
//! to resolve, are [`raster`](crate::raster)'s pipeline; this module sequences
//! whole passes.)
//!
//! This is what `gimbal render` does for a mesh; scenes do the same through
//! [`Scene::render`](crate::scene::Scene::render). Data flows one way:
//! [`raster`](crate::raster) fills the color and depth buffers, then
//! [`overlay`](crate::overlay) strokes lines over them, testing against that depth.

use crate::overlay::{OverlayError, WireframeStyle, draw_vertex_colored_wireframe, draw_wireframe};
use crate::raster::painter::render_painter;
use crate::raster::{Frame, RenderError, Rendered, render, render_depth};

/// Which algorithm hides surfaces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Raster {
    /// Per-sample depth test (the default, and always right).
    #[default]
    ZBuffer,
    /// Triangles sorted back to front and filled as anti-aliased paths: crisp
    /// low-poly figures, and the classic failure on intersecting triangles.
    /// The depth buffer still comes from a z-buffer pass, so hidden lines are right.
    Painter,
}

crate::keywords!(Raster, "raster algorithm", { "zbuffer" => Raster::ZBuffer, "painter" => Raster::Painter });

/// Whether surfaces are drawn under the wireframe.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Surfaces {
    /// Shaded surfaces (the default).
    #[default]
    Shown,
    /// Only the background: a pure line drawing, still with hidden lines
    /// computed against the (invisible) surfaces' depth.
    Hidden,
}

/// A wireframe drawn over some of the frame's items.
#[derive(Debug, Clone, PartialEq)]
pub struct Wireframe {
    /// Indices into [`Frame::items`]; out-of-range indices are ignored.
    pub items: Vec<usize>,
    /// Lines, edges and hidden-line treatment.
    pub style: WireframeStyle,
}

/// How [`render_frame`] draws.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Options {
    /// Surface algorithm.
    pub raster: Raster,
    /// Shaded surfaces, or background only.
    pub surfaces: Surfaces,
    /// Lines over the image.
    pub wireframe: Option<Wireframe>,
}

/// Why [`render_frame`] failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PassError {
    /// The surface pass.
    #[error(transparent)]
    Render(#[from] RenderError),
    /// The wireframe overlay.
    #[error("wireframe overlay: {0}")]
    Overlay(#[from] OverlayError),
}

/// Renders `frame` as `options` say.
///
/// ```
/// use gimbal::light::Lighting;
/// use gimbal::mesh::primitives::cube;
/// use gimbal::passes::{Options, Surfaces, Wireframe, render_frame};
/// use gimbal::raster::{Background, DrawItem, Frame, Settings, Shading};
/// use glam::{Mat4, Vec3};
///
/// let cube = cube();
/// let frame = Frame {
///     items: vec![DrawItem { mesh: &cube, model: Mat4::IDENTITY, shading: Shading::Flat, color: None }],
///     view: gimbal::transform::orthonormal::look_at(Vec3::new(3.0, 2.0, 4.0), Vec3::ZERO, Vec3::Y).unwrap(),
///     projection: glam::camera::rh::proj::directx::perspective(0.8, 1.0, 0.1, 20.0),
///     lighting: Lighting::default(),
///     settings: Settings { width: 64, height: 64, ..Settings::default() },
/// };
/// let options = Options {
///     surfaces: Surfaces::Hidden,
///     wireframe: Some(Wireframe { items: vec![0], style: Default::default() }),
///     ..Options::default()
/// };
/// let rendered = render_frame(&frame, &options).unwrap();
/// // A line drawing: the cube's centre is empty background, its outline is not.
/// assert_eq!(rendered.color.pixel(32, 32).unwrap().alpha(), 0);
/// assert!(rendered.color.pixels().iter().any(|p| p.alpha() == 255));
/// ```
pub fn render_frame(frame: &Frame, options: &Options) -> Result<Rendered, PassError> {
    // One z-buffer pass of the kind the output needs: shaded when its colour is
    // the picture, depth only when the colour is the background (a line drawing)
    // or the painter's (whose hidden lines still need the exact depth).
    let mut rendered = match (options.surfaces, options.raster) {
        (Surfaces::Shown, Raster::ZBuffer) => render(frame)?,
        (Surfaces::Hidden, _) => render_depth(frame)?,
        (Surfaces::Shown, Raster::Painter) => {
            let mut rendered = render_depth(frame)?;
            rendered.color = render_painter(frame)?;
            rendered
        }
    };
    if options.surfaces == Surfaces::Hidden || options.raster == Raster::Painter {
        // The depth pass leaves out the meshes' own lines and points (OBJ `l`,
        // `p`): they are part of a line drawing and of a painter's figure too,
        // drawn over its colour as the shaded pass draws them.
        crate::raster::draw_lines_and_points(frame, &mut rendered)?;
    }
    if let Some(wireframe) = &options.wireframe {
        let view_projection = frame.projection * frame.view;
        for item in wireframe.items.iter().filter_map(|&i| frame.items.get(i)) {
            let Rendered { color, depth } = &mut rendered;
            let model_view_projection = view_projection * item.model;
            // A line drawing alone shows vertex colors on its edges; over surfaces, the
            // style's one color keeps the lines apart from the colored faces.
            let draw = match options.surfaces {
                Surfaces::Hidden => draw_vertex_colored_wireframe,
                Surfaces::Shown => draw_wireframe,
            };
            draw(color, Some(depth), item.mesh, model_view_projection, &wireframe.style)?;
        }
    }
    Ok(rendered)
}

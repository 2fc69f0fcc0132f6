//! Figure overlays of a scene: `[[axes]]`, `[[arrow]]`, `[grid]` and `[[path]]`.
//!
//! They are drawn after the surfaces and the wireframes, in file order, with
//! hidden parts tested against the frame's depth buffer. An overlay placed in
//! an object's frame (`object = "name"`) goes through that object's world
//! matrix at the frame being drawn, so it follows the object's hierarchy and
//! animation: a child's axes drawn inside its parent's.

use glam::{Mat4, Vec3};
use tiny_skia::Pixmap;

use crate::overlay::{
    Axes, Grid, LinePattern, LineStyle, OverlayError, Projector, draw_arrow_with, draw_axes_with,
    draw_grid_with, draw_polyline_with,
};
use crate::raster::DepthBuffer;

/// What one overlay draws, in the coordinates of its [`SceneOverlay::object`]'s frame.
#[derive(Debug, Clone, PartialEq)]
pub enum OverlayShape {
    /// Three arrows, X red, Y green, Z blue.
    Axes(Axes),
    /// One arrow from `from` to `to`.
    Arrow {
        /// The tail.
        from: Vec3,
        /// The head.
        to: Vec3,
        /// Color, width, hidden parts.
        style: LineStyle,
    },
    /// A grid of lines.
    Grid {
        /// Where the lines are.
        grid: Grid,
        /// Color, width, hidden parts.
        style: LineStyle,
    },
    /// A polyline (a closed one repeats its first point at the end).
    Path {
        /// At least two points.
        points: Vec<Vec3>,
        /// Color, width, hidden parts.
        style: LineStyle,
    },
}

/// One validated overlay of a scene.
///
/// # Guarantees
/// Every point is finite, every width and length finite and positive, `object`
/// (if any) indexes the scene's objects.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneOverlay {
    /// The object whose frame the shape is in; `None` for the world.
    pub object: Option<usize>,
    /// What is drawn.
    pub shape: OverlayShape,
    /// How its visible lines are stroked (`dash = ...`).
    pub pattern: LinePattern,
}

/// Draws `overlays` in order over a rendered frame. `world` holds every object's
/// world matrix at this frame (file order) and `view_projection` the camera's.
///
/// ```
/// use gimbal::overlay::{Axes, HiddenLines};
/// use gimbal::scene::overlays::{OverlayShape, SceneOverlay, draw_overlays};
/// use glam::{Mat4, Vec3};
///
/// // Axes in the frame of object 0, which sits at x = 0.5 in NDC (identity camera).
/// let axes = Axes { length: 0.3, hidden: HiddenLines::Shown, ..Axes::default() };
/// let overlays = [SceneOverlay { object: Some(0), shape: OverlayShape::Axes(axes), pattern: Default::default() }];
/// let mut pixmap = tiny_skia::Pixmap::new(40, 40).unwrap();
/// let world = [Mat4::from_translation(Vec3::new(0.5, 0.0, 0.5))];
/// draw_overlays(&mut pixmap, None, &overlays, &world, Mat4::IDENTITY).unwrap();
/// // The X arrow starts at pixel x = 30 (NDC 0.5), not at the centre.
/// assert_eq!(pixmap.pixel(32, 19).unwrap().red(), 255);
/// assert_eq!(pixmap.pixel(22, 19).unwrap().alpha(), 0);
/// ```
pub fn draw_overlays(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    overlays: &[SceneOverlay],
    world: &[Mat4],
    view_projection: Mat4,
) -> Result<(), OverlayError> {
    for overlay in overlays {
        // An index the loader checked; a missing one (never) falls back to the world frame.
        let model = overlay.object.and_then(|i| world.get(i)).copied().unwrap_or(Mat4::IDENTITY);
        let projector = Projector::for_pixmap(view_projection * model, pixmap)?;
        let pattern = overlay.pattern;
        match &overlay.shape {
            OverlayShape::Axes(axes) => draw_axes_with(pixmap, depth, &projector, axes, pattern)?,
            OverlayShape::Arrow { from, to, style } => {
                draw_arrow_with(pixmap, depth, &projector, *from, *to, style, pattern)?
            }
            OverlayShape::Grid { grid, style } => {
                draw_grid_with(pixmap, depth, &projector, grid, style, pattern)?
            }
            OverlayShape::Path { points, style } => {
                draw_polyline_with(pixmap, depth, &projector, points, style, pattern)?
            }
        }
    }
    Ok(())
}

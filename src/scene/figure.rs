//! A scene's figure primitives, validated: dots, angle arcs, translucent planes,
//! ghosts, and how the whole scene is drawn as a figure (2D mode, theme, scale).
//!
//! Planes, translucent objects and translucent ghosts are surfaces: they go
//! through the rasterizer's translucent pass ([`crate::raster::translucent`]),
//! after the opaque surfaces, back to front. Dots, arcs, plane outlines and
//! dashed ghosts are lines drawn after the scene's other overlays, depth-tested
//! against the opaque surfaces.

use glam::{Mat4, Vec3};
use tiny_skia::Pixmap;

use crate::mesh::Mesh;
use crate::overlay::{
    Arc, Dot, EdgeSelection, LinePattern, LineStyle, OverlayError, Projector, draw_arc, draw_dot,
    draw_polyline_with,
};
use crate::raster::DepthBuffer;

pub use super::figure_camera::{FIT_SHARE, fitted as fit_camera_to_points};
pub use super::figure_style::themed as themed_color;

/// Whether a figure is drawn in perspective space or flat.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FigureMode {
    /// The scene's own camera.
    #[default]
    ThreeD,
    /// Orthographic onto the xy plane (looking down −z, +y up), framed to fit,
    /// axes without z: the lecture's 2D examples drawn flat.
    TwoD,
}

/// Colors for a light or a dark slide.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Theme {
    /// Black ink on the scene's background.
    #[default]
    Light,
    /// A dark grey background; neutral greys mirrored, so black ink is near-white.
    Dark,
}

crate::keywords!(Theme, "theme", { "light" => Theme::Light, "dark" => Theme::Dark });

crate::keywords!(FigureMode, "figure mode", { "3d" => FigureMode::ThreeD, "2d" => FigureMode::TwoD });

/// A ghost's look as a scene file names it (`style = "dashed"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GhostStyle {
    /// The surface, see-through.
    Translucent,
    /// The outline edges, dashed.
    Dashed,
}

crate::keywords!(GhostStyle, "ghost style", {
    "translucent" => GhostStyle::Translucent,
    "dashed" => GhostStyle::Dashed,
});

/// One figure line drawing, in the frame of [`FigureOverlay::object`].
#[derive(Debug, Clone, PartialEq)]
pub enum FigureShape {
    /// A dot.
    Dot(Dot),
    /// An angle arc.
    Arc {
        /// Where and how far it turns.
        arc: Arc,
        /// Color, width, hidden parts.
        style: LineStyle,
        /// Solid, dashed or dotted.
        pattern: LinePattern,
    },
    /// A polyline (a plane's outline).
    Path {
        /// The points, a closed outline repeating its first.
        points: Vec<Vec3>,
        /// Color, width, hidden parts.
        style: LineStyle,
        /// Solid, dashed or dotted.
        pattern: LinePattern,
    },
}

/// A figure line drawing placed in an object's frame (`None`: the world).
#[derive(Debug, Clone, PartialEq)]
pub struct FigureOverlay {
    /// The object whose world matrix places the shape.
    pub object: Option<usize>,
    /// What is drawn.
    pub shape: FigureShape,
}

/// A translucent rectangle's surface (its outline is a [`FigureOverlay`]).
#[derive(Debug, Clone)]
pub struct FigurePlane {
    /// The object whose world matrix places it.
    pub object: Option<usize>,
    /// Two triangles each way round, so it shows from both sides under any culling.
    pub mesh: Mesh,
    /// Linear RGB.
    pub color: Vec3,
    /// 0..=1.
    pub opacity: f32,
}

/// Where a ghost is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GhostPose {
    /// This matrix in place of the object's own local transform (and animation).
    Local(Mat4),
    /// The object's world pose at this animation frame.
    Frame(u32),
}

/// How a ghost looks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GhostLook {
    /// The object's surface at this opacity, in `color` (the object's own when `None`).
    Translucent {
        /// Linear RGB, or the object's color.
        color: Option<Vec3>,
        /// 0..=1.
        opacity: f32,
    },
    /// The object's outline edges, dashed, in this style.
    Dashed(LineStyle),
}

/// Another pose of an object, drawn beside its transformed self.
#[derive(Debug, Clone, PartialEq)]
pub struct Ghost {
    /// The object (it has a mesh).
    pub object: usize,
    /// Where.
    pub pose: GhostPose,
    /// How.
    pub look: GhostLook,
}

/// Everything figure-specific about a scene.
#[derive(Debug, Clone)]
pub struct Figure {
    /// 3D or flat.
    pub mode: FigureMode,
    /// Light or dark.
    pub theme: Theme,
    /// Image size multiplier, > 0 (and line-width multiplier when not [`in_points`](Self::in_points)).
    pub scale: f32,
    /// Line widths and dot sizes are in points, like text: one point is
    /// [`pixels_per_point`](Self::pixels_per_point) of the output height,
    /// so they scale with the image. Set by a `[figure]` table and by `gimbal figure`;
    /// otherwise they are pixels times `scale`, as plain scenes (and their goldens) have them.
    pub in_points: bool,
    /// The image height at which one point is one pixel
    /// ([`REFERENCE_HEIGHT`](super::texts::REFERENCE_HEIGHT) unless `[figure] reference_height` says).
    pub reference_height: f32,
    /// `[camera] fit = true` (always on in 2D mode without an `ortho` height).
    pub fit: bool,
    /// A transparent background whatever the theme (`--transparent`).
    pub transparent: bool,
    /// Dots, arcs and plane outlines, in file order (points, then arcs, then planes).
    pub overlays: Vec<FigureOverlay>,
    /// Translucent planes.
    pub planes: Vec<FigurePlane>,
    /// Ghosts.
    pub ghosts: Vec<Ghost>,
}

impl Default for Figure {
    /// A 3D, light, scale-1 figure with no primitives.
    fn default() -> Self {
        Self {
            mode: FigureMode::ThreeD,
            theme: Theme::Light,
            scale: 1.0,
            in_points: false,
            reference_height: super::texts::REFERENCE_HEIGHT,
            fit: false,
            transparent: false,
            overlays: Vec::new(),
            planes: Vec::new(),
            ghosts: Vec::new(),
        }
    }
}

impl Figure {
    /// Pixels per unit of line width and dot size in an image `height` pixels
    /// high (after the scale): the text's pixels per point in a figure, else `scale`.
    ///
    /// ```
    /// use gimbal::scene::figure::Figure;
    /// let figure = Figure { in_points: true, ..Figure::default() };
    /// assert_eq!(figure.line_scale(1080), 2.0); // 1080 / 540
    /// assert_eq!(Figure { scale: 2.0, ..Figure::default() }.line_scale(1080), 2.0);
    /// assert_eq!(Figure::default().line_scale(1080), 1.0); // plain scene: pixels
    /// ```
    pub fn line_scale(&self, height: u32) -> f32 {
        if self.in_points { self.pixels_per_point(height) } else { self.scale }
    }

    /// Pixels per point of text (and, in a figure, of lines) in an image `height` pixels high.
    ///
    /// ```
    /// use gimbal::scene::figure::Figure;
    /// assert_eq!(Figure::default().pixels_per_point(270), 0.5);
    /// assert_eq!(Figure { reference_height: 720.0, ..Figure::default() }.pixels_per_point(1440), 2.0);
    /// ```
    pub fn pixels_per_point(&self, height: u32) -> f32 {
        height as f32 / self.reference_height
    }
}

/// The dark theme's background, sRGB `#202124`.
pub(crate) const DARK_BACKGROUND: [u8; 3] = [0x20, 0x21, 0x24];

/// Draws the figure's line drawings over a frame. `world` holds every object's
/// world matrix at this frame; `view_projection` is the camera's.
pub fn draw_figure_overlays(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    overlays: &[FigureOverlay],
    world: &[Mat4],
    view_projection: Mat4,
) -> Result<(), OverlayError> {
    for overlay in overlays {
        let model = overlay.object.and_then(|i| world.get(i)).copied().unwrap_or(Mat4::IDENTITY);
        let projector = Projector::for_pixmap(view_projection * model, pixmap)?;
        match &overlay.shape {
            FigureShape::Dot(dot) => draw_dot(pixmap, depth, &projector, dot)?,
            FigureShape::Arc { arc, style, pattern } => {
                draw_arc(pixmap, depth, &projector, arc, style, *pattern)?
            }
            FigureShape::Path { points, style, pattern } => {
                draw_polyline_with(pixmap, depth, &projector, points, style, *pattern)?
            }
        }
    }
    Ok(())
}

/// The edges a dashed ghost draws: the outline, not the triangulation.
pub(crate) const GHOST_EDGES: EdgeSelection =
    EdgeSelection::Feature { crease_angle: EdgeSelection::DEFAULT_CREASE_ANGLE };

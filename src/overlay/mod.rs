//! 2D vector drawing over a rendered frame with tiny-skia: wireframes, axes,
//! arrows, grids in any plane, polylines, dots ([`draw_dot`]) and angle arcs
//! ([`draw_arc`]), each solid, dashed or dotted ([`LinePattern`]).
//!
//! Every drawing here starts in 3D: points go through a matrix into clip space
//! ([`Projector`]), each segment is clipped against the near and far planes
//! (and a wide guard band in x/y) *before* the perspective divide, so nothing
//! is ever divided by `w ≤ 0`, and the result is mapped onto the pixmap with
//! the rasterizer's viewport: NDC x −1..1 → 0..width, y flipped so row 0 is
//! the top, pixel `(x, y)` centred at `(x + 0.5, y + 0.5)`.
//!
//! Lines are anti-aliased tiny-skia strokes. Given the frame's
//! [`DepthBuffer`](crate::raster::DepthBuffer), each projected segment is cut
//! into short pieces whose depth is compared with the buffer, so lines behind
//! the surface can be removed or drawn dashed ([`HiddenLines`]).
//!
//! Text (labels, captions) is drawn by [`crate::text`], over these lines.
//!
//! ```
//! use gimbal::color::LinearRgba;
//! use gimbal::overlay::{HiddenLines, LineStyle, Projector, draw_polyline};
//! use glam::{Mat4, Vec3};
//!
//! // An orthographic view of the square −1..1: one pixel per 0.1 units.
//! let mut pixmap = tiny_skia::Pixmap::new(20, 20).unwrap();
//! let projector = Projector::for_pixmap(Mat4::IDENTITY, &pixmap).unwrap();
//! let style = LineStyle { color: LinearRgba::opaque(Vec3::ONE), width: 1.0, hidden: HiddenLines::Shown };
//! // A horizontal line at NDC y = −0.05: screen y = 10.5, the centres of row 10.
//! let line = [Vec3::new(-1.0, -0.05, 0.5), Vec3::new(1.0, -0.05, 0.5)];
//! draw_polyline(&mut pixmap, None, &projector, &line, &style).unwrap();
//! assert_eq!(pixmap.pixel(10, 10).unwrap().alpha(), 255); // centred on row 10
//! assert_eq!(pixmap.pixel(10, 5).unwrap().alpha(), 0);
//! ```

mod arc;
mod clip;
pub(crate) mod edges;
mod error;
mod guides;
pub(crate) mod line_batch;
mod occlusion;
pub(crate) mod pattern;
pub(crate) mod point;
pub(crate) mod primitives;
mod projector;
mod style;
mod wireframe;

pub use arc::{Arc, ArcHeads, draw_arc};
pub(crate) use arc::{screen_length as arc_screen_length, trim_for_head};
pub use error::OverlayError;
pub use guides::{GuideOptions, MeshGuides, ground_grid};
pub(crate) use occlusion::Occlusion;
pub use occlusion::{DEPTH_BIAS, DEPTH_SLOPE_FACTOR};
pub use pattern::LinePattern;
pub use point::{Dot, draw_dot};
pub use primitives::{
    Axes, GRID_GREY, Grid, MAX_GRID_CELLS, draw_arrow, draw_arrow_with, draw_axes, draw_axes_with, draw_grid,
    draw_grid_with, draw_polyline, draw_polyline_with,
};
pub use projector::Projector;
pub use style::{HiddenLines, LineStyle};
pub use wireframe::{
    EdgeSelection, WireframeStyle, draw_frame_wireframe, draw_vertex_colored_wireframe, draw_wireframe,
    draw_wireframe_with,
};

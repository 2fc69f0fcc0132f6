//! A dot at a 3D point: a filled disc in screen space, depth-tested at its centre.

use glam::Vec3;
use tiny_skia::{FillRule, Paint, PathBuilder, Pixmap, Stroke, Transform};

use super::error::OverlayError;
use super::line_batch::LineBatch;
use super::primitives::finite;
use super::projector::Projector;
use super::style::{HiddenLines, LineStyle};
use crate::raster::DepthBuffer;

/// Outline width of a hidden dot drawn as a ring, as a share of its diameter.
pub(crate) const RING_SHARE: f32 = 0.2;

/// A dot: where, how big, and what happens when a surface covers it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dot {
    /// The dot's centre, in the projector's input space.
    pub position: Vec3,
    /// Color, diameter in pixels (`width`), and the hidden treatment: behind a
    /// surface it is not drawn (`Removed`), drawn as a ring (`Dashed`) or drawn
    /// as if in front (`Shown`).
    pub style: LineStyle,
}

/// Draws `dot` as a disc `style.width` pixels across, centred on its projection.
///
/// A dot is a point, so it is either wholly in front of the surface or wholly
/// behind it: the depth test is made once, at the centre.
///
/// ```
/// use gimbal::color::LinearRgba;
/// use gimbal::overlay::{Dot, HiddenLines, LineStyle, Projector, draw_dot};
/// use glam::{Mat4, Vec3};
///
/// let mut pixmap = tiny_skia::Pixmap::new(20, 20).unwrap();
/// let projector = Projector::for_pixmap(Mat4::IDENTITY, &pixmap).unwrap();
/// let style = LineStyle { color: LinearRgba::opaque(Vec3::ONE), width: 6.0, hidden: HiddenLines::Shown };
/// // NDC (0, 0) is pixel corner (10, 10): the disc of radius 3 covers the pixels around it.
/// draw_dot(&mut pixmap, None, &projector, &Dot { position: Vec3::new(0.0, 0.0, 0.5), style }).unwrap();
/// assert_eq!(pixmap.pixel(10, 10).unwrap().alpha(), 255);
/// assert_eq!(pixmap.pixel(9, 9).unwrap().alpha(), 255);
/// assert_eq!(pixmap.pixel(14, 10).unwrap().alpha(), 0);
/// ```
pub fn draw_dot(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    projector: &Projector,
    dot: &Dot,
) -> Result<(), OverlayError> {
    dot.style.validate()?;
    finite("dot position", dot.position)?;
    let batch = LineBatch::new(pixmap, depth, dot.style.hidden)?;
    let Some(centre) = projector.project_point(dot.position) else { return Ok(()) };
    let visible = batch.is_visible(centre);
    let radius = dot.style.width * 0.5;
    let Some(circle) = PathBuilder::from_circle(centre.x, centre.y, radius) else { return Ok(()) };
    let mut paint = Paint { anti_alias: true, ..Paint::default() };
    paint.set_color(dot.style.skia_color());
    match (visible, dot.style.hidden) {
        (true, _) | (false, HiddenLines::Shown) => {
            pixmap.fill_path(&circle, &paint, FillRule::Winding, Transform::identity(), None);
        }
        (false, HiddenLines::Dashed) => {
            // A ring inside the disc's outline: the point is there, but behind.
            let ring_width = dot.style.width * RING_SHARE;
            let inner = PathBuilder::from_circle(centre.x, centre.y, radius - ring_width * 0.5);
            let stroke = Stroke { width: ring_width, ..Stroke::default() };
            if let Some(inner) = inner {
                pixmap.stroke_path(&inner, &paint, &stroke, Transform::identity(), None);
            }
        }
        (false, HiddenLines::Removed) => {}
    }
    Ok(())
}

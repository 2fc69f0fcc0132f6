//! Figure primitives: polylines, arrows, axes and ground grids, projected and near-clipped.
//!
//! Each takes a [`Projector`] (the figure's view-projection and viewport) and,
//! like the wireframe, an optional depth buffer so a mesh can hide them.

use glam::{Vec2, Vec3};
use tiny_skia::{FillRule, Paint, PathBuilder, Pixmap, Transform};

use super::error::OverlayError;
use super::line_batch::LineBatch;
use super::pattern::LinePattern;
use super::projector::Projector;
use super::style::{HiddenLines, LineStyle};
use crate::color::LinearRgba;
use crate::raster::DepthBuffer;

/// Arrowhead length in line widths, its floor in pixels, and its cap as a share of the projected arrow.
pub(crate) const HEAD_LENGTH_WIDTHS: f32 = 5.0;
pub(crate) const HEAD_LENGTH_MIN: f32 = 8.0;
pub(crate) const HEAD_LENGTH_MAX_SHARE: f32 = 0.5;
/// Arrowhead half-width over its length.
pub(crate) const HEAD_HALF_WIDTH_RATIO: f32 = 0.4;
/// The most cells a grid may have along one side.
pub const MAX_GRID_CELLS: u32 = 4096;

/// The default grid line color, sRGB `#b4b4b4`: a scene's `[grid]` and
/// `render --grid` both use it.
pub const GRID_GREY: u8 = 0xb4;

/// Checks that a point or vector is finite.
pub(super) fn finite(what: &'static str, v: Vec3) -> Result<(), OverlayError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(OverlayError::BadPrimitive { what, expected: "finite", got: format!("{v}") })
    }
}

/// Draws the open polyline through `points` (in the projector's input space).
///
/// Fewer than two points draw nothing. See the [module example](super).
pub fn draw_polyline(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    projector: &Projector,
    points: &[Vec3],
    style: &LineStyle,
) -> Result<(), OverlayError> {
    draw_polyline_with(pixmap, depth, projector, points, style, LinePattern::Solid)
}

/// [`draw_polyline`] with its visible part stroked in `pattern` (the dashes run on across joints).
pub fn draw_polyline_with(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    projector: &Projector,
    points: &[Vec3],
    style: &LineStyle,
    pattern: LinePattern,
) -> Result<(), OverlayError> {
    style.validate()?;
    for &point in points {
        finite("polyline point", point)?;
    }
    let mut batch = LineBatch::new(pixmap, depth, style.hidden)?.with_pattern(pattern);
    for pair in points.windows(2) {
        if let Some((start, end)) = projector.project_segment(pair[0], pair[1]) {
            batch.add(start, end);
        }
    }
    batch.stroke(pixmap, style);
    Ok(())
}

/// Draws a 3D arrow from `from` to `to` with a filled arrowhead at `to`.
///
/// The head is a triangle in screen space, `5 × width` long (at least 8 px,
/// at most half the projected arrow), pointing along the projected shaft. It
/// is drawn when the tip is in front of the near plane and not hidden (with
/// [`HiddenLines::Dashed`], also when hidden). An arrow pointing straight at the
/// viewer has no visible direction and gets no head.
///
/// ```
/// use gimbal::color::LinearRgba;
/// use gimbal::overlay::{HiddenLines, LineStyle, Projector, draw_arrow};
/// use glam::{Mat4, Vec3};
///
/// let mut pixmap = tiny_skia::Pixmap::new(40, 40).unwrap();
/// let projector = Projector::for_pixmap(Mat4::IDENTITY, &pixmap).unwrap();
/// let style = LineStyle { color: LinearRgba::opaque(Vec3::X), width: 2.0, hidden: HiddenLines::Shown };
/// // From the centre (20, 20) to the right edge's middle (36, 20).
/// draw_arrow(&mut pixmap, None, &projector, Vec3::new(0.0, 0.0, 0.5), Vec3::new(0.8, 0.0, 0.5), &style).unwrap();
/// assert_eq!(pixmap.pixel(25, 19).unwrap().alpha(), 255); // on the shaft
/// assert_eq!(pixmap.pixel(33, 16).unwrap().alpha(), 0); // above the shaft, outside the head
/// assert_eq!(pixmap.pixel(29, 18).unwrap().alpha(), 255); // inside the head, beside the shaft
/// ```
pub fn draw_arrow(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    projector: &Projector,
    from: Vec3,
    to: Vec3,
    style: &LineStyle,
) -> Result<(), OverlayError> {
    draw_arrow_with(pixmap, depth, projector, from, to, style, LinePattern::Solid)
}

/// [`draw_arrow`] with its shaft stroked in `pattern` (the head stays filled).
pub fn draw_arrow_with(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    projector: &Projector,
    from: Vec3,
    to: Vec3,
    style: &LineStyle,
    pattern: LinePattern,
) -> Result<(), OverlayError> {
    style.validate()?;
    finite("arrow start", from)?;
    finite("arrow end", to)?;
    let mut batch = LineBatch::new(pixmap, depth, style.hidden)?.with_pattern(pattern);
    let Some((start, end)) = projector.project_segment(from, to) else { return Ok(()) };
    let tip = projector.project_point(to).filter(|&tip| tip == end);
    let shaft = (end - start).truncate();
    let head = match tip {
        Some(tip) if shaft.length() > 0.0 => {
            let length = head_length(style.width, shaft.length());
            let show = style.hidden == HiddenLines::Dashed || batch.is_visible(tip);
            show.then_some((tip, shaft / shaft.length(), length))
        }
        _ => None,
    };
    // The shaft stops at the head's base so its round cap stays inside the head.
    let shaft_end = match head {
        Some((_, _, length)) => start.lerp(end, 1.0 - length / shaft.length()),
        None => end,
    };
    batch.add(start, shaft_end);
    batch.stroke(pixmap, style);
    if let Some((tip, direction, length)) = head {
        fill_head(pixmap, style, tip.truncate(), direction, length);
    }
    Ok(())
}

/// The arrowhead's length in pixels for a line `width` wide on a shaft `shaft` pixels long.
pub(crate) fn head_length(width: f32, shaft: f32) -> f32 {
    (HEAD_LENGTH_WIDTHS * width).max(HEAD_LENGTH_MIN).min(HEAD_LENGTH_MAX_SHARE * shaft)
}

/// Fills the triangular arrowhead with its point at `tip`, pointing along unit `direction`.
pub(super) fn fill_head(pixmap: &mut Pixmap, style: &LineStyle, tip: Vec2, direction: Vec2, length: f32) {
    let base = tip - direction * length;
    let side = direction.perp() * (length * HEAD_HALF_WIDTH_RATIO);
    let mut path = PathBuilder::new();
    path.move_to(tip.x, tip.y);
    path.line_to(base.x + side.x, base.y + side.y);
    path.line_to(base.x - side.x, base.y - side.y);
    path.close();
    let Some(path) = path.finish() else { return };
    let mut paint = Paint { anti_alias: true, ..Paint::default() };
    paint.set_color(style.skia_color());
    pixmap.fill_path(&path, &paint, FillRule::Winding, Transform::identity(), None);
}

/// World axes drawn as three arrows: X red, Y green, Z blue.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axes {
    /// Where the three arrows start.
    pub origin: Vec3,
    /// Length of each arrow in world units, > 0.
    pub length: f32,
    /// Stroke width in pixels.
    pub width: f32,
    /// What happens behind the surface.
    pub hidden: HiddenLines,
    /// Colors of the X, Y and Z arrows (linear RGB).
    pub colors: [LinearRgba; 3],
    /// Which of the X, Y and Z arrows are drawn (a 2D figure leaves out Z).
    pub drawn: [bool; 3],
}

impl Default for Axes {
    /// Unit axes at the origin, 2 px wide, pure red, green and blue, hidden parts dashed.
    fn default() -> Self {
        Self {
            origin: Vec3::ZERO,
            length: 1.0,
            width: 2.0,
            hidden: HiddenLines::Dashed,
            colors: [LinearRgba::opaque(Vec3::X), LinearRgba::opaque(Vec3::Y), LinearRgba::opaque(Vec3::Z)],
            drawn: [true; 3],
        }
    }
}

/// Draws `axes`: an arrow from the origin along +X, +Y and +Z, in that order.
///
/// ```
/// use gimbal::overlay::{Axes, HiddenLines, Projector, draw_axes};
/// use glam::Mat4;
///
/// let mut pixmap = tiny_skia::Pixmap::new(40, 40).unwrap();
/// let projector = Projector::for_pixmap(Mat4::IDENTITY, &pixmap).unwrap();
/// let axes = Axes { length: 0.8, hidden: HiddenLines::Shown, ..Axes::default() };
/// draw_axes(&mut pixmap, None, &projector, &axes).unwrap();
/// let red = pixmap.pixel(25, 19).unwrap(); // on +X, right of the centre
/// assert_eq!((red.red(), red.green(), red.alpha()), (255, 0, 255));
/// let green = pixmap.pixel(19, 14).unwrap(); // on +Y, above the centre
/// assert_eq!((green.red(), green.green(), green.alpha()), (0, 255, 255));
/// ```
pub fn draw_axes(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    projector: &Projector,
    axes: &Axes,
) -> Result<(), OverlayError> {
    draw_axes_with(pixmap, depth, projector, axes, LinePattern::Solid)
}

/// [`draw_axes`] with the shafts stroked in `pattern`.
pub fn draw_axes_with(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    projector: &Projector,
    axes: &Axes,
    pattern: LinePattern,
) -> Result<(), OverlayError> {
    finite("axes origin", axes.origin)?;
    if !(axes.length.is_finite() && axes.length > 0.0) {
        let got = axes.length.to_string();
        return Err(OverlayError::BadPrimitive { what: "axes length", expected: "finite and > 0", got });
    }
    let arrows = [Vec3::X, Vec3::Y, Vec3::Z].into_iter().zip(axes.colors).zip(axes.drawn);
    for ((direction, color), _) in arrows.filter(|(_, drawn)| *drawn) {
        let style = LineStyle { color, width: axes.width, hidden: axes.hidden };
        let tip = axes.origin + direction * axes.length;
        draw_arrow_with(pixmap, depth, projector, axes.origin, tip, &style, pattern)?;
    }
    Ok(())
}

/// A rectangular grid of lines on a plane: the points `corner + i·step_u + j·step_v`
/// for `i` in `0..=cells_u`, `j` in `0..=cells_v`, joined along both directions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// One corner of the grid.
    pub corner: Vec3,
    /// One cell along the first direction.
    pub step_u: Vec3,
    /// One cell along the second direction.
    pub step_v: Vec3,
    /// Cells along `step_u`, 1..=[`MAX_GRID_CELLS`].
    pub cells_u: u32,
    /// Cells along `step_v`, 1..=[`MAX_GRID_CELLS`].
    pub cells_v: u32,
}

impl Grid {
    /// Every line of the grid as world-space end points: the `cells_u + 1`
    /// lines along `step_v`, then the `cells_v + 1` along `step_u`.
    pub fn lines(&self) -> impl Iterator<Item = (Vec3, Vec3)> + '_ {
        let span_u = self.step_u * self.cells_u as f32;
        let span_v = self.step_v * self.cells_v as f32;
        let along_v = (0..=self.cells_u)
            .map(move |i| self.corner + self.step_u * i as f32)
            .map(move |s| (s, s + span_v));
        let along_u = (0..=self.cells_v)
            .map(move |j| self.corner + self.step_v * j as f32)
            .map(move |s| (s, s + span_u));
        along_v.chain(along_u)
    }

    /// A ground grid on the plane y = 0 centred on the origin: `2 · half_cells`
    /// cells of side `spacing` along X and along Z.
    ///
    /// ```
    /// let grid = gimbal::overlay::Grid::ground(5, 0.5);
    /// assert_eq!(grid.corner, glam::Vec3::new(-2.5, 0.0, -2.5));
    /// assert_eq!(grid.cells_u, 10);
    /// ```
    pub fn ground(half_cells: u32, spacing: f32) -> Self {
        let half = half_cells as f32 * spacing;
        Self {
            corner: Vec3::new(-half, 0.0, -half),
            step_u: Vec3::new(spacing, 0.0, 0.0),
            step_v: Vec3::new(0.0, 0.0, spacing),
            cells_u: half_cells.saturating_mul(2),
            cells_v: half_cells.saturating_mul(2),
        }
    }

    /// A grid centred on `centre` in the plane spanned by the unit directions `u`
    /// and `v`: `2 · half_cells` cells of side `spacing` along each.
    ///
    /// ```
    /// use glam::Vec3;
    /// // The xy plane (a 2D figure's grid): 4 × 4 cells of 0.5 from (−1, −1, 0).
    /// let grid = gimbal::overlay::Grid::in_plane(Vec3::ZERO, Vec3::X, Vec3::Y, 2, 0.5);
    /// assert_eq!(grid.corner, Vec3::new(-1.0, -1.0, 0.0));
    /// assert_eq!((grid.step_v, grid.cells_v), (Vec3::new(0.0, 0.5, 0.0), 4));
    /// ```
    pub fn in_plane(centre: Vec3, u: Vec3, v: Vec3, half_cells: u32, spacing: f32) -> Self {
        let half = half_cells as f32 * spacing;
        Self {
            corner: centre - (u + v) * half,
            step_u: u * spacing,
            step_v: v * spacing,
            cells_u: half_cells.saturating_mul(2),
            cells_v: half_cells.saturating_mul(2),
        }
    }

    /// Checks the vectors are finite and the cell counts in range.
    pub(crate) fn validate(&self) -> Result<(), OverlayError> {
        finite("grid corner", self.corner)?;
        finite("grid step_u", self.step_u)?;
        finite("grid step_v", self.step_v)?;
        for (what, cells) in [("grid cells_u", self.cells_u), ("grid cells_v", self.cells_v)] {
            if !(1..=MAX_GRID_CELLS).contains(&cells) {
                let expected = "within 1..=4096";
                return Err(OverlayError::BadPrimitive { what, expected, got: cells.to_string() });
            }
        }
        Ok(())
    }
}

/// Draws `grid`'s lines in one style (a ground grid usually wants `HiddenLines::Removed`
/// so the mesh standing on it hides the lines behind it).
///
/// ```
/// use gimbal::overlay::{Grid, HiddenLines, LineStyle, Projector, draw_grid};
/// use glam::{Mat4, Vec3};
///
/// // Seen from straight above (x right, z down the image), ±2 units on 40×40 pixels.
/// let view = glam::camera::rh::view::look_at_mat4(Vec3::new(0.0, 5.0, 0.0), Vec3::ZERO, Vec3::NEG_Z);
/// let projection = glam::camera::rh::proj::directx::orthographic(-2.0, 2.0, -2.0, 2.0, 0.1, 10.0);
/// let mut pixmap = tiny_skia::Pixmap::new(40, 40).unwrap();
/// let projector = Projector::for_pixmap(projection * view, &pixmap).unwrap();
/// let style = LineStyle { width: 2.0, hidden: HiddenLines::Shown, ..LineStyle::default() };
/// draw_grid(&mut pixmap, None, &projector, &Grid::ground(1, 1.0), &style).unwrap();
/// // The line x = 0 is the boundary of columns 19 and 20; cell centres stay empty.
/// assert_eq!(pixmap.pixel(19, 15).unwrap().alpha(), 255);
/// assert_eq!(pixmap.pixel(15, 15).unwrap().alpha(), 0);
/// ```
pub fn draw_grid(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    projector: &Projector,
    grid: &Grid,
    style: &LineStyle,
) -> Result<(), OverlayError> {
    draw_grid_with(pixmap, depth, projector, grid, style, LinePattern::Solid)
}

/// [`draw_grid`] with its lines stroked in `pattern`.
pub fn draw_grid_with(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    projector: &Projector,
    grid: &Grid,
    style: &LineStyle,
    pattern: LinePattern,
) -> Result<(), OverlayError> {
    style.validate()?;
    grid.validate()?;
    let mut batch = LineBatch::new(pixmap, depth, style.hidden)?.with_pattern(pattern);
    for (start, end) in grid.lines() {
        if let Some((a, b)) = projector.project_segment(start, end) {
            batch.add(a, b);
        }
    }
    batch.stroke(pixmap, style);
    Ok(())
}

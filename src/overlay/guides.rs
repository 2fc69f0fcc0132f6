//! A mesh's guides: the world axes and a ground grid sized to the mesh, as
//! `gimbal render MESH --axes --grid` draws them.

use glam::{Mat4, Vec3};
use tiny_skia::Pixmap;

use super::{Axes, GRID_GREY, Grid, HiddenLines, LineStyle, MAX_GRID_CELLS, OverlayError, Projector};
use super::{draw_axes, draw_grid};
use crate::color::{LinearRgba, srgb8_to_linear};
use crate::mesh::Bounds;
use crate::raster::DepthBuffer;

/// What guides to draw and how heavy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GuideOptions {
    /// The world axes from the origin.
    pub axes: bool,
    /// A grid on the plane of the mesh's lowest point.
    pub grid: bool,
    /// The grid's cell side; `None` picks a power of ten giving 2 to 20 cells across the mesh.
    pub grid_spacing: Option<f32>,
    /// Multiplies every line width (a figure's `--scale`).
    pub scale: f32,
    /// The grid's color (the scene `[grid]`'s grey by default).
    pub grid_color: LinearRgba,
}

impl Default for GuideOptions {
    fn default() -> Self {
        let grey = srgb8_to_linear(GRID_GREY);
        let grid_color = LinearRgba::opaque(Vec3::splat(grey));
        GuideOptions { axes: false, grid: false, grid_spacing: None, scale: 1.0, grid_color }
    }
}

/// The axes and grid sized to one placed mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshGuides {
    /// The world axes, if asked.
    pub axes: Option<Axes>,
    /// The ground grid and its style, if asked.
    pub grid: Option<(Grid, LineStyle)>,
}

impl MeshGuides {
    /// The axes (from the origin, reaching past the mesh) and the grid (under the
    /// mesh) that `options` ask for, for a mesh whose world bounds are `bounds`.
    ///
    /// ```
    /// use gimbal::mesh::Bounds;
    /// use gimbal::overlay::{GuideOptions, MeshGuides};
    /// use glam::Vec3;
    ///
    /// let bounds = Bounds { min: Vec3::new(-2.0, -1.0, -2.0), max: Vec3::new(2.0, 1.0, 2.0) };
    /// let guides = MeshGuides::new(&bounds, &GuideOptions { axes: true, grid: true, ..Default::default() });
    /// assert_eq!(guides.axes.unwrap().length, 2.5); // 1.25 × the farthest extent
    /// let (grid, _) = guides.grid.unwrap();
    /// // 4 units across: 1-unit cells, one past the mesh each way, on its floor y = −1.
    /// assert_eq!((grid.step_u, grid.cells_u), (Vec3::X, 6));
    /// assert_eq!(grid.corner, Vec3::new(-3.0, -1.0, -3.0));
    /// ```
    pub fn new(bounds: &Bounds, options: &GuideOptions) -> Self {
        let axes = options.axes.then(|| {
            // Far enough out that each arrow's head clears the mesh around the origin.
            let reach = bounds.min.abs().max(bounds.max.abs()).max_element() * 1.25;
            let length = if reach > 0.0 && reach.is_finite() { reach } else { 1.0 };
            let defaults = Axes::default();
            Axes { length, width: defaults.width * options.scale, ..defaults }
        });
        let grid = options.grid.then(|| {
            let style =
                LineStyle { color: options.grid_color, width: options.scale, hidden: HiddenLines::Removed };
            (ground_grid(bounds, options.grid_spacing), style)
        });
        MeshGuides { axes, grid }
    }

    /// The corners and tips the guides draw, for framing a camera on them.
    pub fn points(&self) -> Vec<Vec3> {
        let mut points = Vec::new();
        if let Some(axes) = &self.axes {
            points.push(axes.origin);
            points.extend([Vec3::X, Vec3::Y, Vec3::Z].map(|d| axes.origin + d * axes.length));
        }
        if let Some((grid, _)) = &self.grid {
            let (u, v) = (grid.step_u * grid.cells_u as f32, grid.step_v * grid.cells_v as f32);
            points.extend([grid.corner, grid.corner + u, grid.corner + v, grid.corner + u + v]);
        }
        points
    }

    /// Draws the grid and then the axes over a rendered frame seen through
    /// `view_projection`, their hidden parts as their styles say.
    ///
    /// # Errors
    /// The overlay's errors (a non-finite matrix, a depth buffer of another size).
    pub fn draw(
        &self,
        color: &mut Pixmap,
        depth: &DepthBuffer,
        view_projection: Mat4,
    ) -> Result<(), OverlayError> {
        let projector = Projector::for_pixmap(view_projection, color)?;
        if let Some((grid, style)) = &self.grid {
            draw_grid(color, Some(depth), &projector, grid, style)?;
        }
        if let Some(axes) = &self.axes {
            draw_axes(color, Some(depth), &projector, axes)?;
        }
        Ok(())
    }
}

/// A grid on the plane of the lowest point of `bounds`, `spacing` apart (by
/// default a power of ten giving 2 to 20 cells across the largest side), wide
/// enough to reach under the whole mesh from the origin.
pub fn ground_grid(bounds: &Bounds, spacing: Option<f32>) -> Grid {
    let side = bounds.largest_side();
    let spacing = spacing.unwrap_or_else(|| {
        let mut spacing = 1.0_f32;
        // Bounded loops: a finite positive side reaches the range within ~80 steps each way.
        while side.is_finite() && side > 0.0 && side / spacing >= 20.0 && spacing < 1e30 {
            spacing *= 10.0;
        }
        while side.is_finite() && side > 0.0 && side / spacing < 2.0 && spacing > 1e-30 {
            spacing /= 10.0;
        }
        spacing
    });
    let reach = Vec3::new(bounds.min.x, 0.0, bounds.min.z)
        .abs()
        .max(Vec3::new(bounds.max.x, 0.0, bounds.max.z).abs());
    let half_cells =
        ((reach.max_element() / spacing).ceil() as u32).saturating_add(1).min(MAX_GRID_CELLS / 2);
    let mut grid = Grid::ground(half_cells, spacing);
    grid.corner.y = bounds.min.y;
    grid
}

//! The figure flags of `gimbal render` (and of any command that makes slide
//! figures): `--scale`, `--theme`, `--transparent`, `--grid-spacing`, and the
//! framing of a mesh's `--axes` and `--grid`.

use anyhow::{Context, bail};
use glam::Vec3;

use gimbal::color::{LinearRgba, srgb8_to_linear};
use gimbal::mesh::Bounds;
use gimbal::overlay::{Axes, Grid, HiddenLines, LineStyle, MAX_GRID_CELLS};
use gimbal::raster::{Background, Frame};
use gimbal::scene::Scene;
use gimbal::scene::figure::{Theme, fit_camera_to_points, themed_color};

use super::values;
use super::view::ViewArgs;

/// How a figure is sized and colored for a slide.
#[derive(Debug, Clone, clap::Args)]
pub struct FigureArgs {
    /// Multiply the image size and every line width and dot size by S (2 for a retina slide).
    #[arg(long, value_name = "S", value_parser = values::positive)]
    pub scale: Option<f32>,

    /// Colors for a light or a dark slide: light (black ink) or dark (near-white ink on dark grey).
    #[arg(long, value_name = "THEME", value_parser = theme)]
    pub theme: Option<Theme>,

    /// A transparent background, whatever the theme or the scene says.
    #[arg(long)]
    pub transparent: bool,

    /// Meshes: the --grid cell side in world units [default: a power of ten giving 2 to 20 cells across the mesh].
    #[arg(long, value_name = "UNITS", value_parser = values::positive)]
    pub grid_spacing: Option<f32>,
}

fn theme(text: &str) -> Result<Theme, String> {
    text.parse::<Theme>().map_err(|e| e.to_string())
}

/// The dark theme's background for a mesh render, sRGB `#202124`.
fn dark_background() -> Background {
    let [r, g, b] = [0x20, 0x21, 0x24].map(srgb8_to_linear);
    Background::Color(LinearRgba::opaque(Vec3::new(r, g, b)))
}

impl FigureArgs {
    /// The scale, 1 when not given.
    pub fn scale(&self) -> f32 {
        self.scale.unwrap_or(1.0)
    }

    /// Applies the flags to a loaded scene; `fit` is `--fit` (frame objects and overlays).
    pub fn apply_to_scene(&self, scene: &mut Scene, fit: bool) -> anyhow::Result<()> {
        if let Some(scale) = self.scale {
            scene.set_figure_scale(scale)?;
        }
        if let Some(theme) = self.theme {
            scene.set_theme(theme);
        }
        if self.transparent {
            scene.set_transparent(true);
        }
        if fit {
            scene.fit_camera()?;
        }
        Ok(())
    }

    /// Applies the flags to a mesh frame: its size times the scale, the theme's background.
    pub fn apply_to_frame(&self, frame: &mut Frame) -> anyhow::Result<()> {
        let scale = self.scale();
        let scaled = |side: u32| (side as f32 * scale).round();
        let (width, height) = (scaled(frame.settings.width), scaled(frame.settings.height));
        let max = gimbal::raster::viewport::MAX_SIDE as f32;
        if !(width >= 1.0 && height >= 1.0 && width <= max && height <= max) {
            bail!("--scale {scale} makes the image {width}×{height}; each side must be 1..={max}");
        }
        (frame.settings.width, frame.settings.height) = (width as u32, height as u32);
        if self.theme == Some(Theme::Dark) {
            frame.settings.background = dark_background();
        }
        if self.transparent {
            frame.settings.background = Background::Transparent;
        }
        Ok(())
    }

    /// A line color as the theme draws it (the scene's rule: greys mirrored in the dark theme).
    pub fn ink(&self, light: Vec3) -> Vec3 {
        themed_color(LinearRgba::opaque(light), self.theme.unwrap_or_default()).rgb
    }
}

/// A mesh's `--axes` and `--grid`, sized to its placed bounds.
pub struct MeshFigure {
    /// The world axes, if asked.
    pub axes: Option<Axes>,
    /// The ground grid and its style, if asked.
    pub grid: Option<(Grid, LineStyle)>,
}

impl MeshFigure {
    /// The axes (from the origin, reaching past the mesh) and the grid (under the mesh) the flags ask for.
    pub fn new(bounds: &Bounds, axes: bool, grid: bool, flags: &FigureArgs) -> Self {
        let scale = flags.scale();
        let axes = axes.then(|| {
            // Far enough out that each arrow's head clears the mesh around the origin.
            let reach = bounds.min.abs().max(bounds.max.abs()).max_element() * 1.25;
            let length = if reach > 0.0 && reach.is_finite() { reach } else { 1.0 };
            let defaults = Axes::default();
            Axes { length, width: defaults.width * scale, ..defaults }
        });
        let grid = grid.then(|| {
            let (grid, mut style) = ground_grid(bounds, flags.grid_spacing);
            style.width *= scale;
            style.color = LinearRgba::opaque(flags.ink(style.color.rgb));
            (grid, style)
        });
        Self { axes, grid }
    }

    /// The corners and tips the figure draws, for framing.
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

    /// Reframes `frame`'s camera, when the flags gave none, so the mesh and the figure both fit.
    pub fn frame(&self, view: &ViewArgs, frame: &mut Frame, mesh_bounds: &Bounds) -> anyhow::Result<()> {
        let points = self.points();
        if points.is_empty() || view.eye.is_some() || view.orbit.is_some() {
            return Ok(());
        }
        let (min, max) =
            points.iter().fold((mesh_bounds.min, mesh_bounds.max), |(lo, hi), &p| (lo.min(p), hi.max(p)));
        let framing = view.camera(min, max)?;
        // Tighter than the bounding sphere: every corner and tip inside, the view direction kept.
        let corners: Vec<Vec3> = (0..8)
            .map(|i| Vec3::select(glam::BVec3::new(i & 1 == 0, i & 2 == 0, i & 4 == 0), min, max))
            .chain(points)
            .collect();
        let camera = fit_camera_to_points(&framing, &corners, view.aspect()).unwrap_or(framing);
        frame.view = camera.view().context("the camera")?;
        frame.projection = camera.projection_matrix(view.aspect()).context("the projection")?;
        Ok(())
    }
}

/// A grid on the plane of the mesh's lowest point, `spacing` apart (by default a
/// power of ten giving 2 to 20 cells across the mesh's largest side), in the
/// scene `[grid]`'s default grey `#b4b4b4`.
fn ground_grid(bounds: &Bounds, spacing: Option<f32>) -> (Grid, LineStyle) {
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
    let style = LineStyle {
        color: LinearRgba::opaque(Vec3::splat(srgb8_to_linear(gimbal::overlay::GRID_GREY))),
        width: 1.0,
        hidden: HiddenLines::Removed,
    };
    (grid, style)
}

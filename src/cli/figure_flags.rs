//! The figure flags of `gimbal render` (and of any command that makes slide
//! figures): `--scale`, `--theme`, `--transparent`, `--grid-spacing`, and the
//! framing of a mesh's `--axes` and `--grid`.

use anyhow::{Context, bail};
use glam::Vec3;

use gimbal::color::{LinearRgba, srgb8_to_linear};
use gimbal::mesh::Bounds;
use gimbal::overlay::{GuideOptions, MeshGuides};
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
        let max = gimbal::raster::MAX_SIDE as f32;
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

/// A mesh's guides. A scene draws its own with `[[axes]]` and `[grid]`, so
/// `gimbal render SCENE.toml` refuses these flags ([`MeshGuideArgs::ids`]).
#[derive(Debug, Clone, clap::Args)]
pub struct MeshGuideArgs {
    /// Meshes: draw the world axes (X red, Y green, Z blue) from the origin, sized to the mesh, hidden parts dashed.
    #[arg(long)]
    pub axes: bool,

    /// Meshes: draw a ground grid under the mesh (the plane y = the mesh's lowest point).
    #[arg(long)]
    pub grid: bool,

    /// Meshes: the --grid cell side in world units [default: a power of ten giving 2 to 20 cells across the mesh].
    #[arg(long, value_name = "UNITS", value_parser = values::positive)]
    pub grid_spacing: Option<f32>,
}

impl MeshGuideArgs {
    /// The clap ids of these flags, read from the type itself.
    pub fn ids() -> Vec<String> {
        use clap::Args;
        Self::augment_args(clap::Command::new("guides"))
            .get_arguments()
            .map(|a| a.get_id().to_string())
            .collect()
    }

    /// The guides asked for, sized to a mesh whose placed bounds are `bounds`,
    /// weighted and colored as the `figure` flags say; `None` when none is asked.
    pub fn guides(&self, bounds: &Bounds, figure: &FigureArgs) -> Option<MeshGuides> {
        if !(self.axes || self.grid) {
            return None;
        }
        let grey = GuideOptions::default().grid_color.rgb;
        let options = GuideOptions {
            axes: self.axes,
            grid: self.grid,
            grid_spacing: self.grid_spacing,
            scale: figure.scale(),
            grid_color: LinearRgba::opaque(figure.ink(grey)),
        };
        Some(MeshGuides::new(bounds, &options))
    }
}

/// Reframes `frame`'s camera, when the flags gave none, so the mesh and its guides both fit.
pub fn frame_guides(
    guides: &MeshGuides,
    view: &ViewArgs,
    frame: &mut Frame,
    mesh_bounds: &Bounds,
) -> anyhow::Result<()> {
    let points = guides.points();
    if points.is_empty() || view.look.eye.is_some() || view.look.orbit.is_some() {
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

//! Rendering a preset into the file kinds `gimbal figure` writes.

use std::path::Path;

use tiny_skia::Pixmap;

use super::error::FigureError;
use super::options::FigureOptions;
use super::preset::Preset;
use crate::encode;
use crate::scene::Scene;

/// What to write: a still PNG (frame 0), or the whole animation as a contact
/// sheet, an animated GIF or an animated PNG.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FigureKind {
    /// Frame 0 as a PNG.
    Still,
    /// Every frame in a grid, each numbered (a strip of the steps).
    Sheet,
    /// An animated GIF.
    Gif,
    /// An animated PNG.
    Apng,
}

impl FigureKind {
    /// The flag of `gimbal figure` that writes this kind.
    pub fn flag(self) -> &'static str {
        match self {
            Self::Still => "-o",
            Self::Sheet => "--sheet",
            Self::Gif => "--gif",
            Self::Apng => "--apng",
        }
    }
}

/// The preset's scene with the overrides applied.
pub fn figure_scene(preset: &Preset, options: &FigureOptions) -> Result<Scene, FigureError> {
    let mut scene = preset.scene().clone();
    options.apply(&mut scene)?;
    Ok(scene)
}

/// Frame 0 of the figure.
pub fn render_still(preset: &Preset, options: &FigureOptions) -> Result<Pixmap, FigureError> {
    Ok(figure_scene(preset, options)?.render(0)?.color)
}

/// Every frame of the figure, in order (one for a still).
pub fn render_frames(preset: &Preset, options: &FigureOptions) -> Result<Vec<Pixmap>, FigureError> {
    let scene = figure_scene(preset, options)?;
    let options = crate::passes::Options::default();
    let frames = scene.render_range(0..scene.frame_count(), &options)?;
    Ok(frames.map(|(_, rendered)| rendered.map(|r| r.color)).collect::<Result<_, _>>()?)
}

/// The contact sheet of `frames`: a near-square grid, each frame numbered.
pub fn sheet(frames: &[Pixmap]) -> Result<Pixmap, FigureError> {
    let labels: Vec<u32> = (0..frames.len() as u32).collect();
    Ok(encode::contact_sheet(frames, &labels, 0)?)
}

/// Renders the figure and writes it to `path` as `kind`.
///
/// ```
/// use gimbal::figure::{FigureKind, FigureOptions, Preset, write_figure};
/// let preset = Preset::load("assets/scenes/figures/translation.toml".as_ref()).unwrap();
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("t.png");
/// write_figure(&preset, &FigureOptions::sized(64, 36), FigureKind::Still, &out).unwrap();
/// let image = tiny_skia::Pixmap::load_png(&out).unwrap();
/// assert_eq!((image.width(), image.height()), (64, 36));
/// ```
pub fn write_figure(
    preset: &Preset,
    options: &FigureOptions,
    kind: FigureKind,
    path: &Path,
) -> Result<(), FigureError> {
    let scene = figure_scene(preset, options)?;
    match kind {
        FigureKind::Still => encode::write_png(path, &scene.render(0)?.color)?,
        FigureKind::Sheet => encode::write_png(path, &sheet(&render_frames(preset, options)?)?)?,
        FigureKind::Gif => encode::write_gif(path, &render_frames(preset, options)?, scene.fps())?,
        FigureKind::Apng => encode::write_apng(path, &render_frames(preset, options)?, scene.fps())?,
    }
    Ok(())
}

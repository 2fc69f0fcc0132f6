//! `gimbal figure all -o DIR`: every figure as a PNG, a copy of its scene file,
//! and DIR/index.html showing each image with its name, description, the
//! command that made it and a link to the scene.

use std::path::Path;

use super::error::FigureError;
use super::html::gallery_html;
use super::options::FigureOptions;
use super::preset::Preset;
use super::render::{FigureKind, write_figure};
use crate::atomic_write::write_atomically;

/// The gallery page's file name inside the gallery folder.
pub const GALLERY_INDEX: &str = "index.html";
/// The folder, inside the gallery folder, that holds the copies of the scene files.
pub const GALLERY_SCENES: &str = "scenes";

/// One figure of a gallery; paths are relative to the gallery folder, as the page links them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GalleryEntry {
    /// The figure's name.
    pub name: String,
    /// Its one-line description.
    pub description: String,
    /// The image, `NAME.png` (the contact sheet of an animated figure).
    pub image: String,
    /// The copy of its scene file, `scenes/NAME.toml`.
    pub scene: String,
    /// The command that wrote the image, run from the gimbal checkout.
    pub command: String,
}

impl GalleryEntry {
    /// The entry for `preset`: a still, or for an animation its contact sheet.
    pub fn new(preset: &Preset, options: &FigureOptions) -> Self {
        let name = preset.name().to_string();
        let image = format!("{name}.png");
        let command =
            format!("gimbal figure {name} {} {image}{}", gallery_kind(preset).flag(), options.flags());
        Self {
            scene: format!("{GALLERY_SCENES}/{name}.toml"),
            description: preset.description().to_string(),
            name,
            image,
            command,
        }
    }
}

/// What the gallery shows of a preset: a still, or the sheet of every frame of an animation.
pub fn gallery_kind(preset: &Preset) -> FigureKind {
    if preset.is_animated() { FigureKind::Sheet } else { FigureKind::Still }
}

/// Writes every preset's image and scene copy into `dir` (made if missing),
/// then `dir/index.html`; returns the entries in page order.
pub fn write_gallery(
    dir: &Path,
    presets: &[Preset],
    options: &FigureOptions,
) -> Result<Vec<GalleryEntry>, FigureError> {
    let scenes = dir.join(GALLERY_SCENES);
    std::fs::create_dir_all(&scenes)
        .map_err(|source| FigureError::CreateDir { dir: scenes.clone(), source })?;
    let mut entries = Vec::with_capacity(presets.len());
    for preset in presets {
        let entry = GalleryEntry::new(preset, options);
        write_figure(preset, options, gallery_kind(preset), &dir.join(&entry.image))?;
        copy_scene(preset.path(), &dir.join(&entry.scene))?;
        entries.push(entry);
    }
    write_atomically(&dir.join(GALLERY_INDEX), gallery_html(&entries).as_bytes())?;
    Ok(entries)
}

/// Copies a scene file byte for byte, so the gallery links to exactly what rendered.
fn copy_scene(from: &Path, to: &Path) -> Result<(), FigureError> {
    let bytes =
        std::fs::read(from).map_err(|source| FigureError::ReadPreset { path: from.to_path_buf(), source })?;
    Ok(write_atomically(to, &bytes)?)
}

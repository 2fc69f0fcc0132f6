//! `[output] raster = ["painter", "zbuffer"]`: one scene drawn by several
//! surface algorithms side by side, for the slide that shows why the z-buffer
//! exists. Each panel is its own render of the whole scene, at its share of
//! the image width (the camera's aspect follows the panel), with every
//! overlay and label; the panels are then copied next to each other, left to
//! right, and the captions, legend and step caption drawn once over the whole.

use glam::Mat4;
use tiny_skia::{BlendMode, Pixmap, PixmapPaint, Transform};

use super::Scene;
use super::error::{Location, SceneError};
use super::render::{legible_background, legible_labels, render_frame, text_halo, text_ink};
use super::texts::{SceneTexts, TextTarget, draw_texts};
use crate::passes::{Options, Raster};
use crate::raster::{DepthBuffer, Rendered};

/// Renders frame `index` as the scene's `raster` says, or with `options` alone when it says nothing.
pub(super) fn render(scene: &Scene, index: u32, options: &Options) -> Result<Rendered, SceneError> {
    match scene.raster() {
        None => render_frame(scene, index, options),
        Some([raster]) => render_frame(scene, index, &Options { raster: *raster, ..options.clone() }),
        Some(panels) => render_side_by_side(scene, index, options, panels),
    }
}

/// Column `i` of `n` panels across `width` pixels starts at `i · width / n`.
fn panel_start(i: usize, n: usize, width: u32) -> u32 {
    (i as u64 * u64::from(width) / n as u64) as u32
}

fn render_side_by_side(
    scene: &Scene,
    index: u32,
    options: &Options,
    panels: &[Raster],
) -> Result<Rendered, SceneError> {
    let settings = *scene.settings();
    let width = settings.width;
    if (width as usize) < panels.len() {
        let message =
            format!("an image {width} pixels wide cannot hold {} raster panels side by side", panels.len());
        return Err(SceneError::invalid(Location::file(scene.path()), message));
    }
    let mut rendered = Vec::with_capacity(panels.len());
    for (i, raster) in panels.iter().enumerate() {
        let (left, right) = (panel_start(i, panels.len(), width), panel_start(i + 1, panels.len(), width));
        let mut panel_scene = scene.clone();
        panel_scene.raster = None;
        // Labels belong to each panel's projection; captions, the legend and
        // step captions belong to the whole image and are drawn once, below.
        panel_scene.texts = SceneTexts { labels: scene.texts.labels.clone(), ..SceneTexts::default() };
        panel_scene.set_settings(crate::raster::Settings { width: right - left, ..settings });
        rendered.push(render_frame(&panel_scene, index, &Options { raster: *raster, ..options.clone() })?);
    }
    // Placed by their rendered widths: a figure scale multiplies each panel's size.
    let total: u32 = rendered.iter().map(|panel| panel.color.width()).sum();
    let height = rendered.first().map_or(settings.height, |panel| panel.color.height());
    let mut color = Pixmap::new(total, height).ok_or_else(|| {
        SceneError::invalid(Location::file(scene.path()), format!("image size {total}×{height}"))
    })?;
    let mut depth = DepthBuffer::new(total, height);
    let mut left = 0;
    for panel in &rendered {
        let paint = PixmapPaint { blend_mode: BlendMode::Source, ..PixmapPaint::default() };
        color.draw_pixmap(left as i32, 0, panel.color.as_ref(), &paint, Transform::identity(), None);
        copy_columns(&mut depth, &panel.depth, left);
        left += panel.color.width();
    }
    draw_image_texts(scene, index, &mut color)?;
    Ok(Rendered { color, depth })
}

/// The scene's captions, legend and step caption over the whole composed image.
fn draw_image_texts(scene: &Scene, index: u32, color: &mut Pixmap) -> Result<(), SceneError> {
    let texts = SceneTexts { labels: Vec::new(), ..scene.texts.clone() };
    if texts.is_empty() {
        return Ok(());
    }
    let target = TextTarget {
        scale: scene.figure.pixels_per_point(color.height()),
        depth: None,
        default_color: text_ink(scene),
        halo_color: text_halo(scene),
        frame: index,
        legible_on: legible_background(scene),
        legible_labels: legible_labels(scene),
    };
    draw_texts(color, &texts, &[], Mat4::IDENTITY, &target)
        .map_err(|source| SceneError::Text { frame: index, source })
}

/// Copies `panel`'s rows into `whole` starting at column `left`.
fn copy_columns(whole: &mut DepthBuffer, panel: &DepthBuffer, left: u32) {
    let (panel_width, whole_width) = (panel.width as usize, whole.width as usize);
    for (row, source) in panel.depth.chunks_exact(panel_width).enumerate() {
        let start = row * whole_width + left as usize;
        whole.depth[start..start + panel_width].copy_from_slice(source);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panels_tile_the_width_exactly() {
        assert_eq!((0..=3).map(|i| panel_start(i, 3, 100)).collect::<Vec<_>>(), [0, 33, 66, 100]);
        assert_eq!((0..=2).map(|i| panel_start(i, 2, 1280)).collect::<Vec<_>>(), [0, 640, 1280]);
    }
}

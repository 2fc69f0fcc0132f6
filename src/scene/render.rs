//! Rendering a scene frame: the pipeline (surfaces, then any wireframe the
//! caller asks for), then the wireframe overlays of the objects whose scene
//! entry says `wireframe = true` (drawn over the shaded image, hidden lines
//! removed with the frame's depth buffer), then the figure overlays in file
//! order, depth-tested against the same buffer. Translucent surfaces are blended
//! in after the opaque ones, and the figure lines (dots, arcs, plane outlines,
//! dashed ghosts) come after the overlays (`figure_render`); the text (labels,
//! captions, legend, the step caption) is drawn last, over everything.

use super::Scene;
use super::error::SceneError;
use super::figure_render;
use super::figure_style::styled_overlays;
use super::overlays::draw_overlays;
use super::texts::{TextTarget, default_text_color, draw_texts, halo_color, pixels_per_point};
use crate::overlay::{WireframeStyle, draw_wireframe};
use crate::pipeline::Options;
use crate::raster::Rendered;

/// Renders frame `index` of `scene` with `options`.
pub(super) fn render_frame(scene: &Scene, index: u32, options: &Options) -> Result<Rendered, SceneError> {
    let frame = scene.frame(index)?;
    let world = scene.world_matrices(index)?;
    let mut rendered = figure_render::surfaces(scene, &frame, &world, index, options)?;
    let view_projection = frame.projection * frame.view;
    let mut style = WireframeStyle::default();
    style.line.width *= scene.figure.scale;
    let already_drawn = |i: &usize| options.wireframe.as_ref().is_some_and(|w| w.items.contains(i));
    for item in
        scene.wireframe_items().iter().filter(|i| !already_drawn(i)).filter_map(|&i| frame.items.get(i))
    {
        let Rendered { color, depth } = &mut rendered;
        draw_wireframe(color, Some(depth), item.mesh, view_projection * item.model, &style)
            .map_err(|source| SceneError::Overlay { frame: index, source })?;
    }
    if !scene.overlays().is_empty() {
        let overlays = styled_overlays(scene.overlays(), scene.figure.scale, scene.figure.theme);
        let Rendered { color, depth } = &mut rendered;
        draw_overlays(color, Some(depth), &overlays, &world, view_projection)
            .map_err(|source| SceneError::FigureOverlay { frame: index, source })?;
    }
    figure_render::lines(scene, &mut rendered, &world, view_projection, index)?;
    if !scene.texts().is_empty() {
        let Rendered { color, depth } = &mut rendered;
        let target = TextTarget {
            scale: pixels_per_point(color.height()),
            depth: Some(depth),
            default_color: text_ink(scene),
            halo_color: text_halo(scene),
            frame: index,
        };
        draw_texts(color, scene.texts(), &world, view_projection, &target)
            .map_err(|source| SceneError::Text { frame: index, source })?;
    }
    Ok(rendered)
}

/// The text's default colour: the dark theme's near-white ink (also on a
/// transparent background, which goes onto a dark slide), else black or white
/// against the background the frame was drawn on (not the file's, which the
/// theme may have replaced).
pub(crate) fn text_ink(scene: &Scene) -> crate::color::LinearRgba {
    if scene.figure.theme == super::figure::Theme::Dark {
        let black = crate::color::LinearRgba::opaque(glam::Vec3::ZERO);
        return super::figure_style::themed(black, super::figure::Theme::Dark);
    }
    default_text_color(super::figure_style::output_settings(scene).background)
}

/// The colour of a label's halo (`halo = true`): the background the frame was
/// drawn on, and the dark theme's grey on a transparent dark-theme figure.
pub(crate) fn text_halo(scene: &Scene) -> crate::color::LinearRgba {
    let background = super::figure_style::output_settings(scene).background;
    if scene.figure.theme == super::figure::Theme::Dark
        && background == crate::raster::Background::Transparent
    {
        let [r, g, b] = super::figure::DARK_BACKGROUND.map(crate::color::srgb8_to_linear);
        return crate::color::LinearRgba::opaque(glam::Vec3::new(r, g, b));
    }
    halo_color(background)
}

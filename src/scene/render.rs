//! Rendering a scene frame: the pipeline (surfaces, then any wireframe the
//! caller asks for), then the wireframe overlays of the objects whose scene
//! entry says `wireframe = true` (drawn over the shaded image, hidden lines
//! removed with the frame's depth buffer), then the figure overlays in file
//! order, depth-tested against the same buffer, then the text (labels,
//! captions, legend, the step caption).

use super::Scene;
use super::error::SceneError;
use super::overlays::draw_overlays;
use super::texts::{TextTarget, default_text_color, draw_texts, halo_color, pixels_per_point};
use crate::overlay::{WireframeStyle, draw_wireframe};
use crate::pipeline::{self, Options, PipelineError};
use crate::raster::Rendered;

/// Renders frame `index` of `scene` with `options`.
pub(super) fn render_frame(scene: &Scene, index: u32, options: &Options) -> Result<Rendered, SceneError> {
    let frame = scene.frame(index)?;
    let mut rendered = pipeline::render_frame(&frame, options).map_err(|error| match error {
        PipelineError::Render(source) => SceneError::Render { frame: index, source },
        PipelineError::Overlay(source) => SceneError::Overlay { frame: index, source },
    })?;
    let view_projection = frame.projection * frame.view;
    let style = WireframeStyle::default();
    let already_drawn = |i: &usize| options.wireframe.as_ref().is_some_and(|w| w.items.contains(i));
    for item in
        scene.wireframe_items().iter().filter(|i| !already_drawn(i)).filter_map(|&i| frame.items.get(i))
    {
        let Rendered { color, depth } = &mut rendered;
        draw_wireframe(color, Some(depth), item.mesh, view_projection * item.model, &style)
            .map_err(|source| SceneError::Overlay { frame: index, source })?;
    }
    if !scene.overlays().is_empty() {
        let world = scene.world_matrices(index)?;
        let Rendered { color, depth } = &mut rendered;
        draw_overlays(color, Some(depth), scene.overlays(), &world, view_projection)
            .map_err(|source| SceneError::FigureOverlay { frame: index, source })?;
    }
    if !scene.texts().is_empty() {
        let world = scene.world_matrices(index)?;
        let Rendered { color, depth } = &mut rendered;
        let target = TextTarget {
            scale: pixels_per_point(color.height()),
            depth: Some(depth),
            default_color: default_text_color(scene.settings().background),
            halo_color: halo_color(scene.settings().background),
            frame: index,
        };
        draw_texts(color, scene.texts(), &world, view_projection, &target)
            .map_err(|source| SceneError::Text { frame: index, source })?;
    }
    Ok(rendered)
}

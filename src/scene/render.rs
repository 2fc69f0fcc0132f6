//! Rendering a scene frame: the rasterizer, then the wireframe overlays of the
//! objects that ask for one (drawn over the shaded image, hidden lines removed
//! with the frame's depth buffer).

use super::Scene;
use super::error::SceneError;
use crate::overlay::{WireframeStyle, draw_wireframe};
use crate::raster::{Rendered, render};

/// Renders frame `index` of `scene`.
pub(super) fn render_frame(scene: &Scene, index: u32) -> Result<Rendered, SceneError> {
    let frame = scene.frame(index)?;
    let mut rendered = render(&frame).map_err(|source| SceneError::Render { frame: index, source })?;
    let view_projection = frame.projection * frame.view;
    let style = WireframeStyle::default();
    for item in scene.wireframe_items().into_iter().filter_map(|i| frame.items.get(i)) {
        let Rendered { color, depth } = &mut rendered;
        draw_wireframe(color, Some(depth), item.mesh, view_projection * item.model, &style)
            .map_err(|source| SceneError::Overlay { frame: index, source })?;
    }
    Ok(rendered)
}

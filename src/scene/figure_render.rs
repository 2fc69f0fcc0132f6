//! The figure parts of a scene frame: the translucent pass (objects with an alpha
//! color, planes, translucent ghosts) and the figure lines (dots, arcs, plane
//! outlines, dashed ghosts).
//!
//! A frame with nothing translucent renders exactly as it always has: the
//! translucent pass is skipped, so opaque images keep every byte.

use glam::Mat4;

use super::Scene;
use super::error::SceneError;
use super::figure::{GHOST_EDGES, Ghost, GhostLook, GhostPose, draw_figure_overlays};
use super::figure_style::{styled, styled_figure_overlays};
use crate::overlay::{LinePattern, WireframeStyle, draw_wireframe, draw_wireframe_with};
use crate::passes::{self, Options, PassError, Surfaces};
use crate::raster::translucent::{TranslucentItem, composite_translucent};
use crate::raster::{DrawItem, Frame, Rendered, Shading};

/// The frame's surfaces: opaque ones through [`passes::render_frame`] as `options` say, then
/// the translucent ones blended back to front, then its wireframe over
/// every item. `world` holds every object's world matrix at frame `index`.
pub(super) fn surfaces(
    scene: &Scene,
    frame: &Frame,
    world: &[Mat4],
    index: u32,
    options: &Options,
) -> Result<Rendered, SceneError> {
    let pass_error = |error| match error {
        PassError::Render(source) => SceneError::Render { frame: index, source },
        PassError::Overlay(source) => SceneError::Overlay { frame: index, source },
    };
    let (opaque, layers) = split_layers(scene, frame, world)?;
    if layers.is_empty() {
        return passes::render_frame(frame, options).map_err(pass_error);
    }
    let opaque_frame = Frame { items: opaque, ..frame.clone() };
    let surfaces_only = Options { wireframe: None, ..options.clone() };
    let mut rendered = passes::render_frame(&opaque_frame, &surfaces_only).map_err(pass_error)?;
    if options.surfaces == Surfaces::Shown {
        composite_translucent(&opaque_frame, &layers, &mut rendered)
            .map_err(|source| SceneError::Render { frame: index, source })?;
    }
    if let Some(wireframe) = &options.wireframe {
        let view_projection = frame.projection * frame.view;
        for item in wireframe.items.iter().filter_map(|&i| frame.items.get(i)) {
            let Rendered { color, depth } = &mut rendered;
            draw_wireframe(color, Some(depth), item.mesh, view_projection * item.model, &wireframe.style)
                .map_err(|source| SceneError::Overlay { frame: index, source })?;
        }
    }
    Ok(rendered)
}

/// The frame's items split into the opaque ones and the translucent layers:
/// objects with an opacity, `[[plane]]`s, then translucent ghosts.
pub(crate) fn split_layers<'a>(
    scene: &'a Scene,
    frame: &Frame<'a>,
    world: &[Mat4],
) -> Result<(Vec<DrawItem<'a>>, Vec<TranslucentItem<'a>>), SceneError> {
    let drawn = scene.objects.iter().filter(|o| o.mesh.is_some());
    let (mut opaque, mut layers) = (Vec::new(), Vec::new());
    for (object, item) in drawn.zip(&frame.items) {
        if object.opacity < 1.0 {
            layers.push(TranslucentItem { item: item.clone(), opacity: object.opacity });
        } else {
            opaque.push(item.clone());
        }
    }
    layers.extend(plane_layers(scene, world));
    for ghost in &scene.figure.ghosts {
        if let Some(layer) = ghost_layer(scene, ghost, world)? {
            layers.push(layer);
        }
    }
    Ok((opaque, layers))
}

/// Every `[[plane]]` as an unlit translucent item in its frame.
fn plane_layers<'a>(scene: &'a Scene, world: &[Mat4]) -> impl Iterator<Item = TranslucentItem<'a>> {
    scene.figure.planes.iter().map(move |plane| {
        let model = plane.object.and_then(|i| world.get(i)).copied().unwrap_or(Mat4::IDENTITY);
        let item = DrawItem { mesh: &plane.mesh, model, shading: Shading::Unlit, color: Some(plane.color) };
        TranslucentItem { item, opacity: plane.opacity }
    })
}

/// Where `ghost` is in the world at this frame.
pub(crate) fn ghost_model(scene: &Scene, ghost: &Ghost, world: &[Mat4]) -> Result<Mat4, SceneError> {
    match ghost.pose {
        GhostPose::Local(local) => {
            let parent = scene.objects.get(ghost.object).and_then(|o| o.parent);
            Ok(parent.and_then(|p| world.get(p)).copied().unwrap_or(Mat4::IDENTITY) * local)
        }
        GhostPose::Frame(at) => {
            Ok(scene.world_matrices(at)?.get(ghost.object).copied().unwrap_or(Mat4::IDENTITY))
        }
    }
}

/// A translucent ghost's surface item; `None` for a dashed ghost.
fn ghost_layer<'a>(
    scene: &'a Scene,
    ghost: &Ghost,
    world: &[Mat4],
) -> Result<Option<TranslucentItem<'a>>, SceneError> {
    let GhostLook::Translucent { color, opacity } = ghost.look else { return Ok(None) };
    let Some(object) = scene.objects.get(ghost.object) else { return Ok(None) };
    let Some(mesh) = object.mesh.and_then(|m| scene.meshes.get(m)) else { return Ok(None) };
    let model = ghost_model(scene, ghost, world)?;
    let item = DrawItem { mesh, model, shading: object.shading, color: color.or(object.color) };
    Ok(Some(TranslucentItem { item, opacity }))
}

/// The figure lines over a rendered frame: dashed ghosts' outlines, then dots, arcs and plane outlines,
/// their widths times `line_scale` ([`Figure::line_scale`](super::figure::Figure::line_scale)).
pub(super) fn lines(
    scene: &Scene,
    rendered: &mut Rendered,
    world: &[Mat4],
    view_projection: Mat4,
    index: u32,
    line_scale: f32,
) -> Result<(), SceneError> {
    let overlay_error = |source| SceneError::FigureOverlay { frame: index, source };
    for ghost in &scene.figure.ghosts {
        let GhostLook::Dashed(line) = ghost.look else { continue };
        let Some(mesh) =
            scene.objects.get(ghost.object).and_then(|o| o.mesh).and_then(|m| scene.meshes.get(m))
        else {
            continue;
        };
        let model = ghost_model(scene, ghost, world)?;
        let line = styled(&line, line_scale, scene.figure.theme);
        let style = WireframeStyle { line, edges: GHOST_EDGES };
        let Rendered { color, depth } = rendered;
        draw_wireframe_with(color, Some(depth), mesh, view_projection * model, &style, LinePattern::Dashed)
            .map_err(overlay_error)?;
    }
    let overlays = styled_figure_overlays(&scene.figure.overlays, line_scale, scene.figure.theme);
    let Rendered { color, depth } = rendered;
    draw_figure_overlays(color, Some(depth), &overlays, world, view_projection).map_err(overlay_error)
}

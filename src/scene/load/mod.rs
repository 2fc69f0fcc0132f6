//! Reading a scene file: TOML → [`model`](super::model) structs → a validated [`Scene`].
//!
//! Every check happens here, before anything is rendered, and every failure
//! names the file, the line and column of the offending value, and what was
//! expected. Meshes are loaded here too (once each, however many objects use
//! them), so `gimbal check` also catches a broken OBJ.

use std::path::Path;

use super::Scene;
use super::error::SceneError;
use super::model::SceneFile;

mod animation;
mod camera;
mod context;
mod description;
mod figure;
mod golden;
mod keys;
mod labels;
mod lights;
mod objects;
mod output;
mod overlays;
mod parents;
mod raster;

use animation::{animation, check_every_frame};
use camera::camera;
use context::Ctx;
use description::description;
use golden::golden;
use labels::texts;
use lights::lighting;
use objects::{MeshCache, check_draw_chunks, object};
use output::output;
use overlays::overlays;
use parents::link_parents;
use raster::raster;

/// The largest image side a scene may ask for: the rasterizer's limit.
pub const MAX_SIDE: u32 = crate::raster::MAX_SIDE;
/// The most frames an animation may have.
pub const MAX_FRAMES: u32 = 100_000;

/// Reads and validates the scene file at `path`.
pub(super) fn load(path: &Path) -> Result<Scene, SceneError> {
    let source = crate::input_file::read_text_limited(path, crate::input_file::MAX_SCENE_BYTES)
        .map_err(|source| SceneError::Read { path: path.to_path_buf(), source })?;
    parse(path, &source)
}

/// Validates `source` as the scene file `path` (mesh paths are relative to its folder).
pub(super) fn parse(path: &Path, source: &str) -> Result<Scene, SceneError> {
    let ctx = Ctx { file: path, source };
    let raw: SceneFile = toml::from_str(source).map_err(|e| ctx.toml_error(&e))?;
    let settings = output(&ctx, &raw.output)?;
    let camera = camera(&ctx, &raw.camera, settings.width as f32 / settings.height as f32)?;
    let lighting = lighting(&ctx, &raw.lights)?;
    let mut meshes = MeshCache::default();
    let objects = raw.objects.iter().map(|o| object(&ctx, o, &mut meshes)).collect::<Result<Vec<_>, _>>()?;
    check_draw_chunks(&ctx, &raw.objects, &objects, &meshes.meshes)?;
    let (objects, order) = link_parents(&ctx, &raw.objects, objects)?;
    let overlays = overlays(&ctx, &raw, &objects)?;
    let animation = raw.animation.as_ref().map(|a| animation(&ctx, a, &objects)).transpose()?;
    if let (Some(spec), Some(animation)) = (&raw.animation, &animation) {
        check_every_frame(
            &ctx,
            spec.get_ref(),
            animation,
            &camera,
            settings.width as f32 / settings.height as f32,
        )?;
    }
    let frame_count = animation.as_ref().map_or(1, |a| a.frames);
    let texts = texts(&ctx, &raw, &objects, frame_count)?;
    let figure = figure::figure(&ctx, &raw, &objects, frame_count, [settings.width, settings.height])?;
    let golden = raw.golden.as_ref().map(|g| golden(&ctx, g, frame_count)).transpose()?.unwrap_or_default();
    let raster = raw.output.raster.as_ref().map(|r| raster(&ctx, r)).transpose()?;
    let description = raw.description.as_ref().map(|d| description(&ctx, d)).transpose()?;
    let mut scene = Scene {
        golden,
        path: path.to_path_buf(),
        description,
        raster,
        settings,
        camera,
        lighting,
        objects,
        order,
        animation,
        input_files: std::iter::once(path.to_path_buf()).chain(meshes.files).collect(),
        meshes: meshes.meshes,
        overlays,
        texts,
        figure,
    };
    scene.frame_camera()?;
    Ok(scene)
}

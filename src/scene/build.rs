//! A validated scene at one frame → the rasterizer's [`Frame`].

use glam::Mat4;

use super::Scene;
use super::animation::Target;
use super::camera_pose::posed;
use super::error::{Location, SceneError};
use super::hierarchy::world_matrices;
use crate::camera::Camera;
use crate::raster::{DrawItem, Frame};

/// Every object's world matrix at `frame`: its animated pose in its own frame,
/// then its transform ops (`ops · T·R·S`, so a rotation track turns the object
/// about its own origin wherever the ops put it), then up the hierarchy.
pub(super) fn world(scene: &Scene, frame: u32) -> Result<Vec<Mat4>, SceneError> {
    let locals = scene
        .objects
        .iter()
        .enumerate()
        .map(|(i, object)| Ok(object.local * pose_matrix(scene, Target::Object(i), frame)?))
        .collect::<Result<Vec<_>, SceneError>>()?;
    let parents: Vec<Option<usize>> = scene.objects.iter().map(|o| o.parent).collect();
    Ok(world_matrices(&parents, &scene.order, &locals))
}

fn pose_matrix(scene: &Scene, target: Target, frame: u32) -> Result<Mat4, SceneError> {
    let Some(animation) = &scene.animation else { return Ok(Mat4::IDENTITY) };
    let pose = animation.pose(target, frame).map_err(|e| frame_error(scene, frame, e.to_string()))?;
    Ok(pose.matrix())
}

fn frame_error(scene: &Scene, frame: u32, message: String) -> SceneError {
    SceneError::invalid(Location::file(&scene.path), format!("frame {frame}: {message}"))
}

/// The camera at `frame`: a translation track moves the eye, a rotation track
/// orbits the eye (and turns the up vector) about the target.
pub(super) fn camera(scene: &Scene, frame: u32) -> Result<Camera, SceneError> {
    let Some(animation) = &scene.animation else { return Ok(scene.camera) };
    let pose = animation.pose(Target::Camera, frame).map_err(|e| frame_error(scene, frame, e.to_string()))?;
    Ok(posed(&scene.camera, &pose))
}

/// The frame the rasterizer draws at index `frame`.
pub(super) fn frame(scene: &Scene, frame: u32) -> Result<Frame<'_>, SceneError> {
    let count = scene.frame_count();
    if frame >= count {
        return Err(SceneError::FrameOutOfRange { frame, count });
    }
    let world = world(scene, frame)?;
    let camera = camera(scene, frame)?;
    let items = scene
        .objects
        .iter()
        .zip(&world)
        .filter_map(|(object, &model)| {
            let mesh = &scene.meshes[object.mesh?];
            Some(DrawItem { mesh, model, shading: object.shading, color: object.color })
        })
        .collect();
    let settings = super::figure_style::output_settings(scene);
    let aspect = settings.width as f32 / settings.height as f32;
    let camera_error =
        |e: crate::transform::TransformError| frame_error(scene, frame, format!("the camera: {e}"));
    Ok(Frame {
        items,
        view: camera.view().map_err(camera_error)?,
        projection: camera.projection_matrix(aspect).map_err(camera_error)?,
        lighting: scene.lighting.clone(),
        settings,
    })
}

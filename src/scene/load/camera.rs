//! `[camera]`: a look-at camera with a perspective or orthographic projection.

use super::context::Ctx;
use crate::camera::{Camera, Projection};
use crate::scene::error::SceneError;
use crate::scene::model::CameraSpec;

pub(super) fn camera(ctx: &Ctx, spec: &CameraSpec, aspect: f32) -> Result<Camera, SceneError> {
    let eye = ctx.vec3(&spec.eye, "the camera eye")?;
    let target = ctx.vec3(&spec.target, "the camera target")?;
    let up = ctx.vec3(&spec.up, "the camera up vector")?;
    let near = ctx.number(&spec.near, "near")?;
    let far = ctx.number(&spec.far, "far")?;
    if eye == target {
        return Err(ctx.error(
            spec.eye.span(),
            "the camera eye and target are the same point: there is no view direction",
        ));
    }
    if up.cross(target - eye).length_squared() == 0.0 {
        return Err(ctx.error(
            spec.up.span(),
            "the camera up vector is zero or parallel to the view direction (target − eye)",
        ));
    }
    if let Err(e) = crate::transform::orthonormal::look_at(eye, target, up) {
        return Err(ctx.error(spec.up.span(), format!("the camera: {e}")));
    }
    let projection = match (&spec.fov, &spec.ortho) {
        (Some(_), Some(ortho)) => {
            return Err(ctx
                .error(ortho.span(), "give either `fov` (perspective) or `ortho` (orthographic), not both"));
        }
        (Some(fov), None) => {
            let fovy = ctx.angle(fov)?;
            if !(fovy > 0.0 && fovy < std::f32::consts::PI) {
                return Err(ctx.error(fov.span(), "fov must be between 0deg and 180deg (exclusive)"));
            }
            Projection::Perspective { fovy, near, far }
        }
        (None, Some(ortho)) => {
            let height = ctx.number(ortho, "ortho")?;
            if height <= 0.0 {
                return Err(ctx.error(
                    ortho.span(),
                    format!("ortho is the view height and must be positive, got {height}"),
                ));
            }
            Projection::Orthographic { height, near, far }
        }
        (None, None) => Projection::Perspective { fovy: Camera::DEFAULT_FOVY, near, far },
    };
    if matches!(projection, Projection::Perspective { .. }) && near <= 0.0 {
        return Err(ctx
            .error(spec.near.span(), format!("near must be positive for a perspective camera, got {near}")));
    }
    if far <= near {
        return Err(ctx.error(spec.far.span(), format!("far ({far}) must be greater than near ({near})")));
    }
    let camera = Camera { eye, target, up, projection };
    if let Err(e) = camera.projection_matrix(aspect) {
        return Err(ctx.error(spec.far.span(), format!("the camera projection: {e}")));
    }
    Ok(camera)
}

//! The scene camera: a look-at view and a perspective or orthographic projection.

use glam::{Mat4, Vec3};

use super::animation::Pose;
use crate::transform::{TransformError, frame, projection};

/// How the view volume is projected.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Projection {
    /// Perspective with a vertical field of view (radians).
    Perspective {
        /// Vertical field of view, radians, in `(0, π)`.
        fovy: f32,
    },
    /// Orthographic with a view height in world units.
    Orthographic {
        /// Height of the view volume; its width follows the aspect ratio.
        height: f32,
    },
}

/// A validated camera.
///
/// # Guarantees
/// `eye != target`, `up` is not parallel to `target - eye`, every value is
/// finite, `near < far` (and `near > 0` in perspective).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Where the camera is.
    pub eye: Vec3,
    /// The point it looks at.
    pub target: Vec3,
    /// Which way is up.
    pub up: Vec3,
    /// Perspective or orthographic.
    pub projection: Projection,
    /// Near clip distance.
    pub near: f32,
    /// Far clip distance.
    pub far: f32,
}

impl Camera {
    /// The camera moved by an animation pose: a translation sets the eye; a
    /// rotation orbits the eye about the target and turns the up vector with it.
    pub fn posed(&self, pose: &Pose) -> Camera {
        let mut camera = *self;
        if let Some(eye) = pose.translation {
            camera.eye = eye;
        }
        if let Some(rotation) = pose.rotation {
            camera.eye = camera.target + rotation.transform_vector3(camera.eye - camera.target);
            camera.up = rotation.transform_vector3(camera.up);
        }
        camera
    }

    /// World → view: the camera at the origin looking down −Z, +Y up (the
    /// look-at frame's parent → child change of basis).
    pub fn view(&self) -> Result<Mat4, TransformError> {
        frame::look_at(self.eye, self.target, self.up)
    }

    /// View → clip for an image of `aspect = width / height`, depth 0..1.
    ///
    /// ```
    /// use gimbal::scene::{Camera, Projection};
    /// let camera = Camera {
    ///     eye: glam::Vec3::Z, target: glam::Vec3::ZERO, up: glam::Vec3::Y,
    ///     projection: Projection::Perspective { fovy: 1.0 }, near: 0.1, far: 10.0,
    /// };
    /// let ours = camera.projection(1.5).unwrap();
    /// let glams = glam::camera::rh::proj::directx::perspective(1.0, 1.5, 0.1, 10.0);
    /// assert!(ours.abs_diff_eq(glams, 1e-6));
    /// ```
    pub fn projection(&self, aspect: f32) -> Result<Mat4, TransformError> {
        match self.projection {
            Projection::Perspective { fovy } => projection::perspective(fovy, aspect, self.near, self.far),
            Projection::Orthographic { height } => {
                let (half_w, half_h) = (0.5 * height * aspect, 0.5 * height);
                projection::orthographic(-half_w, half_w, -half_h, half_h, self.near, self.far)
            }
        }
    }
}

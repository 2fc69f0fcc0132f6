//! The scene camera: a look-at view and a perspective or orthographic projection.

use glam::{Mat4, Vec3, Vec4};

use crate::transform::trig;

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
    /// World → view: the camera at the origin looking down −Z, +Y up
    /// (the orthonormal basis of the look-at, as rows: parent → child).
    pub fn view(&self) -> Mat4 {
        glam::camera::rh::view::look_at_mat4(self.eye, self.target, self.up)
    }

    /// View → clip for an image of `aspect = width / height`, depth 0..1.
    ///
    /// ```
    /// use gimbal::scene::{Camera, Projection};
    /// let camera = Camera {
    ///     eye: glam::Vec3::Z, target: glam::Vec3::ZERO, up: glam::Vec3::Y,
    ///     projection: Projection::Perspective { fovy: 1.0 }, near: 0.1, far: 10.0,
    /// };
    /// let ours = camera.projection(1.5);
    /// let glams = glam::camera::rh::proj::directx::perspective(1.0, 1.5, 0.1, 10.0);
    /// assert!(ours.abs_diff_eq(glams, 1e-6));
    /// ```
    pub fn projection(&self, aspect: f32) -> Mat4 {
        match self.projection {
            Projection::Perspective { fovy } => perspective(fovy, aspect, self.near, self.far),
            Projection::Orthographic { height } => {
                let (half_w, half_h) = (0.5 * height * aspect, 0.5 * height);
                glam::camera::rh::proj::directx::orthographic(-half_w, half_w, -half_h, half_h, self.near, self.far)
            }
        }
    }
}

/// glam's right-handed, depth 0..1 (`directx`) perspective, with the tangent through libm so the
/// matrix is the same on every platform.
fn perspective(fovy: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let focal = 1.0 / trig::tan(0.5 * fovy);
    let depth_scale = far / (near - far);
    Mat4::from_cols(
        Vec4::new(focal / aspect, 0.0, 0.0, 0.0),
        Vec4::new(0.0, focal, 0.0, 0.0),
        // The P row: w' = −z_view, the perspective divide by distance.
        Vec4::new(0.0, 0.0, depth_scale, -1.0),
        Vec4::new(0.0, 0.0, depth_scale * near, 0.0),
    )
}

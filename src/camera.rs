//! Cameras: where the eye is, where it looks, and how it projects.
//!
//! A [`Camera`] is a look-at placement (eye, target, up) plus a [`Projection`].
//! The view matrix comes from [`transform::orthonormal::look_at`], which builds the
//! camera's orthonormal basis by the lecture's cross-product construction
//! ("General case for constructing coordinate system") and takes world points
//! into that child space (parent → child: the basis vectors as rows). The
//! projection comes from [`transform::projection`], depth 0..1.
//!
//! [`transform::orthonormal::look_at`]: crate::transform::orthonormal::look_at
//! [`transform::projection`]: crate::transform::projection

use glam::{Mat4, Vec3};

use crate::transform::{TransformError, orthonormal, projection, trig};

/// How view space is projected to clip space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Projection {
    /// A pinhole camera with vertical field of view `fovy` (radians).
    Perspective {
        /// Vertical field of view, radians, in (0, π).
        fovy: f32,
        /// Distance to the near plane, > 0.
        near: f32,
        /// Distance to the far plane, > near.
        far: f32,
    },
    /// Parallel projection showing `height` world units vertically.
    Orthographic {
        /// World units from the bottom to the top of the image.
        height: f32,
        /// Distance to the near plane (may be negative or zero).
        near: f32,
        /// Distance to the far plane, > near.
        far: f32,
    },
}

/// A look-at camera.
///
/// ```
/// use gimbal::camera::{Camera, Projection};
/// use glam::Vec3;
///
/// let camera = Camera {
///     eye: Vec3::new(0.0, 0.0, 5.0),
///     target: Vec3::ZERO,
///     up: Vec3::Y,
///     projection: Projection::Perspective { fovy: 0.8, near: 0.1, far: 100.0 },
/// };
/// // The target lies straight ahead, five units down the camera's −Z axis.
/// let view = camera.view().unwrap();
/// assert!((view.transform_point3(Vec3::ZERO) - Vec3::new(0.0, 0.0, -5.0)).length() < 1e-6);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Where the camera is, world space.
    pub eye: Vec3,
    /// The point it looks at.
    pub target: Vec3,
    /// Which way is up (need not be perpendicular to the view direction).
    pub up: Vec3,
    /// Perspective or orthographic.
    pub projection: Projection,
}

impl Camera {
    /// The default vertical field of view for framed shots, in degrees (what
    /// the CLI's `--fov` takes).
    pub const DEFAULT_FOVY_DEGREES: f32 = 40.0;
    /// The default vertical field of view for framed shots: 40°, in radians,
    /// converted exactly as every other angle is ([`trig::radians`]), so a
    /// scene without `fov` and a CLI render without `--fov` get the same bits.
    pub const DEFAULT_FOVY: f32 = trig::radians(Self::DEFAULT_FOVY_DEGREES);

    /// A camera on a sphere around `target`: `azimuth` turns about +Y starting from
    /// +Z towards +X, `elevation` lifts above the XZ plane (both radians), at `distance`.
    ///
    /// Elevation must lie strictly between −90° and 90°: at the poles the up vector
    /// +Y is parallel to the view direction and the look-at basis is undefined.
    pub fn orbit(
        target: Vec3,
        azimuth: f32,
        elevation: f32,
        distance: f32,
        projection: Projection,
    ) -> Result<Self, TransformError> {
        let half_pi = std::f32::consts::FRAC_PI_2;
        if !(elevation.is_finite() && elevation.abs() < half_pi) {
            return Err(TransformError::OutOfDomain(format!(
                "orbit elevation must be strictly between -90 and 90 degrees, got {}",
                trig::degrees(elevation)
            )));
        }
        if !(distance.is_finite() && distance > 0.0) {
            return Err(TransformError::OutOfDomain(format!(
                "orbit distance must be positive and finite, got {distance}"
            )));
        }
        if !azimuth.is_finite() {
            return Err(TransformError::OutOfDomain(format!("orbit azimuth must be finite, got {azimuth}")));
        }
        let (sin_az, cos_az) = trig::sin_cos(azimuth);
        let (sin_el, cos_el) = trig::sin_cos(elevation);
        let offset = Vec3::new(cos_el * sin_az, sin_el, cos_el * cos_az) * distance;
        Ok(Self { eye: target + offset, target, up: Vec3::Y, projection })
    }

    /// A camera that frames the box `min..max` from a pleasant three-quarter view
    /// (azimuth 35°, elevation 25°) with the given vertical field of view and aspect ratio.
    ///
    /// The bounding sphere of the box fits inside both the vertical and the horizontal
    /// field of view with a 10 % margin; near and far hug the sphere so depth precision
    /// is spent on the object.
    pub fn framing(min: Vec3, max: Vec3, fovy: f32, aspect: f32) -> Result<Self, TransformError> {
        if !(min.is_finite() && max.is_finite()) {
            return Err(TransformError::NotFinite { what: "bounds" });
        }
        let center = (min + max) * 0.5;
        // A point (or empty) mesh still deserves a camera: give it a unit sphere.
        let radius = ((max - min).length() * 0.5).max(1e-3);
        let half_fovx = libm::atanf(trig::tan(fovy * 0.5) * aspect);
        let half_fov = (fovy * 0.5).min(half_fovx);
        let distance = 1.1 * radius / trig::sin(half_fov);
        let near = (distance - radius) * 0.5;
        let far = distance + radius * 2.0;
        let projection = Projection::Perspective { fovy, near, far };
        Self::orbit(center, trig::radians(35.0), trig::radians(25.0), distance, projection)
    }

    /// The near plane's distance, whichever the projection.
    pub fn near(&self) -> f32 {
        match self.projection {
            Projection::Perspective { near, .. } | Projection::Orthographic { near, .. } => near,
        }
    }

    /// The far plane's distance, whichever the projection.
    pub fn far(&self) -> f32 {
        match self.projection {
            Projection::Perspective { far, .. } | Projection::Orthographic { far, .. } => far,
        }
    }

    /// World → view space.
    pub fn view(&self) -> Result<Mat4, TransformError> {
        orthonormal::look_at(self.eye, self.target, self.up)
    }

    /// View → clip space for an image of the given aspect ratio (width / height),
    /// depth 0..1.
    ///
    /// ```
    /// use gimbal::camera::{Camera, Projection};
    /// let camera = Camera {
    ///     eye: glam::Vec3::Z, target: glam::Vec3::ZERO, up: glam::Vec3::Y,
    ///     projection: Projection::Perspective { fovy: 1.0, near: 0.1, far: 10.0 },
    /// };
    /// let ours = camera.projection_matrix(1.5).unwrap();
    /// let glams = glam::camera::rh::proj::directx::perspective(1.0, 1.5, 0.1, 10.0);
    /// assert!(ours.abs_diff_eq(glams, 1e-6));
    /// ```
    pub fn projection_matrix(&self, aspect: f32) -> Result<Mat4, TransformError> {
        match self.projection {
            Projection::Perspective { fovy, near, far } => projection::perspective(fovy, aspect, near, far),
            Projection::Orthographic { height, near, far } => {
                let half_height = height * 0.5;
                let half_width = half_height * aspect;
                projection::orthographic(-half_width, half_width, -half_height, half_height, near, far)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orbit_at_zero_angles_sits_on_plus_z() {
        let projection = Projection::Orthographic { height: 2.0, near: 0.1, far: 10.0 };
        let camera = Camera::orbit(Vec3::ZERO, 0.0, 0.0, 4.0, projection).unwrap();
        assert_eq!(camera.eye, Vec3::new(0.0, 0.0, 4.0));
    }

    #[test]
    fn orbit_azimuth_turns_towards_plus_x() {
        let projection = Projection::Orthographic { height: 2.0, near: 0.1, far: 10.0 };
        let camera = Camera::orbit(Vec3::ZERO, trig::radians(90.0), 0.0, 2.0, projection).unwrap();
        assert!((camera.eye - Vec3::new(2.0, 0.0, 0.0)).length() < 1e-6);
    }

    #[test]
    fn orbit_refuses_the_poles() {
        let projection = Projection::Orthographic { height: 2.0, near: 0.1, far: 10.0 };
        assert!(Camera::orbit(Vec3::ZERO, 0.0, trig::radians(90.0), 2.0, projection).is_err());
        assert!(Camera::orbit(Vec3::ZERO, 0.0, 0.0, 0.0, projection).is_err());
    }

    #[test]
    fn orbit_names_the_value_that_is_wrong() {
        let projection = Projection::Orthographic { height: 2.0, near: 0.1, far: 10.0 };
        let message = |azimuth: f32, distance: f32| {
            Camera::orbit(Vec3::ZERO, azimuth, 0.0, distance, projection).unwrap_err().to_string()
        };
        assert!(message(f32::NAN, 2.0).contains("azimuth must be finite"), "{}", message(f32::NAN, 2.0));
        assert!(message(0.0, -1.0).contains("distance must be positive"), "{}", message(0.0, -1.0));
        assert!(message(0.0, f32::INFINITY).contains("distance"), "{}", message(0.0, f32::INFINITY));
    }

    #[test]
    fn framing_keeps_every_corner_inside_the_image() {
        let (min, max) = (Vec3::new(-1.0, -0.5, -2.0), Vec3::new(3.0, 1.0, 0.5));
        let aspect = 16.0 / 9.0;
        let camera = Camera::framing(min, max, Camera::DEFAULT_FOVY, aspect).unwrap();
        let clip_from_world = camera.projection_matrix(aspect).unwrap() * camera.view().unwrap();
        for i in 0..8 {
            let corner = Vec3::new(
                if i & 1 == 0 { min.x } else { max.x },
                if i & 2 == 0 { min.y } else { max.y },
                if i & 4 == 0 { min.z } else { max.z },
            );
            let ndc = clip_from_world.project_point3(corner);
            assert!(ndc.x.abs() < 1.0 && ndc.y.abs() < 1.0, "corner {corner} at {ndc}");
            assert!((0.0..1.0).contains(&ndc.z), "corner {corner} depth {}", ndc.z);
        }
    }
}

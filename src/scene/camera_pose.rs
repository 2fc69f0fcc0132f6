//! How an animation pose moves the scene's camera.
//!
//! The camera is the crate's one [`Camera`]; a scene only adds the rule for
//! its `"camera"` tracks: a translation sets the eye, a rotation orbits the
//! eye about the target and turns the up vector with it (so the view turns
//! rigidly and the target stays centred).

use crate::camera::Camera;

use super::animation::Pose;

/// `camera` moved by `pose`: the translation (if any) becomes the eye, then the
/// rotation (if any) turns `eye − target` and `up` about the target. Target and
/// projection are unchanged; so is the camera for an empty pose.
///
/// ```
/// use gimbal::camera::{Camera, Projection};
/// use gimbal::scene::animation::Pose;
/// use gimbal::scene::camera_pose::posed;
/// use glam::{Mat4, Vec3};
///
/// let camera = Camera {
///     eye: Vec3::new(0.0, 0.0, 5.0),
///     target: Vec3::ZERO,
///     up: Vec3::Y,
///     projection: Projection::Perspective { fovy: 0.8, near: 0.1, far: 100.0 },
/// };
/// // A quarter turn about +Y carries the eye from +Z to +X, five units out.
/// let pose = Pose { rotation: Some(Mat4::from_rotation_y(std::f32::consts::FRAC_PI_2)), ..Pose::default() };
/// let moved = posed(&camera, &pose);
/// assert!((moved.eye - Vec3::new(5.0, 0.0, 0.0)).length() < 1e-5);
/// assert_eq!((moved.target, moved.projection), (camera.target, camera.projection));
/// ```
pub fn posed(camera: &Camera, pose: &Pose) -> Camera {
    let mut moved = *camera;
    if let Some(eye) = pose.translation {
        moved.eye = eye;
    }
    if let Some(rotation) = pose.rotation {
        moved.eye = moved.target + rotation.transform_vector3(moved.eye - moved.target);
        moved.up = rotation.transform_vector3(moved.up);
    }
    moved
}

#[cfg(test)]
mod tests {
    use glam::{Mat4, Vec3};

    use super::*;
    use crate::camera::Projection;
    use crate::transform::trig;

    fn camera() -> Camera {
        Camera {
            eye: Vec3::new(0.0, 1.0, 5.0),
            target: Vec3::new(0.0, 1.0, 0.0),
            up: Vec3::Y,
            projection: Projection::Orthographic { height: 3.0, near: -1.0, far: 20.0 },
        }
    }

    #[test]
    fn an_empty_pose_leaves_the_camera_alone() {
        assert_eq!(posed(&camera(), &Pose::default()), camera());
    }

    #[test]
    fn a_translation_sets_the_eye_and_nothing_else() {
        let pose = Pose { translation: Some(Vec3::new(2.0, 3.0, 4.0)), ..Pose::default() };
        let moved = posed(&camera(), &pose);
        assert_eq!(moved, Camera { eye: Vec3::new(2.0, 3.0, 4.0), ..camera() });
    }

    #[test]
    fn a_rotation_orbits_the_eye_about_the_target_and_turns_up() {
        // A quarter turn about +X: the offset (0, 0, 5) goes to (0, −5, 0),
        // +Y goes to +Z, both by the right-hand rule.
        let pose = Pose { rotation: Some(Mat4::from_rotation_x(trig::radians(90.0))), ..Pose::default() };
        let moved = posed(&camera(), &pose);
        assert!((moved.eye - Vec3::new(0.0, -4.0, 0.0)).length() < 1e-5, "{}", moved.eye);
        assert!((moved.up - Vec3::Z).length() < 1e-6, "{}", moved.up);
        assert_eq!((moved.target, moved.projection), (camera().target, camera().projection));
        // The distance to the target is kept: an orbit, not a move.
        assert!(((moved.eye - moved.target).length() - 5.0).abs() < 1e-5);
    }

    #[test]
    fn the_rotation_orbits_the_translated_eye() {
        let pose = Pose {
            translation: Some(Vec3::new(3.0, 1.0, 0.0)),
            rotation: Some(Mat4::from_rotation_y(trig::radians(90.0))),
            scale: None,
        };
        // Offset (3, 0, 0) turned a quarter about +Y is (0, 0, −3).
        let moved = posed(&camera(), &pose);
        assert!((moved.eye - Vec3::new(0.0, 1.0, -3.0)).length() < 1e-5, "{}", moved.eye);
    }

    #[test]
    fn a_scale_does_not_touch_the_camera() {
        let pose = Pose { scale: Some(Vec3::splat(2.0)), ..Pose::default() };
        assert_eq!(posed(&camera(), &pose), camera());
    }
}

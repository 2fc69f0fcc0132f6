//! An orthonormal basis aligned with a vector (lecture: "General case for
//! constructing coordinate system"), and the look-at camera built on it.
//!
//! The lecture: `w = a / |a|`; pick any `t` not collinear with `w`;
//! `u = (t × w) / |t × w|`; `v = w × u`. The result is right-handed
//! (`u × v = w`).

use glam::{Mat4, Vec3};

use super::basis::Basis3;
use super::{TransformError, unit};

/// Below this `|up × w| / |up|` (the sine of the angle between `up` and the
/// view direction) [`look_at`] refuses the up vector as parallel.
pub const PARALLEL_TOLERANCE: f32 = 1e-4;

/// The coordinate axis least aligned with the unit vector `w`: the one
/// along `w`'s smallest |component|. Its angle to `w` is at least
/// acos(1/√3) ≈ 54.7°, so `t × w` never nearly vanishes.
fn least_aligned_axis(w: Vec3) -> Vec3 {
    let a = w.abs();
    if a.x <= a.y && a.x <= a.z {
        Vec3::X
    } else if a.y <= a.z {
        Vec3::Y
    } else {
        Vec3::Z
    }
}

/// The orthonormal, right-handed basis `(u, v, w)` with `w = a / |a|`, by
/// the lecture's cross-product construction with `t` the coordinate axis
/// least aligned with `w`.
///
/// Errors: a zero `a` ([`TransformError::ZeroVector`]), NaN/∞.
///
/// ```
/// use gimbal::transform::orthonormal::orthonormal_basis_along;
/// use glam::Vec3;
/// let (u, v, w) = orthonormal_basis_along(Vec3::new(0.0, 0.0, 5.0))?;
/// assert_eq!(w, Vec3::Z);
/// assert!(u.dot(v).abs() < 1e-6 && (u.cross(v) - w).length() < 1e-6);
/// # Ok::<(), gimbal::transform::TransformError>(())
/// ```
pub fn orthonormal_basis_along(a: Vec3) -> Result<(Vec3, Vec3, Vec3), TransformError> {
    let w = unit("the vector to align with", a)?;
    let t = least_aligned_axis(w);
    // |t × w| ≥ sin 54.7° ≈ 0.82, so this division is always well-conditioned.
    let u = t.cross(w).normalize();
    let v = w.cross(u);
    Ok((u, v, w))
}

/// The view matrix (world → camera) of a camera at `eye` looking at
/// `target`, with `up` roughly up; the camera looks down its −Z, as glam's
/// right-handed `look_at`.
///
/// The camera basis follows the lecture's construction with `t = up`:
/// `w = (eye − target) / |eye − target|` (the camera's +Z points backwards),
/// `u = (up × w) / |up × w|`, `v = w × u`. The view matrix is that frame's
/// parent → child change of basis: rows `uᵀ, vᵀ, wᵀ`, translation
/// `−(u · eye, v · eye, w · eye)`.
///
/// Errors: `eye == target` or a zero `up` ([`TransformError::ZeroVector`]),
/// `up` parallel to the view direction within [`PARALLEL_TOLERANCE`]
/// ([`TransformError::Dependent`]), NaN/∞.
///
/// ```
/// use gimbal::transform::orthonormal::look_at;
/// use glam::Vec3;
/// let view = look_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y)?;
/// // The target lies 5 units in front of the camera, on its −Z axis.
/// assert_eq!(view.transform_point3(Vec3::ZERO), Vec3::new(0.0, 0.0, -5.0));
/// # Ok::<(), gimbal::transform::TransformError>(())
/// ```
pub fn look_at(eye: Vec3, target: Vec3, up: Vec3) -> Result<Mat4, TransformError> {
    super::ensure_finite("the eye and target", &[eye.to_array(), target.to_array()].concat())?;
    let w = unit("the view direction (eye − target)", eye - target)?;
    let up = unit("the up vector", up)?;
    let side = up.cross(w);
    if side.length() <= PARALLEL_TOLERANCE {
        return Err(TransformError::Dependent { what: "the up vector and the view direction" });
    }
    let u = side.normalize();
    let v = w.cross(u);
    Basis3 { u, v, w, origin: eye }.parent_to_child()
}

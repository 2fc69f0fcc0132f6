//! Projections: the general form's `P` row at work.
//!
//! Camera space is right-handed and looks down −Z; clip depth runs 0..1
//! (`0 ≤ z ≤ w`, as glam's right-handed DirectX-style projections). The
//! perspective matrices put `P = (0, 0, −1)` and `O = 0`, so `w = −z`: the
//! homogeneous divide then shrinks far points, which is all perspective is.
//!
//! ```
//! use gimbal::transform::{general::transform_point, projection::perspective};
//! use glam::Vec3;
//! let m = perspective(std::f32::consts::FRAC_PI_2, 1.0, 1.0, 10.0)?;
//! // A point on the near plane lands at depth 0, on the far plane at depth 1.
//! assert!(transform_point(&m, Vec3::new(0.0, 0.0, -1.0))?.z.abs() < 1e-6);
//! assert!((transform_point(&m, Vec3::new(0.0, 0.0, -10.0))?.z - 1.0).abs() < 1e-6);
//! # Ok::<(), gimbal::transform::TransformError>(())
//! ```

use glam::{Mat3, Mat4, Vec3};

use super::general::GeneralForm;
use super::{TransformError, ensure_finite, finite_matrix, trig};

/// The perspective row `P = (0, 0, −1)` with `O = 0`: `w_clip = −z_camera`.
const PERSPECTIVE_ROW: Vec3 = Vec3::new(0.0, 0.0, -1.0);

fn out_of_domain(message: String) -> TransformError {
    TransformError::OutOfDomain(message)
}

/// `0 < near < far`, both finite.
fn check_depth_range(near: f32, far: f32) -> Result<(), TransformError> {
    ensure_finite("the near and far distances", &[near, far])?;
    if near <= 0.0 {
        return Err(out_of_domain(format!("near must be > 0 (got {near})")));
    }
    if near >= far {
        return Err(out_of_domain(format!("near must be < far (got near {near}, far {far})")));
    }
    Ok(())
}

/// `low ≠ high`, both finite: a frustum or box side of nonzero width.
fn check_extent(what: &str, low: f32, high: f32) -> Result<(), TransformError> {
    ensure_finite("the frustum bounds", &[low, high])?;
    if low == high {
        return Err(out_of_domain(format!("the {what} has zero width ({low} to {high})")));
    }
    Ok(())
}

/// The depth part shared by both perspectives: `z_clip = a z + b` with
/// `a = far / (near − far)`, `b = near · far / (near − far)`, so that with
/// `w = −z`, `z = −near` goes to depth 0 and `z = −far` to depth 1.
fn depth_terms(near: f32, far: f32) -> (f32, f32) {
    let a = far / (near - far);
    (a, a * near)
}

/// Perspective projection from the vertical field of view `fovy`, the
/// aspect ratio (width / height), and the near and far distances; the same
/// matrix as glam's right-handed 0..1-depth `perspective`.
///
/// With `h = cot(fovy / 2)`: `L = diag(h / aspect, h, a)`, `T = (0, 0, b)`,
/// `P = (0, 0, −1)`, `O = 0` (see `depth_terms` for `a`, `b`).
///
/// Errors: `fovy` outside (0, π), `aspect ≤ 0`, `near ≤ 0`, `near ≥ far`, any
/// NaN or infinity.
pub fn perspective(fovy: f32, aspect: f32, near: f32, far: f32) -> Result<Mat4, TransformError> {
    ensure_finite("the field of view and aspect ratio", &[fovy, aspect])?;
    if !(fovy > 0.0 && fovy < std::f32::consts::PI) {
        return Err(out_of_domain(format!("fovy must be in (0, π) radians (got {fovy})")));
    }
    if aspect <= 0.0 {
        return Err(out_of_domain(format!("the aspect ratio must be > 0 (got {aspect})")));
    }
    check_depth_range(near, far)?;
    let (sin_half, cos_half) = trig::sin_cos(0.5 * fovy);
    let h = cos_half / sin_half;
    let (a, b) = depth_terms(near, far);
    let form = GeneralForm {
        linear: Mat3::from_diagonal(Vec3::new(h / aspect, h, a)),
        translation: Vec3::new(0.0, 0.0, b),
        perspective: PERSPECTIVE_ROW,
        overall: 0.0,
    };
    finite_matrix("the perspective projection", form.to_matrix())
}

/// Perspective projection from the frustum's bounds on the near plane
/// (`glFrustum` with depth 0..1): `L` has rows
/// `[2n/(r−l), 0, (r+l)/(r−l)]`, `[0, 2n/(t−b), (t+b)/(t−b)]`, `[0, 0, a]`,
/// `T = (0, 0, b)`, `P = (0, 0, −1)`, `O = 0`.
///
/// Errors: `left = right`, `bottom = top`, `near ≤ 0`, `near ≥ far`, NaN/∞.
pub fn frustum(
    left: f32,
    right: f32,
    bottom: f32,
    top: f32,
    near: f32,
    far: f32,
) -> Result<Mat4, TransformError> {
    check_extent("frustum's left-right side", left, right)?;
    check_extent("frustum's bottom-top side", bottom, top)?;
    check_depth_range(near, far)?;
    let width = right - left;
    let height = top - bottom;
    let (a, b) = depth_terms(near, far);
    let linear = super::general::mat3_from_rows([
        [2.0 * near / width, 0.0, (right + left) / width],
        [0.0, 2.0 * near / height, (top + bottom) / height],
        [0.0, 0.0, a],
    ]);
    let form = GeneralForm {
        linear,
        translation: Vec3::new(0.0, 0.0, b),
        perspective: PERSPECTIVE_ROW,
        overall: 0.0,
    };
    finite_matrix("the frustum projection", form.to_matrix())
}

/// Orthographic projection of the box `[left, right] × [bottom, top]` and
/// depths `near..far` in front of the camera (z from −near to −far) onto
/// clip x, y in −1..1 and depth 0..1; glam's right-handed 0..1 `orthographic`.
/// No `P` row: `L = diag(2/(r−l), 2/(t−b), 1/(n−f))`,
/// `T = (−(r+l)/(r−l), −(t+b)/(t−b), n/(n−f))`.
///
/// Unlike the perspective, `near` may be zero or negative (the box may reach
/// behind the camera); it must still differ from `far`.
///
/// Errors: zero width, height or depth, NaN/∞.
pub fn orthographic(
    left: f32,
    right: f32,
    bottom: f32,
    top: f32,
    near: f32,
    far: f32,
) -> Result<Mat4, TransformError> {
    check_extent("box's left-right side", left, right)?;
    check_extent("box's bottom-top side", bottom, top)?;
    check_extent("box's near-far depth", near, far)?;
    let inv_width = 1.0 / (right - left);
    let inv_height = 1.0 / (top - bottom);
    let inv_depth = 1.0 / (near - far);
    let form = GeneralForm {
        linear: Mat3::from_diagonal(Vec3::new(2.0 * inv_width, 2.0 * inv_height, inv_depth)),
        translation: Vec3::new(-(right + left) * inv_width, -(top + bottom) * inv_height, near * inv_depth),
        ..GeneralForm::IDENTITY
    };
    finite_matrix("the orthographic projection", form.to_matrix())
}

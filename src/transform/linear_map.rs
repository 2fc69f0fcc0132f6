//! Finding the matrix of a transformation (lecture: "General case: finding
//! the matrix for a transformation"): the linear map sending `u → x` and
//! `v → y` is `K M⁻¹`, where `M = [u v]` sends the unit axes to `u`, `v` and
//! `K = [x y]` sends them to `x`, `y`.
//!
//! # Dependence tolerance
//!
//! `u, v` (or `u, v, w`) count as dependent when
//! `|det M| ≤ DEPENDENCE_TOLERANCE · |u| |v| (· |w|)`. The ratio is the sine of
//! the angle between `u` and `v` in 2D (the volume of the unit-edged
//! parallelepiped in 3D), so the test does not depend on the vectors'
//! lengths: `(1e-3, 0)` and `(0, 1e-3)` are as independent as `x̂` and `ŷ`.

use glam::{Mat2, Mat3, Mat4, Vec2, Vec3};

use super::general::GeneralForm;
use super::{TransformError, ensure_finite, finite_matrix};

/// Below this normalised determinant the vectors count as dependent: an
/// angle of about 1e-5 rad, well above f32 rounding (~1.2e-7).
pub const DEPENDENCE_TOLERANCE: f32 = 1e-5;

/// The linear map of the plane sending `u → x` and `v → y`, as a 3×3
/// homogeneous matrix `[K M⁻¹ 0; 0 1]`.
///
/// Errors: [`TransformError::Dependent`] when `u` and `v` are (nearly)
/// parallel or one is zero; [`TransformError::NotFinite`] for NaN/∞.
///
/// ```
/// use gimbal::transform::linear_map::linear_map_2d;
/// use glam::Vec2;
/// let (u, v) = (Vec2::new(1.0, 1.0), Vec2::new(-1.0, 1.0));
/// let (x, y) = (Vec2::new(2.0, 0.0), Vec2::new(0.0, 3.0));
/// let m = linear_map_2d(u, v, x, y)?;
/// assert_eq!(m.transform_vector2(u), x);
/// assert_eq!(m.transform_vector2(v), y);
/// # Ok::<(), gimbal::transform::TransformError>(())
/// ```
pub fn linear_map_2d(u: Vec2, v: Vec2, x: Vec2, y: Vec2) -> Result<Mat3, TransformError> {
    let values = [u.to_array(), v.to_array(), x.to_array(), y.to_array()].concat();
    ensure_finite("the vectors of the linear map", &values)?;
    let m = Mat2::from_cols(u, v);
    let k = Mat2::from_cols(x, y);
    let scale = u.length() * v.length();
    // Written so that NaN (0 · ∞) also counts as dependent.
    let independent = m.determinant().abs() > DEPENDENCE_TOLERANCE * scale;
    if !independent {
        return Err(TransformError::Dependent { what: "u and v" });
    }
    let map = k * m.inverse();
    let homogeneous = Mat3::from_mat2(map);
    ensure_finite("the linear map", &homogeneous.to_cols_array())?;
    Ok(homogeneous)
}

/// The linear map of space sending `u → x`, `v → y` and `w → z`, as the
/// general form with `L = K M⁻¹` and nothing else.
///
/// Errors: [`TransformError::Dependent`] when `u, v, w` are (nearly)
/// coplanar or one is zero; [`TransformError::NotFinite`] for NaN/∞.
pub fn linear_map_3d(u: Vec3, v: Vec3, w: Vec3, x: Vec3, y: Vec3, z: Vec3) -> Result<Mat4, TransformError> {
    let values = [u, v, w, x, y, z].map(|a| a.to_array()).concat();
    ensure_finite("the vectors of the linear map", &values)?;
    let m = Mat3::from_cols(u, v, w);
    let k = Mat3::from_cols(x, y, z);
    let scale = u.length() * v.length() * w.length();
    let independent = m.determinant().abs() > DEPENDENCE_TOLERANCE * scale;
    if !independent {
        return Err(TransformError::Dependent { what: "u, v and w" });
    }
    finite_matrix("the linear map", GeneralForm::from_linear(k * m.inverse()).to_matrix())
}

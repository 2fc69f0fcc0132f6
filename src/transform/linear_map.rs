//! Finding the matrix of a transformation (lecture: "General case: finding
//! the matrix for a transformation"): the linear map sending `u → x` and
//! `v → y` is `K M⁻¹`, where `M = [u v]` sends the unit axes to `u`, `v` and
//! `K = [x y]` sends them to `x`, `y`.
//!
//! # Dependence tolerance
//!
//! `u, v` (or `u, v, w`) count as dependent when
//! `|det M| ≤ DEPENDENCE_TOLERANCE · |u| |v| (· |w|)`, evaluated as the
//! determinant of the normalized vectors. The ratio is the sine of the angle
//! between `u` and `v` in 2D (the volume of the unit-edged parallelepiped in
//! 3D), so the test does not depend on the vectors' lengths: `(1e-3, 0)` and
//! `(0, 1e-3)` are as independent as `x̂` and `ŷ`, and so are `(1e20, 0)` and
//! `(0, 1e20)`, whose length product would overflow f32.

use glam::{Mat2, Mat3, Mat4, Vec2, Vec3};

use super::general::GeneralForm;
use super::{TransformError, ensure_finite, finite_matrix, unit};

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
/// assert!(m.transform_vector2(u).abs_diff_eq(x, 1e-6));
/// assert!(m.transform_vector2(v).abs_diff_eq(y, 1e-6));
/// # Ok::<(), gimbal::transform::TransformError>(())
/// ```
pub fn linear_map_2d(u: Vec2, v: Vec2, x: Vec2, y: Vec2) -> Result<Mat3, TransformError> {
    let values = [u.to_array(), v.to_array(), x.to_array(), y.to_array()].concat();
    ensure_finite("the vectors of the linear map", &values)?;
    let (m_hat, lengths) =
        normalized_columns_2d(u, v).ok_or(TransformError::Dependent { what: "u and v" })?;
    // M = M̂ D with D = diag(|u|, |v|), so K M⁻¹ = (K D⁻¹) M̂⁻¹: no entry of
    // the well-conditioned M̂ over- or underflows, whatever the lengths.
    let k_scaled = Mat2::from_cols(x / lengths.x, y / lengths.y);
    let homogeneous = Mat3::from_mat2(k_scaled * m_hat.inverse());
    ensure_finite("the linear map", &homogeneous.to_cols_array())?;
    Ok(homogeneous)
}

/// The linear map of space sending `u → x`, `v → y` and `w → z`, as the
/// general form with `L = K M⁻¹` and nothing else.
///
/// Errors: [`TransformError::Dependent`] when `u, v, w` are (nearly)
/// coplanar or one is zero; [`TransformError::NotFinite`] for NaN/∞.
///
/// ```
/// use gimbal::transform::linear_map::linear_map_3d;
/// use glam::Vec3;
/// // Swap x and y, double z.
/// let m = linear_map_3d(Vec3::X, Vec3::Y, Vec3::Z, Vec3::Y, Vec3::X, Vec3::Z * 2.0)?;
/// assert_eq!(m.transform_vector3(Vec3::new(1.0, 2.0, 3.0)), Vec3::new(2.0, 1.0, 6.0));
/// # Ok::<(), gimbal::transform::TransformError>(())
/// ```
pub fn linear_map_3d(u: Vec3, v: Vec3, w: Vec3, x: Vec3, y: Vec3, z: Vec3) -> Result<Mat4, TransformError> {
    let values = [u, v, w, x, y, z].map(|a| a.to_array()).concat();
    ensure_finite("the vectors of the linear map", &values)?;
    let (m_hat, lengths) =
        normalized_columns_3d(u, v, w).ok_or(TransformError::Dependent { what: "u, v and w" })?;
    let k_scaled = Mat3::from_cols(x / lengths.x, y / lengths.y, z / lengths.z);
    finite_matrix("the linear map", GeneralForm::from_linear(k_scaled * m_hat.inverse()).to_matrix())
}

/// `u` normalized and its length, if `u` is nonzero and its length fits f32.
fn unit_and_length(u: Vec3) -> Option<(Vec3, f32)> {
    let u_hat = unit("a column", u).ok()?;
    let length = u.dot(u_hat); // |u| without squaring: no over/underflow
    length.is_finite().then_some((u_hat, length))
}

/// `M̂ = [û v̂]` and `(|u|, |v|)` when `u`, `v` are independent by the
/// relative test of the module docs (`|det M̂| > DEPENDENCE_TOLERANCE`).
pub(crate) fn normalized_columns_2d(u: Vec2, v: Vec2) -> Option<(Mat2, Vec2)> {
    let (u_hat, u_length) = unit_and_length(u.extend(0.0))?;
    let (v_hat, v_length) = unit_and_length(v.extend(0.0))?;
    let m_hat = Mat2::from_cols(u_hat.truncate(), v_hat.truncate());
    (m_hat.determinant().abs() > DEPENDENCE_TOLERANCE).then_some((m_hat, Vec2::new(u_length, v_length)))
}

/// `M̂ = [û v̂ ŵ]` and `(|u|, |v|, |w|)` when `u`, `v`, `w` are independent.
pub(crate) fn normalized_columns_3d(u: Vec3, v: Vec3, w: Vec3) -> Option<(Mat3, Vec3)> {
    let (u_hat, u_length) = unit_and_length(u)?;
    let (v_hat, v_length) = unit_and_length(v)?;
    let (w_hat, w_length) = unit_and_length(w)?;
    let m_hat = Mat3::from_cols(u_hat, v_hat, w_hat);
    (m_hat.determinant().abs() > DEPENDENCE_TOLERANCE)
        .then_some((m_hat, Vec3::new(u_length, v_length, w_length)))
}

/// `M⁻¹` for `M = [u v]` as `D⁻¹ M̂⁻¹`, or `None` when dependent.
pub(crate) fn inverse_of_columns_2d(u: Vec2, v: Vec2) -> Option<Mat2> {
    let (m_hat, lengths) = normalized_columns_2d(u, v)?;
    Some(Mat2::from_diagonal(lengths.recip()) * m_hat.inverse())
}

/// `M⁻¹` for `M = [u v w]` as `D⁻¹ M̂⁻¹`, or `None` when dependent.
pub(crate) fn inverse_of_columns_3d(u: Vec3, v: Vec3, w: Vec3) -> Option<Mat3> {
    let (m_hat, lengths) = normalized_columns_3d(u, v, w)?;
    Some(Mat3::from_diagonal(lengths.recip()) * m_hat.inverse())
}

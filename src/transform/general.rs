//! The lecture's general 4×4 form (section "General form"): every matrix of
//! this crate is assembled from its four blocks.
//!
//! ```text
//! ┌ L L L T ┐
//! │ L L L T │
//! │ L L L T │
//! └ P P P O ┘
//! ```
//!
//! Erratum 5: the slide calls `O` "overall scaling", but after the
//! homogeneous divide a point comes out divided by `O`, so it scales
//! everything by `1/O`. [`transform_point`] performs that divide.

use glam::{Mat3, Mat4, Vec3, Vec4};

use super::TransformError;

/// The four blocks of the general form: `L` (3×3), `T` (column), `P` (row)
/// and `O` (corner).
///
/// ```
/// use gimbal::transform::general::GeneralForm;
/// use glam::{Mat3, Mat4, Vec3};
///
/// let form = GeneralForm { translation: Vec3::new(1.0, 2.0, 3.0), ..GeneralForm::IDENTITY };
/// assert_eq!(form.to_matrix(), Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)));
/// assert_eq!(GeneralForm::from_matrix(form.to_matrix()), form);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeneralForm {
    /// `L`: the linear part (scaling, shearing, rotation, reflection).
    pub linear: Mat3,
    /// `T`: the translation column.
    pub translation: Vec3,
    /// `P`: the perspective row (the first three entries of the bottom row).
    pub perspective: Vec3,
    /// `O`: the bottom-right corner; points come out divided by it.
    pub overall: f32,
}

impl GeneralForm {
    /// The identity: `L = I`, `T = 0`, `P = 0`, `O = 1`.
    pub const IDENTITY: Self =
        Self { linear: Mat3::IDENTITY, translation: Vec3::ZERO, perspective: Vec3::ZERO, overall: 1.0 };

    /// The form with only the `L` block set (an affine linear map).
    pub const fn from_linear(linear: Mat3) -> Self {
        Self { linear, translation: Vec3::ZERO, perspective: Vec3::ZERO, overall: 1.0 }
    }

    /// Assembles the 4×4 matrix `[L T; P O]`.
    pub fn to_matrix(&self) -> Mat4 {
        // glam stores columns: column j is L's column j over P's entry j.
        Mat4::from_cols(
            self.linear.x_axis.extend(self.perspective.x),
            self.linear.y_axis.extend(self.perspective.y),
            self.linear.z_axis.extend(self.perspective.z),
            self.translation.extend(self.overall),
        )
    }

    /// Splits a 4×4 matrix back into its blocks (the inverse of
    /// [`GeneralForm::to_matrix`], exactly).
    pub fn from_matrix(m: Mat4) -> Self {
        Self {
            linear: Mat3::from_cols(m.x_axis.truncate(), m.y_axis.truncate(), m.z_axis.truncate()),
            translation: m.w_axis.truncate(),
            perspective: Vec3::new(m.x_axis.w, m.y_axis.w, m.z_axis.w),
            overall: m.w_axis.w,
        }
    }
}

impl Default for GeneralForm {
    fn default() -> Self {
        Self::IDENTITY
    }
}

/// A 3×3 matrix from its rows, written as the lecture prints matrices.
///
/// ```
/// use gimbal::transform::general::mat3_from_rows;
/// let m = mat3_from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
/// assert_eq!(m.row(0).x, 1.0);
/// assert_eq!(m.row(0).y, 2.0);
/// ```
pub fn mat3_from_rows(rows: [[f32; 3]; 3]) -> Mat3 {
    Mat3::from_cols_array_2d(&rows).transpose()
}

/// A 4×4 matrix from its rows, written as the lecture prints matrices.
pub fn mat4_from_rows(rows: [[f32; 4]; 4]) -> Mat4 {
    Mat4::from_cols_array_2d(&rows).transpose()
}

/// Applies `m` to the point `p` (w = 1) and performs the homogeneous divide.
///
/// Errors with [`TransformError::PointAtInfinity`] when `w` comes out zero
/// (a point on the projection's eye plane, or `O = 0` with no `P`), and with
/// [`TransformError::NotFinite`] when the result is NaN or infinite.
///
/// ```
/// use gimbal::transform::general::{transform_point, GeneralForm};
/// use glam::Vec3;
///
/// // Erratum 5: O = 2 in the corner halves the point.
/// let halve = GeneralForm { overall: 2.0, ..GeneralForm::IDENTITY }.to_matrix();
/// assert_eq!(transform_point(&halve, Vec3::new(2.0, 4.0, 6.0)), Ok(Vec3::new(1.0, 2.0, 3.0)));
/// ```
pub fn transform_point(m: &Mat4, p: Vec3) -> Result<Vec3, TransformError> {
    let homogeneous: Vec4 = *m * p.extend(1.0);
    if homogeneous.w == 0.0 {
        return Err(TransformError::PointAtInfinity { w: homogeneous.w });
    }
    let point = homogeneous.truncate() / homogeneous.w;
    if !point.is_finite() {
        return Err(TransformError::NotFinite { what: "the transformed point" });
    }
    Ok(point)
}

/// Applies `m` to the direction `v` (w = 0): translation does not move it,
/// and no divide happens.
///
/// ```
/// use gimbal::transform::general::transform_direction;
/// use glam::{Mat4, Vec3};
/// let m = Mat4::from_translation(Vec3::new(5.0, 5.0, 5.0));
/// assert_eq!(transform_direction(&m, Vec3::X), Vec3::X);
/// ```
pub fn transform_direction(m: &Mat4, v: Vec3) -> Vec3 {
    (*m * v.extend(0.0)).truncate()
}

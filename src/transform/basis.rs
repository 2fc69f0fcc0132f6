//! Change of basis (lecture: "Transform from parent space to child space",
//! "From child space to parent space case", "Change of basis: summary").
//!
//! A child frame is an origin `e` and basis vectors `u, v (, w)`, all given
//! in parent coordinates. Child → parent is the matrix whose **columns** are
//! `u, v, w, e`: `[u v w e; 0 0 0 1]`, since `p = e + p_u u + p_v v + p_w w`.
//! Parent → child is its inverse; for an orthonormal basis the inverse of
//! the linear block is its transpose, the matrix whose **rows** are `uᵀ, vᵀ, wᵀ`.
//!
//! ```
//! use gimbal::transform::basis::Basis2;
//! use glam::Vec2;
//! // The lecture's example: u = (3/5, 4/5), v = (−4/5, 3/5).
//! let basis = Basis2 { u: Vec2::new(0.6, 0.8), v: Vec2::new(-0.8, 0.6), origin: Vec2::ZERO };
//! let child = basis.parent_to_child()?.transform_point2(Vec2::new(0.4, 2.2));
//! assert!((child - Vec2::new(2.0, 1.0)).length() < 1e-6);
//! # Ok::<(), gimbal::transform::TransformError>(())
//! ```

use glam::{Mat2, Mat3, Mat4, Vec2, Vec3};

use super::general::GeneralForm;
use super::linear_map::{inverse_of_columns_2d, inverse_of_columns_3d};
use super::{TransformError, ensure_finite};

/// The tolerance [`Basis2::parent_to_child`] and [`Basis3::parent_to_child`]
/// use to decide that a basis is orthonormal and may be transposed.
pub const ORTHONORMAL_TOLERANCE: f32 = 1e-5;

/// A 2D child frame: basis `u, v` and origin, in parent coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Basis2 {
    /// The child's x axis, in parent coordinates.
    pub u: Vec2,
    /// The child's y axis, in parent coordinates.
    pub v: Vec2,
    /// The child's origin `e`, in parent coordinates.
    pub origin: Vec2,
}

/// A 3D child frame: basis `u, v, w` and origin, in parent coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Basis3 {
    /// The child's x axis, in parent coordinates.
    pub u: Vec3,
    /// The child's y axis, in parent coordinates.
    pub v: Vec3,
    /// The child's z axis, in parent coordinates.
    pub w: Vec3,
    /// The child's origin `e`, in parent coordinates.
    pub origin: Vec3,
}

impl Basis2 {
    /// Child → parent: `[u v e; 0 0 1]`, the basis vectors as columns.
    ///
    /// ```
    /// use gimbal::transform::basis::Basis2;
    /// use glam::Vec2;
    /// // The lecture's example (erratum 3: the columns are u = (0, −1), v = (1, 0)).
    /// let basis = Basis2 { u: Vec2::new(0.0, -1.0), v: Vec2::new(1.0, 0.0), origin: Vec2::new(2.0, 2.0) };
    /// assert_eq!(basis.child_to_parent().transform_point2(Vec2::new(-1.0, -1.0)), Vec2::new(1.0, 3.0));
    /// ```
    pub fn child_to_parent(&self) -> Mat3 {
        Mat3::from_cols(self.u.extend(0.0), self.v.extend(0.0), self.origin.extend(1.0))
    }

    /// Whether `u` and `v` are unit and perpendicular within `tolerance`.
    pub fn is_orthonormal(&self, tolerance: f32) -> bool {
        let near = |a: f32, b: f32| (a - b).abs() <= tolerance;
        near(self.u.dot(self.u), 1.0) && near(self.v.dot(self.v), 1.0) && near(self.u.dot(self.v), 0.0)
    }

    /// Parent → child. For an orthonormal basis (within
    /// [`ORTHONORMAL_TOLERANCE`]) the linear block has the rows `uᵀ, vᵀ` and
    /// the translation is `−(u · e, v · e)`; otherwise it is the inverse of
    /// [`Basis2::child_to_parent`].
    ///
    /// Errors: a singular basis ([`TransformError::Singular`], the same
    /// relative test as [`super::linear_map`]), NaN/∞.
    pub fn parent_to_child(&self) -> Result<Mat3, TransformError> {
        let values = [self.u.to_array(), self.v.to_array(), self.origin.to_array()].concat();
        ensure_finite("the basis", &values)?;
        let linear = if self.is_orthonormal(ORTHONORMAL_TOLERANCE) {
            Mat2::from_cols(self.u, self.v).transpose()
        } else {
            inverse_of_columns_2d(self.u, self.v)
                .ok_or(TransformError::Singular { what: "the basis (u, v)" })?
        };
        // p_C = L⁻¹ (p_P − e): the translation is −L⁻¹ e.
        let translation = -(linear * self.origin);
        let m =
            Mat3::from_cols(linear.x_axis.extend(0.0), linear.y_axis.extend(0.0), translation.extend(1.0));
        ensure_finite("the parent-to-child matrix", &m.to_cols_array())?;
        Ok(m)
    }
}

impl Basis3 {
    /// The standard basis at the origin.
    pub const IDENTITY: Self = Self { u: Vec3::X, v: Vec3::Y, w: Vec3::Z, origin: Vec3::ZERO };

    /// Child → parent: `[u v w e; 0 0 0 1]` (lecture: "Change of basis:
    /// summary", `M_{C→P} = [u_C v_C w_C t_C]`).
    ///
    /// ```
    /// use gimbal::transform::basis::Basis3;
    /// use glam::Vec3;
    /// let basis = Basis3 { origin: Vec3::new(1.0, 2.0, 3.0), ..Basis3::IDENTITY };
    /// assert_eq!(basis.child_to_parent().transform_point3(Vec3::ZERO), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    pub fn child_to_parent(&self) -> Mat4 {
        GeneralForm {
            linear: Mat3::from_cols(self.u, self.v, self.w),
            translation: self.origin,
            ..GeneralForm::IDENTITY
        }
        .to_matrix()
    }

    /// Whether `u, v, w` are unit and mutually perpendicular within
    /// `tolerance`.
    pub fn is_orthonormal(&self, tolerance: f32) -> bool {
        let near = |a: f32, b: f32| (a - b).abs() <= tolerance;
        let (u, v, w) = (self.u, self.v, self.w);
        near(u.dot(u), 1.0)
            && near(v.dot(v), 1.0)
            && near(w.dot(w), 1.0)
            && near(u.dot(v), 0.0)
            && near(u.dot(w), 0.0)
            && near(v.dot(w), 0.0)
    }

    /// Parent → child: for an orthonormal basis the linear block's rows are
    /// `uᵀ, vᵀ, wᵀ` and `T = −(u · e, v · e, w · e)`; for a general basis the
    /// inverse of [`Basis3::child_to_parent`].
    ///
    /// Errors: a singular basis ([`TransformError::Singular`]), NaN/∞.
    ///
    /// ```
    /// use gimbal::transform::basis::Basis3;
    /// use glam::{Mat4, Vec3};
    /// let basis = Basis3 { u: Vec3::Y, v: Vec3::Z, w: Vec3::X, origin: Vec3::new(1.0, 2.0, 3.0) };
    /// let round_trip = basis.parent_to_child()? * basis.child_to_parent();
    /// assert_eq!(round_trip, Mat4::IDENTITY);
    /// # Ok::<(), gimbal::transform::TransformError>(())
    /// ```
    pub fn parent_to_child(&self) -> Result<Mat4, TransformError> {
        let values = [self.u, self.v, self.w, self.origin].map(|a| a.to_array()).concat();
        ensure_finite("the basis", &values)?;
        let columns = Mat3::from_cols(self.u, self.v, self.w);
        let linear = if self.is_orthonormal(ORTHONORMAL_TOLERANCE) {
            columns.transpose()
        } else {
            inverse_of_columns_3d(self.u, self.v, self.w)
                .ok_or(TransformError::Singular { what: "the basis (u, v, w)" })?
        };
        let form = GeneralForm { linear, translation: -(linear * self.origin), ..GeneralForm::IDENTITY };
        super::finite_matrix("the parent-to-child matrix", form.to_matrix())
    }
}

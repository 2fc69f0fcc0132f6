//! 2D transformations in 3×3 homogeneous form `[L t; 0 1]` (the 2D
//! analogue of the general form: a 2×2 linear block, a translation column).
//!
//! ```
//! use gimbal::transform::planar;
//! use glam::Vec2;
//! let quarter_turn = planar::rotation(std::f32::consts::FRAC_PI_2);
//! let p = quarter_turn.transform_point2(Vec2::new(1.0, 0.0));
//! assert!((p - Vec2::new(0.0, 1.0)).length() < 1e-6);
//! ```

use glam::{Mat2, Mat3, Mat4, Vec2, Vec4};

use super::{TransformError, trig};

/// The homogeneous 3×3 matrix with linear block `linear` and translation `t`.
fn homogeneous(linear: Mat2, t: Vec2) -> Mat3 {
    Mat3::from_cols(linear.x_axis.extend(0.0), linear.y_axis.extend(0.0), t.extend(1.0))
}

/// Rotation by `phi` about the origin (lecture: "Rotations – 2D case"):
/// `R = [cos φ, −sin φ; sin φ, cos φ]`.
pub fn rotation(phi: f32) -> Mat3 {
    let (s, c) = trig::sin_cos(phi);
    // Mat2::from_cols takes columns: (c, s) and (−s, c).
    homogeneous(Mat2::from_cols(Vec2::new(c, s), Vec2::new(-s, c)), Vec2::ZERO)
}

/// Rotation by `phi` about the point `p`: move `p` to the origin, rotate,
/// move back, `T(p) · R(φ) · T(−p)` (the lecture's "move the point to the
/// origin, rotate, transform back", in 2D).
///
/// ```
/// use gimbal::transform::planar::rotation_about_point;
/// use glam::Vec2;
/// let m = rotation_about_point(std::f32::consts::PI, Vec2::new(1.0, 1.0));
/// let p = m.transform_point2(Vec2::new(2.0, 1.0));
/// assert!((p - Vec2::new(0.0, 1.0)).length() < 1e-6);
/// ```
pub fn rotation_about_point(phi: f32, p: Vec2) -> Mat3 {
    translation(p) * rotation(phi) * translation(-p)
}

/// The 2D homogeneous matrix `m` acting on the xy plane of 3D: x and y take
/// `m`'s first two rows and columns, the homogeneous row and column go to
/// the 4×4 form's fourth, and z passes through untouched (`z' = z`).
///
/// With `m = [a b tx; c d ty; g h i]` this is
/// `[a b 0 tx; c d 0 ty; 0 0 1 0; g h 0 i]`, so a point `(x, y, z)` moves in
/// x and y exactly as `(x, y)` does under `m`, at every depth.
///
/// ```
/// use gimbal::transform::planar::{embed_in_xy, rotation_about_point};
/// use glam::{Vec2, Vec3};
/// let m2 = rotation_about_point(std::f32::consts::FRAC_PI_2, Vec2::new(1.0, 0.0));
/// let m4 = embed_in_xy(m2);
/// let p = m4.transform_point3(Vec3::new(2.0, 0.0, 7.0));
/// // (2, 0) turns a quarter about (1, 0) to (1, 1); z stays 7.
/// assert!((p - Vec3::new(1.0, 1.0, 7.0)).length() < 1e-6);
/// ```
pub fn embed_in_xy(m: Mat3) -> Mat4 {
    // Column j of the 3×3 (x, y, homogeneous) becomes column 0, 1, 3 of the
    // 4×4, its third entry going to row 3; column 2 (z) is the unit z axis.
    let column = |c: glam::Vec3| Vec4::new(c.x, c.y, 0.0, c.z);
    Mat4::from_cols(column(m.x_axis), column(m.y_axis), Vec4::Z, column(m.z_axis))
}

/// Translation by `t`: `[I t; 0 1]`.
pub fn translation(t: Vec2) -> Mat3 {
    homogeneous(Mat2::IDENTITY, t)
}

/// Scaling by `s.x` along x and `s.y` along y: `L = diag(s_x, s_y)`.
pub fn scaling(s: Vec2) -> Mat3 {
    homogeneous(Mat2::from_diagonal(s), Vec2::ZERO)
}

/// Shear: `x' = x + x_by_y · y`, `y' = y + y_by_x · x`, i.e. the rows of `L`
/// are `[1, x_by_y]` and `[y_by_x, 1]` (the 2D corner of the lecture's `H`).
pub fn shear(x_by_y: f32, y_by_x: f32) -> Mat3 {
    homogeneous(Mat2::from_cols(Vec2::new(1.0, y_by_x), Vec2::new(x_by_y, 1.0)), Vec2::ZERO)
}

/// Reflection across the line through `point` with direction `direction`
/// (which need not be unit): with `d̂` the unit direction, the linear part is
/// `2 d̂ d̂ᵀ − I`, conjugated by the translation to `point`.
///
/// Errors: a zero direction, NaN or infinite arguments.
///
/// ```
/// use gimbal::transform::planar::reflection_across_line;
/// use glam::Vec2;
/// // The line y = 1.
/// let m = reflection_across_line(Vec2::new(0.0, 1.0), Vec2::new(3.0, 0.0))?;
/// assert_eq!(m.transform_point2(Vec2::new(5.0, 4.0)), Vec2::new(5.0, -2.0));
/// # Ok::<(), gimbal::transform::TransformError>(())
/// ```
pub fn reflection_across_line(point: Vec2, direction: Vec2) -> Result<Mat3, TransformError> {
    super::ensure_finite("the line's point", &point.to_array())?;
    let d = super::unit("the line's direction", direction.extend(0.0))?.truncate();
    let outer = Mat2::from_cols(d * d.x, d * d.y); // d̂ d̂ᵀ
    let mirror = homogeneous(outer * 2.0 - Mat2::IDENTITY, Vec2::ZERO);
    let m = translation(point) * mirror * translation(-point);
    super::ensure_finite("the reflection across the line", &m.to_cols_array())?;
    Ok(m)
}

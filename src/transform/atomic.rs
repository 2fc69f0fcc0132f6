//! The lecture's atomic transformation matrices: translation, scaling,
//! shearing, reflection, and the rotations about OX, OY and OZ.
//!
//! Each is built by filling one block of the general form
//! ([`GeneralForm`]): `T` for translation, `L` for the rest.
//!
//! ```
//! use gimbal::transform::atomic::{reflection, Plane};
//! use gimbal::transform::general::transform_point;
//! use glam::Vec3;
//!
//! let mirrored = transform_point(&reflection(Plane::Xy), Vec3::new(1.0, 2.0, 3.0)).unwrap();
//! assert_eq!(mirrored, Vec3::new(1.0, 2.0, -3.0));
//! ```

use glam::{Mat3, Mat4, Vec3};

use super::general::{GeneralForm, mat3_from_rows};
use super::{Axis, TransformError, trig, unit};

/// Translation by `t` (lecture: "Atomic transformation matrices —
/// Translation"): `T = [I t; 0 1]`, so `p' = p + t`.
///
/// ```
/// use gimbal::transform::atomic::translation;
/// use glam::{Mat4, Vec3};
/// let t = Vec3::new(1.0, -2.0, 3.0);
/// assert_eq!(translation(t), Mat4::from_translation(t));
/// ```
pub fn translation(t: Vec3) -> Mat4 {
    GeneralForm { translation: t, ..GeneralForm::IDENTITY }.to_matrix()
}

/// Scaling by `s_x, s_y, s_z` along the axes (lecture: "Scaling"):
/// `L = diag(s_x, s_y, s_z)`.
///
/// ```
/// use gimbal::transform::atomic::scaling;
/// use glam::{Mat4, Vec3};
/// let s = Vec3::new(2.0, 3.0, -1.0);
/// assert_eq!(scaling(s), Mat4::from_scale(s));
/// ```
pub fn scaling(s: Vec3) -> Mat4 {
    GeneralForm::from_linear(Mat3::from_diagonal(s)).to_matrix()
}

/// Uniform scaling by `s` in `L` (not through the `O` corner: see erratum 5).
pub fn uniform_scaling(s: f32) -> Mat4 {
    scaling(Vec3::splat(s))
}

/// The six shear factors of the lecture's shear matrix `H` (erratum 1 fixes
/// its first row). Field `ab` makes coordinate `a` gain `factor · b`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Shear {
    /// x gains `xy · y` (the lecture's `s_x1`).
    pub xy: f32,
    /// x gains `xz · z` (`s_x2`).
    pub xz: f32,
    /// y gains `yx · x` (`s_y1`).
    pub yx: f32,
    /// y gains `yz · z` (`s_y2`).
    pub yz: f32,
    /// z gains `zx · x` (`s_z1`).
    pub zx: f32,
    /// z gains `zy · y` (`s_z2`).
    pub zy: f32,
}

/// Shearing (lecture: "Atomic transformation matrices — Shearing", with
/// erratum 1): the rows of `L` are x: `[1, s_x1, s_x2]`, y: `[s_y1, 1, s_y2]`,
/// z: `[s_z1, s_z2, 1]`.
///
/// ```
/// use gimbal::transform::atomic::{shearing, Shear};
/// use gimbal::transform::general::transform_point;
/// use glam::Vec3;
/// let h = shearing(Shear { xy: 2.0, ..Shear::default() });
/// // x' = x + 2y
/// assert_eq!(transform_point(&h, Vec3::new(1.0, 3.0, 5.0)), Ok(Vec3::new(7.0, 3.0, 5.0)));
/// ```
pub fn shearing(h: Shear) -> Mat4 {
    let linear = mat3_from_rows([[1.0, h.xy, h.xz], [h.yx, 1.0, h.yz], [h.zx, h.zy, 1.0]]);
    GeneralForm::from_linear(linear).to_matrix()
}

/// A coordinate plane, for the reflections through it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Plane {
    /// The xy plane (z = 0): z changes sign.
    Xy,
    /// The xz plane (y = 0): y changes sign.
    Xz,
    /// The yz plane (x = 0): x changes sign.
    Yz,
}

/// Reflection through a coordinate plane (lecture: "Atomic transformation
/// matrices — Reflection"): `L = diag(1, 1, −1)` for xy, and "similarly"
/// `diag(1, −1, 1)` for xz and `diag(−1, 1, 1)` for yz.
pub fn reflection(plane: Plane) -> Mat4 {
    let diagonal = match plane {
        Plane::Xy => Vec3::new(1.0, 1.0, -1.0),
        Plane::Xz => Vec3::new(1.0, -1.0, 1.0),
        Plane::Yz => Vec3::new(-1.0, 1.0, 1.0),
    };
    GeneralForm::from_linear(Mat3::from_diagonal(diagonal)).to_matrix()
}

/// Reflection through the origin (point reflection): `L = −I`, `p' = −p`.
/// Its determinant is −1, a reflection in 3D.
pub fn reflection_through_origin() -> Mat4 {
    GeneralForm::from_linear(Mat3::from_diagonal(Vec3::splat(-1.0))).to_matrix()
}

/// Reflection through the plane `n · p = d` (the Householder form of the
/// lecture's reflection, moved off the origin): with `n̂ = n/|n|` and
/// `d̂ = d/|n|`, `L = I − 2 n̂ n̂ᵀ` and `T = 2 d̂ n̂`, so
/// `p' = p − 2 (n̂ · p − d̂) n̂`. `normal` need not be unit.
///
/// Errors: a zero normal ([`TransformError::ZeroVector`]), NaN or infinite
/// arguments ([`TransformError::NotFinite`]).
///
/// ```
/// use gimbal::transform::atomic::reflection_through_plane;
/// use gimbal::transform::general::transform_point;
/// use glam::Vec3;
/// // The plane x = 1 (normal given unnormalised as 2·x̂, so d = 2).
/// let m = reflection_through_plane(Vec3::new(2.0, 0.0, 0.0), 2.0)?;
/// assert_eq!(transform_point(&m, Vec3::new(3.0, 5.0, 7.0))?, Vec3::new(-1.0, 5.0, 7.0));
/// # Ok::<(), gimbal::transform::TransformError>(())
/// ```
pub fn reflection_through_plane(normal: Vec3, d: f32) -> Result<Mat4, TransformError> {
    super::ensure_finite("the plane offset d", &[d])?;
    super::ensure_finite("the plane normal", &normal.to_array())?;
    let n = unit("the plane normal", normal)?;
    // |n| = n · n̂, which neither overflows nor underflows like √(n · n) can.
    let offset = d / normal.dot(n);
    let outer = Mat3::from_cols(n * n.x, n * n.y, n * n.z); // n̂ n̂ᵀ
    let linear = Mat3::IDENTITY - outer * 2.0;
    let form = GeneralForm { linear, translation: n * (2.0 * offset), ..GeneralForm::IDENTITY };
    super::finite_matrix("the reflection through the plane", form.to_matrix())
}

/// Rotation by `angle` about OX (lecture: "Rotations – 3D case: two other
/// simple cases"): rows `[1, 0, 0]`, `[0, c, −s]`, `[0, s, c]`.
///
/// ```
/// use gimbal::transform::atomic::rotation_x;
/// use glam::Mat4;
/// assert!(rotation_x(0.5).abs_diff_eq(Mat4::from_rotation_x(0.5), 1e-6));
/// ```
pub fn rotation_x(angle: f32) -> Mat4 {
    let (s, c) = trig::sin_cos(angle);
    let linear = mat3_from_rows([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]);
    GeneralForm::from_linear(linear).to_matrix()
}

/// Rotation by `angle` about OY: rows `[c, 0, s]`, `[0, 1, 0]`, `[−s, 0, c]`.
pub fn rotation_y(angle: f32) -> Mat4 {
    let (s, c) = trig::sin_cos(angle);
    let linear = mat3_from_rows([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]);
    GeneralForm::from_linear(linear).to_matrix()
}

/// Rotation by `angle` about OZ (lecture: "Rotations – 3D case: simple
/// generalization" of the 2D rotation): rows `[c, −s, 0]`, `[s, c, 0]`,
/// `[0, 0, 1]`.
pub fn rotation_z(angle: f32) -> Mat4 {
    let (s, c) = trig::sin_cos(angle);
    let linear = mat3_from_rows([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]);
    GeneralForm::from_linear(linear).to_matrix()
}

/// Rotation by `angle` about the coordinate axis `axis`.
pub fn rotation_about(axis: Axis, angle: f32) -> Mat4 {
    match axis {
        Axis::X => rotation_x(angle),
        Axis::Y => rotation_y(angle),
        Axis::Z => rotation_z(angle),
    }
}

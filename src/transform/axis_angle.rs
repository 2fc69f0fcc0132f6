//! Rotation about an arbitrary axis, the lecture's two ways.
//!
//! Lecture, "Rotations – 3D case: rotation about an arbitrary axis": an axis
//! with direction `u` through a point `p0` (six degrees of freedom). The
//! rotation is built
//!
//! * step by step ([`seven_steps`]): translate `p0` to the origin, rotate
//!   about x into the xz plane, rotate about y onto the z axis, rotate about
//!   z by the angle, undo the y rotation, undo the x rotation, undo the
//!   translation; and
//! * in closed form ([`rodrigues`], "matrix form"; [`rotation_about_line`]
//!   adds the translation `T(p0) · R · T(−p0)`).
//!
//! The two must agree; the tests check it for random axes, points and angles.
//! Every matrix is in the general 4×4 form: the 3×3 rotation is the `L`
//! block, the translation column `T` is `p0 − R p0`, the `P` row is zero and
//! `O` is 1.

use glam::{Mat3, Mat4, Vec3};

use super::general::{GeneralForm, mat3_from_rows};
use super::{TransformError, atomic, trig, unit};

/// The lecture's closed-form ("matrix form") rotation by `angle` radians
/// about the axis through the origin with direction `axis`.
///
/// With `u` the unit axis, `c = cos φ`, `s = sin φ`:
///
/// ```text
/// ┌ c + ux²(1−c)      ux uy(1−c) − uz s  ux uz(1−c) + uy s ┐
/// │ uy ux(1−c) + uz s  c + uy²(1−c)      uy uz(1−c) − ux s │
/// └ uz ux(1−c) − uy s  uz uy(1−c) + ux s  c + uz²(1−c)     ┘
/// ```
///
/// The axis is normalized first (divided by its largest component, then by
/// its length, so any finite non-zero axis has a direction); a positive
/// angle turns counter-clockwise when the axis points at the viewer
/// (right-hand rule).
///
/// # Errors
/// [`TransformError::ZeroVector`] for a zero axis,
/// [`TransformError::NotFinite`] for a NaN or infinite axis or angle.
///
/// ```
/// use gimbal::transform::axis_angle::rodrigues;
/// use glam::{Vec3, Vec4};
///
/// // A quarter turn about z takes x to y.
/// let m = rodrigues(Vec3::new(0.0, 0.0, 2.0), std::f32::consts::FRAC_PI_2).unwrap();
/// assert!((m * Vec4::X).abs_diff_eq(Vec4::Y, 1e-6));
/// ```
pub fn rodrigues(axis: Vec3, angle: f32) -> Result<Mat4, TransformError> {
    Ok(GeneralForm::from_linear(rodrigues_mat3(axis, angle)?).to_matrix())
}

/// The 3×3 block of [`rodrigues`] (the `L` block alone).
///
/// # Errors
/// As [`rodrigues`].
///
/// ```
/// use gimbal::transform::axis_angle::rodrigues_mat3;
/// use glam::Vec3;
///
/// let m = rodrigues_mat3(Vec3::X, 0.5).unwrap();
/// assert_eq!(m * Vec3::X, Vec3::X);
/// ```
pub fn rodrigues_mat3(axis: Vec3, angle: f32) -> Result<Mat3, TransformError> {
    let u = unit("rotation axis", axis)?;
    if !angle.is_finite() {
        return Err(TransformError::NotFinite { what: "rotation angle" });
    }
    let (s, c) = trig::sin_cos(angle);
    let t = 1.0 - c;
    Ok(mat3_from_rows([
        [c + u.x * u.x * t, u.x * u.y * t - u.z * s, u.x * u.z * t + u.y * s],
        [u.y * u.x * t + u.z * s, c + u.y * u.y * t, u.y * u.z * t - u.x * s],
        [u.z * u.x * t - u.y * s, u.z * u.y * t + u.x * s, c + u.z * u.z * t],
    ]))
}

/// Rotation by `angle` about the line through `through` with direction
/// `axis`, in closed form: `T(p0) · R · T(−p0)`.
///
/// Written out, the `L` block is the [`rodrigues`] matrix `R` and the
/// translation column is `p0 − R p0`, so points on the line stay fixed.
///
/// # Errors
/// As [`rodrigues`], and [`TransformError::NotFinite`] for a NaN or infinite
/// point.
///
/// ```
/// use gimbal::transform::axis_angle::rotation_about_line;
/// use glam::Vec3;
///
/// // A half turn about the vertical line through (1, 0, 0) sends the origin to (2, 0, 0).
/// let m = rotation_about_line(Vec3::Y, std::f32::consts::PI, Vec3::X).unwrap();
/// assert!(m.transform_point3(Vec3::ZERO).abs_diff_eq(Vec3::new(2.0, 0.0, 0.0), 1e-6));
/// ```
pub fn rotation_about_line(axis: Vec3, angle: f32, through: Vec3) -> Result<Mat4, TransformError> {
    let r = rodrigues_mat3(axis, angle)?;
    let p0 = finite_point(through)?;
    Ok(GeneralForm { linear: r, translation: p0 - r * p0, ..GeneralForm::IDENTITY }.to_matrix())
}

/// One step of the lecture's seven-step rotation about an arbitrary axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// What the step does, as the lecture words it (e.g. "translate p0 to the origin").
    pub name: &'static str,
    /// The step's own matrix (not composed with the others).
    pub matrix: Mat4,
}

/// The lecture's seven steps, in the order they are applied.
///
/// `steps[0]` is applied first; [`SevenSteps::compose`] gives
/// `steps[6] · … · steps[0]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SevenSteps {
    /// The steps, first applied first.
    pub steps: [Step; 7],
}

impl SevenSteps {
    /// All seven steps composed: `step7 · step6 · … · step1`.
    ///
    /// ```
    /// use gimbal::transform::axis_angle::{rotation_about_line, seven_steps};
    /// use glam::Vec3;
    ///
    /// let (axis, p0) = (Vec3::new(1.0, 2.0, 3.0), Vec3::new(-1.0, 0.5, 2.0));
    /// let stepwise = seven_steps(axis, 0.7, p0).unwrap().compose();
    /// let closed = rotation_about_line(axis, 0.7, p0).unwrap();
    /// assert!(stepwise.abs_diff_eq(closed, 1e-5));
    /// ```
    pub fn compose(&self) -> Mat4 {
        self.partial(7)
    }

    /// The first `n` steps composed (`step_n · … · step1`), for figures that
    /// show the object after each step. `partial(0)` is the identity; `n`
    /// above 7 is treated as 7.
    ///
    /// ```
    /// use gimbal::transform::axis_angle::seven_steps;
    /// use glam::{Mat4, Vec3};
    ///
    /// let steps = seven_steps(Vec3::Y, 1.0, Vec3::new(3.0, 0.0, 0.0)).unwrap();
    /// assert_eq!(steps.partial(0), Mat4::IDENTITY);
    /// assert_eq!(steps.partial(1), steps.steps[0].matrix);
    /// ```
    pub fn partial(&self, n: usize) -> Mat4 {
        self.steps.iter().take(n.min(7)).fold(Mat4::IDENTITY, |composed, step| step.matrix * composed)
    }
}

/// The lecture's seven-step rotation by `angle` about the line through
/// `through` with direction `axis`, each step as its own matrix.
///
/// With `u = (a, b, c)` the unit axis and `d = √(b² + c²)` the length of its
/// projection on the yz plane:
///
/// 1. `T(−p0)`: translate p0 to the origin;
/// 2. `Rx(α)` with `cos α = c/d`, `sin α = b/d`: rotate about x into the xz
///    plane (u becomes `(a, 0, d)`); when `d = 0` the axis is already the x
///    axis, which lies in the xz plane, and this step is the identity;
/// 3. `Ry(β)` with `cos β = d`, `sin β = −a`: rotate about y onto the z axis;
/// 4. `Rz(angle)`: the rotation itself;
/// 5. `Ry(−β)`, 6. `Rx(−α)`: undo steps 3 and 2;
/// 7. `T(p0)`: undo the translation.
///
/// Steps 2, 3, 5 and 6 take their sines and cosines straight from the axis
/// components, so no angle is computed (nor any NaN at `d = 0`); step 4 is
/// [`atomic::rotation_z`], the lecture's R_OZ.
///
/// # Errors
/// As [`rotation_about_line`].
///
/// ```
/// use gimbal::transform::axis_angle::seven_steps;
/// use glam::Vec3;
///
/// let steps = seven_steps(Vec3::new(1.0, 1.0, 0.0), 0.3, Vec3::ZERO).unwrap();
/// assert_eq!(steps.steps[0].name, "translate p0 to the origin");
/// // After steps 1 to 3 the axis points along +z.
/// let axis = steps.partial(3).transform_vector3(Vec3::new(1.0, 1.0, 0.0).normalize());
/// assert!(axis.abs_diff_eq(Vec3::Z, 1e-6));
/// ```
pub fn seven_steps(axis: Vec3, angle: f32, through: Vec3) -> Result<SevenSteps, TransformError> {
    let u = unit("rotation axis", axis)?;
    if !angle.is_finite() {
        return Err(TransformError::NotFinite { what: "rotation angle" });
    }
    let p0 = finite_point(through)?;
    let d = (u.y * u.y + u.z * u.z).sqrt();
    // (cos α, sin α): the yz projection (b, c) turned onto +z. At d = 0 the
    // axis is ±x, already in the xz plane: α = 0.
    let (cos_alpha, sin_alpha) = if d > 0.0 { (u.z / d, u.y / d) } else { (1.0, 0.0) };
    // (cos β, sin β): (a, 0, d) turned onto +z about y.
    let (cos_beta, sin_beta) = (d, -u.x);
    let rx = rotation_x_from(cos_alpha, sin_alpha);
    let ry = rotation_y_from(cos_beta, sin_beta);
    let step = |name, matrix| Step { name, matrix };
    Ok(SevenSteps {
        steps: [
            step("translate p0 to the origin", atomic::translation(-p0)),
            step("rotate about x into the xz plane", linear(rx)),
            step("rotate about y onto the z axis", linear(ry)),
            step("rotate about z by the angle", atomic::rotation_z(angle)),
            step("undo the rotation about y", linear(ry.transpose())),
            step("undo the rotation about x", linear(rx.transpose())),
            step("translate the origin back to p0", atomic::translation(p0)),
        ],
    })
}

/// Checks the point an axis passes through.
fn finite_point(p: Vec3) -> Result<Vec3, TransformError> {
    if p.is_finite() { Ok(p) } else { Err(TransformError::NotFinite { what: "point on the rotation axis" }) }
}

/// The lecture's R_OX with its cosine and sine given.
fn rotation_x_from(c: f32, s: f32) -> Mat3 {
    mat3_from_rows([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
}

/// The lecture's R_OY with its cosine and sine given.
fn rotation_y_from(c: f32, s: f32) -> Mat3 {
    mat3_from_rows([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
}

/// A rotation in the general 4×4 form: `L` only.
fn linear(l: Mat3) -> Mat4 {
    GeneralForm::from_linear(l).to_matrix()
}

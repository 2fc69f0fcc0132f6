//! Quaternions, as the lecture builds and uses them.
//!
//! Storage is `[x, y, z, w]` with `w` the scalar part (the lecture's
//! `q = (r, v) = [v_x v_y v_z r]`). A unit quaternion is a rotation; a
//! vector is rotated by `v ↦ q v q⁻¹`, and `p * q` is the Grassmann product,
//! which rotates by `q` first and then by `p` (erratum 6).
//!
//! Which operations need a unit quaternion: [`Quaternion::to_mat3`] and
//! [`Quaternion::to_mat4`] use the lecture's formula, which is a rotation
//! only for unit `q` (scale `q` by `k` and the matrix is no longer
//! orthogonal); [`Quaternion::rotate`] divides by `|q|²` so any non-zero `q`
//! rotates; the interpolations ([`lerp`], [`nlerp`], [`slerp`]) reject
//! inputs that are not unit within [`UNIT_TOLERANCE`].

use std::ops::{Mul, Neg};

use glam::{Mat3, Mat4, Vec3};

use super::general::{GeneralForm, mat3_from_rows};
use super::{TransformError, trig, unit};

/// How far from 1 a norm may be for the quaternion to count as unit.
///
/// Quaternions built here from axis and angle are unit to a few ulps; the
/// product of a hundred of them is still well within this.
pub const UNIT_TOLERANCE: f32 = 1e-4;

/// How far from orthonormal (largest entry of `MᵀM − I`) a matrix may be for
/// [`Quaternion::from_mat3`] to accept it as a rotation.
pub const ROTATION_TOLERANCE: f32 = 1e-4;

/// Below this `sin θ` (θ half the angle between the rotations) [`slerp`]
/// falls back to [`nlerp`]: the two differ there by `O(θ³) ≈ 1e-10`, far
/// below `f32` resolution, while `sin(tθ)/sin θ` would divide rounding noise.
pub const SLERP_NLERP_THRESHOLD: f32 = 1e-3;

/// A quaternion `x i + y j + z k + w`, `w` the scalar part.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quaternion {
    /// The i component of the vector part.
    pub x: f32,
    /// The j component of the vector part.
    pub y: f32,
    /// The k component of the vector part.
    pub z: f32,
    /// The scalar part.
    pub w: f32,
}

impl Quaternion {
    /// The identity rotation `0i + 0j + 0k + 1`.
    pub const IDENTITY: Quaternion = Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 };

    /// A quaternion from its components, scalar last. No check: any values.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// assert_eq!(Quaternion::new(0.0, 0.0, 0.0, 1.0), Quaternion::IDENTITY);
    /// ```
    pub const fn new(x: f32, y: f32, z: f32, w: f32) -> Self {
        Quaternion { x, y, z, w }
    }

    /// The vector part `(x, y, z)`.
    pub fn vector(self) -> Vec3 {
        Vec3::new(self.x, self.y, self.z)
    }

    /// A quaternion from scalar `r` and vector part `v`, the lecture's `(r, v)`.
    pub fn from_scalar_vector(r: f32, v: Vec3) -> Self {
        Quaternion::new(v.x, v.y, v.z, r)
    }

    /// The rotation by `angle` radians about `axis`: the lecture's
    /// `AxisToQuaternion`, `(sin(φ/2) u, cos(φ/2))` with `u` the normalized axis.
    ///
    /// # Errors
    /// [`TransformError::ZeroVector`] for a zero axis,
    /// [`TransformError::NotFinite`] for a NaN or infinite axis or angle.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// use glam::Vec3;
    ///
    /// let q = Quaternion::from_axis_angle(Vec3::new(0.0, 3.0, 0.0), 1.0).unwrap();
    /// assert_eq!(q, Quaternion::from_rotation_y(1.0));
    /// assert!(Quaternion::from_axis_angle(Vec3::ZERO, 1.0).is_err());
    /// ```
    pub fn from_axis_angle(axis: Vec3, angle: f32) -> Result<Self, TransformError> {
        let u = unit("rotation axis", axis)?;
        if !angle.is_finite() {
            return Err(TransformError::NotFinite { what: "rotation angle" });
        }
        let (s, c) = trig::sin_cos(angle * 0.5);
        Ok(Quaternion::new(s * u.x, s * u.y, s * u.z, c))
    }

    /// Rotation about x, the lecture's special case: `(sin(φ/2), 0, 0, cos(φ/2))`.
    /// A non-finite angle gives a non-finite quaternion.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// let q = Quaternion::from_rotation_x(std::f32::consts::PI);
    /// assert!((q.x - 1.0).abs() < 1e-7 && q.w.abs() < 1e-7);
    /// ```
    pub fn from_rotation_x(angle: f32) -> Self {
        let (s, c) = trig::sin_cos(angle * 0.5);
        Quaternion::new(s, 0.0, 0.0, c)
    }

    /// Rotation about y: `(0, sin(φ/2), 0, cos(φ/2))`. A non-finite angle
    /// gives a non-finite quaternion.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// assert_eq!(Quaternion::from_rotation_y(0.0), Quaternion::IDENTITY);
    /// ```
    pub fn from_rotation_y(angle: f32) -> Self {
        let (s, c) = trig::sin_cos(angle * 0.5);
        Quaternion::new(0.0, s, 0.0, c)
    }

    /// Rotation about z: `(0, 0, sin(φ/2), cos(φ/2))`. A non-finite angle
    /// gives a non-finite quaternion.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// assert_eq!(Quaternion::from_rotation_z(0.0), Quaternion::IDENTITY);
    /// ```
    pub fn from_rotation_z(angle: f32) -> Self {
        let (s, c) = trig::sin_cos(angle * 0.5);
        Quaternion::new(0.0, 0.0, s, c)
    }

    /// The 4D dot product `p · q`; for unit quaternions the cosine of half
    /// the angle between the rotations (up to sign).
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// assert_eq!(Quaternion::IDENTITY.dot(Quaternion::IDENTITY), 1.0);
    /// ```
    pub fn dot(self, other: Quaternion) -> f32 {
        self.x * other.x + self.y * other.y + self.z * other.z + self.w * other.w
    }

    /// The norm `|q| = √(r² + vx² + vy² + vz²)`.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// assert_eq!(Quaternion::new(0.0, 3.0, 0.0, 4.0).norm(), 5.0);
    /// ```
    pub fn norm(self) -> f32 {
        self.dot(self).sqrt()
    }

    /// `q / |q|`, the lecture's `normalize(q)`.
    ///
    /// Any non-zero finite quaternion normalizes: when `|q|²` would
    /// underflow or overflow `f32` (components beyond about `1e±19`), `q` is
    /// first divided by its largest component.
    ///
    /// # Errors
    /// [`TransformError::ZeroQuaternion`] for the zero quaternion,
    /// [`TransformError::NotFinite`] for NaN or infinite components.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// let q = Quaternion::new(0.0, 3.0, 0.0, 4.0).normalize().unwrap();
    /// assert_eq!(q, Quaternion::new(0.0, 0.6, 0.0, 0.8));
    /// let tiny = Quaternion::new(0.0, 3e-30, 0.0, 4e-30).normalize().unwrap();
    /// assert!((tiny.y - 0.6).abs() < 1e-7 && (tiny.w - 0.8).abs() < 1e-7);
    /// assert!(Quaternion::new(0.0, 0.0, 0.0, 0.0).normalize().is_err());
    /// ```
    pub fn normalize(self) -> Result<Self, TransformError> {
        let largest = self.largest_component()?;
        // Why: with the largest component ±1 the squared norm lies in 1..=4.
        let base = if self.dot(self).is_normal() { self } else { self.divided(largest) };
        Ok(base.divided(base.norm()))
    }

    /// The conjugate `q̄ = (r, −v)`.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// assert_eq!(Quaternion::new(1.0, 2.0, 3.0, 4.0).conjugate(), Quaternion::new(-1.0, -2.0, -3.0, 4.0));
    /// ```
    pub fn conjugate(self) -> Self {
        Quaternion::new(-self.x, -self.y, -self.z, self.w)
    }

    /// The inverse `q⁻¹ = q̄ / |q|²`, so that `q q⁻¹ = 1`. For a unit
    /// quaternion it equals the conjugate (up to rounding).
    ///
    /// # Errors
    /// [`TransformError::ZeroQuaternion`] for the zero quaternion,
    /// [`TransformError::NotFinite`] for NaN or infinite components,
    /// [`TransformError::OutOfDomain`] when the inverse does not fit in
    /// `f32` (norm below about `1e-38` or above about `3e38`).
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// let q = Quaternion::new(0.0, 0.0, 0.0, 2.0);
    /// assert_eq!(q.inverse().unwrap(), Quaternion::new(0.0, 0.0, 0.0, 0.5));
    /// ```
    pub fn inverse(self) -> Result<Self, TransformError> {
        let largest = self.largest_component()?;
        let squared_norm = self.dot(self);
        if squared_norm.is_normal() {
            return Ok(self.conjugate().scaled(1.0 / squared_norm));
        }
        // |q|² under- or overflows: q⁻¹ = (q̄/|q|)/|q| with |q| computed
        // from q divided by its largest component.
        let norm = largest * self.divided(largest).norm();
        let inverse = self.normalize()?.conjugate().divided(norm);
        if norm.is_finite() && inverse.is_finite() {
            Ok(inverse)
        } else {
            Err(TransformError::OutOfDomain(format!(
                "the quaternion's norm {norm:e} is out of range: its inverse does not fit in f32"
            )))
        }
    }

    /// Rotates `v`, computed literally as the lecture writes it:
    /// `v' = q v_q q⁻¹` with `v_q = (0, v)`, keeping the vector part.
    ///
    /// Because `q⁻¹ = q̄/|q|²`, any non-zero `q` rotates without scaling
    /// (`kq` and `q` rotate alike). A quaternion without an inverse (zero,
    /// or see [`Quaternion::inverse`]) gives NaN components;
    /// [`Quaternion::try_rotate`] reports why instead.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// use glam::Vec3;
    /// let q = Quaternion::from_rotation_z(std::f32::consts::FRAC_PI_2);
    /// assert!(q.rotate(Vec3::X).abs_diff_eq(Vec3::Y, 1e-6));
    /// ```
    pub fn rotate(self, v: Vec3) -> Vec3 {
        match self.inverse() {
            Ok(inverse) => (self * Quaternion::from_scalar_vector(0.0, v) * inverse).vector(),
            Err(_) => Vec3::NAN,
        }
    }

    /// [`Quaternion::rotate`], with an error instead of NaN for a quaternion
    /// that has no inverse.
    ///
    /// # Errors
    /// As [`Quaternion::inverse`], and [`TransformError::NotFinite`] for a
    /// non-finite `v`.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// use glam::Vec3;
    /// assert!(Quaternion::new(0.0, 0.0, 0.0, 0.0).try_rotate(Vec3::X).is_err());
    /// ```
    pub fn try_rotate(self, v: Vec3) -> Result<Vec3, TransformError> {
        if !v.is_finite() {
            return Err(TransformError::NotFinite { what: "vector to rotate" });
        }
        let inverse = self.inverse()?;
        Ok((self * Quaternion::from_scalar_vector(0.0, v) * inverse).vector())
    }

    /// The rotation matrix (column vectors, erratum 2):
    ///
    /// ```text
    /// ┌ 1−2y²−2z²  2xy−2zw    2xz+2yw   ┐
    /// │ 2xy+2zw    1−2x²−2z²  2yz−2xw   │
    /// └ 2xz−2yw    2yz+2xw    1−2x²−2y² ┘
    /// ```
    ///
    /// the transpose of the lecture's row-vector matrix. `q` must be unit
    /// for this to be a rotation.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// use glam::Vec3;
    /// let q = Quaternion::from_rotation_x(0.4);
    /// assert!(q.to_mat3().abs_diff_eq(glam::Mat3::from_rotation_x(0.4), 1e-6));
    /// ```
    pub fn to_mat3(self) -> Mat3 {
        let Quaternion { x, y, z, w } = self;
        mat3_from_rows([
            [1.0 - 2.0 * y * y - 2.0 * z * z, 2.0 * x * y - 2.0 * z * w, 2.0 * x * z + 2.0 * y * w],
            [2.0 * x * y + 2.0 * z * w, 1.0 - 2.0 * x * x - 2.0 * z * z, 2.0 * y * z - 2.0 * x * w],
            [2.0 * x * z - 2.0 * y * w, 2.0 * y * z + 2.0 * x * w, 1.0 - 2.0 * x * x - 2.0 * y * y],
        ])
    }

    /// [`Quaternion::to_mat3`] in the general 4×4 form (`L` block, `T = 0`,
    /// `P = 0`, `O = 1`).
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// assert_eq!(Quaternion::IDENTITY.to_mat4(), glam::Mat4::IDENTITY);
    /// ```
    pub fn to_mat4(self) -> Mat4 {
        GeneralForm::from_linear(self.to_mat3()).to_matrix()
    }

    /// The unit quaternion of a rotation matrix, by Shepperd's method.
    ///
    /// Of the four quantities `4w² − 1 = trace`, `4x² − 1 = 2m00 − trace`, …
    /// the largest is used for the square root, so the divisor is never
    /// below `1/2` and every rotation (including half turns, where the
    /// trace is −1) converts accurately. The result is normalized and its
    /// sign chosen so that `w ≥ 0`.
    ///
    /// # Errors
    /// [`TransformError::NotFinite`] for NaN or infinite entries;
    /// [`TransformError::OutOfDomain`] when `m` is not a rotation (not
    /// orthonormal within [`ROTATION_TOLERANCE`], or a reflection).
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// use glam::{Mat3, Vec3};
    /// let q = Quaternion::from_mat3(Mat3::from_rotation_y(std::f32::consts::PI)).unwrap();
    /// assert!((q.y.abs() - 1.0).abs() < 1e-6);
    /// assert!(Quaternion::from_mat3(Mat3::from_diagonal(Vec3::new(1.0, 1.0, -1.0))).is_err());
    /// ```
    pub fn from_mat3(m: Mat3) -> Result<Self, TransformError> {
        check_rotation(m)?;
        let e = |r: usize, c: usize| m.col(c)[r];
        let trace = e(0, 0) + e(1, 1) + e(2, 2);
        let candidates = [trace, e(0, 0), e(1, 1), e(2, 2)];
        let largest = (1..4).fold(0, |best, i| if candidates[i] > candidates[best] { i } else { best });
        let q = match largest {
            0 => {
                let w4 = 2.0 * (1.0 + trace).sqrt(); // 4w
                Quaternion::new(
                    (e(2, 1) - e(1, 2)) / w4,
                    (e(0, 2) - e(2, 0)) / w4,
                    (e(1, 0) - e(0, 1)) / w4,
                    w4 / 4.0,
                )
            }
            1 => {
                let x4 = 2.0 * (1.0 + e(0, 0) - e(1, 1) - e(2, 2)).sqrt(); // 4x
                Quaternion::new(
                    x4 / 4.0,
                    (e(0, 1) + e(1, 0)) / x4,
                    (e(0, 2) + e(2, 0)) / x4,
                    (e(2, 1) - e(1, 2)) / x4,
                )
            }
            2 => {
                let y4 = 2.0 * (1.0 - e(0, 0) + e(1, 1) - e(2, 2)).sqrt(); // 4y
                Quaternion::new(
                    (e(0, 1) + e(1, 0)) / y4,
                    y4 / 4.0,
                    (e(1, 2) + e(2, 1)) / y4,
                    (e(0, 2) - e(2, 0)) / y4,
                )
            }
            _ => {
                let z4 = 2.0 * (1.0 - e(0, 0) - e(1, 1) + e(2, 2)).sqrt(); // 4z
                Quaternion::new(
                    (e(0, 2) + e(2, 0)) / z4,
                    (e(1, 2) + e(2, 1)) / z4,
                    z4 / 4.0,
                    (e(1, 0) - e(0, 1)) / z4,
                )
            }
        };
        let q = q.normalize()?;
        Ok(if q.w < 0.0 { -q } else { q })
    }

    /// The composite of several rotations, the first in the slice applied
    /// first: for `[q1, q2, q3]` it is `q3 q2 q1` (the lecture's
    /// "Concatenation"). An empty slice gives the identity.
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// let (a, b) = (Quaternion::from_rotation_x(0.3), Quaternion::from_rotation_y(0.5));
    /// assert_eq!(Quaternion::concatenate(&[a, b]), b * a);
    /// ```
    pub fn concatenate(rotations: &[Quaternion]) -> Quaternion {
        rotations.iter().fold(Quaternion::IDENTITY, |composed, &q| q * composed)
    }

    /// The equivalent glam quaternion (same components).
    pub fn to_glam(self) -> glam::Quat {
        glam::Quat::from_xyzw(self.x, self.y, self.z, self.w)
    }

    /// A quaternion from glam's (same components).
    ///
    /// ```
    /// use gimbal::transform::quaternion::Quaternion;
    /// let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(Quaternion::from_glam(q.to_glam()), q);
    /// ```
    pub fn from_glam(q: glam::Quat) -> Self {
        Quaternion::new(q.x, q.y, q.z, q.w)
    }

    /// Every component multiplied by `k`.
    fn scaled(self, k: f32) -> Self {
        Quaternion::new(self.x * k, self.y * k, self.z * k, self.w * k)
    }

    /// `(1 − t) self + t other`, component by component.
    fn mix(self, other: Quaternion, t: f32) -> Self {
        let s = 1.0 - t;
        Quaternion::new(
            s * self.x + t * other.x,
            s * self.y + t * other.y,
            s * self.z + t * other.z,
            s * self.w + t * other.w,
        )
    }

    /// Every component divided by `k`.
    fn divided(self, k: f32) -> Self {
        Quaternion::new(self.x / k, self.y / k, self.z / k, self.w / k)
    }

    /// True when no component is NaN or infinite.
    fn is_finite(self) -> bool {
        [self.x, self.y, self.z, self.w].iter().all(|c| c.is_finite())
    }

    /// The largest absolute component, or why `q` cannot be divided by.
    fn largest_component(self) -> Result<f32, TransformError> {
        if !self.is_finite() {
            return Err(TransformError::NotFinite { what: "quaternion" });
        }
        let largest = [self.x, self.y, self.z, self.w].iter().fold(0.0f32, |m, c| m.max(c.abs()));
        if largest == 0.0 {
            return Err(TransformError::ZeroQuaternion);
        }
        Ok(largest)
    }

    /// The quaternion itself if it is unit within [`UNIT_TOLERANCE`].
    fn checked_unit(self) -> Result<Self, TransformError> {
        let largest = self.largest_component()?;
        let norm = largest * self.divided(largest).norm();
        if (norm - 1.0).abs() > UNIT_TOLERANCE {
            return Err(TransformError::NonUnitQuaternion { norm });
        }
        Ok(self)
    }
}

impl Default for Quaternion {
    /// The identity rotation.
    fn default() -> Self {
        Quaternion::IDENTITY
    }
}

impl Mul for Quaternion {
    type Output = Quaternion;

    /// The Grassmann product
    /// `(r1, v1)(r2, v2) = (r1 r2 − v1·v2, r1 v2 + r2 v1 + v1 × v2)`:
    /// the rotation `rhs` followed by `self` (erratum 6).
    fn mul(self, rhs: Quaternion) -> Quaternion {
        let (r1, v1) = (self.w, self.vector());
        let (r2, v2) = (rhs.w, rhs.vector());
        Quaternion::from_scalar_vector(r1 * r2 - v1.dot(v2), r1 * v2 + r2 * v1 + v1.cross(v2))
    }
}

impl Neg for Quaternion {
    type Output = Quaternion;

    /// `−q`, every component negated: the same rotation as `q`.
    fn neg(self) -> Quaternion {
        self.scaled(-1.0)
    }
}

impl From<glam::Quat> for Quaternion {
    fn from(q: glam::Quat) -> Self {
        Quaternion::from_glam(q)
    }
}

impl From<Quaternion> for glam::Quat {
    fn from(q: Quaternion) -> Self {
        q.to_glam()
    }
}

/// The lecture's LERP: `((1−t)p + tq) / |(1−t)p + tq|`, exactly as the slide
/// defines it (no shortest-arc flip, so for `p · q < 0` it takes the long
/// way round; [`nlerp`] does not).
///
/// # Errors
/// [`TransformError::NonUnitQuaternion`] if `p` or `q` is not unit,
/// [`TransformError::NotFinite`] for a non-finite `t`,
/// [`TransformError::ZeroQuaternion`] when the chord passes through zero
/// (`q = −p` at `t = ½`), where the slide's formula has no value.
///
/// ```
/// use gimbal::transform::quaternion::{lerp, Quaternion};
/// let (p, q) = (Quaternion::IDENTITY, Quaternion::from_rotation_z(1.0));
/// assert_eq!(lerp(p, q, 0.0).unwrap(), p);
/// ```
pub fn lerp(p: Quaternion, q: Quaternion, t: f32) -> Result<Quaternion, TransformError> {
    let (p, q, t) = check_interpolation(p, q, t)?;
    p.mix(q, t).normalize()
}

/// Normalized LERP along the shorter arc: [`lerp`] after negating `q` when
/// `p · q < 0` (`q` and `−q` are the same rotation). Never passes through
/// zero for unit inputs.
///
/// # Errors
/// As [`lerp`], except that the chord never passes through zero.
///
/// ```
/// use gimbal::transform::quaternion::{nlerp, Quaternion};
/// let (p, q) = (Quaternion::IDENTITY, Quaternion::from_rotation_z(1.0));
/// let half = nlerp(p, -q, 0.5).unwrap();
/// assert!((half.to_mat3() - Quaternion::from_rotation_z(0.5).to_mat3()).abs_diff_eq(glam::Mat3::ZERO, 1e-6));
/// ```
pub fn nlerp(p: Quaternion, q: Quaternion, t: f32) -> Result<Quaternion, TransformError> {
    let (p, q, t) = check_interpolation(p, q, t)?;
    let q = if p.dot(q) < 0.0 { -q } else { q };
    p.mix(q, t).normalize()
}

/// The lecture's SLERP, `sin((1−t)θ)/sin θ · p + sin(tθ)/sin θ · q`, with
/// erratum 4's two guards: `q` is negated when `p · q < 0` (shortest arc),
/// and below `sin θ <` [`SLERP_NLERP_THRESHOLD`] it falls back to [`nlerp`].
///
/// θ, the angle between `p` and `q` on the unit sphere (half the rotation
/// angle between them), is computed as `2 atan2(|q − p|, |q + p|)`, which
/// unlike `acos(p · q)` is accurate for nearby rotations too. `t` outside
/// `0..=1` extrapolates along the same arc.
///
/// # Errors
/// As [`lerp`] (the chord case cannot occur).
///
/// ```
/// use gimbal::transform::quaternion::{slerp, Quaternion};
/// let (p, q) = (Quaternion::IDENTITY, Quaternion::from_rotation_y(2.0));
/// let half = slerp(p, q, 0.5).unwrap();
/// let expected = Quaternion::from_rotation_y(1.0);
/// assert!((half.dot(expected) - 1.0).abs() < 1e-6);
/// ```
pub fn slerp(p: Quaternion, q: Quaternion, t: f32) -> Result<Quaternion, TransformError> {
    let (p, q, t) = check_interpolation(p, q, t)?;
    let q = if p.dot(q) < 0.0 { -q } else { q };
    let difference = Quaternion::new(q.x - p.x, q.y - p.y, q.z - p.z, q.w - p.w).norm();
    let sum = Quaternion::new(q.x + p.x, q.y + p.y, q.z + p.z, q.w + p.w).norm();
    let theta = 2.0 * trig::atan2(difference, sum);
    let sin_theta = trig::sin(theta);
    if sin_theta < SLERP_NLERP_THRESHOLD {
        return p.mix(q, t).normalize();
    }
    let t_p = trig::sin((1.0 - t) * theta) / sin_theta;
    let t_q = trig::sin(t * theta) / sin_theta;
    Ok(Quaternion::new(
        t_p * p.x + t_q * q.x,
        t_p * p.y + t_q * q.y,
        t_p * p.z + t_q * q.z,
        t_p * p.w + t_q * q.w,
    ))
}

/// The angle, radians in `0..=π`, of the rotation that takes `p` to `q`
/// (the rotation `q p⁻¹`). `q` and `−q` give the same angle.
///
/// Computed as `2 atan2(|v|, |r|)` of `q p⁻¹ = (r, v)`, accurate for small
/// angles too; `p` and `q` need not be unit. For a zero `p` or `q` the
/// result is NaN.
///
/// ```
/// use gimbal::transform::quaternion::{angle_between, Quaternion};
/// let a = angle_between(Quaternion::from_rotation_x(0.25), Quaternion::from_rotation_x(1.0));
/// assert!((a - 0.75).abs() < 1e-6);
/// ```
pub fn angle_between(p: Quaternion, q: Quaternion) -> f32 {
    let relative = q * p.conjugate().scaled(1.0 / p.dot(p));
    2.0 * trig::atan2(relative.vector().length(), relative.w.abs())
}

/// Checks the arguments every interpolation shares.
fn check_interpolation(
    p: Quaternion,
    q: Quaternion,
    t: f32,
) -> Result<(Quaternion, Quaternion, f32), TransformError> {
    if !t.is_finite() {
        return Err(TransformError::NotFinite { what: "interpolation parameter t" });
    }
    Ok((p.checked_unit()?, q.checked_unit()?, t))
}

/// Checks that `m` is a rotation: finite, orthonormal within
/// [`ROTATION_TOLERANCE`] and with determinant +1 (not a reflection).
///
/// # Errors
/// [`TransformError::NotFinite`] or [`TransformError::OutOfDomain`] saying
/// how far from a rotation `m` is.
///
/// ```
/// use gimbal::transform::quaternion::check_rotation;
/// use glam::Mat3;
/// assert!(check_rotation(Mat3::from_rotation_z(1.0)).is_ok());
/// assert!(check_rotation(Mat3::from_diagonal(glam::Vec3::splat(2.0))).is_err());
/// ```
pub fn check_rotation(m: Mat3) -> Result<(), TransformError> {
    if !m.is_finite() {
        return Err(TransformError::NotFinite { what: "rotation matrix" });
    }
    let error =
        (m.transpose() * m - Mat3::IDENTITY).to_cols_array().iter().fold(0.0f32, |e, v| e.max(v.abs()));
    if error > ROTATION_TOLERANCE {
        return Err(TransformError::OutOfDomain(format!(
            "the matrix is not a rotation: its columns are not orthonormal (MᵀM differs from I by {error}, tolerance {ROTATION_TOLERANCE})"
        )));
    }
    if m.determinant() < 0.0 {
        return Err(TransformError::OutOfDomain(
            "the matrix is not a rotation: its determinant is −1 (a reflection)".to_string(),
        ));
    }
    Ok(())
}

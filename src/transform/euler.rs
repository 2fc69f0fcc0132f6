//! Euler angles: all twelve sequences, extrinsic and intrinsic, and back.
//!
//! Lecture, "Rotations – 3D case: Euler angles": three elemental rotations
//! about coordinate axes (R_OX, R_OY, R_OZ) reach any orientation. Twelve
//! sequences exist: six proper Euler (`zxz`, `xyx`, `yzy`, `zyz`, `xzx`,
//! `yxy`, first axis repeated) and six Tait–Bryan (`xyz`, `yzx`, `zxy`,
//! `xzy`, `zyx`, `yxz`, three distinct axes).
//!
//! # Meaning of `Euler { order, axes, angles }`
//!
//! `angles[0]` is the angle about the order's first letter, `angles[1]`
//! about the second, `angles[2]` about the third. With column vectors:
//!
//! | axes | `zyx a b c` means | read as |
//! |---|---|---|
//! | [`RotationAxes::Extrinsic`] (default) | `Rx(c) · Ry(b) · Rz(a)` | about the fixed z first, then fixed y, then fixed x |
//! | [`RotationAxes::Intrinsic`] | `Rz(a) · Ry(b) · Rx(c)` | about z, then the moved y′, then the twice-moved x″ |
//!
//! so intrinsic `abc` equals extrinsic `cba` with the angles reversed. This
//! is the `euler ORDER A1 A2 A3 [extrinsic|intrinsic]` op of `gimbal matrix`,
//! and agrees with glam's `EulerRot::ZYX` (intrinsic) and `EulerRot::ZYXEx`
//! (extrinsic).
//!
//! # Back from a matrix
//!
//! [`Euler::from_matrix`] decomposes any rotation for every order and axes
//! with one formulation (after Shoemake, "Euler angle conversion", Graphics
//! Gems IV): the axes are relabelled so the order reads `xyz` or `xyx`,
//! where a single closed form applies; an odd relabelling (a reflection)
//! flips the sign of every angle. Extrinsic orders reduce to intrinsic ones
//! by the reversal identity. Gimbal lock is detected and reported as a
//! [`GimbalLock`] value.

use std::f32::consts::PI;
use std::fmt;
use std::str::FromStr;

use glam::{Mat3, Mat4};

pub use super::Axis;
use super::general::GeneralForm;
use super::quaternion::check_rotation;
use super::{TransformError, atomic, trig};

/// How close to gimbal lock a matrix must be for [`Euler::from_matrix`] to
/// report it: `|cos(middle)|` (Tait–Bryan) or `|sin(middle)|` (proper),
/// measured from the matrix, at most this. That is within about 0.0006° of
/// ±90° (Tait–Bryan) or of 0°/180° (proper).
///
/// Why this value: an exact lock built in `f32` (e.g. `radians(90)`) leaves
/// rounding of about `1e-7` there (at most `1.5e-7` measured over all 24
/// order/axes choices), so it is detected with a margin above fiftyfold. In lock the returned angles rebuild the matrix to within twice
/// this tolerance (the outer axes are then at most that far from parallel);
/// outside it the general formulas are accurate.
pub const GIMBAL_LOCK_TOLERANCE: f32 = 1e-5;

/// The elemental rotation by `angle` radians about `axis`: the lecture's
/// R_OX, R_OY or R_OZ, as [`atomic::rotation_about`] builds it (3×3 block),
/// so `euler xyz a 0 0` and `rotate-x a` give the same bits.
///
/// ```
/// use gimbal::transform::euler::{elemental_rotation, Axis};
/// use glam::Vec3;
/// let m = elemental_rotation(Axis::Z, std::f32::consts::FRAC_PI_2);
/// assert!((m * Vec3::X).abs_diff_eq(Vec3::Y, 1e-6));
/// ```
pub fn elemental_rotation(axis: Axis, angle: f32) -> Mat3 {
    Mat3::from_mat4(atomic::rotation_about(axis, angle))
}

/// 0, 1 or 2 for x, y, z.
fn axis_index(axis: Axis) -> usize {
    match axis {
        Axis::X => 0,
        Axis::Y => 1,
        Axis::Z => 2,
    }
}

/// The axis's letter, lowercase.
fn axis_letter(axis: Axis) -> char {
    match axis {
        Axis::X => 'x',
        Axis::Y => 'y',
        Axis::Z => 'z',
    }
}

/// One of the twelve Euler sequences, named by its axes in the order their
/// angles are given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Order {
    /// Tait–Bryan x, y, z.
    Xyz,
    /// Tait–Bryan x, z, y.
    Xzy,
    /// Tait–Bryan y, x, z.
    Yxz,
    /// Tait–Bryan y, z, x.
    Yzx,
    /// Tait–Bryan z, x, y.
    Zxy,
    /// Tait–Bryan z, y, x.
    Zyx,
    /// Proper Euler x, y, x.
    Xyx,
    /// Proper Euler x, z, x.
    Xzx,
    /// Proper Euler y, x, y.
    Yxy,
    /// Proper Euler y, z, y.
    Yzy,
    /// Proper Euler z, x, z.
    Zxz,
    /// Proper Euler z, y, z.
    Zyz,
}

impl Order {
    /// All twelve orders: the six Tait–Bryan, then the six proper.
    pub const ALL: [Order; 12] = [
        Order::Xyz,
        Order::Xzy,
        Order::Yxz,
        Order::Yzx,
        Order::Zxy,
        Order::Zyx,
        Order::Xyx,
        Order::Xzx,
        Order::Yxy,
        Order::Yzy,
        Order::Zxz,
        Order::Zyz,
    ];

    /// The three axes, `axes()[n]` being the axis of `angles[n]`.
    ///
    /// ```
    /// use gimbal::transform::euler::{Axis, Order};
    /// assert_eq!(Order::Zyx.axes(), [Axis::Z, Axis::Y, Axis::X]);
    /// ```
    pub fn axes(self) -> [Axis; 3] {
        use Axis::{X, Y, Z};
        match self {
            Order::Xyz => [X, Y, Z],
            Order::Xzy => [X, Z, Y],
            Order::Yxz => [Y, X, Z],
            Order::Yzx => [Y, Z, X],
            Order::Zxy => [Z, X, Y],
            Order::Zyx => [Z, Y, X],
            Order::Xyx => [X, Y, X],
            Order::Xzx => [X, Z, X],
            Order::Yxy => [Y, X, Y],
            Order::Yzy => [Y, Z, Y],
            Order::Zxz => [Z, X, Z],
            Order::Zyz => [Z, Y, Z],
        }
    }

    /// True for the proper Euler sequences (first axis repeated), false for
    /// Tait–Bryan.
    ///
    /// ```
    /// use gimbal::transform::euler::Order;
    /// assert!(Order::Zxz.is_proper() && !Order::Zyx.is_proper());
    /// ```
    pub fn is_proper(self) -> bool {
        let [first, _, last] = self.axes();
        first == last
    }

    /// The order with its axes reversed (`zyx` ↔ `xyz`; proper orders map to
    /// themselves).
    pub fn reversed(self) -> Order {
        let [a, b, c] = self.axes();
        Order::from_axes([c, b, a]).unwrap_or(self)
    }

    /// The order with these axes, if it is one of the twelve.
    fn from_axes(axes: [Axis; 3]) -> Option<Order> {
        Order::ALL.into_iter().find(|order| order.axes() == axes)
    }
}

impl fmt::Display for Order {
    /// Lowercase, as in op strings: `zyx`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = self.axes();
        write!(f, "{}{}{}", axis_letter(a), axis_letter(b), axis_letter(c))
    }
}

impl FromStr for Order {
    type Err = TransformError;

    /// Parses `xyz`, `zxz`, … (ASCII case ignored).
    ///
    /// ```
    /// use gimbal::transform::euler::Order;
    /// assert_eq!("zyx".parse::<Order>().unwrap(), Order::Zyx);
    /// let message = "xxy".parse::<Order>().unwrap_err().to_string();
    /// assert!(message.contains("xyz, xzy"));
    /// ```
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        Order::ALL.into_iter().find(|order| order.to_string().eq_ignore_ascii_case(text)).ok_or_else(|| {
            let valid: Vec<String> = Order::ALL.iter().map(Order::to_string).collect();
            TransformError::OutOfDomain(format!(
                "unknown Euler order `{text}`: expected one of {}",
                valid.join(", ")
            ))
        })
    }
}

/// Whether the axes stay fixed or move with the body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum RotationAxes {
    /// Rotations about the fixed world axes (the default).
    #[default]
    Extrinsic,
    /// Rotations about the body's axes, which move with each rotation.
    Intrinsic,
}

impl fmt::Display for RotationAxes {
    /// `extrinsic` or `intrinsic`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            RotationAxes::Extrinsic => "extrinsic",
            RotationAxes::Intrinsic => "intrinsic",
        })
    }
}

impl FromStr for RotationAxes {
    type Err = TransformError;

    /// Parses `extrinsic` or `intrinsic` (ASCII case ignored).
    ///
    /// ```
    /// use gimbal::transform::euler::RotationAxes;
    /// assert_eq!("intrinsic".parse::<RotationAxes>().unwrap(), RotationAxes::Intrinsic);
    /// assert!("fixed".parse::<RotationAxes>().is_err());
    /// ```
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        [RotationAxes::Extrinsic, RotationAxes::Intrinsic]
            .into_iter()
            .find(|axes| axes.to_string().eq_ignore_ascii_case(text))
            .ok_or_else(|| {
                TransformError::OutOfDomain(format!(
                    "unknown Euler axes `{text}`: expected `extrinsic` or `intrinsic`"
                ))
            })
    }
}

/// Three Euler angles (radians) with their order and axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Euler {
    /// The sequence of axes.
    pub order: Order,
    /// Fixed or moving axes.
    pub axes: RotationAxes,
    /// `angles[n]` is the angle about `order.axes()[n]`, radians.
    pub angles: [f32; 3],
}

impl Euler {
    /// Euler angles, checked to be finite.
    ///
    /// # Errors
    /// [`TransformError::NotFinite`] if an angle is NaN or infinite.
    ///
    /// ```
    /// use gimbal::transform::euler::{Euler, RotationAxes, Order};
    /// let e = Euler::new(Order::Zyx, RotationAxes::Extrinsic, [0.1, 0.2, 0.3]).unwrap();
    /// assert_eq!(e.angles[0], 0.1);
    /// assert!(Euler::new(Order::Zyx, RotationAxes::Extrinsic, [f32::NAN, 0.0, 0.0]).is_err());
    /// ```
    pub fn new(order: Order, axes: RotationAxes, angles: [f32; 3]) -> Result<Self, TransformError> {
        if !angles.iter().all(|a| a.is_finite()) {
            return Err(TransformError::NotFinite { what: "Euler angle" });
        }
        Ok(Euler { order, axes, angles })
    }

    /// The rotation matrix (3×3): extrinsic `R3(c) · R2(b) · R1(a)`,
    /// intrinsic `R1(a) · R2(b) · R3(c)`, with `R1`, `R2`, `R3` the
    /// elemental rotations about the order's first, second and third axis.
    ///
    /// Non-finite angles (possible only by writing the fields directly;
    /// [`Euler::new`] rejects them) give a non-finite matrix.
    ///
    /// ```
    /// use gimbal::transform::euler::{elemental_rotation as r, Axis, Euler, RotationAxes, Order};
    /// let (a, b, c) = (0.1, 0.2, 0.3);
    /// let e = Euler::new(Order::Zyx, RotationAxes::Extrinsic, [a, b, c]).unwrap();
    /// let expected = r(Axis::X, c) * r(Axis::Y, b) * r(Axis::Z, a);
    /// assert_eq!(e.to_mat3(), expected);
    /// ```
    pub fn to_mat3(&self) -> Mat3 {
        let [r1, r2, r3] = self.elementals();
        match self.axes {
            RotationAxes::Extrinsic => r3 * r2 * r1,
            RotationAxes::Intrinsic => r1 * r2 * r3,
        }
    }

    /// [`Euler::to_mat3`] in the general 4×4 form (`L` block only).
    ///
    /// ```
    /// use gimbal::transform::euler::{Euler, RotationAxes, Order};
    /// let e = Euler::new(Order::Xyz, RotationAxes::Intrinsic, [0.0; 3]).unwrap();
    /// assert_eq!(e.to_matrix(), glam::Mat4::IDENTITY);
    /// ```
    pub fn to_matrix(&self) -> Mat4 {
        GeneralForm::from_linear(self.to_mat3()).to_matrix()
    }

    /// The same rotation as Euler angles of another order and axes
    /// (through the matrix).
    ///
    /// # Errors
    /// As [`Euler::from_matrix`] (only for non-finite angles).
    pub fn convert(&self, order: Order, axes: RotationAxes) -> Result<Decomposition, TransformError> {
        Euler::from_matrix(self.to_mat3(), order, axes)
    }

    /// Decomposes the rotation `m` into angles of `order` and `axes`.
    ///
    /// Ranges: the first and third angle in `(−π, π]`; the middle one in
    /// `[−π/2, π/2]` for Tait–Bryan orders and `[0, π]` for proper orders.
    ///
    /// Gimbal lock, when the middle angle is within
    /// [`GIMBAL_LOCK_TOLERANCE`] of ±90° (Tait–Bryan) or of 0°/180° (proper):
    /// the first and third rotations are about one and the same axis, so
    /// only their sum (or difference) is determined. By convention the angle
    /// of the rotation applied first to a point is set to 0 (`angles[2]`
    /// intrinsic, `angles[0]` extrinsic: the rightmost matrix factor) and the
    /// other one carries the combined rotation; the returned
    /// [`Decomposition::gimbal_lock`] says which, and the angles still
    /// rebuild `m`.
    ///
    /// # Errors
    /// [`TransformError::NotFinite`] for NaN or infinite entries,
    /// [`TransformError::OutOfDomain`] if `m` is not a rotation (see
    /// [`check_rotation`]).
    ///
    /// ```
    /// use gimbal::transform::euler::{Euler, RotationAxes, Order};
    /// use std::f32::consts::FRAC_PI_2;
    ///
    /// // Pitch straight up: yaw and roll turn about the same axis.
    /// let locked = Euler::new(Order::Zyx, RotationAxes::Intrinsic, [0.3, FRAC_PI_2, 0.2]).unwrap();
    /// let d = Euler::from_matrix(locked.to_mat3(), Order::Zyx, RotationAxes::Intrinsic).unwrap();
    /// let lock = d.gimbal_lock.unwrap();
    /// assert_eq!(lock.lost_angle, 2);
    /// assert_eq!(d.euler.angles[2], 0.0);
    /// assert!(d.euler.to_mat3().abs_diff_eq(locked.to_mat3(), 1e-5));
    ///
    /// let free = Euler::new(Order::Zyx, RotationAxes::Intrinsic, [0.3, 0.4, 0.2]).unwrap();
    /// let d = Euler::from_matrix(free.to_mat3(), Order::Zyx, RotationAxes::Intrinsic).unwrap();
    /// assert!(d.gimbal_lock.is_none());
    /// assert!((d.euler.angles[1] - 0.4).abs() < 1e-6);
    /// ```
    pub fn from_matrix(m: Mat3, order: Order, axes: RotationAxes) -> Result<Decomposition, TransformError> {
        check_rotation(m)?;
        // Extrinsic `abc` (R3·R2·R1) is intrinsic `cba` with the angles reversed.
        let intrinsic_axes = match axes {
            RotationAxes::Intrinsic => order.axes(),
            RotationAxes::Extrinsic => order.reversed().axes(),
        };
        let (intrinsic_angles, lock) = decompose_intrinsic(m, intrinsic_axes);
        let angles = match axes {
            RotationAxes::Intrinsic => intrinsic_angles,
            RotationAxes::Extrinsic => {
                let [a, b, c] = intrinsic_angles;
                [c, b, a]
            }
        };
        let euler = Euler { order, axes, angles };
        let gimbal_lock = lock.map(|sign| GimbalLock::describe(axes, angles, sign));
        Ok(Decomposition { euler, gimbal_lock })
    }

    /// The three elemental rotations, in the order of `angles`.
    fn elementals(&self) -> [Mat3; 3] {
        let axes = self.order.axes();
        [0, 1, 2].map(|n| elemental_rotation(axes[n], self.angles[n]))
    }
}

/// Yaw, pitch and roll for gimbal's +Y-up world, in radians.
///
/// The aerospace convention is intrinsic z-y′-x″ in a frame with z pointing
/// down and x forward. gimbal's world has +Y up and looks down −Z, so the
/// same three motions are about other axes:
///
/// * yaw, the heading: about the vertical +Y (positive turns −Z towards −X,
///   counter-clockwise seen from above);
/// * pitch: about the moved +X, the right-hand axis (positive lifts the −Z
///   view direction towards +Y, nose up);
/// * roll: about the twice-moved +Z, the line of sight (positive lifts the
///   right side, +X towards +Y).
///
/// That is intrinsic `yxz`: `Ry(yaw) · Rx(pitch) · Rz(roll)` (glam's
/// `EulerRot::YXZ`, the usual camera convention). Gimbal lock is at pitch
/// ±90°, looking straight up or down, where yaw and roll coincide. The op
/// vocabulary's `euler zyx a b c intrinsic` is unaffected: it stays
/// `Rz(a) · Ry(b) · Rx(c)`.
///
/// # Errors
/// [`TransformError::NotFinite`] if an angle is NaN or infinite.
///
/// ```
/// use gimbal::transform::euler::{elemental_rotation as r, yaw_pitch_roll, Axis};
/// let e = yaw_pitch_roll(0.5, 0.25, 0.125).unwrap();
/// let expected = r(Axis::Y, 0.5) * r(Axis::X, 0.25) * r(Axis::Z, 0.125);
/// assert_eq!(e.to_mat3(), expected);
/// ```
pub fn yaw_pitch_roll(yaw: f32, pitch: f32, roll: f32) -> Result<Euler, TransformError> {
    Euler::new(Order::Yxz, RotationAxes::Intrinsic, [yaw, pitch, roll])
}

/// Euler angles recovered from a matrix, with the gimbal lock if there was one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decomposition {
    /// Angles that rebuild the matrix.
    pub euler: Euler,
    /// `Some` when the middle angle is at a lock and one angle was chosen by
    /// convention.
    pub gimbal_lock: Option<GimbalLock>,
}

/// What was lost at gimbal lock, and what was chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GimbalLock {
    /// Index into `angles` of the angle set to 0 by convention (2 for
    /// intrinsic orders, 0 for extrinsic: the rotation applied first).
    pub lost_angle: usize,
    /// The middle angle, radians: near ±π/2 (Tait–Bryan) or 0 or π (proper).
    pub middle_angle: f32,
    /// The combined rotation, radians, now carried by the other outer angle:
    /// `first + third` or `first − third` of any angles giving the matrix
    /// (which of the two, `convention` says; intrinsic numbering).
    pub sum_or_difference: f32,
    /// The convention, in words.
    pub convention: &'static str,
}

impl GimbalLock {
    /// The report for locked `angles`; `sign` is +1 when the two outer axes
    /// coincide with the same direction (only the sum is determined), −1
    /// when opposite (only the difference).
    fn describe(axes: RotationAxes, angles: [f32; 3], sign: f32) -> GimbalLock {
        let (lost_angle, kept, convention) = match (axes, sign > 0.0) {
            (RotationAxes::Intrinsic, true) => {
                (2, 0, "angles[2] set to 0; angles[0] carries the sum angles[0] + angles[2]")
            }
            (RotationAxes::Intrinsic, false) => {
                (2, 0, "angles[2] set to 0; angles[0] carries the difference angles[0] − angles[2]")
            }
            (RotationAxes::Extrinsic, true) => {
                (0, 2, "angles[0] set to 0; angles[2] carries the sum angles[2] + angles[0]")
            }
            (RotationAxes::Extrinsic, false) => {
                (0, 2, "angles[0] set to 0; angles[2] carries the difference angles[2] − angles[0]")
            }
        };
        GimbalLock { lost_angle, middle_angle: angles[1], sum_or_difference: angles[kept], convention }
    }
}

/// Decomposes `m = R_i(a) · R_j(b) · R_k(c)` for the intrinsic `axes`
/// `[i, j, k]`. Returns the angles, and at gimbal lock `Some(sign)` with
/// `R_j(b) e_k = sign · e_i`.
fn decompose_intrinsic(m: Mat3, axes: [Axis; 3]) -> ([f32; 3], Option<f32>) {
    let (i, j) = (axis_index(axes[0]), axis_index(axes[1]));
    let proper = axes[0] == axes[2];
    let third = 3 - i - j;
    // Relabel the axes (i, j, third) as (x, y, z): m' = P m Pᵀ with
    // m'[r][c] = m[perm[r]][perm[c]]. An odd relabelling is a reflection,
    // which turns every rotation angle into its negative.
    let perm = [i, j, third];
    let sign = if j == (i + 1) % 3 { 1.0 } else { -1.0 };
    let e = |r: usize, c: usize| m.col(perm[c])[perm[r]];
    let (a, b, c, degeneracy) = if proper { decompose_xyx(e) } else { decompose_xyz(e) };
    let mut angles = [sign * a, sign * b, sign * c];
    if proper && sign < 0.0 {
        // (a, b, c) and (a + π, −b, c + π) are the same rotation; pick the
        // one with the middle angle in [0, π].
        angles = [wrap(angles[0] + PI), -angles[1], wrap(angles[2] + PI)];
    }
    if degeneracy > GIMBAL_LOCK_TOLERANCE {
        return (angles, None);
    }
    // Lock: R_j(b) R_k(c) = R_i(±c) R_j(b), so m = R_i(a ± c) R_j(b).
    // Set c = 0 and read a from m R_j(b)ᵀ, a rotation about axis i.
    let middle = elemental_rotation(axes[1], angles[1]);
    let about_i = m * middle.transpose();
    let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
    let first = trig::atan2(about_i.col(i1)[i2], about_i.col(i1)[i1]);
    let lock_sign = middle.col(axis_index(axes[2]))[i];
    ([first, angles[1], 0.0], Some(if lock_sign >= 0.0 { 1.0 } else { -1.0 }))
}

/// `m = Rx(a) Ry(b) Rz(c)` from its entries `e(row, col)`; also `|cos b|`.
///
/// Row 0 is `[cb cc, −cb sc, sb]`, column 2 is `[sb, −sa cb, ca cb]`.
fn decompose_xyz(e: impl Fn(usize, usize) -> f32) -> (f32, f32, f32, f32) {
    let cos_b = (e(0, 0) * e(0, 0) + e(0, 1) * e(0, 1)).sqrt();
    let b = trig::atan2(e(0, 2), cos_b);
    let a = trig::atan2(-e(1, 2), e(2, 2));
    let c = trig::atan2(-e(0, 1), e(0, 0));
    (a, b, c, cos_b)
}

/// `m = Rx(a) Ry(b) Rx(c)` from its entries `e(row, col)`; also `|sin b|`.
///
/// Row 0 is `[cb, sb sc, sb cc]`, column 0 is `[cb, sa sb, −ca sb]`.
fn decompose_xyx(e: impl Fn(usize, usize) -> f32) -> (f32, f32, f32, f32) {
    let sin_b = (e(0, 1) * e(0, 1) + e(0, 2) * e(0, 2)).sqrt();
    let b = trig::atan2(sin_b, e(0, 0));
    let a = trig::atan2(e(1, 0), -e(2, 0));
    let c = trig::atan2(e(0, 1), e(0, 2));
    (a, b, c, sin_b)
}

/// An angle in `[−2π, 2π]` brought into `(−π, π]`.
fn wrap(angle: f32) -> f32 {
    if angle > PI {
        angle - 2.0 * PI
    } else if angle <= -PI {
        angle + 2.0 * PI
    } else {
        angle
    }
}

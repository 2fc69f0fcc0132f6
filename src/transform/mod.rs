//! The lecture's transformations, each built in the general 4×4 form.
//!
//! Every matrix here is assembled by filling the blocks of the lecture's
//! general form (section "General form"),
//!
//! ```text
//! ┌ L L L T ┐   L  linear part (scaling, shearing, rotation, reflection)
//! │ L L L T │   T  translation
//! │ L L L T │   P  perspective row
//! └ P P P O ┘   O  the corner (erratum 5: a point comes out divided by O)
//! ```
//!
//! through [`general::GeneralForm`], and returned as a glam [`glam::Mat4`]
//! (a [`glam::Mat3`] for the 2D homogeneous forms of [`planar`]).
//!
//! Conventions: column vectors, `p' = M p`; ops listed `[A, B, C]` compose
//! to `M = C · B · A`; right-handed, +Y up, the camera looks down −Z; clip
//! depth 0..1; angles in radians. All sines and cosines go through [`trig`].
//!
//! | module | lecture section |
//! |---|---|
//! | [`atomic`] | Atomic transformation matrices; Rotations – 3D case |
//! | [`planar`] | Rotations – 2D case, and the 2D homogeneous forms |
//! | [`euler`], [`axis_angle`], [`quaternion`] | Euler angles, arbitrary axis, quaternions |
//! | [`general`] | General form |
//! | [`projection`] | the P row: perspective and orthographic projections |
//! | [`linear_map`] | Finding the matrix for a transformation (K M⁻¹) |
//! | [`basis`] | Transform from parent space to child space and back |
//! | [`orthonormal`] | General case for constructing coordinate system; look-at |
//! | [`op`] | the text vocabulary of `gimbal matrix` and scene files |
//!
//! # Bad arguments
//!
//! Constructors whose arguments have a domain (a nonzero normal, independent
//! vectors, `0 < near < far`, ...) return `Result<_, TransformError>` and
//! never hand out a NaN or infinite matrix. The total ones (translation,
//! scaling, shearing, the axis rotations, the 2D forms without a domain)
//! return the matrix directly: finite arguments give a finite matrix, and a
//! NaN argument shows up as NaN entries, so callers taking user input
//! validate it first, as [`op`] does for every op string.
//!
//! ```
//! use gimbal::transform::{atomic, general};
//! use glam::Vec3;
//!
//! // Scale by 2, then move 1 along x: M = T · S.
//! let m = atomic::translation(Vec3::X) * atomic::uniform_scaling(2.0);
//! let p = general::transform_point(&m, Vec3::new(1.0, 1.0, 1.0)).unwrap();
//! assert_eq!(p, Vec3::new(3.0, 2.0, 2.0));
//! ```

pub mod atomic;
pub mod axis_angle;
pub mod basis;
pub mod euler;
pub mod general;
pub mod linear_map;
pub mod op;
pub mod orthonormal;
pub mod planar;
pub mod projection;
pub mod quaternion;
pub mod trig;

/// A coordinate axis, for the rotations about OX, OY and OZ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis (OX).
    X,
    /// The y axis (OY).
    Y,
    /// The z axis (OZ).
    Z,
}

/// A transformation could not be built from its arguments.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TransformError {
    /// An argument was NaN or infinite.
    #[error("{what} must be finite")]
    NotFinite {
        /// Which argument.
        what: &'static str,
    },
    /// A rotation axis or plane normal of zero length.
    #[error("{what} has zero length")]
    ZeroVector {
        /// Which vector.
        what: &'static str,
    },
    /// A quaternion of zero norm.
    #[error("the quaternion is zero")]
    ZeroQuaternion,
    /// A quaternion that should be unit is not.
    #[error("the quaternion is not unit length (its norm is {norm})")]
    NonUnitQuaternion {
        /// Its norm.
        norm: f32,
    },
    /// Vectors that must be independent are not.
    #[error("{what} are linearly dependent")]
    Dependent {
        /// Which vectors.
        what: &'static str,
    },
    /// A matrix that must be inverted is singular.
    #[error("{what} is singular")]
    Singular {
        /// Which matrix.
        what: &'static str,
    },
    /// Arguments outside their domain (a zero-width frustum, near ≥ far, ...).
    #[error("{0}")]
    OutOfDomain(String),
    /// A point was sent to infinity: its homogeneous `w` came out zero.
    #[error("the point maps to infinity (w = {w} after the transform)")]
    PointAtInfinity {
        /// The `w` coordinate after the transform.
        w: f32,
    },
}

/// Fails with [`TransformError::NotFinite`] unless every value is finite.
pub(crate) fn ensure_finite(what: &'static str, values: &[f32]) -> Result<(), TransformError> {
    if values.iter().all(|v| v.is_finite()) { Ok(()) } else { Err(TransformError::NotFinite { what }) }
}

/// `v / |v|`, or [`TransformError::ZeroVector`] when `v` is zero and
/// [`TransformError::NotFinite`] for NaN/∞.
///
/// The vector is first divided by its largest |component| so that neither
/// huge (length overflows) nor tiny (length underflows) vectors lose their
/// direction: every nonzero finite vector has one.
pub(crate) fn unit(what: &'static str, v: glam::Vec3) -> Result<glam::Vec3, TransformError> {
    ensure_finite(what, &v.to_array())?;
    let largest = v.abs().max_element();
    if largest == 0.0 {
        return Err(TransformError::ZeroVector { what });
    }
    let scaled = v / largest; // largest |component| is now exactly 1
    Ok(scaled / scaled.length())
}

/// Passes `m` through unless an entry overflowed to ∞ or became NaN, so no
/// constructor ever hands out a non-finite matrix from finite arguments.
pub(crate) fn finite_matrix(what: &'static str, m: glam::Mat4) -> Result<glam::Mat4, TransformError> {
    ensure_finite(what, &m.to_cols_array())?;
    Ok(m)
}

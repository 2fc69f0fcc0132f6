//! The lecture's transformations, each built in the general 4×4 form.
//!
//! STUB (the transform helpers fill this in).

pub mod op;
pub mod trig;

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
}

//! The transform vocabulary shared by `gimbal matrix` and scene files.
//!
//! STUB: the transform helper replaces this file. Contract:
//! `Op: FromStr<Err = OpError>`, `Op::matrix(&self) -> Result<Mat4, TransformError>`,
//! `compose(&[Op]) -> Result<Mat4, TransformError>` (first op applied first).

use glam::Mat4;

use super::TransformError;

/// One parsed op string, such as `rotate-x 30deg`.
#[derive(Debug, Clone, PartialEq)]
pub enum Op {
    /// `translate X Y Z`.
    Translate(glam::Vec3),
}

/// An op string could not be parsed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("in `{op}`: {message}")]
pub struct OpError {
    /// The whole op string.
    pub op: String,
    /// What was wrong and what was expected.
    pub message: String,
}

impl std::str::FromStr for Op {
    type Err = OpError;
    fn from_str(text: &str) -> Result<Self, OpError> {
        Err(OpError { op: text.to_string(), message: "stub".into() })
    }
}

impl Op {
    /// The op's matrix.
    pub fn matrix(&self) -> Result<Mat4, TransformError> {
        match self {
            Op::Translate(t) => Ok(Mat4::from_translation(*t)),
        }
    }
}

/// Composes ops in the order listed: `[A, B, C]` gives `C · B · A`.
pub fn compose(ops: &[Op]) -> Result<Mat4, TransformError> {
    ops.iter().try_fold(Mat4::IDENTITY, |m, op| Ok(op.matrix()? * m))
}

//! Decimal text to `f32`, with errors in the user's terms.
//!
//! Rust's float parser accepts `nan` and `inf`, and turns a finite decimal
//! too large for `f32` (`1e308`) into infinity. Both are refused, and told
//! apart: the first is "not a finite number", the second "out of range for f32".

/// Why a text is not a usable `f32`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum NumberProblem {
    /// Not a number at all.
    #[error("not a number")]
    NotANumber,
    /// `nan`, `inf` or `infinity`, spelled out.
    #[error("not a finite number")]
    NotFinite,
    /// A finite decimal beyond `f32`'s range.
    #[error("out of range for f32 (at most ±3.4e38)")]
    OutOfRange,
}

/// Parses a finite `f32`.
///
/// ```
/// use gimbal::number::{NumberProblem, parse_f32};
/// assert_eq!(parse_f32("-2.5"), Ok(-2.5));
/// assert_eq!(parse_f32("1e308"), Err(NumberProblem::OutOfRange));
/// assert_eq!(parse_f32("-1e39"), Err(NumberProblem::OutOfRange));
/// assert_eq!(parse_f32("inf"), Err(NumberProblem::NotFinite));
/// assert_eq!(parse_f32("NaN"), Err(NumberProblem::NotFinite));
/// assert_eq!(parse_f32("x"), Err(NumberProblem::NotANumber));
/// ```
pub fn parse_f32(text: &str) -> Result<f32, NumberProblem> {
    let value: f32 = text.trim().parse().map_err(|_| NumberProblem::NotANumber)?;
    if value.is_finite() { Ok(value) } else { Err(non_finite_problem(text)) }
}

/// Why `text`, which parsed to a non-finite value, did so: spelled as
/// infinity or NaN, or a decimal too large for `f32`.
pub fn non_finite_problem(text: &str) -> NumberProblem {
    let lower = text.to_ascii_lowercase();
    if lower.contains("inf") || lower.contains("nan") {
        NumberProblem::NotFinite
    } else {
        NumberProblem::OutOfRange
    }
}

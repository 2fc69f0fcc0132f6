//! Frame ranges for `--range START..END`: a half-open range of frame indices,
//! numbered as in the whole sequence, so a render farm can split an animation.

use std::ops::Range;

/// A `--range` value could not be parsed or does not fit the animation.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RangeError {
    /// Not `START..END` with two whole numbers.
    #[error("expected a frame range as START..END (END excluded), e.g. 0..24, got `{0}`")]
    Syntax(String),
    /// END is not after START.
    #[error("the frame range {start}..{end} is empty: END must be greater than START")]
    Empty {
        /// First frame.
        start: u32,
        /// One past the last frame.
        end: u32,
    },
    /// END is beyond the animation.
    #[error(
        "the frame range {start}..{end} goes past the last frame: the scene has {count} frame(s), 0..{count}"
    )]
    OutOfRange {
        /// First frame.
        start: u32,
        /// One past the last frame.
        end: u32,
        /// Frames in the scene.
        count: u32,
    },
}

/// Parses `START..END` (END excluded, as Rust ranges): `"10..20"` is frames 10 to 19.
///
/// ```
/// use gimbal::scene::parse_range;
/// assert_eq!(parse_range("10..20"), Ok(10..20));
/// assert!(parse_range("20..10").is_err());
/// assert!(parse_range("10-20").is_err());
/// ```
pub fn parse_range(text: &str) -> Result<Range<u32>, RangeError> {
    let syntax = || RangeError::Syntax(text.to_string());
    let (start, end) = text.split_once("..").ok_or_else(syntax)?;
    let number = |s: &str| -> Result<u32, RangeError> {
        if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit()) {
            return Err(syntax());
        }
        s.parse().map_err(|_| syntax())
    };
    let (start, end) = (number(start)?, number(end)?);
    if end <= start {
        return Err(RangeError::Empty { start, end });
    }
    Ok(start..end)
}

/// Checks that `range` lies within `0..count`.
///
/// ```
/// use gimbal::scene::check_range;
/// assert!(check_range(&(0..24), 24).is_ok());
/// assert!(check_range(&(0..25), 24).is_err());
/// ```
pub fn check_range(range: &Range<u32>, count: u32) -> Result<(), RangeError> {
    if range.end > count {
        return Err(RangeError::OutOfRange { start: range.start, end: range.end, count });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_every_malformed_range() {
        for bad in
            ["", "..", "1..", "..2", "a..b", "-1..3", "1...3", "1..2..3", "+1..2", " 1..2", "99999999999..1"]
        {
            assert!(parse_range(bad).is_err(), "{bad:?}");
        }
        assert_eq!(parse_range("0..1"), Ok(0..1));
        assert_eq!(parse_range("3..3"), Err(RangeError::Empty { start: 3, end: 3 }));
    }
}

//! Values with units in scene files: angles say `deg` or `rad`.

use crate::transform::trig;

/// Parses an angle such as `40deg`, `-90 deg`, `1.5rad`; the unit is required.
///
/// ```
/// let a = gimbal::scene::units::parse_angle("180deg").unwrap();
/// assert_eq!(a, std::f32::consts::PI);
/// assert!(gimbal::scene::units::parse_angle("180").is_err());
/// ```
pub fn parse_angle(text: &str) -> Result<f32, String> {
    let trimmed = text.trim();
    let (number, to_radians): (&str, fn(f32) -> f32) = if let Some(n) = trimmed.strip_suffix("deg") {
        (n, trig::radians)
    } else if let Some(n) = trimmed.strip_suffix("rad") {
        (n, |r| r)
    } else {
        return Err(format!("expected an angle with a unit, as `30deg` or `0.5rad`, got `{text}`"));
    };
    let value: f32 = number
        .trim()
        .parse()
        .map_err(|_| format!("expected an angle with a unit, as `30deg` or `0.5rad`, got `{text}`"))?;
    if !value.is_finite() {
        return Err(format!("the angle `{text}` must be finite"));
    }
    Ok(to_radians(value))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_are_required_and_honoured() {
        assert_eq!(parse_angle("90deg"), Ok(std::f32::consts::FRAC_PI_2));
        assert_eq!(parse_angle(" -2 rad "), Ok(-2.0));
        for bad in ["90", "deg", "nandeg", "infrad", "1e40rad", "ninety deg"] {
            assert!(parse_angle(bad).is_err(), "{bad}");
        }
    }
}

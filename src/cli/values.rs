//! Parsers for the command line's value syntax: `X,Y,Z`, `WxH`, colors. Enums
//! parse through their own `FromStr` ([`gimbal::keyword`]), as scene files do.
//!
//! Every parser names what it expected, so clap's message reads
//! `invalid value '1,2' for '--eye <X,Y,Z>': expected three numbers X,Y,Z`.

use glam::Vec3;

use gimbal::color::LinearRgba;
use gimbal::number::{NumberProblem, parse_f32};
use gimbal::raster::Background;

/// `X,Y,Z`: three finite numbers separated by commas (negative values welcome).
pub fn vec3(text: &str) -> Result<Vec3, String> {
    let numbers: Vec<&str> = text.split(',').map(str::trim).collect();
    let [x, y, z] = numbers[..] else {
        return Err(format!("expected three numbers X,Y,Z, got `{text}`"));
    };
    Ok(Vec3::new(number(x)?, number(y)?, number(z)?))
}

/// A finite number (Rust's parser alone would accept `nan` and `inf`).
pub fn number(text: &str) -> Result<f32, String> {
    match parse_f32(text) {
        Ok(value) => Ok(value),
        Err(NumberProblem::OutOfRange) => Err(format!("`{text}` is out of range for f32 (at most ±3.4e38)")),
        Err(_) => Err(format!("expected a finite number, got `{text}`")),
    }
}

/// A vertical field of view in degrees, strictly between 0 and 180 (as a scene's `fov`).
pub fn fov(text: &str) -> Result<f32, String> {
    match number(text)? {
        degrees if degrees > 0.0 && degrees < 180.0 => Ok(degrees),
        _ => Err(format!("expected degrees between 0 and 180 (exclusive), got `{text}`")),
    }
}

/// `X,Y,Z` that is not the zero vector (a direction).
pub fn direction(text: &str) -> Result<Vec3, String> {
    let v = vec3(text)?;
    if v == Vec3::ZERO {
        return Err(format!("a direction must not be zero, got `{text}`"));
    }
    if !v.length_squared().is_finite() {
        return Err(format!("the direction `{text}` is too long to normalize in f32"));
    }
    Ok(v)
}

/// A positive finite number.
pub fn positive(text: &str) -> Result<f32, String> {
    match number(text)? {
        value if value > 0.0 => Ok(value),
        _ => Err(format!("expected a positive number, got `{text}`")),
    }
}

/// `WxH`, each side 1..=16384.
pub fn size(text: &str) -> Result<(u32, u32), String> {
    let bad = || format!("expected a size WIDTHxHEIGHT such as 960x540, each side 1..=16384, got `{text}`");
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let side = |s: &str| s.trim().parse::<u32>().ok().filter(|v| (1..=16384).contains(v));
    Ok((side(w).ok_or_else(bad)?, side(h).ok_or_else(bad)?))
}

/// The most worker threads `--threads` may ask for: far past any machine's
/// useful parallelism, well below what exhausts the system's thread limit.
pub const MAX_THREADS: usize = 256;

/// A thread count, 1..=[`MAX_THREADS`].
pub fn threads(text: &str) -> Result<usize, String> {
    let bad = || format!("expected a thread count from 1 to {MAX_THREADS}, got `{text}`");
    match text.trim().parse::<u64>() {
        Ok(count) if (1..=MAX_THREADS as u64).contains(&count) => Ok(count as usize),
        _ => Err(bad()),
    }
}

/// `#rrggbb` or `#rrggbbaa`.
pub fn color(text: &str) -> Result<LinearRgba, String> {
    LinearRgba::parse_hex(text).map_err(|e| e.to_string())
}

/// `transparent` or a color.
pub fn background(text: &str) -> Result<Background, String> {
    if text.eq_ignore_ascii_case("transparent") {
        return Ok(Background::Transparent);
    }
    color(text).map(Background::Color).map_err(|_| format!("expected `transparent` or #rrggbb, got `{text}`"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vectors_take_negative_values_and_refuse_nan() {
        assert_eq!(vec3("-3,1,2.5"), Ok(Vec3::new(-3.0, 1.0, 2.5)));
        assert!(vec3("1,2").is_err());
        assert!(vec3("1,2,3,4").is_err());
        assert!(vec3("nan,0,0").unwrap_err().contains("finite"));
        assert!(vec3("inf,0,0").is_err());
    }

    #[test]
    fn sizes_are_bounded() {
        assert_eq!(size("960x540"), Ok((960, 540)));
        assert!(size("0x10").is_err());
        assert!(size("20000x10").is_err());
        assert!(size("10").is_err());
        assert!(size("-5x5").is_err());
    }
}

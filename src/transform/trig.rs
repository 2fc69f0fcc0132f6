//! Trigonometry through `libm`, so every platform computes the same bits.
//!
//! Goldens depend on this: the platform C library's `sinf` may differ in the
//! last bit between machines, `libm`'s does not.

/// Sine, radians.
#[inline]
pub fn sin(x: f32) -> f32 {
    libm::sinf(x)
}

/// Cosine, radians.
#[inline]
pub fn cos(x: f32) -> f32 {
    libm::cosf(x)
}

/// Sine and cosine together.
#[inline]
pub fn sin_cos(x: f32) -> (f32, f32) {
    libm::sincosf(x)
}

/// Tangent, radians.
#[inline]
pub fn tan(x: f32) -> f32 {
    libm::tanf(x)
}

/// Arc cosine; the input is clamped to −1..=1 so rounding never yields NaN.
#[inline]
pub fn acos(x: f32) -> f32 {
    libm::acosf(x.clamp(-1.0, 1.0))
}

/// Four-quadrant arc tangent of `y / x`.
#[inline]
pub fn atan2(y: f32, x: f32) -> f32 {
    libm::atan2f(y, x)
}

/// Degrees to radians.
#[inline]
pub const fn radians(degrees: f32) -> f32 {
    degrees * (std::f32::consts::PI / 180.0)
}

/// Radians to degrees.
#[inline]
pub fn degrees(radians: f32) -> f32 {
    radians * (180.0 / std::f32::consts::PI)
}

//! Why an overlay could not be drawn.

/// Why an overlay could not be drawn. Nothing is drawn when one is returned.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OverlayError {
    /// The projection matrix holds a NaN or an infinity.
    #[error("the projection matrix must be finite, got {matrix}")]
    NonFiniteMatrix {
        /// The matrix, as glam prints it.
        matrix: String,
    },
    /// The viewport has a side of 0 or beyond the rasterizer's maximum.
    #[error("the viewport is {width}×{height} pixels: each side must be 1..={max}")]
    BadViewport {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
        /// The largest side accepted.
        max: u32,
    },
    /// The depth buffer and the image differ in size.
    #[error("the depth buffer is {depth_width}×{depth_height} but the image is {width}×{height}")]
    DepthSizeMismatch {
        /// Depth buffer width.
        depth_width: u32,
        /// Depth buffer height.
        depth_height: u32,
        /// Image width.
        width: u32,
        /// Image height.
        height: u32,
    },
    /// The depth buffer's `depth` vector does not hold `width × height` values.
    #[error("the depth buffer holds {len} values, expected {expected} ({width}×{height})")]
    DepthLength {
        /// Values held.
        len: usize,
        /// `width × height`.
        expected: usize,
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// Hidden lines were asked to be removed or dashed but no depth buffer was given.
    #[error(
        "hidden lines can only be {mode} with a depth buffer; pass the frame's depth or use HiddenLines::Shown"
    )]
    DepthRequired {
        /// `removed` or `dashed`.
        mode: &'static str,
    },
    /// A line width that is not a finite positive number.
    #[error("line width must be finite and > 0, got {width}")]
    BadWidth {
        /// The width given.
        width: f32,
    },
    /// A color component or alpha that is NaN.
    #[error("line color must not be NaN, got rgb {rgb:?} alpha {alpha}")]
    BadColor {
        /// Linear RGB given.
        rgb: [f32; 3],
        /// Alpha given.
        alpha: f32,
    },
    /// A crease angle outside 0..=π radians.
    #[error("crease angle must be within 0..=π radians, got {angle}")]
    BadCreaseAngle {
        /// The angle given, radians.
        angle: f32,
    },
    /// A point, vector or length of a figure primitive is not usable.
    #[error("{what} must be {expected}, got {got}")]
    BadPrimitive {
        /// Which value, e.g. `arrow start`.
        what: &'static str,
        /// What was expected, e.g. `finite`.
        expected: &'static str,
        /// The value, formatted.
        got: String,
    },
}

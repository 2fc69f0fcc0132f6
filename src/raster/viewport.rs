//! The viewport: clip space → NDC → pixel coordinates, and the fixed-point snap.
//!
//! NDC x in −1..1 maps to 0..width, NDC y in −1..1 maps to height..0 (row 0 is the
//! top), so pixel `(x, y)` has its centre at `(x + 0.5, y + 0.5)`. Depth is NDC z,
//! 0 at the near plane and 1 at the far plane. The rasterizer snaps pixel
//! coordinates to [`SUBPIXEL_BITS`] fractional bits after this float transform;
//! the overlay uses the same float transform unsnapped, so lines land where the
//! triangles are.

use glam::{Mat4, Vec3, Vec4};

use super::RenderError;

/// Fractional bits of the fixed-point screen coordinates.
pub const SUBPIXEL_BITS: u32 = 8;
/// One pixel in fixed-point units.
pub const SUBPIXEL_ONE: i32 = 1 << SUBPIXEL_BITS;
/// The largest accepted image side.
pub const MAX_SIDE: u32 = 16384;
/// Pixels of guard band on each side of the image. Geometry beyond it is clipped
/// in clip space, so fixed-point coordinates stay within ±(MAX_SIDE + GUARD_BAND_PX)·256,
/// well inside i32, and edge-function products inside i64.
pub const GUARD_BAND_PX: f32 = 8192.0;

/// A point on screen: pixel coordinates (x right, y down) and NDC depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScreenPoint {
    /// Pixel x; pixel column `i` spans `i..i + 1`.
    pub x: f32,
    /// Pixel y from the top; pixel row `j` spans `j..j + 1`.
    pub y: f32,
    /// NDC depth, 0 near, 1 far (what [`super::DepthBuffer`] stores).
    pub depth: f32,
}

/// The mapping from clip space to pixels for one image size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    width: u32,
    height: u32,
    half_width: f32,
    half_height: f32,
}

impl Viewport {
    /// A viewport of `width × height` pixels; each side must be 1..=[`MAX_SIDE`].
    ///
    /// ```
    /// use gimbal::raster::Viewport;
    /// let viewport = Viewport::new(200, 100).unwrap();
    /// // NDC (0, 0) is the image centre, NDC (-1, 1) its top-left corner.
    /// let centre = viewport.clip_to_screen(glam::Vec4::new(0.0, 0.0, 0.5, 1.0)).unwrap();
    /// assert_eq!((centre.x, centre.y, centre.depth), (100.0, 50.0, 0.5));
    /// let corner = viewport.clip_to_screen(glam::Vec4::new(-2.0, 2.0, 0.0, 2.0)).unwrap();
    /// assert_eq!((corner.x, corner.y), (0.0, 0.0));
    /// assert!(Viewport::new(0, 10).is_err());
    /// ```
    pub fn new(width: u32, height: u32) -> Result<Self, RenderError> {
        if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
            return Err(RenderError::BadSize { width, height, max: MAX_SIDE });
        }
        Ok(Self { width, height, half_width: width as f32 * 0.5, half_height: height as f32 * 0.5 })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Divides by w and maps to pixels. `None` when `w ≤ 0` or a coordinate is not
    /// finite (the point is behind the camera or the matrices are broken); the point
    /// is not clipped against the near/far planes, check `depth` for that.
    pub fn clip_to_screen(&self, clip: Vec4) -> Option<ScreenPoint> {
        if clip.w <= 0.0 || !clip.is_finite() {
            return None;
        }
        let (x, y, depth) = self.divide_and_map(clip);
        Some(ScreenPoint { x, y, depth })
    }

    /// Projects a world-space point through `view_projection` (projection · view),
    /// exactly as the rasterizer projects vertices.
    ///
    /// ```
    /// use glam::{Mat4, Vec3};
    /// use gimbal::raster::Viewport;
    /// let viewport = Viewport::new(64, 64).unwrap();
    /// let projection = glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0);
    /// let p = viewport.project(projection, Vec3::new(0.5, 0.5, -5.0)).unwrap();
    /// assert_eq!((p.x, p.y, p.depth), (48.0, 16.0, 0.5));
    /// ```
    pub fn project(&self, view_projection: Mat4, world: Vec3) -> Option<ScreenPoint> {
        self.clip_to_screen(view_projection * world.extend(1.0))
    }

    /// The float part of the vertex transform, shared by every caller so the
    /// rasterizer and the overlay agree to the bit: NDC = clip / w, then
    /// x = (ndc.x · ½ + ½) · width, y = (½ − ndc.y · ½) · height.
    #[inline]
    pub(crate) fn divide_and_map(&self, clip: Vec4) -> (f32, f32, f32) {
        let inv_w = 1.0 / clip.w;
        let ndc_x = clip.x * inv_w;
        let ndc_y = clip.y * inv_w;
        let x = (ndc_x + 1.0) * self.half_width;
        let y = (1.0 - ndc_y) * self.half_height;
        (x, y, clip.z * inv_w)
    }

    /// Half the width and half the height in pixels, the factors of
    /// [`Viewport::divide_and_map`].
    #[inline]
    pub(crate) fn half_extents(&self) -> (f32, f32) {
        (self.half_width, self.half_height)
    }

    /// The guard-band half extents in clip units of w: a vertex is inside the guard
    /// band when `|x| ≤ gx·w` and `|y| ≤ gy·w`.
    pub(crate) fn guard_band(&self) -> (f32, f32) {
        (1.0 + GUARD_BAND_PX / self.half_width, 1.0 + GUARD_BAND_PX / self.half_height)
    }
}

/// Pixel coordinate to fixed point, rounded to the nearest 1/256 pixel.
/// Callers guarantee the guard band, so the value fits with room to spare.
#[inline]
pub(crate) fn snap(pixel: f32) -> i32 {
    // Round half away from zero, as `f32::round`, but exactly in f64 without the
    // `roundf` call: f32 → f64 and the scaling by 256 are exact, so is adding ½.
    let fixed = f64::from(pixel) * f64::from(SUBPIXEL_ONE);
    if fixed >= 0.0 { (fixed + 0.5) as i32 } else { -((0.5 - fixed) as i32) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snap_rounds_half_away_from_zero_like_f32_round() {
        for x in
            [0.0f32, 0.5 / 256.0, -0.5 / 256.0, 1.5 / 256.0, -2.5 / 256.0, 100.25, -7.001, 24576.0, -8192.0]
        {
            assert_eq!(snap(x), (x * 256.0).round() as i32, "{x}");
        }
        let mut x = -9000.0f32;
        while x < 25000.0 {
            assert_eq!(snap(x), (x * 256.0).round() as i32, "{x}");
            x += 0.123_456_7;
        }
        assert_eq!(snap(f32::NAN), 0);
    }
}

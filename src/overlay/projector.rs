//! From 3D points to pixmap coordinates: the matrix, the near-plane clip and the viewport.
//!
//! The divide and the viewport are the rasterizer's own
//! ([`Viewport::clip_to_screen`]): NDC x −1..1 → 0..width, y flipped so row 0
//! is the top, pixel `(x, y)` centred at `(x + 0.5, y + 0.5)`. Sharing it
//! makes lines land to the bit where the triangles' vertices do.

use glam::{Mat4, Vec3, Vec4};
use tiny_skia::Pixmap;

use super::clip::clip_segment;
use super::error::OverlayError;
use crate::raster::Viewport;

/// Projects 3D points with one matrix (to clip space, depth 0..1) onto a viewport.
///
/// # Guarantees
/// The matrix is finite and the viewport is a valid rasterizer viewport (1..=16384 a side).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projector {
    to_clip: Mat4,
    viewport: Viewport,
}

impl Projector {
    /// A projector for points in the space `to_clip` expects (world space for a
    /// view-projection, object space for a model-view-projection).
    ///
    /// ```
    /// use gimbal::overlay::Projector;
    /// use glam::{Mat4, Vec3};
    /// let p = Projector::new(Mat4::IDENTITY, 100, 50).unwrap();
    /// // NDC (0, 0) is the image centre; NDC (−1, 1) its top-left corner.
    /// assert_eq!(p.project_point(Vec3::new(0.0, 0.0, 0.5)), Some(Vec3::new(50.0, 25.0, 0.5)));
    /// assert_eq!(p.project_point(Vec3::new(-1.0, 1.0, 0.5)), Some(Vec3::new(0.0, 0.0, 0.5)));
    /// assert!(Projector::new(Mat4::IDENTITY, 0, 50).is_err());
    /// ```
    pub fn new(to_clip: Mat4, width: u32, height: u32) -> Result<Self, OverlayError> {
        if !to_clip.is_finite() {
            return Err(OverlayError::NonFiniteMatrix { matrix: format!("{to_clip}") });
        }
        let viewport = Viewport::new(width, height).map_err(|_| OverlayError::BadViewport {
            width,
            height,
            max: crate::raster::MAX_SIDE,
        })?;
        Ok(Self { to_clip, viewport })
    }

    /// A projector onto the whole of `pixmap`.
    pub fn for_pixmap(to_clip: Mat4, pixmap: &Pixmap) -> Result<Self, OverlayError> {
        Self::new(to_clip, pixmap.width(), pixmap.height())
    }

    /// Viewport width in pixels.
    pub fn width(&self) -> u32 {
        self.viewport.width()
    }

    /// Viewport height in pixels.
    pub fn height(&self) -> u32 {
        self.viewport.height()
    }

    /// The point in homogeneous clip space (`w = 1` in, no divide).
    pub fn to_clip(&self, point: Vec3) -> Vec4 {
        self.to_clip * point.extend(1.0)
    }

    /// Pixmap x, y and NDC depth of a point, or `None` when it lies outside the
    /// near/far planes or the guard band (where no divide is safe or useful).
    pub fn project_point(&self, point: Vec3) -> Option<Vec3> {
        let clip = self.to_clip(point);
        clip_segment(clip, clip, self.viewport.guard_band())?;
        self.clip_to_screen(clip)
    }

    /// The visible part of the segment `a`–`b` (clip space) as two screen points
    /// `(x, y, ndc_depth)`, clipped before the divide; `None` if nothing is left.
    pub(crate) fn project_clip_segment(&self, a: Vec4, b: Vec4) -> Option<(Vec3, Vec3)> {
        let (t_start, t_end) = clip_segment(a, b, self.viewport.guard_band())?;
        // Interpolating in clip space is exact: the segment is straight there.
        // Unclipped ends are kept bit for bit, so a caller can tell them apart.
        let at = |t: f32| a + (b - a) * t;
        let start = if t_start == 0.0 { a } else { at(t_start) };
        let end = if t_end == 1.0 { b } else { at(t_end) };
        Some((self.clip_to_screen(start)?, self.clip_to_screen(end)?))
    }

    /// The visible part of the 3D segment `a`–`b`, as [`Projector::project_clip_segment`].
    pub(crate) fn project_segment(&self, a: Vec3, b: Vec3) -> Option<(Vec3, Vec3)> {
        self.project_clip_segment(self.to_clip(a), self.to_clip(b))
    }

    /// The rasterizer's divide and viewport. Clipped points have `w ≥ MIN_W > 0`, so this is `Some` for them.
    fn clip_to_screen(&self, clip: Vec4) -> Option<Vec3> {
        self.viewport.clip_to_screen(clip).map(|p| Vec3::new(p.x, p.y, p.depth))
    }
}

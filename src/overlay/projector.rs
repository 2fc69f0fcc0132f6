//! From 3D points to pixmap coordinates: the matrix, the near-plane clip and the viewport.

use glam::{Mat4, Vec2, Vec3, Vec4};
use tiny_skia::Pixmap;

use super::clip::clip_segment;
use super::error::OverlayError;

/// Maps NDC x, y (−1..1, +y up) to pixmap coordinates, the rasterizer's viewport:
/// `screen_x = (ndc_x + 1) / 2 · width`, `screen_y = (1 − ndc_y) / 2 · height`.
///
/// Row 0 is the top; pixel `(x, y)` covers `x..x+1` and has its centre at `x + 0.5`.
///
/// ```
/// use gimbal::overlay::ndc_to_screen;
/// use glam::Vec2;
/// assert_eq!(ndc_to_screen(Vec2::new(-1.0, 1.0), 640, 480), Vec2::new(0.0, 0.0));
/// assert_eq!(ndc_to_screen(Vec2::new(0.0, 0.0), 640, 480), Vec2::new(320.0, 240.0));
/// assert_eq!(ndc_to_screen(Vec2::new(1.0, -1.0), 640, 480), Vec2::new(640.0, 480.0));
/// ```
pub fn ndc_to_screen(ndc: Vec2, width: u32, height: u32) -> Vec2 {
    Vec2::new((ndc.x + 1.0) * 0.5 * width as f32, (1.0 - ndc.y) * 0.5 * height as f32)
}

/// Projects 3D points with one matrix (to clip space, depth 0..1) onto a viewport.
///
/// # Guarantees
/// The matrix is finite and the viewport is at least 1×1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projector {
    to_clip: Mat4,
    width: u32,
    height: u32,
}

impl Projector {
    /// A projector for points in the space `to_clip` expects (world space for a
    /// view-projection, object space for a model-view-projection).
    ///
    /// ```
    /// use gimbal::overlay::Projector;
    /// let p = Projector::new(glam::Mat4::IDENTITY, 100, 50).unwrap();
    /// let screen = p.project_point(glam::Vec3::new(0.0, 0.0, 0.5)).unwrap();
    /// assert_eq!(screen, glam::Vec3::new(50.0, 25.0, 0.5));
    /// assert!(Projector::new(glam::Mat4::IDENTITY, 0, 50).is_err());
    /// ```
    pub fn new(to_clip: Mat4, width: u32, height: u32) -> Result<Self, OverlayError> {
        if !to_clip.is_finite() {
            return Err(OverlayError::NonFiniteMatrix { matrix: format!("{to_clip}") });
        }
        if width == 0 || height == 0 {
            return Err(OverlayError::EmptyViewport { width, height });
        }
        Ok(Self { to_clip, width, height })
    }

    /// A projector onto the whole of `pixmap`.
    pub fn for_pixmap(to_clip: Mat4, pixmap: &Pixmap) -> Result<Self, OverlayError> {
        Self::new(to_clip, pixmap.width(), pixmap.height())
    }

    /// Viewport width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Viewport height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The point in homogeneous clip space (`w = 1` in, no divide).
    pub fn to_clip(&self, point: Vec3) -> Vec4 {
        self.to_clip * point.extend(1.0)
    }

    /// Pixmap x, y and NDC depth of a point, or `None` when it lies outside the
    /// near/far planes or the guard band (where no divide is safe or useful).
    pub fn project_point(&self, point: Vec3) -> Option<Vec3> {
        let clip = self.to_clip(point);
        clip_segment(clip, clip).map(|_| self.clip_to_screen(clip))
    }

    /// The visible part of the segment `a`–`b` (clip space) as two screen points
    /// `(x, y, ndc_depth)`, clipped before the divide; `None` if nothing is left.
    pub(crate) fn project_clip_segment(&self, a: Vec4, b: Vec4) -> Option<(Vec3, Vec3)> {
        let (t_start, t_end) = clip_segment(a, b)?;
        // Interpolating in clip space is exact: the segment is straight there.
        // Unclipped ends are kept bit for bit, so a caller can tell them apart.
        let at = |t: f32| a + (b - a) * t;
        let start = if t_start == 0.0 { a } else { at(t_start) };
        let end = if t_end == 1.0 { b } else { at(t_end) };
        Some((self.clip_to_screen(start), self.clip_to_screen(end)))
    }

    /// The visible part of the 3D segment `a`–`b`, as [`Projector::project_clip_segment`].
    pub(crate) fn project_segment(&self, a: Vec3, b: Vec3) -> Option<(Vec3, Vec3)> {
        self.project_clip_segment(self.to_clip(a), self.to_clip(b))
    }

    /// Divide and viewport. Only called on clipped points, where `w ≥ MIN_W > 0`.
    fn clip_to_screen(&self, clip: Vec4) -> Vec3 {
        let ndc = clip.truncate() / clip.w;
        ndc_to_screen(ndc.truncate(), self.width, self.height).extend(ndc.z)
    }
}

//! Is a point of a line in front of the rendered surface? A depth-buffer lookup with bias.
//!
//! A line drawn on a surface has the same depth as the surface only at its own
//! position, but the buffer holds the depth at pixel centres (or the nearest of
//! the pixel's samples), up to about a pixel away. On a surface that tilts
//! towards the viewer away from the line (a valley crease, a silhouette's
//! neighbour) the buffer is nearer than the line by up to one pixel's worth of
//! depth slope. So a point is visible when
//!
//! `line_depth ≤ buffer + DEPTH_BIAS + DEPTH_SLOPE_FACTOR · slope`
//!
//! where `slope` is the buffer's local depth change per pixel: for each axis
//! the smaller of the forward and backward differences (the smaller one stays
//! on the same surface at a depth discontinuity), and the larger of the two
//! axes. This is OpenGL's polygon offset, measured from the buffer.

use crate::raster::DepthBuffer;

/// Constant part of the hidden-line bias, in NDC depth units (0..1).
///
/// A point of a line at pixmap position `(x, y)` with NDC depth `z` is visible when
/// `z ≤ d + DEPTH_BIAS + DEPTH_SLOPE_FACTOR · slope`, where `d` is the depth buffer
/// at pixel `(⌊x⌋, ⌊y⌋)` and `slope` its local change per pixel (per axis the
/// smaller of the forward and backward differences, then the larger axis). The
/// slope term is needed because the buffer holds the surface's depth up to about
/// a pixel away from the line (pixel centres, or the nearest of the samples), and
/// on a surface tilting towards the viewer that is nearer than the line itself.
/// Pixels where nothing was drawn, and points off the image, are visible.
pub const DEPTH_BIAS: f32 = 1e-5;

/// Slope part of the hidden-line bias, in pixels: how far from the line the buffer's
/// depth may have been taken (see [`DEPTH_BIAS`]).
pub const DEPTH_SLOPE_FACTOR: f32 = 2.0;

/// A depth buffer to test line points against.
///
/// # Guarantees
/// `depth.len() == width · height`, checked by the constructor of its user.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Occlusion<'a> {
    depth: &'a DepthBuffer,
}

impl<'a> Occlusion<'a> {
    /// Wraps a buffer whose length has been checked against its size.
    pub(crate) fn new(depth: &'a DepthBuffer) -> Self {
        Self { depth }
    }

    /// The buffer value at pixel `(x, y)`, `None` outside the image.
    fn at(&self, x: i64, y: i64) -> Option<f32> {
        let (w, h) = (i64::from(self.depth.width), i64::from(self.depth.height));
        if x < 0 || y < 0 || x >= w || y >= h {
            return None;
        }
        self.depth.depth.get((y * w + x) as usize).copied()
    }

    /// The smaller one-sided depth difference along one axis at a pixel, 0 if neither neighbour is drawn.
    fn axis_slope(&self, centre: f32, before: Option<f32>, after: Option<f32>) -> f32 {
        let diff = |n: Option<f32>| n.filter(|d| d.is_finite()).map(|d| (d - centre).abs());
        match (diff(before), diff(after)) {
            (Some(a), Some(b)) => a.min(b),
            (Some(a), None) | (None, Some(a)) => a,
            (None, None) => 0.0,
        }
    }

    /// Whether a line point at pixmap position `(x, y)` with NDC depth `depth` is
    /// in front of (or on) the surface. Points off the image and pixels where
    /// nothing was drawn count as visible.
    pub(crate) fn is_visible(&self, x: f32, y: f32, depth: f32) -> bool {
        // `as i64` saturates and maps NaN to 0; the projector keeps x, y finite anyway.
        let (px, py) = (x.floor() as i64, y.floor() as i64);
        let Some(surface) = self.at(px, py) else { return true };
        if !surface.is_finite() {
            return true;
        }
        let slope_x = self.axis_slope(surface, self.at(px - 1, py), self.at(px + 1, py));
        let slope_y = self.axis_slope(surface, self.at(px, py - 1), self.at(px, py + 1));
        depth <= surface + DEPTH_BIAS + DEPTH_SLOPE_FACTOR * slope_x.max(slope_y)
    }
}

//! The sample grid: where the samples of each pixel are, and how they are tiled.
//!
//! With `n` samples per axis (1, 2 or 4) sample `(sx, sy)` sits at fixed-point
//! position `(sx·s + s/2, sy·s + s/2)` with `s = 256 / n`: the pixel centre for
//! `n = 1`, a regular 2×2 or 4×4 grid otherwise. All positions are exact in 8
//! subpixel bits. Tiles are [`TILE_PIXELS`]² pixels, so `64·n` samples a side.

use super::settings::Ssaa;
use super::viewport::{SUBPIXEL_ONE, Viewport};

/// Pixels per tile side.
pub const TILE_PIXELS: u32 = 64;

/// Sample positions and tiling for one image size and sample count.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct SampleGrid {
    /// Samples per pixel along each axis.
    pub per_axis: u32,
    /// Distance between samples in fixed-point units.
    pub step: i32,
    /// Offset of the first sample from the pixel corner, fixed point.
    pub half: i32,
    /// `log2(step)`: divisions by the step are shifts.
    pub step_shift: u32,
    /// `log2(tile)`: sample index to tile index is a shift.
    pub tile_shift: u32,
    /// Image width in pixels.
    pub pixel_width: u32,
    /// Image height in pixels.
    pub pixel_height: u32,
    /// Samples per row of the image.
    pub width: u32,
    /// Sample rows of the image.
    pub height: u32,
    /// Samples per tile side.
    pub tile: u32,
    /// Tiles per row.
    pub tiles_x: u32,
    /// Tile rows.
    pub tiles_y: u32,
}

impl SampleGrid {
    /// The grid for a viewport and a supersampling mode.
    pub fn new(viewport: &Viewport, ssaa: Ssaa) -> Self {
        let per_axis = ssaa.per_axis();
        let step = SUBPIXEL_ONE / per_axis as i32;
        let (pixel_width, pixel_height) = (viewport.width(), viewport.height());
        Self {
            per_axis,
            step,
            half: step / 2,
            step_shift: step.trailing_zeros(),
            tile_shift: (TILE_PIXELS * per_axis).trailing_zeros(),
            pixel_width,
            pixel_height,
            width: pixel_width * per_axis,
            height: pixel_height * per_axis,
            tile: TILE_PIXELS * per_axis,
            tiles_x: pixel_width.div_ceil(TILE_PIXELS),
            tiles_y: pixel_height.div_ceil(TILE_PIXELS),
        }
    }

    /// Number of tiles.
    pub fn tile_count(&self) -> usize {
        (self.tiles_x * self.tiles_y) as usize
    }

    /// Fixed-point coordinate of sample column (or row) `index`.
    #[inline]
    pub fn sample_position(&self, index: u32) -> i64 {
        i64::from(index) * i64::from(self.step) + i64::from(self.half)
    }

    /// The sample indices whose positions lie in `min..=max` (fixed point), clamped
    /// to `0..limit`; `None` if there are none.
    #[cfg(test)]
    pub fn sample_span(&self, min: i32, max: i32, limit: u32) -> Option<(u32, u32)> {
        sample_span(self.half, self.step_shift, min, max, limit)
    }
}

/// [`SampleGrid::sample_span`] of a grid whose samples are `2^step_shift` apart, the
/// first `half` from the pixel corner: for setup's copies per sample count, where
/// both are constants.
#[inline(always)]
pub(crate) fn sample_span(half: i32, step_shift: u32, min: i32, max: i32, limit: u32) -> Option<(u32, u32)> {
    // step = 2^step_shift: floor division is an arithmetic shift, ceil(a) = −floor(−a).
    let first = -((i64::from(half) - i64::from(min)) >> step_shift);
    let last = (i64::from(max) - i64::from(half)) >> step_shift;
    let first = first.max(0);
    let last = last.min(i64::from(limit) - 1);
    // Both fit u32: 0 ≤ first ≤ last < limit ≤ 65536.
    (first <= last).then_some((first as u32, last as u32))
}

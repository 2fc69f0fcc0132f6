//! A counting target for tests: how many triangles cover each sample.
//!
//! It runs the very same vertex stage, clipping, setup, binning and per-tile
//! traversal as [`super::render`], but instead of a depth test each covered
//! sample increments a counter. A watertight rasterizer covers every sample
//! inside a closed or shared-edge surface exactly once.

use super::prepare;
use super::tile::{self, SampleSink, TileRect};
use super::{Frame, RenderError};

/// Counts, per sample, the triangles that cover it (depth ignored).
struct CountSink<'a> {
    counts: &'a mut [u32],
}

impl SampleSink for CountSink<'_> {
    #[inline]
    fn cover_span(
        &mut self,
        base: usize,
        start: usize,
        end: usize,
        _row_depth: f32,
        _per_column: f32,
        _id: u32,
    ) {
        for count in &mut self.counts[base + start..base + end] {
            *count += 1;
        }
    }

    #[inline]
    fn cover_sample(&mut self, index: usize, covered: bool, _depth: f32, _id: u32) {
        self.counts[index] += u32::from(covered);
    }
}

/// Per-sample coverage counts of `frame`, row-major from the top, in sample space:
/// `width·n × height·n` entries for `n` samples per axis (so one per pixel with
/// `Ssaa::X1`). Culling applies; depth does not.
///
/// ```
/// use glam::{Mat4, Vec3};
/// use gimbal::raster::{coverage::coverage_counts, DrawItem, Frame, Settings, Shading, Ssaa};
/// let mesh = gimbal::mesh::Mesh::new(gimbal::mesh::MeshData {
///     positions: vec![Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, -1.0, 0.0), Vec3::new(1.0, 1.0, 0.0), Vec3::new(-1.0, 1.0, 0.0)],
///     normals: vec![Vec3::Z; 4],
///     indices: vec![0, 1, 2, 0, 2, 3],
///     ..Default::default()
/// }).unwrap();
/// let frame = Frame {
///     items: vec![DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading: Shading::Unlit, color: None }],
///     view: Mat4::IDENTITY,
///     projection: glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
///     lighting: Default::default(),
///     settings: Settings { width: 5, height: 3, ssaa: Ssaa::X1, ..Settings::default() },
/// };
/// // The two halves of the full-screen quad share a diagonal: each pixel once.
/// assert_eq!(coverage_counts(&frame).unwrap(), vec![1; 15]);
/// ```
pub fn coverage_counts(frame: &Frame) -> Result<Vec<u32>, RenderError> {
    let prepared = prepare::prepare(frame)?;
    let grid = prepared.grid;
    let mut counts = vec![0u32; grid.width as usize * grid.height as usize];
    let mut local = vec![0u32; (grid.tile * grid.tile) as usize];
    for ty in 0..grid.tiles_y {
        for tx in 0..grid.tiles_x {
            let rect = TileRect::new(&grid, tx, ty);
            local.fill(0);
            let mut sink = CountSink { counts: &mut local };
            let index = (ty * grid.tiles_x + tx) as usize;
            for (chunk_index, chunk) in prepared.chunks.iter().enumerate() {
                for &i in chunk.bins.tile(index) {
                    let triangle = &chunk.setup.triangles[i as usize];
                    tile::rasterize(triangle, &rect, &grid, prepare::pack_id(chunk_index, i), &mut sink);
                }
            }
            for sy in rect.y0..rect.y1 {
                let from = (sy - rect.y0) as usize * rect.stride;
                let to = sy as usize * grid.width as usize + rect.x0 as usize;
                let len = (rect.x1 - rect.x0) as usize;
                counts[to..to + len].copy_from_slice(&local[from..from + len]);
            }
        }
    }
    Ok(counts)
}

//! Binning: which triangles touch which tile, in submission order.
//!
//! Each chunk of set-up triangles is binned on its own with a counting sort (count
//! per tile, prefix sums, fill), so chunks bin in parallel and a tile that walks
//! the chunks in order, and each chunk's list in order, sees its triangles in
//! submission order whatever the thread count.

use super::grid::SampleGrid;
use super::pool::Pool;
use super::setup::SetupTriangle;

/// The tiles' triangle lists of one chunk, flattened.
#[derive(Debug, Default)]
pub(crate) struct Bins {
    /// `start[t]..start[t + 1]` is tile `t`'s range in `triangles`.
    pub start: Vec<u32>,
    /// Chunk-local triangle indices, grouped by tile, increasing within a tile.
    pub triangles: Vec<u32>,
}

impl Bins {
    /// Chunk-local indices of the triangles touching tile `tile`.
    #[inline]
    pub fn tile(&self, tile: usize) -> &[u32] {
        &self.triangles[self.start[tile] as usize..self.start[tile + 1] as usize]
    }
}

/// The tile rectangle `(x0, y0, x1, y1)` (inclusive) a triangle's bbox touches.
#[inline]
fn tile_span(triangle: &SetupTriangle, grid: &SampleGrid) -> (usize, usize, usize, usize) {
    let [x0, y0, x1, y1] = triangle.bbox.map(usize::from);
    let shift = grid.tile_shift; // tile = 2^shift samples
    (x0 >> shift, y0 >> shift, x1 >> shift, y1 >> shift)
}

/// Bins `triangles` (chunk-local order) into the grid's tiles.
pub(crate) fn bin(triangles: &[SetupTriangle], grid: &SampleGrid) -> Bins {
    let tiles_x = grid.tiles_x as usize;
    let mut start = TILE_STARTS.take(grid.tile_count() + 1);
    start.resize(grid.tile_count() + 1, 0);
    for triangle in triangles {
        let (tx0, ty0, tx1, ty1) = tile_span(triangle, grid);
        if tx0 == tx1 && ty0 == ty1 {
            // One tile: nearly every triangle of a dense mesh, so no loops for it.
            start[ty0 * tiles_x + tx0 + 1] += 1;
            continue;
        }
        for ty in ty0..=ty1 {
            for count in &mut start[ty * tiles_x + tx0 + 1..=ty * tiles_x + tx1 + 1] {
                *count += 1;
            }
        }
    }
    for t in 1..start.len() {
        start[t] += start[t - 1];
    }
    let mut fill = TILE_STARTS.take(start.len());
    fill.extend_from_slice(&start);
    let mut list = TILE_LISTS.take(start[start.len() - 1] as usize);
    list.resize(start[start.len() - 1] as usize, 0);
    for (index, triangle) in triangles.iter().enumerate() {
        let (tx0, ty0, tx1, ty1) = tile_span(triangle, grid);
        if tx0 == tx1 && ty0 == ty1 {
            let slot = &mut fill[ty0 * tiles_x + tx0];
            list[*slot as usize] = index as u32;
            *slot += 1;
            continue;
        }
        for ty in ty0..=ty1 {
            for slot in &mut fill[ty * tiles_x + tx0..=ty * tiles_x + tx1] {
                list[*slot as usize] = index as u32;
                *slot += 1;
            }
        }
    }
    TILE_STARTS.give(fill);
    Bins { start, triangles: list }
}

/// Recycled per-tile offsets (one more than the tiles), all of one size in a steady state.
static TILE_STARTS: Pool<u32> = Pool::new();
/// Recycled triangle lists, sized by how many tiles a chunk's triangles touch.
static TILE_LISTS: Pool<u32> = Pool::new();

impl Drop for Bins {
    fn drop(&mut self) {
        TILE_STARTS.give(std::mem::take(&mut self.start));
        TILE_LISTS.give(std::mem::take(&mut self.triangles));
    }
}

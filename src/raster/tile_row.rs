//! One task's row of tiles: per tile, the visibility pass (coverage and depth of
//! every binned triangle) and the resolve, inside ONE instruction-set context.
//!
//! Entering the AVX2 copy is a call into a `#[target_feature]` function that cannot
//! inline into its baseline caller, so the instruction set is chosen once per tile
//! rather than once per triangle and tile; everything a tile runs is inlined into
//! that one entry. Once per tile row was measured too: the bigger function ran out
//! of registers in the small-box loop (see [`super::simd`] for the numbers).

use glam::Vec4;

use super::Pass;
use super::grid::SampleGrid;
use super::prepare::{self, PreparedFrame};
use super::resolve::{self, TileOutput};
use super::shade::Shader;
use super::simd;
use super::tile::{self, TileRect};

/// One task's sample buffers for a tile, reused for every tile it renders.
pub(super) struct TileScratch {
    pub(super) depth: Vec<f32>,
    pub(super) ids: Vec<u32>,
}

thread_local! {
    /// This thread's tile sample buffers, grown to the largest tile seen.
    pub(super) static SCRATCH: std::cell::RefCell<TileScratch> = const {
        std::cell::RefCell::new(TileScratch::new())
    };
}

impl TileScratch {
    /// Empty buffers: [`fit`](Self::fit) sizes them.
    pub(super) const fn new() -> Self {
        Self { depth: Vec::new(), ids: Vec::new() }
    }

    /// Sizes the buffers for `grid`'s tiles (allocating only to grow).
    pub(super) fn fit(&mut self, grid: &SampleGrid) {
        let samples = (grid.tile * grid.tile) as usize;
        self.depth.resize(samples, f32::INFINITY);
        self.ids.resize(samples, tile::EMPTY);
    }

    /// Clears the buffers and runs the visibility pass of every triangle binned to
    /// tile `index` (which has some: see [`binned`]).
    #[inline(always)]
    pub(super) fn rasterize(&mut self, frame: &PreparedFrame, index: usize, rect: &TileRect) {
        self.depth.fill(f32::INFINITY);
        self.ids.fill(tile::EMPTY);
        let mut sink = tile::DepthSink { depth: &mut self.depth, ids: &mut self.ids };
        for (chunk_index, chunk) in frame.chunks.iter().enumerate() {
            for &local in chunk.bins.tile(index) {
                let triangle = &chunk.setup.triangles[local as usize];
                let id = prepare::pack_id(chunk_index, local);
                tile::rasterize(triangle, rect, &frame.grid, id, &mut sink);
            }
        }
    }
}

/// Whether any triangle is binned to tile `index` of `frame`.
#[inline]
fn binned(frame: &PreparedFrame, index: usize) -> bool {
    frame.chunks.iter().any(|chunk| !chunk.bins.tile(index).is_empty())
}

/// Renders tile row `tile_row` of `frame` into `out` (the row's pixels), each tile
/// with the CPU's widest vectors (see [`simd`]).
pub(super) fn render_tile_row(
    frame: &PreparedFrame,
    tile_row: u32,
    pass: Pass,
    background: Vec4,
    scratch: &mut TileScratch,
    shader: &mut Shader,
    out: &mut TileOutput,
) {
    let grid = &frame.grid;
    let first_index = (tile_row * grid.tiles_x) as usize;
    // Tiles `empty_from..tile_column` are empty and not yet filled: a run of them
    // is filled as one long row per pixel row (or one fill of the whole tile row),
    // not 64 pixels per tile and row, which measured slower for the same bytes.
    let mut empty_from = 0;
    for tile_column in 0..grid.tiles_x {
        if !binned(frame, first_index + tile_column as usize) {
            continue;
        }
        if empty_from < tile_column {
            resolve::fill_tiles(grid, tile_row, empty_from..tile_column, background, out);
        }
        empty_from = tile_column + 1;
        let rect = TileRect::new(grid, tile_column, tile_row);
        let index = first_index + tile_column as usize;
        simd::vectorized(OneTile { frame, index, rect: &rect, pass, background, scratch, shader, out });
    }
    if empty_from < grid.tiles_x {
        resolve::fill_tiles(grid, tile_row, empty_from..grid.tiles_x, background, out);
    }
}

/// The arguments of one tile's work, as handed to [`simd::vectorized`].
struct OneTile<'a, 'f, 's, 'o> {
    frame: &'a PreparedFrame<'f>,
    /// The tile's index in the grid; some triangle is binned to it.
    index: usize,
    rect: &'a TileRect,
    pass: Pass,
    background: Vec4,
    scratch: &'a mut TileScratch,
    shader: &'a mut Shader<'s>,
    out: &'a mut TileOutput<'o>,
}

impl pulp::WithSimd for OneTile<'_, '_, '_, '_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<V: pulp::Simd>(self, _instruction_set: V) {
        let OneTile { frame, index, rect, pass, background, scratch, shader, out } = self;
        let grid = &frame.grid;
        scratch.rasterize(frame, index, rect);
        if pass == Pass::DepthOnly {
            resolve::resolve_depth_only(grid, rect, &scratch.depth, background, out);
        } else {
            resolve::resolve_tile(grid, rect, &scratch.depth, &scratch.ids, background, shader, out);
        }
    }
}

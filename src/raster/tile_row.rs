//! One task's row of tiles: per tile, the visibility pass (coverage and depth of
//! every binned triangle) and the resolve, inside ONE instruction-set context.
//!
//! Entering the AVX2 copy is a call into a `#[target_feature]` function that cannot
//! inline into its baseline caller, so the instruction set is chosen once per tile
//! rather than once per triangle and tile; everything a tile runs is inlined into
//! that one entry. Once per tile row was measured too: the bigger function ran out
//! of registers in the small-box loop (see [`super::simd`] for the numbers).

use glam::{Vec3, Vec4};

use super::Pass;
use super::grid::SampleGrid;
use super::prepare::{self, PreparedFrame};
use super::resolve::{self, TileOutput};
use super::setup::SetupTriangle;
use super::shade::Shader;
use super::simd;
use super::tile::{self, TileRect};

/// One task's sample buffers for a tile, reused for every tile it renders.
pub(super) struct TileScratch {
    pub(super) depth: Vec<f32>,
    pub(super) ids: Vec<u32>,
    /// The multi-sample resolve's shaded sample rows (`per_axis` tile rows).
    pub(super) linear: Vec<Vec3>,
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
        Self { depth: Vec::new(), ids: Vec::new(), linear: Vec::new() }
    }

    /// Sizes the buffers for `grid`'s tiles, with the padding [`tile::DepthSink`]
    /// needs past the last sample (allocating only to grow).
    pub(super) fn fit(&mut self, grid: &SampleGrid) {
        let samples = (grid.tile * grid.tile) as usize + tile::SPAN_PADDING;
        self.depth.resize(samples, f32::INFINITY);
        self.ids.resize(samples, tile::EMPTY);
        self.linear.resize((grid.per_axis * grid.tile) as usize, Vec3::ZERO);
    }

    /// Clears the buffers and runs the visibility pass of every binned triangle;
    /// returns how many there were (0: the buffers were not touched).
    #[inline(always)]
    pub(super) fn rasterize(&mut self, frame: &PreparedFrame, rect: &TileRect) -> usize {
        let index = (rect.y0 / frame.grid.tile * frame.grid.tiles_x + rect.x0 / frame.grid.tile) as usize;
        let binned: usize = frame.chunks.iter().map(|chunk| chunk.bins.tile(index).len()).sum();
        if binned == 0 {
            return 0;
        }
        self.depth.fill(f32::INFINITY);
        self.ids.fill(tile::EMPTY);
        let mut sink = tile::DepthSink { depth: &mut self.depth, ids: &mut self.ids };
        let prefetcher = Prefetcher::new();
        for (chunk_index, chunk) in frame.chunks.iter().enumerate() {
            let bin = chunk.bins.tile(index);
            for (i, &local) in bin.iter().enumerate() {
                let ahead = bin.get(i + PREFETCH_AHEAD).and_then(|&t| chunk.setup.triangles.get(t as usize));
                prefetcher.fetch(ahead);
                let triangle = &chunk.setup.triangles[local as usize];
                let id = prepare::pack_id(chunk_index, local);
                tile::rasterize(triangle, rect, &frame.grid, id, &mut sink);
            }
        }
        binned
    }
}

/// How many binned triangles ahead the visibility pass asks for a set-up
/// triangle's memory. A dense mesh's tile reads hundreds of triangles written
/// long before, out of cache: the first read of each was 15 % of the tile loop's
/// time (perf, `bumpy_1m`), and asked for six ahead the frame took 0.96 of the
/// time (one thread, alternating runs).
const PREFETCH_AHEAD: usize = 6;

/// Software prefetch of set-up triangles: the CPU's SSE `prefetcht0` (every
/// x86-64 has it), nothing elsewhere. A hint that changes no result.
#[derive(Clone, Copy)]
struct Prefetcher {
    #[cfg(target_arch = "x86_64")]
    sse: Option<pulp::core_arch::x86::Sse>,
}

impl Prefetcher {
    #[inline(always)]
    fn new() -> Self {
        Self {
            #[cfg(target_arch = "x86_64")]
            sse: pulp::core_arch::x86::Sse::try_new(),
        }
    }

    /// Asks for the cache lines of `triangle`, if any.
    #[inline(always)]
    fn fetch(self, triangle: Option<&SetupTriangle>) {
        #[cfg(target_arch = "x86_64")]
        if let (Some(sse), Some(triangle)) = (self.sse, triangle) {
            use std::arch::x86_64::_MM_HINT_T0;
            // A record 8-byte aligned spans two or three 64-byte lines; its first,
            // middle and last bytes touch each of them.
            let first = std::ptr::from_ref(triangle).cast::<i8>();
            let size = std::mem::size_of::<SetupTriangle>();
            sse._mm_prefetch::<_MM_HINT_T0>(first);
            sse._mm_prefetch::<_MM_HINT_T0>(first.wrapping_add(size / 2));
            sse._mm_prefetch::<_MM_HINT_T0>(first.wrapping_add(size - 1));
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = triangle;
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
        simd::vectorized(OneTile { frame, rect: &rect, pass, background, scratch, shader, out });
    }
    if empty_from < grid.tiles_x {
        resolve::fill_tiles(grid, tile_row, empty_from..grid.tiles_x, background, out);
    }
}

/// The arguments of one tile's work, as handed to [`simd::vectorized`].
struct OneTile<'a, 'f, 's, 'o> {
    frame: &'a PreparedFrame<'f>,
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
        let OneTile { frame, rect, pass, background, scratch, shader, out } = self;
        let grid = &frame.grid;
        // Some triangle is binned to the tile (the caller filled the empty ones).
        scratch.rasterize(frame, rect);
        if pass == Pass::DepthOnly {
            resolve::resolve_depth_only(grid, rect, &scratch.depth, background, out);
        } else {
            let TileScratch { depth, ids, linear } = scratch;
            resolve::resolve_tile(grid, rect, depth, ids, linear, background, shader, out);
        }
    }
}

#[cfg(test)]
mod tests {
    use glam::{Mat4, Vec3};

    use crate::color::LinearRgba;
    use crate::mesh::{Mesh, MeshData};
    use crate::raster::{Background, DrawItem, Frame, Rendered, Settings, Shading, Ssaa, render_into};
    use tiny_skia::PremultipliedColorU8;

    /// Triangles in clip space (orthographic, identity matrices) at the given
    /// corners `(x0, y0, x1, y1)` in NDC, one right triangle per box.
    fn boxes(corners: &[[f32; 4]]) -> Mesh {
        let mut positions = Vec::new();
        for &[x0, y0, x1, y1] in corners {
            positions.extend([Vec3::new(x0, y0, 0.2), Vec3::new(x1, y0, 0.4), Vec3::new(x0, y1, 0.6)]);
        }
        let indices = (0..positions.len() as u32).collect();
        let normals = vec![Vec3::Z; positions.len()];
        Mesh::new(MeshData { positions, normals, indices, ..MeshData::default() }).unwrap()
    }

    /// Runs of empty tiles (at the left and right borders, between busy tiles, whole
    /// tile rows, the last partial row and column) are filled with the background
    /// and infinite depth over whatever the target held, and nothing else changes:
    /// two targets starting from different garbage come out the same, and the same
    /// as a fresh render, and as one target rendered into case after case (the
    /// fills store only the blocks that changed).
    #[test]
    fn empty_tile_runs_overwrite_every_pixel() {
        let layouts: [&[[f32; 4]]; 4] = [
            &[],
            &[[-0.1, -0.1, 0.1, 0.1]],
            &[[-1.0, -0.2, -0.8, 0.0], [0.9, 0.5, 1.0, 0.6]],
            &[[-0.5, 0.9, 0.4, 1.0], [0.2, -1.0, 0.3, -0.7], [-0.05, 0.0, 0.0, 0.05]],
        ];
        for (width, height) in [(64, 64), (200, 150), (321, 130), (130, 321)] {
            // One target reused by every case of this size: each frame's empty tiles
            // overwrite the last one's triangles and background, which differ from
            // the new background in some pixels of a block and not in others.
            let mut reused = Rendered::new(width, height).unwrap();
            for (layout, corners) in layouts.iter().enumerate() {
                let mesh = boxes(corners);
                for (background, ssaa) in [
                    (Background::Transparent, Ssaa::X1),
                    (Background::Color(LinearRgba { rgb: Vec3::new(0.2, 0.5, 0.9), alpha: 0.7 }), Ssaa::X1),
                    (Background::Color(LinearRgba::opaque(Vec3::new(1.0, 0.0, 0.3))), Ssaa::X16),
                ] {
                    let settings = Settings { width, height, ssaa, background, ..Settings::default() };
                    let frame = Frame {
                        items: vec![DrawItem {
                            mesh: &mesh,
                            model: Mat4::IDENTITY,
                            shading: Shading::Unlit,
                            color: Some(Vec3::new(0.3, 0.6, 0.1)),
                        }],
                        view: Mat4::IDENTITY,
                        projection: Mat4::IDENTITY,
                        lighting: Default::default(),
                        settings,
                    };
                    let rendered = |garbage: u8, depth: f32| {
                        let mut target = Rendered::new(width, height).unwrap();
                        let pixel =
                            PremultipliedColorU8::from_rgba(garbage / 2, garbage / 3, garbage / 4, garbage);
                        target.color.pixels_mut().fill(pixel.unwrap());
                        target.depth.depth.fill(depth);
                        render_into(&frame, &mut target).unwrap();
                        target
                    };
                    let (a, b) = (rendered(200, 0.5), rendered(77, -3.0));
                    let fresh = crate::raster::render(&frame).unwrap();
                    render_into(&frame, &mut reused).unwrap();
                    let case = format!("{width}×{height}, layout {layout}, {background:?}, {ssaa:?}");
                    assert_eq!(a.color, b.color, "{case}");
                    assert_eq!(a.color, fresh.color, "{case}");
                    assert_eq!(reused.color, fresh.color, "{case}");
                    let bits = |r: &Rendered| r.depth.depth.iter().map(|d| d.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&a), bits(&b), "{case}");
                    assert_eq!(bits(&a), bits(&fresh), "{case}");
                    assert_eq!(bits(&reused), bits(&fresh), "{case}");
                    // Not vacuous: the triangles were drawn where there are some.
                    let drawn = fresh.depth.depth.iter().filter(|d| d.is_finite()).count();
                    assert_eq!(drawn > 0, !corners.is_empty(), "{case}");
                }
            }
        }
    }
}

//! Test support: a frame's tiles rasterized, and resolved, one at a time as the
//! renderer does, for the equivalence tests to hold each tile's samples and
//! pixels to their oracles. One walk, so that the tests differ only in what they
//! check.

use glam::{Vec3, Vec4};
use tiny_skia::PremultipliedColorU8;

use super::TILE_PIXELS;
use super::prepare::PreparedFrame;
use super::resolve::{TileOutput, resolve_tile_on};
use super::resolve_multi::TileSamples;
use super::shade::Shader;
use super::simd::Avx2;
use super::tile::TileRect;
use super::tile_row::TileScratch;

/// The lane widths a resolve test runs: four lanes, and eight where the CPU has AVX2.
pub(super) fn lane_widths() -> Vec<Option<Avx2>> {
    let mut widths = vec![None];
    #[cfg(target_arch = "x86_64")]
    widths.extend(pulp::x86::V3::try_new().map(Some));
    widths
}

/// Rasterizes every tile of `prepared` and calls `visit` with each that has a
/// covered sample, its samples in `scratch.ids` and `scratch.depth`.
pub(super) fn for_each_rasterized_tile(
    prepared: &PreparedFrame,
    mut visit: impl FnMut(&TileRect, &TileScratch),
) {
    let grid = prepared.grid;
    let mut scratch = TileScratch::new();
    scratch.fit(&grid);
    for ty in 0..grid.tiles_y {
        for tx in 0..grid.tiles_x {
            let rect = TileRect::new(&grid, tx, ty);
            if scratch.rasterize(prepared, &rect) > 0 {
                visit(&rect, &scratch);
            }
        }
    }
}

/// A tile as the resolve left it: the visibility pass's samples, and the rows of
/// pixels of its tile row, `grid.pixel_width` a row, the tile's among them.
pub(super) struct ResolvedTile<'a> {
    pub rect: &'a TileRect,
    pub scratch: &'a TileScratch,
    /// The tile row's pixels, from its first pixel row.
    pub color: &'a [PremultipliedColorU8],
    /// The tile row's depths, likewise.
    pub depth: &'a [f32],
}

/// Rasterizes every tile of `prepared` that has a covered sample, resolves it with
/// `shader` in `wide` lanes on `background`, and calls `check` with it. The
/// multi-sample resolve's room for shaded rows is filled with NaN first: it must
/// not read what it did not write.
pub(super) fn for_each_resolved_tile(
    prepared: &PreparedFrame,
    wide: Option<Avx2>,
    background: Vec4,
    shader: &mut Shader,
    mut check: impl FnMut(ResolvedTile),
) {
    let grid = prepared.grid;
    let width = grid.pixel_width as usize;
    let mut scratch = TileScratch::new();
    scratch.fit(&grid);
    for ty in 0..grid.tiles_y {
        let rows = (grid.pixel_height - ty * TILE_PIXELS).min(TILE_PIXELS) as usize;
        let mut color = vec![PremultipliedColorU8::TRANSPARENT; rows * width];
        let mut depth = vec![0.0; rows * width];
        for tx in 0..grid.tiles_x {
            let rect = TileRect::new(&grid, tx, ty);
            if scratch.rasterize(prepared, &rect) == 0 {
                continue;
            }
            scratch.linear.fill(Vec3::splat(f32::NAN));
            let mut out = TileOutput { color: &mut color, depth: Some(&mut depth) };
            let samples =
                TileSamples { depth: &scratch.depth, ids: &scratch.ids, linear: &mut scratch.linear };
            resolve_tile_on(&grid, &rect, samples, background, shader, &mut out, wide);
            check(ResolvedTile { rect: &rect, scratch: &scratch, color: &color, depth: &depth });
        }
    }
}

//! The multi-sample resolve: each pixel the average of its `n²` samples (SSAA 4 and
//! 16), in linear, premultiplied RGBA, as [`super::resolve`] describes.
//!
//! The samples of a pixel row are shaded first, one sample row at a time, into
//! linear colors: Phong runs of one material in lanes ([`phong_run`]: eight with
//! AVX2, four otherwise), every other covered sample one at a time. Then each pixel
//! sums its samples in the order a sample-by-sample resolve visits them (rows, then
//! columns; an empty sample adds the background), so the average is the same bits:
//! lane `i` of a group is bit for bit [`Shader::shade`] of its sample. Shading one
//! sample at a time inside the averaging loop cost Phong 2×2 frames most of their
//! time in scalar lighting.

use glam::{Vec3, Vec4};
use tiny_skia::PremultipliedColorU8;

use super::grid::SampleGrid;
use super::phong_run::{self, PhongLanes};
use super::resolve::{TileOutput, encode_pixel};
use super::shade::{Shader, SpanKind};
use super::tile::{EMPTY, TileRect};

/// Where a tile's samples and their shaded colors are.
pub(super) struct TileSamples<'a> {
    /// Per-sample depth, clamped to 0..=1, ∞ where empty; `tile.stride` per row.
    pub depth: &'a [f32],
    /// Per-sample triangle id, [`EMPTY`] where empty.
    pub ids: &'a [u32],
    /// Room for the linear colors of `n` sample rows of the tile (at least
    /// `n · tile.stride`), overwritten.
    pub linear: &'a mut [Vec3],
}

/// Resolves `tile`'s `n × n`-sample pixels (`n = grid.per_axis > 1`) into `out`,
/// shading Phong runs with `lanes`.
#[inline(always)]
pub(super) fn resolve_multi(
    grid: &SampleGrid,
    tile: &TileRect,
    samples: TileSamples,
    background: Vec4,
    shader: &mut Shader,
    out: &mut TileOutput,
    lanes: impl PhongLanes,
) {
    let TileSamples { depth, ids, linear } = samples;
    let n = grid.per_axis;
    let weight = 1.0 / (n * n) as f32;
    let columns = (tile.x1 - tile.x0) as usize;
    let (px0, px1) = (tile.x0 / n, tile.x1 / n);
    let (py0, py1) = (tile.y0 / n, tile.y1 / n);
    let row_width = grid.pixel_width as usize;
    // Neighbouring pixels usually average to the same value (background, unlit or
    // flat faces): encoding is skipped when the average repeats, bit for bit.
    let mut last_average = Vec4::NAN;
    let mut last_pixel = PremultipliedColorU8::TRANSPARENT;
    for py in py0..py1 {
        // Tile row of the pixel row's first sample row.
        let first_row = (py * n - tile.y0) as usize;
        for k in 0..n as usize {
            let ids_row = &ids[(first_row + k) * tile.stride..][..columns];
            let sy = tile.y0 + (first_row + k) as u32;
            shade_sample_row(
                grid,
                tile.x0,
                sy,
                ids_row,
                shader,
                &mut linear[k * columns..][..columns],
                lanes,
            );
        }
        let out_row = (py - py0) as usize * row_width;
        for px in px0..px1 {
            let first_column = (px * n - tile.x0) as usize;
            let mut sum = Vec4::ZERO;
            let mut nearest = f32::INFINITY;
            for k in 0..n as usize {
                let row = (first_row + k) * tile.stride;
                for column in first_column..first_column + n as usize {
                    if ids[row + column] == EMPTY {
                        sum += background;
                    } else {
                        sum += linear[k * columns + column].extend(1.0);
                        nearest = nearest.min(depth[row + column]);
                    }
                }
            }
            let average = sum * weight;
            if average != last_average {
                last_average = average;
                last_pixel = encode_pixel(average);
            }
            let pixel = out_row + px as usize;
            out.color[pixel] = last_pixel;
            if let Some(depth) = out.depth.as_deref_mut() {
                depth[pixel] = nearest; // sample depths are clamped to 0..=1 already
            }
        }
    }
}

/// Shades the covered samples of sample row `sy` (ids `ids_row`, from sample column
/// `x0` on) into `linear_row`; its empty samples' entries are left as they were.
#[inline(always)]
fn shade_sample_row(
    grid: &SampleGrid,
    x0: u32,
    sy: u32,
    ids_row: &[u32],
    shader: &mut Shader,
    linear_row: &mut [Vec3],
    lanes: impl PhongLanes,
) {
    let row = (grid.sample_position(x0), i64::from(grid.step), grid.sample_position(sy));
    let (first_x, step, y) = row;
    let mut column = 0;
    while column < ids_row.len() {
        let id = ids_row[column];
        if id == EMPTY {
            column += 1;
            continue;
        }
        if shader.span_kind(id) == SpanKind::Phong {
            #[cfg(target_arch = "x86_64")]
            if let Some(simd) = lanes.wide() {
                column = phong_run::groups8(simd, shader, ids_row, column, row, |start, count, rgb| {
                    let (r, g, b) = (rgb.x.to_array(), rgb.y.to_array(), rgb.z.to_array());
                    for (lane, out) in linear_row[start..start + count].iter_mut().enumerate() {
                        *out = Vec3::new(r[lane], g[lane], b[lane]);
                    }
                });
                continue;
            }
            column = phong_run::groups4(shader, ids_row, column, row, |start, count, rgb| {
                linear_row[start..start + count].copy_from_slice(&rgb.lanes()[..count]);
            });
            continue;
        }
        linear_row[column] = shader.shade(id, first_x + column as i64 * step, y);
        column += 1;
    }
}

/// The arguments of [`resolve_multi`], for [`pulp::x86::V3::vectorize`]: its `call`
/// is the AVX2 copy, with the eight-lane Phong runs.
#[cfg(target_arch = "x86_64")]
pub(super) struct WideMulti<'a, 's, 'o> {
    pub simd: pulp::x86::V3,
    pub grid: &'a SampleGrid,
    pub tile: &'a TileRect,
    pub samples: TileSamples<'a>,
    pub background: Vec4,
    pub shader: &'a mut Shader<'s>,
    pub out: &'a mut TileOutput<'o>,
}

#[cfg(target_arch = "x86_64")]
impl pulp::NullaryFnOnce for WideMulti<'_, '_, '_> {
    type Output = ();

    #[inline(always)]
    fn call(self) {
        let WideMulti { simd, grid, tile, samples, background, shader, out } = self;
        resolve_multi(grid, tile, samples, background, shader, out, simd);
    }
}

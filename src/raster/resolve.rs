//! Resolve: a tile's samples to premultiplied sRGB pixels and per-pixel depth.
//!
//! Each pixel averages its `n²` samples in linear, premultiplied RGBA: a covered
//! sample counts as its shaded color with alpha 1, an empty one as the background
//! (alpha 0 when transparent). The average is un-premultiplied, encoded to 8-bit
//! sRGB exactly as `color::linear_to_srgb8`, and premultiplied again in 8 bits
//! (`round(c · a / 255)`), so an opaque pixel stores exactly the sRGB code of its
//! color. Depth is the nearest of the pixel's samples.

use glam::{Vec3, Vec4};
use tiny_skia::PremultipliedColorU8;

use super::Background;
use super::grid::{SampleGrid, TILE_PIXELS};
use super::lanes::Vec3x4;
use super::phong_run::{self, NoWide, PhongLanes, SampleRow};
#[cfg(target_arch = "x86_64")]
use super::resolve_multi::WideMulti;
use super::resolve_multi::{TileSamples, resolve_multi};
use super::shade::{Shader, SpanKind};
use super::simd::Avx2;
use super::srgb_encode::{SRGB8, Srgb8Encoder};
use super::tile::{EMPTY, TileRect};
use crate::color::LinearRgba;

#[cfg(test)]
#[path = "resolve_equivalence.rs"]
mod equivalence;

/// A background color as premultiplied linear RGBA.
#[inline]
pub(crate) fn premultiplied(background: LinearRgba) -> Vec4 {
    let alpha = background.alpha.clamp(0.0, 1.0);
    (background.rgb * alpha).extend(alpha)
}

/// The frame's background as premultiplied linear RGBA: zero when transparent.
#[inline]
pub(crate) fn background_premultiplied(background: Background) -> Vec4 {
    match background {
        Background::Transparent => Vec4::ZERO,
        Background::Color(color) => premultiplied(color),
    }
}

/// Averaged premultiplied linear RGBA to a tiny-skia pixel.
#[inline]
pub(crate) fn encode_pixel(average: Vec4) -> PremultipliedColorU8 {
    let alpha = average.w;
    if alpha.is_nan() || alpha <= 0.0 {
        return PremultipliedColorU8::TRANSPARENT;
    }
    let alpha8 = (alpha.min(1.0) * 255.0 + 0.5) as u32;
    if alpha8 == 0 {
        return PremultipliedColorU8::TRANSPARENT;
    }
    let straight = average.truncate() / alpha;
    let encoder = &*SRGB8;
    let channel = |linear: f32| {
        let code = u32::from(encoder.encode(linear));
        // code·a/255 rounded; ≤ alpha8 because code ≤ 255.
        if alpha8 == 255 { code as u8 } else { ((code * alpha8 + 127) / 255) as u8 }
    };
    // r, g, b ≤ alpha by construction, so this is always Some.
    PremultipliedColorU8::from_rgba(
        channel(straight.x),
        channel(straight.y),
        channel(straight.z),
        alpha8 as u8,
    )
    .unwrap_or(PremultipliedColorU8::TRANSPARENT)
}

/// The same pixel as `encode_pixel(rgb.extend(1.0))`, without its alpha work: with
/// alpha exactly 1, `alpha8` is 255, `rgb / 1.0` is `rgb` bit for bit (NaN stays NaN,
/// which encodes as 0 either way) and the 8-bit premultiply is the identity.
#[inline]
pub(crate) fn encode_opaque(rgb: glam::Vec3) -> PremultipliedColorU8 {
    encode_opaque_with(&SRGB8, rgb)
}

/// [`encode_opaque`] with the encoder passed in: the hot loops look the shared
/// one up once, not once per pixel.
#[inline]
fn encode_opaque_with(encoder: &Srgb8Encoder, rgb: glam::Vec3) -> PremultipliedColorU8 {
    // Channels ≤ 255 = alpha, so this is always Some.
    PremultipliedColorU8::from_rgba(encoder.encode(rgb.x), encoder.encode(rgb.y), encoder.encode(rgb.z), 255)
        .unwrap_or(PremultipliedColorU8::TRANSPARENT)
}

/// [`encode_opaque`] of four pixels, one per lane: the channels encoded four at a
/// time ([`Srgb8Encoder::encode4`]) and packed into RGBA words as they are stored.
#[inline(always)]
fn encode_opaque4(encoder: &Srgb8Encoder, rgb: Vec3x4) -> [PremultipliedColorU8; 4] {
    let (r, g, b) = (encoder.encode4(rgb.x), encoder.encode4(rgb.y), encoder.encode4(rgb.z));
    // Bytes r, g, b, 255 in memory order: channels ≤ alpha, a valid premultiplied pixel.
    let pixel = |i: usize| {
        let word: u32 = r[i] | g[i] << 8 | b[i] << 16 | 0xFF00_0000;
        bytemuck::cast::<[u8; 4], PremultipliedColorU8>(word.to_le_bytes())
    };
    [pixel(0), pixel(1), pixel(2), pixel(3)]
}

/// Where one tile's pixels go: the tile row's slices of the color and depth images.
pub(crate) struct TileOutput<'a> {
    /// Pixels of the tile row, `width` per row, starting at the tile row's top.
    pub color: &'a mut [PremultipliedColorU8],
    /// Depth of the same pixels, or `None` when the frame keeps no depth image
    /// ([`super::Renderer::render_color_into`]): then no depth leaves the tile.
    pub depth: Option<&'a mut [f32]>,
}

/// Fills the pixels of tiles `columns` of tile row `tile_row` with the background:
/// a run of tiles no triangle touches. One fill per pixel row across the whole run
/// (one for the whole tile row when the run spans the image): long fills, which
/// measured faster than the same bytes written 64 pixels per tile and row.
pub(crate) fn fill_tiles(
    grid: &SampleGrid,
    tile_row: u32,
    columns: std::ops::Range<u32>,
    background: Vec4,
    out: &mut TileOutput,
) {
    let pixel = encode_pixel(background);
    let row_width = grid.pixel_width as usize;
    let px0 = (columns.start * TILE_PIXELS) as usize;
    let px1 = ((columns.end * TILE_PIXELS) as usize).min(row_width);
    let rows = (grid.pixel_height - tile_row * TILE_PIXELS).min(TILE_PIXELS) as usize;
    if px0 == 0 && px1 == row_width {
        // The whole tile row: its pixel rows are contiguous.
        out.color[..rows * row_width].fill(pixel);
        if let Some(depth) = out.depth.as_deref_mut() {
            depth[..rows * row_width].fill(f32::INFINITY);
        }
        return;
    }
    for py in 0..rows {
        let row = py * row_width;
        out.color[row + px0..row + px1].fill(pixel);
        if let Some(depth) = out.depth.as_deref_mut() {
            depth[row + px0..row + px1].fill(f32::INFINITY);
        }
    }
}

/// Resolves only the depth of `tile`'s samples (each pixel's nearest, as
/// [`resolve_tile`] does) and paints the background: the pass of a frame whose
/// colour comes from elsewhere (a line drawing, the painter's algorithm), so no
/// sample is shaded.
pub(crate) fn resolve_depth_only(
    grid: &SampleGrid,
    tile: &TileRect,
    depth: &[f32],
    background: Vec4,
    out: &mut TileOutput,
) {
    let n = grid.per_axis;
    let pixel = encode_pixel(background);
    let row_width = grid.pixel_width as usize;
    let (px0, px1) = ((tile.x0 / n) as usize, (tile.x1 / n) as usize);
    for py in 0..((tile.y1 - tile.y0) / n) as usize {
        let row = py * row_width;
        out.color[row + px0..row + px1].fill(pixel);
        // The depth pass always keeps its depth: it is what the pass is for.
        let Some(out_depth) = out.depth.as_deref_mut() else { continue };
        for (column, out_depth) in out_depth[row + px0..row + px1].iter_mut().enumerate() {
            // Empty samples hold ∞, covered ones their clamped depth: the minimum
            // is the nearest covered sample, exactly as the shading resolve finds it.
            let (sx, sy) = (column * n as usize, py * n as usize);
            let mut nearest = f32::INFINITY;
            for row_samples in depth[sy * tile.stride..].chunks(tile.stride).take(n as usize) {
                for &sample in &row_samples[sx..sx + n as usize] {
                    nearest = nearest.min(sample);
                }
            }
            *out_depth = nearest;
        }
    }
}

/// Shades and resolves the samples of `tile` into `out`. Always inlined: called
/// inside the tile row's [`super::simd::vectorized`] context (see `tile_row`), it compiles
/// into each instruction set's copy. `linear` is room for the multi-sample
/// resolve's shaded sample rows (see [`TileSamples`]).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn resolve_tile(
    grid: &SampleGrid,
    tile: &TileRect,
    depth: &[f32],
    ids: &[u32],
    linear: &mut [Vec3],
    background: Vec4,
    shader: &mut Shader,
    out: &mut TileOutput,
) {
    let samples = TileSamples { depth, ids, linear };
    resolve_tile_on(grid, tile, samples, background, shader, out, super::simd::wide_shading());
}

/// [`resolve_tile`] with the Phong runs' lanes given: eight (AVX2) with `Some`,
/// four without (the tests run both).
#[inline(always)]
pub(crate) fn resolve_tile_on(
    grid: &SampleGrid,
    tile: &TileRect,
    samples: TileSamples,
    background: Vec4,
    shader: &mut Shader,
    out: &mut TileOutput,
    wide: Option<Avx2>,
) {
    if grid.per_axis > 1 {
        match wide {
            #[cfg(target_arch = "x86_64")]
            Some(simd) => {
                // The AVX2 copy of the whole multi-sample resolve, entered once per tile.
                simd.vectorize(WideMulti { simd, grid, tile, samples, background, shader, out });
            }
            _ => resolve_multi(grid, tile, samples, background, shader, out, NoWide),
        }
        return;
    }
    let TileSamples { depth, ids, .. } = samples;
    match wide {
        #[cfg(target_arch = "x86_64")]
        Some(simd) => {
            // The AVX2 copy of the whole one-sample resolve, entered once per tile.
            simd.vectorize(Wide { simd, grid, tile, depth, ids, background, shader, out });
        }
        _ => resolve_single(grid, tile, depth, ids, background, shader, out, NoWide),
    }
}

/// The arguments of [`resolve_single`], for [`pulp::x86::V3::vectorize`]: its
/// `call` is the AVX2 copy, with the eight-lane Phong runs.
#[cfg(target_arch = "x86_64")]
struct Wide<'a, 's, 'o> {
    simd: Avx2,
    grid: &'a SampleGrid,
    tile: &'a TileRect,
    depth: &'a [f32],
    ids: &'a [u32],
    background: Vec4,
    shader: &'a mut Shader<'s>,
    out: &'a mut TileOutput<'o>,
}

#[cfg(target_arch = "x86_64")]
impl pulp::NullaryFnOnce for Wide<'_, '_, '_> {
    type Output = ();

    #[inline(always)]
    fn call(self) {
        let Wide { simd, grid, tile, depth, ids, background, shader, out } = self;
        resolve_single(grid, tile, depth, ids, background, shader, out, simd);
    }
}

/// The one-sample case: no averaging, and constant-colored triangles (unlit, flat)
/// reuse their memoised pixel without calling the shader. `lanes` says whether
/// Phong runs take four lanes or eight.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn resolve_single(
    grid: &SampleGrid,
    tile: &TileRect,
    depth: &[f32],
    ids: &[u32],
    background: Vec4,
    shader: &mut Shader,
    out: &mut TileOutput,
    lanes: impl PhongLanes,
) {
    let row_width = grid.pixel_width as usize;
    let encoder = &*SRGB8;
    let background_pixel = encode_pixel(background);
    let columns = (tile.x1 - tile.x0) as usize;
    let mut last_rgb = glam::Vec3::NAN;
    let mut last_pixel = background_pixel;
    // The last constant-colored triangle seen and its pixel: the cheapest memo.
    let mut run_id = EMPTY;
    let mut run_pixel = background_pixel;
    for sy in tile.y0..tile.y1 {
        let samples = (sy - tile.y0) as usize * tile.stride;
        let pixels = (sy - tile.y0) as usize * row_width + tile.x0 as usize;
        // Depths are already clamped to 0..=1 (or ∞ where empty): copy the row.
        if let Some(out_depth) = out.depth.as_deref_mut() {
            out_depth[pixels..pixels + columns].copy_from_slice(&depth[samples..samples + columns]);
        }
        let y = grid.sample_position(sy);
        let first_x = grid.sample_position(tile.x0);
        let ids_row = &ids[samples..samples + columns];
        let color_row = &mut out.color[pixels..pixels + columns];
        let step = i64::from(grid.step);
        let mut column = 0;
        while column < columns {
            let id = ids_row[column];
            if id == EMPTY || id == run_id {
                // Background, or the last constant-colored triangle again: its whole
                // run of equal ids in one fill.
                let pixel = if id == EMPTY { background_pixel } else { run_pixel };
                column = fill_run(ids_row, color_row, column, pixel);
                continue;
            } else if let Some(pixel) = shader.memo(id) {
                (run_id, run_pixel) = (id, pixel);
                color_row[column] = pixel;
            } else if let kind @ (SpanKind::Normals | SpanKind::Phong) = shader.span_kind(id) {
                let row = (first_x, step, y);
                column = if kind == SpanKind::Phong {
                    #[cfg(target_arch = "x86_64")]
                    if let Some(simd) = lanes.wide() {
                        column = shade_phong_run8(simd, shader, encoder, ids_row, color_row, column, row);
                        continue;
                    }
                    shade_phong_run(shader, encoder, ids_row, color_row, column, row)
                } else {
                    shade_normals_span(shader, encoder, ids_row, color_row, column, row)
                };
                continue;
            } else {
                let x = first_x + column as i64 * step;
                let rgb = shader.shade(id, x, y);
                if rgb != last_rgb {
                    last_rgb = rgb;
                    last_pixel = encode_opaque_with(encoder, rgb);
                }
                shader.remember(id, last_pixel);
                color_row[column] = last_pixel;
            }
            column += 1;
        }
    }
}

/// Stores `pixel` over the run of ids equal to `ids[start]` as it scans it, and
/// returns the run's end: no setup per run, for the short runs of a dense mesh.
#[inline(always)]
fn fill_run(
    ids: &[u32],
    colors: &mut [PremultipliedColorU8],
    start: usize,
    pixel: PremultipliedColorU8,
) -> usize {
    let id = ids[start];
    let mut end = start;
    for (&other, color) in ids[start..].iter().zip(&mut colors[start..]) {
        if other != id {
            break;
        }
        *color = pixel;
        end += 1;
    }
    end
}

/// Shades and encodes the run of Phong pixels of one material that starts at
/// `column` (see [`phong_run`]), four pixels at a time; returns the column after
/// the run.
#[inline(always)]
fn shade_phong_run(
    shader: &mut Shader,
    encoder: &Srgb8Encoder,
    ids_row: &[u32],
    color_row: &mut [PremultipliedColorU8],
    column: usize,
    row: SampleRow,
) -> usize {
    phong_run::groups4(shader, ids_row, column, row, |start, count, rgb| {
        let pixels = encode_opaque4(encoder, rgb);
        if count == 4 {
            // A constant length: one 16-byte store, not a call to memcpy.
            color_row[start..start + 4].copy_from_slice(&pixels);
        } else {
            color_row[start..start + count].copy_from_slice(&pixels[..count]);
        }
    })
}

/// [`shade_phong_run`] eight pixels at a time (AVX2).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn shade_phong_run8(
    simd: pulp::x86::V3,
    shader: &mut Shader,
    encoder: &Srgb8Encoder,
    ids_row: &[u32],
    color_row: &mut [PremultipliedColorU8],
    column: usize,
    row: SampleRow,
) -> usize {
    let (avx, avx2) = (simd.avx, simd.avx2);
    phong_run::groups8(simd, shader, ids_row, column, row, |start, count, rgb| {
        let [r, g, b] = encoder.encode8_rgb([rgb.x, rgb.y, rgb.z]);
        // Bytes r, g, b, 255 in memory order: channels ≤ alpha, a valid premultiplied pixel.
        let words = avx2._mm256_or_si256(
            avx2._mm256_or_si256(r, avx2._mm256_slli_epi32::<8>(g)),
            avx2._mm256_or_si256(
                avx2._mm256_slli_epi32::<16>(b),
                avx._mm256_set1_epi32(0xFF00_0000_u32 as i32),
            ),
        );
        let pixels: [PremultipliedColorU8; 8] = bytemuck::cast(words);
        if count == 8 {
            // A constant length: one 32-byte store, not a call to memcpy.
            color_row[start..start + 8].copy_from_slice(&pixels);
        } else {
            color_row[start..start + count].copy_from_slice(&pixels[..count]);
        }
    })
}

/// Shades and encodes the span of normals-mode triangle `ids_row[column]` (loaded by
/// [`Shader::span_kind`]) that starts at `column`, four pixels at a time; returns
/// the column after it. `row` as for [`shade_phong_run`].
#[inline(always)]
fn shade_normals_span(
    shader: &mut Shader,
    encoder: &Srgb8Encoder,
    ids_row: &[u32],
    color_row: &mut [PremultipliedColorU8],
    column: usize,
    (first_x, step, y): SampleRow,
) -> usize {
    let id = ids_row[column];
    let mut end = column + 1;
    while end < ids_row.len() && ids_row[end] == id {
        end += 1;
    }
    // Lanes past the span repeat its last pixel and are dropped.
    let lane_x = |start: usize, i: usize| first_x + (start + i).min(end - 1) as i64 * step;
    let mut start = column;
    while start < end {
        let x = [0, 1, 2, 3].map(|i| lane_x(start, i));
        let rgb = shader.normals4(id, x, y);
        for (color, rgb) in color_row[start..end.min(start + 4)].iter_mut().zip(rgb) {
            *color = encode_opaque_with(encoder, rgb);
        }
        start += 4;
    }
    end
}

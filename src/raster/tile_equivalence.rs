//! The per-triangle setup and the tiny-box walk against the per-tile arithmetic
//! they replaced, bit for bit.
//!
//! Until the edge biases and the depth slopes were set up once per triangle, every
//! triangle-in-tile computed them itself: the top-left test per edge, and the depth
//! plane in f64 straight from the corners (`old_depth_plane` below is that code).
//! Here many seeded random triangles, from sub-pixel slivers to ones spanning
//! several tiles, at every sample count, go through [`rasterize`] (which takes the
//! tiny-box path or the row masks by the box size) and through a one-sample-at-a-time
//! oracle built on the old formulas; coverage, depth bits and ids must agree.

use super::super::grid::SampleGrid;
use super::super::setup::{DepthSlopes, SetupTriangle, Source, setup_triangle, top_left_bits};
use super::super::vertex::ScreenVertex;
use super::super::viewport::Viewport;
use super::super::{Cull, Ssaa, TILE_PIXELS};
use super::{DepthPlane, DepthSink, EMPTY, Edge, SPAN_PADDING, SampleSink, TileRect, rasterize};
use crate::test_random::Random;

/// The depth plane as every tile computed it before the setup did: origin, per
/// column and per row, from the corners, in f64.
fn old_depth_plane(x: [i32; 3], y: [i32; 3], z: [f32; 3], area2: i64, at: (i64, i64), step: i64) -> [f32; 3] {
    let [x0, x1, x2] = x.map(f64::from);
    let [y0, y1, y2] = y.map(f64::from);
    let [z0, z1, z2] = z.map(f64::from);
    let inv_area = 1.0 / area2 as f64;
    let dzdx = ((z1 - z0) * (y2 - y0) + (z2 - z0) * (y0 - y1)) * inv_area;
    let dzdy = ((z1 - z0) * (x0 - x2) + (z2 - z0) * (x1 - x0)) * inv_area;
    let origin = z0 + dzdx * (at.0 as f64 - x0) + dzdy * (at.1 as f64 - y0);
    let step = step as f64;
    [origin as f32, (dzdx * step) as f32, (dzdy * step) as f32]
}

/// Whether the sample at fixed-point `(sx, sy)` is inside, with the top-left rule
/// tested per edge as the tiles did before.
fn old_inside(x: [i32; 3], y: [i32; 3], sx: i64, sy: i64) -> bool {
    (0..3).all(|k| {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        let dx = i64::from(x[b]) - i64::from(x[a]);
        let dy = i64::from(y[b]) - i64::from(y[a]);
        let bias = if dy < 0 || (dy == 0 && dx > 0) { 0 } else { 1 };
        dx * (sy - i64::from(y[a])) - dy * (sx - i64::from(x[a])) - bias >= 0
    })
}

/// What [`random_triangle`] drew.
enum Drawn {
    /// Set up (positive), with the depths of its corners in its order.
    Kept(SetupTriangle, [f32; 3]),
    /// Dropped by the setup although its box holds samples: the positive corners
    /// and that box, which must then hold no covered sample.
    Dropped([i32; 3], [i32; 3], [u32; 4]),
}

/// A random triangle with its corners within `extent` fixed-point units of a random
/// point of a `size × size`-pixel image, through the real setup; `None` when it has
/// no area or its box no sample.
fn random_triangle(random: &mut Random, grid: &SampleGrid, size: i64, extent: i64) -> Option<Drawn> {
    let one = 256;
    let (mut cx, mut cy) = (random.below((size * one) as u64), random.below((size * one) as u64));
    if random.below(4) == 0 {
        // Now and then just past a border, so that large triangles show only a small
        // box of samples: those the setup masks in i64.
        let past = |c: i64| if c < size * one / 2 { -extent / 2 } else { size * one + extent / 2 };
        (cx, cy) = if random.below(2) == 0 { (past(cx), cy) } else { (cx, past(cy)) };
    }
    // Depths anywhere in 0..1, a few of them a hair outside to exercise the clamp.
    let mut corner = || {
        let x = cx + random.below(2 * extent as u64 + 1) - extent;
        let y = cy + random.below(2 * extent as u64 + 1) - extent;
        let z = (random.below(1 << 24) as f32 / (1 << 24) as f32) * 1.02 - 0.01;
        ScreenVertex { x: x as i32, y: y as i32, z, inv_w: 1.0 }
    };
    let (mut a, mut b, mut c) = (corner(), corner(), corner());
    // One in five with a horizontal edge and one in five with a vertical one: the
    // edges that bound rows rather than columns, and the ones that never move. One
    // in five with every corner on a sample: edges through samples (E = 0, the
    // fill rule) and spans whose ends land exactly on a sample.
    match random.below(5) {
        0 => c.y = b.y,
        1 => c.x = b.x,
        2 => {
            let (step, half) = (grid.step, grid.half);
            let snap = |v: i32| v.div_euclid(step) * step + half;
            for corner in [&mut a, &mut b, &mut c] {
                (corner.x, corner.y) = (snap(corner.x), snap(corner.y));
            }
        }
        _ => {}
    }
    let area2 = (i64::from(b.x - a.x)) * i64::from(c.y - a.y) - i64::from(b.y - a.y) * i64::from(c.x - a.x);
    if area2 == 0 {
        return None;
    }
    let source = Source { item: 0, triangle: 0, material: 0, mirrored: false };
    let set_up = setup_triangle([a, b, c], source, Cull::None, grid);
    if area2 < 0 {
        std::mem::swap(&mut b, &mut c);
    }
    let (x, y) = ([a.x, b.x, c.x], [a.y, b.y, c.y]);
    let (sx0, sx1) = grid.sample_span(*x.iter().min()?, *x.iter().max()?, grid.width)?;
    let (sy0, sy1) = grid.sample_span(*y.iter().min()?, *y.iter().max()?, grid.height)?;
    let Some(triangle) = set_up else {
        return Some(Drawn::Dropped(x, y, [sx0, sy0, sx1, sy1]));
    };
    let z = [a.z, b.z, c.z];
    // The setup's own fields, against the formulas they replaced.
    let area2 = area2.abs();
    assert_eq!((triangle.x, triangle.y, triangle.area2), (x, y, area2));
    assert_eq!(triangle.bbox, [sx0 as u16, sy0 as u16, sx1 as u16, sy1 as u16]);
    assert_eq!((triangle.z0, triangle.depth), (z[0], DepthSlopes::new(x, y, z, area2)));
    assert_eq!(triangle.top_left, top_left_bits(x, y));
    Some(Drawn::Kept(triangle, z))
}

/// Checks one triangle in every tile its box touches; returns how many samples it covered.
fn check(triangle: &SetupTriangle, z: [f32; 3], grid: &SampleGrid) -> usize {
    let samples = (grid.tile * grid.tile) as usize + SPAN_PADDING;
    let (mut depth, mut ids) = (vec![f32::INFINITY; samples], vec![EMPTY; samples]);
    let mut covered = 0;
    let [bx0, by0, bx1, by1] = triangle.bbox.map(u32::from);
    for ty in by0 / grid.tile..=by1 / grid.tile {
        for tx in bx0 / grid.tile..=bx1 / grid.tile {
            let rect = TileRect::new(grid, tx, ty);
            depth.fill(f32::INFINITY);
            ids.fill(EMPTY);
            // The edge walk, without the setup's coverage mask: what every triangle took
            // before setup computed it. The masked walk must leave the very same bits.
            let unmasked = SetupTriangle { coverage: 0, ..*triangle };
            let mut sink = DepthSink { depth: &mut depth, ids: &mut ids };
            rasterize(&unmasked, &rect, grid, 7, &mut sink);
            let (walked_depth, walked_ids) = (depth.clone(), ids.clone());
            depth.fill(f32::INFINITY);
            ids.fill(EMPTY);
            let mut sink = DepthSink { depth: &mut depth, ids: &mut ids };
            rasterize(triangle, &rect, grid, 7, &mut sink);
            assert!(walked_ids == ids, "{triangle:?}");
            let bits = |d: &[f32]| d.iter().map(|z| z.to_bits()).collect::<Vec<_>>();
            assert!(bits(&walked_depth) == bits(&depth), "{triangle:?}");
            // The box as the tiles clip it; the old plane is anchored at its first sample.
            let (sx0, sy0) = (bx0.max(rect.x0), by0.max(rect.y0));
            let (sx1, sy1) = (bx1.min(rect.x1 - 1), by1.min(rect.y1 - 1));
            let at = (grid.sample_position(sx0), grid.sample_position(sy0));
            let [origin, per_column, per_row] =
                old_depth_plane(triangle.x, triangle.y, z, triangle.area2, at, i64::from(grid.step));
            let mut inside = 0;
            for sy in sy0..=sy1 {
                for sx in sx0..=sx1 {
                    let index = (sy - rect.y0) as usize * rect.stride + (sx - rect.x0) as usize;
                    let (px, py) = (grid.sample_position(sx), grid.sample_position(sy));
                    let expected = if old_inside(triangle.x, triangle.y, px, py) {
                        inside += 1;
                        let row_depth = origin + per_row * (sy - sy0) as f32;
                        let z = (row_depth + per_column * ((sx - sx0) as i32) as f32).clamp(0.0, 1.0);
                        (z.to_bits(), 7)
                    } else {
                        (f32::INFINITY.to_bits(), EMPTY)
                    };
                    let got = (depth[index].to_bits(), ids[index]);
                    assert_eq!(got, expected, "sample ({sx}, {sy}) of {triangle:?}");
                }
            }
            // Nothing written outside the box.
            assert_eq!(ids.iter().filter(|&&id| id != EMPTY).count(), inside, "{triangle:?}");
            covered += inside;
        }
    }
    covered
}

#[test]
fn setup_once_and_tiny_boxes_give_the_per_tile_bits() {
    let mut random = Random(0x9E37_79B9_7F4A_7C15);
    // Image sides that are not a multiple of the tile, so cut tiles are met too.
    let size = i64::from(2 * TILE_PIXELS + 21);
    let mut all_wide = 0;
    for ssaa in Ssaa::ALL {
        let grid = SampleGrid::new(&Viewport::new(size as u32, size as u32).unwrap(), ssaa);
        // Extents in fixed-point units, with how many triangles: sub-pixel slivers,
        // the tiny-box sizes, a few pixels (row masks), and triangles crossing tiles.
        for (extent, count) in
            [(64, 2_000), (200, 2_000), (400, 2_000), (1_000, 1_000), (3_000, 3_000), (40_000, 3_000)]
        {
            let (mut triangles, mut covered, mut masked, mut dropped, mut wide) = (0, 0, 0, 0, 0);
            while triangles < count {
                match random_triangle(&mut random, &grid, size, extent) {
                    Some(Drawn::Kept(triangle, z)) => {
                        covered += check(&triangle, z, &grid);
                        masked += usize::from(triangle.coverage != 0);
                        let span = |v: [i32; 3]| v.iter().max().unwrap() - v.iter().min().unwrap();
                        let far = span(triangle.x) > 2048 || span(triangle.y) > 2048;
                        wide += usize::from(triangle.coverage != 0 && far);
                    }
                    Some(Drawn::Dropped(x, y, [sx0, sy0, sx1, sy1])) => {
                        for (sx, sy) in (sy0..=sy1).flat_map(|sy| (sx0..=sx1).map(move |sx| (sx, sy))) {
                            let at = (grid.sample_position(sx), grid.sample_position(sy));
                            assert!(!old_inside(x, y, at.0, at.1), "dropped {x:?} {y:?} covers ({sx}, {sy})");
                        }
                        dropped += 1;
                    }
                    None => continue,
                }
                triangles += 1;
            }
            // The cases really cover samples (a broken rasterizer covering none would pass).
            assert!(covered > 0, "{ssaa:?}, extent {extent}: no sample covered");
            if extent <= 200 {
                // Small triangles really take the masked walk, and some are dropped.
                assert!(
                    masked > count / 4 && dropped > 0,
                    "{ssaa:?}, extent {extent}: {masked} masked, {dropped} dropped"
                );
            }
            all_wide += wide;
        }
    }
    // Masks of corners far apart (the i64 path) were checked too.
    assert!(all_wide > 10, "only {all_wide} wide triangles masked");
}

/// The row-mask walk that the span walk replaced, kept as its oracle: per box row a
/// mask of `(e0 | e1 | e2) ≥ 0` from the edges stepped sample by sample, then each
/// covered sample through [`SampleSink::cover_sample`] at the depth the old
/// `cover_row` computed (`row_depth + per_column · column`, clamped by the sink).
fn rasterize_by_row_masks<S: SampleSink>(
    triangle: &SetupTriangle,
    tile: &TileRect,
    grid: &SampleGrid,
    id: u32,
    sink: &mut S,
) {
    let [bx0, by0, bx1, by1] = triangle.bbox.map(u32::from);
    let (sx0, sy0) = (bx0.max(tile.x0), by0.max(tile.y0));
    let (sx1, sy1) = (bx1.min(tile.x1 - 1), by1.min(tile.y1 - 1));
    if sx0 > sx1 || sy0 > sy1 {
        return;
    }
    let (x, y) = (grid.sample_position(sx0), grid.sample_position(sy0));
    let step = i64::from(grid.step);
    let edges = Edge::of_triangle(triangle, (x, y), step);
    let plane = DepthPlane::new(triangle, x, y, step);
    let first = (sy0 - tile.y0) as usize * tile.stride + (sx0 - tile.x0) as usize;
    let mut row_start = [edges[0].origin, edges[1].origin, edges[2].origin];
    for row in 0..(sy1 - sy0 + 1) as usize {
        let row_depth = plane.origin + plane.per_row * row as f32;
        let [mut e0, mut e1, mut e2] = row_start;
        for column in 0..(sx1 - sx0 + 1) as usize {
            let covered = (e0 | e1 | e2) >= 0;
            let z = row_depth + plane.per_column * (column as i32) as f32;
            sink.cover_sample(first + row * tile.stride + column, covered, z, id);
            e0 += edges[0].step_x;
            e1 += edges[1].step_x;
            e2 += edges[2].step_x;
        }
        for (value, edge) in row_start.iter_mut().zip(&edges) {
            *value += edge.step_y;
        }
    }
}

/// Many random triangles drawn over each other into one tile's buffers, through
/// [`rasterize`] and through the row masks: every depth and id bit must agree, so
/// the spans cover exactly the masks' samples and the depth test (strictly nearer
/// wins, ties kept in submission order, clamping) sees the same values.
#[test]
fn span_walk_matches_the_row_masks_over_many_overlapping_triangles() {
    let mut random = Random(0x2545_F491_4F6C_DD1D);
    let size = i64::from(2 * TILE_PIXELS + 21);
    for ssaa in Ssaa::ALL {
        let grid = SampleGrid::new(&Viewport::new(size as u32, size as u32).unwrap(), ssaa);
        // The padding past the tile's last sample, which the spans' last chunks
        // reach and must leave as they found it (the row masks never touch it).
        let samples = (grid.tile * grid.tile) as usize + SPAN_PADDING;
        let mut span = (vec![f32::INFINITY; samples], vec![EMPTY; samples]);
        let mut masks = (vec![f32::INFINITY; samples], vec![EMPTY; samples]);
        // Huge extents reach far beyond i32 edge values; small ones are the boxes just
        // past the tiny ones.
        for extent in [300, 1_000, 3_000, 40_000, 4_000_000] {
            let mut covered = 0;
            for tile_index in 0..9 {
                let rect = TileRect::new(&grid, tile_index % 3, tile_index / 3);
                for buffers in [&mut span, &mut masks] {
                    buffers.0.fill(f32::INFINITY);
                    buffers.1.fill(EMPTY);
                }
                let mut drawn = 0;
                while drawn < 60 {
                    let Some(Drawn::Kept(mut triangle, _)) =
                        random_triangle(&mut random, &grid, size, extent)
                    else {
                        continue;
                    };
                    if drawn % 5 == 4 {
                        // Flat at the depth of an earlier one: ties decided by order.
                        triangle.depth.per_x = 0.0;
                        triangle.depth.per_y = 0.0;
                        triangle.z0 = 0.25;
                    }
                    let id = drawn;
                    rasterize(
                        &triangle,
                        &rect,
                        &grid,
                        id,
                        &mut DepthSink { depth: &mut span.0, ids: &mut span.1 },
                    );
                    let sink = &mut DepthSink { depth: &mut masks.0, ids: &mut masks.1 };
                    rasterize_by_row_masks(&triangle, &rect, &grid, id, sink);
                    drawn += 1;
                }
                let bits = |depth: &[f32]| depth.iter().map(|d| d.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&span.0), bits(&masks.0), "{ssaa:?}, extent {extent}, tile {tile_index}");
                assert_eq!(span.1, masks.1, "{ssaa:?}, extent {extent}, tile {tile_index}");
                covered += masks.1.iter().filter(|&&id| id != EMPTY).count();
            }
            // The cases are not vacuous: triangles were drawn into the tiles.
            assert!(covered > 0, "{ssaa:?}, extent {extent}: no sample covered");
        }
    }
}

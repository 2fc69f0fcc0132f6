//! The lean setup against the straightforward one it replaced, bit for bit.
//!
//! [`setup_triangle`] and [`setup_range`] were rewritten for a dense mesh's front
//! end: a branch-free top-left test, culling and the reorder as selects, a mask walk
//! of only the box's rows, runs of one material instead of a lookup per triangle,
//! one bounds check per corner index, the clipped path out of line. The code they
//! replaced is kept here verbatim (`old_*`) as the oracle: many seeded random
//! triangles, from sub-pixel slivers to ones spanning several tiles and the image
//! border, at every sample count, cull mode and winding, and random meshes with
//! parts, gaps and clipped triangles, must give the very same set-up triangles,
//! field for field, floats compared by their bits.

use glam::{Vec3, Vec4};

use super::super::Cull;
use super::super::Ssaa;
use super::super::grid::SampleGrid;
use super::super::tile_walk::lane_widths;
use super::super::vertex::{self, ScreenVertex};
use super::super::viewport::Viewport;
use super::*;
use crate::mesh::Part;
use crate::test_random::Random;

/// The top-left bits as a loop with a short-circuit test per edge (before).
fn old_top_left_bits(x: [i32; 3], y: [i32; 3]) -> u8 {
    let mut bits = 0;
    for k in 0..3 {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        let dx = i64::from(x[b]) - i64::from(x[a]);
        let dy = i64::from(y[b]) - i64::from(y[a]);
        if dy < 0 || (dy == 0 && dx > 0) {
            bits |= 1 << k;
        }
    }
    bits
}

/// The f32 mask walk of all four rows, its lanes built from scalars (before).
fn old_mask_in_f32(xs: [i32; 3], ys: [i32; 3], top_left: u8, (x, y): (i64, i64), step: i64) -> u32 {
    let (x, y) = (x as i32, y as i32);
    let [x0, x1, x2] = xs.map(|v| v - x);
    let [y0, y1, y2] = ys.map(|v| v - y);
    let xa = IVec4::new(x1, x2, x0, 0).as_vec4();
    let xb = IVec4::new(x2, x0, x1, 0).as_vec4();
    let ya = IVec4::new(y1, y2, y0, 0).as_vec4();
    let yb = IVec4::new(y2, y0, y1, 0).as_vec4();
    let (dx, dy) = (xb - xa, yb - ya);
    let origin = dy * xa - dx * ya - TOP_LEFT_BIAS[usize::from(top_left & 7)];
    let step = step as f32;
    let (right, down) = (dy * -step, dx * step);
    let columns = Vec4::new(0.0, 1.0, 2.0, 3.0);
    let mut e0 = Vec4::splat(origin.x) + columns * right.x;
    let mut e1 = Vec4::splat(origin.y) + columns * right.y;
    let mut e2 = Vec4::splat(origin.z) + columns * right.z;
    let (d0, d1, d2) = (Vec4::splat(down.x), Vec4::splat(down.y), Vec4::splat(down.z));
    let mut mask = 0;
    for r in 0..MASK_SIDE {
        let outside = e0.min(e1).min(e2).cmplt(Vec4::ZERO).bitmask();
        mask |= (!outside & 0xF) << (MASK_SIDE * r);
        e0 += d0;
        e1 += d1;
        e2 += d2;
    }
    mask
}

/// The coverage mask with the spans found from the corners (before).
fn old_coverage_mask(
    xs: [i32; 3],
    ys: [i32; 3],
    top_left: u8,
    (x, y): (i64, i64),
    step: i64,
    (columns, rows): (u32, u32),
) -> u16 {
    let span = |v: [i32; 3]| i64::from(max3(v)) - i64::from(min3(v));
    let mask = if span(xs) <= EXACT_SPAN && span(ys) <= EXACT_SPAN && step <= 256 {
        old_mask_in_f32(xs, ys, top_left, (x, y), step)
    } else {
        mask_in_i64(xs, ys, top_left, (x, y), step, rows)
    };
    let window = ((1u32 << columns) - 1) * REPEAT_ROWS[rows as usize];
    (mask & window) as u16
}

/// The setup of one screen triangle with a `match` on the cull mode and a branch
/// per reorder (before).
fn old_setup_triangle(
    corners: [ScreenVertex; 3],
    source: Source,
    cull: Cull,
    grid: &SampleGrid,
) -> Option<SetupTriangle> {
    let [a, b, c] = corners;
    let area2 = (i64::from(b.x) - i64::from(a.x)) * (i64::from(c.y) - i64::from(a.y))
        - (i64::from(b.y) - i64::from(a.y)) * (i64::from(c.x) - i64::from(a.x));
    if area2 == 0 {
        return None;
    }
    let back_facing = (area2 > 0) != source.mirrored;
    let culled = match cull {
        Cull::Back => back_facing,
        Cull::Front => !back_facing,
        Cull::None => false,
    };
    if culled {
        return None;
    }
    let (ordered, corners_map, area2) =
        if area2 > 0 { ([a, b, c], Corners::Same, area2) } else { ([a, c, b], Corners::Swapped, -area2) };
    let xs = [ordered[0].x, ordered[1].x, ordered[2].x];
    let ys = [ordered[0].y, ordered[1].y, ordered[2].y];
    let (sx0, sx1) = grid.sample_span(min3(xs), max3(xs), grid.width)?;
    let (sy0, sy1) = grid.sample_span(min3(ys), max3(ys), grid.height)?;
    let top_left = old_top_left_bits(xs, ys);
    let (columns, rows) = (sx1 - sx0 + 1, sy1 - sy0 + 1);
    let coverage = if columns <= MASK_SIDE && rows <= MASK_SIDE {
        let first = (grid.sample_position(sx0), grid.sample_position(sy0));
        let mask = old_coverage_mask(xs, ys, top_left, first, i64::from(grid.step), (columns, rows));
        if mask == 0 {
            return None;
        }
        mask
    } else {
        0
    };
    let zs = [ordered[0].z, ordered[1].z, ordered[2].z];
    Some(SetupTriangle {
        x: xs,
        y: ys,
        z0: zs[0],
        depth: DepthSlopes::new(xs, ys, zs, area2),
        inv_w: [ordered[0].inv_w, ordered[1].inv_w, ordered[2].inv_w],
        area2,
        bbox: [sx0 as u16, sy0 as u16, sx1 as u16, sy1 as u16],
        item: source.item,
        triangle: source.triangle,
        material: source.material,
        corners: corners_map,
        back_facing,
        top_left,
        coverage,
    })
}

impl MaterialCursor<'_> {
    /// Material of `triangle`, one call per triangle (before); calls come with
    /// increasing `triangle`.
    fn material_of(&mut self, triangle: usize) -> u32 {
        while let Some(part) = self.parts.get(self.next) {
            let end = part.first_triangle as usize + part.triangle_count as usize;
            if triangle < end {
                return if triangle >= part.first_triangle as usize {
                    part.material.map_or(self.default_material, |m| m as u32)
                } else {
                    self.default_material
                };
            }
            self.next += 1;
        }
        self.default_material
    }
}

/// The setup of a chunk with a material lookup per triangle and the old per-triangle
/// setup (before); clipped triangles go through the one clipping path.
fn old_setup_range(
    input: &SetupInput,
    range: std::ops::Range<usize>,
    grid: &SampleGrid,
    viewport: &Viewport,
) -> (Vec<SetupTriangle>, Vec<[Vec3; 3]>) {
    let (mut triangles, mut weights) = (Vec::new(), Vec::new());
    let mut materials = MaterialCursor::new(input.parts, range.start, input.default_material);
    let clamp = clamp_range(viewport);
    for triangle in range {
        let material = materials.material_of(triangle);
        let i = [
            input.indices[3 * triangle] as usize,
            input.indices[3 * triangle + 1] as usize,
            input.indices[3 * triangle + 2] as usize,
        ];
        let codes =
            [input.vertices.outcode[i[0]], input.vertices.outcode[i[1]], input.vertices.outcode[i[2]]];
        let all = codes[0].union(codes[1]).union(codes[2]);
        let source =
            Source { item: input.item, triangle: triangle as u32, material, mirrored: input.mirrored };
        if all.is_empty() {
            let corners =
                [input.vertices.screen[i[0]], input.vertices.screen[i[1]], input.vertices.screen[i[2]]];
            if let Some(t) = old_setup_triangle(corners, source, input.cull, grid) {
                triangles.push(t);
            }
        } else if !all.is_non_finite() && codes[0].intersection(codes[1]).intersection(codes[2]).is_empty() {
            let clips = [input.vertices.clip[i[0]], input.vertices.clip[i[1]], input.vertices.clip[i[2]]];
            let out = (&mut triangles, &mut weights);
            setup_clipped(out, clips, codes, source, input.cull, grid, viewport, clamp);
        }
    }
    (triangles, weights)
}

/// Every field of a set-up triangle, floats as their bits (so that −0.0 ≠ 0.0).
fn bits(t: &SetupTriangle) -> impl PartialEq + std::fmt::Debug {
    let floats = [t.z0.to_bits(), t.inv_w[0].to_bits(), t.inv_w[1].to_bits(), t.inv_w[2].to_bits()];
    let slopes = [t.depth.per_x.to_bits(), t.depth.per_y.to_bits()];
    let ids = [t.item, t.triangle, t.material];
    (t.x, t.y, floats, slopes, t.area2, t.bbox, ids, t.corners, t.back_facing, t.top_left, t.coverage)
}

const CULLS: [Cull; 3] = [Cull::None, Cull::Back, Cull::Front];

#[test]
fn top_left_bits_match_the_loop() {
    let mut random = Random(0x7015_1EF7);
    for case in 0..200_000 {
        // Small coordinates make horizontal and vertical edges, and equal corners, common.
        let range = [4, 1 << 22, 1 << 24][case % 3];
        let mut v = || (random.below(2 * range + 1) - range as i64) as i32;
        let (x, y) = ([v(), v(), v()], [v(), v(), v()]);
        assert_eq!(top_left_bits(x, y), old_top_left_bits(x, y), "{x:?} {y:?}");
    }
}

#[test]
fn material_runs_match_the_per_triangle_cursor() {
    let mut random = Random(0x3A7E_81A1);
    for _ in 0..2_000 {
        // Parts in order with gaps, and now and then out of order or overlapping:
        // the runs must reproduce the cursor whatever the list.
        let mut parts = Vec::new();
        let mut at = random.below(5) as u32;
        for _ in 0..random.below(6) {
            let first = if random.below(6) == 0 { random.below(40) as u32 } else { at };
            let count = random.below(12) as u32;
            let material = (random.below(3) != 0).then(|| random.below(4) as usize);
            parts.push(Part { name: String::new(), first_triangle: first, triangle_count: count, material });
            at = first + count + random.below(4) as u32;
        }
        let start = random.below(30) as usize;
        let end = start + random.below(40) as usize;
        let mut old = MaterialCursor::new(&parts, start, 9);
        let expected: Vec<u32> = (start..end).map(|t| old.material_of(t)).collect();
        let mut runs = MaterialCursor::new(&parts, start, 9);
        let mut got = Vec::new();
        let mut first = start;
        while first < end {
            let (material, run_end) = runs.run(first, end);
            assert!(first < run_end && run_end <= end, "{parts:?} {first} {run_end} {end}");
            got.extend(std::iter::repeat_n(material, run_end - first));
            first = run_end;
        }
        assert_eq!(got, expected, "{parts:?} {start}..{end}");
    }
}

/// A random screen triangle: corners within `extent` fixed-point units of a random
/// point of the image (or just past its border), some with axis-aligned edges or
/// corners on samples.
fn random_corners(random: &mut Random, grid: &SampleGrid, extent: i64) -> [ScreenVertex; 3] {
    let (w, h) = (i64::from(grid.pixel_width) * 256, i64::from(grid.pixel_height) * 256);
    let (mut cx, mut cy) = (random.below(w as u64), random.below(h as u64));
    if random.below(5) == 0 {
        cx = if random.below(2) == 0 { -extent / 2 } else { w + extent / 2 };
    }
    if random.below(5) == 0 {
        cy = if random.below(2) == 0 { -extent / 2 } else { h + extent / 2 };
    }
    let mut corner = || {
        let x = cx + random.below(2 * extent as u64 + 1) - extent;
        let y = cy + random.below(2 * extent as u64 + 1) - extent;
        let z = random.float(0.0, 1.0);
        ScreenVertex { x: x as i32, y: y as i32, z, inv_w: random.float(0.01, 10.0) }
    };
    let mut corners = [corner(), corner(), corner()];
    match random.below(6) {
        0 => corners[2].y = corners[1].y,
        1 => corners[2].x = corners[1].x,
        2 => corners[0].y = corners[2].y,
        3 => {
            let (step, half) = (grid.step, grid.half);
            let snap = |v: i32| v.div_euclid(step) * step + half;
            for corner in &mut corners {
                (corner.x, corner.y) = (snap(corner.x), snap(corner.y));
            }
        }
        _ => {}
    }
    corners
}

#[test]
fn setup_triangle_matches_the_old_setup_bit_for_bit() {
    let mut random = Random(0x5E70_0B17);
    let (mut kept, mut masked, mut dropped) = (0, 0, 0);
    for (width, height) in [(37, 23), (200, 130), (1920, 1080)] {
        let viewport = Viewport::new(width, height).unwrap();
        for ssaa in Ssaa::ALL {
            let grid = SampleGrid::new(&viewport, ssaa);
            for case in 0..30_000 {
                // Mostly about a pixel (a dense mesh), then a few pixels, then large.
                let extent = [64, 200, 600, 3_000, 40_000][case % 5];
                let corners = random_corners(&mut random, &grid, extent);
                let cull = CULLS[case % 3];
                let mirrored = random.below(2) == 0;
                let source = Source { item: 3, triangle: case as u32, material: 5, mirrored };
                let new = setup_triangle(corners, source, cull, &grid);
                let old = old_setup_triangle(corners, source, cull, &grid);
                assert_eq!(new.as_ref().map(bits), old.as_ref().map(bits), "{corners:?} {cull:?} {mirrored}");
                match new {
                    Some(t) if t.coverage != 0 => masked += 1,
                    Some(_) => kept += 1,
                    None => dropped += 1,
                }
            }
        }
    }
    // Every outcome is exercised many times.
    assert!(kept > 10_000 && masked > 10_000 && dropped > 10_000, "{kept} {masked} {dropped}");
}

/// A random mesh around the view: a jittered grid of about one pixel per cell over
/// part of the image (a dense mesh), plus loose vertices that reach past the guard
/// band, behind the camera, past near and far, and a non-finite one.
fn random_mesh(random: &mut Random, columns: usize, rows: usize) -> (Vec<Vec3>, Vec<u32>) {
    let mut positions = Vec::new();
    for r in 0..rows {
        for c in 0..columns {
            let jitter = |random: &mut Random| random.float(-0.4, 0.4);
            let x = (c as f32 + jitter(random)) / columns as f32 * 0.6 - 0.3;
            let y = (r as f32 + jitter(random)) / rows as f32 * 0.6 - 0.3;
            positions.push(Vec3::new(x, y, random.float(-0.05, 0.05)));
        }
    }
    let grid_vertices = positions.len() as u32;
    for _ in 0..64 {
        let far = [0.5, 3.0, 40.0, 4_000.0][random.below(4) as usize];
        let z = random.float(-3.0, 2.5);
        positions.push(Vec3::new(random.float(-far, far), random.float(-far, far), z));
    }
    positions.push(Vec3::new(f32::NAN, 0.0, 0.0));
    let mut indices = Vec::new();
    let at = |r: usize, c: usize| (r * columns + c) as u32;
    for r in 0..rows - 1 {
        for c in 0..columns - 1 {
            indices.extend([
                at(r, c),
                at(r + 1, c),
                at(r + 1, c + 1),
                at(r, c),
                at(r + 1, c + 1),
                at(r, c + 1),
            ]);
        }
    }
    let count = positions.len() as u64;
    for _ in 0..600 {
        // Some with one grid corner, so big and clipped triangles cross the dense part.
        let a = random.below(u64::from(grid_vertices)) as u32;
        indices.extend([a, random.below(count) as u32, random.below(count) as u32]);
    }
    (positions, indices)
}

#[test]
fn setup_range_matches_the_old_loop_bit_for_bit() {
    let mut random = Random(0x0C41_7E5E);
    let (mut total, mut clipped) = (0, 0);
    for case in 0..24 {
        let (width, height) = [(160, 120), (97, 203), (640, 360)][case % 3];
        let viewport = Viewport::new(width, height).unwrap();
        let grid = SampleGrid::new(&viewport, Ssaa::ALL[case / 3 % 3]);
        let (columns, rows) = ((width as usize) / 3, (height as usize) / 3);
        let (positions, indices) = random_mesh(&mut random, columns, rows);
        let eye = Vec3::new(random.float(-0.2, 0.2), random.float(-0.2, 0.2), 1.2);
        let view = glam::camera::rh::view::look_at_mat4(eye, Vec3::ZERO, Vec3::Y);
        let projection =
            glam::camera::rh::proj::directx::perspective(0.9, width as f32 / height as f32, 0.5, 3.0);
        let vertices = vertex::transform(&positions, projection * view, &viewport);
        let triangle_count = indices.len() / 3;
        let mut parts = Vec::new();
        let mut at = 0;
        while at < triangle_count as u32 {
            let first = at + random.below(3) as u32 * random.below(40) as u32;
            let count = random.below(900) as u32;
            let material = (random.below(4) != 0).then(|| random.below(3) as usize);
            parts.push(Part { name: String::new(), first_triangle: first, triangle_count: count, material });
            at = first + count;
        }
        let input = SetupInput {
            item: case as u32,
            indices: &indices,
            vertices: &vertices,
            parts: &parts,
            default_material: 3,
            cull: CULLS[case % 3],
            mirrored: case % 2 == 1,
        };
        // Chunks of several sizes and offsets, the whole mesh among them.
        for _ in 0..4 {
            let start = random.below(triangle_count as u64 / 2) as usize;
            let end = (start + random.below(triangle_count as u64) as usize).min(triangle_count);
            for range in [start..end, 0..triangle_count] {
                let (old_triangles, old_weights) = old_setup_range(&input, range.clone(), &grid, &viewport);
                for wide in lane_widths() {
                    let new = setup_range_on(&input, range.clone(), &grid, &viewport, wide);
                    assert_eq!(new.triangles.len(), old_triangles.len(), "{}", wide.is_some());
                    for (new, old) in new.triangles.iter().zip(&old_triangles) {
                        assert_eq!(bits(new), bits(old), "{}", wide.is_some());
                    }
                    let weight_bits = |w: &[[Vec3; 3]]| {
                        w.iter().map(|c| c.map(|v| v.to_array().map(f32::to_bits))).collect::<Vec<_>>()
                    };
                    assert_eq!(weight_bits(&new.weights), weight_bits(&old_weights));
                }
                total += old_triangles.len();
                clipped += old_weights.len();
            }
        }
    }
    assert!(total > 50_000 && clipped > 500, "{total} {clipped}");
}

/// Eight triangles at a time in AVX2 lanes (`setup_lanes`) against one at a time,
/// on triangle soups of every size class: one-pixel ones (the batches' main
/// case), degenerate ones, slivers with a small box but corners too far apart
/// for the lanes' exact mask (whose batch goes one by one), large ones across
/// the image border, in runs of one material of every length mod 8.
#[test]
fn setup_in_lanes_matches_one_triangle_at_a_time() {
    let mut random = Random(0x1A4E_5E70);
    let Some(wide) = lane_widths().into_iter().flatten().next() else {
        return; // No AVX2 here: only the one-at-a-time setup runs.
    };
    let (mut kept, mut masked, mut far_small) = (0, 0, 0);
    for (case, (width, height)) in [(37, 23), (200, 130), (640, 360)].into_iter().cycle().take(18).enumerate()
    {
        let viewport = Viewport::new(width, height).unwrap();
        let grid = SampleGrid::new(&viewport, Ssaa::ALL[case % 3]);
        let mut vertices = vertex::ClipVertices::default();
        let mut indices = Vec::new();
        for triangle in 0..6_000u32 {
            let extent = [64, 64, 64, 200, 600, 3_000, 40_000][random.below(7) as usize];
            let mut corners = random_corners(&mut random, &grid, extent);
            match random.below(40) {
                0 => corners[2] = corners[random.below(2) as usize],
                // A sliver from far past the left edge to the image's first pixels:
                // its box is cut to a few samples.
                1..=4 => {
                    let y = random.below(u64::from(height) * 256) as i32;
                    corners[0] = ScreenVertex { x: -2_100 - random.below(20_000) as i32, y, ..corners[0] };
                    for corner in &mut corners[1..] {
                        corner.x = random.below(3 * 256) as i32;
                        corner.y = y + random.below(2 * 256 + 1) as i32 - 256;
                    }
                }
                // A wedge from near the guard band up and left of the image's
                // corner to a few samples' width there: its long edges' values at
                // the samples across the wedge exceed i32 (length · width > 2^31).
                5 => {
                    let far = 1_500_000 + random.below(500_000) as i32;
                    corners[0] = ScreenVertex { x: -far, y: -far - random.below(9_000) as i32, ..corners[0] };
                    let spread = 1024 / u64::from(grid.per_axis);
                    for corner in &mut corners[1..] {
                        (corner.x, corner.y) = (random.below(spread) as i32, random.below(spread) as i32);
                    }
                }
                _ => {}
            }
            for corner in corners {
                vertices.screen.push(corner);
                vertices.clip.push(Vec4::ONE);
                vertices.outcode.push(clip::Outcode::EMPTY);
            }
            indices.extend([3 * triangle, 3 * triangle + 1, 3 * triangle + 2]);
        }
        let mut parts = Vec::new();
        let mut at = 0;
        while at < 6_000 {
            let count = 1 + random.below(60) as u32;
            parts.push(Part {
                name: String::new(),
                first_triangle: at,
                triangle_count: count,
                material: Some(1),
            });
            at += count + random.below(3) as u32;
        }
        let input = SetupInput {
            item: 2,
            indices: &indices,
            vertices: &vertices,
            parts: &parts,
            default_material: 0,
            cull: CULLS[case / 3 % 3],
            mirrored: case / 9 == 1,
        };
        let one = setup_range_on(&input, 0..6_000, &grid, &viewport, None);
        let lanes = setup_range_on(&input, 0..6_000, &grid, &viewport, Some(wide));
        assert_eq!(lanes.triangles.len(), one.triangles.len(), "case {case}");
        for (lanes, one) in lanes.triangles.iter().zip(&one.triangles) {
            assert_eq!(bits(lanes), bits(one), "case {case}");
        }
        kept += one.triangles.len();
        masked += one.triangles.iter().filter(|t| t.coverage != 0).count();
        far_small += one
            .triangles
            .iter()
            .filter(|t| {
                t.coverage != 0 && (max3(t.x) - min3(t.x)).max(max3(t.y) - min3(t.y)) > EXACT_SPAN as i32
            })
            .count();
    }
    // Every kind, many times: kept big and masked small triangles, and small boxes
    // of far corners (each sends its batch one by one).
    assert!(kept > 20_000 && masked > 5_000 && far_small > 500, "{kept} {masked} {far_small}");
}

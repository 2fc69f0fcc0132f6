//! Property tests of the rasterizer (issue 8, section 5), with proptest.
//!
//! Triangles are given in pixel coordinates through a projection that maps
//! pixel `(x, y)` to clip space exactly: for power-of-two image sides and
//! coordinates on a 1/256-pixel grid (the rasterizer's fixed-point step, see
//! `raster::SUBPIXEL_BITS`) every float operation on the way is exact,
//! so the rasterizer sees the very points the test chose. Coverage is counted
//! with [`coverage_counts`], which runs the renderer's own setup, binning and
//! tile traversal with the depth test replaced by additive counting.
//!
//! What each property proves:
//! - `no_panic_on_any_triangle`: coordinates from 0 to ±1e30, NaN and infinity,
//!   image sizes 1×1 to 4096×4096: rendering (z-buffer and painter) succeeds
//!   with buffers of exactly the image size (bad corners drop their triangle), and
//!   binning never makes more tile entries than triangles × tiles.
//! - `split_triangle_covers_the_same_samples`: a triangle and the same triangle
//!   cut in two along a line from a vertex to a point of the opposite edge
//!   cover the same samples, each once (the top-left rule on the new edge).
//! - `closed_convex_mesh_is_watertight`: a random affine image of a sphere or
//!   cube (a closed convex polyhedron) hits every sample as often with front
//!   faces as with back faces, and every sample inside its silhouette at least
//!   once: no cracks, no double hits along shared edges. (Exactly once holds
//!   only before snapping: a face seen nearly edge-on can fold over its
//!   neighbour once its corners snap to 1/256 pixel, giving 2 + 2 hits.)
//! - `whole_pixel_translation_translates_the_image`: moving the geometry by
//!   whole pixels moves the coverage and the rendered pixels by as much.

use gimbal::mesh::primitives::{icosphere, uv_sphere};
use gimbal::mesh::{Mesh, MeshData, primitives::cube};
use gimbal::raster::coverage::coverage_counts;
use gimbal::raster::painter::render_painter;
use gimbal::raster::stats::setup_stats;
use gimbal::raster::{Background, Cull, DrawItem, Frame, Settings, Shading, Ssaa, render};
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use proptest::prelude::*;

/// Pixel `(x, y)` (x right, y down from the top row) → clip space, depth 0.5.
fn pixels_to_clip(width: u32, height: u32) -> Mat4 {
    Mat4::from_cols(
        Vec4::new(2.0 / width as f32, 0.0, 0.0, 0.0),
        Vec4::new(0.0, -2.0 / height as f32, 0.0, 0.0),
        Vec4::ZERO,
        Vec4::new(-1.0, 1.0, 0.5, 1.0),
    )
}

/// A frame drawing `mesh` (pixel coordinates after `model`) unlit in white.
fn frame<'a>(mesh: &'a Mesh, model: Mat4, size: (u32, u32), ssaa: Ssaa, cull: Cull) -> Frame<'a> {
    Frame {
        items: vec![DrawItem { mesh, model, shading: Shading::Unlit, color: Some(Vec3::ONE) }],
        view: Mat4::IDENTITY,
        projection: pixels_to_clip(size.0, size.1),
        lighting: Default::default(),
        settings: Settings { width: size.0, height: size.1, ssaa, background: Background::Transparent, cull },
    }
}

/// A mesh of independent triangles (three fresh vertices each).
fn triangles(corners: &[[Vec2; 3]]) -> Mesh {
    let positions: Vec<Vec3> = corners.iter().flatten().map(|p| p.extend(0.0)).collect();
    Mesh::new(MeshData {
        normals: vec![Vec3::Z; positions.len()],
        indices: (0..positions.len() as u32).collect(),
        positions,
        ..MeshData::default()
    })
    .unwrap()
}

fn ssaa() -> impl Strategy<Value = Ssaa> {
    prop_oneof![Just(Ssaa::X1), Just(Ssaa::X4), Just(Ssaa::X16)]
}

/// Any coordinate the issue asks for: small, huge up to ±1e30, exactly 0, NaN, ±∞.
fn wild_coordinate() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => -300.0f32..300.0,
        2 => (-30i32..=30, any::<bool>()).prop_map(|(e, neg)| {
            let magnitude = 10f32.powi(e);
            if neg { -magnitude } else { magnitude }
        }),
        2 => -1e30f32..1e30,
        1 => Just(0.0f32),
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => Just(f32::NEG_INFINITY),
    ]
}

/// Image sides from 1 to 4096, most of them small so the file runs in seconds.
fn side() -> impl Strategy<Value = u32> {
    prop_oneof![6 => 1u32..=96, 1 => 1u32..=4096]
}

/// Power-of-two sides (exact pixel ↔ clip arithmetic), 1 to 512.
fn pow2_side() -> impl Strategy<Value = u32> {
    (0u32..=9).prop_map(|e| 1 << e)
}

/// A point on the 1/16-pixel grid, up to 64 pixels outside a `width × height` image.
fn grid_point(width: u32, height: u32) -> impl Strategy<Value = Vec2> {
    let x = -1024i32..((width as i32 + 64) * 16);
    let y = -1024i32..((height as i32 + 64) * 16);
    (x, y).prop_map(|(x, y)| Vec2::new(x as f32 / 16.0, y as f32 / 16.0))
}

fn grid_triangle(width: u32, height: u32) -> impl Strategy<Value = [Vec2; 3]> {
    [grid_point(width, height), grid_point(width, height), grid_point(width, height)]
}

/// Samples per image row and column.
fn sample_size(size: (u32, u32), ssaa: Ssaa) -> (usize, usize) {
    let n = ssaa.per_axis() as usize;
    (size.0 as usize * n, size.1 as usize * n)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn no_panic_on_any_triangle(
        coordinates in prop::collection::vec([wild_coordinate(), wild_coordinate(), wild_coordinate()], 3..=12),
        scale in prop_oneof![Just(1.0f32), Just(1e30f32), Just(1e-30f32)],
        width in side(),
        height in side(),
        cull in prop_oneof![Just(Cull::None), Just(Cull::Back), Just(Cull::Front)],
    ) {
        let count = coordinates.len() / 3 * 3;
        let positions: Vec<Vec3> = coordinates[..count].iter().map(|c| Vec3::from_array(*c)).collect();
        let finite = positions.iter().all(|p| p.is_finite());
        let built = Mesh::new(MeshData {
            normals: vec![Vec3::Z; positions.len()],
            indices: (0..count as u32).collect(),
            positions,
            ..MeshData::default()
        });
        // A non-finite vertex cannot be in a mesh at all; huge finite ones times the
        // 1e30 scale still overflow to infinite clip coordinates below.
        prop_assert_eq!(built.is_ok(), finite);
        let Ok(mesh) = built else { return Ok(()) };
        // X1 keeps a 4096 × 4096 frame cheap; the sample grid is tested below.
        let ssaa = if width * height > 1 << 16 { Ssaa::X1 } else { Ssaa::X4 };
        let frame = frame(&mesh, Mat4::from_scale(Vec3::splat(scale)), (width, height), ssaa, cull);
        // The mesh is well formed (indices in range, one normal a vertex), so it must
        // render: a triangle with a non-finite or unprojectable corner is dropped.
        match render(&frame) {
            Ok(rendered) => {
                prop_assert_eq!((rendered.color.width(), rendered.color.height()), (width, height));
                prop_assert_eq!(rendered.depth.depth.len(), width as usize * height as usize);
                let painted = render_painter(&frame).expect("the painter accepts what the z-buffer accepted");
                prop_assert_eq!((painted.width(), painted.height()), (width, height));
                let stats = setup_stats(&frame).expect("setup accepts what render accepted");
                prop_assert!(stats.bin_entries <= stats.rasterized * stats.tiles, "{stats:?}");
            }
            Err(error) => prop_assert!(false, "a well-formed mesh was refused: {error}"),
        }
    }

    #[test]
    fn split_triangle_covers_the_same_samples(
        (size, corners) in (pow2_side(), pow2_side())
            .prop_flat_map(|size| (Just(size), grid_triangle(size.0, size.1))),
        sixteenths in 1u32..16,
        ssaa in ssaa(),
    ) {
        let [a, b, c] = corners;
        // P on BC: 1/16 of a 1/16-pixel step is 1/256 pixel, exactly representable.
        let p = b + (c - b) * (sixteenths as f32 / 16.0);
        let whole = triangles(&[[a, b, c]]);
        let halves = triangles(&[[a, b, p], [a, p, c]]);
        let whole = coverage_counts(&frame(&whole, Mat4::IDENTITY, size, ssaa, Cull::None)).unwrap();
        let halves = coverage_counts(&frame(&halves, Mat4::IDENTITY, size, ssaa, Cull::None)).unwrap();
        let (columns, _) = sample_size(size, ssaa);
        for (i, (w, h)) in whole.iter().zip(&halves).enumerate() {
            prop_assert_eq!(w, h, "sample ({}, {}) of {:?} split at {:?}", i % columns, i / columns, corners, p);
        }
    }

    #[test]
    fn closed_convex_mesh_is_watertight(
        shape in 0u32..3,
        detail in 3u32..24,
        columns in prop::array::uniform3(prop::array::uniform3(-1.0f32..1.0)),
        centre in (0.3f32..0.7, 0.3f32..0.7),
        width in 48u32..200,
        height in 48u32..200,
        ssaa in ssaa(),
    ) {
        let linear = Mat3::from_cols_array_2d(&columns);
        // A near-singular map flattens the solid into a sliver; still closed, but skip it.
        prop_assume!(linear.determinant().abs() > 0.05);
        let mesh = match shape {
            0 => uv_sphere(detail, detail.max(2)).unwrap(),
            1 => icosphere(detail % 4).unwrap(),
            _ => cube(),
        };
        // Screen x and y come from the first two rows (depth is dropped): fit the unit
        // solid's shadow, at most the rows' absolute sums wide, inside the image, and
        // skip maps that flatten it into a sliver with no inside to test.
        let (x_row, y_row) = (linear.row(0), linear.row(1));
        let reach = x_row.abs().element_sum().max(y_row.abs().element_sum());
        prop_assume!(x_row.cross(y_row).length() > 0.1 * reach * reach);
        // The centre is at least 0.3 of a side from each border.
        let radius = 0.29 * width.min(height) as f32 / reach;
        let model = Mat4::from_translation(Vec3::new(centre.0 * width as f32, centre.1 * height as f32, 0.0))
            * Mat4::from_scale(Vec3::splat(radius))
            * Mat4::from_mat3(linear);
        let size = (width, height);
        let front = coverage_counts(&frame(&mesh, model, size, ssaa, Cull::Back)).unwrap();
        let back = coverage_counts(&frame(&mesh, model, size, ssaa, Cull::Front)).unwrap();
        let (columns, rows) = sample_size(size, ssaa);
        let covered = |x: usize, y: usize| front[y * columns + x] + back[y * columns + x] > 0;
        for y in 1..rows - 1 {
            for x in 1..columns - 1 {
                let i = y * columns + x;
                // Every ray through a closed surface leaves it as often as it enters, and
                // shared edges are snapped once: front and back hits agree at every sample.
                prop_assert_eq!(front[i], back[i], "sample ({}, {}): a crack or a double hit", x, y);
                // Off the silhouette's edge (all four neighbours covered too) both sides cover it.
                if covered(x, y) && covered(x - 1, y) && covered(x + 1, y) && covered(x, y - 1) && covered(x, y + 1) {
                    prop_assert!(front[i] >= 1, "hole at sample ({x}, {y})");
                }
            }
        }
        // A coarse solid seen edge-on may have no inside sample, but it always covers some.
        prop_assert!(front.iter().any(|&n| n > 0), "the solid covers no sample; the test would prove nothing");
    }

    #[test]
    fn whole_pixel_translation_translates_the_image(
        (size, corners) in (pow2_side(), pow2_side())
            .prop_flat_map(|size| (Just(size), prop::collection::vec(grid_triangle(size.0, size.1), 1..4))),
        shift in (-32i32..=32, -32i32..=32),
        ssaa in ssaa(),
    ) {
        let offset = Vec2::new(shift.0 as f32, shift.1 as f32);
        let moved: Vec<[Vec2; 3]> = corners.iter().map(|t| t.map(|p| p + offset)).collect();
        let (original, moved) = (triangles(&corners), triangles(&moved));
        let original_frame = frame(&original, Mat4::IDENTITY, size, ssaa, Cull::None);
        let moved_frame = frame(&moved, Mat4::IDENTITY, size, ssaa, Cull::None);
        let n = ssaa.per_axis() as i32;
        let (columns, rows) = sample_size(size, ssaa);
        let before = coverage_counts(&original_frame).unwrap();
        let after = coverage_counts(&moved_frame).unwrap();
        for y in 0..rows as i32 {
            for x in 0..columns as i32 {
                let (tx, ty) = (x + shift.0 * n, y + shift.1 * n);
                if (0..columns as i32).contains(&tx) && (0..rows as i32).contains(&ty) {
                    let (from, to) = (y as usize * columns + x as usize, ty as usize * columns + tx as usize);
                    prop_assert_eq!(before[from], after[to], "sample ({}, {}) moved by {:?}", x, y, shift);
                }
            }
        }
        let (before, after) = (render(&original_frame).unwrap().color, render(&moved_frame).unwrap().color);
        for y in 0..size.1 as i32 {
            for x in 0..size.0 as i32 {
                let (tx, ty) = (x + shift.0, y + shift.1);
                // tiny-skia's `pixel` checks the index, not each coordinate: check them here.
                if !(0..size.0 as i32).contains(&tx) || !(0..size.1 as i32).contains(&ty) {
                    continue;
                }
                if let (Some(from), Some(to)) = (before.pixel(x as u32, y as u32), after.pixel(tx as u32, ty as u32)) {
                    prop_assert_eq!(from, to, "pixel ({}, {}) moved by {:?}", x, y, shift);
                }
            }
        }
    }
}

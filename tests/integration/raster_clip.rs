//! Clipping: the near plane, geometry behind the camera, huge triangles, broken matrices.

use crate::raster_support::*;
use gimbal::mesh::Mesh;
use gimbal::raster::coverage::coverage_counts;
use gimbal::raster::{Ssaa, render};
use glam::{Mat4, Vec2, Vec3, Vec4};

/// Signed distances of point `p` to the edges of a convex polygon (screen space,
/// either winding): positive inside. Returns the smallest.
fn inside_margin(polygon: &[Vec2], p: Vec2) -> f32 {
    let area: f32 = (0..polygon.len())
        .map(|i| {
            let (a, b) = (polygon[i], polygon[(i + 1) % polygon.len()]);
            a.x * b.y - a.y * b.x
        })
        .sum();
    let sign = area.signum();
    (0..polygon.len())
        .map(|i| {
            let (a, b) = (polygon[i], polygon[(i + 1) % polygon.len()]);
            let edge = b - a;
            sign * (edge.x * (p.y - a.y) - edge.y * (p.x - a.x)) / edge.length()
        })
        .fold(f32::INFINITY, f32::min)
}

#[test]
fn triangle_crossing_the_near_plane_covers_the_pixels_of_its_front_part() {
    // Camera at the origin looking down −z, near 1. One corner is behind the camera.
    let (w, h) = (120u32, 90u32);
    let projection = glam::camera::rh::proj::directx::perspective(1.2, w as f32 / h as f32, 1.0, 50.0);
    let corners = [Vec3::new(-2.0, -1.0, -4.0), Vec3::new(2.5, -0.5, -3.0), Vec3::new(0.5, 1.5, 2.0)];
    let tri = mesh(corners.to_vec(), vec![0, 1, 2], Vec3::Z);
    let counts =
        coverage_counts(&frame(&[&tri], Mat4::IDENTITY, projection, settings(w, h, Ssaa::X1))).unwrap();
    // Oracle: clip by hand against z = −1 (the near plane in view space), then project.
    let mut polygon3 = Vec::new();
    for i in 0..3 {
        let (a, b) = (corners[i], corners[(i + 1) % 3]);
        let (da, db) = (-1.0 - a.z, -1.0 - b.z); // ≥ 0 in front of the near plane
        if da >= 0.0 {
            polygon3.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            polygon3.push(a + (b - a) * (da / (da - db)));
        }
    }
    assert_eq!(polygon3.len(), 4);
    let viewport = gimbal::raster::Viewport::new(w, h).unwrap();
    let polygon: Vec<Vec2> = polygon3
        .iter()
        .map(|p| {
            let s = viewport.project(projection, *p).unwrap();
            Vec2::new(s.x, s.y)
        })
        .collect();
    let (mut inside, mut outside) = (0, 0);
    for y in 0..h {
        for x in 0..w {
            let margin = inside_margin(&polygon, Vec2::new(x as f32 + 0.5, y as f32 + 0.5));
            let count = counts[(y * w + x) as usize];
            assert!(count <= 1);
            if margin > 0.01 {
                inside += 1;
                assert_eq!(count, 1, "pixel ({x}, {y}) should be covered");
            } else if margin < -0.01 {
                outside += 1;
                assert_eq!(count, 0, "pixel ({x}, {y}) should be empty");
            }
        }
    }
    assert!(inside > 1000 && outside > 1000, "{inside} {outside}");
}

#[test]
fn triangle_wholly_behind_the_camera_draws_nothing() {
    let projection = glam::camera::rh::proj::directx::perspective(1.0, 1.0, 0.1, 50.0);
    // Behind (z > 0): its projection through w < 0 would land on screen if not clipped.
    let tri = mesh(
        vec![Vec3::new(-1.0, -1.0, 2.0), Vec3::new(1.0, -1.0, 2.0), Vec3::new(0.0, 1.0, 2.0)],
        vec![0, 1, 2],
        Vec3::Z,
    );
    let rendered = render(&frame(&[&tri], Mat4::IDENTITY, projection, settings(64, 64, Ssaa::X4))).unwrap();
    assert!(rendered.color.data().iter().all(|&b| b == 0));
    // Beyond the far plane: also nothing.
    let far = mesh(
        vec![Vec3::new(-9.0, -9.0, -60.0), Vec3::new(9.0, -9.0, -60.0), Vec3::new(0.0, 9.0, -60.0)],
        vec![0, 1, 2],
        Vec3::Z,
    );
    let rendered = render(&frame(&[&far], Mat4::IDENTITY, projection, settings(64, 64, Ssaa::X4))).unwrap();
    assert!(rendered.color.data().iter().all(|&b| b == 0));
}

#[test]
fn triangle_a_thousand_times_larger_than_the_screen_fills_it_once() {
    let (w, h) = (96u32, 64u32);
    // Orthographic: the screen is 96 × 64 units; the triangle spans ~100 000 units.
    let huge = mesh(
        vec![
            Vec3::new(-48_000.0, -32_000.0, 0.0),
            Vec3::new(96_000.0, -32_000.0, 0.0),
            Vec3::new(-48_000.0, 64_000.0, 0.0),
        ],
        vec![0, 1, 2],
        Vec3::Z,
    );
    for ssaa in [Ssaa::X1, Ssaa::X16] {
        let counts =
            coverage_counts(&frame(&[&huge], Mat4::IDENTITY, pixel_ortho(w, h), settings(w, h, ssaa)))
                .unwrap();
        assert!(counts.iter().all(|&c| c == 1), "{ssaa:?}");
    }
    // In perspective, in the plane z = −3 − x/1000, with two corners behind the
    // camera (z = +1): clipped by the near plane far off screen, still the full screen.
    let projection = glam::camera::rh::proj::directx::perspective(1.0, 1.5, 0.1, 100.0);
    let through = mesh(
        vec![
            Vec3::new(-4000.0, -4000.0, 1.0),
            Vec3::new(8000.0, -4000.0, -11.0),
            Vec3::new(-4000.0, 8000.0, 1.0),
        ],
        vec![0, 1, 2],
        Vec3::Z,
    );
    let counts =
        coverage_counts(&frame(&[&through], Mat4::IDENTITY, projection, settings(w, h, Ssaa::X4))).unwrap();
    assert!(counts.iter().all(|&c| c == 1));
}

#[test]
fn two_huge_triangles_sharing_a_clipped_edge_stay_watertight() {
    // A giant quad crossing the near plane, split along its diagonal: every new
    // vertex on the shared edge is computed from the same inside vertex.
    let (w, h) = (80u32, 60u32);
    let projection = glam::camera::rh::proj::directx::perspective(1.3, w as f32 / h as f32, 0.2, 100.0);
    let view =
        glam::camera::rh::view::look_at_mat4(Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.3, 0.8, -1.0), Vec3::Y);
    let floor = mesh(
        vec![
            Vec3::new(-900.0, 0.0, 700.0),
            Vec3::new(800.0, 0.0, 900.0),
            Vec3::new(700.0, 0.0, -950.0),
            Vec3::new(-850.0, 0.0, -800.0),
        ],
        vec![0, 1, 2, 0, 2, 3],
        Vec3::Y,
    );
    let counts = coverage_counts(&frame(&[&floor], view, projection, settings(w, h, Ssaa::X4))).unwrap();
    assert_at_most_once(&counts, "clipped floor");
    // The floor covers the lower half of the view (below the horizon) without holes:
    // each sample row is either all 0 (sky, far plane) or all 1 (floor).
    let width = (w * 2) as usize;
    let mut floor_rows = 0;
    for row in counts.chunks(width) {
        let sum: u32 = row.iter().sum();
        if sum == width as u32 {
            floor_rows += 1;
        }
    }
    assert!(floor_rows > 20, "{floor_rows}");
    assert_eq!(counts[counts.len() - 1], 1);
}

#[test]
fn non_finite_matrices_and_vertices_render_nothing_without_panicking() {
    let tri = rect(-0.5, -0.5, 0.5, 0.5, -2.0);
    let projection = glam::camera::rh::proj::directx::perspective(1.0, 1.0, 0.1, 50.0);
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let broken = Mat4::from_cols(Vec4::new(bad, 0.0, 0.0, 0.0), Vec4::Y, Vec4::Z, Vec4::W);
        for (view, projection) in [(broken, projection), (Mat4::IDENTITY, broken * projection)] {
            let rendered = render(&frame(&[&tri], view, projection, settings(32, 32, Ssaa::X4))).unwrap();
            assert!(rendered.color.data().iter().all(|&b| b == 0), "{bad}");
        }
        let mut f = frame(&[&tri], Mat4::IDENTITY, projection, settings(32, 32, Ssaa::X1));
        f.items[0].model = Mat4::from_scale(Vec3::new(1.0, bad, 1.0));
        f.items[0].shading = gimbal::raster::Shading::Phong;
        render(&f).unwrap();
    }
    // An all-zero projection: every w is 0, nothing divides by it.
    let rendered = render(&frame(&[&tri], Mat4::IDENTITY, Mat4::ZERO, settings(16, 16, Ssaa::X1))).unwrap();
    assert!(rendered.color.data().iter().all(|&b| b == 0));
}

#[test]
fn invalid_meshes_are_errors_not_panics() {
    // A mesh the rasterizer could not index cannot be built: `Mesh::new` refuses it,
    // so `render` never sees one.
    let mut bad = rect(0.0, 0.0, 1.0, 1.0, 0.0).into_data();
    bad.indices[4] = 17;
    let error = Mesh::new(bad).unwrap_err();
    assert_eq!(error.to_string(), "invalid mesh: index 17 at position 4 is not below 4");
    let mut short = rect(0.0, 0.0, 1.0, 1.0, 0.0).into_data();
    short.normals.pop();
    assert_eq!(Mesh::new(short).unwrap_err().to_string(), "invalid mesh: 3 normals for 4 positions");
    let mut ragged = rect(0.0, 0.0, 1.0, 1.0, 0.0).into_data();
    ragged.indices.pop();
    assert_eq!(Mesh::new(ragged).unwrap_err().to_string(), "invalid mesh: 5 indices is not a multiple of 3");
}

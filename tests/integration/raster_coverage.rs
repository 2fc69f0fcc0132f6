//! Watertightness: shared edges and vertices cover every inside sample exactly once.

use crate::raster_support::*;
use gimbal::raster::coverage::coverage_counts;
use gimbal::raster::{Cull, Ssaa};
use glam::{Mat4, Vec3};

#[test]
fn subdivided_quad_covers_exactly_what_two_triangles_cover() {
    // Corners on the 1/256-pixel grid in orthographic: the fine mesh's outline is
    // exactly the outline of the two-triangle quad, so the counts must be identical.
    let (w, h) = (150, 110);
    let coarse = rect(10.25, 7.5, 139.75, 101.0, 0.0);
    let fine = grid(10.25, 7.5, 139.75, 101.0, 0.0, 32);
    for ssaa in [Ssaa::X1, Ssaa::X4] {
        let s = settings(w, h, ssaa);
        let expected = coverage_counts(&frame(&[&coarse], Mat4::IDENTITY, pixel_ortho(w, h), s)).unwrap();
        let counts = coverage_counts(&frame(&[&fine], Mat4::IDENTITY, pixel_ortho(w, h), s)).unwrap();
        assert_at_most_once(&expected, "coarse quad");
        assert_at_most_once(&counts, "subdivided quad");
        assert_eq!(counts, expected, "{ssaa:?}");
        assert!(counts.iter().filter(|&&c| c == 1).count() > 10_000);
    }
}

#[test]
fn subdivided_quad_in_perspective_has_no_cracks_or_double_hits() {
    // Inner vertices land at arbitrary subpixel positions; every sample well inside
    // the outline must be covered once, none twice.
    let (w, h) = (200, 150);
    let fine = grid(-1.0, -1.0, 1.0, 1.0, 0.0, 40);
    let view = glam::camera::rh::view::look_at_mat4(Vec3::new(0.3, -1.7, 2.1), Vec3::ZERO, Vec3::Y);
    let projection = glam::camera::rh::proj::directx::perspective(0.9, w as f32 / h as f32, 0.1, 10.0);
    let counts = coverage_counts(&frame(&[&fine], view, projection, settings(w, h, Ssaa::X1))).unwrap();
    assert_at_most_once(&counts, "perspective grid");
    // Compare with the two-triangle quad away from its outline (1 px band).
    let coarse = rect(-1.0, -1.0, 1.0, 1.0, 0.0);
    let outline = coverage_counts(&frame(&[&coarse], view, projection, settings(w, h, Ssaa::X1))).unwrap();
    let mut inside = 0;
    for y in 1..h as usize - 1 {
        for x in 1..w as usize - 1 {
            let all_inside = (-1..=1).all(|dy: isize| {
                (-1..=1).all(|dx: isize| {
                    outline[(y as isize + dy) as usize * w as usize + (x as isize + dx) as usize] == 1
                })
            });
            if all_inside {
                inside += 1;
                assert_eq!(counts[y * w as usize + x], 1, "crack at ({x}, {y})");
            }
        }
    }
    assert!(inside > 5000, "the quad should cover a good part of the image ({inside})");
}

#[test]
fn fan_of_64_triangles_covers_its_disc_once() {
    let (w, h) = (120, 120);
    let centre = Vec3::new(60.3, 59.7, 0.0);
    let mut positions = vec![centre];
    for k in 0..64 {
        let angle = 2.0 * std::f32::consts::PI * k as f32 / 64.0;
        positions.push(centre + Vec3::new(libm::cosf(angle), libm::sinf(angle), 0.0) * 50.0);
    }
    let indices: Vec<u32> = (0..64).flat_map(|k| [0, 1 + k, 1 + (k + 1) % 64]).collect();
    let fan = mesh(positions.clone(), indices, Vec3::Z);
    for ssaa in [Ssaa::X1, Ssaa::X16] {
        let counts =
            coverage_counts(&frame(&[&fan], Mat4::IDENTITY, pixel_ortho(w, h), settings(w, h, ssaa)))
                .unwrap();
        assert_at_most_once(&counts, "fan");
        let n = ssaa.per_axis() as usize;
        // Every sample within 48 px of the centre (inside the 64-gon of radius 50) is hit once.
        let mut checked = 0;
        for sy in 0..h as usize * n {
            for sx in 0..w as usize * n {
                let x = (sx as f32 + 0.5) / n as f32;
                let y = h as f32 - (sy as f32 + 0.5) / n as f32;
                if (x - centre.x).hypot(y - centre.y) < 48.0 {
                    checked += 1;
                    assert_eq!(counts[sy * w as usize * n + sx], 1, "sample ({sx}, {sy}) of {ssaa:?}");
                }
            }
        }
        assert!(checked > 7000);
    }
}

#[test]
fn sphere_covers_its_silhouette_once_from_the_front_and_twice_with_both_sides() {
    let (w, h) = (160, 120);
    let ball = sphere(1.0, 48, 24);
    let view = glam::camera::rh::view::look_at_mat4(Vec3::new(0.4, 0.9, 3.2), Vec3::ZERO, Vec3::Y);
    let projection = glam::camera::rh::proj::directx::perspective(0.8, w as f32 / h as f32, 0.1, 20.0);
    let mut front = settings(w, h, Ssaa::X1);
    front.cull = Cull::Back;
    let once = coverage_counts(&frame(&[&ball], view, projection, front)).unwrap();
    assert_at_most_once(&once, "front of sphere");
    let both = coverage_counts(&frame(&[&ball], view, projection, settings(w, h, Ssaa::X1))).unwrap();
    let mut back = front;
    back.cull = Cull::Front;
    let behind = coverage_counts(&frame(&[&ball], view, projection, back)).unwrap();
    assert_at_most_once(&behind, "back of sphere");
    // Inside the silhouette, front and back each cover once: 2 in total, and exactly
    // where the front covers (a closed mesh: same outline from both sides).
    for i in 0..once.len() {
        assert_eq!(both[i], once[i] + behind[i]);
    }
    assert_eq!(once, behind, "a closed surface has the same silhouette front and back");
    assert!(once.iter().filter(|&&c| c == 1).count() > 3000);
}

#[test]
fn culling_follows_object_space_winding_even_under_a_mirror() {
    // A quad counter-clockwise towards the camera: kept by back-face culling, dropped
    // by front-face culling; mirrored in x (det < 0) it is still the same face.
    let (w, h) = (20, 20);
    let quad = rect(-0.5, -0.5, 0.5, 0.5, 0.0);
    let projection = glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    for model in [Mat4::IDENTITY, Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0))] {
        for (cull, expected) in [(Cull::Back, 100), (Cull::Front, 0), (Cull::None, 100)] {
            let mut s = settings(w, h, Ssaa::X1);
            s.cull = cull;
            let mut f = frame(&[&quad], Mat4::IDENTITY, projection, s);
            f.items[0].model = model;
            let covered: u32 = coverage_counts(&f).unwrap().iter().sum();
            assert_eq!(covered, expected, "{cull:?} with model {model}");
        }
    }
}

//! Exact pixel bounds, the top-left fill rule and supersampled coverage, by hand.

use crate::raster_support::*;
use gimbal::raster::coverage::coverage_counts;
use gimbal::raster::{RenderError, Ssaa, render};
use glam::{Mat4, Vec3};

/// Pixels with count 1, as the inclusive rectangle they span (and checks it is full).
fn covered_rect(counts: &[u32], width: usize) -> (usize, usize, usize, usize) {
    let covered: Vec<(usize, usize)> =
        counts.iter().enumerate().filter(|(_, c)| **c > 0).map(|(i, _)| (i % width, i / width)).collect();
    let x0 = covered.iter().map(|p| p.0).min().unwrap();
    let x1 = covered.iter().map(|p| p.0).max().unwrap();
    let y0 = covered.iter().map(|p| p.1).min().unwrap();
    let y1 = covered.iter().map(|p| p.1).max().unwrap();
    assert_eq!(covered.len(), (x1 - x0 + 1) * (y1 - y0 + 1), "the covered set is not a full rectangle");
    assert!(counts.iter().all(|&c| c <= 1));
    (x0, y0, x1, y1)
}

#[test]
fn square_in_perspective_covers_the_rectangle_computed_by_hand() {
    // Vertical fov 90° (tan 45° = 1), aspect 1, 100×100, the square at z = −2:
    // ndc = x / 2, pixel x = (ndc + 1)·50 = 25x + 50, pixel y = 50 − 25y.
    // x ∈ [−0.3, 0.5] → pixel 42.5 .. 62.5: both edges through pixel centres.
    // The left edge owns its centres (column 42), the right does not (62): 42..=61.
    // y ∈ [−0.3, 0.5] → pixel rows 57.5 (bottom) .. 37.5 (top): the top edge owns
    // row 37, the bottom edge does not own row 57: rows 37..=56.
    let square = rect(-0.3, -0.3, 0.5, 0.5, -2.0);
    let projection =
        glam::camera::rh::proj::directx::perspective(std::f32::consts::FRAC_PI_2, 1.0, 0.5, 10.0);
    let counts =
        coverage_counts(&frame(&[&square], Mat4::IDENTITY, projection, settings(100, 100, Ssaa::X1)))
            .unwrap();
    assert_eq!(covered_rect(&counts, 100), (42, 37, 61, 56));

    // Off the centres: x ∈ [−0.61, 0.23] → 34.75 .. 55.75 → centres 35.5 ..= 55.5;
    // y ∈ [−0.07, 0.77] → rows 51.75 .. 30.75 → centres 31.5 ..= 51.5.
    let square = rect(-1.22, -0.14, 0.46, 1.54, -4.0); // same ndc at twice the distance
    let counts =
        coverage_counts(&frame(&[&square], Mat4::IDENTITY, projection, settings(100, 100, Ssaa::X1)))
            .unwrap();
    assert_eq!(covered_rect(&counts, 100), (35, 31, 55, 51));
}

#[test]
fn square_in_orthographic_covers_the_rectangle_computed_by_hand() {
    // ortho x ∈ −2..2 over 80 px: pixel x = (x/2 + 1)·40 = 20x + 40; y: 40 − 20y.
    // x ∈ [−1, 1.05] → 20 .. 61 → centres 20.5 ..= 60.5 → columns 20..=60.
    // y ∈ [−0.5, 0.8] → rows 50 .. 24 → centres 24.5 ..= 49.5 → rows 24..=49.
    let square = rect(-1.0, -0.5, 1.05, 0.8, -3.0);
    let projection = glam::camera::rh::proj::directx::orthographic(-2.0, 2.0, -2.0, 2.0, 0.0, 10.0);
    let counts =
        coverage_counts(&frame(&[&square], Mat4::IDENTITY, projection, settings(80, 80, Ssaa::X1))).unwrap();
    assert_eq!(covered_rect(&counts, 80), (20, 24, 60, 49));
    // The rendered depth is the NDC depth of z = −3 with near 0, far 10: 0.3.
    let rendered =
        render(&frame(&[&square], Mat4::IDENTITY, projection, settings(80, 80, Ssaa::X1))).unwrap();
    assert!((rendered.depth.depth[30 * 80 + 30] - 0.3).abs() < 1e-6);
    assert_eq!(rendered.depth.depth[0], f32::INFINITY);
}

#[test]
fn edges_through_pixel_centres_obey_the_top_left_rule() {
    // Pixel space (pixel_ortho): corners at centres (2.5, 2.5), (10.5, 2.5), (2.5, 10.5).
    // The top edge (y = 2.5) and the left edge (x = 2.5) own their centres; the
    // hypotenuse x + y = 13 is a right edge and does not: the triangle covers the
    // pixels with x ≥ 2, y ≥ 2, x + y < 12.
    let (w, h) = (14u32, 14u32);
    let flip = |x: f32, y: f32| Vec3::new(x, h as f32 - y, 0.0);
    let upper = mesh(vec![flip(2.5, 2.5), flip(10.5, 2.5), flip(2.5, 10.5)], vec![0, 2, 1], Vec3::Z);
    let lower = mesh(vec![flip(10.5, 2.5), flip(10.5, 10.5), flip(2.5, 10.5)], vec![0, 2, 1], Vec3::Z);
    let counts =
        coverage_counts(&frame(&[&upper], Mat4::IDENTITY, pixel_ortho(w, h), settings(w, h, Ssaa::X1)))
            .unwrap();
    for y in 0..h as usize {
        for x in 0..w as usize {
            let expected = u32::from(x >= 2 && y >= 2 && x + y < 12);
            assert_eq!(counts[y * w as usize + x], expected, "pixel ({x}, {y})");
        }
    }
    // With its partner across the hypotenuse: the square 2..=9 once (the right edge
    // x = 10.5 and the bottom edge y = 10.5 own nothing).
    let both = coverage_counts(&frame(
        &[&upper, &lower],
        Mat4::IDENTITY,
        pixel_ortho(w, h),
        settings(w, h, Ssaa::X1),
    ))
    .unwrap();
    for y in 0..h as usize {
        for x in 0..w as usize {
            let expected = u32::from((2..=9).contains(&x) && (2..=9).contains(&y));
            assert_eq!(both[y * w as usize + x], expected, "pixel ({x}, {y})");
        }
    }
}

#[test]
fn supersampled_alpha_is_the_fraction_of_samples_covered() {
    // A white rectangle from x = 0 to x = 1.3 px, full height. Pixel column 1 has
    // sample columns at 1.25, 1.75 (4×): one of two inside → alpha ½ → 128; at 16×
    // 1.125, 1.375, 1.625, 1.875: one of four → ¼ → round(63.75) = 64.
    let (w, h) = (4u32, 4u32);
    let bar = rect(0.0, 0.0, 1.3, 4.0, 0.0);
    for (ssaa, alpha) in [(Ssaa::X1, 0u8), (Ssaa::X4, 128), (Ssaa::X16, 64)] {
        let rendered =
            render(&frame(&[&bar], Mat4::IDENTITY, pixel_ortho(w, h), settings(w, h, ssaa))).unwrap();
        let a = alphas(&rendered.color);
        for y in 0..h as usize {
            assert_eq!(a[y * 4..y * 4 + 4], [255, alpha, 0, 0], "{ssaa:?} row {y}");
            let p = rendered.color.pixel(1, y as u32).unwrap();
            // Premultiplied white: every channel equals alpha.
            assert_eq!((p.red(), p.green(), p.blue()), (alpha, alpha, alpha));
        }
    }
}

#[test]
fn transparent_background_is_zero_and_a_color_background_is_its_srgb() {
    let nothing = rect(0.0, 0.0, 0.0, 0.0, 0.0);
    let rendered =
        render(&frame(&[&nothing], Mat4::IDENTITY, pixel_ortho(8, 8), settings(8, 8, Ssaa::X4))).unwrap();
    assert!(rendered.color.data().iter().all(|&b| b == 0));
    let mut s = settings(8, 8, Ssaa::X4);
    let background = gimbal::color::LinearRgba::parse_hex("#336699").unwrap();
    s.background = gimbal::raster::Background::Color(background);
    let rendered = render(&frame(&[&nothing], Mat4::IDENTITY, pixel_ortho(8, 8), s)).unwrap();
    for p in rendered.color.pixels() {
        assert_eq!((p.red(), p.green(), p.blue(), p.alpha()), (0x33, 0x66, 0x99, 255));
    }
}

#[test]
fn bad_sizes_are_rejected_and_the_largest_is_accepted() {
    let nothing = rect(0.0, 0.0, 0.0, 0.0, 0.0);
    for (w, h) in [(0, 10), (10, 0), (16385, 1), (1, 16385)] {
        let error = render(&frame(&[&nothing], Mat4::IDENTITY, pixel_ortho(1, 1), settings(w, h, Ssaa::X1)))
            .unwrap_err();
        assert_eq!(error, RenderError::BadSize { width: w, height: h, max: 16384 });
    }
    let wide = render(&frame(&[&nothing], Mat4::IDENTITY, pixel_ortho(1, 1), settings(16384, 1, Ssaa::X16)))
        .unwrap();
    assert_eq!(wide.color.width(), 16384);
}

//! The painter's algorithm: sorting makes submission order irrelevant for
//! separated triangles, intersecting triangles come out wrong where the
//! z-buffer is right, and clipping, culling and shading agree with the z-buffer.

use gimbal::color::{LinearRgba, linear_to_srgb8};
use gimbal::light::{Light, Lighting};
use gimbal::mesh::{Material, Mesh, MeshData, Part};
use gimbal::raster::painter::render_painter;
use gimbal::raster::{Background, Cull, DrawItem, Frame, RenderError, Settings, Shading, Ssaa, render};
use glam::camera::rh::proj::directx::{orthographic, perspective};
use glam::{Mat4, Vec3};
use tiny_skia::Pixmap;

const RED: Vec3 = Vec3::X;
const BLUE: Vec3 = Vec3::Z;
const SIZE: u32 = 64;

fn triangle(a: Vec3, b: Vec3, c: Vec3) -> Mesh {
    Mesh::new(MeshData {
        positions: vec![a, b, c],
        normals: vec![Vec3::Z; 3],
        indices: vec![0, 1, 2],
        ..MeshData::default()
    })
    .unwrap()
}

fn unlit(mesh: &Mesh, color: Vec3) -> DrawItem<'_> {
    DrawItem { mesh, model: Mat4::IDENTITY, shading: Shading::Unlit, color: Some(color) }
}

/// Camera at the origin looking down −Z, orthographic over −1..1, depth 0..10.
fn ortho_frame<'a>(items: Vec<DrawItem<'a>>) -> Frame<'a> {
    Frame {
        items,
        view: Mat4::IDENTITY,
        projection: orthographic(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0),
        lighting: Lighting::default(),
        settings: Settings { width: SIZE, height: SIZE, ssaa: Ssaa::X1, ..Settings::default() },
    }
}

fn rgba(pixmap: &Pixmap, x: u32, y: u32) -> [u8; 4] {
    let p = pixmap.pixel(x, y).unwrap();
    [p.red(), p.green(), p.blue(), p.alpha()]
}

fn opaque(color: Vec3) -> [u8; 4] {
    let [r, g, b] = color.to_array().map(linear_to_srgb8);
    [r, g, b, 255]
}

// ---------------------------------------------------------------- sorting

/// A large far red triangle (z = −5) and a small near blue one (z = −2) inside it.
fn separated() -> (Mesh, Mesh) {
    let far = triangle(Vec3::new(-0.9, -0.9, -5.0), Vec3::new(0.9, -0.9, -5.0), Vec3::new(0.0, 0.9, -5.0));
    let near = triangle(Vec3::new(-0.3, -0.3, -2.0), Vec3::new(0.3, -0.3, -2.0), Vec3::new(0.0, 0.3, -2.0));
    (far, near)
}

#[test]
fn separated_triangles_give_the_same_image_in_either_submission_order() {
    let (far, near) = separated();
    let far_first = render_painter(&ortho_frame(vec![unlit(&far, RED), unlit(&near, BLUE)])).unwrap();
    let near_first = render_painter(&ortho_frame(vec![unlit(&near, BLUE), unlit(&far, RED)])).unwrap();
    assert_eq!(far_first.data(), near_first.data());
    // Painted in submission order, `near_first` would show red at the centre; sorted, the near one wins.
    assert_eq!(rgba(&near_first, 32, 32), [0, 0, 255, 255]);
    // (16, 48) is NDC (−0.47, −0.52): inside the red triangle, outside the blue one.
    assert_eq!(rgba(&near_first, 16, 48), [255, 0, 0, 255]);
    assert_eq!(rgba(&near_first, 2, 2), [0, 0, 0, 0]);
}

#[test]
fn triangles_of_one_mesh_are_sorted_too_and_keep_their_part_materials() {
    // One mesh, two parts: the far triangle with a red material, the near one with a blue one.
    let (far, near) = separated();
    let material = |name: &str, diffuse| Material { name: name.into(), diffuse, ..Material::default() };
    let both = |near_first: bool| {
        let (first, second) = if near_first { (&near, &far) } else { (&far, &near) };
        let mut positions = first.positions().to_vec();
        positions.extend(second.positions());
        let part = |index: u32, mesh: &Mesh| Part {
            name: format!("part {index}"),
            first_triangle: index,
            triangle_count: 1,
            material: Some(if std::ptr::eq(mesh, &near) { 1 } else { 0 }),
        };
        Mesh::new(MeshData {
            normals: vec![Vec3::Z; 6],
            positions,
            indices: vec![0, 1, 2, 3, 4, 5],
            parts: vec![part(0, first), part(1, second)],
            materials: vec![material("red", RED), material("blue", BLUE)],
            ..MeshData::default()
        })
        .unwrap()
    };
    let (a, b) = (both(true), both(false));
    let item = |mesh| DrawItem { mesh, model: Mat4::IDENTITY, shading: Shading::Unlit, color: None };
    let a_image = render_painter(&ortho_frame(vec![item(&a)])).unwrap();
    let b_image = render_painter(&ortho_frame(vec![item(&b)])).unwrap();
    assert_eq!(a_image.data(), b_image.data());
    assert_eq!(rgba(&a_image, 32, 32), [0, 0, 255, 255]);
    assert_eq!(rgba(&a_image, 16, 48), [255, 0, 0, 255]);
}

#[test]
fn equal_depths_keep_submission_order() {
    // Two coplanar triangles at z = −3 overlapping at the centre: the later one is painted last.
    let one = triangle(Vec3::new(-0.9, -0.9, -3.0), Vec3::new(0.9, -0.9, -3.0), Vec3::new(0.0, 0.9, -3.0));
    let two = triangle(Vec3::new(-0.9, 0.9, -3.0), Vec3::new(0.0, -0.9, -3.0), Vec3::new(0.9, 0.9, -3.0));
    let red_last = render_painter(&ortho_frame(vec![unlit(&one, BLUE), unlit(&two, RED)])).unwrap();
    let blue_last = render_painter(&ortho_frame(vec![unlit(&two, RED), unlit(&one, BLUE)])).unwrap();
    assert_eq!(rgba(&red_last, 32, 32), [255, 0, 0, 255]);
    assert_eq!(rgba(&blue_last, 32, 32), [0, 0, 255, 255]);
}

// ---------------------------------------------------------------- the painter's failure

#[test]
fn intersecting_triangles_show_why_the_z_buffer_exists() {
    // Same footprint, planes z = −1 + x/2 (red, mean depth −1) and z = −0.95 − x/2
    // (blue, mean depth −0.95, so sorted nearer and painted last). They cross at
    // x = 0.05: right of it red is in front, left of it blue.
    let red = triangle(Vec3::new(-0.9, -0.9, -1.45), Vec3::new(0.9, -0.9, -0.55), Vec3::new(0.0, 0.9, -1.0));
    let blue = triangle(Vec3::new(-0.9, -0.9, -0.5), Vec3::new(0.9, -0.9, -1.4), Vec3::new(0.0, 0.9, -0.95));
    let frame = ortho_frame(vec![unlit(&red, RED), unlit(&blue, BLUE)]);
    let painted = render_painter(&frame).unwrap();
    let z_buffered = render(&frame).unwrap().color;
    // (48, 48) is NDC (0.52, −0.52), right of the crossing; (16, 48) is left of it.
    assert_eq!(rgba(&z_buffered, 48, 48), [255, 0, 0, 255], "the z-buffer shows red in front on the right");
    assert_eq!(rgba(&z_buffered, 16, 48), [0, 0, 255, 255]);
    // The painter paints the whole blue triangle over the red one: wrong on the right.
    assert_eq!(rgba(&painted, 48, 48), [0, 0, 255, 255], "the painter's known wrong result");
    assert_eq!(rgba(&painted, 16, 48), [0, 0, 255, 255]);
}

// ---------------------------------------------------------------- agreement with the z-buffer

/// Where the z-buffer (1 sample per pixel) covers a pixel and its 8 neighbours, the
/// painter covers it fully with the same color; where it covers none of them, the
/// painter leaves the background. Only edge pixels may differ (anti-aliasing).
fn assert_same_inside_and_outside(frame: &Frame) {
    let painted = render_painter(frame).unwrap();
    let z_buffered = render(frame).unwrap().color;
    let background = rgba(&z_buffered, 0, 0);
    let (w, h) = (frame.settings.width as i64, frame.settings.height as i64);
    let covered = |x: i64, y: i64| {
        x < 0 || y < 0 || x >= w || y >= h || rgba(&z_buffered, x as u32, y as u32) != background
    };
    let (mut inside, mut outside) = (0, 0);
    for y in 0..h {
        for x in 0..w {
            let around: Vec<bool> = (-1..=1)
                .flat_map(|dy| (-1..=1).map(move |dx| (dx, dy)))
                .map(|(dx, dy)| covered(x + dx, y + dy))
                .collect();
            let here = rgba(&painted, x as u32, y as u32);
            if around.iter().all(|&c| c) {
                assert_eq!(here, rgba(&z_buffered, x as u32, y as u32), "inside pixel ({x}, {y})");
                inside += 1;
            } else if around.iter().all(|&c| !c) {
                assert_eq!(here, background, "outside pixel ({x}, {y})");
                outside += 1;
            }
        }
    }
    assert!(inside > 50 && outside > 50, "the comparison must see both: {inside} inside, {outside} outside");
}

fn one_light() -> Lighting {
    Lighting {
        ambient: Vec3::splat(0.1),
        lights: vec![Light::Directional { direction: Vec3::new(0.0, 0.0, -1.0), color: Vec3::splat(0.8) }],
    }
}

#[test]
fn flat_shading_is_ambient_plus_lambert_plus_specular_as_in_the_z_buffer() {
    let mesh = triangle(Vec3::new(-0.9, -0.9, -3.0), Vec3::new(0.9, -0.9, -3.0), Vec3::new(0.0, 0.9, -3.0));
    let grey = DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading: Shading::Flat, color: None };
    let mut frame = ortho_frame(vec![grey]);
    frame.lighting = one_light();
    // Default material Ka = Kd = 0.6, Ks = 0.25; light and viewer straight on (n·l = n·h = 1):
    // 0.1 · 0.6 + 0.6 · 0.8 + 0.25 · 0.8 = 0.74.
    let painted = render_painter(&frame).unwrap();
    assert_eq!(rgba(&painted, 32, 40), opaque(Vec3::splat(0.74)));
    assert_same_inside_and_outside(&frame);
    // The item color replaces Kd only: red 0.06 + 0.8 + 0.2 (clamps), green and blue 0.06 + 0.2.
    frame.items[0].color = Some(RED);
    let painted = render_painter(&frame).unwrap();
    assert_eq!(rgba(&painted, 32, 40), opaque(Vec3::new(1.0, 0.26, 0.26)));
    assert_same_inside_and_outside(&frame);
}

#[test]
fn back_faces_point_lights_and_normals_shade_as_in_the_z_buffer() {
    // Clockwise, so seen from behind: with culling off it is lit on its back (two-sided).
    let cw = triangle(Vec3::new(-0.9, -0.9, -3.0), Vec3::new(0.0, 0.9, -3.0), Vec3::new(0.9, -0.9, -3.0));
    let item = DrawItem { mesh: &cw, model: Mat4::IDENTITY, shading: Shading::Flat, color: None };
    let mut frame = ortho_frame(vec![item]);
    frame.settings.cull = Cull::None;
    frame.lighting = one_light();
    // Two-sided: the same 0.74 as the front face of the flat-shading test.
    assert_eq!(rgba(&render_painter(&frame).unwrap(), 32, 40), opaque(Vec3::splat(0.74)));
    assert_same_inside_and_outside(&frame);
    // A point light off to the side, evaluated at the centroid.
    frame.lighting.lights =
        vec![Light::Point { position: Vec3::new(3.0, 1.0, 0.0), color: Vec3::new(0.9, 0.6, 0.3) }];
    assert_same_inside_and_outside(&frame);
    // Normals mode shows the face's winding normal as (n + 1) / 2: for this clockwise
    // triangle n = −Z, so (0.5, 0.5, 0). (The z-buffer interpolates vertex normals instead.)
    frame.items[0].shading = Shading::Normals;
    assert_eq!(rgba(&render_painter(&frame).unwrap(), 32, 40), opaque(Vec3::new(0.5, 0.5, 0.0)));
}

#[test]
fn shared_edges_show_no_seam_of_background() {
    // A square of two triangles on white: filled one after the other, each with
    // anti-aliased edges, the diagonal would let a quarter of the white through.
    // The painter closes shared edges, so every pixel inside the square is the fill color.
    let quad = Mesh::new(MeshData {
        positions: vec![
            Vec3::new(-0.8, -0.8, -3.0),
            Vec3::new(0.8, -0.8, -3.0),
            Vec3::new(0.8, 0.8, -3.0),
            // The fourth corner twice, split as an OBJ loader splits a UV seam.
            Vec3::new(-0.8, 0.8, -3.0),
            Vec3::new(-0.8, -0.8, -3.0),
        ],
        normals: vec![Vec3::Z; 5],
        indices: vec![0, 1, 2, 4, 2, 3],
        ..MeshData::default()
    })
    .unwrap();
    let mut frame = ortho_frame(vec![unlit(&quad, BLUE)]);
    frame.settings.background = Background::Color(LinearRgba::opaque(Vec3::ONE));
    let painted = render_painter(&frame).unwrap();
    // The square spans pixels 6.4..57.6; its diagonal is x + y = 64 in pixels.
    for y in 8..56u32 {
        for x in 8..56u32 {
            let [r, g, b, a] = rgba(&painted, x, y);
            let from_diagonal = ((x + y) as f32 + 1.0 - 64.0).abs() / std::f32::consts::SQRT_2;
            if from_diagonal >= 1.5 {
                assert_eq!([r, g, b, a], [0, 0, 255, 255], "inside pixel ({x}, {y})");
            } else {
                // Without the seam stroke a pixel centred on the diagonal keeps a quarter of
                // the white (≈ 60 codes). The 1 px stroke covers at least 91 % of it (45° worst
                // case), leaving at most 0.25 · 0.09 of white: under 6 codes.
                assert!(
                    r <= 6 && g <= 6 && b == 255 && a == 255,
                    "diagonal pixel ({x}, {y}): {:?}",
                    [r, g, b, a]
                );
            }
        }
    }
}

#[test]
fn a_triangle_crossing_the_near_plane_is_clipped_like_the_z_buffer_clips_it() {
    // A ground triangle at y = −0.5 from 3 in front of the eye to 2 behind it.
    // Its far edge is at NDC y = −0.5 / 3: row 37.3; the part in front of the near
    // plane fills the view below that. Dividing the corner behind the eye by its
    // negative w would put it above the horizon, at row 24.
    let ground = triangle(Vec3::new(-1.0, -0.5, -3.0), Vec3::new(1.0, -0.5, -3.0), Vec3::new(0.0, -0.5, 2.0));
    let mut frame = ortho_frame(vec![unlit(&ground, BLUE)]);
    frame.projection = perspective(std::f32::consts::FRAC_PI_2, 1.0, 0.1, 100.0);
    frame.settings.cull = Cull::None;
    let painted = render_painter(&frame).unwrap();
    assert!((0..SIZE).all(|x| (0..37).all(|y| rgba(&painted, x, y)[3] == 0)), "nothing above row 37");
    assert_eq!(rgba(&painted, 32, 50), [0, 0, 255, 255]);
    assert_eq!(rgba(&painted, 32, 63), [0, 0, 255, 255]);
    assert_same_inside_and_outside(&frame);
}

#[test]
fn a_triangle_wholly_behind_the_camera_draws_nothing() {
    let behind = triangle(Vec3::new(-1.0, -1.0, 1.0), Vec3::new(1.0, -1.0, 1.0), Vec3::new(0.0, 1.0, 1.0));
    let mut frame = ortho_frame(vec![unlit(&behind, BLUE)]);
    frame.projection = perspective(std::f32::consts::FRAC_PI_2, 1.0, 0.1, 100.0);
    frame.settings.cull = Cull::None;
    assert!(render_painter(&frame).unwrap().pixels().iter().all(|p| p.alpha() == 0));
}

#[test]
fn culling_follows_the_settings_and_a_mirroring_model() {
    let ccw = triangle(Vec3::new(-0.9, -0.9, -3.0), Vec3::new(0.9, -0.9, -3.0), Vec3::new(0.0, 0.9, -3.0));
    let cw = triangle(Vec3::new(-0.9, -0.9, -3.0), Vec3::new(0.0, 0.9, -3.0), Vec3::new(0.9, -0.9, -3.0));
    let drawn = |mesh: &Mesh, model: Mat4, cull: Cull| {
        let mut frame = ortho_frame(vec![DrawItem { model, ..unlit(mesh, RED) }]);
        frame.settings.cull = cull;
        let painted = render_painter(&frame).unwrap();
        let z_buffered = render(&frame).unwrap().color;
        let here = rgba(&painted, 32, 40)[3] == 255;
        assert_eq!(here, rgba(&z_buffered, 32, 40)[3] == 255, "painter and z-buffer disagree");
        here
    };
    let mirror = Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0));
    assert!(drawn(&ccw, Mat4::IDENTITY, Cull::Back));
    assert!(!drawn(&cw, Mat4::IDENTITY, Cull::Back));
    assert!(drawn(&cw, Mat4::IDENTITY, Cull::None));
    assert!(drawn(&cw, Mat4::IDENTITY, Cull::Front));
    assert!(!drawn(&ccw, Mat4::IDENTITY, Cull::Front));
    // Mirrored, the counter-clockwise triangle is clockwise on screen but still its front.
    assert!(drawn(&ccw, mirror, Cull::Back));
    assert!(!drawn(&cw, mirror, Cull::Back));
}

#[test]
fn the_background_color_fills_the_rest_exactly_as_in_the_z_buffer() {
    let (far, _) = separated();
    let mut frame = ortho_frame(vec![unlit(&far, RED)]);
    frame.settings.background = Background::Color(LinearRgba::parse_hex("#336699").unwrap());
    let painted = render_painter(&frame).unwrap();
    assert_eq!(rgba(&painted, 1, 1), [0x33, 0x66, 0x99, 255]);
    assert_same_inside_and_outside(&frame);
}

#[test]
fn bad_frames_are_errors() {
    let (far, _) = separated();
    let mut frame = ortho_frame(vec![unlit(&far, RED)]);
    frame.settings.width = 0;
    assert!(matches!(render_painter(&frame), Err(RenderError::BadSize { width: 0, .. })));
    frame.settings.width = 100_000;
    assert!(matches!(render_painter(&frame), Err(RenderError::BadSize { width: 100_000, .. })));

    // A mesh the painter could not index cannot be built at all.
    let err = Mesh::new(MeshData { indices: vec![0, 1, 7], ..far.clone().into_data() }).unwrap_err();
    assert!(err.to_string().contains("index 7"), "{err}");
    let nan = MeshData { positions: vec![Vec3::NAN, Vec3::ONE, Vec3::ZERO], ..far.clone().into_data() };
    assert!(Mesh::new(nan).unwrap_err().to_string().contains("position 0 is not finite"));

    // Geometry the model matrix overflows to infinity is dropped, not an error and not a panic.
    let huge = triangle(Vec3::splat(f32::MAX), Vec3::ONE, Vec3::ZERO);
    let item = DrawItem { model: Mat4::from_scale(Vec3::splat(2.0)), ..unlit(&huge, RED) };
    let image = render_painter(&ortho_frame(vec![item])).unwrap();
    assert!(image.pixels().iter().all(|p| p.alpha() == 0));
}

// ---------------------------------------------------------------- properties

mod properties {
    use super::*;
    use proptest::prelude::*;

    fn corner() -> impl Strategy<Value = (f32, f32)> {
        (-1.5f32..1.5, -1.5f32..1.5)
    }

    /// A point below the eye (y < 0), anywhere in front of or behind it.
    fn below_eye() -> impl Strategy<Value = (f32, f32, f32)> {
        (-20.0f32..20.0, -20.0f32..-0.01, -20.0f32..20.0)
    }

    /// A triangle parallel to the screen at view depth `z`.
    fn flat_triangle(corners: [(f32, f32); 3], z: f32) -> Mesh {
        let [a, b, c] = corners.map(|(x, y)| Vec3::new(x, y, z));
        triangle(a, b, c)
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

        /// Triangles parallel to the screen at different depths never intersect, so
        /// sorting must make the image independent of their submission order.
        #[test]
        fn parallel_triangles_give_the_same_image_in_either_order(
            first in [corner(), corner(), corner()],
            second in [corner(), corner(), corner()],
            z1 in -9.0f32..-0.5,
            gap in 0.01f32..4.0,
        ) {
            prop_assume!(z1 + gap <= -0.1);
            let (one, two) = (flat_triangle(first, z1), flat_triangle(second, z1 + gap));
            let mut frame = ortho_frame(vec![unlit(&one, RED), unlit(&two, BLUE)]);
            frame.settings.cull = Cull::None;
            let forward = render_painter(&frame).unwrap();
            frame.items.reverse();
            let backward = render_painter(&frame).unwrap();
            prop_assert_eq!(forward.data(), backward.data());
        }

        /// Any triangle around a perspective camera (crossing the near plane, behind
        /// it, through the eye): no panic, and nothing above the horizon when it lies
        /// wholly below the eye.
        #[test]
        fn any_triangle_renders_without_panicking(
            corners in [below_eye(), below_eye(), below_eye()],
        ) {
            let [a, b, c] = corners.map(|(x, y, z)| Vec3::new(x, y, z));
            let mesh = triangle(a, b, c);
            let mut frame = ortho_frame(vec![unlit(&mesh, BLUE)]);
            frame.projection = perspective(std::f32::consts::FRAC_PI_2, 1.0, 0.1, 100.0);
            frame.settings.cull = Cull::None;
            let image = render_painter(&frame).unwrap();
            // Below the eye (y < 0) projects below the horizon (row 32), whatever z is, once clipped.
            // Anti-aliasing may touch row 31 at most.
            prop_assert!((0..SIZE).all(|x| (0..31).all(|y| rgba(&image, x, y)[3] == 0)));
        }
    }
}

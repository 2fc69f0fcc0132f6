//! Shading modes on simple cases, and perspective-correct texture coordinates.

use std::sync::Arc;

use crate::raster_support::*;
use gimbal::color::linear_to_srgb8;
use gimbal::light::{Light, Lighting};
use gimbal::mesh::{Material, Mesh, Part};
use gimbal::raster::{DrawItem, Frame, Shading, Ssaa, render};
use gimbal::texture::{Texture, Wrap};
use glam::{Mat4, Vec3, Vec4};

fn single(
    mesh: &Mesh,
    shading: Shading,
    color: Option<Vec3>,
    lighting: Lighting,
    projection: Mat4,
) -> Frame<'_> {
    Frame {
        items: vec![DrawItem { mesh, model: Mat4::IDENTITY, shading, color }],
        view: Mat4::IDENTITY,
        projection,
        lighting,
        settings: settings(16, 16, Ssaa::X4),
    }
}

fn head_on(color: Vec3) -> Lighting {
    Lighting {
        ambient: Vec3::ZERO,
        lights: vec![Light::Directional { direction: Vec3::new(0.0, 0.0, -1.0), color }],
    }
}

fn ortho() -> Mat4 {
    glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, -5.0, 5.0)
}

fn rgb(rendered: &gimbal::raster::Rendered, x: u32, y: u32) -> (u8, u8, u8, u8) {
    let p = rendered.color.pixel(x, y).unwrap();
    (p.red(), p.green(), p.blue(), p.alpha())
}

fn matte(diffuse: Vec3) -> Mesh {
    let mut plane = rect(-2.0, -2.0, 2.0, 2.0, 0.0).into_data();
    plane.materials =
        vec![Material { diffuse, ambient: Vec3::ZERO, specular: Vec3::ZERO, ..Material::default() }];
    plane.parts =
        vec![Part { name: "plane".into(), first_triangle: 0, triangle_count: 2, material: Some(0) }];
    Mesh::new(plane).unwrap()
}

#[test]
fn unlit_gives_exactly_the_srgb_of_the_color() {
    let color = Vec3::new(0.2, 0.5, 0.8);
    let plane = rect(-2.0, -2.0, 2.0, 2.0, 0.0);
    let rendered =
        render(&single(&plane, Shading::Unlit, Some(color), Lighting::default(), ortho())).unwrap();
    let expected = (linear_to_srgb8(0.2), linear_to_srgb8(0.5), linear_to_srgb8(0.8), 255);
    for y in 0..16 {
        for x in 0..16 {
            assert_eq!(rgb(&rendered, x, y), expected);
        }
    }
    // Without an override: the material's Kd.
    let red = matte(Vec3::new(0.9, 0.1, 0.0));
    let rendered = render(&single(&red, Shading::Unlit, None, Lighting::default(), ortho())).unwrap();
    assert_eq!(rgb(&rendered, 3, 9), (linear_to_srgb8(0.9), linear_to_srgb8(0.1), 0, 255));
}

#[test]
fn normals_mode_on_a_plane_facing_z_is_half_half_one() {
    let plane = rect(-2.0, -2.0, 2.0, 2.0, 0.0);
    let rendered = render(&single(&plane, Shading::Normals, None, Lighting::default(), ortho())).unwrap();
    let half = linear_to_srgb8(0.5);
    assert_eq!(rgb(&rendered, 8, 8), (half, half, 255, 255));
    // Rotated to face +X (model rotation about y by +90°): (1, 0.5, 0.5).
    let mut f = single(&plane, Shading::Normals, None, Lighting::default(), ortho());
    f.items[0].model = Mat4::from_rotation_y(std::f32::consts::FRAC_PI_2);
    f.view = Mat4::from_rotation_y(-std::f32::consts::FRAC_PI_2);
    let rendered = render(&f).unwrap();
    let (r, g, b, _) = rgb(&rendered, 8, 8);
    assert_eq!((r, g), (linear_to_srgb8(1.0), half));
    assert!((i32::from(b) - i32::from(half)).abs() <= 1);
}

#[test]
fn head_on_light_gives_kd_in_every_lit_mode_and_angles_scale_by_cosine() {
    let kd = Vec3::new(0.6, 0.3, 0.1);
    let plane = matte(kd);
    let expected = (linear_to_srgb8(0.6), linear_to_srgb8(0.3), linear_to_srgb8(0.1), 255);
    for shading in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
        let rendered = render(&single(&plane, shading, None, head_on(Vec3::ONE), ortho())).unwrap();
        assert_eq!(rgb(&rendered, 5, 11), expected, "{shading:?}");
    }
    // Light at 60° from the normal: n·l = cos 60° = ½.
    let (s, c) = (libm::sinf(std::f32::consts::FRAC_PI_3), libm::cosf(std::f32::consts::FRAC_PI_3));
    let slanted = Lighting {
        ambient: Vec3::ZERO,
        lights: vec![Light::Directional { direction: Vec3::new(-s, 0.0, -c), color: Vec3::ONE }],
    };
    for shading in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
        let rendered = render(&single(&plane, shading, None, slanted.clone(), ortho())).unwrap();
        let (r, g, b, _) = rgb(&rendered, 5, 11);
        for (got, want) in [(r, 0.6 * c), (g, 0.3 * c), (b, 0.1 * c)] {
            assert!(
                (i32::from(got) - i32::from(linear_to_srgb8(want))).abs() <= 1,
                "{shading:?}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn ambient_and_two_sided_lighting() {
    let mut plane = matte(Vec3::splat(0.5));
    plane.materials_mut()[0].ambient = Vec3::new(1.0, 0.0, 0.0);
    let lighting = Lighting { ambient: Vec3::new(0.25, 0.0, 0.0), lights: vec![] };
    let rendered = render(&single(&plane, Shading::Phong, None, lighting.clone(), ortho())).unwrap();
    assert_eq!(rgb(&rendered, 8, 8), (linear_to_srgb8(0.25), 0, 0, 255));
    // Turned away from the camera (rotated 180° about y), lit from the camera side:
    // seen from behind, the back is lit like the front would be.
    let mut f = single(&plane, Shading::Flat, None, head_on(Vec3::ONE), ortho());
    f.items[0].model = Mat4::from_rotation_y(std::f32::consts::PI);
    let back = render(&f).unwrap();
    let front = render(&single(&plane, Shading::Flat, None, head_on(Vec3::ONE), ortho())).unwrap();
    assert_eq!(rgb(&back, 8, 8), rgb(&front, 8, 8));
}

#[test]
fn blinn_phong_highlight_sits_where_the_half_vector_is_the_normal() {
    // A plane z = 0 seen orthographically from +z (viewer direction +z), a point light
    // at (0.5, 0, 1): the half vector equals the normal where l = v, i.e. right under
    // the light at x = 0.5 → pixel column 12 of 16 (ortho −1..1).
    let mut plane = grid(-1.0, -1.0, 1.0, 1.0, 0.0, 8).into_data();
    plane.materials = vec![Material {
        diffuse: Vec3::ZERO,
        ambient: Vec3::ZERO,
        specular: Vec3::ONE,
        shininess: 64.0,
        ..Material::default()
    }];
    plane.parts = vec![Part { name: "p".into(), first_triangle: 0, triangle_count: 128, material: Some(0) }];
    let plane = Mesh::new(plane).unwrap();
    let lighting = Lighting {
        ambient: Vec3::ZERO,
        lights: vec![Light::Point { position: Vec3::new(0.5, 0.0, 1.0), color: Vec3::ONE }],
    };
    let mut f = single(&plane, Shading::Phong, None, lighting, ortho());
    f.settings.width = 64;
    f.settings.height = 64;
    f.settings.ssaa = Ssaa::X1;
    let rendered = render(&f).unwrap();
    let row: Vec<u8> = (0..64).map(|x| rgb(&rendered, x, 32).0).collect();
    let brightest = row.iter().enumerate().max_by_key(|(_, v)| **v).unwrap().0;
    assert!((47..=48).contains(&brightest), "highlight at column {brightest}: {row:?}");
    assert!(row[48] > 250 && row[10] < 100);
}

fn checker_texture(cells: u32, texels_per_cell: u32) -> Texture {
    let size = cells * texels_per_cell;
    let texels = (0..size * size)
        .map(|i| {
            let (x, y) = (i % size / texels_per_cell, i / size / texels_per_cell);
            if (x + y) % 2 == 0 { Vec4::ONE } else { Vec4::new(0.0, 0.0, 0.0, 1.0) }
        })
        .collect();
    Texture { width: size, height: size, texels, wrap: Wrap::Repeat }
}

#[test]
fn checkerboard_at_a_steep_angle_has_its_lines_where_the_projection_puts_them() {
    // A floor y = 0 from z = −1 to z = −17, v running along −z, 8 cells of 2 units.
    // The camera at height 1 looks at (0, 0, −4): the floor recedes steeply. With
    // perspective-correct UVs the cell boundary z = −1 − 2k projects to the row the
    // viewport gives for (x, 0, −1 − 2k); affine interpolation misses by many pixels.
    let (w, h) = (200u32, 200u32);
    let mut floor = grid(-4.0, -1.0, 4.0, -17.0, 0.0, 2).into_data();
    for p in &mut floor.positions {
        *p = Vec3::new(p.x, 0.0, p.y); // the grid's y becomes the floor's z
    }
    floor.normals = vec![Vec3::Y; floor.positions.len()];
    floor.materials = vec![Material {
        diffuse: Vec3::ONE,
        diffuse_texture: Some(Arc::new(checker_texture(8, 8))),
        ..Material::default()
    }];
    floor.parts =
        vec![Part { name: "floor".into(), first_triangle: 0, triangle_count: 8, material: Some(0) }];
    let floor = Mesh::new(floor).unwrap();
    let view =
        glam::camera::rh::view::look_at_mat4(Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 0.0, -4.0), Vec3::Y);
    let projection = glam::camera::rh::proj::directx::perspective(1.0, 1.0, 0.1, 50.0);
    let frame = Frame {
        items: vec![DrawItem { mesh: &floor, model: Mat4::IDENTITY, shading: Shading::Unlit, color: None }],
        view,
        projection,
        lighting: Lighting::default(),
        settings: settings(w, h, Ssaa::X1),
    };
    let rendered = render(&frame).unwrap();
    let viewport = gimbal::raster::Viewport::new(w, h).unwrap();
    // Column through x = 1.5, the middle of cell column 5 of 8 (u = 5/8 .. 6/8).
    let x_world = 1.5;
    let mut checked = 0;
    for k in 1..6 {
        let z = -1.0 - 2.0 * k as f32;
        // The line x = 1.5 converges towards the horizon: follow it to this boundary.
        let at = viewport.project(projection * view, Vec3::new(x_world, 0.0, z)).unwrap();
        let (column, expected) = (at.x as u32, at.y);
        // Linear value: the bilinear blend is ½ exactly on the boundary.
        let value = |y: u32| gimbal::color::srgb8_to_linear(rendered.color.pixel(column, y).unwrap().red());
        // Find where the column changes between black and white near the expected row.
        let rows: Vec<u32> =
            ((expected as u32).saturating_sub(6)..(expected as u32 + 6).min(h - 1)).collect();
        let crossing = rows
            .windows(2)
            .filter(|pair| (value(pair[0]) - 0.5).signum() != (value(pair[1]) - 0.5).signum())
            // Between the two pixel centres, where the linear value is ½.
            .map(|pair| {
                let (a, b) = (value(pair[0]), value(pair[1]));
                pair[0] as f32 + 0.5 + (0.5 - a) / (b - a)
            })
            .min_by(|a, b| (a - expected).abs().total_cmp(&(b - expected).abs()))
            .unwrap_or_else(|| {
                panic!(
                    "no line near row {expected} for z = {z}: {:?}",
                    rows.iter().map(|&r| value(r)).collect::<Vec<_>>()
                )
            });
        assert!(
            (crossing - expected).abs() <= 0.5,
            "boundary z = {z}: at row {crossing}, expected {expected}"
        );
        checked += 1;
    }
    assert_eq!(checked, 5);
}

#[test]
fn flat_is_constant_gouraud_interpolates_vertex_light_and_phong_lights_each_sample() {
    // One big triangle in z = 0 (normals +z), a point light just above its centroid.
    // Flat: one color (lit at the centroid). Gouraud: the corners are lit at a grazing
    // angle, so the centre is only as bright as their blend, darker than Phong, which
    // lights the centre head-on.
    let corners = vec![Vec3::new(-0.9, -0.9, 0.0), Vec3::new(0.9, -0.9, 0.0), Vec3::new(0.0, 0.9, 0.0)];
    let mut tri = mesh(corners, vec![0, 1, 2], Vec3::Z).into_data();
    tri.materials = vec![Material {
        diffuse: Vec3::ONE,
        ambient: Vec3::ZERO,
        specular: Vec3::ZERO,
        ..Material::default()
    }];
    tri.parts = vec![Part { name: "t".into(), first_triangle: 0, triangle_count: 1, material: Some(0) }];
    let tri = Mesh::new(tri).unwrap();
    let centroid = Vec3::new(0.0, -0.3, 0.0);
    let lighting = Lighting {
        ambient: Vec3::ZERO,
        lights: vec![Light::Point { position: centroid + Vec3::Z * 0.2, color: Vec3::ONE }],
    };
    let shade = |shading| {
        let mut f = single(&tri, shading, None, lighting.clone(), ortho());
        f.settings.width = 40;
        f.settings.height = 40;
        f.settings.ssaa = Ssaa::X1;
        render(&f).unwrap()
    };
    let (flat, gouraud, phong) = (shade(Shading::Flat), shade(Shading::Gouraud), shade(Shading::Phong));
    // Pixel of the centroid: x = 20, y = (1 − (−0.3)) / 2 · 40 = 26 (its centre is 0.025 off).
    let lit = |r: &gimbal::raster::Rendered, x, y| rgb(r, x, y).0;
    let covered: Vec<(u32, u32)> = (0..40)
        .flat_map(|y| (0..40).map(move |x| (x, y)))
        .filter(|&(x, y)| rgb(&flat, x, y).3 == 255)
        .collect();
    assert!(covered.len() > 400);
    // Flat: the centroid is lit head-on (n·l = 1): white everywhere.
    assert!(covered.iter().all(|&(x, y)| lit(&flat, x, y) == 255));
    assert!(lit(&phong, 20, 26) >= 250, "phong centre {}", lit(&phong, 20, 26));
    assert!(lit(&gouraud, 20, 26) < 200, "gouraud centre {}", lit(&gouraud, 20, 26));
    // Phong falls off away from the light; at the centre Gouraud is the darker one.
    assert!(lit(&phong, 20, 10) < lit(&phong, 20, 26));
    assert!(lit(&gouraud, 20, 26) < lit(&phong, 20, 26));
}

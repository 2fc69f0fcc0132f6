//! The resolve's lane paths against the one-sample shader, bit for bit.
//!
//! [`resolve_tile`] shades Phong pixels four at a time (eight with AVX2), in groups
//! that may straddle several triangles (each lane with its own triangle's values),
//! and normals-mode spans four at a time; [`Shader::shade`] is the one-sample path
//! they must equal. Both lane widths are checked, whichever is the default.
//! Seeded random dense meshes (rows cross a triangle every few pixels), with several
//! materials, both kinds of camera and of light, go through the real setup and
//! visibility pass; every resolved pixel must be the encoded `shade` of its sample,
//! and with 2×2 or 4×4 samples the encoded average of its samples' `shade`, summed
//! one sample at a time.

use crate::test_random::Random;
use glam::{Mat4, Vec3};

use super::super::prepare::{self, PreparedFrame};
use super::super::shade::Shader;
use super::super::simd::Avx2;
use super::super::tile::EMPTY;
use super::super::tile_walk::{for_each_rasterized_tile, for_each_resolved_tile, lane_widths};
use super::super::{Background, Cull, DrawItem, Frame, Settings, Shading, Ssaa};
use super::{background_premultiplied, encode_opaque, encode_pixel};
use crate::light::{Light, Lighting};
use crate::mesh::{Material, Mesh, MeshData, Part};

/// A jittered `columns × rows` grid of triangles over `[-1, 1]²` with a bumpy z and
/// random unit normals (a few facing away), in three parts of three materials.
fn dense_mesh(random: &mut Random, columns: u32, rows: u32) -> Mesh {
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    for j in 0..=rows {
        for i in 0..=columns {
            let (u, v) = (i as f32 / columns as f32, j as f32 / rows as f32);
            let jitter = 0.35 / columns as f32;
            let x = 2.0 * u - 1.0 + random.float(-jitter, jitter);
            let y = 2.0 * v - 1.0 + random.float(-jitter, jitter);
            positions.push(Vec3::new(
                x,
                y,
                0.3 * (3.0 * x).sin() * (2.0 * y).cos() + random.float(-0.05, 0.05),
            ));
            let normal = Vec3::new(random.float(-1.0, 1.0), random.float(-1.0, 1.0), random.float(0.1, 1.0));
            // Some face away, so some triangles' interpolated normals nearly cancel.
            let side = if random.next().is_multiple_of(8) { -1.0 } else { 1.0 };
            normals.push(normal.normalize() * side);
        }
    }
    let mut indices = Vec::new();
    let corner = |i: u32, j: u32| j * (columns + 1) + i;
    for j in 0..rows {
        for i in 0..columns {
            let (a, b, c, d) = (corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1));
            // Both diagonals and both windings, so two-sided lighting is exercised.
            match random.next() % 3 {
                0 => indices.extend([a, b, c, a, c, d]),
                1 => indices.extend([a, b, d, b, c, d]),
                _ => indices.extend([a, c, b, a, d, c]),
            }
        }
    }
    let triangles = columns * rows * 2;
    let third = triangles / 3;
    let material = |shininess: f32, specular: f32| Material {
        specular: Vec3::splat(specular),
        shininess,
        ..Material::default()
    };
    let parts = [(0, third, 0), (third, third, 1), (2 * third, triangles - 2 * third, 2)]
        .map(|(first_triangle, triangle_count, material)| Part {
            name: String::new(),
            first_triangle,
            triangle_count,
            material: Some(material),
        })
        .to_vec();
    Mesh::new(MeshData {
        positions,
        normals,
        indices,
        parts,
        materials: vec![material(32.0, 0.25), material(7.5, 0.8), material(1.0, 0.5)],
        ..MeshData::default()
    })
    .unwrap()
}

/// Every pixel of `frame` through [`resolve_tile_on`] with `wide` lanes, compared
/// with the encoded [`Shader::shade`] of its sample; returns how many four-pixel
/// groups of covered pixels held more than one triangle (the straddling groups the
/// test is about).
fn check_frame(frame: &Frame, wide: Option<Avx2>) -> usize {
    let prepared: PreparedFrame = prepare::prepare(frame).unwrap();
    let grid = prepared.grid;
    assert_eq!(grid.per_axis, 1, "the one-sample resolve is the one with four-pixel paths");
    let background = background_premultiplied(frame.settings.background);
    let width = grid.pixel_width as usize;
    let mut shader = Shader::new(&prepared);
    let mut oracle = Shader::new(&prepared);
    let mut straddling = 0;
    for_each_resolved_tile(&prepared, wide, background, &mut shader, |tile| {
        let rect = tile.rect;
        for sy in rect.y0..rect.y1 {
            let row =
                &tile.scratch.ids[(sy - rect.y0) as usize * rect.stride..][..(rect.x1 - rect.x0) as usize];
            straddling += row
                .chunks_exact(4)
                .filter(|group| !group.contains(&EMPTY) && group.iter().any(|&id| id != group[0]))
                .count();
            for (column, &id) in row.iter().enumerate() {
                let sx = rect.x0 + column as u32;
                let expected = if id == EMPTY {
                    encode_pixel(background)
                } else {
                    let (x, y) = (grid.sample_position(sx), grid.sample_position(sy));
                    encode_opaque(oracle.shade(id, x, y))
                };
                let pixel = tile.color[(sy - rect.y0) as usize * width + sx as usize];
                assert_eq!(pixel, expected, "pixel ({sx}, {sy}), triangle {id:#x}");
            }
        }
    });
    straddling
}

/// [`check_frame`] in every lane width; returns the straddling groups of all.
fn check_frame_in_every_width(frame: &Frame) -> usize {
    lane_widths().into_iter().map(|wide| check_frame(frame, wide)).sum()
}

/// 200 × 150 pixels, one sample each, on a transparent background, nothing culled.
fn one_sample_settings() -> Settings {
    Settings {
        width: 200,
        height: 150,
        ssaa: Ssaa::X1,
        background: Background::Transparent,
        cull: Cull::None,
    }
}

#[test]
fn four_pixel_groups_match_the_one_sample_shader_bit_for_bit() {
    let mut random = Random(0x5EED_CAFE_F00D_1234);
    let lighting = Lighting {
        lights: vec![
            Light::Directional { direction: Vec3::new(-0.5, -1.0, -0.7), color: Vec3::splat(0.85) },
            Light::Directional { direction: Vec3::new(0.8, -0.2, 0.4), color: Vec3::splat(0.18) },
            Light::Point { position: Vec3::new(0.3, 0.8, 1.5), color: Vec3::new(0.4, 0.3, 0.2) },
        ],
        ..Lighting::default()
    };
    let perspective = glam::camera::rh::proj::directx::perspective(0.9, 4.0 / 3.0, 0.1, 10.0);
    let orthographic = glam::camera::rh::proj::directx::orthographic(-1.4, 1.4, -1.05, 1.05, 0.1, 10.0);
    let view = glam::camera::rh::view::look_at_mat4(Vec3::new(0.2, -0.4, 2.4), Vec3::ZERO, Vec3::Y);
    let mut straddling = 0;
    for (columns, rows) in [(48, 36), (13, 9)] {
        let mesh = dense_mesh(&mut random, columns, rows);
        let other = dense_mesh(&mut random, columns / 2 + 1, rows / 2 + 1);
        for projection in [perspective, orthographic] {
            for (first, second) in [(Shading::Phong, Shading::Phong), (Shading::Phong, Shading::Normals)] {
                let items = vec![
                    DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading: first, color: None },
                    DrawItem {
                        mesh: &other,
                        model: Mat4::from_translation(Vec3::new(0.4, 0.2, 0.3))
                            * Mat4::from_scale(Vec3::splat(0.5)),
                        shading: second,
                        color: Some(Vec3::new(0.2, 0.5, 0.9)),
                    },
                ];
                let frame = Frame {
                    items,
                    view,
                    projection,
                    lighting: lighting.clone(),
                    settings: Settings {
                        width: 200,
                        height: 150,
                        ssaa: Ssaa::X1,
                        background: Background::Transparent,
                        cull: Cull::None,
                    },
                };
                // The eight-lane path too, where the CPU has AVX2.
                straddling += check_frame_in_every_width(&frame);
            }
        }
    }
    // The path under test ran: many groups of four covered pixels straddled triangles.
    assert!(straddling > 2000, "only {straddling} straddling groups");
}

/// A quad over `[-half, half]²` at depth `z`, its corner normals tilted apart so
/// that the light changes over it.
fn quad(half: f32, z: f32) -> Mesh {
    let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
    let data = MeshData {
        positions: corners.map(|(x, y)| Vec3::new(half * x, half * y, z)).to_vec(),
        normals: corners.map(|(x, y)| Vec3::new(0.6 * x, 0.4 * y, 1.0).normalize()).to_vec(),
        indices: vec![0, 1, 2, 0, 2, 3],
        ..MeshData::default()
    };
    Mesh::new(data).unwrap()
}

/// The eight-lane Phong computes a group's edge functions in i32 lanes when every
/// lane's triangle has a doubled area that fits i32, in i64 lanes otherwise: Phong
/// triangles on both sides of that bound (a quad reaching far past the image
/// behind, a small quad and a dense mesh before it) against the one-sample shader,
/// in groups on one triangle, on two and on more.
#[test]
fn phong_edges_in_i32_and_i64_lanes_match_the_one_sample_shader() {
    let mut random = Random(0x1632_1664_0B16_A7EA);
    let mesh = dense_mesh(&mut random, 24, 18);
    let (behind, small) = (quad(6.0, -0.6), quad(0.3, 0.25));
    let projection = glam::camera::rh::proj::directx::perspective(0.9, 4.0 / 3.0, 0.1, 10.0);
    let view = glam::camera::rh::view::look_at_mat4(Vec3::new(0.2, -0.4, 2.4), Vec3::ZERO, Vec3::Y);
    let item = |mesh, model| DrawItem { mesh, model, shading: Shading::Phong, color: None };
    let items = vec![
        item(&behind, Mat4::from_rotation_z(0.3)),
        item(&small, Mat4::from_translation(Vec3::new(-0.5, 0.3, 0.0)) * Mat4::from_rotation_z(0.6)),
        item(&mesh, Mat4::from_translation(Vec3::new(0.5, -0.2, 0.0)) * Mat4::from_scale(Vec3::splat(0.5))),
    ];
    let frame =
        Frame { items, view, projection, lighting: Lighting::default(), settings: one_sample_settings() };
    check_frame_in_every_width(&frame);
    // Not vacuous: many pixels on each side of the bound.
    let prepared: PreparedFrame = prepare::prepare(&frame).unwrap();
    let (mut fits, mut wider) = (0, 0);
    for_each_rasterized_tile(&prepared, |_, scratch| {
        for &id in scratch.ids.iter().filter(|&&id| id != EMPTY) {
            if prepared.triangle(id).1.area2 <= i64::from(i32::MAX) {
                fits += 1;
            } else {
                wider += 1;
            }
        }
    });
    assert!(fits > 2000 && wider > 2000, "{fits} samples on triangles that fit i32, {wider} on wider ones");
}

/// The unlit memo keyed by draw item and material (a triangle's pixel found without
/// loading it, from another triangle of its key) against the one-sample shader:
/// dense meshes of three materials, one item with a draw color, one with vertex
/// colors in a part without a material (not constant, so never memoised), and a
/// flat item beside them (constant per triangle, not per material).
#[test]
fn unlit_pixels_memoised_by_material_match_the_one_sample_shader() {
    let mut random = Random(0x0DDB_A11C_0FFE_E123);
    let mesh = dense_mesh(&mut random, 40, 30);
    let mut colored = dense_mesh(&mut random, 21, 17).into_data();
    colored.colors =
        (0..colored.positions.len()).map(|_| Vec3::new(random.float(0.0, 1.0), 0.5, 0.2)).collect();
    // The middle part loses its material: its triangles take the vertex colors.
    colored.parts[1].material = None;
    let colored = Mesh::new(colored).unwrap();
    let projection = glam::camera::rh::proj::directx::perspective(0.9, 4.0 / 3.0, 0.1, 10.0);
    let view = glam::camera::rh::view::look_at_mat4(Vec3::new(-0.1, 0.3, 2.2), Vec3::ZERO, Vec3::Y);
    let beside = Mat4::from_translation(Vec3::new(0.3, -0.2, 0.2)) * Mat4::from_scale(Vec3::splat(0.6));
    for (second, color) in [(Shading::Unlit, Some(Vec3::new(0.7, 0.1, 0.3))), (Shading::Flat, None)] {
        let items = vec![
            DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading: Shading::Unlit, color: None },
            DrawItem { mesh: &colored, model: beside, shading: Shading::Unlit, color: None },
            DrawItem { mesh: &mesh, model: beside * Mat4::from_rotation_z(0.5), shading: second, color },
        ];
        let frame =
            Frame { items, view, projection, lighting: Lighting::default(), settings: one_sample_settings() };
        // The eight-lane resolve too, where the CPU has AVX2: its memo branch.
        check_frame_in_every_width(&frame);
    }
}

/// Every pixel of multi-sample `frame` through [`resolve_tile_on`] with `wide`
/// lanes, compared with the average of [`Shader::shade`] of its samples taken one at
/// a time, rows then columns (the resolve as it was before its samples were shaded
/// in lanes), and its depth with the nearest sample's; returns how many covered
/// pixels had samples of more than one triangle.
fn check_multi_frame(frame: &Frame, wide: Option<Avx2>) -> usize {
    let prepared: PreparedFrame = prepare::prepare(frame).unwrap();
    let grid = prepared.grid;
    let n = grid.per_axis;
    assert!(n > 1, "a multi-sample frame");
    let background = background_premultiplied(frame.settings.background);
    let width = grid.pixel_width as usize;
    let mut shader = Shader::new(&prepared);
    let mut oracle = Shader::new(&prepared);
    let mut mixed = 0;
    for_each_resolved_tile(&prepared, wide, background, &mut shader, |tile| {
        let (rect, scratch) = (tile.rect, tile.scratch);
        // A tile's first pixel row is its tile row's, where `tile.color` starts.
        let first_row = rect.y0 / n;
        for py in rect.y0 / n..rect.y1 / n {
            for px in rect.x0 / n..rect.x1 / n {
                let mut sum = glam::Vec4::ZERO;
                let mut nearest = f32::INFINITY;
                let mut ids = Vec::new();
                for sy in py * n..py * n + n {
                    for sx in px * n..px * n + n {
                        let index = (sy - rect.y0) as usize * rect.stride + (sx - rect.x0) as usize;
                        let id = scratch.ids[index];
                        if id == EMPTY {
                            sum += background;
                        } else {
                            let (x, y) = (grid.sample_position(sx), grid.sample_position(sy));
                            sum += oracle.shade(id, x, y).extend(1.0);
                            nearest = nearest.min(scratch.depth[index]);
                            ids.push(id);
                        }
                    }
                }
                ids.dedup();
                mixed += usize::from(ids.len() > 1);
                let expected = encode_pixel(sum * (1.0 / (n * n) as f32));
                let at = (py - first_row) as usize * width + px as usize;
                assert_eq!(tile.color[at], expected, "pixel ({px}, {py}), {n}×{n} samples");
                assert_eq!(tile.depth[at].to_bits(), nearest.to_bits(), "depth of pixel ({px}, {py})");
            }
        }
    });
    mixed
}

/// The multi-sample resolve shades each sample row's Phong runs in lanes before it
/// averages: against the sample-by-sample average, 2×2 and 4×4 samples, dense Phong
/// meshes of three materials beside normals, unlit and flat items, on a transparent
/// and on a colored background, both lane widths.
#[test]
fn multi_sample_pixels_match_the_sample_by_sample_average() {
    let mut random = Random(0x55AA_0123_4567_89AB);
    let lighting = Lighting {
        lights: vec![
            Light::Directional { direction: Vec3::new(-0.5, -1.0, -0.7), color: Vec3::splat(0.85) },
            Light::Point { position: Vec3::new(0.3, 0.8, 1.5), color: Vec3::new(0.4, 0.3, 0.2) },
        ],
        ..Lighting::default()
    };
    let projection = glam::camera::rh::proj::directx::perspective(0.9, 4.0 / 3.0, 0.1, 10.0);
    let view = glam::camera::rh::view::look_at_mat4(Vec3::new(0.2, -0.4, 2.4), Vec3::ZERO, Vec3::Y);
    let mesh = dense_mesh(&mut random, 40, 30);
    let other = dense_mesh(&mut random, 11, 8);
    let beside = Mat4::from_translation(Vec3::new(0.4, 0.2, 0.3)) * Mat4::from_scale(Vec3::splat(0.5));
    let mut mixed = 0;
    for (ssaa, second) in
        [(Ssaa::X4, Shading::Normals), (Ssaa::X4, Shading::Unlit), (Ssaa::X16, Shading::Flat)]
    {
        for background in [
            Background::Transparent,
            Background::Color(crate::color::LinearRgba::opaque(Vec3::new(0.1, 0.3, 0.6))),
        ] {
            let items = vec![
                DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading: Shading::Phong, color: None },
                DrawItem {
                    mesh: &other,
                    model: beside,
                    shading: second,
                    color: Some(Vec3::new(0.2, 0.5, 0.9)),
                },
                DrawItem {
                    mesh: &other,
                    model: beside * Mat4::from_rotation_z(0.7),
                    shading: Shading::Phong,
                    color: None,
                },
            ];
            let settings = Settings { width: 120, height: 90, ssaa, background, cull: Cull::None };
            let frame = Frame { items, view, projection, lighting: lighting.clone(), settings };
            mixed += lane_widths().into_iter().map(|wide| check_multi_frame(&frame, wide)).sum::<usize>();
        }
    }
    // Not vacuous: many pixels' samples lay on several triangles (the runs crossed them).
    assert!(mixed > 2000, "only {mixed} pixels of mixed samples");
}

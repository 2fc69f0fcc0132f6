//! The lean per-triangle load against the full one it replaced, bit for bit.
//!
//! `Shader::load` once filled every field of a triangle's cache entry for every
//! mode (positions, normals, 1/w, the fixed-point corners, the Phong lane records
//! of both widths, a copy of the material and of the ambient light); now a Phong
//! triangle writes one record that every path reads, and fields a mode does not read
//! stay stale. The old scalar shader is kept here (`old_*`) as the oracle, without
//! any cache: each sample's triangle is loaded afresh, so nothing stale can leak
//! into it. Seeded random dense meshes in every shading mode and diffuse source
//! (material, texture, vertex colors), mirrored and not, some triangles clipped by
//! the near plane and some seen from behind, go through the real setup and
//! visibility pass; every sample's `shade`, and every pixel of the resolve in both
//! lane widths, must equal the oracle's. A second test shades the visible
//! triangles in a shuffled order, so that slots pass from one mode to another.

use glam::{Mat4, Vec2, Vec3, Vec4};

use super::super::lights::{LightTerms, Reflectance};
use super::super::prepare::{self, PreparedFrame, SurfaceMaterial};
use super::super::resolve::{encode_opaque, encode_pixel};
use super::super::setup::Corners;
use super::super::simd::Avx2;
use super::super::texture_sample::sample_bilinear;
use super::super::tile::EMPTY;
use super::super::tile_walk::{for_each_rasterized_tile, for_each_resolved_tile, lane_widths};
use super::super::{Background, Cull, DrawItem, Frame, Settings, Shading, Ssaa};
use super::{DiffuseSource, Shader, mix};
use crate::light::{Light, Lighting};
use crate::mesh::{Material, Mesh, MeshData, Part};
use crate::test_random::Random;
use crate::texture::{Texture, Wrap};

/// The triangle cache as it was, every field filled for every mode (before).
#[derive(Debug, Clone, Copy)]
struct OldCache<'a> {
    x: [i64; 3],
    y: [i64; 3],
    inv_area: f32,
    inv_w: [f32; 3],
    shading: Shading,
    ambient: Vec3,
    constant: Option<Vec3>,
    material: SurfaceMaterial<'a>,
    diffuse: DiffuseSource,
    textured: bool,
    positions: [Vec3; 3],
    colors: [Vec3; 3],
    normals: [Vec3; 3],
    uvs: [Vec2; 3],
    face_terms: LightTerms,
    corner_terms: [LightTerms; 3],
}

/// The old `load`, verbatim but for the records and keys, into a fresh entry.
fn old_load<'a>(frame: &'a PreparedFrame<'a>, id: u32) -> OldCache<'a> {
    let (chunk, t) = frame.triangle(id);
    let item = &frame.items[t.item as usize];
    let mesh = item.mesh;
    let material = item.materials.get(t.material as usize).or(item.materials.last()).copied();
    let material = material.expect("the default material ends the list");
    let base = 3 * t.triangle as usize;
    let source =
        [mesh.indices()[base] as usize, mesh.indices()[base + 1] as usize, mesh.indices()[base + 2] as usize];
    let weights = match t.corners {
        Corners::Same => [Vec3::X, Vec3::Y, Vec3::Z],
        Corners::Swapped => [Vec3::X, Vec3::Z, Vec3::Y],
        Corners::Clipped(slot) => chunk.setup.weights[slot as usize],
    };
    let corner = |values: [Vec3; 3]| weights.map(|w| mix(w.to_array(), values));
    let mut c = OldCache {
        x: t.x.map(i64::from),
        y: t.y.map(i64::from),
        inv_area: 1.0 / t.area2 as f32,
        inv_w: t.inv_w,
        shading: item.shading,
        ambient: frame.lights.ambient,
        constant: None,
        material,
        diffuse: DiffuseSource::Material,
        textured: material.texture.is_some() && !mesh.uvs().is_empty(),
        positions: [Vec3::ZERO; 3],
        colors: [Vec3::ZERO; 3],
        normals: [Vec3::ZERO; 3],
        uvs: [Vec2::ZERO; 3],
        face_terms: LightTerms::default(),
        corner_terms: [LightTerms::default(); 3],
    };
    let vertex_colored = item.vertex_colored && t.material as usize + 1 >= item.materials.len();
    c.diffuse = match () {
        _ if c.textured => DiffuseSource::Texture,
        _ if vertex_colored => DiffuseSource::Vertex,
        _ => DiffuseSource::Material,
    };
    if c.textured {
        let uv = source.map(|i| mesh.uvs()[i]);
        c.uvs = weights.map(|w| mix(w.to_array(), uv));
    }
    if c.diffuse == DiffuseSource::Vertex {
        c.colors = corner(source.map(|i| mesh.colors()[i]));
    }
    let constant_color = c.diffuse == DiffuseSource::Material;
    let needs_positions = matches!(item.shading, Shading::Flat | Shading::Gouraud | Shading::Phong);
    let needs_normals = matches!(item.shading, Shading::Gouraud | Shading::Phong | Shading::Normals);
    let world = if needs_positions {
        source.map(|i| item.model.project_point3(mesh.positions()[i]))
    } else {
        [Vec3::ZERO; 3]
    };
    if needs_positions {
        c.positions = corner(world);
    }
    let side = if t.back_facing && item.shading != Shading::Normals { -1.0 } else { 1.0 };
    if needs_normals {
        let normals = source.map(|i| (item.normal_matrix * mesh.normals()[i]).normalize_or_zero());
        c.normals = corner(normals).map(|n| n.normalize_or_zero() * side);
    }
    let reflectance = c.reflectance();
    match item.shading {
        Shading::Unlit if constant_color => c.constant = Some(material.diffuse),
        Shading::Flat => {
            let mirror = if item.mirrored { -1.0 } else { 1.0 };
            let face = (world[1] - world[0]).cross(world[2] - world[0]).normalize_or_zero() * (mirror * side);
            let centroid = (c.positions[0] + c.positions[1] + c.positions[2]) * (1.0 / 3.0);
            c.face_terms = frame.lights.terms(centroid, face, &reflectance);
            if constant_color {
                c.constant = Some(c.lit(material.diffuse, c.face_terms));
            }
        }
        Shading::Gouraud => {
            for k in 0..3 {
                c.corner_terms[k] = frame.lights.terms(c.positions[k], c.normals[k], &reflectance);
            }
        }
        _ => {}
    }
    c
}

/// The old `shade` of triangle `id` at fixed-point `(x, y)`, loaded afresh.
fn old_shade(frame: &PreparedFrame, id: u32, x: i64, y: i64) -> Vec3 {
    let c = old_load(frame, id);
    if let Some(color) = c.constant {
        return color;
    }
    if c.shading == Shading::Normals {
        let p = c.screen_weights_over_w(x, y);
        return (mix(p, c.normals).normalize_or_zero() + Vec3::ONE) * 0.5;
    }
    let w = c.perspective_weights(x, y);
    match c.shading {
        Shading::Unlit => c.diffuse_at(w),
        Shading::Flat => c.lit(c.diffuse_at(w), c.face_terms),
        Shading::Gouraud => {
            let [t0, t1, t2] = c.corner_terms;
            let terms = LightTerms {
                diffuse: mix(w, [t0.diffuse, t1.diffuse, t2.diffuse]),
                specular: mix(w, [t0.specular, t1.specular, t2.specular]),
            };
            c.lit(c.diffuse_at(w), terms)
        }
        Shading::Phong => {
            let normal = mix(w, c.normals).normalize_or_zero();
            let position = mix(w, c.positions);
            let terms = frame.lights.terms(position, normal, &c.reflectance());
            c.lit(c.diffuse_at(w), terms)
        }
        Shading::Normals => (mix(w, c.normals).normalize_or_zero() + Vec3::ONE) * 0.5,
    }
}

impl OldCache<'_> {
    fn perspective_weights(&self, x: i64, y: i64) -> [f32; 3] {
        let p = self.screen_weights_over_w(x, y);
        let inv_sum = 1.0 / (p[0] + p[1] + p[2]);
        [p[0] * inv_sum, p[1] * inv_sum, p[2] * inv_sum]
    }

    fn screen_weights_over_w(&self, x: i64, y: i64) -> [f32; 3] {
        let [x0, x1, x2] = self.x;
        let [y0, y1, y2] = self.y;
        let b1 = ((x0 - x2) * (y - y2) - (y0 - y2) * (x - x2)) as f32 * self.inv_area;
        let b2 = ((x1 - x0) * (y - y0) - (y1 - y0) * (x - x0)) as f32 * self.inv_area;
        let b0 = 1.0 - b1 - b2;
        [b0 * self.inv_w[0], b1 * self.inv_w[1], b2 * self.inv_w[2]]
    }

    fn diffuse_at(&self, w: [f32; 3]) -> Vec3 {
        match (self.diffuse, self.material.texture) {
            (DiffuseSource::Texture, Some(texture)) => {
                self.material.diffuse * sample_bilinear(texture, mix(w, self.uvs)).truncate()
            }
            (DiffuseSource::Vertex, _) => mix(w, self.colors),
            _ => self.material.diffuse,
        }
    }

    fn reflectance(&self) -> Reflectance {
        Reflectance { specular: self.material.specular, shininess: self.material.shininess }
    }

    fn lit(&self, diffuse_color: Vec3, terms: LightTerms) -> Vec3 {
        self.ambient * self.material.ambient + diffuse_color * terms.diffuse + terms.specular
    }
}

/// A jittered `columns × rows` grid over `[-1, 1]²` with a bumpy z, random unit
/// normals (a few facing away), uvs and vertex colors, in three parts: two with
/// materials (the second textured), the last without (vertex colors show there).
fn dense_mesh(random: &mut Random, columns: u32, rows: u32, texture: &std::sync::Arc<Texture>) -> Mesh {
    let mut data = MeshData::default();
    for j in 0..=rows {
        for i in 0..=columns {
            let (u, v) = (i as f32 / columns as f32, j as f32 / rows as f32);
            let jitter = 0.35 / columns as f32;
            let x = 2.0 * u - 1.0 + random.float(-jitter, jitter);
            let y = 2.0 * v - 1.0 + random.float(-jitter, jitter);
            let z = 0.3 * (3.0 * x).sin() * (2.0 * y).cos() + random.float(-0.05, 0.05);
            data.positions.push(Vec3::new(x, y, z));
            let normal = Vec3::new(random.float(-1.0, 1.0), random.float(-1.0, 1.0), random.float(0.1, 1.0));
            let side = if random.next().is_multiple_of(8) { -1.0 } else { 1.0 };
            data.normals.push(normal.normalize() * side);
            data.uvs.push(Vec2::new(2.0 * u, v));
            data.colors.push(Vec3::new(random.float(0.0, 1.0), random.float(0.0, 1.0), 0.3));
        }
    }
    let corner = |i: u32, j: u32| j * (columns + 1) + i;
    for j in 0..rows {
        for i in 0..columns {
            let (a, b, c, d) = (corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1));
            match random.next() % 3 {
                0 => data.indices.extend([a, b, c, a, c, d]),
                1 => data.indices.extend([a, b, d, b, c, d]),
                _ => data.indices.extend([a, c, b, a, d, c]),
            }
        }
    }
    let triangles = columns * rows * 2;
    let third = triangles / 3;
    data.parts = [(0, third, Some(0)), (third, third, Some(1)), (2 * third, triangles - 2 * third, None)]
        .map(|(first_triangle, triangle_count, material)| Part {
            name: String::new(),
            first_triangle,
            triangle_count,
            material,
        })
        .to_vec();
    data.materials = vec![
        Material { specular: Vec3::splat(0.25), shininess: 32.0, ..Material::default() },
        Material {
            diffuse: Vec3::new(0.9, 0.7, 0.5),
            specular: Vec3::splat(0.6),
            shininess: 7.5,
            diffuse_texture: Some(texture.clone()),
            ..Material::default()
        },
    ];
    Mesh::new(data).unwrap()
}

/// A small random texture.
fn texture(random: &mut Random) -> std::sync::Arc<Texture> {
    let rgba: Vec<u8> = (0..8 * 8 * 4).map(|_| random.next() as u8).collect();
    std::sync::Arc::new(Texture::from_rgba8(8, 8, &rgba, Wrap::Repeat).unwrap())
}

/// Seeded frames: every shading mode, beside and across one another (so that the
/// rows of a tile cross triangles of several modes), one item mirrored, one with
/// a draw color, and a camera close enough that the near plane clips triangles.
fn frames<'a>(meshes: &'a [Mesh], random: &mut Random) -> Vec<Frame<'a>> {
    let lighting = Lighting {
        lights: vec![
            Light::Directional { direction: Vec3::new(-0.5, -1.0, -0.7), color: Vec3::splat(0.85) },
            Light::Point { position: Vec3::new(0.3, 0.8, 1.5), color: Vec3::new(0.4, 0.3, 0.2) },
        ],
        ambient: Vec3::new(0.1, 0.12, 0.08),
    };
    // White lights and a grey ambient: with the grey materials, Phong runs light
    // one channel for three (`Grey`), held to the same oracle.
    let white = Lighting {
        lights: vec![
            Light::Directional { direction: Vec3::new(-0.5, -1.0, -0.7), color: Vec3::splat(0.85) },
            Light::Point { position: Vec3::new(0.3, 0.8, 1.5), color: Vec3::splat(0.3) },
        ],
        ambient: Vec3::splat(0.1),
    };
    let modes = [Shading::Unlit, Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::Normals];
    let perspective = glam::camera::rh::proj::directx::perspective(0.9, 4.0 / 3.0, 0.1, 10.0);
    let orthographic = glam::camera::rh::proj::directx::orthographic(-1.4, 1.4, -1.05, 1.05, 0.1, 10.0);
    let mut frames = Vec::new();
    for (round, projection) in [perspective, orthographic, perspective].into_iter().enumerate() {
        let eye = if round == 2 { Vec3::new(0.1, -0.2, 0.32) } else { Vec3::new(0.2, -0.4, 2.4) };
        let view = glam::camera::rh::view::look_at_mat4(eye, Vec3::new(0.0, 0.0, 0.1), Vec3::Y);
        let mut items = Vec::new();
        for (k, &shading) in modes.iter().enumerate() {
            // Side by side on a 3 × 2 grid, overlapping a little, each a little nearer.
            let cell = Vec3::new(0.6 * (k % 3) as f32 - 0.6, 0.45 - 0.9 * (k / 3) as f32, 0.05 * k as f32);
            let offset = cell + Vec3::new(random.float(-0.1, 0.1), random.float(-0.1, 0.1), 0.0);
            let mirror = if k % 2 == 1 { Vec3::new(-1.0, 1.0, 1.0) } else { Vec3::ONE };
            let model = Mat4::from_translation(offset)
                * Mat4::from_rotation_z(random.float(-1.0, 1.0))
                * Mat4::from_scale(mirror * random.float(0.35, 0.5));
            let color = (k == 0 && round == 1).then_some(Vec3::new(0.2, 0.5, 0.9));
            items.push(DrawItem { mesh: &meshes[k % meshes.len()], model, shading, color });
        }
        frames.push(Frame {
            items,
            view,
            projection,
            lighting: if round == 0 { lighting.clone() } else { white.clone() },
            settings: Settings {
                width: 200,
                height: 150,
                ssaa: Ssaa::X1,
                background: Background::Transparent,
                cull: Cull::None,
            },
        });
    }
    frames
}

fn bits(v: Vec3) -> [u32; 3] {
    v.to_array().map(f32::to_bits)
}

/// Every sample of `frame`: the new `shade` (one shader for the frame, its slots
/// reused as the tiles go) and the resolve with `wide` lanes, against the oracle,
/// with the vertices' world positions and normals computed once for the frame
/// (`precomputed`) or by each load. Returns which shading modes were seen and
/// whether a clipped triangle was.
fn check_frame(frame: &Frame, wide: Option<Avx2>, precomputed: bool) -> (Vec<Shading>, bool) {
    let mut prepared: PreparedFrame = prepare::prepare(frame).unwrap();
    for item in &mut prepared.items {
        item.vertices = if precomputed { prepare::shading_vertices(item) } else { Default::default() };
    }
    let prepared = prepared;
    let grid = prepared.grid;
    let width = grid.pixel_width as usize;
    let mut shader = Shader::new(&prepared);
    let mut resolver = Shader::new(&prepared);
    let (mut modes, mut clipped) = (Vec::new(), false);
    for_each_resolved_tile(&prepared, wide, Vec4::ZERO, &mut resolver, |tile| {
        let rect = tile.rect;
        for sy in rect.y0..rect.y1 {
            let row =
                &tile.scratch.ids[(sy - rect.y0) as usize * rect.stride..][..(rect.x1 - rect.x0) as usize];
            for (column, &id) in row.iter().enumerate() {
                let sx = rect.x0 + column as u32;
                let pixel = tile.color[(sy - rect.y0) as usize * width + sx as usize];
                if id == EMPTY {
                    assert_eq!(pixel, encode_pixel(Vec4::ZERO));
                    continue;
                }
                let (x, y) = (grid.sample_position(sx), grid.sample_position(sy));
                let want = old_shade(&prepared, id, x, y);
                let got = shader.shade(id, x, y);
                let t = prepared.triangle(id).1;
                let shading = prepared.items[t.item as usize].shading;
                assert_eq!(bits(got), bits(want), "shade, {shading:?} triangle {id:#x} at ({sx}, {sy})");
                assert_eq!(
                    pixel,
                    encode_opaque(want),
                    "resolve, {shading:?} triangle {id:#x} at ({sx}, {sy})"
                );
                if !modes.contains(&shading) {
                    modes.push(shading);
                }
                clipped |= matches!(t.corners, Corners::Clipped(_));
            }
        }
    });
    (modes, clipped)
}

#[test]
fn every_mode_shades_as_the_full_load_did() {
    let mut random = Random(0x10AD_5EED_0BAD_CAFE);
    let texture = texture(&mut random);
    let meshes = [
        dense_mesh(&mut random, 40, 30, &texture),
        dense_mesh(&mut random, 13, 9, &texture),
        dense_mesh(&mut random, 24, 20, &texture),
    ];
    let (mut seen, mut clipped) = (Vec::new(), false);
    for frame in frames(&meshes, &mut random) {
        for (wide, precomputed) in lane_widths().into_iter().flat_map(|w| [(w, false), (w, true)]) {
            let (modes, any_clipped) = check_frame(&frame, wide, precomputed);
            seen.extend(modes.into_iter().filter(|mode| !seen.contains(mode)).collect::<Vec<_>>());
            clipped |= any_clipped;
        }
    }
    assert_eq!(seen.len(), 5, "every mode shows: {seen:?}");
    assert!(clipped, "the near plane clipped some visible triangle");
}

/// The visible triangles of every mode shaded in a shuffled order, each at a few
/// points around it, many times over: slots pass from one mode to another, with
/// whatever the previous triangle left in the fields the new one does not write.
#[test]
fn reused_slots_shade_as_fresh_loads() {
    let mut random = Random(0x51_0751_0751_0751);
    let texture = texture(&mut random);
    let meshes = [dense_mesh(&mut random, 30, 24, &texture), dense_mesh(&mut random, 17, 11, &texture)];
    for frame in frames(&meshes, &mut random) {
        let prepared: PreparedFrame = prepare::prepare(&frame).unwrap();
        let mut visible = Vec::new();
        for_each_rasterized_tile(&prepared, |_, scratch| {
            visible.extend(scratch.ids.iter().copied().filter(|&id| id != EMPTY));
        });
        visible.sort_unstable();
        visible.dedup();
        let mut shader = Shader::new(&prepared);
        for _ in 0..4 * visible.len() {
            let id = visible[random.below(visible.len() as u64) as usize];
            let t = prepared.triangle(id).1;
            // Around the triangle's first corner, inside or not: any point gives some value.
            let x = i64::from(t.x[0]) + random.below(2048) - 1024;
            let y = i64::from(t.y[0]) + random.below(2048) - 1024;
            let want = old_shade(&prepared, id, x, y);
            assert_eq!(bits(shader.shade(id, x, y)), bits(want), "triangle {id:#x} at ({x}, {y})");
        }
    }
}

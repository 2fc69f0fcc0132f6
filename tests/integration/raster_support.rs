//! Shared helpers for the raster tests: tiny inline meshes and frames.
#![allow(dead_code)]

use gimbal::light::Lighting;
use gimbal::mesh::{Mesh, MeshData};
use gimbal::raster::{Background, Cull, DrawItem, Frame, Settings, Shading, Ssaa};
use glam::{Mat4, Vec2, Vec3};

/// A mesh from positions and triangle indices, all normals `normal`.
pub fn mesh(positions: Vec<Vec3>, indices: Vec<u32>, normal: Vec3) -> Mesh {
    let normals = vec![normal; positions.len()];
    Mesh::new(MeshData { positions, normals, indices, ..MeshData::default() }).unwrap()
}

/// An axis-aligned rectangle `x0..x1 × y0..y1` at height z, counter-clockwise seen from +z.
pub fn rect(x0: f32, y0: f32, x1: f32, y1: f32, z: f32) -> Mesh {
    let positions =
        vec![Vec3::new(x0, y0, z), Vec3::new(x1, y0, z), Vec3::new(x1, y1, z), Vec3::new(x0, y1, z)];
    mesh(positions, vec![0, 1, 2, 0, 2, 3], Vec3::Z)
}

/// The rectangle `x0..x1 × y0..y1` cut into `n × n` cells of two triangles each, with UVs.
pub fn grid(x0: f32, y0: f32, x1: f32, y1: f32, z: f32, n: u32) -> Mesh {
    let mut positions = Vec::new();
    let mut uvs = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
            positions.push(Vec3::new(x0 + (x1 - x0) * u, y0 + (y1 - y0) * v, z));
            uvs.push(Vec2::new(u, v));
        }
    }
    let mut indices = Vec::new();
    let at = |i: u32, j: u32| j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            indices.extend([
                at(i, j),
                at(i + 1, j),
                at(i + 1, j + 1),
                at(i, j),
                at(i + 1, j + 1),
                at(i, j + 1),
            ]);
        }
    }
    let normals = vec![Vec3::Z; positions.len()];
    Mesh::new(MeshData { positions, normals, uvs, indices, ..MeshData::default() }).unwrap()
}

/// A UV sphere of radius `r`, `segments × rings`, outward normals, counter-clockwise from outside.
pub fn sphere(r: f32, segments: u32, rings: u32) -> Mesh {
    let mut positions = Vec::new();
    for ring in 0..=rings {
        let lat = std::f32::consts::PI * ring as f32 / rings as f32;
        for s in 0..=segments {
            let lon = 2.0 * std::f32::consts::PI * s as f32 / segments as f32;
            let (sl, cl) = (libm::sinf(lat), libm::cosf(lat));
            positions.push(Vec3::new(sl * libm::cosf(lon), cl, -sl * libm::sinf(lon)));
        }
    }
    let row = segments + 1;
    let mut indices = Vec::new();
    for ring in 0..rings {
        for s in 0..segments {
            let (a, b, c, d) =
                (ring * row + s, (ring + 1) * row + s, (ring + 1) * row + s + 1, ring * row + s + 1);
            if ring != 0 {
                indices.extend([a, b, d]);
            }
            if ring != rings - 1 {
                indices.extend([d, b, c]);
            }
        }
    }
    let normals = positions.clone();
    let positions = positions.into_iter().map(|p| p * r).collect();
    Mesh::new(MeshData { positions, normals, indices, ..MeshData::default() }).unwrap()
}

/// Orthographic projection where world `(x, y)` is pixel `(x, height − y)`; z in −10..10 is visible.
pub fn pixel_ortho(width: u32, height: u32) -> Mat4 {
    glam::camera::rh::proj::directx::orthographic(0.0, width as f32, 0.0, height as f32, -10.0, 10.0)
}

/// Settings for a small exact frame: no supersampling, no culling, transparent.
pub fn settings(width: u32, height: u32, ssaa: Ssaa) -> Settings {
    Settings { width, height, ssaa, background: Background::Transparent, cull: Cull::None }
}

/// A frame of one unlit white item.
pub fn frame<'a>(meshes: &[&'a Mesh], view: Mat4, projection: Mat4, settings: Settings) -> Frame<'a> {
    Frame {
        items: meshes
            .iter()
            .map(|m| DrawItem {
                mesh: m,
                model: Mat4::IDENTITY,
                shading: Shading::Unlit,
                color: Some(Vec3::ONE),
            })
            .collect(),
        view,
        projection,
        lighting: Lighting::default(),
        settings,
    }
}

/// Alpha channel of every pixel, row-major.
pub fn alphas(pixmap: &tiny_skia::Pixmap) -> Vec<u8> {
    pixmap.pixels().iter().map(|p| p.alpha()).collect()
}

/// The set of covered pixels as a 0/1 mask from counts, checking none is hit twice.
pub fn assert_at_most_once(counts: &[u32], what: &str) {
    if let Some((i, c)) = counts.iter().enumerate().find(|(_, c)| **c > 1) {
        panic!("{what}: sample {i} covered {c} times");
    }
}

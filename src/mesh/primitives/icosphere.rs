//! The geodesic sphere: a subdivided icosahedron.

use std::collections::HashMap;

use glam::Vec3;

use super::builder::Builder;
use super::{PrimitiveError, check_count};
use crate::mesh::Mesh;

/// The golden ratio, the icosahedron's coordinate.
const PHI: f32 = 1.618_034;

/// The icosahedron's corners `(0, ±1, ±φ)` cyclically permuted, and its 20 faces
/// counter-clockwise from outside.
const CORNERS: [[f32; 3]; 12] = [
    [-1.0, PHI, 0.0],
    [1.0, PHI, 0.0],
    [-1.0, -PHI, 0.0],
    [1.0, -PHI, 0.0],
    [0.0, -1.0, PHI],
    [0.0, 1.0, PHI],
    [0.0, -1.0, -PHI],
    [0.0, 1.0, -PHI],
    [PHI, 0.0, -1.0],
    [PHI, 0.0, 1.0],
    [-PHI, 0.0, -1.0],
    [-PHI, 0.0, 1.0],
];
const FACES: [[u32; 3]; 20] = [
    [0, 11, 5],
    [0, 5, 1],
    [0, 1, 7],
    [0, 7, 10],
    [0, 10, 11],
    [1, 5, 9],
    [5, 11, 4],
    [11, 10, 2],
    [10, 7, 6],
    [7, 1, 8],
    [3, 9, 4],
    [3, 4, 2],
    [3, 2, 6],
    [3, 6, 8],
    [3, 8, 9],
    [4, 9, 5],
    [2, 4, 11],
    [6, 2, 10],
    [8, 6, 7],
    [9, 8, 1],
];

/// The unit sphere as an icosahedron whose triangles are each split in four
/// `subdivisions` times, new vertices pushed out to the sphere: `20 · 4^subdivisions`
/// triangles sharing their vertices, normals equal to the positions, no UVs.
/// `subdivisions` in 0..=8.
///
/// ```
/// let ico = gimbal::mesh::primitives::icosphere(1).unwrap();
/// assert_eq!((ico.positions().len(), ico.triangle_count()), (42, 80));
/// ```
pub fn icosphere(subdivisions: u32) -> Result<Mesh, PrimitiveError> {
    check_count("icosphere", "subdivisions", subdivisions, 0..=8, "0..=8")?;
    let mut positions: Vec<Vec3> = CORNERS.iter().map(|&c| Vec3::from_array(c).normalize()).collect();
    let mut faces = FACES.to_vec();
    for _ in 0..subdivisions {
        faces = subdivide(&faces, &mut positions);
    }
    let mut b = Builder::default();
    for &p in &positions {
        b.vertex(p, p, None);
    }
    for [a, c, d] in faces {
        b.triangle(a, c, d);
    }
    b.end_part("icosphere", None);
    Ok(b.finish())
}

/// Splits each triangle into four at its edge midpoints, pushed onto the unit sphere.
/// A midpoint is made once per edge (keyed by its sorted ends) so neighbours share it.
fn subdivide(faces: &[[u32; 3]], positions: &mut Vec<Vec3>) -> Vec<[u32; 3]> {
    let mut midpoints: HashMap<(u32, u32), u32> = HashMap::new();
    let mut midpoint = |a: u32, b: u32, positions: &mut Vec<Vec3>| {
        *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
            positions.push((positions[a as usize] + positions[b as usize]).normalize());
            (positions.len() - 1) as u32
        })
    };
    let mut out = Vec::with_capacity(faces.len() * 4);
    for &[a, b, c] in faces {
        let (ab, bc, ca) = (midpoint(a, b, positions), midpoint(b, c, positions), midpoint(c, a, positions));
        out.extend_from_slice(&[[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
    }
    out
}

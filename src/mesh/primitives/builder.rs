//! Accumulates vertices, triangles and parts, then orders vertices by first use.

use glam::{Vec2, Vec3};

use crate::mesh::normals::{face_cross, unit_or_fallback};
use crate::mesh::{Material, Mesh, MeshData, Part};

/// Builds a [`Mesh`] piece by piece.
#[derive(Default)]
pub(super) struct Builder {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    uvs: Vec<Option<Vec2>>,
    indices: Vec<u32>,
    parts: Vec<Part>,
    materials: Vec<Material>,
    part_start: usize,
}

impl Builder {
    /// Adds a vertex and returns its index.
    pub fn vertex(&mut self, position: Vec3, normal: Vec3, uv: Option<Vec2>) -> u32 {
        self.positions.push(position);
        self.normals.push(unit_or_fallback(normal));
        self.uvs.push(uv);
        (self.positions.len() - 1) as u32
    }

    /// Adds triangle `a b c`, counter-clockwise seen from the front.
    pub fn triangle(&mut self, a: u32, b: u32, c: u32) {
        self.indices.extend_from_slice(&[a, b, c]);
    }

    /// Adds quad `a b c d` (counter-clockwise) as triangles `a b c` and `a c d`.
    pub fn quad(&mut self, a: u32, b: u32, c: u32, d: u32) {
        self.triangle(a, b, c);
        self.triangle(a, c, d);
    }

    /// Adds a planar convex polygon (counter-clockwise seen from the front) with
    /// vertices of its own carrying its face normal, fanned from its first corner.
    pub fn flat_polygon(&mut self, corners: &[Vec3]) {
        let normal = newell_normal(corners);
        let first = self.positions.len() as u32;
        for &corner in corners {
            self.vertex(corner, normal, None);
        }
        for k in 1..corners.len().saturating_sub(1) as u32 {
            self.triangle(first, first + k, first + k + 1);
        }
    }

    /// Adds a convex solid given by its planar faces; each face's corners go round its
    /// rim in either direction and are turned to face away from the solid's centre,
    /// which for a convex solid is outward.
    pub fn convex_solid(&mut self, faces: &[Vec<Vec3>]) {
        let corners: Vec<Vec3> = faces.iter().flatten().copied().collect();
        let centre = corners.iter().copied().sum::<Vec3>() / corners.len().max(1) as f32;
        for face in faces {
            let mut face = face.clone();
            if newell_normal(&face).dot(face[0] - centre) < 0.0 {
                face.reverse();
            }
            self.flat_polygon(&face);
        }
    }

    /// Adds a material and returns its index.
    pub fn material(&mut self, material: Material) -> usize {
        self.materials.push(material);
        self.materials.len() - 1
    }

    /// Closes the current part: the triangles added since the previous one.
    pub fn end_part(&mut self, name: &str, material: Option<usize>) {
        let triangles = self.indices.len() / 3;
        self.parts.push(Part {
            name: name.to_string(),
            first_triangle: self.part_start as u32,
            triangle_count: (triangles - self.part_start) as u32,
            material,
        });
        self.part_start = triangles;
    }

    /// The mesh, vertices renumbered in order of first use (unused ones dropped). UVs
    /// are kept when every vertex has one.
    pub fn finish(self) -> Mesh {
        let mut new_index = vec![u32::MAX; self.positions.len()];
        let mut order = Vec::with_capacity(self.positions.len());
        let indices = self
            .indices
            .iter()
            .map(|&old| {
                let slot = &mut new_index[old as usize];
                if *slot == u32::MAX {
                    *slot = order.len() as u32;
                    order.push(old as usize);
                }
                *slot
            })
            .collect();
        let all_uvs = order.iter().all(|&old| self.uvs[old].is_some());
        // Every primitive is checked against the one validator by the tests.
        Mesh::trusted(MeshData {
            positions: order.iter().map(|&old| self.positions[old]).collect(),
            normals: order.iter().map(|&old| self.normals[old]).collect(),
            uvs: if all_uvs {
                order.iter().map(|&old| self.uvs[old].unwrap_or_default()).collect()
            } else {
                vec![]
            },
            indices,
            parts: self.parts,
            materials: self.materials,
            ..MeshData::default()
        })
    }
}

/// The normal of a planar polygon: the sum of its fan's face crosses, normalized.
fn newell_normal(corners: &[Vec3]) -> Vec3 {
    let mut sum = Vec3::ZERO;
    for k in 1..corners.len().saturating_sub(1) {
        sum += face_cross(corners[0], corners[k], corners[k + 1]);
    }
    unit_or_fallback(sum)
}

/// The point at `angle` radians on the unit circle of the XZ plane, measured from +Z
/// toward +X: `(sin, 0, cos)`. Seen from outside with +Y up, growing angles run left
/// to right, so a parameter `u` that grows with the angle reads naturally on a texture.
pub(super) fn around_y(angle: f32) -> Vec3 {
    let (sin, cos) = crate::transform::trig::sin_cos(angle);
    Vec3::new(sin, 0.0, cos)
}

/// `2π · k / n` for `k` taken modulo `n`, so the seam's last column repeats the first
/// column's bits exactly and the closed shape stays watertight.
pub(super) fn turn_fraction(k: u32, n: u32) -> f32 {
    std::f32::consts::TAU * (k % n) as f32 / n as f32
}

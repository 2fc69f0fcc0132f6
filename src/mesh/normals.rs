//! Vertex normals: area-weighted smooth, flat (split vertices), and file normals.

use std::collections::HashMap;

use glam::{Vec2, Vec3};

use super::Mesh;

/// The normal given where none can be computed (a vertex whose triangles all have zero
/// area, or one no triangle uses): +Z, facing the default camera that looks down −Z.
pub const FALLBACK_NORMAL: Vec3 = Vec3::Z;

/// The unnormalized normal of triangle `a b c`, counter-clockwise seen from the front:
/// `(b − a) × (c − a)`, whose length is twice the triangle's area.
///
/// ```
/// use glam::Vec3;
/// let n = gimbal::mesh::face_cross(Vec3::ZERO, Vec3::X, Vec3::Y);
/// assert_eq!(n, Vec3::Z);
/// ```
pub fn face_cross(a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    (b - a).cross(c - a)
}

/// `v` scaled to unit length, or [`FALLBACK_NORMAL`] if it is zero or not finite.
pub fn unit_or_fallback(v: Vec3) -> Vec3 {
    v.try_normalize().unwrap_or(FALLBACK_NORMAL)
}

/// Positions compare equal as keys when equal as numbers (so −0 welds with +0).
fn weld_key(p: Vec3) -> [u32; 3] {
    // Adding +0.0 turns −0.0 into +0.0 and leaves every other value alone.
    [(p.x + 0.0).to_bits(), (p.y + 0.0).to_bits(), (p.z + 0.0).to_bits()]
}

impl Mesh {
    /// The three corner positions of triangle `t`. `t < triangle_count()`.
    pub fn triangle_positions(&self, t: usize) -> [Vec3; 3] {
        let corner = |k: usize| self.positions[self.indices[3 * t + k] as usize];
        [corner(0), corner(1), corner(2)]
    }

    /// Replaces `normals` by area-weighted smooth normals: each vertex gets the
    /// normalized sum of the unnormalized [`face_cross`] of every triangle touching a
    /// vertex at the *same position*, so seams split only for UVs (a UV sphere's
    /// meridian, a cube's corners) still shade smoothly. Where the sum is zero the
    /// vertex gets [`FALLBACK_NORMAL`]. Triangles are summed in index order, so the
    /// result is deterministic.
    ///
    /// ```
    /// // Every vertex of an icosahedron sees five identical triangles around it, so its
    /// // smooth normal points straight out, along its position.
    /// let mut mesh = gimbal::mesh::primitives::icosphere(0).unwrap().to_flat_shaded();
    /// mesh.compute_smooth_normals(); // back from faceted to smooth
    /// for (n, p) in mesh.normals().iter().zip(mesh.positions()) {
    ///     assert!((*n - p.normalize()).length() < 1e-6);
    /// }
    /// ```
    pub fn compute_smooth_normals(&mut self) {
        let (slot_of_vertex, slots) = self.weld_slots();
        let mut sums = vec![Vec3::ZERO; slots];
        // Invariant: every index < positions.len() (a Mesh guarantee) and every slot < slots.
        for t in 0..self.triangle_count() {
            let [a, b, c] = self.triangle_positions(t);
            let cross = face_cross(a, b, c);
            for k in 0..3 {
                sums[slot_of_vertex[self.indices[3 * t + k] as usize]] += cross;
            }
        }
        self.normals = slot_of_vertex.iter().map(|&slot| unit_or_fallback(sums[slot])).collect();
    }

    /// For each vertex, the index of its distinct position, and how many there are.
    fn weld_slots(&self) -> (Vec<usize>, usize) {
        let mut slot_of_key: HashMap<[u32; 3], usize> = HashMap::with_capacity(self.positions.len());
        let slot_of_vertex = self
            .positions
            .iter()
            .map(|&p| {
                let next = slot_of_key.len();
                *slot_of_key.entry(weld_key(p)).or_insert(next)
            })
            .collect();
        (slot_of_vertex, slot_of_key.len())
    }

    /// A faceted copy: every triangle gets three vertices of its own carrying its face
    /// normal (normalized [`face_cross`], or [`FALLBACK_NORMAL`] for a zero-area
    /// triangle). Positions and UVs are copied; parts and materials are unchanged.
    ///
    /// ```
    /// use glam::Vec3;
    /// let flat = gimbal::mesh::primitives::icosphere(0).unwrap().to_flat_shaded();
    /// assert_eq!(flat.positions().len(), 60);
    /// let [a, b, c] = flat.triangle_positions(0);
    /// assert!((flat.normals()[0] - (a + b + c).normalize()).length() < 1e-6);
    /// ```
    pub fn to_flat_shaded(&self) -> Mesh {
        let corners = self.indices.len();
        let mut flat = Mesh {
            positions: Vec::with_capacity(corners),
            normals: Vec::with_capacity(corners),
            uvs: Vec::with_capacity(if self.uvs.is_empty() { 0 } else { corners }),
            colors: Vec::with_capacity(if self.colors.is_empty() { 0 } else { corners }),
            indices: (0..corners as u32).collect(),
            lines: Vec::with_capacity(self.lines.len()),
            points: Vec::with_capacity(self.points.len()),
            parts: self.parts.clone(),
            materials: self.materials.clone(),
        };
        // Invariant: the vectors were reserved for exactly 3 · triangle_count() corners.
        for t in 0..self.triangle_count() {
            let [a, b, c] = self.triangle_positions(t);
            let normal = unit_or_fallback(face_cross(a, b, c));
            for k in 0..3 {
                let vertex = self.indices[3 * t + k] as usize;
                flat.positions.push(self.positions[vertex]);
                flat.copy_attributes(self, vertex, normal);
            }
        }
        // Lines and points have no face normal: each end keeps its own vertex, copied.
        for segment in &self.lines {
            let copied = segment.map(|vertex| flat.copy_vertex(self, vertex as usize));
            flat.lines.push(copied);
        }
        for &vertex in &self.points {
            let copied = flat.copy_vertex(self, vertex as usize);
            flat.points.push(copied);
        }
        flat
    }

    /// Appends vertex `vertex` of `source` (position, normal, UV, color) and returns its index.
    fn copy_vertex(&mut self, source: &Mesh, vertex: usize) -> u32 {
        let index = self.positions.len() as u32;
        self.positions.push(source.positions[vertex]);
        self.copy_attributes(source, vertex, source.normals.get(vertex).copied().unwrap_or(FALLBACK_NORMAL));
        index
    }

    /// Pushes `normal` and vertex `vertex`'s UV and color (where `source` has them).
    fn copy_attributes(&mut self, source: &Mesh, vertex: usize, normal: Vec3) {
        self.normals.push(normal);
        if !source.uvs.is_empty() {
            self.uvs.push(source.uvs.get(vertex).copied().unwrap_or(Vec2::ZERO));
        }
        if !source.colors.is_empty() {
            self.colors.push(source.colors.get(vertex).copied().unwrap_or(Vec3::ONE));
        }
    }

    /// Normalizes normals read from a file. Normals already unit to within 1e-6 in
    /// squared length are kept bit-exact (so a mesh written by [`Mesh::write_obj`] loads
    /// back identical); zero-length ones are replaced by the smooth normal of their
    /// vertex. Returns how many were zero.
    pub(crate) fn normalize_file_normals(&mut self) -> usize {
        let mut zero = Vec::new();
        for (i, normal) in self.normals.iter_mut().enumerate() {
            if (normal.length_squared() - 1.0).abs() <= 1e-6 {
                continue;
            }
            match normal.try_normalize() {
                Some(unit) => *normal = unit,
                None => zero.push(i),
            }
        }
        if !zero.is_empty() {
            let file_normals = std::mem::take(&mut self.normals);
            self.compute_smooth_normals();
            let smooth = std::mem::replace(&mut self.normals, file_normals);
            for &i in &zero {
                self.normals[i] = smooth[i];
            }
        }
        zero.len()
    }

    /// How many triangles have zero area in `f32` arithmetic (a repeated vertex,
    /// collinear corners), the ones the rasterizer will drop.
    pub fn degenerate_triangle_count(&self) -> usize {
        (0..self.triangle_count())
            .filter(|&t| {
                let [a, b, c] = self.triangle_positions(t);
                face_cross(a, b, c) == Vec3::ZERO
            })
            .count()
    }
}

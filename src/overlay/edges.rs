//! The unique edges of a mesh, and which of them are feature edges.
//!
//! OBJ meshes split a vertex wherever its normal or UV changes, so two faces
//! meeting at a crease usually share *positions*, not indices. Edges are
//! therefore keyed by welded vertices: every vertex is replaced by the first
//! vertex with bit-identical position (with −0.0 read as 0.0).

use glam::{Vec3, Vec4};

use crate::mesh::Mesh;

/// One undirected edge by welded vertex indices, `low < high`.
pub(crate) type Edge = [u32; 2];

/// Each vertex's representative: the smallest index with the same position.
fn weld(positions: &[Vec3]) -> Vec<u32> {
    // `+ 0.0` turns −0.0 into 0.0 so the two compare equal bit for bit.
    let key = |i: u32| positions[i as usize].to_array().map(|c| (c + 0.0).to_bits());
    let mut order: Vec<u32> = (0..positions.len() as u32).collect();
    order.sort_by_key(|&i| (key(i), i));
    let mut representative = vec![0; positions.len()];
    let mut first = 0;
    for (rank, &vertex) in order.iter().enumerate() {
        if rank == 0 || key(vertex) != key(order[rank - 1]) {
            first = vertex; // the sort puts the smallest index of each group first
        }
        representative[vertex as usize] = first;
    }
    representative
}

/// Every triangle edge as `(low, high, triangle)`, sorted so equal edges are adjacent.
/// Edges collapsed to a point by welding are dropped. Triangles for which `keep` is false are skipped.
fn half_edges(mesh: &Mesh, keep: impl Fn(usize) -> bool) -> Vec<(u32, u32, u32)> {
    let welded = weld(mesh.positions());
    let mut edges = Vec::with_capacity(mesh.indices().len());
    for (triangle, corners) in mesh.indices().chunks_exact(3).enumerate() {
        if !keep(triangle) {
            continue;
        }
        for k in 0..3 {
            let (a, b) = (welded[corners[k] as usize], welded[corners[(k + 1) % 3] as usize]);
            if a != b {
                edges.push((a.min(b), a.max(b), triangle as u32));
            }
        }
    }
    edges.sort_unstable();
    edges
}

/// Each unique undirected edge once, in ascending order.
pub(crate) fn unique_edges(mesh: &Mesh) -> Vec<Edge> {
    let mut edges: Vec<Edge> = half_edges(mesh, |_| true).into_iter().map(|(a, b, _)| [a, b]).collect();
    edges.dedup();
    edges
}

/// The object-space (unnormalized) normal of a triangle, by its winding.
fn face_normal(mesh: &Mesh, triangle: u32) -> Vec3 {
    let corner = |k: usize| mesh.positions()[mesh.indices()[triangle as usize * 3 + k] as usize];
    (corner(1) - corner(0)).cross(corner(2) - corner(0))
}

/// Whether a triangle faces the viewer, from its clip-space corners.
///
/// `det[xyw]` of the three corners is the screen-space signed area times
/// `w₀w₁w₂` (positive counter-clockwise with +y up); it equals the plane's
/// side of the eye and stays meaningful when a corner is behind the eye,
/// where the screen area does not exist.
fn faces_viewer(clip: &[Vec4], mesh: &Mesh, triangle: u32) -> bool {
    let corner = |k: usize| {
        let c = clip[mesh.indices()[triangle as usize * 3 + k] as usize];
        Vec3::new(c.x, c.y, c.w)
    };
    corner(0).dot(corner(1).cross(corner(2))) > 0.0
}

/// Boundary, non-manifold, crease and silhouette edges, each once, ascending.
///
/// - boundary: one face; non-manifold: more than two.
/// - crease: two faces whose normals differ by more than the angle whose cosine is `crease_cos`.
/// - silhouette: two faces of which exactly one faces the viewer (`clip` holds each vertex in clip space).
///
/// Degenerate (zero-area) triangles take no part: they have no normal.
pub(crate) fn feature_edges(mesh: &Mesh, clip: &[Vec4], crease_cos: f32) -> Vec<Edge> {
    let normals: Vec<Vec3> = (0..mesh.triangle_count() as u32).map(|t| face_normal(mesh, t)).collect();
    let edges = half_edges(mesh, |t| normals[t] != Vec3::ZERO && normals[t].is_finite());
    let mut features = Vec::new();
    for group in edges.chunk_by(|x, y| (x.0, x.1) == (y.0, y.1)) {
        let is_feature = match group {
            [(_, _, s), (_, _, t)] => {
                let (ns, nt) = (normals[*s as usize], normals[*t as usize]);
                let crease = ns.dot(nt) < crease_cos * ns.length() * nt.length();
                crease || faces_viewer(clip, mesh, *s) != faces_viewer(clip, mesh, *t)
            }
            _ => true,
        };
        if is_feature {
            features.push([group[0].0, group[0].1]);
        }
    }
    features
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::MeshData;

    /// A unit square split along its diagonal, with the corner (1, 1) duplicated
    /// as vertex 4 as an OBJ loader would for a UV seam.
    fn split_square() -> Mesh {
        Mesh::new(MeshData {
            positions: vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
                Vec3::new(1.0, 1.0, -0.0),
            ],
            normals: vec![Vec3::Z; 5],
            indices: vec![0, 1, 2, 0, 4, 3],
            ..MeshData::default()
        })
        .unwrap()
    }

    #[test]
    fn welding_merges_equal_positions_including_negative_zero() {
        assert_eq!(weld(split_square().positions()), vec![0, 1, 2, 3, 2]);
    }

    #[test]
    fn a_split_square_has_five_unique_edges() {
        assert_eq!(unique_edges(&split_square()), vec![[0, 1], [0, 2], [0, 3], [1, 2], [2, 3]]);
    }

    #[test]
    fn the_flat_diagonal_is_not_a_feature() {
        let mesh = split_square();
        let clip: Vec<Vec4> = mesh.positions().iter().map(|p| p.extend(1.0)).collect();
        assert_eq!(feature_edges(&mesh, &clip, 0.9), vec![[0, 1], [0, 3], [1, 2], [2, 3]]);
    }
}

//! Checking a mesh against the guarantees documented on [`Mesh`].

#[cfg(doc)]
use super::Mesh;
use super::MeshData;

/// A mesh breaks one of [`Mesh`]'s guarantees; the text says which and where.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("invalid mesh: {0}")]
pub struct InvalidMesh(pub String);

/// How far from 1 a normal's length may be and still count as unit.
pub const UNIT_TOLERANCE: f32 = 1e-5;

/// Unit within [`UNIT_TOLERANCE`]; false for NaN.
fn is_unit(n: glam::Vec3) -> bool {
    (n.length() - 1.0).abs() <= UNIT_TOLERANCE
}

/// Checks `mesh` against every guarantee of [`Mesh`]: the one validator, which
/// [`Mesh::new`] runs, so no later stage checks a mesh again.
pub(super) fn check(mesh: &MeshData) -> Result<(), InvalidMesh> {
    let fail = |text: String| Err(InvalidMesh(text));
    let vertices = mesh.positions.len();
    if mesh.normals.len() != vertices {
        return fail(format!("{} normals for {vertices} positions", mesh.normals.len()));
    }
    if !mesh.uvs.is_empty() && mesh.uvs.len() != vertices {
        return fail(format!("{} uvs for {vertices} positions", mesh.uvs.len()));
    }
    if !mesh.indices.len().is_multiple_of(3) {
        return fail(format!("{} indices is not a multiple of 3", mesh.indices.len()));
    }
    if let Some((at, index)) = mesh.indices.iter().enumerate().find(|&(_, &i)| i as usize >= vertices) {
        return fail(format!("index {index} at position {at} is not below {vertices}"));
    }
    if let Some(i) = mesh.positions.iter().position(|p| !p.is_finite()) {
        return fail(format!("position {i} is not finite"));
    }
    if let Some(i) = mesh.uvs.iter().position(|uv| !uv.is_finite()) {
        return fail(format!("uv {i} is not finite"));
    }
    if !mesh.colors.is_empty() && mesh.colors.len() != vertices {
        return fail(format!("{} colors for {vertices} positions", mesh.colors.len()));
    }
    if let Some(i) = mesh.colors.iter().position(|c| !c.is_finite()) {
        return fail(format!("color {i} is not finite"));
    }
    let mut element_indices = mesh.lines.iter().flatten().chain(&mesh.points);
    if let Some(index) = element_indices.find(|&&i| i as usize >= vertices) {
        return fail(format!("line or point index {index} is not below {vertices}"));
    }
    if let Some(i) = mesh.normals.iter().position(|n| !is_unit(*n)) {
        return fail(format!("normal {i} = {} is not unit", mesh.normals[i]));
    }
    check_parts(mesh)
}

fn check_parts(mesh: &MeshData) -> Result<(), InvalidMesh> {
    let mut next = 0u64;
    for (i, part) in mesh.parts.iter().enumerate() {
        if u64::from(part.first_triangle) != next {
            return Err(InvalidMesh(format!(
                "part {i} starts at triangle {}, not {next}",
                part.first_triangle
            )));
        }
        next += u64::from(part.triangle_count);
        if part.material.is_some_and(|m| m >= mesh.materials.len()) {
            return Err(InvalidMesh(format!("part {i} names a material that does not exist")));
        }
    }
    let triangles = mesh.indices.len() / 3;
    if next != triangles as u64 {
        return Err(InvalidMesh(format!("parts cover {next} of {triangles} triangles")));
    }
    Ok(())
}

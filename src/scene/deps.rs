//! TEMPORARY adapter over the mesh pieces being written on another branch
//! (OBJ loading and primitives), so the merge changes this file only.

use std::path::Path;

use glam::Vec3;

use crate::mesh::Mesh;

/// Loads an OBJ file.
pub fn load_obj(path: &Path) -> Result<Mesh, String> {
    Err(format!("cannot load {}: OBJ loading is not merged yet", path.display()))
}

/// The names `primitive = "..."` accepts.
pub const PRIMITIVE_NAMES: &[&str] = &["cube", "uv_sphere", "icosphere", "torus", "airplane", "arrow", "letter_f"];

/// A built-in mesh by name.
pub fn primitive(name: &str) -> Option<Mesh> {
    PRIMITIVE_NAMES.contains(&name).then(tetrahedron)
}

/// Stand-in for the primitives until they merge.
fn tetrahedron() -> Mesh {
    let positions = vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
    Mesh {
        normals: positions.iter().map(|_| Vec3::Y).collect(),
        positions,
        indices: vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3],
        ..Mesh::default()
    }
}

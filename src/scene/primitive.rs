//! `primitive = "..."`: the built-in meshes a scene can name, with the same
//! parameters as the meshes in assets/meshes/.

use crate::mesh::{Mesh, primitives};

/// The names `primitive = "..."` accepts.
pub const PRIMITIVE_NAMES: &[&str] =
    &["cube", "textured_cube", "uv_sphere", "icosphere", "torus", "ring", "airplane", "arrow", "letter_f"];

/// The built-in mesh called `name`, `None` for an unknown name.
///
/// ```
/// let f = gimbal::scene::primitive::primitive("letter_f").unwrap();
/// assert!(f.triangle_count() > 0);
/// assert!(gimbal::scene::primitive::primitive("teapot").is_none());
/// ```
pub fn primitive(name: &str) -> Option<Mesh> {
    let mesh = match name {
        "cube" => primitives::cube(),
        "textured_cube" => primitives::textured_cube(),
        // The resolutions of assets/meshes (the mesh helper's gen_assets); these
        // parameters are in range, so the builders cannot fail here.
        "uv_sphere" => primitives::uv_sphere(32, 16).ok()?,
        "icosphere" => primitives::icosphere(3).ok()?,
        "torus" => primitives::torus(1.0, 0.35, 48, 24).ok()?,
        // A thin torus for gimbal rings and circles in figures: thin enough to
        // read as a ring, fine enough that a 1280-pixel-wide figure shows no facets.
        "ring" => primitives::torus(1.0, 0.04, 128, 12).ok()?,
        "airplane" => primitives::airplane(),
        "arrow" => primitives::arrow(),
        "letter_f" => primitives::letter_f(),
        _ => return None,
    };
    Some(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_name_builds_a_valid_mesh() {
        for name in PRIMITIVE_NAMES {
            let mesh = primitive(name).unwrap_or_else(|| panic!("{name}"));
            assert!(mesh.validate().is_ok(), "{name}");
        }
    }
}

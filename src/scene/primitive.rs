//! `primitive = "..."`: the built-in meshes a scene can name, with the same
//! parameters as the meshes in assets/meshes/ ([`primitives::NAMED`]).

use crate::mesh::{Mesh, primitives};

/// The names `primitive = "..."` accepts, in the order of [`primitives::NAMED`].
pub const PRIMITIVE_NAMES: [&str; primitives::NAMED.len()] = {
    let mut names = [""; primitives::NAMED.len()];
    let mut i = 0;
    while i < names.len() {
        names[i] = primitives::NAMED[i].0;
        i += 1;
    }
    names
};

/// The built-in mesh called `name`, `None` for an unknown name.
///
/// ```
/// let f = gimbal::scene::primitive::primitive("letter_f").unwrap();
/// assert!(f.triangle_count() > 0);
/// assert!(gimbal::scene::primitive::primitive("teapot").is_none());
/// ```
pub fn primitive(name: &str) -> Option<Mesh> {
    // The shipped parameters are in range (the test below builds each), so
    // the builders cannot fail here.
    primitives::named(name)?.ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_name_builds_a_valid_mesh() {
        for name in PRIMITIVE_NAMES {
            let mesh = primitive(name).unwrap_or_else(|| panic!("{name}"));
            // Built trusted: check it against the one validator again.
            assert!(crate::mesh::Mesh::new(mesh.into_data()).is_ok(), "{name}");
        }
        assert_eq!(PRIMITIVE_NAMES[0], "cube");
    }
}

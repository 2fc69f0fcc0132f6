//! The cube −1..1, plain and textured.

use glam::{Vec2, Vec3};

use super::builder::Builder;
use super::checker::checker_material;
use crate::mesh::Mesh;

/// Each face as (outward normal, u axis, v axis) with `u × v = normal`, so the corners
/// `n − u − v, n + u − v, n + u + v, n − u + v` run counter-clockwise seen from outside.
/// Side faces have v = +Y (texture upright); the top has v = −Z and the bottom v = +Z,
/// so both read upright seen from the front (+Z) tilting over them.
const FACES: [(Vec3, Vec3, Vec3); 6] = [
    (Vec3::X, Vec3::NEG_Z, Vec3::Y),
    (Vec3::NEG_X, Vec3::Z, Vec3::Y),
    (Vec3::Y, Vec3::X, Vec3::NEG_Z),
    (Vec3::NEG_Y, Vec3::X, Vec3::Z),
    (Vec3::Z, Vec3::X, Vec3::Y),
    (Vec3::NEG_Z, Vec3::NEG_X, Vec3::Y),
];

fn cube_builder() -> Builder {
    let mut b = Builder::default();
    for (normal, u, v) in FACES {
        let mut corner = |s: f32, t: f32| {
            let uv = Vec2::new((s + 1.0) * 0.5, (t + 1.0) * 0.5);
            b.vertex(normal + u * s + v * t, normal, Some(uv))
        };
        let ids = [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)];
        b.quad(ids[0], ids[1], ids[2], ids[3]);
    }
    b
}

/// The cube −1..1: 6 faces of 4 vertices each (24 vertices, 12 triangles), flat
/// axis-aligned normals, each face's UVs spanning 0..1 upright (see the face table in
/// the source). Faces in the order +X, −X, +Y, −Y, +Z, −Z; one part `cube`, no material.
///
/// ```
/// let cube = gimbal::mesh::primitives::cube();
/// assert_eq!((cube.positions().len(), cube.triangle_count()), (24, 12));
/// assert_eq!(cube.bounds().unwrap().size(), glam::Vec3::splat(2.0));
/// ```
pub fn cube() -> Mesh {
    let mut b = cube_builder();
    b.end_part("cube", None);
    b.finish()
}

/// [`cube`] with material `checker`: white `Kd` and the checkerboard
/// ([`super::checker_texture`]) as `map_Kd` on every face, the red mark at each face's
/// UV origin (its lower-left corner seen from outside). One part `textured_cube`.
///
/// ```
/// let cube = gimbal::mesh::primitives::textured_cube();
/// assert!(cube.materials()[0].diffuse_texture.is_some());
/// assert_eq!(cube.parts()[0].material, Some(0));
/// ```
pub fn textured_cube() -> Mesh {
    let mut b = cube_builder();
    let checker = b.material(checker_material());
    b.end_part("textured_cube", Some(checker));
    b.finish()
}

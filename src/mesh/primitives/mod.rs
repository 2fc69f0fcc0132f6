//! Meshes made in code: the shapes gimbal's figures, tests and `assets/` use.
//!
//! Every primitive is counter-clockwise seen from outside, has unit normals, one part
//! per piece, and passes [`Mesh::validate`]. Closed ones are watertight: every edge
//! is shared by exactly two triangles running it in opposite directions. Unless said
//! otherwise a shape is centred at the origin and fits −1..1 on every axis, with +Y up.
//! Vertices are ordered by first use in `indices`, which is the order an OBJ written by
//! [`Mesh::write_obj`] loads back in, so assets round-trip exactly.
//!
//! Shapes with a size parameter return [`PrimitiveError`] rather than panic or
//! exhaust memory when it is out of range.

mod airplane;
mod arrow;
mod builder;
mod checker;
mod cube;
mod fan;
mod grid_quad;
mod icosphere;
mod letter_f;
mod torus;
mod uv_sphere;

pub use airplane::airplane;
pub use arrow::arrow;
pub use checker::{CHECKER_SIZE, CHECKER_SQUARES, checker_plane, checker_rgba8, checker_texture};
pub use cube::{cube, textured_cube};
pub use fan::fan;
pub use grid_quad::grid_quad;
pub use icosphere::icosphere;
pub use letter_f::letter_f;
pub use torus::torus;
pub use uv_sphere::uv_sphere;

use super::Mesh;

/// A primitive's parameter is outside the range it supports.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{shape}: {parameter} is {value}, expected {allowed}")]
pub struct PrimitiveError {
    /// The primitive (`uv_sphere`...).
    pub shape: &'static str,
    /// The parameter's name.
    pub parameter: &'static str,
    /// The value given, as text.
    pub value: String,
    /// The supported range, in words.
    pub allowed: &'static str,
}

/// Checks `value` is in `range`, naming the shape and parameter otherwise.
fn check_count(
    shape: &'static str,
    parameter: &'static str,
    value: u32,
    range: std::ops::RangeInclusive<u32>,
    allowed: &'static str,
) -> Result<(), PrimitiveError> {
    if range.contains(&value) {
        Ok(())
    } else {
        Err(PrimitiveError { shape, parameter, value: value.to_string(), allowed })
    }
}

/// Builds one named primitive with its shipped parameters.
pub type Builder = fn() -> Result<Mesh, PrimitiveError>;

/// The named primitives with the parameters of the meshes shipped in
/// assets/meshes/: what a scene's `primitive = "NAME"` builds and what
/// `examples/gen_assets.rs` writes as `NAME.obj`. The one list of them.
pub const NAMED: [(&str, Builder); 9] = [
    ("cube", || Ok(cube())),
    ("textured_cube", || Ok(textured_cube())),
    ("uv_sphere", || uv_sphere(32, 16)),
    ("icosphere", || icosphere(3)),
    ("torus", || torus(1.0, 0.35, 48, 24)),
    // A thin torus for gimbal rings and circles in figures: thin enough to
    // read as a ring, fine enough that a 1280-pixel-wide figure shows no facets.
    ("ring", || torus(1.0, 0.04, 128, 12)),
    ("airplane", || Ok(airplane())),
    ("arrow", || Ok(arrow())),
    ("letter_f", || Ok(letter_f())),
];

/// The named primitive `name` (see [`NAMED`]), `None` for an unknown name.
///
/// ```
/// let f = gimbal::mesh::primitives::named("letter_f").unwrap().unwrap();
/// assert!(f.triangle_count() > 0);
/// assert!(gimbal::mesh::primitives::named("teapot").is_none());
/// ```
pub fn named(name: &str) -> Option<Result<Mesh, PrimitiveError>> {
    NAMED.iter().find(|(known, _)| *known == name).map(|(_, build)| build())
}

impl Mesh {
    /// The cube −1..1 with the checkerboard texture on every face; see
    /// [`primitives::textured_cube`](textured_cube).
    pub fn textured_cube() -> Mesh {
        textured_cube()
    }
}

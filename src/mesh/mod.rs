//! Triangle meshes: loading OBJ (with MTL) through tobj, normals, bounds, primitives.
//!
//! # Loading OBJ
//!
//! [`Mesh::load_obj`] checks the file line by line first, so every error names its file
//! and line, then parses it with tobj (`single_index`: one vertex per distinct
//! `v/vt/vn` triple). `docs/obj-support.md` lists every statement. The rules:
//! - Text is UTF-8 (a byte-order mark is skipped), or UTF-16 when it starts with a
//!   UTF-16 byte-order mark; a line that is not valid UTF-8 is read as Latin-1, with
//!   one warning per file. Numbers and keywords stay strict.
//! - Polygons convex in their best-fit plane fan from their first vertex (as tobj
//!   would); concave ones are ear-clipped, keeping their winding.
//! - Each run of faces under one `o`/`g` name and one `usemtl` becomes a [`Part`], in
//!   file order (faces before any `o`/`g` form the part `unnamed_object`). Parts do not
//!   share vertices.
//! - Indices must name elements defined *before* their line (the OBJ rule; negative
//!   indices count back from the last one). Every face vertex of a file carries a `vt`
//!   index, or none does; the same for `vn`.
//! - `#` starts a comment anywhere on a line (tobj alone would read `v 1 2 3 # note`
//!   as a vertex with too many values).
//! - `l` (polyline) and `p` (point) statements become [`Mesh::lines`] and
//!   [`Mesh::points`], their vertices appended after the triangles' ones.
//! - Vertex colors (`v x y z r g b`, sRGB-encoded) become [`Mesh::colors`] (linear)
//!   when every vertex has one; otherwise they are dropped with a warning.
//! - `\` line continuations are not supported (tobj does not join lines): an error.
//! - `mtllib` may name several libraries, separated by spaces (a single file whose name
//!   contains spaces is preferred when it exists).
//! - Referenced files (`mtllib`, `map_Kd`) may use `\` as a separator; a name missing
//!   as written is looked up ignoring case, then without its folder, with a warning.
//! - A missing or unreadable `.mtl` file, a `usemtl` naming no loaded material (or no
//!   name at all) and a `map_Kd` image that cannot be decoded are *tolerated*: the part falls back to
//!   [`Material::default`] (or the material loses its texture) and the loader returns a
//!   warning in [`LoadReport::warnings`], naming the file and line. A *malformed* MTL
//!   line is an error, like a malformed OBJ line.
//! - MTL colors (`Kd`, `Ka`, `Ks`) are taken as linear RGB, as renderers conventionally
//!   treat them; `map_Kd` images are sRGB and decoded to linear.
//! - Degenerate (zero-area) triangles are kept, since the rasterizer drops them, and
//!   counted in [`LoadReport::degenerate_triangles`].
//!
//! # Conventions
//!
//! Faces are counter-clockwise seen from the front; normals are unit; UVs follow OBJ
//! (v = 0 at the bottom of the image, see [`crate::texture::Texture`]); the primitives
//! fit −1..1 with +Y up (see [`primitives`]).
//!
//! ```
//! use gimbal::mesh::{Mesh, primitives};
//! let dir = tempfile::tempdir().unwrap();
//! let path = dir.path().join("sphere.obj");
//! let sphere = primitives::uv_sphere(24, 12).unwrap();
//! sphere.write_obj(&path).unwrap();
//! let loaded = Mesh::load_obj(&path).unwrap();
//! assert_eq!(loaded, sphere);
//! assert_eq!(loaded.bounds().unwrap().size(), glam::Vec3::splat(2.0));
//! ```

mod bounds;
mod decode;
mod elements;
mod error;
mod find_file;
mod load;
mod normals;
pub mod primitives;
mod scan;
mod triangulate;
mod validate;
mod write;

pub use bounds::Bounds;
pub use error::{LineProblem, MeshError};
pub use load::{LoadOptions, LoadReport, NormalMode};
pub use normals::{FALLBACK_NORMAL, face_cross, unit_or_fallback};
pub use validate::{InvalidMesh, UNIT_TOLERANCE};
pub use write::{MeshWriteError, WriteOptions};

use std::sync::Arc;

use glam::{Vec2, Vec3};

use crate::texture::Texture;

/// A triangulated mesh with a single index per vertex (positions, normals and
/// UVs share one index, as the rasterizer wants them).
///
/// # Guarantees
/// - `normals.len() == positions.len()`; `uvs` and `colors` are empty or as long as
///   `positions`.
/// - `indices.len()` is a multiple of 3 and every index is `< positions.len()`.
/// - every index of `lines` and `points` is `< positions.len()` too.
/// - every position, normal, UV and color is finite, and every normal is unit (within
///   [`UNIT_TOLERANCE`]).
/// - `parts` cover `0..triangle_count()` in order without overlap, and every part's
///   material exists.
///
/// They hold by construction: the fields are private, [`Mesh::new`] checks a
/// [`MeshData`] against them, and every method that changes a mesh keeps them. So
/// the rasterizer indexes a mesh without re-checking it every frame.
///
/// ```
/// use gimbal::mesh::{Mesh, MeshData};
/// use glam::Vec3;
/// let data = MeshData {
///     positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
///     normals: vec![Vec3::Z; 3],
///     indices: vec![0, 1, 2],
///     ..MeshData::default()
/// };
/// let mesh = Mesh::new(data.clone()).unwrap();
/// assert_eq!(mesh.triangle_count(), 1);
/// assert_eq!(mesh.parts().len(), 1, "one part, with the default material, when none is given");
/// let broken = MeshData { indices: vec![0, 1, 3], ..data };
/// assert_eq!(Mesh::new(broken).unwrap_err().to_string(), "invalid mesh: index 3 at position 2 is not below 3");
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    uvs: Vec<Vec2>,
    colors: Vec<Vec3>,
    indices: Vec<u32>,
    lines: Vec<[u32; 2]>,
    points: Vec<u32>,
    parts: Vec<Part>,
    materials: Vec<Material>,
}

/// The contents of a [`Mesh`], unchecked: fill it in, then [`Mesh::new`] checks it
/// against the mesh's guarantees. [`Mesh::into_data`] gives it back to edit.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MeshData {
    /// Object-space vertex positions.
    pub positions: Vec<Vec3>,
    /// Unit vertex normals.
    pub normals: Vec<Vec3>,
    /// Texture coordinates, OBJ convention (v = 0 at the bottom of the image).
    pub uvs: Vec<Vec2>,
    /// Linear RGB vertex colors (OBJ `v x y z r g b`), the diffuse color where no
    /// material or draw color overrides it; empty when the mesh has none.
    pub colors: Vec<Vec3>,
    /// Three indices per triangle, counter-clockwise seen from the front.
    pub indices: Vec<u32>,
    /// Line segments (from OBJ `l` polylines), two vertex indices each: drawn as
    /// depth-tested 1-pixel lines.
    pub lines: Vec<[u32; 2]>,
    /// Points (from OBJ `p`), one vertex index each: drawn as depth-tested dots.
    pub points: Vec<u32>,
    /// Named runs of triangles (OBJ objects and groups) with their material. Left
    /// empty, [`Mesh::new`] makes one part of every triangle with the default material.
    pub parts: Vec<Part>,
    /// Materials referenced by `parts`.
    pub materials: Vec<Material>,
}

/// A named, contiguous run of triangles sharing one material.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Part {
    /// The OBJ object or group name.
    pub name: String,
    /// First triangle (not index) of the run.
    pub first_triangle: u32,
    /// Number of triangles in the run.
    pub triangle_count: u32,
    /// Index into [`Mesh::materials`], if the part has one.
    pub material: Option<usize>,
}

/// A surface material, the subset of MTL that gimbal shades with. Colors are linear RGB.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// The MTL name.
    pub name: String,
    /// `Kd`.
    pub diffuse: Vec3,
    /// `Ka`.
    pub ambient: Vec3,
    /// `Ks`.
    pub specular: Vec3,
    /// `Ns`, the Blinn-Phong exponent.
    pub shininess: f32,
    /// `d`, 1 opaque.
    pub opacity: f32,
    /// `map_Kd`, decoded.
    pub diffuse_texture: Option<Arc<Texture>>,
}

impl Default for Material {
    /// A light grey plastic.
    fn default() -> Self {
        Self {
            name: String::new(),
            diffuse: Vec3::splat(0.6),
            ambient: Vec3::splat(0.6),
            specular: Vec3::splat(0.25),
            shininess: 32.0,
            opacity: 1.0,
            diffuse_texture: None,
        }
    }
}

impl Mesh {
    /// Checks `data` against every guarantee of [`Mesh`] and makes it a mesh; empty
    /// `parts` become one part named [`UNNAMED_PART`] with the default material.
    ///
    /// # Errors
    /// [`InvalidMesh`], saying which guarantee fails and where.
    pub fn new(mut data: MeshData) -> Result<Mesh, InvalidMesh> {
        let triangles = data.indices.len() / 3;
        if data.parts.is_empty() && triangles > 0 {
            let triangle_count = u32::try_from(triangles)
                .map_err(|_| InvalidMesh(format!("{triangles} triangles do not fit one part")))?;
            data.parts.push(Part {
                name: UNNAMED_PART.into(),
                first_triangle: 0,
                triangle_count,
                material: None,
            });
        }
        validate::check(&data)?;
        Ok(Mesh::trusted(data))
    }

    /// A mesh of data this module built and knows valid (checked in debug builds).
    pub(crate) fn trusted(data: MeshData) -> Mesh {
        debug_assert_eq!(validate::check(&data), Ok(()));
        let MeshData { positions, normals, uvs, colors, indices, lines, points, parts, materials } = data;
        Mesh { positions, normals, uvs, colors, indices, lines, points, parts, materials }
    }

    /// The mesh's contents, to edit and check again with [`Mesh::new`].
    pub fn into_data(self) -> MeshData {
        let Mesh { positions, normals, uvs, colors, indices, lines, points, parts, materials } = self;
        MeshData { positions, normals, uvs, colors, indices, lines, points, parts, materials }
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// Object-space vertex positions.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    /// Unit vertex normals, one per position.
    pub fn normals(&self) -> &[Vec3] {
        &self.normals
    }

    /// Texture coordinates, one per position or none; OBJ convention (v = 0 at the
    /// bottom of the image).
    pub fn uvs(&self) -> &[Vec2] {
        &self.uvs
    }

    /// Linear RGB vertex colors, one per position or none.
    pub fn colors(&self) -> &[Vec3] {
        &self.colors
    }

    /// Three indices per triangle, counter-clockwise seen from the front.
    pub fn indices(&self) -> &[u32] {
        &self.indices
    }

    /// Line segments, two vertex indices each.
    pub fn lines(&self) -> &[[u32; 2]] {
        &self.lines
    }

    /// Points, one vertex index each.
    pub fn points(&self) -> &[u32] {
        &self.points
    }

    /// Named runs of triangles covering every triangle in order.
    pub fn parts(&self) -> &[Part] {
        &self.parts
    }

    /// Materials referenced by [`Mesh::parts`].
    pub fn materials(&self) -> &[Material] {
        &self.materials
    }

    /// The materials, to edit in place (their number, which parts index by, stays).
    pub fn materials_mut(&mut self) -> &mut [Material] {
        &mut self.materials
    }
}

/// The name [`Mesh::new`] gives the one part of a mesh built without parts, the
/// name the OBJ loader gives faces before any `o` or `g` line.
pub const UNNAMED_PART: &str = "unnamed_object";

//! A validated scene object: where its mesh comes from and how it is placed.

use glam::{Mat4, Vec3};

use crate::raster::Shading;

/// One object of a validated scene.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneObject {
    /// Its unique name.
    pub name: String,
    /// Index into the scene's mesh cache; `None` for a group (a frame with no mesh
    /// of its own, useful as a parent).
    pub mesh: Option<usize>,
    /// Object → parent (or world, without a parent): the composed transform ops.
    pub local: Mat4,
    /// Index of the parent object; parents come before their children.
    pub parent: Option<usize>,
    /// Overrides the mesh's diffuse color (linear RGB).
    pub color: Option<Vec3>,
    /// 1 for an opaque surface; below 1 (`color = "#rrggbbaa"`) the object is
    /// drawn in the translucent pass, after the opaque ones, back to front.
    pub opacity: f32,
    /// How its surface is shaded.
    pub shading: Shading,
    /// Whether its edges are drawn over the surface.
    pub wireframe: bool,
}

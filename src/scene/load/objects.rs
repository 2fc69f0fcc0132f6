//! `[[object]]`: meshes (each file loaded once), colors, shading and transform ops.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use glam::Mat4;
use toml::Spanned;

use super::context::{Ctx, suggestion};
use crate::mesh::Mesh;
use crate::raster::Shading;
use crate::scene::error::SceneError;
use crate::scene::model::{ObjectSpec, ShadingSpec};
use crate::scene::object::SceneObject;
use crate::scene::primitive::{self, PRIMITIVE_NAMES};
use crate::transform::op::Op;

/// Meshes loaded so far, each once: files by resolved path, primitives by name.
#[derive(Default)]
pub(super) struct MeshCache {
    pub(super) meshes: Vec<Mesh>,
    by_key: HashMap<String, usize>,
}

impl MeshCache {
    fn get_or_load(
        &mut self,
        key: String,
        load: impl FnOnce() -> Result<Mesh, String>,
    ) -> Result<usize, String> {
        if let Some(&index) = self.by_key.get(&key) {
            return Ok(index);
        }
        self.meshes.push(load()?);
        self.by_key.insert(key, self.meshes.len() - 1);
        Ok(self.meshes.len() - 1)
    }
}

/// The folder mesh paths are relative to.
fn scene_folder(file: &Path) -> PathBuf {
    match file.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

pub(super) fn object(
    ctx: &Ctx,
    spec: &Spanned<ObjectSpec>,
    meshes: &mut MeshCache,
) -> Result<SceneObject, SceneError> {
    let object = spec.get_ref();
    let name = object.name.get_ref().clone();
    if name.is_empty() || name == "camera" {
        let message = if name.is_empty() {
            "an object name must not be empty"
        } else {
            "`camera` is reserved for animation tracks of the camera; pick another object name"
        };
        return Err(ctx.error(object.name.span(), message));
    }
    let mesh = match (&object.mesh, &object.primitive) {
        (Some(_), Some(primitive)) => {
            return Err(ctx.error(
                primitive.span(),
                format!("object `{name}` has both `mesh` and `primitive`: give one"),
            ));
        }
        (Some(path), None) => Some(mesh_file(ctx, &name, path, meshes)?),
        (None, Some(primitive)) => Some(mesh_primitive(ctx, &name, primitive, meshes)?),
        (None, None) => None,
    };
    let rgba = object.color.as_ref().map(|c| ctx.color(c)).transpose()?;
    let (color, opacity) = (rgba.map(|c| c.rgb), rgba.map_or(1.0, |c| c.alpha));
    let local = transform(ctx, &name, &object.transform)?;
    Ok(SceneObject {
        name,
        mesh,
        local,
        parent: None,
        color,
        opacity,
        shading: shading(object.shading),
        wireframe: object.wireframe,
    })
}

fn mesh_file(
    ctx: &Ctx,
    name: &str,
    path: &Spanned<String>,
    meshes: &mut MeshCache,
) -> Result<usize, SceneError> {
    let written = path.get_ref();
    let resolved = scene_folder(ctx.file).join(written);
    if !resolved.is_file() {
        let message = format!(
            "object `{name}`: mesh `{written}` does not exist (mesh paths are relative to the scene file's folder, so this is {})",
            resolved.display()
        );
        return Err(ctx.error(path.span(), message));
    }
    let key =
        format!("file:{}", std::fs::canonicalize(&resolved).unwrap_or_else(|_| resolved.clone()).display());
    meshes
        .get_or_load(key, || Mesh::load_obj(&resolved).map_err(|e| e.to_string()))
        .map_err(|e| ctx.error(path.span(), format!("object `{name}`: {e}")))
}

fn mesh_primitive(
    ctx: &Ctx,
    name: &str,
    primitive: &Spanned<String>,
    meshes: &mut MeshCache,
) -> Result<usize, SceneError> {
    let which = primitive.get_ref();
    let unknown = || {
        let hint = suggestion(which, PRIMITIVE_NAMES.iter().copied());
        let known = PRIMITIVE_NAMES.join(", ");
        format!("object `{name}`: unknown primitive `{which}`{hint} (known: {known})")
    };
    meshes
        .get_or_load(format!("primitive:{which}"), || primitive::primitive(which).ok_or_else(unknown))
        .map_err(|message| ctx.error(primitive.span(), message))
}

fn shading(spec: ShadingSpec) -> Shading {
    match spec {
        ShadingSpec::Unlit => Shading::Unlit,
        ShadingSpec::Flat => Shading::Flat,
        ShadingSpec::Gouraud => Shading::Gouraud,
        ShadingSpec::Phong => Shading::Phong,
        ShadingSpec::Normals => Shading::Normals,
    }
}

/// The object's ops composed in the listed order (`[A, B, C]` → `C·B·A`), each
/// error pointing at its own op string.
pub(super) fn transform(ctx: &Ctx, name: &str, ops: &[Spanned<String>]) -> Result<Mat4, SceneError> {
    let mut composed = Mat4::IDENTITY;
    for text in ops {
        let op: Op =
            text.get_ref().parse().map_err(|e| ctx.error(text.span(), format!("object `{name}`: {e}")))?;
        let matrix = op
            .matrix()
            .map_err(|e| ctx.error(text.span(), format!("object `{name}`: in `{}`: {e}", text.get_ref())))?;
        composed = matrix * composed;
    }
    let determinant = composed.determinant();
    if !composed.is_finite() || !determinant.is_finite() || determinant == 0.0 {
        let at = ops.first().map_or(0..0, |op| op.span());
        let message = format!(
            "object `{name}`: its transform is singular (determinant {determinant}): the object would be flattened or lost"
        );
        return Err(ctx.error(at, message));
    }
    Ok(composed)
}

//! `[[object]]`: meshes (each file loaded once), colors, shading and transform ops.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use glam::Mat4;
use toml::Spanned;

use super::context::{Ctx, suggestion};
use crate::mesh::Mesh;
use crate::scene::error::SceneError;
use crate::scene::model::ObjectSpec;
use crate::scene::object::SceneObject;
use crate::scene::primitive::{self, PRIMITIVE_NAMES};
use crate::transform::op::Op;

/// Meshes loaded so far, each once: files by resolved path, primitives by name.
#[derive(Default)]
pub(super) struct MeshCache {
    pub(super) meshes: Vec<Mesh>,
    by_key: HashMap<String, usize>,
    /// Every file the meshes were read from (OBJ, MTL, textures).
    pub(super) files: Vec<PathBuf>,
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
        shading: object.shading,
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
    if let Err(problem) = crate::input_file::regular_file(&resolved) {
        let problem = problem.to_string();
        let problem = problem.strip_prefix("it ").unwrap_or(&problem);
        let message = format!(
            "object `{name}`: mesh `{written}` {problem} (mesh paths are relative to the scene file's folder, so this is {})",
            resolved.display()
        );
        return Err(ctx.error(path.span(), message));
    }
    let key =
        format!("file:{}", std::fs::canonicalize(&resolved).unwrap_or_else(|_| resolved.clone()).display());
    let mut files = Vec::new();
    let load = || match Mesh::load_obj_with(&resolved, &crate::mesh::LoadOptions::default()) {
        Ok((mesh, report)) => {
            files = report.files;
            Ok(mesh)
        }
        Err(error) => Err(error.to_string()),
    };
    let index =
        meshes.get_or_load(key, load).map_err(|e| ctx.error(path.span(), format!("object `{name}`: {e}")))?;
    meshes.files.append(&mut files);
    Ok(index)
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

/// What the rasterizer will refuse, said at load time so `gimbal check` agrees
/// with `gimbal render`: every drawn object takes one draw chunk per started
/// 4096 triangles, and a frame holds at most [`MAX_DRAW_CHUNKS`](crate::raster::MAX_DRAW_CHUNKS).
pub(super) fn check_draw_chunks(
    ctx: &Ctx,
    specs: &[Spanned<ObjectSpec>],
    objects: &[SceneObject],
    meshes: &[Mesh],
) -> Result<(), SceneError> {
    use crate::raster::{CHUNK_TRIANGLES, MAX_DRAW_CHUNKS, draw_chunks};
    let triangles = |o: &SceneObject| o.mesh.and_then(|m| meshes.get(m)).map_or(0, Mesh::triangle_count);
    let chunks = draw_chunks(objects.iter().map(triangles));
    if chunks <= MAX_DRAW_CHUNKS {
        return Ok(());
    }
    let drawn = objects.iter().filter(|o| o.mesh.is_some()).count();
    // Point at the first object past the limit.
    let mut running = 0usize;
    let first_over = objects.iter().position(|o| {
        running = running.saturating_add(draw_chunks([triangles(o)]));
        running > MAX_DRAW_CHUNKS
    });
    let at = first_over.and_then(|i| specs.get(i)).map_or(0..0, Spanned::span);
    Err(ctx.error(
        at,
        format!(
            "too many objects: {drawn} drawn objects take {chunks} draw chunks (one per started {CHUNK_TRIANGLES} triangles of each object), at most {MAX_DRAW_CHUNKS} fit in one frame"
        ),
    ))
}

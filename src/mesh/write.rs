//! Writing a mesh as OBJ, with an MTL library and PNG textures when it has materials.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::Mesh;
use crate::atomic_write::{WriteError, write_atomically};
use crate::texture::Texture;

/// A mesh could not be written.
#[derive(Debug, thiserror::Error)]
pub enum MeshWriteError {
    /// A part or material name would not survive a round trip through OBJ.
    #[error(
        "{what} name `{name}` cannot be written: names must be non-empty, on one line, without surrounding spaces"
    )]
    BadName {
        /// "part" or "material".
        what: &'static str,
        /// The name.
        name: String,
    },
    /// The path has no file name to derive the MTL's name from.
    #[error("{} has no file name", path.display())]
    NoFileName {
        /// The path given.
        path: PathBuf,
    },
    /// A texture could not be encoded as PNG.
    #[error("cannot encode texture {}: {source}", path.display())]
    Encode {
        /// The PNG that was being made.
        path: PathBuf,
        /// The encoder's error.
        #[source]
        source: image::ImageError,
    },
    /// A file could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// Where [`Mesh::write_obj_with`] puts textures.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct WriteOptions {
    /// Folder for texture PNGs, relative to the OBJ's folder (`""` beside it). Each
    /// textured material's image is written there as `<material name>.png` (characters
    /// other than ASCII letters, digits, `-` and `_` become `_`). The folder must exist.
    pub texture_folder: String,
}

impl Mesh {
    /// Writes the mesh as OBJ at `path`, textures beside it; see [`Mesh::write_obj_with`].
    ///
    /// ```
    /// let dir = tempfile::tempdir().unwrap();
    /// let path = dir.path().join("f.obj");
    /// let f = gimbal::mesh::primitives::letter_f();
    /// f.write_obj(&path).unwrap();
    /// assert_eq!(gimbal::mesh::Mesh::load_obj(&path).unwrap(), f);
    /// ```
    pub fn write_obj(&self, path: &Path) -> Result<(), MeshWriteError> {
        self.write_obj_with(path, &WriteOptions::default())
    }

    /// Writes the mesh as OBJ: every vertex as `v`, `vt` (when there are UVs) and `vn`
    /// lines in order, then each part as `o name` (plus `usemtl`) and its faces, indices
    /// `i/i/i`. Numbers are printed in Rust's shortest round-trip form, so
    /// [`Mesh::load_obj`] gives back the same mesh bit for bit when its vertices are in
    /// first-use order (as every primitive's are) and parts share no vertices.
    ///
    /// With materials, writes `<stem>.mtl` beside it (`Kd`, `Ka`, `Ks`, `Ns`, `d`,
    /// `map_Kd`) and each texture as an 8-bit sRGB PNG (see [`WriteOptions`]). If only
    /// some parts have a material the others get an explicit default one, since in OBJ a
    /// material stays in force across `o` lines.
    pub fn write_obj_with(&self, path: &Path, options: &WriteOptions) -> Result<(), MeshWriteError> {
        for part in &self.parts {
            check_name("part", &part.name)?;
        }
        let mut mesh = self.clone();
        mesh.give_every_part_a_material();
        for material in &mesh.materials {
            check_name("material", &material.name)?;
        }
        let stem = path.file_stem().ok_or_else(|| MeshWriteError::NoFileName { path: path.to_path_buf() })?;
        let library = format!("{}.mtl", stem.to_string_lossy());
        let folder = path.parent().unwrap_or(Path::new(""));
        if !mesh.materials.is_empty() {
            let mtl = mesh.mtl_text(folder, options)?;
            write_atomically(&folder.join(&library), mtl.as_bytes())?;
        }
        write_atomically(path, mesh.obj_text(&library).as_bytes())?;
        Ok(())
    }

    fn give_every_part_a_material(&mut self) {
        let some = self.parts.iter().any(|part| part.material.is_some());
        let all = self.parts.iter().all(|part| part.material.is_some());
        if some && !all {
            let default = self.materials.len();
            self.materials.push(super::Material { name: "gimbal_default".into(), ..Default::default() });
            for part in self.parts.iter_mut().filter(|part| part.material.is_none()) {
                part.material = Some(default);
            }
        }
    }

    fn obj_text(&self, library: &str) -> String {
        let mut out = String::with_capacity(self.positions.len() * 96 + self.indices.len() * 12);
        let _ = writeln!(
            out,
            "# gimbal mesh: {} vertices, {} triangles",
            self.positions.len(),
            self.triangle_count()
        );
        if !self.materials.is_empty() {
            let _ = writeln!(out, "mtllib {library}");
        }
        let colors = (self.colors.len() == self.positions.len()).then_some(&self.colors);
        for (i, p) in self.positions.iter().enumerate() {
            let _ = match colors.map(|c| c[i].to_array().map(crate::color::linear_to_srgb)) {
                // sRGB-encoded, as the loader reads vertex colors.
                Some([r, g, b]) => writeln!(out, "v {} {} {} {r} {g} {b}", p.x, p.y, p.z),
                None => writeln!(out, "v {} {} {}", p.x, p.y, p.z),
            };
        }
        for uv in &self.uvs {
            let _ = writeln!(out, "vt {} {}", uv.x, uv.y);
        }
        for n in &self.normals {
            let _ = writeln!(out, "vn {} {} {}", n.x, n.y, n.z);
        }
        let has_uvs = !self.uvs.is_empty();
        for part in &self.parts {
            let _ = writeln!(out, "o {}", part.name);
            if let Some(material) = part.material {
                let _ = writeln!(out, "usemtl {}", self.materials[material].name);
            }
            let first = part.first_triangle as usize;
            for t in first..first + part.triangle_count as usize {
                out.push('f');
                for &index in &self.indices[3 * t..3 * t + 3] {
                    let i = index + 1;
                    let _ = if has_uvs { write!(out, " {i}/{i}/{i}") } else { write!(out, " {i}//{i}") };
                }
                out.push('\n');
            }
        }
        for [a, b] in &self.lines {
            let _ = writeln!(out, "l {} {}", a + 1, b + 1);
        }
        for point in &self.points {
            let _ = writeln!(out, "p {}", point + 1);
        }
        out
    }

    fn mtl_text(&self, folder: &Path, options: &WriteOptions) -> Result<String, MeshWriteError> {
        let mut out = String::from("# gimbal materials\n");
        for material in &self.materials {
            let color = |v: glam::Vec3| format!("{} {} {}", v.x, v.y, v.z);
            let _ = writeln!(out, "newmtl {}", material.name);
            let _ = writeln!(out, "Kd {}", color(material.diffuse));
            let _ = writeln!(out, "Ka {}", color(material.ambient));
            let _ = writeln!(out, "Ks {}", color(material.specular));
            let _ = writeln!(out, "Ns {}", material.shininess);
            let _ = writeln!(out, "d {}", material.opacity);
            if let Some(texture) = &material.diffuse_texture {
                let relative = Path::new(&options.texture_folder).join(texture_file_name(&material.name));
                write_png(&folder.join(&relative), texture)?;
                let _ = writeln!(out, "map_Kd {}", relative.to_string_lossy().replace('\\', "/"));
            }
            out.push('\n');
        }
        Ok(out)
    }
}

fn check_name(what: &'static str, name: &str) -> Result<(), MeshWriteError> {
    // `#` would start a comment when read back; surrounding spaces are trimmed by readers.
    if name.is_empty() || name.trim() != name || name.contains(['\n', '\r', '#']) {
        return Err(MeshWriteError::BadName { what, name: name.to_string() });
    }
    Ok(())
}

/// `<material>.png` with every character but ASCII letters, digits, `-` and `_`
/// replaced by `_`, so a material name can never point outside the texture folder.
fn texture_file_name(material: &str) -> String {
    let safe: String = material
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '_' { c } else { '_' })
        .collect();
    format!("{safe}.png")
}

/// Encodes a linear texture as 8-bit sRGB PNG with straight alpha.
fn write_png(path: &Path, texture: &Texture) -> Result<(), MeshWriteError> {
    let mut rgba = Vec::with_capacity(texture.texels.len() * 4);
    for texel in &texture.texels {
        let [r, g, b, a] = texel.to_array();
        let alpha = (a.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
        rgba.extend_from_slice(&[
            crate::color::linear_to_srgb8(r),
            crate::color::linear_to_srgb8(g),
            crate::color::linear_to_srgb8(b),
            alpha,
        ]);
    }
    let encode_error = |source| MeshWriteError::Encode { path: path.to_path_buf(), source };
    let image = image::RgbaImage::from_raw(texture.width, texture.height, rgba).ok_or_else(|| {
        encode_error(image::ImageError::Parameter(image::error::ParameterError::from_kind(
            image::error::ParameterErrorKind::DimensionMismatch,
        )))
    })?;
    let mut bytes = std::io::Cursor::new(Vec::new());
    image.write_to(&mut bytes, image::ImageFormat::Png).map_err(encode_error)?;
    write_atomically(path, bytes.get_ref())?;
    Ok(())
}

//! Loading Wavefront OBJ (with MTL materials) through tobj.
//!
//! The file is checked line by line first ([`super::scan`]) so that every error names
//! its line; tobj then parses it with `single_index` (one index per distinct
//! `v/vt/vn` triple) and polygons are triangulated here ([`triangulate`]: convex ones
//! fan from their first vertex as tobj would, concave ones are ear-clipped).
//!
//! The rules it follows are documented on the [`crate::mesh`] module.

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{Vec2, Vec3};

use super::error::MeshError;
use super::{Material, Mesh, Part};
use super::{decode, elements, find_file, scan, triangulate};
use crate::texture::Texture;

/// Where vertex normals come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NormalMode {
    /// The file's `vn` normals when its faces have them (normalized when not unit
    /// already), otherwise area-weighted smooth normals.
    #[default]
    FromFileOrSmooth,
    /// Always area-weighted smooth normals ([`Mesh::compute_smooth_normals`]).
    Smooth,
    /// Faceted: vertices are split so each triangle carries its own face normal
    /// ([`Mesh::to_flat_shaded`]).
    Flat,
}

/// How to load an OBJ file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LoadOptions {
    /// Where normals come from.
    pub normals: NormalMode,
}

/// What the loader tolerated or noticed in a file that loaded.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct LoadReport {
    /// Problems that did not stop loading (missing MTL or texture, unknown material,
    /// zero-length file normals), each naming its file and line.
    pub warnings: Vec<String>,
    /// Triangles of zero area, kept in the mesh.
    pub degenerate_triangles: usize,
    /// Every file that was read: the OBJ, its MTL libraries and their textures.
    pub files: Vec<PathBuf>,
}

/// Materials gathered while tobj calls back for each `mtllib`.
#[derive(Default)]
struct MaterialState {
    materials: Vec<Material>,
    warnings: Vec<String>,
    error: Option<MeshError>,
    /// The libraries and textures read.
    files: Vec<PathBuf>,
}

impl Mesh {
    /// Loads an OBJ file with default options, discarding warnings.
    ///
    /// ```
    /// let dir = tempfile::tempdir().unwrap();
    /// let path = dir.path().join("triangle.obj");
    /// std::fs::write(&path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    /// let mesh = gimbal::mesh::Mesh::load_obj(&path).unwrap();
    /// assert_eq!(mesh.triangle_count(), 1);
    /// assert_eq!(mesh.normals()[0], glam::Vec3::Z); // computed: the face is counter-clockwise seen from +Z
    ///
    /// std::fs::write(&path, "v 0 0 0\nf 1 2 3\n").unwrap();
    /// let error = gimbal::mesh::Mesh::load_obj(&path).unwrap_err().to_string();
    /// assert!(error.ends_with("triangle.obj:2: vertex index 2 is out of range: the file defines 1 before this line"));
    /// ```
    pub fn load_obj(path: &Path) -> Result<Mesh, MeshError> {
        Ok(Self::load_obj_with(path, &LoadOptions::default())?.0)
    }

    /// Loads an OBJ file, returning the mesh and what was tolerated on the way.
    ///
    /// ```
    /// use gimbal::mesh::{LoadOptions, Mesh, NormalMode};
    /// let dir = tempfile::tempdir().unwrap();
    /// let path = dir.path().join("quad.obj");
    /// std::fs::write(&path, "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n").unwrap();
    /// let options = LoadOptions { normals: NormalMode::Flat };
    /// let (mesh, report) = Mesh::load_obj_with(&path, &options).unwrap();
    /// assert_eq!((mesh.triangle_count(), mesh.positions().len()), (2, 6));
    /// assert!(report.warnings[0].contains("quad.obj:1"));
    /// ```
    pub fn load_obj_with(path: &Path, options: &LoadOptions) -> Result<(Mesh, LoadReport), MeshError> {
        let bytes = crate::input_file::read_limited(path, crate::input_file::MAX_OBJ_BYTES)
            .map_err(|source| MeshError::Io { path: path.to_path_buf(), source })?;
        let line_error = |(line, problem)| MeshError::Line { path: path.to_path_buf(), line, problem };
        let decoded = decode::decode(&bytes, path);
        let text: &str = &decoded.text;
        let scan = scan::scan_obj(text).map_err(line_error)?;
        if scan.triangles == 0 && scan.elements.is_empty() {
            return Err(MeshError::Empty { path: path.to_path_buf() });
        }
        let mut warnings: Vec<String> = decoded.warning.into_iter().collect();
        let colored = vertex_colors_usable(path, &scan, &mut warnings);
        let (models, mut state) = parse_with_tobj(path, text, &scan, colored)?;
        warnings.append(&mut state.warnings);
        let mut files = vec![path.to_path_buf()];
        files.append(&mut state.files);
        let mut report = LoadReport { warnings, degenerate_triangles: 0, files };
        warn_unknown_materials(path, &scan, &state.materials, &mut report.warnings);
        let mut mesh = assemble(path, models, state.materials, &mut report.warnings)?;
        apply_normal_mode(&mut mesh, options.normals, path, &mut report.warnings);
        elements::append_elements(&mut mesh, text, &scan.elements, colored, path)?;
        if mesh.triangle_count() == 0 && mesh.lines.is_empty() && mesh.points.is_empty() {
            return Err(MeshError::Empty { path: path.to_path_buf() });
        }
        report.degenerate_triangles = mesh.degenerate_triangle_count();
        warn_scan_findings(path, &scan, &mesh, &mut report);
        Ok((mesh, report))
    }
}

/// Whether the file's vertex colors can be used: every `v` must have one (tobj fails
/// otherwise, and a mesh half black would not be what the author meant); warns if not.
fn vertex_colors_usable(path: &Path, scan: &scan::ObjScan, warnings: &mut Vec<String>) -> bool {
    let colored = scan.colored_positions;
    if colored > 0 && colored < scan.positions {
        warnings.push(format!(
            "{}: only {colored} of {} vertices have a color (`v x y z r g b`); vertex colors are ignored",
            path.display(),
            scan.positions
        ));
    }
    colored > 0 && colored == scan.positions
}

/// Runs tobj over the checked text, loading MTL libraries through our own callback.
fn parse_with_tobj(
    path: &Path,
    text: &str,
    scan: &scan::ObjScan,
    colored: bool,
) -> Result<(Vec<tobj::Model>, MaterialState), MeshError> {
    let folder = path.parent().unwrap_or(Path::new("")).to_path_buf();
    let state = RefCell::new(MaterialState::default());
    let options =
        tobj::LoadOptions { triangulate: false, single_index: true, ignore_points: true, ignore_lines: true };
    let tobj_text = scan::text_for_tobj(text, colored);
    let result = tobj::load_obj_buf(&mut tobj_text.as_bytes(), &options, |library| {
        let line =
            scan.mtllibs.iter().find(|(_, name)| Path::new(name) == library).map_or(0, |(line, _)| *line);
        let whole = library.to_string_lossy();
        // `mtllib a.mtl b.mtl` names two libraries; tobj passes the whole text as one name.
        let several = Some(&*whole).filter(|names| {
            names.split_whitespace().nth(1).is_some() && !find_file::find_file(&folder, names).path.is_file()
        });
        match several {
            Some(names) => names.split_whitespace().try_fold(Default::default(), |merged, name| {
                concatenate(merged, load_library(path, line, &folder, name, &mut state.borrow_mut()))
            }),
            None => load_library(path, line, &folder, &whole, &mut state.borrow_mut()),
        }
    });
    let mut state = state.into_inner();
    if let Some(error) = state.error.take() {
        return Err(error);
    }
    let (models, _) = result.map_err(|source| MeshError::Tobj { path: path.to_path_buf(), source })?;
    Ok((models, state))
}

/// A loaded library as tobj returns it: materials and its own name-to-index map.
type Library = <tobj::MTLLoadResult as IntoIterator>::Item;

/// Appends library `next` to `merged`, as tobj itself merges successive `mtllib` lines.
fn concatenate((mut materials, mut names): Library, next: tobj::MTLLoadResult) -> tobj::MTLLoadResult {
    let (more, more_names) = next?;
    let offset = materials.len();
    materials.extend(more);
    for (name, index) in more_names {
        names.insert(name, index + offset);
    }
    Ok((materials, names))
}

/// tobj's `mtllib` callback: reads, checks and converts one library. The tobj
/// materials it returns line up one-to-one with those appended to `state.materials`.
fn load_library(
    obj: &Path,
    line: usize,
    folder: &Path,
    name: &str,
    state: &mut MaterialState,
) -> tobj::MTLLoadResult {
    let nothing = || Ok((Vec::new(), Default::default()));
    if state.error.is_some() {
        return nothing();
    }
    let found = find_file::find_file(folder, name);
    if let Some(substitute) = &found.substitute {
        state.warnings.push(format!(
            "{}:{line}: material library `{name}` does not exist as written; using {}",
            obj.display(),
            substitute.display()
        ));
    }
    let library = found.path.as_path();
    let bytes = match crate::input_file::read_limited(library, crate::input_file::MAX_MTL_BYTES) {
        Ok(bytes) => bytes,
        Err(error) => {
            state.warnings.push(format!(
                "{}:{line}: material library {} cannot be read ({error}); its parts use the default material",
                obj.display(),
                library.display()
            ));
            return nothing();
        }
    };
    state.files.push(library.to_path_buf());
    let decoded = decode::decode(&bytes, library);
    state.warnings.extend(decoded.warning);
    let text: &str = &decoded.text;
    if let Err((line, problem)) = scan::scan_mtl(text) {
        state.error = Some(MeshError::Line { path: library.to_path_buf(), line, problem });
        return nothing();
    }
    match tobj::load_mtl_buf(&mut scan::mtl_for_tobj(text).as_bytes()) {
        Ok((materials, names)) => {
            let folder = library.parent().unwrap_or(Path::new(""));
            for material in &materials {
                let converted = convert_material(material, folder, library, state);
                state.materials.push(converted);
            }
            Ok((materials, names))
        }
        Err(source) => {
            state.error = Some(MeshError::Tobj { path: library.to_path_buf(), source });
            nothing()
        }
    }
}

/// tobj's material to ours; absent values take [`Material::default`]'s.
fn convert_material(
    material: &tobj::Material,
    folder: &Path,
    library: &Path,
    state: &mut MaterialState,
) -> Material {
    let fallback = Material::default();
    let color = |value: Option<[f32; 3]>, default: Vec3| value.map_or(default, Vec3::from_array);
    Material {
        name: material.name.clone(),
        diffuse: color(material.diffuse, fallback.diffuse),
        ambient: color(material.ambient, fallback.ambient),
        specular: color(material.specular, fallback.specular),
        shininess: material.shininess.unwrap_or(fallback.shininess),
        opacity: material.dissolve.unwrap_or(fallback.opacity),
        diffuse_texture: material
            .diffuse_texture
            .as_deref()
            .and_then(|name| load_texture(name, folder, library, &material.name, state).map(Arc::new)),
    }
}

/// Decodes a `map_Kd` image relative to the MTL's folder; failure is a warning.
fn load_texture(
    name: &str,
    folder: &Path,
    library: &Path,
    material: &str,
    state: &mut MaterialState,
) -> Option<Texture> {
    let warnings = &mut state.warnings;
    // `map_Kd -o 1 1 tex.png`: options are not supported; the file name comes last.
    let file = if name.starts_with('-') {
        warnings.push(format!("{}: map_Kd options of material `{material}` are ignored", library.display()));
        name.split_whitespace().last().unwrap_or(name)
    } else {
        name
    };
    let found = find_file::find_file(folder, file);
    if let Some(substitute) = &found.substitute {
        warnings.push(format!(
            "{}: map_Kd `{file}` of material `{material}` does not exist as written; using {}",
            library.display(),
            substitute.display()
        ));
    }
    match Texture::load(&found.path) {
        Ok(texture) => {
            state.files.push(found.path);
            Some(texture)
        }
        Err(error) => {
            warnings.push(format!(
                "{}: material `{material}` is drawn without its map_Kd: {error}",
                library.display()
            ));
            None
        }
    }
}

/// Warns about keywords the OBJ format does not have (once each, at their
/// first line) and about a mesh with nothing to draw, every triangle of zero area.
fn warn_scan_findings(path: &Path, scan: &scan::ObjScan, mesh: &Mesh, report: &mut LoadReport) {
    for (line, keyword, lines) in &scan.unknown_keywords {
        let more = if *lines > 1 { format!(" ({lines} lines)") } else { String::new() };
        report.warnings.push(format!(
            "{}:{line}: `{keyword}` is not an OBJ keyword; the line is ignored{more}",
            path.display()
        ));
    }
    if mesh.triangle_count() > 0 && report.degenerate_triangles == mesh.triangle_count() {
        report.warnings.push(format!(
            "{}:{}: every triangle has zero area (all {} are degenerate, the first face is on this line): nothing will be drawn",
            path.display(),
            scan.first_face_line.unwrap_or(0),
            mesh.triangle_count()
        ));
    }
}

/// Warns about each `usemtl` that names no loaded material (tobj gives the part none).
fn warn_unknown_materials(
    path: &Path,
    scan: &scan::ObjScan,
    materials: &[Material],
    warnings: &mut Vec<String>,
) {
    for line in &scan.unnamed_usemtls {
        warnings.push(format!(
            "{}:{line}: `usemtl` without a name; the faces after it use the default material",
            path.display()
        ));
    }
    for (line, name) in &scan.usemtls {
        if !materials.iter().any(|material| &material.name == name) {
            warnings.push(format!(
                "{}:{line}: usemtl `{name}` names no material in the loaded libraries; the part uses the default material",
                path.display()
            ));
        }
    }
}

/// Concatenates tobj's models (each with its own vertices) into one mesh with parts.
fn assemble(
    path: &Path,
    models: Vec<tobj::Model>,
    materials: Vec<Material>,
    warnings: &mut Vec<String>,
) -> Result<Mesh, MeshError> {
    let models: Vec<tobj::Model> =
        models.into_iter().filter(|model| !model.mesh.indices.is_empty()).collect();
    let all_have = |per_vertex: usize, data: fn(&tobj::Mesh) -> &Vec<f32>| {
        models.iter().all(|model| data(&model.mesh).len() * 3 == model.mesh.positions.len() * per_vertex)
    };
    let has_uvs = all_have(2, |mesh| &mesh.texcoords);
    let has_normals = all_have(3, |mesh| &mesh.normals);
    let has_colors = all_have(3, |mesh| &mesh.vertex_color);
    let mut mesh = Mesh { materials, ..Mesh::default() };
    for model in models {
        let offset = u32::try_from(mesh.positions.len()).map_err(|_| too_many(path))?;
        let first_triangle = u32::try_from(mesh.triangle_count()).map_err(|_| too_many(path))?;
        let source = &model.mesh;
        mesh.positions.extend(source.positions.chunks_exact(3).map(Vec3::from_slice));
        if has_uvs {
            mesh.uvs.extend(source.texcoords.chunks_exact(2).map(Vec2::from_slice));
        }
        if has_normals {
            mesh.normals.extend(source.normals.chunks_exact(3).map(Vec3::from_slice));
        }
        if has_colors {
            let rgb = source.vertex_color.chunks_exact(3).map(|c| [c[0], c[1], c[2]]);
            mesh.colors.extend(rgb.map(elements::file_color_to_linear));
        }
        let triangles = triangles_of(source);
        for &index in &triangles {
            mesh.indices.push(index.checked_add(offset).ok_or_else(|| too_many(path))?);
        }
        let material = source.material_id.filter(|&id| id < mesh.materials.len());
        let triangle_count = u32::try_from(triangles.len() / 3).map_err(|_| too_many(path))?;
        mesh.parts.push(Part { name: model.name, first_triangle, triangle_count, material });
    }
    u32::try_from(mesh.positions.len()).map_err(|_| too_many(path))?;
    if !mesh.uvs.is_empty() && mesh.uvs.len() != mesh.positions.len() {
        mesh.uvs.clear();
        warnings.push(format!("{}: texture coordinates are incomplete and were dropped", path.display()));
    }
    Ok(mesh)
}

/// A tobj model's faces (loaded without tobj's fan) as triangles: see [`triangulate`].
fn triangles_of(source: &tobj::Mesh) -> Vec<u32> {
    if source.face_arities.is_empty() {
        return source.indices.clone(); // all triangles already
    }
    let mut triangles = Vec::with_capacity(source.indices.len() * 3);
    let (mut start, mut corners, mut local) = (0, Vec::new(), Vec::new());
    for &arity in &source.face_arities {
        // Invariant: tobj's arities add up to its index count.
        let face = &source.indices[start..start + arity as usize];
        start += arity as usize;
        corners.clear();
        corners.extend(face.iter().map(|&i| Vec3::from_slice(&source.positions[3 * i as usize..])));
        local.clear();
        triangulate::triangulate(&corners, &mut local);
        triangles.extend(local.iter().map(|&k| face[k]));
    }
    triangles
}

fn too_many(path: &Path) -> MeshError {
    MeshError::TooManyVertices { path: path.to_path_buf() }
}

/// Fills `mesh.normals` as `mode` asks.
fn apply_normal_mode(mesh: &mut Mesh, mode: NormalMode, path: &Path, warnings: &mut Vec<String>) {
    let from_file = mode == NormalMode::FromFileOrSmooth && mesh.normals.len() == mesh.positions.len();
    match mode {
        _ if from_file => {
            let zero = mesh.normalize_file_normals();
            if zero > 0 {
                warnings.push(format!(
                    "{}: {zero} `vn` normals have zero length and were replaced by computed smooth normals",
                    path.display()
                ));
            }
        }
        NormalMode::Flat => *mesh = mesh.to_flat_shaded(),
        NormalMode::Smooth | NormalMode::FromFileOrSmooth => mesh.compute_smooth_normals(),
    }
}

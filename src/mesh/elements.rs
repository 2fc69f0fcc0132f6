//! OBJ `l` (polyline) and `p` (point) elements: their vertices, appended to a mesh.
//!
//! tobj reads `l` as a face and ignores `p`, so the line check collects both
//! ([`super::scan::Element`]) and tobj never sees them. Their vertices are read here
//! from the file's `v` lines, in a second pass run only when a file has such elements,
//! and appended after the triangles' vertices, one mesh vertex per distinct `v`.
//! They carry the fallback normal (lines are drawn unlit), a zero UV when the mesh
//! has UVs, and their color when the file's vertices have colors.

use std::collections::HashMap;

use glam::{Vec2, Vec3};

use super::normals::FALLBACK_NORMAL;
use super::scan::{self, Element, Values};
use super::{Mesh, MeshError};

/// Appends `elements` to `mesh` (`colored`: the file's vertices all carry a color).
pub(crate) fn append_elements(
    mesh: &mut Mesh,
    text: &str,
    elements: &[Element],
    colored: bool,
    path: &std::path::Path,
) -> Result<(), MeshError> {
    if elements.is_empty() {
        return Ok(());
    }
    let wanted: HashMap<u32, usize> = {
        let mut sorted: Vec<u32> = elements.iter().flat_map(|e| e.vertices.iter().copied()).collect();
        sorted.sort_unstable();
        sorted.dedup();
        sorted.into_iter().enumerate().map(|(slot, index)| (index, slot)).collect()
    };
    let vertices = read_vertices(text, &wanted);
    let mut mesh_index: HashMap<u32, u32> = HashMap::with_capacity(wanted.len());
    let keep_colors = colored && mesh.colors.len() == mesh.positions.len();
    let mut index_of = |mesh: &mut Mesh, file_index: u32| -> Result<u32, MeshError> {
        if let Some(&index) = mesh_index.get(&file_index) {
            return Ok(index);
        }
        let index = u32::try_from(mesh.positions.len())
            .map_err(|_| MeshError::TooManyVertices { path: path.to_path_buf() })?;
        // Invariant: every element index was checked to name a `v` line, and `wanted`
        // holds them all, so `read_vertices` found each.
        let (position, color) = vertices[wanted[&file_index]];
        mesh.positions.push(position);
        mesh.normals.push(FALLBACK_NORMAL);
        if !mesh.uvs.is_empty() {
            mesh.uvs.push(Vec2::ZERO);
        }
        if keep_colors {
            mesh.colors.push(color);
        }
        mesh_index.insert(file_index, index);
        Ok(index)
    };
    for element in elements {
        let mut previous = None;
        for &file_index in &element.vertices {
            let index = index_of(mesh, file_index)?;
            if !element.polyline {
                mesh.points.push(index);
            } else if let Some(from) = previous.replace(index) {
                mesh.lines.push([from, index]);
            }
        }
    }
    Ok(())
}

/// Position (divided by `w`) and linear color (white when absent) of each wanted
/// 0-based `v` index, by its slot in `wanted`.
fn read_vertices(text: &str, wanted: &HashMap<u32, usize>) -> Vec<(Vec3, Vec3)> {
    let mut vertices = vec![(Vec3::ZERO, Vec3::ONE); wanted.len()];
    let mut next = 0u32;
    for (_, line) in scan::numbered_lines(text) {
        let mut words = scan::without_comment(line).split_whitespace();
        if words.next() != Some("v") {
            continue;
        }
        if let Some(&slot) = wanted.get(&next) {
            vertices[slot] = parse_vertex(&Values::gather(words));
        }
        next = next.saturating_add(1);
    }
    vertices
}

/// `x y z`, `x y z w` or `x y z r g b`, already checked by the line scan.
fn parse_vertex(values: &Values<'_>) -> (Vec3, Vec3) {
    let numbers: Vec<f32> = values.kept().iter().map(|text| text.parse().unwrap_or(0.0)).collect();
    let at = |k: usize| numbers.get(k).copied().unwrap_or(0.0);
    let position = Vec3::new(at(0), at(1), at(2));
    match numbers.len() {
        4 => (position / at(3), Vec3::ONE),
        6 => (position, file_color_to_linear([at(3), at(4), at(5)])),
        _ => (position, Vec3::ONE),
    }
}

/// An OBJ vertex color, as written (sRGB-encoded 0..=1, what Meshlab and scanners
/// write), to linear RGB; values outside 0..=1 are clamped.
pub(crate) fn file_color_to_linear(rgb: [f32; 3]) -> Vec3 {
    Vec3::from_array(rgb.map(|c| crate::color::srgb_to_linear(c.clamp(0.0, 1.0))))
}

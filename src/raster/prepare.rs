//! Everything before the tiles: the vertex stage, setup and binning. Meshes need no
//! check: [`Mesh`] keeps its guarantees by construction.
//!
//! Triangles are cut into fixed chunks of [`CHUNK_TRIANGLES`] source triangles per
//! item; chunks are set up and binned in parallel and kept in submission order.
//! Chunk boundaries do not depend on the thread count, so neither does anything
//! downstream.

use glam::{Mat3, Mat4, Vec3};
use rayon::prelude::*;

use super::bin::{self, Bins};
use super::grid::SampleGrid;
use super::lights::{LightSet, Viewer};
use super::setup::{self, SetupChunk, SetupInput, SetupTriangle};
use super::vertex;
use super::viewport::Viewport;
use super::{Frame, RenderError, Shading};
use crate::mesh::Mesh;
use crate::texture::Texture;

/// Source triangles per draw chunk: every draw item takes one chunk per started 4096 triangles.
pub const CHUNK_TRIANGLES: usize = 4096;
/// Bits of a sample id holding the chunk-local triangle index: a chunk holds at most
/// `CHUNK_TRIANGLES · (MAX_POLYGON − 2) = 32768` set-up triangles.
pub(crate) const LOCAL_BITS: u32 = 15;
const _: () = assert!(CHUNK_TRIANGLES * (super::clip::MAX_POLYGON - 2) <= 1 << LOCAL_BITS);
/// Draw chunks one frame may take: those addressable by a `u32` sample id that
/// is never `EMPTY` (`u32::MAX`), 131071.
pub const MAX_DRAW_CHUNKS: usize = (u32::MAX >> LOCAL_BITS) as usize;

/// The draw chunks meshes of these triangle counts take in one frame.
///
/// ```
/// use gimbal::raster::{CHUNK_TRIANGLES, draw_chunks};
/// assert_eq!(draw_chunks([1, CHUNK_TRIANGLES, CHUNK_TRIANGLES + 1]), 4);
/// ```
pub fn draw_chunks(triangle_counts: impl IntoIterator<Item = usize>) -> usize {
    triangle_counts
        .into_iter()
        .map(|triangles| triangles.div_ceil(CHUNK_TRIANGLES))
        .fold(0, usize::saturating_add)
}

/// A chunk's set-up triangles and their bins.
#[derive(Debug, Default)]
pub(crate) struct Chunk {
    /// The triangles.
    pub setup: SetupChunk,
    /// Which of them touch which tile.
    pub bins: Bins,
}

/// A material with the draw item's color override applied.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SurfaceMaterial<'a> {
    /// Kd (or the item's color).
    pub diffuse: Vec3,
    /// Ka.
    pub ambient: Vec3,
    /// Ks.
    pub specular: Vec3,
    /// Ns.
    pub shininess: f32,
    /// map_Kd, used when the mesh has UVs.
    pub texture: Option<&'a Texture>,
}

/// A draw item with what shading needs.
#[derive(Debug)]
pub(crate) struct PreparedItem<'a> {
    /// The mesh.
    pub mesh: &'a Mesh,
    /// Object → world.
    pub model: Mat4,
    /// Inverse transpose of the model's linear part, for normals.
    pub normal_matrix: Mat3,
    /// The model has a negative determinant.
    pub mirrored: bool,
    /// Shading mode.
    pub shading: Shading,
    /// The mesh's materials, then the default one; indexed by `SetupTriangle::material`.
    pub materials: Vec<SurfaceMaterial<'a>>,
    /// The mesh has vertex colors and no draw color overrides them.
    pub vertex_colored: bool,
}

/// A frame ready for the tiles.
#[derive(Debug)]
pub(crate) struct PreparedFrame<'a> {
    /// The sample grid.
    pub grid: SampleGrid,
    /// The draw items.
    pub items: Vec<PreparedItem<'a>>,
    /// The chunks, in submission order.
    pub chunks: Vec<Chunk>,
    /// Lights and viewer.
    pub lights: LightSet,
}

impl PreparedFrame<'_> {
    /// The triangle a sample id refers to, with its chunk.
    #[inline]
    pub fn triangle(&self, id: u32) -> (&Chunk, &SetupTriangle) {
        let chunk = &self.chunks[(id >> LOCAL_BITS) as usize];
        (chunk, &chunk.setup.triangles[(id & ((1 << LOCAL_BITS) - 1)) as usize])
    }
}

/// The id of chunk-local triangle `local` of chunk `chunk`.
#[inline]
pub(crate) fn pack_id(chunk: usize, local: u32) -> u32 {
    ((chunk as u32) << LOCAL_BITS) | local
}

fn prepare_item<'a>(item: &super::DrawItem<'a>) -> PreparedItem<'a> {
    let linear = Mat3::from_mat4(item.model);
    let surface = |m: &'a crate::mesh::Material| SurfaceMaterial {
        diffuse: item.color.unwrap_or(m.diffuse),
        ambient: m.ambient,
        specular: m.specular,
        shininess: m.shininess,
        texture: m.diffuse_texture.as_deref(),
    };
    static DEFAULT: std::sync::LazyLock<crate::mesh::Material> = std::sync::LazyLock::new(Default::default);
    let materials = item.mesh.materials().iter().chain(std::iter::once(&*DEFAULT)).map(surface).collect();
    PreparedItem {
        mesh: item.mesh,
        model: item.model,
        normal_matrix: linear.inverse().transpose(),
        mirrored: linear.determinant() < 0.0,
        shading: item.shading,
        materials,
        vertex_colored: item.color.is_none() && !item.mesh.colors().is_empty(),
    }
}

/// Transforms, sets up and bins a frame.
pub(crate) fn prepare<'a>(frame: &Frame<'a>) -> Result<PreparedFrame<'a>, RenderError> {
    let viewport = Viewport::new(frame.settings.width, frame.settings.height)?;
    let grid = SampleGrid::new(&viewport, frame.settings.ssaa);
    let chunks = draw_chunks(frame.items.iter().map(|i| i.mesh.triangle_count()));
    if chunks > MAX_DRAW_CHUNKS {
        return Err(RenderError::TooManyTriangles { items: frame.items.len(), chunks, max: MAX_DRAW_CHUNKS });
    }
    let items: Vec<PreparedItem> = frame.items.iter().map(prepare_item).collect();
    let view_projection = frame.projection * frame.view;
    let vertices: Vec<vertex::ClipVertices> = frame
        .items
        .iter()
        .map(|item| vertex::transform(item.mesh.positions(), view_projection * item.model, &viewport))
        .collect();
    let inputs: Vec<SetupInput> = items
        .iter()
        .zip(&vertices)
        .enumerate()
        .map(|(index, (item, vertices))| SetupInput {
            item: index as u32,
            indices: item.mesh.indices(),
            vertices,
            parts: item.mesh.parts(),
            default_material: (item.materials.len() - 1) as u32,
            cull: frame.settings.cull,
            mirrored: item.mirrored,
        })
        .collect();
    let jobs: Vec<(usize, std::ops::Range<usize>)> = inputs
        .iter()
        .enumerate()
        .flat_map(|(index, input)| {
            let triangles = input.indices.len() / 3;
            (0..triangles)
                .step_by(CHUNK_TRIANGLES)
                .map(move |s| (index, s..(s + CHUNK_TRIANGLES).min(triangles)))
        })
        .collect();
    let chunks = jobs
        .into_par_iter()
        .map(|(index, range)| {
            let setup = setup::setup_range(&inputs[index], range, &grid, &viewport);
            let bins = bin::bin(&setup.triangles, &grid);
            Chunk { setup, bins }
        })
        .collect();
    let lights = LightSet::new(&frame.lighting, Viewer::of_camera(frame.view, frame.projection));
    Ok(PreparedFrame { grid, items, chunks, lights })
}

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
use super::pool::Pool;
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
    pub chunks: Pooled<Chunk>,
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

/// The item frame chunk `chunk` belongs to, and the frame chunk its first chunk is
/// (a frame has few items: a scan).
fn item_of_chunk(items: &[PreparedItem], chunk: usize) -> (usize, usize) {
    let mut first = 0;
    for (index, item) in items.iter().enumerate() {
        let next = first + item.mesh.triangle_count().div_ceil(CHUNK_TRIANGLES);
        if chunk < next {
            return (index, first);
        }
        first = next;
    }
    // Invariant: chunk < draw_chunks(items), so the loop returned.
    (items.len() - 1, first)
}

/// A vector from a pool that goes back to it when dropped.
pub(crate) struct Pooled<T: 'static> {
    vec: Vec<T>,
    pool: &'static Pool<T>,
}

impl<T> Pooled<T> {
    fn take(pool: &'static Pool<T>, capacity: usize) -> Self {
        Self { vec: pool.take(capacity), pool }
    }
}

impl<T: std::fmt::Debug> std::fmt::Debug for Pooled<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.vec.fmt(f)
    }
}

impl<T> std::ops::Deref for Pooled<T> {
    type Target = Vec<T>;
    fn deref(&self) -> &Vec<T> {
        &self.vec
    }
}

impl<T> std::ops::DerefMut for Pooled<T> {
    fn deref_mut(&mut self) -> &mut Vec<T> {
        &mut self.vec
    }
}

impl<T> Drop for Pooled<T> {
    fn drop(&mut self) {
        // Dropping the elements first returns their own buffers to their pools.
        self.vec.clear();
        self.pool.give(std::mem::take(&mut self.vec));
    }
}

/// Recycled per-frame lists, so that a steady state allocates nothing per frame for them.
static CHUNK_LISTS: Pool<Chunk> = Pool::new();
static VERTEX_LISTS: Pool<vertex::ClipVertices> = Pool::new();

/// Transforms, sets up and bins a frame.
pub(crate) fn prepare<'a>(frame: &Frame<'a>) -> Result<PreparedFrame<'a>, RenderError> {
    let viewport = Viewport::new(frame.settings.width, frame.settings.height)?;
    let grid = SampleGrid::new(&viewport, frame.settings.ssaa);
    let chunk_count = draw_chunks(frame.items.iter().map(|i| i.mesh.triangle_count()));
    if chunk_count > MAX_DRAW_CHUNKS {
        let items = frame.items.len();
        return Err(RenderError::TooManyTriangles { items, chunks: chunk_count, max: MAX_DRAW_CHUNKS });
    }
    let items: Vec<PreparedItem> = frame.items.iter().map(prepare_item).collect();
    let view_projection = frame.projection * frame.view;
    let mut vertices = Pooled::take(&VERTEX_LISTS, items.len());
    vertices.extend(
        frame
            .items
            .iter()
            .map(|item| vertex::transform(item.mesh.positions(), view_projection * item.model, &viewport)),
    );
    let input = |index: usize| SetupInput {
        item: index as u32,
        indices: items[index].mesh.indices(),
        vertices: &vertices[index],
        parts: items[index].mesh.parts(),
        default_material: (items[index].materials.len() - 1) as u32,
        cull: frame.settings.cull,
        mirrored: items[index].mirrored,
    };
    // Chunk `c` of the frame is chunk `c − first` of its item: found by a scan of
    // the few items rather than from a list of jobs, so nothing is allocated per chunk.
    let mut chunks = Pooled::take(&CHUNK_LISTS, chunk_count);
    chunks.par_extend((0..chunk_count).into_par_iter().map(|c| {
        let (index, first) = item_of_chunk(&items, c);
        let triangles = items[index].mesh.triangle_count();
        let start = (c - first) * CHUNK_TRIANGLES;
        let range = start..(start + CHUNK_TRIANGLES).min(triangles);
        let setup = setup::setup_range(&input(index), range, &grid, &viewport);
        let bins = bin::bin(&setup.triangles, &grid);
        Chunk { setup, bins }
    }));
    drop(vertices);
    let lights = LightSet::new(&frame.lighting, Viewer::of_camera(frame.view, frame.projection));
    Ok(PreparedFrame { grid, items, chunks, lights })
}

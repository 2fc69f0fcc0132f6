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
use super::shading_vertices::ShadingVertices;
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
    /// World positions and unit normals of the vertices, as far as the shading uses
    /// them, when they were worth computing for every vertex ([`precompute_vertices`]).
    pub vertices: ShadingVertices,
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

/// `item` ready for the tiles, its materials written into `materials` (emptied first).
fn prepare_item<'a>(item: &super::DrawItem<'a>, mut materials: Vec<SurfaceMaterial<'a>>) -> PreparedItem<'a> {
    let linear = Mat3::from_mat4(item.model);
    let normal_matrix = linear.inverse().transpose();
    let surface = |m: &'a crate::mesh::Material| SurfaceMaterial {
        diffuse: item.color.unwrap_or(m.diffuse),
        ambient: m.ambient,
        specular: m.specular,
        shininess: m.shininess,
        texture: m.diffuse_texture.as_deref(),
    };
    static DEFAULT: std::sync::LazyLock<crate::mesh::Material> = std::sync::LazyLock::new(Default::default);
    materials.clear();
    materials.extend(item.mesh.materials().iter().chain(std::iter::once(&*DEFAULT)).map(surface));
    PreparedItem {
        mesh: item.mesh,
        model: item.model,
        normal_matrix,
        mirrored: linear.determinant() < 0.0,
        shading: item.shading,
        materials,
        vertex_colored: item.color.is_none() && !item.mesh.colors().is_empty(),
        vertices: ShadingVertices::default(),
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

/// Gives each item its vertices' world positions and unit normals (as far as its
/// shading uses them) when its set-up triangles are at least a third as many as
/// its vertices. Each loaded triangle would otherwise transform its three corners,
/// and most are loaded more than once; a mesh seen small on screen keeps few
/// triangles, and transforming all its vertices would cost more than the loads.
/// (Stanford bunny, 35k vertices, Phong: 7–8 % faster frames filling a 960×720
/// image; 12 % more instructions seen small, before this test.) Either way the
/// shader gets the same bits.
fn precompute_vertices(items: &mut [PreparedItem], chunks: &[Chunk]) {
    let mut first = 0;
    for item in items {
        let mesh = item.mesh;
        let count = mesh.triangle_count().div_ceil(CHUNK_TRIANGLES);
        let kept: usize = chunks[first..first + count].iter().map(|c| c.setup.triangles.len()).sum();
        first += count;
        if 3 * kept >= mesh.positions().len() {
            item.vertices = shading_vertices(item);
        }
    }
}

/// The world positions and unit normals of `item`'s vertices that its shading uses.
pub(crate) fn shading_vertices(item: &PreparedItem) -> ShadingVertices {
    let mesh = item.mesh;
    ShadingVertices::new(
        (mesh.positions(), &item.model, item.shading.uses_positions()),
        (mesh.normals(), &item.normal_matrix, item.shading.uses_normals()),
    )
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

/// What a renderer keeps between frames: the last frame's per-item lists and
/// lights, emptied, so that the next frame refills them without allocating. (The
/// large buffers, vertices, set-up triangles and bins, come back through the pools.)
#[derive(Debug, Default)]
pub(crate) struct Spare {
    /// The prepared items' list, empty.
    items: Vec<PreparedItem<'static>>,
    /// Materials lists, empty, the first item's last (so it pops its own again).
    materials: Vec<Vec<SurfaceMaterial<'static>>>,
    /// The lights, to be prepared again in place.
    lights: Option<LightSet>,
}

impl Spare {
    /// Keeps `frame`'s lists for the next frame.
    pub fn keep(&mut self, frame: PreparedFrame) {
        let PreparedFrame { mut items, lights, .. } = frame;
        self.materials.extend(items.drain(..).rev().map(|item| recycle(item.materials)));
        self.items = recycle(items);
        self.lights = Some(lights);
    }

    /// A materials list for the next item, reused when one is kept.
    fn materials<'a>(&mut self) -> Vec<SurfaceMaterial<'a>> {
        self.materials.pop().map(recycle).unwrap_or_default()
    }
}

/// `buffer`, emptied, as a list of another element type, keeping its allocation.
/// Here the two types differ only in the lifetime of their borrows, which is how a
/// list that borrowed one frame's meshes is reused for the next frame's: std
/// collects a vector's own `into_iter` in place when the element layouts match
/// (an unchecked fast path, so a unit test and the allocation test watch it).
fn recycle<T, U>(mut buffer: Vec<T>) -> Vec<U> {
    buffer.clear();
    buffer.into_iter().filter_map(|_| None).collect()
}

/// Transforms, sets up and bins a frame, with fresh per-item lists (a one-off frame).
pub(crate) fn prepare<'a>(frame: &Frame<'a>) -> Result<PreparedFrame<'a>, RenderError> {
    prepare_reusing(frame, &mut Spare::default())
}

/// Transforms, sets up and bins a frame, taking its per-item lists from `spare`.
pub(crate) fn prepare_reusing<'a>(
    frame: &Frame<'a>,
    spare: &mut Spare,
) -> Result<PreparedFrame<'a>, RenderError> {
    let viewport = Viewport::new(frame.settings.width, frame.settings.height)?;
    let grid = SampleGrid::new(&viewport, frame.settings.ssaa);
    let chunk_count = draw_chunks(frame.items.iter().map(|i| i.mesh.triangle_count()));
    if chunk_count > MAX_DRAW_CHUNKS {
        let items = frame.items.len();
        return Err(RenderError::TooManyTriangles { items, chunks: chunk_count, max: MAX_DRAW_CHUNKS });
    }
    let mut items: Vec<PreparedItem> = recycle(std::mem::take(&mut spare.items));
    items.extend(frame.items.iter().map(|item| prepare_item(item, spare.materials())));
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
    // One chunk per task (`with_max_len(1)`): otherwise rayon sets up runs of many
    // chunks as one unsplittable job, and a thread that finishes early waits for it.
    chunks.par_extend((0..chunk_count).into_par_iter().with_max_len(1).map(|c| {
        let (index, first) = item_of_chunk(&items, c);
        let triangles = items[index].mesh.triangle_count();
        let start = (c - first) * CHUNK_TRIANGLES;
        let range = start..(start + CHUNK_TRIANGLES).min(triangles);
        let setup = setup::setup_range(&input(index), range, &grid, &viewport);
        let bins = bin::bin(&setup.triangles, &grid);
        Chunk { setup, bins }
    }));
    drop(vertices);
    precompute_vertices(&mut items, &chunks);
    let viewer = Viewer::of_camera(frame.view, frame.projection);
    let lights = match spare.lights.take() {
        Some(mut lights) => {
            lights.prepare(&frame.lighting, viewer);
            lights
        }
        None => LightSet::new(&frame.lighting, viewer),
    };
    Ok(PreparedFrame { grid, items, chunks, lights })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recycling_a_list_of_prepared_items_keeps_its_allocation() {
        let mesh = crate::mesh::primitives::cube();
        let item = super::super::DrawItem {
            mesh: &mesh,
            model: Mat4::IDENTITY,
            shading: Shading::Flat,
            color: None,
        };
        let mut items = Vec::with_capacity(7);
        items.push(prepare_item(&item, Vec::with_capacity(3)));
        let (at, capacity) = (items.as_ptr() as usize, items.capacity());
        let materials = recycle::<_, SurfaceMaterial<'static>>(items.pop().unwrap().materials);
        assert_eq!(materials.capacity(), 3);
        let recycled: Vec<PreparedItem<'static>> = recycle(items);
        assert_eq!((recycled.as_ptr() as usize, recycled.capacity()), (at, capacity));
    }
}

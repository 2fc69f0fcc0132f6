//! Counts from the front half of the pipeline (vertex stage, clipping, setup,
//! binning), for debugging and benchmarking it alone.

use super::{Frame, RenderError, prepare};

/// What setup and binning made of a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SetupStats {
    /// Source triangles submitted.
    pub submitted: usize,
    /// Triangles kept after clipping, culling and dropping those that cover no sample
    /// (a clipped triangle may count several times, one per fan piece).
    pub rasterized: usize,
    /// Triangle-in-tile entries over all tiles.
    pub bin_entries: usize,
    /// Tiles in the image.
    pub tiles: usize,
}

/// Runs everything before the tiles and reports the counts.
///
/// ```
/// use glam::{Mat4, Vec3};
/// use gimbal::raster::{stats::setup_stats, DrawItem, Frame, Settings, Shading};
/// let mesh = gimbal::mesh::Mesh::new(gimbal::mesh::MeshData {
///     positions: vec![Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, -1.0, 0.0), Vec3::new(0.0, 1.0, 0.0)],
///     normals: vec![Vec3::Z; 3],
///     indices: vec![0, 1, 2],
///     ..Default::default()
/// }).unwrap();
/// let frame = Frame {
///     items: vec![DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading: Shading::Unlit, color: None }],
///     view: Mat4::IDENTITY,
///     projection: glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
///     lighting: Default::default(),
///     settings: Settings { width: 128, height: 64, ..Settings::default() },
/// };
/// let stats = setup_stats(&frame).unwrap();
/// assert_eq!((stats.submitted, stats.rasterized, stats.tiles, stats.bin_entries), (1, 1, 2, 2));
/// ```
pub fn setup_stats(frame: &Frame) -> Result<SetupStats, RenderError> {
    let prepared = prepare::prepare(frame)?;
    Ok(SetupStats {
        submitted: frame.items.iter().map(|i| i.mesh.triangle_count()).sum(),
        rasterized: prepared.chunks.iter().map(|c| c.setup.triangles.len()).sum(),
        bin_entries: prepared.chunks.iter().map(|c| c.bins.triangles.len()).sum(),
        tiles: prepared.grid.tile_count(),
    })
}

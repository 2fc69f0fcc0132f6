//! The z-buffer rasterizer: vertex stage, clip, setup, bin, tiles, shading, resolve.
//!
//! One frame goes through:
//! 1. `vertex.rs`: every vertex to clip space once; inside vertices straight to
//!    snapped screen coordinates (`viewport.rs`: pixel centres at +0.5, row 0 top,
//!    8 subpixel bits).
//! 2. `clip.rs`: triangles crossing `w > 0`, near, far or the guard band are clipped
//!    in homogeneous clip space (Sutherland–Hodgman).
//! 3. `setup.rs`: integer winding, culling, sample bounding boxes.
//! 4. `bin.rs`: 64×64-pixel tiles, triangles in submission order.
//! 5. `tile.rs`: per tile, integer edge functions with the top-left rule, f32 depth
//!    test and write; deferred `shade.rs` of each visible sample; `resolve.rs` of the
//!    samples into the Pixmap and the depth buffer.
//! 6. `elements.rs`: the meshes' lines and points (OBJ `l`, `p`), depth-tested
//!    against the resolved depth, one thread, in submission order.
//!
//! Tiles run in parallel on the current rayon pool; each tile row is owned by one
//! task and nothing is accumulated across tasks, so the bytes do not depend on the
//! thread count.
//!
//! ```
//! use glam::{Mat4, Vec2, Vec3};
//! use gimbal::light::Lighting;
//! use gimbal::mesh::{Mesh, MeshData};
//! use gimbal::raster::{render, DrawItem, Frame, Settings, Shading, Ssaa};
//! // A triangle covering the lower-left half of a 4×4 image, seen orthographically.
//! let mesh = Mesh::new(MeshData {
//!     positions: vec![Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, -1.0, 0.0), Vec3::new(-1.0, 1.0, 0.0)],
//!     normals: vec![Vec3::Z; 3],
//!     indices: vec![0, 1, 2],
//!     ..MeshData::default()
//! }).unwrap();
//! let frame = Frame {
//!     items: vec![DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading: Shading::Unlit, color: Some(Vec3::ONE) }],
//!     view: Mat4::IDENTITY,
//!     projection: glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
//!     lighting: Lighting::default(),
//!     settings: Settings { width: 4, height: 4, ssaa: Ssaa::X1, ..Settings::default() },
//! };
//! let rendered = render(&frame).unwrap();
//! let alpha = |x, y| rendered.color.pixel(x, y).unwrap().alpha();
//! assert_eq!((alpha(0, 3), alpha(3, 0)), (255, 0)); // bottom-left in, top-right out
//! assert_eq!(rendered.depth.depth[3 * 4], 0.5); // z = 0 maps to depth ½ here
//! ```

mod bin;
pub(crate) mod clip;
mod corner_lanes;
/// Test scaffolding: per-sample coverage counts through the real setup.
#[doc(hidden)]
pub mod coverage;
pub mod depth_image;
mod elements;
mod grid;
mod lane_pair;
mod lanes;
pub(crate) mod lights;
pub mod painter;
mod phong_run;
mod pool;
pub(crate) mod prepare;
mod renderer;
mod resolve;
mod resolve_multi;
mod settings;
mod setup;
#[cfg(target_arch = "x86_64")]
mod setup_lanes;
mod shade;
mod shading_vertices;
mod simd;
mod srgb_encode;
/// Benchmark scaffolding: what setup and binning made of a frame.
#[doc(hidden)]
pub mod stats;
pub mod texture_sample;
mod tile;
mod tile_row;
#[cfg(test)]
mod tile_walk;
pub mod translucent;
mod vertex;
#[cfg(target_arch = "x86_64")]
mod vertex_lanes;
mod viewport;

pub use grid::TILE_PIXELS;
pub use prepare::{CHUNK_TRIANGLES, MAX_DRAW_CHUNKS, draw_chunks};
pub use renderer::Renderer;
pub use settings::{Background, Cull, Settings, Shading, Ssaa};
pub use viewport::{GUARD_BAND_PX, MAX_SIDE, SUBPIXEL_BITS, SUBPIXEL_ONE, ScreenPoint, Viewport};

use glam::{Mat4, Vec3};
use rayon::prelude::*;
use tiny_skia::{Pixmap, PremultipliedColorU8};

use crate::light::Lighting;
use crate::mesh::Mesh;

/// One mesh placed in the world, with how to shade it.
#[derive(Debug, Clone)]
pub struct DrawItem<'a> {
    /// The mesh, in object space.
    pub mesh: &'a Mesh,
    /// Object → world.
    pub model: Mat4,
    /// How its surface is shaded.
    pub shading: Shading,
    /// Replaces the diffuse color of the mesh's materials and its vertex colors
    /// (linear RGB) when set.
    pub color: Option<Vec3>,
}

/// Everything one frame needs.
#[derive(Debug, Clone)]
pub struct Frame<'a> {
    /// What to draw, in submission order.
    pub items: Vec<DrawItem<'a>>,
    /// World → view (camera) space.
    pub view: Mat4,
    /// View → clip space, depth 0..1.
    pub projection: Mat4,
    /// The lights.
    pub lighting: Lighting,
    /// Image size, samples, background, culling.
    pub settings: Settings,
}

/// The depth of each pixel: NDC z in 0..=1 (0 near), `f32::INFINITY` where nothing was drawn.
/// With supersampling, the nearest of the pixel's samples.
#[derive(Debug, Clone, PartialEq)]
pub struct DepthBuffer {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major from the top row.
    pub depth: Vec<f32>,
}

/// A rendered frame.
#[derive(Debug, Clone)]
pub struct Rendered {
    /// Premultiplied RGBA8, sRGB.
    pub color: Pixmap,
    /// Resolved depth.
    pub depth: DepthBuffer,
}

/// Why a frame could not be rendered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    /// Width or height is zero or beyond the supported maximum.
    #[error("image size {width}×{height} is not supported: each side must be 1..={max}")]
    BadSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The largest side accepted.
        max: u32,
    },
    /// More draw chunks than sample ids can address: each draw item takes one
    /// chunk per started [`CHUNK_TRIANGLES`] of its triangles, so the limit is
    /// [`MAX_DRAW_CHUNKS`] objects of up to 4096 triangles each, fewer for bigger ones.
    #[error(
        "too many objects in one frame: {items} objects take {chunks} draw chunks (one per started {} triangles of each object), at most {max} are supported",
        CHUNK_TRIANGLES
    )]
    TooManyTriangles {
        /// Draw items in the frame.
        items: usize,
        /// The chunks they take.
        chunks: usize,
        /// The most chunks a frame may take ([`MAX_DRAW_CHUNKS`]).
        max: usize,
    },
}

impl DepthBuffer {
    /// A buffer of `width × height` pixels, all `f32::INFINITY`.
    pub fn new(width: u32, height: u32) -> Self {
        Self { width, height, depth: vec![f32::INFINITY; width as usize * height as usize] }
    }
}

impl Rendered {
    /// An empty (transparent, infinitely deep) frame of `width × height` pixels.
    pub fn new(width: u32, height: u32) -> Result<Self, RenderError> {
        Viewport::new(width, height)?;
        let color = Pixmap::new(width, height).ok_or(RenderError::BadSize {
            width,
            height,
            max: viewport::MAX_SIDE,
        })?;
        Ok(Self { color, depth: DepthBuffer::new(width, height) })
    }
}

/// Renders `frame` with the z-buffer.
///
/// # Errors
/// [`RenderError::BadSize`] for a side of 0 or above 16384. A mesh needs no check
/// here, since [`Mesh`] keeps its guarantees by construction. Non-finite matrices
/// (or vertices they overflow to infinity) never fail: their triangles are culled.
pub fn render(frame: &Frame) -> Result<Rendered, RenderError> {
    renderer::with_this_threads(|renderer| renderer.render(frame))
}

/// Renders `frame` into `target`, reusing its buffers when the size matches (what a
/// benchmark or an animation wants: no page faults for fresh 8 MB buffers per frame).
/// Every pixel of `target` is overwritten. With this thread's [`Renderer`] keeping
/// the per-frame lists, a steady frame allocates nothing.
///
/// ```
/// # use gimbal::raster::{render_into, Frame, Rendered, Settings};
/// let frame = Frame {
///     items: vec![],
///     view: glam::Mat4::IDENTITY,
///     projection: glam::Mat4::IDENTITY,
///     lighting: Default::default(),
///     settings: Settings { width: 8, height: 8, ..Settings::default() },
/// };
/// let mut target = Rendered::new(1, 1).unwrap();
/// render_into(&frame, &mut target).unwrap();
/// assert_eq!((target.color.width(), target.depth.depth.len()), (8, 64));
/// ```
pub fn render_into(frame: &Frame, target: &mut Rendered) -> Result<(), RenderError> {
    renderer::with_this_threads(|renderer| renderer.render_into(frame, target))
}

/// Renders only `frame`'s depth: the same [`DepthBuffer`] as [`render`], and a
/// colour of nothing but the background, with no sample shaded. This is the pass
/// of a line drawing and of the painter's figure, whose colour comes from elsewhere.
///
/// ```
/// # use gimbal::mesh::primitives::cube;
/// # use gimbal::raster::{render, render_depth, DrawItem, Frame, Settings, Shading};
/// let cube = cube();
/// let frame = Frame {
///     items: vec![DrawItem { mesh: &cube, model: glam::Mat4::from_scale(glam::Vec3::splat(0.5)), shading: Shading::Phong, color: None }],
///     view: glam::Mat4::from_translation(glam::Vec3::new(0.0, 0.0, -0.5)),
///     projection: glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, 0.0, 2.0),
///     lighting: Default::default(),
///     settings: Settings { width: 16, height: 16, ..Settings::default() },
/// };
/// let (depth_only, full) = (render_depth(&frame).unwrap(), render(&frame).unwrap());
/// assert_eq!(depth_only.depth, full.depth);
/// assert!(depth_only.color.pixels().iter().all(|p| p.alpha() == 0)); // the transparent background
/// ```
///
/// # Errors
/// As [`render`].
pub fn render_depth(frame: &Frame) -> Result<Rendered, RenderError> {
    renderer::with_this_threads(|renderer| renderer.render_depth(frame))
}

/// What a pass writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Pass {
    /// Shaded colour and depth.
    Shaded,
    /// Depth, and the background as colour.
    DepthOnly,
}

fn render_pass(
    frame: &Frame,
    target: &mut Rendered,
    pass: Pass,
    keep_depth: bool,
    spare: &mut prepare::Spare,
) -> Result<(), RenderError> {
    let prepared = prepare::prepare_reusing(frame, spare)?;
    let (width, height) = (frame.settings.width, frame.settings.height);
    if target.color.width() != width || target.color.height() != height {
        *target = Rendered::new(width, height)?;
    }
    let has_elements = |item: &DrawItem| !item.mesh.lines().is_empty() || !item.mesh.points().is_empty();
    let draws_elements = pass == Pass::Shaded && frame.items.iter().any(has_elements);
    // The meshes' lines and points are depth-tested against the frame's depth.
    let keep_depth = keep_depth || draws_elements;
    let (depth_width, depth_height) = if keep_depth { (width, height) } else { (0, 0) };
    target.depth.width = depth_width;
    target.depth.height = depth_height;
    // Emptied, not freed: a later frame that keeps its depth reuses the buffer.
    target.depth.depth.resize(depth_width as usize * depth_height as usize, f32::INFINITY);
    let background = resolve::background_premultiplied(frame.settings.background);
    let grid = prepared.grid;
    let rows_per_task = (TILE_PIXELS * width) as usize;
    let render_row = |row_index: usize, color: &mut [PremultipliedColorU8], depth: Option<&mut [f32]>| {
        // One scratch per worker thread, kept across frames: rayon's splits vary
        // from frame to frame, so per-split buffers would make a steady frame
        // allocate whenever the splitting reached a new high-water mark. A tile
        // row runs no rayon work, so the borrow is never re-entered.
        tile_row::SCRATCH.with_borrow_mut(|scratch| {
            scratch.fit(&grid);
            let shader = &mut shade::Shader::new(&prepared);
            let mut out = resolve::TileOutput { color, depth };
            let row = row_index as u32;
            tile_row::render_tile_row(&prepared, row, pass, background, scratch, shader, &mut out);
        })
    };
    // One tile row per task: rows cost very unequally (a mesh in the middle of the
    // frame), and rayon otherwise runs a few neighbouring rows as one unsplittable
    // run, leaving the other threads idle at the end of a frame.
    let color_rows = target.color.pixels_mut().par_chunks_mut(rows_per_task);
    if keep_depth {
        color_rows
            .zip(target.depth.depth.par_chunks_mut(rows_per_task))
            .enumerate()
            .with_max_len(1)
            .for_each(|(row_index, (color, depth))| render_row(row_index, color, Some(depth)));
    } else {
        color_rows
            .enumerate()
            .with_max_len(1)
            .for_each(|(row_index, color)| render_row(row_index, color, None));
    }
    spare.keep(prepared);
    if draws_elements {
        draw_lines_and_points(frame, target)?;
    }
    Ok(())
}

/// Draws the lines and points ([`Mesh::lines`], [`Mesh::points`]) of `frame`'s items
/// into `target`, depth-tested against `target.depth`: what [`render_into`] does after
/// the triangles. For redrawing them over another image of the same frame (a line
/// drawing, the painter's output) with the depth [`render`] returned.
///
/// # Errors
/// [`RenderError::BadSize`] when `target` is not the frame's size.
pub fn draw_lines_and_points(frame: &Frame, target: &mut Rendered) -> Result<(), RenderError> {
    let (width, height) = (frame.settings.width, frame.settings.height);
    let viewport = Viewport::new(width, height)?;
    let sized = |w: u32, h: u32| w == width && h == height;
    if !sized(target.color.width(), target.color.height()) || !sized(target.depth.width, target.depth.height)
    {
        return Err(RenderError::BadSize { width, height, max: viewport::MAX_SIDE });
    }
    elements::draw(&frame.items, frame.projection * frame.view, &viewport, target);
    Ok(())
}

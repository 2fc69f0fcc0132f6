//! Vector figures: SVG and PDF with exact hidden-surface and hidden-line removal.
//!
//! A slide figure should stay sharp at any size, and its occlusion must be
//! right. The z-buffer decides visibility per sample and the painter's
//! algorithm per whole triangle (wrong for intersecting or cyclically
//! overlapping faces); this module decides it in object precision:
//!
//! 1. `faces.rs`: every triangle culled, clipped (near, far, guard band, then
//!    the image rectangle) and shaded with one color exactly as the painter's
//!    algorithm does (flat lighting at the centroid for Flat, Gouraud and
//!    Phong; Unlit; Normals), with the plane of its NDC depth over the screen.
//! 2. `visibility.rs`: for each face, the convex pieces other faces hide
//!    (overlap of the outlines cut where the depth planes cross), subtracted
//!    from it; then each merge group (one item, one paint) united into as few
//!    polygons as possible, on a 1/256-pixel integer grid so neighbours share
//!    their corners exactly.
//! 3. `lines.rs`, `strokes.rs`: wireframe edges and the scene overlays (axes,
//!    arrows, grids, paths) split where they pass behind a face: visible runs
//!    solid, hidden runs dashed or dropped, as the PNG overlays style them.
//! 4. `svg.rs`, `pdf.rs`: the [`Figure`] written out, byte-for-byte the same
//!    for the same input and any thread count.
//!
//! Gouraud and Phong shading become one flat fill per polygon, the lit color
//! at the face's centroid (what `--raster painter` shows); textures are not
//! used. Faces whose material opacity `d` is below 1 are translucent: they
//! hide neither faces nor lines, and are filled with that opacity after the
//! opaque ones, farthest group first. Frames with more than [`MAX_FACES`] faces
//! after culling are refused with [`VectorError::TooManyFaces`].
//!
//! ```
//! use gimbal::light::Lighting;
//! use gimbal::mesh::primitives::cube;
//! use gimbal::raster::{DrawItem, Frame, Settings, Shading};
//! use gimbal::vector::{Drawing, draw, svg};
//! use glam::{Mat4, Vec3};
//!
//! let cube = cube();
//! let frame = Frame {
//!     items: vec![DrawItem { mesh: &cube, model: Mat4::IDENTITY, shading: Shading::Flat, color: None }],
//!     view: gimbal::transform::orthonormal::look_at(Vec3::new(3.0, 2.5, 4.0), Vec3::ZERO, Vec3::Y).unwrap(),
//!     projection: glam::camera::rh::proj::directx::perspective(0.8, 1.0, 0.1, 20.0),
//!     lighting: Lighting::default(),
//!     settings: Settings { width: 64, height: 64, ..Settings::default() },
//! };
//! let figure = draw(&Drawing::surfaces(frame)).unwrap();
//! // Twelve triangles, three faces seen from a corner: three merged polygons.
//! assert_eq!(figure.fill_count(), 3);
//! assert!(svg::to_svg(&figure).starts_with("<svg"));
//! ```

mod bins;
mod convex;
mod error;
mod faces;
mod figure;
mod lines;
pub mod pdf;
mod seams;
mod strokes;
pub mod svg;
mod visibility;

pub use error::VectorError;
pub use faces::MAX_FACES;
pub use figure::{Figure, Paint, Region as SurfaceRegion, Shape};

use glam::{DVec2, Mat4};
use i_overlay::i_float::int::point::IntPoint;
use rayon::prelude::*;

use crate::pipeline::{Options, Surfaces, Wireframe};
use crate::raster::{Background, Frame};
use crate::scene::Scene;
use crate::scene::overlays::OverlayShape;
use bins::Bins;
use lines::Occluders;
use visibility::{GRID, Region};

/// What a vector figure shows: a frame's surfaces, wireframes and overlays.
#[derive(Debug, Clone)]
pub struct Drawing<'a> {
    /// The meshes, camera, lights and output settings.
    pub frame: Frame<'a>,
    /// Shaded surfaces, or only their outlines' occlusion (a line drawing).
    pub surfaces: Surfaces,
    /// Wireframes over some items, in order.
    pub wireframes: Vec<Wireframe>,
    /// Overlays in order, each with the matrix from its frame to the world.
    pub overlays: Vec<(Mat4, OverlayShape)>,
}

impl<'a> Drawing<'a> {
    /// Only the frame's shaded surfaces.
    pub fn surfaces(frame: Frame<'a>) -> Self {
        Self { frame, surfaces: Surfaces::Shown, wireframes: Vec::new(), overlays: Vec::new() }
    }
}

/// Makes the figure of `drawing`.
///
/// # Errors
/// [`VectorError::TooManyFaces`] past [`MAX_FACES`]; the rasterizer's errors for
/// a bad image size or mesh; the overlays' for a bad width, color or grid.
pub fn draw(drawing: &Drawing) -> Result<Figure, VectorError> {
    let frame = &drawing.frame;
    let (width, height) = (frame.settings.width, frame.settings.height);
    let faces = faces::collect(frame)?;
    let bins = Bins::new(&faces.faces, width, height);
    let occluders = Occluders { faces: &faces.faces, bins: &bins };
    let mut shapes = Vec::new();
    if drawing.surfaces == Surfaces::Shown {
        let regions = visibility::visible_regions(&faces, &bins);
        shapes.extend(ordered_fills(&faces, regions));
    }
    let view_projection = frame.projection * frame.view;
    for wireframe in &drawing.wireframes {
        for item in wireframe.items.iter().filter_map(|&i| frame.items.get(i)) {
            let projector = crate::overlay::Projector::new(view_projection * item.model, width, height)?;
            strokes::wireframe(occluders, item.mesh, &projector, &wireframe.style, &mut shapes)?;
        }
    }
    for (model, shape) in &drawing.overlays {
        strokes::overlay(occluders, shape, view_projection * *model, (width, height), &mut shapes)?;
    }
    let background = match frame.settings.background {
        Background::Transparent => None,
        Background::Color(color) => Some(Paint::from_linear(color)).filter(|p| p.alpha > 0),
    };
    Ok(Figure { width, height, background, shapes })
}

/// Width of the outline that closes the seams between neighbouring regions, in pixels.
const SEAM_WIDTH: f64 = 1.0;

/// Integer-grid contours to pixels.
fn to_pixels(shapes: &[Vec<Vec<IntPoint<i32>>>]) -> Vec<Vec<DVec2>> {
    shapes
        .iter()
        .flatten()
        .map(|c| c.iter().map(|p| DVec2::new(f64::from(p.x), f64::from(p.y)) / GRID).collect())
        .collect()
}

/// The regions as shapes: the opaque groups in submission order as one
/// [`Shape::Surfaces`], then translucent ones farthest first (by the mean depth
/// of their faces) as fills.
fn ordered_fills(faces: &faces::Faces, regions: Vec<Region>) -> Vec<Shape> {
    let mut depth = vec![(0.0, 0u32); faces.groups.len()];
    for face in &faces.faces {
        let entry = &mut depth[face.group as usize];
        *entry = (entry.0 + face.mean_depth, entry.1 + 1);
    }
    let mean = |group: u32| {
        let (sum, count) = depth[group as usize];
        sum / f64::from(count.max(1))
    };
    let (opaque, mut translucent): (Vec<Region>, Vec<Region>) =
        regions.into_iter().partition(|r| faces.groups[r.group as usize].alpha == 255);
    translucent.sort_by(|a, b| mean(b.group).total_cmp(&mean(a.group)));
    let paint_of = |region: &Region| {
        let paint = faces.groups[region.group as usize];
        Paint { rgb: paint.rgb, alpha: paint.alpha }
    };
    let mut shapes = Vec::new();
    if !opaque.is_empty() {
        let silhouette = visibility::union(opaque.iter().flat_map(|r| r.shapes.iter().flatten()));
        let silhouette = seams::Silhouette::new(&silhouette);
        let regions = opaque
            .par_iter()
            .map(|r| figure::Region {
                paint: paint_of(r),
                contours: to_pixels(&r.shapes),
                seams: silhouette.seam_band(&r.shapes, SEAM_WIDTH),
            })
            .collect();
        shapes.push(Shape::Surfaces { regions });
    }
    shapes.extend(
        translucent.iter().map(|r| Shape::Fill { paint: paint_of(r), contours: to_pixels(&r.shapes) }),
    );
    shapes
}
/// Refuses a scene with anything [`draw_scene`] would leave out.
fn refuse_unsupported(scene: &Scene) -> Result<(), VectorError> {
    let figure = scene.figure();
    let refused = [
        (!scene.texts().is_empty(), "text ([[label]], [[caption]], [legend], axis and arrow names)"),
        (!figure.overlays.is_empty(), "[[point]], [[arc]] and plane outlines"),
        (!figure.planes.is_empty(), "[[plane]]"),
        (!figure.ghosts.is_empty(), "[[ghost]]"),
        (
            scene.overlays().iter().any(|o| o.pattern != crate::overlay::LinePattern::Solid),
            "a dashed or dotted overlay (`dash`)",
        ),
        (scene.raster().is_some(), "[output] raster (painter panels)"),
    ];
    match refused.into_iter().find(|(used, _)| *used) {
        Some((_, what)) => Err(VectorError::Unsupported { what }),
        None => Ok(()),
    }
}

/// The figure of frame `index` of `scene` with the pipeline's `options`: its
/// surfaces, the wireframe `options` asks for, the wireframes of objects with
/// `wireframe = true`, and the scene's overlays, as [`Scene::render_with`] draws them.
///
/// # Errors
/// The scene's errors for a bad frame index, and those of [`draw`].
pub fn draw_scene(scene: &Scene, index: u32, options: &Options) -> Result<Figure, VectorError> {
    refuse_unsupported(scene)?;
    let frame = scene.frame(index).map_err(Box::new)?;
    let mut wireframes: Vec<Wireframe> = options.wireframe.iter().cloned().collect();
    let already = |i: &usize| options.wireframe.as_ref().is_some_and(|w| w.items.contains(i));
    let own: Vec<usize> = scene.wireframe_items().into_iter().filter(|i| !already(i)).collect();
    if !own.is_empty() {
        wireframes.push(Wireframe { items: own, style: Default::default() });
    }
    let world = scene.world_matrices(index).map_err(Box::new)?;
    let overlays = scene
        .overlays()
        .iter()
        .map(|o| (o.object.and_then(|i| world.get(i)).copied().unwrap_or(Mat4::IDENTITY), o.shape.clone()))
        .collect();
    draw(&Drawing { frame, surfaces: options.surfaces, wireframes, overlays })
}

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
//! 3. `seams.rs`: the opaque regions are drawn clipped to their union, each
//!    over a band in its color that reaches past every pixel its edges cross,
//!    so neighbours meet without seams and the outline is anti-aliased once.
//!    `backdrop.rs`: a translucent layer (an object's `opacity`, a plane, a
//!    ghost) is cut into its pieces over the flat-colored tiles already drawn,
//!    each filled opaque in the color of the PNG's linear-light blend.
//! 4. `lines.rs`, `strokes.rs`: wireframe edges and the scene overlays (axes,
//!    arrows, grids, paths) split where they pass behind a face: visible runs
//!    solid, hidden runs dashed or dropped, as the PNG overlays style them.
//! 5. `svg.rs`, `pdf.rs`: the [`Figure`] written out, byte-for-byte the same
//!    for the same input and any thread count.
//!
//! Gouraud and Phong shading become one flat fill per polygon, the lit color
//! at the face's centroid (what `--raster painter` shows); textures are not
//! used; a material's opacity `d` is not either (the z-buffer draws every face
//! opaque; a scene's translucent layers are blended, see `backdrop.rs`).
//! Frames with more than [`MAX_FACES`] faces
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

mod backdrop;
mod bins;
mod convex;
mod error;
mod faces;
mod figure;
mod lines;
pub mod pdf;
mod pdf_font;
mod seams;
mod strokes;
pub mod svg;
mod text;
mod visibility;

pub use error::VectorError;
pub use faces::MAX_FACES;
pub use figure::{Cap, Contour, Figure, FontGlyph, Paint, Region as SurfaceRegion, Segment, Shape};

use glam::{DVec2, Mat4};
use i_overlay::i_float::int::point::IntPoint;
use rayon::prelude::*;

use crate::overlay::{LinePattern, WireframeStyle};
use crate::passes::{Options, Surfaces, Wireframe};
use crate::raster::translucent::TranslucentItem;
use crate::raster::{Background, DrawItem, Frame};
use crate::scene::Scene;
use crate::scene::figure::{FigureShape, GHOST_EDGES, GhostLook};
use crate::scene::figure_render;
use crate::scene::figure_style::{styled, styled_figure_overlays, styled_overlays};
use crate::scene::overlays::OverlayShape;
use crate::scene::render::{legible_background, legible_labels, text_halo, text_ink};
use crate::scene::texts::TextTarget;
use backdrop::{Backdrop, Piece};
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
    let mut canvas = Canvas::new(frame)?;
    if drawing.surfaces == Surfaces::Shown {
        canvas.surfaces();
    }
    for wireframe in &drawing.wireframes {
        for item in wireframe.items.iter().filter_map(|&i| frame.items.get(i)) {
            canvas.wireframe(item, &wireframe.style, LinePattern::Solid)?;
        }
    }
    for (model, shape) in &drawing.overlays {
        canvas.overlay(*model, shape)?;
    }
    Ok(canvas.finish())
}

/// A figure being drawn over one frame's opaque faces, which hide what is behind them.
struct Canvas<'f> {
    frame: &'f Frame<'f>,
    faces: faces::Faces,
    bins: Bins,
    shapes: Vec<Shape>,
    /// What the translucent layers are laid over, once the surfaces are drawn.
    backdrop: Option<Backdrop>,
}

impl<'f> Canvas<'f> {
    /// The faces of `frame`'s items, binned; nothing drawn yet.
    fn new(frame: &'f Frame<'f>) -> Result<Self, VectorError> {
        let faces = faces::collect(frame)?;
        let bins = Bins::new(&faces.faces, frame.settings.width, frame.settings.height);
        Ok(Self { frame, faces, bins, shapes: Vec::new(), backdrop: None })
    }

    fn size(&self) -> (u32, u32) {
        (self.frame.settings.width, self.frame.settings.height)
    }

    fn view_projection(&self) -> Mat4 {
        self.frame.projection * self.frame.view
    }

    /// The visible surfaces as fills.
    fn surfaces(&mut self) {
        let regions = visibility::visible_regions(&self.faces, &self.bins, |_| true);
        let opaque = regions.iter().map(|r| (paint_of(&self.faces, r), &r.shapes));
        self.backdrop = Some(Backdrop::new(self.size(), background_paint(self.frame), opaque));
        let pieces = regions.into_iter().map(|r| (paint_of(&self.faces, &r), r.shapes)).collect();
        self.shapes.extend(surfaces_shape(pieces));
    }

    /// A translucent surface over what is drawn: its own visible part (it
    /// hides its own back parts and the opaque faces hide it), cut into the
    /// pieces over each flat-colored tile of the backdrop, each filled opaque
    /// in the color the PNG's linear-light blend gives there ([`backdrop`]).
    fn layer(&mut self, layer: &TranslucentItem) -> Result<(), VectorError> {
        let opacity = layer.opacity.clamp(0.0, 1.0);
        if opacity == 0.0 {
            return Ok(());
        }
        let mut items = self.frame.items.clone();
        items.push(layer.item.clone());
        let own = items.len() - 1;
        let with_layer = Frame { items, ..self.frame.clone() };
        let faces = faces::collect(&with_layer)?;
        let bins = Bins::new(&faces.faces, self.size().0, self.size().1);
        let regions = visibility::visible_regions(&faces, &bins, |g| faces.groups[g as usize].item == own);
        let regions: Vec<Piece> = regions.into_iter().map(|r| (paint_of(&faces, &r), r.shapes)).collect();
        let (size, background) = (self.size(), background_paint(self.frame));
        let backdrop =
            self.backdrop.get_or_insert_with(|| Backdrop::new(size, background, std::iter::empty()));
        let (opaque, clear): (Vec<Piece>, Vec<Piece>) =
            backdrop.cover(&regions, opacity).into_iter().partition(|(paint, _)| paint.alpha == 255);
        self.shapes.extend(surfaces_shape(opaque));
        // Over a transparent page: the layer's color at its opacity, exact over nothing.
        let clear =
            clear.into_iter().map(|(paint, shapes)| Shape::Fill { paint, contours: to_pixels(&shapes) });
        self.shapes.extend(clear);
        Ok(())
    }

    /// The wireframe of `item` in `style`, its visible part in `pattern`.
    fn wireframe(
        &mut self,
        item: &DrawItem,
        style: &crate::overlay::WireframeStyle,
        pattern: LinePattern,
    ) -> Result<(), VectorError> {
        let (width, height) = self.size();
        let projector = crate::overlay::Projector::new(self.view_projection() * item.model, width, height)?;
        let occluders = Occluders { faces: &self.faces.faces, bins: &self.bins };
        strokes::wireframe(occluders, item.mesh, &projector, style, pattern, &mut self.shapes)?;
        Ok(())
    }

    /// A scene overlay placed by `model`.
    fn overlay(&mut self, model: Mat4, shape: &OverlayShape) -> Result<(), VectorError> {
        let occluders = Occluders { faces: &self.faces.faces, bins: &self.bins };
        let to_clip = self.view_projection() * model;
        strokes::overlay(occluders, shape, to_clip, self.size(), &mut self.shapes)?;
        Ok(())
    }

    /// A figure line drawing (dot, arc, plane outline) placed by `model`.
    fn figure_shape(&mut self, model: Mat4, shape: &FigureShape) -> Result<(), VectorError> {
        let occluders = Occluders { faces: &self.faces.faces, bins: &self.bins };
        let to_clip = self.view_projection() * model;
        strokes::figure_shape(occluders, shape, to_clip, self.size(), &mut self.shapes)?;
        Ok(())
    }

    /// The figure, over the frame's background.
    fn finish(self) -> Figure {
        let (width, height) = self.size();
        Figure { width, height, background: background_paint(self.frame), shapes: self.shapes }
    }
}

/// The page's paint under everything; `None` for a transparent figure.
fn background_paint(frame: &Frame) -> Option<Paint> {
    match frame.settings.background {
        Background::Transparent => None,
        Background::Color(color) => Some(Paint::from_linear(color)).filter(|p| p.alpha > 0),
    }
}

/// Integer-grid contours to pixels.
fn to_pixels(shapes: &[Vec<Vec<IntPoint<i32>>>]) -> Vec<Vec<DVec2>> {
    shapes
        .iter()
        .flatten()
        .map(|c| c.iter().map(|p| DVec2::new(f64::from(p.x), f64::from(p.y)) / GRID).collect())
        .collect()
}

/// The paint of a region's group.
fn paint_of(faces: &faces::Faces, region: &Region) -> Paint {
    Paint { rgb: faces.groups[region.group as usize].rgb, alpha: 255 }
}

/// Opaque regions that do not overlap as one [`Shape::Surfaces`], each with
/// its band, clipped to their union; `None` when there are none.
fn surfaces_shape(regions: Vec<Piece>) -> Option<Shape> {
    if regions.is_empty() {
        return None;
    }
    let outline = visibility::union(regions.iter().flat_map(|(_, shapes)| shapes.iter().flatten()));
    let silhouette = seams::Silhouette::new(&outline);
    let regions = regions
        .par_iter()
        .map(|(paint, shapes)| figure::Region {
            paint: *paint,
            contours: to_pixels(shapes),
            seams: silhouette.seam_band(shapes),
        })
        .collect();
    Some(Shape::Surfaces { regions, outline: to_pixels(&outline) })
}

/// Refuses a scene the vector writer cannot draw: `[output] raster` panels
/// (several algorithms side by side are a comparison of pixels).
fn refuse_unsupported(scene: &Scene) -> Result<(), VectorError> {
    if scene.raster().is_some() {
        return Err(VectorError::Unsupported {
            what: "`[output] raster` (panels drawn by the painter's algorithm and the z-buffer side by side)",
        });
    }
    Ok(())
}

/// The figure of frame `index` of `scene` with the passes' `options`, in
/// the order [`Scene::render_with`] draws: the opaque surfaces, the translucent
/// layers (objects with an opacity, `[[plane]]`s, translucent ghosts) far to
/// near, the wireframe `options` asks for and those of objects with
/// `wireframe = true`, the overlays, dashed ghosts, dots, arcs and plane
/// outlines, then the text; line widths and colors as the figure's scale and theme set them.
///
/// # Errors
/// [`VectorError::Unsupported`] for `[output] raster` panels; the scene's
/// errors for a bad frame index; those of [`draw`]; the text's.
pub fn draw_scene(scene: &Scene, index: u32, options: &Options) -> Result<Figure, VectorError> {
    refuse_unsupported(scene)?;
    let full = scene.frame(index).map_err(Box::new)?;
    let world = scene.world_matrices(index).map_err(Box::new)?;
    let (opaque, layers) = figure_render::split_layers(scene, &full, &world).map_err(Box::new)?;
    let frame = Frame { items: opaque, ..full.clone() };
    let mut canvas = Canvas::new(&frame)?;
    if options.surfaces == Surfaces::Shown {
        canvas.surfaces();
        for i in crate::raster::translucent::back_to_front(&frame, &layers) {
            canvas.layer(&layers[i])?;
        }
    }
    // The PNG's size rule: in a figure, lines in points of the image height.
    let scale = scene.figure().line_scale(frame.settings.height);
    let theme = scene.figure().theme;
    if let Some(wireframe) = &options.wireframe {
        for item in wireframe.items.iter().filter_map(|&i| full.items.get(i)) {
            canvas.wireframe(item, &wireframe.style, LinePattern::Solid)?;
        }
    }
    let mut own = WireframeStyle::default();
    own.line.width *= scale;
    let already = |i: &usize| options.wireframe.as_ref().is_some_and(|w| w.items.contains(i));
    for i in scene.wireframe_items().into_iter().filter(|i| !already(i)) {
        if let Some(item) = full.items.get(i) {
            canvas.wireframe(item, &own, LinePattern::Solid)?;
        }
    }
    let place = |object: Option<usize>| object.and_then(|i| world.get(i)).copied().unwrap_or(Mat4::IDENTITY);
    for overlay in styled_overlays(scene.overlays(), scale, theme) {
        canvas.overlay(place(overlay.object), &overlay.shape)?;
    }
    dashed_ghosts(scene, &world, scale, &mut canvas)?;
    for overlay in styled_figure_overlays(&scene.figure().overlays, scale, theme) {
        canvas.figure_shape(place(overlay.object), &overlay.shape)?;
    }
    if !scene.texts().is_empty() {
        let (width, height) = canvas.size();
        let target = TextTarget {
            scale: scene.figure().pixels_per_point(height),
            depth: None,
            default_color: text_ink(scene),
            halo_color: text_halo(scene),
            frame: index,
            legible_on: legible_background(scene),
            legible_labels: legible_labels(scene),
        };
        let occluders = Occluders { faces: &canvas.faces.faces, bins: &canvas.bins };
        let view_projection = canvas.view_projection();
        text::texts(
            scene.texts(),
            &world,
            view_projection,
            &target,
            (width, height),
            occluders,
            &mut canvas.shapes,
        )?;
    }
    Ok(canvas.finish())
}

/// The outlines of the dashed ghosts, as the PNG's figure lines draw them first.
fn dashed_ghosts(scene: &Scene, world: &[Mat4], scale: f32, canvas: &mut Canvas) -> Result<(), VectorError> {
    for ghost in &scene.figure().ghosts {
        let GhostLook::Dashed(line) = ghost.look else { continue };
        let object = scene.objects().get(ghost.object);
        let Some(mesh) = object.and_then(|o| o.mesh).and_then(|m| scene.meshes().get(m)) else { continue };
        let model = figure_render::ghost_model(scene, ghost, world).map_err(Box::new)?;
        let line = styled(&line, scale, scene.figure().theme);
        let item = DrawItem { mesh, model, shading: crate::raster::Shading::Unlit, color: None };
        canvas.wireframe(&item, &WireframeStyle { line, edges: GHOST_EDGES }, LinePattern::Dashed)?;
    }
    Ok(())
}

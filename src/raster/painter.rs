//! The painter's algorithm (`--raster painter`): triangles sorted back to front
//! and filled as anti-aliased tiny-skia paths, one flat color each.
//!
//! It exists for two reasons: flat-shaded low-poly slide figures get smooth,
//! analytically anti-aliased edges without supersampling, and a slide can show
//! *why* the z-buffer exists. Sorting whole triangles by one depth cannot be
//! right when triangles intersect or overlap cyclically: one of them is simply
//! painted over the other. The default renderer stays [`super::render`].
//!
//! Per triangle, in this order:
//! 1. object → world (`model`), world → clip (`projection · view`);
//! 2. facing from the sign of `det[xyw]` of the three clip corners (the screen
//!    winding, but defined even when a corner is behind the eye), flipped for a
//!    mirroring model as the z-buffer does; culled as [`Settings::cull`](super::Settings::cull) says;
//! 3. clipped in clip space against `w > 0`, the near and far planes and the
//!    guard band (the z-buffer's clipper), so nothing is divided by `w ≤ 0`;
//! 4. one flat color: the z-buffer's flat shading (ambient·Ka + Lambert +
//!    Blinn-Phong specular with the world-space face normal at the centroid,
//!    two-sided), for every lit mode; `Unlit` is the diffuse color, `Normals`
//!    the face normal. The diffuse color is the draw item's `color`, else the
//!    part's material `Kd`, else the mean of the three vertex colors (linear), else
//!    the default material's. Textures and vertex normals are not used.
//!
//! Then all triangles are sorted by **mean view depth**, the mean of the
//! three corners' view-space z, farthest first, with a stable sort: ties keep
//! submission order (items in order, triangles in index order). Each is filled
//! with tiny-skia's anti-aliased, non-zero fill over the frame's background.
//!
//! Seams: two anti-aliased fills meeting at an edge each cover an edge pixel
//! partly, and blending one after the other lets the background show through
//! (a quarter of it where both cover half). So every edge a triangle shares
//! with another drawn triangle of the same item facing the same way (matched
//! by position, so split OBJ vertices count) is also stroked, 1 px wide in the
//! triangle's color, right after its fill. Outline and silhouette edges are
//! not stroked and keep their exact anti-aliased coverage; a shared edge moves
//! by up to half a pixel towards the triangle painted first.
//!
//! Known limits, by design: intersecting or cyclically overlapping triangles
//! come out wrong (that is the point of the slide); textures, vertex normals
//! and material opacity are not used; `settings.ssaa` is ignored (the edges are
//! anti-aliased analytically); there is no depth buffer to return.

use glam::{Vec2, Vec3, Vec4};
use tiny_skia::{FillRule, LineCap, Paint, PathBuilder, Pixmap, PremultipliedColorU8, Stroke, Transform};

use super::clip::{Outcode, clip_triangle, outcode};
use super::lights::{LightSet, Reflectance, Viewer};
use super::viewport::{MAX_SIDE, Viewport};
use super::{Background, DrawItem, Frame, RenderError, Shading};
use crate::color::linear_to_srgb8;
use crate::mesh::{Material, Mesh};

/// Most corners of a clipped triangle: 3, plus one per clip plane.
const MAX_CORNERS: usize = super::clip::MAX_POLYGON;

/// Marks a polygon edge that lies on no triangle edge (it was made by clipping).
const NO_EDGE: u8 = 3;

/// Width of the stroke that closes shared edges, in pixels.
const SEAM_STROKE_WIDTH: f32 = 1.0;

/// One triangle ready to be filled.
#[derive(Debug, Clone, Copy)]
struct Fill {
    /// Mean view-space z of the three corners; more negative is farther.
    view_depth: f32,
    /// Opaque sRGB color.
    color: [u8; 3],
    /// Screen-space corners of the clipped polygon; the first `len` are meaningful.
    corners: [Vec2; MAX_CORNERS],
    /// For polygon edge `i` (corner `i` → `i + 1`), the triangle edge it lies on
    /// (`k`: corner `k` → `k + 1`), or [`NO_EDGE`].
    on_edge: [u8; MAX_CORNERS],
    len: usize,
    /// Bit `k`: triangle edge `k` is shared with another drawn triangle (stroke it).
    shared: u8,
}

/// A triangle edge by its two object-space end positions (bit patterns, ordered),
/// and which way its triangle faces.
type EdgeKey = (bool, [u32; 3], [u32; 3]);

/// One drawn triangle's edge: its key, the fill it belongs to, and which edge of it.
type HalfEdge = (EdgeKey, u32, u8);

/// Renders `frame` with the painter's algorithm into a new pixmap.
///
/// # Errors
/// [`RenderError::BadSize`] for a side of 0 or above 16384. Triangles with non-finite
/// coordinates are dropped.
///
/// ```
/// use gimbal::light::Lighting;
/// use gimbal::mesh::{Mesh, MeshData};
/// use gimbal::raster::painter::render_painter;
/// use gimbal::raster::{DrawItem, Frame, Settings, Shading};
/// use glam::{Mat4, Vec3};
///
/// // A white triangle over the lower-left half of an 8×8 image, orthographic.
/// let mesh = Mesh::new(MeshData {
///     positions: vec![Vec3::new(-1.0, -1.0, -1.0), Vec3::new(1.0, -1.0, -1.0), Vec3::new(-1.0, 1.0, -1.0)],
///     normals: vec![Vec3::Z; 3],
///     indices: vec![0, 1, 2],
///     ..MeshData::default()
/// }).unwrap();
/// let frame = Frame {
///     items: vec![DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading: Shading::Unlit, color: Some(Vec3::ONE) }],
///     view: Mat4::IDENTITY,
///     projection: glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, 0.0, 2.0),
///     lighting: Lighting::default(),
///     settings: Settings { width: 8, height: 8, ..Settings::default() },
/// };
/// let image = render_painter(&frame).unwrap();
/// assert_eq!(image.pixel(1, 6).unwrap().alpha(), 255); // lower left: inside
/// assert_eq!(image.pixel(6, 1).unwrap().alpha(), 0); // upper right: background
/// // The hypotenuse runs through the centres of the pixels (i, i): about half covered.
/// let edge = image.pixel(3, 3).unwrap().alpha();
/// assert!(edge > 64 && edge < 192, "anti-aliased edge: {edge}");
/// ```
pub fn render_painter(frame: &Frame) -> Result<Pixmap, RenderError> {
    let (width, height) = (frame.settings.width, frame.settings.height);
    let viewport = Viewport::new(width, height)?;
    let mut pixmap =
        Pixmap::new(width, height).ok_or(RenderError::BadSize { width, height, max: MAX_SIDE })?;
    fill_background(&mut pixmap, frame.settings.background);
    let lights = LightSet::new(&frame.lighting, Viewer::of_camera(frame.view, frame.projection));
    // At most one fill per triangle: reserved once, so the per-triangle loop never reallocates.
    let mut fills = Vec::with_capacity(frame.items.iter().map(|item| item.mesh.triangle_count()).sum());
    let mut half_edges = Vec::new();
    for item in &frame.items {
        let first_fill = fills.len();
        half_edges.clear();
        collect_item(frame, item, &viewport, &lights, &mut fills, &mut half_edges);
        mark_shared_edges(&mut fills[first_fill..], &mut half_edges, first_fill);
    }
    // Farthest first; `sort_by` is stable, so equal depths keep submission order.
    fills.sort_by(|a, b| a.view_depth.total_cmp(&b.view_depth));
    paint(&mut pixmap, &fills);
    Ok(pixmap)
}

/// Fills every pixel with the background, encoded as the z-buffer's resolve does.
fn fill_background(pixmap: &mut Pixmap, background: Background) {
    let pixel = match background {
        Background::Transparent => PremultipliedColorU8::TRANSPARENT,
        Background::Color(color) => super::resolve::encode_pixel(super::resolve::premultiplied(color)),
    };
    pixmap.pixels_mut().fill(pixel);
}

/// The material of each triangle: its part's, else the default one.
pub(crate) fn part_materials(mesh: &Mesh) -> impl Iterator<Item = Option<&Material>> {
    let mut parts = mesh.parts().iter().peekable();
    (0..mesh.triangle_count() as u32).map(move |triangle| {
        // Parts are in order: skip those that end at or before this triangle.
        while parts.next_if(|p| p.first_triangle.saturating_add(p.triangle_count) <= triangle).is_some() {}
        let part = parts.peek().filter(|p| p.first_triangle <= triangle)?;
        part.material.and_then(|m| mesh.materials().get(m))
    })
}

/// Transforms, culls, clips and shades the triangles of one item into `fills`,
/// and records each drawn triangle's edges in `half_edges`.
fn collect_item(
    frame: &Frame,
    item: &DrawItem,
    viewport: &Viewport,
    lights: &LightSet,
    fills: &mut Vec<Fill>,
    half_edges: &mut Vec<HalfEdge>,
) {
    let mesh = item.mesh;
    let model_view = frame.view * item.model;
    let model_view_projection = frame.projection * model_view;
    let mirrored = glam::Mat3::from_mat4(item.model).determinant() < 0.0;
    let default_material = Material::default();
    let guard = viewport.guard_band();
    for (corners, material) in mesh.indices().chunks_exact(3).zip(part_materials(mesh)) {
        // Invariant (validated): every index is < positions.len().
        let object = [0, 1, 2].map(|k| mesh.positions()[corners[k] as usize]);
        let clip = object.map(|p| model_view_projection * p.extend(1.0));
        let Some(front) = faces_viewer(clip, mirrored) else { continue };
        if frame.settings.cull.discards(front) {
            continue;
        }
        let Some((screen, on_edge, len)) = clip_to_screen(clip, viewport, guard) else { continue };
        let view_z = object.map(|p| model_view.transform_point3(p).z);
        let world = object.map(|p| item.model.project_point3(p));
        let diffuse = face_diffuse(item, material, corners, &default_material);
        let material = material.unwrap_or(&default_material);
        let color = face_color(item, material, diffuse, world, front, mirrored, lights);
        // `+ 0.0` makes −0.0 and 0.0 one key.
        let key = object.map(|p| p.to_array().map(|c| (c + 0.0).to_bits()));
        for k in 0..3 {
            let (a, b) = (key[k], key[(k + 1) % 3]);
            half_edges.push(((front, a.min(b), a.max(b)), fills.len() as u32, k as u8));
        }
        fills.push(Fill {
            view_depth: (view_z[0] + view_z[1] + view_z[2]) / 3.0,
            color: color.to_array().map(linear_to_srgb8),
            corners: screen,
            on_edge,
            len,
            shared: 0,
        });
    }
}

/// Sets `shared` on the fills (`fills[i]` is fill `first + i`) whose edges appear
/// in `half_edges` more than once.
fn mark_shared_edges(fills: &mut [Fill], half_edges: &mut [HalfEdge], first: usize) {
    half_edges.sort_unstable_by_key(|&(key, _, _)| key);
    for group in half_edges.chunk_by(|x, y| x.0 == y.0) {
        if group.len() < 2 {
            continue;
        }
        for &(_, fill, k) in group {
            // Invariant: `fill` indexes a fill of this item, pushed with its half-edges.
            fills[fill as usize - first].shared |= 1 << k;
        }
    }
}

/// Whether the triangle faces the viewer: `det[xyw]` of its clip corners is the
/// screen-space signed area times `w₀w₁w₂` (positive counter-clockwise, +y up),
/// i.e. which side of the triangle's plane the eye is on. `None` for an edge-on
/// (zero) or non-finite determinant: nothing to fill.
pub(crate) fn faces_viewer(clip: [Vec4; 3], mirrored: bool) -> Option<bool> {
    let [a, b, c] = clip.map(|c| Vec3::new(c.x, c.y, c.w));
    let det = a.dot(b.cross(c));
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    Some((det > 0.0) != mirrored)
}

/// The visible part of a triangle in pixel coordinates, clipped before the divide,
/// with the triangle edge each polygon edge lies on; `None` when nothing is left.
fn clip_to_screen(
    clip: [Vec4; 3],
    viewport: &Viewport,
    guard: (f32, f32),
) -> Option<([Vec2; MAX_CORNERS], [u8; MAX_CORNERS], usize)> {
    let codes = clip.map(|c| outcode(c, guard));
    if codes.iter().any(|c| c.is_non_finite()) {
        return None;
    }
    if !codes[0].intersection(codes[1]).intersection(codes[2]).is_empty() {
        return None; // wholly outside one plane
    }
    let mut screen = [Vec2::ZERO; MAX_CORNERS];
    let mut place = |i: usize, c: Vec4| {
        // Clipped (or inside) vertices have w > 0, so this divide is safe and `Some`.
        let point = viewport.clip_to_screen(c)?;
        screen[i] = Vec2::new(point.x, point.y);
        Some(())
    };
    let mut on_edge = [NO_EDGE; MAX_CORNERS];
    if codes.iter().all(|c| *c == Outcode::EMPTY) {
        for (i, &c) in clip.iter().enumerate() {
            place(i, c)?;
            on_edge[i] = i as u8;
        }
        return Some((screen, on_edge, 3));
    }
    let polygon = clip_triangle(clip, codes, guard);
    if polygon.len < 3 {
        return None;
    }
    let vertices = &polygon.vertices[..polygon.len];
    for (i, vertex) in vertices.iter().enumerate() {
        place(i, vertex.clip)?;
        // The polygon edge lies on triangle edge k (corners k, k + 1) when both ends
        // have no weight on the third corner; the clipper interpolates weights
        // along edges, so that weight is exactly 0 there.
        let next = vertices[(i + 1) % vertices.len()];
        let on = (0..3).find(|&k| vertex.weights[(k + 2) % 3] == 0.0 && next.weights[(k + 2) % 3] == 0.0);
        on_edge[i] = on.map_or(NO_EDGE, |k| k as u8);
    }
    Some((screen, on_edge, polygon.len))
}

/// A face's one diffuse color: the draw item's `color`, else its part's
/// material's `Kd`, else the mean of its vertex colors, else the default material's.
pub(crate) fn face_diffuse(
    item: &DrawItem,
    material: Option<&Material>,
    corners: &[u32],
    default: &Material,
) -> Vec3 {
    item.color
        .or_else(|| material.map(|m| m.diffuse))
        .unwrap_or_else(|| mean_vertex_color(item.mesh, corners).unwrap_or(default.diffuse))
}

/// The mean of a triangle's three vertex colors (linear), if the mesh has colors.
fn mean_vertex_color(mesh: &Mesh, corners: &[u32]) -> Option<Vec3> {
    let color = |k: usize| mesh.colors().get(corners[k] as usize).copied();
    Some((color(0)? + color(1)? + color(2)?) * (1.0 / 3.0))
}

/// The triangle's one color, linear RGB (see the module docs for the modes), with
/// `diffuse` the draw color, the material's `Kd` or the mean vertex color.
pub(crate) fn face_color(
    item: &DrawItem,
    material: &Material,
    diffuse: Vec3,
    world: [Vec3; 3],
    front: bool,
    mirrored: bool,
    lights: &LightSet,
) -> Vec3 {
    // The winding normal points outwards unless the model mirrors; lit modes are
    // two-sided, so a triangle seen from behind is lit on its back.
    let outward = (world[1] - world[0]).cross(world[2] - world[0]).normalize_or_zero()
        * if mirrored { -1.0 } else { 1.0 };
    match item.shading {
        Shading::Unlit => diffuse,
        Shading::Normals => (outward + Vec3::ONE) * 0.5,
        Shading::Flat | Shading::Gouraud | Shading::Phong => {
            let normal = if front { outward } else { -outward };
            let centroid = (world[0] + world[1] + world[2]) * (1.0 / 3.0);
            let reflectance = Reflectance { specular: material.specular, shininess: material.shininess };
            let terms = lights.terms(centroid, normal, &reflectance);
            lights.ambient * material.ambient + diffuse * terms.diffuse + terms.specular
        }
    }
}

/// Fills the sorted triangles in order, each followed by the stroke of its shared
/// edges, reusing two path allocations.
fn paint(pixmap: &mut Pixmap, fills: &[Fill]) {
    let mut paint = Paint { anti_alias: true, ..Paint::default() };
    // Butt caps: the stroke ends at the edge's corners, so it never pokes out of the outline.
    let seam = Stroke { width: SEAM_STROKE_WIDTH, line_cap: LineCap::Butt, ..Stroke::default() };
    let mut builder = PathBuilder::new();
    let mut seams = PathBuilder::new();
    for fill in fills {
        // Invariant: `len ≥ 3`, checked when the fill was made.
        let [first, rest @ ..] = &fill.corners[..fill.len] else { continue };
        builder.move_to(first.x, first.y);
        for corner in rest {
            builder.line_to(corner.x, corner.y);
        }
        builder.close();
        // `finish` refuses degenerate (e.g. zero-area) paths; the builder is then spent.
        let Some(path) = builder.finish() else {
            builder = PathBuilder::new();
            continue;
        };
        let [r, g, b] = fill.color;
        paint.set_color_rgba8(r, g, b, 255);
        pixmap.fill_path(&path, &paint, FillRule::Winding, Transform::identity(), None);
        builder = path.clear();
        if fill.shared == 0 {
            continue;
        }
        for i in 0..fill.len {
            let k = fill.on_edge[i];
            if k != NO_EDGE && fill.shared & (1 << k) != 0 {
                let (from, to) = (fill.corners[i], fill.corners[(i + 1) % fill.len]);
                seams.move_to(from.x, from.y);
                seams.line_to(to.x, to.y);
            }
        }
        // `None` when no edge qualified (all shared edges clipped away) or it has zero length.
        if let Some(path) = seams.finish() {
            pixmap.stroke_path(&path, &paint, &seam, Transform::identity(), None);
            seams = path.clear();
        } else {
            seams = PathBuilder::new();
        }
    }
}

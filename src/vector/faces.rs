//! The frame's triangles as screen-space faces: culled and clipped exactly as
//! the painter's algorithm and the z-buffer do, shaded with one color each,
//! cut to the image rectangle, with the plane of their NDC depth.
//!
//! Screen positions are the rasterizer's own f32 divide and viewport
//! ([`Viewport::clip_to_screen`]), widened to f64, so a vertex shared by two
//! triangles lands on the same point in both, and the figure's outline matches
//! the z-buffer's to the bit before snapping.

use std::collections::HashMap;

use glam::{DVec2, DVec3, Vec3, Vec4};

use super::convex::{ConvexPolygon, clip_to_rect};
use super::error::VectorError;
use crate::color::linear_to_srgb8;
use crate::mesh::Material;
use crate::raster::clip::{Outcode, clip_triangle, outcode};
use crate::raster::lights::{LightSet, Viewer};
use crate::raster::painter::{face_color, face_diffuse, faces_viewer, part_materials};
use crate::raster::{DrawItem, Frame, Viewport};

/// The most faces (after culling and clipping) a vector figure takes; larger
/// meshes are refused with a hint to render a PNG instead. Measured: the
/// Stanford bunny's 35,000 front faces take 21 s in a release build on a busy
/// two-core machine (about 0.6 ms a face), so 20,000 keeps a figure near 10 s
/// at worst; slide figures have hundreds of faces and take milliseconds.
pub const MAX_FACES: usize = 20_000;

/// Screen depth plane `z = a·x + b·y + c` (NDC depth over pixel coordinates).
///
/// A projective map keeps planes planar, so NDC depth is affine over a
/// triangle's screen image (the lecture's "Perspective projection": the
/// divide by w maps lines to lines and planes to planes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct DepthPlane {
    a: f64,
    b: f64,
    c: f64,
}

impl DepthPlane {
    /// The plane through three non-collinear screen points with depth; `None` when they are collinear.
    pub(crate) fn through(p: [DVec3; 3]) -> Option<Self> {
        let normal = (p[1] - p[0]).cross(p[2] - p[0]);
        if normal.z == 0.0 || !normal.is_finite() {
            return None;
        }
        // n · (q − p0) = 0 solved for z.
        let a = -normal.x / normal.z;
        let b = -normal.y / normal.z;
        let c = p[0].z - a * p[0].x - b * p[0].y;
        Some(Self { a, b, c })
    }

    /// Depth at a screen point.
    pub(crate) fn at(&self, point: DVec2) -> f64 {
        self.a * point.x + self.b * point.y + self.c
    }
}

/// One visible-candidate face.
#[derive(Debug, Clone)]
pub(crate) struct Face {
    /// Counter-clockwise (in screen coordinates, y down: positive signed area) convex outline, in pixels.
    pub polygon: ConvexPolygon,
    /// Its depth.
    pub depth: DepthPlane,
    /// The merge group: same draw item and same paint.
    pub group: u32,
    /// Submission order (items in order, triangles in index order): ties go to the earlier, as the z-buffer's `<` test.
    pub order: u32,
}

/// The paint of a merge group.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) struct GroupPaint {
    /// Index of the draw item.
    pub item: usize,
    /// sRGB color.
    pub rgb: [u8; 3],
}

/// The faces of a frame and the paints of their groups.
#[derive(Debug, Clone, Default)]
pub(crate) struct Faces {
    pub faces: Vec<Face>,
    pub groups: Vec<GroupPaint>,
    /// Each face's plane in the world, quantized ([`PlaneKey`]).
    planes: Vec<PlaneKey>,
}

/// A face's item and world plane, quantized to 1/10000 of the unit normal and
/// of a world unit of offset: coplanar faces of one item share it (a flat
/// quad's two triangles), whatever the rounding of their f32 normals.
type PlaneKey = (usize, [i64; 4]);

/// The plane key of a world-space triangle (`None` when it is degenerate).
fn plane_key(item: usize, world: [Vec3; 3]) -> Option<PlaneKey> {
    let [a, b, c] = world.map(|p| p.as_dvec3());
    let normal = (b - a).cross(c - a).try_normalize()?;
    let offset = normal.dot(a);
    let q = |v: f64| (v * 1e4).round() as i64;
    Some((item, [q(normal.x), q(normal.y), q(normal.z), q(offset)]))
}

/// Colors this close (per sRGB channel) on one plane are one color: flat
/// shading of coplanar triangles differs only by the rounding of their normals.
const SAME_PLANE_COLOR_STEP: u8 = 2;

/// Collects the faces of every item of `frame`.
///
/// # Errors
/// [`VectorError::TooManyFaces`] past [`MAX_FACES`] (checked as faces are made,
/// so a huge mesh is refused after one cheap pass), and the rasterizer's
/// errors for an invalid mesh or image size.
pub(crate) fn collect(frame: &Frame) -> Result<Faces, VectorError> {
    let viewport = Viewport::new(frame.settings.width, frame.settings.height)?;
    let lights = LightSet::new(&frame.lighting, Viewer::of_camera(frame.view, frame.projection));
    let mut faces = Faces::default();
    let mut group_index = HashMap::new();
    let rect = DVec2::new(f64::from(frame.settings.width), f64::from(frame.settings.height));
    let mut order = 0u32;
    for (index, item) in frame.items.iter().enumerate() {
        collect_item(frame, index, item, &viewport, &lights, rect, &mut order, &mut faces, &mut group_index)?;
    }
    merge_coplanar_groups(&mut faces);
    Ok(faces)
}

/// Joins the groups of faces that lie on one plane of one item with nearly
/// one color (into the earliest group, whose paint the merged group keeps),
/// so a flat face split into triangles becomes one polygon and shows no
/// internal edge. Groups are renumbered in order of first use.
fn merge_coplanar_groups(faces: &mut Faces) {
    let mut parent: Vec<u32> = (0..faces.groups.len() as u32).collect();
    fn root(parent: &mut [u32], mut g: u32) -> u32 {
        while parent[g as usize] != g {
            let up = parent[parent[g as usize] as usize];
            parent[g as usize] = up;
            g = up;
        }
        g
    }
    let mut first_on_plane: HashMap<PlaneKey, u32> = HashMap::new();
    for (face, key) in faces.faces.iter().zip(&faces.planes) {
        let first = *first_on_plane.entry(*key).or_insert(face.group);
        let (a, b) = (faces.groups[first as usize], faces.groups[face.group as usize]);
        let close = a.rgb.iter().zip(b.rgb).all(|(x, y)| x.abs_diff(y) <= SAME_PLANE_COLOR_STEP);
        if close {
            let (ra, rb) = (root(&mut parent, first), root(&mut parent, face.group));
            // The earlier group stays the root, so the merged paint is the first face's.
            parent[ra.max(rb) as usize] = ra.min(rb);
        }
    }
    let mut renumbered: HashMap<u32, u32> = HashMap::new();
    let mut groups = Vec::new();
    for face in &mut faces.faces {
        let r = root(&mut parent, face.group);
        let next = groups.len() as u32;
        let group = *renumbered.entry(r).or_insert(next);
        if group == next {
            groups.push(faces.groups[r as usize]);
        }
        face.group = group;
    }
    faces.groups = groups;
}

/// Culls, clips, shades and places one item's triangles.
#[allow(clippy::too_many_arguments)]
fn collect_item(
    frame: &Frame,
    index: usize,
    item: &DrawItem,
    viewport: &Viewport,
    lights: &LightSet,
    rect: DVec2,
    order: &mut u32,
    out: &mut Faces,
    group_index: &mut HashMap<GroupPaint, u32>,
) -> Result<(), VectorError> {
    let mesh = item.mesh;
    let model_view_projection = frame.projection * frame.view * item.model;
    let mirrored = glam::Mat3::from_mat4(item.model).determinant() < 0.0;
    let default_material = Material::default();
    let guard = viewport.guard_band();
    for (corners, material) in mesh.indices().chunks_exact(3).zip(part_materials(mesh)) {
        *order += 1;
        let object = [0, 1, 2].map(|k| mesh.positions()[corners[k] as usize]);
        let clip = object.map(|p| model_view_projection * p.extend(1.0));
        let Some(front) = faces_viewer(clip, mirrored) else { continue };
        if frame.settings.cull.discards(front) {
            continue;
        }
        let Some((polygon, depth)) = place(clip, viewport, guard, rect) else { continue };
        if out.faces.len() >= MAX_FACES {
            return Err(VectorError::TooManyFaces { max: MAX_FACES });
        }
        let diffuse = face_diffuse(item, material, corners, &default_material);
        let material = material.unwrap_or(&default_material);
        let world = object.map(|p| item.model.project_point3(p));
        let color: Vec3 = face_color(item, material, diffuse, world, front, mirrored, lights);
        // Opaque whatever the material's `d`, as the z-buffer draws it (docs/obj-support.md).
        let paint = GroupPaint { item: index, rgb: color.to_array().map(linear_to_srgb8) };
        let next = out.groups.len() as u32;
        let group = *group_index.entry(paint).or_insert(next);
        if group == next {
            out.groups.push(paint);
        }
        // A degenerate world triangle (it projected to some area, so this is rare) gets a plane of its own.
        let plane = plane_key(index, world).unwrap_or((index, [i64::MAX, i64::from(*order), 0, 0]));
        out.planes.push(plane);
        out.faces.push(Face { polygon, depth, group, order: *order });
    }
    Ok(())
}

/// The triangle's visible outline on the image (clipped in clip space, then to the
/// image rectangle) and its depth plane; `None` when nothing is left.
fn place(
    clip: [Vec4; 3],
    viewport: &Viewport,
    guard: (f32, f32),
    rect: DVec2,
) -> Option<(ConvexPolygon, DepthPlane)> {
    let codes = clip.map(|c| outcode(c, guard));
    if codes.iter().any(|c| c.is_non_finite()) {
        return None;
    }
    if !codes[0].intersection(codes[1]).intersection(codes[2]).is_empty() {
        return None;
    }
    let mut screen = Vec::with_capacity(super::convex::MAX_CORNERS);
    let mut push = |c: Vec4| -> Option<()> {
        let p = viewport.clip_to_screen(c)?;
        screen.push(DVec3::new(f64::from(p.x), f64::from(p.y), f64::from(p.depth)));
        Some(())
    };
    if codes.iter().all(|c| *c == Outcode::EMPTY) {
        for c in clip {
            push(c)?;
        }
    } else {
        let polygon = clip_triangle(clip, codes, guard);
        for vertex in &polygon.vertices[..polygon.len] {
            push(vertex.clip)?;
        }
    }
    if screen.len() < 3 {
        return None;
    }
    let depth = best_plane(&screen)?;
    let outline = ConvexPolygon::from_points(screen.iter().map(|p| p.truncate()))?;
    let outline = clip_to_rect(&outline, rect)?;
    Some((outline, depth))
}

/// The depth plane through the first corner and the pair of others spanning the
/// largest area (the best-conditioned choice for a clipped polygon's corners).
fn best_plane(points: &[DVec3]) -> Option<DepthPlane> {
    let first = points[0];
    let mut best = (0.0, 1);
    for i in 1..points.len() - 1 {
        let area = (points[i] - first).truncate().perp_dot((points[i + 1] - first).truncate()).abs();
        if area > best.0 {
            best = (area, i);
        }
    }
    let i = best.1;
    DepthPlane::through([first, points[i], points[i + 1]])
}

//! Exact visible-surface determination in object precision.
//!
//! For a face T, the part hidden by another face S is convex: the overlap of
//! their screen outlines (two convex polygons), cut by the line where their
//! depth planes cross, keeping the side where S is nearer. Depth over the
//! screen is affine on each face ([`DepthPlane`]), so `z_T − z_S` is affine
//! too and "S is nearer" is a half-plane. Intersecting faces and cyclic
//! overlaps need nothing special: each face only ever asks which parts of it
//! others cover, and no depth order of whole faces is assumed (the painter's
//! algorithm's error).
//!
//! The visible part of T is its outline minus the union of those convex
//! pieces, a polygon boolean done by `i_overlay` on integer coordinates
//! (1/256 pixel, the rasterizer's subpixel grid), so a vertex shared by two
//! faces snaps to the same point in both and neighbours meet without cracks.
//!
//! Faces of one merge group (same item, same paint) do not hide each other:
//! a point is in the group's visible region exactly when some face of the
//! group covers it and no face of another group is in front of that face
//! there (the frontmost face at a point is in the group, or some other
//! group's face is in front of every group face covering it). The group's
//! visible pieces are then united into as few polygons as possible: the
//! three visible faces of a flat-shaded cube are three paths.
//!
//! Coplanar overlapping faces of different groups (z-fighting) go to the
//! earlier one, as the z-buffer's strict `<` depth test does.

use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay::{Overlay, ShapeType};
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::i_float::int::point::IntPoint;
use i_overlay::i_shape::int::shape::{IntContour, IntShapes};
use rayon::prelude::*;

use super::bins::Bins;
use super::convex::ConvexPolygon;
use super::faces::{Face, Faces};

/// Subpixel steps per pixel of the integer grid the booleans run on.
pub(crate) const GRID: f64 = 256.0;

/// Depth planes closer than this (NDC depth) over a whole overlap are one plane.
/// f32 clip coordinates carry about 1e-7 of relative error.
const COPLANAR_DEPTH: f64 = 1e-6;

/// Hidden pieces smaller than this (square pixels) are noise from shared edges.
const MIN_PIECE_AREA: f64 = 1e-6;

/// Visible parts narrower than this on average (grid units: twice the area
/// over the perimeter) are cracks, not surface. Two faces in front that share
/// an edge hide a face behind with two pieces whose common edge is cut from
/// the face's outline in each and snapped to the grid apart, up to a unit and
/// a half from each other; the crack between them was kept as a visible
/// sliver of the face behind, widened by its seam band into a dark hairline
/// (a torus seen through its hole was crossed by them: its SVG was 1.14 MB, of
/// which 0.7 MB slivers).
const MIN_WIDTH: i64 = 2;

/// The visible region of one merge group.
#[derive(Debug, Clone)]
pub(crate) struct Region {
    /// Index into [`Faces::groups`].
    pub group: u32,
    /// Shapes on the integer grid, outlines counter-clockwise, holes clockwise.
    pub shapes: IntShapes<i32>,
}

/// A pixel point on the integer grid.
pub(crate) fn to_grid(p: glam::DVec2) -> IntPoint<i32> {
    IntPoint::new((p.x * GRID).round() as i32, (p.y * GRID).round() as i32)
}

/// The part of `face` that `other` hides, if any.
fn hidden_part(face: &Face, other: &Face) -> Option<ConvexPolygon> {
    let overlap = face.polygon.intersect(&other.polygon)?;
    if overlap.area() < MIN_PIECE_AREA {
        return None;
    }
    // Positive where `other` is nearer (smaller NDC depth).
    let nearer_by = |p| face.depth.at(p) - other.depth.at(p);
    let largest = overlap.corners().iter().map(|&p| nearer_by(p).abs()).fold(0.0, f64::max);
    if largest <= COPLANAR_DEPTH {
        return (other.order < face.order).then_some(overlap);
    }
    overlap.clip_by(nearer_by).filter(|piece| piece.area() >= MIN_PIECE_AREA)
}

/// The integer contour of a convex polygon (counter-clockwise on the grid).
fn contour(polygon: &ConvexPolygon) -> IntContour<i32> {
    let mut points: IntContour<i32> = polygon.corners().iter().map(|&p| to_grid(p)).collect();
    points.dedup();
    points
}

/// The visible part of face `index` as contours (outlines and holes).
fn visible_part(faces: &[Face], bins: &Bins, index: usize, near: &mut Vec<u32>) -> Vec<IntContour<i32>> {
    let face = &faces[index];
    let (lo, hi) = face.polygon.bounds();
    bins.near(lo, hi, near);
    let mut pieces = Vec::new();
    for &other_index in near.iter() {
        let other = &faces[other_index as usize];
        if other_index as usize == index || other.group == face.group {
            continue;
        }
        let (other_lo, other_hi) = other.polygon.bounds();
        if other_lo.cmpgt(hi).any() || other_hi.cmplt(lo).any() {
            continue;
        }
        if let Some(piece) = hidden_part(face, other) {
            pieces.push(contour(&piece));
        }
    }
    let outline = contour(&face.polygon);
    if pieces.is_empty() {
        return vec![outline];
    }
    let mut overlay = Overlay::new(4 * (pieces.len() + 1));
    overlay.add_contour(&outline, ShapeType::Subject);
    overlay.add_source(&pieces, ShapeType::Clip);
    let visible = overlay.overlay(OverlayRule::Difference, FillRule::NonZero);
    visible.into_iter().filter(|shape| !is_crack(&shape[0])).flatten().collect()
}

/// Whether an outline is thinner than [`MIN_WIDTH`] on average.
fn is_crack(outline: &IntContour<i32>) -> bool {
    let n = outline.len();
    let (mut doubled_area, mut perimeter) = (0i64, 0.0f64);
    for i in 0..n {
        let (a, b) = (outline[i], outline[(i + 1) % n]);
        let (ax, ay, bx, by) = (i64::from(a.x), i64::from(a.y), i64::from(b.x), i64::from(b.y));
        doubled_area += ax * by - bx * ay;
        perimeter += (((bx - ax).pow(2) + (by - ay).pow(2)) as f64).sqrt();
    }
    // Mean width 2A / P, compared without a division.
    (doubled_area.unsigned_abs() as f64) < MIN_WIDTH as f64 * perimeter
}

/// The union of closed contours (outlines counter-clockwise, holes clockwise).
pub(crate) fn union<'a>(contours: impl Iterator<Item = &'a IntContour<i32>>) -> IntShapes<i32> {
    let contours: Vec<IntContour<i32>> = contours.cloned().collect();
    let capacity = contours.iter().map(Vec::len).sum();
    let mut overlay = Overlay::new(capacity);
    overlay.add_source(&contours, ShapeType::Subject);
    overlay.overlay(OverlayRule::Subject, FillRule::NonZero)
}

/// The visible region of every group that shows and that `wanted` picks, in group order.
pub(crate) fn visible_regions(
    faces: &Faces,
    bins: &Bins,
    wanted: impl Fn(u32) -> bool + Sync,
) -> Vec<Region> {
    let parts: Vec<Vec<IntContour<i32>>> = (0..faces.faces.len())
        .into_par_iter()
        .map_init(Vec::new, |near, index| {
            if wanted(faces.faces[index].group) {
                visible_part(&faces.faces, bins, index, near)
            } else {
                Vec::new()
            }
        })
        .collect();
    let mut by_group: Vec<Vec<IntContour<i32>>> = vec![Vec::new(); faces.groups.len()];
    for (face, part) in faces.faces.iter().zip(parts) {
        by_group[face.group as usize].extend(part);
    }
    by_group
        .into_par_iter()
        .enumerate()
        .filter(|(_, contours)| !contours.is_empty())
        .map(|(group, contours)| Region { group: group as u32, shapes: union(contours.iter()) })
        .filter(|region| !region.shapes.is_empty())
        .collect()
}

#[cfg(test)]
mod tests {
    use glam::DVec2;

    use super::*;
    use crate::vector::faces::DepthPlane;

    fn face(corners: [DVec2; 3], depth: f64, group: u32, order: u32) -> Face {
        let depth = DepthPlane::through(corners.map(|p| p.extend(depth))).unwrap();
        Face { polygon: ConvexPolygon::from_points(corners).unwrap(), depth, group, order }
    }

    /// A face behind two faces in front that share an edge and together cover
    /// it shows nothing: the two hidden pieces' common edge, cut from the
    /// face's outline in each and snapped apart, leaves no visible crack.
    #[test]
    fn a_face_covered_by_two_faces_sharing_an_edge_is_hidden_whole() {
        let mut random = crate::test_random::Random(0x9E37_79B9_7F4A_7C15);
        let mut next = move || random.double(0.0, 1.0);
        let mut cracked = 0;
        for _ in 0..2000 {
            // A quad around the triangle, split along a random diagonal-ish chord.
            let jitter = |next: &mut dyn FnMut() -> f64| DVec2::new(next() * 7.0, next() * 7.0);
            let quad = [
                DVec2::new(-20.0, -20.0) - jitter(&mut next),
                DVec2::new(140.0, -20.0) + DVec2::new(jitter(&mut next).x, -jitter(&mut next).y),
                DVec2::new(140.0, 140.0) + jitter(&mut next),
                DVec2::new(-20.0, 140.0) + DVec2::new(-jitter(&mut next).x, jitter(&mut next).y),
            ];
            let behind = [
                DVec2::new(10.0, 10.0) + jitter(&mut next),
                DVec2::new(110.0, 20.0) + jitter(&mut next),
                DVec2::new(30.0, 110.0) + jitter(&mut next),
            ];
            let faces = vec![
                face(behind, 0.9, 0, 0),
                face([quad[0], quad[1], quad[2]], 0.1, 1, 1),
                face([quad[0], quad[2], quad[3]], 0.1, 2, 2),
            ];
            let bins = Bins::new(&faces, 200, 200);
            let visible = visible_part(&faces, &bins, 0, &mut Vec::new());
            cracked += usize::from(!visible.is_empty());
        }
        assert_eq!(cracked, 0, "of 2000 covered faces, {cracked} showed a crack");
    }
}

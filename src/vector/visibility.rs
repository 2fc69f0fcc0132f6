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
    overlay.overlay(OverlayRule::Difference, FillRule::NonZero).into_iter().flatten().collect()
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

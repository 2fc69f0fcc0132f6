//! The bands drawn under a [`Shape::Surfaces`]' fills, from which parts of
//! the regions' outlines are interior (shared with another region) and which
//! lie on the silhouette.
//!
//! Two anti-aliased fills that meet at an edge each cover the edge pixel
//! partly, and the background shows through both: a hairline seam, and at
//! the silhouette a dent in its coverage (conflation). A band along the
//! interior edges, filled in the region's color *under* the fills, closes the
//! seam: each fill then blends over a neighbour's color instead of the
//! background. Along the silhouette a region's band reaches a pixel and a half
//! outward (more than a pixel's diagonal), so the content under the
//! silhouette's clip is opaque over every pixel the outline crosses, in the
//! color of the region there; the clip alone then decides the coverage of
//! the outline, anti-aliased once.
//!
//! Everything runs on the integer grid: an outline edge is split at the ends
//! of the silhouette edges that lie along it (within two grid units, 1/128
//! pixel).
//!
//! [`Shape::Surfaces`]: super::figure::Shape::Surfaces

use std::collections::HashMap;

use glam::DVec2;
use i_overlay::i_float::int::point::IntPoint;
use i_overlay::i_shape::int::shape::{IntContour, IntShapes};

use super::visibility::{GRID, union};

/// Side of a bin of silhouette edges, in grid units (16 pixels).
const CELL: i64 = 16 * 256;

/// How far (grid units) a silhouette edge may lie from a region's edge and
/// still be on it: the boolean snaps the crossings it makes to the grid, so
/// the union can bend an edge by a unit where another region's corner lies on it.
const ON_LINE: f64 = 2.0;

/// Half the width of the band along an interior edge, in pixels: past every
/// pixel the edge crosses (a pixel's diagonal is √2), so the band covers each
/// whole and the two fills' anti-aliasing meets over an opaque color. A
/// narrower band covers the part of such a pixel near the edge only, and
/// leaves its coverage a few percent short (hierarchy's small Fs: IoU 0.998
/// at a one-pixel band, 0.999 as one path).
const SEAM_HALF_WIDTH: f64 = 1.5;

/// How far a region's band reaches either side of its edges on the
/// silhouette, in pixels: past every pixel the edge crosses (a pixel's
/// diagonal is √2), so the clip multiplies an opaque color there.
const OUTLINE_REACH: f64 = 1.5;

type Point = (i64, i64);

/// A straight piece of an edge, from one grid point to another.
type Run = (DVec2, DVec2);

fn point(p: &IntPoint<i32>) -> Point {
    (i64::from(p.x), i64::from(p.y))
}

/// The closed edges of some shapes.
fn edges(shapes: &IntShapes<i32>) -> impl Iterator<Item = (Point, Point)> + '_ {
    shapes.iter().flatten().flat_map(|contour| {
        (0..contour.len()).map(move |i| (point(&contour[i]), point(&contour[(i + 1) % contour.len()])))
    })
}

/// The closed edges of some contours.
fn contour_edges(contours: &[IntContour<i32>]) -> impl Iterator<Item = (Point, Point)> + '_ {
    contours.iter().flat_map(|contour| {
        (0..contour.len()).map(move |i| (point(&contour[i]), point(&contour[(i + 1) % contour.len()])))
    })
}

/// The bins a segment's bounding box covers.
fn cells(a: Point, b: Point) -> impl Iterator<Item = (i64, i64)> {
    let (x0, x1) = (a.0.min(b.0).div_euclid(CELL), a.0.max(b.0).div_euclid(CELL));
    let (y0, y1) = (a.1.min(b.1).div_euclid(CELL), a.1.max(b.1).div_euclid(CELL));
    (y0..=y1).flat_map(move |y| (x0..=x1).map(move |x| (x, y)))
}

/// The rectangle `half` grid units either side of `a`–`b`, counter-clockwise
/// (positive area, as every contour given to the booleans); `None` for a point.
fn quad(a: DVec2, b: DVec2, half: f64) -> Option<IntContour<i32>> {
    let along = b - a;
    let length = along.length();
    if length == 0.0 {
        return None;
    }
    let across = along.perp() * (half / length);
    let corners = [a - across, b - across, b + across, a + across];
    Some(corners.iter().map(|p| IntPoint::new(p.x.round() as i32, p.y.round() as i32)).collect())
}

/// The axis-aligned square `half` grid units either side of `centre`,
/// counter-clockwise as [`quad`]'s.
fn square(centre: DVec2, half: f64) -> IntContour<i32> {
    let corners = [(-half, -half), (half, -half), (half, half), (-half, half)];
    corners
        .iter()
        .map(|&(x, y)| IntPoint::new((centre.x + x).round() as i32, (centre.y + y).round() as i32))
        .collect()
}

/// The silhouette's edges, binned.
pub(crate) struct Silhouette {
    bins: HashMap<(i64, i64), Vec<(Point, Point)>>,
}

impl Silhouette {
    pub(crate) fn new(shapes: &IntShapes<i32>) -> Self {
        let mut bins: HashMap<(i64, i64), Vec<(Point, Point)>> = HashMap::new();
        for (a, b) in edges(shapes) {
            for cell in cells(a, b) {
                bins.entry(cell).or_default().push((a, b));
            }
        }
        Self { bins }
    }

    /// A region's band, drawn under every fill of its [`Shape::Surfaces`]:
    /// [`SEAM_HALF_WIDTH`] either side of its interior edges, and
    /// [`OUTLINE_REACH`] either side of (and round the ends of) its edges on
    /// the silhouette; contours in pixels.
    ///
    /// Each shape of the region (an outline with its holes) gets its own band:
    /// a region of one color may be pieces far apart (the faces of a smooth
    /// ring that happen to shade alike), and one boolean over all of them is
    /// no cheaper.
    ///
    /// [`Shape::Surfaces`]: super::figure::Shape::Surfaces
    pub(crate) fn seam_band(&self, region: &IntShapes<i32>) -> Vec<Vec<DVec2>> {
        region.iter().flat_map(|shape| self.shape_band(shape)).collect()
    }

    /// [`Silhouette::seam_band`] of one shape.
    fn shape_band(&self, region: &[IntContour<i32>]) -> Vec<Vec<DVec2>> {
        let (seam, reach) = (SEAM_HALF_WIDTH * GRID, OUTLINE_REACH * GRID);
        let (interior, outline) = self.split(region);
        let mut pieces: Vec<IntContour<i32>> =
            interior.iter().filter_map(|&(a, b)| quad(a, b, seam)).collect();
        for &(a, b) in &outline {
            pieces.extend(quad(a, b, reach));
            // The quads of two outline edges leave a wedge open past a convex corner.
            pieces.extend([square(a, reach), square(b, reach)]);
        }
        if pieces.is_empty() {
            return Vec::new();
        }
        union(pieces.iter())
            .iter()
            .flatten()
            .map(|c| c.iter().map(|p| DVec2::new(f64::from(p.x), f64::from(p.y)) / GRID).collect())
            .collect()
    }

    /// The parameter intervals of `p`–`q` that lie on the silhouette, unsorted.
    fn on_silhouette(&self, p: Point, q: Point) -> Vec<(f64, f64)> {
        let d = (q.0 - p.0, q.1 - p.1);
        let length2 = (d.0 * d.0 + d.1 * d.1) as f64;
        let slack = ON_LINE * length2.sqrt();
        let near_line = |r: Point| ((d.0 * (r.1 - p.1) - d.1 * (r.0 - p.0)) as f64).abs() <= slack;
        let along = |r: Point| ((r.0 - p.0) * d.0 + (r.1 - p.1) * d.1) as f64 / length2;
        let mut out = Vec::new();
        for cell in cells(p, q) {
            for &(a, b) in self.bins.get(&cell).into_iter().flatten() {
                if near_line(a) && near_line(b) {
                    let (ta, tb) = (along(a), along(b));
                    let (lo, hi) = (ta.min(tb).max(0.0), ta.max(tb).min(1.0));
                    if hi > lo {
                        out.push((lo, hi));
                    }
                }
            }
        }
        out
    }

    /// The interior parts of a region's outline edges, in pixels.
    #[cfg(test)]
    fn interior(&self, region: &IntShapes<i32>) -> Vec<[DVec2; 2]> {
        self.split(&region.concat()).0.into_iter().map(|(a, b)| [a / GRID, b / GRID]).collect()
    }

    /// A region's outline edges cut into their interior parts and their parts
    /// on the silhouette, in grid units.
    fn split(&self, region: &[IntContour<i32>]) -> (Vec<Run>, Vec<Run>) {
        let (mut interior, mut outline) = (Vec::new(), Vec::new());
        for (p, q) in contour_edges(region) {
            if p == q {
                continue;
            }
            let mut covered = self.on_silhouette(p, q);
            covered.sort_by(|x, y| x.0.total_cmp(&y.0));
            let at =
                |t: f64| DVec2::new(p.0 as f64 + (q.0 - p.0) as f64 * t, p.1 as f64 + (q.1 - p.1) as f64 * t);
            let mut done = 0.0;
            for (lo, hi) in covered {
                if lo > done {
                    interior.push((at(done), at(lo)));
                }
                if hi > done {
                    outline.push((at(f64::max(lo, done)), at(hi)));
                }
                done = f64::max(done, hi);
            }
            if done < 1.0 {
                interior.push((at(done), at(1.0)));
            }
        }
        (interior, outline)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: i32, y0: i32, side: i32) -> Vec<IntPoint<i32>> {
        [(x0, y0), (x0 + side, y0), (x0 + side, y0 + side), (x0, y0 + side)]
            .map(|(x, y)| IntPoint::new(x, y))
            .to_vec()
    }

    #[test]
    fn only_the_shared_edge_of_two_squares_is_interior() {
        let (left, right) = (vec![vec![square(0, 0, 256)]], vec![vec![square(256, 0, 256)]]);
        // Their union: one rectangle, with a corner at each end of the shared edge.
        let outline = [(0, 0), (256, 0), (512, 0), (512, 256), (256, 256), (0, 256)];
        let union = vec![vec![outline.map(|(x, y)| IntPoint::new(x, y)).to_vec()]];
        let silhouette = Silhouette::new(&union);
        assert_eq!(silhouette.interior(&left), vec![[DVec2::new(1.0, 0.0), DVec2::new(1.0, 1.0)]]);
        assert_eq!(silhouette.interior(&right), vec![[DVec2::new(1.0, 1.0), DVec2::new(1.0, 0.0)]]);
    }

    #[test]
    fn a_partly_shared_edge_keeps_only_its_inner_part() {
        // A 2×1 rectangle whose top edge is half covered by a 1×1 square above its left half:
        // the covered half is interior, the right half is on the silhouette.
        let wide = vec![vec![
            [(0, 256), (512, 256), (512, 512), (0, 512)].map(|(x, y)| IntPoint::new(x, y)).to_vec(),
        ]];
        let union = [(0, 0), (256, 0), (256, 256), (512, 256), (512, 512), (0, 512)];
        let silhouette = Silhouette::new(&vec![vec![union.map(|(x, y)| IntPoint::new(x, y)).to_vec()]]);
        let inner = silhouette.interior(&wide);
        assert_eq!(inner, vec![[DVec2::new(0.0, 1.0), DVec2::new(1.0, 1.0)]]);
    }
}

//! Convex polygons in screen space and the clips the visibility pass needs:
//! by a half-plane (Sutherland–Hodgman), by another convex polygon, by the image.

use glam::DVec2;

/// The most corners a face outline reaches: a triangle clipped by six clip planes
/// (9), then by the four sides of the image (13); intersections add at most one
/// corner per clipping line.
pub(crate) const MAX_CORNERS: usize = 13;

/// Polygons of less area than this (in square pixels) are dropped as empty.
const MIN_AREA: f64 = 1e-9;

/// A convex polygon with positive signed area (shoelace over x right, y down),
/// at least three corners.
///
/// # Guarantees
/// Finite corners, area above [`MIN_AREA`], interior on the left of every edge
/// (`(b − a) ⨯ (p − a) ≥ 0`).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ConvexPolygon {
    corners: Vec<DVec2>,
}

/// Twice the signed area of a closed polygon.
fn doubled_area(corners: &[DVec2]) -> f64 {
    let n = corners.len();
    (0..n).map(|i| corners[i].perp_dot(corners[(i + 1) % n])).sum()
}

impl ConvexPolygon {
    /// The polygon through `points` (convex, either winding); `None` when it is
    /// degenerate or not finite.
    pub(crate) fn from_points(points: impl IntoIterator<Item = DVec2>) -> Option<Self> {
        let mut corners: Vec<DVec2> = Vec::with_capacity(MAX_CORNERS);
        for point in points {
            if !point.is_finite() {
                return None;
            }
            if corners.last() != Some(&point) {
                corners.push(point);
            }
        }
        while corners.len() > 1 && corners.first() == corners.last() {
            corners.pop();
        }
        if corners.len() < 3 {
            return None;
        }
        let area = doubled_area(&corners);
        if area.abs() * 0.5 <= MIN_AREA {
            return None;
        }
        if area < 0.0 {
            corners.reverse();
        }
        Some(Self { corners })
    }

    /// The corners, in order.
    pub(crate) fn corners(&self) -> &[DVec2] {
        &self.corners
    }

    /// The area in square pixels.
    pub(crate) fn area(&self) -> f64 {
        doubled_area(&self.corners) * 0.5
    }

    /// The smallest and largest corner coordinates.
    pub(crate) fn bounds(&self) -> (DVec2, DVec2) {
        let first = self.corners[0];
        self.corners.iter().fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p)))
    }

    /// The part where the affine function `f` is ≥ 0; `None` when that is empty.
    pub(crate) fn clip_by(&self, f: impl Fn(DVec2) -> f64) -> Option<Self> {
        let n = self.corners.len();
        let values: Vec<f64> = self.corners.iter().map(|&p| f(p)).collect();
        if values.iter().all(|&v| v >= 0.0) {
            return Some(self.clone());
        }
        let mut out = Vec::with_capacity(n + 1);
        for i in 0..n {
            let (a, b) = (self.corners[i], self.corners[(i + 1) % n]);
            let (fa, fb) = (values[i], values[(i + 1) % n]);
            if fa >= 0.0 {
                out.push(a);
            }
            if (fa >= 0.0) != (fb >= 0.0) {
                // f is affine, so it crosses zero at this fraction of the edge.
                let t = fa / (fa - fb);
                out.push(a + (b - a) * t);
            }
        }
        Self::from_points(out)
    }

    /// The intersection with another convex polygon; `None` when it has no area.
    pub(crate) fn intersect(&self, other: &Self) -> Option<Self> {
        let n = other.corners.len();
        let mut result = self.clone();
        for i in 0..n {
            let (a, b) = (other.corners[i], other.corners[(i + 1) % n]);
            let edge = b - a;
            result = result.clip_by(|p| edge.perp_dot(p - a))?;
        }
        Some(result)
    }
}

/// `polygon` cut to the image rectangle `0..size.x × 0..size.y`.
pub(crate) fn clip_to_rect(polygon: &ConvexPolygon, size: DVec2) -> Option<ConvexPolygon> {
    polygon.clip_by(|p| p.x)?.clip_by(|p| size.x - p.x)?.clip_by(|p| p.y)?.clip_by(|p| size.y - p.y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, y0: f64, side: f64) -> ConvexPolygon {
        let points = [(x0, y0), (x0 + side, y0), (x0 + side, y0 + side), (x0, y0 + side)];
        ConvexPolygon::from_points(points.map(|(x, y)| DVec2::new(x, y))).unwrap()
    }

    #[test]
    fn orientation_is_normalised_and_degenerate_input_refused() {
        let clockwise = [(0.0, 0.0), (0.0, 1.0), (1.0, 1.0)].map(|(x, y)| DVec2::new(x, y));
        assert_eq!(ConvexPolygon::from_points(clockwise).unwrap().area(), 0.5);
        let line = [(0.0, 0.0), (1.0, 1.0), (2.0, 2.0)].map(|(x, y)| DVec2::new(x, y));
        assert_eq!(ConvexPolygon::from_points(line), None);
    }

    #[test]
    fn overlapping_squares_intersect_in_their_common_square() {
        let overlap = square(0.0, 0.0, 2.0).intersect(&square(1.0, 1.0, 2.0)).unwrap();
        assert_eq!(overlap.area(), 1.0);
        assert_eq!(overlap.bounds(), (DVec2::ONE, DVec2::splat(2.0)));
        // Squares that only share an edge have no common area.
        assert_eq!(square(0.0, 0.0, 1.0).intersect(&square(1.0, 0.0, 1.0)), None);
    }

    #[test]
    fn half_plane_and_rectangle_clips() {
        let half = square(0.0, 0.0, 2.0).clip_by(|p| 1.0 - p.x).unwrap();
        assert_eq!(half.area(), 2.0);
        let cut = clip_to_rect(&square(-1.0, -1.0, 2.0), DVec2::new(10.0, 10.0)).unwrap();
        assert_eq!(cut.area(), 1.0);
    }
}

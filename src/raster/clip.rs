//! Homogeneous clipping (Sutherland–Hodgman in clip space).
//!
//! A vertex is inside when `w > W_MIN`, `0 ≤ z ≤ w` (near and far, depth 0..1) and
//! inside the guard band `|x| ≤ gx·w`, `|y| ≤ gy·w`. Geometry is clipped against
//! exactly the planes some vertex is outside of. Nothing is ever divided by a
//! `w ≤ 0`, and what would overflow the fixed-point range is clipped away instead
//! of wrapping.
//!
//! Every intersection is computed from the inside vertex towards the outside one,
//! so two triangles sharing a clipped edge compute bit-identical new vertices and
//! stay watertight.

use glam::{Vec3, Vec4};

/// The smallest clip w kept: below it, 1/w would overflow the interpolation weights.
pub(crate) const W_MIN: f32 = 1e-30;

/// A set of clip planes a vertex is outside of, one bit per plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct Outcode(u8);

/// The planes, in the order polygons are clipped against them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Plane {
    PositiveW,
    Near,
    Far,
    Left,
    Right,
    Bottom,
    Top,
}

const PLANES: [Plane; 7] =
    [Plane::PositiveW, Plane::Near, Plane::Far, Plane::Left, Plane::Right, Plane::Bottom, Plane::Top];

impl Plane {
    fn bit(self) -> u8 {
        1 << (self as u8)
    }

    /// Signed distance-like value, `≥ 0` inside. The outcode uses this very
    /// expression, so classification and intersection never disagree.
    #[inline]
    fn distance(self, clip: Vec4, (gx, gy): (f32, f32)) -> f32 {
        match self {
            Plane::PositiveW => clip.w - W_MIN,
            Plane::Near => clip.z,
            Plane::Far => clip.w - clip.z,
            Plane::Left => clip.x + gx * clip.w,
            Plane::Right => gx * clip.w - clip.x,
            Plane::Bottom => clip.y + gy * clip.w,
            Plane::Top => gy * clip.w - clip.y,
        }
    }
}

impl Outcode {
    /// Inside every plane.
    pub const EMPTY: Self = Self(0);
    /// A coordinate is NaN or infinite: the triangle is culled, never clipped.
    pub const NON_FINITE: Self = Self(1 << 7);

    /// The code of bits `bits` (bit k for plane k, bit 7 for non-finite), as
    /// [`Outcode::bits`] gives them.
    #[inline]
    pub fn from_bits(bits: u8) -> Self {
        Self(bits)
    }

    /// The code's bits.
    #[inline]
    pub const fn bits(self) -> u8 {
        self.0
    }

    /// True when inside every plane.
    #[inline]
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Planes either code is outside of.
    #[inline]
    pub fn union(self, other: Self) -> Self {
        Self(self.0 | other.0)
    }

    /// Planes both codes are outside of.
    #[inline]
    pub fn intersection(self, other: Self) -> Self {
        Self(self.0 & other.0)
    }

    /// True when a coordinate was not finite.
    #[inline]
    pub fn is_non_finite(self) -> bool {
        self.0 & Self::NON_FINITE.0 != 0
    }

    fn contains(self, plane: Plane) -> bool {
        self.0 & plane.bit() != 0
    }
}

/// Classifies a clip-space vertex against the planes (`guard` from `Viewport::guard_band`).
///
/// Every vertex of every mesh comes through here, so the seven distances are two
/// four-lane vectors (planes 0–3 and 4–6, in [`PLANES`] order, so lane k of the
/// first is bit k and lane k of the second bit 4 + k) and one compare each. Each
/// lane is `u − v` with the very values [`Plane::distance`] has: `w − W_MIN` and
/// `x + gx·w` as `w − W_MIN` and `gx·w − (−x)` (IEEE subtraction is addition of
/// the negation, and addition commutes exactly), `z` as `z − 0` (exact, −0 and
/// NaN included). A plane's bit is set when its distance is not `≥ 0` (NaN or
/// negative), as the scalar test did. `clip_equivalence` in the tests holds it to
/// the scalar loop.
#[inline]
pub(crate) fn outcode(clip: Vec4, (gx, gy): (f32, f32)) -> Outcode {
    if !clip.is_finite() {
        return Outcode::NON_FINITE;
    }
    let (x, y, z, w) = (clip.x, clip.y, clip.z, clip.w);
    let (gxw, gyw) = (gx * w, gy * w);
    // PositiveW, Near, Far, Left.
    let low = Vec4::new(w, z, w, gxw) - Vec4::new(W_MIN, 0.0, z, -x);
    // Right, Bottom, Top (lane 3 is 0 − 0: inside).
    let high = Vec4::new(gxw, gyw, gyw, 0.0) - Vec4::new(x, -y, y, 0.0);
    let outside = |d: Vec4| !d.cmpge(Vec4::ZERO).bitmask() & 0xF;
    Outcode((outside(low) | (outside(high) << 4)) as u8)
}

/// A vertex of a clipped polygon: its clip position and its barycentric weights
/// with respect to the original triangle's corners (so attributes are rebuilt
/// from the original vertices later, already perspective-correct).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct ClipVertex {
    /// Clip-space position.
    pub clip: Vec4,
    /// Weights of the original corners 0, 1, 2; they sum to 1.
    pub weights: Vec3,
}

/// At most 3 vertices plus one per plane.
pub(crate) const MAX_POLYGON: usize = 3 + PLANES.len();

/// A convex polygon on the stack.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Polygon {
    /// The vertices; only the first `len` are meaningful.
    pub vertices: [ClipVertex; MAX_POLYGON],
    /// Number of vertices.
    pub len: usize,
}

impl Polygon {
    fn triangle(corners: [Vec4; 3]) -> Self {
        let mut vertices = [ClipVertex::default(); MAX_POLYGON];
        for (i, corner) in corners.into_iter().enumerate() {
            vertices[i] = ClipVertex { clip: corner, weights: Vec3::ZERO };
            vertices[i].weights[i] = 1.0;
        }
        Self { vertices, len: 3 }
    }
}

/// The point where the segment from `inside` to `outside` crosses the plane,
/// parametrised from the inside vertex (the watertightness rule).
#[inline]
fn intersect(inside: ClipVertex, d_inside: f32, outside: ClipVertex, d_outside: f32) -> ClipVertex {
    // d_inside ≥ 0 > d_outside, so the denominator is positive and t is in 0..=1.
    let t = d_inside / (d_inside - d_outside);
    ClipVertex {
        clip: inside.clip + (outside.clip - inside.clip) * t,
        weights: inside.weights + (outside.weights - inside.weights) * t,
    }
}

/// One Sutherland–Hodgman pass.
fn clip_against(polygon: &Polygon, plane: Plane, guard: (f32, f32)) -> Polygon {
    let mut out = Polygon { vertices: [ClipVertex::default(); MAX_POLYGON], len: 0 };
    for i in 0..polygon.len {
        let current = polygon.vertices[i];
        let next = polygon.vertices[(i + 1) % polygon.len];
        let d_current = plane.distance(current.clip, guard);
        let d_next = plane.distance(next.clip, guard);
        let current_inside = d_current >= 0.0;
        let next_inside = d_next >= 0.0;
        // Invariant: each input vertex adds at most 2 outputs and a convex polygon
        // crosses a plane at most twice, so `out.len ≤ polygon.len + 1 ≤ MAX_POLYGON`.
        if current_inside {
            out.vertices[out.len] = current;
            out.len += 1;
        }
        if current_inside != next_inside {
            out.vertices[out.len] = if current_inside {
                intersect(current, d_current, next, d_next)
            } else {
                intersect(next, d_next, current, d_current)
            };
            out.len += 1;
        }
    }
    out
}

/// Clips a triangle whose vertices have the outcodes given (not all empty, none
/// non-finite, no plane shared by all three) against the planes they violate.
/// The result may be empty (`len < 3`).
pub(crate) fn clip_triangle(corners: [Vec4; 3], outcodes: [Outcode; 3], guard: (f32, f32)) -> Polygon {
    let violated = outcodes[0].union(outcodes[1]).union(outcodes[2]);
    let mut polygon = Polygon::triangle(corners);
    for plane in PLANES {
        if violated.contains(plane) {
            polygon = clip_against(&polygon, plane, guard);
            if polygon.len < 3 {
                polygon.len = 0;
                break;
            }
        }
    }
    polygon
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_random::Random;

    const GUARD: (f32, f32) = (2.0, 2.0);

    /// The outcode as a loop over the planes' scalar distances (before).
    fn old_outcode(clip: Vec4, guard: (f32, f32)) -> Outcode {
        if !clip.is_finite() {
            return Outcode::NON_FINITE;
        }
        let mut bits = 0u8;
        for plane in PLANES {
            let distance = plane.distance(clip, guard);
            if distance.is_nan() || distance < 0.0 {
                bits |= plane.bit();
            }
        }
        Outcode(bits)
    }

    #[test]
    fn outcode_lanes_match_the_plane_loop() {
        let mut random = Random(0x0C0D_E5E7);
        let guards = [GUARD, (1.0, 1.0), (9.533_334, 16.17), (3.0e-39, 7.0), (1.0e30, 1.0e-30)];
        for case in 0..400_000 {
            let guard = guards[case % guards.len()];
            let w = match random.below(8) {
                0 => 0.0,
                1 => -0.0,
                2 => 1e-30,
                3 => f32::MIN_POSITIVE,
                4 => random.float(-2.0, 0.0),
                _ => random.float(0.0, 50.0) * [1.0, 1e-20, 1e20][random.below(3) as usize],
            };
            // Coordinates on a plane exactly, just past it, zeros of both signs,
            // overflowing products, and anything in between.
            let mut coordinate = |g: f32| match random.below(9) {
                0 => g * w,
                1 => -(g * w),
                2 => 0.0,
                3 => -0.0,
                4 => f32::from_bits((g * w).to_bits().wrapping_add(1)),
                5 => f32::from_bits((g * w).to_bits().wrapping_sub(1)),
                6 => f32::MAX * [1.0, -1.0][random.below(2) as usize],
                _ => random.float(-3.0, 3.0) * g * w.abs().max(1.0),
            };
            let (x, y, z) = (coordinate(guard.0), coordinate(guard.1), coordinate(1.0));
            let mut clip = Vec4::new(x, y, z, w);
            if case % 97 == 0 {
                clip[random.below(4) as usize] = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY][case % 3];
            }
            assert_eq!(outcode(clip, guard), old_outcode(clip, guard), "{clip:?} {guard:?}");
        }
    }

    #[test]
    fn inside_vertex_has_empty_code() {
        assert!(outcode(Vec4::new(0.0, 0.0, 0.5, 1.0), GUARD).is_empty());
        assert!(outcode(Vec4::new(f32::NAN, 0.0, 0.5, 1.0), GUARD).is_non_finite());
    }

    #[test]
    fn near_clip_keeps_the_front_part() {
        // One vertex behind the near plane (z < 0): the triangle becomes a quad.
        let corners =
            [Vec4::new(0.0, 0.0, 0.5, 1.0), Vec4::new(1.0, 0.0, 0.5, 1.0), Vec4::new(0.0, 1.0, -0.5, 1.0)];
        let codes = corners.map(|c| outcode(c, GUARD));
        let polygon = clip_triangle(corners, codes, GUARD);
        assert_eq!(polygon.len, 4);
        for v in &polygon.vertices[..polygon.len] {
            assert!(v.clip.z >= 0.0);
            assert!((v.weights.x + v.weights.y + v.weights.z - 1.0).abs() < 1e-6);
        }
        // The new vertex on edge 1→2 is halfway (z goes 0.5 → −0.5).
        assert!(
            polygon.vertices[..4].iter().any(|v| (v.clip - Vec4::new(0.5, 0.5, 0.0, 1.0)).length() < 1e-6)
        );
    }

    #[test]
    fn shared_edge_intersections_are_identical_in_both_directions() {
        let a = ClipVertex { clip: Vec4::new(0.3, 0.1, 0.7, 1.3), weights: Vec3::X };
        let b = ClipVertex { clip: Vec4::new(-0.2, 0.9, -0.4, 0.8), weights: Vec3::Y };
        let (da, db) = (Plane::Near.distance(a.clip, GUARD), Plane::Near.distance(b.clip, GUARD));
        let one =
            clip_against(&Polygon { vertices: [a, b, a, a, a, a, a, a, a, a], len: 2 }, Plane::Near, GUARD);
        let other =
            clip_against(&Polygon { vertices: [b, a, a, a, a, a, a, a, a, a], len: 2 }, Plane::Near, GUARD);
        let expected = intersect(a, da, b, db);
        assert!(one.vertices[..one.len].contains(&expected));
        assert!(other.vertices[..other.len].contains(&expected));
    }
}

//! Hidden-line removal in object precision: a screen segment is cut at the
//! points where it passes behind a face, so each run is wholly visible or
//! wholly hidden.
//!
//! Along the segment `p(t) = a + t·(b − a)`, `t ∈ 0..1`, being inside a face's
//! convex outline is one linear inequality per edge, and being behind the
//! face (`z(t) > z_face(p(t))`) is one more: depth is affine along a projected
//! line and over a projected face. So each face hides one interval of `t`, and
//! the hidden parts are the union of those intervals.

use glam::{DVec2, DVec3};

use super::bins::Bins;
use super::faces::Face;

/// How much farther than a face (NDC depth) a point must be to count as
/// behind it: a line drawn on a face (its own edges) stays visible. The
/// z-buffer's overlay uses the same constant part ([`crate::overlay::DEPTH_BIAS`]).
const DEPTH_BIAS: f64 = crate::overlay::DEPTH_BIAS as f64;

/// Hidden intervals shorter than this fraction of the segment are dropped.
const MIN_INTERVAL: f64 = 1e-9;

/// The opaque faces that can hide lines, with their bins.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Occluders<'a> {
    pub faces: &'a [Face],
    pub bins: &'a Bins,
}

/// The interval of `t` in `lo..hi` where the affine `f(t) = f0 + (f1 − f0)·t` is ≥ 0.
fn keep_non_negative(lo: f64, hi: f64, f0: f64, f1: f64) -> Option<(f64, f64)> {
    let slope = f1 - f0;
    let (mut lo, mut hi) = (lo, hi);
    if slope == 0.0 {
        return (f0 >= 0.0).then_some((lo, hi));
    }
    let root = -f0 / slope;
    if slope > 0.0 {
        lo = lo.max(root);
    } else {
        hi = hi.min(root);
    }
    (hi - lo > MIN_INTERVAL).then_some((lo, hi))
}

/// The interval of the segment `a`–`b` that `face` hides.
fn hidden_interval(face: &Face, a: DVec3, b: DVec3) -> Option<(f64, f64)> {
    let (a2, b2) = (a.truncate(), b.truncate());
    let corners = face.polygon.corners();
    let mut range = (0.0, 1.0);
    for (i, &start) in corners.iter().enumerate() {
        let edge = corners[(i + 1) % corners.len()] - start;
        range = keep_non_negative(range.0, range.1, edge.perp_dot(a2 - start), edge.perp_dot(b2 - start))?;
    }
    let behind = |p: DVec3| p.z - face.depth.at(p.truncate()) - DEPTH_BIAS;
    keep_non_negative(range.0, range.1, behind(a), behind(b))
}

impl Occluders<'_> {
    /// The hidden intervals of `a`–`b` (screen `x, y` in pixels, `z` NDC depth), sorted and disjoint.
    fn hidden(&self, a: DVec3, b: DVec3, near: &mut Vec<u32>) -> Vec<(f64, f64)> {
        let (lo, hi) = (a.truncate().min(b.truncate()), a.truncate().max(b.truncate()));
        self.bins.near(lo, hi, near);
        let mut intervals: Vec<(f64, f64)> =
            near.iter().filter_map(|&i| hidden_interval(&self.faces[i as usize], a, b)).collect();
        intervals.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut merged: Vec<(f64, f64)> = Vec::with_capacity(intervals.len());
        for (start, end) in intervals {
            match merged.last_mut() {
                Some(last) if start <= last.1 => last.1 = last.1.max(end),
                _ => merged.push((start, end)),
            }
        }
        merged
    }

    /// Calls `emit(from, to, visible)` for each run of the segment, in order.
    pub(crate) fn split(&self, a: DVec3, b: DVec3, mut emit: impl FnMut(DVec2, DVec2, bool)) {
        let mut near = Vec::new();
        let at = |t: f64| a.truncate().lerp(b.truncate(), t);
        let mut done = 0.0;
        for (start, end) in self.hidden(a, b, &mut near) {
            if start > done {
                emit(at(done), at(start), true);
            }
            emit(at(start.max(done)), at(end), false);
            done = end;
        }
        if done < 1.0 {
            emit(at(done), b.truncate(), true);
        }
    }

    /// Whether the screen point `p` (with NDC depth) is in front of every face.
    pub(crate) fn is_visible(&self, p: DVec3) -> bool {
        let mut near = Vec::new();
        self.bins.near(p.truncate(), p.truncate(), &mut near);
        near.iter().all(|&i| {
            let face = &self.faces[i as usize];
            let corners = face.polygon.corners();
            let inside = corners.iter().enumerate().all(|(k, &start)| {
                (corners[(k + 1) % corners.len()] - start).perp_dot(p.truncate() - start) >= 0.0
            });
            !(inside && p.z - face.depth.at(p.truncate()) > DEPTH_BIAS)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_affine_constraint_keeps_the_right_side() {
        assert_eq!(keep_non_negative(0.0, 1.0, -1.0, 1.0), Some((0.5, 1.0)));
        assert_eq!(keep_non_negative(0.0, 1.0, 1.0, -1.0), Some((0.0, 0.5)));
        assert_eq!(keep_non_negative(0.0, 1.0, -1.0, -1.0), None);
        assert_eq!(keep_non_negative(0.2, 0.4, 1.0, 1.0), Some((0.2, 0.4)));
    }
}

//! Lines and points of a mesh (OBJ `l` and `p`), drawn after the triangles and
//! depth-tested against their resolved depth: what a figure of a path or a point
//! cloud needs.
//!
//! - A segment is clipped in clip space against the view volume (`−w ≤ x, y ≤ w`,
//!   `0 ≤ z ≤ w`, as `clip.rs` bounds triangles), so nothing is divided by `w ≤ 0`,
//!   then stepped along its major screen axis: every pixel column (or row) whose
//!   centre lies in `[start, end)` gets the pixel the line crosses there. Lines are
//!   1 pixel wide and not anti-aliased; NDC depth is affine along the projected
//!   line, so the depth of each pixel is exact up to rounding.
//! - A point is the 3×3-pixel square centred on the pixel it falls in, at the
//!   point's depth.
//! - A pixel is written, color and depth, when its depth is at most the buffer's:
//!   a line on a surface (a polyline traced on a face) shows.
//! - Color: the draw item's `color`, else the vertex colors (interpolated
//!   perspective-correctly along a line), else the default material's diffuse
//!   color. Lines are unlit: they have no normal.
//!
//! The pass runs on one thread, items and elements in submission order, so its
//! bytes do not depend on the thread count. With supersampling it works at pixel
//! resolution on the resolved image.

use glam::{Mat4, Vec3, Vec4};

use super::viewport::Viewport;
use super::{DrawItem, Rendered};
use crate::mesh::{Material, Mesh};

/// Half the side of a point's square, in pixels around its own.
const DOT_REACH: i64 = 1;

/// A clipped end of a segment on screen: pixel position, NDC depth, and the color
/// divided by w with 1/w, for perspective-correct interpolation.
#[derive(Debug, Clone, Copy)]
struct End {
    x: f32,
    y: f32,
    depth: f32,
    color_over_w: Vec3,
    inv_w: f32,
}

/// Draws every item's lines and points into `target`.
pub(crate) fn draw(items: &[DrawItem], view_projection: Mat4, viewport: &Viewport, target: &mut Rendered) {
    let default_color = Material::default().diffuse;
    for item in items {
        let mesh = item.mesh;
        if mesh.lines().is_empty() && mesh.points().is_empty() {
            continue;
        }
        let mvp = view_projection * item.model;
        let color_of = |vertex: u32| match item.color {
            Some(color) => color,
            None => mesh.colors().get(vertex as usize).copied().unwrap_or(default_color),
        };
        let mut canvas = Canvas { target, viewport };
        for &[a, b] in mesh.lines() {
            let clip = [a, b].map(|v| mvp * position(mesh, v).extend(1.0));
            canvas.line(clip, [color_of(a), color_of(b)]);
        }
        for &vertex in mesh.points() {
            canvas.dot(mvp * position(mesh, vertex).extend(1.0), color_of(vertex));
        }
    }
}

/// Invariant: indices were validated against `positions` before the frame was drawn.
fn position(mesh: &Mesh, vertex: u32) -> Vec3 {
    mesh.positions()[vertex as usize]
}

/// The image being drawn on.
struct Canvas<'a> {
    target: &'a mut Rendered,
    viewport: &'a Viewport,
}

impl Canvas<'_> {
    /// Clips segment `clip[0]–clip[1]`, then steps it pixel by pixel.
    fn line(&mut self, clip: [Vec4; 2], colors: [Vec3; 2]) {
        let Some((a, b)) = clip_segment(clip[0], clip[1]) else { return };
        let Some(start) = self.end(clip[0].lerp(clip[1], a), colors[0].lerp(colors[1], a)) else { return };
        let Some(end) = self.end(clip[0].lerp(clip[1], b), colors[0].lerp(colors[1], b)) else { return };
        let (dx, dy) = (end.x - start.x, end.y - start.y);
        let along_x = dx.abs() >= dy.abs();
        let (from, to) = if along_x { (start.x, end.x) } else { (start.y, end.y) };
        let (low, high) = (from.min(to), from.max(to));
        let delta = to - from;
        // Pixel centres c + 0.5 in [low, high): columns ceil(low − 0.5) ..= ceil(high − 0.5) − 1.
        let first = (low - 0.5).ceil() as i64;
        let last = (high - 0.5).ceil() as i64 - 1;
        for step in first..=last {
            let centre = step as f32 + 0.5;
            let t = (centre - from) / delta;
            let (x, y) = if along_x { (centre, start.y + t * dy) } else { (start.x + t * dx, centre) };
            self.plot(x.floor() as i64, y.floor() as i64, interpolate(&start, &end, t));
        }
    }

    /// A point's 3×3 square.
    fn dot(&mut self, clip: Vec4, color: Vec3) {
        let inside = clip.w > 0.0 && (0..3).all(|k| clip[k].abs() <= clip.w) && clip.z >= 0.0;
        let Some(end) = inside.then(|| self.end(clip, color)).flatten() else { return };
        let (column, row) = (end.x.floor() as i64, end.y.floor() as i64);
        for y in row - DOT_REACH..=row + DOT_REACH {
            for x in column - DOT_REACH..=column + DOT_REACH {
                self.plot(x, y, (end.depth, color));
            }
        }
    }

    /// A clip-space point on screen, with its color prepared for interpolation.
    fn end(&self, clip: Vec4, color: Vec3) -> Option<End> {
        let screen = self.viewport.clip_to_screen(clip)?;
        let inv_w = 1.0 / clip.w;
        Some(End { x: screen.x, y: screen.y, depth: screen.depth, color_over_w: color * inv_w, inv_w })
    }

    /// Writes pixel `(x, y)` if it is in the image and not behind what is there.
    fn plot(&mut self, x: i64, y: i64, (depth, color): (f32, Vec3)) {
        let (width, height) = (i64::from(self.viewport.width()), i64::from(self.viewport.height()));
        if !(0..width).contains(&x) || !(0..height).contains(&y) {
            return;
        }
        let index = (y * width + x) as usize;
        let depth = depth.clamp(0.0, 1.0);
        if depth <= self.target.depth.depth[index] {
            self.target.depth.depth[index] = depth;
            self.target.color.pixels_mut()[index] = super::resolve::encode_opaque(color);
        }
    }
}

/// Depth (affine on screen) and perspective-correct color at screen parameter `t`.
fn interpolate(start: &End, end: &End, t: f32) -> (f32, Vec3) {
    let depth = start.depth + (end.depth - start.depth) * t;
    let inv_w = start.inv_w + (end.inv_w - start.inv_w) * t;
    let color = start.color_over_w.lerp(end.color_over_w, t) / inv_w;
    (depth, color)
}

/// The parameter range `[t0, t1]` of segment `a + t (b − a)` inside the view volume,
/// or `None` when nothing of it is (Liang–Barsky on the six clip planes).
fn clip_segment(a: Vec4, b: Vec4) -> Option<(f32, f32)> {
    if !a.is_finite() || !b.is_finite() {
        return None;
    }
    // Signed distances to each plane, non-negative inside: w ± x, w ± y, z, w − z.
    let distances = |p: Vec4| [p.w + p.x, p.w - p.x, p.w + p.y, p.w - p.y, p.z, p.w - p.z];
    let (da, db) = (distances(a), distances(b));
    let (mut t0, mut t1) = (0.0_f32, 1.0_f32);
    for (&from, &to) in da.iter().zip(&db) {
        if from < 0.0 && to < 0.0 {
            return None;
        }
        let t = from / (from - to);
        if from < 0.0 {
            t0 = t0.max(t);
        } else if to < 0.0 {
            t1 = t1.min(t);
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_are_cut_at_the_near_plane() {
        // From behind the eye (z < 0) to inside: the part with z ≥ 0 is kept.
        let (t0, t1) = clip_segment(Vec4::new(0.0, 0.0, -1.0, 1.0), Vec4::new(0.0, 0.0, 1.0, 2.0)).unwrap();
        assert_eq!((t0, t1), (0.5, 1.0));
        assert!(clip_segment(Vec4::new(2.0, 0.0, 0.5, 1.0), Vec4::new(3.0, 0.0, 0.5, 1.0)).is_none());
    }
}

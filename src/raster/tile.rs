//! Rasterizing one triangle inside one tile: integer edge functions stepped
//! sample by sample, the top-left rule as a bias, and a depth plane.
//!
//! Edge `a → b` of a positive triangle (see `setup`) has the edge function
//! `E(X, Y) = (xb − xa)(Y − ya) − (yb − ya)(X − xa)`, positive inside. A sample
//! exactly on an edge (`E = 0`) belongs to the triangle only if the edge is a top
//! edge (horizontal, interior below: `dy = 0, dx > 0`) or a left edge (`dy < 0`);
//! subtracting 1 from the other edges' functions turns that into a plain `≥ 0`
//! test. Coordinates are fixed point with 8 bits, so products need i64.

use super::grid::SampleGrid;
use super::setup::SetupTriangle;

/// Receives the covered samples of a triangle, in row-major order.
pub(crate) trait SampleSink {
    /// Sample `index` (into the tile buffer) is inside triangle `id` at depth `depth`.
    fn cover(&mut self, index: usize, depth: f32, id: u32);
}

/// A tile's sample rectangle, `x0..x1 × y0..y1` (exclusive ends), and its buffer stride.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct TileRect {
    /// First sample column.
    pub x0: u32,
    /// First sample row.
    pub y0: u32,
    /// One past the last column.
    pub x1: u32,
    /// One past the last row.
    pub y1: u32,
    /// Samples per buffer row.
    pub stride: usize,
}

impl TileRect {
    /// Tile `(tx, ty)` of the grid, cut to the image.
    pub fn new(grid: &SampleGrid, tx: u32, ty: u32) -> Self {
        let x0 = tx * grid.tile;
        let y0 = ty * grid.tile;
        Self {
            x0,
            y0,
            x1: (x0 + grid.tile).min(grid.width),
            y1: (y0 + grid.tile).min(grid.height),
            stride: grid.tile as usize,
        }
    }
}

/// An edge function evaluated at the first sample of a box, and its steps.
#[derive(Debug, Clone, Copy)]
struct Edge {
    /// Value (with the fill-rule bias) at the box's first sample.
    origin: i64,
    /// Change per sample to the right.
    step_x: i64,
    /// Change per sample down.
    step_y: i64,
}

impl Edge {
    #[inline]
    fn new(xa: i32, ya: i32, xb: i32, yb: i32, x: i64, y: i64, step: i64) -> Self {
        let dx = i64::from(xb) - i64::from(xa);
        let dy = i64::from(yb) - i64::from(ya);
        let top_left = dy < 0 || (dy == 0 && dx > 0);
        let bias = if top_left { 0 } else { 1 };
        // |dx|, |dy| < 2^24 and |x − xa|, |y − ya| < 2^24 (guard band), so this fits i64.
        let origin = dx * (y - i64::from(ya)) - dy * (x - i64::from(xa)) - bias;
        Self { origin, step_x: -dy * step, step_y: dx * step }
    }

    /// Smallest and largest value over a box `w × h` samples from the origin.
    #[inline]
    fn range(&self, w: i64, h: i64) -> (i64, i64) {
        let across = self.step_x * w;
        let down = self.step_y * h;
        (self.origin + across.min(0) + down.min(0), self.origin + across.max(0) + down.max(0))
    }
}

/// Rasterizes `triangle` within `tile`, calling `sink` for every covered sample.
#[inline]
pub(crate) fn rasterize<S: SampleSink>(
    triangle: &SetupTriangle,
    tile: &TileRect,
    grid: &SampleGrid,
    id: u32,
    sink: &mut S,
) {
    let [bx0, by0, bx1, by1] = triangle.bbox.map(u32::from);
    let sx0 = bx0.max(tile.x0);
    let sy0 = by0.max(tile.y0);
    let sx1 = bx1.min(tile.x1 - 1);
    let sy1 = by1.min(tile.y1 - 1);
    if sx0 > sx1 || sy0 > sy1 {
        return;
    }
    let (x, y) = (grid.sample_position(sx0), grid.sample_position(sy0));
    let step = i64::from(grid.step);
    let [x0, x1, x2] = triangle.x;
    let [y0, y1, y2] = triangle.y;
    let edges = [
        Edge::new(x1, y1, x2, y2, x, y, step),
        Edge::new(x2, y2, x0, y0, x, y, step),
        Edge::new(x0, y0, x1, y1, x, y, step),
    ];
    let (w, h) = (i64::from(sx1 - sx0), i64::from(sy1 - sy0));
    let mut fully_inside = true;
    for edge in &edges {
        let (low, high) = edge.range(w, h);
        if high < 0 {
            return; // the whole box is outside this edge
        }
        fully_inside &= low >= 0;
    }
    let depth = DepthPlane::new(triangle, x, y, step);
    let first = (sy0 - tile.y0) as usize * tile.stride + (sx0 - tile.x0) as usize;
    let columns = (sx1 - sx0 + 1) as usize;
    if fully_inside {
        fill_box(first, columns, (sy1 - sy0 + 1) as usize, tile.stride, depth, id, sink);
    } else {
        walk_box(first, columns, (sy1 - sy0 + 1) as usize, tile.stride, edges, depth, id, sink);
    }
}

/// Depth as a plane over sample indices, relative to the box origin.
#[derive(Debug, Clone, Copy)]
struct DepthPlane {
    origin: f32,
    per_column: f32,
    per_row: f32,
}

impl DepthPlane {
    /// From the corners' depths; computed in f64 so the plane is exact to f32.
    fn new(t: &SetupTriangle, x: i64, y: i64, step: i64) -> Self {
        let [x0, x1, x2] = t.x.map(f64::from);
        let [y0, y1, y2] = t.y.map(f64::from);
        let [z0, z1, z2] = t.z.map(f64::from);
        let area = t.area2 as f64;
        // z = z0 + b1 (z1 − z0) + b2 (z2 − z0), b1 = E20 / area, b2 = E01 / area.
        let dzdx = ((z1 - z0) * (y2 - y0) + (z2 - z0) * (y0 - y1)) / area;
        let dzdy = ((z1 - z0) * (x0 - x2) + (z2 - z0) * (x1 - x0)) / area;
        let origin = z0 + dzdx * (x as f64 - x0) + dzdy * (y as f64 - y0);
        let step = step as f64;
        Self { origin: origin as f32, per_column: (dzdx * step) as f32, per_row: (dzdy * step) as f32 }
    }

    #[inline]
    fn at(&self, row: usize, column: usize) -> f32 {
        self.origin + self.per_row * row as f32 + self.per_column * column as f32
    }
}

/// The box lies inside all three edges: every sample is covered.
#[inline]
fn fill_box<S: SampleSink>(
    first: usize,
    columns: usize,
    rows: usize,
    stride: usize,
    depth: DepthPlane,
    id: u32,
    sink: &mut S,
) {
    for row in 0..rows {
        let base = first + row * stride;
        for column in 0..columns {
            sink.cover(base + column, depth.at(row, column), id);
        }
    }
}

/// Steps the three edge functions over the box; a sample is covered when all are ≥ 0.
#[allow(clippy::too_many_arguments)]
#[inline]
fn walk_box<S: SampleSink>(
    first: usize,
    columns: usize,
    rows: usize,
    stride: usize,
    edges: [Edge; 3],
    depth: DepthPlane,
    id: u32,
    sink: &mut S,
) {
    let mut row_start = [edges[0].origin, edges[1].origin, edges[2].origin];
    for row in 0..rows {
        let base = first + row * stride;
        let [mut e0, mut e1, mut e2] = row_start;
        for column in 0..columns {
            // All three non-negative ⇔ the OR of the three has its sign bit clear.
            if (e0 | e1 | e2) >= 0 {
                sink.cover(base + column, depth.at(row, column), id);
            }
            e0 += edges[0].step_x;
            e1 += edges[1].step_x;
            e2 += edges[2].step_x;
        }
        row_start[0] += edges[0].step_y;
        row_start[1] += edges[1].step_y;
        row_start[2] += edges[2].step_y;
    }
}

/// The visibility pass: nearest depth and the id of the triangle that wrote it.
pub(crate) struct DepthSink<'a> {
    /// Per-sample depth, `INFINITY` where empty.
    pub depth: &'a mut [f32],
    /// Per-sample triangle id, [`EMPTY`] where empty.
    pub ids: &'a mut [u32],
}

/// The id of no triangle.
pub(crate) const EMPTY: u32 = u32::MAX;

impl SampleSink for DepthSink<'_> {
    #[inline]
    fn cover(&mut self, index: usize, depth: f32, id: u32) {
        // Strictly nearer wins: on a tie the earlier triangle stays (submission order).
        if depth < self.depth[index] {
            self.depth[index] = depth;
            self.ids[index] = id;
        }
    }
}

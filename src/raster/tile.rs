//! Rasterizing one triangle inside one tile: integer edge functions stepped
//! sample by sample, the top-left rule as a bias, and a depth plane.
//!
//! Edge `a → b` of a positive triangle (see `setup`) has the edge function
//! `E(X, Y) = (xb − xa)(Y − ya) − (yb − ya)(X − xa)`, positive inside. A sample
//! exactly on an edge (`E = 0`) belongs to the triangle only if the edge is a top
//! edge (horizontal, interior below: `dy = 0, dx > 0`) or a left edge (`dy < 0`);
//! subtracting 1 from the other edges' functions turns that into a plain `≥ 0`
//! test. Coordinates are fixed point with 8 bits, so products need i64; within a
//! box where an edge's values fit i32 (small triangles) the row is stepped in i32.
//!
//! What depends only on the triangle (which edges are top or left, the slopes of
//! the depth plane) is set up once per triangle in `setup`; a tile evaluates the
//! edges and the plane at its first sample. Boxes of at most 4×4 samples (most
//! triangles of a dense mesh) are walked sample by sample without row masks.

use super::grid::SampleGrid;
use super::setup::{DepthSlopes, MASK_SIDE, REPEAT_ROWS, SetupTriangle};

#[cfg(test)]
#[path = "tile_equivalence.rs"]
mod equivalence;

/// Receives the covered samples of a triangle, one row at a time.
pub(crate) trait SampleSink {
    /// Samples `base + c` of the tile buffer for `c < covered.len()`: covered where
    /// `covered[c] == 1`, at depth `row_depth + per_column · c`, by triangle `id`.
    fn cover_row(&mut self, base: usize, covered: &[u32], row_depth: f32, per_column: f32, id: u32);

    /// Sample `index` of the tile buffer, at depth `depth` (not yet clamped), by
    /// triangle `id` when `covered`: the same as [`SampleSink::cover_row`] with a row
    /// of one sample whose depth works out to `depth`.
    fn cover_sample(&mut self, index: usize, covered: bool, depth: f32, id: u32);
}

/// The longest tile row: 64 pixels × 4 samples.
pub(crate) const MAX_ROW: usize = 256;
/// A row of "all covered".
static ALL_COVERED: [u32; MAX_ROW] = [1; MAX_ROW];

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
    /// Edge `a → b` at fixed-point position `(x, y)`, stepping `step` per sample;
    /// `top_left` from the triangle's setup.
    #[inline]
    fn new(xa: i32, ya: i32, xb: i32, yb: i32, top_left: bool, (x, y): (i64, i64), step: i64) -> Self {
        let dx = i64::from(xb) - i64::from(xa);
        let dy = i64::from(yb) - i64::from(ya);
        let bias = i64::from(!top_left);
        // |dx|, |dy| < 2^24 and |x − xa|, |y − ya| < 2^24 (guard band), so this fits i64.
        let origin = dx * (y - i64::from(ya)) - dy * (x - i64::from(xa)) - bias;
        Self { origin, step_x: -dy * step, step_y: dx * step }
    }

    /// The three edges of `t` (edge k opposite corner k) at fixed-point position `at`.
    #[inline]
    fn of_triangle(t: &SetupTriangle, at: (i64, i64), step: i64) -> [Self; 3] {
        let [x0, x1, x2] = t.x;
        let [y0, y1, y2] = t.y;
        let top_left = |k: u8| t.top_left & (1 << k) != 0;
        [
            Edge::new(x1, y1, x2, y2, top_left(0), at, step),
            Edge::new(x2, y2, x0, y0, top_left(1), at, step),
            Edge::new(x0, y0, x1, y1, top_left(2), at, step),
        ]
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
/// Always inlined, so it compiles into each instruction set's copy of its caller:
/// the renderer calls it inside one [`super::simd::vectorized`] context per tile row
/// (see `tile_row`), with no dispatch per triangle; elsewhere it runs on the baseline.
#[inline(always)]
pub(crate) fn rasterize<S: SampleSink>(
    triangle: &SetupTriangle,
    tile: &TileRect,
    grid: &SampleGrid,
    id: u32,
    mask: &mut [u32; MAX_ROW],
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
    let first = (sy0 - tile.y0) as usize * tile.stride + (sx0 - tile.x0) as usize;
    let columns = (sx1 - sx0 + 1) as usize;
    let rows = (sy1 - sy0 + 1) as usize;
    if triangle.coverage != 0 {
        // Setup found the covered samples of this small box: only they are visited.
        let plane = DepthPlane::new(triangle, x, y, step);
        let samples = SampleBox { first, columns, rows, stride: tile.stride };
        let offset = (sx0 - bx0, sy0 - by0);
        rasterize_covered(triangle.coverage, offset, &plane, &samples, id, sink);
        return;
    }
    let mut edges = Edge::of_triangle(triangle, (x, y), step);
    if columns <= TINY_SIDE && rows <= TINY_SIDE {
        // The plane costs a few multiplies now that its slopes are set up once.
        let plane = DepthPlane::new(triangle, x, y, step);
        let samples = SampleBox { first, columns, rows, stride: tile.stride };
        rasterize_tiny(&edges, &plane, &samples, id, sink);
        return;
    }
    let (w, h) = (i64::from(sx1 - sx0), i64::from(sy1 - sy0));
    let mut fully_inside = true;
    let mut fits_i32 = true;
    for edge in &mut edges {
        let (low, high) = edge.range(w, h);
        if high < 0 {
            return; // the whole box is outside this edge
        }
        if low >= 0 {
            // Inside this edge everywhere in the box: test it no more.
            *edge = Edge { origin: 0, step_x: 0, step_y: 0 };
        } else {
            fully_inside = false;
            fits_i32 &= low >= i64::from(i32::MIN / 2) && high <= i64::from(i32::MAX / 2);
        }
    }
    // The depth plane: moved to the box only once a row has a covered sample.
    let mut depth: Option<DepthPlane> = None;
    let mut row_start = [edges[0].origin, edges[1].origin, edges[2].origin];
    for row in 0..rows {
        let base = first + row * tile.stride;
        // `any_covered`: the OR of the row's mask, gathered while it is computed.
        let (covered, any_covered): (&[u32], u32) = if fully_inside {
            (&ALL_COVERED[..columns], 1)
        } else if fits_i32 {
            // In range by the check above: every value in the box fits i32.
            let start = row_start.map(|e| e as i32);
            let steps = [edges[0].step_x as i32, edges[1].step_x as i32, edges[2].step_x as i32];
            let any = row_mask_i32(start, steps, &mut mask[..columns]);
            (&mask[..columns], any)
        } else {
            let any = row_mask_i64(
                row_start,
                [edges[0].step_x, edges[1].step_x, edges[2].step_x],
                &mut mask[..columns],
            );
            (&mask[..columns], any)
        };
        if any_covered != 0 {
            let plane = *depth.get_or_insert_with(|| DepthPlane::new(triangle, x, y, step));
            let row_depth = plane.origin + plane.per_row * row as f32;
            sink.cover_row(base, covered, row_depth, plane.per_column, id);
        }
        for (value, edge) in row_start.iter_mut().zip(&edges) {
            *value += edge.step_y;
        }
    }
}

/// Coverage of one row: 1 where all three edge functions are ≥ 0 (their OR has a
/// clear sign bit); returns the OR of the row (0: nothing covered). Written flat so
/// it vectorises: small triangles take this path.
#[inline(always)]
fn row_mask_i32(start: [i32; 3], steps: [i32; 3], out: &mut [u32]) -> u32 {
    let [mut e0, mut e1, mut e2] = start;
    let mut any = 0;
    for covered in out {
        *covered = u32::from((e0 | e1 | e2) >= 0);
        any |= *covered;
        // The value after the last column is never used and may leave the range.
        e0 = e0.wrapping_add(steps[0]);
        e1 = e1.wrapping_add(steps[1]);
        e2 = e2.wrapping_add(steps[2]);
    }
    any
}

/// The same as [`row_mask_i32`] for edge values beyond i32 (huge triangles).
#[inline(always)]
fn row_mask_i64(start: [i64; 3], steps: [i64; 3], out: &mut [u32]) -> u32 {
    let [mut e0, mut e1, mut e2] = start;
    let mut any = 0;
    for covered in out {
        *covered = u32::from((e0 | e1 | e2) >= 0);
        any |= *covered;
        e0 += steps[0];
        e1 += steps[1];
        e2 += steps[2];
    }
    any
}

/// Depth as a plane over sample indices, relative to the box origin.
#[derive(Debug, Clone, Copy)]
struct DepthPlane {
    origin: f32,
    per_column: f32,
    per_row: f32,
}

impl DepthPlane {
    /// The triangle's plane ([`DepthSlopes`], set up once) moved to the sample at
    /// fixed-point `(x, y)`: evaluated in f64, so exact to f32.
    #[inline]
    fn new(t: &SetupTriangle, x: i64, y: i64, step: i64) -> Self {
        let DepthSlopes { per_x, per_y } = t.depth;
        let (x0, y0) = (f64::from(t.x[0]), f64::from(t.y[0]));
        let origin = f64::from(t.z0) + per_x * (x as f64 - x0) + per_y * (y as f64 - y0);
        let step = step as f64;
        Self { origin: origin as f32, per_column: (per_x * step) as f32, per_row: (per_y * step) as f32 }
    }
}

/// Boxes at most this many samples wide and high (most triangles of a dense mesh)
/// are walked sample by sample, without row masks: for so few columns the vector
/// row loops are all set-up and remainder. (8 measured the same: 0.3 % fewer
/// instructions on a 1M-triangle frame, 0.1 % more on a 4k-triangle sphere.)
const TINY_SIDE: usize = 4;

/// Where a box of samples lies in the tile buffer.
struct SampleBox {
    /// Buffer index of its first sample.
    first: usize,
    columns: usize,
    rows: usize,
    stride: usize,
}

/// A small box, one sample at a time: the same coverage as the row masks (all three
/// edge values ≥ 0, their OR has a clear sign bit) and the same depth arithmetic as
/// [`SampleSink::cover_row`], so the same bits. Branch-free per sample: whether a
/// sample of a sliver is covered is what a branch predictor cannot guess. (Testing
/// the whole box's coverage first, to skip the depth of boxes that cover nothing,
/// measured 6 % more instructions on a 1M-triangle frame.)
#[inline(always)]
fn rasterize_tiny<S: SampleSink>(
    edges: &[Edge; 3],
    plane: &DepthPlane,
    b: &SampleBox,
    id: u32,
    sink: &mut S,
) {
    let mut row_start = [edges[0].origin, edges[1].origin, edges[2].origin];
    for row in 0..b.rows {
        let row_depth = plane.origin + plane.per_row * row as f32;
        let [mut e0, mut e1, mut e2] = row_start;
        let base = b.first + row * b.stride;
        for column in 0..b.columns {
            // i64 throughout: exact in the guard band, so no range check is needed.
            let covered = (e0 | e1 | e2) >= 0;
            let z = row_depth + plane.per_column * (column as i32) as f32;
            sink.cover_sample(base + column, covered, z, id);
            e0 += edges[0].step_x;
            e1 += edges[1].step_x;
            e2 += edges[2].step_x;
        }
        for (value, edge) in row_start.iter_mut().zip(edges) {
            *value += edge.step_y;
        }
    }
}

/// The samples of a small box whose coverage setup computed
/// ([`SetupTriangle::coverage`]), only the covered ones: the same depth arithmetic
/// as [`rasterize_tiny`] (so the same bits), and an uncovered sample there changes
/// nothing, so skipping it changes nothing either. `offset` is the box's first sample
/// relative to the triangle's bounding box, which the mask's bits are relative to (a
/// tile cuts the box of a triangle that crosses its border).
#[inline(always)]
fn rasterize_covered<S: SampleSink>(
    coverage: u16,
    (dx, dy): (u32, u32),
    plane: &DepthPlane,
    b: &SampleBox,
    id: u32,
    sink: &mut S,
) {
    let side = MASK_SIDE;
    // The mask's bits of the box: `columns` bits from `dx` in each of `rows` rows from
    // `dy` (every block is four bits wide, so the product carries into no other block).
    let row_bits = ((1u32 << b.columns) - 1) << dx;
    let window = row_bits * (REPEAT_ROWS[b.rows] << (side * dy));
    let mut bits = u32::from(coverage) & window;
    while bits != 0 {
        let bit = bits.trailing_zeros();
        bits &= bits - 1;
        // Invariant: the bit is in the window, so these are the box's row and column.
        let (row, column) = ((bit / side - dy) as usize, (bit % side - dx) as usize);
        let row_depth = plane.origin + plane.per_row * row as f32;
        let z = row_depth + plane.per_column * (column as i32) as f32;
        sink.cover_sample(b.first + row * b.stride + column, true, z, id);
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
    #[inline(always)]
    fn cover_row(&mut self, base: usize, covered: &[u32], row_depth: f32, per_column: f32, id: u32) {
        let n = covered.len();
        let depths = &mut self.depth[base..base + n];
        let ids = &mut self.ids[base..base + n];
        // Selects written as bit masks (all ones where the sample passes): the same
        // values as `if pass { z } else { old }`, and plain SSE2 and/andnot/or, so
        // the loop vectorises with whole-vector stores instead of a store per lane.
        for column in 0..n {
            // Clamped to the depth range here, so the resolve can copy depths as they are
            // (rounding can put a sample at an edge a hair outside 0..=1).
            // column < MAX_ROW: through i32 the same exact f32, and a conversion SSE
            // vectorises (usize → f32 is not a single instruction).
            let z = (row_depth + per_column * (column as i32) as f32).clamp(0.0, 1.0);
            // Strictly nearer wins: on a tie the earlier triangle stays (submission order).
            let pass = (covered[column] != 0) & (z < depths[column]);
            let keep = u32::from(pass).wrapping_sub(1); // 0 where it passes
            depths[column] = f32::from_bits((z.to_bits() & !keep) | (depths[column].to_bits() & keep));
            ids[column] = (id & !keep) | (ids[column] & keep);
        }
    }

    #[inline(always)]
    fn cover_sample(&mut self, index: usize, covered: bool, depth: f32, id: u32) {
        // As one column of `cover_row`: clamped, strictly nearer wins, selects as masks.
        let z = depth.clamp(0.0, 1.0);
        let old = self.depth[index];
        let keep = u32::from(covered & (z < old)).wrapping_sub(1); // 0 where it passes
        self.depth[index] = f32::from_bits((z.to_bits() & !keep) | (old.to_bits() & keep));
        self.ids[index] = (id & !keep) | (self.ids[index] & keep);
    }
}

//! Rasterizing one triangle inside one tile: integer edge functions stepped
//! sample by sample, the top-left rule as a bias, and a depth plane.
//!
//! Edge `a → b` of a positive triangle (see `setup`) has the edge function
//! `E(X, Y) = (xb − xa)(Y − ya) − (yb − ya)(X − xa)`, positive inside. A sample
//! exactly on an edge (`E = 0`) belongs to the triangle only if the edge is a top
//! edge (horizontal, interior below: `dy = 0, dx > 0`) or a left edge (`dy < 0`);
//! subtracting 1 from the other edges' functions turns that into a plain `≥ 0`
//! test. Coordinates are fixed point with 8 bits, so products need i64.
//!
//! What depends only on the triangle (which edges are top or left, the slopes of
//! the depth plane) is set up once per triangle in `setup`; a tile evaluates the
//! edges and the plane at its first sample. Boxes of at most 4×4 samples (most
//! triangles of a dense mesh) come with their coverage mask from `setup`, and only
//! its covered samples are visited (a bigger box that a tile cuts as small is
//! walked sample by sample); bigger ones row by row,
//! each row's covered span found from the edges in integer arithmetic (so no
//! per-sample edge test and no uncovered sample reaches the depth test).

use glam::Vec4;

use super::grid::SampleGrid;
use super::setup::{DepthSlopes, MASK_SIDE, REPEAT_ROWS, SetupTriangle};

#[cfg(test)]
#[path = "tile_equivalence.rs"]
mod equivalence;

/// Receives the covered samples of a triangle, one row at a time.
pub(crate) trait SampleSink {
    /// Samples `base + c` of the tile buffer for `start ≤ c < end`, all covered, at
    /// depth `row_depth + per_column · c` (in f32, `c` converted exactly), by
    /// triangle `id`: the same as [`SampleSink::cover_sample`] of each.
    #[inline(always)]
    fn cover_span(
        &mut self,
        base: usize,
        start: usize,
        end: usize,
        row_depth: f32,
        per_column: f32,
        id: u32,
    ) {
        for column in start..end {
            // column < 2^10: through i32 the same exact f32.
            self.cover_sample(base + column, true, row_depth + per_column * (column as i32) as f32, id);
        }
    }

    /// Sample `index` of the tile buffer, at depth `depth` (not yet clamped), by
    /// triangle `id` when `covered`.
    fn cover_sample(&mut self, index: usize, covered: bool, depth: f32, id: u32);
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
///
/// Boxes bigger than the tiny ones are walked as spans: each row's covered columns
/// are the interval every edge allows, stepped exactly from row to row
/// ([`ColumnBound`]), so only covered samples reach the depth test, with no mask
/// written and read back. The coverage is the same as testing `E ≥ 0` per sample.
#[inline(always)]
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
    // Box rows `row_first..=row_last` can hold covered samples; horizontal edges
    // (no change along a row) narrow them, the others bound each row's columns.
    let (mut row_first, mut row_last) = (0, h);
    for edge in &mut edges {
        let (low, high) = edge.range(w, h);
        if high < 0 {
            return; // the whole box is outside this edge
        }
        if low >= 0 {
            // Inside this edge everywhere in the box: test it no more.
            *edge = Edge { origin: 0, step_x: 0, step_y: 0 };
        } else if edge.step_x == 0 {
            // Covered rows r: origin + step_y·r ≥ 0, with step_y ≠ 0 (else low = high ≥ 0).
            let divisor = edge.step_y.abs();
            let floor = edge.origin.div_euclid(divisor);
            if edge.step_y > 0 {
                row_first = row_first.max(-floor);
            } else {
                row_last = row_last.min(floor);
            }
        }
    }
    if row_first > row_last {
        return;
    }
    // At most two edges bound a row from the left and two from the right, and three
    // in all: the three edges' `step_x` sum to zero, so they do not all share a
    // sign. The walk is compiled for one and one, two and one, one and two bounds,
    // so only bounds that exist are stepped; a missing one is padded with a bound
    // that never binds (a lower bound of 0, an upper one beyond the box).
    let mut lower = [ColumnBound::NONE_BELOW; 2];
    let mut upper = [ColumnBound::NONE_ABOVE; 2];
    let (mut lowers, mut uppers) = (0, 0);
    for edge in &edges {
        let at_first_row = edge.origin + edge.step_y * row_first;
        if edge.step_x > 0 {
            lower[lowers] = ColumnBound::new(at_first_row, edge.step_x, edge.step_y);
            lowers += 1;
        } else if edge.step_x < 0 {
            upper[uppers] = ColumnBound::new(at_first_row, edge.step_x, edge.step_y);
            uppers += 1;
        }
    }
    let walk = SpanWalk { triangle, x, y, step, first, stride: tile.stride, w, rows: row_first..=row_last };
    match (lowers, uppers) {
        (2, _) => walk.run([lower[0], lower[1]], [upper[0]], id, sink),
        (_, 2) => walk.run([lower[0]], [upper[0], upper[1]], id, sink),
        _ => walk.run([lower[0]], [upper[0]], id, sink),
    }
}

/// What the row loop of a big box needs besides its column bounds.
struct SpanWalk<'t> {
    triangle: &'t SetupTriangle,
    /// Fixed-point position of the box's first sample, and the sample step.
    x: i64,
    y: i64,
    step: i64,
    /// Buffer index of the box's first sample, and the buffer stride.
    first: usize,
    stride: usize,
    /// The box's last column (its first is 0).
    w: i64,
    /// The box rows that may hold covered samples.
    rows: std::ops::RangeInclusive<i64>,
}

impl SpanWalk<'_> {
    /// Walks the rows: each row's covered columns are those every bound allows,
    /// `lower` from the left and `upper` from the right (each at the first row of
    /// `rows`), and they go to `sink` as one span.
    ///
    /// The loop's shape is fixed by `L` and `U` (1 or 2 each): the bounds are
    /// stepped one by one, not through an iterator over both arrays (a chained
    /// iterator was compiled as a loop over stack memory, ~17 instructions a bound
    /// and row), so they stay in registers.
    #[inline(always)]
    fn run<S: SampleSink, const L: usize, const U: usize>(
        self,
        mut lower: [ColumnBound; L],
        mut upper: [ColumnBound; U],
        id: u32,
        sink: &mut S,
    ) {
        let SpanWalk { triangle, x, y, step, first, stride, w, rows } = self;
        // The depth plane moved to the box, before the loop: almost every walk
        // covers some sample (98 % on a 4k-triangle sphere), and a plane made
        // on the first covered row cost a test per row and kept its slopes out
        // of the registers.
        let plane = DepthPlane::new(triangle, x, y, step);
        // Invariant: `base` is the buffer index of column 0 of box row `row`.
        let mut base = first + *rows.start() as usize * stride;
        for row in *rows.start()..*rows.end() + 1 {
            // Covered columns lo..=hi: −floor for the lower bounds, floor for the upper.
            let lo = lower.iter().fold(0, |lo, bound| lo.max(-bound.floor));
            let hi = upper.iter().fold(w, |hi, bound| hi.min(bound.floor));
            if lo <= hi {
                // row < 2^10: exact in f32, the same value as the old per-row conversion.
                let row_depth = plane.origin + plane.per_row * row as f32;
                sink.cover_span(base, lo as usize, hi as usize + 1, row_depth, plane.per_column, id);
            }
            for bound in &mut lower {
                bound.step();
            }
            for bound in &mut upper {
                bound.step();
            }
            base += stride;
        }
    }
}

/// One edge's bound on the covered columns of a box row, stepped exactly from row
/// to row. With `e + step_x · c` the edge's value at column `c` of the row and
/// `d = |step_x| > 0`, it keeps `floor = ⌊e / d⌋` and `rest = e − d · floor ∈ [0, d)`:
/// the edge covers `c ≥ −floor` when `step_x > 0` and `c ≤ floor` when `step_x < 0`.
/// One row down `e` grows by `step_y = d · quotient + remainder`
/// (`0 ≤ remainder < d`), so `floor` grows by `quotient`, and by one more when
/// `rest + remainder` reaches `d` (Bresenham's stepping: integer and exact).
#[derive(Debug, Clone, Copy)]
struct ColumnBound {
    floor: i64,
    rest: i64,
    divisor: i64,
    quotient: i64,
    remainder: i64,
}

impl ColumnBound {
    /// A lower bound that never binds (`−floor = 0`, constant).
    const NONE_BELOW: Self = Self { floor: 0, rest: 0, divisor: 1, quotient: 0, remainder: 0 };
    /// An upper bound that never binds (beyond any box, constant).
    const NONE_ABOVE: Self = Self { floor: i64::MAX / 2, ..Self::NONE_BELOW };

    /// The bound of an edge worth `value` at the row's first column, `step_x ≠ 0`.
    #[inline(always)]
    fn new(value: i64, step_x: i64, step_y: i64) -> Self {
        let divisor = step_x.abs();
        Self {
            floor: value.div_euclid(divisor),
            rest: value.rem_euclid(divisor),
            divisor,
            quotient: step_y.div_euclid(divisor),
            remainder: step_y.rem_euclid(divisor),
        }
    }

    /// The bound one row down.
    #[inline(always)]
    fn step(&mut self) {
        // rest + remainder < 2d: one correction at most. Branch-free (a select): the
        // carry of a sloped edge alternates in no pattern a predictor learns. A
        // select rather than `rest -= carry · d`: the multiply was on the chain
        // from one row's `rest` to the next.
        let sum = self.rest + self.remainder;
        let wrapped = sum - self.divisor;
        let carry = wrapped >= 0;
        self.rest = if carry { wrapped } else { sum };
        self.floor += self.quotient + i64::from(carry);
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
/// are walked sample by sample, not as row spans: for so few columns the span
/// bounds are all set-up. (8 measured the same: 0.3 % fewer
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

/// A small box, one sample at a time: the same coverage as the row spans (all three
/// edge values ≥ 0, their OR has a clear sign bit) and the same depth arithmetic as
/// [`SampleSink::cover_span`], so the same bits. Branch-free per sample: whether a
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
///
/// Both buffers hold a tile's samples and [`SPAN_PADDING`] more, whose values are
/// never changed (the last chunk of a span at the tile's last sample reaches them).
pub(crate) struct DepthSink<'a> {
    /// Per-sample depth, `INFINITY` where empty.
    pub depth: &'a mut [f32],
    /// Per-sample triangle id, [`EMPTY`] where empty.
    pub ids: &'a mut [u32],
}

/// The id of no triangle.
pub(crate) const EMPTY: u32 = u32::MAX;

/// The depth of a lane past a span's end: a NaN, so never nearer than a sample's
/// depth (never NaN, and ∞ when empty). All bits set: a select of it is an OR.
const NOT_A_DEPTH: Vec4 = Vec4::splat(f32::from_bits(u32::MAX));

/// Samples per chunk of [`DepthSink::cover_span`]: SSE2's four f32 lanes.
const SPAN_LANES: usize = 4;

/// Samples a [`DepthSink`]'s buffers hold past the tile's last sample: the most a
/// span's last chunk reaches past its end (its masked lanes, left unchanged).
pub(crate) const SPAN_PADDING: usize = SPAN_LANES - 1;

impl SampleSink for DepthSink<'_> {
    /// In chunks of [`SPAN_LANES`] samples from `start`, the last one masked: a
    /// lane past `end` keeps its sample's old depth and id, written back unchanged
    /// (so the buffers need [`SPAN_PADDING`] samples past the tile's last one). No
    /// scalar remainder loop: a span is 4–5 samples on average on a 4k-triangle
    /// sphere, so the remainder was most of its samples.
    #[inline(always)]
    fn cover_span(
        &mut self,
        base: usize,
        start: usize,
        end: usize,
        row_depth: f32,
        per_column: f32,
        id: u32,
    ) {
        // Whole chunks from `start`, the last one reaching at most SPAN_PADDING
        // samples past `end`; at least one, as the span is not empty.
        let chunks = (end - start - 1) / SPAN_LANES + 1;
        let from = base + start;
        let (depths, _) = self.depth[from..][..chunks * SPAN_LANES].as_chunks_mut::<SPAN_LANES>();
        // The ids as f32 lanes: only loaded, selected bitwise and stored, so every
        // bit pattern (EMPTY is a NaN's) goes through unchanged.
        let ids: &mut [f32] = bytemuck::cast_slice_mut(&mut self.ids[from..][..chunks * SPAN_LANES]);
        let (ids, _) = ids.as_chunks_mut::<SPAN_LANES>();
        let id = Vec4::splat(f32::from_bits(id));
        let (row_depth, per_column) = (Vec4::splat(row_depth), Vec4::splat(per_column));
        // Box columns, as f32: integers below 2^11, so exactly the old `column as
        // f32` of each lane, and the sums stepping them are exact.
        let end_column = Vec4::splat(end as f32);
        let mut columns = Vec4::splat(start as f32) + Vec4::new(0.0, 1.0, 2.0, 3.0);
        for (depths, ids) in depths.iter_mut().zip(ids.iter_mut()) {
            // `z.clamp(0.0, 1.0)` of each lane: `max(0, z)` then `min(1, ·)` in
            // SSE's operand order keep a NaN as `clamp` does (and −0 as −0), so
            // the resolve can copy depths as they are (rounding can put a sample
            // at an edge a hair outside 0..=1).
            let z = Vec4::ONE.min(Vec4::ZERO.max(row_depth + per_column * columns));
            // A lane past the span's end gets a NaN (all bits set: an OR with the
            // compare's mask), which is nearer than nothing.
            let z = Vec4::select(columns.cmpge(end_column), NOT_A_DEPTH, z);
            let old = Vec4::from_array(*depths);
            // Strictly nearer wins: on a tie the earlier triangle stays (submission
            // order). `z.min(old)` is SSE's `z < old ? z : old`: the select itself.
            let pass = z.cmplt(old);
            *depths = z.min(old).to_array();
            *ids = Vec4::select(pass, id, Vec4::from_array(*ids)).to_array();
            columns += Vec4::splat(SPAN_LANES as f32);
        }
    }

    #[inline(always)]
    fn cover_sample(&mut self, index: usize, covered: bool, depth: f32, id: u32) {
        // As one column of `cover_span`: clamped, strictly nearer wins, selects as masks.
        let z = depth.clamp(0.0, 1.0);
        let old = self.depth[index];
        let keep = u32::from(covered & (z < old)).wrapping_sub(1); // 0 where it passes
        self.depth[index] = f32::from_bits((z.to_bits() & !keep) | (old.to_bits() & keep));
        self.ids[index] = (id & !keep) | (self.ids[index] & keep);
    }
}

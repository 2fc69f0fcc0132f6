//! Triangle setup: clipping when needed, fixed-point winding and culling, the
//! sample bounding box, the material of each triangle, and what every tile it
//! touches would otherwise recompute: its edges' fill-rule bits and the slopes of
//! its depth plane.
//!
//! Orientation: with y down, `area2 = (x1−x0)(y2−y0) − (y1−y0)(x2−x0)` is negative
//! for triangles that are counter-clockwise in NDC (front faces). Kept triangles
//! are reordered so that `area2 > 0`; then a sample is inside when all three edge
//! functions are `≥ 0` after the top-left bias (see `tile`).

use glam::{IVec4, Vec3, Vec4, Vec4Swizzles};

use super::Cull;
use super::clip::{self, Outcode};
use super::grid::{SampleGrid, sample_span};
use super::pool::Pool;
use super::simd::Avx2;
use super::vertex::{ClipVertices, ScreenVertex, to_screen};
use super::viewport::{GUARD_BAND_PX, SUBPIXEL_ONE, Viewport};
use crate::mesh::Part;

/// How a set-up triangle's corners relate to the corners of its source triangle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Corners {
    /// Corner k is source corner k.
    Same,
    /// Corners 1 and 2 are swapped.
    Swapped,
    /// Clipped: index into the chunk's table of corner weights.
    Clipped(u32),
}

/// A triangle ready for rasterization.
///
/// # Guarantees
/// `area2 > 0`; coordinates lie within the guard band, so every edge-function
/// product fits i64; `bbox` is a non-empty sample rectangle inside the image;
/// `z0`, `depth` and `top_left` are those of these corners.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SetupTriangle {
    /// Fixed-point x of the corners.
    pub x: [i32; 3],
    /// Fixed-point y of the corners.
    pub y: [i32; 3],
    /// NDC depth of the first corner.
    pub z0: f32,
    /// How depth changes over the screen, set up once here so that a tile only
    /// moves the plane to its first sample. Apart from `z0` so that no padding
    /// grows the struct: a dense mesh streams every triangle from memory.
    pub depth: DepthSlopes,
    /// 1/w of the corners.
    pub inv_w: [f32; 3],
    /// Twice the signed area in fixed-point units squared, > 0.
    pub area2: i64,
    /// Inclusive sample bounding box: min x, min y, max x, max y.
    pub bbox: [u16; 4],
    /// Which draw item it belongs to.
    pub item: u32,
    /// Its triangle index in the item's mesh.
    pub triangle: u32,
    /// Its material index in the item's resolved material list.
    pub material: u32,
    /// How its corners map to the source triangle.
    pub corners: Corners,
    /// Seen from behind (clockwise in NDC).
    pub back_facing: bool,
    /// Bit k set: edge k (opposite corner k) is a top or left edge, so a sample
    /// exactly on it is inside (see `tile`). Set up once: its test is branchy.
    pub top_left: u8,
    /// For a bounding box of at most [`MASK_SIDE`] samples a side, which of its
    /// samples are inside ([`coverage_mask`]): bit `MASK_SIDE·r + c` for sample
    /// `(bbox[0] + c, bbox[1] + r)`. Never 0 then, since a tiny triangle that covers
    /// no sample is dropped here. 0 for a larger box, whose tiles test the edges.
    pub coverage: u16,
}

/// The largest bounding box side, in samples, whose coverage setup computes once
/// ([`SetupTriangle::coverage`]): four rows of four bits fill a `u16`, and the
/// tile's small-box walk takes boxes of up to this size.
pub(crate) const MASK_SIDE: u32 = 4;

/// The slopes of a triangle's depth plane: `z(X, Y) = z0 + per_x (X − x0) + per_y (Y − y0)`
/// at fixed-point position `(X, Y)`, with `(x0, y0, z0)` its first corner.
///
/// The slopes are f64 so that the plane evaluated anywhere in the guard band is
/// exact to f32; a tile evaluates it at its first sample (`tile::DepthPlane`), with
/// the very operations it used when it also computed the slopes, so the depths
/// are the same bits as when every tile set the plane up itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct DepthSlopes {
    /// Change of depth per fixed-point unit to the right.
    pub per_x: f64,
    /// Change of depth per fixed-point unit down.
    pub per_y: f64,
}

impl DepthSlopes {
    /// The slopes of the plane through three corners (fixed-point `x`, `y`, NDC `z`) of a triangle
    /// whose doubled area in fixed-point units is `area2 > 0`.
    #[inline]
    pub fn new(x: [i32; 3], y: [i32; 3], z: [f32; 3], area2: i64) -> Self {
        let [x0, x1, x2] = x.map(f64::from);
        let [y0, y1, y2] = y.map(f64::from);
        let [z0, z1, z2] = z.map(f64::from);
        let inv_area = 1.0 / area2 as f64;
        // z = z0 + b1 (z1 − z0) + b2 (z2 − z0), b1 = E20 / area, b2 = E01 / area.
        let per_x = ((z1 - z0) * (y2 - y0) + (z2 - z0) * (y0 - y1)) * inv_area;
        let per_y = ((z1 - z0) * (x0 - x2) + (z2 - z0) * (x1 - x0)) * inv_area;
        Self { per_x, per_y }
    }
}

/// The top-left bits of a positive triangle's edges: bit k for edge k, which runs
/// from corner k+1 to corner k+2. With y down, edge `a → b` is a top edge when it is
/// horizontal with the interior below (`dy = 0, dx > 0`) and a left edge when `dy < 0`.
///
/// Coordinates must be at most 2^24 in magnitude (the guard band keeps them below
/// 2^23): then they are exact in f32, and so are the signs and zeros of their
/// differences, which is all the test looks at.
#[cfg(test)]
pub(crate) fn top_left_bits(x: [i32; 3], y: [i32; 3]) -> u8 {
    let edges = EdgeLanes::new(x, y);
    edges.top_left()
}

/// A triangle's three edges in three f32 lanes: lane k is edge k, from corner
/// a = k+1 to corner b = k+2 (lane 3 is unused). Set up once for the top-left test
/// and the coverage mask, so that both cost a few vector instructions.
#[derive(Clone, Copy)]
struct EdgeLanes {
    /// Corner a's fixed-point x and y.
    xa: Vec4,
    ya: Vec4,
    /// `b − a`.
    dx: Vec4,
    dy: Vec4,
}

impl EdgeLanes {
    /// The edges of corners `(x, y)`, each coordinate at most 2^24 in magnitude so
    /// that it is exact in f32.
    #[inline(always)]
    fn new(x: [i32; 3], y: [i32; 3]) -> Self {
        let px = IVec4::new(x[0], x[1], x[2], 0).as_vec4();
        let py = IVec4::new(y[0], y[1], y[2], 0).as_vec4();
        // Corners (1, 2, 0) and (2, 0, 1): two shuffles each.
        let (xa, ya) = (px.yzxw(), py.yzxw());
        Self { xa, ya, dx: px.zxyw() - xa, dy: py.zxyw() - ya }
    }

    /// [`top_left_bits`]: three compares in three lanes. A difference of two exact
    /// integers rounds (when above 2^24) to a value of the same sign, and to zero
    /// only when they are equal.
    #[inline(always)]
    fn top_left(&self) -> u8 {
        let left = self.dy.cmplt(Vec4::ZERO);
        let top = self.dy.cmpeq(Vec4::ZERO) & self.dx.cmpgt(Vec4::ZERO);
        // Lane 3 is 0 − 0 in both: never left, never top.
        (left | top).bitmask() as u8
    }
}

/// Which samples of the box of `columns × rows` samples (each at most [`MASK_SIDE`])
/// whose first sample is at fixed-point `(x, y)` the positive triangle `(xs, ys)`
/// covers: bit `MASK_SIDE·r + c` for the sample `c` columns right and `r` rows down,
/// `step` fixed-point units apart. The box's first sample must lie within the
/// corners' x and y ranges (as the first sample of a bounding box does).
///
/// Exactly the tiles' test (see `tile`): each edge function with the top-left bias
/// of `top_left` must be `≥ 0`. The edge values are integers, computed exactly;
/// stepping from the first sample gives the bits a tile gets from its own box origin.
/// `spans` are the corners' extents in x and y (max − min), which the caller has.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn coverage_mask(
    xs: [i32; 3],
    ys: [i32; 3],
    edges: &EdgeLanes,
    top_left: u8,
    (x, y): (i64, i64),
    step: i64,
    (columns, rows): (u32, u32),
    (x_span, y_span): (i64, i64),
) -> u16 {
    let mask = if x_span <= EXACT_SPAN && y_span <= EXACT_SPAN && step <= 256 {
        mask_in_f32(edges, top_left, (x, y), step, rows)
    } else {
        mask_in_i64(xs, ys, top_left, (x, y), step, rows)
    };
    // Invariant: columns ≤ MASK_SIDE, so the shift is at most 4. Rows past the box
    // are cut off too (neither walk computes them, but the window says so).
    let window = ((1u32 << columns) - 1) * REPEAT_ROWS[rows as usize];
    (mask & window) as u16
}

/// The corners' extent (fixed-point units, x and y) up to which the edge values of
/// a 4×4 box are exact in f32. Every sample of the box lies within `span + 3·step`
/// of every corner (its first sample lies within the corners' range), and `|dx|`,
/// `|dy| ≤ span`, so `|E| ≤ 2·2048·(2048 + 3·256) + 1 < 2^24`, and each of the two
/// products in it is below 2^23: every value, and every partial sum on the way
/// (each is the edge value at some sample of the box), is an integer f32
/// represents exactly, and f32 add, subtract, multiply and compare on such integers
/// are the integer ones.
pub(crate) const EXACT_SPAN: i64 = 2048;

/// `TOP_LEFT_BIAS[bits]`: the fill-rule bias of edges 0, 1, 2 in lanes 0, 1, 2 for
/// [`SetupTriangle::top_left`] bits `bits`: 1 for an edge that is neither top nor left.
const TOP_LEFT_BIAS: [Vec4; 8] = {
    const fn bias(bits: u32, k: u32) -> f32 {
        if bits & (1 << k) == 0 { 1.0 } else { 0.0 }
    }
    let mut table = [Vec4::ZERO; 8];
    let mut bits = 0;
    while bits < 8 {
        table[bits as usize] = Vec4::new(bias(bits, 0), bias(bits, 1), bias(bits, 2), 0.0);
        bits += 1;
    }
    table
};

/// [`coverage_mask`] of the first `rows` (≤ 4) rows of a 4×4 box (before its
/// window) for corners whose extent keeps every value exact in f32 (see
/// [`EXACT_SPAN`]): the three edges set up in three lanes at once, then each row's
/// four samples in four lanes (SSE2 through glam), so a one-pixel triangle costs a
/// few dozen instructions here. Rows past `rows` are not walked: their bits are 0.
#[inline(always)]
fn mask_in_f32(edges: &EdgeLanes, top_left: u8, (x, y): (i64, i64), step: i64, rows: u32) -> u32 {
    // Corner a relative to the first sample: exact integers below 2^24 here, as the
    // corners and the sample are, so the f32 difference is the integer one.
    let xa = edges.xa - Vec4::splat(x as f32);
    let ya = edges.ya - Vec4::splat(y as f32);
    let (dx, dy) = (edges.dx, edges.dy);
    // `dx (y − ya) − dy (x − xa) − bias` at the first sample, which is the origin here.
    let origin = dy * xa - dx * ya - TOP_LEFT_BIAS[usize::from(top_left & 7)];
    let step = step as f32;
    let (right, down) = (dy * -step, dx * step);
    let columns = Vec4::new(0.0, 1.0, 2.0, 3.0);
    let mut e0 = Vec4::splat(origin.x) + columns * right.x;
    let mut e1 = Vec4::splat(origin.y) + columns * right.y;
    let mut e2 = Vec4::splat(origin.z) + columns * right.z;
    let (d0, d1, d2) = (Vec4::splat(down.x), Vec4::splat(down.y), Vec4::splat(down.z));
    let mut mask = 0;
    // Invariant: rows ≤ MASK_SIDE, so the shifts stay below 16.
    for r in 0..rows {
        // A sample is out when any edge is < 0 (a compare, not the sign bit: an exact
        // zero may come out as −0.0 in f32, and it is inside).
        let outside = e0.min(e1).min(e2).cmplt(Vec4::ZERO).bitmask();
        mask |= (!outside & 0xF) << (MASK_SIDE * r);
        e0 += d0;
        e1 += d1;
        e2 += d2;
    }
    mask
}

/// [`coverage_mask`] in i64, for the rare small boxes of triangles that reach far
/// past them (cut by the image border): exact for every triangle in the guard band.
#[inline(never)]
fn mask_in_i64(xs: [i32; 3], ys: [i32; 3], top_left: u8, (x, y): (i64, i64), step: i64, rows: u32) -> u32 {
    // Edge k runs from corner k+1 to corner k+2: (value at the first sample, step
    // right, step down), as `tile::Edge::new` has them.
    let edge = |k: usize| {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        let dx = i64::from(xs[b]) - i64::from(xs[a]);
        let dy = i64::from(ys[b]) - i64::from(ys[a]);
        let bias = i64::from(top_left & (1 << k) == 0);
        (dx * (y - i64::from(ys[a])) - dy * (x - i64::from(xs[a])) - bias, -dy * step, dx * step)
    };
    let [e0, e1, e2] = [edge(0), edge(1), edge(2)];
    let mut mask = 0u32;
    let mut row = [e0.0, e1.0, e2.0];
    for r in 0..rows {
        for c in 0..MASK_SIDE {
            let c64 = i64::from(c);
            // Negative (sign bit set) if any of the three is.
            let or = (row[0] + c64 * e0.1) | (row[1] + c64 * e1.1) | (row[2] + c64 * e2.1);
            mask |= u32::from(or >= 0) << (MASK_SIDE * r + c);
        }
        row = [row[0] + e0.2, row[1] + e1.2, row[2] + e2.2];
    }
    mask
}

/// `REPEAT_ROWS[n]`: bit 0 of each of the first `n` four-bit rows of a coverage
/// mask, so that `bits · REPEAT_ROWS[n]` repeats a row's bits over `n` rows.
pub(crate) const REPEAT_ROWS: [u32; 5] = [0, 0x1, 0x11, 0x111, 0x1111];

// A dense mesh's frame streams every set-up triangle from memory twice (written
// here, read by each tile it touches): keep it to 96 bytes.
const _: () = assert!(std::mem::size_of::<SetupTriangle>() <= 96);

/// What the setup of one mesh needs to see.
pub(crate) struct SetupInput<'a> {
    /// Index of the draw item.
    pub item: u32,
    /// Three indices per triangle.
    pub indices: &'a [u32],
    /// Its vertices after the vertex stage.
    pub vertices: &'a ClipVertices,
    /// Its parts (for materials).
    pub parts: &'a [Part],
    /// Material index for triangles outside every part.
    pub default_material: u32,
    /// The culling mode.
    pub cull: Cull,
    /// The model matrix mirrors (negative determinant), so screen winding is reversed.
    pub mirrored: bool,
}

/// Set-up triangles of one chunk of source triangles, plus the corner weights of
/// the clipped ones.
#[derive(Debug, Default)]
pub(crate) struct SetupChunk {
    /// In submission order.
    pub triangles: Vec<SetupTriangle>,
    /// Corner weights (source barycentrics) of clipped triangles, per corner.
    pub weights: Vec<[Vec3; 3]>,
}

/// Recycled triangle buffers.
static TRIANGLES: Pool<SetupTriangle> = Pool::new();
/// Room for clipped triangles a chunk's weight buffer starts with.
const CHUNK_WEIGHTS: usize = 256;
/// Recycled corner-weight buffers of clipped triangles.
static WEIGHTS: Pool<[Vec3; 3]> = Pool::new();

impl Drop for SetupChunk {
    fn drop(&mut self) {
        TRIANGLES.give(std::mem::take(&mut self.triangles));
        WEIGHTS.give(std::mem::take(&mut self.weights));
    }
}

/// Extra fixed-point range tolerated for rounding in clipped vertices.
const CLAMP_PX: f32 = GUARD_BAND_PX + 16.0;

/// Sets up triangles `range` of one mesh, eight at a time in AVX2 lanes where the
/// CPU has them (see [`super::simd::wide_setup`]).
///
/// Walks runs of triangles of one material (a mesh of one part is one run), so the
/// loop over a run's triangles has no material lookup; triangles whose corners are
/// all inside (every one of a dense mesh seen whole) take [`setup_triangle`] inline,
/// the rare clipped ones an out-of-line call, so the hot loop keeps its registers.
pub(crate) fn setup_range(
    input: &SetupInput,
    range: std::ops::Range<usize>,
    grid: &SampleGrid,
    viewport: &Viewport,
) -> SetupChunk {
    setup_range_on(input, range, grid, viewport, super::simd::wide_setup())
}

/// [`setup_range`] with the lanes given: eight triangles at a time (AVX2) with
/// `Some`, one at a time without (the tests run both).
pub(crate) fn setup_range_on(
    input: &SetupInput,
    range: std::ops::Range<usize>,
    grid: &SampleGrid,
    viewport: &Viewport,
    wide: Option<Avx2>,
) -> SetupChunk {
    // One copy of the loop per sample count, whose sample step is then a constant,
    // and per instruction set, entered once per chunk.
    let run = RangeSetup { input, range, grid, viewport };
    match (wide, grid.per_axis) {
        #[cfg(target_arch = "x86_64")]
        (Some(simd), 1) => simd.vectorize(WideSetup::<1> { run, simd }),
        #[cfg(target_arch = "x86_64")]
        (Some(simd), 2) => simd.vectorize(WideSetup::<2> { run, simd }),
        #[cfg(target_arch = "x86_64")]
        (Some(simd), _) => simd.vectorize(WideSetup::<4> { run, simd }),
        (_, 1) => setup_range_at::<1>(run, None),
        (_, 2) => setup_range_at::<2>(run, None),
        _ => setup_range_at::<4>(run, None),
    }
}

/// The arguments of [`setup_range_at`].
#[derive(Clone)]
struct RangeSetup<'a, 'i> {
    input: &'a SetupInput<'i>,
    range: std::ops::Range<usize>,
    grid: &'a SampleGrid,
    viewport: &'a Viewport,
}

/// [`setup_range_at`] for [`pulp::x86::V3::vectorize`]: its `call` is the AVX2 copy.
#[cfg(target_arch = "x86_64")]
struct WideSetup<'a, 'i, const PER_AXIS: u32> {
    run: RangeSetup<'a, 'i>,
    simd: Avx2,
}

#[cfg(target_arch = "x86_64")]
impl<const PER_AXIS: u32> pulp::NullaryFnOnce for WideSetup<'_, '_, PER_AXIS> {
    type Output = SetupChunk;

    #[inline(always)]
    fn call(self) -> SetupChunk {
        setup_range_at::<PER_AXIS>(self.run, Some(self.simd))
    }
}

/// [`setup_range`] for a grid of `PER_AXIS` samples per pixel axis, batches of
/// eight inside-triangles in lanes with `wide`.
#[inline(always)]
fn setup_range_at<const PER_AXIS: u32>(run: RangeSetup, wide: Option<Avx2>) -> SetupChunk {
    let RangeSetup { input, range, grid, viewport } = run;
    // Owned here, not behind the chunk, so the push keeps length and pointer in registers.
    let mut triangles = TRIANGLES.take(range.len());
    let mut weights = Vec::new();
    let mut materials = MaterialCursor::new(input.parts, range.start, input.default_material);
    let clamp = clamp_range(viewport);
    let vertices = input.vertices;
    // The three per-vertex lists cut to one length, so one bounds check per index
    // covers all three.
    let count = vertices.outcode.len().min(vertices.screen.len()).min(vertices.clip.len());
    let lists = (&vertices.outcode[..count], &vertices.screen[..count], &vertices.clip[..count]);
    let (outcodes, screens, _) = lists;
    let mut first = range.start;
    while first < range.end {
        let (material, end) = materials.run(first, range.end);
        let source = |triangle: usize| Source {
            item: input.item,
            triangle: triangle as u32,
            material,
            mirrored: input.mirrored,
        };
        let one = |triangle: usize, out: (&mut Vec<SetupTriangle>, &mut Vec<[Vec3; 3]>)| {
            let corners = &input.indices[3 * triangle..3 * triangle + 3];
            setup_one::<PER_AXIS>(corners, lists, source(triangle), input.cull, grid, viewport, clamp, out);
        };
        let mut triangle = first;
        #[cfg(target_arch = "x86_64")]
        if let Some(simd) = wide {
            use super::setup_lanes::{BATCH, setup8};
            let size = (grid.width, grid.height);
            while end - triangle >= BATCH {
                // Invariant: the mesh has three indices per triangle, so this is never None.
                let Some(corners) = input.indices[3 * triangle..].first_chunk::<{ 3 * BATCH }>() else {
                    break;
                };
                let codes = corners.iter().fold(Outcode::EMPTY, |all, &i| all.union(outcodes[i as usize]));
                // Not a closure: it would be compiled without AVX2 (see `setup_lanes::Ops`).
                let batch = if codes.is_empty() {
                    setup8::<PER_AXIS>(simd, screens, corners, input.cull, input.mirrored, size)
                } else {
                    None
                };
                match batch {
                    Some(batch) => batch.push_kept(&mut triangles, |j| source(triangle + j)),
                    // Some corner outside, or a small box of far corners: one by one.
                    None => (triangle..triangle + BATCH).for_each(|t| one(t, (&mut triangles, &mut weights))),
                }
                triangle += BATCH;
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = wide;
        for triangle in triangle..end {
            one(triangle, (&mut triangles, &mut weights));
        }
        first = end;
    }
    SetupChunk { triangles, weights }
}

/// One source triangle, its corner indices `corners`, into `out`: set up inline
/// when its corners are all inside, clipped out of line when it crosses a plane,
/// dropped when it is outside one plane or has a non-finite corner.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn setup_one<const PER_AXIS: u32>(
    corners: &[u32],
    (outcodes, screens, clips): (&[Outcode], &[ScreenVertex], &[Vec4]),
    source: Source,
    cull: Cull,
    grid: &SampleGrid,
    viewport: &Viewport,
    clamp: ((i32, i32), (i32, i32)),
    (triangles, weights): (&mut Vec<SetupTriangle>, &mut Vec<[Vec3; 3]>),
) {
    // Invariant (Mesh guarantees): every index < vertex count.
    let i = [corners[0] as usize, corners[1] as usize, corners[2] as usize];
    let codes = [outcodes[i[0]], outcodes[i[1]], outcodes[i[2]]];
    let all = codes[0].union(codes[1]).union(codes[2]);
    if all.is_empty() {
        let corners = [screens[i[0]], screens[i[1]], screens[i[2]]];
        if let Some(t) = setup_triangle_at::<PER_AXIS>(corners, source, cull, grid) {
            triangles.push(t);
        }
    } else if !all.is_non_finite() && codes[0].intersection(codes[1]).intersection(codes[2]).is_empty() {
        let clipped = [clips[i[0]], clips[i[1]], clips[i[2]]];
        setup_clipped((triangles, weights), clipped, codes, source, cull, grid, viewport, clamp);
    }
    // Otherwise: a non-finite vertex, or all three outside one plane: culled.
}

/// Identity of a source triangle.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Source {
    /// Index of the draw item.
    pub item: u32,
    /// Index of the triangle in the item's mesh.
    pub triangle: u32,
    /// Its material index.
    pub material: u32,
    /// The item's model mirrors.
    pub mirrored: bool,
}

/// Fixed-point clamp range for clipped vertices (x, y).
fn clamp_range(viewport: &Viewport) -> ((i32, i32), (i32, i32)) {
    let fixed = |px: f32| (px * SUBPIXEL_ONE as f32) as i32;
    (
        (fixed(-CLAMP_PX), fixed(viewport.width() as f32 + CLAMP_PX)),
        (fixed(-CLAMP_PX), fixed(viewport.height() as f32 + CLAMP_PX)),
    )
}

/// Clips, fans and sets up the pieces of a triangle that crosses a clip plane,
/// pushing them onto `triangles` and their corner weights onto `weights`. Out of
/// line: rare, and inlined it made the hot loop of [`setup_range`] spill.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn setup_clipped(
    (triangles, weights_out): (&mut Vec<SetupTriangle>, &mut Vec<[Vec3; 3]>),
    clips: [Vec4; 3],
    codes: [Outcode; 3],
    source: Source,
    cull: Cull,
    grid: &SampleGrid,
    viewport: &Viewport,
    ((x_min, x_max), (y_min, y_max)): ((i32, i32), (i32, i32)),
) {
    let polygon = clip::clip_triangle(clips, codes, viewport.guard_band());
    let project = |v: &clip::ClipVertex| {
        let mut s = to_screen(viewport, v.clip);
        // Rounding can leave a clipped vertex a hair outside the planes: clamp so the
        // fixed-point invariants hold whatever the input.
        s.x = s.x.clamp(x_min, x_max);
        s.y = s.y.clamp(y_min, y_max);
        s.z = s.z.clamp(0.0, 1.0);
        (v.clip.w > 0.0 && s.inv_w.is_finite()).then_some(s)
    };
    for k in 1..polygon.len.saturating_sub(1) {
        let fan = [&polygon.vertices[0], &polygon.vertices[k], &polygon.vertices[k + 1]];
        let (Some(a), Some(b), Some(c)) = (project(fan[0]), project(fan[1]), project(fan[2])) else {
            continue;
        };
        let weights = [fan[0].weights, fan[1].weights, fan[2].weights];
        let slot = weights_out.len() as u32;
        if let Some(t) = setup_triangle([a, b, c], source, cull, grid) {
            let ordered = match t.corners {
                Corners::Swapped => [weights[0], weights[2], weights[1]],
                _ => weights,
            };
            if weights_out.capacity() == 0 {
                // Only chunks that clip take a recycled buffer.
                *weights_out = WEIGHTS.take(CHUNK_WEIGHTS);
            }
            weights_out.push(ordered);
            triangles.push(SetupTriangle { corners: Corners::Clipped(slot), ..t });
        }
    }
}

/// Winding, culling and bounding box of one screen triangle; `None` when it is
/// culled, degenerate (zero area) or covers no sample (for a box of more than
/// [`MASK_SIDE`] samples a side: when the box holds none).
#[inline]
pub(crate) fn setup_triangle(
    corners: [ScreenVertex; 3],
    source: Source,
    cull: Cull,
    grid: &SampleGrid,
) -> Option<SetupTriangle> {
    match grid.per_axis {
        1 => setup_triangle_at::<1>(corners, source, cull, grid),
        2 => setup_triangle_at::<2>(corners, source, cull, grid),
        _ => setup_triangle_at::<4>(corners, source, cull, grid),
    }
}

/// [`setup_triangle`] on a grid of `PER_AXIS` (1, 2 or 4) samples per pixel axis.
///
/// The hot path of a dense mesh: the sample step a constant (spans and positions
/// are shifts by an immediate, which also frees the register a variable shift
/// ties up), culling a select, the top-left bits and the coverage mask from one
/// set of edge lanes, the depth slopes (an f64 division) only once the triangle is
/// kept. `setup_equivalence.rs` holds it to the straightforward version it
/// replaced, field for field and bit for bit.
#[inline(always)]
fn setup_triangle_at<const PER_AXIS: u32>(
    corners: [ScreenVertex; 3],
    source: Source,
    cull: Cull,
    grid: &SampleGrid,
) -> Option<SetupTriangle> {
    // Invariant: the grid is one of PER_AXIS samples per axis (the callers dispatch on it).
    debug_assert_eq!(grid.per_axis, PER_AXIS);
    let step = SUBPIXEL_ONE / PER_AXIS as i32;
    let (half, step_shift) = (step / 2, step.trailing_zeros());
    let [a, b, c] = corners;
    let area2 = (i64::from(b.x) - i64::from(a.x)) * (i64::from(c.y) - i64::from(a.y))
        - (i64::from(b.y) - i64::from(a.y)) * (i64::from(c.x) - i64::from(a.x));
    if area2 == 0 {
        return None;
    }
    // Winding is defined in object space: a mirroring model reverses it on screen.
    let back_facing = (area2 > 0) != source.mirrored;
    // Loop-invariant tests of the mode, which the caller's loop hoists.
    let (cull_back, cull_front) = (cull == Cull::Back, cull == Cull::Front);
    if (back_facing & cull_back) | (!back_facing & cull_front) {
        return None;
    }
    // Make every kept triangle positive by swapping corners 1 and 2 of negative ones.
    // A branch: a mesh's windings come in long runs, and selects of whole corners
    // cost more instructions than the rare mispredict.
    let (ordered, corners_map, area2) =
        if area2 > 0 { ([a, b, c], Corners::Same, area2) } else { ([a, c, b], Corners::Swapped, -area2) };
    let xs = [ordered[0].x, ordered[1].x, ordered[2].x];
    let ys = [ordered[0].y, ordered[1].y, ordered[2].y];
    let (x_min, x_max, y_min, y_max) = (min3(xs), max3(xs), min3(ys), max3(ys));
    let (sx0, sx1) = sample_span(half, step_shift, x_min, x_max, grid.width)?;
    let (sy0, sy1) = sample_span(half, step_shift, y_min, y_max, grid.height)?;
    let edges = EdgeLanes::new(xs, ys);
    let top_left = edges.top_left();
    let (columns, rows) = (sx1 - sx0 + 1, sy1 - sy0 + 1);
    let coverage = if columns <= MASK_SIDE && rows <= MASK_SIDE {
        let position = |index: u32| i64::from(index) * i64::from(step) + i64::from(half);
        let first = (position(sx0), position(sy0));
        let spans = (i64::from(x_max) - i64::from(x_min), i64::from(y_max) - i64::from(y_min));
        let size = (columns, rows);
        let mask = coverage_mask(xs, ys, &edges, top_left, first, i64::from(step), size, spans);
        if mask == 0 {
            // No sample inside: many one-pixel triangles of a dense mesh. Dropped
            // here, they are never stored, binned or rasterized.
            return None;
        }
        mask
    } else {
        0
    };
    let zs = [ordered[0].z, ordered[1].z, ordered[2].z];
    Some(SetupTriangle {
        x: xs,
        y: ys,
        z0: zs[0],
        depth: DepthSlopes::new(xs, ys, zs, area2),
        inv_w: [ordered[0].inv_w, ordered[1].inv_w, ordered[2].inv_w],
        area2,
        // Sample indices are < 16384 · 4 = 65536, so they fit u16.
        bbox: [sx0 as u16, sy0 as u16, sx1 as u16, sy1 as u16],
        item: source.item,
        triangle: source.triangle,
        material: source.material,
        corners: corners_map,
        back_facing,
        top_left,
        coverage,
    })
}

fn min3(v: [i32; 3]) -> i32 {
    v[0].min(v[1]).min(v[2])
}

fn max3(v: [i32; 3]) -> i32 {
    v[0].max(v[1]).max(v[2])
}

/// Walks the parts in order to give each triangle its material without a search
/// per triangle.
struct MaterialCursor<'a> {
    parts: &'a [Part],
    next: usize,
    default_material: u32,
}

impl<'a> MaterialCursor<'a> {
    fn new(parts: &'a [Part], first_triangle: usize, default_material: u32) -> Self {
        let next = parts
            .partition_point(|p| (p.first_triangle as usize + p.triangle_count as usize) <= first_triangle);
        Self { parts, next, default_material }
    }

    /// The material of `triangle` and the end of the run of triangles from it that
    /// share it, at most `end` (> `triangle`): the rest of its part, or of the gap
    /// before the next part. Calls come with increasing `triangle`.
    fn run(&mut self, triangle: usize, end: usize) -> (u32, usize) {
        while let Some(part) = self.parts.get(self.next) {
            let (first, past) =
                (part.first_triangle as usize, part.first_triangle as usize + part.triangle_count as usize);
            if triangle < past {
                return if triangle >= first {
                    (part.material.map_or(self.default_material, |m| m as u32), past.min(end))
                } else {
                    (self.default_material, first.min(end))
                };
            }
            self.next += 1;
        }
        (self.default_material, end)
    }
}

#[cfg(test)]
#[path = "setup_equivalence.rs"]
mod equivalence;

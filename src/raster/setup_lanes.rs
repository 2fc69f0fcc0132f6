//! Setup of eight triangles at once, one per AVX2 lane: the dense mesh's front end.
//!
//! A 1M-triangle mesh seen whole is nearly all one-pixel triangles whose corners are
//! inside every clip plane; the one-at-a-time setup spent about 360 instructions
//! on each (callgrind, `bumpy_1m`), half of a one-thread frame. Here eight such
//! triangles go through [`setup_triangle`](super::setup::setup_triangle)'s steps
//! side by side: the doubled area and its sign, culling, the reorder to a positive
//! triangle, the sample box, the top-left bits, the coverage mask of a small box
//! and the depth slopes. Only the kept ones are then written, one by one, in
//! submission order.
//!
//! Same bits as the scalar setup, by construction:
//! - Integer steps are the same integers. Corner coordinates lie within ±2^23, so
//!   their differences, the sample spans and positions fit i32.
//! - The doubled area is below 2^50 in magnitude. Computed in f64 from the exact
//!   differences, its two products and their difference are exact (below 2^53),
//!   so it is the i64 value, and it goes back to i64 exactly (`MAGIC`); its sign
//!   and zeroness survive the rounding to f32 that makes eight-lane masks of it
//!   (an integer ≠ 0 rounds to a value ≠ 0 of its sign).
//! - The coverage mask is the exact edge test, computed in i32. Where the corners'
//!   extents are within `EXACT_SPAN` every edge value of the 4×4 box is below 2^24
//!   (the argument beside it), and every product below 2^23. Triangles outside
//!   those bounds with a small box are rare, and [`setup8`] hands their whole batch
//!   back to the scalar setup.
//! - The depth slopes are [`DepthSlopes::new`]'s f64 operations in the same order,
//!   on the same values (an i32 difference converted is the difference of the
//!   converted values, both exact).

use std::arch::x86_64::{__m128i, __m256d, __m256i};

use pulp::x86::V3;

use super::Cull;
use super::setup::{Corners, DepthSlopes, EXACT_SPAN, MASK_SIDE, SetupTriangle, Source};
use super::vertex::ScreenVertex;

/// 1.5·2^52: an integer `n` with `|n| < 2^51` added to it gives a double whose
/// mantissa's low bits are `n` plus those of the constant.
const MAGIC: f64 = 6_755_399_441_055_744.0;

/// Triangles per batch: one per lane.
pub(crate) const BATCH: usize = 8;

/// What [`setup8`] found for eight triangles: lane `j` of each array is triangle `j`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Batch {
    /// Bit `j`: triangle `j` is kept (not degenerate, not culled, some sample inside).
    kept: u32,
    /// Bit `j`: corners 1 and 2 were swapped to make it positive.
    swapped: u32,
    /// Bit `j`: seen from behind.
    back_facing: u32,
    x: [[i32; BATCH]; 3],
    y: [[i32; BATCH]; 3],
    z0: [f32; BATCH],
    inv_w: [[f32; BATCH]; 3],
    area2: [i64; BATCH],
    per_x: [f64; BATCH],
    per_y: [f64; BATCH],
    /// min x, min y, max x, max y sample indices.
    bbox: [[i32; BATCH]; 4],
    top_left: [i32; BATCH],
    coverage: [i32; BATCH],
}

impl Batch {
    /// Pushes the kept triangles in lane order; lane `j` is the source triangle `source(j)`.
    #[inline(always)]
    pub fn push_kept(&self, triangles: &mut Vec<SetupTriangle>, source: impl Fn(usize) -> Source) {
        let mut kept = self.kept;
        while kept != 0 {
            let j = kept.trailing_zeros() as usize;
            kept &= kept - 1;
            let source = source(j);
            let bit = |bits: u32| bits >> j & 1 == 1;
            triangles.push(SetupTriangle {
                x: [self.x[0][j], self.x[1][j], self.x[2][j]],
                y: [self.y[0][j], self.y[1][j], self.y[2][j]],
                z0: self.z0[j],
                depth: DepthSlopes { per_x: self.per_x[j], per_y: self.per_y[j] },
                inv_w: [self.inv_w[0][j], self.inv_w[1][j], self.inv_w[2][j]],
                area2: self.area2[j],
                // Sample indices are < 65536 (see `setup_triangle`).
                bbox: self.bbox.map(|side| side[j] as u16),
                item: source.item,
                triangle: source.triangle,
                material: source.material,
                corners: if bit(self.swapped) { Corners::Swapped } else { Corners::Same },
                back_facing: bit(self.back_facing),
                top_left: self.top_left[j] as u8,
                coverage: self.coverage[j] as u16,
            });
        }
    }
}

/// Eight i32 lanes' operations, each one AVX2 instruction. Methods rather than
/// closures: a closure is compiled without the AVX2 context it is made in, and
/// its intrinsics would become calls.
#[derive(Clone, Copy)]
struct Ops(V3);

impl Ops {
    #[inline(always)]
    fn splat(self, v: i32) -> __m256i {
        self.0.avx._mm256_set1_epi32(v)
    }
    #[inline(always)]
    fn add(self, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_add_epi32(a, b)
    }
    #[inline(always)]
    fn sub(self, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_sub_epi32(a, b)
    }
    #[inline(always)]
    fn mul(self, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_mullo_epi32(a, b)
    }
    #[inline(always)]
    fn and(self, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_and_si256(a, b)
    }
    #[inline(always)]
    fn or(self, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_or_si256(a, b)
    }
    /// `!a & b`.
    #[inline(always)]
    fn and_not(self, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_andnot_si256(a, b)
    }
    /// All ones where `a > b`.
    #[inline(always)]
    fn gt(self, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_cmpgt_epi32(a, b)
    }
    /// All ones where `a == b`.
    #[inline(always)]
    fn eq(self, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_cmpeq_epi32(a, b)
    }
    /// `a` where `mask` (all ones per lane), else `b`.
    #[inline(always)]
    fn select(self, mask: __m256i, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_blendv_epi8(b, a, mask)
    }
    #[inline(always)]
    fn min(self, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_min_epi32(a, b)
    }
    #[inline(always)]
    fn max(self, a: __m256i, b: __m256i) -> __m256i {
        self.0.avx2._mm256_max_epi32(a, b)
    }
    /// Arithmetic shift right by `shift`'s low lane.
    #[inline(always)]
    fn shr(self, a: __m256i, shift: __m128i) -> __m256i {
        self.0.avx2._mm256_sra_epi32(a, shift)
    }
    /// Shift left by `shift`'s low lane.
    #[inline(always)]
    fn shl(self, a: __m256i, shift: __m128i) -> __m256i {
        self.0.avx2._mm256_sll_epi32(a, shift)
    }
    /// Bit `j`: lane `j`'s sign bit.
    #[inline(always)]
    fn bits(self, a: __m256i) -> u32 {
        self.0.avx._mm256_movemask_ps(self.0.avx._mm256_castsi256_ps(a)) as u32
    }
    /// The lanes as f64, four a half (exact).
    #[inline(always)]
    fn to_f64(self, a: __m256i) -> [__m256d; 2] {
        let (avx, avx2) = (self.0.avx, self.0.avx2);
        let high = avx2._mm256_extracti128_si256::<1>(a);
        [avx._mm256_cvtepi32_pd(avx._mm256_castsi256_si128(a)), avx._mm256_cvtepi32_pd(high)]
    }
    /// The lanes' bits as f32, widened to f64, four a half (exact).
    #[inline(always)]
    fn f32_to_f64(self, a: __m256i) -> [__m256d; 2] {
        let avx = self.0.avx;
        let a = avx._mm256_castsi256_ps(a);
        [
            avx._mm256_cvtps_pd(avx._mm256_castps256_ps128(a)),
            avx._mm256_cvtps_pd(avx._mm256_extractf128_ps::<1>(a)),
        ]
    }

    /// Corner `k` of the eight triangles of `indices` as x, y, z, 1/w lanes (z and
    /// 1/w as bits): each vertex one 128-bit load, then a 4×4 transpose in each
    /// 128-bit half (triangles 0–3 in the low half, 4–7 in the high).
    #[inline(always)]
    fn corner(self, screens: &[ScreenVertex], indices: &[u32; 3 * BATCH], k: usize) -> [__m256i; 4] {
        let (avx, avx2) = (self.0.avx, self.0.avx2);
        let mut pairs = [avx._mm256_setzero_si256(); 4];
        for (j, pair) in pairs.iter_mut().enumerate() {
            let [low, high] = [j, j + 4].map(|j| {
                let s = screens[indices[3 * j + k] as usize];
                bytemuck::cast::<[i32; 4], __m128i>([
                    s.x,
                    s.y,
                    s.z.to_bits() as i32,
                    s.inv_w.to_bits() as i32,
                ])
            });
            *pair = avx._mm256_set_m128i(high, low);
        }
        let [r0, r1, r2, r3] = pairs;
        let (t0, t1) = (avx2._mm256_unpacklo_epi32(r0, r1), avx2._mm256_unpackhi_epi32(r0, r1));
        let (t2, t3) = (avx2._mm256_unpacklo_epi32(r2, r3), avx2._mm256_unpackhi_epi32(r2, r3));
        [
            avx2._mm256_unpacklo_epi64(t0, t2),
            avx2._mm256_unpackhi_epi64(t0, t2),
            avx2._mm256_unpacklo_epi64(t1, t3),
            avx2._mm256_unpackhi_epi64(t1, t3),
        ]
    }

    /// `grid::sample_span` of the corners' range `min..=max` on one axis of
    /// `limit` samples `1 << shift` apart, the first `half` in: the first and last
    /// sample indices, and all ones where there is one.
    #[inline(always)]
    fn span(self, (min, max): (__m256i, __m256i), half: i32, shift: __m128i, limit: u32) -> [__m256i; 3] {
        // Floor division by the step is a shift; ceil(a) = −floor(−a).
        let first = self.sub(self.splat(0), self.shr(self.sub(self.splat(half), min), shift));
        let last = self.shr(self.sub(max, self.splat(half)), shift);
        let first = self.max(first, self.splat(0));
        let last = self.min(last, self.splat(limit as i32 - 1));
        [first, last, self.and_not(self.gt(first, last), self.splat(-1))]
    }
}

/// Sets up the eight triangles of `indices` (24 corner indices into `screens`, every
/// corner inside every clip plane) on a grid of `PER_AXIS` samples per pixel axis
/// `width × height` samples large, as [`setup_triangle`](super::setup::setup_triangle)
/// would one by one. `None` when some kept triangle has a small box but corners too
/// far apart for the exact i32 mask: the caller sets that batch up one by one.
#[inline(always)]
pub(crate) fn setup8<const PER_AXIS: u32>(
    simd: V3,
    screens: &[ScreenVertex],
    indices: &[u32; 3 * BATCH],
    cull: Cull,
    mirrored: bool,
    (width, height): (u32, u32),
) -> Option<Batch> {
    let (o, avx) = (Ops(simd), simd.avx);
    let all = o.splat(-1);
    let step = (super::viewport::SUBPIXEL_ONE as u32 / PER_AXIS) as i32;
    let (half, shift) = (step / 2, simd.sse2._mm_cvtsi32_si128(step.trailing_zeros() as i32));
    let [xa, ya, za, wa] = o.corner(screens, indices, 0);
    let [xb, yb, zb, wb] = o.corner(screens, indices, 1);
    let [xc, yc, zc, wc] = o.corner(screens, indices, 2);

    // The doubled area, exact in f64 (four lanes a half), and its sign in eight lanes.
    let (bax, cay) = (o.to_f64(o.sub(xb, xa)), o.to_f64(o.sub(yc, ya)));
    let (bay, cax) = (o.to_f64(o.sub(yb, ya)), o.to_f64(o.sub(xc, xa)));
    let mut area = [avx._mm256_setzero_pd(); 2];
    for h in 0..2 {
        area[h] = avx._mm256_sub_pd(avx._mm256_mul_pd(bax[h], cay[h]), avx._mm256_mul_pd(bay[h], cax[h]));
    }
    let area_f32 = avx._mm256_setr_m128(avx._mm256_cvtpd_ps(area[0]), avx._mm256_cvtpd_ps(area[1]));
    let zero_f32 = avx._mm256_setzero_ps();
    let positive = avx._mm256_castps_si256(avx._mm256_cmp_ps::<0x1E>(area_f32, zero_f32));
    let negative = avx._mm256_castps_si256(avx._mm256_cmp_ps::<0x11>(area_f32, zero_f32));

    // Winding is defined in object space: a mirroring model reverses it on screen.
    let back_facing = if mirrored { o.and_not(positive, all) } else { positive };
    let culled = match cull {
        Cull::Back => back_facing,
        Cull::Front => o.and_not(back_facing, all),
        Cull::None => o.splat(0),
    };
    let mut kept = o.and_not(culled, o.or(positive, negative));

    // Positive triangles: corners 1 and 2 swapped where the area is negative.
    let (x1, x2) = (o.select(negative, xc, xb), o.select(negative, xb, xc));
    let (y1, y2) = (o.select(negative, yc, yb), o.select(negative, yb, yc));
    let (z1, z2) = (o.select(negative, zc, zb), o.select(negative, zb, zc));
    let (w1, w2) = (o.select(negative, wc, wb), o.select(negative, wb, wc));
    let (xs, ys) = ([xa, x1, x2], [ya, y1, y2]);
    let (x_min, x_max) = (o.min(o.min(xa, x1), x2), o.max(o.max(xa, x1), x2));
    let (y_min, y_max) = (o.min(o.min(ya, y1), y2), o.max(o.max(ya, y1), y2));
    let [sx0, sx1, x_inside] = o.span((x_min, x_max), half, shift, width);
    let [sy0, sy1, y_inside] = o.span((y_min, y_max), half, shift, height);
    kept = o.and(kept, o.and(x_inside, y_inside));

    // The coverage mask of boxes of at most MASK_SIDE samples a side, exact in
    // i32 where the corners' extents are at most EXACT_SPAN.
    let side = o.splat(MASK_SIDE as i32 + 1);
    let (columns, rows) = (o.add(o.sub(sx1, sx0), o.splat(1)), o.add(o.sub(sy1, sy0), o.splat(1)));
    let small = o.and(o.gt(side, columns), o.gt(side, rows));
    let exact = o.splat(EXACT_SPAN as i32 + 1);
    let exact = o.and(o.gt(exact, o.sub(x_max, x_min)), o.gt(exact, o.sub(y_max, y_min)));
    if o.bits(o.and_not(exact, o.and(kept, small))) != 0 {
        return None;
    }
    let first_x = o.add(o.shl(sx0, shift), o.splat(half));
    let first_y = o.add(o.shl(sy0, shift), o.splat(half));
    // Edge k runs from corner k+1 to corner k+2: its top-left bit, its value at the
    // box's first sample less the fill-rule bias, and its steps one sample right
    // and one down.
    let mut top_left = o.splat(0);
    let mut origin = [o.splat(0); 3];
    let mut right = [o.splat(0); 3];
    let mut down = [o.splat(0); 3];
    for k in 0..3 {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        let (dx, dy) = (o.sub(xs[b], xs[a]), o.sub(ys[b], ys[a]));
        let zero = o.splat(0);
        let is_top_left = o.or(o.gt(zero, dy), o.and(o.eq(dy, zero), o.gt(dx, zero)));
        top_left = o.or(top_left, o.and(is_top_left, o.splat(1 << k)));
        let bias = o.and_not(is_top_left, o.splat(1));
        origin[k] = o.sub(o.sub(o.mul(dy, o.sub(xs[a], first_x)), o.mul(dx, o.sub(ys[a], first_y))), bias);
        right[k] = o.sub(zero, o.shl(dy, shift));
        down[k] = o.shl(dx, shift);
    }
    let mut mask = o.splat(0);
    let mut row = origin;
    for r in 0..MASK_SIDE {
        let mut e = row;
        for c in 0..MASK_SIDE {
            // Inside when no edge value is negative: no sign bit in their union.
            let inside = o.gt(o.or(o.or(e[0], e[1]), e[2]), all);
            mask = o.or(mask, o.and(inside, o.splat(1 << (MASK_SIDE * r + c))));
            for k in 0..3 {
                e[k] = o.add(e[k], right[k]);
            }
        }
        for k in 0..3 {
            row[k] = o.add(row[k], down[k]);
        }
    }
    // The box's columns in each of its rows (`coverage_mask`'s window).
    let one = o.splat(1);
    let column_bits = o.sub(simd.avx2._mm256_sllv_epi32(one, columns), one);
    let row_shift = simd.avx2._mm256_slli_epi32::<2>(rows);
    let row_bits = o.and(o.sub(simd.avx2._mm256_sllv_epi32(one, row_shift), one), o.splat(0x1111));
    let coverage = o.and(small, o.and(mask, o.mul(column_bits, row_bits)));
    let some_sample = o.or(o.and_not(small, all), o.and_not(o.eq(coverage, o.splat(0)), all));
    kept = o.and(kept, some_sample);

    // Depth slopes (`DepthSlopes::new`) on the positive corners, four lanes a half.
    let (z0, z1, z2) = (o.f32_to_f64(za), o.f32_to_f64(z1), o.f32_to_f64(z2));
    let (y20, y01) = (o.to_f64(o.sub(y2, ya)), o.to_f64(o.sub(ya, y1)));
    let (x02, x10) = (o.to_f64(o.sub(xa, x2)), o.to_f64(o.sub(x1, xa)));
    let sign_bit = avx._mm256_set1_pd(-0.0);
    let mut per_x = [0.0; BATCH];
    let mut per_y = [0.0; BATCH];
    let mut area2 = [0; BATCH];
    for h in 0..2 {
        let area = avx._mm256_andnot_pd(sign_bit, area[h]);
        let inv_area = avx._mm256_div_pd(avx._mm256_set1_pd(1.0), area);
        let (z10, z20) = (avx._mm256_sub_pd(z1[h], z0[h]), avx._mm256_sub_pd(z2[h], z0[h]));
        let x = avx._mm256_add_pd(avx._mm256_mul_pd(z10, y20[h]), avx._mm256_mul_pd(z20, y01[h]));
        let y = avx._mm256_add_pd(avx._mm256_mul_pd(z10, x02[h]), avx._mm256_mul_pd(z20, x10[h]));
        let (x, y) = (avx._mm256_mul_pd(x, inv_area), avx._mm256_mul_pd(y, inv_area));
        let lanes = 4 * h..4 * h + 4;
        per_x[lanes.clone()].copy_from_slice(&bytemuck::cast::<__m256d, [f64; 4]>(x));
        per_y[lanes.clone()].copy_from_slice(&bytemuck::cast::<__m256d, [f64; 4]>(y));
        // The exact integer below 2^51 as i64: added to 1.5·2^52, it is the low
        // bits of the sum's mantissa.
        let magic = avx._mm256_set1_pd(MAGIC);
        let sum = avx._mm256_castpd_si256(avx._mm256_add_pd(area, magic));
        let as_i64 = simd.avx2._mm256_sub_epi64(sum, avx._mm256_castpd_si256(magic));
        area2[lanes].copy_from_slice(&bytemuck::cast::<__m256i, [i64; 4]>(as_i64));
    }

    let ints = |v: __m256i| bytemuck::cast::<__m256i, [i32; BATCH]>(v);
    let floats = |v: __m256i| bytemuck::cast::<__m256i, [f32; BATCH]>(v);
    Some(Batch {
        kept: o.bits(kept),
        swapped: o.bits(negative),
        back_facing: o.bits(back_facing),
        x: xs.map(ints),
        y: ys.map(ints),
        z0: floats(za),
        inv_w: [floats(wa), floats(w1), floats(w2)],
        area2,
        per_x,
        per_y,
        bbox: [ints(sx0), ints(sy0), ints(sx1), ints(sy1)],
        top_left: ints(top_left),
        coverage: ints(coverage),
    })
}

//! The vertex stage for eight vertices at a time, one per AVX2 lane.
//!
//! Each lane runs the scalar stage's operations on its vertex in the same order:
//! glam's `Mat4 · Vec4` (`((x_axis·x + y_axis·y) + z_axis·z) + w_axis·1`, the
//! last product exact), the outcode's differences and compares
//! ([`clip::outcode`]), and [`to_screen`](super::vertex::to_screen): the
//! reciprocal of w, the viewport map and the snap to fixed point, which rounds
//! half away from zero in f64 where every step is exact. Lane-wise IEEE operations
//! round as the scalar ones do, so every output is the same bits.

use std::arch::x86_64::{__m128i, __m256, __m256i};

use glam::{Mat4, Vec3, Vec4};
use pulp::x86::V3;

use super::clip::{self, Outcode};
use super::vertex::ScreenVertex;
use super::viewport::{SUBPIXEL_ONE, Viewport};

/// Vertices per batch: one per lane.
const BATCH: usize = 8;

/// The stage's outputs for `positions`, written to the three lists of the same
/// length: eight at a time, then the rest one by one through `one`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn transform_run(
    simd: V3,
    positions: &[Vec3],
    mvp: &Mat4,
    viewport: &Viewport,
    (clips, screens, outcodes): (&mut [Vec4], &mut [ScreenVertex], &mut [Outcode]),
    one: impl Fn(Vec3) -> (Vec4, ScreenVertex, Outcode),
) {
    let batches = positions.len() / BATCH * BATCH;
    let (head, tail) = positions.split_at(batches);
    for (((positions, clips), screens), outcodes) in head
        .chunks_exact(BATCH)
        .zip(clips.chunks_exact_mut(BATCH))
        .zip(screens.chunks_exact_mut(BATCH))
        .zip(outcodes.chunks_exact_mut(BATCH))
    {
        transform8(simd, positions, mvp, viewport, clips, screens, outcodes);
    }
    let rest = batches..positions.len();
    for (((position, clip), screen), outcode) in
        tail.iter().zip(&mut clips[rest.clone()]).zip(&mut screens[rest.clone()]).zip(&mut outcodes[rest])
    {
        (*clip, *screen, *outcode) = one(*position);
    }
}

/// Eight vertices: `positions`, `clips`, `screens` and `outcodes` are eight long.
/// (No closure here calls an intrinsic: a closure is compiled without the AVX2
/// context it is made in, and the intrinsic would become a call.)
#[inline(always)]
fn transform8(
    simd: V3,
    positions: &[Vec3],
    m: &Mat4,
    viewport: &Viewport,
    clips: &mut [Vec4],
    screens: &mut [ScreenVertex],
    outcodes: &mut [Outcode],
) {
    let avx = simd.avx;
    let lanes = |f: fn(&Vec3) -> f32| {
        bytemuck::cast::<[f32; BATCH], __m256>(std::array::from_fn(|j| f(&positions[j])))
    };
    let (x, y, z) = (lanes(|p| p.x), lanes(|p| p.y), lanes(|p| p.z));
    let mut clip = [avx._mm256_setzero_ps(); 4];
    for (k, clip) in clip.iter_mut().enumerate() {
        let mut res = avx._mm256_mul_ps(avx._mm256_set1_ps(m.x_axis[k]), x);
        res = avx._mm256_add_ps(res, avx._mm256_mul_ps(avx._mm256_set1_ps(m.y_axis[k]), y));
        res = avx._mm256_add_ps(res, avx._mm256_mul_ps(avx._mm256_set1_ps(m.z_axis[k]), z));
        *clip = avx._mm256_add_ps(res, avx._mm256_set1_ps(m.w_axis[k]));
    }
    let codes = outcodes8(simd, clip, viewport.guard_band());
    let inside = simd.avx2._mm256_cmpeq_epi32(codes, avx._mm256_setzero_si256());
    let inside = avx._mm256_castsi256_ps(inside);
    let [cx, cy, cz, cw] = clip;
    let inv_w = avx._mm256_div_ps(avx._mm256_set1_ps(1.0), cw);
    let (half_width, half_height) = viewport.half_extents();
    let one = avx._mm256_set1_ps(1.0);
    let sx = avx._mm256_add_ps(avx._mm256_mul_ps(cx, inv_w), one);
    let sx = avx._mm256_mul_ps(sx, avx._mm256_set1_ps(half_width));
    let sy = avx._mm256_sub_ps(one, avx._mm256_mul_ps(cy, inv_w));
    let sy = avx._mm256_mul_ps(sy, avx._mm256_set1_ps(half_height));
    let sz = avx._mm256_mul_ps(cz, inv_w);
    // The default screen vertex (zeros) where the vertex is outside.
    let fixed_x = avx._mm256_and_ps(avx._mm256_castsi256_ps(snap8(simd, sx)), inside);
    let fixed_y = avx._mm256_and_ps(avx._mm256_castsi256_ps(snap8(simd, sy)), inside);
    let (sz, inv_w) = (avx._mm256_and_ps(sz, inside), avx._mm256_and_ps(inv_w, inside));
    let ints = |v: __m256| bytemuck::cast::<__m256, [i32; BATCH]>(v);
    let floats = |v: __m256| bytemuck::cast::<__m256, [f32; BATCH]>(v);
    let (fixed_x, fixed_y, sz, inv_w) = (ints(fixed_x), ints(fixed_y), floats(sz), floats(inv_w));
    let (clip, codes) = (clip.map(floats), bytemuck::cast::<__m256i, [i32; BATCH]>(codes));
    for j in 0..BATCH {
        clips[j] = Vec4::new(clip[0][j], clip[1][j], clip[2][j], clip[3][j]);
        screens[j] = ScreenVertex { x: fixed_x[j], y: fixed_y[j], z: sz[j], inv_w: inv_w[j] };
        // Outcodes are 8 bits (see `outcodes8`).
        outcodes[j] = Outcode::from_bits(codes[j] as u8);
    }
}

/// [`clip::outcode`] of eight clip positions (x, y, z, w lanes), one per i32 lane.
#[inline(always)]
fn outcodes8(simd: V3, [x, y, z, w]: [__m256; 4], (gx, gy): (f32, f32)) -> __m256i {
    let (avx, avx2) = (simd.avx, simd.avx2);
    let zero = avx._mm256_setzero_ps();
    let sign = avx._mm256_set1_ps(-0.0);
    let (gxw, gyw) =
        (avx._mm256_mul_ps(avx._mm256_set1_ps(gx), w), avx._mm256_mul_ps(avx._mm256_set1_ps(gy), w));
    // The planes' differences in `clip::outcode`'s order, bit k for plane k.
    let differences = [
        avx._mm256_sub_ps(w, avx._mm256_set1_ps(clip::W_MIN)),
        avx._mm256_sub_ps(z, zero),
        avx._mm256_sub_ps(w, z),
        avx._mm256_sub_ps(gxw, avx._mm256_xor_ps(x, sign)),
        avx._mm256_sub_ps(gxw, x),
        avx._mm256_sub_ps(gyw, avx._mm256_xor_ps(y, sign)),
        avx._mm256_sub_ps(gyw, y),
    ];
    let mut code = avx._mm256_setzero_si256();
    for (k, d) in differences.into_iter().enumerate() {
        // Outside unless `d ≥ 0` (not-greater-or-equal, unordered: NaN is outside).
        let outside = avx._mm256_castps_si256(avx._mm256_cmp_ps::<0x19>(d, zero));
        code = avx2._mm256_or_si256(code, avx2._mm256_and_si256(outside, avx._mm256_set1_epi32(1 << k)));
    }
    // Finite: every coordinate's magnitude below infinity (ordered: NaN is not).
    let infinity = avx._mm256_set1_ps(f32::INFINITY);
    let (ax, ay) = (avx._mm256_andnot_ps(sign, x), avx._mm256_andnot_ps(sign, y));
    let (az, aw) = (avx._mm256_andnot_ps(sign, z), avx._mm256_andnot_ps(sign, w));
    let finite_xy =
        avx._mm256_and_ps(avx._mm256_cmp_ps::<0x11>(ax, infinity), avx._mm256_cmp_ps::<0x11>(ay, infinity));
    let finite_zw =
        avx._mm256_and_ps(avx._mm256_cmp_ps::<0x11>(az, infinity), avx._mm256_cmp_ps::<0x11>(aw, infinity));
    let finite = avx._mm256_castps_si256(avx._mm256_and_ps(finite_xy, finite_zw));
    let non_finite = avx._mm256_set1_epi32(i32::from(Outcode::NON_FINITE.bits()));
    avx2._mm256_blendv_epi8(non_finite, code, finite)
}

/// [`super::viewport::snap`] of eight pixel coordinates: round half away from zero
/// to 1/256 pixel, in f64 where the scaling and the added half are exact:
/// `|fixed| + ½` truncated, negated where the coordinate is below zero (`snap`'s
/// `fixed + 0.5` for `fixed ≥ 0`, ±0 included, and `−(0.5 − fixed)` below: the
/// same exact sums).
#[inline(always)]
fn snap8(simd: V3, pixel: __m256) -> __m256i {
    let avx = simd.avx;
    let scale = avx._mm256_set1_pd(f64::from(SUBPIXEL_ONE));
    let (half, sign) = (avx._mm256_set1_pd(0.5), avx._mm256_set1_pd(-0.0));
    let low = avx._mm256_mul_pd(avx._mm256_cvtps_pd(avx._mm256_castps256_ps128(pixel)), scale);
    let high = avx._mm256_mul_pd(avx._mm256_cvtps_pd(avx._mm256_extractf128_ps::<1>(pixel)), scale);
    let low: __m128i = avx._mm256_cvttpd_epi32(avx._mm256_add_pd(avx._mm256_andnot_pd(sign, low), half));
    let high: __m128i = avx._mm256_cvttpd_epi32(avx._mm256_add_pd(avx._mm256_andnot_pd(sign, high), half));
    let magnitude = avx._mm256_set_m128i(high, low);
    let negative = avx._mm256_castps_si256(avx._mm256_cmp_ps::<0x11>(pixel, avx._mm256_setzero_ps()));
    let negated = simd.avx2._mm256_sub_epi32(avx._mm256_setzero_si256(), magnitude);
    simd.avx2._mm256_blendv_epi8(magnitude, negated, negative)
}

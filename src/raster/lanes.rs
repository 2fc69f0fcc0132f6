//! Several pixels' 3-vectors at once, one pixel per lane (structure of arrays).
//!
//! Every operation is the lane-by-lane copy of the glam `Vec3` operation it is
//! named after, with the same operations in the same order: SSE's and AVX's packed
//! add, subtract, multiply, divide and square root round exactly like the scalar
//! ones (and nothing is fused into a multiply-add), so lane `i` of a result is bit
//! for bit what the scalar code gives for pixel `i`.
//!
//! [`Vec3s`] is generic over the lane type ([`Lanes`]): glam's `Vec4` (four lanes,
//! SSE2, the baseline) or [`F8`] (eight lanes, AVX, only inside the AVX2 copy of
//! the resolve; see [`super::simd`]). The shading code is written once for both,
//! and for [`Pair`](super::lane_pair::Pair)s of them, two groups side by side.

use std::ops::{Add, Div, Mul, Sub};

use glam::{BVec4A, Vec3, Vec4};

/// A vector of `f32` lanes with IEEE lane-wise arithmetic (the operators), and
/// the few other operations shading needs, each the lane-wise copy of its scalar
/// counterpart. `Set` is the instruction-set token needed to make a vector from
/// nothing (a zero-sized type, `()` for the baseline).
pub(crate) trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// Per-lane booleans.
    type Mask: Copy;
    /// The instruction set the vector belongs to.
    type Set: Copy;
    /// Its instruction set.
    fn set(self) -> Self::Set;
    /// `v` in every lane.
    fn splat(set: Self::Set, v: f32) -> Self;
    /// Square root per lane (correctly rounded, like `f32::sqrt`).
    fn sqrt(self) -> Self;
    /// `maxps(self, other)`: `self > other ? self : other` per lane.
    fn max(self, other: Self) -> Self;
    /// `self > other` per lane (false where either is NaN).
    fn gt(self, other: Self) -> Self::Mask;
    /// `0 < self < ∞` per lane: glam's `is_finite_mask() & cmpgt(0)`.
    fn positive_finite(self) -> Self::Mask;
    /// Every lane of `mask` set.
    fn all(mask: Self::Mask) -> bool;
    /// Some lane of `mask` set.
    fn any(mask: Self::Mask) -> bool;
    /// Lane by lane: `a` where `mask`, else `b`.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
    /// `f` of each lane, one at a time.
    fn map(self, f: impl Fn(f32) -> f32) -> Self;
}

impl Lanes for Vec4 {
    type Mask = BVec4A;
    type Set = ();

    #[inline(always)]
    fn set(self) {}

    #[inline(always)]
    fn splat((): (), v: f32) -> Self {
        Vec4::splat(v)
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        Vec4::sqrt(self)
    }

    #[inline(always)]
    fn max(self, other: Self) -> Self {
        Vec4::max(self, other)
    }

    #[inline(always)]
    fn gt(self, other: Self) -> BVec4A {
        self.cmpgt(other)
    }

    #[inline(always)]
    fn positive_finite(self) -> BVec4A {
        self.is_finite_mask() & self.cmpgt(Vec4::ZERO)
    }

    #[inline(always)]
    fn all(mask: BVec4A) -> bool {
        mask.all()
    }

    #[inline(always)]
    fn any(mask: BVec4A) -> bool {
        mask.any()
    }

    #[inline(always)]
    fn select(mask: BVec4A, a: Self, b: Self) -> Self {
        Vec4::select(mask, a, b)
    }

    #[inline(always)]
    fn map(self, f: impl Fn(f32) -> f32) -> Self {
        Vec4::from_array(self.to_array().map(f))
    }
}

/// Three lane vectors: `x` holds the lanes' x components, and so on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Vec3s<L> {
    /// The x components.
    pub x: L,
    /// The y components.
    pub y: L,
    /// The z components.
    pub z: L,
}

/// The color channels lighting accumulates, lane by lane: three ([`Vec3s`]), or
/// one ([`Grey`]) standing for three equal ones when every color that enters is
/// grey. The same operations on the same bits give the same bits, so a grey
/// pixel's one channel is bit for bit each of its three.
pub(crate) trait Channels<L: Lanes>: Copy {
    /// `color` in every lane; for [`Grey`], whose colors are grey, its red.
    fn color(set: L::Set, color: Vec3) -> Self;
    /// Channel-wise sum.
    fn add(self, b: Self) -> Self;
    /// Channel-wise product.
    fn mul(self, b: Self) -> Self;
    /// Every channel times `s`.
    fn scale(self, s: L) -> Self;
    /// Lane by lane `a` where `mask`, else `b` (skipped when every lane takes `a`).
    fn select_unless_all(mask: L::Mask, a: Self, b: Self) -> Self;
    /// The three channels.
    fn rgb(self) -> Vec3s<L>;
}

impl<L: Lanes> Channels<L> for Vec3s<L> {
    #[inline(always)]
    fn color(set: L::Set, color: Vec3) -> Self {
        Vec3s::splat_in(set, color)
    }

    #[inline(always)]
    fn add(self, b: Self) -> Self {
        Vec3s::add(self, b)
    }

    #[inline(always)]
    fn mul(self, b: Self) -> Self {
        Vec3s::mul(self, b)
    }

    #[inline(always)]
    fn scale(self, s: L) -> Self {
        Vec3s::scale(self, s)
    }

    #[inline(always)]
    fn select_unless_all(mask: L::Mask, a: Self, b: Self) -> Self {
        Vec3s::select_unless_all(mask, a, b)
    }

    #[inline(always)]
    fn rgb(self) -> Vec3s<L> {
        self
    }
}

/// One channel for three equal ones: see [`Channels`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct Grey<L>(pub L);

impl<L: Lanes> Channels<L> for Grey<L> {
    #[inline(always)]
    fn color(set: L::Set, color: Vec3) -> Self {
        Grey(L::splat(set, color.x))
    }

    #[inline(always)]
    fn add(self, b: Self) -> Self {
        Grey(self.0 + b.0)
    }

    #[inline(always)]
    fn mul(self, b: Self) -> Self {
        Grey(self.0 * b.0)
    }

    #[inline(always)]
    fn scale(self, s: L) -> Self {
        Grey(self.0 * s)
    }

    #[inline(always)]
    fn select_unless_all(mask: L::Mask, a: Self, b: Self) -> Self {
        if L::all(mask) { a } else { Grey(L::select(mask, a.0, b.0)) }
    }

    #[inline(always)]
    fn rgb(self) -> Vec3s<L> {
        Vec3s { x: self.0, y: self.0, z: self.0 }
    }
}

/// Whether `color`'s three components are the same bits: a grey that [`Grey`]
/// may stand for.
#[inline]
pub(crate) fn is_grey(color: Vec3) -> bool {
    color.x.to_bits() == color.y.to_bits() && color.y.to_bits() == color.z.to_bits()
}

/// Four `Vec3`s, the baseline's lanes.
pub(crate) type Vec3x4 = Vec3s<Vec4>;

impl Vec3x4 {
    /// `v` in every lane.
    #[inline]
    pub fn splat(v: Vec3) -> Self {
        Self { x: Vec4::splat(v.x), y: Vec4::splat(v.y), z: Vec4::splat(v.z) }
    }

    /// Pixel `i` in lane `i`.
    #[inline]
    pub fn from_lanes(v: [Vec3; 4]) -> Self {
        Self {
            x: Vec4::new(v[0].x, v[1].x, v[2].x, v[3].x),
            y: Vec4::new(v[0].y, v[1].y, v[2].y, v[3].y),
            z: Vec4::new(v[0].z, v[1].z, v[2].z, v[3].z),
        }
    }

    /// Lane `i` as a `Vec3`.
    #[inline]
    pub fn lanes(self) -> [Vec3; 4] {
        let (x, y, z) = (self.x.to_array(), self.y.to_array(), self.z.to_array());
        [0, 1, 2, 3].map(|i| Vec3::new(x[i], y[i], z[i]))
    }
}

impl<L: Lanes> Vec3s<L> {
    /// `v` in every lane of instruction set `set`.
    #[inline(always)]
    pub fn splat_in(set: L::Set, v: Vec3) -> Self {
        Self { x: L::splat(set, v.x), y: L::splat(set, v.y), z: L::splat(set, v.z) }
    }

    /// `a + b` (glam's `Vec3 + Vec3`).
    #[inline(always)]
    pub fn add(self, b: Self) -> Self {
        Self { x: self.x + b.x, y: self.y + b.y, z: self.z + b.z }
    }

    /// `a − b` (glam's `Vec3 − Vec3`).
    #[inline(always)]
    pub fn sub(self, b: Self) -> Self {
        Self { x: self.x - b.x, y: self.y - b.y, z: self.z - b.z }
    }

    /// `v · s` per lane (glam's `Vec3 * f32`).
    #[inline(always)]
    pub fn scale(self, s: L) -> Self {
        Self { x: self.x * s, y: self.y * s, z: self.z * s }
    }

    /// Component-wise `a · b` (glam's `Vec3 * Vec3`).
    #[inline(always)]
    pub fn mul(self, b: Self) -> Self {
        Self { x: self.x * b.x, y: self.y * b.y, z: self.z * b.z }
    }

    /// glam's `dot`: `(x·x' + y·y') + z·z'`.
    #[inline(always)]
    pub fn dot(self, b: Self) -> L {
        self.x * b.x + self.y * b.y + self.z * b.z
    }

    /// glam's `normalize_or_zero`: times `1 / sqrt(dot)` where that is finite and
    /// positive, zero elsewhere.
    #[inline(always)]
    pub fn normalize_or_zero(self) -> Self {
        let set = self.x.set();
        let rcp = L::splat(set, 1.0) / self.dot(self).sqrt();
        let unit = rcp.positive_finite();
        let zero = L::splat(set, 0.0);
        Self::select_unless_all(unit, self.scale(rcp), Self { x: zero, y: zero, z: zero })
    }

    /// [`Vec3s::select`], skipped when every lane takes `a` (the usual case of a
    /// normalise or a lit test): the same lanes, without the nine and/andnot/or.
    #[inline(always)]
    pub fn select_unless_all(mask: L::Mask, a: Self, b: Self) -> Self {
        if L::all(mask) { a } else { Self::select(mask, a, b) }
    }

    /// Lane by lane: `a` where `mask`, else `b`.
    #[inline(always)]
    pub fn select(mask: L::Mask, a: Self, b: Self) -> Self {
        Self { x: L::select(mask, a.x, b.x), y: L::select(mask, a.y, b.y), z: L::select(mask, a.z, b.z) }
    }

    /// `Σ corners[k] · weights[k]` in the order of `shade`'s `mix`, each lane with
    /// its own corners (splat them for one triangle).
    #[inline(always)]
    pub fn mix(weights: [L; 3], corners: [Self; 3]) -> Self {
        let [a, b, c] = corners;
        a.scale(weights[0]).add(b.scale(weights[1])).add(c.scale(weights[2]))
    }
}

#[cfg(target_arch = "x86_64")]
pub(crate) use eight::{F8, edge_difference8, edge_difference8_i32, transpose8};

/// Eight lanes with AVX (`pulp`'s safe intrinsics; the token proves the CPU has them).
#[cfg(target_arch = "x86_64")]
mod eight {
    use std::arch::x86_64::{__m256, __m256i};
    use std::ops::{Add, Div, Mul, Sub};

    use pulp::x86::V3;

    use super::Lanes;

    /// Eight `f32` lanes, carrying the AVX2 token (zero-sized) that lets the
    /// operators use AVX. Only ever made inside the AVX2 copy of the resolve, so
    /// every intrinsic inlines into it.
    #[derive(Debug, Clone, Copy)]
    pub(crate) struct F8 {
        /// The instruction set: the CPU has AVX2.
        pub simd: V3,
        /// The lanes.
        pub v: __m256,
    }

    /// Eight lane masks (all ones or all zeros per lane), as AVX compares give them.
    #[derive(Debug, Clone, Copy)]
    pub(crate) struct M8 {
        simd: V3,
        v: __m256,
    }

    impl F8 {
        /// Lane `i` from `lanes[i]`.
        #[inline(always)]
        pub fn from_array(simd: V3, lanes: [f32; 8]) -> Self {
            Self { simd, v: bytemuck::cast(lanes) }
        }

        /// The lanes as an array.
        #[inline(always)]
        pub fn to_array(self) -> [f32; 8] {
            bytemuck::cast(self.v)
        }

        /// The lanes' bits as integers.
        #[inline(always)]
        pub fn to_bits(self) -> __m256i {
            self.simd.avx._mm256_castps_si256(self.v)
        }

        /// `maxps(self, other)` then `minps(·, 1)`-style clamps use [`Lanes::max`]; this is `minps`.
        #[inline(always)]
        pub fn min(self, other: Self) -> Self {
            Self { simd: self.simd, v: self.simd.avx._mm256_min_ps(self.v, other.v) }
        }
    }

    macro_rules! operator {
        ($trait:ident, $method:ident, $intrinsic:ident) => {
            impl $trait for F8 {
                type Output = Self;

                #[inline(always)]
                fn $method(self, other: Self) -> Self {
                    Self { simd: self.simd, v: self.simd.avx.$intrinsic(self.v, other.v) }
                }
            }
        };
    }
    operator!(Add, add, _mm256_add_ps);
    operator!(Sub, sub, _mm256_sub_ps);
    operator!(Mul, mul, _mm256_mul_ps);
    operator!(Div, div, _mm256_div_ps);

    impl Lanes for F8 {
        type Mask = M8;
        type Set = V3;

        #[inline(always)]
        fn set(self) -> V3 {
            self.simd
        }

        #[inline(always)]
        fn splat(simd: V3, v: f32) -> Self {
            Self { simd, v: simd.avx._mm256_set1_ps(v) }
        }

        #[inline(always)]
        fn sqrt(self) -> Self {
            Self { simd: self.simd, v: self.simd.avx._mm256_sqrt_ps(self.v) }
        }

        #[inline(always)]
        fn max(self, other: Self) -> Self {
            // vmaxps, like SSE's maxps: the second operand where either is NaN or both are zeros.
            Self { simd: self.simd, v: self.simd.avx._mm256_max_ps(self.v, other.v) }
        }

        #[inline(always)]
        fn gt(self, other: Self) -> M8 {
            // _CMP_GT_OQ: ordered, false where either is NaN, like SSE's cmpgtps.
            M8 { simd: self.simd, v: self.simd.avx._mm256_cmp_ps::<0x1E>(self.v, other.v) }
        }

        #[inline(always)]
        fn positive_finite(self) -> M8 {
            // 0 < x < ∞ is glam's `is_finite_mask() & cmpgt(0)`: both false for NaN,
            // the first false for ±∞, the second for −∞ and everything ≤ 0.
            let avx = self.simd.avx;
            let positive = avx._mm256_cmp_ps::<0x1E>(self.v, avx._mm256_setzero_ps());
            let finite = avx._mm256_cmp_ps::<0x11>(self.v, avx._mm256_set1_ps(f32::INFINITY));
            M8 { simd: self.simd, v: avx._mm256_and_ps(positive, finite) }
        }

        #[inline(always)]
        fn all(mask: M8) -> bool {
            // The sign bits of a compare's lanes.
            mask.simd.avx._mm256_movemask_ps(mask.v) == 0xFF
        }

        #[inline(always)]
        fn any(mask: M8) -> bool {
            mask.simd.avx._mm256_movemask_ps(mask.v) != 0
        }

        #[inline(always)]
        fn select(mask: M8, a: Self, b: Self) -> Self {
            Self { simd: a.simd, v: a.simd.avx._mm256_blendv_ps(b.v, a.v, mask.v) }
        }

        #[inline(always)]
        fn map(self, f: impl Fn(f32) -> f32) -> Self {
            Self::from_array(self.simd, self.to_array().map(f))
        }
    }

    /// `a·b − c·d` of i32 lanes, exactly in i64 as the scalar edge functions
    /// compute it, then rounded to f32 as `i64 as f32` rounds it. The caller
    /// guarantees `|a·b − c·d| < 2⁵¹` (the guard band keeps edge functions below
    /// 2⁴⁹). AVX2 has no i64 → f32 conversion, so the exact i64 becomes an f64 by
    /// the magic-number trick (adding the bits of 1.5·2⁵² and subtracting it as a
    /// float is exact for |v| < 2⁵¹), and `vcvtpd2ps` rounds that to nearest even:
    /// one rounding of the exact value, the same as the scalar conversion.
    #[inline(always)]
    pub(crate) fn edge_difference8(simd: V3, a: __m256i, b: __m256i, c: __m256i, d: __m256i) -> F8 {
        let (avx, avx2) = (simd.avx, simd.avx2);
        const MAGIC: f64 = 6755399441055744.0; // 1.5 · 2⁵²
        let magic_bits = avx._mm256_set1_epi64x(MAGIC.to_bits() as i64);
        let magic = avx._mm256_set1_pd(MAGIC);
        // vpmuldq multiplies the sign-extended even i32 lanes into i64 lanes; the odd
        // lanes are shifted down into the even places first.
        let odd = |v: __m256i| avx2._mm256_srli_epi64::<32>(v);
        let exact =
            |a, b, c, d| avx2._mm256_sub_epi64(avx2._mm256_mul_epi32(a, b), avx2._mm256_mul_epi32(c, d));
        let to_f32 = |v: __m256i| {
            let as_f64 =
                avx._mm256_sub_pd(avx._mm256_castsi256_pd(avx2._mm256_add_epi64(v, magic_bits)), magic);
            avx._mm256_cvtpd_ps(as_f64)
        };
        let even = to_f32(exact(a, b, c, d)); // lanes 0, 2, 4, 6
        let odd = to_f32(exact(odd(a), odd(b), odd(c), odd(d))); // lanes 1, 3, 5, 7
        let sse = simd.sse;
        let low = sse._mm_unpacklo_ps(even, odd);
        let high = sse._mm_unpackhi_ps(even, odd);
        F8 { simd, v: avx._mm256_setr_m128(low, high) }
    }

    /// [`edge_difference8`] where the exact `a·b − c·d` of every lane the caller
    /// keeps fits i32 (`|a·b − c·d| < 2³¹`), whatever the size of the products.
    /// i32 lanes wrap modulo 2³², so the wrapped products' difference is that exact
    /// value; `vcvtdq2ps` rounds it to nearest even, as `i64 as f32` rounds it. The
    /// same f32 as [`edge_difference8`] in every such lane, with a third of the work:
    /// no i64 lanes, no trip through f64.
    #[inline(always)]
    pub(crate) fn edge_difference8_i32(simd: V3, a: __m256i, b: __m256i, c: __m256i, d: __m256i) -> F8 {
        let (avx, avx2) = (simd.avx, simd.avx2);
        let exact = avx2._mm256_sub_epi32(avx2._mm256_mullo_epi32(a, b), avx2._mm256_mullo_epi32(c, d));
        F8 { simd, v: avx._mm256_cvtepi32_ps(exact) }
    }

    /// Transposes eight rows of eight lanes: lane `j` of result `i` is lane `i` of row `j`.
    #[inline(always)]
    pub(crate) fn transpose8(simd: V3, rows: [__m256; 8]) -> [__m256; 8] {
        let avx = simd.avx;
        let [r0, r1, r2, r3, r4, r5, r6, r7] = rows;
        // Pairs interleaved, then pairs of pairs, within each 128-bit half...
        let (t0, t1) = (avx._mm256_unpacklo_ps(r0, r1), avx._mm256_unpackhi_ps(r0, r1));
        let (t2, t3) = (avx._mm256_unpacklo_ps(r2, r3), avx._mm256_unpackhi_ps(r2, r3));
        let (t4, t5) = (avx._mm256_unpacklo_ps(r4, r5), avx._mm256_unpackhi_ps(r4, r5));
        let (t6, t7) = (avx._mm256_unpacklo_ps(r6, r7), avx._mm256_unpackhi_ps(r6, r7));
        let s0 = avx._mm256_shuffle_ps::<0x44>(t0, t2);
        let s1 = avx._mm256_shuffle_ps::<0xEE>(t0, t2);
        let s2 = avx._mm256_shuffle_ps::<0x44>(t1, t3);
        let s3 = avx._mm256_shuffle_ps::<0xEE>(t1, t3);
        let s4 = avx._mm256_shuffle_ps::<0x44>(t4, t6);
        let s5 = avx._mm256_shuffle_ps::<0xEE>(t4, t6);
        let s6 = avx._mm256_shuffle_ps::<0x44>(t5, t7);
        let s7 = avx._mm256_shuffle_ps::<0xEE>(t5, t7);
        // ...then the halves swapped across.
        [
            avx._mm256_permute2f128_ps::<0x20>(s0, s4),
            avx._mm256_permute2f128_ps::<0x20>(s1, s5),
            avx._mm256_permute2f128_ps::<0x20>(s2, s6),
            avx._mm256_permute2f128_ps::<0x20>(s3, s7),
            avx._mm256_permute2f128_ps::<0x31>(s0, s4),
            avx._mm256_permute2f128_ps::<0x31>(s1, s5),
            avx._mm256_permute2f128_ps::<0x31>(s2, s6),
            avx._mm256_permute2f128_ps::<0x31>(s3, s7),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pack(a: [Vec3; 4]) -> Vec3x4 {
        Vec3x4 {
            x: Vec4::new(a[0].x, a[1].x, a[2].x, a[3].x),
            y: Vec4::new(a[0].y, a[1].y, a[2].y, a[3].y),
            z: Vec4::new(a[0].z, a[1].z, a[2].z, a[3].z),
        }
    }

    fn same_bits(lanes: [Vec3; 4], scalar: [Vec3; 4]) {
        for (a, b) in lanes.iter().zip(&scalar) {
            assert_eq!(a.to_array().map(f32::to_bits), b.to_array().map(f32::to_bits), "{a} vs {b}");
        }
    }

    #[test]
    fn lanes_match_the_scalar_vec3_operations_bit_for_bit() {
        let vs = [
            Vec3::new(0.3, -1.7, 2.9),
            Vec3::new(1e-20, 3e-21, 0.0),
            Vec3::ZERO,
            Vec3::new(7.0, 1e30, -1e30),
        ];
        let ws = [Vec3::new(0.1, 0.2, 0.7), Vec3::new(-3.0, 5.5, 1e-3), Vec3::X, Vec3::new(0.25, 1.0, 2.0)];
        let (v, w) = (pack(vs), pack(ws));
        same_bits(v.normalize_or_zero().lanes(), vs.map(Vec3::normalize_or_zero));
        same_bits(v.add(w).lanes(), [0, 1, 2, 3].map(|i| vs[i] + ws[i]));
        same_bits(v.sub(w).mul(v).lanes(), [0, 1, 2, 3].map(|i| (vs[i] - ws[i]) * vs[i]));
        let s = Vec4::new(0.5, -2.0, 1e-3, 3.0);
        same_bits(v.scale(s).lanes(), [0, 1, 2, 3].map(|i| vs[i] * s.to_array()[i]));
        let dots = v.dot(w).to_array();
        for i in 0..4 {
            assert_eq!(dots[i].to_bits(), vs[i].dot(ws[i]).to_bits());
        }
    }

    /// The eight-lane operations against the scalar ones, where the CPU has AVX2.
    #[cfg(target_arch = "x86_64")]
    mod eight_lanes {
        use std::arch::x86_64::__m256;

        use super::super::{F8, Lanes, Vec3s, edge_difference8, edge_difference8_i32, transpose8};
        use crate::test_random::Random;
        use glam::Vec3;

        fn bits8(v: F8) -> [u32; 8] {
            v.to_array().map(f32::to_bits)
        }

        #[test]
        fn edge_differences_round_like_i64_as_f32() {
            let Some(simd) = pulp::x86::V3::try_new() else { return };
            let mut random = Random(0x0123_4567_89AB_CDEF);
            // The guard band's range of fixed-point coordinates and their differences.
            let limit = (16384 + 8192 + 16) * 256;
            for round in 0..20_000 {
                // Small values too, and values whose products need all of f32's rounding.
                let range = if round % 3 == 0 { 2 * limit } else { 1 << (round % 24 + 1) };
                let mut draw =
                    || std::array::from_fn::<i32, 8, _>(|_| (random.below(range as u64) - range / 2) as i32);
                let (a, b, c, d) = (draw(), draw(), draw(), draw());
                let lanes = |v: [i32; 8]| bytemuck::cast(v);
                let got = edge_difference8(simd, lanes(a), lanes(b), lanes(c), lanes(d));
                let want: [u32; 8] = std::array::from_fn(|i| {
                    let exact = i64::from(a[i]) * i64::from(b[i]) - i64::from(c[i]) * i64::from(d[i]);
                    (exact as f32).to_bits()
                });
                assert_eq!(bits8(got), want, "{a:?} {b:?} {c:?} {d:?}");
            }
        }

        /// The i32 edge differences where the exact value fits i32: the same f32 as
        /// the exact i64 one's, lane by lane, also when each product overflows i32.
        #[test]
        fn edge_differences_that_fit_i32_round_like_i64_as_f32() {
            let Some(simd) = pulp::x86::V3::try_new() else { return };
            let mut random = Random(0x1632_0000_7FFF_FFFF);
            let limit = (16384 + 8192 + 16) * 256;
            let (mut overflowing, mut rounded) = (0, 0);
            for round in 0..20_000 {
                let range = if round % 2 == 0 { 2 * limit } else { 1 << (round % 24 + 1) };
                let mut draw = |range: i64| (random.below(range as u64) - range / 2) as i32;
                // Lanes whose exact value fits i32 (as every kept lane's does): d
                // chosen so that a·b − c·d lands near a value drawn from all of i32.
                let lanes: [[i32; 4]; 8] = std::array::from_fn(|_| {
                    loop {
                        let (a, b, c) = (draw(range), draw(range), draw(range).max(1));
                        let value = i64::from(draw(1 << 32));
                        let product = i64::from(a) * i64::from(b);
                        let Ok(d) = i32::try_from((product - value) / i64::from(c)) else { continue };
                        if i32::try_from(product - i64::from(c) * i64::from(d)).is_ok() {
                            break [a, b, c, d];
                        }
                    }
                });
                let column = |k: usize| bytemuck::cast(lanes.map(|lane| lane[k]));
                let got = edge_difference8_i32(simd, column(0), column(1), column(2), column(3));
                let want = lanes.map(|[a, b, c, d]| {
                    let exact = i64::from(a) * i64::from(b) - i64::from(c) * i64::from(d);
                    overflowing += usize::from(i32::try_from(i64::from(a) * i64::from(b)).is_err());
                    rounded += usize::from(exact.unsigned_abs() > 1 << 24);
                    (exact as f32).to_bits()
                });
                assert_eq!(bits8(got), want, "{lanes:?}");
            }
            // Not vacuous: products past i32, and values f32 must round.
            assert!(overflowing > 10_000 && rounded > 10_000, "{overflowing} overflowing, {rounded} rounded");
        }

        #[test]
        fn transpose_swaps_rows_and_lanes() {
            let Some(simd) = pulp::x86::V3::try_new() else { return };
            let rows: [__m256; 8] = std::array::from_fn(|j| {
                bytemuck::cast(std::array::from_fn::<f32, 8, _>(|i| (10 * j + i) as f32))
            });
            let columns = transpose8(simd, rows);
            for (i, column) in columns.iter().enumerate() {
                let lanes: [f32; 8] = bytemuck::cast(*column);
                assert_eq!(lanes, std::array::from_fn(|j| (10 * j + i) as f32), "column {i}");
            }
        }

        #[test]
        fn eight_lanes_match_the_scalar_vec3_operations_bit_for_bit() {
            let Some(simd) = pulp::x86::V3::try_new() else { return };
            let mut random = Random(0xFEED_FACE_1234_5678);
            let specials = [Vec3::ZERO, Vec3::new(1e-20, 3e-21, 0.0), Vec3::new(7.0, 1e30, -1e30), Vec3::NAN];
            for round in 0..2_000 {
                let vs: [Vec3; 8] = std::array::from_fn(|i| {
                    if round % 5 == 0 && i < 4 {
                        specials[i]
                    } else {
                        Vec3::new(random.float(-3.0, 3.0), random.float(-3.0, 3.0), random.float(-3.0, 3.0))
                    }
                });
                let ws: [Vec3; 8] = std::array::from_fn(|_| {
                    Vec3::new(random.float(-2.0, 2.0), random.float(-2.0, 2.0), random.float(-2.0, 2.0))
                });
                let pack = |a: [Vec3; 8]| Vec3s {
                    x: F8::from_array(simd, a.map(|v| v.x)),
                    y: F8::from_array(simd, a.map(|v| v.y)),
                    z: F8::from_array(simd, a.map(|v| v.z)),
                };
                let same = |lanes: Vec3s<F8>, scalar: [Vec3; 8]| {
                    let (x, y, z) = (lanes.x.to_array(), lanes.y.to_array(), lanes.z.to_array());
                    for i in 0..8 {
                        let got = [x[i], y[i], z[i]].map(f32::to_bits);
                        assert_eq!(got, scalar[i].to_array().map(f32::to_bits), "lane {i}: {:?}", vs[i]);
                    }
                };
                let (v, w) = (pack(vs), pack(ws));
                same(v.normalize_or_zero(), vs.map(Vec3::normalize_or_zero));
                same(v.add(w).sub(v.mul(w)), std::array::from_fn(|i| (vs[i] + ws[i]) - vs[i] * ws[i]));
                let dots = v.dot(w).to_array();
                let maxed = v.dot(w).max(F8::splat(simd, 0.0)).to_array();
                for i in 0..8 {
                    assert_eq!(dots[i].to_bits(), vs[i].dot(ws[i]).to_bits());
                    // maxps(x, 0) is f32::max(x, 0) but for NaN and the sign of a zero.
                    let scalar = vs[i].dot(ws[i]).max(0.0);
                    assert!(
                        maxed[i] == scalar || (maxed[i] == 0.0 && scalar.is_nan()),
                        "{} {}",
                        maxed[i],
                        scalar
                    );
                }
            }
        }
    }
}

//! Fast, exact linear → 8-bit sRGB encoding for the resolve: a table lookup and
//! one compare, no branch.
//!
//! [`crate::color::linear_to_srgb8`] calls `powf` per channel, too slow per pixel.
//! For a non-negative f32 the bit pattern orders like the value, so its top bits
//! (exponent and the first [`MANTISSA_BITS`] of the mantissa) cut `[0, 1]` into
//! buckets whose width is at most 2⁻⁷ of their start. The codes' decision
//! thresholds are further apart than that everywhere (the steepest place of the
//! curve, relative to the value, is at 1: 1 / (255 · 0.44) ≈ 0.0089 > 2⁻⁷), so a
//! bucket holds at most one threshold. [`Srgb8Encoder::build`] stores per bucket
//! the code of its first value and that threshold (found by bisection against
//! `linear_to_srgb8` itself), and `encode` is `base + (x ≥ threshold)`: the same
//! code as `linear_to_srgb8` for every input by construction, NaN included. The
//! construction checks the one-threshold property; the tests check the result at
//! every threshold and its neighbouring floats and on many other values.

use std::sync::LazyLock;

use glam::Vec4;

#[cfg(target_arch = "x86_64")]
use super::lanes::{F8, Lanes};

use crate::color::linear_to_srgb8;

/// Mantissa bits kept in the bucket index.
const MANTISSA_BITS: u32 = 7;
/// Right shift from an f32's bits to its bucket key.
const SHIFT: u32 = 23 - MANTISSA_BITS;
/// The first key with a bucket of its own: every value below 2⁻¹⁴ (far below the
/// first threshold, ≈ 1.5 · 10⁻⁴) shares bucket 0 with it.
const FIRST_KEY: u32 = (1.0f32 / 16384.0).to_bits() >> SHIFT;
/// The key of 1.0, the last bucket (inputs are clamped to `[0, 1]`).
const LAST_KEY: u32 = 1.0f32.to_bits() >> SHIFT;
/// Number of buckets.
const BUCKETS: usize = (LAST_KEY - FIRST_KEY + 1) as usize;
/// Table entries: the buckets padded to a power of two, so a mask bounds the index
/// and the lookup needs no bounds check (the padding is never reached).
const TABLE: usize = BUCKETS.next_power_of_two();
/// The smallest value of the first bucket with a key of its own (2⁻¹⁴).
const FIRST_VALUE: f32 = f32::from_bits(FIRST_KEY << SHIFT);

/// One bucket: the code of its first value, and the input from which on it is one more.
#[derive(Debug, Clone, Copy)]
struct Bucket {
    /// Smallest input of the bucket encoded as `base + 1` (∞ when none is).
    threshold: f32,
    /// Code of the bucket's first value.
    base: u8,
}

/// The bucket tables for [`Srgb8Encoder::encode`] and its lane copies.
pub(crate) struct Srgb8Encoder {
    buckets: Box<[Bucket; TABLE]>,
    /// The same buckets one `u32` each, for [`Srgb8Encoder::encode8`]: one table
    /// read per lane instead of two. See [`pack`].
    packed: Box<[u32; TABLE]>,
}

/// Bits of an input below its bucket key: its place inside the bucket.
const LOW_BITS: u32 = (1 << SHIFT) - 1;
/// The packed threshold offset of a bucket without a threshold: above every
/// input's [`LOW_BITS`].
const NO_THRESHOLD: u32 = 1 << SHIFT;

/// Bucket `index` as one word: `(base + 1) << 23 | offset` (`base + 1` takes up to
/// nine bits, 256 for the last bucket; `offset` up to seventeen), `offset` the threshold's
/// bits less the bucket key's (`key << SHIFT`), or [`NO_THRESHOLD`]. A lifted input
/// (see [`bucket_of`]) of the bucket has the key's bits above its [`LOW_BITS`], and
/// positive floats order like their bits, so `clamped ≥ threshold` is
/// `low bits ≥ offset`: the code is `base + 1 − (offset > low bits)`. For bucket 0
/// the lift changes the input (values below 2⁻¹⁴ become 2⁻¹⁴), which is harmless
/// only while its threshold, if any, lies above 2⁻¹⁴; `build` checks that.
fn pack(index: usize, bucket: Bucket) -> u32 {
    let key_bits = (FIRST_KEY + index as u32) << SHIFT;
    let offset = if bucket.threshold.is_finite() {
        let offset = bucket.threshold.to_bits().wrapping_sub(key_bits);
        assert!(
            offset <= LOW_BITS && (index > 0 || bucket.threshold > FIRST_VALUE),
            "bucket {index}'s threshold outside its packed range"
        );
        offset
    } else {
        NO_THRESHOLD
    };
    (u32::from(bucket.base) + 1) << 23 | offset
}

/// The shared encoder, built once (≈ 3k `powf` calls plus bisections in ≈ 250 buckets).
pub(crate) static SRGB8: LazyLock<Srgb8Encoder> = LazyLock::new(Srgb8Encoder::build);

/// The bucket index of an input already clamped to `[0, 1]` (NaN mapped to 0).
#[inline]
fn bucket_of(clamped: f32) -> usize {
    // Values below FIRST_VALUE belong to bucket 0: lifting them to it with a float
    // max (one maxss) leaves the key at least FIRST_KEY, so a plain subtraction
    // replaces the saturating one; clamped ≤ 1 keeps the index < BUCKETS, and the
    // mask only tells the compiler so.
    let lifted = if clamped > FIRST_VALUE { clamped } else { FIRST_VALUE };
    ((lifted.to_bits() >> SHIFT) - FIRST_KEY) as usize & (TABLE - 1)
}

/// `[first, last]` bit patterns of bucket `index` (bucket 0 starts at +0).
fn bucket_bits(index: usize) -> (u32, u32) {
    let key = FIRST_KEY + index as u32;
    let first = if index == 0 { 0 } else { key << SHIFT };
    let last = if key == LAST_KEY { 1.0f32.to_bits() } else { ((key + 1) << SHIFT) - 1 };
    (first, last)
}

impl Srgb8Encoder {
    fn build() -> Self {
        let code = |bits: u32| linear_to_srgb8(f32::from_bits(bits));
        let mut buckets = Box::new([Bucket { threshold: f32::INFINITY, base: 0 }; TABLE]);
        for (index, bucket) in buckets[..BUCKETS].iter_mut().enumerate() {
            let (first, last) = bucket_bits(index);
            let base = code(first);
            // The property the table rests on (see the module docs); the tests check it.
            debug_assert!(code(last) <= base.saturating_add(1), "two thresholds in bucket {index}");
            let threshold = if code(last) == base {
                f32::INFINITY
            } else {
                // Smallest bit pattern in (first, last] whose code is above `base`.
                let (mut low, mut high) = (first + 1, last);
                while low < high {
                    let middle = low + (high - low) / 2;
                    if code(middle) > base {
                        high = middle;
                    } else {
                        low = middle + 1;
                    }
                }
                f32::from_bits(low)
            };
            *bucket = Bucket { threshold, base };
        }
        let mut packed = Box::new([NO_THRESHOLD; TABLE]);
        for (index, word) in packed[..BUCKETS].iter_mut().enumerate() {
            *word = pack(index, buckets[index]);
        }
        Self { buckets, packed }
    }

    /// The same code as `linear_to_srgb8(linear)`, without `powf` or a branch.
    #[inline]
    pub fn encode(&self, linear: f32) -> u8 {
        // Written as selects so they compile to maxss/minss: NaN and negatives
        // become 0 (`NaN > 0` is false), values above 1 become 1; both encode the
        // same as the original input does.
        let positive = if linear > 0.0 { linear } else { 0.0 };
        let clamped = if positive < 1.0 { positive } else { 1.0 };
        let bucket = self.buckets[bucket_of(clamped)];
        bucket.base + u8::from(clamped >= bucket.threshold)
    }

    /// [`Srgb8Encoder::encode`] of each lane, as `u32`s: the clamps and the bucket
    /// index four at a time. `maxps(x, 0)` is `x > 0 ? x : 0` (NaN gives the second
    /// operand, 0) and `minps(x, 1)` is `x < 1 ? x : 1`, the very selects of
    /// `encode`, so every lane gets the bucket and the compare `encode` does.
    #[inline(always)]
    pub fn encode4(&self, linear: Vec4) -> [u32; 4] {
        let clamped = linear.max(Vec4::ZERO).min(Vec4::ONE);
        // bucket_of's lift, then its key, lane by lane.
        let lifted = clamped.max(Vec4::splat(FIRST_VALUE)).to_array();
        let keys = lifted.map(|l| ((l.to_bits() >> SHIFT) - FIRST_KEY) as usize & (TABLE - 1));
        let clamped = clamped.to_array();
        let code = |i: usize| {
            let bucket = self.buckets[keys[i]];
            u32::from(bucket.base) + u32::from(clamped[i] >= bucket.threshold)
        };
        [code(0), code(1), code(2), code(3)]
    }

    /// [`Srgb8Encoder::encode`] of eight lanes (AVX2), as i32 lanes: the clamps,
    /// the bucket index and the threshold compare eight at a time, only the table
    /// reads one lane at a time (AVX2's gathers are not safe Rust), one word per
    /// lane from the packed table (see [`pack`]). The clamps are `vmaxps(x, 0)` and
    /// `vminps(x, 1)`, the very selects of `encode` (see [`Srgb8Encoder::encode4`]).
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub fn encode8(&self, linear: F8) -> std::arch::x86_64::__m256i {
        let simd = linear.simd;
        let (avx, avx2) = (simd.avx, simd.avx2);
        let clamped = linear.max(F8::splat(simd, 0.0)).min(F8::splat(simd, 1.0));
        // bucket_of's lift, then its key, lane by lane.
        let lifted = clamped.max(F8::splat(simd, FIRST_VALUE)).to_bits();
        let keys = avx2._mm256_and_si256(
            avx2._mm256_sub_epi32(
                avx2._mm256_srli_epi32::<{ SHIFT as i32 }>(lifted),
                avx._mm256_set1_epi32(FIRST_KEY as i32),
            ),
            avx._mm256_set1_epi32((TABLE - 1) as i32),
        );
        let keys: [u32; 8] = bytemuck::cast(keys);
        let words: std::arch::x86_64::__m256i =
            bytemuck::cast(keys.map(|key| self.packed[key as usize & (TABLE - 1)]));
        let low = avx2._mm256_and_si256(lifted, avx._mm256_set1_epi32(LOW_BITS as i32));
        let offset = avx2._mm256_and_si256(words, avx._mm256_set1_epi32((2 * NO_THRESHOLD - 1) as i32));
        // base + 1 − (offset > low): the compare is −1 where the input lies below
        // the threshold (both operands < 2¹⁷, so the signed compare is exact).
        let base_plus_one = avx2._mm256_srli_epi32::<23>(words);
        avx2._mm256_add_epi32(base_plus_one, avx2._mm256_cmpgt_epi32(offset, low))
    }

    /// [`Srgb8Encoder::encode8`] of three channels. Where every lane's three
    /// channels are the same bits (a grey material under white lights: the default
    /// look, and every lane of a clay render), they are one input and so one code,
    /// encoded once: three table reads a lane instead of nine, for two compares.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub fn encode8_rgb(&self, [r, g, b]: [F8; 3]) -> [std::arch::x86_64::__m256i; 3] {
        let (avx, avx2) = (r.simd.avx, r.simd.avx2);
        let same = avx2._mm256_and_si256(
            avx2._mm256_cmpeq_epi32(r.to_bits(), g.to_bits()),
            avx2._mm256_cmpeq_epi32(g.to_bits(), b.to_bits()),
        );
        if avx._mm256_movemask_ps(avx._mm256_castsi256_ps(same)) == 0xFF {
            let grey = self.encode8(r);
            [grey; 3]
        } else {
            [self.encode8(r), self.encode8(g), self.encode8(b)]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(encoder: &Srgb8Encoder, x: f32) {
        assert_eq!(encoder.encode(x), linear_to_srgb8(x), "at {x:e} (bits {:#x})", x.to_bits());
    }

    #[test]
    fn bucket_of_is_the_saturating_index_it_replaces() {
        let saturating =
            |x: f32| ((x.to_bits() >> SHIFT).saturating_sub(FIRST_KEY) as usize).min(BUCKETS - 1);
        // The domain is what `encode` passes: +0 up to 1 (its clamp turns -0 into +0).
        let edges = [0.0, f32::from_bits(1), FIRST_VALUE, f32::from_bits(FIRST_VALUE.to_bits() - 1), 1.0];
        let every_61st = (0..=1.0f32.to_bits()).step_by(61).map(f32::from_bits);
        for x in edges.into_iter().chain(every_61st) {
            assert_eq!(bucket_of(x), saturating(x), "at {x:e}");
        }
    }

    #[test]
    fn every_bucket_holds_at_most_one_threshold() {
        for index in 0..BUCKETS {
            let (first, last) = bucket_bits(index);
            let (a, b) = (linear_to_srgb8(f32::from_bits(first)), linear_to_srgb8(f32::from_bits(last)));
            assert!(b == a || b == a + 1, "bucket {index}: codes {a}..={b}");
        }
        // The buckets tile [0, 1] without a gap.
        for index in 1..BUCKETS {
            assert_eq!(bucket_bits(index).0, bucket_bits(index - 1).1 + 1);
        }
    }

    #[test]
    fn encode_matches_the_reference_at_every_threshold_and_its_neighbours() {
        let encoder = &*SRGB8;
        // The decision thresholds of the reference itself, found by bisection over
        // all of [0, 1] independently of the bucket table.
        for code in 1..=255u8 {
            let (mut low, mut high) = (0u32, 1.0f32.to_bits());
            while low < high {
                let middle = low + (high - low) / 2;
                if linear_to_srgb8(f32::from_bits(middle)) >= code {
                    high = middle;
                } else {
                    low = middle + 1;
                }
            }
            for bits in low.saturating_sub(3)..=low + 3 {
                check(encoder, f32::from_bits(bits));
            }
        }
        // Every bucket's edges and its stored threshold's neighbours.
        for (index, bucket) in encoder.buckets[..BUCKETS].iter().enumerate() {
            let (first, last) = bucket_bits(index);
            for bits in [first, first + 1, last.saturating_sub(1), last] {
                check(encoder, f32::from_bits(bits));
            }
            if bucket.threshold.is_finite() {
                let t = bucket.threshold.to_bits();
                for bits in t - 2..=t + 2 {
                    check(encoder, f32::from_bits(bits));
                }
            }
        }
    }

    #[test]
    fn four_lanes_encode_as_one() {
        let encoder = &*SRGB8;
        let specials = [f32::NAN, -f32::NAN, -1.0, -0.0, 0.0, 1.0, 2.0, f32::MIN_POSITIVE, f32::INFINITY];
        let mut values: Vec<f32> =
            specials.into_iter().chain([f32::NEG_INFINITY, f32::from_bits(1)]).collect();
        values.extend([FIRST_VALUE, f32::from_bits(FIRST_VALUE.to_bits() - 1), 1.0 + f32::EPSILON]);
        // Every bucket's stored threshold and its neighbours, then pseudo-random bit patterns.
        for bucket in &encoder.buckets[..BUCKETS] {
            if bucket.threshold.is_finite() {
                let t = bucket.threshold.to_bits();
                values.extend((t - 2..=t + 2).map(f32::from_bits));
            }
        }
        let mut state = 0x2545_F491u32;
        for _ in 0..100_000 {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            values.push(f32::from_bits(state));
        }
        for chunk in values.chunks(4) {
            let lanes: [f32; 4] = std::array::from_fn(|i| chunk[i % chunk.len()]);
            let four = encoder.encode4(Vec4::from_array(lanes));
            for i in 0..4 {
                assert_eq!(four[i], u32::from(encoder.encode(lanes[i])), "lane {i}: {:e}", lanes[i]);
            }
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn eight_lanes_encode_as_one() {
        use super::super::lanes::F8;
        let Some(simd) = pulp::x86::V3::try_new() else { return };
        let encoder = &*SRGB8;
        let mut values = vec![f32::NAN, -f32::NAN, -1.0, -0.0, 0.0, 1.0, 2.0, f32::MIN_POSITIVE];
        values.extend([f32::INFINITY, f32::NEG_INFINITY, f32::from_bits(1), FIRST_VALUE, 1.0 + f32::EPSILON]);
        values.push(f32::from_bits(FIRST_VALUE.to_bits() - 1));
        for bucket in &encoder.buckets[..BUCKETS] {
            if bucket.threshold.is_finite() {
                let t = bucket.threshold.to_bits();
                values.extend((t - 2..=t + 2).map(f32::from_bits));
            }
        }
        let mut state = 0x2545_F491u32;
        for _ in 0..100_000 {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            values.push(f32::from_bits(state));
        }
        for chunk in values.chunks(8) {
            let lanes: [f32; 8] = std::array::from_fn(|i| chunk[i % chunk.len()]);
            let eight: [u32; 8] = bytemuck::cast(encoder.encode8(F8::from_array(simd, lanes)));
            for i in 0..8 {
                assert_eq!(eight[i], u32::from(encoder.encode(lanes[i])), "lane {i}: {:e}", lanes[i]);
            }
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn three_channels_encode_as_each_alone_grey_or_not() {
        use super::super::lanes::F8;
        let Some(simd) = pulp::x86::V3::try_new() else { return };
        let encoder = &*SRGB8;
        let threshold =
            encoder.buckets[..BUCKETS].iter().find(|b| b.threshold.is_finite()).unwrap().threshold;
        let below = f32::from_bits(threshold.to_bits() - 1);
        let grey = [0.0, 0.5, 1.0, threshold, below, f32::NAN, -1.0, 2.0];
        // Equal but for one lane's one channel; a NaN of other bits; colors.
        let mut one_off = grey;
        one_off[3] = below;
        let other_nan = grey.map(|v| if v.is_nan() { -f32::NAN } else { v });
        let colour = [0.25, 0.75, 0.001, 0.9, 0.3, 0.6, 0.0031, 0.04];
        let cases = [
            [grey, grey, grey],
            [one_off, grey, grey],
            [grey, one_off, grey],
            [grey, grey, one_off],
            [grey, grey, other_nan],
            [colour, grey, one_off],
        ];
        for channels in cases {
            let lanes = channels.map(|c| F8::from_array(simd, c));
            let together: [[u32; 8]; 3] = encoder.encode8_rgb(lanes).map(bytemuck::cast);
            for (k, channel) in channels.iter().enumerate() {
                for i in 0..8 {
                    let alone = u32::from(encoder.encode(channel[i]));
                    assert_eq!(together[k][i], alone, "channel {k} lane {i}: {:e}", channel[i]);
                }
            }
        }
    }

    #[test]
    fn encode_matches_the_reference_on_many_values() {
        let encoder = &*SRGB8;
        // Every 97th f32 in [0, 1].
        let mut bits = 0u32;
        while bits <= 1.0f32.to_bits() {
            check(encoder, f32::from_bits(bits));
            bits += 97;
        }
        // Pseudo-random bit patterns over all f32 (xorshift), and decimal values.
        let mut state = 0x9E37_79B9u32;
        for _ in 0..200_000 {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            check(encoder, f32::from_bits(state));
        }
        for i in 0..=100_000 {
            check(encoder, i as f32 / 100_000.0);
        }
        let specials = [f32::NAN, -f32::NAN, -1.0, -0.0, 0.0, 1.0, 2.0, f32::MIN_POSITIVE, f32::INFINITY];
        for x in specials.into_iter().chain([f32::NEG_INFINITY, f32::from_bits(1), 1.0 + f32::EPSILON]) {
            check(encoder, x);
        }
    }
}

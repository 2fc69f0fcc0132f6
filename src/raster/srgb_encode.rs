//! Fast, exact linear → 8-bit sRGB encoding for the resolve.
//!
//! [`crate::color::linear_to_srgb8`] calls `powf` per channel, too slow per pixel.
//! This table stores, for each code `c`, the smallest f32 that `linear_to_srgb8`
//! maps to `c` or above (found by bisection on the f32 bit patterns, which order
//! like the values for non-negative floats), so `encode` gives exactly the same
//! code for every input, NaN included.

use std::sync::LazyLock;

use crate::color::linear_to_srgb8;

/// Buckets of the coarse first guess over 0..1 (a power of two).
const BUCKETS: usize = 4096;

/// Thresholds and a coarse index for [`Srgb8Encoder::encode`].
pub(crate) struct Srgb8Encoder {
    /// `threshold[c]`: smallest input encoded as `c` or above (`threshold[0] = 0`).
    threshold: [f32; 256],
    /// `guess[i]`: the code of `i / BUCKETS`, a lower bound for the bucket.
    guess: [u8; BUCKETS],
}

/// The shared encoder, built once (≈ 8k `powf` calls).
pub(crate) static SRGB8: LazyLock<Srgb8Encoder> = LazyLock::new(Srgb8Encoder::build);

impl Srgb8Encoder {
    fn build() -> Self {
        let mut threshold = [0.0f32; 256];
        for (code, slot) in threshold.iter_mut().enumerate().skip(1) {
            // Smallest bit pattern in [0, 1] whose code is ≥ `code`.
            let (mut low, mut high) = (0u32, 1.0f32.to_bits());
            while low < high {
                let middle = low + (high - low) / 2;
                if usize::from(linear_to_srgb8(f32::from_bits(middle))) >= code {
                    high = middle;
                } else {
                    low = middle + 1;
                }
            }
            *slot = f32::from_bits(low);
        }
        let mut guess = [0u8; BUCKETS];
        for (i, slot) in guess.iter_mut().enumerate() {
            *slot = linear_to_srgb8(i as f32 / BUCKETS as f32);
        }
        Self { threshold, guess }
    }

    /// The same code as `linear_to_srgb8(linear)`, without `powf`.
    #[inline]
    pub fn encode(&self, linear: f32) -> u8 {
        if linear.is_nan() || linear <= 0.0 {
            return 0; // negative, zero and NaN
        }
        if linear >= 1.0 {
            return 255;
        }
        // 0 < linear < 1: `linear · BUCKETS` is exact (a power of two) and in
        // 0..BUCKETS, so the i32 conversion truncates it like a usize one would, and
        // the mask changes nothing; both are far cheaper than the saturating f32 →
        // usize cast and the bounds check.
        let bucket = (linear * BUCKETS as f32) as i32 as usize & (BUCKETS - 1);
        let mut code = self.guess[bucket];
        while code < 255 && linear >= self.threshold[usize::from(code) + 1] {
            code += 1;
        }
        code
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encode_matches_the_reference_transfer_function() {
        let encoder = &*SRGB8;
        // Every 97th f32 in [0, 1], plus every threshold and its neighbours.
        let mut bits = 0u32;
        while bits <= 1.0f32.to_bits() {
            let x = f32::from_bits(bits);
            assert_eq!(encoder.encode(x), linear_to_srgb8(x), "at {x:e}");
            bits += 97;
        }
        for t in encoder.threshold {
            for x in [t, f32::from_bits(t.to_bits().saturating_sub(1)), f32::from_bits(t.to_bits() + 1)] {
                assert_eq!(encoder.encode(x), linear_to_srgb8(x), "at {x:e}");
            }
        }
        for x in [f32::NAN, -1.0, 2.0, f32::INFINITY, f32::NEG_INFINITY] {
            assert_eq!(encoder.encode(x), linear_to_srgb8(x));
        }
    }
}

//! Eight pixels' floats and 3-vectors at once, one pixel per lane.
//!
//! The eight-lane twin of [`super::lanes`]: every operation is the lane-by-lane
//! copy of the glam operation it is named after, in the same order, written as a
//! plain loop over an array so the compiler vectorises it (one AVX2 register
//! inside [`super::simd::vectorized`]; the resolve uses it only then, see
//! [`super::simd::eight_lanes`]). IEEE add,
//! subtract, multiply, divide and square root round the same in every lane width,
//! so lane `i` is bit for bit what the scalar code gives for pixel `i`.

// Index loops over fixed-size arrays are the form LLVM vectorises reliably here.
#![allow(clippy::needless_range_loop)]

use glam::Vec3;

/// Lanes per vector.
pub(crate) const LANES: usize = 8;

/// Eight f32 lanes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct F32x8(pub [f32; LANES]);

/// Eight lane masks: all ones where the lane is selected, zero elsewhere (as
/// SSE and AVX compares give them, so selects are bit operations; `bool` lanes
/// were not vectorised).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Mask8(pub [u32; LANES]);

impl F32x8 {
    /// All lanes zero.
    pub const ZERO: Self = Self([0.0; LANES]);
    /// All lanes one.
    pub const ONE: Self = Self([1.0; LANES]);

    /// `value` in every lane.
    #[inline(always)]
    pub fn splat(value: f32) -> Self {
        Self([value; LANES])
    }

    /// `f(a[i], b[i])` per lane.
    #[inline(always)]
    fn zip(self, b: Self, f: impl Fn(f32, f32) -> f32) -> Self {
        let mut out = [0.0; LANES];
        for i in 0..LANES {
            out[i] = f(self.0[i], b.0[i]);
        }
        Self(out)
    }

    /// `a + b` per lane.
    #[inline(always)]
    pub fn add(self, b: Self) -> Self {
        self.zip(b, |a, b| a + b)
    }

    /// `a − b` per lane.
    #[inline(always)]
    pub fn sub(self, b: Self) -> Self {
        self.zip(b, |a, b| a - b)
    }

    /// `a · b` per lane.
    #[inline(always)]
    pub fn mul(self, b: Self) -> Self {
        self.zip(b, |a, b| a * b)
    }

    /// `a / b` per lane.
    #[inline(always)]
    pub fn div(self, b: Self) -> Self {
        self.zip(b, |a, b| a / b)
    }

    /// `max(a, 0)` as SSE's `maxps(a, 0)` and glam's `Vec4::max` compute it:
    /// `a` where `a > 0`, else `+0` (NaN included).
    #[inline(always)]
    pub fn max_zero(self) -> Self {
        self.zip(Self::ZERO, |a, zero| if a > zero { a } else { zero })
    }

    /// Square root per lane (correctly rounded, like `sqrtps`).
    #[inline(always)]
    pub fn sqrt(self) -> Self {
        let mut out = self.0;
        for lane in &mut out {
            *lane = lane.sqrt();
        }
        Self(out)
    }

    /// `a > b` per lane.
    #[inline(always)]
    pub fn gt(self, b: Self) -> Mask8 {
        let mut out = [0; LANES];
        for i in 0..LANES {
            out[i] = if self.0[i] > b.0[i] { u32::MAX } else { 0 };
        }
        Mask8(out)
    }

    /// Finite (not NaN, not infinite) per lane, as `f32::is_finite`: `x − x` is 0
    /// exactly for finite `x` and NaN for ±∞ and NaN. Written so because LLVM
    /// turns `is_finite` (and `|x| < ∞`) into integer tests it does not vectorise.
    #[inline(always)]
    #[allow(clippy::eq_op)] // `x − x` on purpose, see above
    pub fn is_finite(self) -> Mask8 {
        let mut out = [0; LANES];
        for i in 0..LANES {
            out[i] = if self.0[i] - self.0[i] == 0.0 { u32::MAX } else { 0 };
        }
        Mask8(out)
    }

    /// `a` where `mask`, else `b`.
    #[inline(always)]
    pub fn select(mask: Mask8, a: Self, b: Self) -> Self {
        let mut out = [0.0; LANES];
        for i in 0..LANES {
            let keep = mask.0[i];
            out[i] = f32::from_bits((a.0[i].to_bits() & keep) | (b.0[i].to_bits() & !keep));
        }
        Self(out)
    }
}

impl Mask8 {
    /// Whether any lane is selected.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.0.iter().fold(0, |any, &lane| any | lane) != 0
    }

    /// Both masks per lane.
    #[inline(always)]
    pub fn and(self, b: Self) -> Self {
        let mut out = [0; LANES];
        for i in 0..LANES {
            out[i] = self.0[i] & b.0[i];
        }
        Self(out)
    }
}

/// Eight `Vec3`s in structure-of-arrays form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Vec3x8 {
    /// The x components.
    pub x: F32x8,
    /// The y components.
    pub y: F32x8,
    /// The z components.
    pub z: F32x8,
}

impl Vec3x8 {
    /// All lanes zero.
    pub const ZERO: Self = Self { x: F32x8::ZERO, y: F32x8::ZERO, z: F32x8::ZERO };

    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(v: Vec3) -> Self {
        Self { x: F32x8::splat(v.x), y: F32x8::splat(v.y), z: F32x8::splat(v.z) }
    }

    /// `a + b` (glam's `Vec3 + Vec3`).
    #[inline(always)]
    pub fn add(self, b: Self) -> Self {
        Self { x: self.x.add(b.x), y: self.y.add(b.y), z: self.z.add(b.z) }
    }

    /// `a − b` (glam's `Vec3 − Vec3`).
    #[inline(always)]
    pub fn sub(self, b: Self) -> Self {
        Self { x: self.x.sub(b.x), y: self.y.sub(b.y), z: self.z.sub(b.z) }
    }

    /// `v · s` per lane (glam's `Vec3 * f32`).
    #[inline(always)]
    pub fn scale(self, s: F32x8) -> Self {
        Self { x: self.x.mul(s), y: self.y.mul(s), z: self.z.mul(s) }
    }

    /// Component-wise `a · b` (glam's `Vec3 * Vec3`).
    #[inline(always)]
    pub fn mul(self, b: Self) -> Self {
        Self { x: self.x.mul(b.x), y: self.y.mul(b.y), z: self.z.mul(b.z) }
    }

    /// glam's `dot`: `(x·x' + y·y') + z·z'`.
    #[inline(always)]
    pub fn dot(self, b: Self) -> F32x8 {
        self.x.mul(b.x).add(self.y.mul(b.y)).add(self.z.mul(b.z))
    }

    /// glam's `normalize_or_zero`: times `1 / sqrt(dot)` where that is finite and
    /// positive, zero elsewhere.
    #[inline(always)]
    pub fn normalize_or_zero(self) -> Self {
        let rcp = F32x8::ONE.div(self.dot(self).sqrt());
        let unit = rcp.is_finite().and(rcp.gt(F32x8::ZERO));
        Self::select(unit, self.scale(rcp), Self::ZERO)
    }

    /// Lane by lane: `a` where `mask`, else `b`.
    #[inline(always)]
    pub fn select(mask: Mask8, a: Self, b: Self) -> Self {
        Self {
            x: F32x8::select(mask, a.x, b.x),
            y: F32x8::select(mask, a.y, b.y),
            z: F32x8::select(mask, a.z, b.z),
        }
    }

    /// `Σ corners[k] · weights[k]` in the order of `shade`'s `mix`.
    #[inline(always)]
    pub fn mix(weights: [F32x8; 3], corners: [Vec3; 3]) -> Self {
        let [a, b, c] = corners.map(Self::splat);
        a.scale(weights[0]).add(b.scale(weights[1])).add(c.scale(weights[2]))
    }

    /// Lane `i` as a `Vec3`.
    #[inline(always)]
    pub fn lanes(self) -> [Vec3; LANES] {
        std::array::from_fn(|i| Vec3::new(self.x.0[i], self.y.0[i], self.z.0[i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pack(a: [Vec3; LANES]) -> Vec3x8 {
        Vec3x8 { x: F32x8(a.map(|v| v.x)), y: F32x8(a.map(|v| v.y)), z: F32x8(a.map(|v| v.z)) }
    }

    fn same_bits(lanes: [Vec3; LANES], scalar: [Vec3; LANES]) {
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
            Vec3::new(f32::NAN, 1.0, 0.0),
            Vec3::new(-0.0, 0.0, -0.0),
            Vec3::new(1e-40, -1e-40, 1e-39),
            Vec3::new(0.577, 0.577, -0.577),
        ];
        let ws = [
            Vec3::new(0.1, 0.2, 0.7),
            Vec3::new(-3.0, 5.5, 1e-3),
            Vec3::X,
            Vec3::new(0.25, 1.0, 2.0),
            Vec3::new(2.0, f32::INFINITY, 1.0),
            Vec3::new(-1.0, -2.0, -3.0),
            Vec3::new(1e20, 1e-20, 3.0),
            Vec3::ONE,
        ];
        let (v, w) = (pack(vs), pack(ws));
        same_bits(v.normalize_or_zero().lanes(), vs.map(Vec3::normalize_or_zero));
        same_bits(v.add(w).lanes(), std::array::from_fn(|i| vs[i] + ws[i]));
        same_bits(v.sub(w).mul(v).lanes(), std::array::from_fn(|i| (vs[i] - ws[i]) * vs[i]));
        let s = F32x8([0.5, -2.0, 1e-3, 3.0, f32::NAN, -0.0, 1e30, 7.0]);
        same_bits(v.scale(s).lanes(), std::array::from_fn(|i| vs[i] * s.0[i]));
        let odd = F32x8([0.0, -0.0, f32::MAX, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, 1e-45, -3.5]);
        for (i, &finite) in odd.is_finite().0.iter().enumerate() {
            assert_eq!(finite == u32::MAX, odd.0[i].is_finite(), "{}", odd.0[i]);
        }
        let dots = v.dot(w);
        let maxed = dots.max_zero();
        for i in 0..LANES {
            assert_eq!(dots.0[i].to_bits(), vs[i].dot(ws[i]).to_bits());
            let glam_max = glam::Vec4::splat(dots.0[i]).max(glam::Vec4::ZERO).x;
            assert_eq!(maxed.0[i].to_bits(), glam_max.to_bits(), "max of {}", dots.0[i]);
        }
    }
}

//! Two lane vectors that go through shading side by side: every operation is the
//! lane type's own, applied to each half.
//!
//! A group of Phong pixels is one long chain of dependent operations (the
//! barycentric divide, three normalisations with a square root and a divide
//! each, the specular power's squarings), and a group's few hundred vector
//! operations fill the reorder window before the next group's can start: the
//! core mostly waits on latencies. Two groups as one [`Pair`] interleave two
//! independent chains instruction by instruction. Lane `i` of each half still
//! runs exactly its own operations, so the bits are those of the half shaded
//! alone.

use std::ops::{Add, Div, Mul, Sub};

use super::lanes::{Lanes, Vec3s};

/// Two lane vectors, `a` and `b`, as one vector of twice the lanes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Pair<L> {
    /// The first half.
    pub a: L,
    /// The second half.
    pub b: L,
}

macro_rules! operator {
    ($trait:ident, $method:ident) => {
        impl<L: Lanes> $trait for Pair<L> {
            type Output = Self;

            #[inline(always)]
            fn $method(self, other: Self) -> Self {
                Pair { a: self.a.$method(other.a), b: self.b.$method(other.b) }
            }
        }
    };
}
operator!(Add, add);
operator!(Sub, sub);
operator!(Mul, mul);
operator!(Div, div);

impl<L: Lanes> Lanes for Pair<L> {
    type Mask = (L::Mask, L::Mask);
    type Set = L::Set;

    #[inline(always)]
    fn set(self) -> L::Set {
        self.a.set()
    }

    #[inline(always)]
    fn splat(set: L::Set, v: f32) -> Self {
        let half = L::splat(set, v);
        Pair { a: half, b: half }
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        Pair { a: self.a.sqrt(), b: self.b.sqrt() }
    }

    #[inline(always)]
    fn max(self, other: Self) -> Self {
        Pair { a: self.a.max(other.a), b: self.b.max(other.b) }
    }

    #[inline(always)]
    fn gt(self, other: Self) -> Self::Mask {
        (self.a.gt(other.a), self.b.gt(other.b))
    }

    #[inline(always)]
    fn positive_finite(self) -> Self::Mask {
        (self.a.positive_finite(), self.b.positive_finite())
    }

    #[inline(always)]
    fn all((a, b): Self::Mask) -> bool {
        L::all(a) && L::all(b)
    }

    #[inline(always)]
    fn any((a, b): Self::Mask) -> bool {
        L::any(a) || L::any(b)
    }

    #[inline(always)]
    fn select((in_a, in_b): Self::Mask, x: Self, y: Self) -> Self {
        Pair { a: L::select(in_a, x.a, y.a), b: L::select(in_b, x.b, y.b) }
    }

    #[inline(always)]
    fn map(self, f: impl Fn(f32) -> f32) -> Self {
        Pair { a: self.a.map(&f), b: self.b.map(&f) }
    }
}

impl<L: Lanes> Vec3s<Pair<L>> {
    /// Vectors `a` and `b` as the two halves.
    #[inline(always)]
    pub fn pair(a: Vec3s<L>, b: Vec3s<L>) -> Self {
        Vec3s { x: Pair { a: a.x, b: b.x }, y: Pair { a: a.y, b: b.y }, z: Pair { a: a.z, b: b.z } }
    }

    /// The two halves.
    #[inline(always)]
    pub fn halves(self) -> [Vec3s<L>; 2] {
        [Vec3s { x: self.x.a, y: self.y.a, z: self.z.a }, Vec3s { x: self.x.b, y: self.y.b, z: self.z.b }]
    }
}

#[cfg(test)]
mod tests {
    use glam::Vec4;

    use super::super::lanes::Vec3x4;
    use super::*;

    /// Awkward lanes: zeros of both signs, a subnormal, NaN, infinities, huge and
    /// tiny values, so that every operation meets its edge cases.
    fn awkward(seed: u32) -> Vec4 {
        const VALUES: [f32; 12] =
            [0.0, -0.0, 1e-40, f32::NAN, f32::INFINITY, -f32::INFINITY, 3.0e38, -7.5, 0.3, 1.0, 2.5e-20, 1.7];
        Vec4::from_array(std::array::from_fn(|i| VALUES[(seed as usize * 5 + i * 7) % VALUES.len()]))
    }

    fn same_bits(pair: Pair<Vec4>, a: Vec4, b: Vec4) -> bool {
        let bits = |v: Vec4| v.to_array().map(f32::to_bits);
        bits(pair.a) == bits(a) && bits(pair.b) == bits(b)
    }

    /// Every operation of a pair gives, in each half, the bits of that operation
    /// on the half alone.
    #[test]
    fn each_half_is_the_lane_operation_alone() {
        for seed in 0..24 {
            let (a, b, c, d) = (awkward(seed), awkward(seed + 3), awkward(seed + 7), awkward(seed + 11));
            let (p, q) = (Pair { a, b }, Pair { a: c, b: d });
            assert!(same_bits(p + q, a + c, b + d), "{seed}");
            assert!(same_bits(p - q, a - c, b - d), "{seed}");
            assert!(same_bits(p * q, a * c, b * d), "{seed}");
            assert!(same_bits(p / q, a / c, b / d), "{seed}");
            assert!(same_bits(p.sqrt(), a.sqrt(), b.sqrt()), "{seed}");
            assert!(same_bits(p.max(q), Lanes::max(a, c), Lanes::max(b, d)), "{seed}");
            type L = Vec4;
            let mask = p.gt(q);
            let (above_a, above_b) = (Lanes::gt(a, c), Lanes::gt(b, d));
            let selected = (L::select(above_a, a, c), L::select(above_b, b, d));
            assert!(same_bits(Pair::select(mask, p, q), selected.0, selected.1), "{seed}");
            let (finite_a, finite_b) = (a.positive_finite(), b.positive_finite());
            assert_eq!(<Pair<L>>::all(p.positive_finite()), L::all(finite_a) && L::all(finite_b), "{seed}");
            assert_eq!(<Pair<L>>::any(p.positive_finite()), L::any(finite_a) || L::any(finite_b), "{seed}");
            assert_eq!(<Pair<L>>::any(mask), L::any(above_a) || L::any(above_b), "{seed}");
            assert_eq!(<Pair<L>>::all(mask), L::all(above_a) && L::all(above_b), "{seed}");
            assert!(same_bits(p.map(f32::exp2), a.map(f32::exp2), b.map(f32::exp2)), "{seed}");
            let v = |s: u32| Vec3x4 { x: awkward(s), y: awkward(s + 1), z: awkward(s + 2) };
            let [first, second] = Vec3s::pair(v(seed), v(seed + 5)).normalize_or_zero().halves();
            let bits = |v: Vec3x4| v.lanes().map(|l| l.to_array().map(f32::to_bits));
            assert_eq!(bits(first), bits(v(seed).normalize_or_zero()), "{seed}");
            assert_eq!(bits(second), bits(v(seed + 5).normalize_or_zero()), "{seed}");
        }
    }
}

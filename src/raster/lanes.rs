//! Four pixels' 3-vectors at once, one pixel per lane (structure of arrays).
//!
//! Every operation is the lane-by-lane copy of the glam `Vec3` operation it is
//! named after, with the same operations in the same order: SSE's packed add,
//! subtract, multiply, divide and square root round exactly like the scalar ones,
//! so lane `i` of a result is bit for bit what the scalar code gives for pixel `i`.

use glam::{BVec4A, Vec3, Vec4};

/// Four `Vec3`s: `x` holds the four x components, and so on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Vec3x4 {
    /// The x components.
    pub x: Vec4,
    /// The y components.
    pub y: Vec4,
    /// The z components.
    pub z: Vec4,
}

impl Vec3x4 {
    /// All four lanes zero.
    pub const ZERO: Self = Self { x: Vec4::ZERO, y: Vec4::ZERO, z: Vec4::ZERO };

    /// `v` in every lane.
    #[inline]
    pub fn splat(v: Vec3) -> Self {
        Self { x: Vec4::splat(v.x), y: Vec4::splat(v.y), z: Vec4::splat(v.z) }
    }

    /// `a + b` (glam's `Vec3 + Vec3`).
    #[inline]
    pub fn add(self, b: Self) -> Self {
        Self { x: self.x + b.x, y: self.y + b.y, z: self.z + b.z }
    }

    /// `a − b` (glam's `Vec3 − Vec3`).
    #[inline]
    pub fn sub(self, b: Self) -> Self {
        Self { x: self.x - b.x, y: self.y - b.y, z: self.z - b.z }
    }

    /// `v · s` per lane (glam's `Vec3 * f32`).
    #[inline]
    pub fn scale(self, s: Vec4) -> Self {
        Self { x: self.x * s, y: self.y * s, z: self.z * s }
    }

    /// Component-wise `a · b` (glam's `Vec3 * Vec3`).
    #[inline]
    pub fn mul(self, b: Self) -> Self {
        Self { x: self.x * b.x, y: self.y * b.y, z: self.z * b.z }
    }

    /// glam's `dot`: `(x·x' + y·y') + z·z'`.
    #[inline]
    pub fn dot(self, b: Self) -> Vec4 {
        self.x * b.x + self.y * b.y + self.z * b.z
    }

    /// glam's `normalize_or_zero`: times `1 / sqrt(dot)` where that is finite and
    /// positive, zero elsewhere.
    #[inline]
    pub fn normalize_or_zero(self) -> Self {
        let rcp = Vec4::ONE / self.dot(self).sqrt();
        let unit = rcp.is_finite_mask() & rcp.cmpgt(Vec4::ZERO);
        Self::select_unless_all(unit, self.scale(rcp), Self::ZERO)
    }

    /// [`Vec3x4::select`], skipped when every lane takes `a` (the usual case of a
    /// normalise or a lit test): the same lanes, without the nine and/andnot/or.
    #[inline]
    pub fn select_unless_all(mask: BVec4A, a: Self, b: Self) -> Self {
        if mask.all() { a } else { Self::select(mask, a, b) }
    }

    /// Lane by lane: `a` where `mask`, else `b`.
    #[inline]
    pub fn select(mask: BVec4A, a: Self, b: Self) -> Self {
        Self {
            x: Vec4::select(mask, a.x, b.x),
            y: Vec4::select(mask, a.y, b.y),
            z: Vec4::select(mask, a.z, b.z),
        }
    }

    /// `Σ corners[k] · weights[k]` in the order of `shade`'s `mix`, each lane with
    /// its own corners (splat them for one triangle).
    #[inline]
    pub fn mix(weights: [Vec4; 3], corners: [Self; 3]) -> Self {
        let [a, b, c] = corners;
        a.scale(weights[0]).add(b.scale(weights[1])).add(c.scale(weights[2]))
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
}

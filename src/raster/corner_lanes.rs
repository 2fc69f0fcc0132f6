//! A triangle's three corners in lanes, for the shader's per-triangle load.
//!
//! Corner `k`'s x, y and z sit in lane `k` of three `Vec4`s (a [`Vec3x4`]; lane 3
//! is spare). The load transforms, normalises and mixes its three corners' normals
//! and positions: written as glam `Vec3` code that is one scalar operation per
//! component and corner, with an integer finiteness test per normalise; in lanes,
//! one SSE operation does all three corners. Every function here is the lane-by-lane
//! copy of the glam code it replaces, the same operations in the same order
//! (operands too), and SSE's packed multiply, add, divide and square root round
//! exactly like the scalar ones, so lane `k` is bit for bit the scalar result for
//! corner `k` (see [`super::lanes`], whose `normalize_or_zero` this uses).

use glam::{Mat3, Mat4, Vec3, Vec4, Vec4Swizzles};

use super::lanes::Vec3x4;

/// `model.project_point3(point)` exactly as glam computes it (the same `Vec4`
/// operations: columns times the coordinates, added onto the running sum, the
/// translation added, divided by w), kept as the `Vec4` it divides: its x, y, z
/// are the projected point's.
#[inline(always)]
pub(crate) fn project(model: &Mat4, point: Vec3) -> Vec4 {
    let mut res = model.x_axis * point.x;
    res = model.y_axis * point.y + res;
    res = model.z_axis * point.z + res;
    res = model.w_axis + res;
    res / res.w
}

/// The x, y, z of three `Vec4`s as corner lanes (a 4×4 transpose; w dropped).
#[inline(always)]
pub(crate) fn from_points(points: [Vec4; 3]) -> Vec3x4 {
    let t = Mat4::from_cols(points[0], points[1], points[2], Vec4::ZERO).transpose();
    Vec3x4 { x: t.x_axis, y: t.y_axis, z: t.z_axis }
}

/// Three vectors as corner lanes.
#[inline(always)]
pub(crate) fn from_vectors(v: [Vec3; 3]) -> Vec3x4 {
    let [a, b, c] = v;
    Vec3x4 {
        x: Vec4::new(a.x, b.x, c.x, 0.0),
        y: Vec4::new(a.y, b.y, c.y, 0.0),
        z: Vec4::new(a.z, b.z, c.z, 0.0),
    }
}

/// `m * v` of each corner, as glam's `Mat3::mul_vec3` computes it:
/// `(x_axis·v.x + y_axis·v.y) + z_axis·v.z`, the matrix element first in each product.
#[inline(always)]
pub(crate) fn transform(m: &Mat3, v: Vec3x4) -> Vec3x4 {
    let row = |x: f32, y: f32, z: f32| Vec4::splat(x) * v.x + Vec4::splat(y) * v.y + Vec4::splat(z) * v.z;
    Vec3x4 {
        x: row(m.x_axis.x, m.y_axis.x, m.z_axis.x),
        y: row(m.x_axis.y, m.y_axis.y, m.z_axis.y),
        z: row(m.x_axis.z, m.y_axis.z, m.z_axis.z),
    }
}

/// Corner `k` of `v` as a `Vec3`.
#[inline(always)]
pub(crate) fn corner(v: Vec3x4, k: usize) -> Vec3 {
    Vec3::new(v.x[k], v.y[k], v.z[k])
}

/// A set-up triangle's corners as weights of its source triangle's corners, in
/// lanes: lane `k` of `self.0[j]` is the weight of source corner `j` in corner `k`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CornerWeights([Vec4; 3]);

impl CornerWeights {
    /// Corner k is source corner k.
    pub const SAME: Self = Self([Vec4::new(1.0, 0.0, 0.0, 0.0), Vec4::new(0.0, 1.0, 0.0, 0.0), Vec4::Z]);
    /// Corners 1 and 2 swapped.
    pub const SWAPPED: Self = Self([Vec4::new(1.0, 0.0, 0.0, 0.0), Vec4::Z, Vec4::new(0.0, 1.0, 0.0, 0.0)]);

    /// From one weight vector per corner: `weights[k]` holds corner k's weights of
    /// the three source corners.
    #[inline(always)]
    pub fn of_corners(weights: [Vec3; 3]) -> Self {
        let lanes = from_vectors(weights);
        Self([lanes.x, lanes.y, lanes.z])
    }

    /// Corner `k` of the result is `mix(weights of corner k, source corners of v)`:
    /// `(v₀·w₀ + v₁·w₁) + v₂·w₂` per component, the source value first.
    #[inline(always)]
    pub fn mix(&self, v: Vec3x4) -> Vec3x4 {
        let [w0, w1, w2] = self.0;
        let mix = |c: Vec4| c.xxxx() * w0 + c.yyyy() * w1 + c.zzzz() * w2;
        Vec3x4 { x: mix(v.x), y: mix(v.y), z: mix(v.z) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_random::Random;

    fn bits(v: Vec3) -> [u32; 3] {
        v.to_array().map(f32::to_bits)
    }

    /// Each function against the glam code it copies, on random and special values.
    #[test]
    fn corner_lanes_are_the_scalar_glam_code_bit_for_bit() {
        let mut random = Random(0xC0_4E45_1A4E_5EED);
        let specials = [Vec3::ZERO, Vec3::new(-0.0, 0.0, -0.0), Vec3::new(1e-30, -1e-25, 3e-20), Vec3::X];
        for round in 0..5_000 {
            let mut vector = |scale: f32| {
                Vec3::new(
                    random.float(-scale, scale),
                    random.float(-scale, scale),
                    random.float(-scale, scale),
                )
            };
            let mut v = [vector(3.0), vector(3.0), vector(3.0)];
            if round % 7 == 0 {
                v[round % 3] = specials[round / 7 % 4];
            }
            let model = Mat4::from_cols(
                vector(2.0).extend(0.0),
                vector(2.0).extend(0.0),
                vector(2.0).extend(0.0),
                vector(5.0).extend(1.0),
            );
            let model = if round % 2 == 0 {
                model
            } else {
                glam::camera::rh::proj::directx::perspective(0.9, 1.3, 0.1, 10.0) * model
            };
            let normal_matrix = Mat3::from_mat4(model).inverse().transpose();
            let weights = match round % 3 {
                0 => [Vec3::X, Vec3::Y, Vec3::Z],
                1 => [Vec3::X, Vec3::Z, Vec3::Y],
                _ => [0, 1, 2].map(|_| {
                    let (a, b) = (random.float(0.0, 1.0), random.float(0.0, 1.0));
                    Vec3::new(a, (1.0 - a) * b, 1.0 - a - (1.0 - a) * b)
                }),
            };
            let lanes_weights = match round % 3 {
                0 => CornerWeights::SAME,
                1 => CornerWeights::SWAPPED,
                _ => CornerWeights::of_corners(weights),
            };
            let mix = |w: Vec3, v: [Vec3; 3]| v[0] * w.x + v[1] * w.y + v[2] * w.z;
            // Positions: projected, then mixed.
            let world = v.map(|p| model.project_point3(p));
            let points = from_points(v.map(|p| project(&model, p)));
            let mixed = lanes_weights.mix(points);
            for k in 0..3 {
                assert_eq!(bits(corner(points, k)), bits(world[k]), "projected corner {k}, round {round}");
                assert_eq!(bits(corner(mixed, k)), bits(mix(weights[k], world)), "mixed point {k}");
            }
            // Normals: transformed, normalised, mixed, normalised, flipped.
            let side = if round % 5 == 0 { -1.0 } else { 1.0 };
            let scalar = v.map(|n| (normal_matrix * n).normalize_or_zero());
            let scalar = weights.map(|w| mix(w, scalar).normalize_or_zero() * side);
            let normals = transform(&normal_matrix, from_vectors(v)).normalize_or_zero();
            let normals = lanes_weights.mix(normals).normalize_or_zero().scale(Vec4::splat(side));
            for (k, &want) in scalar.iter().enumerate() {
                assert_eq!(bits(corner(normals, k)), bits(want), "normal {k}, round {round}");
            }
        }
    }
}

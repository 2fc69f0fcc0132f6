//! An arrow along +Z: a cylinder shaft and a cone head, one closed surface of revolution.

use glam::{Vec2, Vec3};

use super::builder::{Builder, turn_fraction};
use crate::mesh::Mesh;
use crate::transform::trig;

/// Slices around the axis.
const SEGMENTS: u32 = 24;
/// The profile `(radius, z)` from the tail's centre to the tip, revolved around +Z.
const PROFILE: [(f32, f32); 5] = [(0.0, 0.0), (0.05, 0.0), (0.05, 0.7), (0.12, 0.7), (0.0, 1.0)];

/// A unit arrow along +Z: tail centred on the origin, tip at (0, 0, 1); a shaft of
/// radius 0.05 up to z = 0.7, then a cone of base radius 0.12. Scale it by a vector's
/// length and rotate +Z onto it to draw the vector. Each band of the profile (tail disc,
/// shaft, collar, cone) has its own vertices, smooth around the axis and hard between
/// bands. One part `arrow`, no UVs.
///
/// ```
/// let arrow = gimbal::mesh::primitives::arrow();
/// let bounds = arrow.bounds().unwrap();
/// assert_eq!((bounds.min.z, bounds.max.z), (0.0, 1.0));
/// ```
pub fn arrow() -> Mesh {
    let mut b = Builder::default();
    for band in PROFILE.windows(2) {
        revolve_band(&mut b, band[0], band[1]);
    }
    b.end_part("arrow", None);
    b.finish()
}

/// The point at `radius`, `z` and slice `j`; `(r cos φ, r sin φ, z)`.
fn ring(radius: f32, z: f32, j: u32) -> Vec3 {
    let (sin, cos) = trig::sin_cos(turn_fraction(j, SEGMENTS));
    Vec3::new(radius * cos, radius * sin, z)
}

/// Revolves the profile segment `low → high` around Z. Its outward normal in the
/// (radius, z) half-plane is the segment direction turned clockwise, `(dz, −dr)`;
/// triangles whose two corners sit on the axis (radius 0) are skipped.
fn revolve_band(b: &mut Builder, low: (f32, f32), high: (f32, f32)) {
    let flat_normal = Vec2::new(high.1 - low.1, -(high.0 - low.0)).normalize_or_zero();
    let normal = |j: u32| ring(flat_normal.x, 0.0, j) + Vec3::Z * flat_normal.y;
    let mut ids = Vec::with_capacity(2 * (SEGMENTS as usize + 1));
    for j in 0..=SEGMENTS {
        ids.push((
            b.vertex(ring(low.0, low.1, j), normal(j), None),
            b.vertex(ring(high.0, high.1, j), normal(j), None),
        ));
    }
    for j in 0..SEGMENTS as usize {
        let ((low_left, high_left), (low_right, high_right)) = (ids[j], ids[j + 1]);
        // Seen from outside, slices grow to the right and the profile runs upward.
        if low.0 != 0.0 {
            b.triangle(low_left, low_right, high_right);
        }
        if high.0 != 0.0 {
            b.triangle(low_left, high_right, high_left);
        }
    }
}

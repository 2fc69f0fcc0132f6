//! The ring torus around the Y axis.

use glam::{Vec2, Vec3};

use super::PrimitiveError;
use super::builder::{Builder, around_y, turn_fraction};
use crate::mesh::Mesh;
use crate::transform::trig;

/// A torus around the Y axis: a tube of radius `minor` whose centre circles at radius
/// `major` in the XZ plane, with `segments` steps around Y and `sides` around the tube.
/// Smooth normals, UVs: u around Y (from +Z toward +X), v around the tube (from the
/// outer equator upward). `0 < minor < major` finite, `segments` and `sides` in 3..=2048.
///
/// ```
/// let torus = gimbal::mesh::primitives::torus(1.0, 0.25, 24, 12).unwrap();
/// assert_eq!(torus.triangle_count(), 2 * 24 * 12);
/// assert_eq!(torus.bounds().unwrap().max.y, 0.25);
/// assert!(gimbal::mesh::primitives::torus(0.5, 1.0, 24, 12).is_err());
/// ```
pub fn torus(major: f32, minor: f32, segments: u32, sides: u32) -> Result<Mesh, PrimitiveError> {
    let radii_ok = major.is_finite() && minor.is_finite() && minor > 0.0 && minor < major;
    if !radii_ok {
        return Err(PrimitiveError {
            shape: "torus",
            parameter: "radii (major, minor)",
            value: format!("({major}, {minor})"),
            allowed: "finite with 0 < minor < major",
        });
    }
    super::check_count("torus", "segments", segments, 3..=2048, "3..=2048")?;
    super::check_count("torus", "sides", sides, 3..=2048, "3..=2048")?;
    let mut b = Builder::default();
    let columns = sides + 1;
    // Vertex (step i around Y, step j around the tube) has index i · columns + j.
    for i in 0..=segments {
        let outward = around_y(turn_fraction(i, segments));
        for j in 0..=sides {
            let (sin_tube, cos_tube) = trig::sin_cos(turn_fraction(j, sides));
            let normal = outward * cos_tube + Vec3::Y * sin_tube;
            let uv = Vec2::new(i as f32 / segments as f32, j as f32 / sides as f32);
            b.vertex(outward * major + normal * minor, normal, Some(uv));
        }
    }
    for i in 0..segments {
        for j in 0..sides {
            // Seen from outside, i grows to the right and j upward.
            let bottom_left = i * columns + j;
            let (bottom_right, top_left) = (bottom_left + columns, bottom_left + 1);
            b.quad(bottom_left, bottom_right, bottom_right + 1, top_left);
        }
    }
    b.end_part("torus", None);
    Ok(b.finish())
}

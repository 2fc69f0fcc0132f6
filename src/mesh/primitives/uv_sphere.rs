//! The latitude-longitude sphere.

use glam::{Vec2, Vec3};

use super::builder::{Builder, around_y, turn_fraction};
use super::{PrimitiveError, check_count};
use crate::mesh::Mesh;
use crate::transform::trig;

/// The unit sphere (radius 1) in `rings` latitude bands from the +Y pole down and
/// `segments` longitude slices, with smooth normals (the normalized position) and UVs:
/// u runs 0..1 around from +Z toward +X, v from 1 at the north pole to 0 at the south
/// (OBJ convention). Each pole has one vertex per slice, its u the slice's middle; the polar bands
/// have one triangle per slice, the others two: `2 · segments · (rings − 1)` triangles.
/// `segments` in 3..=2048, `rings` in 2..=2048.
///
/// ```
/// let sphere = gimbal::mesh::primitives::uv_sphere(16, 8).unwrap();
/// assert_eq!(sphere.triangle_count(), 2 * 16 * 7);
/// assert!(gimbal::mesh::primitives::uv_sphere(2, 8).is_err());
/// ```
pub fn uv_sphere(segments: u32, rings: u32) -> Result<Mesh, PrimitiveError> {
    check_count("uv_sphere", "segments", segments, 3..=2048, "3..=2048")?;
    check_count("uv_sphere", "rings", rings, 2..=2048, "2..=2048")?;
    let mut b = Builder::default();
    let columns = segments + 1;
    // Vertex (ring i, column j) has index i · columns + j.
    for i in 0..=rings {
        for j in 0..=segments {
            let position = ring_point(i, rings, j, segments);
            let uv = Vec2::new(column_u(i, rings, j, segments), 1.0 - i as f32 / rings as f32);
            b.vertex(position, position, Some(uv));
        }
    }
    for i in 0..rings {
        for j in 0..segments {
            let (top_left, top_right) = (i * columns + j, i * columns + j + 1);
            let (bottom_left, bottom_right) = (top_left + columns, top_right + columns);
            // Counter-clockwise seen from outside: columns grow to the right, rings downward.
            if i != 0 {
                b.triangle(bottom_left, top_right, top_left);
            }
            if i != rings - 1 {
                b.triangle(bottom_left, bottom_right, top_right);
            }
        }
    }
    b.end_part("uv_sphere", None);
    Ok(b.finish())
}

/// The texture u of column `j`. A pole vertex serves one slice, so it takes the u of
/// that slice's middle: at the north pole column `j` closes slice `j − 1`, at the south
/// pole slice `j` (the one unused pole column at each end is dropped).
fn column_u(i: u32, rings: u32, j: u32, segments: u32) -> f32 {
    let middle_offset = match i {
        0 => -0.5,
        _ if i == rings => 0.5,
        _ => 0.0,
    };
    (j as f32 + middle_offset) / segments as f32
}

/// The point of ring `i` (0 at +Y) and column `j`; the poles are set exactly.
fn ring_point(i: u32, rings: u32, j: u32, segments: u32) -> Vec3 {
    if i == 0 {
        return Vec3::Y;
    }
    if i == rings {
        return Vec3::NEG_Y;
    }
    let (sin_polar, cos_polar) = trig::sin_cos(std::f32::consts::PI * i as f32 / rings as f32);
    around_y(turn_fraction(j, segments)) * sin_polar + Vec3::Y * cos_polar
}

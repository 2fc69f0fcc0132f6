//! A disc of triangles around one centre vertex.

use glam::{Vec2, Vec3};

use super::builder::{Builder, turn_fraction};
use super::{PrimitiveError, check_count};
use crate::mesh::Mesh;
use crate::transform::trig;

/// The unit disc in the XY plane facing +Z as `n` triangles around the centre vertex,
/// the last closing back onto the first rim vertex: every triangle shares the centre and
/// two edges with its neighbours. Rim vertex `k` is at angle `2πk/n` from +X. Normals
/// +Z; UVs map the disc into 0..1 (`(x + 1) / 2, (y + 1) / 2`). `n` in 3..=1048576.
///
/// ```
/// let fan = gimbal::mesh::primitives::fan(64).unwrap();
/// assert_eq!((fan.positions().len(), fan.triangle_count()), (65, 64));
/// ```
pub fn fan(n: u32) -> Result<Mesh, PrimitiveError> {
    check_count("fan", "n", n, 3..=1 << 20, "3..=1048576")?;
    let mut b = Builder::default();
    let uv_of = |p: Vec3| Vec2::new((p.x + 1.0) * 0.5, (p.y + 1.0) * 0.5);
    let centre = b.vertex(Vec3::ZERO, Vec3::Z, Some(uv_of(Vec3::ZERO)));
    let rim: Vec<u32> = (0..n)
        .map(|k| {
            let (sin, cos) = trig::sin_cos(turn_fraction(k, n));
            let p = Vec3::new(cos, sin, 0.0);
            b.vertex(p, Vec3::Z, Some(uv_of(p)))
        })
        .collect();
    for k in 0..n as usize {
        b.triangle(centre, rim[k], rim[(k + 1) % n as usize]);
    }
    b.end_part("fan", None);
    Ok(b.finish())
}

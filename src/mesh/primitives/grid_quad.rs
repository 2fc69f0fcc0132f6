//! A finely subdivided square, for coverage tests.

use glam::{Vec2, Vec3};

use super::builder::Builder;
use super::{PrimitiveError, check_count};
use crate::mesh::Mesh;

/// The square −1..1 in the XY plane facing +Z, cut into `n × n` cells of two triangles
/// each, every interior vertex shared by six triangles: a mesh with many shared edges
/// for crack and double-hit tests. Normals +Z; UVs 0..1 with u along +X and v along +Y.
/// Grid point `(i, j)` sits at `x = (2i − n) / n`, `y = (2j − n) / n`. `n` in 1..=2048.
///
/// ```
/// let grid = gimbal::mesh::primitives::grid_quad(4).unwrap();
/// assert_eq!((grid.positions().len(), grid.triangle_count()), (25, 32));
/// ```
pub fn grid_quad(n: u32) -> Result<Mesh, PrimitiveError> {
    check_count("grid_quad", "n", n, 1..=2048, "1..=2048")?;
    let mut b = Builder::default();
    let size = n as f32;
    let coordinate = |i: u32| (2.0 * i as f32 - size) / size;
    // Grid point (i, j) has index j · (n + 1) + i.
    for j in 0..=n {
        for i in 0..=n {
            let uv = Vec2::new(i as f32 / size, j as f32 / size);
            b.vertex(Vec3::new(coordinate(i), coordinate(j), 0.0), Vec3::Z, Some(uv));
        }
    }
    for j in 0..n {
        for i in 0..n {
            let bottom_left = j * (n + 1) + i;
            let top_left = bottom_left + n + 1;
            b.quad(bottom_left, bottom_left + 1, top_left + 1, top_left);
        }
    }
    b.end_part("grid_quad", None);
    Ok(b.finish())
}

//! An extruded capital F, the shape whose every reflection and rotation shows.

use glam::{Vec2, Vec3};

use super::builder::Builder;
use crate::mesh::Mesh;

/// The F's outline in letter units, counter-clockwise seen from the front, starting at
/// the foot of the stem. Points on the stem's left edge and the top bar's upper edge
/// where the front face is cut into rectangles are part of the outline, so no edge has
/// a vertex in its middle (the mesh stays watertight).
const OUTLINE: [[f32; 2]; 14] = [
    [0.0, 0.0],
    [0.3, 0.0],
    [0.3, 0.55],
    [0.7, 0.55],
    [0.7, 0.8],
    [0.3, 0.8],
    [0.3, 1.1],
    [0.9, 1.1],
    [0.9, 1.4],
    [0.3, 1.4],
    [0.0, 1.4],
    [0.0, 1.1],
    [0.0, 0.8],
    [0.0, 0.55],
];
/// The front face as rectangles, corners as indices into [`OUTLINE`], counter-clockwise.
const FRONT: [[usize; 4]; 6] = [
    [0, 1, 2, 13],  // stem, below the middle bar
    [13, 2, 5, 12], // stem, beside the middle bar
    [2, 3, 4, 5],   // middle bar
    [12, 5, 6, 11], // stem, between the bars
    [11, 6, 9, 10], // stem, beside the top bar
    [6, 7, 8, 9],   // top bar
];
/// Half the letter's depth.
const HALF_DEPTH: f32 = 0.15;
/// The letter's centre in letter units, moved to the origin.
const CENTRE: Vec2 = Vec2::new(0.45, 0.7);

/// A capital F 1.4 tall (y), 0.9 wide (x) and 0.3 deep (z), centred at the origin, its
/// front face toward +Z (reading correctly from the default camera), the bars pointing
/// to +X. It has no symmetry at all, so a mirror, a flip or a rotation of it is always
/// visible in a picture. Flat normals; one part `letter_f`, no UVs.
///
/// ```
/// let f = gimbal::mesh::primitives::letter_f();
/// assert_eq!(f.triangle_count(), 2 * 6 * 2 + 2 * 14);
/// ```
pub fn letter_f() -> Mesh {
    let front: Vec<Vec3> =
        OUTLINE.iter().map(|&[x, y]| (Vec2::new(x, y) - CENTRE).extend(HALF_DEPTH)).collect();
    let back: Vec<Vec3> = front.iter().map(|p| Vec3::new(p.x, p.y, -HALF_DEPTH)).collect();
    let mut b = Builder::default();
    for [p, q, r, s] in FRONT {
        b.flat_polygon(&[front[p], front[q], front[r], front[s]]);
        // The back face is the front seen from behind: the same corners in reverse.
        b.flat_polygon(&[back[s], back[r], back[q], back[p]]);
    }
    for k in 0..OUTLINE.len() {
        let next = (k + 1) % OUTLINE.len();
        // The outline runs with the letter on its left, so this quad faces outward.
        b.flat_polygon(&[front[k], back[k], back[next], front[next]]);
    }
    b.end_part("letter_f", None);
    b.finish()
}

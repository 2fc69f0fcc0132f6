//! Polygons (`f` with more than three vertices) to triangles.
//!
//! tobj's own triangulation fans every polygon from its first vertex, which is only
//! right for convex polygons: a LightWave ring (one `f` tracing an annulus, outer
//! circle, a bridge, the inner circle backwards) comes out as a filled disc. So:
//! - a triangle is kept as it is;
//! - a polygon that is convex in its best-fit plane is fanned from its first vertex,
//!   exactly as tobj did (so meshes of quads and convex polygons load unchanged);
//! - any other polygon is ear-clipped in its best-fit plane by `earcutr` (the Rust
//!   port of mapbox's earcut), and every triangle is turned to the polygon's winding
//!   so the front stays the front.
//!
//! The best-fit plane's normal is Newell's: `Σ (yᵢ − yᵢ₊₁)(zᵢ + zᵢ₊₁)` and its cyclic
//! permutations, the polygon's vector area, which points along the counter-clockwise
//! normal even when the polygon is not quite planar. The plane's axes `u`, `v` are an
//! orthonormal basis aligned with it, as in the lecture's *General case for
//! constructing coordinate system* (`w` the normal, `u ⊥ w`, `v = w × u`).

use glam::{DVec2, DVec3, Vec3};

/// The triangles of one polygon, as corner numbers `0..corners.len()`, appended to
/// `out` (three per triangle, counter-clockwise as the polygon winds).
pub(crate) fn triangulate(corners: &[Vec3], out: &mut Vec<usize>) {
    let n = corners.len();
    if n < 3 {
        return;
    }
    let Some(flat) = (n > 3).then(|| project_to_plane(corners)).flatten() else {
        fan(n, out);
        return;
    };
    if is_convex(&flat) {
        fan(n, out);
        return;
    }
    let coordinates: Vec<f64> = flat.iter().flat_map(|p| [p.x, p.y]).collect();
    match earcutr::earcut(&coordinates, &[], 2) {
        Ok(triangles) if !triangles.is_empty() && triangles.iter().all(|&i| i < n) => {
            for t in triangles.chunks_exact(3) {
                let (a, b, c) = (t[0], t[1], t[2]);
                // The plane's basis makes the polygon counter-clockwise: keep every ear so.
                let ccw = (flat[b] - flat[a]).perp_dot(flat[c] - flat[a]) >= 0.0;
                out.extend(if ccw { [a, b, c] } else { [a, c, b] });
            }
        }
        // earcut found nothing to clip (a polygon folded onto a line): fan as before.
        _ => fan(n, out),
    }
}

/// Triangles `(0, i, i + 1)`: tobj's fan.
fn fan(n: usize, out: &mut Vec<usize>) {
    for i in 1..n - 1 {
        out.extend([0, i, i + 1]);
    }
}

/// The corners in 2D coordinates of the best-fit plane, seen from its front (so a
/// counter-clockwise polygon stays counter-clockwise); `None` when the polygon has no
/// area (all corners on a line).
fn project_to_plane(corners: &[Vec3]) -> Option<Vec<DVec2>> {
    let points: Vec<DVec3> = corners.iter().map(|p| p.as_dvec3()).collect();
    let mut normal = DVec3::ZERO;
    for (i, &p) in points.iter().enumerate() {
        let q = points[(i + 1) % points.len()];
        normal += DVec3::new((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x), (p.x - q.x) * (p.y + q.y));
    }
    let normal = normal.try_normalize()?;
    // u, v, normal right-handed: u × v = normal.
    let u = normal.any_orthonormal_vector();
    let v = normal.cross(u);
    Some(points.iter().map(|&p| DVec2::new(p.dot(u), p.dot(v))).collect())
}

/// Whether a counter-clockwise polygon is convex: it never turns right, and its edge
/// directions go round once (x of the direction changes sign at most twice, which
/// rules out a star that turns left all the way round twice).
fn is_convex(flat: &[DVec2]) -> bool {
    let n = flat.len();
    let edge = |i: usize| flat[(i + 1) % n] - flat[i % n];
    let mut sign_changes = 0;
    let mut last_sign = 0.0;
    for i in 0..n {
        if edge(i).perp_dot(edge(i + 1)) < 0.0 {
            return false;
        }
        let dx = edge(i).x;
        if dx != 0.0 {
            let sign = dx.signum();
            if last_sign != 0.0 && sign != last_sign {
                sign_changes += 1;
            }
            last_sign = sign;
        }
    }
    // Counted cyclically: the wrap from the last edge to the first may add one.
    let first_sign = (0..n).map(|i| edge(i).x).find(|&dx| dx != 0.0).map_or(0.0, f64::signum);
    if first_sign != 0.0 && first_sign != last_sign {
        sign_changes += 1;
    }
    sign_changes <= 2
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangles(corners: &[Vec3]) -> Vec<usize> {
        let mut out = Vec::new();
        triangulate(corners, &mut out);
        out
    }

    fn area(corners: &[Vec3], triangles: &[usize]) -> f32 {
        triangles
            .chunks_exact(3)
            .map(|t| (corners[t[1]] - corners[t[0]]).cross(corners[t[2]] - corners[t[0]]).z * 0.5)
            .sum()
    }

    #[test]
    fn convex_polygons_fan_like_tobj() {
        let square = [Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y];
        assert_eq!(triangles(&square), [0, 1, 2, 0, 2, 3]);
        let tilted = square.map(|p| Vec3::new(p.x, p.y, p.x * 0.5 + 3.0));
        assert_eq!(triangles(&tilted), [0, 1, 2, 0, 2, 3]);
    }

    #[test]
    fn a_concave_l_keeps_its_area_and_winding() {
        // An L of three unit squares: a fan from corner 0 would cover the notch.
        let l =
            [(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)].map(|(x, y)| Vec3::new(x, y, 0.0));
        let t = triangles(&l);
        assert_eq!(t.len(), 12);
        assert_eq!(area(&l, &t), 3.0);
        for tri in t.chunks_exact(3) {
            assert!(area(&l, tri) > 0.0, "{tri:?} is clockwise");
        }
    }

    #[test]
    fn a_pentagram_is_not_convex() {
        let star: Vec<DVec2> = (0..5)
            .map(|k| {
                let a = f64::from(k * 2) * std::f64::consts::TAU / 5.0;
                DVec2::new(a.cos(), a.sin())
            })
            .collect();
        assert!(!is_convex(&star));
    }

    #[test]
    fn odd_polygons_never_panic_and_name_only_their_corners() {
        // Seeded pseudo-random polygons: self-intersecting, repeated corners, values
        // from 1e-30 to 1e30, all corners equal.
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let scales = [1e-30, 1.0, 1e30];
        for round in 0..2000 {
            let n = 4 + (next() % 12) as usize;
            let scale = scales[round % scales.len()];
            let corners: Vec<Vec3> = (0..n)
                .map(|_| {
                    let v = next();
                    let c = |shift: u32| ((v >> shift) % 5) as f32 - 2.0;
                    Vec3::new(c(0), c(8), if round % 2 == 0 { 0.0 } else { c(16) }) * scale
                })
                .collect();
            let t = triangles(&corners);
            assert!(t.len().is_multiple_of(3) && t.iter().all(|&i| i < n), "{corners:?}: {t:?}");
        }
    }

    #[test]
    fn points_on_a_line_fan() {
        let line = [Vec3::ZERO, Vec3::X, Vec3::X * 2.0, Vec3::X * 3.0];
        assert_eq!(triangles(&line), [0, 1, 2, 0, 2, 3]);
    }
}

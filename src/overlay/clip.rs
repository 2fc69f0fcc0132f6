//! Clipping a clip-space segment before the perspective divide.
//!
//! A segment is kept where it satisfies, in homogeneous clip coordinates,
//!
//! | plane | inside when |
//! |---|---|
//! | near | `z ≥ 0` |
//! | far | `z ≤ w` |
//! | positive w | `w ≥ MIN_W` |
//! | guard band | `−gx·w ≤ x ≤ gx·w`, `−gy·w ≤ y ≤ gy·w` |
//!
//! The guard band is the rasterizer's (`Viewport::guard_band`, 8192 pixels
//! beyond each side of the image). Lines stay straight under projection, so
//! cutting them there changes no visible pixel; it only keeps screen
//! coordinates bounded for tiny-skia and bounds the work of splitting a
//! segment into depth-tested pieces. The `w ≥ MIN_W` plane matters only for
//! unusual matrices: with glam's `perspective_rh`, `z ≥ 0` already implies
//! `w ≥ near > 0`.

use glam::Vec4;

/// The smallest `w` kept, so the divide never meets zero.
const MIN_W: f32 = 1e-6;

/// Signed distances of a clip-space point to the seven planes, inside ≥ 0.
fn plane_distances(clip: Vec4, (gx, gy): (f32, f32)) -> [f32; 7] {
    [
        clip.z,               // near
        clip.w - clip.z,      // far
        clip.w - MIN_W,       // in front of the eye
        gx * clip.w + clip.x, // guard left
        gx * clip.w - clip.x, // guard right
        gy * clip.w + clip.y, // guard bottom
        gy * clip.w - clip.y, // guard top
    ]
}

/// Clips the segment `a`–`b` (clip space) to the planes above, Liang–Barsky style;
/// `guard` holds the guard band's half extents in units of `w`.
///
/// Returns the kept part as parameters `(t_start, t_end)` along `a → b`, with
/// `0 ≤ t_start ≤ t_end ≤ 1`, or `None` when nothing is inside. A segment
/// with a non-finite coordinate (or whose distances overflow) is rejected.
pub(crate) fn clip_segment(a: Vec4, b: Vec4, guard: (f32, f32)) -> Option<(f32, f32)> {
    if !(a.is_finite() && b.is_finite()) {
        return None;
    }
    let (from, to) = (plane_distances(a, guard), plane_distances(b, guard));
    let (mut t_start, mut t_end) = (0.0_f32, 1.0_f32);
    for (&da, &db) in from.iter().zip(to.iter()) {
        // A NaN distance (from an overflow) counts as outside.
        let outside = |d: f32| d.is_nan() || d < 0.0;
        let (a_out, b_out) = (outside(da), outside(db));
        if a_out && b_out {
            return None;
        }
        if a_out == b_out {
            continue;
        }
        // The crossing is where the distance changes sign: d(t) = da + t (db − da).
        let t = da / (da - db);
        if t.is_nan() {
            return None;
        }
        if a_out { t_start = t_start.max(t) } else { t_end = t_end.min(t) }
    }
    if t_start <= t_end { Some((t_start, t_end)) } else { None }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GUARD: (f32, f32) = (2.0, 2.0);

    #[test]
    fn a_segment_inside_is_kept_whole() {
        let a = Vec4::new(-0.5, 0.0, 0.5, 1.0);
        let b = Vec4::new(0.5, 0.2, 0.7, 1.0);
        assert_eq!(clip_segment(a, b, GUARD), Some((0.0, 1.0)));
    }

    #[test]
    fn a_segment_crossing_the_near_plane_is_cut_at_z_zero() {
        // z goes from −1 to 3 while w stays 1: z = 0 at t = 1/4.
        let a = Vec4::new(0.0, 0.0, -1.0, 1.0);
        let b = Vec4::new(0.0, 0.0, 3.0, 4.0);
        assert_eq!(clip_segment(a, b, GUARD), Some((0.25, 1.0)));
    }

    #[test]
    fn a_segment_wholly_behind_is_rejected() {
        let a = Vec4::new(0.0, 0.0, -1.0, -1.0);
        let b = Vec4::new(1.0, 0.0, -2.0, -2.0);
        assert_eq!(clip_segment(a, b, GUARD), None);
    }

    #[test]
    fn nan_is_rejected() {
        let a = Vec4::new(f32::NAN, 0.0, 0.5, 1.0);
        assert_eq!(clip_segment(a, Vec4::new(0.0, 0.0, 0.5, 1.0), GUARD), None);
    }
}

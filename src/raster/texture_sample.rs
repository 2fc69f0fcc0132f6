//! Bilinear texture sampling with repeat or clamp addressing.
//!
//! OBJ convention: `v = 0` is the bottom row of the image, `v = 1` the top (row 0).
//! Texel `(i, j)` has its centre at `u = (i + ½) / width`, `v = 1 − (j + ½) / height`.

use glam::{Vec2, Vec4};

use crate::texture::{Texture, Wrap};

/// The texel index along one axis after wrapping; always in `0..size`.
#[inline]
fn wrap_index(index: i64, size: u32, wrap: Wrap) -> usize {
    let size = i64::from(size);
    let wrapped = match wrap {
        Wrap::Repeat => index.rem_euclid(size),
        Wrap::Clamp => index.clamp(0, size - 1),
    };
    wrapped as usize
}

/// Samples `texture` at `uv` with bilinear filtering. Never panics: non-finite
/// coordinates give a non-finite or border color, never an out-of-range index.
///
/// ```
/// use glam::{Vec2, Vec4};
/// use gimbal::texture::{Texture, Wrap};
/// use gimbal::raster::texture_sample::sample_bilinear;
/// // 2×1: black on the left, white on the right.
/// let texture = Texture { width: 2, height: 1, texels: vec![Vec4::ZERO, Vec4::ONE], wrap: Wrap::Clamp };
/// assert_eq!(sample_bilinear(&texture, Vec2::new(0.5, 0.5)), Vec4::splat(0.5));
/// assert_eq!(sample_bilinear(&texture, Vec2::new(0.25, 0.5)), Vec4::ZERO);
/// ```
#[inline]
pub fn sample_bilinear(texture: &Texture, uv: Vec2) -> Vec4 {
    if texture.width == 0
        || texture.height == 0
        || texture.texels.len() < (texture.width * texture.height) as usize
    {
        return Vec4::ZERO; // violates Texture's guarantees; do not index
    }
    // Continuous texel coordinates with texel centres at integers.
    let tx = uv.x * texture.width as f32 - 0.5;
    let ty = (1.0 - uv.y) * texture.height as f32 - 0.5;
    let fx = tx.floor();
    let fy = ty.floor();
    let (ax, ay) = (tx - fx, ty - fy);
    // `as i64` saturates (NaN → 0), and wrap_index brings any value into range.
    let (ix, iy) = (fx as i64, fy as i64);
    let x0 = wrap_index(ix, texture.width, texture.wrap);
    let x1 = wrap_index(ix.saturating_add(1), texture.width, texture.wrap);
    let y0 = wrap_index(iy, texture.height, texture.wrap);
    let y1 = wrap_index(iy.saturating_add(1), texture.height, texture.wrap);
    let row = texture.width as usize;
    let t00 = texture.texels[y0 * row + x0];
    let t10 = texture.texels[y0 * row + x1];
    let t01 = texture.texels[y1 * row + x0];
    let t11 = texture.texels[y1 * row + x1];
    let top = t00 + (t10 - t00) * ax;
    let bottom = t01 + (t11 - t01) * ax;
    top + (bottom - top) * ay
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_by_two(wrap: Wrap) -> Texture {
        // Row 0 (top, v near 1): red, green. Row 1 (bottom): blue, white.
        let texels = vec![
            Vec4::new(1.0, 0.0, 0.0, 1.0),
            Vec4::new(0.0, 1.0, 0.0, 1.0),
            Vec4::new(0.0, 0.0, 1.0, 1.0),
            Vec4::ONE,
        ];
        Texture { width: 2, height: 2, texels, wrap }
    }

    #[test]
    fn texel_centres_return_texels_and_v_points_up() {
        let t = two_by_two(Wrap::Clamp);
        assert_eq!(sample_bilinear(&t, Vec2::new(0.25, 0.75)), Vec4::new(1.0, 0.0, 0.0, 1.0));
        assert_eq!(sample_bilinear(&t, Vec2::new(0.75, 0.75)), Vec4::new(0.0, 1.0, 0.0, 1.0));
        assert_eq!(sample_bilinear(&t, Vec2::new(0.25, 0.25)), Vec4::new(0.0, 0.0, 1.0, 1.0));
    }

    #[test]
    fn repeat_wraps_and_clamp_stretches() {
        let repeat = two_by_two(Wrap::Repeat);
        assert_eq!(
            sample_bilinear(&repeat, Vec2::new(1.25, 0.75)),
            sample_bilinear(&repeat, Vec2::new(0.25, 0.75))
        );
        assert_eq!(
            sample_bilinear(&repeat, Vec2::new(-0.75, -0.25)),
            sample_bilinear(&repeat, Vec2::new(0.25, 0.75))
        );
        // Halfway across the seam between the right and the left column.
        let seam = sample_bilinear(&repeat, Vec2::new(1.0, 0.75));
        assert_eq!(seam, Vec4::new(0.5, 0.5, 0.0, 1.0));
        let clamp = two_by_two(Wrap::Clamp);
        assert_eq!(sample_bilinear(&clamp, Vec2::new(5.0, 0.75)), Vec4::new(0.0, 1.0, 0.0, 1.0));
    }

    #[test]
    fn non_finite_coordinates_do_not_panic() {
        let t = two_by_two(Wrap::Repeat);
        let _ = sample_bilinear(&t, Vec2::new(f32::NAN, f32::INFINITY));
        let _ = sample_bilinear(&two_by_two(Wrap::Clamp), Vec2::new(-1e30, 1e30));
    }
}

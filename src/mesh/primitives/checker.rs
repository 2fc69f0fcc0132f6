//! The checkerboard texture made by code, and a plane that shows it.

use std::sync::Arc;

use glam::{Vec2, Vec3};

use super::builder::Builder;
use super::{PrimitiveError, check_count};
use crate::mesh::{Material, Mesh};
use crate::texture::{Texture, Wrap};

/// Side of the checkerboard image in pixels.
pub const CHECKER_SIZE: u32 = 256;
/// Squares along each side of the checkerboard.
pub const CHECKER_SQUARES: u32 = 8;

/// sRGB colors of the checkerboard: light squares, dark squares, the orientation mark.
const LIGHT: [u8; 4] = [235, 235, 235, 255];
const DARK: [u8; 4] = [40, 70, 140, 255];
const MARK: [u8; 4] = [220, 30, 30, 255];
/// The mark is the bottom-left square inset by this many pixels on each side.
const MARK_INSET: u32 = 6;

/// The checkerboard as 8-bit sRGB RGBA, row 0 at the top: [`CHECKER_SIZE`]² pixels,
/// [`CHECKER_SQUARES`]² squares, light where (column + row counted from the bottom)
/// is even, so the bottom-left square (texture coordinate (0, 0), OBJ convention) is
/// light and carries a red square mark that shows any flip or rotation.
///
/// ```
/// let rgba = gimbal::mesh::primitives::checker_rgba8();
/// let pixel = |x: usize, y: usize| &rgba[(y * 256 + x) * 4..][..3];
/// assert_eq!(pixel(16, 255 - 16), &[220, 30, 30]); // the mark, bottom-left
/// assert_eq!(pixel(255, 0), &[235, 235, 235]); // top-right square is light too (7 + 7 even)
/// assert_eq!(pixel(40, 255), &[40, 70, 140]); // its right neighbour at the bottom is dark
/// ```
pub fn checker_rgba8() -> Vec<u8> {
    let square = CHECKER_SIZE / CHECKER_SQUARES;
    let mut rgba = Vec::with_capacity((CHECKER_SIZE * CHECKER_SIZE * 4) as usize);
    for y in 0..CHECKER_SIZE {
        let from_bottom = CHECKER_SIZE - 1 - y;
        for x in 0..CHECKER_SIZE {
            let in_mark = (MARK_INSET..square - MARK_INSET).contains(&x)
                && (MARK_INSET..square - MARK_INSET).contains(&from_bottom);
            let light = (x / square + from_bottom / square).is_multiple_of(2);
            rgba.extend_from_slice(if in_mark {
                &MARK
            } else if light {
                &LIGHT
            } else {
                &DARK
            });
        }
    }
    rgba
}

/// [`checker_rgba8`] decoded to a linear [`Texture`] with [`Wrap::Repeat`].
pub fn checker_texture() -> Texture {
    let texels = crate::texture::srgb8_texels(&checker_rgba8());
    Texture { width: CHECKER_SIZE, height: CHECKER_SIZE, texels, wrap: Wrap::Repeat }
}

/// The material `checker`: white diffuse and ambient with the checkerboard as `map_Kd`.
pub(super) fn checker_material() -> Material {
    Material {
        name: "checker".to_string(),
        diffuse: Vec3::ONE,
        ambient: Vec3::ONE,
        diffuse_texture: Some(Arc::new(checker_texture())),
        ..Material::default()
    }
}

/// The square −1..1 in the XY plane facing +Z (two triangles), textured with the
/// checkerboard repeated `repeats` times along each side: UVs run 0..`repeats`, u with
/// +X and v with +Y. For perspective-correct interpolation tests. `repeats` in 1..=1024.
///
/// ```
/// let plane = gimbal::mesh::primitives::checker_plane(4).unwrap();
/// assert_eq!(plane.uvs().iter().map(|uv| uv.x).fold(0.0, f32::max), 4.0);
/// assert!(gimbal::mesh::primitives::checker_plane(0).is_err());
/// ```
pub fn checker_plane(repeats: u32) -> Result<Mesh, PrimitiveError> {
    check_count("checker_plane", "repeats", repeats, 1..=1024, "1..=1024")?;
    let mut b = Builder::default();
    let k = repeats as f32;
    let corner = |b: &mut Builder, x: f32, y: f32| {
        b.vertex(Vec3::new(x, y, 0.0), Vec3::Z, Some(Vec2::new((x + 1.0) * 0.5 * k, (y + 1.0) * 0.5 * k)))
    };
    let ids = [
        corner(&mut b, -1.0, -1.0),
        corner(&mut b, 1.0, -1.0),
        corner(&mut b, 1.0, 1.0),
        corner(&mut b, -1.0, 1.0),
    ];
    b.quad(ids[0], ids[1], ids[2], ids[3]);
    let checker = b.material(checker_material());
    b.end_part("checker_plane", Some(checker));
    Ok(b.finish())
}

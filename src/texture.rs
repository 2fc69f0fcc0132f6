//! Textures: decoded images in linear RGB, sampled bilinearly.

use glam::Vec4;

/// What happens to texture coordinates outside 0..1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Wrap {
    /// Tile the texture (the OBJ default).
    #[default]
    Repeat,
    /// Stretch the border texels.
    Clamp,
}

/// A decoded texture: `width × height` texels, row 0 at the top (v = 1 in OBJ terms),
/// linear RGB with straight alpha.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    /// Width in texels, at least 1.
    pub width: u32,
    /// Height in texels, at least 1.
    pub height: u32,
    /// `width * height` texels, row-major from the top row.
    pub texels: Vec<Vec4>,
    /// Addressing outside 0..1.
    pub wrap: Wrap,
}

/// A texture could not be made from its pixels or file.
#[derive(Debug, thiserror::Error)]
pub enum TextureError {
    /// The image file is missing, unreadable or not a decodable image.
    #[error("cannot load texture {}: {source}", path.display())]
    Load {
        /// The file that was being read.
        path: std::path::PathBuf,
        /// What the decoder or the operating system said.
        #[source]
        source: image::ImageError,
    },
    /// The pixel buffer does not hold `width × height × 4` bytes, or a side is zero.
    #[error("a {width}×{height} RGBA8 texture needs {expected} bytes, got {actual}")]
    BadSize {
        /// Requested width in texels.
        width: u32,
        /// Requested height in texels.
        height: u32,
        /// `width * height * 4` (saturating), 0 when a side is zero.
        expected: u64,
        /// Bytes given.
        actual: usize,
    },
}

impl Texture {
    /// Decodes 8-bit sRGB RGBA pixels (straight alpha, row 0 at the top) into linear RGB.
    ///
    /// Color channels go through [`crate::color::srgb8_to_linear`]; alpha is linear
    /// already and becomes `a / 255`. Both sides must be at least 1.
    ///
    /// ```
    /// use gimbal::texture::{Texture, Wrap};
    /// let texture = Texture::from_rgba8(2, 1, &[255, 0, 0, 255, 0, 0, 0, 0], Wrap::Clamp).unwrap();
    /// assert_eq!(texture.texels[0], glam::Vec4::new(1.0, 0.0, 0.0, 1.0));
    /// assert_eq!(texture.texels[1].w, 0.0);
    /// assert!(Texture::from_rgba8(2, 2, &[0; 4], Wrap::Repeat).is_err());
    /// ```
    pub fn from_rgba8(width: u32, height: u32, rgba: &[u8], wrap: Wrap) -> Result<Texture, TextureError> {
        // (2³² − 1)² fits in u64; times 4 may not, and saturating still mismatches any slice.
        let expected = (u64::from(width) * u64::from(height)).saturating_mul(4);
        if expected == 0 || expected != rgba.len() as u64 {
            return Err(TextureError::BadSize { width, height, expected, actual: rgba.len() });
        }
        let texels = srgb8_texels(rgba);
        Ok(Texture { width, height, texels, wrap })
    }

    /// Loads an image file (PNG, JPEG, GIF, TGA or BMP) as a texture with [`Wrap::Repeat`], the OBJ default.
    ///
    /// The image is taken as 8-bit sRGB with straight alpha (deeper images are reduced to
    /// 8 bits first) and decoded to linear RGB as [`Texture::from_rgba8`] does.
    ///
    /// ```
    /// let missing = gimbal::texture::Texture::load(std::path::Path::new("no/such/file.png"));
    /// assert!(missing.unwrap_err().to_string().contains("no/such/file.png"));
    /// ```
    pub fn load(path: &std::path::Path) -> Result<Texture, TextureError> {
        let error = |source| TextureError::Load { path: path.to_path_buf(), source };
        let bytes = crate::input_file::read_limited(path, crate::input_file::MAX_IMAGE_BYTES)
            .map_err(|e| error(image::ImageError::IoError(e)))?;
        let mut reader = image::ImageReader::new(std::io::Cursor::new(bytes));
        // TGA has no magic bytes: the extension names it, as image::open would.
        if let Ok(format) = image::ImageFormat::from_path(path) {
            reader.set_format(format);
        }
        let image = reader
            .with_guessed_format()
            .map_err(|e| error(image::ImageError::IoError(e)))?
            .decode()
            .map_err(error)?
            .to_rgba8();
        Texture::from_rgba8(image.width(), image.height(), image.as_raw(), Wrap::Repeat)
    }
}

/// Decodes 8-bit sRGB RGBA pixels (straight alpha) to linear texels, four bytes each;
/// a trailing partial pixel is ignored.
pub(crate) fn srgb8_texels(rgba: &[u8]) -> Vec<Vec4> {
    // One table lookup per channel instead of a powf per texel.
    let to_linear: [f32; 256] = std::array::from_fn(|code| crate::color::srgb8_to_linear(code as u8));
    rgba.chunks_exact(4)
        .map(|px| {
            let channel = |i: usize| to_linear[usize::from(px[i])];
            Vec4::new(channel(0), channel(1), channel(2), f32::from(px[3]) / 255.0)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decoding_is_srgb_to_linear_with_straight_alpha() {
        let texture = Texture::from_rgba8(1, 2, &[128, 0, 255, 51, 10, 20, 30, 0], Wrap::Clamp).unwrap();
        let expected_top = Vec4::new(crate::color::srgb8_to_linear(128), 0.0, 1.0, 0.2);
        assert_eq!(
            texture.texels,
            [
                expected_top,
                Vec4::new(
                    crate::color::srgb8_to_linear(10),
                    crate::color::srgb8_to_linear(20),
                    crate::color::srgb8_to_linear(30),
                    0.0
                )
            ]
        );
        // Straight alpha: a transparent texel keeps its color.
        assert!(texture.texels[1].x > 0.0);
        // sRGB 128 is about 21.6% linear, not 50%.
        assert!((texture.texels[0].x - 0.2158605).abs() < 1e-6);
    }

    #[test]
    fn wrong_sizes_are_errors_not_panics() {
        for (w, h, len) in [(0, 1, 0), (1, 0, 0), (2, 2, 15), (2, 2, 17), (u32::MAX, u32::MAX, 4)] {
            let error = Texture::from_rgba8(w, h, &vec![0; len], Wrap::Repeat).unwrap_err();
            assert!(matches!(error, TextureError::BadSize { actual, .. } if actual == len));
        }
        let message = Texture::from_rgba8(2, 2, &[0; 3], Wrap::Repeat).unwrap_err().to_string();
        assert_eq!(message, "a 2×2 RGBA8 texture needs 16 bytes, got 3");
    }

    #[test]
    fn loading_names_the_file_on_failure_and_decodes_png() {
        let dir = tempfile::tempdir().unwrap();
        let not_image = dir.path().join("notes.png");
        std::fs::write(&not_image, b"not a png").unwrap();
        let error = Texture::load(&not_image).unwrap_err().to_string();
        assert!(error.starts_with(&format!("cannot load texture {}: ", not_image.display())), "{error}");

        let path = dir.path().join("gray.png");
        image::GrayImage::from_raw(1, 1, vec![255]).unwrap().save(&path).unwrap();
        let texture = Texture::load(&path).unwrap();
        assert_eq!((texture.width, texture.height, texture.wrap), (1, 1, Wrap::Repeat));
        assert_eq!(texture.texels, [Vec4::ONE], "grey is expanded to opaque RGBA");
    }
}

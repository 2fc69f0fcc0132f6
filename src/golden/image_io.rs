//! Reading and writing the images that are compared: PNG files and pixmaps,
//! always as straight RGBA8.

use std::borrow::Cow;
use std::path::{Path, PathBuf};

use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::{ExtendedColorType, ImageEncoder, ImageFormat, RgbaImage};
use tiny_skia::Pixmap;

use crate::atomic_write::{WriteError, write_atomically};

/// An image could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ImageError {
    /// The file does not exist.
    #[error("{} does not exist", path.display())]
    Missing {
        /// The file that was asked for.
        path: PathBuf,
    },
    /// The file exists but could not be read.
    #[error("cannot read {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// The bytes are not a PNG the decoder accepts.
    #[error("{} is not a readable PNG image: {source}", path.display())]
    Decode {
        /// The file.
        path: PathBuf,
        /// What the decoder said.
        #[source]
        source: image::ImageError,
    },
}

/// Loads a PNG of any color type and bit depth as straight RGBA8.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("one.png");
/// let image = image::RgbaImage::from_pixel(2, 1, image::Rgba([1, 2, 3, 4]));
/// std::fs::write(&path, gimbal::golden::encode_png(&image).unwrap()).unwrap();
/// assert_eq!(gimbal::golden::load_png(&path).unwrap(), image);
/// assert!(gimbal::golden::load_png(&dir.path().join("none.png")).is_err());
/// ```
pub fn load_png(path: &Path) -> Result<RgbaImage, ImageError> {
    let bytes =
        crate::input_file::read_limited(path, crate::input_file::MAX_IMAGE_BYTES).map_err(|source| {
            match source.kind() {
                std::io::ErrorKind::NotFound if !path.is_symlink() => {
                    ImageError::Missing { path: path.to_path_buf() }
                }
                _ => ImageError::Read { path: path.to_path_buf(), source },
            }
        })?;
    let mut reader = image::ImageReader::with_format(std::io::Cursor::new(bytes), ImageFormat::Png);
    reader.limits(decode_limits());
    let decoded =
        reader.decode().map_err(|source| ImageError::Decode { path: path.to_path_buf(), source })?;
    Ok(decoded.into_rgba8())
}

/// The decoder's memory limit: room for a 16-bit RGBA image of
/// [`MAX_SIDE`](crate::raster::MAX_SIDE)² pixels, so anything gimbal
/// can render (16384 × 16384) can be compared; the image crate's default of
/// 512 MiB stops at about 11585².
fn decode_limits() -> image::Limits {
    let side = u64::from(crate::raster::MAX_SIDE);
    let mut limits = image::Limits::default();
    limits.max_alloc = Some(side * side * 8);
    limits
}

/// Encodes straight RGBA8 as a well-compressed PNG (goldens live in the repository).
///
/// ```
/// let image = image::RgbaImage::new(3, 2);
/// let png = gimbal::golden::encode_png(&image).unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// ```
pub fn encode_png(image: &RgbaImage) -> Result<Vec<u8>, image::ImageError> {
    let mut bytes = Vec::new();
    let encoder = PngEncoder::new_with_quality(&mut bytes, CompressionType::Best, FilterType::Adaptive);
    encoder.write_image(image.as_raw(), image.width(), image.height(), ExtendedColorType::Rgba8)?;
    Ok(bytes)
}

/// Demultiplies a tiny-skia pixmap into straight RGBA8, exactly as
/// `Pixmap::encode_png` does before it writes the file.
///
/// ```
/// let mut pixmap = tiny_skia::Pixmap::new(1, 1).unwrap();
/// pixmap.pixels_mut()[0] = tiny_skia::PremultipliedColorU8::from_rgba(50, 0, 0, 128).unwrap();
/// let straight = gimbal::golden::straight_rgba_from_pixmap(&pixmap);
/// assert_eq!(straight.get_pixel(0, 0).0, [100, 0, 0, 128]);
/// ```
pub fn straight_rgba_from_pixmap(pixmap: &Pixmap) -> RgbaImage {
    let (width, height) = (pixmap.width(), pixmap.height());
    let straight = pixmap.clone().take_demultiplied();
    // A pixmap holds exactly width · height · 4 bytes, so this cannot fail;
    // an empty image is the harmless answer should that ever change.
    RgbaImage::from_raw(width, height, straight).unwrap_or_else(|| RgbaImage::new(0, 0))
}

/// An image a golden check takes: an [`RgbaImage`] (straight RGBA, as a PNG
/// stores it) or a tiny-skia [`Pixmap`] (premultiplied, demultiplied first by
/// [`straight_rgba_from_pixmap`]).
pub trait GoldenImage {
    /// The image as straight RGBA8.
    fn straight_rgba(&self) -> Cow<'_, RgbaImage>;
}

impl GoldenImage for RgbaImage {
    fn straight_rgba(&self) -> Cow<'_, RgbaImage> {
        Cow::Borrowed(self)
    }
}

impl GoldenImage for Pixmap {
    fn straight_rgba(&self) -> Cow<'_, RgbaImage> {
        Cow::Owned(straight_rgba_from_pixmap(self))
    }
}

/// A PNG could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WritePngError {
    /// The image could not be encoded.
    #[error("cannot encode {}: {source}", path.display())]
    Encode {
        /// The file that was being written.
        path: PathBuf,
        /// What the encoder said.
        #[source]
        source: image::ImageError,
    },
    /// The folder could not be created or the file not written.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// Encodes `image` and writes it to `path` atomically, creating the folder first.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("deep/er/out.png");
/// gimbal::golden::write_png(&path, &image::RgbaImage::new(1, 1)).unwrap();
/// assert!(path.exists());
/// ```
pub fn write_png(path: &Path, image: &RgbaImage) -> Result<(), WritePngError> {
    let bytes =
        encode_png(image).map_err(|source| WritePngError::Encode { path: path.to_path_buf(), source })?;
    if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .map_err(|source| WriteError { path: parent.to_path_buf(), source })?;
    }
    write_atomically(path, &bytes)?;
    Ok(())
}

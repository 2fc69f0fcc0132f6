//! Writing frames out: numbered PNGs, GIF, APNG, and a contact sheet.
//!
//! Every file goes through [`crate::atomic_write::write_atomically`], so a
//! failed export never leaves a truncated file where a good one stood.

mod apng;
mod font;
mod gif;
mod sheet;

use std::path::{Path, PathBuf};

use tiny_skia::Pixmap;

pub use apng::{ApngStream, encode_apng, write_apng};
pub use gif::{GifStream, encode_gif, write_gif};
pub use sheet::{
    GAP, LABEL_HEIGHT, LABEL_SCALE, MAX_SHEET_SIDE, MIN_CELL_SIDE, SheetBuilder, SheetLayout, contact_sheet,
    sheet_size,
};

use crate::atomic_write::{WriteError, write_atomically};

/// Frames could not be encoded or written.
#[derive(Debug, thiserror::Error)]
pub enum EncodeError {
    /// An animation needs at least one frame.
    #[error("there are no frames to encode")]
    NoFrames,
    /// Frames of one animation must share one size.
    #[error("frame {index} is {width}×{height} but frame 0 is {expected_width}×{expected_height}")]
    SizeMismatch {
        /// The odd frame.
        index: usize,
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
        /// Frame 0's width.
        expected_width: u32,
        /// Frame 0's height.
        expected_height: u32,
    },
    /// A frame rate that is not a positive finite number.
    #[error("the frame rate must be a positive number of frames per second, got {0}")]
    BadFps(f32),
    /// The format cannot hold the image (GIF sides are at most 65535).
    #[error("{format} cannot hold this: {message}")]
    Format {
        /// `GIF`, `APNG` or `PNG`.
        format: &'static str,
        /// What the encoder said.
        message: String,
    },
    /// The file could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// Checks that there is at least one frame and all share frame 0's size.
fn check_frames(frames: &[Pixmap]) -> Result<(u32, u32), EncodeError> {
    let first = frames.first().ok_or(EncodeError::NoFrames)?;
    let (expected_width, expected_height) = (first.width(), first.height());
    for (index, frame) in frames.iter().enumerate() {
        if (frame.width(), frame.height()) != (expected_width, expected_height) {
            return Err(EncodeError::SizeMismatch {
                index,
                width: frame.width(),
                height: frame.height(),
                expected_width,
                expected_height,
            });
        }
    }
    Ok((expected_width, expected_height))
}

fn check_fps(fps: f32) -> Result<(), EncodeError> {
    if fps.is_finite() && fps > 0.0 { Ok(()) } else { Err(EncodeError::BadFps(fps)) }
}

/// The straight-alpha (not premultiplied) RGBA8 bytes of a pixmap, row by row:
/// tiny-skia's own `take_demultiplied`, the conversion `Pixmap::encode_png`
/// makes, so GIF and APNG frames carry the same bytes as the PNGs.
///
/// ```
/// let mut pixmap = tiny_skia::Pixmap::new(1, 1).unwrap();
/// pixmap.pixels_mut()[0] = tiny_skia::PremultipliedColorU8::from_rgba(50, 0, 0, 128).unwrap();
/// // 50 / (128 / 255) = 99.6, rounded: 100.
/// assert_eq!(gimbal::encode::straight_rgba(&pixmap), [100, 0, 0, 128]);
/// ```
pub fn straight_rgba(pixmap: &Pixmap) -> Vec<u8> {
    pixmap.clone().take_demultiplied()
}

/// The file of frame `index` in a `--frames DIR` sequence: `DIR/frame_0007.png`
/// (at least four digits, so names sort in frame order).
///
/// ```
/// let path = gimbal::encode::frame_path(std::path::Path::new("out"), 7);
/// assert_eq!(path, std::path::Path::new("out/frame_0007.png"));
/// ```
pub fn frame_path(dir: &Path, index: u32) -> PathBuf {
    dir.join(format!("frame_{index:04}.png"))
}

/// Encodes a pixmap as PNG into `out` without copying it: the pixmap is
/// demultiplied in place and consumed. The bytes are exactly those of
/// tiny-skia's `Pixmap::encode_png`, which needs a second, demultiplied copy
/// of the image; for a contact sheet of up to 16384² pixels that copy is a
/// gigabyte.
///
/// ```
/// let mut pixmap = tiny_skia::Pixmap::new(3, 2).unwrap();
/// pixmap.fill(tiny_skia::Color::from_rgba8(10, 200, 30, 128));
/// let expected = pixmap.encode_png().unwrap();
/// let mut bytes = Vec::new();
/// gimbal::encode::write_png_consuming(pixmap, &mut bytes).unwrap();
/// assert_eq!(bytes, expected);
/// ```
pub fn write_png_consuming(pixmap: Pixmap, out: impl std::io::Write) -> Result<(), EncodeError> {
    let format_error = |e: png::EncodingError| EncodeError::Format { format: "PNG", message: e.to_string() };
    let (width, height) = (pixmap.width(), pixmap.height());
    let straight = pixmap.take_demultiplied();
    let mut encoder = png::Encoder::new(out, width, height);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(format_error)?;
    writer.write_image_data(&straight).map_err(format_error)?;
    writer.finish().map_err(format_error)
}

/// Writes one frame as a PNG (8-bit sRGB with alpha), atomically.
pub fn write_png(path: &Path, pixmap: &Pixmap) -> Result<(), EncodeError> {
    let bytes =
        pixmap.encode_png().map_err(|e| EncodeError::Format { format: "PNG", message: e.to_string() })?;
    write_atomically(path, &bytes)?;
    Ok(())
}

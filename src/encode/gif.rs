//! Animated GIF through the image crate's encoder.
//!
//! GIF is paletted with one-bit transparency, so a frame is stored exactly when
//! it has at most 256 distinct colors and every pixel is fully opaque or fully
//! transparent. Otherwise: alpha below 128 becomes transparent and the rest
//! opaque (a hard edge instead of a fringe), and a frame of more than 256
//! colors is quantized by the encoder's NeuQuant. Delays are whole
//! centiseconds, so 24 fps plays at 1/0.04 = 25 fps.

use std::io::Write;
use std::path::Path;

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};
use tiny_skia::Pixmap;

use super::{EncodeError, check_fps, check_frames, straight_rgba};
use crate::atomic_write::write_atomically;

/// NeuQuant speed, 1 (best) ..= 30 (fastest); 10 is the gif crate's own default.
const QUANTIZER_SPEED: i32 = 10;

/// Encodes `frames` as a looping GIF at `fps` frames per second.
///
/// ```
/// let mut frame = tiny_skia::Pixmap::new(4, 3).unwrap();
/// frame.fill(tiny_skia::Color::from_rgba8(255, 0, 0, 255));
/// let bytes = gimbal::encode::encode_gif(&[frame.clone(), frame], 12.0).unwrap();
/// assert!(bytes.starts_with(b"GIF89a"));
/// ```
pub fn encode_gif(frames: &[Pixmap], fps: f32) -> Result<Vec<u8>, EncodeError> {
    let (width, height) = check_frames(frames)?;
    let mut bytes = Vec::new();
    {
        let mut stream = GifStream::new(&mut bytes, width, height, fps)?;
        for pixmap in frames {
            stream.add(pixmap)?;
        }
    }
    Ok(bytes)
}

/// Writes `frames` as a looping GIF at `fps`, atomically.
pub fn write_gif(path: &Path, frames: &[Pixmap], fps: f32) -> Result<(), EncodeError> {
    let bytes = encode_gif(frames, fps)?;
    write_atomically(path, &bytes)?;
    Ok(())
}

/// A looping GIF written frame by frame, so an animation of any length takes
/// the memory of one frame. The GIF trailer is written when the stream is dropped.
///
/// ```
/// let frame = tiny_skia::Pixmap::new(4, 3).unwrap();
/// let mut bytes = Vec::new();
/// {
///     let mut gif = gimbal::encode::GifStream::new(&mut bytes, 4, 3, 24.0).unwrap();
///     gif.add(&frame).unwrap();
///     gif.add(&frame).unwrap();
/// }
/// assert_eq!(bytes, gimbal::encode::encode_gif(&[frame.clone(), frame], 24.0).unwrap());
/// ```
pub struct GifStream<W: Write> {
    encoder: GifEncoder<W>,
    width: u32,
    height: u32,
    delay: Delay,
    added: usize,
}

impl<W: Write> GifStream<W> {
    /// Starts a GIF of `width`×`height` frames at `fps` in `writer`.
    pub fn new(writer: W, width: u32, height: u32, fps: f32) -> Result<Self, EncodeError> {
        check_fps(fps)?;
        let mut encoder = GifEncoder::new_with_speed(writer, QUANTIZER_SPEED);
        encoder.set_repeat(Repeat::Infinite).map_err(format_error)?;
        let delay = Delay::from_numer_denom_ms(1_000_000, millifps(fps));
        Ok(GifStream { encoder, width, height, delay, added: 0 })
    }

    /// Encodes and writes the next frame.
    pub fn add(&mut self, pixmap: &Pixmap) -> Result<(), EncodeError> {
        if (pixmap.width(), pixmap.height()) != (self.width, self.height) {
            return Err(EncodeError::SizeMismatch {
                index: self.added,
                width: pixmap.width(),
                height: pixmap.height(),
                expected_width: self.width,
                expected_height: self.height,
            });
        }
        let mut rgba = straight_rgba(pixmap);
        threshold_alpha(&mut rgba);
        let image = RgbaImage::from_raw(self.width, self.height, rgba)
            .ok_or_else(|| EncodeError::Format { format: "GIF", message: "frame buffer size".into() })?;
        self.encoder.encode_frame(Frame::from_parts(image, 0, 0, self.delay)).map_err(format_error)?;
        self.added += 1;
        Ok(())
    }
}

fn format_error(e: image::ImageError) -> EncodeError {
    EncodeError::Format { format: "GIF", message: e.to_string() }
}

/// Frames per thousand seconds, so a frame lasts `1_000_000 / millifps` ms exactly
/// for any rate given to a thousandth.
fn millifps(fps: f32) -> u32 {
    // check_fps made fps positive and finite; the clamp keeps the cast in range.
    (f64::from(fps) * 1000.0).round().clamp(1.0, f64::from(u32::MAX)) as u32
}

/// One-bit transparency: alpha < 128 → transparent black, else opaque.
fn threshold_alpha(rgba: &mut [u8]) {
    for pixel in rgba.chunks_exact_mut(4) {
        if pixel[3] < 128 {
            pixel.copy_from_slice(&[0, 0, 0, 0]);
        } else {
            pixel[3] = 255;
        }
    }
}

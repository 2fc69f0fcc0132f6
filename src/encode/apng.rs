//! Animated PNG through the png crate's APNG support: lossless, with full
//! alpha, every frame stored whole (no frame-difference tricks to go wrong).

use std::io::Write;
use std::path::Path;

use png::{BitDepth, BlendOp, ColorType, DisposeOp, Encoder, SrgbRenderingIntent};
use tiny_skia::Pixmap;

use super::{EncodeError, check_fps, check_frames, straight_rgba};
use crate::atomic_write::write_atomically;

/// Encodes `frames` as a looping APNG at `fps` frames per second.
///
/// ```
/// let frame = tiny_skia::Pixmap::new(4, 3).unwrap();
/// let bytes = gimbal::encode::encode_apng(&[frame.clone(), frame], 24.0).unwrap();
/// let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
/// let reader = decoder.read_info().unwrap();
/// assert_eq!(reader.info().animation_control().unwrap().num_frames, 2);
/// ```
pub fn encode_apng(frames: &[Pixmap], fps: f32) -> Result<Vec<u8>, EncodeError> {
    let (width, height) = check_frames(frames)?;
    let count = u32::try_from(frames.len())
        .map_err(|_| EncodeError::Format { format: "APNG", message: "too many frames".into() })?;
    let mut bytes = Vec::new();
    let mut stream = ApngStream::new(&mut bytes, width, height, count, fps)?;
    for frame in frames {
        stream.add(frame)?;
    }
    stream.finish()?;
    Ok(bytes)
}

/// A looping APNG of a known number of frames, written frame by frame so an
/// animation of any length takes the memory of one frame.
///
/// ```
/// let frame = tiny_skia::Pixmap::new(4, 3).unwrap();
/// let mut bytes = Vec::new();
/// let mut apng = gimbal::encode::ApngStream::new(&mut bytes, 4, 3, 2, 24.0).unwrap();
/// apng.add(&frame).unwrap();
/// apng.add(&frame).unwrap();
/// apng.finish().unwrap();
/// assert_eq!(bytes, gimbal::encode::encode_apng(&[frame.clone(), frame], 24.0).unwrap());
/// ```
pub struct ApngStream<W: Write> {
    writer: png::Writer<W>,
    width: u32,
    height: u32,
    added: usize,
}

impl<W: Write> ApngStream<W> {
    /// Starts an APNG of `count` frames of `width`×`height` at `fps` in `out`.
    pub fn new(out: W, width: u32, height: u32, count: u32, fps: f32) -> Result<Self, EncodeError> {
        check_fps(fps)?;
        if count == 0 {
            return Err(EncodeError::NoFrames);
        }
        let (numerator, denominator) = frame_delay(fps);
        let mut encoder = Encoder::new(out, width, height);
        encoder.set_color(ColorType::Rgba);
        encoder.set_depth(BitDepth::Eight);
        encoder.set_source_srgb(SrgbRenderingIntent::Perceptual);
        encoder.set_animated(count, 0).map_err(format_error)?;
        encoder.set_frame_delay(numerator, denominator).map_err(format_error)?;
        encoder.set_dispose_op(DisposeOp::Background).map_err(format_error)?;
        encoder.set_blend_op(BlendOp::Source).map_err(format_error)?;
        let writer = encoder.write_header().map_err(format_error)?;
        Ok(ApngStream { writer, width, height, added: 0 })
    }

    /// Encodes and writes the next frame.
    pub fn add(&mut self, frame: &Pixmap) -> Result<(), EncodeError> {
        if (frame.width(), frame.height()) != (self.width, self.height) {
            return Err(EncodeError::SizeMismatch {
                index: self.added,
                width: frame.width(),
                height: frame.height(),
                expected_width: self.width,
                expected_height: self.height,
            });
        }
        self.writer.write_image_data(&straight_rgba(frame)).map_err(format_error)?;
        self.added += 1;
        Ok(())
    }

    /// Writes the end of the file; fails if fewer frames were added than announced.
    pub fn finish(self) -> Result<(), EncodeError> {
        self.writer.finish().map_err(format_error)
    }
}

fn format_error(e: png::EncodingError) -> EncodeError {
    EncodeError::Format { format: "APNG", message: e.to_string() }
}

/// Writes `frames` as a looping APNG at `fps`, atomically.
pub fn write_apng(path: &Path, frames: &[Pixmap], fps: f32) -> Result<(), EncodeError> {
    let bytes = encode_apng(frames, fps)?;
    write_atomically(path, &bytes)?;
    Ok(())
}

/// A frame's duration `1 / fps` seconds as APNG's `u16` fraction: exact for
/// whole rates up to 65535 fps, otherwise milliseconds (at least 1).
fn frame_delay(fps: f32) -> (u16, u16) {
    if fps.fract() == 0.0 && fps <= f32::from(u16::MAX) {
        return (1, fps as u16);
    }
    let millis = (1000.0 / f64::from(fps)).round().clamp(1.0, f64::from(u16::MAX));
    (millis as u16, 1000)
}

#[cfg(test)]
mod tests {
    use super::frame_delay;

    #[test]
    fn delays_are_exact_for_whole_rates() {
        assert_eq!(frame_delay(24.0), (1, 24));
        assert_eq!(frame_delay(12.5), (80, 1000));
        assert_eq!(frame_delay(0.001), (65535, 1000));
    }
}

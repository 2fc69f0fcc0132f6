//! Animated PNG through the png crate's APNG support: lossless, with full
//! alpha, every frame stored whole (no frame-difference tricks to go wrong).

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
    check_fps(fps)?;
    let format_error = |e: png::EncodingError| EncodeError::Format { format: "APNG", message: e.to_string() };
    let count = u32::try_from(frames.len())
        .map_err(|_| EncodeError::Format { format: "APNG", message: "too many frames".into() })?;
    let (numerator, denominator) = frame_delay(fps);
    let mut bytes = Vec::new();
    {
        let mut encoder = Encoder::new(&mut bytes, width, height);
        encoder.set_color(ColorType::Rgba);
        encoder.set_depth(BitDepth::Eight);
        encoder.set_source_srgb(SrgbRenderingIntent::Perceptual);
        encoder.set_animated(count, 0).map_err(format_error)?;
        encoder.set_frame_delay(numerator, denominator).map_err(format_error)?;
        encoder.set_dispose_op(DisposeOp::Background).map_err(format_error)?;
        encoder.set_blend_op(BlendOp::Source).map_err(format_error)?;
        let mut writer = encoder.write_header().map_err(format_error)?;
        for frame in frames {
            writer.write_image_data(&straight_rgba(frame)).map_err(format_error)?;
        }
        writer.finish().map_err(format_error)?;
    }
    Ok(bytes)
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

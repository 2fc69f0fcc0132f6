//! The depth buffer as a 16-bit grayscale PNG, for debugging.
//!
//! Near is white: a finite depth `z` (0 near, 1 far) becomes
//! `1 + round((1 − z) · 65534)`, so the near plane is 65535 and the far plane 1;
//! pixels where nothing was drawn (`z = ∞`) are 0, black, distinct from the far plane.

use super::DepthBuffer;

/// The PNG could not be encoded.
#[derive(Debug, thiserror::Error)]
#[error("cannot encode the depth image: {0}")]
pub struct DepthImageError(#[from] png::EncodingError);

/// The 16-bit code of one depth value (see the module docs).
///
/// ```
/// use gimbal::raster::depth_image::depth_code;
/// assert_eq!((depth_code(0.0), depth_code(1.0), depth_code(f32::INFINITY)), (65535, 1, 0));
/// assert_eq!(depth_code(0.5), 32768);
/// ```
pub fn depth_code(depth: f32) -> u16 {
    if depth.is_finite() { 1 + ((1.0 - depth.clamp(0.0, 1.0)) * 65534.0 + 0.5) as u16 } else { 0 }
}

/// Encodes `depth` as a 16-bit grayscale PNG.
///
/// ```
/// let buffer = gimbal::raster::DepthBuffer { width: 2, height: 1, depth: vec![0.0, f32::INFINITY] };
/// let png = gimbal::raster::depth_image::encode_png(&buffer).unwrap();
/// let decoder = png::Decoder::new(std::io::Cursor::new(png));
/// let mut reader = decoder.read_info().unwrap();
/// let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
/// reader.next_frame(&mut pixels).unwrap();
/// assert_eq!(pixels, [0xff, 0xff, 0x00, 0x00]); // big-endian 65535, then 0
/// ```
pub fn encode_png(depth: &DepthBuffer) -> Result<Vec<u8>, DepthImageError> {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, depth.width, depth.height);
    encoder.set_color(png::ColorType::Grayscale);
    encoder.set_depth(png::BitDepth::Sixteen);
    let mut writer = encoder.write_header()?;
    let data: Vec<u8> = depth.depth.iter().flat_map(|&z| depth_code(z).to_be_bytes()).collect();
    writer.write_image_data(&data)?;
    writer.finish()?;
    Ok(bytes)
}

//! The FLIP error map as a picture: matplotlib's magma colour map, as the
//! reference tool writes it (error `e` takes entry `⌊255·e + 0.5⌋`).

use image::{Rgba, RgbaImage};

use super::FlipMap;
use super::magma_table::MAGMA;

/// The magma colour of one error value in 0..=1 (values outside are clamped).
fn magma(error: f32) -> [u8; 3] {
    let index = (error.clamp(0.0, 1.0) * 255.0 + 0.5) as usize;
    MAGMA[index.min(255)]
}

impl FlipMap {
    /// The error map as an opaque magma-coloured image, black-purple for no error, pale yellow for 1.
    ///
    /// ```
    /// use gimbal::golden::FlipMap;
    /// use image::{Rgba, RgbaImage};
    /// let a = RgbaImage::from_pixel(4, 4, Rgba([0, 0, 0, 255]));
    /// let map = FlipMap::evaluate(&a, &a, 67.0).unwrap().magma_image();
    /// assert_eq!(map.get_pixel(0, 0).0, [0, 0, 4, 255]);
    /// ```
    pub fn magma_image(&self) -> RgbaImage {
        let mut out = RgbaImage::new(self.width, self.height);
        for (pixel, &error) in out.pixels_mut().zip(&self.errors) {
            let [r, g, b] = magma(error);
            *pixel = Rgba([r, g, b, 255]);
        }
        out
    }
}

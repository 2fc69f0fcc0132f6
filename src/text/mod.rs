//! Text in the lecture's notation: labels such as `$p'$`, `$q^{-1}$`, `$\vec{u}$`
//! or `Step 3: rotate about $y$` set in New Computer Modern, the LaTeX look.
//!
//! Three stages, each its own file: [`parse`] reads plain text with `$…$`
//! formulas into [`Node`]s (an unsupported construct is an error naming it and
//! its byte position), [`layout`] places glyphs and rules as TeX would (math
//! italic variables, upright digits and operators, scripts shrunk and shifted
//! by the font's MATH table), and [`draw_layout`] rasterizes them with
//! `ab_glyph` and composites in linear light. The fonts ship inside the
//! `typst-assets` crate; no font file is in this repository.
//!
//! ```
//! use gimbal::color::LinearRgba;
//! use glam::{Vec2, Vec3};
//!
//! let set = gimbal::text::layout(&gimbal::text::parse("$q^{-1}$").unwrap(), 24.0).unwrap();
//! let mut pixmap = tiny_skia::Pixmap::new(64, 40).unwrap();
//! gimbal::text::draw_layout(&mut pixmap, &set, Vec2::new(4.0, 30.0), LinearRgba::opaque(Vec3::ZERO), 1.0).unwrap();
//! assert!(pixmap.pixels().iter().any(|p| p.alpha() == 255));
//! assert!(gimbal::text::parse("$\\begin{matrix}$").is_err());
//! ```

mod constants;
mod contrast;
mod error;
mod fonts;
mod layout;
mod math;
mod place;
mod raster;
pub mod symbols;

pub use contrast::{LEGIBLE_CONTRAST, contrast_ratio, legible_on, relative_luminance};
pub use error::TextError;
pub use fonts::FaceId;
pub(crate) use fonts::fonts;
pub use layout::{MAX_SIZE, PlacedGlyph, Rule, TextLayout, layout};
pub use math::{Node, parse};
pub use place::{Side, TextBox, keep_inside, place, place_beyond};
pub use raster::{draw_halo, draw_layout};

/// Parses and sets `source` at `size` pixels per em in one step.
///
/// ```
/// let set = gimbal::text::set("$\\frac{3}{5}$", 20.0).unwrap();
/// assert_eq!(set.rules.len(), 1); // the fraction bar
/// ```
pub fn set(source: &str, size: f32) -> Result<TextLayout, TextError> {
    layout(&parse(source)?, size)
}

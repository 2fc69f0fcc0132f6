//! Drawing a [`TextLayout`]: glyph coverage from `ab_glyph`, rules by exact box
//! coverage, both summed into one mask and composited once in linear light.
//!
//! Summing into a mask first keeps touching glyphs (a prime against its letter,
//! the radical against its rule) from blending their shared edge twice. The
//! blend is the rasterizer's: premultiplied linear RGB, then 8-bit sRGB, so text
//! over a shaded surface mixes as the surface's own samples do. Everything is
//! one thread, in glyph order: the bytes do not depend on the thread count.

use ab_glyph::{Font, Glyph, GlyphId, PxScale, point};
use glam::Vec2;
use tiny_skia::{Pixmap, PremultipliedColorU8};

use super::error::TextError;
use super::fonts::fonts;
use super::layout::TextLayout;
use crate::color::{LinearRgba, linear_to_srgb8, srgb8_to_linear};

/// A coverage mask over the pixel rectangle `left..left+width`, `top..top+height`.
#[derive(Clone)]
struct Mask {
    left: i64,
    top: i64,
    width: usize,
    height: usize,
    coverage: Vec<f32>,
}

impl Mask {
    fn add(&mut self, x: i64, y: i64, value: f32) {
        let (dx, dy) = (x - self.left, y - self.top);
        if dx < 0 || dy < 0 || dx >= self.width as i64 || dy >= self.height as i64 {
            return;
        }
        if let Some(cell) = self.coverage.get_mut(dy as usize * self.width + dx as usize) {
            *cell += value;
        }
    }
}

/// Draws `layout` with its baseline starting at `origin` (pixmap pixels, y down),
/// in `color` times `opacity` (0..=1). Parts off the pixmap are cut.
///
/// ```
/// use gimbal::color::LinearRgba;
/// use glam::{Vec2, Vec3};
/// let layout = gimbal::text::layout(&gimbal::text::parse("$x$").unwrap(), 20.0).unwrap();
/// let mut pixmap = tiny_skia::Pixmap::new(30, 30).unwrap();
/// gimbal::text::draw_layout(&mut pixmap, &layout, Vec2::new(5.0, 20.0), LinearRgba::opaque(Vec3::ZERO), 1.0).unwrap();
/// // Ink only above the baseline's row 20 and right of x = 4; an x has no descender.
/// let inked = |x: u32, y: u32| pixmap.pixel(x, y).unwrap().alpha() > 0;
/// assert!((0..30).any(|x| inked(x, 15)));
/// assert!((0..30).all(|x| !inked(x, 22)) && (0..30).all(|y| !inked(2, y)));
/// ```
pub fn draw_layout(
    pixmap: &mut Pixmap,
    layout: &TextLayout,
    origin: Vec2,
    color: LinearRgba,
    opacity: f32,
) -> Result<(), TextError> {
    if !origin.is_finite() {
        return Ok(());
    }
    let mut mask = mask_for(pixmap, layout, origin, 0.0);
    if mask.width == 0 || mask.height == 0 {
        return Ok(());
    }
    rasterize_glyphs(&mut mask, layout, origin)?;
    rasterize_rules(&mut mask, layout, origin);
    composite(pixmap, &mask, color, opacity.clamp(0.0, 1.0));
    Ok(())
}

/// Draws a halo of `radius` pixels around `layout`'s glyphs in `color`: the
/// glyph coverage spread by a disc (each pixel takes the largest coverage within
/// `radius`), composited before the text itself so a label stays legible over a
/// surface or a line.
///
/// ```
/// use gimbal::color::LinearRgba;
/// use glam::{Vec2, Vec3};
/// let set = gimbal::text::set("$x$", 20.0).unwrap();
/// let mut pixmap = tiny_skia::Pixmap::new(40, 30).unwrap();
/// gimbal::text::draw_halo(&mut pixmap, &set, Vec2::new(10.0, 20.0), LinearRgba::opaque(Vec3::ONE), 2.0).unwrap();
/// let mut plain = tiny_skia::Pixmap::new(40, 30).unwrap();
/// gimbal::text::draw_layout(&mut plain, &set, Vec2::new(10.0, 20.0), LinearRgba::opaque(Vec3::ONE), 1.0).unwrap();
/// let count = |p: &tiny_skia::Pixmap| p.pixels().iter().filter(|c| c.alpha() > 0).count();
/// assert!(count(&pixmap) > count(&plain)); // the halo reaches past the glyph
/// ```
pub fn draw_halo(
    pixmap: &mut Pixmap,
    layout: &TextLayout,
    origin: Vec2,
    color: LinearRgba,
    radius: f32,
) -> Result<(), TextError> {
    if !(origin.is_finite() && radius.is_finite() && radius > 0.0) {
        return Ok(());
    }
    let mut mask = mask_for(pixmap, layout, origin, radius);
    if mask.width == 0 || mask.height == 0 {
        return Ok(());
    }
    rasterize_glyphs(&mut mask, layout, origin)?;
    rasterize_rules(&mut mask, layout, origin);
    let spread = dilate(&mask, radius);
    composite(pixmap, &spread, color, 1.0);
    Ok(())
}

/// The mask with each cell replaced by the largest coverage within `radius` cells (a disc).
fn dilate(mask: &Mask, radius: f32) -> Mask {
    let reach = radius.ceil() as i64;
    let offsets: Vec<(i64, i64)> = (-reach..=reach)
        .flat_map(|dy| (-reach..=reach).map(move |dx| (dx, dy)))
        .filter(|&(dx, dy)| ((dx * dx + dy * dy) as f32) <= radius * radius)
        .collect();
    let (w, h) = (mask.width as i64, mask.height as i64);
    let at = |x: i64, y: i64| {
        if x < 0 || y < 0 || x >= w || y >= h { 0.0 } else { mask.coverage[(y * w + x) as usize].min(1.0) }
    };
    let mut coverage = vec![0.0; mask.coverage.len()];
    for y in 0..h {
        for x in 0..w {
            coverage[(y * w + x) as usize] =
                offsets.iter().map(|&(dx, dy)| at(x + dx, y + dy)).fold(0.0, f32::max);
        }
    }
    Mask { coverage, ..*mask }
}

/// The mask covering the layout's box (one pixel of margin for anti-aliasing and italic
/// overhang, plus `extra` for a halo), cut to the pixmap.
fn mask_for(pixmap: &Pixmap, layout: &TextLayout, origin: Vec2, extra: f32) -> Mask {
    // Italic letters reach past their advance; allow a quarter em of overhang on each side.
    let overhang = layout.glyphs.iter().map(|g| g.size * 0.25).fold(0.0f32, f32::max) + 1.0 + extra;
    let clamp = |v: f32, max: u32| (v.floor() as i64).clamp(0, i64::from(max));
    let left = clamp(origin.x - overhang, pixmap.width());
    let right = clamp(origin.x + layout.width + overhang + 1.0, pixmap.width());
    let top = clamp(origin.y - layout.ascent - 2.0 - extra, pixmap.height());
    let bottom = clamp(origin.y + layout.descent + 3.0 + extra, pixmap.height());
    let (width, height) = ((right - left).max(0) as usize, (bottom - top).max(0) as usize);
    Mask { left, top, width, height, coverage: vec![0.0; width * height] }
}

fn rasterize_glyphs(mask: &mut Mask, layout: &TextLayout, origin: Vec2) -> Result<(), TextError> {
    let fonts = fonts()?;
    for placed in &layout.glyphs {
        let face = &fonts.get(placed.face).outlines;
        let units_per_em = face.units_per_em().unwrap_or(1000.0);
        // ab_glyph's scale is the pixel height of ascent − descent; ours is pixels per em.
        let px = placed.size * face.height_unscaled() / units_per_em;
        let glyph = Glyph {
            id: GlyphId(placed.glyph),
            scale: PxScale::from(px),
            position: point(origin.x + placed.x, origin.y - placed.y),
        };
        let Some(outlined) = face.outline_glyph(glyph) else { continue };
        let bounds = outlined.px_bounds();
        let (x0, y0) = (bounds.min.x as i64, bounds.min.y as i64);
        outlined.draw(|x, y, coverage| mask.add(x0 + i64::from(x), y0 + i64::from(y), coverage));
    }
    Ok(())
}

/// Each rule's exact area coverage per pixel (a box filter).
fn rasterize_rules(mask: &mut Mask, layout: &TextLayout, origin: Vec2) {
    for rule in &layout.rules {
        let (x0, x1) = (origin.x + rule.x, origin.x + rule.x + rule.width);
        let (y0, y1) = (origin.y - rule.y - rule.height, origin.y - rule.y);
        for py in (y0.floor() as i64)..(y1.ceil() as i64) {
            let cover_y = overlap(py as f32, y0, y1);
            for px in (x0.floor() as i64)..(x1.ceil() as i64) {
                mask.add(px, py, cover_y * overlap(px as f32, x0, x1));
            }
        }
    }
}

/// Length of `[cell, cell + 1] ∩ [start, end]`.
fn overlap(cell: f32, start: f32, end: f32) -> f32 {
    (end.min(cell + 1.0) - start.max(cell)).max(0.0)
}

/// `color` over the pixmap through the mask, in premultiplied linear light.
fn composite(pixmap: &mut Pixmap, mask: &Mask, color: LinearRgba, opacity: f32) {
    let width = pixmap.width() as usize;
    let pixels = pixmap.pixels_mut();
    for row in 0..mask.height {
        for column in 0..mask.width {
            let coverage = mask.coverage[row * mask.width + column].min(1.0);
            let alpha = coverage * color.alpha * opacity;
            if alpha <= 0.0 {
                continue;
            }
            let index = (mask.top as usize + row) * width + mask.left as usize + column;
            if let Some(pixel) = pixels.get_mut(index) {
                *pixel = over(color, alpha, *pixel);
            }
        }
    }
}

/// `color` at `alpha` over one premultiplied sRGB pixel.
fn over(color: LinearRgba, alpha: f32, below: PremultipliedColorU8) -> PremultipliedColorU8 {
    let straight = below.demultiply();
    let below_alpha = f32::from(below.alpha()) / 255.0;
    let linear = |code: u8| srgb8_to_linear(code) * below_alpha;
    let below_rgb = [linear(straight.red()), linear(straight.green()), linear(straight.blue())];
    let out_alpha = alpha + below_alpha * (1.0 - alpha);
    let source = [color.rgb.x, color.rgb.y, color.rgb.z];
    let alpha8 = (out_alpha.min(1.0) * 255.0 + 0.5) as u32;
    if alpha8 == 0 {
        return PremultipliedColorU8::TRANSPARENT;
    }
    let channel = |i: usize| {
        let premultiplied = source[i] * alpha + below_rgb[i] * (1.0 - alpha);
        let code = u32::from(linear_to_srgb8(premultiplied / out_alpha));
        // As the resolve: 8-bit sRGB, then premultiplied in 8 bits.
        if alpha8 == 255 { code as u8 } else { ((code * alpha8 + 127) / 255) as u8 }
    };
    PremultipliedColorU8::from_rgba(channel(0), channel(1), channel(2), alpha8 as u8)
        .unwrap_or(PremultipliedColorU8::TRANSPARENT)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn half_covered_black_on_white_is_half_the_light_not_half_the_code() {
        let white = PremultipliedColorU8::from_rgba(255, 255, 255, 255).unwrap();
        let mixed = over(LinearRgba::opaque(Vec3::ZERO), 0.5, white);
        // Linear 0.5 is sRGB code 188, not 128: the blend happens in linear light.
        assert_eq!((mixed.red(), mixed.alpha()), (linear_to_srgb8(0.5), 255));
        assert_eq!(linear_to_srgb8(0.5), 188);
    }

    #[test]
    fn a_rule_covers_its_pixels_exactly() {
        let layout = TextLayout {
            rules: vec![super::super::layout::Rule { x: 1.0, y: 0.0, width: 2.0, height: 1.5 }],
            width: 4.0,
            ascent: 1.5,
            ..TextLayout::default()
        };
        let mut pixmap = Pixmap::new(6, 6).unwrap();
        draw_layout(&mut pixmap, &layout, Vec2::new(0.0, 4.0), LinearRgba::opaque(Vec3::ONE), 1.0).unwrap();
        // Rows 2.5..4: row 3 whole, row 2 half; columns 1 and 2.
        assert_eq!(pixmap.pixel(1, 3).unwrap().alpha(), 255);
        assert_eq!(pixmap.pixel(2, 2).unwrap().alpha(), 128);
        assert_eq!(pixmap.pixel(0, 3).unwrap().alpha(), 0);
        assert_eq!(pixmap.pixel(3, 3).unwrap().alpha(), 0);
    }
}

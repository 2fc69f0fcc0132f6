//! A 3×5 pixel font for the ten digits, drawn as filled squares (tiny-skia
//! has no text).

use tiny_skia::{Color, Paint, Pixmap, Rect, Transform};

/// Glyph width in font pixels (before scaling).
pub const GLYPH_WIDTH: u32 = 3;
/// Glyph height in font pixels.
pub const GLYPH_HEIGHT: u32 = 5;
/// Font pixels between glyphs.
pub const GLYPH_GAP: u32 = 1;

/// Rows of each digit, top first; bit 2 is the left column.
const DIGITS: [[u8; 5]; 10] = [
    [0b111, 0b101, 0b101, 0b101, 0b111],
    [0b010, 0b110, 0b010, 0b010, 0b111],
    [0b111, 0b001, 0b111, 0b100, 0b111],
    [0b111, 0b001, 0b011, 0b001, 0b111],
    [0b101, 0b101, 0b111, 0b001, 0b001],
    [0b111, 0b100, 0b111, 0b001, 0b111],
    [0b111, 0b100, 0b111, 0b101, 0b111],
    [0b111, 0b001, 0b010, 0b010, 0b010],
    [0b111, 0b101, 0b111, 0b101, 0b111],
    [0b111, 0b101, 0b111, 0b001, 0b111],
];

/// Width in image pixels of `text` drawn at `scale` (only digits are drawn).
pub fn text_width(text: &str, scale: u32) -> u32 {
    let glyphs = text.chars().filter(char::is_ascii_digit).count() as u32;
    (glyphs * (GLYPH_WIDTH + GLYPH_GAP)).saturating_sub(GLYPH_GAP) * scale
}

/// Draws the digits of `text` with the top-left corner at `(x, y)`, each font
/// pixel a `scale`×`scale` square. Other characters are skipped.
pub fn draw_digits(pixmap: &mut Pixmap, text: &str, x: u32, y: u32, scale: u32, color: Color) {
    let mut paint = Paint::default();
    paint.set_color(color);
    // Whole-pixel squares: anti-aliasing would only blur their edges.
    paint.anti_alias = false;
    let digits = text.chars().filter_map(|c| c.to_digit(10));
    for (n, digit) in digits.enumerate() {
        let left = x + n as u32 * (GLYPH_WIDTH + GLYPH_GAP) * scale;
        for (row, bits) in DIGITS[digit as usize].iter().enumerate() {
            for column in 0..GLYPH_WIDTH {
                if bits & (1 << (GLYPH_WIDTH - 1 - column)) == 0 {
                    continue;
                }
                let px = left + column * scale;
                let py = y + row as u32 * scale;
                if let Some(rect) = Rect::from_xywh(px as f32, py as f32, scale as f32, scale as f32) {
                    pixmap.fill_rect(rect, &paint, Transform::identity(), None);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_is_drawn_where_its_bits_say() {
        let mut pixmap = Pixmap::new(3, 5).unwrap();
        draw_digits(&mut pixmap, "1", 0, 0, 1, Color::BLACK);
        let lit: Vec<bool> = pixmap.pixels().iter().map(|p| p.alpha() == 255).collect();
        let expected = [
            false, true, false, //
            true, true, false, //
            false, true, false, //
            false, true, false, //
            true, true, true,
        ];
        assert_eq!(lit, expected);
        assert_eq!(text_width("10", 2), 14);
    }
}

//! A contact sheet: every frame in a grid on a light background, each with its
//! frame number underneath, so a whole animation can be checked at a glance.

use tiny_skia::{Color, Pixmap, PixmapPaint, Transform};

use super::font::{GLYPH_HEIGHT, draw_digits, text_width};
use super::{EncodeError, check_frames};

/// Pixels between cells and around the sheet.
pub const GAP: u32 = 4;
/// Each font pixel of a label is this many image pixels.
pub const LABEL_SCALE: u32 = 2;
/// Height of the label strip under each frame.
pub const LABEL_HEIGHT: u32 = GLYPH_HEIGHT * LABEL_SCALE + 2 * GAP;

/// The sheet's light grey (sRGB 236), behind frames and labels.
fn sheet_background() -> Color {
    Color::from_rgba8(236, 236, 236, 255)
}

/// Dark grey (sRGB 40) for the frame numbers.
fn label_color() -> Color {
    Color::from_rgba8(40, 40, 40, 255)
}

/// The sheet's size for `count` frames of `width`×`height` in `columns` columns:
/// `columns·width + (columns + 1)·GAP` wide, `rows·(height + LABEL_HEIGHT) + (rows + 1)·GAP` high.
///
/// ```
/// use gimbal::encode::sheet::{GAP, LABEL_HEIGHT, sheet_size};
/// assert_eq!(sheet_size(5, 10, 20, 2), (2 * 10 + 3 * GAP, 3 * (20 + LABEL_HEIGHT) + 4 * GAP));
/// ```
pub fn sheet_size(count: u32, width: u32, height: u32, columns: u32) -> (u32, u32) {
    let columns = columns.clamp(1, count.max(1));
    let rows = count.div_ceil(columns);
    (columns * width + (columns + 1) * GAP, rows * (height + LABEL_HEIGHT) + (rows + 1) * GAP)
}

/// Lays `frames` out in `columns` columns (0: a near-square grid), left to right
/// then top to bottom, each labelled with its entry of `labels` (the frame numbers
/// in the whole sequence; `labels` shorter than `frames` numbers the rest by position).
///
/// ```
/// let frame = tiny_skia::Pixmap::new(8, 6).unwrap();
/// let sheet = gimbal::encode::contact_sheet(&vec![frame; 7], &[], 3).unwrap();
/// assert_eq!((sheet.width(), sheet.height()), gimbal::encode::sheet::sheet_size(7, 8, 6, 3));
/// ```
pub fn contact_sheet(frames: &[Pixmap], labels: &[u32], columns: u32) -> Result<Pixmap, EncodeError> {
    let (width, height) = check_frames(frames)?;
    let count = u32::try_from(frames.len()).map_err(|_| too_big())?;
    let columns = if columns == 0 { square_columns(count) } else { columns.min(count) };
    let (sheet_width, sheet_height) = sheet_size(count, width, height, columns);
    let mut sheet = Pixmap::new(sheet_width, sheet_height).ok_or_else(too_big)?;
    sheet.fill(sheet_background());
    for (i, frame) in (0..count).zip(frames) {
        let x = GAP + (i % columns) * (width + GAP);
        let y = GAP + (i / columns) * (height + LABEL_HEIGHT + GAP);
        let (Ok(xi), Ok(yi)) = (i32::try_from(x), i32::try_from(y)) else { return Err(too_big()) };
        sheet.draw_pixmap(xi, yi, frame.as_ref(), &PixmapPaint::default(), Transform::identity(), None);
        let label = labels.get(i as usize).copied().unwrap_or(i).to_string();
        // Centred under the frame; a label wider than the frame starts at its left edge.
        let label_x = x + width.saturating_sub(text_width(&label, LABEL_SCALE)) / 2;
        draw_digits(&mut sheet, &label, label_x, y + height + GAP, LABEL_SCALE, label_color());
    }
    Ok(sheet)
}

fn too_big() -> EncodeError {
    EncodeError::Format { format: "contact sheet", message: "the sheet would be too large".into() }
}

/// The smallest column count whose grid is at least as wide as it is tall (in cells).
fn square_columns(count: u32) -> u32 {
    (1..=count).find(|c| c * c >= count).unwrap_or(1)
}

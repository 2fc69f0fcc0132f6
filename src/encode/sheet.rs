//! A contact sheet: every frame in a grid on a light background, each with its
//! frame number underneath, so a whole animation can be checked at a glance.

use tiny_skia::{Color, FilterQuality, Pixmap, PixmapPaint, Transform};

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

/// The largest side of a sheet: the rasterizer's own image limit.
pub const MAX_SHEET_SIDE: u32 = crate::raster::MAX_SIDE;
/// The smallest cell side a sheet is scaled down to; below it the sheet is refused.
pub const MIN_CELL_SIDE: u32 = 8;

/// The sheet's size for `count` frames of `width`×`height` in `columns` columns:
/// `columns·width + (columns + 1)·GAP` wide, `rows·(height + LABEL_HEIGHT) + (rows + 1)·GAP` high
/// (saturating at `u32::MAX`).
///
/// ```
/// use gimbal::encode::{GAP, LABEL_HEIGHT, sheet_size};
/// assert_eq!(sheet_size(5, 10, 20, 2), (2 * 10 + 3 * GAP, 3 * (20 + LABEL_HEIGHT) + 4 * GAP));
/// ```
pub fn sheet_size(count: u32, width: u32, height: u32, columns: u32) -> (u32, u32) {
    let columns = u64::from(columns.clamp(1, count.max(1)));
    let rows = u64::from(count).div_ceil(columns);
    let (gap, label) = (u64::from(GAP), u64::from(LABEL_HEIGHT));
    let sheet_width = columns * u64::from(width) + (columns + 1) * gap;
    let sheet_height = rows * (u64::from(height) + label) + (rows + 1) * gap;
    let clamp = |v: u64| u32::try_from(v).unwrap_or(u32::MAX);
    (clamp(sheet_width), clamp(sheet_height))
}

/// Where a sheet's cells go: the grid, and each cell's size (the frame's own,
/// or scaled down uniformly so the sheet fits [`MAX_SHEET_SIDE`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SheetLayout {
    /// Frames on the sheet.
    pub count: u32,
    /// Cells per row.
    pub columns: u32,
    /// A cell's width (a frame's width, or less when scaled to fit).
    pub cell_width: u32,
    /// A cell's height, without its label strip.
    pub cell_height: u32,
}

impl SheetLayout {
    /// The layout of `count` frames of `width`×`height` in `columns` columns
    /// (0: a near-square grid). A sheet past [`MAX_SHEET_SIDE`] on a side has
    /// its cells scaled down to fit; one whose cells would then be smaller than
    /// [`MIN_CELL_SIDE`] is refused with the size it would need.
    ///
    /// ```
    /// use gimbal::encode::SheetLayout;
    /// let small = SheetLayout::new(4, 960, 540, 0).unwrap();
    /// assert_eq!((small.columns, small.cell_width, small.cell_height), (2, 960, 540));
    /// // 1,000 frames of 960×540 would need 30852×17988 pixels: the cells shrink to fit 16384.
    /// let big = SheetLayout::new(1000, 960, 540, 0).unwrap();
    /// assert_eq!((big.columns, big.cell_width, big.cell_height), (32, 507, 285));
    /// assert!(big.size().0 <= 16384 && big.size().1 <= 16384);
    /// let error = SheetLayout::new(100_000_000, 960, 540, 0).unwrap_err().to_string();
    /// assert!(error.contains("would need"), "{error}");
    /// ```
    pub fn new(count: u32, width: u32, height: u32, columns: u32) -> Result<SheetLayout, EncodeError> {
        if count == 0 {
            return Err(EncodeError::NoFrames);
        }
        let columns = if columns == 0 { square_columns(count) } else { columns.min(count) };
        let natural = SheetLayout { count, columns, cell_width: width, cell_height: height };
        let (natural_width, natural_height) = natural.size();
        if natural_width <= MAX_SHEET_SIDE && natural_height <= MAX_SHEET_SIDE {
            return Ok(natural);
        }
        let rows = count.div_ceil(columns);
        // The room a cell has along one side once the gaps (and labels) are taken out.
        let room = |cells: u32, per_cell_extra: u32| {
            let gaps = u64::from(cells) * u64::from(GAP + per_cell_extra) + u64::from(GAP);
            u64::from(MAX_SHEET_SIDE).saturating_sub(gaps) / u64::from(cells)
        };
        let (room_width, room_height) = (room(columns, 0), room(rows, LABEL_HEIGHT));
        let (width64, height64) = (u64::from(width), u64::from(height));
        // One uniform scale, set by the tighter side; integer arithmetic so the
        // tighter side fills its room exactly.
        let (cell_width, cell_height) = if room_width * height64 <= room_height * width64 {
            (room_width, height64 * room_width / width64)
        } else {
            (width64 * room_height / height64, room_height)
        };
        let (cell_width, cell_height) = (cell_width as u32, cell_height as u32);
        if cell_width < MIN_CELL_SIDE || cell_height < MIN_CELL_SIDE {
            return Err(EncodeError::Format {
                format: "contact sheet",
                message: format!(
                    "a sheet of {count} frames of {width}×{height} would need {natural_width}×{natural_height} pixels, \
                     past the {MAX_SHEET_SIDE} limit, and cells scaled down to fit would be under {MIN_CELL_SIDE} pixels; \
                     render fewer frames with --range"
                ),
            });
        }
        Ok(SheetLayout { count, columns, cell_width, cell_height })
    }

    /// The sheet's width and height.
    pub fn size(&self) -> (u32, u32) {
        sheet_size(self.count, self.cell_width, self.cell_height, self.columns)
    }

    /// The top-left corner of cell `i`.
    fn origin(&self, i: u32) -> (u32, u32) {
        let x = GAP + (i % self.columns) * (self.cell_width + GAP);
        let y = GAP + (i / self.columns) * (self.cell_height + LABEL_HEIGHT + GAP);
        (x, y)
    }
}

/// A contact sheet filled one frame at a time, so it takes the memory of the
/// sheet (at most [`MAX_SHEET_SIDE`]² pixels) however many frames it shows.
pub struct SheetBuilder {
    layout: SheetLayout,
    frame_size: (u32, u32),
    sheet: Pixmap,
    added: u32,
}

impl SheetBuilder {
    /// An empty sheet of `layout` for frames of `frame_width`×`frame_height`.
    pub fn new(
        layout: SheetLayout,
        frame_width: u32,
        frame_height: u32,
    ) -> Result<SheetBuilder, EncodeError> {
        let (width, height) = layout.size();
        let mut sheet = Pixmap::new(width, height).ok_or_else(too_big)?;
        sheet.fill(sheet_background());
        Ok(SheetBuilder { layout, frame_size: (frame_width, frame_height), sheet, added: 0 })
    }

    /// Draws the next frame in its cell, labelled `label` (its frame number).
    pub fn add(&mut self, frame: &Pixmap, label: u32) -> Result<(), EncodeError> {
        if (frame.width(), frame.height()) != self.frame_size {
            return Err(EncodeError::SizeMismatch {
                index: self.added as usize,
                width: frame.width(),
                height: frame.height(),
                expected_width: self.frame_size.0,
                expected_height: self.frame_size.1,
            });
        }
        if self.added >= self.layout.count {
            return Err(EncodeError::Format {
                format: "contact sheet",
                message: "more frames than cells".into(),
            });
        }
        let (x, y) = self.layout.origin(self.added);
        let (cell_width, cell_height) = (self.layout.cell_width, self.layout.cell_height);
        if (cell_width, cell_height) == self.frame_size {
            let (Ok(xi), Ok(yi)) = (i32::try_from(x), i32::try_from(y)) else { return Err(too_big()) };
            self.sheet.draw_pixmap(
                xi,
                yi,
                frame.as_ref(),
                &PixmapPaint::default(),
                Transform::identity(),
                None,
            );
        } else {
            let (sx, sy) =
                (cell_width as f32 / frame.width() as f32, cell_height as f32 / frame.height() as f32);
            let paint = PixmapPaint { quality: FilterQuality::Bilinear, ..PixmapPaint::default() };
            let place = Transform::from_row(sx, 0.0, 0.0, sy, x as f32, y as f32);
            self.sheet.draw_pixmap(0, 0, frame.as_ref(), &paint, place, None);
        }
        let label = label.to_string();
        // Centred under the frame; a label wider than the frame starts at its left edge.
        let label_x = x + cell_width.saturating_sub(text_width(&label, LABEL_SCALE)) / 2;
        draw_digits(&mut self.sheet, &label, label_x, y + cell_height + GAP, LABEL_SCALE, label_color());
        self.added += 1;
        Ok(())
    }

    /// The finished sheet.
    pub fn finish(self) -> Pixmap {
        self.sheet
    }
}

/// Lays `frames` out in `columns` columns (0: a near-square grid), left to right
/// then top to bottom, each labelled with its entry of `labels` (the frame numbers
/// in the whole sequence; `labels` shorter than `frames` numbers the rest by position).
/// See [`SheetLayout::new`] for sheets past the size limit.
///
/// ```
/// let frame = tiny_skia::Pixmap::new(8, 6).unwrap();
/// let sheet = gimbal::encode::contact_sheet(&vec![frame; 7], &[], 3).unwrap();
/// assert_eq!((sheet.width(), sheet.height()), gimbal::encode::sheet_size(7, 8, 6, 3));
/// ```
pub fn contact_sheet(frames: &[Pixmap], labels: &[u32], columns: u32) -> Result<Pixmap, EncodeError> {
    let (width, height) = check_frames(frames)?;
    let count = u32::try_from(frames.len()).map_err(|_| too_big())?;
    let mut builder = SheetBuilder::new(SheetLayout::new(count, width, height, columns)?, width, height)?;
    for (i, frame) in (0..count).zip(frames) {
        builder.add(frame, labels.get(i as usize).copied().unwrap_or(i))?;
    }
    Ok(builder.finish())
}

fn too_big() -> EncodeError {
    EncodeError::Format { format: "contact sheet", message: "the sheet would be too large".into() }
}

/// The smallest column count whose grid is at least as wide as it is tall (in cells).
fn square_columns(count: u32) -> u32 {
    (1..=count).find(|&c| u64::from(c) * u64::from(c) >= u64::from(count)).unwrap_or(1)
}

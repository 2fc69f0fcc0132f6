//! The text of a scene: labels at 3D points, captions and a legend fixed to the
//! image, and a caption per animation step. Drawn last, over the overlays.
//!
//! Sizes and offsets are in points of a reference image [`REFERENCE_HEIGHT`]
//! pixels high, so a figure rendered at twice the size has twice the text. A
//! label at a point a surface covers (tested against the frame's depth buffer,
//! as the overlay lines are) is removed, dimmed or shown as its `hidden` says.
//! A label that would cross the image border is moved inside, with a warning.

use glam::{Mat4, UVec2, Vec2, Vec3};
use tiny_skia::{Paint, Pixmap, Rect, Transform};

use crate::color::LinearRgba;
use crate::overlay::{Occlusion, Projector};
use crate::raster::Background;
use crate::raster::DepthBuffer;
use crate::text::{
    Node, Side, TextBox, TextError, TextLayout, draw_halo, draw_layout, keep_inside, layout, legible_on,
    place, place_beyond,
};

/// Image height at which one point is one pixel.
pub const REFERENCE_HEIGHT: f32 = 540.0;
/// Points between a label and its anchor point.
const LABEL_GAP: f32 = 4.0;
/// Points between text and the image border.
const BORDER_MARGIN: f32 = 6.0;
/// Halo width around a label's glyphs, in points.
pub const HALO_RADIUS: f32 = 1.5;
/// Padding of a figure caption's backing, in ems of its text.
const CAPTION_PAD_EM: f32 = 0.25;
/// Opacity of a dimmed label.
pub const DIMMED_OPACITY: f32 = 0.3;

/// What a label does when a surface covers its point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LabelHidden {
    /// Not drawn.
    Removed,
    /// Drawn at [`DIMMED_OPACITY`].
    Dimmed,
    /// Drawn as if nothing covered it.
    Shown,
}

crate::keywords!(LabelHidden, "label hidden mode", {
    "removed" => LabelHidden::Removed,
    "dimmed" => LabelHidden::Dimmed,
    "shown" => LabelHidden::Shown,
});

/// Where a label sits relative to its projected point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LabelPlacement {
    /// On a fixed side.
    Side(Side),
    /// Beyond the point, continuing the screen direction from `from` (an arrow's tail) to it.
    Beyond {
        /// The tail, in the label's frame.
        from: Vec3,
    },
}

/// Text with its parsed notation, checked at load time.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneText {
    /// As written.
    pub source: String,
    /// Parsed ([`crate::text::parse`]).
    pub nodes: Vec<Node>,
    /// Size in points.
    pub size: f32,
    /// Colour; `None` for black, or white on a dark background.
    pub color: Option<LinearRgba>,
}

/// One label at a 3D point.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneLabel {
    /// The object whose frame `at` is in; `None` for the world.
    pub object: Option<usize>,
    /// The anchor point.
    pub at: Vec3,
    /// The text.
    pub text: SceneText,
    /// Which side of the point.
    pub placement: LabelPlacement,
    /// Extra offset in points, x right, y down.
    pub offset: Vec2,
    /// When a surface covers the point.
    pub hidden: LabelHidden,
    /// Draw a rim of [`TextTarget::halo_color`] around the glyphs first.
    pub halo: bool,
}

/// Where a caption or legend sits on the image.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImagePosition {
    /// Top, centred.
    Top,
    /// Bottom, centred.
    Bottom,
    /// Top-left corner.
    TopLeft,
    /// Top-right corner.
    TopRight,
    /// Bottom-left corner.
    BottomLeft,
    /// Bottom-right corner.
    BottomRight,
}

impl ImagePosition {
    /// Every position with its scene-file name.
    pub const NAMES: [(&'static str, ImagePosition); 6] = [
        ("top", ImagePosition::Top),
        ("bottom", ImagePosition::Bottom),
        ("top left", ImagePosition::TopLeft),
        ("top right", ImagePosition::TopRight),
        ("bottom left", ImagePosition::BottomLeft),
        ("bottom right", ImagePosition::BottomRight),
    ];

    /// The position a scene file names.
    pub fn parse(name: &str) -> Option<Self> {
        Self::NAMES.iter().find(|(n, _)| *n == name).map(|&(_, p)| p)
    }

    fn is_bottom(self) -> bool {
        matches!(self, Self::Bottom | Self::BottomLeft | Self::BottomRight)
    }

    /// Top-left corner of a `size` box at this position, `margin` from the border.
    fn corner(self, size: Vec2, image: Vec2, margin: f32) -> Vec2 {
        let x = match self {
            Self::Top | Self::Bottom => (image.x - size.x) / 2.0,
            Self::TopLeft | Self::BottomLeft => margin,
            Self::TopRight | Self::BottomRight => image.x - margin - size.x,
        };
        let y = if self.is_bottom() { image.y - margin - size.y } else { margin };
        Vec2::new(x, y)
    }
}

/// A caption fixed to the image.
#[derive(Debug, Clone, PartialEq)]
pub struct Caption {
    /// The text.
    pub text: SceneText,
    /// Where.
    pub position: ImagePosition,
}

/// A legend: colour swatches and names in a corner.
#[derive(Debug, Clone, PartialEq)]
pub struct Legend {
    /// Where.
    pub position: ImagePosition,
    /// `(swatch colour, name)` rows, top to bottom; every name shares one size.
    pub entries: Vec<(LinearRgba, SceneText)>,
}

/// A caption shown from frame `frame` until the next one's.
#[derive(Debug, Clone, PartialEq)]
pub struct StepCaption {
    /// The first frame showing it.
    pub frame: u32,
    /// The text.
    pub text: SceneText,
}

/// Every piece of text of a scene.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SceneTexts {
    /// `[[label]]`, axes and arrow names, in file order.
    pub labels: Vec<SceneLabel>,
    /// `[[caption]]`.
    pub captions: Vec<Caption>,
    /// `[legend]`.
    pub legend: Option<Legend>,
    /// `[[animation.caption]]`, by increasing frame.
    pub steps: Vec<StepCaption>,
}

impl SceneTexts {
    /// Whether there is nothing to draw.
    pub fn is_empty(&self) -> bool {
        self.labels.is_empty() && self.captions.is_empty() && self.legend.is_none() && self.steps.is_empty()
    }

    /// The step caption frame `frame` shows: the last one starting at or before it.
    pub fn step_at(&self, frame: u32) -> Option<&StepCaption> {
        self.steps.iter().rev().find(|s| s.frame <= frame)
    }
}

/// The image a text is drawn on: its size, the depth buffer, the default colour.
pub struct TextTarget<'a> {
    /// Pixels per point.
    pub scale: f32,
    /// The frame's depth buffer, for hidden labels.
    pub depth: Option<&'a DepthBuffer>,
    /// Text colour when a text names none.
    pub default_color: LinearRgba,
    /// The colour of label halos: the background's.
    pub halo_color: LinearRgba,
    /// Frame number, for warnings.
    pub frame: u32,
    /// The background the captions, legend and step captions of a figure must be
    /// legible on ([`legible_on`]); `None` draws colours as given.
    pub legible_on: Option<Vec3>,
    /// Labels too must be legible on it: in the dark theme, whose label colours
    /// were chosen for a white slide. (A label may sit on a surface, so a light
    /// figure's labels keep the colours given.)
    pub legible_labels: bool,
}

/// The halo colour on `background`: the background itself, white when it is transparent.
pub fn halo_color(background: Background) -> LinearRgba {
    match background {
        Background::Color(c) if c.alpha > 0.5 => LinearRgba::opaque(c.rgb),
        _ => LinearRgba::opaque(Vec3::ONE),
    }
}

/// The default text colour on `background`: black, or white when the background is dark.
pub fn default_text_color(background: Background) -> LinearRgba {
    let Background::Color(background) = background else { return LinearRgba::opaque(Vec3::ZERO) };
    let luminance = background.rgb.dot(Vec3::new(0.2126, 0.7152, 0.0722));
    let dark = background.alpha > 0.5 && luminance < 0.18;
    LinearRgba::opaque(if dark { Vec3::ONE } else { Vec3::ZERO })
}

/// What text is drawn on: a pixmap, or a vector figure that keeps the glyphs
/// as outlines. Placement is the same for both; only the drawing differs.
pub(crate) trait TextCanvas {
    /// Width and height in pixels.
    fn size(&self) -> (u32, u32);
    /// Whether a surface covers the projected point `(x, y, ndc_depth)`.
    fn covers(&self, point: Vec3, target: &TextTarget) -> bool;
    /// A halo for the next [`TextCanvas::text`] (see [`draw_halo`]).
    fn halo(
        &mut self,
        set: &TextLayout,
        origin: Vec2,
        color: LinearRgba,
        radius: f32,
    ) -> Result<(), TextError>;
    /// The set `source` with its baseline at `origin` (see [`draw_layout`]).
    fn text(
        &mut self,
        set: &TextLayout,
        origin: Vec2,
        color: LinearRgba,
        opacity: f32,
        source: &str,
    ) -> Result<(), TextError>;
    /// A filled rectangle: a legend's swatch, a caption's backing.
    fn rect(&mut self, top_left: Vec2, size: Vec2, color: LinearRgba);
}

impl TextCanvas for Pixmap {
    fn size(&self) -> (u32, u32) {
        (self.width(), self.height())
    }

    fn covers(&self, point: Vec3, target: &TextTarget) -> bool {
        target.depth.is_some_and(|d| !Occlusion::new(d).is_visible(point.x, point.y, point.z))
    }

    fn halo(
        &mut self,
        set: &TextLayout,
        origin: Vec2,
        color: LinearRgba,
        radius: f32,
    ) -> Result<(), TextError> {
        draw_halo(self, set, origin, color, radius)
    }

    fn text(
        &mut self,
        set: &TextLayout,
        origin: Vec2,
        color: LinearRgba,
        opacity: f32,
        _source: &str,
    ) -> Result<(), TextError> {
        draw_layout(self, set, origin, color, opacity)
    }

    fn rect(&mut self, top_left: Vec2, size: Vec2, color: LinearRgba) {
        fill_rect(self, top_left, size, color);
    }
}

/// Draws every label, caption, the legend and frame `target.frame`'s step caption.
pub fn draw_texts(
    pixmap: &mut Pixmap,
    texts: &SceneTexts,
    world: &[Mat4],
    view_projection: Mat4,
    target: &TextTarget,
) -> Result<(), TextError> {
    draw_texts_on(pixmap, texts, world, view_projection, target)
}

/// [`draw_texts`] on any [`TextCanvas`].
pub(crate) fn draw_texts_on(
    pixmap: &mut impl TextCanvas,
    texts: &SceneTexts,
    world: &[Mat4],
    view_projection: Mat4,
    target: &TextTarget,
) -> Result<(), TextError> {
    for label in &texts.labels {
        let model = label.object.and_then(|i| world.get(i)).copied().unwrap_or(Mat4::IDENTITY);
        draw_label(pixmap, label, view_projection * model, target)?;
    }
    for caption in &texts.captions {
        draw_caption(pixmap, &caption.text, caption.position, target)?;
    }
    if let Some(legend) = &texts.legend {
        draw_legend(pixmap, legend, target)?;
    }
    if let Some(step) = texts.step_at(target.frame) {
        draw_caption(pixmap, &step.text, ImagePosition::Bottom, target)?;
    }
    Ok(())
}

fn set(text: &SceneText, target: &TextTarget) -> Result<TextLayout, TextError> {
    layout(&text.nodes, text.size * target.scale)
}

/// A label where it lands on an image: its set text, baseline origin and opacity.
struct PlacedLabel {
    set: TextLayout,
    origin: Vec2,
    opacity: f32,
}

/// One label: projected, depth-tested at its point, placed on its side, kept
/// inside the image; `None` when it is not drawn (behind the camera, or covered and removed).
fn place_label(
    size: (u32, u32),
    covers: &dyn Fn(Vec3) -> bool,
    label: &SceneLabel,
    to_clip: Mat4,
    target: &TextTarget,
) -> Result<Option<PlacedLabel>, TextError> {
    let Ok(projector) = Projector::new(to_clip, size.0, size.1) else { return Ok(None) };
    // Behind the camera or beyond the far plane: nothing to label.
    let Some(point) = projector.project_point(label.at) else { return Ok(None) };
    let covered = covers(point);
    let opacity = match (covered, label.hidden) {
        (true, LabelHidden::Removed) => return Ok(None),
        (true, LabelHidden::Dimmed) => DIMMED_OPACITY,
        _ => 1.0,
    };
    let set = set(&label.text, target)?;
    let anchor = point.truncate();
    let gap = LABEL_GAP * target.scale;
    let origin = match label.placement {
        LabelPlacement::Side(side) => place(&set, anchor, side, gap),
        LabelPlacement::Beyond { from } => match projector.project_point(from) {
            Some(tail) => place_beyond(&set, anchor, anchor - tail.truncate(), gap),
            None => place(&set, anchor, Side::AboveRight, gap),
        },
    } + label.offset * target.scale;
    let origin = inside(size, &set, origin, &label.text.source, target);
    Ok(Some(PlacedLabel { set, origin, opacity }))
}

fn draw_label(
    pixmap: &mut impl TextCanvas,
    label: &SceneLabel,
    to_clip: Mat4,
    target: &TextTarget,
) -> Result<(), TextError> {
    let covers = |point| pixmap.covers(point, target);
    let placed = place_label(pixmap.size(), &covers, label, to_clip, target)?;
    let Some(PlacedLabel { set, origin, opacity }) = placed else {
        return Ok(());
    };
    if label.halo {
        // At least a pixel, or a small image would get no rim at all.
        pixmap.halo(&set, origin, target.halo_color, (HALO_RADIUS * target.scale).max(1.0))?;
    }
    pixmap.text(&set, origin, label_color(&label.text, target), opacity, &label.text.source)
}

/// Where each drawn label lands on an image of `size` pixels: its source text
/// and its box, in `texts.labels` order, the labels not drawn left out. The same
/// placement [`draw_texts`] draws with, so a test or a writer can check that
/// labels keep clear of each other and of the lines.
pub fn label_boxes(
    size: (u32, u32),
    texts: &SceneTexts,
    world: &[Mat4],
    view_projection: Mat4,
    target: &TextTarget,
) -> Result<Vec<(String, TextBox)>, TextError> {
    let mut boxes = Vec::new();
    for label in &texts.labels {
        let model = label.object.and_then(|i| world.get(i)).copied().unwrap_or(Mat4::IDENTITY);
        let covers = |point: Vec3| {
            target.depth.is_some_and(|d| !Occlusion::new(d).is_visible(point.x, point.y, point.z))
        };
        if let Some(placed) = place_label(size, &covers, label, view_projection * model, target)? {
            boxes.push((label.text.source.clone(), TextBox::of(&placed.set, placed.origin)));
        }
    }
    Ok(boxes)
}

/// The colour of a caption, legend entry or step caption.
fn color(text: &SceneText, target: &TextTarget) -> LinearRgba {
    let color = text.color.unwrap_or(target.default_color);
    target.legible_on.map_or(color, |background| legible_on(color, background))
}

fn label_color(text: &SceneText, target: &TextTarget) -> LinearRgba {
    if target.legible_labels { color(text, target) } else { text.color.unwrap_or(target.default_color) }
}

/// `origin` kept inside the margin of an image of `size` pixels, with a warning when it had to move.
fn inside(size: (u32, u32), set: &TextLayout, origin: Vec2, source: &str, target: &TextTarget) -> Vec2 {
    let margin = BORDER_MARGIN * target.scale;
    let (moved, changed) = keep_inside(set, origin, size.0, size.1, margin);
    if changed {
        eprintln!(
            "warning: frame {}: the text `{source}` would cross the image border; moved inside",
            target.frame
        );
    }
    moved
}

/// A caption at a fixed position of the image.
fn draw_caption(
    pixmap: &mut impl TextCanvas,
    text: &SceneText,
    position: ImagePosition,
    target: &TextTarget,
) -> Result<(), TextError> {
    let set = set(text, target)?;
    let size = Vec2::new(set.width, set.ascent + set.descent);
    let image = UVec2::from(pixmap.size()).as_vec2();
    let corner = position.corner(size, image, BORDER_MARGIN * target.scale);
    let origin = inside(pixmap.size(), &set, corner + Vec2::new(0.0, set.ascent), &text.source, target);
    if target.legible_on.is_some() {
        // A figure's caption may lie over its lines (a grid at the foot): a
        // backing of the background colour keeps it legible, as on a slide.
        let pad = CAPTION_PAD_EM * text.size * target.scale;
        let backing = TextBox::of(&set, origin);
        let (width, height) = (backing.right - backing.left, backing.bottom - backing.top);
        pixmap.rect(
            Vec2::new(backing.left - pad, backing.top - pad),
            Vec2::new(width, height) + 2.0 * pad,
            target.halo_color,
        );
    }
    pixmap.text(&set, origin, color(text, target), 1.0, &text.source)
}

/// A step caption: centred at the bottom of the frame, so the sheet, GIF and frames all carry it.
///
/// Its own function so writers that build frames themselves can draw one too.
pub fn draw_step_caption(
    pixmap: &mut Pixmap,
    text: &SceneText,
    target: &TextTarget,
) -> Result<(), TextError> {
    draw_caption(pixmap, text, ImagePosition::Bottom, target)
}

/// Swatch side and gap, in ems of the legend's text.
const SWATCH_EM: f32 = 0.8;
const ROW_GAP_EM: f32 = 0.35;

fn draw_legend(pixmap: &mut impl TextCanvas, legend: &Legend, target: &TextTarget) -> Result<(), TextError> {
    let Some((_, first)) = legend.entries.first() else { return Ok(()) };
    let em = first.size * target.scale;
    let sets = legend.entries.iter().map(|(_, text)| set(text, target)).collect::<Result<Vec<_>, _>>()?;
    let swatch = SWATCH_EM * em;
    let row_height = sets.iter().map(|s| s.ascent + s.descent).fold(swatch, f32::max);
    let gap = ROW_GAP_EM * em;
    let text_left = swatch + gap;
    let width = text_left + sets.iter().map(|s| s.width).fold(0.0, f32::max);
    let rows = sets.len() as f32;
    let height = rows * row_height + (rows - 1.0) * gap;
    let image = UVec2::from(pixmap.size()).as_vec2();
    let corner = legend.position.corner(Vec2::new(width, height), image, BORDER_MARGIN * target.scale);
    for (row, ((swatch_color, text), set)) in legend.entries.iter().zip(&sets).enumerate() {
        let top = corner.y + row as f32 * (row_height + gap);
        let middle = top + row_height / 2.0;
        pixmap.rect(Vec2::new(corner.x, middle - swatch / 2.0), Vec2::splat(swatch), *swatch_color);
        let origin = Vec2::new(corner.x + text_left, middle + (set.ascent - set.descent) / 2.0);
        pixmap.text(set, origin, color(text, target), 1.0, &text.source)?;
    }
    Ok(())
}

fn fill_rect(pixmap: &mut Pixmap, top_left: Vec2, size: Vec2, color: LinearRgba) {
    let Some(rect) = Rect::from_xywh(top_left.x, top_left.y, size.x, size.y) else { return };
    let mut paint = Paint { anti_alias: true, ..Paint::default() };
    let srgb = |c: f32| crate::color::linear_to_srgb8(c);
    let alpha = (color.alpha.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    paint.set_color_rgba8(srgb(color.rgb.x), srgb(color.rgb.y), srgb(color.rgb.z), alpha);
    pixmap.fill_rect(rect, &paint, Transform::identity(), None);
}

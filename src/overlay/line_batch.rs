//! Collects projected segments into a visible and a hidden path, then strokes each once.
//!
//! Stroking all of a drawing's segments as one path makes overlaps (two edges
//! meeting at a vertex, a polyline's joints) a union: anti-aliased coverage is
//! not blended twice, so joints are not darker than the lines.

use glam::Vec3;
use tiny_skia::{LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, StrokeDash, Transform};

use super::error::OverlayError;
use super::occlusion::Occlusion;
use super::pattern::LinePattern;
use super::style::{HiddenLines, LineStyle};
use crate::raster::DepthBuffer;

/// Length of the pieces a segment is cut into for the depth test, in pixels.
/// Visibility changes are located to within this.
pub(crate) const PIECE_LENGTH: f32 = 1.0;

/// At most this many pieces per segment (the guard band already bounds a
/// segment to a few viewports; this bounds the work for absurd image sizes).
const MAX_PIECES: f32 = 1_048_576.0;

/// Dash length of hidden lines, in line widths, and its floor in pixels.
pub(crate) const DASH_ON_WIDTHS: f32 = 4.0;
pub(crate) const DASH_ON_MIN: f32 = 3.0;
/// Gap between dashes, in line widths, and its floor in pixels.
pub(crate) const DASH_OFF_WIDTHS: f32 = 3.0;
pub(crate) const DASH_OFF_MIN: f32 = 2.0;

/// Segments waiting to be stroked, sorted into visible and hidden.
pub(crate) struct LineBatch<'a> {
    occlusion: Option<Occlusion<'a>>,
    keep_hidden: bool,
    visible: PathBuilder,
    hidden: PathBuilder,
    /// How the visible path is stroked.
    pattern: LinePattern,
    /// Where each path's current contour ends, when runs are joined into contours.
    ends: Option<[Option<(f32, f32)>; 2]>,
}

impl<'a> LineBatch<'a> {
    /// A batch for `pixmap`, testing against `depth` as `hidden` asks.
    pub(crate) fn new(
        pixmap: &Pixmap,
        depth: Option<&'a DepthBuffer>,
        hidden: HiddenLines,
    ) -> Result<Self, OverlayError> {
        let occlusion = match (hidden, depth) {
            (HiddenLines::Shown, _) => None,
            (HiddenLines::Removed, None) => return Err(OverlayError::DepthRequired { mode: "removed" }),
            (HiddenLines::Dashed, None) => return Err(OverlayError::DepthRequired { mode: "dashed" }),
            (_, Some(depth)) => Some(Occlusion::new(checked_depth(pixmap, depth)?)),
        };
        Ok(Self {
            occlusion,
            keep_hidden: hidden == HiddenLines::Dashed,
            visible: PathBuilder::new(),
            hidden: PathBuilder::new(),
            pattern: LinePattern::Solid,
            ends: None,
        })
    }

    /// Strokes the visible runs with `pattern`. A patterned batch joins runs that
    /// meet end to start into one contour, so dashes flow along a polyline or an
    /// arc cut into many short segments instead of restarting at each one.
    /// (Solid batches keep one contour per run, as they always have.)
    pub(crate) fn with_pattern(mut self, pattern: LinePattern) -> Self {
        self.pattern = pattern;
        if pattern != LinePattern::Solid {
            self.ends = Some([None, None]);
        }
        self
    }

    /// Whether a screen point `(x, y, ndc_depth)` is in front of the surface (always, without a depth test).
    pub(crate) fn is_visible(&self, point: Vec3) -> bool {
        self.occlusion.is_none_or(|o| o.is_visible(point.x, point.y, point.z))
    }

    /// Adds the screen segment `a`–`b` (`x, y` pixels, `z` NDC depth), cut where its visibility changes.
    pub(crate) fn add(&mut self, a: Vec3, b: Vec3) {
        let Some(occlusion) = self.occlusion else {
            self.emit(a, b, true);
            return;
        };
        // NDC depth is affine along a projected line, so lerping it in screen space is exact.
        let pieces = ((b - a).truncate().length() / PIECE_LENGTH).ceil().clamp(1.0, MAX_PIECES) as u32;
        let (mut run_start, mut run_visible) = (a, None);
        for i in 0..pieces {
            let middle = a.lerp(b, (i as f32 + 0.5) / pieces as f32);
            let visible = occlusion.is_visible(middle.x, middle.y, middle.z);
            match run_visible {
                Some(previous) if previous != visible => {
                    let cut = a.lerp(b, i as f32 / pieces as f32);
                    self.emit(run_start, cut, previous);
                    (run_start, run_visible) = (cut, Some(visible));
                }
                Some(_) => {}
                None => run_visible = Some(visible),
            }
        }
        self.emit(run_start, b, run_visible.unwrap_or(true));
    }

    /// Adds one run of constant visibility to its path (hidden runs only when dashed).
    fn emit(&mut self, from: Vec3, to: Vec3, visible: bool) {
        let (path, which) = match (visible, self.keep_hidden) {
            (true, _) => (&mut self.visible, 0),
            (false, true) => (&mut self.hidden, 1),
            (false, false) => return,
        };
        match &mut self.ends {
            Some(ends) => {
                if ends[which] != Some((from.x, from.y)) {
                    path.move_to(from.x, from.y);
                }
                path.line_to(to.x, to.y);
                ends[which] = Some((to.x, to.y));
            }
            None => {
                path.move_to(from.x, from.y);
                path.line_to(to.x, to.y);
            }
        }
    }

    /// Strokes the visible path solid and the hidden path dashed.
    pub(crate) fn stroke(self, pixmap: &mut Pixmap, style: &LineStyle) {
        let mut paint = Paint { anti_alias: true, ..Paint::default() };
        paint.set_color(style.skia_color());
        let solid = Stroke {
            width: style.width,
            line_cap: LineCap::Round,
            line_join: LineJoin::Round,
            ..Stroke::default()
        };
        let visible = match self.pattern.dash(style.width) {
            Some((dash, line_cap)) => Stroke { dash: Some(dash), line_cap, ..solid.clone() },
            None => solid.clone(),
        };
        if let Some(path) = self.visible.finish() {
            pixmap.stroke_path(&path, &paint, &visible, Transform::identity(), None);
        }
        let dash = StrokeDash::new(
            vec![
                (DASH_ON_WIDTHS * style.width).max(DASH_ON_MIN),
                (DASH_OFF_WIDTHS * style.width).max(DASH_OFF_MIN),
            ],
            0.0,
        );
        // Butt caps keep the gaps as long as asked.
        let dashed = Stroke { line_cap: LineCap::Butt, dash, ..solid };
        if let Some(path) = self.hidden.finish() {
            pixmap.stroke_path(&path, &paint, &dashed, Transform::identity(), None);
        }
    }
}

/// The depth buffer, if its size matches the pixmap and its vector is complete.
fn checked_depth<'a>(pixmap: &Pixmap, depth: &'a DepthBuffer) -> Result<&'a DepthBuffer, OverlayError> {
    let (width, height) = (pixmap.width(), pixmap.height());
    if (depth.width, depth.height) != (width, height) {
        return Err(OverlayError::DepthSizeMismatch {
            depth_width: depth.width,
            depth_height: depth.height,
            width,
            height,
        });
    }
    let expected = width as usize * height as usize;
    if depth.depth.len() != expected {
        return Err(OverlayError::DepthLength { len: depth.depth.len(), expected, width, height });
    }
    Ok(depth)
}

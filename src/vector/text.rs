//! Text in a vector figure: the scene's labels, captions, legend and step
//! caption, placed exactly as the PNG places them ([`draw_texts_on`] is the
//! PNG's own placement), each recorded both as its placed glyphs (face, glyph,
//! size, pen position) and as their outlines.
//!
//! The PDF shows the glyphs as real text in an embedded subset of the very
//! face the PNG uses ([`super::pdf_font`]). The SVG draws the outlines: its
//! `<text>` would be set by whatever fonts the viewer has, and the figure's
//! formulas are placed glyph by glyph from the OpenType MATH table, so
//! outlines are the only way an SVG looks the same on every machine. The
//! source text stays in both files for search and screen readers
//! ([`Shape::Text`]). A label whose point a face covers is removed, dimmed or
//! shown as its `hidden` says, tested against the faces exactly.

use ab_glyph::{Font, GlyphId, OutlineCurve};
use glam::{DVec2, Mat4, Vec2, Vec3};

use super::figure::{Contour, FontGlyph, Paint, Segment, Shape};
use super::lines::Occluders;
use crate::color::LinearRgba;
use crate::scene::texts::{SceneTexts, TextCanvas, TextTarget, draw_texts_on};
use crate::text::{TextError, TextLayout, fonts};

/// A figure's text being recorded as shapes.
struct Recorder<'a, 'o> {
    size: (u32, u32),
    occluders: Occluders<'o>,
    halo: Option<(Paint, f64)>,
    shapes: &'a mut Vec<Shape>,
}

/// The shapes of every text of `texts` at frame `target.frame` (as [`crate::scene::texts::draw_texts`]).
pub(crate) fn texts(
    texts: &SceneTexts,
    world: &[Mat4],
    view_projection: Mat4,
    target: &TextTarget,
    size: (u32, u32),
    occluders: Occluders,
    out: &mut Vec<Shape>,
) -> Result<(), TextError> {
    let mut recorder = Recorder { size, occluders, halo: None, shapes: out };
    draw_texts_on(&mut recorder, texts, world, view_projection, target)
}

impl TextCanvas for Recorder<'_, '_> {
    fn size(&self) -> (u32, u32) {
        self.size
    }

    fn covers(&self, point: Vec3, _target: &TextTarget) -> bool {
        !self.occluders.is_visible(point.as_dvec3())
    }

    fn halo(
        &mut self,
        _set: &TextLayout,
        origin: Vec2,
        color: LinearRgba,
        radius: f32,
    ) -> Result<(), TextError> {
        if origin.is_finite() && radius.is_finite() && radius > 0.0 {
            self.halo = Some((Paint::from_linear(color), f64::from(radius)));
        }
        Ok(())
    }

    fn text(
        &mut self,
        set: &TextLayout,
        origin: Vec2,
        color: LinearRgba,
        opacity: f32,
        source: &str,
    ) -> Result<(), TextError> {
        let halo = self.halo.take();
        if !origin.is_finite() {
            return Ok(());
        }
        let outlines = outlines(set, origin)?;
        if outlines.is_empty() {
            return Ok(());
        }
        let paint = Paint::from_linear(LinearRgba { alpha: color.alpha * opacity.clamp(0.0, 1.0), ..color });
        let glyphs = font_glyphs(set, origin);
        let rules = rules(set, origin).into_iter().map(Vec::from).collect();
        self.shapes.push(Shape::Text { source: source.to_string(), paint, halo, outlines, glyphs, rules });
        Ok(())
    }

    fn rect(&mut self, top_left: Vec2, size: Vec2, color: LinearRgba) {
        let (a, s) = (top_left.as_dvec2(), size.as_dvec2());
        let corners = vec![a, a + DVec2::new(s.x, 0.0), a + s, a + DVec2::new(0.0, s.y)];
        self.shapes.push(Shape::Fill { paint: Paint::from_linear(color), contours: vec![corners] });
    }
}

/// Twice the signed area of a contour's corner polygon (its curves' end points).
fn signed_area(contour: &Contour) -> f64 {
    let mut points = vec![contour.start];
    points.extend(contour.segments.iter().map(|s| match *s {
        Segment::Line(p) | Segment::Quad(_, p) | Segment::Cubic(_, _, p) => p,
    }));
    (0..points.len()).map(|i| points[i].perp_dot(points[(i + 1) % points.len()])).sum()
}

/// The glyphs' and rules' outlines of `set` with its baseline starting at `origin`, in pixels.
fn outlines(set: &TextLayout, origin: Vec2) -> Result<Vec<Contour>, TextError> {
    let fonts = fonts()?;
    let rule_corners = rules(set, origin);
    let origin = origin.as_dvec2();
    let mut contours = Vec::new();
    for placed in &set.glyphs {
        let face = &fonts.get(placed.face).outlines;
        let Some(outline) = face.outline(GlyphId(placed.glyph)) else { continue };
        let units_per_em = f64::from(face.units_per_em().unwrap_or(1000.0));
        let scale = f64::from(placed.size) / units_per_em;
        let pen = origin + DVec2::new(f64::from(placed.x), -f64::from(placed.y));
        // Font units are y up; the figure's pixels y down.
        let at = |p: ab_glyph::Point| pen + DVec2::new(f64::from(p.x), -f64::from(p.y)) * scale;
        glyph_contours(&outline.curves, at, &mut contours);
    }
    // A rule runs the way the glyphs' outer contours do, so the non-zero fill
    // unites a rule with a glyph it touches instead of cutting a hole.
    let clockwise = contours
        .iter()
        .map(|c| (signed_area(c).abs(), signed_area(c) > 0.0))
        .max_by(|a, b| a.0.total_cmp(&b.0));
    let positive = clockwise.is_none_or(|(_, positive)| positive);
    for [start, a, b, c] in rule_corners {
        let corners = if positive { [a, b, c] } else { [c, b, a] };
        let segments = corners.iter().map(|&p| Segment::Line(p)).collect();
        contours.push(Contour { start, segments });
    }
    Ok(contours)
}

/// The rules of `set` with its baseline starting at `origin`, in pixels: each
/// rectangle's corners from its top left, clockwise on the screen.
fn rules(set: &TextLayout, origin: Vec2) -> Vec<[DVec2; 4]> {
    let origin = origin.as_dvec2();
    set.rules
        .iter()
        .map(|rule| {
            let (x0, x1) = (origin.x + f64::from(rule.x), origin.x + f64::from(rule.x + rule.width));
            let (y0, y1) = (origin.y - f64::from(rule.y + rule.height), origin.y - f64::from(rule.y));
            [DVec2::new(x0, y0), DVec2::new(x1, y0), DVec2::new(x1, y1), DVec2::new(x0, y1)]
        })
        .collect()
}

/// The glyphs of `set` with its baseline starting at `origin`, as font text.
pub(crate) fn font_glyphs(set: &TextLayout, origin: Vec2) -> Vec<FontGlyph> {
    let origin = origin.as_dvec2();
    set.glyphs
        .iter()
        .map(|placed| FontGlyph {
            face: placed.face,
            glyph: placed.glyph,
            size: f64::from(placed.size),
            // Layout y is up, the figure's pixels y down.
            origin: origin + DVec2::new(f64::from(placed.x), -f64::from(placed.y)),
        })
        .collect()
}

/// Appends a glyph's closed contours: a new one wherever a curve does not start where the last ended.
fn glyph_contours(curves: &[OutlineCurve], at: impl Fn(ab_glyph::Point) -> DVec2, out: &mut Vec<Contour>) {
    let mut current: Option<Contour> = None;
    let mut end = DVec2::NAN;
    for curve in curves {
        let (start, segment) = match *curve {
            OutlineCurve::Line(a, b) => (at(a), Segment::Line(at(b))),
            OutlineCurve::Quad(a, c, b) => (at(a), Segment::Quad(at(c), at(b))),
            OutlineCurve::Cubic(a, c1, c2, b) => (at(a), Segment::Cubic(at(c1), at(c2), at(b))),
        };
        if start != end {
            out.extend(current.take());
            current = Some(Contour { start, segments: Vec::new() });
        }
        end = match segment {
            Segment::Line(p) | Segment::Quad(_, p) | Segment::Cubic(_, _, p) => p,
        };
        if let Some(contour) = current.as_mut() {
            contour.segments.push(segment);
        }
    }
    out.extend(current);
}

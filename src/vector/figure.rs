//! What a vector figure is made of: filled regions and stroked polylines in
//! pixel coordinates (x right, y down, the image's top-left corner at 0, 0),
//! painted in order. The writers ([`super::svg`], [`super::pdf`]) only format this.

use glam::DVec2;

use crate::color::{LinearRgba, linear_to_srgb8};
use crate::text::FaceId;

/// An sRGB color with opacity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Paint {
    /// sRGB-encoded red, green, blue.
    pub rgb: [u8; 3],
    /// Opacity, 0 transparent to 255 opaque.
    pub alpha: u8,
}

impl Paint {
    /// A linear color with straight alpha, encoded with gimbal's one sRGB transfer function.
    pub fn from_linear(color: LinearRgba) -> Self {
        let alpha = (color.alpha.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
        Self { rgb: color.rgb.to_array().map(linear_to_srgb8), alpha }
    }
}

/// One thing drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A region: closed contours, filled with the non-zero rule (holes run the
    /// other way round from their outline).
    Fill {
        /// Color and opacity.
        paint: Paint,
        /// Closed contours (the last corner joins the first).
        contours: Vec<Vec<DVec2>>,
    },
    /// Opaque regions that tile the visible surfaces, drawn inside a clip to
    /// their union, `outline`. First every region's band (a pixel wide along
    /// the edges it shares with other regions, reaching past the outline
    /// along the rest) is filled in its color, then the regions are filled
    /// over them: each fill's anti-aliased edge blends over a neighbour's
    /// color rather than the background, so two fills that meet leave no
    /// hairline seam, and the content is opaque over every pixel the outline
    /// crosses. The clip then sets the coverage there: the silhouette is
    /// anti-aliased once, as one path, whatever number of regions meet at it
    /// (without the clip, two fills each covering part of an edge pixel let
    /// the background through: conflation).
    Surfaces {
        /// Each region's paint (opaque), contours and band.
        regions: Vec<Region>,
        /// The union of the regions: closed contours, non-zero rule; nothing outside it shows.
        outline: Vec<Vec<DVec2>>,
    },
    /// Open polylines stroked with round joins, solid or dashed (the dash
    /// pattern restarts at each polyline, as the PNG's strokes restart at each contour).
    Stroke {
        /// Color and opacity.
        paint: Paint,
        /// Line width in pixels.
        width: f64,
        /// `[on, off]` dash lengths in pixels; `None` for a solid line. A zero
        /// `on` with round caps draws dots one width across.
        dash: Option<[f64; 2]>,
        /// The ends of the line and of each dash.
        cap: Cap,
        /// Each at least two points.
        polylines: Vec<Vec<DVec2>>,
    },
    /// Shapes composited as one layer at an opacity: drawn opaque into the
    /// layer, then the layer blended over the figure once by the viewer (in
    /// sRGB). [`super::draw_scene`] does not make these: it draws a translucent
    /// surface as opaque pieces of the PNG's linear-light blend instead.
    Layer {
        /// The layer's opacity, 0 transparent to 255 opaque.
        alpha: u8,
        /// What the layer holds.
        shapes: Vec<Shape>,
    },
    /// A piece of set text: glyph outlines and rules as filled curves, so it
    /// looks the same on every machine, with its source text kept for
    /// accessibility and search (an SVG `aria-label` and `<title>`, a PDF
    /// `/ActualText`). The same glyphs as font text (`glyphs`)
    /// and rules (`rules`) are what a writer uses that can embed
    /// the font (the PDF); `outlines` is their union as curves, for one that cannot.
    Text {
        /// The text as the scene wrote it (`$p'$`).
        source: String,
        /// Ink color and opacity.
        paint: Paint,
        /// A rim in this color, this many pixels wide on each side, drawn under the ink.
        halo: Option<(Paint, f64)>,
        /// The glyphs' and rules' closed outlines, filled with the non-zero rule.
        outlines: Vec<Contour>,
        /// The glyphs, in the order the layout placed them.
        glyphs: Vec<FontGlyph>,
        /// The rules (fraction bars, radical rules): closed corner polygons, non-zero rule.
        rules: Vec<Vec<DVec2>>,
    },
}

/// One glyph of a [`Shape::Text`] as font text: the very glyph of the very
/// face the PNG draws, its size and its pen position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FontGlyph {
    /// The face it comes from.
    pub face: FaceId,
    /// Glyph index in that face.
    pub glyph: u16,
    /// Size in pixels per em.
    pub size: f64,
    /// Pen position on the baseline, in pixels (y down).
    pub origin: DVec2,
}

/// How a stroke's ends are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cap {
    /// A half disc past each end.
    Round,
    /// Cut square at the end.
    Butt,
}

/// One piece of a [`Contour`], from where the previous piece ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Segment {
    /// A straight line to the point.
    Line(DVec2),
    /// A quadratic Bézier curve: control point, end.
    Quad(DVec2, DVec2),
    /// A cubic Bézier curve: two control points, end.
    Cubic(DVec2, DVec2, DVec2),
}

/// A closed outline of lines and curves (a glyph's contour).
#[derive(Debug, Clone, PartialEq)]
pub struct Contour {
    /// Where it starts (and ends).
    pub start: DVec2,
    /// The pieces in order.
    pub segments: Vec<Segment>,
}

/// One region of [`Shape::Surfaces`].
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// Color (opaque).
    pub paint: Paint,
    /// Closed contours, filled with the non-zero rule.
    pub contours: Vec<Vec<DVec2>>,
    /// The band along its edges (closed contours, non-zero rule), drawn under
    /// all the fills: a pixel wide where it meets another region, reaching
    /// past the outline elsewhere (the clip cuts it back).
    pub seams: Vec<Vec<DVec2>>,
}

/// A whole figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Width in pixels (CSS pixels in SVG, points in PDF).
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The page's color under everything; `None` for a transparent figure.
    pub background: Option<Paint>,
    /// Drawn first to last.
    pub shapes: Vec<Shape>,
}

impl Figure {
    /// How many filled regions the figure has (a cube seen from a corner: three),
    /// counting each region of [`Shape::Surfaces`] and each [`Shape::Fill`].
    pub fn fill_count(&self) -> usize {
        fills_in(&self.shapes)
    }
}

/// The filled regions among `shapes`, layers included.
fn fills_in(shapes: &[Shape]) -> usize {
    shapes
        .iter()
        .map(|s| match s {
            Shape::Fill { .. } => 1,
            Shape::Surfaces { regions, .. } => regions.len(),
            Shape::Stroke { .. } | Shape::Text { .. } => 0,
            Shape::Layer { shapes, .. } => fills_in(shapes),
        })
        .sum()
}

/// Builds a stroke's polylines from runs, joining a run to the previous one when it starts where that ended.
#[derive(Debug, Default)]
pub(crate) struct PolylineBuilder {
    polylines: Vec<Vec<DVec2>>,
}

impl PolylineBuilder {
    /// Adds the segment `a`–`b`.
    pub(crate) fn add(&mut self, a: DVec2, b: DVec2) {
        if a == b {
            return;
        }
        match self.polylines.last_mut() {
            Some(line) if line.last() == Some(&a) => line.push(b),
            _ => self.polylines.push(vec![a, b]),
        }
    }

    /// The polylines gathered.
    pub(crate) fn finish(self) -> Vec<Vec<DVec2>> {
        self.polylines
    }
}

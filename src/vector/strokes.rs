//! Lines of a figure as strokes: wireframe edges and the scene overlays
//! (axes, arrows, grids, paths), each segment projected and near-clipped as
//! the raster overlays do ([`Projector`]), then split into visible and hidden
//! runs against the faces ([`Occluders`]).
//!
//! Styles follow the PNG overlays: visible runs solid with round caps and
//! joins, hidden runs dashed (4 widths on, 3 off, at least 3 and 2 px) with
//! butt caps, or dropped; arrowheads are filled triangles drawn when their tip
//! is visible (always, when hidden parts are dashed).

use glam::{DVec2, DVec3, Mat4, Vec3, Vec4};

use super::figure::{Cap, Paint, PolylineBuilder, Shape};
use super::lines::Occluders;
use crate::mesh::Mesh;
use crate::overlay::edges::{feature_edges, unique_edges};
use crate::overlay::line_batch::{DASH_OFF_MIN, DASH_OFF_WIDTHS, DASH_ON_MIN, DASH_ON_WIDTHS};
use crate::overlay::pattern::{
    DASH_OFF_WIDTHS as GAP_WIDTHS, DASH_ON_WIDTHS as DASH_WIDTHS, DOT_PERIOD_WIDTHS,
};
use crate::overlay::point::RING_SHARE;
use crate::overlay::primitives::{
    HEAD_HALF_WIDTH_RATIO, HEAD_LENGTH_MAX_SHARE, HEAD_LENGTH_MIN, HEAD_LENGTH_WIDTHS,
};
use crate::overlay::{Arc, ArcHeads, Dot, LinePattern, arc_screen_length, trim_for_head};
use crate::overlay::{EdgeSelection, HiddenLines, LineStyle, OverlayError, Projector, WireframeStyle};
use crate::scene::figure::FigureShape;
use crate::scene::overlays::OverlayShape;
use crate::transform::trig;

/// Screen point with NDC depth, widened to f64.
fn widen(p: Vec3) -> DVec3 {
    p.as_dvec3()
}

/// Visible and hidden runs of one style, gathered before they become shapes.
pub(crate) struct StrokeSet<'a> {
    occluders: Occluders<'a>,
    style: LineStyle,
    pattern: LinePattern,
    visible: PolylineBuilder,
    hidden: PolylineBuilder,
}

impl<'a> StrokeSet<'a> {
    /// An empty set in `style`, after checking the style.
    pub(crate) fn new(occluders: Occluders<'a>, style: LineStyle) -> Result<Self, OverlayError> {
        style.validate()?;
        Ok(Self {
            occluders,
            style,
            pattern: LinePattern::Solid,
            visible: PolylineBuilder::default(),
            hidden: PolylineBuilder::default(),
        })
    }

    /// Strokes the visible runs in `pattern` (hidden ones keep their own dashes).
    pub(crate) fn with_pattern(mut self, pattern: LinePattern) -> Self {
        self.pattern = pattern;
        self
    }

    /// Adds a projected segment, split by visibility unless hidden lines are shown.
    pub(crate) fn add(&mut self, a: Vec3, b: Vec3) {
        let (a, b) = (widen(a), widen(b));
        if self.style.hidden == HiddenLines::Shown {
            self.visible.add(a.truncate(), b.truncate());
            return;
        }
        let keep_hidden = self.style.hidden == HiddenLines::Dashed;
        let (visible, hidden) = (&mut self.visible, &mut self.hidden);
        self.occluders.split(a, b, |from, to, shown| match (shown, keep_hidden) {
            (true, _) => visible.add(from, to),
            (false, true) => hidden.add(from, to),
            (false, false) => {}
        });
    }

    /// Whether a projected point is drawn in this style (arrow tips).
    fn shows(&self, p: Vec3) -> bool {
        self.style.hidden != HiddenLines::Removed || self.occluders.is_visible(widen(p))
    }

    /// The solid and the dashed stroke, when they have any line.
    pub(crate) fn finish(self, out: &mut Vec<Shape>) {
        let paint = Paint::from_linear(self.style.color);
        let width = f64::from(self.style.width);
        let visible = self.visible.finish();
        if !visible.is_empty() {
            let w = self.style.width;
            let (dash, cap) = match self.pattern {
                LinePattern::Solid => (None, Cap::Round),
                LinePattern::Dashed => (Some([DASH_WIDTHS * w, GAP_WIDTHS * w]), Cap::Butt),
                // A zero-length dash with a round cap is a dot as wide as the line.
                LinePattern::Dotted => (Some([0.0, DOT_PERIOD_WIDTHS * w]), Cap::Round),
            };
            let dash = dash.map(|d| d.map(f64::from));
            out.push(Shape::Stroke { paint, width, dash, cap, polylines: visible });
        }
        let dashed = self.hidden.finish();
        if !dashed.is_empty() {
            let on = f64::from((DASH_ON_WIDTHS * self.style.width).max(DASH_ON_MIN));
            let off = f64::from((DASH_OFF_WIDTHS * self.style.width).max(DASH_OFF_MIN));
            out.push(Shape::Stroke {
                paint,
                width,
                dash: Some([on, off]),
                cap: Cap::Butt,
                polylines: dashed,
            });
        }
    }
}

/// The strokes of a mesh's wireframe (`model_view_projection` takes object space to clip).
pub(crate) fn wireframe(
    occluders: Occluders,
    mesh: &Mesh,
    projector: &Projector,
    style: &WireframeStyle,
    pattern: LinePattern,
    out: &mut Vec<Shape>,
) -> Result<(), OverlayError> {
    let mut set = StrokeSet::new(occluders, style.line)?.with_pattern(pattern);
    let clip: Vec<Vec4> = mesh.positions().iter().map(|&p| projector.to_clip(p)).collect();
    let edges = match style.edges {
        EdgeSelection::All => unique_edges(mesh),
        EdgeSelection::Feature { crease_angle } => {
            if !(0.0..=std::f32::consts::PI).contains(&crease_angle) {
                return Err(OverlayError::BadCreaseAngle { angle: crease_angle });
            }
            feature_edges(mesh, &clip, trig::cos(crease_angle))
        }
    };
    for [a, b] in edges {
        if let Some((start, end)) = projector.project_clip_segment(clip[a as usize], clip[b as usize]) {
            set.add(start, end);
        }
    }
    set.finish(out);
    Ok(())
}

/// The shapes of one scene overlay placed by `model` (object → world); `view_projection` is the camera's.
pub(crate) fn overlay(
    occluders: Occluders,
    shape: &OverlayShape,
    to_clip: Mat4,
    size: (u32, u32),
    out: &mut Vec<Shape>,
) -> Result<(), OverlayError> {
    let projector = Projector::new(to_clip, size.0, size.1)?;
    match shape {
        OverlayShape::Axes(axes) => {
            if !(axes.origin.is_finite() && axes.length.is_finite() && axes.length > 0.0) {
                let got = format!("origin {}, length {}", axes.origin, axes.length);
                return Err(OverlayError::BadPrimitive { what: "axes", expected: "finite, length > 0", got });
            }
            for (direction, color) in [Vec3::X, Vec3::Y, Vec3::Z].into_iter().zip(axes.colors) {
                let style = LineStyle { color, width: axes.width, hidden: axes.hidden };
                let tip = axes.origin + direction * axes.length;
                arrow(occluders, &projector, axes.origin, tip, style, out)?;
            }
        }
        OverlayShape::Arrow { from, to, style } => arrow(occluders, &projector, *from, *to, *style, out)?,
        OverlayShape::Grid { grid, style } => {
            grid.validate()?;
            let mut set = StrokeSet::new(occluders, *style)?;
            for (start, end) in grid.lines() {
                if let Some((a, b)) = projector.project_segment(start, end) {
                    set.add(a, b);
                }
            }
            set.finish(out);
        }
        OverlayShape::Path { points, style } => {
            let mut set = StrokeSet::new(occluders, *style)?;
            for pair in points.windows(2) {
                if let Some((a, b)) = projector.project_segment(pair[0], pair[1]) {
                    set.add(a, b);
                }
            }
            set.finish(out);
        }
    }
    Ok(())
}

/// An arrow as [`crate::overlay::draw_arrow`] draws it: the shaft up to the
/// head's base, then the head, a filled triangle in screen space.
fn arrow(
    occluders: Occluders,
    projector: &Projector,
    from: Vec3,
    to: Vec3,
    style: LineStyle,
    out: &mut Vec<Shape>,
) -> Result<(), OverlayError> {
    if !from.is_finite() || !to.is_finite() {
        let got = format!("{from} → {to}");
        return Err(OverlayError::BadPrimitive { what: "arrow", expected: "finite ends", got });
    }
    let mut set = StrokeSet::new(occluders, style)?;
    let Some((start, end)) = projector.project_segment(from, to) else { return Ok(()) };
    let tip = projector.project_point(to).filter(|&tip| tip == end);
    let shaft = (end - start).truncate();
    let head = match tip {
        Some(tip) if shaft.length() > 0.0 && set.shows(tip) => {
            let length = (HEAD_LENGTH_WIDTHS * style.width)
                .max(HEAD_LENGTH_MIN)
                .min(HEAD_LENGTH_MAX_SHARE * shaft.length());
            Some((tip, shaft / shaft.length(), length))
        }
        _ => None,
    };
    let shaft_end = match head {
        Some((_, _, length)) => start.lerp(end, 1.0 - length / shaft.length()),
        None => end,
    };
    set.add(start, shaft_end);
    set.finish(out);
    if let Some((tip, direction, length)) = head {
        let tip = tip.truncate().as_dvec2();
        let direction = direction.as_dvec2();
        let length = f64::from(length);
        let base = tip - direction * length;
        let side = direction.perp() * (length * f64::from(HEAD_HALF_WIDTH_RATIO));
        let contour: Vec<DVec2> = vec![tip, base + side, base - side];
        out.push(Shape::Fill { paint: Paint::from_linear(style.color), contours: vec![contour] });
    }
    Ok(())
}

/// The shapes of one figure line drawing (a dot, an arc, a plane's outline).
pub(crate) fn figure_shape(
    occluders: Occluders,
    shape: &FigureShape,
    to_clip: Mat4,
    size: (u32, u32),
    out: &mut Vec<Shape>,
) -> Result<(), OverlayError> {
    let projector = Projector::new(to_clip, size.0, size.1)?;
    match shape {
        FigureShape::Dot(dot) => self::dot(occluders, &projector, dot, out),
        FigureShape::Arc { arc, style, pattern } => {
            self::arc(occluders, &projector, arc, style, *pattern, out)
        }
        FigureShape::Path { points, style, pattern } => {
            polyline(occluders, &projector, points, style, *pattern, out)
        }
    }
}

/// An open polyline in `pattern`, as [`crate::overlay::draw_polyline_with`] draws it.
fn polyline(
    occluders: Occluders,
    projector: &Projector,
    points: &[Vec3],
    style: &LineStyle,
    pattern: LinePattern,
    out: &mut Vec<Shape>,
) -> Result<(), OverlayError> {
    if let Some(point) = points.iter().find(|p| !p.is_finite()) {
        let got = format!("{point}");
        return Err(OverlayError::BadPrimitive { what: "polyline point", expected: "finite", got });
    }
    let mut set = StrokeSet::new(occluders, *style)?.with_pattern(pattern);
    for pair in points.windows(2) {
        if let Some((a, b)) = projector.project_segment(pair[0], pair[1]) {
            set.add(a, b);
        }
    }
    set.finish(out);
    Ok(())
}

/// Corners of the polygon a dot's disc is drawn as: the chord's gap is
/// `r·(1 − cos(π/n))`, under 1/200 of a pixel for any dot up to 16 px across.
const DISC_CORNERS: usize = 64;

/// The circle of `radius` about `centre` as a closed polygon, counter-clockwise on screen.
fn circle(centre: DVec2, radius: f64) -> Vec<DVec2> {
    (0..DISC_CORNERS)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / DISC_CORNERS as f64;
            centre + DVec2::new(libm::cos(t), libm::sin(t)) * radius
        })
        .collect()
}

/// A dot as [`crate::overlay::draw_dot`] draws it: a disc when its centre is in
/// front of every face (or hidden dots are shown), a ring when hidden and dashed.
fn dot(
    occluders: Occluders,
    projector: &Projector,
    dot: &Dot,
    out: &mut Vec<Shape>,
) -> Result<(), OverlayError> {
    dot.style.validate()?;
    if !dot.position.is_finite() {
        let got = format!("{}", dot.position);
        return Err(OverlayError::BadPrimitive { what: "dot position", expected: "finite", got });
    }
    let Some(centre) = projector.project_point(dot.position) else { return Ok(()) };
    let visible = occluders.is_visible(widen(centre));
    let width = f64::from(dot.style.width);
    let (paint, middle) = (Paint::from_linear(dot.style.color), centre.truncate().as_dvec2());
    match (visible, dot.style.hidden) {
        (true, _) | (false, HiddenLines::Shown) => {
            out.push(Shape::Fill { paint, contours: vec![circle(middle, width * 0.5)] });
        }
        (false, HiddenLines::Dashed) => {
            let ring = width * f64::from(RING_SHARE);
            let mut line = circle(middle, width * 0.5 - ring * 0.5);
            line.push(line[0]);
            out.push(Shape::Stroke { paint, width: ring, dash: None, cap: Cap::Butt, polylines: vec![line] });
        }
        (false, HiddenLines::Removed) => {}
    }
    Ok(())
}

/// An angle arc as [`crate::overlay::draw_arc`] draws it: the polyline trimmed
/// for its heads, then each head filled when its tip shows.
fn arc(
    occluders: Occluders,
    projector: &Projector,
    arc: &Arc,
    style: &LineStyle,
    pattern: LinePattern,
    out: &mut Vec<Shape>,
) -> Result<(), OverlayError> {
    style.validate()?;
    let mut points = arc.points()?;
    let length = crate::overlay::primitives::head_length(style.width, arc_screen_length(projector, &points));
    let mut heads = Vec::new();
    if matches!(arc.heads, ArcHeads::End | ArcHeads::Both) {
        heads.extend(trim_for_head(projector, &mut points, length));
    }
    if arc.heads == ArcHeads::Both {
        points.reverse();
        heads.extend(trim_for_head(projector, &mut points, length));
        points.reverse();
    }
    polyline(occluders, projector, &points, style, pattern, out)?;
    for (tip, base) in heads {
        let show = style.hidden != HiddenLines::Removed || occluders.is_visible(widen(tip));
        let direction = (tip - base).truncate();
        if show && direction.length() > 0.0 {
            out.push(head(style, tip, direction / direction.length(), length));
        }
    }
    Ok(())
}

/// A filled arrowhead with its point at `tip`, pointing along the unit screen `direction`.
fn head(style: &LineStyle, tip: Vec3, direction: glam::Vec2, length: f32) -> Shape {
    let tip = tip.truncate().as_dvec2();
    let direction = direction.as_dvec2();
    let length = f64::from(length);
    let base = tip - direction * length;
    let side = direction.perp() * (length * f64::from(HEAD_HALF_WIDTH_RATIO));
    Shape::Fill {
        paint: Paint::from_linear(style.color),
        contours: vec![vec![tip, base + side, base - side]],
    }
}

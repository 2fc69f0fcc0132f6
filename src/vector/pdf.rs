//! PDF 1.4 output through the `pdf-writer` crate.
//!
//! `pdf-writer` writes the objects, the cross-reference table and the content
//! stream operators (with shortest round-trip numbers) and nothing else: no
//! dates, no producer, no ids, so the bytes depend only on the figure. One page
//! the figure's size in points (1 px = 1 pt); y is flipped once by the
//! page's first `cm` so the figure's top-left origin carries over. Opacity
//! goes through one extended graphics state per opacity used (`/ca`, `/CA`).
//!
//! Text is real text: each glyph the layout placed is shown (`BT`, `Tf`, `Tm`,
//! `TJ`) in an embedded subset of the face the PNG uses ([`super::pdf_font`]),
//! a run per baseline and size, each glyph at the layout's pen position; rules
//! (fraction bars, radical rules) are filled rectangles. A `/Span` with the
//! label's source as `/ActualText` holds each piece, so copying or extracting
//! it gives what the scene wrote. Translucent text is drawn opaque into a
//! group composited once at its opacity, as the PNG composites one coverage
//! mask, so where glyphs and rules touch they are not darkened twice.

use std::collections::BTreeSet;

use glam::DVec2;
use pdf_writer::types::{LineCapStyle, LineJoinStyle, TextRenderingMode};
use pdf_writer::{Content, Name, Pdf, Rect, Ref, Str, TextStr};

use super::figure::{Cap, Contour, Figure, FontGlyph, Paint, Region, Segment, Shape};
use super::pdf_font::PdfFonts;

/// A coordinate rounded to 1/100 point (as the SVG writer rounds), for short numbers.
fn coordinate(value: f64) -> f32 {
    ((value * 100.0).round() / 100.0) as f32
}

/// The name of the graphics state with opacity `alpha`.
fn state_name(alpha: u8) -> String {
    format!("A{alpha}")
}

fn set_fill(content: &mut Content, paint: Paint) {
    let [r, g, b] = paint.rgb.map(|c| f32::from(c) / 255.0);
    content.set_fill_rgb(r, g, b);
}

fn set_stroke(content: &mut Content, paint: Paint) {
    let [r, g, b] = paint.rgb.map(|c| f32::from(c) / 255.0);
    content.set_stroke_rgb(r, g, b);
}

/// Adds the subpath through `points`.
fn add_path(content: &mut Content, points: &[DVec2], closed: bool) {
    for (i, p) in points.iter().enumerate() {
        let (x, y) = (coordinate(p.x), coordinate(p.y));
        if i == 0 {
            content.move_to(x, y);
        } else {
            content.line_to(x, y);
        }
    }
    if closed {
        content.close_path();
    }
}

/// Adds curved closed contours (a text's outlines).
fn add_contours(content: &mut Content, contours: &[Contour]) {
    let c = |p: DVec2| (coordinate(p.x), coordinate(p.y));
    for contour in contours {
        let (x, y) = c(contour.start);
        content.move_to(x, y);
        let mut current = contour.start;
        for segment in &contour.segments {
            match *segment {
                Segment::Line(p) => {
                    let (x, y) = c(p);
                    content.line_to(x, y);
                    current = p;
                }
                // PDF has no quadratic curve: the same curve as a cubic, its
                // controls two thirds of the way from each end to the quadratic's.
                Segment::Quad(control, p) => {
                    let c1 = current + (control - current) * (2.0 / 3.0);
                    let c2 = p + (control - p) * (2.0 / 3.0);
                    let ((x1, y1), (x2, y2), (x3, y3)) = (c(c1), c(c2), c(p));
                    content.cubic_to(x1, y1, x2, y2, x3, y3);
                    current = p;
                }
                Segment::Cubic(c1, c2, p) => {
                    let ((x1, y1), (x2, y2), (x3, y3)) = (c(c1), c(c2), c(p));
                    content.cubic_to(x1, y1, x2, y2, x3, y3);
                    current = p;
                }
            }
        }
        content.close_path();
    }
}

/// The page's opacity states and layers, named as the content refers to them.
struct Resources<'f> {
    /// A layer's form XObject number, in the order [`draw_shape`] meets them.
    layers: Vec<Vec<u8>>,
    /// The embedded fonts text is shown in.
    fonts: &'f PdfFonts,
}

/// Sets the opacity state `alpha` (fill and stroke) when it is not opaque; whether it did.
fn push_alpha(content: &mut Content, alpha: u8) -> bool {
    if alpha == 255 {
        return false;
    }
    content.save_state();
    content.set_parameters(Name(state_name(alpha).as_bytes()));
    true
}

/// Draws one shape, inside its own opacity state when it is not opaque.
/// A layer's shapes go into a form XObject of their own (a transparency
/// group), drawn here at the layer's opacity.
fn draw_shape(content: &mut Content, shape: &Shape, resources: &mut Resources) {
    match shape {
        Shape::Surfaces { regions, outline } => draw_surfaces(content, regions, outline),
        Shape::Fill { paint, contours } => draw_fill(content, *paint, contours),
        Shape::Stroke { paint, width, dash, cap, polylines } => {
            draw_stroke(content, *paint, *width, *dash, *cap, polylines);
        }
        Shape::Layer { alpha, shapes } => draw_layer(content, *alpha, shapes, resources),
        Shape::Text { source, paint, halo, glyphs, rules, .. }
            if !glyphs.is_empty() && resources.fonts.shows_all(glyphs) =>
        {
            begin_span(content, source);
            let text = FontText { glyphs, rules, fonts: resources.fonts };
            if let Some((rim, width)) = halo {
                draw_grouped(content, resources, rim.alpha, |c| text.draw(c, rim.rgb, Some(*width)));
            }
            draw_grouped(content, resources, paint.alpha, |c| text.draw(c, paint.rgb, None));
            content.end_marked_content();
        }
        Shape::Text { source, paint, halo, outlines, .. } => {
            begin_span(content, source);
            if let Some((rim, width)) = halo {
                with_alpha(content, rim.alpha, |content| {
                    set_fill(content, *rim);
                    set_stroke(content, *rim);
                    content.set_line_width((2.0 * width) as f32);
                    content.set_line_join(LineJoinStyle::RoundJoin);
                    content.set_dash_pattern([], 0.0);
                    add_contours(content, outlines);
                    content.fill_nonzero_and_stroke();
                });
            }
            with_alpha(content, paint.alpha, |content| {
                set_fill(content, *paint);
                add_contours(content, outlines);
                content.fill_nonzero();
            });
            content.end_marked_content();
        }
    }
}

/// Runs `draw` with the fill and stroke opacity `alpha`, in its own graphics state when not opaque.
fn with_alpha(content: &mut Content, alpha: u8, draw: impl FnOnce(&mut Content)) {
    let pushed = push_alpha(content, alpha);
    draw(content);
    if pushed {
        content.restore_state();
    }
}

/// Opens the marked-content span whose `/ActualText` is a text's source, for copy and search.
fn begin_span(content: &mut Content, source: &str) {
    content.begin_marked_content_with_properties(Name(b"Span")).properties().actual_text(TextStr(source));
}

/// Closed polygons filled by the nonzero rule in `paint`.
fn draw_fill(content: &mut Content, paint: Paint, contours: &[Vec<DVec2>]) {
    with_alpha(content, paint.alpha, |content| {
        set_fill(content, paint);
        for contour in contours {
            add_path(content, contour, true);
        }
        content.fill_nonzero();
    });
}

/// Open polylines stroked `width` wide with round joins, `dash` and `cap`.
fn draw_stroke(
    content: &mut Content,
    paint: Paint,
    width: f64,
    dash: Option<[f64; 2]>,
    cap: Cap,
    polylines: &[Vec<DVec2>],
) {
    with_alpha(content, paint.alpha, |content| {
        set_stroke(content, paint);
        content.set_line_width(width as f32);
        content.set_line_join(LineJoinStyle::RoundJoin);
        content.set_line_cap(match cap {
            Cap::Round => LineCapStyle::RoundCap,
            Cap::Butt => LineCapStyle::ButtCap,
        });
        match dash {
            None => content.set_dash_pattern([], 0.0),
            Some([on, off]) => content.set_dash_pattern([on as f32, off as f32], 0.0),
        };
        for line in polylines {
            add_path(content, line, false);
        }
        content.stroke();
    });
}

/// `shapes` drawn into a form XObject, placed once at opacity `alpha`, so overlaps inside are not darkened twice.
fn draw_layer(content: &mut Content, alpha: u8, shapes: &[Shape], resources: &mut Resources) {
    let mut inner = Content::new();
    for shape in shapes {
        draw_shape(&mut inner, shape, resources);
    }
    let name = format!("L{}", resources.layers.len());
    resources.layers.push(inner.finish().to_vec());
    with_alpha(content, alpha, |content| {
        content.x_object(Name(name.as_bytes()));
    });
}

/// Draws what `draw` writes: directly when `alpha` is opaque, else opaque
/// into a transparency group (a form XObject, as a layer) composited at `alpha`.
fn draw_grouped(content: &mut Content, resources: &mut Resources, alpha: u8, draw: impl Fn(&mut Content)) {
    if alpha == 255 {
        draw(content);
        return;
    }
    let mut inner = Content::new();
    draw(&mut inner);
    let name = format!("L{}", resources.layers.len());
    resources.layers.push(inner.finish().to_vec());
    let pushed = push_alpha(content, alpha);
    content.x_object(Name(name.as_bytes()));
    if pushed {
        content.restore_state();
    }
}

/// One piece of text as font text and filled rules.
struct FontText<'t> {
    glyphs: &'t [FontGlyph],
    rules: &'t [Vec<DVec2>],
    fonts: &'t PdfFonts,
}

impl FontText<'_> {
    /// Draws the glyphs and rules in `rgb`, opaque; with `rim`, their outlines
    /// are also stroked this many pixels out on each side (a halo).
    fn draw(&self, content: &mut Content, rgb: [u8; 3], rim: Option<f64>) {
        content.save_state();
        set_fill(content, Paint { rgb, alpha: 255 });
        let mode = match rim {
            None => TextRenderingMode::Fill,
            Some(width) => {
                set_stroke(content, Paint { rgb, alpha: 255 });
                // Text is stroked with the line width in user space (pixels), as paths are.
                content.set_line_width((2.0 * width) as f32);
                content.set_line_join(LineJoinStyle::RoundJoin);
                content.set_dash_pattern([], 0.0);
                TextRenderingMode::FillStroke
            }
        };
        self.show_glyphs(content, mode);
        if !self.rules.is_empty() {
            for rule in self.rules {
                add_path(content, rule, true);
            }
            match rim {
                None => content.fill_nonzero(),
                Some(_) => content.fill_nonzero_and_stroke(),
            };
        }
        content.restore_state();
    }

    /// One text object: a run of glyphs per face, size and baseline, each run
    /// one `TJ` whose adjustments put every glyph at the layout's pen position.
    fn show_glyphs(&self, content: &mut Content, mode: TextRenderingMode) {
        if self.glyphs.is_empty() {
            return;
        }
        content.begin_text();
        content.set_text_rendering_mode(mode);
        for run in
            self.glyphs.chunk_by(|a, b| a.face == b.face && a.size == b.size && a.origin.y == b.origin.y)
        {
            self.show_run(content, run);
        }
        content.end_text();
    }

    /// One run (same face, size and baseline; `run` is not empty).
    fn show_run(&self, content: &mut Content, run: &[FontGlyph]) {
        let Some(font) = self.fonts.get(run[0].face) else { return };
        let size = run[0].size;
        let (x, y) = (coordinate(run[0].origin.x), coordinate(run[0].origin.y));
        content.set_font(Name(font.resource.as_bytes()), 1.0);
        // One em is `size` pixels; the page's y-down flip is undone so glyphs stand upright.
        content.set_text_matrix([size as f32, 0.0, 0.0, -size as f32, x, y]);
        let mut shown = content.show_positioned();
        let mut items = shown.items();
        // Where the viewer's pen is, in pixels, as it adds the widths and adjustments written.
        let mut pen = f64::from(x);
        let mut codes = Vec::new();
        for glyph in run {
            let Some(code) = font.code(glyph.glyph) else { continue };
            // A TJ number moves the pen back by thousandths of an em.
            let adjust = (((pen - glyph.origin.x) * 1000.0 / size) * 100.0).round() / 100.0;
            if adjust != 0.0 {
                if !codes.is_empty() {
                    items.show(Str(&codes));
                    codes.clear();
                }
                items.adjust(adjust as f32);
                pen -= adjust / 1000.0 * size;
            }
            codes.extend(code.to_be_bytes());
            pen += f64::from(font.width(code)) / 1000.0 * size;
        }
        if !codes.is_empty() {
            items.show(Str(&codes));
        }
    }
}

/// Every opacity a shape uses (layers and their contents included).
fn collect_alphas(shapes: &[Shape], out: &mut BTreeSet<u8>) {
    for shape in shapes {
        match shape {
            Shape::Fill { paint, .. } | Shape::Stroke { paint, .. } => {
                out.insert(paint.alpha);
            }
            Shape::Surfaces { .. } => {}
            Shape::Layer { alpha, shapes } => {
                out.insert(*alpha);
                collect_alphas(shapes, out);
            }
            Shape::Text { paint, halo, .. } => {
                out.insert(paint.alpha);
                out.extend(halo.map(|(rim, _)| rim.alpha));
            }
        }
    }
}

/// Opaque regions inside a clip to their outline: their bands, then their
/// fills (see [`Shape::Surfaces`]).
fn draw_surfaces(content: &mut Content, regions: &[Region], outline: &[Vec<DVec2>]) {
    content.save_state();
    for contour in outline {
        add_path(content, contour, true);
    }
    content.clip_nonzero();
    content.end_path();
    for region in regions.iter().filter(|r| !r.seams.is_empty()) {
        set_fill(content, region.paint);
        for contour in &region.seams {
            add_path(content, contour, true);
        }
        content.fill_nonzero();
    }
    for region in regions {
        set_fill(content, region.paint);
        for contour in &region.contours {
            add_path(content, contour, true);
        }
        content.fill_nonzero();
    }
    content.restore_state();
}

/// The figure as a one-page PDF document.
///
/// ```
/// use gimbal::vector::{Figure, Paint, pdf::to_pdf};
/// let figure = Figure { width: 20, height: 10, background: Some(Paint { rgb: [255; 3], alpha: 255 }), shapes: vec![] };
/// let bytes = to_pdf(&figure);
/// assert!(bytes.starts_with(b"%PDF-"));
/// assert_eq!(bytes, to_pdf(&figure)); // deterministic
/// ```
pub fn to_pdf(figure: &Figure) -> Vec<u8> {
    let (catalog_id, pages_id, page_id, content_id) = (Ref::new(1), Ref::new(2), Ref::new(3), Ref::new(4));
    let (width, height) = (figure.width as f32, figure.height as f32);
    let mut alphas = BTreeSet::new();
    collect_alphas(&figure.shapes, &mut alphas);
    alphas.extend(figure.background.map(|p| p.alpha));
    alphas.remove(&255);

    let fonts = PdfFonts::for_shapes(&figure.shapes);
    let mut content = Content::new();
    let mut resources = Resources { layers: Vec::new(), fonts: &fonts };
    // Pixel coordinates: origin top-left, y down.
    content.transform([1.0, 0.0, 0.0, -1.0, 0.0, height]);
    if let Some(background) = figure.background {
        let shape = Shape::Fill {
            paint: background,
            contours: vec![vec![
                DVec2::ZERO,
                DVec2::new(f64::from(width), 0.0),
                DVec2::new(f64::from(width), f64::from(height)),
                DVec2::new(0.0, f64::from(height)),
            ]],
        };
        draw_shape(&mut content, &shape, &mut resources);
    }
    for shape in &figure.shapes {
        draw_shape(&mut content, shape, &mut resources);
    }
    let content = content.finish();

    let mut pdf = Pdf::new();
    pdf.catalog(catalog_id).pages(pages_id);
    pdf.pages(pages_id).kids([page_id]).count(1);
    let mut page = pdf.page(page_id);
    page.media_box(Rect::new(0.0, 0.0, width, height));
    page.parent(pages_id);
    page.contents(content_id);
    let state_ids: Vec<(u8, Ref)> =
        alphas.iter().enumerate().map(|(i, &a)| (a, Ref::new(5 + i as i32))).collect();
    let first_layer = 5 + state_ids.len() as i32;
    let layer_ids: Vec<Ref> = (0..resources.layers.len()).map(|i| Ref::new(first_layer + i as i32)).collect();
    let first_font = first_layer + layer_ids.len() as i32;
    let font_ids: Vec<(String, Ref)> =
        fonts.numbered(first_font).into_iter().map(|(font, id)| (font.resource.clone(), id)).collect();
    {
        let mut page_resources = page.resources();
        let mut states = page_resources.ext_g_states();
        for (alpha, id) in &state_ids {
            states.pair(Name(state_name(*alpha).as_bytes()), *id);
        }
        drop(states);
        add_fonts(&mut page_resources, &font_ids);
        if !layer_ids.is_empty() {
            let mut objects = page_resources.x_objects();
            for (i, id) in layer_ids.iter().enumerate() {
                objects.pair(Name(format!("L{i}").as_bytes()), *id);
            }
        }
    }
    drop(page);
    pdf.stream(content_id, &content);
    for (alpha, id) in &state_ids {
        let opacity = f32::from(*alpha) / 255.0;
        pdf.ext_graphics(*id).non_stroking_alpha(opacity).stroking_alpha(opacity);
    }
    // Each layer a transparency group in the page's pixel coordinates (layers do not nest).
    for (layer, id) in resources.layers.iter().zip(&layer_ids) {
        let mut form = pdf.form_xobject(*id, layer);
        form.bbox(Rect::new(0.0, 0.0, width, height));
        form.group().transparency().isolated(false).knockout(false);
        let mut form_resources = form.resources();
        let mut states = form_resources.ext_g_states();
        for (alpha, state) in &state_ids {
            states.pair(Name(state_name(*alpha).as_bytes()), *state);
        }
        drop(states);
        add_fonts(&mut form_resources, &font_ids);
    }
    fonts.write(&mut pdf, first_font);
    pdf.finish()
}

/// The `/Font` resources, when there are fonts.
fn add_fonts(resources: &mut pdf_writer::writers::Resources, fonts: &[(String, Ref)]) {
    if fonts.is_empty() {
        return;
    }
    let mut dict = resources.fonts();
    for (name, id) in fonts {
        dict.pair(Name(name.as_bytes()), *id);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::FaceId;

    /// A token of a content stream: a number, a string's bytes, a name, `[`, `]` or an operator.
    #[derive(Debug, Clone, PartialEq)]
    enum Token {
        Number(f64),
        Bytes(Vec<u8>),
        Word(String),
    }

    /// The literal string starting after its `(`: its bytes, and where it ends.
    fn literal(bytes: &[u8], mut i: usize) -> (Vec<u8>, usize) {
        let (mut out, mut depth) = (Vec::new(), 0);
        while i < bytes.len() {
            let b = bytes[i];
            i += 1;
            match b {
                b'\\' => {
                    let e = bytes[i];
                    i += 1;
                    let simple = [(b'n', b'\n'), (b'r', b'\r'), (b't', b'\t'), (b'b', 8), (b'f', 12)];
                    if let Some(&(_, v)) = simple.iter().find(|(k, _)| *k == e) {
                        out.push(v);
                    } else if e.is_ascii_digit() {
                        let mut value = u32::from(e - b'0');
                        while i < bytes.len() && bytes[i].is_ascii_digit() && value < 32 {
                            value = value * 8 + u32::from(bytes[i] - b'0');
                            i += 1;
                        }
                        out.push(value as u8);
                    } else {
                        out.push(e);
                    }
                }
                b'(' => {
                    depth += 1;
                    out.push(b);
                }
                b')' if depth == 0 => return (out, i),
                b')' => {
                    depth -= 1;
                    out.push(b);
                }
                _ => out.push(b),
            }
        }
        (out, i)
    }

    fn tokens(bytes: &[u8]) -> Vec<Token> {
        let (mut out, mut i) = (Vec::new(), 0);
        while i < bytes.len() {
            let b = bytes[i];
            if b.is_ascii_whitespace() {
                i += 1;
            } else if b == b'(' {
                let (s, end) = literal(bytes, i + 1);
                out.push(Token::Bytes(s));
                i = end;
            } else if b == b'<' {
                let end = i + bytes[i..].iter().position(|&c| c == b'>').unwrap();
                let hex = std::str::from_utf8(&bytes[i + 1..end]).unwrap();
                let parsed =
                    (0..hex.len()).step_by(2).map(|k| u8::from_str_radix(&hex[k..k + 2], 16).unwrap());
                out.push(Token::Bytes(parsed.collect()));
                i = end + 1;
            } else if b == b'[' || b == b']' {
                out.push(Token::Word(char::from(b).to_string()));
                i += 1;
            } else {
                let len = bytes[i..].iter().position(|c| c.is_ascii_whitespace() || b"[]()<".contains(c));
                let end = i + len.unwrap_or(bytes.len() - i);
                let word = std::str::from_utf8(&bytes[i..end]).unwrap().to_string();
                out.push(word.parse().map(Token::Number).unwrap_or(Token::Word(word)));
                i = end;
            }
        }
        out
    }

    /// Where a viewer puts each shown glyph of `content` (codes with their pen
    /// positions in the page's pixel space), by the PDF rules for `Tf`, `Tm`
    /// and `TJ`: a glyph moves the pen by its `/W` width times the font size,
    /// a number moves it back by that many thousandths of the size.
    fn shown(content: &[u8], fonts: &PdfFonts) -> Vec<(String, u16, DVec2)> {
        let faces = [FaceId::Math, FaceId::Text].map(|f| fonts.get(f));
        let (mut numbers, mut out) = (Vec::new(), Vec::new());
        let (mut font, mut size, mut matrix) = (None, 0.0, [0.0; 6]);
        let (mut array, mut last_array): (Option<Vec<Token>>, Vec<Token>) = (None, Vec::new());
        for token in tokens(content) {
            if let Some(items) = array.as_mut() {
                match token {
                    Token::Word(w) if w == "]" => last_array = array.take().unwrap(),
                    other => items.push(other),
                }
                continue;
            }
            match token {
                Token::Number(v) => numbers.push(v),
                Token::Word(w) if w == "[" => array = Some(Vec::new()),
                Token::Word(w) if w.starts_with('/') => {
                    font = faces.into_iter().flatten().find(|f| f.resource == w[1..]);
                }
                Token::Word(w) => {
                    match w.as_str() {
                        "Tf" => size = *numbers.last().unwrap(),
                        "Tm" => matrix = numbers[numbers.len() - 6..].try_into().unwrap(),
                        "TJ" => {
                            let font = font.expect("a font is set");
                            let mut tx = 0.0;
                            for item in last_array.drain(..) {
                                match item {
                                    Token::Number(n) => tx -= n / 1000.0 * size,
                                    Token::Bytes(b) => {
                                        for pair in b.chunks(2) {
                                            let code = u16::from_be_bytes([pair[0], pair[1]]);
                                            let at = DVec2::new(
                                                matrix[4] + matrix[0] * tx,
                                                matrix[5] + matrix[1] * tx,
                                            );
                                            out.push((font.resource.clone(), code, at));
                                            tx += f64::from(font.width(code)) / 1000.0 * size;
                                        }
                                    }
                                    Token::Word(_) => {}
                                }
                            }
                        }
                        _ => {}
                    }
                    numbers.clear();
                }
                Token::Bytes(_) => {}
            }
        }
        out
    }

    #[test]
    fn a_viewer_puts_every_glyph_at_the_layouts_pen_position() {
        // Scripts, a prime, upright operator names, a fraction bar, and text: many runs, kerned and shifted.
        let set =
            crate::text::set(r"Step 3: $p'_x = \frac{1}{2} p_x \cos\varphi$ and $q^{-1}$", 23.7).unwrap();
        let glyphs = super::super::text::font_glyphs(&set, glam::Vec2::new(10.37, 40.71));
        let shape = Shape::Text {
            source: String::new(),
            paint: Paint { rgb: [0; 3], alpha: 255 },
            halo: None,
            outlines: Vec::new(),
            glyphs: glyphs.clone(),
            rules: Vec::new(),
        };
        let fonts = PdfFonts::for_shapes(std::slice::from_ref(&shape));
        assert!(fonts.shows_all(&glyphs));
        let mut content = Content::new();
        FontText { glyphs: &glyphs, rules: &[], fonts: &fonts }
            .show_glyphs(&mut content, TextRenderingMode::Fill);
        let shown = shown(&content.finish(), &fonts);
        assert_eq!(shown.len(), glyphs.len());
        for ((resource, code, at), glyph) in shown.iter().zip(&glyphs) {
            let font = fonts.get(glyph.face).unwrap();
            assert_eq!((resource, Some(*code)), (&font.resource, font.code(glyph.glyph)));
            // Tm's origin is rounded to 1/100 pixel, the adjustments to 1/100 of a thousandth of an em.
            assert!(at.distance(glyph.origin) < 0.008, "{at} vs {}", glyph.origin);
        }
    }
}

//! SVG 1.1 output, written directly.
//!
//! A figure is a handful of element kinds (one `<rect>` background, `<path>`
//! fills and strokes), so gimbal formats them itself rather than through a
//! DOM crate: the text is short (coordinates to 1/100 pixel, implicit
//! line-tos, one path per merged region or per stroke style), and its bytes
//! depend on nothing but the figure.

use std::fmt::Write;

use glam::DVec2;

use super::figure::{Cap, Contour, Figure, Paint, Segment, Shape};

/// Appends `value` rounded to 1/100, without trailing zeros (`-0` as `0`).
pub(crate) fn push_number(out: &mut String, value: f64) {
    let hundredths = (value * 100.0).round() as i64;
    if hundredths < 0 {
        out.push('-');
    }
    let magnitude = hundredths.unsigned_abs();
    let _ = write!(out, "{}", magnitude / 100);
    let fraction = magnitude % 100;
    if fraction != 0 {
        if fraction.is_multiple_of(10) {
            let _ = write!(out, ".{}", fraction / 10);
        } else {
            let _ = write!(out, ".{fraction:02}");
        }
    }
}

/// `#rrggbb`.
fn hex(paint: Paint) -> String {
    let [r, g, b] = paint.rgb;
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// Appends the path data of `points` (`M x y x y …`, closed with `Z` when asked).
fn push_path(out: &mut String, points: &[DVec2], closed: bool) {
    for (i, p) in points.iter().enumerate() {
        out.push(if i == 0 { 'M' } else { ' ' });
        push_number(out, p.x);
        out.push(' ');
        push_number(out, p.y);
    }
    if closed {
        out.push('Z');
    }
}

/// Appends ` fill-opacity="…"` (or stroke-) when the paint is not opaque.
fn push_opacity(out: &mut String, attribute: &str, paint: Paint) {
    if paint.alpha < 255 {
        let _ = write!(out, " {attribute}=\"");
        push_number(out, f64::from(paint.alpha) / 255.0);
        out.push('"');
    }
}

/// Appends a path element filling `contours` with `paint`.
fn push_fill(out: &mut String, paint: Paint, contours: &[Vec<DVec2>]) {
    let _ = write!(out, "<path fill=\"{}\"", hex(paint));
    push_opacity(out, "fill-opacity", paint);
    out.push_str(" d=\"");
    for contour in contours {
        push_path(out, contour, true);
    }
    out.push_str("\"/>\n");
}

/// Appends the path data of curved contours.
fn push_contours(out: &mut String, contours: &[Contour]) {
    let point = |out: &mut String, p: DVec2| {
        push_number(out, p.x);
        out.push(' ');
        push_number(out, p.y);
    };
    for contour in contours {
        out.push('M');
        point(out, contour.start);
        for segment in &contour.segments {
            match *segment {
                Segment::Line(p) => {
                    out.push('L');
                    point(out, p);
                }
                Segment::Quad(c, p) => {
                    out.push('Q');
                    point(out, c);
                    out.push(' ');
                    point(out, p);
                }
                Segment::Cubic(c1, c2, p) => {
                    out.push('C');
                    point(out, c1);
                    out.push(' ');
                    point(out, c2);
                    out.push(' ');
                    point(out, p);
                }
            }
        }
        out.push('Z');
    }
}

/// `text` with the five XML special characters escaped, for an attribute or element.
fn escaped(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// Appends a `<clipPath>` of `outline` with the id `s{index}`, and opens the group it clips.
fn open_clip(out: &mut String, index: usize, outline: &[Vec<DVec2>]) {
    let _ = write!(out, "<clipPath id=\"s{index}\"><path d=\"");
    for contour in outline {
        push_path(out, contour, true);
    }
    let _ = writeln!(out, "\"/></clipPath>\n<g clip-path=\"url(#s{index})\">");
}

/// Appends one shape's elements; `clips` counts the clip paths written so far (their ids).
fn push_shape(out: &mut String, shape: &Shape, clips: &mut usize) {
    match shape {
        Shape::Surfaces { regions, outline } => {
            open_clip(out, *clips, outline);
            *clips += 1;
            for region in regions.iter().filter(|r| !r.seams.is_empty()) {
                push_fill(out, region.paint, &region.seams);
            }
            for region in regions {
                push_fill(out, region.paint, &region.contours);
            }
            out.push_str("</g>\n");
        }
        Shape::Fill { paint, contours } => push_fill(out, *paint, contours),
        Shape::Stroke { paint, width, dash, cap, polylines } => {
            let _ = write!(out, "<path fill=\"none\" stroke=\"{}\"", hex(*paint));
            push_opacity(out, "stroke-opacity", *paint);
            out.push_str(" stroke-width=\"");
            push_number(out, *width);
            out.push_str("\" stroke-linejoin=\"round\"");
            if *cap == Cap::Round {
                out.push_str(" stroke-linecap=\"round\"");
            }
            if let Some([on, off]) = dash {
                out.push_str(" stroke-dasharray=\"");
                push_number(out, *on);
                out.push(' ');
                push_number(out, *off);
                out.push('"');
            }
            out.push_str(" d=\"");
            for line in polylines {
                push_path(out, line, false);
            }
            out.push_str("\"/>\n");
        }
        Shape::Layer { alpha, shapes } => {
            out.push_str("<g opacity=\"");
            push_number(out, f64::from(*alpha) / 255.0);
            out.push_str("\">\n");
            for shape in shapes {
                push_shape(out, shape, clips);
            }
            out.push_str("</g>\n");
        }
        Shape::Text { source, paint, halo, outlines, .. } => {
            let text = escaped(source);
            let _ = writeln!(out, "<g role=\"img\" aria-label=\"{text}\"><title>{text}</title>");
            if let Some((rim, width)) = halo {
                let _ = write!(out, "<path fill=\"{0}\" stroke=\"{0}\"", hex(*rim));
                push_opacity(out, "fill-opacity", *rim);
                push_opacity(out, "stroke-opacity", *rim);
                out.push_str(" stroke-width=\"");
                push_number(out, 2.0 * width);
                out.push_str("\" stroke-linejoin=\"round\" d=\"");
                push_contours(out, outlines);
                out.push_str("\"/>\n");
            }
            let _ = write!(out, "<path fill=\"{}\"", hex(*paint));
            push_opacity(out, "fill-opacity", *paint);
            out.push_str(" d=\"");
            push_contours(out, outlines);
            out.push_str("\"/>\n</g>\n");
        }
    }
}

/// The figure as an SVG document.
///
/// ```
/// use gimbal::vector::{Figure, Paint, Shape, svg::to_svg};
/// use glam::DVec2;
/// let square = vec![DVec2::new(1.0, 1.0), DVec2::new(3.0, 1.0), DVec2::new(3.0, 3.5), DVec2::new(1.0, 3.5)];
/// let figure = Figure {
///     width: 4,
///     height: 4,
///     background: None,
///     shapes: vec![Shape::Fill { paint: Paint { rgb: [255, 0, 0], alpha: 255 }, contours: vec![square] }],
/// };
/// let text = to_svg(&figure);
/// assert!(text.contains(r##"<path fill="#ff0000" d="M1 1 3 1 3 3.5 1 3.5Z"/>"##), "{text}");
/// ```
pub fn to_svg(figure: &Figure) -> String {
    let (w, h) = (figure.width, figure.height);
    let mut out = String::with_capacity(1024);
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{w}\" height=\"{h}\" \
         viewBox=\"0 0 {w} {h}\">"
    );
    if let Some(background) = figure.background {
        let _ = write!(out, "<rect width=\"{w}\" height=\"{h}\" fill=\"{}\"", hex(background));
        push_opacity(&mut out, "fill-opacity", background);
        out.push_str("/>\n");
    }
    let mut clips = 0;
    for shape in &figure.shapes {
        push_shape(&mut out, shape, &mut clips);
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_rounded() {
        let text = |v| {
            let mut s = String::new();
            push_number(&mut s, v);
            s
        };
        assert_eq!(text(12.0), "12");
        assert_eq!(text(0.5), "0.5");
        assert_eq!(text(0.125), "0.13");
        assert_eq!(text(-3.04), "-3.04");
        assert_eq!(text(-0.001), "0");
    }
}

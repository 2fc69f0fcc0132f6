//! SVG 1.1 output, written directly.
//!
//! A figure is a handful of element kinds (one `<rect>` background, `<path>`
//! fills and strokes), so gimbal formats them itself rather than through a
//! DOM crate: the text is short (coordinates to 1/100 pixel, implicit
//! line-tos, one path per merged region or per stroke style), and its bytes
//! depend on nothing but the figure.

use std::fmt::Write;

use glam::DVec2;

use super::figure::{Figure, Paint, Shape};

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
    for shape in &figure.shapes {
        match shape {
            Shape::Surfaces { regions } => {
                for region in regions.iter().filter(|r| !r.seams.is_empty()) {
                    let _ = write!(out, "<path fill=\"{}\" d=\"", hex(region.paint));
                    for contour in &region.seams {
                        push_path(&mut out, contour, true);
                    }
                    out.push_str("\"/>\n");
                }
                for region in regions {
                    let _ = write!(out, "<path fill=\"{}\" d=\"", hex(region.paint));
                    for contour in &region.contours {
                        push_path(&mut out, contour, true);
                    }
                    out.push_str("\"/>\n");
                }
            }
            Shape::Fill { paint, contours } => {
                let _ = write!(out, "<path fill=\"{}\"", hex(*paint));
                push_opacity(&mut out, "fill-opacity", *paint);
                out.push_str(" d=\"");
                for contour in contours {
                    push_path(&mut out, contour, true);
                }
                out.push_str("\"/>\n");
            }
            Shape::Stroke { paint, width, dash, polylines } => {
                let _ = write!(out, "<path fill=\"none\" stroke=\"{}\"", hex(*paint));
                push_opacity(&mut out, "stroke-opacity", *paint);
                out.push_str(" stroke-width=\"");
                push_number(&mut out, *width);
                match dash {
                    None => out.push_str("\" stroke-linecap=\"round\" stroke-linejoin=\"round\""),
                    Some([on, off]) => {
                        out.push_str("\" stroke-linejoin=\"round\" stroke-dasharray=\"");
                        push_number(&mut out, *on);
                        out.push(' ');
                        push_number(&mut out, *off);
                        out.push('"');
                    }
                }
                out.push_str(" d=\"");
                for line in polylines {
                    push_path(&mut out, line, false);
                }
                out.push_str("\"/>\n");
            }
        }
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

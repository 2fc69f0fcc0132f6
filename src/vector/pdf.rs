//! PDF 1.4 output through the `pdf-writer` crate.
//!
//! `pdf-writer` writes the objects, the cross-reference table and the content
//! stream operators (with shortest round-trip numbers) and nothing else: no
//! dates, no producer, no ids, so the bytes depend only on the figure. One page
//! the figure's size in points (1 px = 1 pt); y is flipped once by the
//! page's first `cm` so the figure's top-left origin carries over. Opacity
//! goes through one extended graphics state per opacity used (`/ca`, `/CA`).

use std::collections::BTreeSet;

use glam::DVec2;
use pdf_writer::types::{LineCapStyle, LineJoinStyle};
use pdf_writer::{Content, Name, Pdf, Rect, Ref};

use super::figure::{Figure, Paint, Region, Shape};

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

/// Draws one shape, inside its own opacity state when it is not opaque.
fn draw_shape(content: &mut Content, shape: &Shape) {
    let paint = match shape {
        Shape::Fill { paint, .. } | Shape::Stroke { paint, .. } => *paint,
        Shape::Surfaces { regions } => {
            draw_surfaces(content, regions);
            return;
        }
    };
    if paint.alpha < 255 {
        content.save_state();
        content.set_parameters(Name(state_name(paint.alpha).as_bytes()));
    }
    match shape {
        Shape::Fill { paint, contours } => {
            set_fill(content, *paint);
            for contour in contours {
                add_path(content, contour, true);
            }
            content.fill_nonzero();
        }
        Shape::Surfaces { .. } => {}
        Shape::Stroke { paint, width, dash, polylines } => {
            set_stroke(content, *paint);
            content.set_line_width(*width as f32);
            content.set_line_join(LineJoinStyle::RoundJoin);
            match dash {
                None => {
                    content.set_line_cap(LineCapStyle::RoundCap);
                    content.set_dash_pattern([], 0.0);
                }
                Some([on, off]) => {
                    content.set_line_cap(LineCapStyle::ButtCap);
                    content.set_dash_pattern([*on as f32, *off as f32], 0.0);
                }
            }
            for line in polylines {
                add_path(content, line, false);
            }
            content.stroke();
        }
    }
    if paint.alpha < 255 {
        content.restore_state();
    }
}

/// Opaque regions: their seam bands, then their fills (see [`Shape::Surfaces`]).
fn draw_surfaces(content: &mut Content, regions: &[Region]) {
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
    let alphas: BTreeSet<u8> = figure
        .shapes
        .iter()
        .map(|s| match s {
            Shape::Fill { paint, .. } | Shape::Stroke { paint, .. } => paint.alpha,
            Shape::Surfaces { .. } => 255,
        })
        .chain(figure.background.map(|p| p.alpha))
        .filter(|&a| a < 255)
        .collect();

    let mut content = Content::new();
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
        draw_shape(&mut content, &shape);
    }
    for shape in &figure.shapes {
        draw_shape(&mut content, shape);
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
    {
        let mut resources = page.resources();
        let mut states = resources.ext_g_states();
        for (alpha, id) in &state_ids {
            states.pair(Name(state_name(*alpha).as_bytes()), *id);
        }
    }
    drop(page);
    pdf.stream(content_id, &content);
    for (alpha, id) in state_ids {
        let opacity = f32::from(alpha) / 255.0;
        pdf.ext_graphics(id).non_stroking_alpha(opacity).stroking_alpha(opacity);
    }
    pdf.finish()
}

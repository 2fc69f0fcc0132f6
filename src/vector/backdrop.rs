//! What the figure shows so far under its translucent layers, as tiles of one
//! flat color each, so a layer can be drawn as opaque pieces of the colors
//! gimbal's PNG blends.
//!
//! The PNG blends a translucent layer over the image in linear light,
//! `out = α · layer + (1 − α) · image` (`raster::translucent`); an SVG or PDF
//! viewer composites opacity in sRGB, which comes out darker. But visibility
//! here is exact and every visible region has one color, so what lies under
//! a layer is known exactly: tiles (the opaque regions, the background and
//! the pieces of earlier layers) that cover the image once. A layer region
//! over a tile is the piece where they intersect, of the blended color, the
//! same 8-bit arithmetic as the PNG's; the pieces are opaque fills (exact in
//! any viewer) and replace what they cover in the tiles, for the next layer.

use std::collections::HashMap;

use glam::Vec4;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay::{Overlay, ShapeType};
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::i_float::int::point::IntPoint;
use i_overlay::i_shape::int::shape::{IntContour, IntShapes};
use rayon::prelude::*;

use super::figure::Paint;
use super::visibility::{GRID, union};
use crate::color::{linear_to_srgb8, srgb8_to_linear};

/// A region of one paint on the integer grid.
pub(crate) type Piece = (Paint, IntShapes<i32>);

/// The smallest and largest grid point of some shapes.
type Bounds = (IntPoint<i32>, IntPoint<i32>);

/// Paint of the page where a transparent figure shows nothing.
const NOTHING: Paint = Paint { rgb: [0; 3], alpha: 0 };

/// One tile: a paint and where it shows.
#[derive(Debug, Clone)]
struct Tile {
    paint: Paint,
    shapes: IntShapes<i32>,
    bounds: Bounds,
}

/// The tiles of everything drawn so far under the next layer.
#[derive(Debug, Clone)]
pub(crate) struct Backdrop {
    tiles: Vec<Tile>,
}

/// The bounds of `shapes`; `None` when they have no point.
fn bounds(shapes: &IntShapes<i32>) -> Option<Bounds> {
    let mut points = shapes.iter().flatten().flatten();
    let first = *points.next()?;
    Some(points.fold((first, first), |(lo, hi), p| {
        (IntPoint::new(lo.x.min(p.x), lo.y.min(p.y)), IntPoint::new(hi.x.max(p.x), hi.y.max(p.y)))
    }))
}

/// Whether two bounds share more than an edge.
fn overlap(a: &Bounds, b: &Bounds) -> bool {
    a.0.x < b.1.x && b.0.x < a.1.x && a.0.y < b.1.y && b.0.y < a.1.y
}

/// `subject` combined with `clip` by `rule`.
fn boolean(subject: &IntShapes<i32>, clip: &[&IntShapes<i32>], rule: OverlayRule) -> IntShapes<i32> {
    let subject: Vec<IntContour<i32>> = subject.iter().flatten().cloned().collect();
    let clip: Vec<IntContour<i32>> = clip.iter().copied().flatten().flatten().cloned().collect();
    let capacity = subject.iter().chain(&clip).map(Vec::len).sum();
    let mut overlay = Overlay::new(capacity);
    overlay.add_source(&subject, ShapeType::Subject);
    overlay.add_source(&clip, ShapeType::Clip);
    overlay.overlay(rule, FillRule::NonZero)
}

/// An 8-bit paint as premultiplied linear RGBA, as the PNG reads a pixel back.
fn to_linear(paint: Paint) -> Vec4 {
    let alpha = f32::from(paint.alpha) / 255.0;
    let [r, g, b] = paint.rgb.map(|code| srgb8_to_linear(code) * alpha);
    Vec4::new(r, g, b, alpha)
}

/// Premultiplied linear RGBA to a paint, encoded as the PNG's resolve encodes.
fn to_paint(linear: Vec4) -> Paint {
    let alpha = (linear.w.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    if alpha == 0 {
        return NOTHING;
    }
    let straight = linear.truncate() / linear.w;
    Paint { rgb: straight.to_array().map(linear_to_srgb8), alpha }
}

/// The layer's opaque `over` blended at `opacity` over `under` in linear light,
/// as `raster::translucent` blends a layer's pixel over the image.
pub(crate) fn blend(over: Paint, under: Paint, opacity: f32) -> Paint {
    let over = Paint { alpha: 255, ..over };
    to_paint(to_linear(over) * opacity + to_linear(under) * (1.0 - opacity))
}

impl Backdrop {
    /// The opaque `regions` (which do not overlap) and the page around them:
    /// the `background`, or nothing for a transparent figure.
    pub(crate) fn new<'a>(
        (width, height): (u32, u32),
        background: Option<Paint>,
        regions: impl Iterator<Item = (Paint, &'a IntShapes<i32>)>,
    ) -> Self {
        let mut tiles: Vec<Tile> = regions
            .filter_map(|(paint, shapes)| {
                Some(Tile { paint, shapes: shapes.clone(), bounds: bounds(shapes)? })
            })
            .collect();
        let (w, h) = ((f64::from(width) * GRID) as i32, (f64::from(height) * GRID) as i32);
        let page = vec![vec![[(0, 0), (w, 0), (w, h), (0, h)].map(|(x, y)| IntPoint::new(x, y)).to_vec()]];
        let covered: Vec<&IntShapes<i32>> = tiles.iter().map(|t| &t.shapes).collect();
        let page = boolean(&page, &covered, OverlayRule::Difference);
        if let Some(bounds) = bounds(&page) {
            tiles.push(Tile { paint: background.unwrap_or(NOTHING), shapes: page, bounds });
        }
        Self { tiles }
    }

    /// Lays a translucent layer of `opacity` over the tiles: its regions
    /// (which do not overlap) cut into the pieces over each tile, each of the
    /// blended paint, pieces of one paint united; the tiles under it become those pieces.
    pub(crate) fn cover(&mut self, layer: &[Piece], opacity: f32) -> Vec<Piece> {
        let layer: Vec<(&Piece, Bounds)> =
            layer.iter().filter_map(|piece| Some((piece, bounds(&piece.1)?))).collect();
        let cut: Vec<Vec<Piece>> = self
            .tiles
            .par_iter_mut()
            .map(|tile| {
                let over: Vec<&(&Piece, Bounds)> =
                    layer.iter().filter(|(_, b)| overlap(b, &tile.bounds)).collect();
                if over.is_empty() {
                    return Vec::new();
                }
                let pieces: Vec<Piece> = over
                    .iter()
                    .map(|((paint, shapes), _)| {
                        let piece = boolean(&tile.shapes, &[shapes], OverlayRule::Intersect);
                        (blend(*paint, tile.paint, opacity), piece)
                    })
                    .filter(|(_, piece)| !piece.is_empty())
                    .collect();
                if !pieces.is_empty() {
                    let layer_shapes: Vec<&IntShapes<i32>> = over.iter().map(|((_, s), _)| s).collect();
                    tile.shapes = boolean(&tile.shapes, &layer_shapes, OverlayRule::Difference);
                }
                pieces
            })
            .collect();
        self.tiles.retain(|tile| !tile.shapes.is_empty());
        let merged = merge_by_paint(cut.into_iter().flatten());
        for (paint, shapes) in &merged {
            if let Some(bounds) = bounds(shapes) {
                self.tiles.push(Tile { paint: *paint, shapes: shapes.clone(), bounds });
            }
        }
        merged
    }
}

/// The pieces of each paint united into one, in the order each paint first comes.
fn merge_by_paint(pieces: impl Iterator<Item = Piece>) -> Vec<Piece> {
    let mut order: Vec<Paint> = Vec::new();
    let mut contours: HashMap<Paint, Vec<IntContour<i32>>> = HashMap::new();
    for (paint, shapes) in pieces {
        let entry = contours.entry(paint).or_insert_with(|| {
            order.push(paint);
            Vec::new()
        });
        entry.extend(shapes.into_iter().flatten());
    }
    let grouped: Vec<(Paint, Vec<IntContour<i32>>)> =
        order.into_iter().map(|paint| (paint, contours.remove(&paint).unwrap_or_default())).collect();
    grouped
        .into_par_iter()
        .map(|(paint, contours)| (paint, union(contours.iter())))
        .filter(|(_, shapes)| !shapes.is_empty())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: i32, y0: i32, side: i32) -> IntShapes<i32> {
        let corners = [(x0, y0), (x0 + side, y0), (x0 + side, y0 + side), (x0, y0 + side)];
        vec![vec![corners.map(|(x, y)| IntPoint::new(x, y)).to_vec()]]
    }

    fn area(shapes: &IntShapes<i32>) -> i64 {
        let twice = |c: &IntContour<i32>| -> i64 {
            (0..c.len())
                .map(|i| {
                    let (a, b) = (c[i], c[(i + 1) % c.len()]);
                    i64::from(a.x) * i64::from(b.y) - i64::from(b.x) * i64::from(a.y)
                })
                .sum()
        };
        shapes.iter().map(|shape| shape.iter().map(twice).sum::<i64>().abs()).sum::<i64>() / 2
    }

    #[test]
    fn half_red_over_white_is_the_pngs_linear_blend() {
        // As `composite_translucent`'s own example: red stays 255, green and blue
        // are half of white's linear 1, sRGB 188 (an sRGB mix would give 128).
        let white = Paint { rgb: [255; 3], alpha: 255 };
        let red = Paint { rgb: [255, 0, 0], alpha: 255 };
        assert_eq!(blend(red, white, 0.5), Paint { rgb: [255, 188, 188], alpha: 255 });
        // Over nothing: the layer's own color at its opacity.
        assert_eq!(blend(red, NOTHING, 0.5), Paint { rgb: [255, 0, 0], alpha: 128 });
    }

    #[test]
    fn a_layer_is_cut_into_the_tiles_under_it_and_replaces_them() {
        let (grey, white) = (Paint { rgb: [128; 3], alpha: 255 }, Paint { rgb: [255; 3], alpha: 255 });
        // A 4 × 4 pixel page, its left half one grey region.
        let left =
            vec![vec![[(0, 0), (512, 0), (512, 1024), (0, 1024)].map(|(x, y)| IntPoint::new(x, y)).to_vec()]];
        let mut backdrop = Backdrop::new((4, 4), Some(white), [(grey, &left)].into_iter());
        // A blue 2 × 2 square in the middle straddles both.
        let blue = Paint { rgb: [0, 0, 255], alpha: 255 };
        let pieces = backdrop.cover(&[(blue, square(256, 256, 512))], 0.5);
        assert_eq!(pieces.len(), 2, "{pieces:?}");
        assert_eq!(pieces.iter().map(|(_, s)| area(s)).collect::<Vec<_>>(), [256 * 512; 2]);
        assert_eq!(pieces[0].0, blend(blue, grey, 0.5));
        assert_eq!(pieces[1].0, blend(blue, white, 0.5));
        // The tiles still cover the page once: grey and white lost what the pieces took.
        let total: i64 = backdrop.tiles.iter().map(|t| area(&t.shapes)).sum();
        assert_eq!(total, 1024 * 1024);
        // A second layer over the same square blends over the first one's pieces.
        let again = backdrop.cover(&[(blue, square(256, 256, 512))], 0.5);
        assert_eq!(again[0].0, blend(blue, blend(blue, grey, 0.5), 0.5));
    }
}

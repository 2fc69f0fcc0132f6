//! Where a set label goes on the image: beside its anchor point, and inside the border.

use glam::Vec2;

use super::layout::TextLayout;

/// Pixels a box may cross the margin by without being moved: rounding in placing it exactly there.
const EDGE_TOLERANCE: f32 = 1e-3;

/// Which side of its anchor point a label sits on (TikZ's `above right` and so on).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Centred on the point.
    Center,
    /// Above, centred horizontally.
    Above,
    /// Below, centred horizontally.
    Below,
    /// To the left, centred vertically.
    Left,
    /// To the right, centred vertically.
    Right,
    /// Above and to the left.
    AboveLeft,
    /// Above and to the right.
    AboveRight,
    /// Below and to the left.
    BelowLeft,
    /// Below and to the right.
    BelowRight,
}

impl Side {
    /// Every side with its scene-file name.
    pub const NAMES: [(&'static str, Side); 9] = [
        ("center", Side::Center),
        ("above", Side::Above),
        ("below", Side::Below),
        ("left", Side::Left),
        ("right", Side::Right),
        ("above left", Side::AboveLeft),
        ("above right", Side::AboveRight),
        ("below left", Side::BelowLeft),
        ("below right", Side::BelowRight),
    ];

    /// The side a scene file names (`"above right"`), `None` if it names none.
    pub fn parse(name: &str) -> Option<Self> {
        Self::NAMES.iter().find(|(n, _)| *n == name).map(|&(_, side)| side)
    }

    /// The unit screen direction (x right, y down) from the point towards the
    /// label; zero for [`Side::Center`].
    ///
    /// ```
    /// use gimbal::text::Side;
    /// assert_eq!(gimbal::text::Side::Left.outward(), glam::Vec2::new(-1.0, 0.0));
    /// assert!((Side::AboveRight.outward().length() - 1.0).abs() < 1e-6);
    /// ```
    pub fn outward(self) -> glam::Vec2 {
        self.direction().normalize_or_zero()
    }

    /// The unit-ish screen direction (x right, y down) from the point to the label.
    fn direction(self) -> Vec2 {
        match self {
            Side::Center => Vec2::ZERO,
            Side::Above => Vec2::new(0.0, -1.0),
            Side::Below => Vec2::new(0.0, 1.0),
            Side::Left => Vec2::new(-1.0, 0.0),
            Side::Right => Vec2::new(1.0, 0.0),
            Side::AboveLeft => Vec2::new(-1.0, -1.0),
            Side::AboveRight => Vec2::new(1.0, -1.0),
            Side::BelowLeft => Vec2::new(-1.0, 1.0),
            Side::BelowRight => Vec2::new(1.0, 1.0),
        }
    }
}

/// A label's box on the image, in pixels (y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TextBox {
    /// Left edge.
    pub left: f32,
    /// Top edge.
    pub top: f32,
    /// Right edge.
    pub right: f32,
    /// Bottom edge.
    pub bottom: f32,
}

impl TextBox {
    /// The box of `layout` drawn with its baseline starting at `origin`.
    pub fn of(layout: &TextLayout, origin: Vec2) -> Self {
        Self {
            left: origin.x,
            top: origin.y - layout.ascent,
            right: origin.x + layout.width,
            bottom: origin.y + layout.descent,
        }
    }

    /// The centre.
    pub fn centre(&self) -> Vec2 {
        Vec2::new((self.left + self.right) / 2.0, (self.top + self.bottom) / 2.0)
    }
}

/// The pen origin (baseline start) that puts `layout`'s box on `side` of `anchor`, `gap` pixels clear of it.
///
/// ```
/// use gimbal::text::{Side, TextBox, place};
/// use glam::Vec2;
/// let set = gimbal::text::set("$u$", 20.0).unwrap();
/// let anchor = Vec2::new(50.0, 50.0);
/// let above = TextBox::of(&set, place(&set, anchor, Side::Above, 3.0));
/// assert!((above.bottom - 47.0).abs() < 1e-4 && (above.centre().x - 50.0).abs() < 1e-4);
/// let right = TextBox::of(&set, place(&set, anchor, Side::Right, 3.0));
/// assert!((right.left - 53.0).abs() < 1e-4 && (right.centre().y - 50.0).abs() < 1e-4);
/// ```
pub fn place(layout: &TextLayout, anchor: Vec2, side: Side, gap: f32) -> Vec2 {
    let d = side.direction();
    let half = Vec2::new(layout.width, layout.ascent + layout.descent) / 2.0;
    // Each axis: centred when the side has no component there, else the near edge `gap` from the point.
    let centre = anchor + Vec2::new(d.x * (half.x + gap), d.y * (half.y + gap));
    origin_for_centre(layout, centre)
}

/// The pen origin that puts `layout`'s box beyond `tip` along the screen `direction`
/// (from an arrow's tail to its tip), `gap` pixels clear: where an arrow's or axis's name goes.
pub fn place_beyond(layout: &TextLayout, tip: Vec2, direction: Vec2, gap: f32) -> Vec2 {
    let d = direction.normalize_or_zero();
    let half = Vec2::new(layout.width, layout.ascent + layout.descent) / 2.0;
    // Distance from the box centre to its edge along d, for a box this shape.
    let reach = d.x.abs() * half.x + d.y.abs() * half.y;
    origin_for_centre(layout, tip + d * (reach + gap))
}

fn origin_for_centre(layout: &TextLayout, centre: Vec2) -> Vec2 {
    Vec2::new(centre.x - layout.width / 2.0, centre.y + (layout.ascent - layout.descent) / 2.0)
}

/// `origin` moved the least so `layout`'s box stays `margin` pixels inside a
/// `width`×`height` image, and whether it had to move. A box larger than the image keeps its top-left corner in.
///
/// ```
/// use glam::Vec2;
/// let set = gimbal::text::set("x", 20.0).unwrap();
/// let (moved, changed) = gimbal::text::keep_inside(&set, Vec2::new(-30.0, 10.0), 100, 100, 2.0);
/// assert!(changed);
/// let b = gimbal::text::TextBox::of(&set, moved);
/// assert!((b.left - 2.0).abs() < 1e-4 && (b.top - 2.0).abs() < 1e-4);
/// ```
pub fn keep_inside(layout: &TextLayout, origin: Vec2, width: u32, height: u32, margin: f32) -> (Vec2, bool) {
    let b = TextBox::of(layout, origin);
    let shift = |low: f32, high: f32, size: f32| {
        if low < margin - EDGE_TOLERANCE {
            margin - low
        } else if high > size - margin + EDGE_TOLERANCE {
            (size - margin - high).max(margin - low)
        } else {
            0.0
        }
    };
    let delta = Vec2::new(shift(b.left, b.right, width as f32), shift(b.top, b.bottom, height as f32));
    (origin + delta, delta != Vec2::ZERO)
}

//! Solid, dashed and dotted strokes: the pattern a figure line is drawn with.
//!
//! The pattern applies to the visible part of a line; parts hidden behind a
//! surface keep their own treatment ([`HiddenLines`](super::HiddenLines)).
//! Lengths are multiples of the line width, so a line drawn at `--scale 2`
//! keeps its look: twice as wide, dashes twice as long.

use tiny_skia::{LineCap, StrokeDash};

/// How the visible part of a line is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LinePattern {
    /// One continuous stroke.
    #[default]
    Solid,
    /// Dashes 4 widths long with gaps of 3 widths, butt-capped.
    Dashed,
    /// Round dots one width across, 2.5 widths apart (centre to centre).
    Dotted,
}

/// Dash length of [`LinePattern::Dashed`], in line widths.
pub(crate) const DASH_ON_WIDTHS: f32 = 4.0;
/// Gap of [`LinePattern::Dashed`], in line widths.
pub(crate) const DASH_OFF_WIDTHS: f32 = 3.0;
/// Dot period of [`LinePattern::Dotted`], in line widths.
pub(crate) const DOT_PERIOD_WIDTHS: f32 = 2.5;

impl LinePattern {
    /// The tiny-skia dash array and cap for a line `width` pixels wide; `None` for solid.
    pub(crate) fn dash(self, width: f32) -> Option<(StrokeDash, LineCap)> {
        match self {
            Self::Solid => None,
            Self::Dashed => StrokeDash::new(vec![DASH_ON_WIDTHS * width, DASH_OFF_WIDTHS * width], 0.0)
                .map(|dash| (dash, LineCap::Butt)),
            // A zero-length dash with a round cap is a dot as wide as the line.
            Self::Dotted => {
                StrokeDash::new(vec![0.0, DOT_PERIOD_WIDTHS * width], 0.0).map(|dash| (dash, LineCap::Round))
            }
        }
    }
}

// `dash = "dotted"`: `"dotted".parse::<LinePattern>()`, one table for scene files and messages.
crate::keywords!(LinePattern, "dash pattern", {
    "solid" => LinePattern::Solid,
    "dashed" => LinePattern::Dashed,
    "dotted" => LinePattern::Dotted,
});

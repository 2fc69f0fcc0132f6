//! The scene file's text tables as written: `[[label]]`, `[[caption]]`, `[legend]`
//! and `[[animation.caption]]` (the meaning of each key is in docs/scene-format.md).

use serde::Deserialize;
use toml::Spanned;

use super::texts::LabelHidden;

/// One `[[label]]`: text at a 3D point.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LabelSpec {
    /// The text, plain with `$…$` formulas.
    pub text: Spanned<String>,
    /// The point, in the object's frame (the world's when `object` is absent).
    pub at: Spanned<[f32; 3]>,
    /// The object whose local frame `at` is in.
    pub object: Option<Spanned<String>>,
    /// `"above right"` (default), `"above"`, `"below left"`, `"center"`, ...
    pub side: Option<Spanned<String>>,
    /// `[dx, dy]` in points, x right and y down, added after `side`.
    pub offset: Option<Spanned<[f32; 2]>>,
    /// Font size in points (default 20).
    pub size: Option<Spanned<f32>>,
    /// `"#rrggbb"` or `"#rrggbbaa"` (default black, or white on a dark background).
    pub color: Option<Spanned<String>>,
    /// When a surface covers the point (default `"removed"`).
    pub hidden: Option<LabelHidden>,
    /// A rim of the background colour around the glyphs, for text over surfaces and lines.
    #[serde(default)]
    pub halo: bool,
}

/// One `[[caption]]`: text fixed to the image, a title or a footnote.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaptionSpec {
    /// The text, plain with `$…$` formulas.
    pub text: Spanned<String>,
    /// `"top"` (default), `"bottom"`, `"top left"`, `"top right"`, `"bottom left"`, `"bottom right"`.
    pub position: Option<Spanned<String>>,
    /// Font size in points (default 24 at the top, 16 elsewhere).
    pub size: Option<Spanned<f32>>,
    /// `"#rrggbb"` or `"#rrggbbaa"`.
    pub color: Option<Spanned<String>>,
}

/// `[legend]`: a key of coloured swatches and their names.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegendSpec {
    /// A corner: `"top right"` (default), `"top left"`, `"bottom left"`, `"bottom right"`.
    pub position: Option<Spanned<String>>,
    /// Font size in points (default 16).
    pub size: Option<Spanned<f32>>,
    /// `[[legend.entry]]` rows, top to bottom.
    #[serde(rename = "entry")]
    pub entries: Spanned<Vec<Spanned<LegendEntrySpec>>>,
}

/// One `[[legend.entry]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegendEntrySpec {
    /// The swatch's colour.
    pub color: Spanned<String>,
    /// Its name, plain with `$…$` formulas.
    pub text: Spanned<String>,
}

/// One `[[animation.caption]]`: shown from `frame` until the next caption's frame.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepCaptionSpec {
    /// The first frame that shows it.
    pub frame: Spanned<u32>,
    /// The text, as "Step 3: rotate about $y$ onto $z$".
    pub text: Spanned<String>,
    /// Font size in points (default 16).
    pub size: Option<Spanned<f32>>,
}

//! The figure tables of a scene file as written: `[[point]]`, `[[arc]]`,
//! `[[plane]]`, `[[ghost]]` and `[figure]` (serde structs, one to one with the TOML).
//!
//! Like [`model`](super::model), every table denies unknown keys. Their meaning
//! is in docs/scene-format.md, "Figure primitives".

use serde::Deserialize;
use toml::Spanned;

use crate::overlay::HiddenLines;

/// One `[[point]]`: a dot.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointSpec {
    /// The object whose local frame `at` is in; the world's when absent.
    pub object: Option<Spanned<String>>,
    /// Where the dot is.
    pub at: Spanned<[f32; 3]>,
    /// Diameter in points (pixels at scale 1), default 8.
    pub size: Option<Spanned<f32>>,
    /// `"#rrggbb"` or `"#rrggbbaa"`, default the theme's ink (black).
    pub color: Option<Spanned<String>>,
    /// Behind a surface: `"removed"` (default), `"dashed"` (a ring) or `"shown"`.
    pub hidden: Option<HiddenLines>,
    /// A name beside the dot, as `"$p_0$"`.
    pub label: Option<Spanned<String>>,
    /// Where the name goes: `"above right"` (default), `"below right"`, `"left"`, ... (as a label's `side`).
    pub label_side: Option<Spanned<String>>,
}

/// One `[[arc]]`: the angle from `from` to `to` about `center`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArcSpec {
    /// The object whose local frame the arc is in; the world's when absent.
    pub object: Option<Spanned<String>>,
    /// The vertex of the angle (default the origin).
    pub center: Option<Spanned<[f32; 3]>>,
    /// The start direction.
    pub from: Spanned<[f32; 3]>,
    /// The end direction.
    pub to: Spanned<[f32; 3]>,
    /// Radius in the frame's units (default 1).
    pub radius: Option<Spanned<f32>>,
    /// The axis the angle turns about (right-handed); default the smaller angle.
    pub normal: Option<Spanned<[f32; 3]>>,
    /// `"end"` (default), `"both"` or `"none"`.
    pub heads: Option<Spanned<String>>,
    /// `"#rrggbb"` or `"#rrggbbaa"`, default the theme's ink.
    pub color: Option<Spanned<String>>,
    /// Stroke width in points (default 2).
    pub width: Option<Spanned<f32>>,
    /// `"solid"` (default), `"dashed"` or `"dotted"`.
    pub dash: Option<Spanned<String>>,
    /// Parts behind the surfaces (default `"dashed"`).
    pub hidden: Option<HiddenLines>,
    /// The angle's name at the arc's middle, outside it, as `"$\\phi$"`.
    pub label: Option<Spanned<String>>,
}

/// One `[[plane]]`: a translucent rectangle with its outline.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaneSpec {
    /// The object whose local frame the plane is in; the world's when absent.
    pub object: Option<Spanned<String>>,
    /// `"xy"`, `"yz"` or `"xz"`; or give `u` and `v`.
    pub plane: Option<Spanned<String>>,
    /// The first edge direction (with `v`, instead of `plane`).
    pub u: Option<Spanned<[f32; 3]>>,
    /// The second edge direction.
    pub v: Option<Spanned<[f32; 3]>>,
    /// The rectangle's centre (default the origin).
    pub center: Option<Spanned<[f32; 3]>>,
    /// Side lengths along u and v (default `[4, 4]`).
    pub size: Option<Spanned<[f32; 2]>>,
    /// Fill, `"#rrggbbaa"` (default `"#4a90d94d"`: blue at 30 %).
    pub color: Option<Spanned<String>>,
    /// Outline color (default the fill's color, opaque); `"none"` for no outline.
    pub outline: Option<Spanned<String>>,
    /// Outline width in points (default 1.5).
    pub width: Option<Spanned<f32>>,
    /// Outline pattern: `"solid"` (default), `"dashed"` or `"dotted"`.
    pub dash: Option<Spanned<String>>,
}

/// One `[[ghost]]`: another pose of an object, drawn translucent or dashed.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GhostSpec {
    /// The object whose mesh is drawn.
    pub object: Spanned<String>,
    /// The ghost's ops in place of the object's own (default none: the start pose,
    /// the object before its transform); relative to the object's parent.
    pub transform: Option<Vec<Spanned<String>>>,
    /// Instead of `transform`: the object's pose at this animation frame.
    pub frame: Option<Spanned<u32>>,
    /// `"translucent"` (default) or `"dashed"` (its outline edges, dashed).
    pub style: Option<Spanned<String>>,
    /// Opacity of a translucent ghost, 0..1 (default 0.3).
    pub opacity: Option<Spanned<f32>>,
    /// Color (default the object's); for a dashed ghost, the lines' color (default the theme's ink).
    pub color: Option<Spanned<String>>,
    /// Line width in points of a dashed ghost (default 1.5).
    pub width: Option<Spanned<f32>>,
}

/// `[figure]`: how the whole scene is drawn as a figure.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FigureSpec {
    /// `"3d"` (default) or `"2d"`: orthographic onto the xy plane, axes without z.
    pub mode: Option<Spanned<String>>,
    /// `"light"` (default) or `"dark"`.
    pub theme: Option<Spanned<String>>,
    /// Multiplies the image size and every line width, dot size and font size (default 1).
    pub scale: Option<Spanned<f32>>,
    /// The image height, before `scale`, at which one point is one pixel (default 540).
    pub reference_height: Option<Spanned<f32>>,
}

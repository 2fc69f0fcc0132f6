//! The scene file as written: serde structs that mirror the TOML one to one.
//!
//! Every table denies unknown keys, so a misspelt key is an error with its line
//! and column rather than a silently ignored setting. Values that need checking
//! after parsing (op strings, colors, angles, names) are kept [`Spanned`] so the
//! checks in the loader (`scene::load`) can point at them. The meaning of each key is in
//! docs/scene-format.md.

use serde::Deserialize;
use toml::Spanned;

pub use super::figure_model::{ArcSpec, FigureSpec, GhostSpec, PlaneSpec, PointSpec};
use super::text_model::{CaptionSpec, LabelSpec, LegendSpec, StepCaptionSpec};
use crate::overlay::HiddenLines;
use crate::raster::{Cull, Shading};
use crate::scene::animation::{Interpolation, Timing};

/// A whole scene file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// A one-line description of what the scene shows (`gimbal figure list` prints it).
    pub description: Option<Spanned<String>>,
    /// `[output]`: image size, samples, background, culling.
    #[serde(default)]
    pub output: OutputSpec,
    /// `[camera]`.
    #[serde(default)]
    pub camera: CameraSpec,
    /// `[[light]]` tables; none means gimbal's default lighting.
    #[serde(default, rename = "light")]
    pub lights: Vec<Spanned<LightSpec>>,
    /// `[[object]]` tables.
    #[serde(default, rename = "object")]
    pub objects: Vec<Spanned<ObjectSpec>>,
    /// `[animation]`, absent for a still image.
    pub animation: Option<Spanned<AnimationSpec>>,
    /// `[golden]`: how the golden suite uses this scene.
    pub golden: Option<Spanned<GoldenSpec>>,
    /// `[[axes]]` figure overlays.
    #[serde(default, rename = "axes")]
    pub axes: Vec<Spanned<AxesSpec>>,
    /// `[[arrow]]` figure overlays.
    #[serde(default, rename = "arrow")]
    pub arrows: Vec<Spanned<ArrowSpec>>,
    /// `[grid]`: a ground grid.
    pub grid: Option<Spanned<GridSpec>>,
    /// `[[path]]` figure overlays (polylines).
    #[serde(default, rename = "path")]
    pub paths: Vec<Spanned<PathSpec>>,
    /// `[[label]]`: text at 3D points.
    #[serde(default, rename = "label")]
    pub labels: Vec<Spanned<LabelSpec>>,
    /// `[[caption]]`: text fixed to the image.
    #[serde(default, rename = "caption")]
    pub captions: Vec<Spanned<CaptionSpec>>,
    /// `[legend]`: coloured swatches with names.
    pub legend: Option<Spanned<LegendSpec>>,
    /// `[[point]]` dots.
    #[serde(default, rename = "point")]
    pub points: Vec<Spanned<PointSpec>>,
    /// `[[arc]]` angle arcs.
    #[serde(default, rename = "arc")]
    pub arcs: Vec<Spanned<ArcSpec>>,
    /// `[[plane]]` translucent rectangles.
    #[serde(default, rename = "plane")]
    pub planes: Vec<Spanned<PlaneSpec>>,
    /// `[[ghost]]` other poses of objects.
    #[serde(default, rename = "ghost")]
    pub ghosts: Vec<Spanned<GhostSpec>>,
    /// `[figure]`: 2D mode, theme, scale.
    pub figure: Option<Spanned<FigureSpec>>,
}

/// One `[[axes]]`: X, Y and Z arrows (red, green, blue) of the world or of an object's frame.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxesSpec {
    /// The object whose local frame the axes show; the world's when absent.
    pub object: Option<Spanned<String>>,
    /// Where the arrows start, in that frame (default the frame's origin).
    pub origin: Option<Spanned<[f32; 3]>>,
    /// Arrow length in that frame's units (default 1).
    pub length: Option<Spanned<f32>>,
    /// Stroke width in pixels (default 2).
    pub width: Option<Spanned<f32>>,
    /// Parts behind the surfaces (default `"dashed"`).
    pub hidden: Option<HiddenLines>,
    /// Names at the X, Y (and Z) arrow tips, as `["$x$", "$y$", "$z$"]`.
    pub labels: Option<Spanned<Vec<Spanned<String>>>>,
    /// Which arrows: any of `x`, `y`, `z`, as `"xy"` (default `"xyz"`, `"xy"` in a 2D figure).
    pub show: Option<Spanned<String>>,
    /// `"solid"` (default), `"dashed"` or `"dotted"`.
    pub dash: Option<Spanned<String>>,
}

/// One `[[arrow]]`: an arrow from `from` to `to`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArrowSpec {
    /// The object whose local frame `from` and `to` are in; the world's when absent.
    pub object: Option<Spanned<String>>,
    /// The tail.
    pub from: Spanned<[f32; 3]>,
    /// The head.
    pub to: Spanned<[f32; 3]>,
    /// `"#rrggbb"` or `"#rrggbbaa"` (sRGB), default black.
    pub color: Option<Spanned<String>>,
    /// Stroke width in pixels (default 2).
    pub width: Option<Spanned<f32>>,
    /// Parts behind the surfaces (default `"dashed"`).
    pub hidden: Option<HiddenLines>,
    /// A name beyond the head, as `"$\\vec{u}$"`.
    pub label: Option<Spanned<String>>,
    /// `"solid"` (default), `"dashed"` or `"dotted"`.
    pub dash: Option<Spanned<String>>,
}

/// `[grid]`: a ground grid on the plane y = `height`, centred on the world's y axis.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridSpec {
    /// The plane's y (default 0).
    pub height: Option<Spanned<f32>>,
    /// Cells from the centre to each edge (default 5).
    pub half_cells: Option<Spanned<u32>>,
    /// Cell side in world units (default 1).
    pub spacing: Option<Spanned<f32>>,
    /// `"#rrggbb"` (sRGB), default `"#b4b4b4"`.
    pub color: Option<Spanned<String>>,
    /// Stroke width in pixels (default 1).
    pub width: Option<Spanned<f32>>,
    /// Parts behind the surfaces (default `"removed"`).
    pub hidden: Option<HiddenLines>,
    /// `"xz"` (default, the ground), `"xy"` or `"yz"`; `height` moves it along the third axis.
    pub plane: Option<Spanned<String>>,
    /// The object whose local frame the grid lies in; the world's when absent.
    pub object: Option<Spanned<String>>,
    /// `"solid"` (default), `"dashed"` or `"dotted"`.
    pub dash: Option<Spanned<String>>,
}

/// One `[[path]]`: a polyline through `points`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathSpec {
    /// The object whose local frame the points are in; the world's when absent.
    pub object: Option<Spanned<String>>,
    /// At least two points.
    pub points: Spanned<Vec<[f32; 3]>>,
    /// Join the last point back to the first.
    #[serde(default)]
    pub closed: bool,
    /// `"#rrggbb"` or `"#rrggbbaa"` (sRGB), default black.
    pub color: Option<Spanned<String>>,
    /// Stroke width in pixels (default 2).
    pub width: Option<Spanned<f32>>,
    /// Parts behind the surfaces (default `"dashed"`).
    pub hidden: Option<HiddenLines>,
    /// `"solid"` (default), `"dashed"` or `"dotted"`.
    pub dash: Option<Spanned<String>>,
}

/// `[golden]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoldenSpec {
    /// Which frame the golden image shows.
    pub frame: Option<Spanned<u32>>,
    /// `"exact"` (default), `"yiq"`, `"oklab"` or `"flip"`.
    pub metric: Option<Spanned<crate::golden::MetricName>>,
    /// Per-channel threshold 0..=255 for `exact`; 0..=1 for the other metrics.
    pub threshold: Option<Spanned<f64>>,
    /// `flip`: pass on this weighted percentile (0..=1) instead of the mean.
    pub percentile: Option<Spanned<f64>>,
    /// `flip`: pixels per degree (default 67).
    pub ppd: Option<Spanned<f64>>,
    /// At most this many differing pixels.
    pub max_diff_pixels: Option<u64>,
    /// At most this fraction of differing pixels, 0..=1.
    pub max_diff_ratio: Option<Spanned<f64>>,
    /// Ignore anti-aliased edges.
    #[serde(default)]
    pub aa: bool,
    /// Why the comparison is not exact.
    pub reason: Option<String>,
}

/// `[output]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// `[width, height]` in pixels.
    #[serde(default = "default_size")]
    pub size: Spanned<[u32; 2]>,
    /// `"transparent"`, `"#rrggbb"` or `"#rrggbbaa"`.
    pub background: Option<Spanned<String>>,
    /// Samples per pixel: 1, 4 or 16.
    pub ssaa: Option<Spanned<u32>>,
    /// Face culling.
    #[serde(default)]
    pub cull: Cull,
    /// Surface algorithm: `"zbuffer"`, `"painter"`, or an array of them drawn side by side.
    pub raster: Option<Spanned<toml::Value>>,
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self { size: default_size(), background: None, ssaa: None, cull: Cull::default(), raster: None }
    }
}

fn default_size() -> Spanned<[u32; 2]> {
    Spanned::new(0..0, [960, 540])
}

/// `[camera]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraSpec {
    /// Where the camera is.
    #[serde(default = "default_eye")]
    pub eye: Spanned<[f32; 3]>,
    /// The point it looks at.
    #[serde(default = "default_target")]
    pub target: Spanned<[f32; 3]>,
    /// Which way is up (need not be perpendicular to the view direction).
    #[serde(default = "default_up")]
    pub up: Spanned<[f32; 3]>,
    /// Vertical field of view with a unit, as `"40deg"`; perspective.
    pub fov: Option<Spanned<String>>,
    /// View height in world units; orthographic instead of perspective.
    pub ortho: Option<Spanned<f32>>,
    /// Near clip distance.
    #[serde(default = "default_near")]
    pub near: Spanned<f32>,
    /// Far clip distance.
    #[serde(default = "default_far")]
    pub far: Spanned<f32>,
    /// Move the eye along its view direction (and size an orthographic view) so
    /// every object and overlay fits the image.
    #[serde(default)]
    pub fit: bool,
}

impl Default for CameraSpec {
    fn default() -> Self {
        Self {
            eye: default_eye(),
            target: default_target(),
            up: default_up(),
            fov: None,
            ortho: None,
            near: default_near(),
            far: default_far(),
            fit: false,
        }
    }
}

fn default_eye() -> Spanned<[f32; 3]> {
    Spanned::new(0..0, [0.0, 0.0, 5.0])
}
fn default_target() -> Spanned<[f32; 3]> {
    Spanned::new(0..0, [0.0; 3])
}
fn default_up() -> Spanned<[f32; 3]> {
    Spanned::new(0..0, [0.0, 1.0, 0.0])
}
fn default_near() -> Spanned<f32> {
    Spanned::new(0..0, 0.1)
}
fn default_far() -> Spanned<f32> {
    Spanned::new(0..0, 100.0)
}

/// One `[[light]]`. A flat struct rather than a tagged enum so that toml keeps
/// the spans of its values; the loader (`scene::load`) checks which keys each kind takes.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightSpec {
    /// `"directional"`, `"point"` or `"ambient"`.
    pub kind: LightKind,
    /// Directional: the direction the light travels.
    pub direction: Option<Spanned<[f32; 3]>>,
    /// Point: where the light is.
    pub position: Option<Spanned<[f32; 3]>>,
    /// `"#rrggbb"` (sRGB), default white.
    pub color: Option<Spanned<String>>,
    /// Multiplies the color, default 1.
    pub intensity: Option<Spanned<f32>>,
}

/// `kind` of a light.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum LightKind {
    /// Parallel rays along `direction`.
    Directional,
    /// Rays from `position`.
    Point,
    /// Light from everywhere, added to every lit surface.
    Ambient,
}

/// One `[[object]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    /// A unique name, used by `parent` and animation tracks.
    pub name: Spanned<String>,
    /// An OBJ file, relative to the scene file.
    pub mesh: Option<Spanned<String>>,
    /// A built-in mesh: `"cube"`, `"letter_f"`, ...
    pub primitive: Option<Spanned<String>>,
    /// Overrides the mesh's diffuse color, `"#rrggbb"` (sRGB).
    pub color: Option<Spanned<String>>,
    /// How the surface is shaded.
    #[serde(default)]
    pub shading: Shading,
    /// Op strings, applied in the order listed.
    #[serde(default)]
    pub transform: Vec<Spanned<String>>,
    /// The object whose frame this one's transform is relative to.
    pub parent: Option<Spanned<String>>,
    /// Draw the triangle edges over the surface.
    #[serde(default)]
    pub wireframe: bool,
}

/// `[animation]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnimationSpec {
    /// Number of frames, numbered `0..frames`.
    pub frames: Spanned<u32>,
    /// Frames per second of GIF and APNG output.
    #[serde(default = "default_fps")]
    pub fps: Spanned<f32>,
    /// `[[animation.track]]` tables.
    #[serde(default, rename = "track")]
    pub tracks: Vec<Spanned<TrackSpec>>,
    /// `[[animation.caption]]` tables: a caption per step.
    #[serde(default, rename = "caption")]
    pub captions: Vec<Spanned<StepCaptionSpec>>,
}

fn default_fps() -> Spanned<f32> {
    Spanned::new(0..0, 24.0)
}

/// One `[[animation.track]]`: keyframes of one property of one object or the camera.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackSpec {
    /// An object's name, or `"camera"`.
    pub target: Spanned<String>,
    /// Which property the keys set.
    pub property: PropertySpec,
    /// How rotations move between keys (rotation tracks only).
    pub interpolation: Option<Spanned<Interpolation>>,
    /// How time runs between keys.
    #[serde(default)]
    pub timing: Timing,
    /// The keyframes, in increasing frame order.
    pub keys: Vec<Spanned<KeySpec>>,
}

/// `property = "translation" | "rotation" | "scale"`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum PropertySpec {
    /// A translation `[x, y, z]` (for the camera: the eye position).
    Translation,
    /// A rotation (for the camera: an orbit of the eye about the target).
    Rotation,
    /// A per-axis scale `[x, y, z]` or a uniform scale.
    Scale,
}

/// One key: a frame number and exactly one value.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KeySpec {
    /// The frame this key sits on.
    pub frame: Spanned<u32>,
    /// Translation or scale: `[x, y, z]`.
    pub value: Option<Spanned<[f32; 3]>>,
    /// Scale: one number for all axes.
    pub uniform: Option<Spanned<f32>>,
    /// Rotation: a unit quaternion `[x, y, z, w]`.
    pub quat: Option<Spanned<[f32; 4]>>,
    /// Rotation: an axis, with `angle`.
    pub axis: Option<Spanned<[f32; 3]>>,
    /// Rotation: the angle about `axis`, as `"90deg"`.
    pub angle: Option<Spanned<String>>,
    /// Rotation: `"ORDER A1 A2 A3 [extrinsic|intrinsic]"`, as the `euler` op.
    pub euler: Option<Spanned<String>>,
}
